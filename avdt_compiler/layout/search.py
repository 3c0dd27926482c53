"""Stage layout: choosing one item's pose among its relations' candidates — every relation's
`holds`, the look-ahead that keeps room for the item's own side-dependents, and the graded
fallbacks (with a warning) when not everything can hold at once."""

from __future__ import annotations

from itertools import chain, islice

import numpy as np

from . import room_place
from .boxes import Box
from .predicates import above, any_side, on_mounted, under_thin
from .rings import fits_in
from .room import CORNER_WALLS, WALL_AXES, is_opening
from .room_place import names_part

VALIDATE_TOL = 0.01  # half the checker's 2 cm: a little settling in physics keeps relations holding
WALL_ABOVE_REACH = 0.12  # how far past its supporter's footprint a thing on a wall may be "above" it
OVERHANG = 0.25  # how far (a share of its own size) an implied root may reach out over its host's outline
END_STEP, END_STEPS = 0.05, 12  # the first end of a between on a top: tried from either end inwards
MAX_CANDIDATES = 400  # per relation; hooks propose their best first, so few are ever looked at


def search(engine, item, strict: bool):
    """The first candidate where every relation holds and its own side-dependents keep room;
    else the first where everything holds; else (with a warning naming a relation that does not
    hold) the one satisfying most relations, support relations (on, in, …) first: a lamp that
    cannot be both on the stool and level with the sofa stands on the stool. `strict` (an implied
    support) accepts only the first kind. None when no candidate is admissible at all."""
    registry = engine.registry
    fallback_all = None
    partial = None
    for rounds in (False, True):
        for gen in item.edges:
            spec = registry.get(gen.relation)
            if not names_part(gen) and (spec is None or spec.place is None):
                continue
            proposals = _proposals(engine, spec, item, gen)
            if strict:  # the second end of a `between` on the same top: beyond the gap from the first
                proposals = chain(_across_gap(engine, item, gen), proposals)
            for cand in islice(proposals, MAX_CANDIDATES):
                if strict and not _whole_on_host(engine, cand):
                    continue  # an implied support holds only when the root fits on it whole
                cand = _oriented(engine, item, gen, cand)
                cand = engine.checker.admit(item, cand, siblings_ok=rounds)
                if cand is None:
                    continue
                held = [holds(engine, e, cand) for e in item.edges]
                if all(held):
                    if room_ok(engine, item, cand):
                        return cand
                    fallback_all = fallback_all or cand
                elif fallback_all is None:
                    score = (sum(h for e, h in zip(item.edges, held) if _is_support(registry, e)), sum(held))
                    if partial is None or score > partial[0]:
                        partial = (score, cand, next(e for e, h in zip(item.edges, held) if not h))
        if fallback_all is not None or not (item.slender and any(_inside(registry, e) for e in item.edges)):
            break  # a second round lets slender things share a container's room (flowers in a vase)
    if strict:
        return None  # an implied support only when it fits with room for its dependents too
    if fallback_all is not None:
        return fallback_all
    if partial is not None:
        engine.warnings.add("relation-unmet", partial[2], item.key)
        return partial[1]
    return None


def _proposals(engine, spec, item, edge):
    """The hook's candidates; a failing plugin hook is a warning, not a crash. An edge to a room
    part (a wall, a corner, the ceiling) is placed by the room itself."""
    if names_part(edge):
        yield from room_place.propose(engine, item, edge)
        return
    try:
        yield from spec.place(engine.ctx, item, edge, engine.rng)
    except Exception as exc:  # noqa: BLE001 - third-party code must not take the compiler down
        engine.warnings.add_plugin(spec, exc, edge)


