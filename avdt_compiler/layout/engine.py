"""Stage layout: SceneGraph → Layout (paper §4, DESIGN §5, §7).

Each connected component is laid out on its own: pinned instances first, then its first root,
then dependents breadth-first (each from its supporters' final poses), and further roots next to
what is already there once something waits for them. A dependent's first relation proposes
candidate poses through its `place` hook; the engine keeps the first candidate that is
admissible (collision-free through the spatial grid, inside its support region) and satisfies
every relation's `holds`. Components are then set side by side without overlap (Fig. 7).
"""

from __future__ import annotations

import heapq
import random

import numpy as np

from ..diagnostics import Sink
from ..relations import Registry
from ..resolve.graph import SceneGraph
from . import fallback
from .arrange import arrange, ground_size
from .capacity import grow_containers
from .check import Checker
from .context import Body, Candidate, Item, PlaceContext
from .folding import fold_textiles
from .geometry import GeomCache
from .grid import Grid
from .model import Layout, Placed
from .order import plan
from .regions import oriented, plan_stage, room_interior, stage_extent
from .resize import Resizer
from .roots import root_spot
from .rotation import matrix, normalised, yaw_quat
from .search import search
from .support import GROUND, INSIDE, cavity_of, surface_of
from .warnings import Warnings

BIG_ROOT = 3.0  # a root this large (a house, a tree) is static: nothing should push it over


def lay_out(graph: SceneGraph, catalog, seed: int, sink: Sink, registry: Registry) -> Layout:
    """Poses for every instance of `graph`; warnings (no free spot, …) go to `sink`."""
    return Engine(graph, catalog, seed, sink, registry).run()


