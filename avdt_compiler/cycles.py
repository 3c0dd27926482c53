"""Graph algorithms on the IR's relations (stages dsl and resolve): the dependent → supporter
graph and its cycles, which the checker reports in a `.scene` file and the resolver refuses
to place (docs/architecture.md §1: placement needs an order)."""

from __future__ import annotations

from dataclasses import dataclass

from .ir import Relation, SceneIR

MAX_CYCLES = 100  # a file with more is reported up to this many; fixing them shows the rest


@dataclass(frozen=True, eq=False)  # identity: two equal relations are still two edges
class RelationEdge:
    """One dependent → supporter edge of an IR relation between object ids (`between` gives two);
    not to be confused with `resolve.graph.Edge`, one relation between instances."""

    relation: Relation
    supporter: str

    @property
    def dependent(self) -> str:
        return self.relation.dependent


def find_cycles(ir: SceneIR, limit: int = MAX_CYCLES) -> list[list[RelationEdge]]:
    """Cycles of dependent → supporter edges over all relations (self-relations excluded).

    One cycle per strongly connected component and round; its closing edge is then set aside,
    so a component that holds several cycles yields them in later rounds. Each cycle starts at
    its earliest-declared object and is a shortest one through it, so reports are deterministic.
    """
    order = {o.id: i for i, o in reversed(list(enumerate(ir.objects)))}
    graph: dict[str, list[RelationEdge]] = {id_: [] for id_ in order}
    for r in ir.relations:
        for s in dict.fromkeys(r.supporters):
            if s != r.dependent and s in graph and r.dependent in graph:
                graph[r.dependent].append(RelationEdge(r, s))
    cycles: list[list[RelationEdge]] = []
    while len(cycles) < limit:
        components = [c for c in strongly_connected(graph) if len(c) > 1]
        if not components:
            break
        for comp in components[: limit - len(cycles)]:
            cycle = _shortest_cycle(min(comp, key=order.__getitem__), set(comp), graph)
            cycles.append(cycle)
            graph[cycle[-1].dependent].remove(cycle[-1])
    cycles.sort(key=lambda c: order[c[0].dependent])
    return cycles


def strongly_connected(graph: dict[str, list[RelationEdge]]) -> list[list[str]]:
    """Tarjan's algorithm, iterative (a 10,000-object chain must not hit the recursion limit)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    out: list[list[str]] = []
    for root in graph:
        if root in index:
            continue
        work = [(root, 0)]
        while work:
            node, i = work.pop()
            if i == 0:
                index[node] = low[node] = len(index)
                stack.append(node)
                on_stack.add(node)
            edges = graph[node]
            while i < len(edges) and edges[i].supporter in index:
                nxt = edges[i].supporter
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
                i += 1
            if i < len(edges):
                work.append((node, i + 1))
                work.append((edges[i].supporter, 0))
                continue
            if low[node] == index[node]:
                comp = []
                while True:
                    top = stack.pop()
                    on_stack.discard(top)
                    comp.append(top)
                    if top == node:
                        break
                out.append(comp)
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[node])
    return out


def _shortest_cycle(start: str, comp: set[str], graph: dict[str, list[RelationEdge]]) -> list[RelationEdge]:
    """Breadth-first from `start` back to it, inside one strongly connected component."""
    via: dict[str, RelationEdge] = {}
    frontier = [start]
    while frontier:
        nxt = []
        for node in frontier:
            for edge in graph[node]:
                s = edge.supporter
                if s == start:
                    path = [edge]
                    while path[0].dependent != start:
                        path.insert(0, via[path[0].dependent])
                    return path
                if s in comp and s not in via:
                    via[s] = edge
                    nxt.append(s)
        frontier = nxt
    raise AssertionError("a strongly connected component always has a cycle")
