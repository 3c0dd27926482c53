"""English front end: a landmark left unsaid after a "with" list ("a house with a shed behind").

People name what a thing comes with and where, and leave the landmark out because it is the
holder: "a tall building with palm trees, lamps and flags in front", "a desk with a lamp on top",
"a hut with a pond nearby", "a bed with a nightstand on each side", "a cabin with a lake at the
back". The relation phrase then ends the block, or is followed by a side noun with no "of"
("front", "top", "back", "side"), which alone names no object.

* `mark_ellipses` (per block, before the with constructions; only after a "with" or a holding verb
  in the sentence, where a holder can be the landmark) reads such a phrase as the relation the
  registry has for it with "of" ("in front" is `in front of`, "on top" `on top of`, "at the back"
  `at the back of`), and puts a stand-in "it" after it: `Ellipsis`. In the block of the "with",
  the with construction binds that "it" to the holder ("with X REL it"); after "has", to the
  subject ("the desk has a lamp on top").
* `bind_ellipses` (per sentence, before the joins) binds a stand-in in a block that goes on with
  the "with" list ("…, lamps and flags in front") to its holder, and gives every companion the
  list named since the "with" the same relation: they are all in front of the building.
* A stand-in that no "with" list takes is undone, so the sentence reads as it did without it:
  "a man stands in front" leaves "front" out with a warning, "a boy sits behind" warns that
  "behind" has no object after it.

Scene regions stay regions ("in the background", "on the left", docs/architecture.md §15); only
the region phrases that name a side of a thing ("at the back", "at the front") are read as that
side of the holder, unless the holder is a ground ("a stage with drums at the back": the scene's
back, where the stage is). Nothing is bound when the noun before the phrase is left out ("a glass
with water inside"): the phrase is the block's again, and reported.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..relations import Registry
from . import lexicon as lx
from .block_meaning import HOLDING, Fact, RelationPosi
from .holding import WEAR, held_relation
from .nounphrase import Item, NounPosi
from .phrases import RelationMark
from .tokens import Word, make_span

# The side nouns that, right after a relation phrase and with no "of", name a side of the
# landmark left unsaid ("in front", "on top", "at the back", "on each side").
SIDE_NOUNS = frozenset({"front", "back", "top", "side", "sides", "rear"})


@dataclass
class Ellipsis:
    """What a stand-in "it" replaced: the relation phrase's own relation and its side noun."""

    name: str
    part: NounPosi | None
    region: bool  # the phrase was a scene region's ("at the back")


def mark_ellipses(items: list[Item], words: list[Word], registry: Registry) -> list[Item]:
    """Each relation phrase whose landmark is left unsaid, as its relation and a stand-in "it"."""
    names: dict[str, str] | None = None
    out: list[Item] = []
    k = 0
    while k < len(items):
        x = items[k]
        nxt = items[k + 1] if k + 1 < len(items) else None
        if not isinstance(x, RelationMark) or not out or not _after_with(words, x):
            out.append(x)
            k += 1
            continue
        spec = registry.get(x.name)
        side = _side_noun(nxt)
        region = spec is not None and spec.arity == 0
        bare = nxt is None and spec is not None and spec.arity == 1 and not region
        if region:
            side = None  # a region's own words: "at the back"
        if side is None and not bare and not (region and _names_side(words, x)):
            out.append(x)
            k += 1
            continue
        last = side.last if side is not None else x.last
        if names is None:
            names = dict(registry.phrases())
        phrase = " ".join(w.lower for w in words[x.first : last + 1])
        name = names.get(f"{phrase} of") or (x.name if bare else None)
        target = registry.get(name) if name is not None else None
        if target is None or target.arity != 1:
            out.append(x)
            k += 1
            continue
        end = side.span.end if side is not None else x.span.end
        span = make_span(x.span.start, end)
        out.append(RelationMark(x.first, last, name, span))
        ellipsis = Ellipsis(x.name, side, region)
        out.append(NounPosi.unnamed(span, first=last, last=last, det="def", pronoun="it", ellipsis=ellipsis))
        k += 2 if side is not None else 1
    return out


_LIST_TAGS = frozenset({"DET", "NUM", "ADJ", "NOUN", "PROPN", "CCONJ", "ADV"})  # noun phrases, "and"


def _list_word(words: list[Word], j: int) -> bool:
    """A word of a list of noun phrases: a noun phrase's word, a comma, an "and", or the first half
    of a compound noun the tagger read as a verb ("deck chairs", `retag` mends it in its block)."""
    w = words[j]
    if w.pos in _LIST_TAGS or w.text in (",", "-"):
        return True
    after = words[j + 1] if j + 1 < len(words) else None
    return (
        w.pos == "VERB"
        and w.tag in ("VB", "VBP")
        and after is not None
        and after.pos == "NOUN"
        and lx.is_wordnet_compound(f"{w.lower} {after.lemma.lower()}")
    )


