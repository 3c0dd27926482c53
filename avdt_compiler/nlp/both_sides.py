"""English front end: "on either side of the bed stands a nightstand" — one on each side.

The registry reads "on either side of" and "on both sides of" as `beside`, which would put one
nightstand (or two, on the same side) next to the bed. A fact whose only relation is such a phrase
and whose one dependent names one or two things becomes two facts: one thing left of the
supporters, another (a new object) right of them (the registry's relations on those sides).
Anything else keeps `beside`.
"""

from __future__ import annotations

import copy

from ..relations import Registry
from . import lexicon as lx
from .block_meaning import Fact, RelationPosi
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
    if not starts or left is None or right is None:
        return facts
    out: list[Fact] = []
    for fact in facts:
        pair = _pair(fact, starts, left.name, right.name, on.name if on is not None else None)
        out.extend(pair if pair is not None else [fact])
    return out


def _pair(fact: Fact, starts: set[int], left_name: str, right_name: str, on: str | None) -> list[Fact] | None:
    if len(fact.relations) != 1 or len(fact.dependents) != 1 or fact.relations[0].span.start not in starts:
        return None
    r, np = fact.relations[0], fact.dependents[0]
    if r.supporters and all(s.part == "wall" for s in r.supporters) and not np.pronoun:
        return _on_both_walls(fact, r, np, on)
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


def _on_both_walls(fact: Fact, r: RelationPosi, np, on: str | None) -> list[Fact]:
    """ "a corridor with doors on both sides": the room's two side walls (`constructions`), each
    with as many as said ("four doors on each side"; "two doors" are one on each, as by a bed). A
    door, a window or what hangs on a wall is on it; anything else beside it."""
    name = on if on is not None and (lx.hangs_on_wall(np.lemma) or _opening(np.lemma)) else r.name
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
    return out


def _opening(lemma: str) -> bool:
    kind = lx.kind_like(lemma)
    return kind is not None and kind.opening


def replace_fact(fact: Fact, dependents, relation: RelationPosi) -> Fact:
    new = copy.copy(fact)
    new.dependents, new.relations, new.standalone = dependents, [relation], []
    return new
