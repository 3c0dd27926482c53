"""Stage layout: SceneGraph → Layout (paper §4, docs/architecture.md §5, §7).

Each connected component is laid out on its own: pinned instances first, then its first root,
then dependents breadth-first (each from its supporters' final poses), and further roots next to
what is already there once something waits for them. A dependent's first relation proposes
candidate poses through its `place` hook; the engine keeps the first candidate that is
admissible (collision-free through the spatial grid, inside its support region) and satisfies
every relation's `holds`. Components are then set down one by one without overlap (Fig. 7).

Edit stability (docs/architecture.md §16): every instance draws from its own generator, seeded from the scene's
seed and its key, so its choices do not depend on how many draws the objects before it made; a
component with pins takes the place it would have without them (laid out once without its pins to
measure it), so pinning an object moves that object and what depends on it, nothing else.
"""

from __future__ import annotations

import hashlib
import heapq
import random

import numpy as np

from ..diagnostics import Sink
from ..relations import Registry
from ..resolve.graph import SceneGraph
from . import fallback
from .arrange import Arranger, ground_size
from .capacity import grow_containers
from .check import Checker
from .context import Body, Candidate, Item, PlaceContext
from .folding import fit_panels, fold_textiles
from .geometry import GeomCache
from .grid import Grid
from .order import plan
from .poses import Layout, Placed
from .regions import oriented, plan_stage, room_interior, stage_extent
from .resize import Resizer
from .room import along_axis, frame_for, is_opening, is_part, mounted_variant
from .room_place import backs_onto_wall
from .room_rules import hung_variant, implied_mounts, mounts, openings_on_walls, record_opening, root_spots
from .roots import AT_WALL, root_spot
from .rotation import matrix, normalised, yaw_quat
from .search import holds, search
from .support import GROUND, INSIDE, cavity_of, surface_of
from .warnings import Warnings

BIG_ROOT = 3.0  # a root this large (a house, a tree) is static: nothing should push it over


GROWTH_STEP = 1.25  # a room too small for its contents grows by this per try, up to room.MAX_GROWTH


def lay_out(graph: SceneGraph, catalog, seed: int, sink: Sink, registry: Registry) -> Layout:
    """Poses for every instance of `graph`; warnings (no free spot, …) go to `sink`. In a room
    whose contents do not fit, the layout is redone in a larger room (docs/architecture.md §13)."""
    frame = frame_for(graph.room, graph.uses_parts)
    if frame is None:
        return Engine(graph, catalog, seed, sink, registry).run()
    from .room_grow import grown_layout

    return grown_layout(lambda f, s: Engine(graph, catalog, seed, s, registry, f), frame, sink, GROWTH_STEP)


