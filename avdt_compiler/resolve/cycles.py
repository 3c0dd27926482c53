"""Stage resolve: find dependent → supporter cycles among IR objects (placement needs an order).

Tarjan's strongly connected components over the object-level relation graph, then one simple
cycle per component, so each cycle is reported once with the span of every edge on it.
"""

from __future__ import annotations

from ..ir import Relation


def find_cycles(order: list[str], relations: list[Relation]) -> list[list[Relation]]:
    """Cycles of the relation graph, each as the list of relations along it, in a stable order.

    `order` is the declaration order of object ids; it fixes which cycle and which start node is
    reported, so diagnostics are deterministic.
    """
    out: dict[str, list[tuple[str, Relation]]] = {o: [] for o in order}
    for rel in relations:
        if rel.dependent in out:
            for sup in dict.fromkeys(rel.supporters):  # `between x x` names one object once
                if sup in out:
                    out[rel.dependent].append((sup, rel))
    cycles = []
    for comp in _components(order, out):
        start = min(comp, key=order.index)
        cycle = _cycle_through(start, comp, out)
        if cycle:
            cycles.append(cycle)
    return cycles


def _components(order: list[str], out: dict[str, list[tuple[str, Relation]]]) -> list[set[str]]:
    """Strongly connected components that contain a cycle (more than one node, or a self-loop)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[set[str]] = []

    def visit(root: str) -> None:
        # Iterative Tarjan: a long chain of relations must not hit Python's recursion limit.
        work = [(root, iter(out[root]))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, it = work[-1]
            advanced = False
            for nxt, _ in it:
                if nxt not in index:
                    index[nxt] = low[nxt] = len(index)
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(out[nxt])))
                    advanced = True
                    break
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                comp = set()
                while True:
                    top = stack.pop()
                    on_stack.discard(top)
                    comp.add(top)
                    if top == node:
                        break
                if len(comp) > 1 or any(n == node for n, _ in out[node]):
                    found.append(comp)

    for node in order:
        if node not in index:
            visit(node)
    return sorted(found, key=lambda c: min(order.index(n) for n in c))


def _cycle_through(start: str, comp: set[str], out) -> list[Relation]:
    """A shortest cycle from `start` back to itself inside `comp` (breadth-first, stable)."""
    prev: dict[str, tuple[str, Relation]] = {}
    frontier = [start]
    seen = {start}
    while frontier:
        nxt_frontier = []
        for node in frontier:
            for nxt, rel in out[node]:
                if nxt not in comp:
                    continue
                if nxt == start:
                    path = [rel]
                    while node != start:
                        node, back = prev[node]
                        path.append(back)
                    return path[::-1]
                if nxt not in seen:
                    seen.add(nxt)
                    prev[nxt] = (node, rel)
                    nxt_frontier.append(nxt)
        frontier = nxt_frontier
    return []
