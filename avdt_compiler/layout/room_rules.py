"""Stage layout: the room's house rules (docs/architecture.md §13) — everything inside the interior, a door's clear
zone kept free, a window's opening not covered — and where a root goes when the text leaves it free
(furniture with a back against a free wall, a picture on a wall, a pendant lamp on the ceiling)."""

from __future__ import annotations

from dataclasses import replace
from itertools import chain

from ..ir import WALLS
from ..resolve.graph import Edge
from .room import WALL_AXES, WALL_PREFERENCE, Opening, along_axis, inward_yaw, is_backed, is_opening, is_part
from .room_place import ceiling_spots, floor_spots, floor_wall_spots, mount_spots

DOOR_ZONE = 0.9  # the clear depth in front of a door
WINDOW_ZONE = 0.35  # the depth in front of a window that nothing taller than its sill covers
FLAT = 0.03  # things this low (a rug) may lie in a door's zone
SUNK = 0.25  # how far a window or a door may reach into its wall


def admissible(engine, item, cand) -> bool:
    """Inside the interior, out of door zones and window openings (unless the text relates it to
    that door or window, directly or through what it rests on)."""
    frame = engine.room
    opening = is_opening(item.kind)
    if not frame.inside(cand.lo, cand.hi, SUNK if opening else 0.0):
        return False
    if opening:
        return True
    for op in frame.openings:
        if op.key == item.key or _relates(engine, item, op.key):
            continue
        zone = zone_of(frame, op)
        if op.kind == "door" and float(cand.hi[2] - cand.lo[2]) < FLAT:
            continue
        if op.kind == "window" and float(cand.hi[2]) <= op.bottom + 0.02:
            continue
        if all(min(zone[1][a], float(cand.hi[a])) - max(zone[0][a], float(cand.lo[a])) > 0.01 for a in range(3)):
            return False
    return True


