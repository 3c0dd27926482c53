"""English front end: what a trailing phrase attaches to (docs/architecture.md §6, §13, §15).

A chain of phrases after one noun gives that noun several relations, unless a later phrase
clearly places the landmark before it: a scene region goes to the nearest noun that it can
place, a side phrase after `at` to a landmark much bigger than the first, the side phrase of a
room wall or corner names that wall. "with" lists hold their parts, so a part gets no region.
"""

from __future__ import annotations

import pytest

from nlp_helpers import check_scene_golden, codes, compile_text, triples

CASES = [
    # a side phrase after a room wall or corner names that wall: no region for what is on it
    ("Some flags hang on the wall in the background.", {("flag", "on", ("wall_back",))}),
    ("Three paintings on the wall at the back.", {("painting", "on", ("wall_back",))}),
    ("A sofa stands against the wall on the right.", {("sofa", "against", ("wall_right",))}),
    ("A shelf in a corner at the back of the kitchen.", {("shelf", "in", ("corner_back_left",))}),
    # a region after a landmark places the landmark (the dependent is with it anyway)
    (
        "Pupils sitting at their tables in the background.",
        {("pupil", "at", ("table",)), ("table", "in_background", ())},
    ),
    (
        "Children at their desks in front of a whiteboard in the foreground.",
        {("child", "at", ("desk",)), ("child", "in_front_of", ("whiteboard",)), ("whiteboard", "in_foreground", ())},
    ),
    (
        "A man in front of a cottage on the left.",
        {("man", "in_front_of", ("cottage",)), ("cottage", "on_left", ())},
    ),
    # ... but what a person wears is where the person is
    ("A woman in a long green coat in the foreground.", {("woman", "in_foreground", ())}),
    ("A cat in a basket in the background.", {("cat", "in", ("basket",)), ("basket", "in_background", ())}),
    # "in the middle of" a place names the region of the landmark before it
    (
        "An old man is sitting at a bench in the middle of the village.",
        {("man", "at", ("bench",)), ("bench", "in_centre", ())},
    ),
    # ... and a ground (a square, a lawn: an object of the scene) holds that landmark
    (
        "An old man is sitting at a bench in the middle of a market square.",
        {("man", "at", ("bench",)), ("bench", "in", ("market square",))},
    ),
    ("A dog lies beside a bench on the lawn.", {("dog", "beside", ("bench",)), ("bench", "on", ("lawn",))}),
    # a side phrase after a ground names a ground: the first ground stands there, not on it
    (
        "Goats graze in the meadow behind the terrace.",
        {("goat", "in", ("meadow",)), ("meadow", "behind", ("terrace",))},
    ),
    # a side phrase after `at`: the landmark's, when it is clearly the bigger one ...
    (
        "A boy is sitting at a desk in front of a church.",
        {("boy", "at", ("desk",)), ("desk", "in_front_of", ("church",))},
    ),
    # ... else the dependent's own
    (
        "A boy is sitting at the desk next to his sister.",
        {("boy", "at", ("desk",)), ("boy", "beside", ("sister",))},
    ),
    ("A woman sits at the table beside a lamp.", {("woman", "at", ("table",)), ("woman", "beside", ("lamp",))}),
    # "X with Y in the background": the region is Y's, the nearest noun (and only the region:
    # the text says where the lake is, not beside the boys) ...
    ("A picture of three boys with a lake in the background.", {("lake", "in_background", ())}),
    # ... unless Y is a part of X, which is where X is
    ("A hut with a green roof in the background.", {("hut", "in_background", ())}),
    ("A yellow church with white pillars on the right.", {("church", "on_right", ())}),
    # a "with" list goes on after "and": the parts in it are no objects, nothing else takes its region
    ("A red chapel with tall towers and arches and a grey sky in the background.", set()),
    (
        "A plain with green bushes and barns in the foreground.",
        {("bush", "in_foreground", ()), ("barn", "in_foreground", ())},
    ),
    # parts after "one with", "the other one with", "the rest with"
    (
        "Four huts in the background, one with a red roof, the other one with a brown roof.",
        {("hut", "in_background", ())},
    ),
    (
        "Five cottages behind the church, two with red roofs, the rest with green roofs.",
        {("cottage", "behind", ("church",))},
    ),
    ("A wardrobe with many drawers.", set()),
    ("A cottage with stone walls.", set()),
    # a participle after a coordination describes the nearest noun when the other cannot sit
    ("A whiteboard and more pupils sitting at their desks.", {("pupil", "at", ("desk",))}),
    ("A man and a woman sitting at a table.", {("man", "at", ("table",)), ("woman", "at", ("table",))}),
    # "in between the two beds": the lamp, not the beds
    (
        "A bedroom with two beds with a blanket and a lamp in between the two beds.",
        {("lamp", "between", ("bed", "bed")), ("blanket", "on", ("bed",))},
    ),
]


@pytest.mark.parametrize("text, want", CASES)
def test_what_a_trailing_phrase_attaches_to(text, want):
    ir, sink = compile_text(text)
    assert triples(ir) == want, (triples(ir), [d.message for d in sink.items])


def test_parts_after_one_with_are_left_out_with_a_note_and_companions_stay():
    ir, sink = compile_text("Three men on the bench, one with a dog, the other one with a red cap.")
    nouns = {o.noun for o in ir.objects}
    assert "dog" in nouns and "roof" not in nouns
    assert ("dog", "on", ("bench",)) not in triples(ir)  # which man has it is unsaid: no relation
    ir, sink = compile_text("Two houses by the lake, one with a red roof.")
    assert "roof" not in {o.noun for o in ir.objects}
    assert "nlp-part" in codes(sink)


def test_a_with_list_after_a_comma_is_the_sentences_own_list():
    ir, _ = compile_text("A grey castle with many towers and arches, a river and trees.")
    assert {o.noun for o in ir.objects} == {"castle", "river", "tree"}
    assert not ir.relations  # the river and the trees are not on the castle


def test_a_list_after_a_with_phrase_still_shares_its_relation():
    ir, _ = compile_text("A bag with two boxes of tea, a pen, a small book and a card on a table.")
    got = triples(ir)
    assert {("bag", "on", ("table",)), ("pen", "on", ("table",)), ("book", "on", ("table",))} <= got


def test_a_held_noun_after_an_article_and_coordinated_adjectives_is_held():
    ir, _ = compile_text("A sofa with a blue and white striped cushion.")
    assert "cushion" in {o.noun for o in ir.objects}
    assert ("cushion", "on", ("sofa",)) in triples(ir)


def test_between_the_plural_again_names_the_landmarks_not_co_dependents():
    ir, _ = compile_text("Two narrow beds with a striped blanket and a small lamp in between the beds.")
    got = triples(ir)
    assert ("lamp", "between", ("narrow bed", "narrow bed")) in got or ("lamp", "between", ("bed", "bed")) in got
    assert not any(dep.endswith("bed") and rel == "between" for dep, rel, _ in got)


def test_chains_text_to_scene_golden():
    """The chain rules together in one text, as the whole canonical scene."""
    check_scene_golden("chains")
