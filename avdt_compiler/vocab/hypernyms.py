"""Open vocabulary: map a noun the catalog lacks to the nearest catalog kind through WordNet.

The walk starts at the noun's physical senses and climbs the hypernym graph breadth-first;
the first synset one of whose lemmas names a kind wins ("loveseat" → sofa, "beagle" → hound →
hunting dog → dog). It never climbs past the generic top of the hierarchy (object, artifact,
instrumentality, organism, …): an answer from there would say nothing about shape or size.
When no ancestor is a kind, a close cousin is tried: a kind that shares a small, specific
ancestor with the noun a step or two up ("ottoman" and chair are both seats; "saucer" and
plate are both dishes) or that lies just below the noun ("bin" → trash can).

A kind's name claims only the senses of the kind's own family: its lexicographer class (an
animal, a food, an artifact; see kind_family), never a named instance (the Mobile River is no
mobile), never a place (the catalog's toilet is the fixture, not the room WordNet also calls
a toilet).
"""

from __future__ import annotations

import functools
from collections.abc import Iterable, Mapping
from typing import NamedTuple

from avdt_compiler.vocab.categories import ARTIFACT, PROMINENT, in_subtree, physical_senses, readings
from avdt_compiler.vocab.morphy import lemmatize_noun, normalize, wordnet_lemma
from avdt_compiler.vocab.table import Sense, WordNetTable, wordnet

MAX_DEPTH = 10  # WordNet's physical branches are at most ~18 deep; kinds sit far below the top
COUSIN_UP = 2  # how far above the noun a shared ancestor may be
COUSIN_REACH = 2  # steps up to the shared ancestor plus steps down to the kind, at most
# WordNet files organisms under groupings an artifact's lineage lacks (a donkey is an ass, an ass
# an equine, and a horse is an equine too): a cousin of an animal or a plant may share an
# ancestor two steps up, when the kind lies right below it.
ORGANISM_CLASSES = frozenset({"noun.animal", "noun.plant"})
COUSIN_PENALTY = 1  # a cousin counts as this much farther than an ancestor as many steps away
SECONDARY_REACH = 1  # steps from a reading of another class than the first to its kind, at most
COUSIN_MAX_FAMILY = 200  # a shared ancestor with more descendants than this is too broad
# A kind below the noun answers for it only if the kind's family is this share of the noun's: a
# vessel is mostly ships and boats, a seat chairs, but furniture is not mostly tables.
COUSIN_DOWN_SHARE = 0.1

# Too generic to answer "what does it look like"; the walk stops there.
GENERIC = (
    ("entity", "noun.Tops", 1),
    ("physical entity", "noun.Tops", 1),
    ("object", "noun.Tops", 1),
    ("whole", "noun.Tops", 1),
    ("artifact", "noun.Tops", 1),
    ("thing", "noun.Tops", 1),
    ("living thing", "noun.Tops", 1),
    ("organism", "noun.Tops", 1),
    ("causal agent", "noun.Tops", 1),
    ("matter", "noun.Tops", 1),
    ("substance", "noun.Tops", 1),
    ("substance", "noun.Tops", 2),
    ("natural object", "noun.Tops", 1),
    ("instrumentality", "noun.artifact", 1),
    ("part", "noun.artifact", 1),
    ("part", "noun.object", 1),
    ("commodity", "noun.artifact", 1),
    ("consumer goods", "noun.artifact", 1),
    ("durables", "noun.artifact", 1),
)


DEFAULT_CLASS = "noun.artifact"  # a kind WordNet does not know is taken for a made thing
SUBTREE_FAMILIES = frozenset({"container", "clothing"})  # families of made things a catalog may declare


