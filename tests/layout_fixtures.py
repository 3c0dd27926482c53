"""Test fixtures: hand-made layouts for the tests and `bench/settle.py`, independent of the catalog.

A table of box parts, a hollow bowl of several convex pieces, apples as spheres, a chair and a
hanging lamp — the objects of the issue's kitchen sentence — built from trimesh primitives in the
model-frame conventions of docs/architecture.md §2, plus a generator of large scenes for the benchmark.
"""

from __future__ import annotations

import math

import numpy as np

from avdt_compiler.catalog.kind_types import Kind, ObjectModel, Part
from avdt_compiler.ir import Attributes, Settings, Span
from avdt_compiler.layout.poses import Layout, Placed
from avdt_compiler.resolve.graph import Instance

KITCHEN = (
    "A lamp hangs above the table. On the table stands a bowl and in the bowl lie 3 apples. "
    "A chair is in front of the table."
)


def _box(extents, centre, rot_z: float = 0.0):
    import trimesh

    m = trimesh.creation.box(extents=extents)
    if rot_z:
        m.apply_transform(trimesh.transformations.rotation_matrix(rot_z, (0, 0, 1)))
    m.apply_translation(centre)
    return m


def _model(kind: Kind, parts, collision, mass: float, dims=None) -> ObjectModel:
    return ObjectModel(
        kind=kind,
        dims=dims or kind.dims,
        parts=tuple(parts),
        collision=tuple(collision),
        color=kind.color,
        material=kind.material,
        friction=kind.friction,
        mass=mass,
    )


def table_model(w: float = 1.2, d: float = 0.8, h: float = 0.75) -> ObjectModel:
    kind = Kind(
        "table", (w, d, h), category="furniture", surface=True, density=600.0, material="wood", color=(0.45, 0.25, 0.1)
    )
    top = _box((w, d, 0.04), (0, 0, h - 0.02))
    legs = [
        _box((0.05, 0.05, h - 0.04), (sx * (w / 2 - 0.05), sy * (d / 2 - 0.05), (h - 0.04) / 2))
        for sx in (-1, 1)
        for sy in (-1, 1)
    ]
    pieces = [top, *legs]
    return _model(
        kind,
        [Part("top", top, kind.color)] + [Part(f"leg{i}", l, (0.3, 0.17, 0.07)) for i, l in enumerate(legs)],
        pieces,
        mass=18.0,
    )


def bowl_model(r: float = 0.11, h: float = 0.07, wall: float = 0.008, n: int = 16) -> ObjectModel:
    """A hollow bowl: a bottom disc and a ring of thin wall slabs (several convex pieces)."""
    import trimesh

    kind = Kind(
        "bowl",
        (2 * r, 2 * r, h),
        category="tableware",
        container=True,
        inner_floor=wall / h,
        material="ceramic",
        color=(0.8, 0.8, 0.75),
        friction=0.7,
    )
    bottom = trimesh.creation.cylinder(radius=r, height=wall, sections=32)
    bottom.apply_translation((0, 0, wall / 2))
    slab = 2 * r * math.tan(math.pi / n) * 1.02
    walls = []
    for i in range(n):
        a = 2 * math.pi * i / n
        walls.append(
            _box(
                (wall, slab, h - wall),
                ((r - wall / 2) * math.cos(a), (r - wall / 2) * math.sin(a), wall + (h - wall) / 2),
                rot_z=a,
            )
        )
    pieces = [bottom, *walls]
    visual = trimesh.util.concatenate(pieces)
    return _model(kind, [Part("body", visual, kind.color)], pieces, mass=0.4)


def apple_model(r: float = 0.04, color=(0.6, 0.03, 0.02)) -> ObjectModel:
    import trimesh

    kind = Kind(
        "apple",
        (2 * r, 2 * r, 2 * r),
        category="food",
        rolls=True,
        density=800.0,
        material="organic",
        color=color,
        friction=0.6,
    )
    sphere = trimesh.creation.icosphere(subdivisions=2, radius=r)
    sphere.apply_translation((0, 0, r))
    return _model(kind, [Part("body", sphere, color)], [sphere], mass=0.15)


def chair_model() -> ObjectModel:
    kind = Kind(
        "chair",
        (0.45, 0.5, 0.9),
        category="furniture",
        surface=True,
        surface_height=0.5,
        material="wood",
        color=(0.35, 0.2, 0.1),
    )
    seat = _box((0.45, 0.45, 0.04), (0, 0.025, 0.43))
    back = _box((0.45, 0.04, 0.45), (0, 0.23, 0.675))
    legs = [_box((0.04, 0.04, 0.41), (sx * 0.2, 0.025 + sy * 0.2, 0.205)) for sx in (-1, 1) for sy in (-1, 1)]
    pieces = [seat, back, *legs]
    return _model(kind, [Part(f"p{i}", p, kind.color) for i, p in enumerate(pieces)], pieces, mass=5.0)


