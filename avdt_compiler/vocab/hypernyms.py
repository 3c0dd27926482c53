"""Open vocabulary: map a noun the catalog lacks to the nearest catalog kind through WordNet.

The walk starts at the noun's physical senses and climbs the hypernym graph breadth-first;
the first synset one of whose lemmas names a kind wins ("loveseat" → sofa, "beagle" → hound →
hunting dog → dog). It never climbs past the generic top of the hierarchy (object, artifact,
instrumentality, organism, …): an answer from there would say nothing about shape or size.
When no ancestor is a kind, a close cousin is tried: a kind that shares a small, specific
ancestor with the noun a step or two up ("ottoman" and chair are both seats; "saucer" and
plate are both dishes) or that lies just below the noun ("bin" → trash can).
"""

from __future__ import annotations

import functools
from collections.abc import Iterable

from avdt_compiler.vocab.categories import PROMINENT, physical_senses, readings
from avdt_compiler.vocab.morphy import lemmatize_noun, normalize, wordnet_lemma
from avdt_compiler.vocab.table import Sense, WordNetTable, wordnet

MAX_DEPTH = 10  # WordNet's physical branches are at most ~18 deep; kinds sit far below the top
COUSIN_UP = 2  # how far above the noun a shared ancestor may be
COUSIN_REACH = 3  # steps up to the shared ancestor plus steps down to the kind, at most
COUSIN_PENALTY = 1  # a cousin counts as this much farther than an ancestor as many steps away
COUSIN_MAX_FAMILY = 120  # a shared ancestor with more descendants than this is too broad

# Too generic to answer "what does it look like"; the walk stops there.
GENERIC = (
    ("entity", "noun.Tops", 1), ("physical entity", "noun.Tops", 1), ("object", "noun.Tops", 1),
    ("whole", "noun.Tops", 1), ("artifact", "noun.Tops", 1), ("thing", "noun.Tops", 1),
    ("living thing", "noun.Tops", 1), ("organism", "noun.Tops", 1), ("causal agent", "noun.Tops", 1),
    ("matter", "noun.Tops", 1), ("substance", "noun.Tops", 1), ("substance", "noun.Tops", 2),
    ("natural object", "noun.Tops", 1), ("instrumentality", "noun.artifact", 1),
    ("part", "noun.artifact", 1), ("part", "noun.object", 1), ("commodity", "noun.artifact", 1),
    ("consumer goods", "noun.artifact", 1), ("durables", "noun.artifact", 1),
)


def nearest_kind(lemma: str, kinds: Iterable[str]) -> tuple[str, str] | None:
    """The catalog kind nearest to lemma, with how it was found, or None.

    ``kinds`` holds the names a catalog answers to (kind names and synonyms, spaces in compounds);
    the answer is one of those names, spelled as given, and how is "exact" (the noun or its
    singular is a name), "synonym" (a WordNet synonym is: couch → sofa) or "hypernym".
    """
    names = _normalized(tuple(kinds))
    w = normalize(lemma)
    for form in (w, lemmatize_noun(w)):
        if form in names:
            return names[form], "exact"
    wn = wordnet()
    index = _name_index(wn, tuple(sorted(names)))
    main, fallback = readings(w)
    # A WordNet synonym of any reading beats a hypernym of the main one: "speaker" is mostly a
    # person who talks, but a catalog that has "loudspeaker" means the device.
    for sense in main + fallback:
        if sense.synset in index:
            return names[index[sense.synset]], "synonym"
    for senses in (main, fallback):
        found = _nearest(wn, senses, index)
        if found is not None:
            return names[found], "hypernym"
    return None


def _nearest(wn: WordNetTable, senses: list[Sense], index: dict[int, str]) -> str | None:
    """The kind at the least distance from any of senses; ties go to the earlier sense.

    An ancestor's distance is its depth; a cousin's is the steps up to the shared ancestor and
    down to the kind plus COUSIN_PENALTY (so an ancestor wins a tie). A near cousin ("ottoman"
    → seat → chair) thus beats a far ancestor through another reading (an Ottoman Turk → … →
    person).
    """
    best: tuple[int, int, int, str] | None = None
    for cousin, find in enumerate((_climb, _cousin)):
        if cousin and best is not None and best[0] <= 1 + COUSIN_PENALTY:
            break  # no cousin can be nearer (one step down at least); skip building the index
        for order, sense in enumerate(senses):
            found = find(wn, sense.synset, index)
            if found is not None and (best is None or (found[1], cousin, order) < best[:3]):
                best = (found[1], cousin, order, found[0])
    return None if best is None else best[3]


