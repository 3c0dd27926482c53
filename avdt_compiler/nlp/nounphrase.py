"""English front end, paper §3.1.2 "Objects": read the noun phrases of a block into noun POSIs.

A noun phrase is read linearly from the tags, not from dependency labels (the small model labels
the same structure nsubj in one sentence and attr in the next, and merges "2 trees and 3 trees"):
determiner, quantity (a numeral, a number word, "a dozen"), ordinal ("the third"), colour, size
and material adjectives, compound modifiers and the head noun, whose lemma names the object
("coffee tables" → "coffee table"). The block comes out as a list of items: `NounPosi`s,
`RelationMark`s and the remaining `Word`s, in text order, for `posi` to assign roles.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field

from ..ir import Span
from . import lexicon as lx
from .phrases import RelationMark
from .tokens import Word, span_of

_DET_TAGS = frozenset({"DT", "PDT", "PRP$", "WP$"})
_PRONOUNS = lx.PRONOUNS_SINGULAR | lx.PRONOUNS_PLURAL | {"he", "she", "him", "her"}


@dataclass
class NounPosi:
    """A noun POSI: what one noun phrase says about an object (role and block are set later)."""

    lemma: str
    span: Span  # the whole phrase, determiner included
    noun_span: Span  # the noun itself ("coffee table")
    first: int
    last: int
    det: str = "bare"  # indef | def | bare | another | other | each | one | none
    count: int | None = None  # an explicit quantity; None means "not said"
    plural: bool = False
    ordinal: int | None = None  # 1-based; -1 for "last"
    pronoun: str | None = None  # it, they, them, he, she, which
    attrs: dict[str, str] = field(default_factory=dict)
    drop: str | None = None  # why this is not an object: non-physical, place, part, negated, room, depicted, worn
    part: str | None = None  # the room part it names (`wall_back`, `ceiling`; `room` for a room noun)
    block: int = 0  # index of its block in the text (paper Fig. 3)
    role: str = ""  # dependent | supporter, set by `posi`
    elided: bool = False  # "the other (one)": the noun is the one the sentence named before (`coordination`)
    # the noun phrase an elided "one" was named after ("two men, one in a red shirt": the men)
    antecedent: NounPosi | None = field(default=None, repr=False, compare=False)
    owner: str = ""  # "the teacher's desk": the possessor's words; an owned thing is its own object
    possessive: str = ""  # "on its shelves": the possessive pronoun that opens the phrase
    of_part: str = ""  # "the edge of the table": the part noun the phrase named its object through
    writing: str = ""  # "the letters Dios es amor": the text the noun says (nlp/written.py)
    ellipsis: object | None = None  # a stand-in "it" for a landmark left unsaid ("in front"): `ellipsis.Ellipsis`
    likeness: tuple[str, Span] | None = None  # "a tent-like roof": what it looks like, left out with a note
    # "on her father's shoulders": the body part the phrase named its owner through, for its note
    body_of: tuple[str, Span] | None = None
    # "a colourful vase", "a multi-coloured rug": colour words that name no one colour, warned about
    unshown_colour: tuple[str, Span] | None = None
    # "a corridor with doors on both sides": the two walls of the room the sides are (`both_sides`)
    sides: tuple[str, str] | None = None
    # "twenty or so chairs", "3-5 apples", "2.5 apples": how the count was said and why it is read
    # as the number it is, for its diagnostic (`coordination`); and whether it needs a warning
    count_said: tuple[str, Span] | None = None
    count_rounded: bool = False

    @classmethod
    def unnamed(cls, span: Span, **fields) -> NounPosi:
        """A POSI that names no noun of its own, a pronoun ("it", "them", "each other") or an elided
        "one", whose noun span is its whole span."""
        return cls(lemma="", span=span, noun_span=span, **fields)

    @property
    def quantity(self) -> int:
        """How many objects the phrase introduces: said, or more than one for a bare plural."""
        if self.count is not None:
            return self.count
        return lx.DEFAULT_PLURAL if self.plural else 1

    @property
    def is_wall(self) -> bool:
        """A wall of the room (`wall`, `wall_back`, …: its part id), not a free-standing one."""
        return bool(self.part) and self.part.split("_")[0] == "wall"


Item = NounPosi | RelationMark | Word


def read_items(words: list[Word], marks: dict[int, RelationMark], block: int = 0) -> list[Item]:
    """The items of one block (the `block`-th of the text): noun POSIs, relation marks and other
    words, in order."""
    items: list[Item] = []
    n = 0
    while n < len(words):
        w = words[n]
        if _in_writing(w):
            # the words of a text or a name are no noun phrase; foreign words make one that says so
            wr, end = w.writing, n
            while end < len(words) and words[end].writing is wr:
                end += 1
            if wr.kind == "foreign" and w.i == wr.first:
                items.append(_foreign_phrase(words[n:end], block))
            n = end
            continue
        if w.phrase_start and w.i in marks:
            mark = marks[w.i]
            items.append(mark)
            n += mark.last - mark.first + 1
            continue
        if _degree_words(words, n):
            # "a bit shy": a degree, no noun; "a bit faded hat": the hat, a bit faded
            start = n + 2
            while start < len(words) and (
                (words[start].tag in ("VBN", "VBG", "RB") and words[start].relation is None)
                or _hyphen_joined(words, start)
            ):
                start += 1  # "a bit faded hat", "a bit washed-out hat": a participle the phrase would not start with
            end = _phrase_end(words, start) if start < len(words) else start
            nouns = any(w.pos in ("NOUN", "PROPN") for w in words[n + 2 : end])
            np = read_phrase([words[n], *words[n + 2 : end]]) if nouns else None
            if np is None:
                items += words[n : n + 2]
                n += 2
            else:
                np.block = block
                items.append(np)
                n = end
            continue
        end = _phrase_end(words, n)
        np = read_phrase(words[n:end]) if end > n else None
        if np is None:
            items.append(w)
            n += 1
        else:
            np.block = block
            items.append(np)
            n = end
    return items


def _in_writing(w: Word) -> bool:
    """A word of a text, a name or a foreign run (not the noun that says it)."""
    return w.writing is not None and w.writing.owner != w.i


def _foreign_phrase(words: list[Word], block: int) -> NounPosi:
    """Foreign words where a noun would be: more of the writing named before them in the sentence
    ("…, and higiene es salud on the side wall": letters), else a noun phrase left out."""
    wr = words[0].writing
    span = span_of(words)
    if wr.again:
        return NounPosi(
            lemma=wr.again,
            span=span,
            noun_span=span,
            first=wr.first,
            last=wr.last,
            det="indef",
            writing=wr.text,
            block=block,
        )
    return NounPosi(lemma=wr.text, span=span, noun_span=span, first=wr.first, last=wr.last, drop="foreign", block=block)


def _degree_words(words: list[Word], n: int) -> bool:
    """ "a bit", "a little", "a tad" before an adjective or a participle: how much, not a thing."""
    if not (n + 2 < len(words) and words[n].lower == "a" and words[n + 1].lower in lx.DEGREE_NOUNS):
        return False
    after = words[n + 2]
    return after.pos in ("ADJ", "ADV") or after.tag in ("JJ", "JJR", "RB", "RBR", "VBN", "VBG")


def _hyphen_joined(words: list[Word], k: int) -> bool:
    """A hyphen inside a word, or the word it joins ("washed-out": "-", "out")."""
    w, prev = words[k], words[k - 1] if k else None
    if w.text == "-":
        return prev is not None and not prev.space_after and not w.space_after
    return prev is not None and prev.text == "-" and not prev.space_after


def _starts_phrase(w: Word) -> bool:
    if w.relation is not None:
        return False
    return (
        w.pos in ("DET", "NUM", "ADJ", "NOUN", "PROPN")
        or w.tag in _DET_TAGS
        or _is_pronoun(w)
        or lx.ordinal_value(w.text) is not None
        # "a row of parked cars", "smiling children in front of a bus": a participle the parser
        # made the noun's modifier opens its phrase, as it goes on one ("a sleeping cat")
        or (w.tag in ("VBN", "VBG") and w.dep in ("amod", "compound"))
    )


def _is_pronoun(w: Word) -> bool:
    """ "it", "them", "she"; "which"/"that"/"who" opening a relative clause."""
    if w.pos != "PRON" or w.tag == "PRP$":  # "her dog": a possessive determines a noun phrase
        return False
    return w.lower in _PRONOUNS or (w.tag in ("WDT", "WP") and w.lower in lx.RELATIVE_PRONOUNS)


def _phrase_end(words: list[Word], n: int) -> int:
    """One past the last word of the noun phrase starting at n (n itself when none starts)."""
    if not _starts_phrase(words[n]):
        return n
    if _is_pronoun(words[n]):
        return n + 1
    k, seen_noun = n, False
    while k < len(words):
        w = words[k]
        if w.relation is not None or _in_writing(w):
            break
        if seen_noun and (_hyphened_participle(words, k) or _hyphened_adjective(words, k)):
            # "a light-skinned boy", "a tent-like roof": the noun was the first part of an adjective
            seen_noun = False
            k += 1
            continue
        if seen_noun:
            joins = w.text == "-" and not w.space_after and k + 1 < len(words) and words[k + 1].is_nounish
            # "a pick-up truck", "a walk-in closet": a particle glued on by a hyphen, a noun after it
            joins = joins or (
                w.text == "-"
                and not w.space_after
                and not words[k - 1].space_after
                and k + 2 < len(words)
                and words[k + 1].pos in ("ADP", "ADV", "PART")
                and words[k + 2].is_nounish
            )
            joined = words[k - 1].text == "-" and not words[k - 1].space_after  # "t-shirt"
            if not (w.is_nounish or w.tag == "POS" or joins or joined):
                break
        elif not _inside_phrase(words, k, n):
            break
        # a size or colour word tagged as a noun ("a giant cyan vase") does not end the phrase
        seen_noun = seen_noun or (w.is_nounish and not _is_modifier_word(w.lower))
        k += 1
    return k


def _inside_phrase(words: list[Word], k: int, n: int) -> bool:
    """Before the noun: determiners, numbers, adjectives, "very", "and" between adjectives."""
    w = words[k]
    prev = words[k - 1] if k > n else None
    if w.pos == "DET" or w.tag in _DET_TAGS:
        return prev is None or prev.pos == "DET" or prev.lower == "half"  # "all the", "half a"
    if w.pos in ("NUM", "ADJ", "NOUN", "PROPN"):
        return True
    if k > n and _hyphen_joined(words, k) and k + 1 < len(words):
        return True  # "a blue-and-white scarf": one hyphenated word, its parts whatever their tags
    if k > n and k + 3 < len(words) and _hyphen_joined(words, k + 1) and words[k + 3].is_nounish:
        return True  # "a well-known church": the first part of a hyphenated word before its noun
    if w.tag in ("VBN", "VBG") and w.dep in ("amod", "compound"):
        return True  # "a sleeping cat", "a folded towel"
    if (
        w.tag in ("VBN", "VBD")
        and k > n
        and k + 1 < len(words)
        and words[k + 1].pos == "NOUN"
        and not words[k + 1].relation
    ):
        return True  # "a pink-and-white chequered shirt": the parser made the participle a conjunct
    nxt = words[k + 1] if k + 1 < len(words) else None
    if w.pos == "ADV" and k > n and nxt is not None and nxt.relation is None:
        if nxt.pos in ("NOUN", "PROPN") and (w.dep == "amod" or w.head == nxt.i):
            return True  # "a woolly hat": an adjective the tagger made an adverb, its parse the noun's
        if nxt.tag in ("VBN", "VBG") and nxt.dep in ("amod", "compound"):
            return True  # "a slightly torn coat": a degree of the participle
    if nxt is None or not (nxt.pos == "NUM" or _adjective_like(nxt)):
        return False
    if w.pos == "ADV":
        return True  # "very big", "about five"
    if w.text == "-" and prev is not None and not prev.space_after and not w.space_after:
        return True  # "twenty-one"
    # "a big, amber vase", "a black and white cat", "a light-skinned, fair-haired boy"
    before = prev is not None and (_adjective_like(prev) or _hyphened_participle(words, k - 2))
    return before and (w.pos == "CCONJ" or w.text == ",")


def _hyphened_participle(words: list[Word], k: int) -> bool:
    """Whether words[k] is a hyphen glued to a participle after it: "-skinned", "-haired"."""
    return (
        0 < k < len(words) - 1
        and words[k].text == "-"
        and not words[k].space_after
        and not words[k - 1].space_after
        and words[k + 1].tag in ("VBN", "VBD")
    )


def _hyphened_adjective(words: list[Word], k: int) -> bool:
    """Whether words[k] is a hyphen glued to an adjective after it that goes on to a noun: "-like"
    in "a tent-like roof", "-famous" in "a world-famous bridge"."""
    return (
        0 < k < len(words) - 2
        and words[k].text == "-"
        and not words[k].space_after
        and not words[k - 1].space_after
        and words[k + 1].pos == "ADJ"
        and words[k + 1].relation is None
        and (words[k + 2].is_nounish or _adjective_like(words[k + 2]))
        and words[k + 2].relation is None
    )


def _adjective_like(w: Word) -> bool:
    return w.pos == "ADJ" or lx.describes(w.text)


def read_phrase(words: list[Word]) -> NounPosi | None:
    """One noun POSI from the words of a noun phrase, or None when it has no noun."""
    if len(words) == 1 and _is_pronoun(words[0]):
        w = words[0]
        # "its" where the possessive of a side was expanded ("to its left": the thing that has it)
        pronoun = (
            "which" if w.lower in lx.RELATIVE_PRONOUNS else "its" if w.dep == "poss" and w.lower == "it" else w.lower
        )
        return NounPosi.unnamed(
            w.span,
            first=w.i,
            last=w.i,
            det="def",
            pronoun=pronoun,
            part=w.part,
            drop="room" if w.part == "room" else None,
        )  # "it": the room just named
    poss = [k for k, w in enumerate(words) if w.tag == "POS"]
    body = words[poss[-1] + 1 :] if poss else words  # "the cat's bed" is the bed
    head = _head_index(body)
    if head is None:
        return None
    nouns = _noun_words(body, head)
    before_noun = body[: len(body) - len(nouns)]
    if measure := _measure_noun(before_noun, nouns):
        before_noun, nouns = before_noun[:-measure], nouns[1:]  # "a 12 story hotel": one hotel
    elif _glued_measure(before_noun, nouns):
        nouns = nouns[3:]  # "an eighteen-story hotel", "a two-storey house": a house
    np = NounPosi(
        lemma="",
        span=span_of(words),
        noun_span=span_of(nouns),
        first=words[0].i,
        last=words[-1].i,
        plural=body[head].tag in ("NNS", "NNPS") or _plural_left_singular(body[head]),
    )
    _read_determiner(np, words, bool(poss))
    if words[0].lower in POSSESSIVE_PRONOUNS:
        np.possessive = words[0].lower
    before_noun = _without_likeness(np, before_noun)
    if poss:  # "the teacher's desk" (not "its"/"her" desk: a pronoun's thing may be one named before)
        np.owner = " ".join(w.lower for w in words[: poss[-1]] if w.pos != "DET")
    _read_modifiers(np, before_noun)
    if body[head].times and np.count is None:
        np.count = body[head].times  # "a cup x2": two cups
    np.unshown_colour = _unshown_colour(before_noun)
    if np.plural and np.count is None and lx.plural_only(" ".join(w.lower for w in nouns)):
        np.plural = False  # "jeans lie on the chair", "the trousers": one garment named in the plural
    # a number above one makes the noun plural whatever its tag ("two pianos" tagged NN)
    looks_plural = np.plural or ((np.count or 1) > 1 and body[head].lower.endswith("s"))
    np.lemma = _lemma(nouns, body[head], looks_plural)
    np.part = body[head].part
    # a capital inside the sentence may name a place ("in Tyre"); "old tyres" names none
    named = body[head].i > 0 and body[head].text[:1].isupper()
    np.drop = "room" if np.part == "room" else drop_reason(np, named)
    said = body[head].writing
    if said is not None and said.owner == body[head].i and said.kind == "text":
        # "the letters Dios es amor", "the words higiene es salud": one piece of writing, a thing
        # on what it is written on (lettering on a wall), whatever WordNet's reading of the noun
        np.writing, np.plural = said.text, False
        if np.drop in ("non-physical", "abstract"):
            np.drop = None
    if np.drop in (None, "part") and not np.part and _owned_body_part(np, words, bool(poss)):
        if poss and body[head].dep == "pobj" and (owner := _body_owner(words, poss[-1])) is not None:
            # "on her father's shoulders", "in the woman's arms": the person whose body it is is
            # the landmark (not so a subject: "the man's hand holds a cup" is no relation to him)
            owner.span, owner.last = np.span, np.last
            owner.body_of = (" ".join(w.text for w in nouns), np.noun_span)
            return owner
        np.drop = "body"  # "a dog in her arms", "a bag in his hand": held by someone, not in a thing
    return np


def _body_owner(words: list[Word], poss: int) -> NounPosi | None:
    """The owner of a body part named with a possessive noun ("her father's shoulders", "the
    girl's lap"): a being of its own the relation is to, else None."""
    owner = read_phrase(words[:poss])
    if owner is None or owner.pronoun or owner.drop is not None or not lx.is_being(owner.lemma):
        return None
    return owner


# the words that glued to a noun by a hyphen say what a thing looks like, not what it is
_LIKENESS_WORDS = frozenset({"like", "shaped"})


def _without_likeness(np: NounPosi, before_noun: list[Word]) -> list[Word]:
    """The words before the noun without a likeness ("a tent-like roof", "a heart-shaped box"): the
    thing it looks like is no attribute (a "silver-like" vase is not made of silver) and no object;
    `np.likeness` keeps it for its note."""
    for k in range(len(before_noun) - 2):
        first, hyphen, last = before_noun[k : k + 3]
        if (
            (first.is_nounish or first.pos == "ADJ")
            and first.text.isalpha()
            and hyphen.text == "-"
            and not first.space_after
            and not hyphen.space_after
            and last.lower in _LIKENESS_WORDS
        ):
            np.likeness = (f"{first.text}-{last.text}", span_of([first, hyphen, last]))
            return before_noun[:k] + before_noun[k + 3 :]
    return before_noun


def _unshown_colour(before_noun: list[Word]) -> tuple[str, Span] | None:
    """The first colour word before the noun that names no one colour ("colourful",
    "multi-coloured", "brightly coloured"), with the words glued to it by a hyphen and an adverb
    right before it: said about the object, but no colour attribute to give it."""
    for k, w in enumerate(before_noun):
        if w.is_nounish or not lx.is_colour_like(w.lower):
            continue  # "a watercolour painting", "a colour photo": a kind of picture, no colour
        first = k
        while first >= 2 and before_noun[first - 1].text == "-" and _hyphen_glued(before_noun, first - 1):
            first -= 2
        if first >= 1 and before_noun[first - 1].pos == "ADV" and before_noun[first - 1].text.isalpha():
            first -= 1  # "brightly coloured"
        words = before_noun[first : k + 1]
        text = "".join(x.text + (" " if x.space_after else "") for x in words).strip()
        return text, span_of(words)
    return None


def _measure_noun(before_noun: list[Word], nouns: list[Word]) -> int:
    """ "a 12 story hotel", "an 18-storey building", "a three seat sofa": after "a", a number and
    a singular noun before a singular head say how the one thing is (its storeys, seats, length),
    not how many there are; the number and that noun are no count and no part of the noun. How
    many words before the noun the number takes (with its hyphen), 0 when there is none."""
    taken = 2 if before_noun and before_noun[-1].text == "-" and not before_noun[-1].space_after else 1
    if len(nouns) < 2 or len(before_noun) < taken + 1 or before_noun[0].lower not in ("a", "an"):
        return 0
    number = before_noun[-taken]
    if number.pos != "NUM" and number.lower not in lx.NUMBER_WORDS:
        return 0
    first, head = nouns[0], nouns[-1]
    measured = lx.number_value(number.lower) is not None and first.tag == "NN" and head.tag == "NN"
    return taken if measured and first.text.isalpha() else 0


def _glued_measure(before_noun: list[Word], nouns: list[Word]) -> bool:
    """ "an eighteen-story hotel": the number word glued to the measure noun by its hyphen, which
    the noun reader took in as one written word (`_noun_words`); the same as "a 12 story hotel"."""
    if len(nouns) < 4 or not before_noun or before_noun[0].lower not in ("a", "an") or nouns[1].text != "-":
        return False
    first, head = nouns[2], nouns[-1]
    number = lx.number_value(nouns[0].lower) is not None
    return number and first.text.isalpha() and first.tag == "NN" and head.tag == "NN"


def _plural_left_singular(w: Word) -> bool:
    """A plural the model tagged and lemmatised as a singular noun of its own ("their taxis":
    WordNet's taxis is a movement, its commoner reading the plural of taxi), or a Latin or Greek
    plural it did not know ("cacti", "octopi": tagged NN or NNP, no noun of their own)."""
    if w.tag not in ("NN", "NNP") or w.lemma.lower() != w.lower or not lx.reads_as_plural(w.lower):
        return False
    return w.tag == "NN" if w.lower.endswith("s") else not lx.is_noun_of_its_own(w.lower)


POSSESSIVE_PRONOUNS = frozenset({"her", "his", "its", "their", "my", "your", "our"})


def _owned_body_part(np: NounPosi, words: list[Word], possessed: bool) -> bool:
    """A part of a person's body named with its owner ("her arms", "his back", "the girl's
    hand"): where someone holds or carries a thing, not an object of the scene."""
    owned = possessed or (words[0].tag == "PRP$" and words[0].lower in POSSESSIVE_PRONOUNS)
    return owned and lx.is_body_part(np.lemma)


def _head_index(words: list[Word]) -> int | None:
    """The last noun; failing that, a word the model mis-tagged after a determiner ("a shelving",
    "the aquarium" read as an adjective): the phrase ends there, so it modifies nothing."""
    for k in range(len(words) - 1, -1, -1):
        if words[k].is_nounish and _has_letters(words[k]) and lx.ordinal_value(words[k].text) is None:
            return k
    last = words[-1]
    if (
        len(words) >= 2
        and words[0].pos == "DET"
        and last.text.isalpha()
        and last.pos in ("VERB", "ADJ")
        and not _is_modifier_word(last.lower)
    ):
        return len(words) - 1
    return None


# Cached: a pure question about the lower-case word (the lexicon's tables do not change), asked
# for the same few words over and over.
@functools.lru_cache(maxsize=8192)
def _is_modifier_word(lower: str) -> bool:
    return bool(
        lx.size_of(lower)
        or lx.color_of(lower)
        or lx.material_of(lower)
        or lower in lx.SHAPES
        or lx.ordinal_value(lower) is not None
        or lower in lx.NOT_HEADS
    )


def _noun_words(words: list[Word], head: int) -> list[Word]:
    """The head and the compound modifiers right before it ("coffee table", "t-shirt"), and an
    adjective-tagged word the catalog names a kind with ("pendant lamp": spaCy reads "pendant" as
    an adjective, but the catalog's pendant lamp is not a lamp that happens to be pendant)."""
    k = head
    while k > 0:
        prev = words[k - 1]
        if _hyphen_glued(words, k - 1) and _has_letters(words[k - 2]):
            # "a brief-case", "a glass-window", "a brick-wall": one written word is one noun,
            # whatever the tags or the material of its first part (docs/architecture.md §4)
            k -= 2
            continue
        joiner = prev.text == "-" and not prev.space_after
        if not (
            joiner
            or (prev.is_nounish and _has_letters(prev) and _is_compound_part(prev))
            or _names_a_kind(prev, words[k : head + 1])
            or _names_a_species(prev, words[k : head + 1])
        ):
            break
        k -= 1
    while k < head and words[k].text == "-":
        k += 1
    return words[k : head + 1]


def _hyphen_glued(words: list[Word], k: int) -> bool:
    """A hyphen at k with no space on either side, between two words ("brief-case")."""
    return k > 0 and words[k].text == "-" and not words[k].space_after and not words[k - 1].space_after


def _names_a_kind(prev: Word, rest: list[Word]) -> bool:
    """A modifier that makes a compound of the catalog ("pendant lamp"), or an -ing word that makes
    one WordNet knows ("a sleeping bag", "two rocking chairs", "a frying pan": no bag to sleep in a
    pan that fries; "a sleeping cat" is a cat)."""
    if prev.pos not in ("ADJ", "VERB") or _is_modifier_word(prev.lower):  # "wooden chair": wood, no kind
        return False
    compound = _compound_with(prev, rest)
    if compound is None:
        return False
    return lx.names_kind(compound) or (prev.lower.endswith("ing") and lx.is_wordnet_compound(compound))


def _names_a_species(prev: Word, rest: list[Word]) -> bool:
    """ "an oak tree", "a cherry tree", "a rubber plant": a material word before a living thing is
    the species WordNet names with the compound, not what the thing is made of. A garment is no
    living thing: "a leather jacket" is of leather (WordNet's leatherjacket is a fish)."""
    if not lx.material_of(prev.lower) or lx.is_clothing(rest[-1].lemma.lower()):
        return False
    compound = _compound_with(prev, rest)
    return compound is not None and lx.names_species(compound)


def _compound_with(prev: Word, rest: list[Word]) -> str | None:
    """`prev` and the noun words after it as one lemma ("pendant lamps" → "pendant lamp"); None
    for a word with other characters or a hyphenated noun."""
    if not prev.text.isalpha() or any(w.text == "-" for w in rest):
        return None
    return " ".join([prev.lower, *(w.lower for w in rest[:-1]), rest[-1].lemma.lower()])


def _has_letters(w: Word) -> bool:
    # "@@@" or "#" tagged NOUN names nothing (`isalpha` answers most words in one C call)
    return w.text.isalpha() or any(c.isalpha() for c in w.text)


def _is_compound_part(w: Word) -> bool:
    return _compound_part_word(w.lower)


@functools.lru_cache(maxsize=8192)  # a question about the word alone, like `_is_modifier_word`
def _compound_part_word(lower: str) -> bool:
    return not (
        lower in lx.MULTIPLIERS
        or lower in lx.QUANTITY_NOUNS
        or lower in lx.SHAPES
        or lx.number_value(lower) is not None
        or lx.material_of(lower)
        or lx.color_of(lower)
        or lx.size_of(lower)
        or lx.ordinal_value(lower) is not None
    )


def _lemma(nouns: list[Word], head: Word, plural: bool) -> str:
    parts, glue = [], False
    whole = " ".join(w.lower for w in nouns)
    if not plural and lx.plural_only(whole):
        return whole  # "trousers", not "trouser"
    for w in nouns:
        text = (w.lemma if w is head and w.pos == "NOUN" else w.text).lower()
        if w is head and plural and (text == w.lower or w.lower in lx.IRREGULAR_PLURALS or lx.keeps_plural(w.lower)):
            # the model left the plural ("pianos", "taxis") or erred ("leaves"; "sunglasses" are no
            # two sunglass, WordNet's burning glass)
            text = lx.singular_noun(w.lower)
        if w.text == "-":
            glue = True
            continue
        if glue and parts:
            parts[-1] += "-" + text
        else:
            parts.append(text)
        glue = False
    return " ".join(parts)


def _read_determiner(np: NounPosi, words: list[Word], possessed: bool) -> None:
    lowers = [w.lower for w in words]
    first = lowers[0]
    if possessed or first in lx.DEFINITE_DETS:
        np.det = "def"
    elif first in lx.INDEFINITE_DETS:
        np.det = "indef"
    elif first == "another":
        np.det = "another"
    elif first in lx.DISTRIBUTIVE_DETS:
        np.det = "each"
    elif first in lx.NEGATIVE_DETS:
        np.det = "none"
    if "other" in lowers and np.det == "def":
        np.det = "other"
    if first == "both":
        np.count = 2


def _read_modifiers(np: NounPosi, before_noun: list[Word]) -> None:
    """Quantity, ordinal and attributes from the words before the noun (material compounds too)."""
    quantity, half = None, False
    rough = [w for w in before_noun if w.approximate]
    for k, w in enumerate(before_noun):
        lower = w.lower
        if w.measure or w.approximate:
            continue  # "a two metre high wall": how high, not how many (`retag.fix_measures_before_nouns`)
        if k + 1 < len(before_noun) and before_noun[k + 1].lower in _PERCENT:
            continue  # "a 100% wool blanket", "a 50 percent cotton shirt": how much of it, not how many
        value = lx.number_value(lower) if w.pos == "NUM" or lower in lx.NUMBER_WORDS else None
        if value is None and (written := _written_count(lower)) is not None:
            value, rounded = written
            rough.append(w)
            np.count_rounded = np.count_rounded or rounded
        if value is not None and not (lower in ("a", "an") and w.pos == "DET"):
            quantity = _add_number(quantity, value)
        elif lower in lx.MULTIPLIERS:
            quantity = (quantity or 1) * lx.MULTIPLIERS[lower]
        elif lower == "half":
            half = True
        elif (ordinal := lx.ordinal_value(lower)) is not None:
            np.ordinal = ordinal
        elif lower in lx.VAGUE_QUANTIFIERS and w.pos != "NOUN":
            np.plural = True
        else:
            _read_attribute(np, w)
    _read_shade(np, before_noun)
    if quantity is not None:
        np.count = max(1, quantity // 2) if half else quantity
        if rough:
            at = [k for k, w in enumerate(before_noun) if w in rough or (_counts(w) and not w.measure)]
            said = before_noun[min(at) : max(at) + 1]
            np.count_said = ("".join(w.text + (" " if w.space_after else "") for w in said).strip(), span_of(said))
        if np.det == "bare" and quantity == 1 and before_noun[0].lower == "one":
            np.det = "one"
        elif np.det == "bare":
            np.det = "indef"


_PERCENT = frozenset({"%", "percent", "per", "pct"})
_RANGE = re.compile(r"(\d+)\s*[-–—]\s*(\d+)")
_DECIMAL = re.compile(r"\d*\.\d+|\d+\.\d*")


def _written_count(lower: str) -> tuple[int, bool] | None:
    """A count written as one token that `number_value` does not read: a range ("20-30", "3–5";
    the larger number) or a decimal ("2.5": rounded to a whole count, at least one); with
    whether it was rounded. None for anything else."""
    if m := _RANGE.fullmatch(lower):
        return max(int(m.group(1)), int(m.group(2))), False
    if _DECIMAL.fullmatch(lower):
        return max(1, int(float(lower) + 0.5)), True
    return None


def _counts(w: Word) -> bool:
    return w.pos == "NUM" or w.lower in lx.NUMBER_WORDS or w.lower in lx.MULTIPLIERS


def _add_number(quantity: int | None, value: int) -> int:
    """Combine number words: "twenty one" is 21; a new numeral otherwise replaces the old."""
    if quantity is not None and quantity >= 20 and quantity % 10 == 0 and value < 10:
        return quantity + value
    return value


def _read_shade(np: NounPosi, before_noun: list[Word]) -> None:
    """ "a dark green vase", "a light-blue rug": a shade word right before the colour the phrase
    says (a hyphen between them too) is part of that colour, which the catalog shows."""
    colour = np.attrs.get("color")
    if colour is None:
        return
    for k, w in enumerate(before_noun):
        if lx.color_of(w.lower) != colour:
            continue
        j = k - 2 if k >= 2 and _hyphen_glued(before_noun, k - 1) else k - 1
        if j >= 0 and before_noun[j].lower in lx.SHADES:
            np.attrs["color"] = f"{before_noun[j].lower} {colour}"
        return


def _read_attribute(np: NounPosi, w: Word) -> None:
    for key, value in _attributes_of(w.text):
        if key not in np.attrs:
            np.attrs[key] = value
            return


@functools.lru_cache(maxsize=8192)  # a question about the word alone, like `_is_modifier_word`
def _attributes_of(text: str) -> tuple[tuple[str, str], ...]:
    """The (attribute, value) pairs a word can say (`lexicon.attribute_readings`)."""
    return lx.attribute_readings(text)


def drop_reason(np: NounPosi, named: bool = True) -> str | None:
    """Why a noun phrase names no object to place, or None when it does; a named place (a city)
    only when `named` (`lexicon.is_place`)."""
    if np.pronoun or np.part:  # a part of the room is a supporter, never an object
        return None
    if np.det == "none" or np.count == 0:
        return "negated"
    if lx.is_part(np.lemma):  # "the edge of", "the left of": grammar words before WordNet's reading
        return "part"
    if lx.is_place(np.lemma, named):  # a park or a street sets the scene, whatever WordNet's first reading
        # a shop or a bakery sets it when one is in or at it, but stands in the street as a building
        # ("a man in front of a shop"): decided once its role is known, like the other buildings
        return "building" if lx.is_establishment(np.lemma) or lx.is_building(np.lemma) else "place"
    if np.det == "bare" and not np.plural and np.lemma in lx.SITUATIONS:
        return "place"  # "at home", "at school": where someone is, no thing to stand by
    if not lx.is_physical(np.lemma):
        # "a wrench" is mostly a twist in WordNet, but a tool too: decided once its role is known
        thing = lx.has_physical_sense(np.lemma) and not lx.is_part(np.lemma)
        return "abstract" if thing else "non-physical"
    if lx.is_building(np.lemma):
        return "building"  # decided once its role is known, see `coordination`
    return None
