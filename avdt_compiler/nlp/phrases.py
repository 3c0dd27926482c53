"""English front end, paper Fig. 4: find relation phrases and retag them as one preposition.

"on the left side of" is tagged IN DT JJ NN IN by spaCy; AVDT treats the whole compound as one
preposition naming a relation. The phrases come only from the relation registry
(`Registry.phrases()`, longest first), so a relation plugin's phrases work without a change
here. Matching is on the token text (the small model tags "left" in "left to" as the verb
*leave*, so tags cannot be trusted), plus the lemma of verbs ("surrounds" matches "surround").
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..ir import Span
from ..relations import ANY_SIDE, Registry
from . import lexicon as lx
from .lexicon import MADE_WORDS, POSITION_VERBS
from .tokens import Word, make_span

_PHRASE_TOKEN = re.compile(r"\w+|[^\w\s]")
# A one-word phrase with one of these tags is not a preposition: "a round table", "the inside".
_NOT_PREPOSITION = frozenset({"NOUN", "PROPN", "DET", "NUM", "PRON"})


@dataclass(frozen=True)
class RelationMark:
    """One relation phrase found in a sentence: token range [first, last] and the relation name."""

    first: int
    last: int
    name: str
    span: Span


class PhraseMatcher:
    """A token trie over the registry's phrases; the longest phrase wins at each position."""

    def __init__(self, registry: Registry) -> None:
        self.trie: dict = {}
        self.phrase_set = frozenset(" ".join(_PHRASE_TOKEN.findall(p.lower())) for p, _ in registry.phrases())
        for phrase, name in registry.phrases():
            node = self.trie
            for token in _PHRASE_TOKEN.findall(phrase.lower()):
                node = node.setdefault(token, {})
            node.setdefault("", name)  # phrases() is longest first, so the first name stays
        # Scene regions take no supporter: their phrase ends on its own noun ("in the background").
        self.regions = frozenset(s.name for s in registry if s.arity == 0)
        self.any_side = frozenset(s.name for s in registry if s.side == ANY_SIDE)
        self.side_tails = side_tails(registry)

    @classmethod
    def of(cls, registry: Registry) -> PhraseMatcher:
        """The matcher of `registry`, built once per registry state (it reads every phrase: a
        sixth of the time `extract` takes on a one-sentence text)."""
        return registry.derived("phrase matcher", cls)

    def find(self, words: list[Word]) -> list[RelationMark]:
        marks, i, trie = [], 0, self.trie
        while i < len(words):
            first = words[i]
            if first.lower not in trie and first.lemma.lower() not in trie:
                i += 1  # no phrase starts with this word (most words), as `_longest_at` says
                continue
            match = self._match_at(words, i)
            if match is not None and not self._overlapped(words, i, match[0]):
                end, name = self._on_a_side(words, *match)
                marks.append(RelationMark(i, end, name, make_span(words[i].start, words[end].end)))
                i = end + 1
            else:
                i += 1
        return marks

    def _on_a_side(self, words: list[Word], end: int, name: str) -> tuple[int, str]:
        """ "along the left side of the car", "by the right of the door", "near the back of the
        shed": a phrase of any free side before a fixed side's own words (`side_tails`) is that
        side of the landmark, not any side of it; the phrase takes the side's words."""
        if name not in self.any_side or end + 2 >= len(words) or words[end + 1].lower != "the":
            return end, name
        for tail, side in self.side_tails.get(words[end + 2].lower, ()):
            after = words[end + 1 : end + 1 + len(tail)]
            if len(after) == len(tail) and all(w.lower == t for w, t in zip(after, tail)):
                return end + len(tail), side
        return end, name

    def _match_at(self, words: list[Word], i: int) -> tuple[int, str] | None:
        match = self._longest_at(words, i)
        return match if match is not None and _is_preposition(words, i, match[0]) else None

    def _overlapped(self, words: list[Word], i: int, end: int) -> bool:
        """A longer phrase starting inside this one wins: "(was) left to the rear of" is `behind`."""
        for j in range(i + 1, end + 1):
            w = words[j]
            if w.lower not in self.trie and w.lemma.lower() not in self.trie:
                continue  # no phrase starts here (`_longest_at`)
            other = self._match_at(words, j)
            if other is not None and other[0] > end and other[0] - j > end - i:
                return True
        return False

    def _longest_at(self, words: list[Word], i: int) -> tuple[int, str] | None:
        first = words[i]
        if first.lower not in self.trie and first.lemma.lower() not in self.trie:
            return None  # no phrase starts with this word (most words): the walk below would find none
        nodes, best = [self.trie], None
        for j in range(i, len(words)):
            before = nodes  # the trie nodes the phrase's words so far reached
            # the text and, for a verb, its lemma ("leans on" is "lean on"); a position verb the
            # small model tagged as a noun ("a bicycle leans on") is still a verb
            w = words[j]
            verb = w.is_verbish or w.lower in POSITION_VERBS
            keys = (w.lower, w.lemma.lower()) if verb and w.lemma.lower() != w.lower else (w.lower,)
            nodes = [n[k] for n in nodes for k in keys if k in n]
            if not nodes:
                break
            done = next((n for n in nodes if "" in n), None)  # the text's own phrase first
            if done is not None and not (
                done[""] in self.regions and _modifies_a_later_noun(words, j) and not _region_ends(words, j, before)
            ):
                best = (j, done[""])
        return best


