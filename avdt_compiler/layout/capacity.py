"""Stage layout: a container or a rug the text fills beyond its typical size grows to hold it all.

"A box of toys … a teddy bear sits in the box" asks for a box that holds three toys and a bear;
the catalog's typical cardboard box (0.4 × 0.3 m) does not, and the layout would have to put
them beside it with "no free spot" warnings. A container whose size the text leaves open (no
size word, no dimensions, no asset or explicit model) is therefore scaled up, uniformly and at
most MAX_GROWTH times (when it needs MIN_GROWTH or more), until the floor area its contents need fits and its opening takes the
widest of them; a warning says so. A size the user gave is never changed. A floor covering (a rug, a
carpet: a flat kind with a surface) grows the same way for what stands `on` it ("two armchairs
stand on the rug"), one layer deep, its whole footprint usable. A ground (a hill, a terrace, a
meadow) grows in plan only, for what stands on or in it, on its level top, up to GROUND_GROWTH
times: a square has no typical size to keep, so a note says so, not a warning. A rug or a ground
that carries a holder and the ring round it ("a table with six chairs on the rug", layout.rings)
grows in plan until the ring fits on it, within the same limits; an enlarging size word ("a big
rug") does not stop that, a shrinking one does.
"""

from __future__ import annotations

import math

from ..catalog.words import size_factors
from ..ir import DEFAULT_DISTANCE
from .rings import ring_needs

MAX_GROWTH = 2.0  # a fruit bowl may become a big bowl, not a bathtub
MIN_GROWTH = 1.15  # below this the layout's own packing copes (and the model keeps its typical size)
PACKING = 0.6  # share of a floor that loose things of mixed shapes cover in practice
FLOOR = 0.8  # inner floor over the bounding footprint: walls, and round containers (π/4)
OPENING = 0.85  # inner width over the outer one
MAX_LAYERS = 3  # contents may pile up in a deep container (the layout stacks them), this high
GROUND_GROWTH = 4.0  # a terrace for a party, a square for a market: grounds vary widely in size


