"""English front end: a shop, a bakery, a pharmacy — places WordNet reads as establishments — set
the scene when one is in or at them, but stand in the street as buildings otherwise (a dependent,
an item of a list or of "there is", the landmark of a side relation); grounds and regions (a
street, a park, a garden) stay places whatever their role (docs/architecture.md §6), and room
nouns still set the room (§13). Own sentences."""

from __future__ import annotations

import pytest

from avdt_compiler.nlp import lexicon as lx

from nlp_helpers import codes, compile_text, counts, triples


@pytest.mark.parametrize("noun", ["shop", "store", "bakery", "pharmacy", "supermarket", "boutique", "grocery"])
def test_establishments_are_places_whose_place_reading_is_an_establishment(noun):
    assert lx.is_establishment(noun)


@pytest.mark.parametrize("noun", ["street", "park", "garden", "yard", "field", "forest", "kitchen", "bedroom"])
def test_grounds_regions_and_rooms_are_no_establishments(noun):
    assert not lx.is_establishment(noun)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A bicycle leans against the bakery.", ("bicycle", "against", ("bakery",))),
        ("Two children are waiting behind a pharmacy.", ("child", "behind", ("pharmacy",))),
        ("A red car is parked in front of the little shop.", ("car", "in_front_of", ("shop",))),
        ("There is a wooden bench opposite the bookshop.", ("bench", "opposite", ("bookshop",))),
        ("The boutique is next to a tall church.", ("boutique", "beside", ("church",))),
    ],
)
def test_an_establishment_stood_by_or_related_is_a_building_of_the_scene(text, expected):
    ir, sink = compile_text(text)
    dependent, relation, supporters = expected
    assert (dependent, relation, supporters) in triples(ir)
    assert "nlp-place" not in codes(sink)


@pytest.mark.parametrize(
    "text, noun, n",
    [
        ("There is a grocery on the far side of the road.", "grocery", 1),
        ("Three shops and a fountain stand on the left.", "shop", 3),
        ("A supermarket.", "supermarket", 1),
    ],
)
def test_an_establishment_named_as_an_item_is_an_object(text, noun, n):
    ir, _ = compile_text(text)
    assert counts(ir).get(noun) == n


def test_items_of_a_list_share_its_region():
    ir, _ = compile_text("Two bakeries and a chapel are on the right.")
    assert ("bakery", "on_right", ()) in triples(ir) and ("chapel", "on_right", ()) in triples(ir)


@pytest.mark.parametrize(
    "text, noun",
    [
        ("A baker is working in the bakery.", "bakery"),
        ("Two women are chatting at the pharmacy.", "pharmacy"),
        ("A boy runs into the grocery.", "grocery"),
        ("An old man is inside the supermarket.", "supermarket"),
    ],
)
def test_an_establishment_one_is_in_or_at_sets_the_scene(text, noun):
    ir, sink = compile_text(text)
    assert noun not in counts(ir)
    assert not ir.relations  # no relation to the setting
    assert "nlp-place" in codes(sink) or (ir.room is not None and ir.room.noun == noun)


def test_at_a_building_that_is_no_place_still_stands_by_it():
    ir, _ = compile_text("A taxi waits at the hotel.")
    assert ("taxi", "at", ("hotel",)) in triples(ir)


@pytest.mark.parametrize(
    "text, noun",
    [
        ("A man is standing in front of the park.", "park"),
        ("Two dogs are running behind the garden.", "garden"),
        ("A van is parked next to the street.", "street"),
    ],
)
def test_grounds_and_regions_stay_places_as_landmarks(text, noun):
    ir, sink = compile_text(text)
    assert noun not in counts(ir)
    assert "nlp-place" in codes(sink)


def test_a_room_noun_still_sets_the_room():
    ir, _ = compile_text("A lamp stands next to the sofa in the kitchen.")
    assert ir.room is not None and ir.room.noun == "kitchen"
    assert "kitchen" not in counts(ir)
    assert ("lamp", "beside", ("sofa",)) in triples(ir)


def test_the_doors_and_windows_of_an_establishment_are_its_own():
    ir, _ = compile_text("A pharmacy with a green door and three windows.")
    assert counts(ir) == {"pharmacy": 1}
    assert ir.room is None


@pytest.mark.parametrize("noun", ["bookshop", "shop"])
def test_the_door_of_an_establishment_makes_no_room_and_names_its_owner(noun):
    ir, sink = compile_text(f"A cat is sleeping in front of the door of the {noun}.")
    assert ir.room is None  # the building's door, not a room's
    assert ("cat", "in_front_of", ("door",)) in triples(ir)
    assert "nlp-of" in codes(sink)  # the building is said, not silently gone
