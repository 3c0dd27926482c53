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


# ── "one", "the one on the left", "the other": instances of a plural named before ───────────
def _instances(ir, noun):
    return [o for o in ir.objects if o.noun == noun]


def _rels_of(ir, obj_id):
    return {(r.relation, tuple(r.supporters)) for r in ir.relations if r.dependent == obj_id}


@pytest.mark.parametrize(
    "text, noun, places",
    [
        ("two vases, one on the table and one on the dresser.", "vase", {"table", "dresser"}),
        ("there are two plants: one on the shelf, the other on the desk.", "plant", {"shelf", "desk"}),
        ("Two lamps: one is on the desk and the other one is on the cabinet.", "lamp", {"desk", "cabinet"}),
        ("three mugs, one on the tray, one on the stool and one on the bench.", "mug", {"tray", "stool", "bench"}),
    ],
)
def test_one_and_the_other_each_take_an_instance_of_the_plural_before(text, noun, places):
    ir, sink = compile_text(text)
    objs = _instances(ir, noun)
    assert sum(o.count for o in objs) == len(places) and all(o.count == 1 for o in objs)
    on = [{s for r, ss in _rels_of(ir, o.id) for s in ss if r == "on"} for o in objs]
    assert all(len(s) == 1 for s in on) and set().union(*on) == places  # each on one place, all taken
    assert "nlp-second-support" not in codes(sink)


def test_a_plural_verb_after_one_picked_out_is_the_whole_plurals():
    ir, _ = compile_text("two women, one in a green coat, are waiting by the bus.")
    women = _instances(ir, "woman")
    assert sum(o.count for o in women) == 2
    assert all(("beside", ("bus",)) in _rels_of(ir, o.id) for o in women)
    assert sum(o.attributes.color == "green" for o in women) == 1  # the coat dresses one of them


def test_a_singular_verb_after_one_picked_out_is_that_ones():
    ir, _ = compile_text("two women, one in a green coat, is waiting by the bus.")
    women = _instances(ir, "woman")
    assert sum(o.count for o in women) == 2
    by_bus = [o for o in women if ("beside", ("bus",)) in _rels_of(ir, o.id)]
    assert len(by_bus) == 1 and by_bus[0].count == 1 and by_bus[0].attributes.color == "green"


@pytest.mark.parametrize(
    "text, noun, n, support, side",
    [
        ("four girls are sitting on a sofa, the one on the right is laughing.", "girl", 4, "sofa", "on_right"),
        (
            "three men are standing on a bridge, the one on the left is wearing a black hat.",
            "man",
            3,
            "bridge",
            "on_left",
        ),
    ],
)
def test_the_one_on_a_side_is_one_instance_of_the_group(text, noun, n, support, side):
    ir, sink = compile_text(text)
    objs = _instances(ir, noun)
    assert sum(o.count for o in objs) == n
    assert all(("on", (support,)) in _rels_of(ir, o.id) for o in objs)
    sided = [o for o in objs if (side, ()) in _rels_of(ir, o.id)]
    assert len(sided) == 1 and sided[0].count == 1
    assert "one" not in counts(ir) and "nlp-non-physical" not in codes(sink)


def test_the_one_on_a_side_who_holds_something_holds_it():
    ir, _ = compile_text("two boys on a rug, the one on the left is holding a kite.")
    boys = _instances(ir, "boy")
    assert sum(o.count for o in boys) == 2 and "one" not in counts(ir)
    (left,) = [o for o in boys if ("on_left", ()) in _rels_of(ir, o.id)]
    assert _rels_of(ir, "kite") == {("beside", (left.id,))}


def test_one_in_the_next_sentence_is_one_of_the_plural_before():
    ir, _ = compile_text("Two boys sit on the bench. One is holding a ball. The other one is wearing a cap.")
    boys = _instances(ir, "boy")
    assert sum(o.count for o in boys) == 2 and all(o.count == 1 for o in boys)
    holder = {ss for r, ss in _rels_of(ir, "ball")}
    assert len(holder) == 1 and next(iter(holder))[0] in {o.id for o in boys}


def test_wearing_is_no_second_support_for_a_definite_re_mention():
    ir, _ = compile_text("A girl is sitting on the wall. The girl is wearing a scarf.")
    assert counts(ir)["girl"] == 1


def test_ordinals_count_the_instances_in_order_whatever_was_picked_before():
    ir, _ = compile_text(
        "Four chairs stand by the wall. The first chair is red. The fourth chair is blue. The second one is green."
    )
    chairs = _instances(ir, "chair")
    assert [o.count for o in chairs] == [1, 1, 1, 1]
    assert [o.attributes.color for o in chairs] == ["red", "green", None, "blue"]  # declaration order
    assert len({frozenset(_rels_of(ir, o.id)) for o in chairs}) == 1  # all still by the wall


