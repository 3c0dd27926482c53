"""Stage resolve: SceneIR → SceneGraph — instances per count, instance edges, roots and components.

Mapping a relation between multi-count objects onto instances (dependent count N, supporter
count M): N == M pairs them index-wise ("on each desk a lamp"); M == 1 sends all to it;
otherwise round-robin. `between x x` on one object names two different instances of it; a
grouping relation (`groups`: around) keeps every dependent on the supporter's first instance, so
the circle is one circle. A relation of arity 0 (a scene region) gives an edge with no supporters.
"""

from __future__ import annotations

from ..cycles import find_cycles
from ..diagnostics import Note, Sink
from ..ir import ROOM_PARTS, Relation, SceneIR, SceneObject
from ..relations import Registry
from .graph import Edge, Instance, SceneGraph


def resolve(ir: SceneIR, sink: Sink, registry: Registry) -> SceneGraph:
    """Build the SceneGraph of `ir`; errors (cycles, unknown ids) go to `sink`."""
    objects = {o.id: o for o in ir.objects}
    instances = {inst.key: inst for o in ir.objects for inst in _instances_of(o)}
    relations = [r for r in ir.relations if _usable(r, objects, sink, registry)]
    _report_cycles(ir, relations, sink)
    edges = [e for r in relations for e in _edges_of(r, objects, sink, registry)]
    graph = SceneGraph(
        instances=instances,
        edges=edges,
        settings=ir.settings,
        room=ir.room,
        uses_parts=any(_part(s, objects) for r in relations for s in r.supporters),
    )
    graph.roots = roots_of(graph)
    graph.components = components_of(graph)
    return graph


def key_of(object_id: str, n: int) -> str:
    return f"{object_id}#{n}"


def _instances_of(o: SceneObject) -> list[Instance]:
    sentence = o.comment.strip() if o.comment else None
    return [
        Instance(
            key=key_of(o.id, n),
            object_id=o.id,
            noun=o.noun,
            instance=n,
            attributes=o.attributes,
            at=o.at,
            yaw=o.yaw,
            source=o.source,
            sentence=sentence,
        )
        for n in range(1, max(o.count, 0) + 1)
    ]


def _usable(r: Relation, objects: dict[str, SceneObject], sink: Sink, registry: Registry) -> bool:
    """The checker rejects these before resolve runs; resolve stays safe on an unchecked IR."""
    missing = [i for i in [r.dependent, *r.supporters] if i not in objects and not _part(i, objects)]
    if missing:
        sink.error(f"relation '{r.relation}' names undeclared object '{missing[0]}'", r.source, code="undefined-id")
        return False
    spec = registry.get(r.relation)
    if spec is None:
        sink.error(f"unknown relation '{r.relation}'", r.source, code="unknown-relation")
        return False
    if len(r.supporters) != spec.arity:
        sink.error(
            f"relation '{r.relation}' takes {spec.arity} supporter(s), got {len(r.supporters)}", r.source, code="arity"
        )
        return False
    return True


def _part(id_: str, objects: dict[str, SceneObject]) -> bool:
    """A room part id (docs/architecture.md §13) names the room's wall, corner, floor or ceiling, never an instance."""
    return id_ in ROOM_PARTS and id_ not in objects


def _cycles(ir: SceneIR, relations: list[Relation]) -> list[list[Relation]]:
    """The checker's cycle finder over the usable relations, plus self-relations (which the
    checker reports on their own), in declaration order of their first dependent."""
    order = {o.id: i for i, o in enumerate(ir.objects)}
    usable = ir.model_copy(update={"relations": relations})
    cycles = [[e.relation for e in c] for c in find_cycles(usable)]
    cycles += [[r] for r in relations if r.dependent in r.supporters]
    return sorted(cycles, key=lambda c: order.get(c[0].dependent, len(order)))


def _report_cycles(ir: SceneIR, relations: list[Relation], sink: Sink) -> None:
    for cycle in _cycles(ir, relations):
        chain = ", ".join(f"{r.dependent} {r.relation} {' '.join(r.supporters)}" for r in cycle)
        notes = [Note(f"edge {r.dependent} {r.relation} {' '.join(r.supporters)}", r.source) for r in cycle]
        sink.error(
            f"cycle of relations: {chain}; placement needs an order, so remove or change one of them",
            cycle[0].source,
            code="cycle",
            notes=notes,
        )


def pick(i: int, n_dep: int, n_sup: int) -> int:
    """0-based supporter instance for 0-based dependent instance `i` (the module docstring's rule)."""
    if n_sup == n_dep:
        return i
    if n_sup == 1:
        return 0
    return i % n_sup


def _edges_of(r: Relation, objects: dict[str, SceneObject], sink: Sink, registry: Registry) -> list[Edge]:
    n_dep = objects[r.dependent].count
    counts = [1 if _part(s, objects) else objects[s].count for s in r.supporters]
    if len(r.supporters) == 2 and r.supporters[0] == r.supporters[1]:
        if counts[0] < 2:
            sink.error(
                f"'{r.relation} {r.supporters[0]} {r.supporters[1]}' needs two different objects, "
                f"but '{r.supporters[0]}' has one instance",
                r.source,
                code="arity",
            )
            return []
        # Consecutive pairs: between the two sofas → (sofa#1, sofa#2).
        pairs = [(i % (counts[0] - 1), i % (counts[0] - 1) + 1) for i in range(n_dep)]
        return [
            Edge(
                key_of(r.dependent, i + 1),
                r.relation,
                (key_of(r.supporters[0], a + 1), key_of(r.supporters[0], b + 1)),
                r.source,
            )
            for i, (a, b) in enumerate(pairs)
        ]
    spec = registry.get(r.relation)
    grouped = spec is not None and spec.groups  # all dependents gather round one supporter instance
    out = []
    for i in range(n_dep):
        if grouped:
            sups = tuple(key_of(s, 1) for s in r.supporters)
        else:
            # A part id stays as it is: the layout places against the room's frame, not an instance.
            sups = tuple(
                s if _part(s, objects) else key_of(s, pick(i, n_dep, m) + 1) for s, m in zip(r.supporters, counts)
            )
        out.append(Edge(key_of(r.dependent, i + 1), r.relation, sups, r.source))
    return out


def roots_of(graph: SceneGraph) -> list[str]:
    """Instances with no relation of their own, in declaration order."""
    dependents = {e.dependent for e in graph.edges}
    return [k for k in graph.instances if k not in dependents]


def components_of(graph: SceneGraph) -> list[list[str]]:
    """Weakly connected components, each in declaration order, ordered by their first instance."""
    parent = {k: k for k in graph.instances}

    def find(k: str) -> str:
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    position = {k: i for i, k in enumerate(graph.instances)}
    for e in graph.edges:
        for s in e.supporters:
            if s not in parent:  # a room part joins nothing: the room holds every component
                continue
            a, b = find(e.dependent), find(s)
            if a != b:
                # The earlier-declared instance stays the representative: stable component order.
                if position[a] < position[b]:
                    parent[b] = a
                else:
                    parent[a] = b
    groups: dict[str, list[str]] = {}
    for k in graph.instances:
        groups.setdefault(find(k), []).append(k)
    return sorted(groups.values(), key=lambda g: position[g[0]])
