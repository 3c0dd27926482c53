"""English front end: who is linked to what in coordinations, lists and names, as real image
descriptions write them (issue 13). Own sentences of the kinds the external sets show."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, counts, triples


def _ids_of(ir, noun):
    return [o.id for o in ir.objects if o.noun == noun]


# ── "another one", "the other one": a new one of the noun named before ───────────────────────
@pytest.mark.parametrize(
    "text",
    [
        "a boy is sleeping in the corner, another one is sitting between the sofas.",
        "A boy sleeps in the corner. Another one sits between the sofas.",
        "a boy is sleeping in the corner, the other one is sitting between the sofas.",
    ],
)
def test_another_one_is_a_second_of_the_noun_before_with_its_own_relation(text):
    ir, _ = compile_text(text)
    assert counts(ir)["boy"] == 2
    assert "one" not in counts(ir)
    first, second = _ids_of(ir, "boy")
    rels = {(r.dependent, r.relation) for r in ir.relations}
    assert (first, "in") in rels and (first, "between") not in rels
    assert (second, "between") in rels and (second, "in") not in rels


def test_another_one_with_nothing_named_before_is_left_out_with_a_warning():
    ir, sink = compile_text("Another one waits by the door.")
    assert "one" not in counts(ir)
    assert "nlp-pronoun" in codes(sink)


def test_the_other_of_two_still_picks_an_existing_one():
    ir, _ = compile_text("Two lamps stand on the desk. The other lamp is broken.")
    assert counts(ir)["lamp"] == 2
