"""Scene IR: the typed contract between the English front end and the scene compiler (docs/architecture.md §1, §4).

Both `nlp.extract` and `dsl.parse` produce a `SceneIR`; `dsl.format` prints it as canonical
`.scene` text. Equality compares content only: source spans say where a node came from (an
English text or a `.scene` file) and are ignored by `==`, so `parse(format(ir)) == ir`.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field, model_validator

IR_VERSION = 1
DEFAULT_DISTANCE = 1.7  # c_d of the paper's distance heuristic
DEFAULT_JITTER_DEG = 15.0  # c_r of the paper's rotation heuristic (Fig. 9)
MAX_COUNT = 10000

# Fields that locate a node in its source, or only lay it out there (a blank line above it);
# they never take part in equality.
_LOCATION_FIELDS = frozenset({"source", "id_span", "noun_span", "count_span", "blank_before"})


class Span(BaseModel):
    """Half-open range [start, end) of code-point offsets into the decoded source text."""

    model_config = ConfigDict(frozen=True)
    start: int = Field(ge=0)
    end: int = Field(ge=0)


class Node(BaseModel):
    """Base of IR nodes: equality ignores location fields (docs/architecture.md §1)."""

    model_config = ConfigDict(extra="forbid", validate_assignment=False)

    def _content(self) -> dict[str, Any]:
        out = {}
        for name in type(self).model_fields:
            if name in _LOCATION_FIELDS:
                continue
            value = getattr(self, name)
            if isinstance(value, Node):
                value = value._content()
            elif isinstance(value, list):
                value = [v._content() if isinstance(v, Node) else v for v in value]
            out[name] = value
        return out

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Node) or type(other) is not type(self):
            return NotImplemented
        return self._content() == other._content()

    __hash__ = None  # mutable models are not hashable


class Attributes(Node):
    """Optional appearance and size of an object; `None` means 'not said'."""

    color: str | None = None
    size: str | None = None  # a size word: small, large, tiny, huge, ...
    dimensions: tuple[float, float, float] | None = None  # width (x), depth (y), height (z) in metres
    material: str | None = None
    model: str | None = None  # an explicit model override (catalog kind or asset name)

    def is_empty(self) -> bool:
        return all(getattr(self, f) is None for f in type(self).model_fields)


class SceneObject(Node):
    """One declared object: `count` instances of the same noun."""

    id: str
    noun: str  # the English lemma as written ("couch" stays couch); compounds with a space
    count: int = 1
    attributes: Attributes = Field(default_factory=Attributes)
    at: tuple[float, float, float] | None = None  # pinned position (metres, world frame)
    yaw: float | None = None  # pinned yaw in degrees about +Z
    comment: str | None = None  # trailing comment of the object's line, without '#'
    comments_before: list[str] = Field(default_factory=list)  # full-line comments above it
    source: Span | None = None
    id_span: Span | None = None
    noun_span: Span | None = None  # the written noun (`: noun`), or None when implied by the id
    count_span: Span | None = None
    blank_before: bool = False  # a blank line separates it from the line above; `fmt` keeps it


class Relation(Node):
    """`dependent` stands in relation `relation` to `supporters` (two for `between`)."""

    dependent: str
    relation: str
    supporters: list[str]
    source: Span | None = None


class Settings(Node):
    """Scene-wide settings of the `scene` line; `None` means the default."""

    name: str | None = None
    seed: int | None = None
    distance: float | None = None  # c_d, default DEFAULT_DISTANCE
    jitter: float | None = None  # c_r in degrees, default DEFAULT_JITTER_DEG
    ground: tuple[float, float] | None = None  # ground size x, y in metres (default: fit the scene)
    assets: list[str] = Field(default_factory=list)  # asset folders, relative to the .scene file
    source: Span | None = None

    def is_default(self) -> bool:
        return self._content() == Settings()._content()

    @property
    def c_d(self) -> float:
        return DEFAULT_DISTANCE if self.distance is None else self.distance

    @property
    def c_r(self) -> float:
        return DEFAULT_JITTER_DEG if self.jitter is None else self.jitter


# The room's reserved part ids (a room's walls, corners, floor and ceiling, in the viewer frame):
# they may be named as supporters without a declaration, and naming one gives the scene a room.
# `wall` and `corner` are unspecific: the layout picks one, the same for relations naming it together.
WALLS = ("wall_back", "wall_left", "wall_right", "wall_front")
CORNERS = ("corner_back_left", "corner_back_right", "corner_front_left", "corner_front_right")
ROOM_PARTS = frozenset(WALLS + CORNERS + ("wall", "corner", "floor", "ceiling", "room"))


class Room(Node):
    """The scene's one room: its kind (the room noun: bedroom, kitchen, ...) and interior size
    W (x) × D (y) × H (z) in metres, `None` for the kind's default size."""

    noun: str = "room"  # "room" itself: a room of no particular kind (a part id named, no room noun)
    dims: tuple[float, float, float] | None = None
    comment: str | None = None  # trailing comment of the `room` line, without '#'
    comments_before: list[str] = Field(default_factory=list)  # full-line comments above it
    source: Span | None = None

    def is_implied(self) -> bool:
        """What naming a part id alone gives: no kind, no size, nothing a `room` line must say."""
        return self == Room()


