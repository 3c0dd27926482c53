"""English front end on descriptions as people write them: own sentences of the
kinds the external sets show, each a mechanism that failed before."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, counts, triples


@pytest.mark.parametrize(
    "text, expected",
    [
        # the verb "contain" says inside, whatever the holder's model
        ("The backpack contains a laptop.", ("laptop", "in", ("backpack",))),
        # a passive whose active verb is no phrase of the relation keeps the roles
        ("The hamster is enclosed by the cage.", ("hamster", "in", ("cage",))),
        ("The fence is beyond the barn.", ("fence", "behind", ("barn",))),
        ("The lantern is attached to the tent.", ("lantern", "on", ("tent",))),
        ("The bucket is down from the shelf.", ("bucket", "under", ("shelf",))),
        ("A goat stands among the trees.", ("goat", "between", ("tree", "tree"))),
    ],
)
def test_phrases_people_use_for_the_relations(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)


def test_surrounded_by_still_swaps_the_roles():
    ir, _ = compile_text("A round table surrounded by four stools.")
    assert triples(ir) == {("stool", "around", ("table",))}


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "A woman in a yellow raincoat and green boots waits in front of the lamppost.",
            {("woman", "in_front_of", ("lamppost",))},
        ),
        ("A man wearing a cap and a striped scarf is sitting on the bench.", {("man", "on", ("bench",))}),
        ("A boy with a blue sweater stands beside the bicycle.", {("boy", "beside", ("bicycle",))}),
    ],
)
def test_clothes_people_wear_are_not_objects_and_the_relation_is_the_wearers(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert not any(o.noun in ("raincoat", "boot", "cap", "scarf", "sweater") for o in ir.objects)
    assert "nlp-worn" in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A bedside table with a small lamp.", {("lamp", "on", ("bedside table",))}),
        ("A dining table with six chairs.", {("chair", "around", ("dining table",))}),
        ("A writing desk with a stool.", {("stool", "beside", ("writing desk",))}),
        ("A basket with three oranges.", {("orange", "in", ("basket",))}),
    ],
)
def test_with_companions_stand_on_top_only_when_they_fit(text, expected):
    ir, _ = compile_text(text)
    assert triples(ir) == expected


@pytest.mark.parametrize(
    "text, part",
    [
        ("A cottage with a thatched roof stands by the pond.", "roof"),
        ("A teapot with a broken handle is on the shelf.", "handle"),
        ("A scarecrow with outstretched arms stands in the field.", "arm"),
    ],
)
def test_with_parts_are_not_objects(text, part):
    ir, sink = compile_text(text)
    assert part not in counts(ir)
    assert "nlp-part" in codes(sink)
    assert len(ir.relations) <= 1 and all(r.relation != "on" or part not in r.dependent for r in ir.relations)


@pytest.mark.parametrize(
    "text, frame",
    [
        ("Close-up photo of a workbench with a vice.", "photo"),
        ("Wide view of a garage with a car and a bicycle beside it.", "view"),
        ("Two children on a sofa are waving at the camera.", "camera"),
        # modifiers before the framing noun, a relation word among them
        ("Backlit photograph of a lighthouse in the mist, with rocks to its right.", "photograph"),
        ("indoor photo of a hall with a blue rug.", "photo"),
        ("Outside shot of a barn with two tractors in front of it.", "shot"),
        # the parse hangs the framing noun on a later verb
        ("photo of a gym with some boys sitting on benches, others running along the wall.", "photo"),
    ],
)
def test_framing_nouns_are_not_objects(text, frame):
    ir, sink = compile_text(text)
    assert frame not in {o.noun.split()[-1] for o in ir.objects}
    assert not any(frame in r.supporters for r in ir.relations)
    assert "nlp-frame" in codes(sink)
    assert ir.objects  # what the frame shows is still there


@pytest.mark.parametrize(
    "text, expected",
    [
        ("a drawing of an owl on the wall.", {("drawing", "on", ("wall",))}),
        ("A painting of three ships on the back wall.", {("painting", "on", ("wall_back",))}),
    ],
)
def test_a_picture_of_something_on_a_wall_is_the_picture_on_the_wall(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert "nlp-depicted" in codes(sink) and "nlp-frame" not in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("one boy is a bit tired, lying on the bench.", {("boy", "on", ("bench",))}),
        ("The lamp is a tad too bright, standing on the desk.", {("lamp", "on", ("desk",))}),
        ("a girl with a bit worn-out green scarf sits on the stool.", {("girl", "on", ("stool",))}),
    ],
)
def test_a_bit_before_an_adjective_is_a_degree_not_a_thing(text, expected):
    ir, _ = compile_text(text)
    assert triples(ir) == expected
    assert "bit" not in counts(ir) and "tad" not in counts(ir)


def test_a_picture_in_the_scene_is_an_object():
    ir, sink = compile_text("A picture of a horse hangs above the fireplace.")
    assert ("picture", "above", ("fireplace",)) in triples(ir)
    assert "nlp-frame" not in codes(sink)


@pytest.mark.parametrize(
    "text, phrase",
    [
        ("The marble rolls through the tunnel.", "through the tunnel"),
        ("A ferry crosses slowly across the lake.", "across the lake"),
    ],
)
def test_a_spatial_phrase_without_a_relation_is_a_warning_that_names_it(text, phrase):
    ir, sink = compile_text(text)
    messages = [d.message for d in sink.items if d.code == "nlp-unknown-relation"]
    assert len(messages) == 1 and phrase in messages[0]


@pytest.mark.parametrize(
    "text, noun",
    [
        ("A wrench lies on the workbench.", "wrench"),  # WordNet's commonest wrench is a twist
        ("A kite hangs above the bed.", "kite"),
    ],
)
def test_a_noun_in_a_spatial_relation_takes_its_physical_reading(text, noun):
    ir, sink = compile_text(text)
    assert noun in counts(ir) and len(ir.relations) == 1
    assert "nlp-non-physical" not in codes(sink)


def test_a_non_physical_dependent_leaves_its_supporter_in_the_scene():
    ir, sink = compile_text("Hope is on the table.")
    assert counts(ir) == {"table": 1} and not ir.relations
    assert "nlp-non-physical" in codes(sink) and "nlp-no-objects" not in codes(sink)


def test_an_empty_result_from_a_non_empty_text_is_a_warning():
    ir, sink = compile_text("Joy and hope.")
    assert not ir.objects and "nlp-no-objects" in codes(sink)


@pytest.mark.parametrize("text", ["The the the.", "A a an the."])
def test_repeated_articles_name_no_object(text):
    # the tagger read the last article as a pronoun, which the article before it made a noun 'the'
    ir, sink = compile_text(text)
    assert not ir.objects and "nlp-no-objects" in codes(sink)
