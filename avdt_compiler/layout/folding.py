"""Stage layout: a textile that lies on something smaller than itself is folded to fit it.

"A blanket lies on the sofa", "a towel is on the stool": the catalog's blanket is 1.5 × 2 m, far
larger than a sofa's seat, and spread out it would hang in the air or fail to find a spot. Real
cloth is folded, so a kind marked `folds` (textiles, flat garments) that rests `on` a smaller top
is halved along its longer side, doubling its thickness, until it fits the top (at most
MAX_FOLDS times); a warning says so. A size the user gave as dimensions is never changed.
"""

from __future__ import annotations

MAX_FOLDS = 4  # a bath towel folded four times is a 18 × 35 cm stack: any stool takes that
MARGIN = 1.0  # of the top's width and depth the cloth may take (a blanket may cover the whole bed)


def folded(dims: tuple[float, float, float], top: tuple[float, float]) -> tuple[tuple[float, float, float], int]:
    """The dimensions of cloth `dims` folded until it fits `top` (width, depth; either way round),
    and how many folds that took (0: it fits as it is)."""
    w, d, h = dims
    folds = 0
    while not _fits(w, d, top) and folds < MAX_FOLDS:
        if w >= d:
            w /= 2
        else:
            d /= 2
        h *= 2
        folds += 1
    return (round(w, 4), round(d, 4), round(h, 4)), folds


def _fits(w: float, d: float, top: tuple[float, float]) -> bool:
    tw, td = top[0] * MARGIN, top[1] * MARGIN
    return (w <= tw and d <= td) or (w <= td and d <= tw)


def fold_textiles(items: dict, catalog, sink, rebuild) -> None:
    """Fold every foldable object to the smallest top one of its instances lies on; `rebuild(key,
    model)` swaps the model of the instance `key` and its object's other instances."""
    smallest: dict[str, tuple[str, tuple[float, float]]] = {}  # object id → (an instance key, top)
    for key, it in items.items():
        a = it.instance.attributes
        if not it.model.kind.folds or it.model.placeholder or it.model.how == "asset" \
                or a.dimensions is not None or a.model is not None:
            continue
        for e in it.edges:
            if e.relation == "on" and e.supporters and e.supporters[0] in items:
                top = tuple(items[e.supporters[0]].model.dims[:2])
                best = smallest.get(it.instance.object_id)
                if best is None or top[0] * top[1] < best[1][0] * best[1][1]:
                    smallest[it.instance.object_id] = (key, top)
    for key, top in smallest.values():
        inst, model = items[key].instance, items[key].model
        dims, folds = folded(model.dims, top)
        if not folds:
            continue
        grown = catalog.model_for(inst.noun, inst.attributes.model_copy(update={"dimensions": dims}), sink,
                                  inst.source)
        rebuild(key, grown)
        sink.warning(f"'{inst.noun}' folded {folds} {'time' if folds == 1 else 'times'} "
                     f"({_size(model.dims)} → {_size(dims)}) to lie on a {_size(top)} top",
                     inst.source, code="folded")


def _size(dims) -> str:
    return " × ".join(f"{v:.2f}" for v in dims) + " m"