def holds(engine, edge, cand) -> bool:
    if names_part(edge):
        return room_place.holds(engine, edge, cand)
    spec = engine.registry.get(edge.relation)
    if spec is None or spec.holds is None:
        return True
    if spec.arity == 0:  # a scene region: judged against the stage it is laid out on
        from .regions import stage_box

        extent = engine.stage()
        sups = [stage_box(extent)] if extent is not None else []
    else:
        sups = [engine.bodies[s].box for s in edge.supporters]
    box = cand.box
    if spec.wall_reading == "below" and edge.supporters and _on_wall(engine, edge.supporters[0]):
        return under_thin(box, sups[0], VALIDATE_TOL)  # under the window: below it, along its wall
    if (
        spec.support == "top"
        and sups
        and _on_wall(engine, edge.supporters[0])
        and _on_wall(engine, edge.dependent, cand)
    ):
        return on_mounted(box, sups[0], VALIDATE_TOL)  # curtains on the window hang at it, on its wall
    if spec.support == "hanging" and sups and _on_wall(engine, edge.dependent, cand):
        # a mirror on the wall above the desk may hang over its end, beside the window above it
        return above(box, sups[0], VALIDATE_TOL, reach=WALL_ABOVE_REACH)
    if (
        not spec.support
        and sups
        and edge.supporters
        and (_on_wall(engine, edge.dependent, cand) or _on_wall(engine, edge.supporters[0]))
    ):
        # docs/architecture.md §14: beside a window or a picture holds along its wall, at any height
        box = Box.of((box.lo[0], box.lo[1], sups[0].lo[2]), (box.hi[0], box.hi[1], sups[0].lo[2] + box.size(2)))
    try:
        return bool(spec.holds(box, sups, group=None, tol=VALIDATE_TOL))
    except Exception as exc:  # noqa: BLE001
        engine.warnings.add_plugin(spec, exc, edge)
        return True


def _on_wall(engine, key: str, cand=None) -> bool:
    """Is `key` mounted on a wall or set into it (a picture, a window, a door)?"""
    if engine.room is None:
        return False
    body = cand if cand is not None else engine.bodies.get(key)
    item = engine.items.get(key)
    if body is None or item is None:
        return False
    w = engine.room.nearest_wall(body.lo, body.hi)
    return room_place.mounted_on(
        engine.room, w, body.lo, body.hi, is_opening(item.kind), item.kind.name == "door"
    ) and (
        is_opening(item.kind) or body.lo[2] >= room_place.lowest_mount(engine.room.H, body.hi[2] - body.lo[2]) - 1e-6
    )


def _oriented(engine, item, gen, cand):
    """An explicit turn (`facing X`, docs/architecture.md §14) wins over the rotation heuristic of the relation
    that proposed the spot: the candidate is turned in place. A proposer that fixes the turn itself
    (against, a wall mount) keeps it."""
    spec = engine.registry.get(gen.relation)
    if (names_part(gen) and room_place.orients(engine, gen)) or (spec is not None and spec.orient is not None):
        return cand
    for e in item.edges:
        other = engine.registry.get(e.relation)
        if e is gen or other is None or other.orient is None or names_part(e) or item.instance.yaw is not None:
            continue
        if not all(s in engine.bodies for s in e.supporters):
            continue
        yaw = other.orient(engine.ctx, item, e, cand.centre_xy())
        if yaw is None:
            continue
        q = engine.ctx.orient(item, yaw)
        return engine.ctx.pose(
            item,
            q,
            float(cand.centre_xy()[0]),
            float(cand.centre_xy()[1]),
            float(cand.lo[2]),
            cand.support,
            fit=cand.fit,
            pieces_of=cand.pieces_of,
            stack=cand.stack,
            static=cand.static,
        )
    return cand


def room_ok(engine, item, cand) -> bool:
    """Look-ahead: leave room for this item's own side-dependents on a bounded surface — inside
    the surface (in its frame) and free of what already stands there (in world axes, as the side
    hooks place) — and between it and the other end of a `between`."""
    if engine.room is not None and not room_place.keeps_mount_room(engine, item, cand):
        return False  # the mirror above the desk needs a span of the wall beside the window
    sup = cand.support
    for other, gap in engine.plan.gap_of.get(item.key, ()):
        if other in engine.bodies:
            if _plan_gap(cand, engine.bodies[other]) < gap:
                return False  # something goes between the two: "a small table between the armchairs"
        elif not _leaves_room_for(engine, cand, other, gap):
            return False  # the other end goes on the same top, beyond the gap: "between two dogs on the sofa"
    if not corners_left(engine, item, cand):
        return False  # the plant in the corner next to the sofa: the sofa leaves it that corner
    needs = engine.plan.needs.get(item.key)
    reach = engine.ctx.ring_reach(item, sup) if sup is not None else None
    if reach is not None and not fits_in(sup, (sup.rot.T @ (cand.pos - sup.pos))[:2], reach):
        return False  # the chairs round the table must find room on the rug too (layout.rings)
    if not needs or sup is None:
        return True
    host = sup.host
    if not sup.bounded:  # on the ground: only nothing in the way (a car not parked against the house)
        return all(
            any(_strip_free(engine, cand, a, g, length, host) for a, g in _sides(axis, sign))
            for axis, sign, length in needs
        )
    lo, hi = item.geom.box(sup.rot.T @ cand.rot)
    origin = (sup.rot.T @ (cand.pos - sup.pos))[:2]
    lo, hi = origin + lo[:2], origin + hi[:2]
    for axis, sign, length in needs:
        if not any(
            _inside_room(sup, lo, hi, a, g, length) and _strip_free(engine, cand, a, g, length, host)
            for a, g in _sides(axis, sign)
        ):
            return False
    return True


