"""Stage catalog: noun → kind resolution over the kind tables (and the user's assets layered on top).

Order: the name as written, without spaces, or with its last word singular (by suffix, then by
WordNet's morphology: "cacti") → a compound's head ("garden table" → table) → WordNet (a
hypernym, or a WordNet synonym: "beagle" → dog) → a placeholder. A compound WordNet knows as a
whole ("hot dog", "fire engine") is WordNet's to answer, never its head's ("dog", "engine"). A
noun WordNet files as abstract ("hope", "idea") is "not physical" and never climbs to a kind.

Light on purpose: `avdtc check` and `avdtc kinds` import it, so it imports the tables and the
light vocab package only (no trimesh, no numpy).
"""

from __future__ import annotations

import functools
from typing import NamedTuple

from .kinds_furniture import SPECS as _FURNITURE
from .kinds_objects import SPECS as _OBJECTS
from .kinds_outdoor import SPECS as _OUTDOOR
from .kinds_workshop import SPECS as _WORKSHOP
from .spec import Spec

SPECS: dict[str, Spec] = {}
SYNONYMS: dict[str, str] = {}  # synonym → kind name
DUPLICATES: list[str] = []  # names or synonyms claimed twice (the tests keep this empty)

for _spec in (*_FURNITURE, *_OBJECTS, *_OUTDOOR, *_WORKSHOP):
    _name = _spec.kind.name
    if _name in SPECS or _name in SYNONYMS:
        DUPLICATES.append(_name)
    SPECS.setdefault(_name, _spec)
for _spec in SPECS.values():
    for _syn in _spec.kind.synonyms:
        if _syn in SPECS or (_syn in SYNONYMS and SYNONYMS[_syn] != _spec.kind.name):
            DUPLICATES.append(_syn)
        else:
            SYNONYMS[_syn] = _spec.kind.name

# Plurals that the English front end may leave in, and irregular ones a suffix rule gets wrong.
_IRREGULAR = {
    "men": "man",
    "women": "woman",
    "children": "child",
    "people": "person",
    "mice": "mouse",
    "geese": "goose",
    "feet": "foot",
    "teeth": "tooth",
    "knives": "knife",
    "loaves": "loaf",
    "shelves": "shelf",
    "leaves": "leaf",
    "oxen": "ox",
    "cacti": "cactus",
    "dice": "die",
}

NOT_PHYSICAL = "not physical"  # the `how` of a noun WordNet files as abstract

# The lexicographer class a category's kinds are filed in, for the open vocabulary: a catalog
# name claims only WordNet senses of its kind's class (the mouse on the desk is no rodent, the
# drill no baboon). A garden holds natural things and made ones (a boulder, a pond, a ladder):
# there the kind's own main readings say. Any other category holds made things; containers and
# clothes are WordNet families of them (the box is no theatre box, the skirt no machine's skirt).
CATEGORY_CLASSES = {
    "animal": "noun.animal",
    "food": "noun.food",
    "plant": "noun.plant",
    "person": "noun.person",
    "garden": "",
    "container": "container",
    "clothing": "clothing",
}


class Entry(NamedTuple):
    """What one name in a name table stands for: a kind (or asset noun), how a hit on the name
    counts (exact | synonym | asset), and whether the target is a user asset."""

    target: str
    how: str
    asset: bool = False


class NameTable:
    """Names → entries, with the sorted name tuple WordNet's matcher is handed (and caches by)."""

    def __init__(self, entries: dict[str, Entry]) -> None:
        self.entries = entries
        self.names = tuple(sorted(entries))

    def over(self, layer: dict[str, Entry]) -> NameTable:
        """This table with `layer`'s names taking precedence (the user's assets over built-ins)."""
        return NameTable({**self.entries, **layer}) if layer else self


BUILTIN = NameTable(
    {
        **{syn: Entry(kind, "synonym") for syn, kind in SYNONYMS.items()},
        **{name: Entry(name, "exact") for name in SPECS},
    }
)


def normalize(noun: str) -> str:
    """Lower case, single spaces, hyphens and underscores as spaces ("TV-stand" → "tv stand")."""
    return " ".join(noun.lower().replace("_", " ").replace("-", " ").split())


def _singulars(word: str) -> list[str]:
    if word in _IRREGULAR:
        return [_IRREGULAR[word]]
    out = []
    if word.endswith("ies") and len(word) > 4:
        out.append(word[:-3] + "y")
    if word.endswith("es") and len(word) > 3:
        out.append(word[:-2])
    if word.endswith("s") and not word.endswith("ss") and len(word) > 2:
        out.append(word[:-1])
    return out


