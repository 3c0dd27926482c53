"""English front end on how people really write descriptions: fragments, chains of phrases,
"each with", "in between", pronouns across clauses, buildings that hold things. Own sentences
of the kinds the external and room sets show; each is a mechanism that failed before."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, counts, triples


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "A razor in a glass stands on the shelf.",
            {("razor", "in", ("glass",)), ("glass", "on", ("shelf",))},
        ),
        (
            "The kitten in the basket sleeps on the sofa.",
            {("kitten", "in", ("basket",)), ("basket", "on", ("sofa",))},
        ),
    ],
)
def test_a_thing_in_its_holder_hands_the_second_support_to_the_holder(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert "nlp-second-support" not in codes(sink)


def test_a_second_support_of_a_thing_on_something_that_is_no_container_is_still_refused():
    ir, sink = compile_text("A boy is sitting on a stool and talking on the phone.")
    assert ("boy", "on", ("stool",)) in triples(ir)
    assert ("stool", "on", ("phone",)) not in triples(ir)


@pytest.mark.parametrize(
    "text, holder, held, n",
    [
        ("There are eight tables, each with a candle.", "table", "candle", 8),
        ("Five beds stand in the dormitory, each with two pillows on it.", "bed", "pillow", 10),
    ],
)
def test_each_with_gives_every_instance_its_own(text, holder, held, n):
    ir, _ = compile_text(text)
    assert counts(ir)[held] == n
    assert any(d == held and s == (holder,) for d, _, s in triples(ir))


def test_a_single_holder_before_each_is_no_distribution():
    ir, _ = compile_text("The shelf holds a box, each with a label.")
    assert counts(ir).get("label", 0) <= 1


@pytest.mark.parametrize(
    "text, noun",
    [
        ("The depot has two tall racks.", "depot"),
        ("The old barn contains four hay bales.", "barn"),
        ("A forklift stands inside the warehouse.", "warehouse"),
    ],
)
def test_a_building_that_holds_things_or_is_entered_is_the_room(text, noun):
    ir, _ = compile_text(text)
    assert ir.room is not None and ir.room.noun == noun
    assert noun not in counts(ir)


def test_a_building_stood_beside_stays_an_object():
    ir, _ = compile_text("A horse grazes beside the barn.")
    assert ir.room is None
    assert ("horse", "beside", ("barn",)) in triples(ir)


@pytest.mark.parametrize(
    "text, noun, held",
    [
        ("A little school with a green chalkboard.", "school", "chalkboard"),
        ("An old church with a piano.", "church", "piano"),
        ("The library with two tall bookcases and a lamp.", "library", "bookcase"),
    ],
)
def test_a_building_with_what_only_a_rooms_walls_hold_is_the_room(text, noun, held):
    # a thing mounted on a wall or backing onto one is inside: the text looks into the building
    ir, _ = compile_text(text)
    assert ir.room is not None and ir.room.noun == noun
    assert noun not in counts(ir) and held in counts(ir)


@pytest.mark.parametrize(
    "text, noun",
    [
        ("A school with twenty pupils.", "school"),  # people may stand outside too
        ("A church with a bench in front of it.", "church"),  # the text says where it is
        ("Two girls stand behind a school with a whiteboard.", "school"),  # a landmark
    ],
)
def test_a_building_with_companions_or_stood_by_stays_outdoors(text, noun):
    ir, _ = compile_text(text)
    assert ir.room is None and counts(ir).get(noun) == 1


@pytest.mark.parametrize(
    "text, expected",
    [
        ("Two sofas stand by the window with a low table in between.", ("table", "between", ("sofa", "sofa"))),
        ("There are two stools and a plant in between.", ("plant", "between", ("stool", "stool"))),
        ("A piano and a bookcase, and in between them a lamp.", ("lamp", "between", ("bookcase", "piano"))),
        ("Two armchairs with a side table between them.", ("side table", "between", ("armchair", "armchair"))),
    ],
)
def test_in_between_and_between_them_refer_back(text, expected):
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    assert "nlp-pronoun" not in codes(sink)


def test_between_them_after_a_with_reuses_the_holder():
    ir, _ = compile_text("Two armchairs with a side table between them.")
    assert counts(ir)["armchair"] == 2


def test_a_region_after_a_supporter_places_the_supporter():
    ir, _ = compile_text("Grey birds in a tall tree in the background.")
    assert ("tree", "in_background", ()) in triples(ir)
    assert ("bird", "in_background", ()) not in triples(ir)


def test_a_region_after_a_place_stays_with_the_thing():
    ir, _ = compile_text("Some cabins in a valley in the background.")
    assert ("cabin", "in_background", ()) in triples(ir)


def test_a_region_after_a_ground_takes_the_ground_and_what_stands_on_it():
    # a slope is a thing (docs/architecture.md §6): the cabins on it go to the background with it
    ir, _ = compile_text("Some cabins on a slope in the background.")
    assert {("slope", "in_background", ()), ("cabin", "on", ("slope",))} <= triples(ir)


def test_a_clause_placed_at_a_dropped_place_does_not_take_the_next_region():
    ir, _ = compile_text("There are children in the park and tall pines in the background.")
    assert ("pine", "in_background", ()) in triples(ir)
    assert ("child", "in_background", ()) not in triples(ir)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("The milk is inside the fridge.", ("milk", "in", ("fridge",))),
        ("A roast is in the oven.", ("roast", "in", ("oven",))),
        ("The puppy climbed into the toilet.", ("puppy", "in", ("toilet",))),
        ("The doll is in the middle of the bed.", ("doll", "on", ("bed",))),
        ("A dog lies in the armchair.", ("dog", "on", ("armchair",))),
    ],
)
def test_in_is_inside_what_encloses_and_on_what_only_has_a_top(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)


@pytest.mark.parametrize(
    "text, noun, n",
    [
        ("A pair of scissors lies on the table.", "scissors", 1),
        ("The scissors are next to the bowl.", "scissors", 1),
        ("Three pairs of scissors hang on the hook.", "scissors", 3),
    ],
)
def test_a_noun_named_in_the_plural_is_one_thing(text, noun, n):
    ir, _ = compile_text(text)
    assert counts(ir)[noun] == n


@pytest.mark.parametrize(
    "text",
    [
        "There are two chairs here. One chair stands by the table, the other under the window.",
        "I see two chairs. One chair is by the table and the other one is under the window.",
    ],
)
def test_the_other_names_the_other_instance_of_the_noun_before(text):
    ir, _ = compile_text(text)
    assert counts(ir)["chair"] == 2
    rels = {(r.dependent, r.relation) for r in ir.relations}
    by_table = {d for d, name in rels if name == "beside"}
    under_window = {d for d, name in rels if name == "under"}
    assert len(by_table) == 1 and len(under_window) == 1 and by_table != under_window


@pytest.mark.parametrize(
    "text, expected",
    [
        ("Two armchairs face each other.", {("armchair", "facing", ("armchair",))}),
        ("The desk and the bookcase stand opposite one another.", {("bookcase", "opposite", ("desk",))}),
    ],
)
def test_each_other_relates_the_second_to_the_first(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert "nlp-pronoun" not in codes(sink)


def test_each_other_with_a_thing_in_between_keeps_two():
    ir, _ = compile_text("Two armchairs face each other with a footstool in between.")
    assert counts(ir)["armchair"] == 2
    assert ("footstool", "between", ("armchair", "armchair")) in triples(ir)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A scooter leans on the railing.", ("scooter", "against", ("railing",))),
        ("The old man was leaning on the counter.", ("man", "against", ("counter",))),
        ("Two plants stand at either side of the sofa.", ("plant", "left_of", ("sofa",))),
    ],
)
def test_leaning_on_is_against_and_at_either_side_is_both_sides(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)


def test_facing_away_is_its_own_relation_not_far_from():
    ir, sink = compile_text("The puppy sits on the mat, facing away from the heater.")
    assert triples(ir) == {("puppy", "on", ("mat",)), ("puppy", "facing_away", ("heater",))}
    assert "nlp-unknown-relation" not in codes(sink)
    assert "nlp-second-support" not in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("The puppy is outside the kennel.", ("puppy", "outside", ("kennel",))),
        ("Two pupils wait outside of the classroom door.", ("pupil", "outside", ("classroom door",))),
        ("A cake is out of the oven.", ("cake", "outside", ("oven",))),
        ("The lid lies detached from the jar.", ("lid", "outside", ("jar",))),
        ("The armchair is turned away from the window.", ("armchair", "facing_away", ("window",))),
        ("A dog looks away from the camera tripod.", ("dog", "facing_away", ("camera tripod",))),
    ],
)
def test_outside_and_turned_away_are_relations(text, expected):
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    assert "nlp-unknown-relation" not in codes(sink)


def test_turned_away_adverbs_and_a_registry_without_the_relation():
    """An adverb inside the phrase still makes it `facing_away`; with a registry that lacks that
    relation (a pipeline that removed it), the phrase is reported, never read as `far_from`."""
    from avdt_compiler.diagnostics import Sink, Source
    from avdt_compiler.nlp import extract
    from avdt_compiler.relations import Registry, load_registry

    text = "The armchair is facing directly away from the fireplace."
    ir, _ = compile_text(text)
    assert triples(ir) == {("armchair", "facing_away", ("fireplace",))}
    without = Registry(s for s in load_registry() if s.name != "facing_away")
    source = Source("t.txt", text)
    sink = Sink(source)
    ir = extract(source, sink, without)
    assert ir.relations == []
    assert {o.noun for o in ir.objects} == {"armchair", "fireplace"}
    unknown = [d.message for d in sink.items if d.code == "nlp-unknown-relation"]
    assert any("'facing directly away from the fireplace'" in m for m in unknown), unknown


@pytest.mark.parametrize(
    "text, noun",
    [
        ("A cottage made of grey stones with a thatched roof.", "cottage"),
        ("A bungalow made of wood.", "bungalow"),
        ("A hut built of logs stands by the river.", "hut"),
    ],
)
def test_a_thing_made_of_a_material_is_that_thing(text, noun):
    """The small model reads "cottage made" as an adjective and a noun: the participle is repaired,
    so the thing is the object and "made" is none."""
    ir, _ = compile_text(text)
    nouns = {o.noun for o in ir.objects}
    assert noun in nouns and "made" not in nouns and "built" not in nouns
    assert not any(r.supporters == ["made"] for r in ir.relations)


@pytest.mark.parametrize(
    "text, inner, holder, base",
    [
        ("On the counter there is a spoon in a bowl.", "spoon", "bowl", "counter"),
        ("On the desk there are pencils in a cup.", "pencil", "cup", "desk"),
        ("On the windowsill stands a rose in a vase.", "rose", "vase", "windowsill"),
    ],
)
def test_a_fronted_support_goes_to_the_container_named_after_it(text, inner, holder, base):
    ir, sink = compile_text(text)
    assert (inner, "in", (holder,)) in triples(ir)
    assert (holder, "on", (base,)) in triples(ir)
    assert (inner, "on", (base,)) not in triples(ir)
    assert "nlp-second-support" not in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("Ten school desks, each with a chair.", ("chair", "beside", ("school desk",))),
        ("A kitchen table with one stool.", ("stool", "beside", ("kitchen table",))),
        ("A school desk with a laptop.", ("laptop", "on", ("school desk",))),
    ],
)
def test_with_on_a_compound_holder_reads_its_heads_size(text, expected):
    """A companion too big for the holder's top stands beside it, also when the holder is a
    compound the catalog knows by its head ("school desk" is a desk)."""
    ir, _ = compile_text(text)
    assert expected in triples(ir)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A glass stands at the edge of the counter.", ("glass", "on", ("counter",))),
        ("A candle burns near the corner of the desk.", ("candle", "on", ("desk",))),
        ("A teapot sits at the end of the table.", ("teapot", "on", ("table",))),
        ("A chair stands at the end of the table.", ("chair", "at", ("table",))),  # too big for its top
        ("A boy stands at the corner of the desk.", ("boy", "at", ("desk",))),  # people stand by it
    ],
)
def test_by_the_edge_of_a_top_is_on_it_for_what_fits(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)


def test_a_plural_name_the_catalog_models_is_one_thing():
    """ "stairs" is one flight the catalog models; its singular names nothing it has: one object."""
    ir, _ = compile_text("Four pupils sit on the stairs.")
    assert counts(ir).get("stairs") == 1 and "stair" not in counts(ir)
    assert ("pupil", "on", ("stairs",)) in triples(ir)


def test_made_out_of_is_a_material_not_outside():
    ir, _ = compile_text("A bench carved out of oak stands beside a lamp made out of brass.")
    assert not any(r.relation == "outside" for r in ir.relations)
    assert {o.noun for o in ir.objects} == {"bench", "lamp"}


@pytest.mark.parametrize(
    "text, expected, n",
    [
        (
            "A coach and around 15 players stand on the stage.",
            {("coach", "on", ("stage",)), ("player", "on", ("stage",))},
            15,
        ),
        ("There are over 12 stools in the bar.", set(), 12),
    ],
)
def test_around_or_over_a_number_is_about_so_many(text, expected, n):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert n in counts(ir).values()
    assert "nlp-unknown-relation" not in codes(sink)


def test_a_wear_verb_opening_a_clause_dresses_the_person_before():
    ir, sink = compile_text("An old woman, wearing a shawl and a woollen hat, is sitting in front of the fire.")
    assert triples(ir) == {("woman", "in_front_of", ("fire",))}
    assert counts(ir) == {"woman": 1, "fire": 1}


def test_a_noun_the_model_read_as_a_pronoun_after_an_article_is_a_noun():
    ir, _ = compile_text("A bookshelf stands beside the sofa.")
    assert triples(ir) == {("bookshelf", "beside", ("sofa",))}


def test_the_wall_in_the_background_is_the_back_wall():
    ir, _ = compile_text("Two framed maps hang on the wall in the background.")
    assert ("map", "on", ("wall_back",)) in triples(ir)


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "Two boys sit on a bench in front of the garage.",
            {("boy", "on", ("bench",)), ("bench", "in_front_of", ("garage",))},
        ),
        (
            "A kettle stands on the counter next to the fridge.",
            {("kettle", "on", ("counter",)), ("counter", "beside", ("fridge",))},
        ),
        # what the side phrase names could stand on the same top: the thing's own relation
        (
            "A pen lies on the desk next to the notebook.",
            {("pen", "on", ("desk",)), ("pen", "beside", ("notebook",))},
        ),
    ],
)
def test_a_side_phrase_after_a_supporter_places_the_supporter_unless_it_could_share_its_top(text, expected):
    ir, _ = compile_text(text)
    assert triples(ir) == expected


@pytest.mark.parametrize(
    "text, expected",
    [
        # every noun of a "with" list is held, not only the first
        ("A counter with a kettle and a toaster.", {("kettle", "on", ("counter",)), ("toaster", "on", ("counter",))}),
        # a bare singular that is a thing, not stuff, comes along too
        ("A counter with bread and a knife.", {("bread", "on", ("counter",)), ("knife", "on", ("counter",))}),
    ],
)
def test_everything_a_with_list_names_comes_along(text, expected):
    ir, _ = compile_text(text)
    assert expected <= triples(ir)


@pytest.mark.parametrize(
    "text, noun, code",
    [
        ("A jug with milk stands on the table.", "milk", "nlp-substance"),
        ("A bucket with sand.", "sand", "nlp-substance"),
        ("A pond with snowy mountains in the background.", "mountain", "nlp-place"),
    ],
)
def test_what_a_with_list_names_but_does_not_place_is_said(text, noun, code):
    ir, sink = compile_text(text)
    assert noun not in {o.noun for o in ir.objects}
    said = [d for d in sink.items if d.code == code]
    assert said and all(f"'{noun}'" in d.message for d in said)


@pytest.mark.parametrize(
    "text, who",
    [
        ("An old fisherman is sitting on a low stone wall by the harbour.", "fisherman"),
        ("Two cats sleep on the garden wall.", "cat"),
    ],
)
def test_people_and_animals_sit_on_a_free_standing_wall_not_a_room_wall(text, who):
    ir, _ = compile_text(text)
    assert ir.room is None  # no room made around the harbour
    (rel,) = [r for r in ir.relations if r.dependent == who and r.relation == "on"]
    wall = next(o for o in ir.objects if o.id == rel.supporters[0])
    assert wall.noun.endswith("wall") and wall.id != "wall"  # an object, not the part id


def test_a_wall_that_is_placed_itself_is_an_object():
    ir, _ = compile_text("A farmhouse and a long wall in front of it.")
    assert ir.room is None
    (rel,) = [r for r in ir.relations if r.relation == "in_front_of"]
    assert rel.supporters == ["farmhouse"]
    assert next(o for o in ir.objects if o.id == rel.dependent).noun.endswith("wall")


def test_what_hangs_on_the_wall_keeps_the_room_wall():
    ir, _ = compile_text("A clock hangs on the wall above the sofa.")
    assert ("clock", "on", ("wall",)) in triples(ir)
    assert ir.room is not None


@pytest.mark.parametrize(
    "text, who, worn, expected",
    [
        ("A cat sleeps next to an old man in a grey cardigan.", "man", "cardigan", {("cat", "beside", ("man",))}),
        (
            "A goat stands behind a farmer in a straw hat on the meadow.",
            "farmer",
            "straw hat",
            {("goat", "behind", ("farmer",)), ("goat", "on", ("meadow",))},
        ),
    ],
)
def test_clothes_after_a_person_landmark_are_that_persons(text, who, worn, expected):
    ir, sink = compile_text(text)
    assert worn not in {o.noun for o in ir.objects}
    assert any(d.code == "nlp-worn" and f"'{worn}'" in d.message and f"'{who}'" in d.message for d in sink.items)
    assert triples(ir) == expected


@pytest.mark.parametrize(
    "text, held, holder",
    [
        ("A boy is holding a kitten in his arms.", "kitten", "boy"),
        ("An old woman carries a bucket in her right hand.", "bucket", "woman"),
    ],
)
def test_what_someone_holds_in_their_hands_is_beside_them_and_no_body_part_is_an_object(text, held, holder):
    ir, sink = compile_text(text)
    assert {o.noun for o in ir.objects} >= {held, holder}
    assert not {o.noun for o in ir.objects} & {"arm", "hand"}
    (rel,) = [r for r in ir.relations if r.dependent == held]
    assert rel.supporters == [holder] and rel.relation == "beside"
    assert "nlp-body" in codes(sink)


def test_a_posture_after_with_is_no_object_and_the_clause_stays_the_persons():
    ir, sink = compile_text("A girl is waiting with her hands in her pockets beside the gate.")
    assert {o.noun for o in ir.objects} == {"girl", "gate"}
    assert triples(ir) == {("girl", "beside", ("gate",))}
    assert codes(sink).count("nlp-posture") == 2  # the hands and the pockets, each said


@pytest.mark.parametrize("text, noun", [("Two bell towers.", "bell tower"), ("Three clock towers.", "clock tower")])
def test_a_counted_compound_ending_in_a_position_verb_is_one_noun(text, noun):
    ir, _ = compile_text(text)
    assert counts(ir) == {noun: 2 if text.startswith("Two") else 3}
    assert ir.room is None


@pytest.mark.parametrize(
    "text, noun, triple",
    [
        ("A water tower.", "water tower", None),
        ("A stone church tower behind two pine trees.", "church tower", ("church tower", "behind", ("pine tree",))),
    ],
)
def test_a_compound_ending_in_a_modelled_position_verb_is_one_noun(text, noun, triple):
    ir, _ = compile_text(text)
    assert noun in {o.noun for o in ir.objects}
    assert triple is None or triple in triples(ir)


@pytest.mark.parametrize(
    "text, noun, triple",
    [
        ("A white picket fence runs beside the cottage.", "picket fence", ("picket fence", "beside", ("cottage",))),
        ("A brook flows under the footbridge.", "brook", ("brook", "under", ("footbridge",))),
    ],
)
def test_a_verb_of_a_line_or_a_stream_the_tagger_read_as_a_noun_is_the_verb(text, noun, triple):
    # "fence runs" read as one plural noun gave three 'fence run's and lost the relation
    ir, _ = compile_text(text)
    assert counts(ir)[noun] == 1 and triple in triples(ir)


def test_the_verb_after_a_singular_noun_still_ends_in_s():
    ir, _ = compile_text("The old church towers over the market square.")
    assert "church" in {o.noun for o in ir.objects}
    assert not any(o.noun.endswith("tower") for o in ir.objects)


@pytest.mark.parametrize(
    "text, noun, count", [("A desert with cacti.", "cactus", 3), ("Two octopi in a tank.", "octopus", 2)]
)
def test_a_latin_plural_the_tagger_left_singular_is_plural(text, noun, count):
    ir, _ = compile_text(text)
    assert counts(ir)[noun] == count


@pytest.mark.parametrize(
    "text, expected_nouns, code",
    [
        # the second noun is what is there: a group or a kind of it
        ("A flock of sheep grazes on the hill.", {"sheep", "hill"}, "nlp-measure"),
        # a part of a whole: the whole is the landmark
        ("A crow sits on the roof of the barn.", {"crow", "barn"}, None),
        # what a thing is of, and not placed, is said
        ("A friend of the boy sits on the bench.", {"friend", "bench"}, "nlp-of"),
    ],
)
def test_of_keeps_the_thing_that_is_there_and_says_what_it_leaves_out(text, expected_nouns, code):
    ir, sink = compile_text(text)
    assert {o.noun for o in ir.objects} == expected_nouns
    if code:
        assert code in codes(sink)


# ── "X with Y": companions, the landmark left unsaid, a place after the list ──────────────────


@pytest.mark.parametrize(
    "text, expected, not_expected",
    [
        # no top that things stand on: a vehicle, a building, a dam, a tree stand beside or around
        ("A delivery truck with three crates.", ("crate", "around", ("delivery truck",)), "on"),
        ("A tall house with four birch trees.", ("birch tree", "around", ("house",)), "on"),
        ("A tractor with a trailer.", ("trailer", "beside", ("tractor",)), "on"),
        # an unknown holder is the catalog's placeholder box: too small for deck chairs
        ("A jacuzzi with four deck chairs.", ("deck chair", "around", ("jacuzzi",)), "on"),
        # a top that holds things, and the companion fits it
        ("A bookshelf with a vase.", ("vase", "on", ("bookshelf",)), "beside"),
        ("A kitchen counter with a kettle.", ("kettle", "on", ("kitchen counter",)), "beside"),
        # a ground holds what stands on it, whatever its size: flat land has it in it (as "in
        # the meadow" reads), a raised one on it; a wall what hangs on it
        ("A meadow with a big tent.", ("tent", "in", ("meadow",)), "beside"),
        ("A hill with a big tent.", ("tent", "on", ("hill",)), "in"),
        ("A brick wall with two posters.", ("poster", "on", ("brick wall",)), "around"),
    ],
)
def test_a_companion_stands_on_its_holder_only_on_a_top_that_holds_it(text, expected, not_expected):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert expected in got, got
    assert (expected[0], not_expected, expected[2]) not in got


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "A white villa with two cypresses, a bench and a statue in front.",
            {
                ("cypress", "in_front_of", ("villa",)),
                ("bench", "in_front_of", ("villa",)),
                ("statue", "in_front_of", ("villa",)),
            },
        ),
        ("A cottage with a shed behind.", {("shed", "behind", ("cottage",))}),
        ("A desk with a monitor on top.", {("monitor", "on", ("desk",))}),
        ("A hut with a pond nearby.", {("pond", "beside", ("hut",))}),
        ("A crate with a kitten inside.", {("kitten", "in", ("crate",))}),
        ("A cabin with a barn at the back.", {("barn", "behind", ("cabin",))}),
        ("A garage with a van next to it.", {("van", "beside", ("garage",))}),
        ("A sofa with a lamp on each side.", {("lamp", "left_of", ("sofa",)), ("lamp", "right_of", ("sofa",))}),
        (
            "A dresser with a mirror on top, a stool in front and a basket nearby.",
            {
                ("mirror", "on", ("dresser",)),
                ("stool", "in_front_of", ("dresser",)),
                ("basket", "beside", ("dresser",)),
            },
        ),
        (
            "A piano with a stool and a plant behind.",
            {("stool", "behind", ("piano",)), ("plant", "behind", ("piano",))},
        ),
    ],
)
def test_the_landmark_left_unsaid_after_a_with_list_is_its_holder(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected, (triples(ir), [d.message for d in sink.items])
    assert not {"nlp-part", "nlp-no-supporter", "nlp-pronoun"} & set(codes(sink))


def test_a_landmark_left_unsaid_without_a_with_list_still_warns():
    ir, sink = compile_text("A woman waits in front.")
    assert not ir.relations and "nlp-part" in codes(sink)
    ir, sink = compile_text("A dog sleeps behind.")
    assert not ir.relations and "nlp-no-supporter" in codes(sink)
    ir, _ = compile_text("A piano at the back.")  # the scene's back, a region (docs/architecture.md §15)
    assert triples(ir) == {("piano", "in_background", ())}


def test_a_part_of_the_holder_on_top_stays_a_part():
    ir, sink = compile_text("A cottage with two chimneys on top.")
    assert {o.noun for o in ir.objects} == {"cottage"}
    assert "nlp-part" in codes(sink)


@pytest.mark.parametrize(
    "text, expected, wrong",
    [
        # the companion cannot stand on the holder: the place is the holder's, the companions by
        # it, and where it stands they stand too
        (
            "A big tent with three bicycles on a meadow.",
            {("tent", "on", ("meadow",)), ("bicycle", "around", ("tent",)), ("bicycle", "on", ("meadow",))},
            ("bicycle", "on", ("tent",)),
        ),
        (
            "A barn with three horses on a hill.",
            {("barn", "on", ("hill",)), ("horse", "around", ("barn",)), ("horse", "on", ("hill",))},
            ("horse", "on", ("barn",)),
        ),
        # small things go on what holds them, the holder on the ground
        (
            "Three flagpoles with banners on a lawn.",
            {("flagpole", "on", ("lawn",)), ("banner", "on", ("flagpole",))},
            ("banner", "on", ("lawn",)),
        ),
        # what fits the holder's top stays there ("a nightstand with a lamp")
        (
            "A coffee table with a vase on a rug.",
            {("coffee table", "on", ("rug",)), ("vase", "on", ("coffee table",))},
            ("vase", "on", ("rug",)),
        ),
    ],
)
def test_a_place_after_a_with_list_places_the_holder(text, expected, wrong):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert expected <= got, got
    assert wrong not in got


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "A workbench with a clamp, a hammer and a drill.",
            {("clamp", "on", ("workbench",)), ("hammer", "on", ("workbench",)), ("drill", "on", ("workbench",))},
        ),
        (
            "A small cottage with three birches, a bench and a wheelbarrow.",
            {
                ("birch", "around", ("cottage",)),
                ("bench", "beside", ("cottage",)),
                ("wheelbarrow", "beside", ("cottage",)),
            },
        ),
        (
            "A nightstand with a clock and a glass.",
            {("clock", "on", ("nightstand",)), ("glass", "on", ("nightstand",))},
        ),
    ],
)
def test_every_companion_of_a_with_list_is_the_holders(text, expected):
    ir, _ = compile_text(text)
    assert triples(ir) == expected


def test_a_list_after_a_closed_with_list_is_the_sentences_own():
    ir, _ = compile_text("A long table with a jug and two cups, a sofa and an armchair.")
    assert triples(ir) == {("jug", "on", ("table",)), ("cup", "on", ("table",))}


def test_a_compound_head_read_as_an_adjective_is_the_holder():
    ir, _ = compile_text("A long diesel locomotive with two wagons.")
    assert ("wagon", "around", ("diesel locomotive",)) in triples(ir)
    ir, _ = compile_text("The sofa is new and the carpet clean.")  # an adjective, no compound
    assert "carpet clean" not in {o.noun for o in ir.objects}


def test_the_first_group_of_a_with_list_takes_the_ring_around_its_holder():
    """Two groups around one holder would share one ring, and neither would be evenly around it."""
    ir, _ = compile_text("A round table with six chairs and two stools.")
    assert triples(ir) == {("chair", "around", ("table",)), ("stool", "beside", ("table",))}


def test_a_landmark_left_unsaid_after_has_is_the_subject_in_the_whole_list():
    ir, sink = compile_text("The cupboard holds plates on top and bowls inside.")
    assert triples(ir) == {("plate", "on", ("cupboard",)), ("bowl", "in", ("cupboard",))}
    assert "nlp-no-supporter" not in codes(sink)


def test_an_opening_the_catalog_knows_through_a_hypernym_is_a_part_of_its_building():
    ir, sink = compile_text("A grey cottage with a wide entrance.")
    assert {o.noun for o in ir.objects} == {"cottage"}
    assert "nlp-part" in codes(sink)


def test_what_a_holder_wears_stays_worn_when_the_list_ends_in_a_landmark_left_unsaid():
    ir, sink = compile_text("An old woman with a shawl and a goat behind.")
    assert triples(ir) == {("goat", "behind", ("woman",))}
    assert "nlp-worn" in codes(sink)


def test_at_the_back_of_a_ground_is_the_scenes_back_where_the_ground_is():
    ir, _ = compile_text("A wooden stage with a drum kit at the back.")
    got = triples(ir)
    assert ("drum kit", "on", ("stage",)) in got and ("drum kit", "behind", ("stage",)) not in got


def test_a_landmark_left_unsaid_after_a_dropped_noun_is_still_reported():
    ir, sink = compile_text("A glass with water inside.")
    assert "nlp-no-supporter" in codes(sink)


@pytest.mark.parametrize(
    "text, noun",
    [
        # "tower" is also a position verb: after a real adjective it is the noun
        ("A slender tower with a clock.", "tower"),
        # a number before the words of the phrase needs the plural noun at its end
        ("Three old farm towers with flags.", "farm tower"),
    ],
)
def test_a_noun_that_is_also_a_position_verb_stays_the_noun(text, noun):
    ir, _ = compile_text(text)
    assert any(n.endswith(noun) for n in counts(ir))  # the model may tag an adjective as a noun
    assert ("clock" if "clock" in text else "flag") in counts(ir)


def test_a_bare_position_verb_before_a_relation_phrase_is_still_the_verb():
    ir, _ = compile_text("A goat lie under the cart.")  # careless English keeps its meaning
    assert ("goat", "under", ("cart",)) in triples(ir)


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "The desk is in the middle of the office, surrounded by three chairs.",
            {("desk", "in_centre", ()), ("chair", "around", ("desk",))},
        ),
        ("A small pond, surrounded by stones.", {("stone", "around", ("pond",))}),
    ],
)
def test_a_passive_phrase_in_its_own_block_turns_round_where_it_lands(text, expected):
    ir, _ = compile_text(text)
    assert expected <= triples(ir)
    assert not any(r.relation == "around" and r.dependent in ("desk", "pond") for r in ir.relations)


@pytest.mark.parametrize(
    "text, thing, light",
    [("A red barn stands in the sun.", "barn", "sun"), ("Two cows rest in the shade.", "cow", "shade")],
)
def test_light_and_weather_one_is_in_are_no_objects(text, thing, light):
    ir, sink = compile_text(text)
    assert {o.noun for o in ir.objects} == {thing}
    assert any(d.code == "nlp-condition" and f"'{light}'" in d.message for d in sink.items)


def test_a_container_or_a_body_of_water_is_still_a_place_to_be_in():
    ir, _ = compile_text("A boy swims in the lake and a frog sits in the bucket.")
    assert {("boy", "in", ("lake",)), ("frog", "in", ("bucket",))} <= triples(ir)


@pytest.mark.parametrize(
    "text, view, expected",
    [
        # a scenery noun opening the description: the view itself, its companions the scene's objects
        ("A hilly landscape with pine trees and a windmill.", "landscape", {("pine tree", None), ("windmill", None)}),
        ("Coastal scenery with dunes and a lighthouse.", "scenery", {("dune", None), ("lighthouse", None)}),
        # the region after the list is the companions', as after any "with" list
        (
            "A barren landscape with a single oak in the background.",
            "landscape",
            {("oak", "in_background")},
        ),
        ("Panorama of a bay with sailing boats.", "panorama", {("bay", None), ("sailing boat", "around")}),
        # a framing noun before "with", a comma between or not
        ("Interior shot, with a piano in the foreground.", "shot", {("piano", "in_foreground")}),
        (
            "A wide shot with a tractor and a barn in the background.",
            "shot",
            {("tractor", "in_background"), ("barn", "in_background")},
        ),
        ("A misty vista with a castle on a hill.", "vista", {("castle", "on"), ("hill", None)}),
    ],
)
def test_a_view_that_frames_the_description_is_no_object(text, view, expected):
    ir, sink = compile_text(text)
    nouns = {o.noun for o in ir.objects}
    assert not any(n.split()[-1] == view for n in nouns)
    assert not any(view in " ".join(supporters) for _, _, supporters in triples(ir))
    assert any(d.code == "nlp-frame" and f"'{view}'" in d.message for d in sink.items)
    for noun, relation in expected:
        assert noun in nouns
        mine = {name for dependent, name, _ in triples(ir) if dependent == noun}
        assert (relation in mine) if relation else not mine


@pytest.mark.parametrize(
    "text, expected",
    [
        # a picture of a view is the picture, the view what it shows
        ("A landscape painting hangs above the fireplace.", {("landscape painting", "above", ("fireplace",))}),
        ("A painting of a landscape hangs above the fireplace.", {("painting", "above", ("fireplace",))}),
        # a verb places the view: it is a thing of the scene (the catalog's landscape is a painting)
        ("A landscape with a mill hangs over the fireplace.", {("landscape", "above", ("fireplace",))}),
    ],
)
def test_a_view_a_picture_shows_or_a_verb_places_stays_the_picture(text, expected):
    ir, sink = compile_text(text)
    assert expected <= triples(ir)
    assert "nlp-frame" not in codes(sink)


def test_a_photo_with_a_part_of_its_own_is_the_photo():
    ir, sink = compile_text("A snapshot with a torn edge.")
    assert [o.noun for o in ir.objects] == ["snapshot"]
    assert "nlp-frame" not in codes(sink)


def test_a_picture_that_comes_with_things_still_holds_them():
    # "with" after a picture to hang says what it has, not what a view shows
    ir, sink = compile_text("A drawing with a gilt frame above the desk.")
    assert ("drawing", "above", ("desk",)) in triples(ir)
    assert "nlp-frame" not in codes(sink)


@pytest.mark.parametrize(
    "text, things, view",
    [
        ("Three horses graze in a wide landscape.", {"horse"}, "landscape"),
        ("A fox hides in the scenery.", {"fox"}, "scenery"),
        # what the view came with stays in the scene, unrelated, not silently gone with it
        ("A cottage stands in a rolling landscape with a stream.", {"cottage", "stream"}, "landscape"),
    ],
)
def test_things_in_a_view_are_in_the_scene_not_in_a_box(text, things, view):
    ir, sink = compile_text(text)
    assert {o.noun for o in ir.objects} == things
    assert not ir.relations
    assert any(d.code == "nlp-frame" and f"'{view}'" in d.message for d in sink.items)


def test_a_photo_a_relation_places_is_still_a_thing_things_are_in():
    ir, sink = compile_text("A woman in the photograph on the shelf is waving.")
    assert ("photograph", "on", ("shelf",)) in triples(ir)
    assert "nlp-frame" not in codes(sink)


def test_what_surrounds_a_place_that_went_stays_in_the_scene():
    ir, _ = compile_text("A shallow pit in the ground surrounded by pebbles.")
    assert "pebble" in {o.noun for o in ir.objects}


@pytest.mark.parametrize(
    "text, view, expected",
    [
        # a view alone before the comma, what the rest of the sentence shows after it
        ("A foggy landscape, three deer in the foreground.", "landscape", {("deer", "in_foreground", ())}),
        ("Autumn scenery; a bench under a maple.", "autumn scenery", {("bench", "under", ("maple",))}),
        # a view after a framing noun's "of" is the same view
        ("An aerial view of a landscape with two barns.", "landscape", set()),
    ],
)
def test_a_view_heading_the_sentence_frames_what_follows(text, view, expected):
    ir, sink = compile_text(text)
    assert expected <= triples(ir)
    assert not any(view in o.noun for o in ir.objects)
    assert any(d.code == "nlp-frame" and f"'{view}'" in d.message for d in sink.items)
    assert ir.objects


def test_a_view_that_is_the_whole_description_stays():
    # nothing else is said: the noun is all there is to place
    ir, sink = compile_text("A peaceful landscape.")
    assert [o.noun for o in ir.objects] == ["landscape"]
    assert "nlp-frame" not in codes(sink)


@pytest.mark.parametrize(
    "text, photo",
    [
        ("A photo, a mug and a stapler on the desk.", "photo"),
        ("A snapshot, a candle and two keys lie on the dresser.", "snapshot"),
    ],
)
def test_a_photo_listed_first_with_other_things_is_one_of_them(text, photo):
    # a photograph is a thing one lists; only the scenery itself frames before a comma
    ir, sink = compile_text(text)
    assert photo in {o.noun for o in ir.objects}
    assert "nlp-frame" not in codes(sink)


@pytest.mark.parametrize(
    "text, expected, wrong",
    [
        # a companion the text places itself is there, not also by its holder
        ("Four tents with a large dune in the background.", {("dune", "in_background", ())}, "dune"),
        # a bare side is the holder's side ("a street with shops on the right"), not beside it too
        ("An old barn with a haystack on the left.", {("haystack", "left_of", ("barn",))}, "haystack"),
        ("A white cabin with some tall pines on the right.", {("pine", "right_of", ("cabin",))}, "pine"),
    ],
)
def test_a_companion_placed_by_the_text_is_not_also_beside_its_holder(text, expected, wrong):
    got = triples(compile_text(text)[0])
    assert expected <= got, got
    assert not any(t[0] == wrong and t[1] in ("beside", "around") for t in got), got


def test_a_companion_on_its_holder_keeps_that_with_a_region():
    # on the stage and at the scene's back: the region says where on it
    got = triples(compile_text("A wide stage with a piano at the back.")[0])
    assert {("piano", "on", ("stage",)), ("piano", "in_background", ())} <= got


@pytest.mark.parametrize(
    "text, expected",
    [
        # by its holder, where its holder stands
        (
            "A tent with two bicycles on a sandy beach.",
            {("tent", "on", ("sandy beach",)), ("bicycle", "around", ("tent",)), ("bicycle", "on", ("sandy beach",))},
        ),
        (
            "A tractor with a trailer in a meadow.",
            {("tractor", "in", ("meadow",)), ("trailer", "beside", ("tractor",)), ("trailer", "in", ("meadow",))},
        ),
        ("A girl with a dog on a wooden deck.", {("dog", "beside", ("girl",)), ("dog", "on", ("deck",))}),
    ],
)
def test_companions_by_their_holder_stand_where_it_stands(text, expected):
    got = triples(compile_text(text)[0])
    assert expected <= got, got


def test_what_stands_on_its_holder_or_is_held_in_hand_does_not_take_the_holders_place():
    got = triples(compile_text("A small desk with two mugs stands on a rug.")[0])
    assert ("mug", "on", ("desk",)) in got and ("mug", "on", ("rug",)) not in got, got
    got = triples(compile_text("A boy holding a kite is standing on a hill.")[0])
    assert ("kite", "on", ("hill",)) not in got, got


def test_what_a_flat_ground_comes_with_is_in_it():
    got = triples(compile_text("A courtyard with a well and two benches.")[0])
    assert {("well", "in", ("courtyard",)), ("bench", "in", ("courtyard",))} <= got, got


@pytest.mark.parametrize(
    "text, objects",
    [
        # parts of the holder placed against its parts: where on the holder, not where anything is
        ("A cottage with green shutters beside the windows.", {"cottage"}),
        ("A chapel with a small chimney on the roof.", {"chapel"}),
        # a side of it opens the list too; what a building is built of is a part of it
        ("A villa with a white front, green doors and red bricks around the windows.", {"villa"}),
    ],
)
def test_a_part_takes_the_phrase_that_places_it_on_its_holder_along(text, objects):
    ir, sink = compile_text(text)
    assert {o.noun for o in ir.objects} == objects
    assert ir.relations == [] and ir.room is None
    assert "nlp-part" in codes(sink)


def test_a_companion_placed_by_a_part_of_its_holder_stays_by_the_holder():
    ir, sink = compile_text("A farmhouse with a wooden bench under the big window.")
    assert triples(ir) == {("bench", "beside", ("farmhouse",))} and ir.room is None
    assert "nlp-part" in codes(sink)


def test_a_phrase_after_a_part_with_a_landmark_of_its_own_places_the_holder():
    got = triples(compile_text("A shed with a tin roof under an old walnut tree.")[0])
    assert ("shed", "under", ("walnut tree",)) in got, got


@pytest.mark.parametrize(
    "text, placed, expected",
    [
        # the place that went placed the block's nouns: the next block's relation is its own
        ("A jogger on a road, a pine forest in the background.", {"jogger"}, set()),
        ("Two nuns in an alley, an old tower on the right.", {"nun"}, {("tower", "on_right", ())}),
        (
            "A tractor and a trailer on a dirt road, a barn on the left.",
            {"tractor", "trailer"},
            {("barn", "on_left", ())},
        ),
        # nor are they supporters of the block before
        ("A bench on the left, three pigeons in the park.", {"pigeon"}, {("bench", "on_left", ())}),
        ("A woman in front of a fountain and a boy in the street.", {"boy"}, {("woman", "in_front_of", ("fountain",))}),
    ],
)
def test_nouns_a_place_that_went_placed_take_no_later_relation(text, placed, expected):
    ir, sink = compile_text(text)
    related = {d for d, _, s in triples(ir)} | {n for _, _, s in triples(ir) for n in s}
    assert placed <= {o.noun for o in ir.objects}
    assert not placed & related
    assert expected <= triples(ir)
    assert "nlp-place" in codes(sink)


@pytest.mark.parametrize(
    "text, people, expected",
    [
        # each outfit is its wearer's, the predicate after the last of them all of theirs
        (
            "A boy in a green anorak and a girl in a yellow scarf are waiting at the gate.",
            {"boy", "girl"},
            {("boy", "at", ("gate",)), ("girl", "at", ("gate",))},
        ),
        (
            "An old man in a brown coat and his wife in a grey cardigan sitting on a sofa.",
            {"man", "wife"},
            {("man", "on", ("sofa",)), ("wife", "on", ("sofa",))},
        ),
        (
            "A waiter in a white shirt, a cook in an apron and two guests standing behind the counter.",
            {"waiter", "cook", "guest"},
            {("waiter", "behind", ("counter",)), ("cook", "behind", ("counter",)), ("guest", "behind", ("counter",))},
        ),
        # the last person need not be dressed
        (
            "A woman in a long skirt and a child are walking beside a fence.",
            {"woman", "child"},
            {("woman", "beside", ("fence",)), ("child", "beside", ("fence",))},
        ),
    ],
)
def test_people_dressed_one_by_one_share_the_predicate_after_them(text, people, expected):
    ir, sink = compile_text(text)
    assert expected <= triples(ir)
    assert people <= {o.noun for o in ir.objects}
    assert not any(s for _, _, s in triples(ir) if set(s) & {"anorak", "scarf", "coat", "cardigan", "apron"})


@pytest.mark.parametrize(
    "text, alone, other",
    [
        # a singular verb is the last person's alone
        ("A man in a black coat and a woman in a red dress is dancing on the stage.", "man", "woman"),
        # a pronoun names one of them
        ("A girl in a blue pullover and a boy in a cap standing behind her.", "girl", "boy"),
    ],
)
def test_a_singular_verb_or_a_pronoun_keeps_the_predicate_to_the_last(text, alone, other):
    ir, _ = compile_text(text)
    assert any(d == other for d, _, _ in triples(ir))
    assert not any(d == alone for d, _, _ in triples(ir))


@pytest.mark.parametrize(
    "text, unplaced, expected",
    [
        # a list closed by "and", then a comma: the relation after it is the next item's
        (
            "A lounge with leather sofas and armchairs, a grand piano on the right.",
            {"sofa", "armchair"},
            {("piano", "on_right", ())},
        ),
        ("A barn and two sheds, a tractor on the left.", {"barn", "shed"}, {("tractor", "on_left", ())}),
        # items with places of their own after a bare one: the bare one has none
        (
            "A study with a bookcase, a globe on the desk and a rug under the chair.",
            {"bookcase"},
            {("globe", "on", ("desk",)), ("rug", "under", ("chair",))},
        ),
    ],
)
def test_a_relation_after_a_comma_is_its_own_items_not_the_whole_lists(text, unplaced, expected):
    ir, _ = compile_text(text)
    assert expected <= triples(ir)
    assert unplaced <= {o.noun for o in ir.objects}
    assert not any(d in unplaced for d, _, _ in triples(ir))


@pytest.mark.parametrize(
    "text, shared",
    [
        # no comma between the list and its relation: the whole list shares it
        ("Pebbles, shells and driftwood on the sand.", {"pebble", "shell", "driftwood"}),
        ("A spoon and a fork on the napkin and a cup on the saucer.", {"spoon", "fork"}),
    ],
)
def test_a_list_right_before_its_relation_still_shares_it(text, shared):
    ir, _ = compile_text(text)
    assert shared <= {d for d, _, _ in triples(ir)}


@pytest.mark.parametrize(
    "text, expected",
    [
        ("Hikers in shorts and caps standing in front of a hut.", ("hiker", "in_front_of", ("hut",))),
        ("A lifeguard in red shorts is sitting on a tower.", ("lifeguard", "on", ("tower",))),
    ],
)
def test_a_garment_named_in_the_plural_is_worn_not_its_singular(text, expected):
    # "shorts" is one garment; its singular "short" (a short circuit, a short film) is none
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    assert "nlp-place" not in codes(sink)
    assert any("'shorts'" in d.message for d in sink.items)


@pytest.mark.parametrize(
    "text, expected",
    [
        # written in lower case, as many descriptions are
        ("close-up of a kitten on a cushion.", {("kitten", "on", ("cushion",))}),
        ("close-up of a teapot on a tray .", {("teapot", "on", ("tray",))}),
    ],
)
def test_a_hyphened_framing_noun_opening_the_text_is_one_noun(text, expected):
    # a lower-case "close" opening the sentence is read as an adverb: the noun would be "up"
    ir, sink = compile_text(text)
    assert expected <= triples(ir)
    assert "up" not in {o.noun for o in ir.objects}
    assert any(d.code == "nlp-frame" and "'close-up'" in d.message for d in sink.items)


@pytest.mark.parametrize(
    "text, noun, relation, measure",
    [
        ("a row of parked bicycles beside a fence .", "bicycle", ("bicycle", "beside", ("fence",)), "row"),
        ("a group of smiling tourists on a bridge .", "tourist", ("tourist", "on", ("bridge",)), "group"),
    ],
)
def test_a_participle_before_the_noun_after_of_is_its_modifier(text, noun, relation, measure):
    # "of parked bicycles": the noun phrase after "of" opens with its participle
    ir, sink = compile_text(text)
    assert relation in triples(ir)
    assert {o.noun for o in ir.objects} == {noun, relation[2][0]}
    assert not any(f"'{measure}'" in d.message for d in sink.warnings)


@pytest.mark.parametrize(
    "text",
    [
        "a farmhouse with a bench in front of the door .",
        "a chapel with a bell above the entrance .",
        "a barn with a ladder under the window .",
        "the front of a red barn with a tractor beside the door .",
    ],
)
def test_a_door_named_after_a_buildings_with_is_the_buildings_no_room(text):
    # the building comes with what stands at its own door or window: an outdoor scene
    ir, _ = compile_text(text)
    assert ir.room is None


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A girl stands in the backyard of a cottage.", ("girl", "beside", ("cottage",))),
        ("A cat sits in the shadow of the van.", ("cat", "beside", ("van",))),
        ("A dog dozes in the shade of an old oak.", ("dog", "beside", ("oak",))),
    ],
)
def test_in_a_place_or_shade_of_a_thing_is_by_that_thing_not_inside_it(text, expected):
    # the yard, the shadow, the shade are no objects: what is in them is by the thing they are of
    got = triples(compile_text(text)[0])
    assert expected in got, got
    assert not any(r == "in" for _, r, _ in got), got


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A lighthouse stands on a steep cliff.", ("lighthouse", "on", ("cliff",))),
        ("A fisherman's hut on a tiny island.", ("hut", "on", ("island",))),
    ],
)
def test_a_cliff_or_an_island_is_a_ground_things_stand_on(text, expected):
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    assert "place" not in " ".join(d.message for d in sink.items)


@pytest.mark.parametrize(
    "text, expected",
    [
        # what stands by someone on the grass stands on the grass too: the side phrase is theirs
        ("A boy lying on the lawn next to his bicycle.", ("boy", "beside", ("bicycle",))),
        ("A dog on the carpet in front of the fireplace.", ("dog", "in_front_of", ("fireplace",))),
        # a building stands on no lawn: the lawn is in front of it
        ("Two men on a lawn in front of a farmhouse.", ("lawn", "in_front_of", ("farmhouse",))),
    ],
)
def test_a_side_phrase_after_a_ground_places_what_stands_on_it_unless_a_building(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)


@pytest.mark.parametrize(
    "text, heap, triple",
    [
        ("Two kids in front of a big pile of wood.", "pile", ("kid", "in_front_of", ("pile",))),
        ("A heap of sand beside a cement mixer.", "heap", ("heap", "beside", ("cement mixer",))),
    ],
)
def test_a_heap_of_a_stuff_is_the_heap(text, heap, triple):
    ir, _ = compile_text(text)
    assert heap in {o.noun for o in ir.objects}
    assert triple in triples(ir)


def test_a_pile_of_things_is_the_things():
    ir, _ = compile_text("A pile of old crates behind the garage.")
    assert ("crate", "behind", ("garage",)) in triples(ir)


@pytest.mark.parametrize(
    "text, thing, place",
    [
        ("Some old tyres are lying behind the shed.", "tyre", None),
        ("Tourists in front of a cathedral in Tyre.", "cathedral", "tyre"),
    ],
)
def test_a_named_place_is_a_place_only_when_the_text_names_it(text, thing, place):
    ir, sink = compile_text(text)
    nouns = {o.noun for o in ir.objects}
    assert thing in nouns
    if place is None:
        assert ("tyre", "behind", ("shed",)) in triples(ir)
    else:
        assert place not in nouns and "nlp-place" in codes(sink)


@pytest.mark.parametrize(
    "text, noun, attrs",
    [
        ("A tall, grey, 20 story building with flags in front.", "building", {"color": "grey"}),
        ("An old, 12-storey hotel.", "hotel", {}),
    ],
)
def test_a_measure_after_comma_separated_adjectives_is_one_thing(text, noun, attrs):
    ir, _ = compile_text(text)
    (obj,) = [o for o in ir.objects if o.noun == noun]
    assert obj.count == 1
    assert all(getattr(obj.attributes, k) == v for k, v in attrs.items())
    if "flags" in text:
        assert ("flag", "in_front_of", (noun,)) in triples(ir)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A toddler perched on his uncle's shoulders beside a pond.", {("toddler", "on", ("uncle",))}),
        ("A little boy asleep on the old woman's lap.", {("boy", "on", ("woman",))}),
        ("A puppy cradled in the farmer's arms.", {("puppy", "beside", ("farmer",))}),
    ],
)
def test_a_body_part_of_a_named_person_is_a_relation_to_that_person(text, expected):
    ir, sink = compile_text(text)
    assert expected <= triples(ir)
    assert "nlp-body-owner" in codes(sink) and "nlp-body" not in codes(sink)


def test_a_body_part_of_a_thing_is_still_no_owner():
    ir, sink = compile_text("A fly sits on the chair's leg.")
    assert "chair" not in {o.noun for o in ir.objects}
    assert "nlp-body-owner" not in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "A father carrying his son on his back next to a barn.",
            {("father", "beside", ("barn",)), ("son", "beside", ("father",))},
        ),
        (
            "A grandmother with a baby on her knees on a sofa.",
            {("grandmother", "on", ("sofa",))},
        ),
        (
            "A girl holding a lamb in her arms in front of a stable.",
            {("girl", "in_front_of", ("stable",)), ("lamb", "beside", ("girl",))},
        ),
    ],
)
def test_a_phrase_after_the_holders_own_body_part_places_the_holder(text, expected):
    ir, _ = compile_text(text)
    assert expected <= triples(ir)


@pytest.mark.parametrize(
    "text, person, expected",
    [
        ("Five pupils standing in a row on the steps of a school.", "pupil", ("pupil", "on", ("steps",))),
        ("Some pilgrims waiting in a queue beside a gate.", "pilgrim", ("pilgrim", "beside", ("gate",))),
        ("Six scouts sitting in a circle around a campfire.", "scout", ("scout", "around", ("campfire",))),
    ],
)
def test_a_formation_people_stand_in_is_no_object_and_the_next_phrase_places_them(text, person, expected):
    ir, sink = compile_text(text)
    nouns = {o.noun for o in ir.objects}
    assert not {"row", "queue", "circle"} & nouns
    assert expected in triples(ir)
    assert "nlp-formation" in codes(sink)


def test_a_row_of_things_is_still_the_things():
    ir, sink = compile_text("A row of bikes in front of a shop.")
    assert ("bike", "in_front_of", ("shop",)) in triples(ir)
    assert "nlp-formation" not in codes(sink)


def test_a_row_named_as_a_place_of_seats_is_kept():
    ir, sink = compile_text("A boy with a red scarf is sitting in the last row.")
    assert "nlp-formation" not in codes(sink)
    assert ("boy", "in", ("row",)) in triples(ir)


@pytest.mark.parametrize(
    "text",
    [
        "a round table, two stools and a vase",
        "a dining room with a round table and a sideboard",
        "a patio with a round table and a parasol",
    ],
)
def test_round_before_a_noun_is_its_shape_not_around(text):
    # "a round table": the shape word inside a noun phrase is no preposition, so nothing is around it
    ir, sink = compile_text(text)
    assert not [t for t in triples(ir) if t[1] == "around"]
    assert "table" in counts(ir)
    assert not [d for d in sink.items if "around" in d.message]


@pytest.mark.parametrize(
    "text, noun, placed",
    [
        (
            "a pharmacy with a counter opposite the door and posters on the walls",
            "pharmacy",
            ("poster", "on", ("wall",)),
        ),
        ("a busy restaurant with a piano in the far corner", "restaurant", ("piano", "in", ("corner",))),
        ("a bakery with a long counter along the left wall", "bakery", ("counter", "against", ("wall_left",))),
    ],
)
def test_a_building_with_things_placed_at_its_walls_is_the_room(text, noun, placed):
    # the with-list places things against the walls, corners, floor or ceiling: the text is inside
    ir, _ = compile_text(text)
    assert ir.room is not None and ir.room.noun == noun
    assert noun not in counts(ir)
    assert placed in triples(ir)


@pytest.mark.parametrize(
    "text, noun",
    [
        ("A shop with grey walls and a bicycle.", "shop"),  # its walls are what it has, nothing placed there
        ("A cat sleeps beside a bakery with a poster on the wall.", "bakery"),  # a landmark
    ],
)
def test_a_building_whose_walls_are_only_named_stays_an_object(text, noun):
    ir, _ = compile_text(text)
    assert counts(ir).get(noun) == 1


@pytest.mark.parametrize(
    "text, holder, wall, held",
    [
        ("Two tins stand on a rack against the right wall.", "rack", "wall_right", "tin"),
        ("a kitchen with plates in a cupboard along the back wall", "cupboard", "wall_back", "plate"),
        ("There are folders on a shelf against the wall.", "shelf", "wall", "folder"),
    ],
)
def test_against_a_wall_after_a_things_holder_places_the_holder(text, holder, wall, held):
    # what stands on a top or in a container touches no wall: its holder stands against it
    ir, _ = compile_text(text)
    got = triples(ir)
    assert (holder, "against", (wall,)) in got
    assert not [t for t in got if t[0] == held and t[1] == "against"]


def test_leaning_against_a_wall_after_a_holder_stays_the_things_own():
    ir, _ = compile_text("A framed photo on the dresser is leaning against the wall.")
    assert ("photo", "against", ("wall",)) in triples(ir)


@pytest.mark.parametrize(
    "text, held, relation, subject",
    [
        (
            "Three sailing boats in a little harbour with a red lighthouse behind them.",
            "lighthouse",
            "behind",
            "sailing boat",
        ),
        ("An old bench on a quiet street with a lamp post next to it.", "lamp post", "beside", "bench"),
        ("A fisherman in the old harbour with a net beside him.", "net", "beside", "fisherman"),
    ],
)
def test_it_after_with_and_a_place_is_the_clause_subject(text, held, relation, subject):
    # the place before "with" sets the scene; "it" / "them" is what stands there, and the held
    # thing keeps its own relation to it instead of handing it to the subject
    ir, sink = compile_text(text)
    assert "nlp-place" in codes(sink) and "nlp-pronoun" not in codes(sink)
    assert (held, relation, (subject,)) in triples(ir)
    assert not any(d == subject and s == (subject,) for d, _, s in triples(ir))


@pytest.mark.parametrize(
    "text, expected, counted",
    [
        ("A goat in front of a three metre high fence.", ("goat", "in_front_of", ("fence",)), ("fence", 1)),
        ("Two 4 m long canoes on the lake shore.", None, ("canoe", 2)),
    ],
)
def test_a_size_before_a_noun_is_no_object_and_no_count(text, expected, counted):
    ir, sink = compile_text(text)
    assert expected is None or expected in triples(ir)
    assert counts(ir)[counted[0]] == counted[1]
    assert "nlp-non-physical" not in codes(sink)  # no 'metre' object left out


@pytest.mark.parametrize(
    "text, noun, colour",
    [
        ("The wardrobe is painted ivory.", "wardrobe", "ivory"),
        ("The old armchair is navy.", "armchair", "navy"),
        ("The bench in the hall is painted olive green.", "bench", "olive"),
    ],
)
def test_a_colour_word_read_as_a_noun_after_a_linking_verb_is_the_subjects_colour(text, noun, colour):
    # "painted ivory" made an object 'ivory'; "is navy" dropped 'navy' as no physical object
    ir, sink = compile_text(text)
    assert counts(ir) == {noun: 1}
    (obj,) = ir.objects
    assert obj.attributes.color == colour


def test_a_colour_word_that_names_a_thing_after_another_verb_stays_a_thing():
    ir, _ = compile_text("A waiter is carrying cream and a cake.")
    assert {"cream", "cake", "waiter"} <= set(counts(ir))


@pytest.mark.parametrize(
    "text, expected, person",
    [
        # "it" after the with list of the landmark, the subject a person: the landmark's
        ("A cook is standing behind a bar with glasses on it.", ("glass", "on", ("bar",)), "cook"),
        ("A nurse waits next to a trolley with a tray on it.", ("tray", "on", ("trolley",)), "nurse"),
        # "it" in a later sentence: the person's landmark, not the person
        ("A student sits at the bench. On it is a notebook.", ("notebook", "on", ("bench",)), "student"),
    ],
)
def test_it_names_no_person(text, expected, person):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert expected in got
    assert not any(s == (person,) and r == expected[1] for _, r, s in got)


def test_it_after_with_and_a_thing_still_names_the_clause_subject():
    # the coat rack, not the door (the subject is a thing, which "it" may name)
    ir, _ = compile_text("A hat stand is by the gate with a scarf hanging on it.")
    assert ("scarf", "on", ("hat stand",)) in triples(ir)


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "a wide bench with mugs , spoons and a kettle on it .",
            {("mug", "on", ("bench",)), ("spoon", "on", ("bench",)), ("kettle", "on", ("bench",))},
        ),
        (
            "a pupil is sitting at a desk with pencils and a ruler on it .",
            {("pencil", "on", ("desk",)), ("ruler", "on", ("desk",)), ("pupil", "at", ("desk",))},
        ),
        (
            "A towel rail stands by the shower with two towels and a robe hanging on it.",
            {("towel", "on", ("towel rail",)), ("robe", "on", ("towel rail",))},
        ),
    ],
)
def test_it_that_ends_a_with_list_is_what_the_list_is_with(text, expected):
    # "and Z on it" after "with X, Y": "it" is the holder, and X and Y are on it too
    ir, sink = compile_text(text)
    assert expected <= triples(ir)
    assert "nlp-pronoun" not in codes(sink)


def test_a_side_of_it_after_a_with_list_is_not_shared_by_the_list():
    # beside the armchair; the cushions the armchair came with are still on it
    ir, _ = compile_text("an armchair with two cushions and a lamp next to it .")
    got = triples(ir)
    assert ("lamp", "beside", ("armchair",)) in got
    assert ("cushion", "on", ("armchair",)) in got


@pytest.mark.parametrize(
    "text, expected, noun",
    [
        ("a woman on a scooter riding past a row of shops .", ("woman", "on", ("scooter",)), "scooter"),
        ("a girl on a tricycle riding past a kiosk .", ("girl", "on", ("tricycle",)), "tricycle"),
        ("A coat stand is by the stairs with a shawl hanging on it.", ("shawl", "on", ("coat stand",)), "shawl"),
    ],
)
def test_an_ing_word_after_a_thing_before_a_preposition_is_a_verb(text, expected, noun):
    # not the head of a compound "motorbike riding" (non-physical, left out with its relation)
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    assert noun in counts(ir)
    assert "nlp-non-physical" not in codes(sink)


@pytest.mark.parametrize("text, noun", [("a brick building behind the church .", "brick building")])
def test_an_ing_noun_the_catalog_models_stays_a_noun(text, noun):
    ir, _ = compile_text(text)
    assert (noun, "behind", ("church",)) in triples(ir)


def test_a_word_its_own_adjective_describes_is_a_noun_not_a_verb():
    # "woven bags" with "bags" read as a verb: the bags were lost with their relation
    ir, _ = compile_text("striped ponchos and woven bags hanging on a wire above the counter .")
    got = triples(ir)
    assert ("bag", "on", ("wire",)) in got and ("poncho", "on", ("wire",)) in got


@pytest.mark.parametrize(
    "text, holder, place, held",
    [
        (
            "a writing desk with a lamp and a radio next to the window .",
            "writing desk",
            ("beside", ("window",)),
            {"lamp", "radio"},
        ),
        (
            "an armchair with a cushion and a blanket in front of the fireplace .",
            "armchair",
            ("in_front_of", ("fireplace",)),
            {"cushion", "blanket"},
        ),
    ],
)
def test_a_side_after_a_with_list_of_small_things_is_the_holders(text, holder, place, held):
    # the last thing the holder carries does not stand by the window alone: the holder does
    ir, _ = compile_text(text)
    got = triples(ir)
    assert (holder, *place) in got
    assert {d for d, r, s in got if r == "on" and s == (holder,)} == held


def test_a_side_after_a_with_list_to_what_fits_on_the_holder_stays_the_things():
    # a vase fits on the counter: the jug may well stand by it there
    ir, _ = compile_text("a counter with a bowl and a jug next to the vase .")
    assert ("jug", "beside", ("vase",)) in triples(ir)


@pytest.mark.parametrize(
    "text, expected, person",
    [
        ("a fisherman with a bucket full of crabs .", ("crab", "in", ("bucket",)), "fisherman"),
        ("a sideboard with a vase filled with tulips .", ("tulip", "in", ("vase",)), "sideboard"),
        ("a girl with a basket full of eggs is standing at the gate .", ("egg", "in", ("basket",)), "girl"),
    ],
)
def test_full_of_after_a_with_companion_fills_the_companion(text, expected, person):
    # not the first holder: the crabs are in the bucket, not by the fisherman
    ir, _ = compile_text(text)
    got = triples(ir)
    assert expected in got
    assert not any(d == expected[0] and s == (person,) for d, _, s in got)


@pytest.mark.parametrize(
    "text, aloft, standing",
    [
        ("a laundry room with a washing machine , a dryer and a shelf above the sink .", "shelf", {"washing machine"}),
        ("a wardrobe , a bed and a lamp above the nightstand .", "lamp", {"wardrobe", "bed"}),
    ],
)
def test_floor_standing_things_listed_with_things_in_the_air_are_not_in_the_air(text, aloft, standing):
    # the list's last item is above it; furniture listed before it is not held in the air with it
    ir, sink = compile_text(text)
    got = triples(ir)
    above = {d for d, r, _ in got if r == "above"}
    assert aloft in above and not (standing & above)
    assert "nlp-implausible" in codes(sink)


def test_things_that_may_hang_listed_above_a_thing_all_stay_above_it():
    ir, sink = compile_text("a lantern and a fan above the dining table .")
    got = triples(ir)
    assert {("lantern", "above", ("dining table",)), ("fan", "above", ("dining table",))} <= got
    assert "nlp-implausible" not in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("a lorry loaded with crates in front of the warehouse .", ("crate", "on", ("lorry",))),
        ("a trolley full of suitcases .", ("suitcase", "on", ("trolley",))),
        ("a bucket full of shells .", ("shell", "in", ("bucket",))),
    ],
)
def test_full_of_or_loaded_with_holds_on_or_in_never_around(text, expected):
    # 'loaded with' / 'full of' never stand the things around what has no top for them
    ir, _ = compile_text(text)
    got = triples(ir)
    assert expected in got
    assert not any(d == expected[0] and r in ("around", "beside") for d, r, _ in got)


def test_a_vehicle_full_of_people_keeps_them_by_it():
    # people are not stood on a vehicle's roof
    ir, _ = compile_text("a minibus full of pupils .")
    assert not any(d == "pupil" and r == "on" for d, r, _ in triples(ir))


@pytest.mark.parametrize(
    "text, held, person, passed",
    [
        ("a porter carrying a suitcase through the gate .", "suitcase", "porter", "gate"),
        ("an old woman carrying a bucket past a fountain .", "bucket", "woman", "fountain"),
    ],
)
def test_what_one_carries_something_through_or_past_is_not_carried(text, held, person, passed):
    # the place passed stays unrelated, its phrase reported; only the suitcase is carried
    ir, sink = compile_text(text)
    got = triples(ir)
    assert (held, "beside", (person,)) in got
    assert passed in counts(ir) and not any(passed in (d, *s) for d, _, s in got)
    assert "nlp-unknown-relation" in codes(sink)


@pytest.mark.parametrize(
    "text, holder",
    [
        ("a pond with ducks in the foreground and high mountains in the background .", "pond"),
        ("a hut with a fence in front and a forest in the background .", "hut"),
    ],
)
def test_a_region_of_a_place_that_ends_a_with_list_is_not_the_holders(text, holder):
    # the mountains set the scene and leave; their region does not move the pond to the back
    ir, sink = compile_text(text)
    assert not any(d == holder for d, _, _ in triples(ir))
    assert "nlp-place" in codes(sink)


def test_a_region_after_a_bare_list_and_a_place_is_still_the_lists():
    ir, _ = compile_text("bushes , stones and a cloudy sky in the background .")
    assert {("bush", "in_background", ()), ("stone", "in_background", ())} <= triples(ir)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("toddlers sitting on the floor of a kindergarten around a teacher .", ("toddler", "on", ("floor",))),
        ("two volunteers and some kids with crayons at a table in a kindergarten .", ("kid", "at", ("table",))),
    ],
)
def test_a_kindergarten_with_people_in_it_is_the_room(text, expected):
    # WordNet's kindergarten is its group of children: it was no physical object, and its floor none
    ir, sink = compile_text(text)
    assert ir.room is not None and ir.room.noun == "kindergarten"
    assert expected in triples(ir)
    assert "nlp-non-physical" not in codes(sink)


@pytest.mark.parametrize(
    "text, noun, count",
    [
        ("Three rocking chairs stand on the veranda.", "rocking chair", 3),
        ("Two sleeping bags lie in the tent.", "sleeping bag", 2),
        ("A frying pan hangs above the stove.", "frying pan", 1),
    ],
)
def test_an_ing_word_before_a_noun_makes_the_compound_wordnet_knows_and_keeps_the_count(text, noun, count):
    # the model read "rocking" as the sentence's verb after "three" (the count was lost: x3 for
    # "two"), and "a sleeping bag" was a bag
    ir, _ = compile_text(text)
    assert counts(ir).get(noun) == count


def test_an_ing_word_before_a_noun_wordnet_has_no_compound_for_describes_it():
    ir, _ = compile_text("Two sleeping cats lie on the sofa.")
    assert counts(ir).get("cat") == 2


@pytest.mark.parametrize(
    "text, holder, held",
    [
        ("In the guest room, a sofa stands with a small lamp on each side.", "sofa", "lamp"),
        ("A wide bed is placed with a chair on either side.", "bed", "chair"),
    ],
)
def test_a_verb_between_the_holder_and_with_keeps_both_sides_the_holders(text, holder, held):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert (held, "left_of", (holder,)) in got
    assert (held, "right_of", (holder,)) in got


@pytest.mark.parametrize(
    "text, expected, absent",
    [
        ("A cupboard stands with a vase on top.", ("vase", "on", ("cupboard",)), None),
        # a landmark named: the held noun is placed by it, the subject has no part in it
        ("A boy stands with a kite beside the fence.", None, ("kite", "beside", ("boy",))),
    ],
)
def test_a_stand_in_after_a_verb_and_with_is_the_subjects(text, expected, absent):
    got = triples(compile_text(text)[0])
    assert expected is None or expected in got
    if absent is not None:
        assert absent not in got


@pytest.mark.parametrize(
    "text, person, surface",
    [
        ("The lecturer is writing on the whiteboard.", "lecturer", "whiteboard"),
        ("An old painter paints on a large canvas.", "painter", "canvas"),
        ("A pupil quickly scribbles on the chalkboard.", "pupil", "chalkboard"),
    ],
)
def test_who_writes_on_a_surface_stands_before_it_not_on_it(text, person, surface):
    got = triples(compile_text(text)[0])
    assert (person, "on", (surface,)) not in got
    assert (person, "in_front_of", (surface,)) in got


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A little boy is drawing on the floor.", ("boy", "on", ("floor",))),  # where he kneels
        ("A mural painted on the wall.", ("mural", "on", ("wall",))),  # what is on it
    ],
)
def test_on_a_ground_or_after_a_passive_of_writing_stays_on(text, expected):
    assert expected in triples(compile_text(text)[0])


@pytest.mark.parametrize(
    "text, them, placed",
    [
        ("There is a low counter with stools, and two men sitting on them.", "stool", "man"),
        ("A round table with chairs, and guests sitting at them.", "chair", "guest"),
    ],
)
def test_them_after_a_with_list_in_an_earlier_block_is_the_lists_plural(text, them, placed):
    ir, sink = compile_text(text)
    assert any(d == placed and s and s[0] == them for d, _, s in triples(ir))
    assert "nlp-pronoun" not in codes(sink)


@pytest.mark.parametrize(
    "text, noun, key, value",
    [
        ("A pan hangs above the sink. It is copper.", "pan", "material", "copper"),
        ("A stool stands by the bar. It is green.", "stool", "color", "green"),
        ("Three vases stand on the sill. They are white.", "vase", "color", "white"),
    ],
)
def test_a_colour_or_material_said_of_a_pronoun_is_its_antecedents(text, noun, key, value):
    ir, sink = compile_text(text)
    assert counts(ir)[noun] >= 1
    assert [getattr(o.attributes, key) for o in ir.objects if o.noun == noun] == [value]
    assert len(ir.objects) == 2  # no object of its own for "it"


def test_a_colour_said_of_it_with_nothing_before_is_reported():
    ir, sink = compile_text("It is blue.")
    assert "nlp-pronoun" in codes(sink)


@pytest.mark.parametrize(
    "text, expected, absent",
    [
        # what is written is no thing: the writer stands before the surface
        ("The tutor is writing a question on the whiteboard.", ("tutor", "in_front_of", ("whiteboard",)), None),
        # a thing written or drawn is on the surface, its writer not
        ("A clerk writes a letter on the counter.", ("letter", "on", ("counter",)), ("clerk", "on", ("counter",))),
    ],
)
def test_what_is_written_between_the_verb_and_on_decides_who_is_on_the_surface(text, expected, absent):
    got = triples(compile_text(text)[0])
    assert expected in got
    if absent is not None:
        assert absent not in got


@pytest.mark.parametrize(
    "text, expected",
    [
        ("The wooden bench is parallel to the garden table.", ("bench", "parallel_to", ("garden table",))),
        ("A kayak lies parallel with the jetty.", ("kayak", "parallel_to", ("jetty",))),
        ("The desk stands perpendicular to the sofa.", ("desk", "perpendicular_to", ("sofa",))),
        ("A ladder lies at right angles to the fence.", ("ladder", "perpendicular_to", ("fence",))),
        ("The bed is parallel to the back wall.", ("bed", "parallel_to", ("wall_back",))),
        ("The kitten jumped off the armchair.", ("kitten", "off", ("armchair",))),
        ("A spoon has fallen off the tray.", ("spoon", "off", ("tray",))),
    ],
)
def test_parallel_perpendicular_and_off_are_relations(text, expected):
    """They were reported as phrases no relation has ("parallel to the bench") and placed without."""
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    assert "nlp-unknown-relation" not in codes(sink)


@pytest.mark.parametrize(
    "text, noun",
    [
        ("The girl took off her scarf and sat on the stool.", "scarf"),
        ("A boy puts on a jacket next to the bed.", "jacket"),
    ],
)
def test_a_phrasal_verbs_particle_is_no_relation_and_no_unknown_phrase(text, noun):
    """ "took off her scarf": the scarf is what she took off, not where she is; nothing to report."""
    ir, sink = compile_text(text)
    assert not any(noun in sups for _, _, sups in triples(ir))
    assert not any(dep == "girl" and rel == "off" for dep, rel, _ in triples(ir))
    assert "nlp-unknown-relation" not in codes(sink)


def test_the_first_part_of_a_hyphenated_word_is_no_relation():
    ir, sink = compile_text("An off-white armchair stands beside the lamp.")
    assert triples(ir) == {("armchair", "beside", ("lamp",))}
    assert not [d for d in sink.items if "off" in d.message]
