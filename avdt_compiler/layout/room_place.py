"""Stage layout: placing against the room's parts (docs/architecture.md §13) — mounted on a wall or set into it,
against it, beside or facing it, in a corner, hanging from the ceiling, free on the floor — and
whether such a relation holds for a candidate pose (its box and its front)."""

from __future__ import annotations

import math

import numpy as np

from ..ir import CORNERS, WALLS
from ..relations import TURNING_READINGS
from .predicates import ELONGATED
from .room import (
    CORNER_PREFERENCE,
    CORNER_WALLS,
    MOUNT_CENTRE,
    SILL,
    WALL_AXES,
    WALL_PREFERENCE,
    along_axis,
    corners_of,
    inward_yaw,
    is_opening,
    is_part,
    walls_of,
)
from .rotation import facing_yaw
from .support import GROUND

TRIES = 36  # random spots along a wall, per wall
CORNER_REACH = 0.3  # "in the corner": within this of both walls
MOUNT_GAP = 0.002  # a picture's back off its wall
OPENING_INSET = 0.03  # how far a window's or door's frame stands into the room
NEAR = 0.6  # "beside the wall": within this of it
AGAINST = 0.05
FACING_DEG = 25.0
AGAINST_DEG = 35.0
MOUNT_DEG = 3.0  # a thing on a wall hangs flat on it (its own proposals turn it exactly)
ACROSS = 0.3  # "opposite the wall": at least this far from it
MOUNT_LOW = 0.3  # the lowest bottom of a thing on a wall (docs/architecture.md §13)
CEILING_GAP = 0.05  # what a thing on a wall leaves free below the ceiling


def lowest_mount(H: float, h: float) -> float:
    """The lowest bottom a thing `h` tall may hang at on a wall of a room `H` high: 0.3 m up, or
    lower for what is too tall for that (a floor-length curtain, 2.5 m, in a 2.6 m room)."""
    return max(0.0, min(MOUNT_LOW, H - CEILING_GAP - h))


def names_part(edge) -> bool:
    return bool(edge.supporters) and is_part(edge.supporters[0])


def reading(engine, edge) -> str:
    """How `edge` reads against a room part or a thing on a wall: its spec's `wall_reading`
    (docs/architecture.md §13); a relation the registry does not know reads "near"."""
    spec = engine.registry.get(edge.relation)
    return spec.wall_reading if spec is not None else "near"


def orients(engine, edge) -> bool:
    """Does placing `edge` at a wall fix the dependent's turn (so a `facing` co-relation does not
    re-turn it)? On the floor, the ceiling or in the room, nothing turns it."""
    return reading(engine, edge) in TURNING_READINGS and edge.supporters[0] not in ("floor", "room", "ceiling")


def _centred(engine, edge) -> bool:
    """Is the item centred along the wall at what `edge` names (above the sink, under the window,
    facing the bed), rather than beside it (left of the bed)?"""
    spec = engine.registry.get(edge.relation)
    return spec is not None and (spec.support is not None or spec.wall_reading in TURNING_READINGS)


# --- proposals ------------------------------------------------------------------------------
def propose(engine, item, edge):
    """Candidate poses, best first, for `item` standing in `edge.relation` to a room part."""
    part, how = edge.supporters[0], reading(engine, edge)
    if walls_of(part):
        walls = wall_order(engine, item, part)
        if how == "mount" or is_opening(item.kind):
            for w in walls:
                yield from mount_spots(engine, item, w)
        elif how == "back":
            for w in walls:
                yield from floor_wall_spots(engine, item, w, (0.002, 0.02), inward_yaw(w), 3.0)
        elif how in ("face", "across"):
            for w in walls:
                yield from floor_wall_spots(engine, item, w, (0.6, 2.2), inward_yaw(w) + 180.0, 6.0)
        elif how in ("along", "end"):  # parallel to the wall, or at right angles to it
            for w in walls:
                yield from floor_wall_spots(engine, item, w, (0.05, 0.45), inward_yaw(w) + _length_turn(item, how), 3.0)
        else:  # beside, near, left of … a wall: close to it, the front into the room
            for w in walls:
                yield from floor_wall_spots(engine, item, w, (0.05, 0.45), inward_yaw(w), engine.ctx.c_r)
    elif corners_of(part):
        for c in corner_order(engine, item, part):
            yield from corner_spots(engine, item, c)
    elif part == "ceiling":
        yield from ceiling_spots(engine, item)
    else:  # the floor or the room itself: anywhere inside
        yield from floor_spots(engine, item)