class Engine:
    def __init__(self, graph: SceneGraph, catalog, seed: int, sink: Sink, registry: Registry) -> None:
        self.graph, self.registry, self.sink, self.seed = graph, registry, sink, seed
        self.rng = random.Random(seed)  # the one generator every random choice draws from
        self.items = _items(graph, catalog, sink, registry)
        self.plan = plan(graph, self.items, registry)
        for key, edge in self.plan.implied.items():
            self.items[key].edges = [edge]
        for item in self.items.values():
            item.oriented = oriented(item, registry, graph)
        self.ctx = PlaceContext(graph.settings, self)
        self.bodies: dict[str, Body] = {}
        self.children: dict[str, list[str]] = {}  # support host → what rests on or in it
        self.groups: dict[tuple, list[str]] = {}
        self.dependents_of: dict[str, list[str]] = {}
        for e in graph.edges:
            self.groups.setdefault((e.relation, e.supporters), []).append(e.dependent)
        for item in self.items.values():
            for e in item.edges:
                for s in e.supporters:
                    self.dependents_of.setdefault(s, []).append(item.key)
        self.checker = Checker(self)
        self.warnings = Warnings(graph)
        self.grid = Grid(_cell_size(self.items))
        self.order = {k: i for i, k in enumerate(graph.instances)}
        self._full: set[tuple] = set()
        self._planned = None  # the stage of the scene regions, once planned (layout.regions.plan_stage)

    # --- driver -----------------------------------------------------------------------------
    def run(self) -> Layout:
        frames = []
        regional = [c for c in self.graph.components if any(self._regional(k) for k in c)]
        for comp in self.graph.components:
            if comp in regional:
                continue
            self.grid = Grid(self.grid.cell)
            self._component(comp)
            pinned = any(self.items[k].instance.at is not None for k in comp)
            frames.append((comp, self.grid.extent(), pinned))
        for comp, offset in arrange(frames):
            if offset is not None and (offset[0] or offset[1]):
                for k in comp:
                    self._shift(self.bodies[k], np.array([offset[0], offset[1], 0.0]))
        if regional:
            # A scene region is read against the whole stage (DESIGN §15): what has one is laid
            # out after the rest is arranged, in one grid with everything, and not moved again;
            # without a room, against a stage planned once with room for every region's objects.
            self.grid = Grid(self.grid.cell)
            for key, body in self.bodies.items():
                self.grid.insert(key, body.lo, body.hi)
            members = [self.items[k] for comp in regional for k in comp]
            self._planned = plan_stage(self.graph, self.registry, members, [b.box for b in self.bodies.values()])
            for comp in regional:
                self._component(comp)
        self.warnings.flush(self.sink)
        placed = [self._placed(k) for k in self.graph.instances]
        ground = ground_size(self.bodies.values(), self.graph.settings, self.sink)
        return Layout(placed=placed, settings=self.graph.settings, seed=self.seed, ground=ground)

    def _component(self, comp: list[str]) -> None:
        todo = set(comp)
        for k in comp:
            if self.items[k].instance.at is not None:
                self._pin(self.items[k])
                todo.discard(k)
        waiting = {k: {s for e in self.items[k].edges for s in e.supporters if s in todo} for k in todo}
        depth: dict[str, int] = {}
        heap: list[tuple] = []

        def release(done: str) -> None:
            for k in self.dependents_of.get(done, ()):
                if k in waiting and done in waiting[k]:
                    waiting[k].discard(done)
                    if not waiting[k]:
                        d = 1 + max((depth.get(s, 0) for e in self.items[k].edges for s in e.supporters), default=0)
                        depth[k] = d
                        heapq.heappush(heap, (d, self.plan.priority[k], self.order[k], k))

        for k in sorted(todo, key=self.order.get):
            if self.items[k].edges and not waiting[k]:  # everything it needs is pinned
                depth[k] = 1
                heapq.heappush(heap, (1, self.plan.priority[k], self.order[k], k))
        while todo:
            if heap:
                _, _, _, key = heapq.heappop(heap)
                if key not in todo:
                    continue
                self._place(self.items[key])
            else:
                key = self._next_root(todo, waiting)
                self._place_root(self.items[key])
            todo.discard(key)
            waiting.pop(key, None)
            release(key)

    def _regional(self, key: str) -> bool:
        """Does `key` have a relation to the scene itself (arity 0: a scene region)?"""
        return any(not e.supporters for e in self.items[key].edges)

    def stage(self) -> tuple[tuple[float, float], tuple[float, float]] | None:
        """What scene regions are read against: the room's interior, else the stage planned for
        them, else the extent of what stands on the ground (see layout.regions)."""
        return room_interior(self.graph) or self._planned or stage_extent(self.graph, (b.box for b in self.bodies.values()))

    def _next_root(self, todo: set[str], waiting: dict[str, set[str]]) -> str:
        """The root something already waits for, else the first root (declaration order); a root
        implied onto a surface whose host cannot come first is placed as a plain root."""
        roots = sorted((k for k in todo if not self.items[k].edges), key=self.order.get)
        needed = {s for k, w in waiting.items() if len(w) == 1 for s in w}
        for k in roots:
            if k in needed:
                return k
        if roots:
            return roots[0]
        return min(todo, key=self.order.get)

    # --- placing one item ---------------------------------------------------------------------
    def _place(self, item: Item) -> None:
        implied = item.key in self.plan.implied
        # A sibling of the same object with the same relations found no spot at all: neither will
        # this one (same model, nothing removed since), so skip straight to the fallback.
        full = (item.instance.object_id, tuple((e.relation, e.supporters) for e in item.edges))
        anchor_key = next((s for e in item.edges for s in e.supporters), None)
        if not implied and not any(_hooked(self.registry, e) for e in item.edges):
            # Only plugin relations without a placement hook: near the supporter, at its level
            # (a relation to the scene alone, arity 0: where a root would go).
            if anchor_key is None:
                self._place_root(item)
            else:
                self._accept(item, fallback.nearest_free(self, item, self.bodies[anchor_key]))
            return
        chosen = None if full in self._full else search(self, item, strict=implied)
        if chosen is None and not implied:
            self._full.add(full)
        if chosen is None and implied:
            self._place_root(item)  # it did not fit on that surface: an ordinary root after all
            return
        if chosen is None:
            first = item.edges[0]
            if anchor_key is None:
                chosen = root_spot(self, item)
            else:
                chosen = fallback.nearest_free(self, item, self.bodies[anchor_key])
            self.warnings.add("no-free-spot", first, item.key)
        self._accept(item, chosen)

    def _place_root(self, item: Item) -> None:
        self._accept(item, root_spot(self, item))

    def _pin(self, item: Item) -> None:
        inst = item.instance
        q = yaw_quat(inst.yaw or 0.0)
        rot = matrix(q)
        pos = np.array(inst.at, dtype=float)
        lo, hi = item.geom.box(rot)
        cand = Candidate(q, rot, pos, pos + lo, pos + hi, GROUND if abs(pos[2] + lo[2]) < 1e-6 else None,
                         static=True)
        if self.grid.overlapping(cand.lo, cand.hi, 1e-3):
            self.warnings.add("pin-overlap", None, item.key)
        self._accept(item, cand)

    # --- bookkeeping --------------------------------------------------------------------------
    def _accept(self, item: Item, cand: Candidate) -> None:
        static = cand.static or item.instance.at is not None or item.instance.yaw is not None
        if not item.edges and (max(item.geom.size) >= BIG_ROOT or item.kind.hangs):
            static = True  # a house or a tree must not tip over; a wall shelf is fixed to its wall
        body = Body(item, normalised(cand.q), cand.rot, cand.pos, cand.lo, cand.hi, cand.support, static,
                    cand.pieces_of, cand.keep)
        self.bodies[item.key] = body
        self.grid.insert(item.key, body.lo, body.hi)
        if cand.support is not None and cand.support.host is not None:
            self.children.setdefault(cand.support.host, []).append(item.key)

    def lift(self, key: str, dz: float, rests: bool) -> None:
        body = self.bodies[key]
        if dz <= 0 or body.item.instance.at is not None:
            return
        for k in self._resting_on(key):
            self._shift(self.bodies[k], np.array([0.0, 0.0, dz]))
        body.static = body.static or not rests

    def _resting_on(self, key: str) -> list[str]:
        out, stack = [], [key]
        while stack:
            k = stack.pop()
            out.append(k)
            stack.extend(self.children.get(k, ()))
        return out

    def _shift(self, body: Body, d: np.ndarray) -> None:
        in_grid = body.key in self.grid.boxes
        if in_grid:
            self.grid.remove(body.key)
        body.pos, body.lo, body.hi = body.pos + d, body.lo + d, body.hi + d
        sup = body.support
        if sup is not None and sup.host is not None and sup.host in self.bodies and sup.bounded:
            host = self.bodies[sup.host]
            body.support = cavity_of(host) if sup.mode == INSIDE else surface_of(host)
        self.checker.forget(body.key)
        if in_grid:
            self.grid.insert(body.key, body.lo, body.hi)

    def _placed(self, key: str) -> Placed:
        b = self.bodies[key]
        pos = tuple(float(v) + 0.0 for v in np.round(b.pos, 9))
        return Placed(instance=b.item.instance, model=b.item.model, position=pos,
                      rotation=tuple(float(v) for v in b.q), static=b.static, keep_pose=b.keep)