def _direct(noun: str, names: dict[str, Entry]) -> tuple[Entry, str] | None:
    """The entry for a name as written, without spaces (a synonym), or with its last word singular."""
    if noun in names:
        return names[noun], names[noun].how
    squeezed = noun.replace(" ", "")
    if squeezed in names:
        entry = names[squeezed]
        return entry, "asset" if entry.asset else "synonym"
    words = noun.split()
    for sing in _singulars(words[-1]) if words else ():
        cand = " ".join(words[:-1] + [sing])
        if cand in names:
            return names[cand], names[cand].how
    return None


def resolve(noun: str, table: NameTable) -> tuple[Entry | None, str]:
    """(entry, how) for a noun over a name table; how ∈ exact | synonym | asset | hypernym |
    placeholder | not physical (the last two with no entry)."""
    noun = normalize(noun)
    if not noun:
        return None, "placeholder"
    hit = _direct(noun, table.entries)
    if hit:
        return hit
    from ..vocab import is_physical, lemmatize_noun
    from ..vocab.morphy import wordnet_lemma

    lemma = lemmatize_noun(noun)  # WordNet's plurals ("cacti", "geese") the suffix rules miss
    hit = _direct(lemma, table.entries) if lemma != noun else None
    if hit:
        return hit

    head = _head(noun, table)
    if " " in noun and wordnet_lemma(noun) is not None:  # "hot dog": WordNet knows it whole
        if not is_physical(noun):
            return None, NOT_PHYSICAL
        found = _wordnet(noun, table)
        # WordNet may know it without reaching a kind ("baby bed" is just furniture there): the
        # head then serves if WordNet files both alike (a bed is furniture; a dog is no food).
        if found[0] is None and head[0] is not None and _same_class(noun, head[0].target):
            return head
        return found
    if head[0] is not None:
        return head
    if not is_physical(noun):
        return None, NOT_PHYSICAL
    return _wordnet(noun, table)


def _head(noun: str, table: NameTable) -> tuple[Entry | None, str]:
    """The longest tail of a compound that names something: "big oak tree" → tree."""
    words = noun.split()
    for i in range(1, len(words)):
        hit = _direct(" ".join(words[i:]), table.entries)
        if hit:
            return hit[0], "asset" if hit[0].asset else "hypernym"
    return None, "placeholder"


def _wordnet(noun: str, table: NameTable) -> tuple[Entry | None, str]:
    from ..vocab import nearest_kind

    targets = {name: entry.target for name, entry in table.entries.items()}
    found = nearest_kind(noun, targets, _classes(frozenset(targets.values())))
    if found is None:
        return None, "placeholder"
    name, how = found
    entry = table.entries[name]
    if how != "exact" and not _same_class(noun, entry.target):
        return None, "placeholder"
    return entry, entry.how if how == "exact" else how


@functools.lru_cache(maxsize=64)
def _classes(targets: frozenset[str]) -> dict[str, str]:
    """The lexicographer class of each built-in kind among targets (CATEGORY_CLASSES)."""
    return {t: kind_class(t) for t in targets if t in SPECS}


def kind_class(kind: str) -> str:
    """The lexicographer class a built-in kind is declared in ("" = its WordNet readings say)."""
    return CATEGORY_CLASSES.get(SPECS[kind].kind.category, "noun.artifact") if kind in SPECS else ""


def _same_class(noun: str, kind: str) -> bool:
    """Whether WordNet files the noun's main readings in a class (food, animal, artifact, …)
    of the kind's family (its declared class, or its name's main readings: not every sense of
    its name, or a meat would be a bird, since "bird" also names the poultry).

    The walk may reach a kind through a catalog synonym's other sense or a rare reading of the
    noun: "salad" → dish → bowl (a dish of food is not a bowl), "frog" → pendant → pendant lamp
    (a frog is also a braid fastener). Such an answer is worse than a labelled placeholder.
    """
    from ..vocab.categories import readings
    from ..vocab.hypernyms import family_class, kind_family
    from ..vocab.morphy import wordnet_lemma

    main = {family_class(s.synset, s.lexname) for s in readings(noun)[0]}
    if not main or (wordnet_lemma(kind) is None and kind not in SPECS):
        return True
    return bool(main & kind_family(kind, kind_class(kind)))


@functools.lru_cache(maxsize=4096)
def lookup(noun: str) -> tuple[str | None, str]:
    """The built-in kind a noun names and how it was found: exact | synonym | hypernym |
    placeholder | not physical ("garden table" → table and "beagle" → dog are hypernyms)."""
    entry, how = resolve(noun, BUILTIN)
    return (entry.target if entry else None), how


def names() -> list[str]:
    """Every kind name and synonym, sorted (for "did you mean" suggestions)."""
    return list(BUILTIN.names)


def spec(name: str) -> Spec:
    return SPECS[name]