def list_ends_in_ellipsis(words: list[Word], start: int) -> bool:
    """Whether the "with" list after words[start] ends in a relation phrase whose landmark is left
    unsaid, across its commas and "and"s ("a hotel with palm trees, lamps and flags in front"):
    noun phrases, then the phrase, then the end of the clause or a side noun with no "of"."""
    j = _after_list_phrase(words, start)  # None: a verb or a preposition of its own, not only nouns
    if j is None:
        return False
    if j < len(words) and words[j].lower in SIDE_NOUNS and words[j].relation is None:
        j += 1  # "in front", "on top"
        if j < len(words) and words[j].lower == "of":
            return False
    return j >= len(words) or words[j].pos in ("PUNCT", "CCONJ")


def list_ends_on_it(words: list[Word], start: int) -> bool:
    """Whether the "with" list after words[start] ends in a relation phrase to a plain "it" or
    "them" that ends the clause ("a cafe with tables and parasols in front of it"): noun phrases,
    commas and "and"s, then the phrase and the pronoun."""
    j = _after_list_phrase(words, start)
    if j is None or j >= len(words) or words[j].lower not in ("it", "them"):
        return False
    return j + 1 >= len(words) or words[j + 1].pos in ("PUNCT", "CCONJ")


def list_ends_on_ground(words: list[Word], start: int) -> bool:
    """Whether the "with" list after words[start] ends in a relation phrase to a ground the catalog
    models ("a restaurant with tables and chairs on a terrace"): noun phrases, commas and "and"s,
    the phrase, then a noun phrase whose noun is a ground."""
    j = _after_list_phrase(words, start)
    if j is None:
        return False
    while j < len(words) and words[j].pos in ("DET", "NUM", "ADJ"):
        j += 1
    return j < len(words) and words[j].pos == "NOUN" and lx.is_ground_kind(words[j].lemma.lower())


def _after_list_phrase(words: list[Word], start: int) -> int | None:
    """Where the landmark begins when the "with" list after words[start] (noun phrases, commas and
    "and"s) ends in a relation phrase: the index after that phrase; None when it ends otherwise."""
    j = start + 1
    while j < len(words) and words[j].relation is None:
        if not _list_word(words, j):
            return None
        j += 1
    if j >= len(words) or j == start + 1:
        return None
    j += 1
    while j < len(words) and words[j].relation is not None and not words[j].phrase_start:
        j += 1
    return j


def _side_noun(x: Item | None) -> NounPosi | None:
    if isinstance(x, NounPosi) and x.drop == "part" and not x.of_part and x.lemma in SIDE_NOUNS:
        return x
    return None


def _after_with(words: list[Word], mark: RelationMark) -> bool:
    """Whether a "with" or a holding verb ("has", "holds") comes before the phrase in its sentence:
    only a holder there can be the landmark left unsaid ("the desk has a lamp on top")."""
    return any(w.lower == "with" or w.lemma.lower() in lx.HOLDING_VERBS for w in words[: mark.first])


def _names_side(words: list[Word], mark: RelationMark) -> bool:
    """A region phrase that names a side of a thing ("at the back")."""
    return any(w.lower in SIDE_NOUNS for w in words[mark.first : mark.last + 1])


def is_stand_in(np: NounPosi) -> bool:
    return np.ellipsis is not None


