"""Relations `parallel_to` and `perpendicular_to` (stage: relation library): the dependent's long axis runs along, or across, the supporter's (docs/architecture.md §14).

"The bench is parallel to the table", "a train parallel to the platform", "the rug lies at right
angles to the sofa". What lines up is the long horizontal side of each (a bench's length, a car's
length, a wall's run); a square thing lines up its width, the side across its front. The dependent
stands on a free side of the supporter, at its level, as `beside` places it, turned so that the
axes agree within 15° (parallel) or cross within 15° of a right angle (perpendicular); of the two
turns that do, the one that faces the supporter. The turn is explicit (docs/architecture.md §14's frame
rule). At a wall it stands on the floor by the wall, its long side along it or its end to it.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from avdt_compiler.relations import RelationSpec

if TYPE_CHECKING:  # hints only: a relation module imports nothing heavy at load time
    import random
    from collections.abc import Iterator, Sequence

    from avdt_compiler.layout.boxes import Box
    from avdt_compiler.layout.context import Candidate, Item
    from avdt_compiler.relations import PlacementContext
    from avdt_compiler.resolve.graph import Edge

PARALLEL_PHRASES = ("parallel to", "parallel with", "in parallel with", "running parallel to", "runs parallel to")
PERPENDICULAR_PHRASES = (
    "perpendicular to",
    "at right angles to",
    "at a right angle to",
    "at 90 degrees to",
    "crosswise to",
    "running perpendicular to",
    "runs perpendicular to",
)
TOLERANCE = 15.0  # degrees between the axes (parallel) or off a right angle (perpendicular)
TRIES = 12  # per side and level


def _long_turn(size) -> float:
    """The turn of a model's long side from its X axis: 0 when it is wider than deep (a bench, a
    sofa; a square thing too), 90 when deeper than wide (a car, a bed)."""
    return 0.0 if size[0] >= size[1] / 1.15 else 90.0


def _yaw(ctx, item, key: str, centre_xy, cross: float) -> float:
    """The yaw that turns the item's long side `cross` degrees off the supporter's (0 or 90), of
    the two that do, the one whose front is turned more to the supporter's centre."""
    sup = ctx.body(key)
    axis = ctx.yaw(key) + _long_turn(sup.geom.size) + cross  # the supporter's long side, turned
    base = axis - _long_turn(item.geom.size)
    c = sup.box.c
    to = (c[0] - centre_xy[0], c[1] - centre_xy[1])

    def facing(yaw: float) -> float:  # the front after a yaw θ is (sin θ, −cos θ)
        t = math.radians(yaw)
        return math.sin(t) * to[0] - math.cos(t) * to[1]

    return max((base % 360.0, (base + 180.0) % 360.0), key=facing)


def _spec(name: str, phrases: tuple[str, ...], cross: float, wall: str, doc: str) -> RelationSpec:
    def place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterator[Candidate]:
        """On a free side at the supporter's level (the level below next), already turned."""
        from avdt_compiler.layout.placing import side_spots, sides_in_order

        key = edge.supporters[0]
        sbox = ctx.body(key).box
        for level in ctx.levels(key, item):
            for axis, sign in sides_in_order(ctx, item, key, rng):
                spot = list(sbox.c[:2])
                spot[axis] = sbox.lo[axis] - 1.0 if sign < 0 else sbox.hi[axis] + 1.0
                yaw = _yaw(ctx, item, key, spot, cross)
                yield from side_spots(ctx, item, key, axis, sign, rng, level, tries=TRIES, yaw=yaw)

    def holds(d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
        """Not inside the supporter in plan, the two axes parallel (or crossed) within 15°."""
        from avdt_compiler.layout.predicates import axes_angle, main_axis, outside_xy

        s = sups[0]
        if not outside_xy(d, s, tol):
            return False
        a, b = main_axis(d), main_axis(s)
        if a is None or b is None:
            return True  # a round thing lines up either way
        return abs(axes_angle(a, b) - cross) <= TOLERANCE

    def orient(ctx, item, edge, centre_xy) -> float:
        """The turn that lines the long sides up (for a spot another relation proposed)."""
        return _yaw(ctx, item, edge.supporters[0], centre_xy, cross)

    return RelationSpec(
        name=name,
        phrases=phrases,
        arity=1,
        orients=True,  # it turns its dependent: an explicit orientation (docs/architecture.md §14 frame rule)
        doc=doc,
        place=place,
        holds=holds,
        orient=orient,
        wall_reading=wall,
        module=__name__,
    )


PARALLEL_TO = _spec(
    "parallel_to",
    PARALLEL_PHRASES,
    0.0,
    "along",
    "the dependent's long side runs along the supporter's (within 15°), on a free side of it at its level.",
)
PERPENDICULAR_TO = _spec(
    "perpendicular_to",
    PERPENDICULAR_PHRASES,
    90.0,
    "end",
    "the dependent's long side crosses the supporter's at a right angle (within 15°), on a free side of it at its level.",
)
