"""Relation `in` (stage: relation library): the dependent lies inside the supporter, on its inner bottom."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from avdt_compiler.relations import RelationSpec

if TYPE_CHECKING:  # hints only: a relation module imports nothing heavy at load time
    import random
    from collections.abc import Iterator, Sequence

    from avdt_compiler.layout.boxes import Box
    from avdt_compiler.layout.context import Candidate, Item
    from avdt_compiler.layout.rotation import Quat
    from avdt_compiler.layout.support import Support
    from avdt_compiler.relations import PlacementContext
    from avdt_compiler.resolve.graph import Edge

PHRASES = (
    "in",
    "inside",
    "inside of",
    "within",
    "into",
    "in the middle of",
    "in the back of",  # "sitting in the back of a truck": in it (of a room: its region, `coordination`)
    "in the inside of",
    "in the center of",
    "in the centre of",
    "enclosed by",
    "enclosed in",
    "contained in",
)


def place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterator[Candidate]:
    """Random spots on the container's inner floor, in a random 3D rotation (smaller tilts when
    that does not fit, upright for the packed lattice), then raised against a sloped wall, then
    settling onto earlier contents."""
    from itertools import islice

    from avdt_compiler.layout.placing import lowest_fit, resting
    from avdt_compiler.layout.rotation import multiply, random_quat, yaw_quat

    key = edge.supporters[0]
    host = ctx.body(key).kind
    if host.ground or (host.flat and host.surface and not host.container):
        # "in the meadow", "in the courtyard": a ground has no inside; what is in it stands upright
        # on its top, below the rim of its kerb or its grass (docs/architecture.md §5, §7)
        yield from _on_top(ctx, item, key, rng, len(ctx.group(edge)))
        return
    base = yaw_quat(ctx.yaw(key))
    tries = [0]

    def rotate(r):
        if item.instance.yaw is not None or r is None or item.kind.keeps_upright:
            return ctx.orient(item, ctx.yaw(key))
        tries[0] += 1
        tilt = 180.0 if tries[0] <= 12 else 30.0 if tries[0] <= 28 else 0.0
        return multiply(base, random_quat(r, tilt))

    cavity, crowd = ctx.cavity(key), len(ctx.group(edge))
    standing = _standing(item, cavity)
    if standing is not None or (item.slender and crowd > 1):
        yield from _bouquet(ctx, item, cavity, rng, base, standing or (1.0, 0.0, 0.0, 0.0), tries=48)
        if cavity.bounded and item.slender:
            # No fallback onto the floor's edges: a flower stood there has its foot outside the
            # vase's opening; the search's second round lets the bouquet share the vase instead.
            return
    # The floor first; then up a sloped wall (an orange in a bowl rests against its side), then on
    # top of what lies there already — always with its centre below the rim.
    yield from resting(ctx, item, cavity, rng, rotate, crowd=crowd, cursor="floor")
    top = cavity.rim - 0.5 * float(item.geom.size[2]) if cavity.rim is not None else cavity.z
    for cand in islice(resting(ctx, item, cavity, rng, rotate, crowd=crowd, cursor="raised"), 48):
        up = lowest_fit(ctx, item, cand, top)
        if up is not None:
            yield up
    yield from resting(ctx, item, cavity, rng, rotate, crowd=crowd, cursor="stacked", stack=True)


def _on_top(ctx: PlacementContext, item: Item, key: str, rng: random.Random, crowd: int) -> Iterator[Candidate]:
    """Random spots on the holding surface, turned like the supporter plus jitter (as `on` does)."""
    from avdt_compiler.layout.placing import resting

    yaw = ctx.yaw(key)

    def orient(r):
        return ctx.orient(item, yaw + (ctx.jitter(r) if r else 0.0))

    yield from resting(ctx, item, ctx.surface(key), rng, orient, crowd=crowd, cursor="on", stack=True)


def _standing(item: Item, cavity: Support) -> Quat | None:
    """A spoon in a jar stands on its end: the rotation that turns its longest side up, when lying
    it would not fit on the floor but standing it would (None otherwise; never for a kind that
    has an upright: a boat too long for the pond is not stood on its stern)."""
    from avdt_compiler.layout.rotation import axis_angle

    w, d, h = (float(v) for v in item.geom.size)
    room = cavity.hi2 - cavity.lo2
    if (
        item.kind.keeps_upright
        or not cavity.bounded
        or (max(w, d) <= max(room) and min(w, d) <= min(room))
        or h >= max(w, d)
    ):
        return None
    if d >= w:
        return axis_angle((1.0, 0.0, 0.0), math.pi / 2)  # its depth (Y) becomes its height
    return axis_angle((0.0, 1.0, 0.0), -math.pi / 2)  # its width (X) becomes its height


def _bouquet(
    ctx: PlacementContext, item: Item, cavity: Support, rng: random.Random, base: Quat, upright: Quat, tries: int = 16
) -> Iterator[Candidate]:
    """Flowers in a vase fan out, spoons in a jar stand: feet near the middle of the floor, each
    leaning a little its own way, away from its foot's side, so that its stem crosses the rim's
    plane inside the opening (flowers may share the vase's room with each other, the layout's last
    resort for them). `upright` stands the item on its end first."""
    from dataclasses import replace

    import numpy as np

    from avdt_compiler.layout.rotation import axis_angle, multiply, yaw_quat

    centre = (cavity.lo2 + cavity.hi2) / 2
    room = float(min(cavity.hi2 - cavity.lo2)) / 2
    depth = (cavity.rim - cavity.z) if cavity.rim is not None else float(item.geom.size[2])
    for _ in range(tries):
        phi = rng.uniform(0.0, 2 * math.pi)
        reach = rng.uniform(0.0, 0.25) * room  # the foot, this far from the middle, opposite the lean
        steepest = math.degrees(math.atan2(0.5 * room + reach, max(depth, 1e-3)))
        tilt = rng.uniform(min(4.0, steepest), min(14.0, steepest))
        lean = axis_angle((-math.sin(phi), math.cos(phi), 0.0), math.radians(tilt))
        q = multiply(base, multiply(lean, multiply(yaw_quat(rng.uniform(-180.0, 180.0)), upright)))
        foot = cavity.to_world(centre - reach * np.array([math.cos(phi), math.sin(phi)]))
        cand = ctx.pose(item, q, float(foot[0]), float(foot[1]), cavity.z, cavity, fit="centre", keep=True)
        # `pose` centres the turned box; the model's origin (the stem's foot) is what goes there
        shift = np.array([foot[0] - cand.pos[0], foot[1] - cand.pos[1], 0.0])
        yield replace(cand, pos=cand.pos + shift, lo=cand.lo + shift, hi=cand.hi + shift)


def holds(d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
    """Centre over the footprint; bottom between the container's bottom and its rim."""
    from avdt_compiler.layout.predicates import inside

    return inside(d, sups[0], tol)


RELATION = RelationSpec(
    name="in",
    phrases=PHRASES,
    arity=1,
    support="inside",
    doc="the dependent lies inside the supporter, on its inner bottom.",
    place=place,
    holds=holds,
    wall_reading="mount",  # "a window in the left wall": set into it (docs/architecture.md §13)
    module=__name__,
)