def _climb(wn: WordNetTable, start: int, index: dict[int, str]) -> tuple[str, int] | None:
    """Breadth-first up the hypernyms: the kind named by the nearest ancestor (or start itself)."""
    generic = _generic(wn)
    level, seen = [start], {start}
    for depth in range(MAX_DEPTH + 1):
        for synset in level:
            if synset in index:
                return index[synset], depth
        level = [p for s in level for p in wn.hypernyms(s) if p not in seen and p not in generic]
        seen.update(level)
    return None


def _cousin(wn: WordNetTable, start: int, index: dict[int, str]) -> tuple[str, int] | None:
    """A kind below a close, specific ancestor of start (or below start itself: "bin" → trash
    can), with its distance; the most common kind wins among equally near ones."""
    generic = _generic(wn)
    children = wn.children
    level, seen = [start], {start}
    best: tuple[int, int, str] | None = None
    for up in range(COUSIN_UP + 1):
        if up:
            level = [p for s in level for p in wn.hypernyms(s) if p not in seen and p not in generic]
            seen.update(level)
        for ancestor in level:
            if _family_size(wn, ancestor) > COUSIN_MAX_FAMILY:
                continue
            for down, synset in _descendants(children, ancestor, COUSIN_REACH - up):
                if synset in index:
                    candidate = (up + down + COUSIN_PENALTY, -_tag_total(wn, index[synset]), index[synset])
                    best = candidate if best is None or candidate < best else best
    return None if best is None else (best[2], best[0])


def _descendants(children: dict[int, tuple[int, ...]], root: int, limit: int) -> list[tuple[int, int]]:
    found, level = [], [root]
    for down in range(1, limit + 1):
        level = [c for s in level for c in children.get(s, ())]
        found += [(down, s) for s in level]
    return found


@functools.lru_cache(maxsize=64)
def _name_index(wn: WordNetTable, names: tuple[str, ...]) -> dict[int, str]:
    """Synset → the kind name it realises, from each name's prominent physical senses.

    A name claims its main physical sense and the senses it heads (is the synset's first word
    of) that are tagged or weigh at least PROMINENT of the main one: kind "book" claims both
    the written work and the bound volume, kind "bowl" the dish but not the stadium WordNet
    also calls a bowl, kind "pot" the cooking pot but not the toilet ("toilet, …, pot, …").
    A synset several names claim goes to the name it is the more prominent sense of. A name
    WordNet lacks claims nothing: its senses would be its head word's, and "stuffed animal" is
    not what every animal is nearest to.
    """
    claims: dict[int, tuple[float, str]] = {}
    for name in names:
        lemma = wordnet_lemma(name)
        senses = physical_senses(lemma) if lemma is not None else []
        for sense in senses:
            share = sense.weight / senses[0].weight
            if share < 1.0 and not (sense.head and (sense.count > 0 or share >= PROMINENT)):
                continue
            if sense.synset not in claims or (share, name) > claims[sense.synset]:
                claims[sense.synset] = (share, name)
    return {synset: claim[1] for synset, claim in claims.items()}


@functools.lru_cache(maxsize=64)
def _normalized(kinds: tuple[str, ...]) -> dict[str, str]:
    return {normalize(k): k for k in kinds}


@functools.cache
def _generic(wn: WordNetTable) -> frozenset[int]:
    return frozenset(wn.synset_of(*name) for name in GENERIC)


@functools.lru_cache(maxsize=4096)
def _family_size(wn: WordNetTable, synset: int) -> int:
    """How many synsets lie below synset (one reached by two paths counts twice: a rough size)."""
    return sum(1 + _family_size(wn, c) for c in wn.children.get(synset, ()))


def _tag_total(wn: WordNetTable, name: str) -> int:
    return sum(s.count for s in wn.senses(name)) if name in wn else 0
