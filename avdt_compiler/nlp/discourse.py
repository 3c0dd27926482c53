"""English front end: the discourse state that linking builds up — objects, relations, antecedents.

It lives for one `extract` call and is carried across chunks of a long text, so a pronoun or
an ordinal in chunk 7 still finds what chunk 6 introduced. Ids are readable and deterministic:
the noun with `_` for spaces, then `_2`, `_3`, … for further objects of the same noun. Every
relation added keeps the dependent → supporter graph acyclic (`would_cycle`), which is what lets
the linker dissolve linguistic cycles (paper Table 1, rule 6) before the IR is written.
"""

from __future__ import annotations

import functools
import re
import unicodedata
from dataclasses import dataclass, field

from ..ir import ROOM_PARTS, Span
from ..relations import RESERVED, Registry
from ..vocab.categories import is_kind_of


@dataclass
class Obj:
    """An object being built: `count` instances of one noun."""

    id: str
    noun: str
    count: int
    attrs: dict[str, str]
    span: Span
    comment: str
    last_seen: int = 0
    dependent_of: set[tuple[str, tuple[str, ...]]] = field(default_factory=set)  # its relation keys
    was_dependent: bool = False
    worn_by: str | None = None  # clothing a person wears ("a man in a red dress"): not an object
    part: bool = False  # a part of the room (`wall_back`): a supporter only, never written as an object
    owner: str = ""  # "the teacher's desk": who it belongs to; only that possessive names it again
    origin: str = ""  # the id of the group it was split out of ("two cups, one on the table"), or ""


@dataclass
class Rel:
    dependent: str
    name: str
    supporters: tuple[str, ...]
    span: Span

    @property
    def key(self) -> tuple[str, str, tuple[str, ...]]:
        return self.dependent, self.name, self.supporters


