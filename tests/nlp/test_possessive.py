"""English front end: "to its left" is read as "to the left of it", with the pronoun pointing at "its"."""

from avdt_compiler.nlp.phrases import PhraseMatcher
from avdt_compiler.nlp.possessive import expand_possessive_sides
from avdt_compiler.nlp.tokens import Word
from avdt_compiler.relations import RelationSpec, load_registry

PHRASES = PhraseMatcher(load_registry()).phrase_set


def words(text: str) -> list[Word]:
    out, pos = [], 0
    for i, t in enumerate(text.split()):
        start = text.index(t, pos)
        pos = start + len(t)
        out.append(Word(i, t, t.lower(), "X", "X", "dep", max(0, i - 1), start, pos))
    return out


def test_to_its_left_becomes_the_phrase_with_a_pronoun_after_it():
    ws = words("a bench is to its left .")
    expand_possessive_sides(ws, PHRASES)
    assert [w.text for w in ws] == ["a", "bench", "is", "to", "the", "left", "of", "it", "."]
    assert [w.i for w in ws] == list(range(9))
    it = ws[7]
    assert (it.pos, it.start, it.end) == ("PRON", 14, 17)  # where "its" was written
    assert ws[6].head == 5 and it.head == 6 and ws[8].head == 5  # "." hung on "left": still on it


def test_their_and_a_side_tail():
    ws = words("lamps stand on their right side")
    expand_possessive_sides(ws, PHRASES)
    assert [w.text for w in ws] == ["lamps", "stand", "on", "the", "right", "side", "of", "them"]


def test_other_uses_are_left_alone():
    for text in ("the dog wags its tail", "to its left of the door", "in its box", "on its own"):
        ws = words(text)
        before = [(w.text, w.i) for w in ws]
        expand_possessive_sides(ws, PHRASES)
        assert [(w.text, w.i) for w in ws] == before


def test_the_prepositions_come_from_the_registry():
    """ "at its foot" is rewritten because "at the foot of" is a relation phrase; "under its left" is
    not, until a relation registers "under the left of"."""
    ws = words("a bench stands under its left")
    expand_possessive_sides(ws, PHRASES)
    assert "of" not in [w.text for w in ws]
    extra = RelationSpec(name="under_left", phrases=("under the left of",), module="test")
    ws = words("a bench stands under its left")
    expand_possessive_sides(ws, PhraseMatcher(load_registry([extra])).phrase_set)
    assert [w.text for w in ws][3:] == ["under", "the", "left", "of", "it"]