class Engine:
    def __init__(self, graph: SceneGraph, catalog, seed: int, sink: Sink, registry: Registry, room=None) -> None:
        self.graph, self.registry, self.sink, self.seed = graph, registry, sink, seed
        self.catalog = catalog
        self.room = room  # layout.room.RoomFrame, or None for the endless ground
        self.room_check = True  # off only while a spot is sought for what no longer fits the room
        self.overflow: list[str] = []  # instances that found no spot inside the room
        self.cramped: list[str] = []  # instances whose wall or corner had no room left for them
        # the two ends of a `between` whose wall was too short for both and the gap → its axis
        self.short_walls: dict[frozenset, set[int]] = {}
        self.short_axes: set[int] = set()  # axes along which such a between then found no spot
        self.rng = random.Random(seed)  # the generator of the instance being placed (see _rng_for)
        self.items = _items(graph, catalog, sink, registry)
        if room is not None:
            openings_on_walls(self.items, sink)  # a window "in the ceiling" goes on a wall
            implied_mounts(self.items, registry)  # "a mirror above the sink" hangs on the sink's wall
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
        self.use_pins = True  # False while a pinned component is measured without its pins
        self.frame = (0.0, 0.0)  # the offset its component will get: pins are placed at pin − frame
        self._frame_ext: list[float] | None = None  # XY bound of the component's unpinned bodies
        self._anchored: set[str] = set()  # its pins and their dependents

    # --- driver -----------------------------------------------------------------------------
    def run(self) -> Layout:
        if self.room is None:
            self._arrange_components()
        else:
            self._fill_room()
        self.warnings.flush(self.sink)
        placed = [self._placed(k) for k in self.graph.instances]
        ground = ground_size(self.bodies.values(), self.graph.settings, self.sink)
        return Layout(
            placed=placed,
            settings=self.graph.settings,
            seed=self.seed,
            ground=ground,
            room=self.room,
            cache=getattr(self.catalog, "derived", None),
        )

    def _fill_room(self) -> None:
        """In a room, every group shares the one floor (windows and doors first), in the room's frame."""
        comp = sorted((k for c in self.graph.components for k in c), key=self.order.get)
        self._fresh(comp, (0.0, 0.0))
        self._component(comp)
        from .room_reach import ensure_reachable

        for key in ensure_reachable(self):
            self.warnings.add("unreachable", None, key)

    def _arrange_components(self) -> None:
        """Outdoors, each component in its own frame, then set down beside the others (Fig. 7)."""
        arranger = Arranger()
        regional = [c for c in self.graph.components if any(self._regional(k) for k in c)]
        arranged = [c for c in self.graph.components if c not in regional]
        for n, comp in enumerate(self.graph.components):
            if comp in regional:
                continue
            pinned = any(self.items[k].instance.at is not None for k in comp)
            if pinned and len(arranged) == 1:
                # The one group to arrange stays in its own frame (the first group's offset is 0)
                # and no later group reads its slot: measuring it without its pins would change
                # nothing (a drag in `avdtc serve` pins an object of a scene that is one group).
                self._fresh(comp, (0.0, 0.0))
                self._component(comp)
                continue
            slot = self._measure(comp) if pinned else None
            self._fresh(comp, (0.0, 0.0))
            if not pinned:
                self._component(comp)
                slot = self.grid.extent()
            if slot is None:
                continue
            offset = arranger.offset(slot)
            if pinned:  # laid out for real, its pins placed where the offset will bring them back
                self._fresh(comp, offset)
                self._component(comp)
            d = np.array([offset[0], offset[1], 0.0])
            if offset[0] or offset[1]:
                for k in comp:
                    self._shift(self.bodies[k], d)
            arranger.occupy(f"#slot{n}", np.asarray(slot[0]) + d[:2], np.asarray(slot[1]) + d[:2])
            for k in comp:  # a pin may stand outside its slot: groups declared later keep clear of it
                if self.items[k].instance.at is not None:
                    arranger.occupy(k, self.bodies[k].lo, self.bodies[k].hi)
        if regional:
            # A scene region is read against the whole stage (docs/architecture.md §15): what has one is laid
            # out after the rest is arranged, in one grid with everything, and not moved again;
            # against a stage planned once with room for every region's objects.
            self._fresh([k for c in regional for k in c], (0.0, 0.0))
            for key, body in self.bodies.items():
                self.grid.insert(key, body.lo, body.hi)
            members = [self.items[k] for comp in regional for k in comp]
            self._planned = plan_stage(self.graph, self.registry, members, [b.box for b in self.bodies.values()])
            for comp in regional:
                self._component(comp)

    def _fresh(self, comp: list[str], frame: tuple[float, float]) -> None:
        self.grid = Grid(self.grid.cell)
        self.frame, self._frame_ext = frame, None
        # The pins and what depends on them, directly or not: they are not the component's frame.
        stack = [k for k in comp if self.pin_of(k) is not None]
        self._anchored = set()
        while stack:
            k = stack.pop()
            if k not in self._anchored:
                self._anchored.add(k)
                stack.extend(self.dependents_of.get(k, ()))

    def _measure(self, comp: list[str]):
        """The extent `comp` has without its pins; everything that trial left behind is undone."""
        memo, full, children = dict(self.ctx.memo), set(self._full), {k: list(v) for k, v in self.children.items()}
        saved = self.warnings.snapshot()
        self.use_pins = False
        self._fresh(comp, (0.0, 0.0))
        try:
            self._component(comp)
        finally:
            self.use_pins = True
        ext = self.grid.extent()
        for k in comp:
            self.bodies.pop(k, None)
            self.checker.forget(k)
        self.ctx.memo.clear()
        self.ctx.memo.update(memo)
        self._full, self.children = full, children
        self.warnings.restore(saved)
        return ext

    def frame_extent(self):
        """((x0, y0), (x1, y1)) of the component's unpinned bodies so far, or None: a component's
        first root stands at the origin of its frame even when pins were placed before it."""
        e = self._frame_ext
        return None if e is None else ((e[0], e[1]), (e[2], e[3]))

    def pin_of(self, key: str):
        """The instance's `at` pin, unless its component is being measured without pins."""
        return self.items[key].instance.at if self.use_pins else None

    def _rng_for(self, key: str) -> random.Random:
        """The instance's own generator: the same seed and key give the same draws, whatever was
        placed before (so an edit elsewhere does not reshuffle it)."""
        digest = hashlib.blake2b(f"{self.seed}\x00{key}".encode(), digest_size=8).digest()
        return random.Random(int.from_bytes(digest, "big"))

    def _support_edge(self, item: Item):
        """The relation that holds `item` up and can propose where (on, in, …), or None."""
        for e in item.edges:
            spec = self.registry.get(e.relation)
            if spec is not None and spec.support and spec.place is not None:
                return e
        return None

    def _component(self, comp: list[str]) -> None:
        todo = set(comp)
        for k in comp:  # pins first, except those that rest on something: after their support
            if self.pin_of(k) is not None and self._support_edge(self.items[k]) is None:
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
                # In a room, windows and doors go in first: the furniture keeps clear of them.
                depth[k] = 0 if self.room is not None and is_opening(self.items[k].kind) else 1
                heapq.heappush(heap, (depth[k], self.plan.priority[k], self.order[k], k))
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
        if self.room is not None:  # the room as laid out (it may have grown)
            return ((-self.room.W / 2, -self.room.D / 2), (self.room.W / 2, self.room.D / 2))
        return (
            room_interior(self.graph)
            or self._planned
            or stage_extent(self.graph, (b.box for b in self.bodies.values()))
        )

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
        self.rng = self._rng_for(item.key)
        if self.pin_of(item.key) is not None:
            self._pin(item, self._support_edge(item))
            return
        implied = item.key in self.plan.implied
        # A sibling of the same object with the same relations found no spot at all: neither will
        # this one (same model, nothing removed since), so skip straight to the fallback.
        full = (item.instance.object_id, tuple((e.relation, e.supporters) for e in item.edges))
        anchor_key = next((s for e in item.edges for s in e.supporters if not is_part(s)), None)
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
            anchor = next((self.bodies[s] for e in item.edges for s in e.supporters if not is_part(s)), None)
            sups = [s for e in item.edges for s in e.supporters]
            if sups and all(is_part(s) for s in sups):
                self.cramped.append(item.key)  # only the room's walls asked for: the room is too small
            if anchor is None and self.room is None:  # a scene region alone (arity 0): where a root goes
                chosen = root_spot(self, item)
            else:
                chosen = self._free_spot(
                    item,
                    lambda: fallback.nearest_free(self, item, anchor) if anchor is not None else self._room_root(item),
                )
            self.warnings.add("no-free-spot", first, item.key)
        if self.room is not None:
            self._note_short(item, chosen)
        self._accept(item, chosen)

    def _note_short(self, item: Item, chosen) -> None:
        """A `between` that does not hold where its ends stand on a wall too short for both and
        the gap, or stand at one wall too close for it: the room is short along that wall
        (layout.room_grow)."""
        for e in item.edges:
            axes = self.short_walls.get(frozenset(e.supporters)) or self._shared_wall_axes(e)
            if axes and (chosen is None or not holds(self, e, chosen)):
                self.short_axes |= axes

    def _shared_wall_axes(self, edge) -> set[int]:
        """The axis of the wall both ends of a `between` stand at ("a nightstand between the beds",
        the beds against the back wall): when the second end found room at that wall only closer
        than the gap (a window in the side wall kept it from its spot), the wall is short too."""
        if len(edge.supporters) != 2 or not all(s in self.bodies for s in edge.supporters):
            return set()
        boxes = [self.bodies[s] for s in edge.supporters]
        walls = {self.room.nearest_wall(b.lo, b.hi) for b in boxes}
        if len(walls) != 1:
            return set()
        w = walls.pop()
        if any(abs(self.room.wall_gap(w, b.lo, b.hi)) > AT_WALL for b in boxes):
            return set()
        return {along_axis(w)}

    def _place_root(self, item: Item) -> None:
        self.rng = self._rng_for(item.key)
        if self.room is None:
            self._accept(item, root_spot(self, item))
        else:
            self._accept(item, self._free_spot(item, lambda: self._room_root(item)))

    def _room_root(self, item: Item):
        """A free root in the room: what waits for it first (as outdoors), then the room's own
        defaults (against a wall, on a wall, from the ceiling, on the floor)."""
        from .fallback import first_free

        # a window or a picture goes on a wall, not onto the floor beside what waits for it
        got = None if mounts(item) == "wall" else root_spot(self, item, waiting_only=True)
        if got is not None:
            return got
        if item.key not in self.plan.corner_needs:
            return first_free(self, item, root_spots(self, item))
        from .search import corners_left

        first = None  # the sofa with a plant in the corner next to it: not packed into that corner
        for cand in root_spots(self, item):
            got = self.checker.admit(item, cand)
            if got is not None and corners_left(self, item, got):
                return got
            first = first or got
        return first

    def _free_spot(self, item: Item, find):
        """`find()`, else — the room is full — the same search outside the room's walls, noted as
        overflow so that the room grows."""
        got = find()
        if got is None and self.room is not None:
            self.overflow.append(item.key)
            self.room_check = False
            try:
                got = find() or root_spot(self, item)
            finally:
                self.room_check = True
        return got

    def _pin(self, item: Item, edge=None) -> None:
        """At its pin (in the component's frame); with a support relation, the pin gives x, y and
        the relation the height (`chair at 1m 1m 0 on bed` stands on the bed), or a warning says
        that the pin won because the relation cannot hold there."""
        self.rng = self._rng_for(item.key)
        inst = item.instance
        q = yaw_quat(inst.yaw or 0.0)
        rot = matrix(q)
        x, y, z = inst.at
        pos = np.array([x - self.frame[0], y - self.frame[1], z], dtype=float)
        lo, hi = item.geom.box(rot)
        cand = Candidate(q, rot, pos, pos + lo, pos + hi, GROUND if abs(pos[2] + lo[2]) < 1e-6 else None, static=True)
        if edge is not None:
            on = self._on_support(item, edge, cand)
            if on is None:
                self.warnings.add("pin-off-support", edge, item.key)
            else:
                cand = on
        if self.grid.overlapping(cand.lo, cand.hi, 1e-3, ignore=self._hosts(cand)):
            self.warnings.add("pin-overlap", None, item.key)
        self._accept(item, cand)

    def _on_support(self, item: Item, edge, cand: Candidate) -> Candidate | None:
        """`cand` moved to the height its support relation gives (the level of the relation's
        own first proposal), if every relation of `item` holds there; else None."""
        spec = self.registry.get(edge.relation)
        try:
            first = next(iter(spec.place(self.ctx, item, edge, self.rng)), None)
        except Exception as exc:  # a plugin hook that fails leaves the pin as written
            self.warnings.add_plugin(spec, exc, edge)
            return None
        if first is None:
            return None
        d = np.array([0.0, 0.0, float(first.lo[2] - cand.lo[2])])
        moved = Candidate(cand.q, cand.rot, cand.pos + d, cand.lo + d, cand.hi + d, first.support, static=cand.static)
        if (
            first.support is not None
            and first.support.bounded
            and not first.support.carries_pose(item.geom, moved.rot, moved.pos, "centre")
        ):
            return None
        if not all(holds(self, e, moved) for e in item.edges if all(s in self.bodies for s in e.supporters)):
            return None
        return moved

    @staticmethod
    def _hosts(cand: Candidate) -> tuple[str, ...]:
        sup = cand.support
        return () if sup is None or sup.host is None else (sup.host,)

    # --- bookkeeping --------------------------------------------------------------------------
    def _accept(self, item: Item, cand: Candidate) -> None:
        static = cand.static or item.instance.at is not None or item.instance.yaw is not None
        if not item.edges and (max(item.geom.size) >= BIG_ROOT or item.kind.hangs):
            static = True  # a house or a tree must not tip over; a wall shelf is fixed to its wall
        if cand.support is not None and cand.support.peaked:
            static = True  # on a ridge (three men on the roof): it would slide down the slope
        body = Body(
            item,
            normalised(cand.q),
            cand.rot,
            cand.pos,
            cand.lo,
            cand.hi,
            cand.support,
            static,
            cand.pieces_of,
            cand.keep,
        )
        self.bodies[item.key] = body
        self.grid.insert(item.key, body.lo, body.hi)
        if self.room is not None:
            record_opening(self, body)
            if not item.oriented and backs_onto_wall(self.room, body.lo, body.hi, body.rot, is_opening(item.kind)):
                # a fireplace the room stood against a wall: "in front of it" is its front (§14)
                item.oriented = True
        if item.key not in self._anchored:
            e, lo, hi = self._frame_ext, body.lo, body.hi
            self._frame_ext = (
                [float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])]
                if e is None
                else [
                    min(e[0], float(lo[0])),
                    min(e[1], float(lo[1])),
                    max(e[2], float(hi[0])),
                    max(e[3], float(hi[1])),
                ]
            )
        if cand.support is not None and cand.support.host is not None:
            self.children.setdefault(cand.support.host, []).append(item.key)

    def lift(self, key: str, dz: float, rests: bool) -> None:
        body = self.bodies[key]
        if self.room is not None:  # never through the ceiling: what hangs from it stays there
            dz = min(dz, max(0.0, self.room.H - max(float(self.bodies[k].hi[2]) for k in self._resting_on(key))))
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
        return Placed(
            instance=b.item.instance,
            model=b.item.model,
            position=pos,
            rotation=tuple(float(v) for v in b.q),
            static=b.static,
            keep_pose=b.keep,
        )


