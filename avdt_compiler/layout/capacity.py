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
times: a square has no typical size to keep, so a note says so, not a warning.
"""

from __future__ import annotations

import math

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


def grow_containers(resizer) -> None:
    """Scale every container whose contents need more room (see the module docstring)."""
    items = resizer.items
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
        if oid in done or not (kind.container or _covering(kind) or kind.ground) or resizer.fixed(item, True):
            continue
        done.add(oid)
        # the fullest instance of the object decides (each instance of "2 boxes" gets its own contents)
        scale = max(growth(model, contents.get(k, [])) for k in resizer.by_object[oid])
        if scale >= MIN_GROWTH and kind.ground:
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