def nearest_kind(
    lemma: str, kinds: Iterable[str] | Mapping[str, str], classes: Mapping[str, str] | None = None
) -> tuple[str, str] | None:
    """The catalog kind nearest to lemma, with how it was found, or None.

    ``kinds`` holds the names a catalog answers to (kind names and synonyms, spaces in compounds),
    or maps each such name to the kind it stands for; the answer is one of those names, spelled
    as given, and how is "exact" (the noun or its singular is a name), "synonym" (a WordNet
    synonym is: couch → sofa) or "hypernym". With a mapping, a catalog synonym claims only the
    WordNet senses that are related to its kind's: "tower" naming the computer case must not
    make every lighthouse and silo a computer. ``classes`` may give a kind's lexicographer class
    as the catalog knows it ("noun.animal" for its dog, "noun.artifact" for its mouse, or a family
    of made things, "container" for its box): its names then claim only senses of that class
    (see kind_family).
    """
    given = dict(kinds) if isinstance(kinds, Mapping) else {name: name for name in kinds}
    names = _normalized(tuple(given))
    w = normalize(lemma)
    for form in (w, lemmatize_noun(w)):
        if form in names:
            return names[form], "exact"
    wn = wordnet()
    keys = tuple(sorted(names))
    declared = {normalize(k): c for k, c in (classes or {}).items()}
    targets = tuple(normalize(given[names[key]]) for key in keys)
    index = _name_index(wn, keys, targets, tuple(declared.get(t, "") for t in targets))
    main, demoted, fallback = _fruit_first(*readings(w))
    fallback = demoted + fallback
    synonym = {"main": _synonym(main, index), "fallback": _synonym(fallback, index)}
    if synonym["main"] is not None:
        return names[synonym["main"]], "synonym"
    near = _nearest(wn, main, index)
    # A direct hypernym of the main reading beats a synonym of a rarer one: a convertible is a
    # car before it is a sofa bed. A far one does not: "speaker" is mostly a person who talks
    # (talker → communicator → person), but a catalog that has "loudspeaker" means the device.
    # A fruit beats its tree at any distance (see _fruit_first).
    if near is not None and (near[1] <= 1 or demoted):
        return names[near[0]], "hypernym"
    if synonym["fallback"] is not None:
        return names[synonym["fallback"]], "synonym"
    if near is None:  # the rarer readings, held to the main reading's class like its own others
        # Only the tagged ones (and a fruit's tree) climb: an untagged reading is WordNet's order
        # alone, too weak to outvote a tagged main reading that reaches no kind ("flag" the banner
        # is not a stone for its paving-stone reading; a labelled placeholder is the better answer).
        rarer = [s for s in fallback if s.count or s in demoted]
        near = _nearest(wn, rarer, index, main[0] if main else None)
    return None if near is None else (names[near[0]], "hypernym")


def _fruit_first(main: list[Sense], fallback: list[Sense]) -> tuple[list[Sense], list[Sense], list[Sense]]:
    """(main, demoted, fallback): WordNet names every fruit after its tree too ("peach", "plum",
    "lime": the fruit and the tree, neither tagged); where nothing tells them apart, a scene's
    peach is the fruit in a bowl, and a peach tree says so. The plant readings are demoted."""
    if any(s.count for s in main) or not any(s.lexname == "noun.food" for s in main):
        return main, [], fallback
    plants = [s for s in main if s.lexname == "noun.plant"]
    return [s for s in main if s.lexname != "noun.plant"], plants, fallback


def _synonym(senses: list[Sense], index: NameIndex) -> str | None:
    return next((index.claims[s.synset] for s in senses if s.synset in index.claims), None)


def _nearest(
    wn: WordNetTable, senses: list[Sense], index: NameIndex, first: Sense | None = None
) -> tuple[str, int] | None:
    """The kind at the least distance from any of senses, with that distance; ties go to the
    earlier sense.

    An ancestor's distance is its depth; a cousin's is the steps up to the shared ancestor and
    down to the kind plus COUSIN_PENALTY (so an ancestor wins a tie). A near cousin ("ottoman"
    → seat → chair) thus beats a far ancestor through another reading (an Ottoman Turk → … →
    person).

    A reading of another class than the first (heaviest) one, or than ``first`` (the main reading,
    when these are the fallbacks), answers only through a kind at most
    SECONDARY_REACH steps up or down: the rice in a scene is the food, and the rice plant's far
    ancestor "plant" says nothing about it; the fox is no person, though WordNet also calls a sly
    one a fox; but a seat is a chair before it is a backside. A kind that names the reading
    itself still does.
    """
    best: tuple[int, int, int, str] | None = None
    first = first or (senses[0] if senses else None)
    first_class = family_class(first.synset, first.lexname) if first else ""
    for cousin, find in enumerate((_climb, _cousin)):
        if cousin and best is not None and best[0] <= 1 + COUSIN_PENALTY:
            break  # no cousin can be nearer (one step down at least); skip building the index
        for order, sense in enumerate(senses):
            found = find(wn, sense.synset, index)
            reach = SECONDARY_REACH + cousin * COUSIN_PENALTY
            if found is not None and found[1] > reach and family_class(sense.synset, sense.lexname) != first_class:
                continue
            if found is not None and (best is None or (found[1], cousin, order) < best[:3]):
                best = (found[1], cousin, order, found[0])
    return None if best is None else (best[3], best[0])


