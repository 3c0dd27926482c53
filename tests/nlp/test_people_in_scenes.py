"""English front end on descriptions of people and what is around them, in the style of image
captions: "another one" after a landmark, writing in a notebook, chains of phrases after a seat,
a photo being taken, a lone participle, "full of" after a landmark, a body part of someone else,
glasses one wears. Own sentences; each mechanism tested failed before, and the guards beside
them (a lamp on the desk behind the laptop, writing in a car, glasses on a shelf) say what stays."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, triples


@pytest.mark.parametrize(
    "text, one, where",
    [
        (
            "two old men sitting on wooden chairs in front of a shop , another one is standing at the door .",
            "man",
            ("at", ("door",)),
        ),
        (
            "three girls sitting on a bench in front of the school , another one is leaning against the fence .",
            "girl",
            ("against", ("fence",)),
        ),
    ],
)
def test_another_one_after_a_placed_landmark_is_of_the_people(text, one, where):
    ir, _ = compile_text(text)
    rel, sups = where
    assert (one, rel, sups) in triples(ir)
    assert not any(r == rel and s == sups and d != one for d, r, s in triples(ir))


@pytest.mark.parametrize(
    "text, writer, book",
    [
        ("a pupil is sitting at a desk , drawing in his sketchbook .", "pupil", "sketchbook"),
        ("an old man writing in a notebook .", "man", "notebook"),
    ],
)
def test_what_one_writes_in_is_no_place_one_is_in(text, writer, book):
    ir, sink = compile_text(text)
    assert not any(d == writer and r == "in" for d, r, _ in triples(ir))
    assert any(book in (d, *s) for d, _, s in triples(ir))  # on the desk, or with the writer
    assert "nlp-source" in codes(sink)


def test_writing_in_a_car_is_still_in_it():
    ir, _ = compile_text("a woman is writing in her car .")
    assert ("woman", "in", ("car",)) in triples(ir)


@pytest.mark.parametrize(
    "text, placed",
    [
        # what has no top that things stand on holds only its own dependent
        ("an old man sitting on a donkey in front of a small church .", ("donkey", "in_front_of", ("church",))),
        ("a boy standing on a ladder next to a tree .", ("ladder", "beside", ("tree",))),
        ("kids sitting in a car in front of a house .", ("car", "in_front_of", ("house",))),
        # "between" after the holder places the holder too
        ("two girls lying in a hammock between two trees .", ("hammock", "between", ("tree", "tree"))),
        # a building the catalog knows through its kind is still a building
        ("four women sitting on stools in front of a bakery .", ("stool", "in_front_of", ("bakery",))),
        # what one sits at stands under what is above
        ("a family sitting at a picnic table under an old oak .", ("picnic table", "under", ("oak",))),
        ("a boy sitting at the desk under the window .", ("desk", "under", ("window",))),
    ],
)
def test_a_phrase_after_a_seat_or_a_table_places_it(text, placed):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert placed in got
    dependent = next(d for d, r, s in got if r in ("on", "in", "at") and s == (placed[0],))
    assert (dependent, placed[1], placed[2]) not in got


@pytest.mark.parametrize(
    "text, kept",
    [
        ("a cat on the desk behind the laptop .", ("cat", "behind", ("laptop",))),
        ("a man standing at the door under the lamp .", ("man", "under", ("lamp",))),
        # a suitcase is in a car too
        ("a dog lying in the car next to a suitcase .", ("dog", "beside", ("suitcase",))),
    ],
)
def test_a_phrase_after_a_top_that_holds_it_too_or_a_door_stays_the_dependents(text, kept):
    ir, _ = compile_text(text)
    assert kept in triples(ir)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("two kids sitting in the back of a van .", ("kid", "in", ("van",))),
        ("a teacher standing in the back of the classroom .", ("teacher", "in_background", ())),
    ],
)
def test_in_the_back_of_a_thing_is_in_it_of_the_room_its_region(text, expected):
    ir, _ = compile_text(text)
    assert triples(ir) == {expected}


@pytest.mark.parametrize(
    "text, expected",
    [
        ("a pick-up truck is parked next to a barn .", ("truck", "beside", ("barn",))),
        ("two kids sitting on a pick-up truck .", ("kid", "on", ("truck",))),
    ],
)
def test_a_particle_glued_by_a_hyphen_stays_in_its_noun(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == {expected}
    assert "pick" not in {o.noun for o in ir.objects}
    assert "nlp-unknown-relation" not in codes(sink)


@pytest.mark.parametrize(
    "text, there, photo",
    [
        ("a girl is taking a picture of her little brother in a red cap .", {"girl", "brother"}, "picture"),
        ("an old man snaps a photo of the fountain .", {"man", "fountain"}, "photo"),
    ],
)
def test_a_photo_someone_takes_is_no_object_what_it_is_of_is_there(text, there, photo):
    ir, sink = compile_text(text)
    nouns = {o.noun for o in ir.objects}
    assert there <= nouns and photo not in nouns
    assert not any(r == "in" for _, r, _ in triples(ir))  # the cap is worn, by no photo
    assert "nlp-unknown-relation" not in codes(sink)


def test_a_photo_hanging_on_the_wall_stays_a_thing():
    ir, _ = compile_text("a photo of a girl hangs on the wall above the sofa .")
    assert "photo" in {o.noun for o in ir.objects}


@pytest.mark.parametrize(
    "text, verb",
    [
        ("two girls sitting on the floor , knitting .", "knitting"),
        ("an old woman sitting on a low chair in front of her hut , knitting .", "knitting"),
        ("two women sitting on the steps , still sewing .", "sewing"),
    ],
)
def test_a_lone_ing_word_after_a_comma_is_what_they_do(text, verb):
    ir, _ = compile_text(text)
    assert verb not in {o.noun for o in ir.objects}
    assert not any(verb in (d, *s) for d, _, s in triples(ir))


def test_a_lone_thing_in_ing_after_a_comma_stays_a_thing():
    ir, _ = compile_text("a woman on a bench , a painting .")
    assert "painting" in {o.noun for o in ir.objects}


@pytest.mark.parametrize(
    "text, expected",
    [
        ("a man standing in front of a cart full of melons .", ("melon", "on", ("cart",))),
        ("a girl waiting next to a basket filled with apples .", ("apple", "in", ("basket",))),
    ],
)
def test_what_a_landmark_is_full_of_is_its_own_not_the_subjects(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)
    person = text.split()[1]
    assert not any(d == expected[0] and s == (person,) for d, _, s in triples(ir))


def test_what_lies_on_a_persons_lap_is_hers_not_her_seats_companion():
    ir, _ = compile_text("an old woman sitting on a bench with a kitten on her lap .")
    assert ("kitten", "beside", ("woman",)) in triples(ir)
    assert ("kitten", "beside", ("bench",)) not in triples(ir)


def test_where_one_carries_a_thing_to_is_not_held():
    ir, _ = compile_text("a young waiter is carrying two cups to a table .")
    got = triples(ir)
    assert ("cup", "beside", ("waiter",)) in got
    assert not any(d == "table" for d, _, _ in got)


def test_at_the_back_after_what_a_person_carries_places_the_person():
    ir, _ = compile_text("an old man carrying a sack at the back .")
    assert triples(ir) == {("man", "in_background", ()), ("sack", "beside", ("man",))}


@pytest.mark.parametrize(
    "text, expected",
    [
        ("three old men sitting at a table playing dominoes .", ("man", "at", ("table",))),
        ("two girls sitting on a sofa watching television .", ("girl", "on", ("sofa",))),
    ],
)
def test_an_ing_word_after_a_landmark_is_what_the_people_do(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)
    assert expected[2][0] in {o.noun for o in ir.objects}


def test_a_place_before_an_ing_compound_stays_its_modifier():
    ir, _ = compile_text("a woman standing next to a kitchen washing machine .")
    assert any(r == "beside" and "washing machine" in s[0] for _, r, s in triples(ir))


@pytest.mark.parametrize(
    "text, expected",
    [
        ("a fisherman sitting on a crate , his dog lying at his feet .", ("dog", "at", ("fisherman",))),
        ("a grandmother in an armchair , a kitten sleeping on her lap .", ("kitten", "on", ("grandmother",))),
    ],
)
def test_a_thing_at_a_part_of_someone_elses_body_is_at_that_person(text, expected):
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    assert "nlp-body-owner" in codes(sink)


def test_a_person_on_a_part_of_their_own_body_has_no_relation_to_anyone():
    ir, _ = compile_text("a young man lying on his back on the grass .")
    assert not any(s == ("man",) for _, _, s in triples(ir))


@pytest.mark.parametrize(
    "text, placed",
    [
        (
            "a crowd of pilgrims standing around a priest in front of the chapel .",
            ("priest", "in_front_of", ("chapel",)),
        ),
        ("kids sitting around a campfire behind the tent .", ("campfire", "behind", ("tent",))),
    ],
)
def test_a_side_phrase_after_around_places_what_they_are_around(text, placed):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert placed in got
    assert not any(r == placed[1] and s == placed[2] and d != placed[0] for d, r, s in got)


@pytest.mark.parametrize(
    "text",
    [
        "an old man wearing glasses sitting at a desk .",
        "a woman with glasses standing next to the door .",
        "a young teacher in glasses standing in front of the blackboard .",
    ],
)
def test_glasses_a_person_wears_are_no_drinking_glasses(text):
    ir, sink = compile_text(text)
    assert "glass" not in {o.noun for o in ir.objects}
    assert "nlp-worn" in codes(sink)


@pytest.mark.parametrize("text", ["glasses on the shelf .", "a waiter with glasses on a tray ."])
def test_glasses_that_stand_somewhere_are_glasses(text):
    ir, _ = compile_text(text)
    assert "glass" in {o.noun for o in ir.objects}
