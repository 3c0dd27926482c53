"""Stage resolve: the SceneGraph value — instances, dependent → supporter edges, roots, components."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..ir import Attributes, Settings, Span


@dataclass(frozen=True)
class Instance:
    """One instance of an IR object (`apple x2` gives apple#1 and apple#2)."""

    key: str  # stable, unique: "<object id>#<instance>", e.g. "apple#2"
    object_id: str
    noun: str
    instance: int  # 1-based
    attributes: Attributes
    at: tuple[float, float, float] | None = None
    yaw: float | None = None  # degrees
    source: Span | None = None
    sentence: str | None = None  # the English sentence (or .scene line) it came from


@dataclass(frozen=True)
class Edge:
    """`dependent` (an instance key) stands in `relation` to `supporters` (instance keys; none for a
    scene region). The instance-level edge; `cycles.RelationEdge` is one IR relation's edge."""

    dependent: str
    relation: str
    supporters: tuple[str, ...]
    source: Span | None = None


@dataclass
class SceneGraph:
    instances: dict[str, Instance]  # in declaration order
    edges: list[Edge]
    settings: Settings
    roots: list[str] = field(default_factory=list)  # instances with no support/side edge of their own
    components: list[list[str]] = field(default_factory=list)  # weakly connected, in declaration order
    room: object | None = None  # the IR's Room (docs/architecture.md §13), None outdoors
    uses_parts: bool = False  # a relation names a room part id: the scene has a room even without a Room

    @property
    def has_room(self) -> bool:
        return self.room is not None or self.uses_parts

    def edges_of(self, key: str) -> list[Edge]:
        return [e for e in self.edges if e.dependent == key]

    def dependents_of(self, key: str) -> list[Edge]:
        return [e for e in self.edges if key in e.supporters]
