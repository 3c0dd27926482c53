"""English front end: what people wear and what pictures show are no objects, and the sky is the
backdrop (docs/architecture.md §13). Own sentences of the kinds real image descriptions use."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, counts, triples


@pytest.mark.parametrize(
    "text, expected, n",
    [
        # a list of clothes after "with": the coat and the boots are worn, not waiting by the bench;
        # the cap is worn too (the catalog's person is one figure)
        (
            "An old man with a grey cap, a brown coat and black boots is waiting next to the bench.",
            {("man", "beside", ("bench",))},
            {"man": 1, "bench": 1},
        ),
        # the last garment is the subject of the holding verb: the woman holds the umbrella
        (
            "A woman in a green blouse and white trousers is holding an umbrella.",
            {("umbrella", "beside", ("woman",))},
            {"woman": 1, "umbrella": 1},
        ),
        # jewellery is worn like clothes
        (
            "A lady wearing a pearl necklace and silver earrings sits on the sofa.",
            {("lady", "on", ("sofa",))},
            {"lady": 1, "sofa": 1},
        ),
    ],
)
def test_clothes_and_jewellery_are_worn_not_placed(text, expected, n):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert counts(ir) == n
    assert "nlp-worn" in codes(sink)


@pytest.mark.parametrize(
    "text, expected, n",
    [
        # nouns that are not mostly clothes are worn once the text says a person is in them or wears them
        ("A tall woman in a dark cloak waits by the gate.", {("woman", "beside", ("gate",))}, {"woman": 1, "gate": 1}),
        ("A boy in a blue tracksuit sits on the bench.", {("boy", "on", ("bench",))}, {"boy": 1, "bench": 1}),
        (
            "An old man wearing a thin grey cloth is sitting on a stool.",
            {("man", "on", ("stool",))},
            {"man": 1, "stool": 1},
        ),
        # listed after a garment: the hair band is worn too
        (
            "A little girl in a green dress and a yellow hair band stands beside the piano.",
            {("girl", "beside", ("piano",))},
            {"girl": 1, "piano": 1},
        ),
        # a colour word joined by hyphens is one word of the noun phrase, and the participle after it too
        (
            "A tall boy in an orange-and-grey striped jumper with a woolly scarf is standing by the gate.",
            {("boy", "beside", ("gate",))},
            {"boy": 1, "gate": 1},
        ),
        # a cap the person comes with is worn, as a cap the person wears
        (
            "A boy with a brown cap, an orange jumper and white sneakers is standing in front of the bookcase.",
            {("boy", "in_front_of", ("bookcase",))},
            {"boy": 1, "bookcase": 1},
        ),
    ],
)
def test_what_a_person_is_in_or_wears_is_worn(text, expected, n):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert counts(ir) == n
    assert "nlp-worn" in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A man wearing a striped shirt beneath a brown jacket sits on the sofa.", {("man", "on", ("sofa",))}),
        (
            "a woman in a white blouse under a grey cardigan, blue jeans and red boots is sitting at the desk.",
            {("woman", "at", ("desk",))},
        ),
        # after "with", the layer over the last garment is worn though it is only wearable
        (
            "a small boy with a red cap and a blue shirt and a grey vest under a large brown cloth, sitting on a log.",
            {("boy", "on", ("log",))},
        ),
    ],
)
def test_layers_of_worn_clothes_are_no_relation(text, expected):
    ir, _ = compile_text(text)
    assert triples(ir) == expected
    assert set(counts(ir)) == {noun for dep, _, sups in expected for noun in (dep, *sups)}


@pytest.mark.parametrize(
    "text, expected, n",
    [
        ("an old man in a brown coat, a goat and a lamb.", set(), {"man": 1, "goat": 1, "lamb": 1}),
        (
            "a girl in a yellow raincoat, a boy and a puppy are sitting on the sofa.",
            {("boy", "on", ("sofa",)), ("puppy", "on", ("sofa",))},
            {"girl": 1, "boy": 1, "puppy": 1, "sofa": 1},
        ),
    ],
)
def test_a_list_after_an_outfit_is_beside_the_wearer_not_in_the_clothes(text, expected, n):
    ir, _ = compile_text(text)
    assert triples(ir) == expected
    assert counts(ir) == n


def test_a_garment_under_a_garment_nobody_wears_is_a_relation():
    ir, _ = compile_text("A folded shirt lies under a grey jacket.")
    assert triples(ir) == {("shirt", "under", ("jacket",))}


@pytest.mark.parametrize(
    "text, expected",
    [
        # the parts listed after what a worn garment comes with are its parts; the relation is the wearer's
        (
            "a girl wearing a green hoodie with white sleeves, a red hood and a silver zip is standing by the window.",
            {("girl", "beside", ("window",))},
        ),
        (
            "A blue coat with a fur collar, big pockets and brass buttons hangs on the hook.",
            {("coat", "on", ("hook",))},
        ),
    ],
)
def test_parts_listed_after_what_a_garment_comes_with_are_its_parts(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert "nlp-part" in codes(sink)


def test_what_a_worn_garment_comes_with_is_no_object():
    ir, sink = compile_text("A boy in grey trousers with red braces stands by the door.")
    assert triples(ir) == {("boy", "beside", ("door",))}
    assert counts(ir) == {"boy": 1, "door": 1}
    assert "nlp-part" in codes(sink)


def test_a_garment_nobody_wears_keeps_what_it_comes_with():
    ir, _ = compile_text("A white shirt with a red tie lies on the bed.")
    assert triples(ir) == {("shirt", "on", ("bed",)), ("tie", "on", ("shirt",))}


@pytest.mark.parametrize(
    "text, noun, colour",
    [
        ("A man in blue is sitting on a chair.", "man", "blue"),
        ("The girls are dressed in yellow.", "girl", "yellow"),
        ("Some boys are dressed in grey, the others in white.", "boy", "grey"),
    ],
)
def test_in_a_bare_colour_is_the_colour_of_the_one_dressed(text, noun, colour):
    ir, sink = compile_text(text)
    assert colour not in counts(ir)
    assert all(r.relation != "in" for r in ir.relations)
    assert next(o for o in ir.objects if o.noun == noun).attributes.color == colour
    assert "nlp-no-supporter" not in codes(sink)


def test_in_a_colour_before_a_noun_is_still_the_noun():
    ir, sink = compile_text("A woman in red boots stands by the door.")
    assert triples(ir) == {("woman", "beside", ("door",))}
    assert "nlp-worn" in codes(sink)


@pytest.mark.parametrize(
    "text, expected, shown",
    [
        ("Two posters of wild horses hang above the bed.", {("poster", "above", ("bed",))}, "horse"),
        ("There are photos of cats on the shelf.", {("photo", "on", ("shelf",))}, "cat"),
        ("A painting of a ship hangs above the fireplace.", {("painting", "above", ("fireplace",))}, "ship"),
    ],
)
def test_what_a_picture_shows_is_not_in_the_scene(text, expected, shown):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert shown not in counts(ir)
    assert "nlp-depicted" in codes(sink)


@pytest.mark.parametrize(
    "text, expected, shown",
    [
        (
            "a boy in a green sweater with prints of boats, fish and anchors and grey trousers.",
            set(),
            {"boat", "fish", "anchor"},
        ),
        (
            "A girl in a blue dress with pictures of ducks, frogs and snails is sitting on the sofa.",
            {("girl", "on", ("sofa",))},
            {"duck", "frog", "snail"},
        ),
    ],
)
def test_the_list_a_picture_shows_is_shown_as_a_whole(text, expected, shown):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert not shown & set(counts(ir))
    assert "nlp-depicted" in codes(sink)


def test_a_list_that_goes_on_to_a_relation_is_of_things_in_the_scene():
    ir, _ = compile_text("Three posters of horses, a lamp and a chair stand in the corner.")
    assert {"poster", "lamp", "chair"} <= set(counts(ir))


def test_the_other_one_in_clothes_is_a_person_not_the_last_thing():
    ir, sink = compile_text(
        "one man in a green jacket and brown boots is carrying a ladder, the other one is wearing "
        "a red scarf and a grey coat, and is walking to the gate."
    )
    assert triples(ir) == {("ladder", "beside", ("man",))}
    assert "scarf" not in counts(ir) and "coat" not in counts(ir)
    assert sum(d.code == "nlp-worn" for d in sink.items) == 4


def test_clothes_of_someone_unsaid_are_no_relation_between_them():
    ir, _ = compile_text("the other one in a yellow shirt and brown trousers is waving.")
    assert not ir.relations


def test_a_container_of_pictures_still_holds_them():
    ir, _ = compile_text("A box of old photos stands on the table.")
    assert ("photo", "in", ("box",)) in triples(ir)


@pytest.mark.parametrize(
    "text, expected",
    [
        # the sky sets the scene: the phrase after it places the kite
        ("A kite is in the sky above the barn.", {("kite", "above", ("barn",))}),
        # the sky's own relation is nobody else's
        ("Tall pines in the foreground and a cloudy sky in the background.", {("pine", "in_foreground", ())}),
        # but a bare list that ends in the sky shares its relation
        (
            "Some bushes, a fence and a pale sky in the background.",
            {("bush", "in_background", ()), ("fence", "in_background", ())},
        ),
    ],
)
def test_the_sky_and_its_clouds_are_the_backdrop(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert "sky" not in counts(ir)
    assert "nlp-place" in codes(sink)


def test_what_a_phrase_after_a_place_names_stays_in_the_scene():
    ir, _ = compile_text("Grey clouds in the sky above the houses.")
    assert counts(ir) == {"house": 3}


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A long sofa stands along the left wall.", {("sofa", "against", ("wall_left",))}),
        ("A bench stands along the hedge.", {("bench", "beside", ("hedge",))}),
    ],
)
def test_along_a_wall_is_against_it_along_a_thing_beside_it(text, expected):
    ir, _ = compile_text(text)
    assert triples(ir) == expected


def test_a_thing_named_by_its_owner_is_not_one_of_the_others():
    ir, _ = compile_text(
        "The office has eight chairs. The manager's chair stands behind the big desk. "
        "A lamp is next to the manager's chair."
    )
    chairs = [o for o in ir.objects if o.noun == "chair"]
    assert sorted(o.count for o in chairs) == [1, 8]
    owned = next(o.id for o in chairs if o.count == 1)
    relations = {(r.dependent, r.relation, tuple(r.supporters)) for r in ir.relations}
    assert (owned, "behind", ("desk",)) in relations
    assert ("lamp", "beside", (owned,)) in relations


@pytest.mark.parametrize(
    "text, noun, n",
    [
        ("A bar of chocolate lies on the shelf.", "chocolate", 1),
        ("Three pieces of cheese are on the plate.", "cheese", 3),
        ("Some slices of bread are on the plate.", "bread", 3),  # several, how many unsaid
    ],
)
def test_a_measure_of_a_mass_is_that_mass(text, noun, n):
    ir, _ = compile_text(text)
    assert counts(ir).get(noun) == n
    assert "bar" not in counts(ir) and "piece" not in counts(ir)


@pytest.mark.parametrize(
    "text, phrase",
    [
        ("The thread runs through the ring.", "through the ring"),
        ("A ball rolls down the slide.", "down the slide"),
        ("The handle is part of the drawer.", "part of the drawer"),
        ("The dog runs past the bench.", "past the bench"),
        ("The ferry sails across the lake.", "across the lake"),
        ("The lorry has as a part the trailer.", "has as a part the trailer"),
    ],
)
def test_a_spatial_phrase_without_a_relation_is_named_in_a_warning(text, phrase):
    _, sink = compile_text(text)
    unknown = [d.message for d in sink.items if d.code == "nlp-unknown-relation"]
    assert any(f"'{phrase}'" in m for m in unknown)


def test_a_garment_opening_a_clause_about_something_else_is_still_worn():
    ir, sink = compile_text("A man in a grey jacket and blue jeans with a leather belt is reading a book on the sofa.")
    assert "jeans" not in counts(ir) and "belt" not in counts(ir)
    assert not any(r.dependent == "belt" for r in ir.relations)


def test_the_windows_of_a_building_are_parts_of_it():
    ir, sink = compile_text("A small cottage with three windows stands behind the oak.")
    assert triples(ir) == {("cottage", "behind", ("oak",))}
    assert "window" not in counts(ir)
    assert "nlp-part" in codes(sink)


def test_has_as_a_part_is_no_holding():
    ir, _ = compile_text("The lorry has as a part the trailer.")
    assert triples(ir) == set()
    assert counts(ir) == {"lorry": 1, "trailer": 1}


@pytest.mark.parametrize(
    "text, kept",
    [
        ("The twins on the sofa are looking at the camera.", {("twin", "on", ("sofa",))}),
        ("A small boy is facing the camera.", set()),
    ],
)
def test_a_verb_that_turns_someone_to_the_camera_turns_them_to_the_viewer(text, kept):
    ir, sink = compile_text(text)
    assert triples(ir) == kept
    assert "camera" not in counts(ir)
    assert "nlp-frame" in codes(sink)


def test_a_camera_beside_something_is_a_thing():
    ir, _ = compile_text("The tripod stands next to the camera.")
    assert triples(ir) == {("tripod", "beside", ("camera",))}


@pytest.mark.parametrize(
    "text, expected, n",
    [
        # the "with" list opens with no thing (a smile, a look): the clothes after it are still worn
        (
            "A little girl with a shy smile, yellow hat and green coat standing in front of a wooden gate.",
            {("girl", "in_front_of", ("gate",))},
            {"girl": 1, "gate": 1},
        ),
        (
            "A tall man with a friendly look, a black cap and a brown jacket is waiting beside the car.",
            {("man", "beside", ("car",))},
            {"man": 1, "car": 1},
        ),
        # ... or with the person's own body: the hair is no garment, and no thing that stops the list
        (
            "An old woman with grey hair, a blue scarf and a long coat sitting on a bench.",
            {("woman", "on", ("bench",))},
            {"woman": 1, "bench": 1},
        ),
        # ... or with what the person carries: the backpack is beside the boy, the cap and jeans worn
        (
            "A boy with a school bag, a green cap and jeans is waiting in front of the bus.",
            {("boy", "in_front_of", ("bus",)), ("school bag", "beside", ("boy",))},
            {"boy": 1, "bus": 1, "school bag": 1},
        ),
        # an adverb grading the participle before the first garment ("slightly faded")
        (
            "A fair-haired boy with a slightly faded red cap, grey shirt and blue shorts, behind a low fence.",
            {("boy", "behind", ("fence",))},
            {"boy": 1, "fence": 1},
        ),
    ],
)
def test_clothes_listed_after_a_with_that_opens_with_no_garment_are_worn(text, expected, n):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert counts(ir) == n
    assert "nlp-worn" in codes(sink)


def test_a_big_smile_in_the_middle_of_a_with_list_does_not_end_it():
    ir, sink = compile_text("A boy with a red cap, a big smile and a green coat, standing by the door.")
    assert triples(ir) == {("boy", "beside", ("door",))}
    assert "coat" not in counts(ir)


def test_a_word_read_as_a_noun_that_names_no_thing_stays_out_of_a_list_of_clothes():
    """ "…, white shirt and a claret vest pullover": the tagger made the colour a noun of its own;
    the block is still clothes, the pullover worn, and the colour word stays for its note."""
    from avdt_compiler.ir import Span
    from avdt_compiler.nlp.block_meaning import HOLDING, Fact, RelationPosi
    from avdt_compiler.nlp.dress import continue_held_outfits
    from avdt_compiler.nlp.nounphrase import NounPosi

    def noun(lemma, at, drop=None):
        span = Span(start=at, end=at + 1)
        return NounPosi(lemma=lemma, span=span, noun_span=span, first=at, last=at, drop=drop)

    boy, cap, colour, pullover = noun("boy", 1), noun("cap", 4), noun("claret", 7, "abstract"), noun("pullover", 8)
    span = Span(start=0, end=9)
    held = Fact([cap], [RelationPosi(HOLDING, [boy], span)], span)
    mains = [Fact([boy], [], span), Fact([colour, pullover], [], span)]
    continue_held_outfits(mains, [held])
    assert held.dependents == [cap, pullover]
    assert mains[1].dependents == [colour]


@pytest.mark.parametrize(
    "text, garment",
    [
        # the garment after "in a X and" is worn too, though its block goes on with a verb and its object
        ("The woman in a yellow blouse and grey trousers is greeting him.", "trousers"),
        ("A boy in a green hoodie and brown boots is chasing her.", "boot"),
        # the wearer left unsaid ("the other one"): the clothes stay, but no garment is in the other
        ("The other one in a blue coat and white sneakers is calling them.", None),
    ],
)
def test_the_last_garment_before_a_verb_and_its_object_is_worn(text, garment):
    ir, sink = compile_text(text)
    assert not ir.relations
    if garment is not None:
        assert garment not in counts(ir)
        assert any(d.code == "nlp-worn" and f"'{garment}'" in d.message for d in sink.items)


@pytest.mark.parametrize(
    "text, expected, n",
    [
        # "one" opening a block that dresses someone is one of the people named before
        (
            "Two men, one in a brown jacket and black jeans is standing by the van.",
            {("man", "beside", ("van",))},
            {"man": 2, "van": 1},
        ),
        (
            "Three girls, the second one wearing a straw hat and a coat, standing behind the hedge.",
            {("girl", "behind", ("hedge",))},
            {"girl": 3, "hedge": 1},
        ),
        # a garment worn by that one is no dependent of the wear verb after it
        ("Two boys, one in a grey beanie wearing a scarf, the other in a red coat.", set(), {"boy": 2}),
        # the words of the garment's phrase the noun phrase reader left out are the garment's
        ("A man wearing a slightly torn coat is standing by the gate.", {("man", "beside", ("gate",))}, None),
    ],
)
def test_one_of_several_people_in_clothes_takes_the_place_phrase(text, expected, n):
    ir, sink = compile_text(text)
    assert {(d.split("_")[0], r, tuple(s.split("_")[0] for s in ss)) for d, r, ss in triples(ir)} == expected
    if n is not None:
        assert counts(ir) == n
    assert "nlp-worn" in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A jacket on the chair.", {("jacket", "on", ("chair",))}),
        ("A woolly hat lies on the bed.", {("hat", "on", ("bed",))}),
        (
            "A girl sits on the sofa and a coat hangs behind the door.",
            {("girl", "on", ("sofa",)), ("coat", "behind", ("door",))},
        ),
    ],
)
def test_a_garment_nobody_wears_keeps_its_place_phrase(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert "nlp-worn" not in codes(sink)


@pytest.mark.parametrize(
    "text, expected",
    [
        # "woolly" tagged an adverb: still a word of the scarf's phrase, not the end of a phrase "a knitted"
        (
            "A girl wearing a knitted woolly scarf and a light and dark blue striped sweater with a black zip, "
            "leaning on a railing.",
            {("girl", "against", ("railing",))},
        ),
        # a degree of the participle before the noun
        ("A woman wearing a partly faded apron stands by the door.", {("woman", "beside", ("door",))}),
    ],
)
def test_an_adverb_inside_a_garments_phrase_keeps_the_phrase_whole(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert set(counts(ir)) == {d for d, _, _ in expected} | {s for _, _, ss in expected for s in ss}


def test_people_named_after_a_wearing_phrase_are_not_worn():
    ir, sink = compile_text(
        "The pupils are sitting at long benches, most of them wearing a yellow cap (except for three girls)."
    )
    assert ("pupil", "at", ("bench",)) in triples(ir)
    assert not any(r.supporters and r.supporters[0].startswith("girl") for r in ir.relations)
    assert counts(ir).get("girl") == 3


def test_a_garment_of_a_material_is_that_garment_not_a_species():
    ir, sink = compile_text("A man with a beard, a grey hat and a leather jacket is leaning against the fence.")
    assert triples(ir) == {("man", "against", ("fence",))}
    ir, _ = compile_text("A leather jacket lies on the sofa.")
    assert triples(ir) == {("jacket", "on", ("sofa",))}
    (jacket,) = [o for o in ir.objects if o.noun == "jacket"]
    assert jacket.attributes.material == "leather"


def test_a_garment_named_in_the_plural_whose_singular_is_none_is_one_garment():
    ir, sink = compile_text("A young woman wearing a sun hat and red shorts is sitting on a rock.")
    assert triples(ir) == {("woman", "on", ("rock",))} or triples(ir) == {("young woman", "on", ("rock",))}
    assert any(d.code == "nlp-worn" and "'shorts'" in d.message for d in sink.items)
    ir, _ = compile_text("Some grey shorts lie on the bed.")
    assert counts(ir).get("shorts") == 1


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "An old woman in a green coat and a boy in a red jumper are sitting on a bench.",
            {("woman", "on", ("bench",)), ("boy", "on", ("bench",))},
        ),
        # a singular verb: the clause is the boy's alone
        (
            "An old woman in a green coat and a boy in a red jumper is sitting on a bench.",
            {("boy", "on", ("bench",))},
        ),
    ],
)
def test_two_people_in_clothes_share_the_clause_of_a_plural_verb(text, expected):
    ir, _ = compile_text(text)
    assert triples(ir) == expected
    assert counts(ir)["bench"] == 1


@pytest.mark.parametrize(
    "text, expected",
    [
        ("An old man in a grey coat on a park bench.", ("man", "on", ("park bench",))),
        ("A girl in a yellow raincoat under an umbrella.", ("girl", "under", ("umbrella",))),
    ],
)
def test_a_place_after_what_someone_wears_is_the_wearers(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)
    assert len(ir.relations) == 1  # nothing of the coat's, nothing lost


@pytest.mark.parametrize(
    "text, companion, owner",
    [
        ("A woman in a red anorak with two small children.", "child", "woman"),
        ("A woman sitting on the lawn with her cat.", "cat", "woman"),
        ("An old man on a bench with his dog.", "dog", "man"),
    ],
)
def test_a_companion_after_clothes_or_with_a_possessive_is_the_persons(text, companion, owner):
    ir, _ = compile_text(text)
    assert (companion, "beside", (owner,)) in triples(ir)
