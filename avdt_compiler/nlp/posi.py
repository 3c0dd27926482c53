"""English front end, paper §3.1.2 "Roles" and "Ordering": turn a block's items into reordered facts.

The paper reads every block as Preposition → Supporter → Dependent, whatever order the text
used: the supporter is the noun right after a relation phrase (two for "between X and Y"), the
dependent is the other noun. So "On the table is a vase" and "The vase is on the table" give the
same `Fact`. Three constructions relate nouns without a relation phrase and become facts of their
own: "a basket with two loaves" / "a bowl full of apples" (`in` for a container, else `on`),
"the desk has a monitor on it" (the subject holds the object), and "a vase of flowers" (a plural
after "of"; "a pair of", "a dozen" quantify instead, "the edge of the desk" is the desk).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..ir import Span
from ..relations import Registry
from . import lexicon as lx
from .nounphrase import Item, NounPosi
from .phrases import RelationMark, is_passive
from .tokens import Word, make_span


@dataclass
class RelationPosi:
    """A relation POSI: the registry name, its supporters and the span of phrase and supporters."""

    name: str
    supporters: list[NounPosi]
    span: Span
    negated: bool = False  # "is not on the sofa": dropped with a warning when linked


@dataclass
class Fact:
    """One reordered block: dependents stand in every relation to its supporters."""

    dependents: list[NounPosi]
    relations: list[RelationPosi]
    span: Span
    has_verb: bool = False
    last_role: str = "dependent"  # role of the block's last noun, for coordinated fragments
    standalone: list[NounPosi] = field(default_factory=list)  # other nouns, kept without relations
    holder: NounPosi | None = None  # "the box has toys": fronted relations belong to the box
    after_and: bool = False  # its block followed "and"

    @property
    def nouns(self) -> list[NounPosi]:
        return self.dependents + [s for r in self.relations for s in r.supporters] + self.standalone


def read_facts(items: list[Item], span: Span, has_verb: bool, registry: Registry, words: list[Word]) -> list[Fact]:
    """The main fact of a block, then the facts of its with / of / has constructions."""
    extra: list[Fact] = []
    items = _of_constructions(items, extra)
    items = _with_constructions(items, extra)
    holding = _holding_subject(items)
    if holding is None:
        return [_assign_roles(items, span, has_verb, registry, words, None, extra)] + extra
    holder, verb = holding
    own = items[:verb]  # "the bowl on the table (contains apples)": the holder's own relations
    if any(isinstance(x, RelationMark) for x in own):
        extra.append(_assign_roles(own, span, has_verb, registry, words, None, extra))
    main = _assign_roles([holder] + items[verb + 1:], span, has_verb, registry, words, holder, extra)
    main.holder = holder
    return [main] + extra


def _nps(items: list[Item]) -> list[NounPosi]:
    return [x for x in items if isinstance(x, NounPosi)]


def _is_word(x: Item, *lowers: str) -> bool:
    return isinstance(x, Word) and x.lower in lowers


# The relation of "with" / "has" / "of": `in` for what a container holds, `on` for what anything
# else carries; decided by the linker once the holder's noun is known ("It contains pears").
HOLDING = "<holding>"
_IT = lx.PRONOUNS_SINGULAR | lx.PRONOUNS_PLURAL  # "on it", "in them"


def is_mass(np: NounPosi) -> bool:
    """A bare singular after "with" / "of" is a substance, not an object: "filled with water"."""
    return np.det == "bare" and not np.plural and np.count is None and not np.pronoun


def _holding_fact(held: NounPosi, holder: NounPosi, name: str, span: Span) -> Fact:
    held.role, holder.role = "dependent", "supporter"
    return Fact([held], [RelationPosi(name, [holder], span)], span)


def _of_constructions(items: list[Item], extra: list[Fact]) -> list[Item]:
    """NP1 of NP2: a quantity ("a pair of shoes"), a part ("the edge of the desk"), contents."""
    out: list[Item] = []
    k = 0
    while k < len(items):
        x = items[k]
        if k + 2 < len(items) and _is_word(items[k + 1], "of") and isinstance(items[k + 2], NounPosi):
            inner = items[k + 2]
            if isinstance(x, NounPosi) and not x.pronoun:
                out.append(_of_pair(x, inner, extra))
                k += 3
                continue
            if isinstance(x, Word) and (x.pos == "NUM" or x.lower in lx.DISTRIBUTIVE_DETS):
                out.append(_one_of(x, inner))  # "one of the chairs", "each of the lamps"
                k += 3
                continue
            if isinstance(x, Word) and x.lower in lx.MADE_WORDS:
                _made_of(out, inner)  # "made of wood": a material, not an object
                k += 3
                continue
        out.append(x)
        k += 1
    return out


def _of_pair(outer: NounPosi, inner: NounPosi, extra: list[Fact]) -> NounPosi:
    if outer.lemma in lx.QUANTITY_NOUNS:
        per = lx.QUANTITY_NOUNS[outer.lemma]
        if per is not None:
            inner.count = per * (outer.count or 1)
        elif inner.count is None:
            inner.plural = True
        inner.det = outer.det if outer.det != "bare" else "indef"
        inner.span = make_span(outer.span.start, inner.span.end)
        return inner
    if outer.drop == "part":
        return inner
    if inner.plural and inner.drop is None:
        extra.append(_holding_fact(inner, outer, HOLDING, make_span(outer.span.start, inner.span.end)))
    return outer  # "loaves of bread", "a cup of tea": the outer noun is the object


def _made_of(out: list[Item], material: NounPosi) -> None:
    nouns = [x for x in out if isinstance(x, NounPosi)]
    value = lx.material_of(material.lemma)
    if nouns and value is not None:
        nouns[-1].attrs.setdefault("material", value)


def _one_of(word: Word, inner: NounPosi) -> NounPosi:
    value = lx.number_value(word.lower)
    if word.lower in lx.DISTRIBUTIVE_DETS:
        inner.det = "each"
    elif value == 1:
        inner.det, inner.count, inner.plural = "one", 1, False
    elif value is not None:
        inner.count = value
    inner.span = make_span(word.start, inner.span.end)
    return inner


def _with_constructions(items: list[Item], extra: list[Fact]) -> list[Item]:
    """NP1 [filled] with NP2 [REL it]: NP2 in/on NP1. Without NP1 right before, NP2 just comes along."""
    out: list[Item] = []
    k = 0
    while k < len(items):
        x = items[k]
        step = 2 if _is_word(x, "full") and k + 1 < len(items) and _is_word(items[k + 1], "of") else 1
        opens = _is_word(x, "with") or step == 2
        if not opens or k + step >= len(items) or not isinstance(items[k + step], NounPosi):
            out.append(x)
            k += 1
            continue
        held = items[k + step]
        holder = _holder_before(out)
        k += step + 1
        if holder is None:
            out.append(held)  # "a man stands with a dog beside the car": a co-dependent
            continue
        name, k = _held_relation(items, k)
        if held.drop is None and not is_mass(held):
            extra.append(_holding_fact(held, holder, name, make_span(holder.span.start, held.span.end)))
    return out


def _holder_before(out: list[Item]) -> NounPosi | None:
    """The noun right before "with", or before "[is] filled with" / "full of"."""
    tail = list(out)
    if tail and isinstance(tail[-1], Word) and tail[-1].lower in lx.FILLING_WORDS:
        tail.pop()
        while tail and isinstance(tail[-1], Word) and (tail[-1].is_verbish or tail[-1].pos == "ADV"):
            tail.pop()  # "the glass is (completely) filled with"
    return tail[-1] if tail and isinstance(tail[-1], NounPosi) and not tail[-1].drop else None


def _held_relation(items: list[Item], k: int) -> tuple[str, int]:
    """"with a vase on it": the relation phrase before the pronoun; else the default holding."""
    if k + 1 < len(items) and isinstance(items[k], RelationMark) and isinstance(items[k + 1], NounPosi) \
            and items[k + 1].pronoun in _IT:
        return items[k].name, k + 2
    return HOLDING, k


def _holding_subject(items: list[Item]) -> tuple[NounPosi, int] | None:
    """"The desk has a monitor": (the desk, index of the verb) when a holding verb joins two nouns.
    The holder is the subject, not a supporter before the verb ("the bowl on the table contains")."""
    for k, x in enumerate(items):
        if isinstance(x, Word) and x.lemma.lower() in lx.HOLDING_VERBS and x.dep != "aux" and x.is_verbish:
            before = [y for n, y in enumerate(items[:k]) if isinstance(y, NounPosi)
                      and not (n > 0 and isinstance(items[n - 1], RelationMark))]
            after = [y for y in items[k + 1:] if isinstance(y, NounPosi)]
            if before and after and not isinstance(items[k - 1], RelationMark):
                return before[-1], k
    return None


def _supporters_after(items: list[Item], k: int, registry: Registry) -> list[NounPosi]:
    """The noun right after the phrase; for a two-place relation also the one after "and"."""
    sups = []
    if k + 1 < len(items) and isinstance(items[k + 1], NounPosi):
        sups.append(items[k + 1])
        spec = registry.get(items[k].name)
        if spec is not None and spec.arity >= 2 and k + 3 < len(items) and isinstance(items[k + 3], NounPosi) \
                and isinstance(items[k + 2], Word) and (items[k + 2].pos == "CCONJ" or items[k + 2].tag == "CC"):
            sups.append(items[k + 3])
    return sups


def _assign_roles(items: list[Item], span: Span, has_verb: bool, registry: Registry, words: list[Word],
                  holder: NounPosi | None, extra: list[Fact]) -> Fact:
    """Supporters follow their relation phrase; the dependent is the noun that follows none."""
    relations, taken, passive, last_supporter = [], set(), False, None
    for k, x in enumerate(items):
        if isinstance(x, RelationMark):
            sups = _supporters_after(items, k, registry)
            end = sups[-1].span.end if sups else x.span.end
            rel = RelationPosi(x.name, sups, make_span(x.span.start, end))
            taken.update(id(s) for s in sups)
            passive = passive or is_passive(words, x)
            stacked = last_supporter is not None and last_supporter[0] == k - 1
            if stacked and _both_support(registry, last_supporter[1], rel):
                # "on the shelf above the desk": the second phrase places the shelf, not the books
                extra.append(Fact([items[k - 1]], [rel], rel.span))
            else:
                relations.append(rel)
            last_supporter = (k + len(sups) * 2 - 1, rel) if sups else None
    candidates = [np for np in _nps(items) if id(np) not in taken]
    if holder is not None:
        relations = _bind_holder(holder, relations, candidates)
    dependents, standalone = _choose_dependents(items, candidates, relations)
    if passive and len(relations) == 1 and dependents:
        # "the table is surrounded by chairs": the chairs are around the table
        relations[0].supporters, dependents = dependents, relations[0].supporters
    for np in dependents + standalone:
        np.role = "dependent"
    for r in relations:
        for s in r.supporters:
            s.role = "supporter"
    negated = any(isinstance(x, Word) and (x.lower in lx.NEGATIONS or x.dep == "neg") for x in items) \
        or any(np.det == "none" for np in _nps(items))
    for r in relations:
        r.negated = negated
    _predicative_attributes(items, dependents)
    nps = _nps(items)
    last_role = nps[-1].role if nps and nps[-1].role else "dependent"
    return Fact(dependents, relations, span, has_verb, last_role, standalone)


def _both_support(registry: Registry, first: RelationPosi, second: RelationPosi) -> bool:
    specs = registry.get(first.name), registry.get(second.name)
    return all(spec is not None and spec.support for spec in specs) and len(first.supporters) == 1


def _bind_holder(holder: NounPosi, relations: list[RelationPosi],
                 candidates: list[NounPosi]) -> list[RelationPosi]:
    """"The desk has a monitor on it": the holder is the supporter of "it", or of a default relation."""
    if holder in candidates:
        candidates.remove(holder)
    for r in relations:
        r.supporters = [holder if s.pronoun in _IT else s for s in r.supporters]
    if not relations:
        relations = [RelationPosi(HOLDING, [holder], holder.span)]
    return relations


def _choose_dependents(items: list[Item], candidates: list[NounPosi], relations: list[RelationPosi]):
    """One dependent per block: the noun nearest before the first relation phrase, else the first after."""
    if len(candidates) <= 1 or not relations:
        return candidates, []
    first_mark = next((x.first for x in items if isinstance(x, RelationMark)), None)
    if first_mark is None:
        return candidates, []
    before = [np for np in candidates if np.last < first_mark]
    chosen = before[-1] if before else candidates[0]
    return [chosen], [np for np in candidates if np is not chosen]


def _predicative_attributes(items: list[Item], dependents: list[NounPosi]) -> None:
    """"The mouse is black": a colour or size after the verb describes the block's one dependent."""
    if len(dependents) != 1:
        return
    after_verb = False
    for x in items:
        if isinstance(x, Word) and x.is_verbish:
            after_verb = True
        elif isinstance(x, Word) and after_verb and x.pos == "ADJ":
            for key, reader in (("color", lx.color_of), ("size", lx.size_of), ("material", lx.material_of)):
                if (value := reader(x.text)) is not None:
                    dependents[0].attrs.setdefault(key, value)
