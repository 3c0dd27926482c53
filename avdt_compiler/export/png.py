"""Stage export: a PNG preview of the (settled) stage from MuJoCo's offscreen renderer (docs/architecture.md §10).

The render model is the physics model plus the visual parts as non-colliding geoms, dressed with a
checkered ground, sky, a sun with shadows and the "front" camera that frames the whole scene from
the viewer's side. MUJOCO_GL=egl (set before MuJoCo is imported) renders on CPU-only machines.

Speed (measured on these CPU-only machines, where Mesa's llvmpipe draws): making a GL context and
warming its shaders cost more than the picture, so one context is kept per process and only the
model's render context is made per image; multisampling is off (resolving it on the CPU cost
~170 ms of ~530 ms) and the shadow map is sized to the image, not 4096².
"""

from __future__ import annotations

import io
import threading

from ..layout.poses import Layout
from ..options import Options


class _Context:
    """The process's one offscreen GL context (a resource like an open file, not compile state:
    the pixels do not depend on it); a render that needs a bigger one replaces it."""

    lock = threading.Lock()  # a GL context is current in one thread at a time
    gl = None
    size = (0, 0)

    @classmethod
    def current(cls, width: int, height: int):
        from mujoco import gl_context

        if cls.gl is None or width > cls.size[0] or height > cls.size[1]:
            if cls.gl is not None:
                cls.gl.free()
            cls.size = (max(width, cls.size[0]), max(height, cls.size[1]))
            cls.gl = gl_context.GLContext(*cls.size)
        cls.gl.make_current()
        return cls.gl


def shadow_size(width: int, height: int) -> int:
    """A shadow map at least as fine as the image's longer side (a power of two, 1024–4096): finer
    buys nothing a viewer can see, coarser shows stair steps on the shadows' edges."""
    side = 1024
    while side < max(width, height) and side < 4096:
        side *= 2
    return side


def render_rgb(layout: Layout, size: tuple[int, int]):
    """An (h, w, 3) uint8 image of the layout seen through the "front" camera."""
    import numpy as np

    from ..physics.mujoco_setup import load_mujoco
    from ..physics.scene import build_spec
    from ..physics.stage import CAMERA, dress

    mujoco = load_mujoco()
    width, height = size
    built = build_spec(layout, visual=True, frozen=True)  # poses only: no joints to compile
    dress(built.spec, layout, aspect=width / height)
    vis = built.spec.visual
    vis.global_.offwidth, vis.global_.offheight = max(width, 640), max(height, 480)
    vis.quality.shadowsize = shadow_size(width, height)
    vis.quality.offsamples = 0
    model = built.spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)  # bodies at their qpos0: the poses of the layout
    scene = mujoco.MjvScene(model, maxgeom=max(100, 2 * model.ngeom))
    camera = mujoco.MjvCamera()
    camera.type, camera.fixedcamid = mujoco.mjtCamera.mjCAMERA_FIXED, model.camera(CAMERA).id
    mujoco.mjv_updateScene(model, data, mujoco.MjvOption(), None, camera, mujoco.mjtCatBit.mjCAT_ALL.value, scene)
    rect = mujoco.MjrRect(0, 0, width, height)
    rgb = np.empty((height, width, 3), dtype=np.uint8)
    with _Context.lock:
        _Context.current(vis.global_.offwidth, vis.global_.offheight)
        context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150.value)
        try:
            mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN.value, context)
            mujoco.mjr_render(rect, scene, context)
            mujoco.mjr_readPixels(rgb, None, rect, context)
        finally:
            context.free()
    return np.ascontiguousarray(rgb[::-1])  # OpenGL's rows run bottom up


def encode_png(rgb) -> bytes:
    """PNG bytes with no time stamp or other varying chunk: equal images give equal bytes."""
    from PIL import Image

    buf = io.BytesIO()
    # level 1: a third of level 6's time (~15 of ~45 ms at 1280×720) for a file ~25 % larger
    Image.fromarray(rgb, mode="RGB").save(buf, format="PNG", optimize=False, compress_level=1)
    return buf.getvalue()


def export_png(layout: Layout, provenance: dict, options: Options) -> bytes:
    """The preview image at `options.image_size` (default 1280×720)."""
    del provenance  # a preview carries no metadata: its bytes depend on the pixels only
    return encode_png(render_rgb(layout, tuple(options.image_size)))
