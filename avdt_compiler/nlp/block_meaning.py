"""English front end: the values that carry one block's meaning from `posi` to `link`.

A `Fact` is a reordered block (paper §3.1.2 "Ordering"): its dependents stand in each of its
relations to that relation's supporters, whatever order the sentence used.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..ir import Span
from .nounphrase import NounPosi

# The relation of "with" / "has" / "of": `in` for what a container holds, `on` for what anything
# else carries; decided by the linker once the holder's noun is known ("It contains pears").
HOLDING = "<holding>"
# What one eats, drinks or takes from ("kids eating out of bowls", "drinking from a bottle"): the
# supporter goes with the dependent, on what the dependent is at or beside it (Linker._source).
SOURCE = "<source>"


@dataclass
class RelationPosi:
    """A relation POSI: the registry name, its supporters and the span of phrase and supporters."""

    name: str
    supporters: list[NounPosi]
    span: Span
    negated: bool = False  # "is not on the sofa": dropped with a warning when linked
    phrase: str = ""  # the relation phrase as matched ("in the middle of"), lower case
    each: bool = False  # "twelve desks, each with a chair": one dependent per supporter instance
    participle: bool = False  # its phrase opens with a participle: "sitting at", "hanging above"
    passive: bool = False  # "…, surrounded by four chairs": its supporters stand so to the dependent it finds
    # the holder's support, which what it comes with shares when that stands beside or around it
    # ("a pool with sun loungers on a terrace": the loungers are on the terrace too), not on it
    inherited: bool = False
    # a side of the scene said with its other axis ("a sofa with a table on the left in the
    # background"): a cell of the picture, never read as a side of a "with" holder
    in_scene: bool = False
    # its block came after an "and" that set it beside the clause's other relations ("cups in the
    # sink and on the shelf"): a place of its own, not one to hand to what the clause is in
    coordinated: bool = False


@dataclass
class Fact:
    """One reordered block: dependents stand in every relation to its supporters."""

    dependents: list[NounPosi]
    relations: list[RelationPosi]
    span: Span
    has_verb: bool = False
    last_role: str = "dependent"  # role of the block's last noun, for coordinated fragments
    standalone: list[NounPosi] = field(default_factory=list)  # other nouns, kept without relations
    holder: NounPosi | None = None  # "the box has toys": fronted relations belong to the box
    after_and: bool = False  # its block followed "and"
    and_right_before: bool = False  # the very cut before its block was "and" ("…, a river" is not)
    unknown: list[tuple[str, Span]] = field(default_factory=list)  # spatial phrases with no relation
    # phrases that said where a part of a holder is ("a cottage with shutters beside the windows"):
    # (noun, holder, span, whether the noun is a part too), left out
    with_part: list[tuple[str, str, Span, bool]] = field(default_factory=list)
    placed: bool = False  # a relation of it went with its place noun: "people in the street"
    of_place: bool = False  # its dependents were places only: "a blue sky in the background"
    held_by: NounPosi | None = None  # its block ended in a "with" list of this holder: "a church with towers"
    list_holder: NounPosi | None = None  # the same, also for a with noun with its own relation ("with a TV on top")
    noted_for: NounPosi | None = None  # a note's "with" noun is no object ("a girl with a happy smile"): its holder
    verb_at: int | None = None  # word index of its block's first verb: nouns before it are the subject
    fronted: bool = False  # a bare noun phrase the phrases before it place: "On the desk, a lamp"
    plural_verb: bool = False  # its block's first finite verb is plural: "(…,) are standing by the van"
    described: list[str] = field(default_factory=list)  # room parts it describes ("the back wall is white"): "it" later
    opens_with: bool = False  # its block opens with "with": ", with a lamp on top" (its holder is the clause before's)

    @property
    def nouns(self) -> list[NounPosi]:
        return self.dependents + [s for r in self.relations for s in r.supporters] + self.standalone