def names_part(relations: list[Relation]) -> bool:
    """Whether a relation names one of the room's part ids, which gives the scene a room."""
    return any(s in ROOM_PARTS for r in relations for s in r.supporters)


class SceneIR(Node):
    """A whole scene: settings, objects in declaration order, relations grouped by dependent."""

    version: int = IR_VERSION
    settings: Settings = Field(default_factory=Settings)
    room: Room | None = None  # None: no room, the endless ground of an outdoor scene
    objects: list[SceneObject] = Field(default_factory=list)
    relations: list[Relation] = Field(default_factory=list)
    header: list[str] = Field(default_factory=list)  # comment lines before the first declaration
    footer: list[str] = Field(default_factory=list)  # comment lines after the last declaration

    @model_validator(mode="after")
    def _canonical_relation_order(self) -> SceneIR:
        # A .scene file writes relations on their dependent's line, so the canonical order is
        # "by dependent in declaration order, then as given": a stable sort keeps parse(format(ir))
        # equal to ir whatever order a producer appended relations in.
        order = {o.id: i for i, o in enumerate(self.objects)}
        self.relations.sort(key=lambda r: order.get(r.dependent, len(order)))
        return self

    @model_validator(mode="after")
    def _room_of_parts(self) -> SceneIR:
        # docs/architecture.md §13: naming a part id (`on wall`) gives the scene a room, declared or not; every
        # producer (the parser, the English front end, a JSON reader) gets the same IR that way.
        if self.room is None and names_part(self.relations):
            first = next(r for r in self.relations if any(s in ROOM_PARTS for s in r.supporters))
            self.room = Room(source=first.source)  # diagnostics about the room point at what made it
        return self

    def object(self, id_: str) -> SceneObject | None:
        return next((o for o in self.objects if o.id == id_), None)

    def relations_of(self, id_: str) -> list[Relation]:
        return [r for r in self.relations if r.dependent == id_]

    def to_json_dict(self) -> dict[str, Any]:
        """The JSON document of docs/architecture.md §4 (`--emit json`)."""
        doc: dict[str, Any] = {"version": self.version}
        if not self.settings.is_default():
            doc["settings"] = self.settings.model_dump(exclude={"source"}, exclude_defaults=True)
        doc["room"] = None if self.room is None else _room_json(self.room)
        doc["objects"] = [_object_json(o) for o in self.objects]
        doc["relations"] = [_relation_json(r) for r in self.relations]
        return doc


def _span_json(span: Span | None) -> dict[str, int] | None:
    return None if span is None else {"start": span.start, "end": span.end}


def _room_json(r: Room) -> dict[str, Any]:
    return {"noun": r.noun, "dims": None if r.dims is None else list(r.dims), "source": _span_json(r.source)}


def _object_json(o: SceneObject) -> dict[str, Any]:
    d: dict[str, Any] = {
        "id": o.id,
        "noun": o.noun,
        "count": o.count,
        "attributes": o.attributes.model_dump(exclude_none=True),
    }
    if "dimensions" in d["attributes"]:
        d["attributes"]["dimensions"] = list(d["attributes"]["dimensions"])
    if o.at is not None:
        d["at"] = list(o.at)
    if o.yaw is not None:
        d["yaw"] = o.yaw
    if o.comment is not None:
        d["comment"] = o.comment
    if o.source is not None:
        d["source"] = _span_json(o.source)
    return d


def _relation_json(r: Relation) -> dict[str, Any]:
    d: dict[str, Any] = {"dependent": r.dependent, "relation": r.relation, "supporters": list(r.supporters)}
    if r.source is not None:
        d["source"] = _span_json(r.source)
    return d


def json_schema() -> dict[str, Any]:
    """JSON Schema of the IR (`avdtc schema`)."""
    return SceneIR.model_json_schema()
