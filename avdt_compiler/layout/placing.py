"""Stage layout: candidate generators shared by the relation hooks — resting on a support region
(on a top, inside), beside a box at a fixed side or a free one (the side relations), and on a
circle (a grouping relation such as around)."""

from __future__ import annotations

import math

import numpy as np

from .predicates import near_gap
from .rings import ring_radius
from .rotation import facing_yaw, multiply, yaw_quat

RANDOM_TRIES = 40  # random spots before the dense lattice
SIDE_TRIES = 24  # per side and level
SWEEP = 9  # then evenly along the side


def resting(ctx, item, support, rng, rotate, crowd: int = 1, tries: int = RANDOM_TRIES, cursor: str = "", **flags):
    """Spots on `support` with the whole footprint inside: random ones and a packed lattice (the
    lattice first when `crowd` siblings will hardly fit: eggs in a carton); then against its edges
    (most room left on the other side); then random spots turned a quarter (a dog lies along a
    sofa's seat, clear of its backrest); then, for an item bigger than the region (a cat on a chair
    seat, a TV on a narrow shelf), spots with only its centre over the region. `rotate(rng)` draws
    a rotation, `rotate(None)` is the aligned one the lattice packs with. Siblings placed one after
    another share a lattice under the name `cursor` and go on where the previous one stopped."""
    q0 = rotate(None)
    half0 = ctx.half_in(item, q0, support)
    if ctx.ring_reach(item, support) is not None:  # its ring stands here too: the middle leaves most room
        mid = support.to_world((support.lo2 + support.hi2) / 2)
        yield ctx.pose(item, q0, mid[0], mid[1], support.z, support, **flags)
    area = float(np.prod(np.maximum(support.hi2 - support.lo2, 1e-6)))
    fill = crowd * float(np.prod(2 * half0)) / area if crowd > 1 else 0.0
    dense = fill > 0.1  # random spots would leave gaps the later siblings cannot use
    if dense:
        yield from _lattice(ctx, item, support, rng, q0, cursor, flags, rotate if fill < 0.5 else None)
        yield from _lattice(ctx, item, support, rng, multiply(yaw_quat(90.0), q0), cursor + "/turned", flags)
    for _ in range(tries):
        q = rotate(rng)
        xy = support.sample(rng, ctx.half_in(item, q, support))
        if xy is not None:
            yield ctx.pose(item, q, xy[0], xy[1], support.z, support, **flags)
    if not dense:
        yield from _lattice(ctx, item, support, rng, q0, cursor, flags)
    yield from _edge_spots(ctx, item, support, q0, half0, flags)
    turned = multiply(yaw_quat(90.0), q0)
    half_t = ctx.half_in(item, turned, support)
    if not np.any(support.lo2 + half_t > support.hi2 - half_t + 1e-9):
        # whole, turned a quarter, before only its centre over it: a dog along a sofa's seat, a
        # bird along a small stone (its middle first: a small top may be rounded)
        mid = support.to_world((support.lo2 + support.hi2) / 2)
        yield ctx.pose(item, turned, mid[0], mid[1], support.z, support, **flags)
        for _ in range(tries):
            q = multiply(yaw_quat(90.0), rotate(rng))
            xy = support.sample(rng, ctx.half_in(item, q, support))
            if xy is not None:
                yield ctx.pose(item, q, xy[0], xy[1], support.z, support, **flags)
    yield from _overhanging(ctx, item, support, rng, q0, tries, flags)


def _lattice(ctx, item, support, rng, q, cursor: str, flags, rotate=None):
    """The packed lattice in a shuffled order shared by the siblings that fill it one by one (a
    spot handed out once is taken or useless: the 50th apple does not try the 49 spots before)."""
    key = ("lattice", cursor, support.host, support.mode, id(item.geom), q)
    memo = ctx.memo.get(key)
    if memo is None:
        spots = support.lattice(ctx.half_in(item, q, support))
        rng.shuffle(spots)
        memo = ctx.memo[key] = {"spots": spots, "next": 0}
    while memo["next"] < len(memo["spots"]):
        xy = memo["spots"][memo["next"]]
        memo["next"] += 1
        if rotate is not None:  # room to spare: keep the random rotation where it fits
            yield ctx.pose(item, rotate(rng), xy[0], xy[1], support.z, support, **flags)
        yield ctx.pose(item, q, xy[0], xy[1], support.z, support, **flags)


