"""English front end: "on the left / on the right" and the other side phrases in the fragments
people write (docs/architecture.md §6, §15): a side word the parser hung on a later noun, fronted
phrases before a parenthesis, a companion's side read against its holder, "along the left side
of X", and a region after a coordinated list."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, triples


def _regions(got) -> set[tuple[str, str]]:
    return {(dep, rel) for dep, rel, sups in got if not sups}


@pytest.mark.parametrize(
    "text, want",
    [
        # an article after the side word: "left" read as a participle modifying "bench"
        ("on the left a wooden bench and a lamp.", {("bench", "on_left", ()), ("lamp", "on_left", ())}),
        # a conjunction after it: "left" coordinated with "short"
        ("Tall lamps on the left and short lamps on the right.", {("lamp", "on_left", ()), ("lamp", "on_right", ())}),
        ("On the left two narrow cabinets.", {("cabinet", "on_left", ())}),  # a number after it
        ("On the left, three stools.", {("stool", "on_left", ())}),  # a comma
    ],
)
def test_a_side_word_before_no_noun_of_its_own_ends_the_region(text, want):
    ir, sink = compile_text(text)
    assert triples(ir) == want, (triples(ir), [d.message for d in sink.items])
    assert "nlp-no-supporter" not in codes(sink)


@pytest.mark.parametrize(
    "text, want",
    [
        ("A clock hangs on the left wall.", {("clock", "on", ("wall_left",))}),
        ("A rug lies on the left side of the bed.", {("rug", "left_of", ("bed",))}),
    ],
)
def test_a_side_word_of_a_noun_stays_that_nouns(text, want):
    assert triples(compile_text(text)[0]) == want


def test_two_sides_of_one_noun_name_no_region():
    # "on the left and right walls": walls, not the scene's left
    got = triples(compile_text("Shelves on the left and right walls.")[0])
    assert not _regions(got), got


@pytest.mark.parametrize(
    "text, want",
    [
        # a fronted region, a parenthetical phrase, then what they place
        (
            "On the right (beside the window) a tall plant.",
            {("plant", "on_right", ()), ("plant", "beside", ("window",))},
        ),
        ("On the shelf, a clock and a radio.", {("clock", "on", ("shelf",)), ("radio", "on", ("shelf",))}),
        # the "and" still joins the second landmark, the comma then opens what they place
        (
            "Behind the sofa and the armchair, a floor lamp.",
            {("floor lamp", "behind", ("sofa",)), ("floor lamp", "behind", ("armchair",))},
        ),
    ],
)
def test_fronted_phrases_place_the_noun_phrase_after_them(text, want):
    ir, sink = compile_text(text)
    assert want <= triples(ir), (triples(ir), [d.message for d in sink.items])
    assert "nlp-no-dependent" not in codes(sink)


def test_a_companions_bare_side_is_a_side_of_its_holder():
    got = triples(compile_text("A truck with crates on the left and barrels on the right.")[0])
    assert {("crate", "left_of", ("truck",)), ("barrel", "right_of", ("truck",))} <= got, got
    assert not _regions(got), got


def test_a_companion_on_its_holder_keeps_it_without_a_contradicting_region():
    ir, sink = compile_text("A shelf with a radio on the left.")
    assert triples(ir) == {("radio", "on", ("shelf",))}
    assert "nlp-side-of-holder" in codes(sink)


@pytest.mark.parametrize(
    "text, want",
    [
        ("A road with trees on the left.", {("tree", "on_left", ())}),  # the holder, a place, is gone
        # a side said with the scene's other axis is a cell of the scene
        ("A sofa with a table on the left in the background.", {("table", "on_left", ())}),
    ],
)
def test_a_companions_side_of_the_scene_stays_a_region(text, want):
    got = triples(compile_text(text)[0])
    assert want <= got, got
    assert not any(rel in ("left_of", "right_of") for _, rel, _ in got), got


@pytest.mark.parametrize(
    "text, want",
    [
        ("Scooters along the right side of the bus.", {("scooter", "right_of", ("bus",))}),
        ("Scooters by the left side of the bus.", {("scooter", "left_of", ("bus",))}),
        ("A crate near the left of the van.", {("crate", "left_of", ("van",))}),
        # the room's side is the scene's
        ("A wardrobe along the right side of the room.", {("wardrobe", "on_right", ())}),
        ("A wardrobe on the right side of the room.", {("wardrobe", "on_right", ())}),
    ],
)
def test_the_side_of_a_landmark_after_a_phrase_of_any_side(text, want):
    assert triples(compile_text(text)[0]) == want


def test_the_side_of_a_place_that_goes_is_the_scenes():
    ir, sink = compile_text("Two cars are parked along the left side of the road.")
    assert triples(ir) == {("car", "on_left", ())}
    assert "nlp-place" in codes(sink)


def test_a_region_after_a_list_with_a_companion_places_the_list():
    got = triples(compile_text("A shed and a wooden fence with a bench in the background.")[0])
    assert {("shed", "in_background", ()), ("fence", "in_background", ())} <= got, got
    # the companion goes with its holder; beside it, on the ground the region is on
    assert {("bench", "beside", ("fence",)), ("bench", "in_background", ())} <= got, got


def test_a_companion_on_a_listed_holder_is_where_its_holder_is():
    got = triples(compile_text("A bed and a sofa with pillows in the foreground.")[0])
    assert {("bed", "in_foreground", ()), ("sofa", "in_foreground", ()), ("pillow", "on", ("sofa",))} <= got, got
    assert ("pillow", "in_foreground", ()) not in got


def test_a_single_holders_companion_keeps_its_region():
    got = triples(compile_text("A hut with a well in the background.")[0])
    assert got == {("well", "in_background", ())}