def _memo_order(engine, item, name: str, preference: tuple[str, ...]) -> list[str]:
    """The unspecific `wall` / `corner`: a seeded order per object (its instances and relations
    share it), the viewer's side last; walls near what it also relates to first."""
    memo = engine.ctx.memo
    key = (name, item.instance.object_id)
    order = memo.get(key)
    if order is None:
        back = list(preference[:-1] if name == "walls" else preference[:2])
        engine.rng.shuffle(back)
        order = memo[key] = back + [p for p in preference if p not in back]
    return list(order)


def wall_order(engine, item, part: str) -> list[str]:
    if part != "wall":
        return [part]
    order = _memo_order(engine, item, "walls", WALL_PREFERENCE)
    claims = _claims(engine)
    # walls the text gives to other things come later; the viewer's side (cut away in the preview) last
    order.sort(key=lambda w: (w == "wall_front", claims.get(w, 0)))
    targets = co_boxes(engine, item)
    frame = engine.room
    if targets:  # a mirror above the sink goes on the sink's wall
        order.sort(key=lambda w: min(abs(frame.wall_gap(w, lo, hi)) for lo, hi in targets))
    return order


def _claims(engine) -> dict[str, int]:
    """How many relations of the text name each wall or corner explicitly (computed once)."""
    memo = engine.ctx.memo
    if "claims" not in memo:
        out: dict[str, int] = {}
        for e in engine.graph.edges:
            for s in e.supporters:
                if s in WALL_AXES or s in CORNER_WALLS:
                    out[s] = out.get(s, 0) + 1
                    for w in CORNER_WALLS.get(s, ()):
                        out[w] = out.get(w, 0) + 1
        memo["claims"] = out
    return memo["claims"]


def corner_order(engine, item, part: str) -> list[str]:
    """The unspecific `corner`: corners the text gives to nothing else first, and among them the
    one nearest what the item also relates to ("a plant in the corner next to the sofa"), then the
    ones a person can still walk to (not boxed in behind a bed against the back wall)."""
    if part != "corner":
        return [part]
    claims = _claims(engine)
    from .room_reach import corner_reached

    seen = corner_reached(engine)
    targets = co_boxes(engine, item)

    def near(c: str) -> float:
        x, y = _corner_xy(engine, c)
        return min(
            (float(np.hypot(max(lo[0] - x, 0.0, x - hi[0]), max(lo[1] - y, 0.0, y - hi[1]))) for lo, hi in targets),
            default=0.0,
        )

    return sorted(
        _memo_order(engine, item, "corners", CORNER_PREFERENCE),
        key=lambda c: (claims.get(c, 0), round(near(c), 1), not seen(c)),
    )


def _door_alongs(engine, w: str, alongs: list[float]) -> list[float]:
    """A door goes towards the end of its wall whose neighbouring wall the text gives fewer things
    (a door in the left wall keeps clear of the beds against the back wall); either end on a tie."""
    a = along_axis(w)
    ends = [n for n in WALL_AXES if WALL_AXES[n][0] == a]  # the two walls across this wall's ends
    claims = _claims(engine)
    lo_end = next(n for n in ends if WALL_AXES[n][1] < 0)
    hi_end = next(n for n in ends if WALL_AXES[n][1] > 0)
    diff = claims.get(hi_end, 0) - claims.get(lo_end, 0)
    if diff == 0:
        return alongs
    return sorted(alongs, key=lambda v: v if diff > 0 else -v)


def co_boxes(engine, item) -> list[tuple[np.ndarray, np.ndarray]]:
    """World boxes of the placed objects the item's other relations name."""
    out = []
    for e in item.edges:
        for s in e.supporters:
            if not is_part(s) and s in engine.bodies:
                out.append((engine.bodies[s].lo, engine.bodies[s].hi))
    return out


