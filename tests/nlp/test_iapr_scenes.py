"""English front end on descriptions of places and things in the style of image captions:
fragments, comma lists, "with" lists that go on after "and", scene regions after a companion, and
"in the middle" of a holder. Own sentences; each is a mechanism that failed before."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, counts, triples


@pytest.mark.parametrize(
    "text, noun",
    [
        ("a terrace with parasols and deck chairs , a pool behind it .", "deck chair"),
        ("a green lawn with a table and lawn chairs .", "lawn chair"),
    ],
)
def test_the_first_half_of_a_compound_read_as_a_verb_is_part_of_the_noun(text, noun):
    ir, _ = compile_text(text)
    assert noun in counts(ir)
    assert any(d == noun for d, _, _ in triples(ir))  # a companion of the holder, placed


def test_a_thing_in_capitals_the_catalog_models_is_the_noun_not_a_name():
    ir, sink = compile_text("a large plasma TV on the wall opposite the sofa .")
    got = triples(ir)
    assert any(d.endswith("tv") and r == "on" for d, r, _ in got)
    assert "nlp-name" not in codes(sink)


def test_a_name_in_capitals_after_a_noun_stays_a_name():
    ir, sink = compile_text("the ferry Stella is moored next to the pier .")
    assert ("ferry", "beside", ("pier",)) in triples(ir)
    assert "nlp-name" in codes(sink)
