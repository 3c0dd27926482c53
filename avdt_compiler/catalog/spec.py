"""Stage catalog: the row type of the kind tables and the helper that writes one row (no heavy imports)."""

from __future__ import annotations

from dataclasses import dataclass

from .kind_types import Kind
from .words import MATERIALS, PALETTE

# Where typical sizes come from (cited per row; "typical" means a common retail size).
NEUFERT = "Neufert, Architects' Data (furniture and room dimensions)"
IKEA = "IKEA catalogue typical"
ISO5970 = "ISO 5970 / EN 1729 school furniture sizes"
MAKER = "manufacturer typical (product data sheets)"
ANTHRO = "anthropometric tables (Tilley, The Measure of Man and Woman; 50th percentile adult)"
GROWTH = "WHO child growth standards (median height)"
BREED = "breed standards typical (FCI / AKC)"
PRODUCE = "produce size grades typical (UNECE marketing standards)"
NURSERY = "young garden tree / nursery stock typical"
LANDSCAPE = (
    "landscape and paving typical (patios 3–6 m, courtyards 8–12 m, town squares 10–50 m, sidewalks "
    "1.5–2.5 m wide; kerbs 10–15 cm; a garden knoll 1–2 m high)"
)
VEHICLE = "manufacturer data typical (e.g. VW Golf, Ford Model A, MAN TGL)"
STREET = "street furniture typical (EN 40 lighting columns, DIN street furniture)"
HOUSE = "small detached house typical (Neufert)"
FIELD = "field guide typical (head-and-body and tail lengths; FishBase common length for fish)"
AIRCRAFT = (
    "type certificate data typical (Cessna 172: 11.0 m span, 8.28 m long, 2.72 m high; "
    "Robinson R44: 10.06 m rotor, 11.66 m long, 3.28 m high)"
)
RAIL = "locomotive data typical (Siemens Vectron: 19.0 m over buffers, 3.0 m wide, 4.25 m high)"
SHIP = "short-sea coaster typical (50–90 m long, 10–13 m beam)"

SUPER = 4.0  # a mound's outline (shapes_ground): a superellipse, a rounded square whose inscribed box is large


def plateau_share(top: float) -> float:
    """The share of a mound's footprint (each axis) that its level top covers: the box inscribed
    in the top's superellipse outline of relative radius `top` (Kind.plateau)."""
    return top * 0.5 ** (1.0 / SUPER)


@dataclass(frozen=True)
class Spec:
    """One catalog row: the kind, its mesh recipe with parameters, and its typical mass."""

    kind: Kind
    shape: str
    params: tuple[tuple[str, object], ...] = ()
    mass: float = 1.0  # kg at the typical dims; the density of the built mesh is derived from it


def k(
    name: str,
    dims: tuple[float, float, float],
    shape: str,
    src: str,
    syn: str = "",
    *,
    cat: str = "misc",
    mass: float,
    color: str | tuple[float, float, float] | None = None,
    material: str = "plastic",
    p: dict | None = None,
    **flags,
) -> Spec:
    """A row: `syn` is a comma-separated synonym list; `color` a PALETTE name; `flags` Kind fields."""
    mat = MATERIALS[material]
    rgb = PALETTE[color] if isinstance(color, str) else (color or mat.color)
    flags.setdefault("friction", mat.friction)
    if flags.get("surface") and flags.get("surface_height") is None:
        flags["surface_height"] = 1.0
    kind = Kind(
        name=name,
        dims=dims,
        synonyms=tuple(s.strip() for s in syn.split(",") if s.strip()),
        category=cat,
        material=material,
        color=rgb,
        density=mat.density,
        size_source=src,
        **flags,
    )
    return Spec(kind, shape, tuple(sorted((p or {}).items())), mass)