def _climb(wn: WordNetTable, start: int, index: NameIndex) -> tuple[str, int] | None:
    """Breadth-first up the hypernyms: the kind named by the nearest ancestor (or start itself).

    A synset no kind names may still be called by a compound whose head is a kind of the same
    family ("crib" → baby bed, and a bed is furniture too): that answer counts COUSIN_PENALTY
    farther, like a cousin, so a kind naming an ancestor as near wins.
    """
    generic = _generic(wn)
    level, seen = [start], {start}
    best: tuple[str, int] | None = None
    for depth in range(MAX_DEPTH + 1):
        if best is not None and best[1] <= depth:
            return best
        for synset in level:
            if synset in index.claims:
                return index.claims[synset], depth
        if best is None:
            for synset in level:
                head = _compound_head(wn, synset, index)
                if head is not None:
                    best = (head, depth + COUSIN_PENALTY)
                    break
        level = [p for s in level for p in wn.hypernyms(s) if p not in seen and p not in generic]
        seen.update(level)
        if not level:
            break
    return best


def _compound_head(wn: WordNetTable, synset: int, index: NameIndex) -> str | None:
    """A kind that heads one of synset's compound lemmas and shares a small, specific ancestor
    with it ("baby bed" → bed: both furniture; "hot dog" → dog fails: a sandwich is no canine)."""
    for compound in wn.compounds.get(synset, ()):
        words = compound.split()
        for i in range(1, len(words)):
            head = " ".join(words[i:])
            for claimed in index.senses.get(head, ()):
                if _kin(wn, synset, claimed):
                    return head
    return None


def _kin(wn: WordNetTable, a: int, b: int) -> bool:
    """Whether two synsets meet at a specific ancestor (not generic, a family of at most
    COUSIN_MAX_FAMILY) within COUSIN_UP steps of each."""
    shared = _near_ancestors(wn, a) & _near_ancestors(wn, b)
    return any(_family_size(wn, s) <= COUSIN_MAX_FAMILY for s in shared)


@functools.lru_cache(maxsize=8192)
def _near_ancestors(wn: WordNetTable, synset: int) -> frozenset[int]:
    generic = _generic(wn)
    level, found = {synset}, {synset}
    for _ in range(COUSIN_UP):
        level = {p for s in level for p in wn.hypernyms(s)} - generic
        found |= level
    return frozenset(found)


def _cousin(wn: WordNetTable, start: int, index: NameIndex) -> tuple[str, int] | None:
    """A kind below a close, specific ancestor of start (or below start itself: "bin" → trash
    can), with its distance; the most common kind wins among equally near ones.

    Closer than an ancestor may be (COUSIN_REACH steps, more only for organisms); below the noun,
    only a kind that is much of it (COUSIN_DOWN_SHARE); and only at a
    synset that is the kind's own thing: a catalog synonym's broader sense ("swine" for the pig)
    answers for what lies below it, not for its siblings (a llama is an even-toed ungulate too).
    """
    generic = _generic(wn)
    children = wn.children
    organism = wn.lexname(start) in ORGANISM_CLASSES
    level, seen = [start], {start}
    best: tuple[int, int, str] | None = None
    for up in range(COUSIN_UP + 1):
        if up:
            level = [p for s in level for p in wn.hypernyms(s) if p not in seen and p not in generic]
            seen.update(level)
        reach = COUSIN_REACH - up if not (organism and up) else 1
        for ancestor in level:
            if reach < 1 or _family_size(wn, ancestor) > COUSIN_MAX_FAMILY:
                continue
            for down, synset in _descendants(children, ancestor, reach):
                if not up and _family_size(wn, synset) + 1 < COUSIN_DOWN_SHARE * _family_size(wn, ancestor):
                    continue  # one arbitrary member of a broad noun ("furniture" → table)
                if synset in index.claims and synset not in index.broad:
                    name = index.claims[synset]
                    candidate = (up + down + COUSIN_PENALTY, -_tag_total(wn, name), name)
                    best = candidate if best is None or candidate < best else best
    return None if best is None else (best[2], best[0])


