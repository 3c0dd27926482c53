"""English front end: "to its left", "in its centre" — a side named with a possessive pronoun.

The relation phrases are "to the left of X", "in the middle of X"; with a possessive the supporter
is the pronoun inside the phrase ("a bench is to its left": left of the tree). Before phrases are
matched, such a run is rewritten into the phrase's own form — "to its left" → "to the left of
it" — with "its" read as "the" and an "of" plus the pronoun added after the side word; the added
pronoun points at "its" in the text, so a diagnostic about it shows where the user wrote it.
Which prepositions go with a side word is the registry's: "P its SIDE" is rewritten only when
"P the SIDE of" is one of its phrases.
"""

from __future__ import annotations

from .tokens import Word

POSSESSIVES = {"its": "it", "their": "them"}
# Side words of a possessive run; not "side", "top", "back": "it lies on its side" is a pose.
SIDES = frozenset({"left", "right", "middle", "centre", "center", "front", "foot"})
SIDE_TAIL = ("hand", "side")  # "to its left-hand side", "on its right side"


def expand_possessive_sides(words: list[Word], phrases: frozenset[str]) -> None:
    """Rewrite every "P its SIDE [side]" run in place (words are re-indexed, heads kept);
    `phrases` are the registry's relation phrases (PhraseMatcher.phrase_set)."""
    if not any(w.lower in POSSESSIVES for w in words):
        return  # most sentences: nothing to rebuild
    out: list[Word] = []
    remap: dict[int, int] = {}
    k = 0
    while k < len(words):
        end = _run_end(words, k, phrases)
        if end is None:
            remap[words[k].i] = len(out)
            out.append(words[k])
            k += 1
            continue
        for w in words[k : end + 1]:
            remap[w.i] = len(out)
            out.append(w)
        owner = words[k + 1]
        pronoun = POSSESSIVES[owner.lower]
        owner.text, owner.lemma, owner.pos, owner.tag, owner.lower = "the", "the", "DET", "DT", "the"
        last = words[end]
        glue = Word(-1, "of", "of", "ADP", "IN", "prep", last.i, last.end, last.end)
        # dep "poss" tells the linker it was a possessive: the owner of the side ("its left")
        ref = Word(-2, pronoun, pronoun, "PRON", "PRP", "poss", -1, owner.start, owner.end)
        out += [glue, ref]
        ref.head = len(out) - 2  # the added "of" (already a new index)
        k = end + 1
    if len(out) == len(words):
        return
    for n, w in enumerate(out):
        if w.i != -2:  # the added pronoun's head is already its new index
            w.head = remap.get(w.head, w.head)
        w.i = n
    words[:] = out


def _run_end(words: list[Word], k: int, phrases: frozenset[str]) -> int | None:
    """The index of the run's last word if words[k] starts "P its SIDE [side]", else None."""
    if k + 2 >= len(words) or words[k + 1].lower not in POSSESSIVES:
        return None
    side = words[k + 2].lower
    if side not in SIDES or f"{words[k].lower} the {side} of" not in phrases:
        return None
    end = k + 2
    for tail in SIDE_TAIL:
        if end + 1 < len(words) and words[end + 1].lower in (tail, "-"):
            end += 1
            if words[end].lower == "-" and end + 1 < len(words) and words[end + 1].lower == tail:
                end += 1
    if end + 1 < len(words) and words[end + 1].lower == "of":
        return None  # "to its left of …" is not this construction
    return end