@pytest.mark.parametrize(
    "text, noun, n, colour",
    [
        ("three apples are in the bowl, one is green.", "apple", 3, "green"),
        ("two cars are parked by the house, a red one and a blue one.", "car", 2, "red"),
    ],
)
def test_a_coloured_one_is_one_of_the_plural(text, noun, n, colour):
    ir, _ = compile_text(text)
    objs = _instances(ir, noun)
    assert sum(o.count for o in objs) == n
    assert [o.count for o in objs if o.attributes.color == colour] == [1]


def test_a_coloured_one_after_a_single_thing_is_a_second_one_sharing_the_plural_verb():
    ir, _ = compile_text("a green bike and a yellow one are parked by the fence.")
    bikes = _instances(ir, "bike")
    assert sorted(o.attributes.color for o in bikes) == ["green", "yellow"]
    assert all(("beside", ("fence",)) in _rels_of(ir, o.id) for o in bikes)


def test_one_with_nothing_named_before_is_warned_not_dropped_silently():
    ir, sink = compile_text("The other is by the door.")
    assert "nlp-pronoun" in codes(sink)


def test_one_of_them_holding_something_is_one_of_the_group():
    ir, _ = compile_text("four girls are standing by the fountain, one of them is holding a balloon.")
    girls = _instances(ir, "girl")
    assert sum(o.count for o in girls) == 4
    assert all(("beside", ("fountain",)) in _rels_of(ir, o.id) for o in girls)
    (holder,) = {ss for _, ss in _rels_of(ir, "balloon")}
    assert next(o for o in girls if o.id == holder[0]).count == 1


def test_one_and_a_colour_alone_is_one_of_the_plural_in_that_colour():
    ir, _ = compile_text("Two mugs: one white, one yellow.")
    assert sorted(o.attributes.color for o in _instances(ir, "mug")) == ["white", "yellow"]
    assert set(counts(ir)) == {"mug"}


def test_one_of_what_a_with_holds_is_one_of_those():
    ir, _ = compile_text("a vase on the shelf with three roses, one is white.")
    roses = _instances(ir, "rose")
    assert sum(o.count for o in roses) == 3
    assert [o.count for o in roses if o.attributes.color == "white"] == [1]
    assert counts(ir)["vase"] == 1


def test_one_after_nouns_named_together_is_one_of_them_not_a_new_one():
    ir, _ = compile_text("a boy and a girl are on the swing, one is laughing.")
    assert counts(ir) == {"boy": 1, "girl": 1, "swing": 1}


def test_the_other_one_in_the_same_clause_is_no_object_named_one():
    ir, _ = compile_text("one dog is barking while the other one sleeps on the mat.")
    assert "one" not in counts(ir) and counts(ir)["dog"] == 2


def test_one_is_of_the_subjects_before_not_of_what_their_verb_has():
    ir, _ = compile_text("four men are near the truck, two of them are loading crates, one is standing by the gate.")
    assert {d for d, r, s in triples(ir) if s == ("gate",)} == {"man"}
    assert sum(o.count for o in _instances(ir, "man")) == 4


def test_they_after_one_was_picked_out_are_all_of_the_group():
    ir, _ = compile_text("Two cats sit on the sofa. One is black. Next to them is a lamp.")
    cats = {o.id for o in _instances(ir, "cat")}
    assert len(cats) == 2 and {ss[0] for r, ss in _rels_of(ir, "lamp") if r == "beside"} == cats


@pytest.mark.parametrize(
    "text",
    [
        "An old brick-coloured wall stands in the orchard.",
        "A long wall runs along the lane, with a wooden gate.",
        "A tall wall in the park.",
    ],
)
def test_a_wall_an_outdoor_place_holds_is_a_free_standing_wall(text):
    # the orchard, the lane, the park set the scene and no room (§13): the wall is the catalog's
    ir, sink = compile_text(text)
    assert counts(ir).get("wall") == 1 and ir.room is None
    assert not any(r.supporters and r.supporters[0] in ("wall", "room") for r in ir.relations)


def test_what_a_clause_says_of_the_rooms_walls_is_left_out_with_a_warning_not_silently():
    ir, sink = compile_text("A desk stands in the study. The walls are painted green.")
    assert counts(ir) == {"desk": 1} and ir.room is not None
    assert "nlp-part" in codes(sink)


