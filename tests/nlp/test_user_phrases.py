"""English front end on phrases a user tried: colour-like and metal words, parts of a thing,
"set for", companions around a place, and nouns the catalog must not read as another thing.
Own sentences; each asserts a mechanism that failed before."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text


def attrs_of(ir, noun):
    obj = next(o for o in ir.objects if o.noun == noun)
    return obj.attributes


@pytest.mark.parametrize(
    "text, noun, words",
    [
        ("A colorful kite lies on the bed.", "kite", "colorful"),
        ("There is a multi-coloured blanket on the sofa.", "blanket", "multi-coloured"),
        ("A brightly coloured umbrella stands by the door.", "umbrella", "brightly coloured"),
        ("On the shelf sits a many-colored jar.", "jar", "many-colored"),
    ],
)
def test_a_colour_word_that_names_no_one_colour_is_warned_about_by_name(text, noun, words):
    ir, sink = compile_text(text)
    assert attrs_of(ir, noun).color is None
    said = [d for d in sink.items if d.code == "nlp-colour"]
    assert len(said) == 1 and f"'{words}'" in said[0].message
    assert text[said[0].span.start : said[0].span.end] == words


@pytest.mark.parametrize(
    "text, noun, key, value",
    [
        ("A bronze bust stands on the pedestal.", "bust", "material", "bronze"),
        ("A copper kettle is on the stove.", "kettle", "material", "copper"),
        ("The fork next to the plate is silver.", "fork", "material", "silver"),
        ("The lamp is brass.", "lamp", "material", "brass"),
        ("A golden frame hangs above the desk.", "frame", "color", "golden"),
        ("A reddish cushion is on the armchair.", "cushion", "color", "red"),
        ("A bluish bottle stands beside a greyish jug.", "jug", "color", "grey"),
    ],
)
def test_metal_words_give_the_material_and_ish_colours_the_colour(text, noun, key, value):
    ir, sink = compile_text(text)
    assert getattr(attrs_of(ir, noun), key) == value
    assert not {"brass", "silver", "copper", "bronze"} & {o.noun for o in ir.objects}
    assert "nlp-colour" not in codes(sink)


def test_a_metal_word_after_is_is_no_second_object_but_a_plain_noun_is():
    ir, _ = compile_text("The bucket is copper. The woman is a gardener.")
    assert attrs_of(ir, "bucket").material == "copper"
    assert {o.noun for o in ir.objects} >= {"bucket", "woman", "gardener"}
    assert "copper" not in {o.noun for o in ir.objects}


@pytest.mark.parametrize(
    "text, thing, whom",
    [
        ("A kitchen table set for six guests stands by the wall.", "kitchen table", "guest"),
        ("The long table is laid for eight people.", "table", "people"),
        ("A round table for four people is in the corner.", "table", "people"),
        ("There is a sofa bed made up for two children.", "sofa bed", "child"),
    ],
)
def test_whom_a_thing_is_set_for_is_no_object(text, thing, whom):
    ir, sink = compile_text(text)
    nouns = {o.noun for o in ir.objects}
    assert thing in nouns and whom not in nouns and "person" not in nouns
    assert any(d.code == "nlp-purpose" and f"'{whom}'" in d.message for d in sink.items)


def test_for_after_a_verb_of_waiting_keeps_its_noun():
    ir, _ = compile_text("Two girls are waiting for a taxi next to the fence.")
    assert "taxi" in {o.noun for o in ir.objects}


@pytest.mark.parametrize(
    "text, held",
    [
        ("A small harbour with sailing boats around it.", "sailing boat"),
        ("An old port with two ships in front of it.", "ship"),
    ],
)
def test_it_after_with_is_the_place_before_with_when_nothing_else_is_there(text, held):
    # the place sets the scene (its note says so); "it" is that place, so the relation goes with
    # it, as "boats near the harbour" does, and no pronoun is left unexplained
    ir, sink = compile_text(text)
    assert held in {o.noun for o in ir.objects}
    assert "nlp-place" in codes(sink) and "nlp-pronoun" not in codes(sink)
    assert not [r for r in ir.relations if r.dependent.startswith(held.replace(" ", "_"))]


@pytest.mark.parametrize(
    "text, held, relation, places",
    [
        ("A lake with geese around it.", "goose", "around", {"lake"}),
        ("A church on a hill with pine trees behind it.", "pine tree", "behind", {"church", "hill"}),
    ],
)
def test_it_after_with_is_the_thing_before_with(text, held, relation, places):
    ir, sink = compile_text(text)
    by_id = {o.id: o.noun for o in ir.objects}
    found = {(by_id[r.dependent], r.relation, by_id.get(r.supporters[0])) for r in ir.relations}
    assert any(d == held and rel == relation and s in places for d, rel, s in found), found
    assert "nlp-pronoun" not in codes(sink)


@pytest.mark.parametrize(
    "text",
    [
        "A bookshelf with five shelves stands against the wall.",
        "Next to the bed is a narrow bookcase with four shelves.",
    ],
)
def test_shelves_a_bookcase_is_built_with_are_its_parts(text):
    ir, sink = compile_text(text)
    assert "shelf" not in {o.noun for o in ir.objects}
    assert "nlp-part" in codes(sink)


def test_things_on_the_shelves_of_a_bookcase_are_on_the_bookcase():
    ir, _ = compile_text("Some old records lie on the shelves of the bookcase.")
    by_id = {o.id: o.noun for o in ir.objects}
    assert "shelf" not in by_id.values()
    assert any(by_id[r.dependent] == "record" and by_id[r.supporters[0]] == "bookcase" for r in ir.relations)


def test_a_shelf_of_its_own_and_books_a_bookcase_shows_stay_objects():
    ir, _ = compile_text("A shelf hangs above the desk. A bookcase with books stands by the door.")
    nouns = {o.noun for o in ir.objects}
    assert {"shelf", "book", "bookcase"} <= nouns


def walls_of(ir, noun):
    by_id = {o.id: o for o in ir.objects}
    return {
        (r.relation, r.supporters[0]): by_id[r.dependent].count
        for r in ir.relations
        if by_id[r.dependent].noun == noun and r.supporters
    }


@pytest.mark.parametrize(
    "text, noun, relation",
    [
        ("A narrow hallway with doors on both sides.", "door", "on"),
        ("A long corridor with windows on either side.", "window", "on"),
        ("The corridor has posters on both sides.", "poster", "on"),
    ],
)
def test_things_on_both_sides_of_a_corridor_are_on_its_two_long_walls(text, noun, relation):
    ir, sink = compile_text(text)
    assert ir.room is not None
    walls = walls_of(ir, noun)
    assert set(walls) == {(relation, "wall_back"), (relation, "wall_front")}, walls
    assert "nlp-part" not in codes(sink)


def test_two_on_both_sides_of_a_room_are_one_on_each_and_more_are_on_each():
    ir, _ = compile_text("A hallway with two doors on each side.")
    assert walls_of(ir, "door") == {("on", "wall_back"): 1, ("on", "wall_front"): 1}
    ir, _ = compile_text("A hallway with three windows on both sides.")
    assert walls_of(ir, "window") == {("on", "wall_back"): 3, ("on", "wall_front"): 3}


def test_a_square_rooms_sides_are_the_viewers_left_and_right_walls():
    ir, _ = compile_text("A bedroom with lamps on both sides.")
    assert {w for _, w in walls_of(ir, "lamp")} == {"wall_left", "wall_right"}


@pytest.mark.parametrize(
    "text, noun, relation",
    [
        ("Posters hang on both sides of the hallway.", "poster", "on"),
        ("In the corridor, plants stand on either side.", "plant", "beside"),
    ],
)
def test_both_sides_of_a_room_named_after_of_or_before_are_its_walls(text, noun, relation):
    ir, sink = compile_text(text)
    assert {w for _, w in walls_of(ir, noun)} == {"wall_back", "wall_front"}
    assert {rel for rel, _ in walls_of(ir, noun)} == {relation}
    assert "nlp-part" not in codes(sink)


def test_sides_in_a_room_sentence_with_a_thing_to_have_them_are_not_the_walls():
    ir, _ = compile_text("In the bedroom, a bed stands with a nightstand on each side.")
    assert "bed" in {o.noun for o in ir.objects}
    assert not any(r.supporters and r.supporters[0].startswith("wall") for r in ir.relations)


def test_a_noun_about_colour_is_no_colour_word_to_warn_about():
    ir, sink = compile_text("A watercolour painting hangs above a colour television.")
    assert "nlp-colour" not in codes(sink)
    assert len(ir.objects) == 2


@pytest.mark.parametrize(
    "text, noun, colour",
    [
        ("A dark green bottle stands on the shelf.", "bottle", "dark green"),
        ("There is a light-blue towel on the chair.", "towel", "light blue"),
        ("The carpet is pale yellow.", "carpet", "pale yellow"),
    ],
)
def test_a_shade_before_a_colour_is_part_of_the_colour(text, noun, colour):
    ir, _ = compile_text(text)
    assert attrs_of(ir, noun).color == colour


def test_a_colour_said_without_its_shade_is_the_same_thing_but_an_indefinite_one_is_another():
    ir, _ = compile_text("A dark blue cup stands on the table. The blue cup is full of tea.")
    assert [o.attributes.color for o in ir.objects if o.noun == "cup"] == ["dark blue"]
    ir, _ = compile_text("A dark blue cup and a blue cup. The blue cup is on the table.")
    cups = {o.id: o.attributes.color for o in ir.objects if o.noun == "cup"}
    assert sorted(cups.values()) == ["blue", "dark blue"]
    on_table = [r.dependent for r in ir.relations if r.supporters == ["table"]]
    assert [cups[d] for d in on_table] == ["blue"]
