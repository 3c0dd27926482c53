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