def _region_ends(words: list[Word], j: int, before: list[dict]) -> bool:
    """A scene region's side word the parser hung on a noun after it ("on the left a wooden desk",
    "small bikes on the left and big bikes on the right": "left" an adjective of "desk", or
    coordinated with "big") ends its phrase all the same when no noun phrase can go on from it: the
    next word is an article or a number, a punctuation mark or a parenthesis, a verb, or nothing; or
    a conjunction whose next word is no other side of the same phrase ("on the left and right
    walls" names two walls, "on the left wall" one)."""
    if j + 1 == len(words):
        return True
    nxt = words[j + 1]
    if nxt.pos == "PUNCT":
        return nxt.text not in ("-", "/") or words[j].space_after  # "left-hand", "left/right": one word
    if nxt.pos in ("DET", "VERB", "AUX") or (nxt.pos == "NUM" and nxt.lower not in ("one", "ones")):
        return True
    if nxt.pos == "CCONJ":
        other = words[j + 2].lower if j + 2 < len(words) else None
        return not any(other in n and "" in n[other] for n in before)
    return False


def side_tails(registry: Registry) -> dict[str, list[tuple[tuple[str, ...], str]]]:
    """The words after the preposition of a fixed side's phrases that name the side and the
    landmark's "of" ("the left side of" of "on the left side of", "at the left side of"), with
    that side's relation, longest first, by their word after the article: only words that every
    phrase ending in them gives to the same relation, and that open with an article ("in front
    of" has no such words)."""
    names: dict[tuple[str, ...], set[str]] = {}
    for phrase, name in registry.phrases():
        tokens = tuple(_PHRASE_TOKEN.findall(phrase.lower()))
        if len(tokens) >= 4 and tokens[1] == "the" and tokens[-1] == "of":
            names.setdefault(tokens[1:], set()).add(name)
    out: dict[str, list[tuple[tuple[str, ...], str]]] = {}
    for tail, found in sorted(names.items(), key=lambda tf: -len(tf[0])):
        spec = registry.get(next(iter(found)))
        if len(found) == 1 and spec is not None and spec.fixed_side is not None:
            out.setdefault(tail[1], []).append((tail, spec.name))
    return out


def _modifies_a_later_noun(words: list[Word], j: int) -> bool:
    """The phrase's last word modifies a noun after it ("in the front right corner", "on the left
    wall"): the noun phrase goes on, so this is no scene region but a preposition and a landmark."""
    w = words[j]
    return w.head > j and w.dep in ("compound", "amod", "nmod") and words[w.head].pos in ("NOUN", "PROPN")


def _is_preposition(words: list[Word], first: int, last: int) -> bool:
    """A one-word match must be used as a preposition (or a verb such as "surround")."""
    if first > 0 and words[first].lower == "out" and words[first - 1].lower in MADE_WORDS:
        return False  # "made out of oak": a material (constructions.of_constructions), not `out of`
    if first > 0 and words[first - 1].text == "-" and not words[first - 1].space_after:
        return False  # "a pale-faced boy", "a left-handed girl": the second part of a hyphenated word
    if last > first:
        return not _names_a_thing(words, first)
    w = words[first]
    if w.pos in _NOT_PREPOSITION:
        return False
    if not w.space_after and first + 1 < len(words) and words[first + 1].text == "-":
        return False  # "an off-white sofa", "an on-site crane": the first part of a hyphenated word
    if is_particle(words, w):
        return False
    if w.pos == "ADJ" and (w.dep == "amod" or _inside_noun_phrase(words, first)):
        return False
    if approximates(words, w) or _idiom(words, first):
        return False
    # "a painting by Picasso" names a painter; "placed by the window" stays spatial
    return not (w.lower == "by" and first + 1 < len(words) and words[first + 1].pos == "PROPN")


