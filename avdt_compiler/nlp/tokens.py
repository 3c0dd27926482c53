"""English front end: the token and sentence records the stages work on, decoupled from spaCy.

spaCy's `Doc` is converted once into these plain records (offsets already shifted into the whole
input), so every later stage is plain Python over small lists, can be unit-tested without a
model, and no spaCy object outlives its chunk (memory stays linear on long texts).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..ir import Span


@dataclass(slots=True, eq=False)
class Writing:
    """Words that are written text or a name, not nouns of the scene (nlp/written.py): what a
    noun right before them says or is called ("the letters Dios es amor", "the dog Rex"), or, with
    no such noun, words of another language where a noun would be ("higiene es salud")."""

    first: int  # sentence indices of its first and last word
    last: int
    text: str
    kind: str  # text (a noun that bears writing says it) | name (a noun is called so) | foreign
    owner: int | None = None  # the noun right before it that says it or is called so
    again: str = ""  # foreign words after writing of that noun earlier in the sentence: more of it


@dataclass(slots=True)
class Word:
    """One token: text, tags, its head inside the sentence, and code-point offsets in the input."""

    i: int  # index inside its sentence
    text: str
    lemma: str
    pos: str  # universal POS (NOUN, VERB, ADP, ...), possibly retagged by `retag`
    tag: str  # fine-grained Penn tag (NN, NNS, VBZ, ...)
    dep: str
    head: int  # sentence-relative index of the syntactic head
    start: int
    end: int
    space_after: bool = True
    is_stop: bool = False
    relation: str | None = None  # set by `phrases.mark_relations` on every token of a relation phrase
    phrase_start: bool = False  # first token of a relation phrase
    lower: str = ""  # the text in lower case, filled in from `text`
    part: str | None = None  # the room part id this word heads ("wall_back"), "room" for a room noun (nlp/room.py)
    writing: Writing | None = None  # the writing this word is a word of, or (its owner) says (nlp/written.py)
    measure: bool = False  # a number or unit of a size before a noun ("a two metre high wall", `retag`)
    # a word of an approximate count or a range ("a dozen or so", "20 to 30"): no count of its own,
    # no cut between blocks (`retag.mark_approximate_counts`)
    approximate: bool = False
    times: int = 0  # "a cup x2", "plates (x3)": the count a list writes after its noun (`retag.mark_times`)

    def __post_init__(self) -> None:
        self.lower = self.text.lower()

    @property
    def span(self) -> Span:
        return make_span(self.start, self.end)

    @property
    def is_nounish(self) -> bool:
        return self.pos in ("NOUN", "PROPN")

    @property
    def is_verbish(self) -> bool:
        return self.pos in ("VERB", "AUX")


@dataclass(slots=True)
class Sentence:
    """The words of one sentence, its index in the whole text and its text (for comments)."""

    index: int
    words: list[Word]
    text: str
    start: int
    end: int

    @property
    def span(self) -> Span:
        return make_span(self.start, self.end)

    @property
    def comment(self) -> str:
        """The sentence as a one-line comment: stripped, whitespace collapsed."""
        return " ".join(self.text.split())


# The model's validator itself: `Span(start=…, end=…)` is the same call behind a Python-level
# `__init__`, and the front end makes a span for every phrase it reads (a third of the time of each).
_validate_span = Span.__pydantic_validator__.validate_python


def make_span(start: int, end: int) -> Span:
    return _validate_span({"start": start, "end": end})


def span_of(words: list[Word]) -> Span:
    """The span from the first to the last of `words` (which must not be empty, in text order)."""
    return make_span(words[0].start, words[-1].end)