def _along_targets(
    engine, item, w: str, half: float, span: tuple[float, float], rng, ends: bool = False
) -> list[float]:
    """Where along the wall: at the things the item also relates to (above the sink, beside the
    bed, under the window), then (with `ends`: furniture, which packs from the corners and leaves
    the middle for the next piece) flush with either end, then random spots; all inside `span`."""
    a = along_axis(w)
    lo_s, hi_s = span[0] + half, span[1] - half
    if lo_s > hi_s:
        return []
    out = []
    for e in item.edges:
        for s in e.supporters:
            if is_part(s) or s not in engine.bodies:
                continue
            b = engine.bodies[s]
            c = float(b.lo[a] + b.hi[a]) / 2
            members = engine.ctx.group(e) if _centred(engine, e) else []
            if len(members) > 1 and item.key in members:
                # siblings share it from end to end: two curtains at a window's two sides
                out.append(float(b.lo[a]) + float(b.hi[a] - b.lo[a]) * members.index(item.key) / (len(members) - 1))
            out.append(c)
            if _centred(engine, e):  # then flush with either end: above the desk, beside its window
                out += [float(b.lo[a]) + half, float(b.hi[a]) - half]
                # then evenly across it, out to half over either end: the third curtain at a window
                lo_b, hi_b = float(b.lo[a]), float(b.hi[a])
                out += [lo_b + (hi_b - lo_b) * (k / 8) + half * (k / 4 - 1) for k in range(9)]
            else:
                for g in (0.05, 0.15, 0.3):
                    out += [float(b.lo[a]) - g - half, float(b.hi[a]) + g + half]
    for e in item.edges:  # between two things: the middle of their centres
        if len(e.supporters) == 2 and all(s in engine.bodies for s in e.supporters):
            out.insert(0, sum(float(engine.bodies[s].centre[a]) for s in e.supporters) / 2)
    if ends:  # from both ends inwards, a step at a time: the first free spot packs to a corner
        n = min(40, int((hi_s - lo_s) / 0.1) + 1)
        first = rng.random() < 0.5
        for i in range(n):
            pair = [lo_s + 0.1 * i, hi_s - 0.1 * i]
            out += pair if first else pair[::-1]
    out += [rng.uniform(lo_s, hi_s) for _ in range(TRIES)]
    return [min(max(v, lo_s), hi_s) for v in out]


def _wall_span(engine, w: str, margin: float) -> tuple[float, float]:
    length = engine.room.dims[along_axis(w)]
    return (-length / 2 + margin, length / 2 - margin)


def _centre(engine, w: str, gap: float, ext_axis: float, along: float) -> tuple[float, float]:
    """The box centre whose wall-side face lies `gap` off the wall's inner plane (negative: into it)."""
    axis, sign = WALL_AXES[w]
    c = [0.0, 0.0]
    c[axis] = engine.room.plane(w) - sign * (gap + ext_axis / 2)
    c[along_axis(w)] = along
    return c[0], c[1]


def mount_height(engine, item, h: float) -> float:
    """The bottom of a mounted thing: a door on the floor, a window's sill, above what it is also
    above, else a picture's centre at about 1.5 m; always inside the wall's height."""
    H = engine.room.H
    kind = item.kind.name
    sill = getattr(item.kind, "sill", None)
    if kind == "door" or (is_opening(item.kind) and sill is None and h > 0.7 * H):
        return 0.0  # a tall opening of no known sill is a door
    if is_opening(item.kind):
        if sill is not None and sill <= 0.05:
            return 0.0
        sill = SILL if sill is None else sill
        below = _below_heights(engine, item)
        if below:  # "a bed under the window": the sill clears its headboard, if the wall allows
            sill = max(sill, max(below) + 0.03)
        return max(0.3, min(sill, H - 0.2 - h))
    centre = getattr(item.kind, "mount_z", None)
    bottom = (MOUNT_CENTRE if centre is None else centre) - h / 2
    tops = [
        float(engine.bodies[s].hi[2])
        for e in item.edges
        if _hangs_above(engine, e)
        for s in e.supporters
        if s in engine.bodies
    ]
    if tops:
        bottom = max(tops) + 0.15
    return max(lowest_mount(H, h), min(bottom, H - CEILING_GAP - h))


def _below_heights(engine, item) -> list[float]:
    """The heights of what the text puts under `item` (a window): their models' heights."""
    out = []
    for k in engine.dependents_of.get(item.key, ()):
        dep = engine.items.get(k)
        if dep is None:
            continue
        for e in dep.edges:
            spec = engine.registry.get(e.relation)
            if item.key in e.supporters and spec is not None and spec.wall_reading == "below":
                out.append(float(dep.geom.size[2]))
    return out


