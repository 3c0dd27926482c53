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


# ── a "with" list that ends in an elliptical "in front": all of it is there ──────────────────
@pytest.mark.parametrize(
    "text, holder",
    [
        ("a tall hotel with oak trees, benches and banners in front.", "hotel"),
        ("an old museum with two fountains and statues in front.", "museum"),
        ("a 20 story hotel with two fountains, benches and banners in front.", "hotel"),
    ],
)
def test_a_building_with_a_list_that_ends_in_front_has_all_of_it_in_front(text, holder):
    ir, sink = compile_text(text)
    fronted = {d for d, r, s in triples(ir) if r == "in_front_of" and s == (holder,)}
    listed = {n for n in counts(ir) if n != holder}
    assert listed and fronted == listed
    assert "nlp-part" not in codes(sink)  # "front" is the holder's side, not a noun left out


def test_a_building_with_people_and_no_place_for_them_keeps_them_unrelated():
    ir, _ = compile_text("a school with pupils and teachers.")
    assert not triples(ir)


@pytest.mark.parametrize(
    "text, noun",
    [
        ("a 12 story hotel stands by the river.", "hotel"),
        ("an 18-storey tower stands by the river.", "tower"),
        ("a three seat sofa stands by the window.", "sofa"),
    ],
)
def test_a_number_and_a_measure_noun_after_a_describe_one_thing(text, noun):
    ir, _ = compile_text(text)
    assert counts(ir).get(noun) == 1


def test_a_number_before_a_plural_compound_still_counts():
    ir, _ = compile_text("a hundred garden chairs stand on the lawn.")
    assert counts(ir).get("garden chair") == 100