class Discourse:
    """Objects in declaration order, relations, and what pronouns and ordinals can refer to."""

    def __init__(self, registry: Registry) -> None:
        self.registry = registry
        self.objects: list[Obj] = []
        self.by_id: dict[str, Obj] = {}
        self.by_noun: dict[str, list[Obj]] = {}  # creation order: what ordinals count
        self._recent_by_noun: dict[str, dict[str, Obj]] = {}  # least recently mentioned first
        self._only_supporting: dict[str, dict[str, Obj]] = {}  # never a dependent yet, same order
        self._by_relation: dict[tuple[str, str, tuple[str, ...]], list[Obj]] = {}  # (noun, rel, sups)
        self._next_index: dict[str, int] = {}
        self.relations: list[Rel] = []
        self._keys: set[tuple[str, str, tuple[str, ...]]] = set()
        self._supporters: dict[str, set[str]] = {}  # dependent id -> supporter ids (graph edges)
        self._supported: set[str] = set()  # ids that support something
        self.clock = 0
        # (dependents, supporters, the relations that placed them) of the latest facts
        self.recent: list[tuple[list[Obj], list[Obj], frozenset[str]]] = []
        self.picked: set[str] = set()  # ids of the instances picked by an ordinal, "one" or "the other"
        self.parts: dict[str, Obj] = {}  # part id -> the room part as a supporter

    # ── objects ──────────────────────────────────────────────────────────────────────────────
    def new_object(
        self,
        noun: str,
        count: int,
        attrs: dict[str, str],
        span: Span,
        comment: str,
        after: Obj | None = None,
        number: int | None = None,
    ) -> Obj:
        obj = Obj(self._fresh_id(noun, number), noun, count, dict(attrs), span, comment)
        where = self.objects.index(after) + 1 if after is not None else len(self.objects)
        self.objects.insert(where, obj)
        self.by_id[obj.id] = obj
        group = self.by_noun.setdefault(noun, [])
        group.insert(group.index(after) + 1 if after is not None else len(group), obj)
        self._only_supporting.setdefault(noun, {})[obj.id] = obj
        self.touch(obj)
        return obj

    def _fresh_id(self, noun: str, number: int | None) -> str:
        base = identifier(noun)
        # a keyword, a relation or a room part id cannot name an object ("the wall of a house"):
        # its first is base_1, the next base_2 ("a brick wall and a blue wall")
        reserved = base in RESERVED or base in self.registry or base in ROOM_PARTS
        if number is not None and number >= 2 and f"{base}_{number}" not in self.by_id:
            return f"{base}_{number}"
        first = f"{base}_1" if reserved else base
        if first not in self.by_id:
            return first
        k = self._next_index.get(base, 2)
        while f"{base}_{k}" in self.by_id:
            k += 1
        self._next_index[base] = k + 1
        return f"{base}_{k}"

    def part(self, part_id: str) -> Obj:
        """The room part `part_id` as a supporter: not in `objects`, so never written out as one."""
        if part_id not in self.parts:
            self.parts[part_id] = Obj(part_id, part_id, 1, {}, Span(start=0, end=0), "", part=True)
        return self.parts[part_id]

    def all_parts(self, ids: tuple[str, ...]) -> bool:
        """Whether these supporters are all room parts: resting on a wall is no rival to other supports."""
        return bool(ids) and all(i in self.parts for i in ids)

    def touch(self, obj: Obj) -> None:
        """`obj` was just mentioned: it becomes the most recent of its noun."""
        self.clock += 1
        obj.last_seen = self.clock
        for index in (self._recent_by_noun, self._only_supporting):
            group = index.setdefault(obj.noun, {})
            if obj.id in group or index is self._recent_by_noun:
                group.pop(obj.id, None)
                group[obj.id] = obj

    def mark_dependent(self, obj: Obj) -> None:
        obj.was_dependent = True
        self._only_supporting.get(obj.noun, {}).pop(obj.id, None)

    def of_noun(self, noun: str, attrs: dict[str, str]) -> list[Obj]:
        """Objects of this noun whose attributes do not contradict `attrs`, in creation order."""
        return [o for o in self.by_noun.get(noun, ()) if attrs_fit(o.attrs, attrs)]

    def latest(
        self,
        noun: str,
        attrs: dict[str, str],
        only_supporting: bool = False,
        count: int | None = None,
        shade: bool = True,
    ) -> Obj | None:
        """The most recently mentioned object of this noun that fits `attrs` (and `count`; a
        colour said without the object's shade too, unless not `shade`: `attrs_fit`)."""
        index = self._only_supporting if only_supporting else self._recent_by_noun
        said = attrs.items()
        for o in reversed(index.get(noun, {}).values()):
            if (count is None or o.count == count) and (not said or attrs_fit(o.attrs, attrs, shade)):
                return o
        return None

    def latest_of_head(self, noun: str, attrs: dict[str, str]) -> Obj | None:
        """ "the bed" after "a double bed", "the fire" after "a campfire": the latest object whose
        compound noun, open or closed (a kind of the head by WordNet), has this head, when exactly
        one noun of the scene does (then nothing else can be meant)."""
        nouns = [
            n
            for n in self.by_noun
            if n.endswith(" " + noun) or (n.endswith(noun) and n != noun and " " not in n and is_kind_of(n, noun))
        ]
        return self.latest(nouns[0], attrs) if len(nouns) == 1 else None

    def with_relation(self, noun: str, name: str, supporters: tuple[str, ...]) -> list[Obj]:
        """Objects of `noun` that are already the dependent of exactly this relation."""
        return self._by_relation.get((noun, name, supporters), [])

    def instance(self, noun: str, attrs: dict[str, str], k: int) -> Obj | None:
        """The k-th instance (1-based; -1 is the last) of a noun, split out of its group if needed.
        The count runs over all the noun's instances ("the fourth chair is blue": the colour is
        what is said of it, no chair is blue yet), and over those whose attributes fit when the
        k-th of all does not ("the second red chair")."""
        found = self._nth(self.of_noun(noun, {}), k)
        if found is None or not attrs_fit(found[0].attrs, attrs):
            found = self._nth(self.of_noun(noun, attrs), k)
        if found is None:
            return None
        group, k, at = found
        return self.split(group, k, at=at)

    @staticmethod
    def _nth(objs: list[Obj], k: int) -> tuple[Obj, int, int] | None:
        """The object of `objs` with their k-th instance, k (the last for -1) and which of its own it is."""
        total = sum(o.count for o in objs)
        k = total if k == -1 else k
        if not 1 <= k <= total:
            return None
        seen = 0
        for o in objs:
            if k <= seen + o.count:
                return o, k, k - seen
            seen += o.count
        return None

    def instances_of_group(self, obj: Obj) -> list[Obj]:
        """The objects one noun phrase's group was split into (`split`), in order; `obj` alone if none."""
        origin = obj.origin or obj.id
        return [o for o in self.objects if (o.origin or o.id) == origin] or [obj]

    def split(self, group: Obj, number: int | None = None, at: int | None = None) -> Obj:
        """One instance of `group` as an object of its own, with copies of the group's relations:
        its `at`-th (1-based; the last when not said). Ordinals go on counting the noun's instances
        in order: the first keeps the group's object and the rest become a group after it ("the
        first box"), a middle one comes between the instances before it (the group) and those
        after it (a new group of their own)."""
        total = group.count
        if total == 1:
            return group
        at = total if at is None else at
        if at == 1:
            group.count = 1
            self._copy(group, total - 1, group)
            return group
        group.count = at - 1
        obj = self._copy(group, 1, group, number)
        if at < total:
            self._copy(group, total - at, obj)  # "the second of three boxes": the third comes after it
        return obj

    def _copy(self, like: Obj, count: int, after: Obj, number: int | None = None) -> Obj:
        """A new object of `count` instances like `like` (its attributes and relations), after `after`."""
        obj = self.new_object(like.noun, count, like.attrs, like.span, like.comment, after=after, number=number)
        obj.origin = like.origin or like.id
        for said in (objs for dependents, supporters, _ in self.recent for objs in (dependents, supporters)):
            if like in said and obj not in said:
                said.insert(
                    said.index(after) + 1 if after in said else said.index(like) + 1, obj
                )  # "they": all of them
        if like.was_dependent:
            self.mark_dependent(obj)
        for rel in [r for r in self.relations if r.dependent == like.id]:
            self.add_relation(obj, rel.name, rel.supporters, rel.span)
        return obj

    # ── relations ────────────────────────────────────────────────────────────────────────────
    def add_relation(self, dep: Obj, name: str, supporters: tuple[str, ...], span: Span) -> bool:
        """Record `dep name supporters` unless it is already there; the caller checked cycles."""
        rel = Rel(dep.id, name, supporters, span)
        self.mark_dependent(dep)
        if (name, supporters) not in dep.dependent_of:
            dep.dependent_of.add((name, supporters))
            self._by_relation.setdefault((dep.noun, name, supporters), []).append(dep)
        if rel.key in self._keys:
            return False
        self._keys.add(rel.key)
        self.relations.append(rel)
        self._supporters.setdefault(dep.id, set()).update(supporters)
        self._supported.update(supporters)
        return True

    def retract_relation(self, dep: Obj, name: str, supporters: tuple[str, ...]) -> Rel | None:
        """Take `dep name supporters` back (the linker hands it to another object); the relation, or None."""
        key = (dep.id, name, supporters)
        rel = next((r for r in self.relations if r.key == key), None)
        if rel is None:
            return None
        self.relations[:] = [r for r in self.relations if r.key != key]
        self._keys.discard(key)
        dep.dependent_of.discard((name, supporters))
        same = self._by_relation.get((dep.noun, name, supporters), [])
        if dep in same:
            same.remove(dep)
        self._supporters[dep.id] = {s for r in self.relations if r.dependent == dep.id for s in r.supporters}
        self._supported = {s for r in self.relations for s in r.supporters}
        return rel

    def support_of(self, obj: Obj) -> tuple[str, tuple[str, ...]] | None:
        """The support relation (on / in / under / above) that already holds `obj` up, if any."""
        for name, sups in sorted(obj.dependent_of):
            spec = self.registry.get(name)
            if spec is not None and spec.support and not self.all_parts(sups):
                return name, sups  # mounted on a wall, it may still be above the bed
        return None

    def would_cycle(self, dep: Obj, supporters: tuple[str, ...]) -> bool:
        """Whether dep → supporters closes a cycle (dep already supports a supporter, maybe indirectly)."""
        if dep.id in supporters:
            return True
        if dep.id not in self._supported:
            return False  # nothing rests on dep: the usual case, answered without a search
        todo, seen = list(supporters), set()
        while todo:
            current = todo.pop()
            if current == dep.id:
                return True
            if current not in seen:
                seen.add(current)
                todo.extend(self._supporters.get(current, ()))
        return False

    def remember(self, dependents: list[Obj], supporters: list[Obj], relations: frozenset[str] = frozenset()) -> None:
        """The dependents and supporters of the fact just linked, and its relation names, for
        "it" and "they" later."""
        supporters = [o for o in supporters if not o.part]  # "it" is never a wall
        if dependents or supporters:
            self._recent_fact(list(dependents), supporters, relations)

    def remember_described(self, parts: list[Obj]) -> None:
        """The room parts a clause was about ("the back wall is white"): "it" later is that wall."""
        self._recent_fact(parts, [], frozenset())

    def _recent_fact(self, dependents: list[Obj], supporters: list[Obj], relations: frozenset[str]) -> None:
        self.recent.append((dependents, supporters, relations))
        del self.recent[:-8]


@functools.lru_cache(maxsize=4096)  # a pure function of the noun, asked once per new object
def identifier(noun: str) -> str:
    """A scene-language id from a noun: ASCII letters, digits and `_`, starting with a letter."""
    ascii_ = unicodedata.normalize("NFKD", noun).encode("ascii", "ignore").decode().lower()
    ident = re.sub(r"[^a-z0-9]+", "_", ascii_).strip("_")
    if not ident:
        return "object"
    return ident if ident[0].isalpha() else f"n_{ident}"


def attrs_fit(have: dict[str, str], said: dict[str, str], shade: bool = True) -> bool:
    """Whether what is said of a noun does not contradict what an object has: each attribute is
    the same, or a colour said without the shade the object has ("the green vase" is the dark
    green one named before; "a dark green vase" is not the green one); without `shade`, the same
    colour only (an indefinite "a green vase" after "a dark green vase" is another one)."""
    for key, value in said.items():
        own = have.get(key, value)
        if own != value and not (shade and key == "color" and own.split()[-1] == value):
            return False
    return True
