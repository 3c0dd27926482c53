"""Stage layout: evaluate docs/architecture.md §5 on a Layout — every relation's `holds` hook on the tight world
boxes, nothing below the ground, no interpenetration — with the same math and the same per-object
reading as `../shared/tools/check_geometry.py` (all dependent instances hold against some
supporter instance). Tests and benchmarks use it; the compiler itself does not."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..ir import ROOM_PARTS
from .boxes import Box, box_of
from .predicates import TOL
from .regions import oriented, stage_box, stage_extent


@dataclass
class Report:
    held: int = 0
    total: int = 0
    failures: list[str] = field(default_factory=list)
    below_ground: list[str] = field(default_factory=list)
    overlaps: list[str] = field(default_factory=list)

    @property
    def clean(self) -> bool:
        return self.held == self.total and not self.below_ground and not self.overlaps

    def __str__(self) -> str:
        lines = [
            f"relations-hold {self.held}/{self.total}  below-ground {len(self.below_ground)}  "
            f"overlaps {len(self.overlaps)}"
        ]
        return "\n".join(lines + [f"  {m}" for m in self.failures + self.below_ground + self.overlaps])


def object_relations(graph) -> list[tuple[str, str, tuple[str, ...]]]:
    """The IR-level relations (dependent id, relation, supporter ids) behind the graph's edges."""
    seen: dict[tuple, None] = {}
    for e in graph.edges:
        dep = graph.instances[e.dependent].object_id
        sups = tuple(graph.instances[s].object_id if s in graph.instances else s for s in e.supporters)
        seen.setdefault((dep, e.relation, sups))
    return list(seen)


def oriented_objects(graph, registry) -> set[str]:
    """Object ids whose orientation is explicit (docs/architecture.md §14), from their relations."""
    from .context import Item

    edges: dict[str, list] = {}
    for e in graph.edges:
        edges.setdefault(e.dependent, []).append(e)
    out = set()
    for key, inst in graph.instances.items():
        item = Item(key, inst, None, None, edges.get(key, []))
        if oriented(item, registry, graph):
            out.add(inst.object_id)
    return out


def check_layout(layout, graph, registry, tol: float = TOL) -> Report:
    boxes: dict[str, list[Box]] = {}
    explicit = oriented_objects(graph, registry)
    for p in layout.placed:
        boxes.setdefault(p.instance.object_id, []).append(box_of(p, p.instance.object_id in explicit))
    room = getattr(layout, "room", None)  # the room as laid out (it may have grown)
    extent = (
        ((-room.W / 2, -room.D / 2), (room.W / 2, room.D / 2))
        if room is not None
        else stage_extent(graph, [b for bs in boxes.values() for b in bs])
    )
    rep = Report()
    for dep, rel, sups in object_relations(graph):
        spec = registry.get(rel)
        if spec is None or spec.holds is None:
            continue
        rep.total += 1
        if any(s not in boxes and s in ROOM_PARTS for s in sups):
            rep.total -= 1  # a room part: layout.room_place judges it, and check_rooms.py on the stage
            continue
        ds, ss = boxes.get(dep, []), [boxes.get(s, []) for s in sups]
        if spec.arity == 0:  # a scene region: against the stage (the room's interior or the ground's extent)
            stage = [stage_box(extent)] if extent is not None else []
            good = bool(ds) and all(spec.holds(d, stage, tol=tol) for d in ds)
        elif spec.groups:
            good = any(spec.holds(ds[0], [s], group=ds, tol=tol) for s in ss[0]) if ds else False
        elif len(sups) == 2:
            good = all(any(spec.holds(d, [a, b], tol=tol) for a in ss[0] for b in ss[1] if a is not b) for d in ds)
        else:
            good = all(any(spec.holds(d, [s], tol=tol) for s in ss[0]) for d in ds)
        if not spec.support:
            for d in ds:
                for s in (s for grp in ss for s in grp):
                    if all(d.overlap(s, k) > tol for k in range(3)):
                        rep.overlaps.append(f"{dep} {rel} {' '.join(sups)}: the boxes interpenetrate")
        rep.held += bool(good)
        if not good:
            rep.failures.append(
                f"{dep} {rel} {' '.join(sups)} does not hold: "
                f"dep {[_fmt(b) for b in ds]} sup {[_fmt(b) for b in (ss[0] if ss else [])]}"
            )
    for oid, bs in boxes.items():
        rep.below_ground += [
            f"{oid}[{i}] is below the ground ({b.lo[2]:.3f})" for i, b in enumerate(bs) if b.lo[2] < -tol
        ]
    rep.overlaps += _collisions(graph, boxes, registry)
    return rep


def _fmt(b: Box) -> list[float]:
    return [round(v, 3) for v in b.lo + b.hi]


def _collisions(graph, boxes: dict[str, list[Box]], registry) -> list[str]:
    """Pairs overlapping by more than 30 % of the smaller box, unless one stands on/in/under/above
    the other (directly or through a chain) or both are in the same container. All pairs, like
    the checker: meant for test scenes, not for the 5,000-object benchmark."""
    up: dict[str, set[str]] = {}
    inside: dict[str, set[str]] = {}
    for dep, rel, sups in object_relations(graph):
        spec = registry.get(rel)
        how = spec.support if spec is not None else None
        if how is not None:
            up.setdefault(dep, set()).update(sups)
        if how == "inside":
            inside.setdefault(dep, set()).update(sups)

    def ancestors(o: str) -> set[str]:
        seen, stack = set(), [o]
        while stack:
            for s in up.get(stack.pop(), ()):
                if s not in seen:
                    seen.add(s)
                    stack.append(s)
        return seen

    anc = {o: ancestors(o) for o in boxes}
    items = [(o, i, b) for o, bs in sorted(boxes.items()) for i, b in enumerate(bs)]
    out = []
    for a in range(len(items)):
        for b in range(a + 1, len(items)):
            (oa, ia, A), (ob, ib, B) = items[a], items[b]
            if oa != ob and (oa in anc[ob] or ob in anc[oa]):
                continue
            if inside.get(oa, set()) & inside.get(ob, set()):
                continue
            vol = 1.0
            for k in range(3):
                vol *= max(0.0, A.overlap(B, k))
            small = min(A.volume(), B.volume())
            if small > 0 and vol > 0.3 * small:
                out.append(f"{oa}[{ia}] and {ob}[{ib}] interpenetrate ({vol / small:.0%} of the smaller box)")
    return out
