"""Stage physics: build the MuJoCo model (an MjSpec) of a Layout — one body per instance.

The same builder serves settling (collision geoms only), the MJCF output, the PNG preview and the
interactive viewer (collision plus visual geoms and the stage dressing). A body's frame is the
model's local frame (origin at the bottom centre, docs/architecture.md §2), so its pose is the Placed pose.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

from ..layout.poses import Layout, Placed
from .mujoco_setup import COLLISION_GROUP, GROUND_FRICTION, ROLLING, TORSION, VISUAL_GROUP, apply_options, load_mujoco
from .room_walls import add_room
from .shapes import Shape, classify, mesh_key
from .stability import KEPT_TILT, TILT_LIMIT, even_com, keep_standing, standing_inertial


@dataclass
class BuiltScene:
    """An MjSpec of a layout and how its bodies map back to instances."""

    spec: object  # mujoco.MjSpec
    names: dict[str, str]  # instance key → body name, in layout order
    dynamic: list[str] = field(default_factory=list)  # keys of bodies with a free joint, in qpos order


def body_names(keys: list[str]) -> dict[str, str]:
    """Unique body names, the mangling every output shares ("apple#2" → "apple_2", "télé#1" →
    "tele_1"; export/names.py), so a tool finds one instance under one name in USD, MJCF and glTF."""
    from ..export.names import safe_names

    return dict(zip(keys, safe_names(keys)))


def srgb(c) -> list[float]:
    """Linear RGB → sRGB-encoded: MuJoCo writes colours to the framebuffer without gamma."""
    out = []
    for v in c:
        v = min(max(float(v), 0.0), 1.0)
        out.append(12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055)
    return out


def pose_matrix(position, rotation) -> np.ndarray:
    """4×4 world transform of a position and a unit quaternion (w, x, y, z)."""
    w, x, y, z = (float(v) for v in rotation)
    n = w * w + x * x + y * y + z * z
    s = 2.0 / n if n > 0 else 0.0
    m = np.eye(4)
    m[:3, :3] = [
        [1 - s * (y * y + z * z), s * (x * y - z * w), s * (x * z + y * w)],
        [s * (x * y + z * w), 1 - s * (x * x + z * z), s * (y * z - x * w)],
        [s * (x * z - y * w), s * (y * z + x * w), 1 - s * (x * x + y * y)],
    ]
    m[:3, 3] = position
    return m


def collision_meshes(placed: Placed) -> list:
    """The model's convex pieces; a model without any gets its bounding box (never no collider)."""
    pieces = [m for m in placed.model.collision if len(m.vertices)]
    if pieces:
        return pieces
    import trimesh

    w, d, h = (max(v, 1e-3) for v in placed.model.dims)
    box = trimesh.creation.box(extents=(w, d, h))
    box.apply_translation((0.0, 0.0, h / 2.0))
    return [box]


def _renderable(verts: np.ndarray, faces: np.ndarray) -> np.ndarray | None:
    """Vertices MuJoCo accepts for a visual mesh: it wants four or more and some surface area. A
    lone triangle gets its centroid as an unused fourth vertex; a mesh without area is dropped."""
    if len(faces) == 0 or len(verts) == 0:
        return None
    tri = verts[faces]
    if float(np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum()) < 1e-10:
        return None
    if len(verts) < 4:
        verts = np.vstack([verts, verts.mean(axis=0)])
    return verts


