"""Stage physics: dress a MuJoCo model for people — ground texture, sky, lights, the viewer's camera.

Shared by the MJCF output, the PNG preview and the interactive viewer, so they show the same
stage: a checkered ground, a sun with shadows plus MuJoCo's headlight, and a camera named
"front" that frames the whole scene from the viewer's side (−Y, raised, looking down, docs/architecture.md §2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..layout.poses import Layout
from .mujoco_setup import load_mujoco
from .scene import collision_meshes, pose_matrix

CAMERA = "front"
FOVY = 45.0  # degrees, vertical
ELEVATION = 28.0  # degrees above the horizontal, looking down at the scene
MARGIN = 1.08  # the scene's box fills at most 1/MARGIN of the frame
SUN_DIR = (0.35, 0.55, -0.76)  # from the front-left, high: shadows fall back and to the right
# In a room the light comes from overhead, as from its ceiling (docs/architecture.md §13): a
# slanted sun through the cut-away ceiling threw a pendant lamp's shadow far across the room,
# where it read as a dark object lying on the bed; from above, shadows stay under what casts them.
ROOM_SUN_DIR = (0.06, 0.1, -0.99)


def scene_bounds(layout: Layout) -> tuple[np.ndarray, np.ndarray]:
    """World AABB of every instance's visual parts (collision pieces for a model without parts);
    a unit box at the origin for an empty scene."""
    pts = []
    for p in layout.placed:
        m = pose_matrix(p.position, p.rotation)
        meshes = [part.mesh for part in p.model.parts] or collision_meshes(p)
        for mesh in meshes:
            v = np.asarray(mesh.vertices, dtype=np.float64)
            if len(v):
                w = v @ m[:3, :3].T + m[:3, 3]
                pts.append(np.vstack([w.min(axis=0), w.max(axis=0)]))
    if getattr(layout, "room", None) is not None:  # the cut-away view shows the whole interior
        W, D, H = layout.room.dims
        pts.append(np.array([[-W / 2, -D / 2, 0.0], [W / 2, D / 2, H]]))
    if not pts:
        return np.array([-0.5, -0.5, 0.0]), np.array([0.5, 0.5, 1.0])
    allp = np.vstack(pts)
    return allp.min(axis=0), allp.max(axis=0)


def camera_axes(elevation_deg: float = ELEVATION) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(right, up, forward) of a camera looking towards +Y, tilted down by `elevation_deg`."""
    e = math.radians(elevation_deg)
    forward = np.array([0.0, math.cos(e), -math.sin(e)])
    right = np.array([1.0, 0.0, 0.0])
    return right, np.cross(right, forward), forward


def frame_camera(lo, hi, aspect: float, fovy_deg: float = FOVY) -> tuple[np.ndarray, np.ndarray]:
    """Eye and target so that all eight corners of the box [lo, hi] are in view."""
    lo, hi = np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)
    target = (lo + hi) / 2.0
    right, up, forward = camera_axes()
    tan_v = math.tan(math.radians(fovy_deg) / 2.0) / MARGIN
    tan_h = tan_v * aspect
    need = 0.5
    for corner in ((x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])):
        r = np.asarray(corner) - target
        depth_offset = r @ forward  # a corner nearer the eye needs the eye further back
        need = max(need, abs(r @ right) / tan_h - depth_offset, abs(r @ up) / tan_v - depth_offset)
    return target - forward * need, target


def camera_quat(elevation_deg: float = ELEVATION) -> list[float]:
    """MuJoCo cameras look along their −Z with +Y up: columns (right, up, −forward)."""
    right, up, forward = camera_axes(elevation_deg)
    rot = np.column_stack([right, up, -forward])
    q = np.zeros(4)
    load_mujoco().mju_mat2Quat(q, rot.reshape(9))
    return [float(v) for v in q]


