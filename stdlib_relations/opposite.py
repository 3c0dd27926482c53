"""Relation `opposite` (stage: relation library): the dependent stands across from the supporter and
faces it, at least 0.3 m away (docs/architecture.md §14: "the desk is opposite the door")."""

from __future__ import annotations

from typing import TYPE_CHECKING

from avdt_compiler.relations import RelationSpec

if TYPE_CHECKING:  # hints only: a relation module imports nothing heavy at load time
    import random
    from collections.abc import Iterator, Sequence

    from avdt_compiler.layout.boxes import Box
    from avdt_compiler.layout.context import Candidate, Item
    from avdt_compiler.relations import PlacementContext
    from avdt_compiler.resolve.graph import Edge

PHRASES = (
    "opposite",
    "opposite of",
    "opposite to",
    "across from",
    "straight across from",
    "face to face with",
    "across the room from",
)
MIN_GAP = 0.3  # metres between the two boxes, at least (docs/architecture.md §14)
FACES = 25.0  # degrees: its front points at the supporter's centre within this (the checker's facing cone)
TRIES = 16  # per side and level


def place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterator[Candidate]:
    """Across from the supporter, turned to face its centre: before its own front when its
    orientation is explicit (a window, a bed against a wall), else on the viewer's side first,
    then the others; a natural distance away (a sofa a couple of metres from what it faces)."""
    from avdt_compiler.layout.boxes import front_of
    from avdt_compiler.layout.predicates import snapped_side
    from avdt_compiler.layout.rotation import facing_yaw

    key = edge.supporters[0]
    sup = ctx.body(key)
    sides = [(1, -1), (0, -1), (0, 1), (1, 1)]
    if sup.item.oriented:
        own = snapped_side((1, -1), front_of(sup.rot))
        sides = [own] + [s for s in sides if s != own]
    sbox, centre = sup.box, sup.centre[:2]
    for level in ctx.levels(key, item):
        for axis, sign in sides:
            other = 1 - axis
            for i in range(TRIES):
                dep, dim = max(item.geom.size[0], item.geom.size[1]), max(sbox.size(0), sbox.size(1))
                gap = MIN_GAP + 0.05 + max(0.6, ctx.distance(dep, dim)) * (1.0 + rng.uniform(0.0, 1.5) * (i > 0))
                q = ctx.orient(item, 0.0)
                lo, hi = ctx.extents(item, q)
                c = [0.0, 0.0]
                along = 0.0 if i == 0 else rng.uniform(-0.2, 0.2) * sbox.size(other)
                c[other] = sbox.c[other] + along
                half = float(hi[axis] - lo[axis]) / 2
                c[axis] = (sbox.lo[axis] - gap - half) if sign < 0 else (sbox.hi[axis] + gap + half)
                # turned to face the centre, a little untidy but well inside the facing cone
                q = ctx.orient(item, facing_yaw(c, centre) + ctx.jitter(rng) / 3)
                yield ctx.pose(item, q, c[0], c[1], level.z, level, stack=True)


def holds(d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
    """At least 0.3 m from the supporter, box to box, its front within 25° of the supporter's centre."""
    from avdt_compiler.layout.predicates import angle_between

    s = sups[0]
    if d.gap_xy(s) < MIN_GAP - tol:
        return False
    return d.front is None or angle_between(d.front, d.c, s.c) <= FACES


RELATION = RelationSpec(
    name="opposite",
    phrases=PHRASES,
    arity=1,
    orients=True,  # it turns the dependent to face the supporter: its own frame is explicit (docs/architecture.md §14)
    doc="the dependent stands across from the supporter, at least 0.3 m away, and faces it.",
    place=place,
    holds=holds,
    wall_reading="across",  # facing the wall from across the room (docs/architecture.md §13)
    module=__name__,
)
