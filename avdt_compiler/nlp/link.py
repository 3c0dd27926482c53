"""English front end, paper §3.2 and Table 1: link noun POSIs to objects and record relations.

Supporters are linked first, dependents second (docs/architecture.md §6):

* rules 1, 2, 4 — a supporter whose noun is already known is that object (the most recently
  mentioned one whose colour/size/material fit); otherwise it is new;
* rule 3 — an indefinite dependent whose noun is known as a dependent is a new object, unless the
  relation and supporters are the same too: an exact repetition, dropped with a warning;
* rule 5 — an indefinite dependent whose noun is so far only a supporter is that object;
* rule 6 — a definite re-mention ("the flower", "it") that would get a second support relation
  (on / in / under / above), or would close a cycle, is a second object; a side relation on a
  re-mention is the same object;
* "another" is always new; "the third box", "the other chair", "one of the chairs", "(the)
  one on the left" pick an instance and split it out of its group (one not picked yet, which
  the fact's relations fit; the instances stay in order for ordinals); "each desk" gives one dependent per desk instance;
  "between the two sofas" names two instances.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from ..diagnostics import Sink
from ..ir import MAX_COUNT, Span
from ..relations import ANY_SIDE, Registry
from . import lexicon as lx
from .block_meaning import HOLDING, SOURCE, Fact, RelationPosi
from .discourse import Discourse, Obj
from .holding import WEAR, fits_on_top, held_relation, region_side
from .nounphrase import NounPosi
from .tokens import make_span

_DEFINITE = ("def", "bare", "other", "one")


@dataclass(frozen=True)
class Target:
    """A relation with its supporter objects; `each` targets get one dependent apiece."""

    name: str
    supporters: tuple[Obj, ...]
    span: Span
    each: bool = False
    ids: tuple[str, ...] = ()
    held: bool = False  # from "with" / "has": the relation was chosen by the supporter's kind
    inherited: bool = False  # the holder's support, kept when the held relation is a side one
    in_scene: bool = False  # a scene region said with the scene's other axis (`RelationPosi.in_scene`)
    coordinated: bool = False  # set beside the clause's other relations by "and" (`RelationPosi.coordinated`)

    def __post_init__(self) -> None:
        object.__setattr__(self, "ids", tuple(o.id for o in self.supporters))


_STANDS = frozenset({"top", "inside"})  # the supports a thing stands on or in: one at a time


class Linker:
    """Applies Table 1 fact by fact; one per `extract` call, kept across sentences and chunks."""

    def __init__(self, state: Discourse, sink: Sink) -> None:
        self.state = state
        self.sink = sink
        self.comment = ""
        self._sentence_objs: list[tuple[int, Obj]] = []  # (word index, object): what "which" refers to
        self._picked: dict[tuple[int, int], Obj] = {}  # (first, last word) of a phrase -> the instance it picked
        self._sourcing = False  # the fact being linked has SOURCE relations (`_source`)
        self._sources: list[tuple[list[Obj], Obj, NounPosi, RelationPosi]] = []  # placed at the sentence's end
        # the landmark "it" named last in this sentence, and the latest remembered fact before it
        self._landmark_it: tuple[str, list[Obj], object] | None = None

    def start_sentence(self, comment: str) -> None:
        self.comment = comment
        self._sentence_objs = []
        self._picked = {}
        self._landmark_it = None

    def link(self, fact: Fact) -> None:
        """Link one fact: its supporters, then its dependents, then record the relations."""
        if fact.described and not (fact.dependents or fact.relations or fact.standalone):
            # "the back wall is white and a clock hangs on it": the wall the clause was about
            self.state.remember_described([self.state.part(p) for p in fact.described])
            return
        for np in fact.nouns:
            self._singular_of_known(np)
        named = [np for np in fact.dependents if not np.elided or self._name_elided(np)]
        if fact.dependents and not named and not fact.standalone:
            for r in fact.relations:  # what "another one" was placed by is said, not dropped
                self.sink.warning(
                    f"the relation '{r.name}' has no dependent object; it is ignored", r.span, code="nlp-no-dependent"
                )
        fact.dependents = named
        targets: list[Target] = []
        reciprocal = [
            r for r in fact.relations if r.supporters and all(s.pronoun == lx.RECIPROCAL for s in r.supporters)
        ]
        sources = [r for r in fact.relations if r.name == SOURCE and not r.negated]
        for r in fact.relations:
            if (r in reciprocal or r in sources) and not r.negated:
                continue
            if r.negated:
                name = "has" if r.name == HOLDING else r.phrase if r.name == SOURCE else r.name
                self.sink.warning(f"negated relation '{name}' is left out of the scene", r.span, code="nlp-negation")
                for np in r.supporters:
                    self._supporter(np)  # the objects still exist: "the cat is not on the sofa"
            else:
                targets.extend(self._targets(r))
        dependents: list[Obj] = []
        self._sourcing = bool(sources)  # "he eats out of a bowl": a pronoun with only that still names him
        for np in fact.dependents:
            dependents.extend(self._link_dependent(np, targets))
        self._sourcing = False
        eaters = list(dependents)
        for np in fact.standalone:
            dependents.extend(self._link_dependent(np, []))
        froms = [(np, o, r) for r in sources for np in r.supporters for o in self._supporter(np)]
        supporters = list({o.id: o for t in targets for o in t.supporters}.values())
        supporters += [o for _, o, _ in froms if o not in supporters]
        # what a verb had besides its subject ("two are preparing food using bowls") is no
        # dependent "they" names before the subject: it comes after the supporters
        aside = [o for o in dependents[len(eaters) :] if o not in supporters] if eaters else []
        said = eaters if eaters else dependents
        self.state.remember(said, supporters + aside, frozenset(t.name for t in targets))
        for r in reciprocal:
            self._reciprocal(dependents, r)
        self._sources += [(eaters, source, np, r) for np, source, r in froms]

    def end_sentence(self) -> None:
        """What the sentence's eaters eat from, once the whole sentence is linked: "two kids eat out
        of a bowl on the table" puts the bowl on the table (a later fact), not beside them."""
        for eaters, source, np, r in self._sources:
            self._source(eaters, source, np, r)
        self._sources = []

    def _source(self, eaters: list[Obj], source: Obj, np: NounPosi, r: RelationPosi) -> None:
        """ "kids sitting at a table, eating out of bowls": what they eat, drink or take from stands
        on what they are at (a top it fits on), else it goes with them as a thing they hold
        (`holding.held_relation`: beside a person); said in a note. A source already placed by the
        text stays where it is."""
        if not eaters:
            return
        eater = eaters[0]
        top = None if source.was_dependent or source.part else self._top_at(eater, source)
        if source.was_dependent or source.part:
            where = "where the text puts it"  # "two kids eat out of a bowl on the table", "from the floor"
        elif top is not None:
            on_top = self.state.registry.supporting("top")
            self.state.add_relation(source, on_top.name, (top.id,), r.span)
            where = f"on '{top.id}', which '{eater.id}' is at"
        else:
            held = self._held_targets(np, [Target(HOLDING, (eater,), r.span, held=True)])
            if not held:
                return
            self._relate(source, np, held)
            where = f"with '{eater.id}'"
        self.sink.note(
            f"'{r.phrase}' after a verb of eating, drinking or taking (or of writing) says what it is done "
            f"from (or in), not a place: '{source.id}' is placed {where}",
            r.span,
            code="nlp-source",
        )

    def _top_at(self, eater: Obj, source: Obj) -> Obj | None:
        """The thing `eater` stands at or by, turned to it (a table, a counter), when `source` fits
        on its top; else None."""
        registry = self.state.registry
        on_top = registry.supporting("top")
        if on_top is None:
            return None
        for rel in self.state.relations:
            spec = registry.get(rel.name)
            if rel.dependent != eater.id or spec is None or len(rel.supporters) != 1:
                continue
            if not (spec.orients and spec.arity == 1 and spec.support is None and spec.side is None):
                continue
            top = self.state.by_id.get(rel.supporters[0])
            if top is None or top.part or lx.is_being(top.noun) or self.state.would_cycle(source, (top.id,)):
                continue
            base = lx.kind_like(top.noun)
            if base is not None and base.surface and fits_on_top(base, lx.kind_like(source.noun)):
                return top
        return None

    def _reciprocal(self, dependents: list[Obj], r: RelationPosi) -> None:
        """ "Two sofas face each other": the second stands in the relation to the first. One way
        only (the other way would close a cycle); placed so, the first faces the second too. Three
        or more "next to each other" (a relation of any free side) stand in a row, each beside the
        one before: "three boys stand side by side"."""
        spec = self.state.registry.get(r.name)
        if spec is None or spec.arity != 1 or r.negated:
            return
        singles = all(o.count == 1 for o in dependents)
        if len(dependents) == 1 and dependents[0].count == 2:
            first = dependents[0]
            row = [first, self.state.split(first)]
        elif len(dependents) == 2 and singles:
            row = dependents
        elif spec.side == ANY_SIDE and len(dependents) == 1 and dependents[0].count > 2:
            first = dependents[0]
            row = [first] + [self.state.split(first) for _ in range(first.count - 1)]
        elif spec.side == ANY_SIDE and len(dependents) > 2 and singles:
            row = dependents
        else:
            self.sink.warning(
                f"'{r.name} each other' needs two objects; the relation is ignored", r.span, code="nlp-arity"
            )
            return
        for first, second in zip(row, row[1:]):
            self._sentence_objs += [(pos, second) for pos, o in list(self._sentence_objs) if o is row[0]][:1]
            if not self.state.would_cycle(second, (first.id,)):
                self.state.add_relation(second, r.name, (first.id,), r.span)

    # ── supporters (rules 1, 2, 4) ───────────────────────────────────────────────────────────
    def _targets(self, r: RelationPosi) -> list[Target]:
        """What a dependent of this relation is related to: one target per supporter object."""
        spec = self.state.registry.get(r.name)
        if spec is not None and spec.arity == 0:  # a scene region: related to the scene itself
            return [Target(r.name, (), r.span, inherited=r.inherited, in_scene=r.in_scene)]
        if spec is not None and spec.arity >= 2:
            pair = self._pair(r.supporters)
            if pair is None:
                self.sink.warning(
                    f"'{r.name}' needs two different objects; the relation is ignored", r.span, code="nlp-arity"
                )
                return []
            return [Target(r.name, tuple(pair), r.span)]
        targets, named = [], set()
        for np in r.supporters:
            # "in front of a wooden table and a green table": two tables, not one named twice
            found = self._supporter(np, r.name, frozenset(named))
            if r.each and not np.pronoun and len(found) == 1:
                found = self.state.instances_of_group(found[0])  # "two desks face each other, each with …"
            for o in found:
                targets.append(
                    Target(
                        r.name,
                        (o,),
                        r.span,
                        np.det == "each" or r.each,
                        inherited=r.inherited,
                        coordinated=r.coordinated,
                    )
                )
                named.add(o.id)
        registry = self.state.registry
        on_top = registry.supporting("top")
        if r.name == HOLDING:  # "with", "has": decided per held noun (`_held_targets`)
            targets = [replace(t, held=True) for t in targets]
        elif spec is not None and spec.support == "inside" and on_top is not None:
            # "in the middle of the table", "a cat in the armchair": on its top; but "a cat in the
            # fridge", "a coat in the wardrobe" are inside what the catalog models as a closed box
            said = set(r.phrase.split())
            middle, interior = bool(lx.MIDDLE_WORDS & said), bool(lx.INTERIOR_WORDS & said)
            targets = [
                replace(t, name=on_top.name)
                if lx.holds_on_top(t.supporters[0].noun)
                and not interior
                and (middle or not lx.encloses(t.supporters[0].noun))
                else t
                for t in targets
            ]
        return [t for t in targets if t.held or t.name in registry]

    def _supporter(self, np: NounPosi, relation: str = "", named: frozenset[str] = frozenset()) -> list[Obj]:
        """The objects a supporter phrase names; one that another phrase of the same relation
        named (`named`) is not what a second noun phrase names again: that is a new one."""
        if np.part:
            return [self.state.part(np.part)]  # the room's wall, corner, ceiling: no object of its own
        if np.pronoun:
            return self._landmark_antecedent(np, relation)
        if np.elided and not self._name_elided(np):
            return []  # "The other one holds a lamp." with nothing named before: warned
        state = self.state
        if np.owner:
            objs = [self._owned(np)]
        elif np.det == "each":
            found = state.of_noun(np.lemma, np.attrs)
            objs = found or [self._new(np)]
        elif np.det != "another" and (picked := self._pick(np)) is not None:
            objs = [picked]
        elif np.det != "another" and (known := state.latest(np.lemma, np.attrs)) is not None and known.id not in named:
            objs = [known]
        elif (
            np.det == "def"
            and (known := state.latest_of_head(np.lemma, np.attrs)) is not None
            and known.id not in named
        ):
            objs = [known]  # "the bed" after "a double bed"
        else:
            objs = [self._new(np)]
        for o in objs:
            self._seen(o, np)
        return objs

    def _pair(self, nps: list[NounPosi]) -> list[Obj] | None:
        """The two supporters of `between`: two phrases, or one plural naming two instances."""
        if len(nps) >= 2:
            a, b = self._supporter(nps[0]), self._supporter(nps[1])
            return [a[0], b[0]] if a and b and a[0] is not b[0] else None
        if not nps or not (nps[0].plural or (nps[0].count or 1) >= 2 or nps[0].pronoun in lx.PRONOUNS_PLURAL):
            return None
        np = nps[0]
        if np.pronoun:  # "between them"
            objs = self._antecedent(np)
            if len(objs) >= 2:
                return objs[:2]
            return [objs[0], self.state.split(objs[0])] if objs and objs[0].count >= 2 else None
        known = self.state.of_noun(np.lemma, np.attrs) if np.det in _DEFINITE else []
        group = self.state.latest(np.lemma, np.attrs) if known else None
        # "two beds with a nightstand between them": the phrase this sentence already linked
        linked = list({id(o): o for pos, o in self._sentence_objs if pos == np.first and o.noun == np.lemma}.values())
        if group is None and len(linked) >= 2:
            return linked[:2]  # already two objects ("two sofas face each other with a table between them")
        group = group or (linked[0] if linked else None)
        if group is None and np.det == "def":
            group = self.state.latest_of_head(np.lemma, np.attrs)  # "the beds" after "two single beds"
        if group is None:
            group = self._new(np, count=max(np.count or 2, 2))  # "between the houses": two
        if group.count >= 2:
            pair = [group, self.state.split(group)]
        elif len(known) >= 2:
            pair = sorted(sorted(known, key=lambda o: o.last_seen)[-2:], key=known.index)
        else:
            pair = [group, self._new(np, count=1)]
        for o in pair:
            self._seen(o, np)
        return pair

    # ── dependents (rules 3, 5, 6) ───────────────────────────────────────────────────────────
    def _link_dependent(self, np: NounPosi, targets: list[Target]) -> list[Obj]:
        held = self._held_targets(np, targets)
        if held is None:
            return []
        targets = held
        each = [t for t in targets if t.each]
        if each and not np.pronoun and np.det not in ("def", "other") and np.ordinal is None:
            # "On each desk stands a lamp": one lamp per desk instance
            others = [t for t in targets if not t.each]
            objs = []
            for t in each:
                dep = self._new(np, count=np.quantity * sum(o.count for o in t.supporters))
                self._relate(dep, np, [t] + others)
                objs.append(dep)
            return objs
        objs = self._dependents(np, targets)
        for dep in objs:
            self._relate(dep, np, targets)
        return objs

    def _dependents(self, np: NounPosi, targets: list[Target]) -> list[Obj]:
        if np.pronoun:
            if not targets and not self._sourcing and not np.attrs:
                return []  # "It was a quiet evening": nothing to place
            if not targets and not self._sourcing:
                # "A kettle stands on the stove. It is copper.": what is said of "it" is its antecedent's
                return list(self._antecedent(np))
            return [self._fresh_if_conflict(o, np, targets) for o in self._antecedent(np)]
        if np.det == "another":
            return [self._new(np)]
        if np.owner:
            return [self._fresh_if_conflict(self._owned(np), np, targets)]
        picked = self._pick(np, targets)
        if picked is not None:
            return [self._fresh_if_conflict(picked, np, targets)]
        latest = self.state.latest(np.lemma, np.attrs)
        if latest is None and np.det == "def":
            latest = self.state.latest_of_head(np.lemma, np.attrs)  # "the bed" after "a double bed"
        if latest is None or (np.det == "other" and sum(o.count for o in self.state.of_noun(np.lemma, {})) == 1):
            # "a girl reads; the other one walks": with one girl known, the other is a second girl
            return [self._new(np)]
        if np.det in ("def", "other", "each") or (np.det == "bare" and not np.plural):
            return [self._fresh_if_conflict(latest, np, targets)]  # "the lamp", "each lamp": known
        return self._indefinite(np, targets)

    def _indefinite(self, np: NounPosi, targets: list[Target]) -> list[Obj]:
        if self._repeats(np, targets):
            self.sink.warning(
                f"this repeats an earlier '{np.lemma}' with the same relation; the repetition is ignored",
                np.span,
                code="nlp-repetition",
            )
            return []
        # rule 5: "On the table is a plate. A table stands on the rug." is the same table
        latest = self.state.latest(np.lemma, np.attrs, only_supporting=True, count=np.quantity, shade=False)
        if latest is not None and not self._conflicts(latest, targets):
            self._seen(latest, np)
            return [latest]
        return [self._new(np)]

    def _repeats(self, np: NounPosi, targets: list[Target]) -> bool:
        """Rule 3's exception: the same noun, count, attributes, relations and supporters again."""
        if not targets:
            return False
        keys = {(t.name, t.ids) for t in targets}
        return any(
            keys <= o.dependent_of and o.count == np.quantity and o.attrs == np.attrs
            for o in self.state.with_relation(np.lemma, targets[0].name, targets[0].ids)
        )

    def _fresh_if_conflict(self, obj: Obj, np: NounPosi, targets: list[Target]) -> Obj:
        """Rule 6: a re-mention that would get a second support relation or a cycle is a new object."""
        if self._conflicts(obj, targets):
            return self._new(np, like=obj)
        self._seen(obj, np)
        return obj

    def _conflicts(self, obj: Obj, targets: list[Target]) -> bool:
        support = self.state.support_of(obj)
        for t in targets:
            if self.state.would_cycle(obj, t.ids):
                return True
            spec = self.state.registry.get(t.name)
            if (
                spec is not None
                and spec.support
                and not _worn(obj, t, spec.support)  # "the boy is wearing a cap": no second support
                and support is not None
                and support != (t.name, t.ids)
                and not self.state.all_parts(t.ids)
            ):
                return True
        return False

    def _held_targets(self, np: NounPosi, targets: list[Target]) -> list[Target] | None:
        """ "with" / "has" targets for this held noun, their relation chosen by holder and held
        (`holding.held_relation`); None when the noun is a part of its holder ("with a red roof").
        A companion the text places itself ("a house with trees on the left", "… with a hill in
        the background") is not also beside or around its holder: only on or in it ("a stage
        with drums at the back"). One beside or around its holder stands where the holder stands
        (`RelationPosi.inherited`: "a pool with sun loungers on a terrace"), one on it does not."""
        own = any(not (t.held and t.name == HOLDING) and not t.inherited for t in targets)
        out = []
        beside_holder = False
        holder_at: tuple[Target, bool] | None = None  # the holding target, and whether on or in its holder
        for t in targets:
            if t.inherited:
                continue
            if not (t.held and t.name == HOLDING):
                out.append(t)
                continue
            holder = t.supporters[0]
            registry = self.state.registry
            if np.pronoun:  # "has a lamp on it": in a container, on anything else
                spec = registry.supporting("inside" if lx.is_container(holder.noun) else "top")
                name = None if spec is None else spec.name
            else:
                name = held_relation(holder.noun, np.lemma, np.quantity, registry)
            if name is None:
                if any(pos == np.first for pos, _ in self._sentence_objs):
                    # "a bus in front of the entrance of the hotel": the entrance the bus is by
                    # is an object already; only its relation to the whole is left out
                    message = f"is read as a part of '{holder.id}': it stays, with no relation to '{holder.id}'"
                else:
                    message = f"is read as a part of '{holder.id}', not an object of its own; it is left out"
                self.sink.warning(f"'{np.lemma}' {message}", np.noun_span, code="nlp-part")
                return None
            if name != WEAR and name not in registry and registry.at_side(ANY_SIDE) is not None:
                name = registry.at_side(ANY_SIDE).name  # a registry without that relation: beside it
            spec = registry.get(name) if name != WEAR else None
            holder_at = holder_at or (replace(t, name=name), spec is None or spec.support is not None)
            if spec is not None and not spec.support:
                if own:
                    continue  # the text says where it is: there, not also at the holder's side
                beside_holder = True
            name = self._share_ring(holder, name, t.span)
            if name == WEAR or name in registry:
                out.append(replace(t, name=name))
        if beside_holder:
            out += [t for t in targets if t.inherited]
        return out if holder_at is None else self._sides_of_holder(np, out, *holder_at)

    def _sides_of_holder(self, np: NounPosi, targets: list[Target], holder: Target, on_it: bool) -> list[Target]:
        """ "a van with bikes on the left", "a house with trees on the right": a companion's bare
        side of the scene is a side of its holder (how people read "a street with shops on the
        right"): `left_of` the van. A companion on or in its holder ("a desk with a lamp on the
        left") stays there: the side of its top is not modelled, and a scene region would
        contradict it, so it goes with a note. Only a bare left or right (a scene region with no row,
        and no other region with it: "on the left in the background" is the scene's); a holder the
        text dropped (a street, a place) leaves the region as it is."""
        registry = self.state.registry
        regions = [
            t for t in targets if not (t.supporters or t.inherited) and region_side(registry.get(t.name)) is not None
        ]
        if not regions or len(holder.supporters) != 1 or holder.name == WEAR:
            return targets  # a worn thing goes with its wearer (`_wear`), its region too
        if any(t.in_scene for t in regions) or any(not t.supporters and t not in regions for t in targets):
            return targets  # "on the left in the background": a cell of the scene, not a side of the holder
        out = []
        for t in targets:
            if t not in regions:
                out.append(t)
                continue
            side = registry.at_side(region_side(registry.get(t.name)))
            if on_it or side is None:
                self.sink.note(
                    f"this is read as a side of '{holder.ids[0]}', which '{np.lemma}' comes with and stands "
                    f"{holder.name}: a side of its top is not modelled, so '{np.lemma}' is {holder.name} "
                    f"'{holder.ids[0]}' without the scene region '{t.name}'",
                    t.span,
                    code="nlp-side-of-holder",
                )
                continue
            out.append(Target(side.name, holder.supporters, t.span))
        return out

    def _share_ring(self, holder: Obj, name: str, span: Span) -> str:
        """ "an office building with palm trees, benches and flags": the group the text names first
        stands around its holder, evenly; the others beside it, not crowding that ring (the list's
        later groups may be linked first, so a ring taken by a later one is handed over)."""
        registry = self.state.registry
        spec, beside = registry.get(name), registry.at_side(ANY_SIDE)
        if spec is None or not spec.groups or beside is None:
            return name
        ring = [r for r in self.state.relations if r.name == name and r.supporters == (holder.id,)]
        if any(r.span.end <= span.end for r in ring):
            return beside.name
        for r in ring:
            dep = self.state.by_id[r.dependent]
            if self.state.retract_relation(dep, r.name, r.supporters) is not None:
                self.state.add_relation(dep, beside.name, r.supporters, r.span)
        return name

    def _relate(self, dep: Obj, np: NounPosi, targets: list[Target]) -> None:
        registry = self.state.registry
        beside = registry.at_side(ANY_SIDE)
        rested: tuple[str, tuple[str, ...]] | None = None  # the support this call gave `dep`
        for t in targets:
            if t.name == WEAR:
                wearer = self._wearer(t.supporters[0])
                if wearer is not None:
                    self._wear(wearer, dep, np)  # "a boy with a grey shirt", "jeans with braces": worn
                    continue
                top = registry.supporting("top")  # "a shirt with a tie lies on the bed": nobody wears them
                if top is None:
                    continue
                t = replace(t, name=top.name)
            how = getattr(registry.get(t.name), "support", None)
            if (
                t.held
                and how == "top"
                and beside is not None
                and lx.is_being(t.supporters[0].noun)
                and not lx.is_worn(dep.noun)
            ):
                # "a boy with a dog", "he holds a bag": at the side of a person, not on the head
                t = replace(t, name=beside.name)
                how = None
            if _worn(dep, t, how):
                self._wear(dep, t.supporters[0], np)
                continue
            span = make_span(min(t.span.start, np.noun_span.start), max(t.span.end, np.noun_span.end))
            if self.state.would_cycle(dep, t.ids):
                self.sink.warning(
                    f"'{dep.id} {t.name} {' '.join(t.ids)}' would make a cycle; it is ignored", span, code="nlp-cycle"
                )
                continue
            support = self.state.support_of(dep)
            spec = self.state.registry.get(t.name)
            if (
                spec is not None
                and spec.support
                and support is not None
                and support != (t.name, t.ids)
                and not self.state.all_parts(t.ids)
            ):
                if not t.coordinated and (
                    self._hand_to_holder(support, t, span) or self._hand_down_to_holder(dep, support, t, span)
                ):
                    continue  # not "cups in the sink and on the shelf": two places, no chain
                if (
                    support == rested
                    and t.coordinated
                    and spec.support in _STANDS
                    and self._split_between_supports(dep, np, t, span)
                ):
                    continue
                self.sink.warning(
                    f"'{dep.id}' already rests {support[0]} {' '.join(support[1])}; '{t.name}' is ignored",
                    span,
                    code="nlp-second-support",
                )
                continue
            self.state.add_relation(dep, t.name, t.ids, span)
            if spec is not None and spec.support in _STANDS and support is None:
                rested = (t.name, t.ids)

    def _split_between_supports(self, dep: Obj, np: NounPosi, t: Target, span: Span) -> bool:
        """ "flags on the roof and on the tower", "cups in the sink and on the shelf": a group the
        same clause stands on or in two things, the second after "and" (`Target.coordinated`), is
        some on each (`_STANDS`; under a tree and on a terrace is no choice of places); an explicit
        number is shared out, a bare plural is several on each. The others are an object of their
        own, with a note."""
        if dep.count < 2 or np.pronoun or not (np.plural or (np.count or 1) > 1):
            return False
        if self.state.would_cycle(dep, t.ids):
            return False
        if np.count is not None:
            count = dep.count // 2
            dep.count -= count
        else:
            count = dep.count
        other = self._new(np, count=count, like=dep)
        self.state.add_relation(other, t.name, t.ids, span)
        self.sink.note(
            f"'{dep.noun}' stands in two places: some {self.state.support_of(dep)[0]} "
            f"{' '.join(self.state.support_of(dep)[1])}, the others ('{other.id}') {t.name} {' '.join(t.ids)}",
            span,
            code="nlp-split-support",
        )
        return True

    def _hand_to_holder(self, support: tuple[str, tuple[str, ...]], t: Target, span: Span) -> bool:
        """ "A toothbrush in a cup stands on the washbasin": the thing already rests in its holder,
        so the second support places the holder, when nothing holds that up yet (docs/architecture.md §6)."""
        registry = self.state.registry
        inside = getattr(registry.get(support[0]), "support", None) == "inside"
        if not inside or len(support[1]) != 1 or support[1] == t.ids:
            return False
        holder = next((o for _, o in self._sentence_objs if o.id == support[1][0]), None)  # named in this sentence
        if (
            holder is None
            or not lx.is_container(holder.noun)
            or self.state.support_of(holder) is not None
            or self.state.would_cycle(holder, t.ids)
        ):
            return False
        self.state.add_relation(holder, t.name, t.ids, span)
        return True

    def _hand_down_to_holder(self, dep: Obj, support: tuple[str, tuple[str, ...]], t: Target, span: Span) -> bool:
        """ "On the washbasin there is a toothbrush in a cup": the fronted support came first, so the
        thing rests on the washbasin when its container is named; the container, held up by nothing
        yet, takes that support and the thing goes in it (the other order is `_hand_to_holder`)."""
        registry = self.state.registry
        if getattr(registry.get(t.name), "support", None) != "inside" or len(t.ids) != 1 or support[1] == t.ids:
            return False
        holder = next((o for _, o in self._sentence_objs if o.id == t.ids[0]), None)  # named in this sentence
        if (
            holder is None
            or not lx.is_container(holder.noun)
            or self.state.support_of(holder) is not None
            or self.state.would_cycle(holder, support[1])
        ):
            return False
        old = self.state.retract_relation(dep, *support)
        if old is None:
            return False
        self.state.add_relation(holder, support[0], support[1], old.span)
        self.state.add_relation(dep, t.name, t.ids, span)
        return True

    def _wearer(self, holder: Obj) -> Obj | None:
        """Who wears what `holder` comes with: the person, or the person who wears the garment."""
        if lx.is_person(holder.noun):
            return holder
        return next((o for o in self.state.objects if o.id == holder.worn_by), None)

    def _wear(self, person: Obj, clothes: Obj, np: NounPosi) -> None:
        """ "a man in a red dress": he wears it; a person's colour is their clothes' (the catalog's
        people are one figure), and the dress is no object of its own."""
        clothes.worn_by = person.id
        if "color" in clothes.attrs:
            person.attrs.setdefault("color", clothes.attrs["color"])
        self.sink.warning(
            f"'{clothes.noun}' is worn by '{person.id}': clothes people wear are not modelled"
            + (f"; '{person.id}' takes its colour" if "color" in clothes.attrs else ""),
            clothes.span,
            code="nlp-worn",
        )

    # ── picking instances, pronouns, new objects ─────────────────────────────────────────────
    def _pick(self, np: NounPosi, targets: list[Target] | None = None) -> Obj | None:
        """ "the third box", "the other chair", "one chair" (of a known group): one instance; a
        phrase that two facts of its sentence share ("the one on the right is holding a book": on
        the right, and the holder) is the instance it picked the first time. "one" and "the
        other" are of the instances the fact's relations (`targets`) fit (`_fitting_instances`)."""
        state, obj = self.state, None
        if (np.first, np.last) in self._picked:
            return self._picked[(np.first, np.last)]
        if np.ordinal is not None:
            obj = state.instance(np.lemma, np.attrs, np.ordinal)
        elif np.det == "other":
            obj = self._other(np, targets or [])
        elif np.det == "one":
            obj = self._one(np, targets or [])
        if obj is not None:
            state.picked.add(obj.id)
            self._picked[(np.first, np.last)] = obj
        return obj

    def _unpicked(self, np: NounPosi, targets: list[Target]) -> tuple[list[Obj], list[Obj]]:
        """The objects of the noun no ordinal, "one" or "the other" picked yet and no landmark of
        the fact ("…, and one next to them"), those of the group mentioned last first ("two cups,
        one on the table and one on the shelf": the second "one" is the cup not on the table);
        and of them those the fact's relations fit (no second support, no cycle: "two cups on the
        shelf, one on the table" is a third cup)."""
        landmarks = {i for t in targets for i in t.ids}
        objs = [o for o in self.state.of_noun(np.lemma, np.attrs) if o.id not in self.state.picked | landmarks]
        latest = self.state.latest(np.lemma, np.attrs)
        if latest is not None:
            family = latest.origin or latest.id
            objs = [o for o in objs if (o.origin or o.id) == family] + [o for o in objs if (o.origin or o.id) != family]
        return objs, [o for o in objs if not self._conflicts(o, targets)]

    def _one(self, np: NounPosi, targets: list[Target]) -> Obj | None:
        """ "one" of a group of two or more known: the first instance not picked yet that fits
        ("two cars, a red one and a blue one": the blue one is the car not red)."""
        if sum(o.count for o in self.state.of_noun(np.lemma, {})) < 2:
            return None
        rest, fitting = self._unpicked(np, targets)
        if not rest:
            return self.state.instance(np.lemma, np.attrs, 1)
        return self.state.split(fitting[0], at=1) if fitting else None

    def _other(self, np: NounPosi, targets: list[Target]) -> Obj | None:
        objs = self.state.of_noun(np.lemma, np.attrs)
        if sum(o.count for o in objs) < 2:
            return None
        rest, fitting = self._unpicked(np, targets)
        if len(rest) == len(objs) or not rest:
            # "a chair … another chair … the other chair": the later one
            return self.state.instance(np.lemma, np.attrs, -1)
        return self.state.split((fitting or rest)[0])

    def _landmark_antecedent(self, np: NounPosi, relation: str) -> list[Obj]:
        """ "a bed in the corner, a small window above it and a wardrobe next to it": a landmark "it"
        right after a fact whose landmark was "it" too (no other fact between, same sentence) names
        the same thing, not that fact's dependent; else `_antecedent`."""
        recent = self.state.recent
        said = self._landmark_it
        if (
            said is not None
            and said[0] == np.pronoun
            and np.pronoun in lx.PRONOUNS_SINGULAR
            and len(recent) >= 2
            and recent[-2] is said[2]
            and all(o.id in self.state.by_id for o in said[1])
        ):
            found = said[1]
            for o in found:
                self._seen(o, np)
        else:
            found = self._antecedent(np, relation)
        self._landmark_it = (np.pronoun, found, recent[-1] if recent else None) if found else None
        return found

    def _antecedent(self, np: NounPosi, relation: str = "") -> list[Obj]:
        """ "it": the latest single dependent; "they": the latest group; "which": the noun before it.
        A fact whose dependents do not fit offers its supporters ("Two cats sleep on the sofa.
        Next to it …" is next to the sofa) before older facts are searched. "its" in a side ("on
        its right side") after a fact that placed something by the opposite side of its supporter
        is that supporter: "a lamp on the left side of the sofa and a plant on its right side"
        (`relation` is the one the pronoun is a supporter of)."""
        if np.pronoun in lx.RELATIVE_PRONOUNS:
            before = [(pos, o) for pos, o in self._sentence_objs if pos < np.first]
            found = [max(before, key=lambda po: po[0])[1]] if before else []
        elif np.pronoun in lx.PERSONAL_PRONOUNS:  # "her", "him": the latest person, this sentence first

            def people(objs):
                return [o for o in objs if o.count == 1 and lx.is_person(o.noun)]

            found = people([o for pos, o in sorted(self._sentence_objs, key=lambda po: po[0]) if pos < np.first])[-1:]
            for dependents, supporters, _ in reversed(self.state.recent):
                found = found or people(dependents + supporters)[:1]
        else:
            found = []
            spec = self.state.registry.get(relation) if relation else None
            on_top = spec is not None and spec.support == "top"
            for dependents, supporters, relations in reversed(self.state.recent):
                opposite = np.pronoun == "its" and _other_side(self.state.registry, relation) in relations
                first, then = (supporters, dependents) if opposite else (dependents, supporters)
                if on_top:
                    # "a photo on the wall above the fireplace, candles on top of it": what hangs on a
                    # wall with no top to use holds nothing on it; the fireplace does
                    found = _fitting(self._with_tops(first), np.pronoun) or _fitting(self._with_tops(then), np.pronoun)
                found = found or _fitting(first, np.pronoun) or _fitting(then, np.pronoun)
                if not found and np.pronoun in lx.PRONOUNS_PLURAL:  # "a car next to a truck … behind them"
                    found = _fitting(dependents + [o for o in supporters if o not in dependents], np.pronoun)
                if found:
                    break
            if np.pronoun in lx.PRONOUNS_PLURAL and not found:
                found = self._items_of_this_sentence()
        if not found:
            self.sink.warning(f"cannot tell what '{np.pronoun}' refers to; it is left out", np.span, code="nlp-pronoun")
        for o in found:
            self._seen(o, np)
        return found

    def _items_of_this_sentence(self) -> list[Obj]:
        """ "a glass building on the left, a stone church on the right and a tram in front of them":
        "them" with no group in one fact names the single dependents of the facts just before, one
        apiece, when this sentence named them (two at least)."""
        here = {id(o) for _, o in self._sentence_objs}
        items: list[Obj] = []
        for dependents, _, _ in reversed(self.state.recent):
            if len(dependents) != 1 or id(dependents[0]) not in here or dependents[0].part:
                break
            if dependents[0] not in items:
                items.insert(0, dependents[0])
        return items if len(items) >= 2 else []

    def _with_tops(self, objs: list[Obj]) -> list[Obj]:
        """The objects that do not hang on a wall without a top to use (a picture, a photo)."""
        return [o for o in objs if not self._hung_without_top(o)]

    def _hung_without_top(self, obj: Obj) -> bool:
        registry = self.state.registry
        on_wall = any(
            getattr(registry.get(name), "support", None) == "top" and sups and all(s.startswith("wall") for s in sups)
            for name, sups in obj.dependent_of
        )
        return on_wall and not obj.part and not lx.has_usable_top(obj.noun)

    def _name_elided(self, np: NounPosi) -> bool:
        """ "A girl sits on the bed. Another one stands by the window.": a "one" whose sentence names
        no noun before it is of the latest dependent's noun (`coordination` names it inside its
        sentence); False, with a warning, when nothing was placed yet."""
        for dependents, _, _ in reversed(self.state.recent):
            named = [o for o in dependents if not o.part]
            if named:
                np.lemma, np.plural, np.count, np.elided = named[-1].noun, False, None, False
                return True
        self.sink.warning(
            f"cannot tell what '{'the other' if np.det == 'other' else 'one'}' stands for; it is left out",
            np.span,
            code="nlp-pronoun",
        )
        return False

    def _owned(self, np: NounPosi) -> Obj:
        """ "There are twelve desks. The teacher's desk is …": a thing named by its owner is not one
        of the others of its noun; the same possessive again ("the teacher's desk") names it again."""
        known = next(
            (o for o in reversed(self.state.objects) if o.owner == np.owner and o.noun == np.lemma and not o.part),
            None,
        )
        if known is not None:
            self._seen(known, np)
            return known
        obj = self._new(np)
        obj.owner = np.owner
        return obj

    def _new(self, np: NounPosi, count: int | None = None, like: Obj | None = None) -> Obj:
        count = np.quantity if count is None else count
        if count > MAX_COUNT:
            self.sink.warning(
                f"{count} is more than the {MAX_COUNT} objects a scene may hold; using {MAX_COUNT}",
                np.span,
                code="nlp-count",
            )
            count = MAX_COUNT
        attrs = {**(like.attrs if like else {}), **np.attrs}
        noun = like.noun if like is not None else np.lemma
        obj = self.state.new_object(noun, count, attrs, np.noun_span, self.comment)
        self._sentence_objs.append((np.first, obj))
        return obj

    def _singular_of_known(self, np: NounPosi) -> None:
        """The model sometimes tags a plural as singular ("the sofas", lemma "sofas"): when the
        singular is a noun already in the scene, read it as that noun's plural."""
        if np.plural or np.pronoun or not np.lemma.endswith("s") or np.lemma in self.state.by_noun:
            return
        head, _, last = np.lemma.rpartition(" ")
        noun = f"{head} {lx.singular(last)}" if head else lx.singular(last)
        if noun in self.state.by_noun:
            np.lemma, np.plural = noun, True

    def _seen(self, obj: Obj, np: NounPosi) -> None:
        self.state.touch(obj)
        for key, value in np.attrs.items():
            obj.attrs.setdefault(key, value)
        self._sentence_objs.append((np.first, obj))


def _worn(dep: Obj, t: Target, how: str | None) -> bool:
    """Whether the target dresses the dependent: a person in (`how`: the relation's support) one
    garment no one placed ("a man in a red coat", "the boy is wearing a cap")."""
    return (
        how == "inside"
        and len(t.supporters) == 1
        and lx.is_person(dep.noun)
        and lx.can_wear(t.supporters[0].noun)
        and not t.supporters[0].was_dependent
    )


def _fitting(objs: list[Obj], pronoun: str | None) -> list[Obj]:
    """What "it" (the last single object) or "they" (a group, or several objects) can be in `objs`.
    "It" names no person: "A boy sits at the desk. On it is a lamp." is on the desk."""
    if pronoun in lx.PRONOUNS_PLURAL:
        return objs if len(objs) > 1 or (objs and objs[0].count > 1) else []
    singles = [o for o in objs if o.count == 1 and not (pronoun in lx.PRONOUNS_SINGULAR and lx.is_person(o.noun))]
    return singles[-1:]


def _other_side(registry: Registry, relation: str) -> str | None:
    """The other side of the same reference: "on the left side of the sofa … on its right side"."""
    spec = registry.get(relation)
    return spec.inverse if spec is not None and spec.fixed_side is not None else None