def corners_left(engine, item, cand) -> bool:
    """In a room, does a candidate on the floor leave a corner free beside it for each of its
    side-dependents that also stands in a corner ("a plant in the corner next to the sofa")?"""
    sup = cand.support
    if engine.room is None or sup is None or sup.bounded:
        return True
    return all(
        any(_corner_free(engine, cand, c, size) for c in corners)
        for size, corners in engine.plan.corner_needs.get(item.key, ())
    )


def _corner_free(engine, cand, corner: str, size: float) -> bool:
    """Is the square `size` wide in `corner` free, and would a thing there stand beside `cand`?"""
    lo, hi = np.zeros(3), np.zeros(3)
    for w in CORNER_WALLS[corner]:
        axis, sign = WALL_AXES[w]
        plane = sign * engine.room.dims[axis] / 2
        lo[axis], hi[axis] = (plane - size - 0.02, plane) if sign > 0 else (plane, plane + size + 0.02)
    lo[2], hi[2] = float(cand.lo[2]), float(cand.lo[2]) + 0.3
    spot = Box.of(lo, hi)
    if not any_side(spot, cand.box, VALIDATE_TOL):
        return False
    return not engine.grid.overlapping(lo, hi, 1e-3)


def _across_gap(engine, item, edge):
    """Spots on the top `edge` holds `item` on when it is an end of a `between` whose other end
    rests there too: beside the other end with the gap the in-between object needs, or, while the
    other end is still to come, at either end of the top, leaving it the rest. Along either axis
    of the top, aligned with the host or turned a quarter, level with the other end or at the
    top's front, out over its edge by up to OVERHANG (a sitting dog clear of the sofa's backrest)."""
    host = edge.supporters[0] if edge.supporters else None
    if host not in engine.bodies:
        return
    ctx = engine.ctx
    for other, gap in engine.plan.gap_of.get(item.key, ()):
        body = engine.bodies.get(other)
        if body is None:
            implied = engine.plan.implied.get(other)
            if implied is None or implied.supporters != (host,):
                continue
        elif body.support is None or body.support.host != host:
            continue
        sup = ctx.surface(host)
        if not sup.bounded:
            continue
        yaw = ctx.yaw(host)
        for q in (ctx.orient(item, yaw), ctx.orient(item, yaw + 90.0)):
            half = ctx.half_in(item, q, sup)
            for a in (0, 1):
                b = 1 - a
                for sign in (1, -1):
                    if body is not None:
                        olo, ohi = _local_box(sup, body)
                        # a little over the gap: boxes of a turned top measure it in world axes
                        alongs = [
                            ohi[a] + gap + m + half[a] if sign > 0 else olo[a] - gap - m - half[a] for m in (0.03, 0.08)
                        ]
                        level = [(olo[b] + ohi[b]) / 2]
                    else:  # from that end inwards
                        end = sup.hi2[a] - half[a] if sign > 0 else sup.lo2[a] + half[a]
                        alongs = [end - sign * END_STEP * k for k in range(END_STEPS)]
                        level = []
                    for along in alongs:
                        for across in level + [sup.lo2[b] + half[b] * (1.0 - f) for f in (0.0, 0.2, 0.4, 0.6)]:
                            c = np.zeros(2)
                            c[a], c[b] = along, across
                            if not (sup.lo2 <= c).all() or not (c <= sup.hi2).all():
                                continue
                            whole = bool(np.all(c - half >= sup.lo2 - 1e-9) and np.all(c + half <= sup.hi2 + 1e-9))
                            xy = sup.to_world(c)
                            yield ctx.pose(item, q, xy[0], xy[1], sup.z, sup, fit="full" if whole else "centre")