@pytest.mark.parametrize(
    "text, triple",
    [
        ("The far wall is painted white and a wall clock hangs on it.", ("wall clock", "on", ("wall_back",))),
        ("The right wall is bare. A small shelf is mounted on it.", ("shelf", "on", ("wall_right",))),
        ("The ceiling is low; a paper lantern hangs from it.", ("paper lantern", "on", ("ceiling",))),
    ],
)
def test_it_after_a_clause_about_a_room_part_is_that_part(text, triple):
    ir, sink = compile_text(text)
    assert triple in triples(ir)
    assert "nlp-pronoun" not in codes(sink)


def test_it_passes_over_the_rooms_walls_said_together_to_the_thing_before():
    ir, _ = compile_text("A dresser stands by the door. The walls are grey. A vase is on it.")
    assert ("vase", "on", ("dresser",)) in triples(ir)


def test_each_with_a_list_gives_every_holder_one_of_every_listed_noun():
    ir, _ = compile_text("Six benches line the platform, each with a bin and a small sign.")
    c = counts(ir)
    assert c["bench"] == 6 and c["bin"] == 6 and c["sign"] == 6


def test_each_with_after_each_other_gives_both_of_the_pair_their_own():
    ir, _ = compile_text("Two armchairs face each other, each with a cushion and a footstool.")
    chairs = _ids_of(ir, "armchair")
    assert len(chairs) == 2
    for noun in ("cushion", "footstool"):
        holders = {r.supporters[0] for r in ir.relations if r.dependent in _ids_of(ir, noun)}
        assert holders == set(chairs), noun


@pytest.mark.parametrize(
    "text, compound, head",
    [
        ("A campfire burns near the tent. Three stools stand around the fire.", "campfire", "fire"),
        ("An armchair stands by the lamp. A blanket lies on the chair.", "armchair", "chair"),
        ("A bookshelf stands in the corner. A radio is on the shelf.", "bookshelf", "shelf"),
    ],
)
def test_the_head_of_a_closed_compound_names_it_again(text, compound, head):
    # a closed compound is a kind of its head (WordNet): "the fire" is the campfire, no second thing
    ir, _ = compile_text(text)
    assert head not in counts(ir) and counts(ir)[compound] == 1
    assert any(r.supporters == [compound] for r in ir.relations if r.dependent != compound)


def test_a_closed_compound_that_is_no_kind_of_its_tail_is_not_named_by_it():
    ir, _ = compile_text("A ladybird sits on a leaf. A bird sits on the fence.")
    assert counts(ir)["ladybird"] == 1 and counts(ir)["bird"] == 1


@pytest.mark.parametrize(
    "text, holder, held",
    [
        ("A sideboard by the door with a radio and a fruit bowl on it.", "sideboard", ("radio", "fruit bowl")),
        ("A rug on the lawn with a thermos and two mugs on it.", "rug", ("thermos", "mug")),
    ],
)
def test_a_with_list_ending_in_on_it_is_all_on_it(text, holder, held):
    # the first listed noun was the companion of the noun right before "with" (the door, the lawn)
    ir, _ = compile_text(text)
    for noun in held:
        assert (noun, "on", (holder,)) in triples(ir), noun


def test_a_side_phrase_ending_a_with_list_places_only_its_last_noun():
    ir, _ = compile_text("A sofa with a cushion and a floor lamp beside it.")
    assert ("floor lamp", "beside", ("sofa",)) in triples(ir)
    assert ("cushion", "on", ("sofa",)) in triples(ir)


@pytest.mark.parametrize(
    "text, whole, part",
    [
        ("A cot with a padded headboard stands by the wall.", "cot", "headboard"),
        ("A bed with its headboard against the wall.", "bed", "headboard"),
    ],
)
def test_a_part_of_a_part_of_the_holder_is_its_part_not_an_object(text, whole, part):
    # WordNet: a headboard is part of the bedstead, the bed's; its hypernym (a panel) reached the
    # catalog's window, and it stood on the bed as a window would
    ir, sink = compile_text(text)
    assert part not in counts(ir) and whole in counts(ir)
    assert "nlp-part" in codes(sink)


@pytest.mark.parametrize(
    "text, triple",
    [
        ("An armchair in the lounge with a folded blanket on it.", ("blanket", "on", ("armchair",))),
        ("A crib stands in the nursery with a mobile above it.", ("mobile", "above", ("crib",))),
    ],
)
def test_it_after_with_following_a_room_is_the_clauses_subject(text, triple):
    # the room is no object: "it" is what stands in it, not "cannot tell what 'it' refers to"
    ir, sink = compile_text(text)
    assert triple in triples(ir)
    assert "nlp-pronoun" not in codes(sink)
