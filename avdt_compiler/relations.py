"""Relation registry: the vocabulary of spatial relations, loaded from the `avdtc.relations` entry points.

The grammar has one generic relation form; names are looked up here (DESIGN §3, §5). The
standard library in `stdlib_relations/` registers itself through the same entry-point group a
third-party package uses. Relation modules import nothing heavy at module level, so loading the
registry keeps `avdtc check` fast.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from importlib import metadata
from typing import Any, Callable, Iterable

ENTRY_POINT_GROUP = "avdtc.relations"
NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")

# Words the scene language uses as keywords; a relation may not take one of these names.
RESERVED = frozenset({"scene", "room", "seed", "distance", "jitter", "ground", "assets",
                      "color", "colour", "size", "dims", "material", "model", "at", "yaw"})


@dataclass(frozen=True)
class RelationSpec:
    """One spatial relation: its name, English phrases, arity and the hooks of later stages.

    `support` marks the relations that hold a dependent up (on, in, under, above): an object has
    at most one, which is what makes a linguistic cycle (DESIGN §6). `place` and `holds` are the
    layout's placement hook and the geometric predicate on world boxes (DESIGN §5, §7).
    """

    name: str
    phrases: tuple[str, ...]
    arity: int = 1
    support: bool = False
    doc: str = ""
    place: Callable[..., Any] | None = field(default=None, compare=False)
    holds: Callable[..., Any] | None = field(default=None, compare=False)
    # An explicit turn (facing, against): orient(ctx, item, edge, centre_xy) -> yaw in degrees or
    # None; it wins over the rotation heuristic of whichever relation proposed the spot (DESIGN §14).
    orient: Callable[..., Any] | None = field(default=None, compare=False)
    module: str = ""

    def __post_init__(self) -> None:
        if not NAME_RE.match(self.name):
            raise ValueError(f"relation name {self.name!r} must match {NAME_RE.pattern}")
        if self.name in RESERVED:
            raise ValueError(f"relation name {self.name!r} is a keyword of the scene language")
        if self.arity < 1:
            raise ValueError(f"relation {self.name!r}: arity must be at least 1")


class RegistryError(Exception):
    """A plugin that cannot be loaded or that clashes with another."""


class Registry:
    """Relation name → spec, and English phrase → relation name for the front end."""

    def __init__(self, specs: Iterable[RelationSpec] = ()) -> None:
        self._specs: dict[str, RelationSpec] = {}
        self.problems: list[str] = []  # plugins that failed to load, reported by the CLI
        for spec in specs:
            self.register(spec)

    def register(self, spec: RelationSpec) -> None:
        if spec.name in self._specs and self._specs[spec.name] is not spec:
            raise RegistryError(f"relation {spec.name!r} is registered twice "
                                f"({self._specs[spec.name].module or '?'} and {spec.module or '?'})")
        self._specs[spec.name] = spec

    def get(self, name: str) -> RelationSpec | None:
        return self._specs.get(name)

    def __contains__(self, name: object) -> bool:
        return name in self._specs

    def __iter__(self):
        return iter(self._specs.values())

    def names(self) -> list[str]:
        return sorted(self._specs)

    def phrases(self) -> list[tuple[str, str]]:
        """(phrase, relation name) pairs, longest phrase first, so "on the left side of" wins over "on"."""
        pairs = [(p.lower(), s.name) for s in self._specs.values() for p in s.phrases]
        return sorted(set(pairs), key=lambda pr: (-len(pr[0].split()), -len(pr[0]), pr[0]))


def load_registry(extra: Iterable[RelationSpec] = ()) -> Registry:
    """Build a registry from every installed `avdtc.relations` entry point (the stdlib included)."""
    reg = Registry()
    seen: set[str] = set()
    for ep in sorted(metadata.entry_points(group=ENTRY_POINT_GROUP), key=lambda e: (e.name, e.value)):
        if (ep.name, ep.value) in seen:  # the same distribution found twice on sys.path
            continue
        seen.add((ep.name, ep.value))
        try:
            spec = ep.load()
        except Exception as exc:  # a broken plugin must not take the compiler down
            reg.problems.append(f"relation plugin {ep.name!r} ({ep.value}) failed to load: {exc}")
            continue
        if not isinstance(spec, RelationSpec):
            reg.problems.append(f"relation plugin {ep.name!r} ({ep.value}) is not a RelationSpec")
            continue
        try:
            reg.register(spec)
        except RegistryError as exc:
            reg.problems.append(str(exc))
    if "on" not in reg:
        reg.problems.append("the standard relation library is not registered: reinstall avdtc "
                            "(pip install .) so its 'avdtc.relations' entry points exist")
    for spec in extra:
        reg.register(spec)
    return reg
