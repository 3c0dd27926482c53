"""English front end on descriptions of places and things in the style of image captions:
fragments, comma lists, "with" lists that go on after "and", scene regions after a companion, and
"in the middle" of a holder. Own sentences; each is a mechanism that failed before."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, counts, triples


def test_a_holder_whose_companions_have_a_region_is_an_item_of_its_own():
    # the region after the comma is the hotel's, not the whole list's: the jetty is not on the right
    ir, _ = compile_text("a jetty with two rowing boats on the left , a small hotel on the right .")
    got = triples(ir)
    assert ("hotel", "on_right", ()) in got
    assert not any(d == "jetty" and r == "on_right" for d, r, _ in got)


def test_a_bare_list_before_a_region_still_shares_it():
    ir, _ = compile_text("pebbles , shells and driftwood in the foreground .")
    got = triples(ir)
    assert {("pebble", "in_foreground", ()), ("shell", "in_foreground", ())} <= got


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


def test_a_with_list_that_goes_on_by_a_part_of_the_holder_does_not_move_the_holder():
    ir, sink = compile_text("a van with ladders and boxes on the roof .")
    got = triples(ir)
    assert not any(d == "van" for d, _, _ in got)  # the van is on nothing
    assert any(d == "box" and s == ("van",) for d, _, s in got)
    assert "roof" not in counts(ir)
    assert "nlp-part" in codes(sink)  # said, not silently dropped


def test_a_with_list_that_goes_on_under_a_window_of_the_house():
    ir, _ = compile_text("a cottage with a bench and flower pots under the window .")
    got = triples(ir)
    assert not any(d == "cottage" for d, _, _ in got)
    assert "window" not in counts(ir)


def test_an_opening_is_not_on_the_shelves_its_goods_are_on():
    ir, _ = compile_text("a shop window with hats and scarves on glass shelves .")
    got = triples(ir)
    assert not any(d == "shop window" and s == ("shelf",) for d, _, s in got)
    assert ("scarf", "on", ("shelf",)) in got


def test_an_opening_listed_with_things_on_a_shelf_is_not_on_it():
    ir, sink = compile_text("a small window , a clock and a radio on the shelf .")
    got = triples(ir)
    assert not any(d == "window" and s == ("shelf",) for d, _, s in got)
    assert ("radio", "on", ("shelf",)) in got


def test_a_fragment_with_its_own_companions_is_no_further_landmark():
    ir, _ = compile_text("a wardrobe next to the door , a sofa with a floor lamp behind it .")
    got = triples(ir)
    assert ("wardrobe", "beside", ("door",)) in got
    assert ("floor lamp", "behind", ("sofa",)) in got
    assert not any(d == "wardrobe" and "sofa" in s for d, _, s in got)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("a pond with a small fountain in the middle .", ("fountain", "on", ("pond",))),
        ("a town square with a bronze statue in the centre .", ("statue", "in", ("town square",))),
        ("a coffee table with a bowl of fruit in the middle .", ("bowl", "on", ("coffee table",))),
    ],
)
def test_in_the_middle_after_a_companion_is_the_middle_of_its_holder(text, expected):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert expected in got
    assert not any(r == "in_centre" for _, r, _ in got)


def test_in_the_middle_after_a_place_stays_the_scenes_middle():
    ir, _ = compile_text("a wide field with a lone oak tree in the middle .")
    assert any(r == "in_centre" for _, r, _ in triples(ir))


def test_a_thing_in_capitals_the_catalog_models_is_the_noun_not_a_name():
    ir, sink = compile_text("a large plasma TV on the wall opposite the sofa .")
    got = triples(ir)
    assert any(d.endswith("tv") and r == "on" for d, r, _ in got)
    assert "nlp-name" not in codes(sink)


def test_a_name_in_capitals_after_a_noun_stays_a_name():
    ir, sink = compile_text("the ferry Stella is moored next to the pier .")
    assert ("ferry", "beside", ("pier",)) in triples(ir)
    assert "nlp-name" in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "an old oak chest under the window , with a folded quilt on top .",
            {("chest", "under", ("window",)), ("quilt", "on", ("chest",))},
        ),
        (
            "a low dresser next to the bed , with a mirror and a clock on top .",
            {("dresser", "beside", ("bed",)), ("mirror", "on", ("dresser",)), ("clock", "on", ("dresser",))},
        ),
        (
            "a narrow bench by the door , with a basket .",
            {("bench", "beside", ("door",)), ("basket", "on", ("bench",))},
        ),
    ],
)
def test_a_with_after_a_comma_is_the_clause_befores_subject(text, expected):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert expected <= got
    assert not any(
        d in ("chest", "dresser", "bench") and s in (("basket",), ("mirror",), ("quilt",)) for d, _, s in got
    )


def test_a_list_after_fronted_phrases_keeps_them_when_its_last_noun_holds_something():
    ir, _ = compile_text("On the right ( behind the sofa ) a tall lamp and a jug with tulips .")
    got = triples(ir)
    assert ("jug", "on_right", ()) in got and ("lamp", "on_right", ()) in got


def test_nouns_placed_by_a_phrase_without_landmark_are_no_items_of_the_next_list():
    ir, sink = compile_text("red fishing boats below , a chapel and a lighthouse in the distance .")
    got = triples(ir)
    assert {("chapel", "in_background", ()), ("lighthouse", "in_background", ())} <= got
    assert not any(d == "fishing boat" for d, _, _ in got)
    assert "nlp-no-supporter" in codes(sink)


def test_a_with_list_after_a_comma_that_ends_in_a_region_is_the_scenes():
    ir, _ = compile_text("a stone bridge in the foreground , with a mill and tall poplars in the background .")
    got = triples(ir)
    assert {("mill", "in_background", ()), ("poplar", "in_background", ())} <= got
    assert not any(d in ("mill", "poplar") and s == ("bridge",) for d, _, s in got)


def test_parts_of_several_wholes_name_the_wholes():
    ir, _ = compile_text("three pigeons on the roofs of the cottages .")
    got = triples(ir)
    assert ("pigeon", "on", ("cottage",)) in got
    assert "roof" not in counts(ir)


def test_a_with_list_that_goes_on_to_its_own_shelves_keeps_the_holder_in_place():
    ir, _ = compile_text("a dresser with jugs and bowls on its shelves .")
    got = triples(ir)
    assert not any(d == "dresser" for d, _, _ in got)
    assert any(d == "bowl" and s == ("dresser",) for d, _, s in got)


def test_a_balcony_of_a_building_is_its_part_not_a_place_or_a_room():
    ir, sink = compile_text("a pink villa with a balcony on the upper floor .")
    assert ir.room is None
    assert "villa" in counts(ir) and "balcony" not in counts(ir)
    assert not any(d == "villa" for d, _, _ in triples(ir))
    assert "nlp-part" in codes(sink)


def test_on_top_of_it_skips_what_hangs_on_a_wall_without_a_top():
    ir, _ = compile_text("a large painting on the wall above the chest of drawers , two vases on top of it .")
    got = triples(ir)
    assert not any(d == "vase" and s == ("painting",) for d, _, s in got)
    assert any(d == "vase" and r == "on" for d, r, _ in got)


def test_on_it_still_names_a_shelf_on_the_wall():
    ir, _ = compile_text("a narrow shelf on the wall above the desk , three books on it .")
    assert ("book", "on", ("shelf",)) in triples(ir)


@pytest.mark.parametrize(
    "text, held, wrong",
    [
        ("two vans in front of a bakery with a green awning above the door .", "awning", "van"),
        ("a bench in front of a cottage with a wheelbarrow next to the shed .", "wheelbarrow", "bench"),
    ],
)
def test_a_phrase_after_the_with_noun_of_a_landmark_is_not_the_blocks_dependents(text, held, wrong):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert any(d == held for d, _, _ in got)
    assert not any(d == wrong and r != "in_front_of" for d, r, _ in got)


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "a cot by the wall , a shelf above it and a small rug next to it .",
            {("shelf", "above", ("cot",)), ("rug", "beside", ("cot",))},
        ),
        (
            "a tall palm in the courtyard , a bench under it and a bicycle behind it .",
            {("bench", "under", ("palm",)), ("bicycle", "behind", ("palm",))},
        ),
    ],
)
def test_a_second_landmark_it_in_a_sentence_names_what_the_first_named(text, expected):
    ir, _ = compile_text(text)
    assert expected <= triples(ir)


def test_them_after_items_placed_one_by_one_names_those_items():
    ir, sink = compile_text("a street lamp on the left , a white van on the right and a wooden bench between them .")
    got = triples(ir)
    assert ("bench", "between", ("street lamp", "van")) in got
    assert "nlp-pronoun" not in codes(sink)


def test_a_with_list_on_it_by_a_side_takes_the_side_for_all_that_stand_by_the_holder():
    ir, _ = compile_text("a small pub with benches and flower tubs in front of it .")
    got = triples(ir)
    assert ("bench", "in_front_of", ("pub",)) in got
    assert ("flower tub", "in_front_of", ("pub",)) in got


def test_a_with_list_on_it_by_a_side_keeps_what_stands_on_the_holder():
    ir, _ = compile_text("a desk with two books and a stool in front of it .")
    got = triples(ir)
    assert ("book", "on", ("desk",)) in got and ("stool", "in_front_of", ("desk",)) in got


@pytest.mark.parametrize(
    "text, building, ground",
    [
        ("a small inn with benches and tables on a patio .", "inn", "patio"),
        ("a big hotel with palm trees and deck chairs on the lawn .", "hotel", "lawn"),
    ],
)
def test_a_building_is_not_on_the_flat_ground_its_with_list_stands_on(text, building, ground):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert not any(d == building and s == (ground,) for d, _, s in got)
    assert any(s == (ground,) for _, _, s in got)


def test_a_building_with_a_list_on_a_hill_stands_on_the_hill():
    ir, _ = compile_text("a chapel with a bell and a cross on a green hill .")
    assert ("chapel", "on", ("hill",)) in triples(ir)