def _descendants(children: dict[int, tuple[int, ...]], root: int, limit: int) -> list[tuple[int, int]]:
    found, level = [], [root]
    for down in range(1, limit + 1):
        level = [c for s in level for c in children.get(s, ())]
        found += [(down, s) for s in level]
    return found


class NameIndex(NamedTuple):
    """Which catalog name each WordNet synset realises, and the reverse."""

    claims: dict[int, str]  # synset → name
    senses: dict[str, tuple[int, ...]]  # name → the synsets it claims
    broad: frozenset[int] = frozenset()  # claimed by a synonym for more than its kind's thing


@functools.lru_cache(maxsize=64)
def _name_index(
    wn: WordNetTable, names: tuple[str, ...], kinds: tuple[str, ...], classes: tuple[str, ...]
) -> NameIndex:
    """Synset → the kind name it realises, from each name's prominent physical senses.

    A name claims its main physical sense and the senses it heads (is the synset's first word
    of) that are tagged or weigh at least PROMINENT of the main one: kind "book" claims both
    the written work and the bound volume, kind "bowl" the dish but not the stadium WordNet
    also calls a bowl, kind "pot" the cooking pot but not the toilet ("toilet, …, pot, …").
    Only senses of the kind's family count (kind_family: the catalog's mouse is no rodent, its
    drill no baboon); never a named instance (Mobile River, Mars: WordNet's proper names),
    never a place (the room WordNet calls a toilet, the pit it calls a fire pit): a kind is a
    thing in the scene, and rooms and regions are where things are; an establishment (a shop, a
    bakery) is a place one is in but a building one stands by, so a kind may claim it.
    A synonym (``kinds[i]`` differs from ``names[i]``) claims only senses akin to its kind's
    (see _kin): the catalog means its own thing by it; a kind WordNet lacks is represented by
    the senses two of its synonyms share ("cell phone", "mobile phone" for a smartphone, so its
    "mobile" does not claim the hanging sculpture). A synset several names claim goes to
    the name it is the more prominent sense of. A name WordNet lacks claims nothing: its senses
    would be its head word's, and "stuffed animal" is not what every animal is nearest to.
    """
    synonyms: dict[str, list[str]] = {}
    for name, kind in zip(names, kinds):
        if name != kind:
            synonyms.setdefault(kind, []).append(name)
    claims: dict[int, tuple[float, str]] = {}
    broad: set[int] = set()
    for name, kind, declared in zip(names, kinds, classes):
        lemma = wordnet_lemma(name)
        senses = physical_senses(lemma) if lemma is not None else []
        family = kind_family(kind, declared)
        within = declared if declared in SUBTREE_FAMILIES and _has_sense_in(kind, declared) else ""
        own = _own_senses(kind, tuple(synonyms.get(kind, ()))) if kind != name else ()
        for sense in senses:
            share = sense.weight / senses[0].weight
            if share < 1.0 and not (sense.head and (sense.count > 0 or share >= PROMINENT)):
                continue
            if wn.is_instance(sense.synset) or family_class(sense.synset, sense.lexname) not in family:
                continue
            if within and not in_subtree(sense.synset, within):
                continue  # the catalog's box is a container, not the theatre box WordNet also calls one
            if in_subtree(sense.synset, "place") and not in_subtree(sense.synset, "establishment"):
                # a kind is a thing in the scene; rooms and regions are where it is (a shop, which
                # one is in too, is a building to stand by: nlp decides by its role)
                continue
            if own and not _akin_to_kind(wn, sense.synset, own):
                continue
            if sense.synset not in claims or (share, name) > claims[sense.synset]:
                claims[sense.synset] = (share, name)
                if own and not any(k == sense.synset or k in wn.ancestors(sense.synset) for k in own):
                    broad.add(sense.synset)  # "building" for the house, "swine" for the pig
                else:
                    broad.discard(sense.synset)
    by_name: dict[str, list[int]] = {}
    for synset, (_share, name) in claims.items():
        by_name.setdefault(name, []).append(synset)
    return NameIndex(
        {synset: claim[1] for synset, claim in claims.items()},
        {name: tuple(synsets) for name, synsets in by_name.items()},
        frozenset(broad),
    )


