"""English front end: where the layout of a text ends a sentence (nlp/lines.py, docs/architecture.md §6) —
blank lines and list items do, hard-wrapped prose does not, and every span still points into the original text."""

from __future__ import annotations

import textwrap

import pytest

from avdt_compiler.nlp.lines import sentence_starts
from avdt_compiler.nlp.spacy_model import load_pipeline, parse

from nlp_helpers import compile_text

PROSE = (
    "In the middle of the study stands a heavy oak desk that Margaret inherited from her "
    "grandfather Henry. On the desk lies an open notebook beside a brass lamp, and a green "
    "mug of tea stands between the notebook and the lamp. Behind the desk is a tall bookcase "
    "full of old atlases from Lisbon, Vienna and Kyoto. A small Persian rug lies in front of "
    "the desk, and on the rug sleeps a grey cat called Oscar. Two framed maps of Scotland hang "
    "above the bookcase. I keep a wooden globe next to the window, and Peter put a fern on the "
    "window sill beside it. The chair in front of the desk is a worn Windsor chair with a red "
    "cushion on its seat."
)


def texts_of(text: str) -> list[str]:
    return [" ".join(s.text.split()) for s in parse(text, load_pipeline())]


def objects_by_noun(text: str):
    ir, sink = compile_text(text)
    return {o.noun: o for o in ir.objects}, ir, sink


@pytest.mark.parametrize("width", range(28, 101, 3))
def test_hard_wrapped_prose_is_never_cut_at_its_line_breaks(width):
    wrapped = textwrap.fill(PROSE, width) + "\n\n" + textwrap.fill(PROSE, width)
    second = wrapped.index("\n\n") + 2
    assert sentence_starts(wrapped).starts == (second,)


def test_wrapped_prose_reads_as_its_sentences():
    assert texts_of(textwrap.fill(PROSE, 64)) == texts_of(PROSE)


def test_lines_without_full_stops_separated_by_blank_lines_are_three_sentences():
    text = "A rug\n\nA bench\n\nA vase on the bench\n"
    assert texts_of(text) == ["A rug", "A bench", "A vase on the bench"]
    objects, ir, _ = objects_by_noun(text)
    assert set(objects) == {"rug", "bench", "vase"}
    assert [(r.dependent, r.supporters) for r in ir.relations] == [(objects["vase"].id, [objects["bench"].id])]


def test_a_blank_line_ends_a_sentence_even_inside_a_clause():
    assert texts_of("A lamp stands on the\n\ndesk is a book.") == ["A lamp stands on the", "desk is a book."]


def test_one_item_per_line_without_punctuation_is_one_sentence_each():
    text = "A sofa\nTwo armchairs\nA coffee table between the armchairs\n"
    assert texts_of(text) == ["A sofa", "Two armchairs", "A coffee table between the armchairs"]


def test_a_caption_line_before_a_sentence_is_its_own_sentence():
    assert texts_of("Reading corner\nA lamp stands beside the armchair.") == [
        "Reading corner",
        "A lamp stands beside the armchair.",
    ]


def test_a_line_that_goes_on_is_not_cut_even_in_a_list_layout():
    assert texts_of("A vase stands on\nThe Shelf\n") == ["A vase stands on The Shelf"]
    assert texts_of("A bowl,\nA cup\n") == ["A bowl, A cup"]


@pytest.mark.parametrize("marker", ["-", "*", "•", "1.", "2)", "(a)"])
def test_list_markers_start_items_and_are_not_read(marker):
    text = f"{marker} a crate\n{marker} a lantern on the crate\n{marker} two boots beside the crate\n"
    objects, ir, sink = objects_by_noun(text)
    assert set(objects) == {"crate", "lantern", "boot"}
    assert objects["boot"].count == 2
    for o in ir.objects:  # spans point into the original text; the comment is the item without its marker
        assert text[o.source.start : o.source.end] in (o.noun, o.noun + "s")
        line = text[text.rfind("\n", 0, o.source.start) + 1 : text.find("\n", o.source.start)]
        assert line == f"{marker} {o.comment}"


def test_spans_of_list_items_point_at_their_own_line():
    text = "Hall\n\n- A coat rack\n- An umbrella stand next to the coat rack"
    objects, ir, _ = objects_by_noun(text)
    stand = objects["umbrella stand"]
    assert text[stand.source.start : stand.source.end] == "umbrella stand"
    assert stand.comment == "An umbrella stand next to the coat rack"
    (relation,) = ir.relations
    assert "next to" in text[relation.source.start : relation.source.end]


def test_a_lowercase_continuation_line_is_not_an_item():
    assert texts_of("A lamp on the desk\nand a chair\n") == ["A lamp on the desk and a chair"]
