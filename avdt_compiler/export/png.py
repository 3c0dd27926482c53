"""Stage export: a PNG preview of the (settled) stage from MuJoCo's offscreen renderer (docs/architecture.md §10).

The render model is the physics model plus the visual parts as non-colliding geoms, dressed with a
checkered ground, sky, a sun with shadows and the "front" camera that frames the whole scene from
the viewer's side. MUJOCO_GL=egl (set before MuJoCo is imported) renders on CPU-only machines.

Speed (measured on these CPU-only machines, where Mesa's llvmpipe draws): making a GL context and
warming its shaders cost more than the picture, so one context is kept per process and only the
model's render context is kept too while the next model has the same meshes, textures and
planes (an edit that moves things); multisampling is off (resolving it on the CPU cost ~170 ms of
~530 ms), the shadow map is sized to the image, not 4096², and the PNG is written by numpy and
zlib ("up" filter, level 1: a third of Pillow's adaptive filtering time, the same pixels).
"""

from __future__ import annotations

import hashlib
import struct
import threading
import zlib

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
                cls.gl.make_current()  # the render context's GL objects live in this one
                cls.forget()
                cls.gl.free()
            cls.size = (max(width, cls.size[0]), max(height, cls.size[1]))
            cls.gl = gl_context.GLContext(*cls.size)
        cls.gl.make_current()
        return cls.gl

    render = None  # (key, mujoco.MjrContext) of the last model rendered in this GL context

    @classmethod
    def render_context(cls, mujoco, model):
        """An MjrContext for `model`: the last one when what it uploaded (meshes, textures,
        materials, planes, buffer sizes) is the same; its few numbers copied from the model's
        visual settings and statistic (the shadow's clip, fog) are set afresh every time."""
        key = _uploads_key(model)
        if cls.render is None or cls.render[0] != key:
            cls.forget()
            cls.render = (key, mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150.value))
        context = cls.render[1]
        vis, extent = model.vis, float(model.stat.extent)
        context.shadowClip = extent * vis.map.shadowclip
        context.shadowScale = vis.map.shadowscale
        context.fogStart, context.fogEnd = extent * vis.map.fogstart, extent * vis.map.fogend
        context.fogRGBA = vis.rgba.fog
        context.lineWidth = vis.global_.linewidth
        return context

    @classmethod
    def forget(cls) -> None:
        if cls.render is not None:
            cls.render[1].free()
            cls.render = None


def _uploads_key(model) -> str:
    """A digest of everything mjr_makeContext uploads or sizes from the model (docs of
    mjrContext): meshes, textures, materials' texture use, the planes' grids, height fields,
    skins, the offscreen and shadow buffers."""
    h = hashlib.blake2b(digest_size=20)
    planes = model.geom_type == 0  # mjGEOM_PLANE: drawn from display lists sized at upload
    q, g = model.vis.quality, model.vis.global_
    h.update(
        struct.pack("<7i", q.shadowsize, q.offsamples, q.numslices, q.numstacks, q.numquads, g.offwidth, g.offheight)
    )
    for name in (
        "mesh_vertadr",
        "mesh_vertnum",
        "mesh_faceadr",
        "mesh_facenum",
        "mesh_normaladr",
        "mesh_normalnum",
        "mesh_texcoordadr",
        "mesh_texcoordnum",
        "mesh_vert",
        "mesh_normal",
        "mesh_texcoord",
        "mesh_face",
        "mesh_facenormal",
        "mesh_facetexcoord",
        "tex_type",
        "tex_width",
        "tex_height",
        "tex_nchannel",
        "tex_adr",
        "tex_data",
        "mat_texid",
        "mat_texrepeat",
        "mat_texuniform",
        "hfield_size",
        "hfield_nrow",
        "hfield_ncol",
        "hfield_data",
        "skin_vertnum",
        "skin_vert",
        "flex_vertnum",
    ):
        h.update(name.encode())
        h.update(getattr(model, name).tobytes())
    h.update(model.geom_size[planes].tobytes())
    h.update(model.geom_matid[planes].tobytes())
    return h.hexdigest()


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
        context = _Context.render_context(mujoco, model)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN.value, context)
        mujoco.mjr_render(rect, scene, context)
        mujoco.mjr_readPixels(rgb, None, rect, context)
    return np.ascontiguousarray(rgb[::-1])  # OpenGL's rows run bottom up


def encode_png(rgb) -> bytes:
    """PNG bytes of an (h, w, 3) uint8 image, with no time stamp or other varying chunk: equal
    images give equal bytes. Every row is filtered "up" (its difference from the row above,
    one numpy subtraction), then deflated at level 1 (measured at 1280×720: ~10 ms and 59 kB,
    against Pillow's ~30 ms and 60 kB at its level 1)."""
    import numpy as np

    height, width, _ = rgb.shape
    rows = np.ascontiguousarray(rgb, dtype=np.uint8).reshape(height, width * 3)
    filtered = np.empty((height, width * 3 + 1), dtype=np.uint8)
    filtered[:, 0] = 2  # filter type "up"; above the first row the PNG counts zeros
    filtered[0, 1:] = rows[0]
    np.subtract(rows[1:], rows[:-1], out=filtered[1:, 1:])  # modulo 256, as the filter is defined
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)  # 8-bit RGB, no interlace
    return (
        b"\x89PNG\r\n\x1a\n"
        + _chunk(b"IHDR", header)
        + _chunk(b"IDAT", zlib.compress(filtered.tobytes(), 1))
        + _chunk(b"IEND", b"")
    )


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def export_png(layout: Layout, provenance: dict, options: Options) -> bytes:
    """The preview image at `options.image_size` (default 1280×720)."""
    del provenance  # a preview carries no metadata: its bytes depend on the pixels only
    return encode_png(render_rgb(layout, tuple(options.image_size)))