def _hangs_above(engine, edge) -> bool:
    spec = engine.registry.get(edge.relation)
    return spec is not None and spec.support == "hanging"


def mount_spots(engine, item, w: str):
    """On wall `w`, its back to it, its front into the room: a picture at its height, a window
    or a door set into the wall."""
    ctx = engine.ctx
    q = ctx.orient(item, inward_yaw(w))
    lo, hi = ctx.extents(item, q)
    ext = hi - lo
    axis = WALL_AXES[w][0]
    opening = is_opening(item.kind)
    gap = -(ext[axis] - min(OPENING_INSET, ext[axis] / 2)) if opening else MOUNT_GAP
    bottom = mount_height(engine, item, float(ext[2]))
    margin = 0.25 if opening else 0.02
    alongs = _along_targets(engine, item, w, float(ext[along_axis(w)]) / 2, _wall_span(engine, w, margin), engine.rng)
    if opening and bottom <= 0.05 and not co_boxes(engine, item):
        alongs = _door_alongs(engine, w, alongs)
    for along in alongs:
        cx, cy = _centre(engine, w, gap, float(ext[axis]), along)
        yield ctx.pose(item, q, cx, cy, bottom, None, static=True)


def floor_wall_spots(
    engine, item, w: str, gaps: tuple[float, float], yaw: float, jitter: float, first: float | None = None
):
    """On the floor by wall `w`: its wall-side face `gaps` off the wall, turned `yaw` (± jitter);
    `first`: a spot along the wall to try before the others."""
    ctx, rng = engine.ctx, engine.rng
    q0 = ctx.orient(item, yaw)
    lo, hi = ctx.extents(item, q0)
    ext = hi - lo
    axis = WALL_AXES[w][0]
    half = float(ext[along_axis(w)]) / 2 + 0.01
    span = _wall_span(engine, w, 0.0)
    alongs = _along_targets(engine, item, w, half, span, rng, ends=gaps[1] <= 0.05)
    if first is not None and span[0] + half <= span[1] - half:
        alongs.insert(0, min(max(first, span[0] + half), span[1] - half))
    for i, along in enumerate(alongs):
        q = q0 if i == 0 else ctx.orient(item, yaw + rng.uniform(-1.0, 1.0) * jitter)
        lo, hi = ctx.extents(item, q)
        ext = hi - lo
        gap = gaps[0] if i == 0 else rng.uniform(*gaps)
        cx, cy = _centre(engine, w, gap, float(ext[axis]), along)
        yield ctx.pose(item, q, cx, cy, GROUND.z, GROUND, stack=True)


def keeps_mount_room(engine, item, cand) -> bool:
    """Look-ahead at a wall: does `cand` leave room above it, between the wall's openings, for what
    the text hangs on the wall above it (a desk under the window with a mirror above the desk: the
    desk reaches past the window's edge by the mirror's width)? True when nothing waits for it."""
    frame = engine.room
    widths = [_mount_width(engine, k, item.key) for k in engine.dependents_of.get(item.key, ())]
    widths = [w for w in widths if w]
    if not widths or frame is None:
        return True
    w = frame.nearest_wall(cand.lo, cand.hi)
    if abs(frame.wall_gap(w, cand.lo, cand.hi)) > NEAR:
        return True  # not by a wall: what hangs above it goes to another wall anyway
    a = along_axis(w)
    free, start = 0.0, float(cand.lo[a])
    holes = sorted((o.lo, o.hi) for o in frame.openings if o.wall == w and o.top > float(cand.hi[2]))
    for lo, hi in holes + [(float(cand.hi[a]), float(cand.hi[a]))]:
        free = max(free, min(lo, float(cand.hi[a])) - start)
        start = max(start, hi)
    return free >= max(widths) + 0.04


def _mount_width(engine, key: str, host: str) -> float:
    """The width along its wall of `key` when it hangs on a wall above `host` and is not yet placed, else 0."""
    other = engine.items.get(key)
    if other is None or key in engine.bodies:
        return 0.0
    above = any(_hangs_above(engine, e) and host in e.supporters for e in other.edges)
    on_wall = getattr(other.kind, "wall_mount", False) or any(
        walls_of(e.supporters[0]) and reading(engine, e) == "mount" for e in other.edges if e.supporters
    )
    return float(other.geom.size[0]) if above and on_wall else 0.0