def _edge_spots(ctx, item, support, q, half, flags):
    """Against each edge and in each corner: the most room on the other side (a laptop at the
    desk's front, so that the lamp behind it still fits)."""
    lo, hi = support.lo2 + half, support.hi2 - half
    if np.any(lo > hi + 1e-9):
        return
    mid = (lo + hi) / 2
    for fx, fy in ((0, -1), (0, 1), (-1, 0), (1, 0), (-1, -1), (1, -1), (-1, 1), (1, 1)):
        xy = support.to_world([(lo[0], mid[0], hi[0])[fx + 1], (lo[1], mid[1], hi[1])[fy + 1]])
        yield ctx.pose(item, q, xy[0], xy[1], support.z, support, **flags)


def _overhanging(ctx, item, support, rng, q0, tries: int, flags):
    """Only the centre over the region, aligned or turned a quarter: the centre first."""
    turned = multiply(yaw_quat(90.0), q0)
    for i in range(tries):
        q = q0 if i % 2 == 0 else turned
        local = [rng.uniform(support.lo2[0], support.hi2[0]), rng.uniform(support.lo2[1], support.hi2[1])]
        if i < 2:
            local = (support.lo2 + support.hi2) / 2
        xy = support.to_world(local)
        yield ctx.pose(item, q, xy[0], xy[1], support.z, support, **{**flags, "fit": "centre"})


def lowest_fit(ctx, item, cand, top: float, steps: int = 7):
    """`cand` raised to about the lowest height (up to `top` for its bottom) where it is free:
    what a ball dropped there would rest on, a sloped wall or the things below. None if not even
    `top` is free."""
    if cand.lo[2] >= top:
        return None
    high = cand.raised(top - float(cand.lo[2]))
    if not ctx.fits(item, high):
        return None
    lo_z, hi_z = float(cand.lo[2]), top
    for _ in range(steps):
        mid = (lo_z + hi_z) / 2
        if ctx.fits(item, cand.raised(mid - float(cand.lo[2]))):
            hi_z = mid
        else:
            lo_z = mid
    return cand.raised(hi_z - float(cand.lo[2]))


def side_spots(
    ctx, item, sup_key: str, axis: int, sign: int, rng, level, tries: int = SIDE_TRIES, yaw: float | None = None
):
    """Spots on one side of the supporter's box at `level`: facing it (plus jitter), at the
    distance heuristic's gap, sliding along the side while the two still overlap. `yaw`: a turn
    the relation fixes itself (parallel_to), kept on every spot instead."""
    sbox = ctx.body(sup_key).box
    toward = [0.0, 0.0]
    toward[axis] = -sign  # from the dependent to the supporter
    other = 1 - axis
    for i in range(tries):
        # Facing the supporter (the rotation heuristic); the last third turned a quarter, which
        # lets a long spoon lie along the plate on a crowded table rather than fall to the floor.
        turn = 90.0 if i >= tries - tries // 3 else 0.0
        calm = 1.0 if i < tries // 3 else 0.25  # less untidiness where it is tight (a pan by the pot)
        if yaw is not None:
            q = ctx.orient(item, yaw)
        else:
            q = ctx.orient(item, facing_yaw((0.0, 0.0), toward) + turn + calm * ctx.jitter(rng))
        lo, hi = ctx.extents(item, q)
        ext = hi - lo
        gap = _side_gap(ctx, item, sup_key, sbox, ext, i, tries, rng)
        c = [0.0, 0.0]
        c[axis] = (sbox.lo[axis] - gap - ext[axis] / 2) if sign < 0 else (sbox.hi[axis] + gap + ext[axis] / 2)
        c[other] = _slide(sbox, ext, other, _feasible(level, c[axis], axis, ext), i, tries, rng)
        yield ctx.pose(item, q, c[0], c[1], level.z, level, stack=True, static=level.mode == "air")


