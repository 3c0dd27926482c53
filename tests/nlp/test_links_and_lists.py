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
        ("an eighteen-story hotel stands by the river.", "hotel"),
        ("a two-storey house stands by the river.", "house"),
    ],
)
def test_a_number_and_a_measure_noun_after_a_describe_one_thing(text, noun):
    ir, _ = compile_text(text)
    assert counts(ir).get(noun) == 1


def test_a_number_before_a_plural_compound_still_counts():
    ir, _ = compile_text("a hundred garden chairs stand on the lawn.")
    assert counts(ir).get("garden chair") == 100


# ── two walls (two things) named side by side are two ────────────────────────────────────────
def test_two_walls_named_apart_are_two_walls_the_dependent_is_in_front_of_both():
    ir, _ = compile_text("a girl is sitting in front of a wooden wall and a green wall.")
    walls = [o for o in ir.objects if o.noun == "wall"]
    assert len(walls) == 2 and {o.id for o in walls} == {"wall_1", "wall_2"}
    fronted = {s for r in ir.relations if r.dependent == "girl" and r.relation == "in_front_of" for s in r.supporters}
    assert fronted == {o.id for o in walls}
    assert ir.room is None  # free-standing walls, not the room's one unspecific wall


def test_walls_named_by_their_side_stay_the_rooms():
    ir, _ = compile_text("a bed stands between the left wall and the right wall.")
    assert ("bed", "between", ("wall_left", "wall_right")) in triples(ir)


def test_two_things_of_one_noun_named_apart_after_one_phrase_are_two():
    ir, _ = compile_text("a dog sleeps in front of an oak cupboard and a white cupboard.")
    assert counts(ir)["cupboard"] == 2
    assert sum(1 for r in ir.relations if r.dependent == "dog" and r.relation == "in_front_of") == 2


# ── a proper name after a common noun is its name ────────────────────────────────────────────
@pytest.mark.parametrize(
    "text, whole",
    [
        ("a van waits in front of the gate of the Hotel Sacher.", "hotel"),
        ("a van waits in front of the gate of the Museum Folkwang.", "museum"),
        ("a van waits in front of the gate of the basilica of San Pietro.", "basilica"),
    ],
)
def test_a_name_after_a_building_noun_names_it_and_the_part_is_of_it(text, whole):
    ir, sink = compile_text(text)
    assert ("van", "in_front_of", ("gate",)) in triples(ir)
    assert set(counts(ir)) == {"van", "gate", whole}
    assert {n for _, _, s in triples(ir) for n in s} <= {"gate", whole}  # the gate is by it, not by a name
    assert "nlp-name" in codes(sink)


def test_a_name_after_a_building_noun_alone():
    ir, _ = compile_text("two taxis stand in front of the Hotel Adlon.")
    assert ("taxi", "in_front_of", ("hotel",)) in triples(ir)


def test_a_capitalised_kind_after_a_noun_is_the_head_of_one_name():
    ir, _ = compile_text("a ferry passes under the Tower Bridge.")
    assert [d for d, r, s in triples(ir) if r == "under"] == ["ferry"]
    assert all(s[0].endswith("bridge") for d, r, s in triples(ir) if r == "under")


# ── a place phrase after what someone looks at places that thing ─────────────────────────────
@pytest.mark.parametrize(
    "text, looked_at, rel, place",
    [
        ("two girls are looking at a poster of Mickey Mouse on the wall.", "poster", "on", "wall"),
        ("three pupils looking at a map on the wall.", "map", "on", "wall"),
        ("a woman looks at a photo of her cat on the shelf.", "photo", "on", "shelf"),
        ("two men are looking at the lamp above the table.", "lamp", "above", "table"),
    ],
)
def test_the_place_after_what_is_looked_at_is_that_things(text, looked_at, rel, place):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert (looked_at, rel, (place,)) in got
    lookers = {d for d, r, s in got if r == "facing" and s == (looked_at,)}
    assert lookers and not any(d in lookers and r == rel for d, r, _ in got)


def test_a_place_that_cannot_hold_what_is_looked_at_is_the_lookers():
    ir, _ = compile_text("a cat facing the window on the sofa.")
    assert ("cat", "on", ("sofa",)) in triples(ir)
    assert ("window", "on", ("sofa",)) not in triples(ir)


@pytest.mark.parametrize(
    "text",
    [
        "a girl in a yellow raincoat is waiting in front of a stone wall and a green wall.",
        "a girl in a yellow raincoat with a hood is waiting in front of a stone wall and a green wall.",
    ],
)
def test_walls_after_an_outfit_go_on_with_the_last_phrase_not_the_clothes(text):
    ir, _ = compile_text(text)
    walls = {o.id for o in ir.objects if o.noun.split()[-1] == "wall"}
    fronted = {s for r in ir.relations if r.dependent == "girl" and r.relation == "in_front_of" for s in r.supporters}
    assert len(walls) == 2 and fronted == walls
    assert ir.room is None


