"""Stage export: a PNG preview of the (settled) stage from MuJoCo's offscreen renderer (DESIGN §10).

The render model is the physics model plus the visual parts as non-colliding geoms, dressed with a
checkered ground, sky, a sun with shadows and the "front" camera that frames the whole scene from
the viewer's side. MUJOCO_GL=egl (set before MuJoCo is imported) renders on CPU-only machines.
"""

from __future__ import annotations

import io

from ..layout.model import Layout
from ..options import Options


def render_rgb(layout: Layout, size: tuple[int, int]):
    """An (h, w, 3) uint8 image of the layout seen through the "front" camera."""
    from ..physics.engine import load_mujoco
    from ..physics.scene import build_spec
    from ..physics.stage import CAMERA, dress

    mujoco = load_mujoco()
    width, height = size
    built = build_spec(layout, visual=True, frozen=True)  # poses only: no joints to compile
    dress(built.spec, layout, aspect=width / height)
    built.spec.visual.global_.offwidth = max(width, 640)
    built.spec.visual.global_.offheight = max(height, 480)
    model = built.spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)  # bodies at their qpos0: the poses of the layout
    renderer = mujoco.Renderer(model, height=height, width=width)
    try:
        renderer.update_scene(data, camera=CAMERA)
        return renderer.render().copy()
    finally:
        renderer.close()


def encode_png(rgb) -> bytes:
    """PNG bytes with no time stamp or other varying chunk: equal images give equal bytes."""
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(rgb, mode="RGB").save(buf, format="PNG", optimize=False, compress_level=6)
    return buf.getvalue()


def export_png(layout: Layout, provenance: dict, options: Options) -> bytes:
    """The preview image at `options.image_size` (default 1280×720)."""
    del provenance  # a preview carries no metadata: its bytes depend on the pixels only
    return encode_png(render_rgb(layout, tuple(options.image_size)))
