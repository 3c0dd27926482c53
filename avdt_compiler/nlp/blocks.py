"""English front end, paper §3.1.2 "Blocks": cut a sentence at punctuation and coordinating conjunctions.

A block is meant to hold one object-to-object relation. Three cuts would break a phrase and are
not made: the "and" of "between X and Y" (a two-supporter relation), a conjunction or comma
between adjectives of one noun ("a black and white cat", "a big, red ball", "a blue-and-white
scarf"), and any token inside a relation phrase (the hyphen of "left-hand").
"""

from __future__ import annotations

from dataclasses import dataclass

from ..ir import Span
from ..relations import Registry
from .lexicon import DISTRIBUTIVE_DETS, RELATIVE_PRONOUNS, describes
from .phrases import RelationMark
from .tokens import Word, span_of

CUT_PUNCT = frozenset(
    {",", ";", ":", ".", "!", "?", "(", ")", "[", "]", "{", "}", "—", "–", "…", "...", '"', "“", "”", "--", "/"}
)


@dataclass
class Block:
    """A run of words between cuts; `words` keep their sentence-relative indices."""

    words: list[Word]
    after_and: bool = False  # the cut before it was a conjunction: "..., and two pears in the basket"
    and_right_before: bool = False  # the very cut before it was a conjunction, not a comma after one

    @property
    def span(self) -> Span:
        return span_of(self.words)

    @property
    def has_verb(self) -> bool:
        # a participle modifying a noun ("a rocking chair", "a folded towel") is no verb
        return any(
            w.is_verbish and w.relation is None and not (w.tag in ("VBG", "VBN") and w.dep == "amod")
            for w in self.words
        )


def is_cut(words: list[Word], k: int) -> bool:
    """Whether token k ends a block (before the two-supporter exception)."""
    w = words[k]
    if w.relation is not None or w.approximate or (w.writing is not None and w.writing.owner != w.i):
        return False  # a quotation mark or a hyphen of a text: 'the label "Fragile" on it'
    if w.text in CUT_PUNCT or (w.text == "-" and w.space_after and k > 0 and words[k - 1].space_after):
        return not (w.text == "," and (_between_adjectives(words, k) or _each_with(words, k)))
    if w.pos == "CCONJ" or w.tag == "CC":
        return not (_between_adjectives(words, k) or _hyphenated(words, k))
    return False


def _hyphenated(words: list[Word], k: int) -> bool:
    """ "blue-and-white": a conjunction inside one hyphenated word."""
    if k == 0 or k + 1 >= len(words):
        return False
    before, w, after = words[k - 1], words[k], words[k + 1]
    return before.text == "-" and after.text == "-" and not before.space_after and not w.space_after


def _between_adjectives(words: list[Word], k: int) -> bool:
    """ "black and white", "big, red": the cut would split the adjectives of one noun."""
    if k == 0 or k + 1 >= len(words):
        return False
    before = words[k - 1]
    # "light-skinned, fair-haired": a participle glued by a hyphen is an adjective's last part
    hyphened = k >= 2 and words[k - 2].text == "-" and not words[k - 2].space_after and before.tag in ("VBN", "VBD")
    return (_is_adjective(before) or hyphened) and (_is_adjective(words[k + 1]) or _measure_ahead(words, k + 1))


def _measure_ahead(words: list[Word], k: int) -> bool:
    """ "a large, brown, 18 story building", "an old, 12-storey hotel": a number, a singular
    measure noun (with or without a hyphen) and the singular head: more of the same noun phrase."""
    j = k + 1
    if j < len(words) and words[j].text == "-":
        j += 1
    # (the head may still be tagged as the -ing verb the retagger turns back into the noun)
    return words[k].pos == "NUM" and j + 1 < len(words) and words[j].tag == "NN" and words[j + 1].tag in ("NN", "VBG")


def _each_with(words: list[Word], k: int) -> bool:
    """ "twelve desks, each with a chair": the comma opens a distributive "with" of the noun before."""
    return k + 2 < len(words) and words[k + 1].lower in DISTRIBUTIVE_DETS and words[k + 2].lower == "with"


def _is_adjective(w: Word) -> bool:
    """An adjective, or a colour / size / material word the model tagged otherwise ("amber")."""
    return w.pos == "ADJ" or describes(w.text)


def _opens_relative_clause(w: Word) -> bool:
    return w.pos == "PRON" and w.tag in ("WDT", "WP") and w.lower in RELATIVE_PRONOUNS


def _could_be_noun(w: Word) -> bool:
    """A noun, a pronoun, or a word the model mis-tagged where a noun must be ("the oven" as ADJ)."""
    if w.relation is not None:
        return False
    return w.is_nounish or w.pos == "PRON" or (w.text.isalpha() and w.pos not in ("DET", "ADP"))


_PLURAL_PRONOUNS = frozenset({"them", "these", "those", "both"})


def cut_blocks(words: list[Word], marks: list[RelationMark], registry: Registry) -> list[Block]:
    """The blocks of one sentence, in order; empty blocks are dropped."""
    two_place = {m.first for m in marks if (spec := registry.get(m.name)) is not None and spec.arity >= 2}
    blocks, current = [], []
    between_at = None  # inside "between X": the next "and" joins the second supporter
    after_and = right_before = False
    for k, w in enumerate(words):
        if w.phrase_start:
            between_at = k if k in two_place else None
        if between_at is not None and (w.tag == "NNS" or (w.pos == "PRON" and w.lower in _PLURAL_PRONOUNS)):
            # "between the two sofas", "between them": the plural names both supporters
            between_at = None
        if between_at is not None and (w.pos == "CCONJ" or w.tag == "CC"):
            if any(_could_be_noun(x) for x in words[between_at:k]):
                between_at = None
                current.append(w)
                continue
        if (
            w.pos == "PRON" and _opens_relative_clause(w) and current and w.writing is None
        ):  # not "a sign that says Open"
            blocks.append(Block(current, after_and))  # "the box that is on the table": its own block
            after_and = False
            current = [w]
            continue
        if is_cut(words, k):
            if current:
                blocks.append(Block(current, after_and, right_before))
            current = []
            right_before = w.pos == "CCONJ" or w.tag == "CC"
            after_and = w.pos == "CCONJ" or w.tag == "CC" or (after_and and w.text == ",")
        else:
            current.append(w)
    if current:
        blocks.append(Block(current, after_and, right_before))
    return blocks
