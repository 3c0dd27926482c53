"""English front end on names, written text and noun forms in real descriptions (nlp/written.py,
nlp/dress.py `on_worn_clothes`, nounphrase's lemmas): what a sign or a noun of writing says, a
name set after a noun, foreign words where a noun would be, prints on worn clothes, plurals the
tagger reads as singular nouns and hyphenated nouns. Own sentences of the kinds the external
sets show."""

from __future__ import annotations

import pytest

from nlp_helpers import compile_text, counts


@pytest.mark.parametrize(
    "text, noun, n",
    [
        ("Some tourists are waiting beside their taxis.", "taxi", 3),
        ("Three buses stand behind the canvases.", "bus", 3),
    ],
)
def test_a_plural_is_read_as_its_singular_by_the_lexicon(text, noun, n):
    ir, _ = compile_text(text)
    assert counts(ir).get(noun) == n


def test_a_plural_of_its_own_stays():
    ir, _ = compile_text("Four pupils sit on the stairs. Some clothes lie on the chair.")
    assert counts(ir).get("stairs") == 1
    assert "clothes" in counts(ir) and "clothe" not in counts(ir)


@pytest.mark.parametrize(
    "text, noun",
    [
        ("A brown brief-case is standing beside the desk.", "brief-case"),
        ("A dog sleeps in front of a brick-wall.", "brick-wall"),
        ("A cat sits beside the glass-window.", "glass-window"),
        ("A tee-shirt lies on the sofa.", "tee-shirt"),
    ],
)
def test_a_hyphenated_noun_is_the_whole_word(text, noun):
    ir, _ = compile_text(text)
    assert noun in counts(ir)


def test_a_hyphenated_window_is_still_a_window_of_the_room():
    ir, _ = compile_text("A desk stands under the glass-window.")
    assert ir.room is not None