def _items(graph: SceneGraph, catalog, sink: Sink, registry: Registry) -> dict[str, Item]:
    """One model per IR object (its instances share it), one geometry per distinct model."""
    geoms = catalog.derived.setdefault("layout.geoms", GeomCache()) if hasattr(catalog, "derived") else GeomCache()
    models: dict[str, object] = {}
    edges: dict[str, list] = {}
    for e in graph.edges:
        edges.setdefault(e.dependent, []).append(e)
    items = {}
    for key, inst in graph.instances.items():
        model = models.get(inst.object_id)
        if model is None:
            model = catalog.model_for(inst.noun, inst.attributes, sink, inst.source)
            variant = "" if inst.attributes.model else mounted_variant(model.kind, edges.get(key, []), registry)
            if variant:  # a mirror on the wall is a wall mirror (docs/architecture.md §13)
                model = catalog.model_for(variant, inst.attributes, sink, inst.source)
            models[inst.object_id] = model
        items[key] = Item(key, inst, model, geoms.get(model), edges.get(key, []))
    if graph.room is not None or graph.uses_parts:
        for item in items.values():  # "a basin with a mirror above it": a wall mirror (docs/architecture.md §13)
            variant = "" if item.instance.attributes.model else hung_variant(item, items, registry)
            if variant:
                item.model = catalog.model_for(variant, item.instance.attributes, sink, item.instance.source)
                item.geom = geoms.get(item.model)

    resizer = Resizer(items, catalog, sink, geoms, registry)
    fold_textiles(resizer)  # first: a folded towel takes less room in a basket
    fit_panels(resizer)  # curtains share their window
    grow_containers(resizer, graph.settings.c_d)
    return items


def _hooked(registry, edge) -> bool:
    if edge.supporters and is_part(edge.supporters[0]):
        return True  # the room places against its parts (layout.room_place)
    spec = registry.get(edge.relation)
    return spec is not None and spec.place is not None


def _cell_size(items: dict[str, Item]) -> float:
    """About twice the median footprint: most boxes touch one to four cells."""
    sizes = sorted(it.geom.footprint() for it in items.values())
    if not sizes:
        return 1.0
    return float(min(4.0, max(0.1, 2 * sizes[len(sizes) // 2])))