class _Builder:
    """Adds bodies to one spec, sharing mesh assets between geoms with equal content."""

    def __init__(self, spec, visual: bool, cache: dict | None = None) -> None:
        self.mujoco = load_mujoco()
        self.spec, self.visual = spec, visual
        self.assets: dict[str, str] = {}
        # Pure functions of a model, kept across compiles when the layout carries a warm cache.
        self.shapes: dict[str, Shape] = {} if cache is None else cache.setdefault("physics.shapes", {})
        self.models: dict[int, tuple] = {} if cache is None else cache.setdefault("physics.pieces", {})
        # id(model) → (model kept alive, pieces): a kept model's id is never reused
        self.geoms = 0
        self.collision = True  # False: visual geoms only (build_spec's `frozen` picture)

    def mesh_asset(self, mesh, role: str) -> str | None:
        """The name of the mesh asset for `mesh` (added once per content), or None for a visual
        mesh MuJoCo refuses (no area)."""
        key = role + mesh_key(mesh)
        if key not in self.assets:
            verts = np.asarray(mesh.vertices, dtype=np.float64)
            faces = np.asarray(mesh.faces, dtype=np.int64)
            if role == "vis":
                verts = _renderable(verts, faces)
            if verts is None:
                self.assets[key] = None
                return None
            name = f"{role}{len(self.assets)}"
            asset = self.spec.add_mesh(name=name, uservert=verts.ravel().tolist(), userface=faces.ravel().tolist())
            if role == "vis":  # open or non-convex surfaces: a shell inertia never fails on them
                asset.inertia = self.mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
            self.assets[key] = name
        return self.assets[key]

    def add_body(
        self, placed: Placed, name: str, dynamic: bool, standing: bool = False, tilt: float = TILT_LIMIT
    ) -> None:
        body = self.spec.worldbody.add_body(name=name, pos=list(placed.position), quat=list(placed.rotation))
        # A picture (no body moves) needs no collision geoms: they are in a hidden group, so they
        # would be compiled (hulls) and uploaded to the renderer for no pixel.
        pieces, inertial, height = self._pieces(placed) if self.collision else ([], None, 0.0)
        if dynamic:
            if standing:
                keep_standing(body, name, placed.model.mass, height, tilt)
            else:
                body.add_freejoint(name=f"{name}_free")
            if inertial is not None:  # centre of mass over the footprint (stability.py)
                body.explicitinertial = True
                body.mass, body.ipos, body.inertia = inertial.mass, list(inertial.com), list(inertial.inertia)
        self.geoms += len(pieces) + (len(placed.model.parts) if self.visual else 0)
        for i, (mesh, shape, density) in enumerate(pieces):
            self._collision_geom(body, f"{name}_c{i}", mesh, shape, placed, density)
        if self.visual:
            for i, part in enumerate(placed.model.parts):
                asset = self.mesh_asset(part.mesh, "vis")
                if asset is None:
                    continue
                g = body.add_geom(name=f"{name}_v{i}")
                g.type, g.meshname = self.mujoco.mjtGeom.mjGEOM_MESH, asset
                g.contype, g.conaffinity, g.group, g.density = 0, 0, VISUAL_GROUP, 0.0
                g.rgba = srgb(part.color) + [1.0]

    def _pieces(self, placed: Placed) -> tuple[list[tuple], object, float]:
        """(mesh, shape, density) per collision piece, the model's explicit inertial (or None) and
        the height of its centre of mass; computed once per model, which the instances of one
        object share."""
        key = id(placed.model)
        if key not in self.models:
            meshes = collision_meshes(placed)
            shapes = [classify(m, self.shapes) for m in meshes]
            density = placed.model.mass / max(sum(s.volume for s in shapes), 1e-9)
            pieces = [(m, s, density) for m, s in zip(meshes, shapes)]
            inertial = standing_inertial(meshes, shapes, placed.model.mass)
            height = inertial.com[2] if inertial is not None else float(even_com(shapes)[2])
            self.models[key] = (placed.model, pieces, inertial, height)
        return self.models[key][1:]

    def _collision_geom(self, body, name: str, mesh, shape: Shape, placed: Placed, density: float) -> None:
        gt = self.mujoco.mjtGeom
        g = body.add_geom(name=name)
        g.group, g.density = COLLISION_GROUP, density
        if shape.kind == "box":
            g.type, g.size, g.pos, g.quat = gt.mjGEOM_BOX, list(shape.size), list(shape.pos), list(shape.quat)
        elif shape.kind == "sphere":
            g.type, g.size, g.pos = gt.mjGEOM_SPHERE, list(shape.size), list(shape.pos)
        else:
            g.type, g.meshname = gt.mjGEOM_MESH, self.mesh_asset(mesh, "col")
        g.friction = [float(placed.model.friction), TORSION, ROLLING]
        # Round objects roll: condim 6 adds torsional and rolling friction so they come to rest.
        g.condim = 6 if placed.model.kind.rolls else 3
        if self.visual:
            g.rgba = srgb(placed.model.color) + [1.0]


def standing(placed: Placed) -> bool:
    """Laid out upright (turned about Z only) and not a round object that rolls."""
    w, x, y, z = placed.rotation
    return abs(x) < 1e-6 and abs(y) < 1e-6 and not placed.model.kind.rolls


def build_spec(layout: Layout, *, visual: bool = False, settling: bool = False, frozen: bool = False) -> BuiltScene:
    """An MjSpec with a static ground plane and one body per Placed: static bodies (no joint) for
    pinned and hanging instances, a free joint for every other one. `visual` adds the visual parts
    as non-colliding geoms (MJCF, PNG, viewer); settling needs only the collision pieces.
    `settling` gives a body laid out upright joints that keep it standing instead
    (stability.keep_standing); an exported model keeps free joints, for the user's own simulation.
    `frozen` makes every body static (a picture of the poses: the PNG preview, which needs no
    degrees of freedom and so compiles in linear time); with `visual`, the bodies get their
    visual geoms only."""
    mujoco = load_mujoco()
    spec = mujoco.MjSpec()
    spec.modelname = re.sub(r"[^A-Za-z0-9_.-]+", "_", layout.settings.name or "avdtc_scene")
    apply_options(spec)
    # Visual geoms carry no mass: only the collision group counts for inertia.
    spec.compiler.inertiagrouprange = [COLLISION_GROUP, COLLISION_GROUP]
    gx, gy = layout.ground
    spec.worldbody.add_geom(
        name="ground",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[gx / 2.0, gy / 2.0, 0.05],
        friction=[GROUND_FRICTION, TORSION, ROLLING],
        rgba=[0.55, 0.55, 0.52, 1.0],
    )
    add_room(spec, layout, mujoco, visual)
    names = body_names([p.key for p in layout.placed])
    builder = _Builder(spec, visual, layout.cache)
    builder.collision = not (frozen and visual)
    built = BuiltScene(spec, names)
    for placed in layout.placed:
        dynamic = not placed.static and not frozen
        builder.add_body(
            placed,
            names[placed.key],
            dynamic,
            settling and (standing(placed) or placed.keep_pose),
            KEPT_TILT if placed.keep_pose and not standing(placed) else TILT_LIMIT,
        )
        if dynamic:
            built.dynamic.append(placed.key)
    spec.memory = arena_bytes(len(built.dynamic), builder.geoms)
    return built


def arena_bytes(bodies: int, geoms: int) -> int:
    """MuJoCo's arena for a model with `bodies` free bodies and `geoms` geoms, sized from the scene:
    4.0.1's default grows with the square of the degrees of freedom (measured: 190 MB for 256
    bodies, 6.4 GB for 2,000, past what a 5,000-body scene can allocate), while what a settling
    scene uses is island discovery's dense tree × tree tables (5 bytes a pair) plus contacts and
    constraint rows that grow with the bodies (measured use: under 2 MB for 256 resting crates)."""
    return int(16 * 2**20 + 6 * bodies * bodies + 48 * 2**10 * bodies + 8 * 2**10 * geoms)