def lamp_model() -> ObjectModel:
    """A hanging lamp: a shade and a bulb; static when it hangs above something."""
    import trimesh

    kind = Kind("lamp", (0.35, 0.35, 0.3), category="lighting", hangs=True, material="metal", color=(0.8, 0.1, 0.1))
    shade = trimesh.creation.cone(radius=0.175, height=0.25, sections=24)
    shade.apply_translation((0, 0, 0.05))
    bulb = trimesh.creation.icosphere(subdivisions=1, radius=0.05)
    bulb.apply_translation((0, 0, 0.05))
    return _model(
        kind, [Part("shade", shade, kind.color), Part("bulb", bulb, (1.0, 0.95, 0.7))], [shade.convex_hull], mass=1.5
    )


def crate_model(size: float = 0.4) -> ObjectModel:
    kind = Kind("box", (size, size, size), category="misc", material="cardboard", color=(0.7, 0.55, 0.3))
    box = _box((size, size, size), (0, 0, size / 2))
    return _model(kind, [Part("body", box, kind.color)], [box], mass=2.0)


def instance(object_id: str, n: int = 1, text: str = "", word: str | None = None, noun: str | None = None) -> Instance:
    """An instance whose source span is the first occurrence of `word` (default: the noun) in `text`."""
    noun = noun or object_id
    word = word or noun
    start = text.find(word) if text else -1
    span = Span(start=start, end=start + len(word)) if start >= 0 else None
    return Instance(
        key=f"{object_id}#{n}",
        object_id=object_id,
        noun=noun,
        instance=n,
        attributes=Attributes(),
        source=span,
        sentence=None,
    )


def place(
    inst: Instance, model: ObjectModel, x: float, y: float, z: float, yaw: float = 0.0, static: bool = False
) -> Placed:
    half = math.radians(yaw) / 2
    return Placed(inst, model, (x, y, z), (math.cos(half), 0.0, 0.0, math.sin(half)), static)


def kitchen_layout(gap: float = 0.0, apples_at=None) -> Layout:
    """The issue's kitchen: lamp above the table, bowl on it, 3 apples in the bowl, chair in front.
    `gap` lifts the bowl and the apples above their supports (settling must bring them down)."""
    t = KITCHEN
    table, bowl, apple, chair, lamp = table_model(), bowl_model(), apple_model(), chair_model(), lamp_model()
    top = 0.75
    floor = top + bowl.kind.inner_floor * bowl.dims[2] + gap
    apples_at = apples_at or [(0.0, -0.045, floor), (0.05, 0.035, floor), (-0.05, 0.035, floor)]
    placed = [
        place(instance("lamp", 1, t), lamp, 0.0, 0.0, 1.7, static=True),
        place(instance("table", 1, t), table, 0.0, 0.0, 0.0),
        place(instance("bowl", 1, t), bowl, 0.0, 0.0, top + gap),
        *[
            place(instance("apple", i + 1, t, word="apples"), apple, x, y, z + gap * i, yaw=40.0 * i)
            for i, (x, y, z) in enumerate(apples_at)
        ],
        place(instance("chair", 1, t), chair, 0.0, -0.75, 0.0, yaw=0.0),
    ]
    return Layout(placed=placed, settings=Settings(name="kitchen"), seed=0, ground=(6.0, 6.0))


def generated_layout(n: int, seed: int = 0, gap: float = 0.0) -> Layout:
    """`n` objects for the benchmark: tables with a bowl of 3 apples, and crates on the ground, on
    a grid with room between them; `gap` lays bowls, apples and crates out that far above their
    supports, so settling has falls to resolve."""
    rng = np.random.default_rng(seed)
    table, bowl, apple, crate = table_model(), bowl_model(), apple_model(), crate_model()
    placed: list[Placed] = []
    cols = max(1, int(math.ceil(math.sqrt(n / 4.0))))
    cell, i = 1.8, 0
    floor = 0.75 + bowl.kind.inner_floor * bowl.dims[2]
    while len(placed) < n:
        cx, cy = (i % cols) * cell, (i // cols) * cell
        if len(placed) + 5 <= n and i % 3 != 2:
            placed.append(place(instance("table", i + 1), table, cx, cy, 0.0, yaw=float(rng.uniform(-20, 20))))
            placed.append(place(instance("bowl", i + 1), bowl, cx, cy, 0.75 + gap))
            for k, (dx, dy) in enumerate([(0.0, -0.045), (0.05, 0.035), (-0.05, 0.035)]):
                placed.append(place(instance("apple", 3 * i + k + 1), apple, cx + dx, cy + dy, floor + 2 * gap))
        else:
            placed.append(place(instance("box", i + 1), crate, cx, cy, gap, yaw=float(rng.uniform(0, 90))))
        i += 1
    span = cols * cell + 2.0
    return Layout(placed=placed, settings=Settings(name=f"generated_{n}"), seed=seed, ground=(2 * span, 2 * span))
