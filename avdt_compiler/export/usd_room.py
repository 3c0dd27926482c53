"""Stage export: the room as USD (docs/architecture.md §13) — /World/Room with `avdt:room` and `avdt:interior`, one
child per part (walls, floor, ceiling) with `avdt:part`, a visual mesh with the openings of windows
and doors left out, box colliders and semantic labels.

    /World/Room               Xform: avdt:room (the room noun), avdt:interior = (W, D, H)
      wall_back … ceiling     Xform: avdt:part, semantics (wall | floor | ceiling)
        visual                Mesh, the part's rectangles as one mesh, displayColor, material
        collision/box_<i>     guide-purpose Mesh per rectangle, CollisionAPI (a box is its own hull)
"""

from __future__ import annotations

from pxr import Gf, Sdf, UsdGeom, Vt

from ..layout.room_shell import PART_LOOK, ShellBox, box_mesh, shell
from . import usd_geometry as geo
from .usd_materials import Looks, bind_physics, bind_visual
from .usd_sdf import T, apply_api, attr, prim

SEMANTIC_TAXONOMY = "class"
SHELL_FRICTION = 0.8
_QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]


def author_room(world: Sdf.PrimSpec, layout, looks: Looks) -> None:
    """/World/Room for a layout with a room; nothing for an outdoor one."""
    frame = getattr(layout, "room", None)
    if frame is None:
        return
    room = prim(world, "Room", "Xform", kind="group")
    attr(room, "avdt:room", T.String, frame.noun, custom=True)
    attr(room, "avdt:interior", T.Float3, Gf.Vec3f(*(round(float(v), 4) for v in frame.dims)), custom=True)
    for part, boxes in shell(frame).items():
        if boxes:
            _part(room, part, boxes, looks)


def _part(room: Sdf.PrimSpec, part: str, boxes: list[ShellBox], looks: Looks) -> None:
    spec = prim(room, part, "Xform")
    attr(spec, "avdt:part", T.String, part, custom=True)
    apply_api(spec, f"SemanticsLabelsAPI:{SEMANTIC_TAXONOMY}")
    attr(spec, f"semantics:labels:{SEMANTIC_TAXONOMY}", T.TokenArray, Vt.TokenArray([boxes[0].label]))
    color, material = PART_LOOK[boxes[0].label]
    mesh = box_mesh(boxes)
    visual = prim(spec, "visual", "Mesh")
    _mesh(visual, geo.rounded(mesh.vertices), mesh.faces.tolist(), 3)
    attr(visual, "primvars:displayColor", T.Color3fArray, Vt.Vec3fArray([Gf.Vec3f(*color)]))
    bind_visual(visual, looks.visual(color, material))
    scope = prim(spec, "collision", "Scope")
    for i, b in enumerate(boxes):
        corners = [(x, y, z) for z in (b.lo[2], b.hi[2]) for y in (b.lo[1], b.hi[1]) for x in (b.lo[0], b.hi[0])]
        hull = prim(scope, f"box_{i}", "Mesh")
        _mesh(hull, geo.rounded(corners), _QUADS, 4)
        apply_api(hull, "PhysicsCollisionAPI", "PhysicsMeshCollisionAPI")
        attr(hull, "physics:approximation", T.Token, "convexHull", uniform=True)
        attr(hull, "purpose", T.Token, UsdGeom.Tokens.guide, uniform=True)
    bind_physics(spec, looks.physics(SHELL_FRICTION))


def _mesh(spec: Sdf.PrimSpec, points, faces, per_face: int) -> None:
    pts = Vt.Vec3fArray([Gf.Vec3f(*map(float, p)) for p in points])
    attr(spec, "points", T.Point3fArray, pts)
    attr(spec, "faceVertexCounts", T.IntArray, Vt.IntArray([per_face] * len(faces)))
    attr(spec, "faceVertexIndices", T.IntArray, Vt.IntArray([int(i) for f in faces for i in f]))
    attr(spec, "extent", T.Float3Array, UsdGeom.Mesh.ComputeExtent(pts))
    attr(spec, "subdivisionScheme", T.Token, UsdGeom.Tokens.none, uniform=True)