def is_particle(words: list[Word], w: Word) -> bool:
    """ "took off his hat", "turned on the lamp", "put on a coat": the particle of a phrasal verb,
    whose noun is the verb's object, not a place ("jumping off a sofa" keeps its place)."""
    return w.dep == "prt" and any(v.dep == "dobj" and v.head == w.head for v in words[w.i + 1 : w.i + 6])


def _inside_noun_phrase(words: list[Word], first: int) -> bool:
    """ "a round table, a sofa and a clock", "with a round table and a clock": an adjective the
    parser hung on the noun after it, after an article, an adjective or a number and before no
    article, is a word of that noun phrase (its shape), not the preposition it can also be."""
    w = words[first]
    if w.dep != "compound" or first == 0 or first + 1 >= len(words):
        return False
    before, nxt = words[first - 1], words[first + 1]
    return (
        before.relation is None
        and before.pos in ("DET", "ADJ", "NUM")
        and nxt.pos not in ("DET", "NUM", "PRON")
        and w.head > first
        and words[w.head].pos in ("NOUN", "PROPN")
    )


def _names_a_thing(words: list[Word], first: int) -> bool:
    """A phrase that opens with a verb's form ("waves at", "barks at") is no phrase where that word
    is a noun after an article, an adjective or a number: "big waves at the beach", "the bark at
    the foot of the tree" name things. A side or a part ("the far left of") still opens one."""
    w = words[first]
    if first == 0 or w.pos not in ("NOUN", "PROPN") or not w.tag.startswith("NN") or w.lower in lx.PARTS:
        return False
    before = words[first - 1]
    return before.relation is None and before.pos in ("DET", "ADJ", "NUM")


def _idiom(words: list[Word], first: int) -> bool:
    """ "at first", "at once" (an adverb as the preposition's object), "at least two chairs", "at
    most three" (the word modifies the degree word after it): adverbial idioms, no place."""
    if first + 1 >= len(words):
        return False
    w, nxt = words[first], words[first + 1]
    if nxt.head == first and nxt.dep == "pcomp" and nxt.pos == "ADV":
        return True
    return w.dep == "advmod" and w.head == first + 1 and nxt.pos in ("ADJ", "ADV")


def approximates(words: list[Word], w: Word) -> bool:
    """ "around 30 pupils", "over 20 chairs", "around a dozen boats": the word modifies a number
    (about so many), no place; "around two tables" (a preposition's object) stays a place."""
    if w.dep not in ("advmod", "quantmod") or not 0 <= w.head < len(words):
        return False
    head = words[w.head]
    return head.pos == "NUM" or (head.lower in lx.MULTIPLIERS and w.head == w.i + 2 and words[w.i + 1].lower == "a")


def mark_relations(words: list[Word], matcher: PhraseMatcher) -> list[RelationMark]:
    """Find the relation phrases of a sentence and retag their tokens (Fig. 4)."""
    marks = matcher.find(words)
    for mark in marks:
        for k in range(mark.first, mark.last + 1):
            words[k].relation = mark.name
            words[k].pos = "ADP"
        words[mark.first].phrase_start = True
    return marks


def is_passive(words: list[Word], mark: RelationMark, registry: Registry) -> bool:
    """ "surrounded by": a participle + "by" phrase swaps dependent and supporter when the active
    verb ("surround") is a phrase of the same relation; "enclosed by" (`in`) already reads the
    dependent first, and "the truck encloses …" is not one of its phrases."""
    first = words[mark.first]
    if not (mark.last > mark.first and first.tag.startswith("VB") and words[mark.last].lower == "by"):
        return False
    spec = registry.get(mark.name)
    active = {first.lemma.lower(), first.lower.removesuffix("ed"), first.lower.removesuffix("d")}
    return spec is not None and bool(active & {p.lower() for p in spec.phrases})