@functools.lru_cache(maxsize=1024)
def kind_family(kind: str, declared: str = "") -> frozenset[str]:
    """The lexicographer classes a kind's own thing is filed in (see family_class).

    The class the catalog declares for the kind (its dog is an animal, its mouse an artifact),
    when WordNet files some sense of the name there or does not know the name at all; else the
    classes of the name's main readings (the catalog's lawn is a plant, WordNet's a location);
    for a kind WordNet does not know and nothing is declared for, DEFAULT_CLASS. A declared
    family of made things (SUBTREE_FAMILIES: "container", "clothing") is of class artifact, and
    the kind's names then claim only senses in that family where the name has one.
    """
    if declared in SUBTREE_FAMILIES:
        declared = DEFAULT_CLASS
    senses = physical_senses(kind)
    if declared and (not senses or any(family_class(s.synset, s.lexname) == declared for s in senses)):
        return frozenset({declared})
    main = frozenset(family_class(s.synset, s.lexname) for s in readings(kind)[0])
    return main or frozenset({declared or DEFAULT_CLASS})


@functools.lru_cache(maxsize=1024)
def _has_sense_in(kind: str, family: str) -> bool:
    return any(in_subtree(s.synset, family) for s in physical_senses(kind))


@functools.lru_cache(maxsize=8192)
def family_class(synset: int, lexname: str) -> str:
    """A sense's lexicographer class for comparing families: its file, except that a top synset
    ("person", "plant") takes its hyponyms' class and a publication (filed under communication,
    but below artifact: a book, a magazine) counts as an artifact."""
    wn = wordnet()
    if lexname == "noun.communication" and wn.synset_of(*ARTIFACT) in wn.ancestors(synset):
        return DEFAULT_CLASS
    if lexname != "noun.Tops":
        return lexname
    from collections import Counter

    kids = Counter(wn.lexname(c) for c in wn.children.get(synset, ()))
    kids.pop("noun.Tops", None)
    return kids.most_common(1)[0][0] if kids else lexname


@functools.lru_cache(maxsize=1024)
def _kind_senses(kind: str) -> tuple[int, ...]:
    """The physical synsets of a kind's own name, or of its head word if WordNet lacks the
    name ("traffic cone" → cone); none if WordNet knows neither."""
    return tuple(s.synset for s in physical_senses(kind))


def _own_senses(kind: str, synonyms: tuple[str, ...]) -> tuple[int, ...]:
    """The synsets a kind stands for: its name's (_kind_senses), or, for a name WordNet lacks,
    the main readings that at least two of its synonyms share."""
    own = _kind_senses(kind)
    if own or len(synonyms) < 2:
        return own
    votes: dict[int, int] = {}
    for synonym in synonyms:
        lemma = wordnet_lemma(synonym)
        for synset in {s.synset for s in readings(lemma)[0]} if lemma is not None else ():
            votes[synset] = votes.get(synset, 0) + 1
    return tuple(synset for synset, n in votes.items() if n >= 2)


def _akin_to_kind(wn: WordNetTable, synset: int, own: tuple[int, ...]) -> bool:
    """Whether a synonym's sense means the kind's thing: the same synset, one above or below it
    (the catalog's house answering to "building"), or a near cousin (see _kin)."""
    lineage = wn.ancestors(synset)
    return any(k == synset or k in lineage or synset in wn.ancestors(k) or _kin(wn, synset, k) for k in own)


@functools.lru_cache(maxsize=64)
def _normalized(kinds: tuple[str, ...]) -> dict[str, str]:
    return {normalize(k): k for k in kinds}


@functools.cache
def _generic(wn: WordNetTable) -> frozenset[int]:
    return frozenset(wn.synset_of(*name) for name in GENERIC)


def generic_synsets() -> frozenset[int]:
    """The synsets too generic to say what a thing is (GENERIC): an object, a whole, a part."""
    return _generic(wordnet())


@functools.lru_cache(maxsize=4096)
def _family_size(wn: WordNetTable, synset: int) -> int:
    """How many synsets lie below synset (one reached by two paths counts twice: a rough size)."""
    return sum(1 + _family_size(wn, c) for c in wn.children.get(synset, ()))


def _tag_total(wn: WordNetTable, name: str) -> int:
    return sum(s.count for s in wn.senses(name)) if name in wn else 0