def below_wall_spots(engine, item, key: str):
    """Under a window or a picture: on the floor by its wall, centred under it first, its top
    below the thing's bottom (a desk under the window, a bench under the picture)."""
    frame, body = engine.room, engine.bodies[key]
    w = frame.nearest_wall(body.lo, body.hi)
    gap0 = 0.002  # below the opening, so flush against the wall: the two boxes share no height
    a = along_axis(w)
    centre = float(body.lo[a] + body.hi[a]) / 2
    for cand in floor_wall_spots(engine, item, w, (gap0, gap0 + 0.05), inward_yaw(w), 3.0, first=centre):
        if cand.hi[2] <= body.lo[2] - 0.005 and min(cand.hi[a], body.hi[a]) - max(cand.lo[a], body.lo[a]) > 0.05:
            yield cand


def corner_spots(engine, item, corner: str):
    """In `corner`: close to both of its walls, its front into the room (a plant turned to the
    room's middle, a wardrobe along one wall)."""
    ctx, rng = engine.ctx, engine.rng
    w1, w2 = CORNER_WALLS[corner]
    diagonal = facing_yaw(_corner_xy(engine, corner), (0.0, 0.0))
    yaws = [inward_yaw(w1), inward_yaw(w2), diagonal]
    if item.kind.name not in ("wardrobe", "bookcase", "shelving", "cabinet", "fridge", "dresser"):
        yaws = [diagonal] + yaws[:2]
    for i in range(TRIES):
        yaw = yaws[i % 3] + (0.0 if i < 3 else rng.uniform(-1.0, 1.0) * 5.0)
        q = ctx.orient(item, yaw)
        lo, hi = ctx.extents(item, q)
        ext = hi - lo
        g1, g2 = (0.01, 0.01) if i < 3 else (rng.uniform(0.005, 0.2), rng.uniform(0.005, 0.2))
        x1, y1 = _centre(engine, w1, g1, float(ext[WALL_AXES[w1][0]]), 0.0)
        x2, y2 = _centre(engine, w2, g2, float(ext[WALL_AXES[w2][0]]), 0.0)
        cx = x2 if WALL_AXES[w2][0] == 0 else x1
        cy = y1 if WALL_AXES[w1][0] == 1 else y2
        yield ctx.pose(item, q, cx, cy, GROUND.z, GROUND, stack=True)


def _corner_xy(engine, corner: str) -> tuple[float, float]:
    w1, w2 = CORNER_WALLS[corner]
    xy = [0.0, 0.0]
    for w in (w1, w2):
        axis, sign = WALL_AXES[w]
        xy[axis] = sign * engine.room.dims[axis] / 2
    return xy[0], xy[1]


def ceiling_spots(engine, item):
    """Hanging from the ceiling, its top touching it: over what it is also above, else the
    middle of the room, then anywhere."""
    ctx, rng = engine.ctx, engine.rng
    frame = engine.room
    q = ctx.orient(item, ctx.jitter(rng))
    lo, hi = ctx.extents(item, q)
    bottom = frame.H - 0.002 - float(hi[2] - lo[2])
    spots = [((b_lo[0] + b_hi[0]) / 2, (b_lo[1] + b_hi[1]) / 2) for b_lo, b_hi in co_boxes(engine, item)]
    spots.append((0.0, 0.0))
    half = (hi[:2] - lo[:2]) / 2
    spots += [
        (
            rng.uniform(-frame.W / 2 + half[0], frame.W / 2 - half[0]),
            rng.uniform(-frame.D / 2 + half[1], frame.D / 2 - half[1]),
        )
        for _ in range(TRIES)
    ]
    for x, y in spots:
        yield ctx.pose(item, q, float(x), float(y), bottom, None, static=True)


def floor_spots(engine, item, yaw: float | None = None):
    """Free on the floor inside the room: rings out from the middle."""
    from .fallback import spiral

    ctx = engine.ctx
    q = ctx.orient(item, ctx.jitter(engine.rng) if yaw is None else yaw)
    step = max(0.1, min(0.25, 0.5 * item.geom.footprint()))  # fine: a room has few free spots
    r_max = math.hypot(engine.room.W, engine.room.D) / 2
    yield from spiral(engine, item, q, (0.0, 0.0), 0.0, step, GROUND, r_max)