def growth(container, contents) -> float:
    """The uniform scale (≥ 1) at which `container` (an ObjectModel) holds `contents` (models);
    a flat container (a rug) carries them side by side on its whole footprint."""
    w, d, h = container.dims
    if not contents or w <= 0 or d <= 0:
        return 1.0
    if container.kind.ground:
        return _ground_growth(container, contents)
    flat = container.kind.flat
    floor, opening = (1.0, 1.0) if flat else (FLOOR, OPENING)
    depth = 0.0 if flat else h * (1.0 - container.kind.inner_floor)
    resting = [_resting(model) for model in contents]
    area = sum(base for base, _, _ in resting)
    widest = max(narrow for _, _, narrow in resting)
    tallest = max(height for _, height, _ in resting)
    layers = max(1, min(MAX_LAYERS, int(depth // tallest))) if tallest > 0 else 1
    need = area / PACKING / layers
    scale = math.sqrt(need / (floor * w * d)) if need > floor * w * d else 1.0
    scale = max(scale, widest / (opening * min(w, d)))
    return min(MAX_GROWTH, max(1.0, scale))


def _ground_growth(ground, contents) -> float:
    """The scale in plan at which a ground's level top (Kind.plateau of its footprint) carries
    `contents` side by side, standing upright."""
    w, d, _ = ground.dims
    share = ground.kind.plateau or 1.0
    top = share * share * w * d
    area = sum(m.dims[0] * m.dims[1] for m in contents)
    widest = max(max(m.dims[0], m.dims[1]) for m in contents)
    scale = math.sqrt(area / PACKING / top) if area / PACKING > top else 1.0
    scale = max(scale, widest / (share * min(w, d)))
    return min(GROUND_GROWTH, max(1.0, scale))


def _resting(model) -> tuple[float, float, float]:
    """(floor area, height, narrower floor side) of a model as it lies in a container: upright
    kinds on their base, loose things on their largest face; a slender plant stands on its stem
    (flowers in a vase: the blooms spread above the rim), so it needs no floor."""
    w0, d0, h0 = model.dims
    if model.kind.category == "plant" and h0 > 2 * max(w0, d0):
        return 0.0, float(h0), 0.0
    w, d, h = model.dims if model.kind.keeps_upright else sorted(model.dims, reverse=True)
    return w * d, h, min(w, d)


def ring_growth(support, reach: float) -> float:
    """The scale in plan at which the region `support` (an ObjectModel: a rug, a ground's level
    top) holds a ring reaching `reach` from its centre (layout.rings), within the kind's limit."""
    w, d, _ = support.dims
    share = (support.kind.plateau or 1.0) if support.kind.ground else 1.0
    if w <= 0 or d <= 0:
        return 1.0
    scale = 2 * reach / (share * min(w, d))
    return min(GROUND_GROWTH if support.kind.ground else MAX_GROWTH, max(1.0, scale))


def grow_containers(resizer, c_d: float = DEFAULT_DISTANCE) -> None:
    """Scale every container whose contents need more room (see the module docstring), and every
    rug or ground whose ring of things around a holder on it needs more (layout.rings)."""
    items = resizer.items
    rings: dict[str, tuple[float, str]] = {}  # support → (reach, holder noun) of its widest ring
    for holder, (support, reach) in ring_needs(items, resizer.registry, c_d).items():
        rings[support] = max(rings.get(support, (0.0, "")), (reach, items[holder].instance.noun))
    contents: dict[str, list] = {}
    for it in items.values():
        for e in it.edges:
            host = items.get(e.supporters[0]) if e.supporters else None
            spec = resizer.registry.get(e.relation) if resizer.registry is not None else None
            if host is not None and spec is not None and spec.support in _carried(host.model.kind):
                contents.setdefault(e.supporters[0], []).append(it.model)
    done: set[str] = set()
    for key in contents:
        item = items[key]
        oid, model = item.instance.object_id, item.model
        kind = model.kind
        spread = kind.ground or _covering(kind)  # a ring may stand on it
        if oid in done or not (kind.container or spread) or resizer.fixed(item, True):
            if oid not in done and spread and not resizer.fixed(item) and _enlarged(item):
                done.add(oid)  # "a big rug": a ring on it may still make it bigger
                _grow_for_ring(resizer, key, _ring_of(rings, resizer, oid))
            continue
        done.add(oid)
        # the fullest instance of the object decides (each instance of "2 boxes" gets its own contents)
        scale = max(growth(model, contents.get(k, [])) for k in resizer.by_object[oid])
        ring = _ring_of(rings, resizer, oid) if spread else None
        ring_scale = ring_growth(model, ring[0]) if ring is not None else 1.0
        if ring_scale > 1.0 and (ring_scale >= scale or scale < MIN_GROWTH):
            _grow_for_ring(resizer, key, ring)
        elif scale >= MIN_GROWTH and kind.ground:
            w, d, h = model.dims
            resizer.resize(
                key,
                (round(w * scale, 4), round(d * scale, 4), h),
                f"made {scale:.2f}× its typical width and depth to carry what the text puts on it",
                "ground-grown",
                note=True,
            )
        elif scale >= MIN_GROWTH:
            resizer.resize(
                key,
                tuple(round(v * scale, 4) for v in model.dims),
                f"made {scale:.2f}× its typical size to hold what the text puts in it",
                "container-grown",
            )


def _carried(kind) -> tuple[str, ...]:
    """The support kinds (RelationSpec.support) of what a host carries: on and in a ground, on a
    floor covering, in a container."""
    if kind.ground:
        return ("top", "inside")
    return ("top",) if _covering(kind) else ("inside",)


def _covering(kind) -> bool:
    """A floor covering: flat, and things stand on it (a rug, a carpet, a mat; not a blanket)."""
    return kind.flat and kind.surface


def _grow_for_ring(resizer, key: str, ring) -> None:
    """`key`'s object scaled (in plan for a ground) until `ring` = (reach, holder noun) fits on it."""
    if ring is None:
        return
    model = resizer.items[key].model
    scale = ring_growth(model, ring[0])
    if scale <= 1.0:
        return
    w, d, h = model.dims  # in plan only: a rug as thin as before
    code = "ground-grown" if model.kind.ground else "container-grown"
    resizer.resize(
        key,
        (round(w * scale, 4), round(d * scale, 4), h),
        f"made {scale:.2f}× its width and depth to carry what the text puts around the '{ring[1]}' on it",
        code,
        note=model.kind.ground,
    )


def _ring_of(rings, resizer, oid: str):
    """The widest ring (reach, holder noun) on any instance of the object, or None."""
    got = [rings[k] for k in resizer.by_object[oid] if k in rings]
    return max(got) if got else None


def _enlarged(item) -> bool:
    """A size word that makes it no smaller in plan ("a big rug", not "a small rug")."""
    size = item.instance.attributes.size
    factors = size_factors(size) if size else None
    return factors is not None and min(factors[:2]) >= 1.0
