"""Stage catalog: noun → kind resolution (exact name, synonym, plural, compound head) over the kind tables.

Light on purpose: `avdtc check` imports it to warn about unknown nouns, so it imports the
tables only (no trimesh, no numpy).
"""

from __future__ import annotations

from .kinds_furniture import SPECS as _FURNITURE
from .kinds_objects import SPECS as _OBJECTS
from .kinds_outdoor import SPECS as _OUTDOOR
from .spec import Spec

SPECS: dict[str, Spec] = {}
SYNONYMS: dict[str, str] = {}  # synonym → kind name
DUPLICATES: list[str] = []  # names or synonyms claimed twice (the tests keep this empty)

for _spec in (*_FURNITURE, *_OBJECTS, *_OUTDOOR):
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
_IRREGULAR = {"men": "man", "women": "woman", "children": "child", "people": "person", "mice": "mouse",
              "geese": "goose", "feet": "foot", "teeth": "tooth", "knives": "knife", "loaves": "loaf",
              "shelves": "shelf", "leaves": "leaf", "oxen": "ox", "cacti": "cactus", "dice": "die"}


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


def _direct(noun: str) -> tuple[str | None, str]:
    """Exact name or synonym, also written without spaces or as the singular of its last word."""
    for cand in (noun, noun.replace(" ", "")):
        if cand in SPECS:
            return cand, "exact" if cand == noun else "synonym"
        if cand in SYNONYMS:
            return SYNONYMS[cand], "synonym"
    words = noun.split()
    for sing in _singulars(words[-1]) if words else ():
        kind, how = _direct_no_plural(" ".join(words[:-1] + [sing]))
        if kind:
            return kind, how
    return None, "placeholder"


def _direct_no_plural(noun: str) -> tuple[str | None, str]:
    if noun in SPECS:
        return noun, "exact"
    if noun in SYNONYMS:
        return SYNONYMS[noun], "synonym"
    return None, "placeholder"


def lookup(noun: str) -> tuple[str | None, str]:
    """The kind a noun names and how it was found: exact | synonym | head | placeholder.

    A compound the table lacks falls back to its head, its last word(s): "garden table" →
    table, "big oak tree" → tree.
    """
    noun = normalize(noun)
    kind, how = _direct(noun)
    if kind:
        return kind, how
    words = noun.split()
    for i in range(1, len(words)):
        kind, _ = _direct(" ".join(words[i:]))
        if kind:
            return kind, "head"
    return None, "placeholder"


def names() -> list[str]:
    """Every kind name and synonym, sorted (for "did you mean" suggestions)."""
    return sorted({*SPECS, *SYNONYMS})


def spec(name: str) -> Spec:
    return SPECS[name]