def test_a_list_of_companions_after_an_outfit_stays_apart():
    ir, _ = compile_text("a man in a long coat, a dog and a cat.")
    assert set(counts(ir)) == {"man", "dog", "cat"}
    assert not triples(ir)


def test_what_a_picture_shows_stays_one_depicted_name():
    _, sink = compile_text("two girls looking at a poster of Bugs Bunny on the wall.")
    assert "nlp-depicted" in codes(sink) and "nlp-name" not in codes(sink)


@pytest.mark.parametrize(
    "text, holder_place, held",
    [
        (
            "A blue bowl with oranges and lemons on a round table.",
            ("bowl", "on", ("table",)),
            [("orange", "in", ("bowl",)), ("lemon", "in", ("bowl",))],
        ),
        (
            "A basket with bread and cheese on the floor.",
            ("basket", "on", ("floor",)),
            [("bread", "in", ("basket",)), ("cheese", "in", ("basket",))],
        ),
        (
            "A writing desk with a laptop and a mug on the rug.",
            ("writing desk", "on", ("rug",)),
            [("laptop", "on", ("writing desk",)), ("mug", "on", ("writing desk",))],
        ),
    ],
)
def test_the_place_after_a_with_list_and_one_more_held_thing_is_the_holders(text, holder_place, held):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert holder_place in got
    for t in held:
        assert t in got
    assert not any(d == held[-1][0] and sups == holder_place[2] for d, _, sups in got)


@pytest.mark.parametrize(
    "text, kept",
    [
        # the holder does not fit in a basket: the baskets stay the last thing's
        ("A wardrobe with shirts and socks in boxes.", ("sock", "in", ("box",))),
        # chairs stand around a table, not on it: they keep the terrace as before
        ("A table with a jug and four chairs on the patio.", ("chair", "on", ("patio",))),
    ],
)
def test_a_place_the_holder_cannot_take_stays_with_the_last_thing(text, kept):
    ir, _ = compile_text(text)
    assert kept in triples(ir)


@pytest.mark.parametrize(
    "text, placed, free",
    [
        (
            "A washroom with a bathtub on the right, a toilet and a sink.",
            ("bathtub", "on_right", ()),
            ["toilet", "sink"],
        ),
        ("A teapot on the tray, a sugar bowl and a jug.", ("teapot", "on", ("tray",)), ["sugar bowl", "jug"]),
    ],
)
def test_a_noun_phrase_after_an_item_its_relation_placed_is_the_next_item(text, placed, free):
    ir, sink = compile_text(text)
    assert placed in triples(ir)
    assert not any(d in free for d, _, _ in triples(ir))
    assert {o.noun for o in ir.objects} >= set(free)
    assert "nlp-second-support" not in codes(sink)  # the sugar bowl and the jug are no second tray


@pytest.mark.parametrize(
    "text, expected",
    [
        ("On the right a bathtub, a toilet and a sink.", ("toilet", "on_right", ())),
        ("A dog next to the sofa, the armchair and the lamp.", ("dog", "beside", ("armchair",))),
    ],
)
def test_a_fronted_place_or_a_side_phrase_goes_on_with_the_list(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)


def test_between_them_and_a_next_item_names_no_third_landmark():
    ir, _ = compile_text("A guest room with two sofas, a low table between them and a clock on the wall.")
    got = triples(ir)
    assert ("table", "between", ("sofa", "sofa")) in got
    assert ("clock", "on", ("wall",)) in got
    assert not any(d == "table" and r == "on" for d, r, _ in got)


def test_a_thing_far_bigger_than_what_the_list_is_in_is_not_in_it():
    ir, sink = compile_text("A wardrobe and two shirts in a cardboard box.")
    got = triples(ir)
    assert ("shirt", "in", ("box",)) in got  # cardboard is its material
    assert not any(d == "wardrobe" for d, _, _ in got)
    assert "nlp-implausible" in codes(sink)


def test_things_that_fit_share_what_they_are_in():
    ir, sink = compile_text("Three apples and two pears lie in the fruit bowl.")
    assert {("apple", "in", ("fruit bowl",)), ("pear", "in", ("fruit bowl",))} <= triples(ir)
    assert "nlp-implausible" not in codes(sink)


@pytest.mark.parametrize(
    "text, own, free",
    [
        (
            "A kitchen with a cooker, a sink under the window and a dishwasher.",
            ("sink", "under", ("window",)),
            ["cooker"],
        ),
        ("A teddy, a doll on the shelf and a ball.", ("doll", "on", ("shelf",)), ["teddy", "ball"]),
    ],
)
def test_a_relation_of_a_middle_list_item_is_that_items(text, own, free):
    ir, _ = compile_text(text)
    assert own in triples(ir)
    assert not any(d in free for d, _, _ in triples(ir))


def test_a_relation_after_the_last_list_item_is_the_whole_lists():
    ir, _ = compile_text("Pebbles, shells and driftwood on the beach.")
    assert {("pebble", "on", ("beach",)), ("shell", "on", ("beach",))} <= triples(ir)
