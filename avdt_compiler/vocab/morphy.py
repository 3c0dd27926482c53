"""Open vocabulary: noun normalisation and plural → singular, after WordNet's morphy.

``lemmatize_noun`` first consults WordNet's exception list (noun.exc: "mice" → mouse,
"knives" → knife), then its suffix rules, keeping a result only if WordNet knows it; a word
WordNet does not know at all gets the plain English rules ("oldtimers" → oldtimer).
"""

from __future__ import annotations

import functools

from avdt_compiler.vocab.table import Sense, wordnet

# English suppletive plurals WordNet lists as lemmas of their own: its "people" is a group (the
# body of citizens), while "three people" in a scene are three persons.
SUPPLETIVE = {"people": "person"}

# WordNet's morphy substitutions for nouns, longest suffix first so "boxes" tries "box" early.
MORPHY_RULES = (
    ("ches", "ch"),
    ("shes", "sh"),
    ("ses", "s"),
    ("xes", "x"),
    ("zes", "z"),
    ("ies", "y"),
    ("men", "man"),
    ("s", ""),
)


def normalize(text: str) -> str:
    """Lower case, single spaces, WordNet's underscores read as spaces."""
    return " ".join(text.replace("_", " ").lower().split())


@functools.lru_cache(maxsize=8192)
def lemmatize_noun(word: str) -> str:
    """The singular lemma of a (possibly plural, possibly multi-word) noun.

    A plural that is itself a WordNet lemma stays unless its singular is used more often:
    "species" and "news" stay, "glasses" becomes glass (drinking glasses are the common reading).
    """
    w = normalize(word)
    if not w or w in SUPPLETIVE:
        return SUPPLETIVE.get(w, w)
    single = _single_word_lemma(w)
    if single is not None:
        return single
    head, _, last = w.rpartition(" ")
    if head:  # "coffee tables": the head noun inflects, the modifiers do not
        singular_last = lemmatize_noun(last)
        return f"{head} {singular_last}"
    return _english_singular(w)


def lookup_senses(lemma: str) -> tuple[Sense, ...]:
    """The WordNet senses for a noun as a user or the front end writes it.

    Tries the text as given, its hyphen/space spellings, its singular, and for a multi-word
    noun WordNet lacks ("wooden table"), the senses of its head (last) word.
    """
    return _lookup(normalize(lemma))


@functools.lru_cache(maxsize=8192)
def _lookup(w: str) -> tuple[Sense, ...]:
    wn = wordnet()
    w = SUPPLETIVE.get(w, w)
    for spelling in _spellings(w):
        if spelling in wn:
            return wn.senses(spelling)
    singular = lemmatize_noun(w)
    if singular != w and singular in wn:
        return wn.senses(singular)
    head, _, last = w.rpartition(" ")
    return _lookup(last) if head else ()


def wordnet_lemma(noun: str) -> str | None:
    """The table lemma a noun is itself, in some spelling or its singular ("wine glass" →
    wineglass), or None; unlike lookup_senses, never its head word's."""
    wn = wordnet()
    w = normalize(noun)
    w = SUPPLETIVE.get(w, w)
    for spelling in (*_spellings(w), lemmatize_noun(w)):
        if spelling in wn:
            return spelling
    return None


def _spellings(w: str) -> tuple[str, ...]:
    variants = [w, w.replace("-", " "), w.replace(" ", "-"), w.replace("-", "").replace(" ", "")]
    return tuple(dict.fromkeys(variants))  # ordered, without repeats


def _single_word_lemma(w: str) -> str | None:
    """WordNet's answer for w as one table lemma (multi-word lemmas included), or None."""
    wn = wordnet()
    known = [base for base in wn.exceptions(w) if base in wn]
    if known:
        return known[0]
    candidates = [w[: len(w) - len(suffix)] + repl for suffix, repl in MORPHY_RULES if w.endswith(suffix)]
    candidates = [c for c in dict.fromkeys(candidates) if c and c != w and c in wn]
    if w in wn:
        best = max(candidates, key=_tag_total, default=None)
        return best if best is not None and _tag_total(best) > _tag_total(w) else w
    return max(candidates, key=_tag_total) if candidates else None


def _tag_total(lemma: str) -> int:
    return sum(sense.count for sense in wordnet().senses(lemma))


def _english_singular(w: str) -> str:
    """Plain suffix rules for a word WordNet lacks; leaves singular-looking words alone."""
    if w.endswith("ies") and len(w) > 4:
        return w[:-3] + "y"
    if w.endswith(("ches", "shes", "sses", "xes", "zzes")):
        return w[:-2]
    if w.endswith("s") and not w.endswith(("ss", "us", "is")) and len(w) > 3:
        return w[:-1]
    return w