def _whole_on_host(engine, cand) -> bool:
    """Does the candidate rest on its host whole: its footprint inside the holding region, or
    (a dog sitting on a sofa's seat, clear of the backrest) its centre over the region and its
    footprint out over the host's outline by at most OVERHANG of its own size?"""
    if cand.fit == "full":
        return True
    sup = cand.support
    if cand.fit != "centre" or sup is None or sup.host not in engine.bodies:
        return False
    host = engine.bodies[sup.host]
    out = OVERHANG * (cand.hi[:2] - cand.lo[:2]) + 1e-6
    return bool(np.all(cand.lo[:2] >= host.lo[:2] - out) and np.all(cand.hi[:2] <= host.hi[:2] + out))


def _leaves_room_for(engine, cand, other: str, gap: float) -> bool:
    """The first end of a `between` whose other end is implied onto the same bounded top leaves
    room on that top, on some side, for the gap and the other end (its narrower side)."""
    sup = cand.support
    implied = engine.plan.implied.get(other)
    if sup is None or not sup.bounded or implied is None or implied.supporters != (sup.host,):
        return True
    need = gap + float(min(engine.items[other].geom.size[:2]))
    lo, hi = _local_box(sup, cand)
    walls = [_local_box(sup, p) for p in sup.blockers]  # a sofa's arms and backrest
    for a in (0, 1):
        for sign in (1, -1):
            strip_lo, strip_hi = lo.copy(), hi.copy()
            if sign > 0:
                strip_lo[a], strip_hi[a] = hi[a], hi[a] + need
            else:
                strip_lo[a], strip_hi[a] = lo[a] - need, lo[a]
            if strip_lo[a] < sup.lo2[a] - 1e-9 or strip_hi[a] > sup.hi2[a] + 1e-9:
                continue
            if not any(np.all(np.minimum(strip_hi, whi) - np.maximum(strip_lo, wlo) > 1e-3) for wlo, whi in walls):
                return True
    return False


def _local_box(sup, box):
    """The world footprint (lo, hi) of a candidate or a piece in the support's frame (its box there)."""
    corners = np.array([[x, y] for x in (box.lo[0], box.hi[0]) for y in (box.lo[1], box.hi[1])])
    local = (corners - sup.pos[:2]) @ sup.rot[:2, :2]
    return local.min(0), local.max(0)


def _sides(axis, sign):
    return [(a, g) for a in (0, 1) for g in (-1, 1)] if axis is None else [(axis, sign)]


def _inside_room(sup, lo, hi, axis: int, sign: int, length: float) -> bool:
    """Is there `length` of the surface beyond the box on world side (axis, sign)? The side is
    turned into the surface's frame: a desk facing a window is turned half round."""
    d = np.zeros(2)
    d[axis] = sign
    local = sup.rot[:2, :2].T @ d
    a = int(np.argmax(np.abs(local)))
    if local[a] > 0:
        return bool(hi[a] + length <= sup.hi2[a])
    return bool(lo[a] - length >= sup.lo2[a])


def _strip_free(engine, cand, axis: int, sign: int, length: float, host) -> bool:
    """Nothing stands in the strip beside the candidate, and in a room the strip is inside it (a
    bed packed into the corner leaves no room for the nightstand on its right, docs/architecture.md §13)."""
    lo, hi = cand.lo.copy(), cand.hi.copy()
    if sign > 0:
        lo[axis], hi[axis] = cand.hi[axis], cand.hi[axis] + length
    else:
        lo[axis], hi[axis] = cand.lo[axis] - length, cand.lo[axis]
    if engine.room is not None and not engine.room.inside(lo, hi):
        return False
    return not engine.grid.overlapping(lo, hi, 1e-3, {host})


def _plan_gap(cand, body) -> float:
    """Distance in plan between two boxes (0 when they overlap on XY)."""
    dx = max(0.0, float(body.lo[0] - cand.hi[0]), float(cand.lo[0] - body.hi[0]))
    dy = max(0.0, float(body.lo[1] - cand.hi[1]), float(cand.lo[1] - body.hi[1]))
    return float(np.hypot(dx, dy))


def _is_support(registry, edge) -> bool:
    return registry.is_support(edge.relation)


def _inside(registry, edge) -> bool:
    spec = registry.get(edge.relation)
    return spec is not None and spec.support == "inside"
