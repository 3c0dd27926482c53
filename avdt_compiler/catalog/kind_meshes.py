"""Stage catalog: turn a kind's recipe into meshes — visual parts, convex collision pieces, volume.

Imported lazily by the catalog (trimesh and numpy are heavy). A recipe returns `Piece`s; this
module groups them into coloured visual parts, derives the convex collision pieces, and, when a
recipe's approximations at an unusual size leave the tight box off the requested dims, maps every
mesh onto the box so the contract "tight box of the parts = dims" always holds.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
import trimesh

from .kind_types import Kind, Part
from .prims import Piece, box, convex_hull
from .shapes_furniture import RECIPES as _FURNITURE
from .shapes_ground import RECIPES as _GROUND
from .shapes_living import RECIPES as _LIVING
from .shapes_objects import RECIPES as _OBJECTS
from .shapes_outdoor import RECIPES as _OUTDOOR
from .shapes_personal import RECIPES as _PERSONAL
from .shapes_textiles import RECIPES as _TEXTILES
from .shapes_tools import RECIPES as _TOOLS
from .shapes_transport import RECIPES as _TRANSPORT
from .spec import Spec
from .words import PALETTE

RECIPES = {**_FURNITURE, **_GROUND, **_OBJECTS, **_LIVING, **_OUTDOOR, **_PERSONAL, **_TEXTILES, **_TOOLS, **_TRANSPORT}
PLACEHOLDER_COLOR = (0.8, 0.2, 0.6)  # loud on purpose: an unknown noun should be seen


@dataclass(frozen=True)
class Geometry:
    """A built model: visual parts, convex collision pieces, and the visual volume (m³)."""

    parts: tuple[Part, ...]
    collision: tuple[trimesh.Trimesh, ...]
    volume: float
    raw_bounds: tuple[tuple[float, ...], tuple[float, ...]]  # the recipe's own tight box, before any fit


def pieces_for(spec: Spec, dims: tuple[float, float, float]) -> list[Piece]:
    w, d, h = dims
    return RECIPES[spec.shape](w, d, h, spec.kind, **dict(spec.params))


def placeholder_pieces(dims: tuple[float, float, float]) -> list[Piece]:
    w, d, h = dims
    return [box("box", -w / 2, w / 2, -d / 2, d / 2, 0, h, color="main")]


def assemble(pieces: list[Piece], dims, main_color) -> Geometry:
    """Group pieces into parts by name and colour, collect collision pieces, fit onto the box."""
    visual = [p for p in pieces if p.visual]
    lo = np.min([p.mesh.bounds[0] for p in visual], axis=0)
    hi = np.max([p.mesh.bounds[1] for p in visual], axis=0)
    w, d, h = dims
    target_lo, target_hi = np.array([-w / 2, -d / 2, 0.0]), np.array([w / 2, d / 2, h])
    transform = None
    if not (np.allclose(lo, target_lo, atol=1e-7) and np.allclose(hi, target_hi, atol=1e-7)):
        scale = (target_hi - target_lo) / np.maximum(hi - lo, 1e-9)
        transform = np.diag([*scale, 1.0])
        transform[:3, 3] = target_lo - lo * scale
    parts = _parts(visual, main_color, transform)
    collision = tuple(_moved(m, transform) for p in pieces for m in _collision_of(p))
    volume = float(sum(abs(p.mesh.volume) for p in visual))
    if transform is not None:
        volume *= float(np.prod(np.diag(transform)[:3]))
    return Geometry(parts, collision, volume, (tuple(lo), tuple(hi)))


def _collision_of(piece: Piece) -> tuple[trimesh.Trimesh, ...]:
    if piece.collision is None:
        return (convex_hull(piece.mesh),)
    return piece.collision


def _moved(mesh: trimesh.Trimesh, transform) -> trimesh.Trimesh:
    if transform is None:
        return mesh
    mesh = mesh.copy()
    mesh.apply_transform(transform)
    return mesh


def _color(c, main_color) -> tuple[float, float, float]:
    if c == "main":
        return tuple(main_color)
    if isinstance(c, str):
        return PALETTE[c]
    return tuple(c)


def _parts(visual: list[Piece], main_color, transform) -> tuple[Part, ...]:
    groups: dict[tuple[str, tuple], list[trimesh.Trimesh]] = {}
    for p in visual:
        groups.setdefault((p.name, _color(p.color, main_color)), []).append(p.mesh)
    used: dict[str, int] = {}
    parts = []
    for (name, color), meshes in groups.items():
        ident = re.sub(r"\W+", "_", name).strip("_") or "part"
        used[ident] = used.get(ident, 0) + 1
        if used[ident] > 1:
            ident = f"{ident}_{used[ident]}"
        mesh = meshes[0].copy() if len(meshes) == 1 else trimesh.util.concatenate(meshes)
        parts.append(Part(ident, _moved(mesh, transform), color))
    return tuple(parts)


def geometry(spec: Spec | None, dims, main_color) -> Geometry:
    """The geometry of a kind (or of a placeholder box when `spec` is None) at `dims`.

    Recipes keep some sizes absolute (a 4 cm leg, a 0.9 m door), which is what makes a large
    table look like a table; far from the typical proportions such a recipe may not fit (or not
    build at all), and then the typical build is stretched onto `dims` instead.
    """
    if spec is None:
        return assemble(placeholder_pieces(dims), dims, main_color)
    try:
        geo = assemble(pieces_for(spec, dims), dims, main_color)
        if _faithful(geo, dims):
            return geo
    except Exception:  # noqa: BLE001 - any recipe failure at an odd size falls back to the typical build
        pass
    return assemble(pieces_for(spec, spec.kind.dims), dims, main_color)


def _faithful(geo: Geometry, dims, tolerance=0.02) -> bool:
    """Whether the recipe's own tight box is within `tolerance` × the smallest side of `dims`."""
    w, d, h = dims
    lo, hi = np.array(geo.raw_bounds[0]), np.array(geo.raw_bounds[1])
    err = np.max(np.abs(np.r_[lo - (-w / 2, -d / 2, 0.0), hi - (w / 2, d / 2, h)]))
    return bool(err <= tolerance * min(dims) + 1e-9)


def placeholder_kind(noun: str, dims) -> Kind:
    return Kind(
        name=noun,
        dims=tuple(dims),
        category="placeholder",
        color=PLACEHOLDER_COLOR,
        size_source="placeholder: unknown noun",
    )