def _items(graph: SceneGraph, catalog, sink: Sink, registry: Registry) -> dict[str, Item]:
    """One model per IR object (its instances share it), one geometry per distinct model."""
    geoms = GeomCache()
    models: dict[str, object] = {}
    edges: dict[str, list] = {}
    for e in graph.edges:
        edges.setdefault(e.dependent, []).append(e)
    items = {}
    for key, inst in graph.instances.items():
        model = models.get(inst.object_id)
        if model is None:
            model = models[inst.object_id] = catalog.model_for(inst.noun, inst.attributes, sink, inst.source)
        items[key] = Item(key, inst, model, geoms.get(model), edges.get(key, []))

    resizer = Resizer(items, catalog, sink, geoms, registry)
    fold_textiles(resizer)  # first: a folded towel takes less room in a basket
    grow_containers(resizer)
    return items


def _hooked(registry, edge) -> bool:
    spec = registry.get(edge.relation)
    return spec is not None and spec.place is not None


def _cell_size(items: dict[str, Item]) -> float:
    """About twice the median footprint: most boxes touch one to four cells."""
    sizes = sorted(it.geom.footprint() for it in items.values())
    if not sizes:
        return 1.0
    return float(min(4.0, max(0.1, 2 * sizes[len(sizes) // 2])))