def side_sweep(ctx, item, sup_key: str, axis: int, sign: int, rng, level):
    """Evenly along the whole side (inside the room), close to it and further out: what siblings
    left free there (the second armchair in front of the fireplace, beside the first), which the
    random spots of `side_spots` seldom hit."""
    sbox = ctx.body(sup_key).box
    toward = [0.0, 0.0]
    toward[axis] = -sign
    other = 1 - axis
    q = ctx.orient(item, facing_yaw((0.0, 0.0), toward))
    lo, hi = ctx.extents(item, q)
    ext = hi - lo
    close = _side_gap(ctx, item, sup_key, sbox, ext, SIDE_TRIES // 3, SIDE_TRIES, rng)
    limit = max(close, _reach(ext, sbox))
    for gap in (close, (close + limit) / 2, limit):
        c = [0.0, 0.0]
        c[axis] = (sbox.lo[axis] - gap - ext[axis] / 2) if sign < 0 else (sbox.hi[axis] + gap + ext[axis] / 2)
        span_lo, span_hi = _span(sbox, ext, other, _feasible(level, c[axis], axis, ext), 0.05)
        if ctx.room is not None:
            half_room = ctx.room.dims[other] / 2 - ext[other] / 2
            span_lo, span_hi = max(span_lo, -half_room), min(span_hi, half_room)
        if span_lo > span_hi:
            continue
        for j in range(SWEEP):
            c[other] = span_lo + (span_hi - span_lo) * j / (SWEEP - 1)
            yield ctx.pose(item, q, c[0], c[1], level.z, level, stack=True, static=level.mode == "air")


def _reach(ext, sbox) -> float:
    """The largest gap the side predicate still reads as next to, minus slack (its near_gap)."""
    return max(1.0, 0.75 * max(ext[0], ext[1], sbox.size(0), sbox.size(1))) - 0.05


def _side_gap(ctx, item, sup_key, sbox, ext, i: int, tries: int, rng) -> float:
    """The gap: a small random one plus H_dist (at least the room a `between` needs), tighter on
    a crowded surface, further out when the near band is taken, never beyond the predicate's
    reach."""
    dep_dim, sup_dim = max(ext[0], ext[1]), max(sbox.size(0), sbox.size(1))
    limit = _reach(ext, sbox)
    base = rng.uniform(0.1, 0.3) * min(1.0, max(0.1, max(dep_dim, sup_dim)))
    spread = ctx.distance(dep_dim, sup_dim)
    if tries // 3 <= i < tries // 2:  # a crowded surface: as close as still reads "next to"
        base, spread = 0.01 + 0.05 * base, 0.0
    gap = min(limit, max(base + spread, ctx.min_gap(item.key, sup_key)))
    if i >= tries // 2:
        gap = min(limit, gap + (limit - gap) * rng.random())
    return gap


def _slide(sbox, ext, other: int, region, i: int, tries: int, rng) -> float:
    """Where along the side: centred first, then anywhere the two ranges still overlap by 30 %
    (at the end by 5 %: the predicate only asks for some overlap) — within the surface it stands
    on when that leaves a choice (a microwave beside the toaster, on the counter's depth)."""
    span_lo, span_hi = _span(sbox, ext, other, region, 0.3 if i < tries - tries // 3 else 0.05)
    mid = min(max(sbox.c[other], span_lo), span_hi)
    if i == 0:
        return mid
    if i < tries // 3:
        return min(max(mid + rng.uniform(-0.25, 0.25) * (span_hi - span_lo), span_lo), span_hi)
    return rng.uniform(min(span_lo, span_hi), max(span_lo, span_hi))


def _span(sbox, ext, other: int, region, share: float) -> tuple[float, float]:
    """The range of box centres along the side whose ranges overlap the supporter's by `share`
    of the smaller one, within `region` (the surface it stands on) when that leaves a choice."""
    slide = min(ext[other], sbox.size(other)) * share
    span_lo = sbox.lo[other] - ext[other] / 2 + slide
    span_hi = sbox.hi[other] + ext[other] / 2 - slide
    if region is not None:
        lo, hi = max(span_lo, region[0]), min(span_hi, region[1])
        if lo <= hi:
            span_lo, span_hi = lo, hi
    return span_lo, span_hi


def _feasible(level, c_axis: float, axis: int, ext):
    """On a bounded level, the range of the other coordinate of a box centre at `c_axis` whose
    box (world extents `ext`) stays inside the level's region — solved in the region's own frame,
    where a turned counter is a plain rectangle. None on the ground or when nothing fits."""
    if not level.bounded:
        return None
    rot = level.rot[:2, :2]
    half = np.abs(rot.T) @ (np.asarray(ext[:2]) / 2)  # the box's half extents seen in that frame
    e_axis, e_other = np.zeros(2), np.zeros(2)
    e_axis[axis], e_other[1 - axis] = c_axis, 1.0
    base = rot.T @ (e_axis - level.pos[:2])
    step = rot.T @ e_other  # local = base + t·step
    lo_t, hi_t = -np.inf, np.inf
    for k in (0, 1):
        a, b = level.lo2[k] + half[k] - base[k], level.hi2[k] - half[k] - base[k]
        if abs(step[k]) < 1e-12:
            if a > 0 or b < 0:
                return None
            continue
        t0, t1 = sorted((a / step[k], b / step[k]))
        lo_t, hi_t = max(lo_t, t0), min(hi_t, t1)
    return (float(lo_t), float(hi_t)) if lo_t <= hi_t else None


def side_place(ctx, item, edge, rng):
    """The standard placement of a side relation (its spec's `side`): on the supporter's fixed
    side, facing it, on the surface the supporter stands on when it fits there (a spoon beside a
    plate on the table), else one level down; for `ANY_SIDE` a random side, unused sides first
    (paper Table 2)."""
    key = edge.supporters[0]
    side = ctx.side_of(edge)
    levels = ctx.levels(key, item)
    tried = []  # (level, sides) in the order their random spots came
    for level in levels:
        sides = [side] if side is not None else sides_in_order(ctx, item, key, rng)
        tried.append((level, sides))
        for axis, sign in sides:
            yield from side_spots(ctx, item, key, axis, sign, rng, level, **({} if side is not None else {"tries": 12}))
    # only then evenly along each side: what the random spots missed (what siblings left free)
    for level, sides in tried:
        for axis, sign in sides:
            yield from side_sweep(ctx, item, key, axis, sign, rng, level)


def sides_in_order(ctx, item, sup_key: str, rng) -> list[tuple[int, int]]:
    """Beside (paper Table 2): a random side, unused sides before used ones."""
    sides = [(0, -1), (0, 1), (1, -1), (1, 1)]
    rng.shuffle(sides)
    s = ctx.body(sup_key).box
    used = set()
    for key in ctx.placed_near(sup_key):
        b = ctx.box(key)
        for axis, sign in sides:
            gap = s.lo[axis] - b.hi[axis] if sign < 0 else b.lo[axis] - s.hi[axis]
            if -0.02 <= gap <= near_gap(b, s) and b.overlap(s, 1 - axis) > 0:
                used.add((axis, sign))
    return [sd for sd in sides if sd not in used] + [sd for sd in sides if sd in used]


def circle(ctx, item, edge, rng):
    """Around: member i of n on one circle around the supporter, facing it. The circle's phase and
    radius are chosen once, for the first member, so that every member's slot is free."""
    sup = ctx.body(edge.supporters[0])
    members = ctx.group(edge)
    n, i = len(members), members.index(item.key)
    levels = own_support(ctx, item, sup.key) + ctx.levels(sup.key, item)
    memo = ctx.memo.setdefault(("circle", edge.relation, edge.supporters), {})
    if not memo:
        memo.update(_plan_circle(ctx, sup, members, levels[0], rng))
    centre = sup.centre[:2]
    step = 2 * math.pi / max(n, 1)
    for level in levels:
        for t in range(SIDE_TRIES):
            a = memo["phase"] + i * step + (0.0 if t == 0 else rng.uniform(-0.3, 0.3) * step)
            rr = memo["radius"] * (1.0 + 0.04 * (t // 4))  # radii stay within the predicate's 25 %
            x, y = centre[0] + rr * math.cos(a), centre[1] + rr * math.sin(a)
            q = ctx.orient(item, facing_yaw((x, y), centre) + ctx.jitter(rng))
            yield ctx.pose(item, q, x, y, level.z, level, stack=True)


def own_support(ctx, item, sup_key: str) -> list:
    """The top the item itself stands on by another of its relations, when that is not what its
    supporter stands on ("four chairs on the rug around the table", "benches in the courtyard
    around the fountain"): its circle lies there first. A container's inside is no such top."""
    out = []
    for e in item.edges:
        spec = ctx.spec(e.relation)
        if spec is None or len(e.supporters) != 1 or e.supporters[0] == sup_key:
            continue
        host = ctx.body(e.supporters[0]).kind
        if spec.support == "top" or (spec.support == "inside" and (host.ground or (host.flat and host.surface))):
            out.append(ctx.surface(e.supporters[0]))
    return out


def _plan_circle(ctx, sup, members, level, rng) -> dict:
    geoms = [ctx.item(k).geom for k in members]
    half = max(float(np.hypot(*g.size[:2])) / 2 for g in geoms)
    dim = max(g.footprint() for g in geoms)
    sbox = sup.box
    r = ring_radius(sbox.size(0), sbox.size(1), half, dim, len(members), ctx.c_d)
    phase0 = rng.uniform(0.0, 2 * math.pi)
    step = 2 * math.pi / len(members)
    centre = sup.centre[:2]
    for grow in (1.0, 1.12, 1.3, 1.55, 1.85):
        for k in range(8):
            phase = phase0 + k * step / 8
            if all(
                _slot_free(ctx, ctx.item(m), centre, r * grow, phase + j * step, level) for j, m in enumerate(members)
            ):
                return {"phase": phase, "radius": r * grow}
    return {"phase": phase0, "radius": r}


def _slot_free(ctx, item, centre, r, a, level) -> bool:
    x, y = centre[0] + r * math.cos(a), centre[1] + r * math.sin(a)
    q = ctx.orient(item, facing_yaw((x, y), centre))
    cand = ctx.pose(item, q, x, y, level.z, level, stack=True)
    # a circle on a top of its own stays over it ("benches in the courtyard around the fountain")
    on_level = level.host is None or level.carries_pose(item.geom, cand.rot, cand.pos, "centre")
    return on_level and ctx.fits(item, cand)


def against_spots(ctx, item, sup_key: str, rng, level, tries: int = 12):
    """Touching a side of the supporter's box, its back to it (`against`): the long sides first,
    centred first, then sliding along while the two still overlap."""
    sbox = ctx.box(sup_key)
    sides = [(0, -1), (0, 1), (1, -1), (1, 1)]
    rng.shuffle(sides)
    sides.sort(key=lambda sd: -sbox.size(1 - sd[0]))  # along the longer side there is more room
    for axis, sign in sides:
        away = [0.0, 0.0]
        away[axis] = sign
        yaw = facing_yaw((0.0, 0.0), away)
        other = 1 - axis
        for i in range(tries):
            q = ctx.orient(item, yaw + (0.0 if i == 0 else rng.uniform(-5.0, 5.0)))
            lo, hi = ctx.extents(item, q)
            ext = hi - lo
            gap = 0.003 if i == 0 else rng.uniform(0.003, 0.03)
            c = [0.0, 0.0]
            c[axis] = (sbox.lo[axis] - gap - ext[axis] / 2) if sign < 0 else (sbox.hi[axis] + gap + ext[axis] / 2)
            span = max(0.0, (sbox.size(other) - ext[other]) / 2)
            c[other] = sbox.c[other] + (0.0 if i == 0 else rng.uniform(-1.0, 1.0) * max(span, 0.3 * ext[other]))
            yield ctx.pose(item, q, c[0], c[1], level.z, level, stack=True, static=level.mode == "air")


def away_yaw(sbox, centre_xy) -> float:
    """The yaw whose front points away from the side of `sbox` that `centre_xy` lies beyond."""
    d = [0.0, 0.0]
    rel = [(centre_xy[a] - sbox.c[a]) / max(sbox.size(a) / 2, 1e-6) for a in (0, 1)]
    axis = 0 if abs(rel[0]) >= abs(rel[1]) else 1
    d[axis] = 1.0 if rel[axis] >= 0 else -1.0
    return facing_yaw((0.0, 0.0), d)


FACING_TRIES = 40


def facing_spots(ctx, item, sup_key: str, rng, tries: int = FACING_TRIES):
    """In front of the supporter, by its own front, at a distance natural for the two sizes (a sofa
    about 2–2.5 m from a TV, a chair half a metre from a desk), turned to its centre; then round it."""
    body = ctx.body(sup_key)
    sbox = body.box
    front = (body.rot[:2, :2] @ np.array([0.0, -1.0])) if body.upright else np.array([0.0, -1.0])
    base = math.atan2(front[1], front[0])
    dep_dim = max(item.geom.size[0], item.geom.size[1])
    sup_dim = max(sbox.size(0), sbox.size(1))
    gap0 = min(2.2, max(0.4, 0.75 * max(dep_dim, sup_dim)))
    centre = np.array(sbox.c[:2])
    for level in ctx.levels(sup_key, item):
        for i in range(tries):
            if i < tries // 2:
                a = base + (0.0 if i == 0 else rng.uniform(-1.0, 1.0) * math.radians(35))
            else:
                a = base + (i - tries // 2) * 2 * math.pi / (tries - tries // 2)
            u = np.array([math.cos(a), math.sin(a)])
            gap = gap0 if i == 0 else gap0 * rng.uniform(0.6, 1.3)
            reach = abs(u[0]) * sbox.size(0) / 2 + abs(u[1]) * sbox.size(1) / 2
            half = 0.5 * (abs(u[0]) * item.geom.size[0] + abs(u[1]) * item.geom.size[1])
            xy = centre + u * (reach + gap + half)
            q = ctx.orient(item, facing_yaw(xy, centre))
            yield ctx.pose(item, q, float(xy[0]), float(xy[1]), level.z, level, stack=True, static=level.mode == "air")
