"""Stage layout: the values a relation's placement hook works with — the item being placed, the
bodies already placed, candidate poses — and `PlaceContext`, the helpers a hook may call.

A hook has the signature `place(ctx, item, edge, rng) -> Iterable[Candidate]`: it proposes
poses, best first, for `item` (the dependent instance) standing in `edge.relation` to the placed
bodies `edge.supporters`. The engine validates each candidate (ground, support region, collisions
through the spatial grid, every relation's `holds`) and keeps the first that passes.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from .boxes import Box, front_of
from .geometry import Geom
from .rotation import Quat, is_upright, matrix, yaw_of, yaw_quat
from .support import GROUND, Support, cavity_of, surface_of


@dataclass
class Item:
    """An instance waiting to be placed: its model, geometry and relations."""

    key: str
    instance: object  # resolve.graph.Instance
    model: object  # catalog.model.ObjectModel
    geom: Geom
    edges: list = field(default_factory=list)  # its Edges, the first one chooses candidates
    oriented: bool = (
        False  # its orientation is explicit (docs/architecture.md §14): set by the engine from its relations
    )

    @property
    def kind(self):
        return self.model.kind

    @property
    def slender(self) -> bool:
        """Flowers, pens, spoons standing in a cup: taller than twice their width."""
        return self.geom.size[2] > 2 * self.geom.footprint()


@dataclass
class Body:
    """A placed instance: pose, world box, and what it rests on."""

    item: Item
    q: Quat
    rot: np.ndarray
    pos: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    support: Support | None  # None: in the air (hanging)
    static: bool = False
    shelter: tuple[str, ...] = ()  # bodies it stands under (tested piece by piece, not by box)
    keep: bool = False  # its pose is deliberate although not upright (see Candidate.keep)

    @property
    def key(self) -> str:
        return self.item.key

    @property
    def geom(self) -> Geom:
        return self.item.geom

    @property
    def kind(self):
        return self.item.kind

    @property
    def upright(self) -> bool:
        return is_upright(self.q)

    @property
    def box(self) -> Box:
        return Box.of(self.lo, self.hi, front_of(self.rot), self.item.oriented)

    @property
    def centre(self) -> np.ndarray:
        return (self.lo + self.hi) / 2


@dataclass
class Candidate:
    """A proposed pose for an item, with what the engine must check about it."""

    q: Quat
    rot: np.ndarray
    pos: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    support: Support | None  # what it rests on (None: hangs in the air)
    fit: str = "full"  # on a bounded support: "full" footprint inside, or only its "centre"
    pieces_of: tuple[str, ...] = ()  # bodies tested piece by piece instead of by box (under)
    stack: bool = False  # may settle onto flat things and, in a container, onto its other contents
    static: bool = False
    # A deliberate pose that is not upright (a flower leaning in a vase): physics keeps the body
    # near it, as it keeps an upright one standing, instead of letting it fall against the rim.
    keep: bool = False

    @property
    def box(self) -> Box:
        return Box.of(self.lo, self.hi, front_of(self.rot))

    def centre_xy(self) -> np.ndarray:
        return (self.lo[:2] + self.hi[:2]) / 2

    def raised(self, dz: float, support: Support | None = None) -> Candidate:
        d = np.array([0.0, 0.0, dz])
        return replace(
            self, pos=self.pos + d, lo=self.lo + d, hi=self.hi + d, support=self.support if support is None else support
        )


class PlaceContext:
    """Everything a placement hook may read or ask for; built by the engine per lay_out call."""

    def __init__(self, settings, engine) -> None:
        self.settings = settings
        self._engine = engine
        self.memo: dict = {}  # per-layout scratch space for hooks (e.g. an around circle's phase)

    # --- what is placed -------------------------------------------------------------------
    def body(self, key: str) -> Body:
        return self._engine.bodies[key]

    def box(self, key: str) -> Box:
        return self._engine.bodies[key].box

    def item(self, key: str) -> Item:
        """Any instance of the scene, placed or not (its model and geometry)."""
        return self._engine.items[key]

    def placed_near(self, key: str) -> list[str]:
        """Placed instances with a relation to `key` (what already occupies its sides)."""
        bodies = self._engine.bodies
        return [k for k in self._engine.dependents_of.get(key, ()) if k in bodies]

    def yaw(self, key: str) -> float:
        """Yaw in degrees of a placed body (0 for a tumbled one)."""
        b = self.body(key)
        return yaw_of(b.q) if b.upright else 0.0

    @property
    def ground(self) -> Support:
        return GROUND

    def surface(self, key: str) -> Support:
        return surface_of(self.body(key))

    def cavity(self, key: str) -> Support:
        return cavity_of(self.body(key))

    def levels(self, key: str, item: Item) -> list[Support]:
        """Where a side-dependent of `key` may stand, best first: the support `key` stands on,
        that support's own support, …, then the ground (the Fig. 14 fix). A hanging supporter
        keeps a hanging dependent at its height."""
        body = self.body(key)
        if body.support is None:
            if item.kind.hangs:
                return [Support("air", float(body.lo[2]))]
            return [GROUND]
        out, seen = [], set()
        sup = body.support
        while sup is not None and sup.host is not None and sup.host not in seen:
            seen.add(sup.host)
            host = self.body(sup.host)
            if host.kind.flat and host.support is not None and host.support.host is None:
                break  # a rug on the floor: stand on the floor, settling onto the rug where it lies
            out.append(sup)
            sup = host.support
        return out + [GROUND]

    def ring_reach(self, item: Item, support: Support) -> float | None:
        """How far from `item`'s centre the ring of its grouping dependents reaches when they stand
        on `support` with it (layout.rings: the chairs round the table on the rug), else None."""
        got = self._engine.plan.rings.get(item.key)
        return got[1] if got is not None and support.host == got[0] and support.bounded else None

    def group(self, edge) -> list[str]:
        """Dependents that share `edge`'s relation and supporters (an around circle), in order."""
        return self._engine.groups.get((edge.relation, edge.supporters), [edge.dependent])

    # --- what relations mean ------------------------------------------------------------------
    def spec(self, relation: str):
        """The registry's RelationSpec of `relation` (None for an unknown name)."""
        return self._engine.registry.get(relation)

    def side_of(self, edge) -> tuple[int, int] | None:
        """The world side (axis, sign) of the supporter a fixed-side relation puts its dependent
        on: the spec's `side`, turned into the supporter's own frame when the spec reads it there
        and the supporter's orientation is explicit (docs/architecture.md §14), snapped to the nearest box side."""
        from .predicates import snapped_side

        spec = self.spec(edge.relation)
        side = spec.fixed_side if spec is not None else None
        if side is None or not spec.own_frame or not edge.supporters:
            return side
        sup = self.body(edge.supporters[0])
        if not sup.item.oriented:
            return side
        return snapped_side(side, front_of(sup.rot))

    def stage(self) -> tuple[tuple[float, float], tuple[float, float]] | None:
        """((x0, y0), (x1, y1)): what a scene region (arity 0, docs/architecture.md §15) is read against — the
        room's interior when the scene has one, else the extent of what stands on the ground now
        (None when nothing does)."""
        return self._engine.stage()

    def room_interior(self) -> tuple[tuple[float, float], tuple[float, float]] | None:
        """The room's interior on XY when the scene has a room of known size (docs/architecture.md §13), else None."""
        room = self._engine.room
        if room is not None:
            return ((-room.W / 2, -room.D / 2), (room.W / 2, room.D / 2))
        from .regions import room_interior

        return room_interior(self._engine.graph)

    # --- the room (docs/architecture.md §13) ------------------------------------------------------------------
    @property
    def room(self):
        """The room's frame (layout.room.RoomFrame), or None outdoors."""
        return self._engine.room

    def on_wall(self, key: str) -> bool:
        """Is the placed `key` mounted on a wall or set into one (a picture, a window)?"""
        from .search import _on_wall

        return _on_wall(self._engine, key)

    def below_on_wall(self, item: Item, key: str):
        """Floor spots under something on a wall (a desk under the window): against that wall,
        along the thing, its front into the room."""
        from .room_place import below_wall_spots

        return below_wall_spots(self._engine, item, key)

    # --- heuristics ---------------------------------------------------------------------------
    @property
    def c_d(self) -> float:
        return self.settings.c_d

    @property
    def c_r(self) -> float:
        return self.settings.c_r

    def jitter(self, rng) -> float:
        """ξ·c_r in degrees, ξ uniform in [−1, 1] (the paper's untidy look)."""
        return rng.uniform(-1.0, 1.0) * self.c_r

    def distance(self, dep: float, sup: float) -> float:
        """H_dist = (dim_dep − dim_sup) / c_d when the dependent is bigger, else 0."""
        return max(0.0, (dep - sup) / max(self.c_d, 1e-6))

    def min_gap(self, a: str, b: str) -> float:
        """Room that must stay between `a` and `b` because something goes between them."""
        return self._engine.plan.gaps.get(frozenset((a, b)), 0.0)

    def orient(self, item: Item, yaw_deg: float) -> Quat:
        """The upright rotation of yaw `yaw_deg`, unless the user pinned the item's yaw."""
        pinned = item.instance.yaw
        return yaw_quat(pinned if pinned is not None else yaw_deg)

    # --- building candidates ------------------------------------------------------------------
    def extents(self, item: Item, q: Quat, frame: np.ndarray | None = None):
        """(lo, hi) box offsets of `item` turned by `q`, in world axes or in `frame`'s axes."""
        rot = matrix(q)
        if frame is not None:
            rot = frame.T @ rot
        return item.geom.box(rot)

    def half_in(self, item: Item, q: Quat, support: Support) -> np.ndarray:
        """Half extents on XY of `item` turned by `q`, measured in `support`'s host frame."""
        lo, hi = self.extents(item, q, support.rot if support.bounded else None)
        return (hi[:2] - lo[:2]) / 2

    def pose(
        self, item: Item, q: Quat, cx: float, cy: float, bottom: float, support: Support | None, **flags
    ) -> Candidate:
        """A candidate whose box is centred at (cx, cy) on XY with its bottom at `bottom`."""
        return self.poser(item, q)(cx, cy, bottom, support, **flags)

    def poser(self, item: Item, q: Quat):
        """`pose` for many spots of one rotation: the turned box is computed once."""
        rot = matrix(q)
        lo, hi = item.geom.box(rot)
        mid = (lo + hi) / 2

        def make(cx: float, cy: float, bottom: float, support: Support | None, **flags) -> Candidate:
            pos = np.array([cx - mid[0], cy - mid[1], bottom - lo[2]])
            return Candidate(q, rot, pos, pos + lo, pos + hi, support, **flags)

        return make

    def fits(self, item: Item, cand: Candidate) -> bool:
        """Would the engine admit `cand` now (free, inside its support)? For hooks that plan
        several dependents at once, like the around circle."""
        return self._engine.checker.admit(item, cand) is not None

    def lift(self, key: str, dz: float, rests: bool) -> None:
        """Raise `key` and everything resting on it by `dz` (an `under` dependent is taller than
        the room under it); it is made static unless it can rest on what goes under it."""
        self._engine.lift(key, dz, rests)