# --- predicates -----------------------------------------------------------------------------
def front_of(cand) -> np.ndarray:
    f = cand.rot[:2, :2] @ np.array([0.0, -1.0])
    n = float(np.hypot(*f)) or 1.0
    return f / n


def _inward(w: str) -> np.ndarray:
    axis, sign = WALL_AXES[w]
    n = np.zeros(2)
    n[axis] = -sign
    return n


def mounted_on(frame, w: str, lo, hi, opening: bool, door: bool, tol: float = 0.0) -> bool:
    g = frame.wall_gap(w, lo, hi)
    low = lowest_mount(frame.H, float(hi[2] - lo[2]))
    high = float(lo[2]) <= 0.05 if door else float(lo[2]) >= low - tol - 1e-6
    return abs(g) <= (0.2 if opening else 0.05) + tol and high


def backs_onto_wall(frame, lo, hi, rot, opening: bool) -> bool:
    """Does a box stand with its back to some wall (within 5 cm, 20 cm for a window or a door set
    into it), its front turned into the room (within 35°)? Such a thing's orientation is explicit
    (docs/architecture.md §14), whether the text or the room's defaults put it there."""
    f = rot[:2, :2] @ np.array([0.0, -1.0])
    n = float(np.hypot(*f))
    if n < 1e-9:
        return False
    f = f / n
    reach = 0.2 if opening else AGAINST
    return any(
        abs(frame.wall_gap(w, lo, hi)) <= reach and f @ _inward(w) >= math.cos(math.radians(AGAINST_DEG))
        for w in WALL_AXES
    )


def holds(engine, edge, cand, tol: float = 0.01) -> bool:
    """Does `edge` (to a room part) hold for `cand`? The predicates of docs/architecture.md §13, a little
    stricter than the checker's so that settling keeps them."""
    frame, part, how = engine.room, edge.supporters[0], reading(engine, edge)
    lo, hi = cand.lo, cand.hi
    walls = walls_of(part)
    if walls:
        front = front_of(cand)
        opening = is_opening(cand_kind(engine, edge))
        door = cand_kind(engine, edge).name == "door"
        for w in walls:
            g = frame.wall_gap(w, lo, hi)
            if how == "mount" or opening:  # its back to that wall, not its side touching it
                turned = front @ _inward(w) >= math.cos(math.radians(MOUNT_DEG))
                ok = mounted_on(frame, w, lo, hi, opening, door) and turned
            elif how == "back":
                ok = -tol <= g <= AGAINST - tol and front @ _inward(w) >= math.cos(math.radians(AGAINST_DEG - 5))
            elif how in ("face", "across"):
                faces = -(front @ _inward(w)) >= math.cos(math.radians(FACING_DEG - 5))
                ok = faces and (how == "face" or g >= ACROSS)
            elif how in ("along", "end"):
                ok = -tol <= g <= NEAR - tol and _lies(how, w, lo, hi)
            else:
                ok = -tol <= g <= NEAR - tol
            if ok:
                return True
        return False
    corners = corners_of(part)
    if corners:
        return any(
            all(-tol <= frame.wall_gap(w, lo, hi) <= CORNER_REACH - tol for w in CORNER_WALLS[c]) for c in corners
        )
    if part == "ceiling":
        return abs(frame.H - float(hi[2])) <= 0.04
    if part == "floor" and how == "mount":  # on the floor: resting on it
        return float(lo[2]) <= 0.05
    return True


def _length_turn(item, how: str) -> float:
    """The turn, from front-into-the-room, that lays the item's long side along the wall ("along")
    or across it ("end"); a square thing keeps its width along the wall for "along"."""
    wide = item.geom.size[0] >= item.geom.size[1] / ELONGATED  # its long side is its width (model X)
    return 0.0 if wide == (how == "along") else 90.0


def _lies(how: str, w: str, lo, hi) -> bool:
    """Its long side along wall `w` ("along") or across it ("end"); a square box either way."""
    a = along_axis(w)
    run, out = float(hi[a] - lo[a]), float(hi[1 - a] - lo[1 - a])
    if max(run, out) < ELONGATED * min(run, out):
        return True
    return (run > out) == (how == "along")


def cand_kind(engine, edge):
    return engine.items[edge.dependent].kind


__all__ = ["propose", "holds", "names_part", "orients", "WALLS", "CORNERS"]