# The stage's fixed parts in MJCF's words, shared by `dress` (an MjSpec) and the MJCF writer.
TEXTURES = (
    {"name": "sky", "type": "skybox", "builtin": "gradient", "rgb1": [0.78, 0.86, 0.95], "rgb2": [0.98, 0.98, 1.0]}
    | {"width": 256, "height": 1536},
    {"name": "checker", "type": "2d", "builtin": "checker", "rgb1": [0.93, 0.92, 0.89], "rgb2": [0.80, 0.79, 0.76]}
    | {"width": 256, "height": 256},
)
GROUND_MATERIAL = {"name": "ground", "texture": "checker", "texrepeat": [1.0, 1.0], "texuniform": True}
GROUND_MATERIAL |= {"reflectance": 0.0}
HEADLIGHT = {"ambient": [0.38, 0.38, 0.38], "diffuse": [0.35, 0.35, 0.35], "specular": [0.05, 0.05, 0.05]}
QUALITY = {"shadowsize": 4096, "offsamples": 4}


@dataclass(frozen=True)
class Dressing:
    """What depends on the scene: MuJoCo's statistic (centre, extent), the sun and the camera."""

    statistic: dict
    light: dict
    camera: dict


def dressing(layout: Layout, aspect: float = 16 / 9) -> Dressing:
    """The stage of `layout`: the camera frames the scene's box from the viewer's side."""
    lo, hi = scene_bounds(layout)
    eye, _ = frame_camera(lo, hi, aspect)
    camera = {"name": CAMERA, "pos": [float(v) for v in eye], "quat": camera_quat(), "fovy": FOVY}
    sun = ROOM_SUN_DIR if layout.room is not None else SUN_DIR
    return Dressing(_statistic(layout, lo, hi), _sun(lo, hi, sun), camera)


def dress(spec, layout: Layout, aspect: float = 16 / 9) -> None:
    """Add textures, lights and the "front" camera to a spec built by `scene.build_spec`."""
    mujoco = load_mujoco()
    for tex in TEXTURES:
        spec.add_texture(
            **tex
            | {
                "type": getattr(mujoco.mjtTexture, "mjTEXTURE_" + tex["type"].upper()),
                "builtin": getattr(mujoco.mjtBuiltin, "mjBUILTIN_" + tex["builtin"].upper()),
            }
        )
    material = {k: v for k, v in GROUND_MATERIAL.items() if k != "texture"}
    ground = spec.add_material(**material)
    ground.textures[int(mujoco.mjtTextureRole.mjTEXROLE_RGB)] = GROUND_MATERIAL["texture"]
    spec.geom("ground").material = GROUND_MATERIAL["name"]
    d = dressing(layout, aspect)
    spec.stat.center, spec.stat.extent = d.statistic["center"], d.statistic["extent"]
    for key, value in HEADLIGHT.items():
        setattr(spec.visual.headlight, key, value)
    for key, value in QUALITY.items():
        setattr(spec.visual.quality, key, value)
    light = d.light | {"type": getattr(mujoco.mjtLightType, "mjLIGHT_" + d.light["type"].upper())}
    spec.worldbody.add_light(**light)
    spec.worldbody.add_camera(**d.camera)
    spec.visual.global_.cameraid = len(spec.cameras) - 1  # MuJoCo's viewer opens looking through it


def _statistic(layout: Layout, lo, hi) -> dict:
    """Centre and extent of the stage, ground included: MuJoCo sizes the directional light's
    shadow map from them (measured: with the default extent the near ground shows shadow acne)."""
    gx, gy = layout.ground
    half = np.maximum(np.maximum(np.abs(lo), np.abs(hi)), [gx / 2.0, gy / 2.0, 0.0])
    return {
        "center": [float(v) for v in (lo + hi) / 2.0],
        "extent": float(np.linalg.norm(half[:2]) + max(hi[2], 0.0) / 2.0),
    }


def _sun(lo, hi, sun=SUN_DIR) -> dict:
    centre = (lo + hi) / 2.0
    size = float(np.linalg.norm(hi - lo))
    direction = np.asarray(sun) / np.linalg.norm(sun)
    # A directional light's shadow map is centred on its position: put it up-sun of the scene.
    pos = centre - direction * max(size, 1.0) * 1.5
    return {
        "name": "sun",
        "type": "directional",
        "castshadow": True,
        "pos": [float(v) for v in pos],
        "dir": [float(v) for v in direction],
        "diffuse": [0.7, 0.68, 0.64],
        "specular": [0.15, 0.15, 0.15],
        "ambient": [0.0, 0.0, 0.0],
    }
