"""Relation `between` (stage: relation library): the dependent stands on the segment between two supporters."""

from __future__ import annotations

from typing import TYPE_CHECKING

from avdt_compiler.relations import RelationSpec

if TYPE_CHECKING:  # hints only: a relation module imports nothing heavy at load time
    import random
    from collections.abc import Iterator, Sequence

    import numpy as np

    from avdt_compiler.layout.boxes import Box
    from avdt_compiler.layout.context import Body, Candidate, Item
    from avdt_compiler.relations import PlacementContext
    from avdt_compiler.resolve.graph import Edge

PHRASES = (
    "between",
    "in between",
    "among",
    "amongst",
    "amid",
    "amidst",
)


def place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterator[Candidate]:
    """On the segment between the two supporters' centres, in the middle of the free gap
    between their boxes, facing the viewer's side of the segment."""
    import math

    from avdt_compiler.layout.rotation import facing_yaw

    a, b = (ctx.body(k) for k in edge.supporters)
    ca, cb = a.centre[:2], b.centre[:2]
    d = cb - ca
    length = float(math.hypot(*d))
    if length < 1e-6:
        return
    t_mid = min(0.8, max(0.2, (_exit(a, ca, d) + 1.0 - _exit(b, cb, -d)) / 2))
    normal = (-d[1] / length, d[0] / length)
    if normal[1] > 0:  # face the viewer (−Y) side
        normal = (-normal[0], -normal[1])
    levels = [lv for lv in ctx.levels(a.key, item) if lv.host is None or lv.host in _hosts(ctx, b.key)]
    for level in levels:
        for i in range(40):
            t = t_mid if i == 0 else min(0.82, max(0.18, t_mid + rng.uniform(-0.15, 0.15)))
            # Near the segment first; later anywhere the predicate allows (half its length off it).
            reach = min(0.1 * length, 0.3) if i < 15 else 0.45 * length
            off = 0.0 if i == 0 else rng.uniform(-1.0, 1.0) * reach
            x = ca[0] + t * d[0] + off * normal[0]
            y = ca[1] + t * d[1] + off * normal[1]
            q = ctx.orient(item, facing_yaw((0.0, 0.0), normal) + ctx.jitter(rng))
            yield ctx.pose(item, q, x, y, level.z, level, stack=True)


def _exit(body: Body, c: np.ndarray, d: np.ndarray) -> float:
    """Segment parameter where the ray c + t·d leaves the body's box on XY."""
    ts = [(body.hi[i] - c[i]) / d[i] if d[i] > 0 else (body.lo[i] - c[i]) / d[i] for i in (0, 1) if abs(d[i]) > 1e-12]
    return float(min(ts)) if ts else 0.0


def _hosts(ctx: PlacementContext, key: str) -> set[str | None]:
    return {lv.host for lv in ctx.levels(key, ctx.item(key))}


def holds(d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
    """Centre projects onto the middle 70 % of the segment, within half its length (+10 cm)."""
    from avdt_compiler.layout.predicates import between

    return between(d, sups[0], sups[1])


RELATION = RelationSpec(
    name="between",
    phrases=PHRASES,
    arity=2,
    doc="the dependent stands on the segment between two supporters.",
    place=place,
    holds=holds,
    module=__name__,
)
