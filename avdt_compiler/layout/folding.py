"""Stage layout: a textile that lies on something smaller than itself is folded to fit it.

"A blanket lies on the sofa", "a towel is on the stool": the catalog's blanket is 1.5 × 2 m, far
larger than a sofa's seat, and spread out it would hang in the air or fail to find a spot. Real
cloth is folded, so a kind marked `folds` (textiles, flat garments) that rests `on` a smaller top
is halved along its longer side, doubling its thickness, until it fits the top (at most
MAX_FOLDS times); a warning says so. A size the user gave as dimensions is never changed.
"""

from __future__ import annotations

from .resize import size_text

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


def fold_textiles(resizer) -> None:
    """Fold every foldable object to the smallest top one of its instances lies on."""
    items = resizer.items
    smallest: dict[str, tuple[str, tuple[float, float]]] = {}  # object id → (an instance key, top)
    for key, it in items.items():
        if not it.model.kind.folds or resizer.fixed(it):
            continue
        for e in it.edges:
            spec = resizer.registry.get(e.relation) if resizer.registry is not None else None
            if spec is not None and spec.support == "top" and e.supporters and e.supporters[0] in items:
                top = tuple(items[e.supporters[0]].model.dims[:2])
                best = smallest.get(it.instance.object_id)
                if best is None or top[0] * top[1] < best[1][0] * best[1][1]:
                    smallest[it.instance.object_id] = (key, top)
    for key, top in smallest.values():
        dims, folds = folded(items[key].model.dims, top)
        if folds:
            resizer.resize(
                key,
                dims,
                f"folded {folds} {'time' if folds == 1 else 'times'} to lie on a {size_text(top)} top",
                "folded",
            )


FULLNESS = 1.5  # the cloth n panels share at a window: its width this many times over


def fit_panels(resizer) -> None:
    """Panels hanging on a window or a door (curtains) share its width: n panels wider together
    than FULLNESS × the opening's width are narrowed to that share, so that each hangs at it
    (three 1.45 m curtains on a 1.2 m window are 0.6 m panels), with a note."""
    from .room import is_opening
    from .room_rules import mounts

    items = resizer.items
    done: set[str] = set()
    for key, it in items.items():
        oid = it.instance.object_id
        kind = it.model.kind
        if oid in done or not kind.hangs or mounts(it) != "wall" or resizer.fixed(it, size_word_too=True):
            continue
        for e in it.edges:
            spec = resizer.registry.get(e.relation) if resizer.registry is not None else None
            host = items.get(e.supporters[0]) if e.supporters else None
            if spec is None or spec.support != "top" or host is None or not is_opening(host.model.kind):
                continue
            n = len(resizer.by_object[oid])
            w, d, h = it.model.dims
            share = FULLNESS * float(host.model.dims[0]) / n
            if n > 1 and n * w > FULLNESS * float(host.model.dims[0]):
                done.add(oid)
                resizer.resize(
                    key, (round(share, 4), d, h), f"narrowed to share a {host.instance.noun}", "fitted", True
                )
            break
