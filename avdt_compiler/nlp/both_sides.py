"""English front end: "on either side of the bed stands a nightstand" — one on each side.

The registry reads "on either side of" and "on both sides of" as `beside`, which would put one
nightstand (or two, on the same side) next to the bed. A fact whose only relation is such a phrase
and whose one dependent names one or two things becomes two facts: one thing left of the
supporters, another (a new object) right of them (the registry's relations on those sides).
Anything else keeps `beside`.
"""

from __future__ import annotations

import copy
from dataclasses import replace

from ..relations import ANY_SIDE, Registry
from . import lexicon as lx
from .block_meaning import Fact, RelationPosi
from .nounphrase import NounPosi
from .tokens import Word

BOTH = (
    "on either side of",
    "on both sides of",
    "on each side of",
    "at either side of",
    "at both sides of",
    "at each side of",
    "on either side",
    "on both sides",
    "on each side",
    "at either side",
    "at both sides",
    "at each side",
)
LONGEST = max(len(p.split()) for p in BOTH)


def both_sides_starts(words: list[Word], marks) -> set[int]:
    """Start offsets of the relation phrases that mean both sides, also when the phrase ends in a
    side noun that names the landmark left unsaid ("a bed with a lamp on each side", `ellipsis`)."""
    return {
        m.span.start
        for m in marks
        if any(
            " ".join(w.lower for w in words[m.first : m.last + 1 + more]) in BOTH
            for more in range(LONGEST - (m.last - m.first))
        )
    }


def split_both_sides(facts: list[Fact], starts: set[int], registry: Registry) -> list[Fact]:
    left, right = registry.at_side((0, -1)), registry.at_side((0, 1))  # the viewer's two sides
    on = registry.supporting("top")  # what a door or a picture is to its wall
    by = registry.at_side(ANY_SIDE)  # what anything else is to it
    if not starts or left is None or right is None:
        return facts
    out: list[Fact] = []
    for fact in facts:
        walls = (on.name if on is not None else None, by.name if by is not None else None)
        pair = _pair(fact, starts, left.name, right.name, walls)
        out.extend(pair if pair is not None else [fact])
    return out


def _pair(
    fact: Fact, starts: set[int], left_name: str, right_name: str, walls: tuple[str | None, str | None]
) -> list[Fact] | None:
    if len(fact.relations) != 1 or len(fact.dependents) != 1 or fact.relations[0].span.start not in starts:
        return None
    r, np = fact.relations[0], fact.dependents[0]
    if r.supporters and all(s.part == "wall" for s in r.supporters) and not np.pronoun:
        return _on_both_walls(fact, r, np, *walls)
    if np.pronoun or np.quantity not in (1, 2):
        return None
    left, right = copy.copy(np), copy.copy(np)
    left.count = right.count = 1
    left.plural = right.plural = False
    right.det = "another"  # a second object, not a re-mention of the first
    right.attrs = dict(np.attrs)
    return [
        replace_fact(fact, [left], RelationPosi(left_name, r.supporters, r.span, r.negated)),
        replace_fact(fact, [right], RelationPosi(right_name, r.supporters, r.span, r.negated)),
    ]


def _on_both_walls(fact: Fact, r: RelationPosi, np, on: str | None, by: str | None) -> list[Fact]:
    """ "a corridor with doors on both sides": the room's two side walls (`constructions`), each
    with as many as said ("four doors on each side"; "two doors" are one on each, as by a bed). A
    door, a window or what hangs on a wall is on it; anything else beside it."""
    mounted = lx.hangs_on_wall(np.lemma) or _opening(np.lemma)
    name = (on if mounted else by) or r.name
    left, right = copy.copy(np), copy.copy(np)
    right.det = "another"  # new objects, not a re-mention of the first
    right.attrs = dict(np.attrs)
    if np.count == 2:  # "two doors on either side": one on each, as by a bed
        left.count = right.count = 1
        left.plural = right.plural = False
    out = []
    for dependent, wall in zip((left, right), r.supporters[0].sides or ("wall_left", "wall_right")):
        supporter = copy.copy(r.supporters[0])
        supporter.part = wall
        out.append(replace_fact(fact, [dependent], RelationPosi(name, [supporter], r.span, r.negated)))
    out[0].standalone = list(fact.standalone)  # what else the clause names stays in the scene
    return out


def _opening(lemma: str) -> bool:
    kind = lx.kind_like(lemma)
    return kind is not None and kind.opening


LONG_ROOM = 1.6  # a room this many times wider than deep is long (a hallway, a hall): its sides are its long walls


def side_walls(room: NounPosi, at: NounPosi) -> NounPosi | None:
    """The two side walls of the room a room noun names, as one wall supporter at `at`'s place
    that `_on_both_walls` splits ("a corridor with doors on both sides", "on either side of the
    hallway"), else None. A long room's sides are its long walls: a corridor's are its back and
    front ones (the front one is the viewer's, which holds doors and windows too); any other
    room's the viewer's left and right."""
    from ..catalog.rooms import default_dims, room_kind

    # a room noun (not yet set as the scene's room in a "has" clause: a place then), not a thing
    # named like a room ("a bar with stools on both sides": the counter)
    if room.pronoun or room.plural or room.drop not in ("room", "place") or room_kind(room.lemma) is None:
        return None
    width, depth, _height = default_dims(room.lemma)
    sides = ("wall_back", "wall_front") if width >= LONG_ROOM * depth else ("wall_left", "wall_right")
    return replace(at, lemma="wall", part="wall", pronoun=None, ellipsis=None, drop=None, sides=sides)


def is_both_sides(phrase: str) -> bool:
    """Whether a relation phrase says both sides ("on either side of", "at each side")."""
    return phrase in BOTH or f"{phrase} of" in BOTH


def replace_fact(fact: Fact, dependents, relation: RelationPosi) -> Fact:
    new = copy.copy(fact)
    new.dependents, new.relations, new.standalone = dependents, [relation], []
    return new
