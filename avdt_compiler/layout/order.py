"""Stage layout: the plan before placing — implied supports, placement priority, and how much
room each instance's side-dependents will need (root spacing and the on-surface look-ahead)."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..ir import CORNERS, WALLS
from ..resolve.graph import Edge
from .rings import ring_needs

GAP = 0.04  # lateral gap the look-ahead reserves next to an object (the smallest side_spots uses)
SURFACES = ("top", "inside")  # support kinds whose surface a side relation's reference may join


@dataclass
class Plan:
    implied: dict[str, Edge] = field(default_factory=dict)  # root → the on/in edge it may take
    needs: dict[str, list[tuple[int | None, int, float]]] = field(default_factory=dict)
    reach: dict[str, float] = field(default_factory=dict)
    priority: dict[str, int] = field(default_factory=dict)
    max_reach: float = 0.0  # the largest reach of any instance
    gaps: dict[frozenset, float] = field(default_factory=dict)  # the two ends of a between → room for it
    gap_of: dict[str, list[tuple[str, float]]] = field(default_factory=dict)  # the same, by either end
    rings: dict[str, tuple[str, float]] = field(default_factory=dict)  # holder → (its support, ring reach)
    # supporter → (size, corners) of its side-dependents that also stand in a corner ("a plant in
    # the corner next to the sofa"): the supporter leaves such a corner free beside it
    corner_needs: dict[str, list[tuple[float, tuple[str, ...]]]] = field(default_factory=dict)


def plan(graph, items, registry) -> Plan:
    out = Plan()
    edges_of: dict[str, list[Edge]] = {}
    for e in graph.edges:
        edges_of.setdefault(e.dependent, []).append(e)
    out.implied = _implied(graph, edges_of, registry, items)
    out.priority = {
        k: _priority(edges_of.get(k) or ([out.implied[k]] if k in out.implied else []), registry)
        for k in graph.instances
    }
    out.needs, out.reach = _room(graph, items, registry, graph.settings.c_r)
    out.max_reach = max(out.reach.values(), default=0.0)
    out.rings = ring_needs(items, registry, graph.settings.c_d)  # chairs round the table, both on the rug
    for e in graph.edges:
        if len(e.supporters) == 2 and _arity(registry, e.relation) == 2:  # it stands between the two
            pair = frozenset(e.supporters)
            out.gaps[pair] = max(out.gaps.get(pair, 0.0), items[e.dependent].geom.footprint() + 0.2)
    out.corner_needs = _corner_needs(edges_of, items, registry)
    for pair, gap in out.gaps.items():
        a, b = sorted(pair)
        out.gap_of.setdefault(a, []).append((b, gap))
        out.gap_of.setdefault(b, []).append((a, gap))
    return out


def _corner_needs(edges_of, items, registry) -> dict[str, list[tuple[float, tuple[str, ...]]]]:
    out: dict[str, list[tuple[float, tuple[str, ...]]]] = {}
    for key, edges in edges_of.items():
        corners: tuple[str, ...] = ()
        for e in edges:
            part = e.supporters[0] if e.supporters else ""
            if part == "corner" or part in CORNERS:
                corners = CORNERS if part == "corner" else (part,)
        if not corners:
            continue
        size = float(max(items[key].geom.size[:2]))
        for e in edges:
            if is_side(e.relation, registry) and len(e.supporters) == 1 and e.supporters[0] in items:
                out.setdefault(e.supporters[0], []).append((size, corners))
    return out


def is_side(relation: str, registry) -> bool:
    """Not a supporting relation (side, group, between, ...): what the look-ahead keeps room for."""
    spec = registry.get(relation)
    return spec is not None and not spec.support


def _arity(registry, relation: str) -> int:
    spec = registry.get(relation)
    return spec.arity if spec is not None else -1


def _support(registry, relation: str) -> str | None:
    spec = registry.get(relation)
    return spec.support if spec is not None else None


def _side(registry, relation: str):
    spec = registry.get(relation)
    return spec.side if spec is not None else None


def _implied(graph, edges_of, registry, items) -> dict[str, Edge]:
    """ "A lamp on the desk, behind the laptop": the laptop, a root, goes onto the desk too (when
    its footprint is smaller than the desk's: a sofa does not go onto a stool)."""
    implied: dict[str, Edge] = {}
    for edges in edges_of.values():
        holding = next((e for e in edges if _support(registry, e.relation) in SURFACES), None)
        if holding is None:
            continue
        host = holding.supporters[0]
        if host not in items:  # on a wall: a room part, no surface to share
            continue
        for e in edges:
            if not is_side(e.relation, registry):
                continue
            for ref in e.supporters:
                if ref in implied or ref == host or edges_of.get(ref) or _reaches(host, ref, edges_of):
                    continue
                if not _smaller(items[ref].geom, items[host].geom):
                    continue
                implied[ref] = Edge(ref, holding.relation, (host,), e.source)
    if any(e.supporters and e.supporters[0] in _WALL_PARTS for edges in edges_of.values() for e in edges):
        _at_the_wall(edges_of, registry, items, implied)
    return implied


_WALL_PARTS = (*WALLS, "wall")
AT_WALL_READINGS = ("back", "near")  # against a wall, by it: what stands beside such a thing stands there too


def _at_the_wall(edges_of, registry, items, implied) -> None:
    """ "A guitar leans against the wall next to an amplifier": the amplifier, a free root the
    dependent stands beside (or left or right of: along a wall), stands at that wall too, in the
    same way (against it, by it; furniture with a back against it), unless its kind hangs on a
    wall or from the ceiling (docs/architecture.md §7, §13)."""
    from .room import is_backed, is_opening
    from .room_rules import mounts

    against = registry.first(lambda spec: spec.wall_reading == "back")

    for edges in edges_of.values():
        wall = next(
            (
                e
                for e in edges
                if e.supporters
                and e.supporters[0] in _WALL_PARTS
                and (spec := registry.get(e.relation)) is not None
                and spec.wall_reading in AT_WALL_READINGS
            ),
            None,
        )
        if wall is None:
            continue
        for e in edges:
            side = _side(registry, e.relation) if is_side(e.relation, registry) else None
            if side is None or (isinstance(side, tuple) and side[0] != 0):
                continue  # in front of / behind something at a wall is away from the wall
            for ref in e.supporters:
                item = items.get(ref)
                if item is None or ref in implied or edges_of.get(ref) or is_opening(item.kind) or mounts(item):
                    continue
                how = wall.relation
                if is_backed(item.kind) and against is not None:
                    how = against.name  # a cabinet by the wall stands with its back to it
                implied[ref] = Edge(ref, how, wall.supporters, e.source)


def _smaller(g, host) -> bool:
    a, b = sorted(g.size[:2])
    c, d = sorted(host.size[:2])
    return a < c and b < d


def _reaches(start: str, goal: str, edges_of) -> bool:
    """Does `start` depend on `goal`, directly or through a chain (a cycle if `goal` joined it)?"""
    stack, seen = [start], {start}
    while stack:
        k = stack.pop()
        if k == goal:
            return True
        for e in edges_of.get(k, ()):
            for s in e.supporters:
                if s not in seen:
                    seen.add(s)
                    stack.append(s)
    return False


def _priority(edges, registry) -> int:
    """Under first (a lift moves the supporter before anything rests on it; a rug goes down before
    the chairs that stand on it), then what rests on or in something, then side relations."""
    if not edges:
        return 0
    rel = edges[0].relation
    if _support(registry, rel) == "below":
        return 0
    return 1 if not is_side(rel, registry) else 2


FACING = {(0, -1): 90.0, (0, 1): -90.0, (1, -1): 180.0, (1, 1): 0.0}  # yaw that faces the supporter


def _depth(g, c_r: float, side=None) -> float:
    """Extent along the axis towards its supporter of a dependent facing it, turned by up to c_r
    either way (a round lamp stays as deep as it is, a box grows)."""
    from .rotation import matrix, yaw_quat

    sides = [side] if side is not None else list(FACING)
    best = 0.0
    for axis, sign in sides:
        for f in (-1.0, -0.5, 0.0, 0.5, 1.0):
            lo, hi = g.box(matrix(yaw_quat(FACING[(axis, sign)] + f * c_r)))
            best = max(best, float(hi[axis] - lo[axis]))
    return best


def _room(graph, items, registry, c_r: float):
    """needs[k]: (axis or None for any side, sign, length) its side-dependents take next to it;
    reach[k]: how far they stretch from it at most (for spacing roots apart)."""
    deps: dict[str, list[Edge]] = {}
    for e in graph.edges:
        if is_side(e.relation, registry):
            for s in e.supporters:
                deps.setdefault(s, []).append(e)
    needs: dict[str, list] = {}
    reach: dict[str, float] = {}

    def along(key: str, axis: int | None, sign: int, depth: int = 0) -> float:
        if depth > 50:  # long chains: the look-ahead is a preference, not a proof
            return 0.0
        best = 0.0
        for e in deps.get(key, ()):
            side = _side(registry, e.relation)
            if isinstance(side, tuple) and axis is not None and side == (axis, sign):
                g = items[e.dependent].geom  # it faces its supporter: its depth lies along the axis
                best = max(best, _depth(g, c_r, side) + GAP + along(e.dependent, axis, sign, depth + 1))
        return best

    for key, edges in deps.items():
        out = []
        for e in edges:
            g = items[e.dependent].geom
            side = _side(registry, e.relation)
            if isinstance(side, tuple):
                out.append((side[0], side[1], _depth(g, c_r, side) + GAP + along(e.dependent, *side)))
            elif side is not None:  # any free side (beside)
                out.append((None, 0, _depth(g, c_r) + GAP))
        needs[key] = out
        reach[key] = max([n[2] for n in out] + [float(items[e.dependent].geom.footprint()) + GAP for e in edges])
    return needs, reach