def bind_ellipses(facts: list[Fact], extras: list[Fact], registry: Registry) -> None:
    """Bind the stand-ins of the blocks that go on with a "with" list to its holder (the list's
    companions get their relation too), then undo the stand-ins nobody took."""
    holder: NounPosi | None = None
    it: NounPosi | None = None  # what "it" after the list is: the holder, or the clause's subject
    run: list[Fact] = []  # the list so far: the with construction's fact, then bare noun blocks
    for fact in facts:
        if fact.list_holder is not None and fact.list_holder.lemma:
            holder, it = fact.list_holder, _it_of(fact, fact.list_holder)
            # ", with a mirror and a clock on top": a block that opened with "with" holds its own list
            run = [f for f in extras if _holds(f, holder)] + ([fact] if _holds(fact, holder) else [])
            continue
        if holder is not None and it is not None and _ends_list_on_it(fact):
            # "a table with plates, cups and a basket on it", "a rack by the door with two coats and
            # a hat hanging on it": "it" is what the list is with, and what the list is on or in
            relations = list(fact.relations)
            for r in relations:
                r.supporters = [it]
            spec = registry.get(relations[0].name)
            if len(relations) == 1 and spec is not None and spec.support in ("top", "inside"):
                for f in run:
                    if not _parts_or_worn(f, holder, registry):
                        f.relations = [RelationPosi(r.name, [it], r.span, phrase=r.phrase) for r in relations]
            elif len(relations) == 1 and spec is not None and spec.side is not None and it is holder:
                # "a cafe with tables and parasols in front of it": what stands by the holder anyway
                # (no top or inside holds it) stands where the last of the list does
                for f in run:
                    if _by_its_side(f, holder, registry):
                        f.relations = [RelationPosi(r.name, [it], r.span, phrase=r.phrase) for r in relations]
            holder, it, run = None, None, []
            continue
        if holder is None or fact.has_verb or fact.standalone or not fact.dependents:
            holder, it, run = None, None, []
            continue
        if not fact.relations:
            run.append(fact)
            continue
        if all(r.supporters and all(map(_takes(holder), r.supporters)) for r in fact.relations):
            relations = list(fact.relations)
            for r in relations:
                r.supporters = [holder]
            for f in run + [fact]:  # "two palm trees, lamps and flags in front": all of them
                if _parts_or_worn(f, holder, registry):
                    # "towers and a spire on top", "a man with a hat and a dog behind": its own, worn
                    f.relations = [RelationPosi(HOLDING, [holder], f.span)]
                elif f is not fact:
                    f.relations = [RelationPosi(r.name, [holder], r.span, phrase=r.phrase) for r in relations]
            run = []  # "…, a chair in front and a bin nearby": the list goes on
            continue
        holder, it, run = None, None, []
    for fact in facts + extras:
        for r in fact.relations:
            if any(is_stand_in(s) for s in r.supporters):
                _undo(r)


def _it_of(fact: Fact, holder: NounPosi) -> NounPosi | None:
    """What "it" after the "with" list of `fact` names: the holder, or, when the holder is the
    landmark of the clause's relation, the clause's subject ("a coat rack by the door with coats
    on it"), which no person is ("a man behind a counter with bottles on it": the counter's);
    None for a person holder, whom "it" does not name."""
    if lx.is_person(holder.lemma):
        return None
    subject = next((d for d in fact.dependents if not d.pronoun and d.drop is None and d.lemma), None)
    landmark = any(holder in r.supporters for r in fact.relations)
    if landmark and subject is not None and subject is not holder and not lx.is_person(subject.lemma):
        return subject
    return holder


def _ends_list_on_it(fact: Fact) -> bool:
    """A block after an "and" that names more things and places them against a plain "it" ("and a
    basket on it", "and a hat hanging on it")."""
    return (
        fact.and_right_before
        and bool(fact.dependents)
        and not fact.standalone
        and len(fact.relations) == 1
        and len(fact.relations[0].supporters) == 1
        and fact.relations[0].supporters[0].pronoun in lx.PRONOUNS_SINGULAR
        and not is_stand_in(fact.relations[0].supporters[0])
        and not any(np.pronoun or lx.is_being(np.lemma) for np in fact.dependents)
    )


def _takes(holder: NounPosi):
    """Whether a stand-in is the holder's: a side of it, not the back of a ground ("a stage with a
    piano and drums at the back" is the scene's back, where the stage is)."""

    def takes(np: NounPosi) -> bool:
        return is_stand_in(np) and not (np.ellipsis.region and lx.is_ground_kind(holder.lemma))

    return takes


def _parts_or_worn(fact: Fact, holder: NounPosi, registry: Registry) -> bool:
    """Whether the fact's nouns are parts of the holder ("a church with towers and a spire on top")
    or clothes it wears ("a man with a hat and a dog behind"): held, wherever the rest stands."""
    return all(held_relation(holder.lemma, np.lemma, np.quantity, registry) in (None, WEAR) for np in fact.dependents)


def _by_its_side(fact: Fact, holder: NounPosi, registry: Registry) -> bool:
    """Whether every noun of the fact stands by the holder when held (no support relation holds it)."""
    for np in fact.dependents:
        name = held_relation(holder.lemma, np.lemma, np.quantity, registry)
        spec = registry.get(name) if name else None
        if spec is None or spec.support:
            return False
    return bool(fact.dependents)


def _holds(fact: Fact, holder: NounPosi) -> bool:
    return (
        len(fact.relations) == 1
        and fact.relations[0].name == HOLDING
        and len(fact.relations[0].supporters) == 1
        and fact.relations[0].supporters[0] is holder
        and bool(fact.dependents)
    )


def _undo(r: RelationPosi) -> None:
    """The relation as it was read without the stand-in: its own name, its side noun (which then
    leaves with its warning), or no supporter (which the joins report)."""
    stand_in = next(s for s in r.supporters if is_stand_in(s))
    e: Ellipsis = stand_in.ellipsis
    r.name = e.name
    r.supporters = [e.part] if e.part is not None else []
