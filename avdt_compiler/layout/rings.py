"""Stage layout: a ring that stands on its holder's own support — "a round table with six chairs
on the rug", "a barn with three horses on the hill": the table is on the rug and the chairs stand
around it on the same rug. The circle is as wide as `placing.circle` will make it; the holder
goes where that circle fits on the support (its centre first), and a support that may grow (a
rug, a ground) grows until it does (layout.capacity)."""

from __future__ import annotations

import math

MARGIN = 1.05  # the members' jitter and the circle's own retries need a little more than the plan


def ring_radius(sx: float, sy: float, half: float, dim: float, n: int, c_d: float) -> float:
    """The radius `placing.circle` plans first for `n` members around a box of plan size sx × sy:
    clear of the box at any angle (members of half diagonal `half`, largest footprint `dim`), plus
    the distance heuristic, and room for all of them on the circle."""
    r = math.hypot(sx, sy) / 2 + half + 0.05
    r += max(0.0, (dim - max(sx, sy)) / max(c_d, 1e-6))
    return max(r, n * (dim + 0.05) / (2 * math.pi))


def ring_needs(items, registry, c_d: float) -> dict[str, tuple[str, float]]:
    """holder key → (support key, reach): the holder stands on the support by a support relation,
    two or more of its grouping dependents (around) stand on the same support, and the ring they
    form reaches `reach` from the holder's centre (its radius plus a member's half diagonal)."""
    if registry is None:
        return {}
    groups: dict[tuple, list[str]] = {}
    for it in items.values():
        for e in it.edges:
            spec = registry.get(e.relation)
            if spec is not None and spec.groups and len(e.supporters) == 1 and e.supporters[0] in items:
                groups.setdefault((e.relation, e.supporters[0]), []).append(it.key)
    out: dict[str, tuple[str, float]] = {}
    for (_, holder), members in groups.items():
        support = _stands_on(items[holder], items, registry)
        if support is None:
            continue
        on_it = [m for m in members if support in _supports(items[m], items, registry)]
        if len(on_it) < 2 or len(on_it) < len(members):
            continue
        geoms = [items[m].geom for m in members]
        half = max(float(math.hypot(*g.size[:2])) / 2 for g in geoms)
        dim = max(g.footprint() for g in geoms)
        sx, sy = (float(v) for v in items[holder].geom.size[:2])
        reach = MARGIN * (ring_radius(sx, sy, half, dim, len(members), c_d) + half)
        if reach > out.get(holder, ("", 0.0))[1]:
            out[holder] = (support, reach)
    return out


def _supports(item, items, registry) -> list[str]:
    """What `item` stands on by its relations: a top, or a ground it is in ("in the courtyard")."""
    out = []
    for e in item.edges:
        spec = registry.get(e.relation)
        if spec is None or len(e.supporters) != 1 or e.supporters[0] not in items:
            continue
        if spec.support == "top" or (spec.support == "inside" and items[e.supporters[0]].kind.ground):
            out.append(e.supporters[0])
    return out


def _stands_on(item, items, registry) -> str | None:
    got = _supports(item, items, registry)
    return got[0] if got else None


def fits_in(sup, centre_local, reach: float) -> bool:
    """Does a ring of `reach` round `centre_local` (the support's host frame) lie on its region?"""
    return bool(
        centre_local[0] - reach >= sup.lo2[0]
        and centre_local[0] + reach <= sup.hi2[0]
        and centre_local[1] - reach >= sup.lo2[1]
        and centre_local[1] + reach <= sup.hi2[1]
    )
