"""Relation registry: the vocabulary of spatial relations, loaded from the `avdtc.relations` entry points.

The grammar has one generic relation form; names are looked up here (docs/architecture.md §3, §5). The
standard library in `stdlib_relations/` registers itself through the same entry-point group a
third-party package uses. Relation modules import nothing heavy at module level, so loading the
registry keeps `avdtc check` fast.

A relation describes itself: what the layout, the resolver and the English front end need to
know about it is a field of `RelationSpec` (its side, inverse, how it supports, whether its
dependents form one group, whether it orients them), never a test of its name in the core.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from importlib import metadata
from typing import TYPE_CHECKING, Any, Literal, Protocol

if TYPE_CHECKING:  # only for the type checker: the registry loads without numpy or the layout
    import random

    import numpy as np

    from .layout.boxes import Box
    from .layout.context import Body, Candidate, Item
    from .layout.rotation import Quat
    from .layout.support import Support
    from .resolve.graph import Edge

ENTRY_POINT_GROUP = "avdtc.relations"
NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")

# Words the scene language uses as keywords; a relation may not take one of these names.
RESERVED = frozenset(
    {
        "scene",
        "room",
        "seed",
        "distance",
        "jitter",
        "ground",
        "assets",
        "color",
        "colour",
        "size",
        "dims",
        "material",
        "model",
        "at",
        "yaw",
    }
)
# Keywords the grammar also reads as a relation call when an id follows: `at desk` calls the
# relation of that name, `at 1m 2m 0m` stays the pin (docs/architecture.md §3). A relation may take
# one of these names.
CALL_KEYWORDS = frozenset({"at"})

SupportKind = Literal["top", "inside", "below", "hanging"]
SUPPORT_KINDS: tuple[str, ...] = ("top", "inside", "below", "hanging")
Side = tuple[int, int]  # (axis, sign): axis 0 is X (left −, right +), 1 is Y (front −, back +)
ANY_SIDE = "any"  # `side` of a relation that takes whichever side of its supporter is free (beside)
SideSpec = Side | Literal["any"]
# How a relation reads against a room part or a thing on a wall (docs/architecture.md §13), the
# values of `RelationSpec.wall_reading`; see its docstring.
WallReading = Literal["mount", "back", "face", "across", "below", "near", "along", "end"]
WALL_READINGS: tuple[str, ...] = ("mount", "back", "face", "across", "below", "near", "along", "end")
# The readings that fix the dependent's turn at a wall (its back or front to it, its length along it or across it).
TURNING_READINGS = frozenset({"mount", "back", "face", "across", "along", "end"})
Cell = tuple[
    int | None, int | None
]  # a scene region's thirds: (0 left, 1 middle, 2 right | None, 0 front … 2 back | None)


class PlacementContext(Protocol):
    """What a `place` hook may call on its `ctx` (implemented by `layout.context.PlaceContext`)."""

    settings: Any
    memo: dict

    def body(self, key: str) -> Body: ...
    def box(self, key: str) -> Box: ...
    def item(self, key: str) -> Item: ...
    def placed_near(self, key: str) -> list[str]: ...
    def yaw(self, key: str) -> float: ...
    @property
    def ground(self) -> Support: ...
    def surface(self, key: str) -> Support: ...
    def cavity(self, key: str) -> Support: ...
    def levels(self, key: str, item: Item) -> list[Support]: ...
    def group(self, edge: Edge) -> list[str]: ...
    def spec(self, relation: str) -> RelationSpec | None: ...
    def side_of(self, edge: Edge) -> Side | None: ...
    def stage(self) -> tuple[tuple[float, float], tuple[float, float]] | None: ...
    def room_interior(self) -> tuple[tuple[float, float], tuple[float, float]] | None: ...
    @property
    def c_d(self) -> float: ...
    @property
    def c_r(self) -> float: ...
    def jitter(self, rng: random.Random) -> float: ...
    def distance(self, dep: float, sup: float) -> float: ...
    def min_gap(self, a: str, b: str) -> float: ...
    def orient(self, item: Item, yaw_deg: float) -> Quat: ...
    def extents(self, item: Item, q: Quat, frame: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]: ...
    def half_in(self, item: Item, q: Quat, support: Support) -> np.ndarray: ...
    def pose(
        self, item: Item, q: Quat, cx: float, cy: float, bottom: float, support: Support | None, **flags: Any
    ) -> Candidate: ...
    def poser(self, item: Item, q: Quat) -> Callable[..., Candidate]: ...
    def fits(self, item: Item, cand: Candidate) -> bool: ...
    def lift(self, key: str, dz: float, rests: bool) -> None: ...


class PlaceHook(Protocol):
    """`place(ctx, item, edge, rng)`: candidate poses for `item` standing in `edge.relation` to the
    placed bodies `edge.supporters`, best first; the engine keeps the first admissible one."""

    def __call__(self, ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterable[Candidate]: ...


class HoldsHook(Protocol):
    """`holds(d, sups, group=None, tol=0.02)`: the geometric predicate on world boxes. `sups` are the
    supporters' boxes (for a relation of arity 0, the one box of the stage it is read against);
    `group` holds every dependent's box for a grouping relation (around), None for one candidate."""

    def __call__(self, d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool: ...


@dataclass(frozen=True)
class RelationSpec:
    """One spatial relation: its name, English phrases, arity, what it means to the core, its hooks.

    * `arity` — number of supporters: 1, 2 (the dependent stands between the two: the layout keeps
      room between them), or 0 (a scene region, read against the stage: docs/architecture.md §15).
    * `support` — how it holds the dependent up, or None: "top" (on a surface), "inside" (on a
      container's inner floor), "below" (under it: the supporter may be lifted), "hanging" (in the
      air above it). An object has at most one supporting relation (docs/architecture.md §6's linguistic cycle),
      and supporting relations are the chains along which boxes may overlap (docs/architecture.md §5).
    * `side` — a side relation's side of the supporter's box, (axis, sign): left_of is (0, −1),
      right_of (0, +1), in_front_of (1, −1), behind (1, +1); `ANY_SIDE` for whichever side is free
      (beside). A side relation without hooks gets the standard side placement and predicate.
    * `inverse` — the relation the supporter then stands in to the dependent (left_of ↔ right_of;
      beside ↔ beside); the layout places a root that way when a dependent waits for it, and the
      front end reads "its right" after "left of" as the other side of the same reference.
    * `own_frame` — a fixed side read in the supporter's own frame, not the viewer's, when the
      supporter's orientation is explicit (docs/architecture.md §14: in_front_of and behind).
    * `orients` — it turns the dependent explicitly (facing, against, opposite): the dependent's
      orientation is then explicit, so `own_frame` relations to it are read in its frame.
    * `groups` — all dependents of one supporter object form one group around its first instance,
      placed together and judged together (around).
    * `region` — for a scene region (arity 0): the third of the stage its dependent's centre is in,
      (column, row): column 0, 1, 2 is the left, middle, right third along X, row 0, 1, 2 the
      front, middle, back third along Y, None either way (on_left is (0, None), in_centre (1, 1)).
      The stage is the room's interior, else the extent of what stands on the ground (docs/architecture.md §15).
      A region without hooks gets the standard region placement and predicate.
    * `wall_reading` — how it reads when its supporter is a room part (a wall, a corner, the
      ceiling) or a thing mounted on a wall (docs/architecture.md §13): "mount" (on or set into the
      wall, hanging from the ceiling: "a picture on the wall", "a window in the left wall"),
      "back" (on the floor, its back to the wall, touching it: against), "face" (its front turned
      to the wall: facing), "across" (facing the wall from at least 0.3 m: opposite), "below" (under
      a thing on a wall: on the floor by that wall, below it, along it: "a desk under the
      window"), "along" / "end" (on the floor within 0.6 m of the wall, its long side along the
      wall / across it: parallel_to, perpendicular_to), or "near" (the default: on the floor within
      0.6 m of the wall, its front into the room: beside, left of, a plug-in's relation). All but
      "near" and "below" fix its turn.
    * `place`, `holds` — the layout's placement hook and the geometric predicate (docs/architecture.md §5, §7).
    """

    name: str
    phrases: tuple[str, ...]
    arity: int = 1
    support: SupportKind | None = None
    doc: str = ""
    place: PlaceHook | None = field(default=None, compare=False)
    holds: HoldsHook | None = field(default=None, compare=False)
    # An explicit turn (facing, against): orient(ctx, item, edge, centre_xy) -> yaw in degrees or
    # None; it wins over the rotation heuristic of whichever relation proposed the spot (docs/architecture.md §14).
    orient: Callable[..., Any] | None = field(default=None, compare=False)
    module: str = ""
    side: SideSpec | None = None
    inverse: str | None = None
    own_frame: bool = False
    orients: bool = False
    groups: bool = False
    region: Cell | None = None
    wall_reading: WallReading = "near"

    def __post_init__(self) -> None:
        if not NAME_RE.match(self.name):
            raise ValueError(f"relation name {self.name!r} must match {NAME_RE.pattern}")
        if self.name in RESERVED and self.name not in CALL_KEYWORDS:
            raise ValueError(f"relation name {self.name!r} is a keyword of the scene language")
        if self.arity < 0:
            raise ValueError(f"relation {self.name!r}: arity must not be negative")
        if self.support is False:  # plug-ins written before `support` said how: False meant none
            object.__setattr__(self, "support", None)
        if self.support is not None and self.support not in SUPPORT_KINDS:
            raise ValueError(
                f"relation {self.name!r}: support must be one of {', '.join(SUPPORT_KINDS)} or None, "
                f"not {self.support!r}"
            )
        if self.side is not None and self.side != ANY_SIDE and not _is_side(self.side):
            raise ValueError(
                f"relation {self.name!r}: side must be (axis, sign) with axis 0 or 1 and sign -1 or 1, "
                f"or {ANY_SIDE!r}, not {self.side!r}"
            )
        if self.side is not None and (self.arity != 1 or self.support is not None):
            raise ValueError(f"relation {self.name!r}: a side relation has one supporter and does not support it")
        if self.inverse is not None and not NAME_RE.match(self.inverse):
            raise ValueError(f"relation {self.name!r}: inverse {self.inverse!r} is not a relation name")
        if self.wall_reading not in WALL_READINGS:
            raise ValueError(
                f"relation {self.name!r}: wall_reading must be one of {', '.join(WALL_READINGS)}, "
                f"not {self.wall_reading!r}"
            )
        if self.region is not None:
            if self.arity != 0 or len(self.region) != 2 or not all(t in (None, 0, 1, 2) for t in self.region):
                raise ValueError(
                    f"relation {self.name!r}: region must be (column, row) of 0, 1, 2 or None, "
                    f"on a relation of arity 0, not {self.region!r}"
                )
            object.__setattr__(self, "region", tuple(self.region))
            if self.place is None:
                object.__setattr__(self, "place", _region_place)
            if self.holds is None:
                object.__setattr__(self, "holds", _RegionHolds(self.region))
        if self.side is not None:
            object.__setattr__(
                self, "side", self.side if self.side == ANY_SIDE else (int(self.side[0]), int(self.side[1]))
            )
            if self.place is None:
                object.__setattr__(self, "place", _side_place)
            if self.holds is None:
                object.__setattr__(self, "holds", _SideHolds(self.side, self.own_frame))

    @property
    def fixed_side(self) -> Side | None:
        """The side of a fixed-side relation (left_of …), None for beside and non-side relations."""
        return self.side if isinstance(self.side, tuple) else None


def _is_side(side: object) -> bool:
    return isinstance(side, tuple) and len(side) == 2 and side[0] in (0, 1) and side[1] in (-1, 1)


def _side_place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterable[Candidate]:
    """The default `place` of a side relation: the standard side placement (layout.placing)."""
    from .layout.placing import side_place

    return side_place(ctx, item, edge, rng)


@dataclass(frozen=True)
class _SideHolds:
    """The default `holds` of a side relation: the standard side predicate for its spec's side."""

    side: SideSpec
    own_frame: bool

    def __call__(self, d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
        from .layout.predicates import side_holds

        return side_holds(self.side, self.own_frame, d, sups[0], tol)


def _region_place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterable[Candidate]:
    """The default `place` of a scene region: spots in its third of the stage (layout.regions)."""
    from .layout.regions import region_spots

    spec = ctx.spec(edge.relation)
    return region_spots(ctx, item, spec.region if spec is not None else (None, None), rng)


@dataclass(frozen=True)
class _RegionHolds:
    """The default `holds` of a scene region: the centre in its third of the stage box `sups[0]`."""

    region: Cell

    def __call__(self, d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
        from .layout.regions import in_thirds

        return not sups or in_thirds(d, sups[0], self.region, tol)


class RegistryError(Exception):
    """A plugin that cannot be loaded or that clashes with another."""


STDLIB_PACKAGE = "stdlib_relations"


class Registry:
    """Relation name → spec, and English phrase → relation name for the front end."""

    def __init__(self, specs: Iterable[RelationSpec] = ()) -> None:
        self._specs: dict[str, RelationSpec] = {}
        self._answers: dict[tuple, object] = {}  # phrases() and the choices by meaning, per registry state
        self.problems: list[str] = []  # plugins that failed to load, reported by the CLI
        for spec in specs:
            self.register(spec)

    def register(self, spec: RelationSpec) -> None:
        if spec.name in self._specs and self._specs[spec.name] is not spec:
            raise RegistryError(
                f"relation {spec.name!r} is registered twice "
                f"({self._specs[spec.name].module or '?'} and {spec.module or '?'})"
            )
        self._specs[spec.name] = spec
        self._answers.clear()

    def get(self, name: str) -> RelationSpec | None:
        return self._specs.get(name)

    def __contains__(self, name: object) -> bool:
        return name in self._specs

    def __iter__(self) -> Iterator[RelationSpec]:
        return iter(self._specs.values())

    def names(self) -> list[str]:
        return sorted(self._specs)

    def phrases(self) -> list[tuple[str, str]]:
        """(phrase, relation name) pairs, longest phrase first, so "on the left side of" wins over `on`."""
        key = ("phrases",)
        if key not in self._answers:
            pairs = {(p.lower(), s.name) for s in self._specs.values() for p in s.phrases}
            self._answers[key] = sorted(pairs, key=lambda pr: (-len(pr[0].split()), -len(pr[0]), pr[0]))
        return list(self._answers[key])

    def one_word_phrases(self) -> frozenset[str]:
        """The phrases that are one word ("on", "beside"), for the front end's checks of a word."""
        key = ("one word",)
        if key not in self._answers:
            self._answers[key] = frozenset(p for p, _ in self.phrases() if " " not in p)
        return self._answers[key]

    def derived(self, key: str, make: Callable[[Registry], Any]) -> Any:
        """`make(self)`, made once per registry state: a table built from the relations (the front
        end's phrase matcher), dropped when a relation is registered."""
        memo = ("derived", key)
        if memo not in self._answers:
            self._answers[memo] = make(self)
        return self._answers[memo]

    def first(self, test: Callable[[RelationSpec], bool]) -> RelationSpec | None:
        """The relation that passes `test` — the standard library's before a plug-in's, then by name —
        for the front end's choices by meaning: what holds a thing inside, which relation is left."""
        hits = [s for s in self._specs.values() if test(s)]
        hits.sort(key=lambda s: (not s.module.startswith(STDLIB_PACKAGE), s.name))
        return hits[0] if hits else None

    def supporting(self, how: str) -> RelationSpec | None:
        """The relation that holds its dependent `how` (top, inside, below, hanging)."""
        key = ("support", how)
        if key not in self._answers:
            self._answers[key] = self.first(lambda s: s.support == how)
        return self._answers[key]

    def at_side(self, side: SideSpec) -> RelationSpec | None:
        """The relation on `side` of its supporter ((axis, sign), or ANY_SIDE)."""
        key = ("side", side)
        if key not in self._answers:
            self._answers[key] = self.first(lambda s: s.side == side)
        return self._answers[key]

    def is_support(self, name: str) -> bool:
        spec = self._specs.get(name)
        return spec is not None and spec.support is not None


def load_registry(extra: Iterable[RelationSpec] = ()) -> Registry:
    """Build a registry from every installed `avdtc.relations` entry point (the stdlib included)."""
    reg = Registry()
    seen: set[tuple[str, str]] = set()
    for ep in sorted(metadata.entry_points(group=ENTRY_POINT_GROUP), key=lambda e: (e.name, e.value)):
        if (ep.name, ep.value) in seen:  # the same distribution found twice on sys.path
            continue
        seen.add((ep.name, ep.value))
        try:
            spec = ep.load()
        except Exception as exc:  # noqa: BLE001 - a broken plugin must not take the compiler down
            reg.problems.append(f"relation plugin {ep.name!r} ({ep.value}) failed to load: {exc}")
            continue
        if not isinstance(spec, RelationSpec):
            reg.problems.append(f"relation plugin {ep.name!r} ({ep.value}) is not a RelationSpec")
            continue
        try:
            reg.register(spec)
        except RegistryError as exc:
            reg.problems.append(str(exc))
    if not any(s.module.startswith(STDLIB_PACKAGE) for s in reg):
        reg.problems.append(
            "the standard relation library is not registered: reinstall avdtc "
            "(pip install .) so its 'avdtc.relations' entry points exist"
        )
    for spec in extra:
        reg.register(spec)
    return reg
