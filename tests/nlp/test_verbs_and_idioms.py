"""English front end: prepositions that are no spatial relation in context, and relations no one
would mean. A gaze or a gesture "at" someone turns to them; "out of" after eating is where one
eats from; "side by side", "arm in arm" are together; "in the shape of" is a shape; people are
not hung on walls. Own sentences of the kinds the external sets show."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, counts, triples


@pytest.mark.parametrize(
    "text, expected",
    [
        ("An old woman is smiling at the baby.", ("woman", "facing", ("baby",))),
        ("A farmer waves at his neighbour.", ("farmer", "facing", ("neighbour",))),
        ("Two puppies stare at a goose.", ("puppy", "facing", ("goose",))),
        ("A toddler points at a pigeon.", ("toddler", "facing", ("pigeon",))),
        ("The students are laughing at the clown.", ("student", "facing", ("clown",))),
    ],
)
def test_a_gaze_or_gesture_at_someone_turns_to_them_as_looking_at_does(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)
    assert not any(r == "at" for _, r, _ in triples(ir))


def test_a_noun_that_is_also_a_gesture_verb_stays_a_noun():
    ir, _ = compile_text("A small boat rides the big waves at the harbour.")
    assert not any(r == "facing" for _, r, _ in triples(ir))


@pytest.mark.parametrize("text", ["A toddler pointing at the camera.", "Three girls waving at the camera."])
def test_a_gesture_at_the_camera_is_at_the_viewer(text):
    ir, sink = compile_text(text)
    assert "camera" not in counts(ir)
    assert "nlp-frame" in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A painter is climbing up a ladder.", ("painter", "on", ("ladder",))),
        ("A squirrel climbs up the oak.", ("squirrel", "on", ("oak",))),
    ],
)
def test_what_one_climbs_up_one_is_on(text, expected):
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    assert "nlp-unknown-relation" not in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("Two sisters are walking arm in arm.", {("sister", "beside", ("sister",))}),
        ("A grandfather and a boy walk hand in hand.", {("boy", "beside", ("grandfather",))}),
        ("Two horses graze side by side.", {("horse", "beside", ("horse",))}),
        ("A bicycle stands side by side with a scooter.", {("bicycle", "beside", ("scooter",))}),
        # an idiom whose phrase with "with" names a relation: that relation
        ("Two wrestlers stand face to face.", {("wrestler", "opposite", ("wrestler",))}),
    ],
)
def test_a_body_part_or_side_twice_around_a_preposition_is_being_close_together(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert not any(n in counts(ir) for n in ("arm", "hand", "side", "face"))
    assert "nlp-arity" not in codes(sink)


def test_three_side_by_side_stand_in_a_row():
    ir, sink = compile_text("Three soldiers stand shoulder to shoulder.")
    assert counts(ir) == {"soldier": 3}
    assert len([r for r in ir.relations if r.relation == "beside"]) == 2
    assert "nlp-arity" not in codes(sink)


def test_an_idiom_of_closeness_that_names_no_one_is_said():
    ir, sink = compile_text("The guide leads a visitor, arm in arm.")
    assert "arm" not in counts(ir)
    assert "nlp-idiom" in codes(sink)


@pytest.mark.parametrize(
    "text, thing, look, expected",
    [
        ("A pillow in the shape of a star lies on the bed.", "pillow", "star", {("pillow", "on", ("bed",))}),
        ("A hedge in the form of a swan.", "hedge", "swan", set()),
        ("A cottage in the style of a chalet.", "cottage", "chalet", set()),
    ],
)
def test_in_the_shape_of_is_how_a_thing_looks_not_a_place(text, thing, look, expected):
    ir, sink = compile_text(text)
    assert thing in counts(ir) and look not in counts(ir)
    assert triples(ir) == expected
    assert "nlp-look" in codes(sink)


def test_a_group_noun_after_in_stays_a_group():
    ir, sink = compile_text("A goose waits in a row of ducks.")
    assert "duck" in counts(ir)
    assert "nlp-look" not in codes(sink)


@pytest.mark.parametrize(
    "text, hung, landmark_relation",
    [
        ("Two girls are admiring a poster on the wall.", "poster", None),
        ("Four pupils stand in front of a blackboard on the wall.", "blackboard", ("pupil", "in_front_of")),
        ("An armchair stands below a mirror on the wall.", "mirror", ("armchair", "under")),
        ("A woman is pointing at a chart on the wall.", "chart", ("woman", "facing")),
        ("The boy is drawing a picture on the wall.", "picture", None),
    ],
)
def test_on_the_wall_after_a_thing_that_hangs_there_hangs_that_thing(text, hung, landmark_relation):
    ir, _ = compile_text(text)
    on_wall = {d for d, r, s in triples(ir) if r == "on" and s and s[0].startswith("wall")}
    assert on_wall == {hung}
    assert ir.room is not None  # the room's wall, not a free-standing one
    if landmark_relation is not None:
        assert (*landmark_relation, (hung,)) in triples(ir)


def test_a_thing_that_hangs_on_the_wall_keeps_it_after_another_such_thing():
    ir, _ = compile_text("A small clock hangs above the mirror on the wall.")
    assert ("clock", "on", ("wall",)) in triples(ir)


def test_people_listed_with_what_hangs_on_the_wall_are_not_hung_there():
    ir, sink = compile_text("Pupils and drawings on the wall.")
    assert ("drawing", "on", ("wall",)) in triples(ir)
    assert not any(d == "pupil" for d, _, _ in triples(ir))
    assert "nlp-implausible" in codes(sink)


@pytest.mark.parametrize(
    "text, standing, hung",
    [
        ("A lecture hall with rows of benches and a screen on the wall.", "bench", "screen"),
        ("A wardrobe and two posters on the wall.", "wardrobe", "poster"),
    ],
)
def test_floor_furniture_listed_with_what_hangs_on_the_wall_stands_on_the_floor(text, standing, hung):
    ir, sink = compile_text(text)
    assert (hung, "on", ("wall",)) in triples(ir)
    assert not any(d == standing for d, _, _ in triples(ir))
    assert any(o.noun == standing for o in ir.objects)
    assert "nlp-implausible" in codes(sink)


@pytest.mark.parametrize("text", ["A shelf and a mirror on the wall.", "A window and a clock on the wall."])
def test_what_may_hang_or_is_set_into_the_wall_is_on_it_with_the_rest(text):
    ir, sink = compile_text(text)
    assert sum(1 for _, rel, sups in triples(ir) if rel == "on" and sups == ("wall",)) == 2
    assert "nlp-implausible" not in codes(sink)


@pytest.mark.parametrize("text", ["Three girls are sitting on the wall.", "A man is reading a newspaper on the wall."])
def test_people_on_a_wall_with_nothing_hung_sit_on_a_free_standing_wall(text):
    ir, sink = compile_text(text)
    (rel,) = [r for r in ir.relations if r.relation == "on"]
    assert rel.supporters[0] != "wall" and rel.supporters[0].startswith("wall")
    assert "nlp-implausible" not in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("Three children are eating out of paper bowls.", ("paper bowl", "beside", ("child",))),
        ("A calf is drinking from a bucket.", ("bucket", "beside", ("calf",))),
        ("An old man eats rice out of a pot.", ("pot", "beside", ("man",))),
        # at a table, what one eats from stands on it
        ("Four girls sit at a long table and eat out of plates.", ("plate", "on", ("table",))),
    ],
)
def test_out_of_after_eating_or_drinking_is_what_one_eats_from_and_goes_with_the_eater(text, expected):
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    assert not any(r in ("outside", "far_from") for _, r, _ in triples(ir))
    assert "nlp-source" in codes(sink) and "nlp-unknown-relation" not in codes(sink)


def test_out_of_after_other_verbs_is_still_outside():
    ir, sink = compile_text("A puppy is climbing out of a basket.")
    assert ("puppy", "outside", ("basket",)) in triples(ir)
    assert "nlp-source" not in codes(sink)


def test_a_pronoun_that_only_eats_from_something_is_still_its_antecedent():
    ir, _ = compile_text("A fisherman sits on the pier. He drinks out of a flask.")
    assert ("flask", "beside", ("fisherman",)) in triples(ir)


@pytest.mark.parametrize(
    "text, expected, looker",
    [
        ("An old man watches, looking at a kitten in a box.", ("kitten", "in", ("box",)), "man"),
        ("A girl is staring at a parrot on the branch.", ("parrot", "on", ("branch",)), "girl"),
        ("The armchair faces a television on the dresser.", ("television", "on", ("dresser",)), "armchair"),
    ],
)
def test_a_support_phrase_after_what_one_looks_at_places_that_not_the_one_who_looks(text, expected, looker):
    ir, _ = compile_text(text)
    assert expected in triples(ir)
    assert not any(d == looker and r in ("on", "in") for d, r, _ in triples(ir))


def test_a_support_phrase_after_a_side_landmark_still_places_both():
    ir, _ = compile_text("A toddler stands next to his grandmother on the terrace.")
    assert ("toddler", "on", ("terrace",)) in triples(ir)


def test_what_one_eats_from_keeps_the_place_the_text_gives_it():
    ir, sink = compile_text("Two puppies eat out of a dish on the rug.")
    assert triples(ir) == {("dish", "on", ("rug",))}
    assert counts(ir)["dish"] == 1
    assert "nlp-source" in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A rowing boat is tied to a wooden post.", ("rowing boat", "beside", ("post",))),
        ("A goat chained to a fence.", ("goat", "beside", ("fence",))),
        ("A sign is attached to the fence.", ("sign", "on", ("fence",))),
    ],
)
def test_what_is_tied_to_a_thing_is_by_it_and_what_is_attached_is_on_it(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)


@pytest.mark.parametrize(
    "text, person",
    [
        ("A cyclist riding past an old farmhouse.", "cyclist"),
        ("A jogger running.", "jogger"),
    ],
)
def test_an_ing_word_after_a_person_misread_as_their_noun_leaves_the_person(text, person):
    ir, _ = compile_text(text)
    assert person in {o.noun for o in ir.objects}
