"""Stage export: a PNG preview of the (settled) stage from MuJoCo's offscreen renderer (docs/architecture.md §10).

The render model is the visual parts of the stage (its collision geoms are hidden and left out),
dressed with a checkered ground, sky, a sun with shadows and the "front" camera that frames the
whole scene from the viewer's side. MUJOCO_GL=egl (set before MuJoCo is imported) renders on CPU-only machines.

Speed (measured on these CPU-only machines, where Mesa's llvmpipe draws): making a GL context and
warming its shaders cost more than the picture, so one context is kept per process and only the
model's render context is kept too while the next model has the same meshes, textures and
planes (an edit that moves things); multisampling is off (resolving it on the CPU cost ~170 ms of
~530 ms), the shadow map is sized to the scene (fit_shadow), not 4096², and the PNG is written by numpy and
zlib ("up" filter, level 1: a third of Pillow's adaptive filtering time, the same pixels).
"""

from __future__ import annotations

import hashlib
import struct
import threading
import zlib

from ..layout.poses import Layout
from ..options import Options

GROUND_GRID = 0.5  # m between the ground's drawn quads (the picture's, not the physics' 5 cm)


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


def fit_shadow(spec, layout: Layout, width: int, height: int) -> tuple[float, int]:
    """(the sun's shadow clip in metres, the shadow map's side) sized to the scene: the light's
    square frustum (its half side is the clip, around the light's axis) covers what casts a shadow
    and every bit of ground the camera sees, and no more (outside it the map's edge would be
    sampled: measured, acne on the near ground); the map has a texel no coarser than an image pixel
    at the scene (coarser shows stair steps on the shadows' edges), in steps of 256 (so a
    kept render context fits the next edit too), 1024–4096.

    A close-up (a vase on a table) gets a frustum of a few metres instead of the whole ground's,
    so its shadows are as sharp as its outlines; a scene that shows all its ground gets what it
    had (measured: the living room at 1280×720 needs 1,650 texels, 2048 before)."""
    import math

    import numpy as np

    from ..physics.stage import FOVY, camera_axes, scene_bounds

    lo, hi = scene_bounds(layout)
    eye = np.asarray(spec.camera("front").pos, dtype=float)
    right, up, forward = camera_axes()
    sun = spec.light("sun")
    origin, d = np.asarray(sun.pos, dtype=float), np.asarray(sun.dir, dtype=float)
    d /= np.linalg.norm(d)
    gx, gy = (float(v) / 2 for v in layout.ground)
    tan_v = math.tan(math.radians(FOVY) / 2)
    tan_h = tan_v * width / height
    points = [np.array([x, y, z]) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    for u in np.linspace(-1.0, 1.0, 9):  # rays through the image, onto the ground (z = 0)
        for v in np.linspace(-1.0, 1.0, 9):
            ray = forward + u * tan_h * right + v * tan_v * up
            if ray[2] < -1e-9:
                hit = eye + ray * (-eye[2] / ray[2])
            else:  # above the horizon: the ground in that direction, up to its edge
                hit = eye + ray * 1e4
            points.append(np.array([min(max(hit[0], -gx), gx), min(max(hit[1], -gy), gy), 0.0]))
    rel = np.array(points) - origin
    across = rel - np.outer(rel @ d, d)  # from the light's axis, square to it
    # however the map is turned about the axis, its square of half side `clip` holds this disc
    clip = 1.02 * float(np.linalg.norm(across, axis=1).max())
    target = (lo + hi) / 2.0
    pixel = 2.0 * float(np.linalg.norm(target - eye)) * tan_v / height  # metres an image pixel spans there
    side = int(math.ceil(2.0 * clip / max(pixel, 1e-6) / 256.0)) * 256
    return clip, min(max(side, 1024), 4096)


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
    # MuJoCo draws a plane as a grid of quads size[2] apart: the physics' 5 cm makes ~30,000 quads,
    # drawn three times (lights, the sun's depth, its light) for a flat, evenly lit ground; at
    # GROUND_GRID the picture differs in a few pixels on the edges of things (measured on the
    # living room at 1280×720: 7 of 921,600) for ~30 % less render time.
    ground = built.spec.geom("ground")
    ground.size = [ground.size[0], ground.size[1], GROUND_GRID]
    vis = built.spec.visual
    vis.global_.offwidth, vis.global_.offheight = max(width, 640), max(height, 480)
    clip, vis.quality.shadowsize = fit_shadow(built.spec, layout, width, height)
    vis.map.shadowclip = clip / built.spec.stat.extent  # MuJoCo's clip is a share of the extent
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