def zone_of(frame, op: Opening):
    """(lo, hi) of the clear zone in front of an opening: a door's width × 0.9 m up to its top, a
    window's width × 0.35 m from its sill to its top."""
    axis, sign = WALL_AXES[op.wall]
    a = along_axis(op.wall)
    plane = frame.plane(op.wall)
    depth = DOOR_ZONE if op.kind == "door" else WINDOW_ZONE
    lo, hi = [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
    lo[a], hi[a] = op.lo, op.hi
    lo[axis], hi[axis] = sorted((plane, plane - sign * depth))
    lo[2], hi[2] = (0.0, max(op.top, 1.0)) if op.kind == "door" else (op.bottom, op.top)
    return lo, hi


def _relates(engine, item, key: str, depth: int = 0) -> bool:
    """Does the item name `key` in a relation, or rest on something that does?"""
    if depth > 20:
        return False
    for e in item.edges:
        if key in e.supporters:
            return True
    for e in item.edges:
        spec = engine.registry.get(e.relation)
        if spec is not None and spec.support:
            for s in e.supporters:
                if s in engine.items and _relates(engine, engine.items[s], key, depth + 1):
                    return True
    return False


def record_opening(engine, body) -> None:
    """A placed window or door cuts its opening into the nearest wall."""
    if not is_opening(body.kind):
        return
    frame = engine.room
    w = frame.nearest_wall(body.lo, body.hi)
    a = along_axis(w)
    kind = "door" if body.kind.name == "door" or float(body.lo[2]) <= 0.05 else "window"
    frame.openings.append(
        Opening(w, float(body.lo[a]), float(body.hi[a]), float(body.lo[2]), float(body.hi[2]), kind, body.key)
    )


def openings_on_walls(items, sink) -> None:
    """A window or a door the text puts on the ceiling or the floor ("a window in the ceiling")
    goes on a wall instead, with a warning at the relation (docs/architecture.md §13: windows and
    doors are objects on a wall)."""
    for item in items.values():
        if not is_opening(item.kind):
            continue
        for n, e in enumerate(item.edges):
            part = e.supporters[0] if e.supporters else ""
            if part not in ("ceiling", "floor"):
                continue
            if item.instance.instance == 1:  # said once per object, however many instances
                sink.warning(
                    f"a {item.kind.name} is set into a wall, not into the {part}: "
                    f"'{item.instance.object_id}' goes on a wall instead",
                    e.source if e.source is not None else item.instance.source,
                    code="layout-opening-on-wall",
                )
            item.edges[n] = replace(e, supporters=("wall",) + tuple(e.supporters[1:]))


def _hung_on(item, registry) -> list:
    """Its relations that hold it up in the air above something, when it names no room part."""
    if any(e.supporters and is_part(e.supporters[0]) for e in item.edges):
        return []
    return [e for e in item.edges if (spec := registry.get(e.relation)) is not None and spec.support == "hanging"]


def _at_wall(items, key: str) -> bool:
    """Does `key` stand at a wall: the text relates it to one, or it is free and its kind backs
    onto a free wall (a basin, a sofa)?"""
    item = items.get(key)
    if item is None:
        return False
    if not item.edges:
        return is_backed(item.kind) or mounts(item) == "wall"
    return any(e.supporters and e.supporters[0] in WALLS + ("wall",) for e in item.edges)


def _wall_thing(items, key: str) -> bool:
    """Is `key` a thing that belongs on a wall by its kind (a window, a door, a picture)?"""
    item = items.get(key)
    return item is not None and mounts(item) == "wall"


def _beside_only(item, items, registry) -> bool:
    """Does the text relate a wall thing (a window, a picture) only to other things, never by
    resting it on a floor-standing one: "a window behind the sofa", "a picture next to the
    door", "curtains on the window" (a thing on a wall rests on nothing)?"""
    if not item.edges or mounts(item) != "wall":
        return False
    for e in item.edges:
        if not e.supporters or is_part(e.supporters[0]):
            return False
        spec = registry.get(e.relation)
        if spec is None or spec.support == "hanging":
            return False  # above something: the rule above decides
        if spec.support and not all(_wall_thing(items, s) for s in e.supporters):
            return False  # a picture on the table stands on it
    return True


def hung_variant(item, items, registry) -> str:
    """In a room, the kind a thing becomes when the text only hangs it above something: from the
    ceiling (a lamp above the table is a pendant lamp), else on the wall behind what it is above
    when that stands at a wall (a mirror above the basin is a wall mirror); "" otherwise."""
    hung = _hung_on(item, registry)
    if not hung:
        return ""
    kind = item.kind
    if getattr(kind, "ceiling_variant", ""):
        return kind.ceiling_variant
    if getattr(kind, "wall_variant", "") and all(_at_wall(items, s) for e in hung for s in e.supporters):
        return kind.wall_variant
    return ""


def implied_mounts(items, registry) -> None:
    """In a room, a thing that hangs on a wall or from the ceiling by its kind (a wall mirror, a
    pendant lamp) and that the text only puts above something ("a basin with a mirror above it")
    hangs there, from the ceiling or on the wall of what it is above when that stands at a wall,
    not in the air (docs/architecture.md §13)."""
    mount = registry.first(lambda s: s.wall_reading == "mount" and s.support == "top")
    if mount is None:
        return
    for item in items.values():
        if _beside_only(item, items, registry):
            # on the wall, found beside what it names: its wall mount proposes, its other
            # relations choose ("a window behind the sofa" is in the sofa's wall at its sill)
            item.edges.insert(0, Edge(item.key, mount.name, ("wall",), item.edges[0].source))
            continue
        hung = _hung_on(item, registry)
        if not hung:
            continue
        kind = item.kind
        if getattr(kind, "ceiling_mount", False):
            part = "ceiling"
        elif getattr(kind, "wall_mount", False) and all(_at_wall(items, s) for e in hung for s in e.supporters):
            part = "wall"
        else:
            continue
        item.edges.append(Edge(item.key, mount.name, (part,), hung[0].source))


def mounts(item) -> str | None:
    """Where a free thing of this kind belongs in a room: "wall" (thin hanging things: pictures,
    mirrors, a wall clock), "ceiling" (pendant lamps), or None (the floor)."""
    kind = item.kind
    if is_opening(kind) or getattr(kind, "wall_mount", False):
        return "wall"
    if getattr(kind, "ceiling_mount", False):
        return "ceiling"
    if not kind.hangs:
        return None
    thin = min(item.geom.size[0], item.geom.size[1]) < 0.2
    return "wall" if thin else "ceiling"


def root_spots(engine, item):
    """Candidates for a free root in the room, best first."""
    place = mounts(item)
    walls = _free_walls_first(engine)
    if place == "wall":
        return chain.from_iterable(mount_spots(engine, item, w) for w in walls)
    if place == "ceiling":
        return ceiling_spots(engine, item)
    if is_backed(item.kind) and item.instance.yaw is None:
        return chain(
            chain.from_iterable(floor_wall_spots(engine, item, w, (0.002, 0.02), inward_yaw(w), 3.0) for w in walls),
            floor_spots(engine, item),
        )
    return floor_spots(engine, item)


def _free_walls_first(engine) -> list[str]:
    """Walls in the order of preference, the least occupied first (a second wardrobe takes another wall)."""
    frame = engine.room
    used = {w: 0.0 for w in WALL_PREFERENCE}
    for b in engine.bodies.values():
        w = frame.nearest_wall(b.lo, b.hi)
        if abs(frame.wall_gap(w, b.lo, b.hi)) <= 0.05 and b.lo[2] <= 0.05:
            used[w] += float(b.hi[along_axis(w)] - b.lo[along_axis(w)]) / frame.dims[along_axis(w)]
    order = list(WALL_PREFERENCE)
    return sorted(order, key=lambda w: (w == "wall_front", round(used[w], 1)))
