"""English front end: which noun a relation phrase belongs to when the nearest noun before it is
the wrong one — a verb's object or argument, what a picture shows, a worn thing — and a second
supporter after "and" that is a room part. Own sentences (issue 13); each failed before."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, counts, triples


@pytest.mark.parametrize(
    "text, expected, not_expected",
    [
        (
            "Two porters are waiting for guests beside the hotel van.",
            ("porter", "beside", ("hotel van",)),
            ("guest", "beside", ("hotel van",)),
        ),
        (
            "A grandmother is knitting for her grandson next to the fireplace.",
            ("grandmother", "beside", ("fireplace",)),
            ("grandson", "beside", ("fireplace",)),
        ),
        (
            "A student is reading a novel on the bench.",
            ("student", "on", ("bench",)),
            ("novel", "on", ("bench",)),
        ),
    ],
)
def test_a_phrase_after_a_verbs_object_or_argument_is_the_subjects(text, expected, not_expected):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert expected in got
    assert not_expected not in got


@pytest.mark.parametrize(
    "text, expected",
    [
        # what a verb puts, holds or shows is what the phrase places
        ("A waiter puts a glass on the counter.", ("glass", "on", ("counter",))),
        # a person or an animal after the verb is where the phrase says
        ("A child is watching a squirrel on the fence.", ("squirrel", "on", ("fence",))),
        # a thing in what is smaller than the subject is the thing's
        ("A man is eating noodles in a bowl.", ("noodle", "in", ("bowl",))),
        # what is in the air is the thing, not the person doing something with it
        ("A boy is flying a red kite above the roofs.", ("kite", "above", ("roof",))),
    ],
)
def test_a_phrase_after_a_verbs_object_stays_with_the_object_when_it_places_it(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)


def test_a_garment_of_the_object_stays_the_objects():
    ir, _ = compile_text("An old man is talking to a woman in a yellow raincoat.")
    woman = next(o for o in ir.objects if o.noun == "woman")
    assert woman.attributes.color == "yellow"
    assert not any(o.noun == "man" and o.attributes.color for o in ir.objects)


@pytest.mark.parametrize(
    "text, expected, framing",
    [
        ("The photo shows three cats under a table.", ("cat", "under", ("table",)), "photo"),
        ("The image depicts a lamp beside an armchair.", ("lamp", "beside", ("armchair",)), "image"),
        (
            "The painting shows a rowing boat in front of a lighthouse.",
            ("rowing boat", "in_front_of", ("lighthouse",)),
            "painting",
        ),
    ],
)
def test_a_framing_subject_of_a_showing_verb_frames_what_it_shows(text, expected, framing):
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    assert framing not in counts(ir)
    assert "nlp-frame" in codes(sink)


def test_what_a_framing_subject_shows_never_hands_its_relation_to_the_frame():
    ir, _ = compile_text("The painting shows a sunset behind a hill.")
    assert not any(d == "painting" for d, _, _ in triples(ir))
    assert "hill" in counts(ir)


def test_a_poster_that_shows_something_is_an_object_and_what_it_shows_is_depicted():
    ir, sink = compile_text("A poster shows a horse in front of a barn.")
    assert counts(ir) == {"poster": 1}
    assert not triples(ir)
    assert "nlp-depicted" in codes(sink)


def test_a_photo_with_a_relation_of_its_own_is_a_thing_of_the_scene():
    ir, sink = compile_text("The photo on the shelf shows a dog on a sofa.")
    assert ("photo", "on", ("shelf",)) in triples(ir)
    assert "dog" not in counts(ir)
    assert "nlp-depicted" in codes(sink)


def test_the_object_of_a_participle_is_not_what_the_phrase_before_places():
    ir, sink = compile_text("another one in the back row staring out of the door .")
    assert not any(s == ("row",) or s == ("back row",) for d, _, s in triples(ir) if d == "door")
    assert "door" in counts(ir)  # it stays in the scene, unrelated
    assert "nlp-no-dependent" in codes(sink)  # the relation that lost its noun is said, not dropped


@pytest.mark.parametrize(
    "text, wearer, relation, supporter, garment",
    [
        ("A girl wearing a yellow vest and runners is sitting on a stool.", "girl", "on", "stool", "runner"),
        ("A boy in a striped sweater and trainers is leaning against a tree.", "boy", "against", "tree", "trainer"),
        ("Two women wearing jackets and trainers are standing by a van.", "woman", "beside", "van", "trainer"),
    ],
)
def test_runners_and_trainers_in_a_list_of_clothes_are_worn(text, wearer, relation, supporter, garment):
    ir, _ = compile_text(text)
    assert (wearer, relation, (supporter,)) in triples(ir)
    assert garment not in counts(ir)


def test_runners_a_plural_verb_makes_company_of_a_single_wearer_are_people():
    ir, _ = compile_text("A woman wearing a dress and two runners are standing next to a bench.")
    assert counts(ir).get("runner") == 2


def test_worn_things_hand_their_relation_to_the_wearer():
    ir, _ = compile_text("A man in blue jeans with a brown belt is standing between a desk and a shelf.")
    assert ("man", "between", ("desk", "shelf")) in triples(ir)
    assert not any(d in ("jeans", "belt") for d, _, _ in triples(ir))


def test_a_second_supporter_after_and_that_is_a_wall_is_kept():
    ir, sink = compile_text("A girl is standing in front of a red garden wall and a white wall.")
    got = triples(ir)
    assert ("girl", "in_front_of", ("garden wall",)) in got
    assert ("girl", "in_front_of", ("wall",)) in got


def test_a_wall_named_only_as_a_thing_is_left_out_with_a_warning():
    ir, sink = compile_text("A bed and a wall.")
    assert counts(ir) == {"bed": 1}
    assert "nlp-part" in codes(sink)


def test_two_supporters_after_in_front_of_both_relate():
    ir, _ = compile_text("A dog is lying in front of a green armchair and a red sofa.")
    got = triples(ir)
    assert ("dog", "in_front_of", ("armchair",)) in got
    assert ("dog", "in_front_of", ("sofa",)) in got


@pytest.mark.parametrize(
    "text",
    [
        "A boy carrying a satchel is standing next to a lamppost.",
        "A boy who is carrying a satchel stands next to a lamppost.",
        "A boy is carrying a satchel next to a lamppost.",
    ],
)
def test_a_person_who_holds_something_keeps_the_relation_and_the_object(text):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert ("boy", "beside", ("lamppost",)) in got
    assert counts(ir).get("boy") == 1 and counts(ir).get("satchel") == 1
    assert ("satchel", "beside", ("lamppost",)) not in got


def test_a_holder_whose_thing_is_in_the_air_stays_in_the_scene():
    ir, _ = compile_text("A girl holds a balloon above the hedge.")
    assert ("balloon", "above", ("hedge",)) in triples(ir)
    assert counts(ir).get("girl") == 1


def test_what_people_have_on_their_own_things_stays_the_things_and_the_people_stay():
    ir, _ = compile_text("Three boys have a map on their table.")
    assert ("map", "on", ("table",)) in triples(ir)
    assert counts(ir).get("boy") == 3


@pytest.mark.parametrize(
    "text, n",
    [
        ("A woman who is wearing a cardigan and sandals is sitting at the piano.", 1),
        ("Two girls who are wearing skirts and trainers are sitting at the piano.", 2),
    ],
)
def test_a_relative_clause_of_clothes_hands_the_relation_after_them_to_the_wearer(text, n):
    ir, _ = compile_text(text)
    person = "woman" if "woman" in text else "girl"
    assert (person, "at", ("piano",)) in triples(ir)
    assert counts(ir) == {person: n, "piano": 1}


def test_clothes_before_the_predicate_hand_it_to_the_person_when_the_outfit_reading_broke():
    # "in blue a sweater": a slip of the pen breaks the outfit; the shorts still do not stand there
    ir, _ = compile_text(
        "a boy in blue a sweater and grey shorts with a brown belt is standing between a bench and a tree in the garden ."
    )
    got = triples(ir)
    assert ("boy", "between", ("bench", "tree")) in got
    assert "short" not in counts(ir) and "shorts" not in counts(ir)


def test_a_garment_after_a_finished_clause_is_a_thing_of_its_own():
    ir, _ = compile_text("A girl sits on the bed and a scarf lies on the chair.")
    assert ("scarf", "on", ("chair",)) in triples(ir)
    assert ("girl", "on", ("bed",)) in triples(ir)


@pytest.mark.parametrize(
    "text, subject, objects, supporter",
    [
        ("An old man is feeding the pigeons, and is sitting on a bench.", "man", {"pigeon"}, "bench"),
        ("A boy is reading a book, and is sitting on a chair.", "boy", {"book"}, "chair"),
        (
            "Three cooks are chopping onions with two knives, two are standing behind the counter.",
            "cook",
            {"onion", "knife"},
            "counter",
        ),
    ],
)
def test_a_clause_with_no_subject_after_a_verb_with_objects_is_about_the_subject(text, subject, objects, supporter):
    # the clause before names a subject and what its verb does to; the next clause's relation is
    # the subject's ("… and is sitting on a bench"), the pigeons and the book stay where they are
    got = triples(compile_text(text)[0])
    assert any(d == subject and supporter in s for d, _, s in got), got
    assert not any(d in objects and supporter in s for d, _, s in got), got
