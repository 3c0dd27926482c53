"""English front end on odd input people paste: markup, invisible and control characters, emoji,
punctuation inside sentences, approximate numbers. Each recovers with a warning that has a
position and says what avdtc did; nothing of the scene is silently lost or invented."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, counts, triples


def _warning(sink, code):
    (diag,) = [d for d in sink.items if d.code == code]
    assert diag.severity.value == "warning" and diag.span is not None
    return diag


@pytest.mark.parametrize(
    "text, seen",
    [
        ("A stool &amp; a crate are by the door. A jug&nbsp;stands on the crate.", "&amp;"),
        ("A stool and a crate stand by the door. A jug stands on the crate&#46;", "&#46;"),
    ],
)
def test_html_character_references_are_read_as_their_characters(text, seen):
    ir, sink = compile_text(text)
    assert {"stool", "crate", "jug"} <= set(counts(ir)) and not any("&" in o.noun or ";" in o.noun for o in ir.objects)
    assert ("jug", "on", ("crate",)) in triples(ir)
    diag = _warning(sink, "nlp-not-words")
    assert text[diag.span.start : diag.span.end] == seen


def test_html_tags_are_left_out_and_block_tags_end_sentences():
    text = "<ul><li>a crate</li><li>a jug on the crate</li></ul><p>A <b>stool</b> is by the crate.</p>"
    ir, sink = compile_text(text)
    assert counts(ir) == {"crate": 1, "jug": 1, "stool": 1}
    assert ("jug", "on", ("crate",)) in triples(ir) and ("stool", "beside", ("crate",)) in triples(ir)
    assert text[_warning(sink, "nlp-not-words").span.start :].startswith("<ul>")


def test_a_less_than_sign_and_a_lone_ampersand_are_no_markup():
    ir, sink = compile_text("A jug & a mug stand on a shelf < 2 m wide.")
    assert "nlp-not-words" not in codes(sink) and {"jug", "mug", "shelf"} <= set(counts(ir))


@pytest.mark.parametrize("mark", ["\u200b", "\u00ad", "\u2060", "\ufeff"])
def test_an_invisible_character_inside_a_word_leaves_the_word_whole(mark):
    text = f"A ke{mark}ttle is on the st{mark}ove."
    ir, sink = compile_text(text)
    assert triples(ir) == {("kettle", "on", ("stove",))}
    diag = _warning(sink, "nlp-not-words")
    assert text[diag.span.start] == mark and "U+" in diag.message


def test_control_characters_and_terminal_colours_are_blanked():
    text = "A kettle\x07 is on the stove. \x1b[1;32mA mug\x1b[0m is beside the kettle."
    ir, sink = compile_text(text)
    assert triples(ir) == {("kettle", "on", ("stove",)), ("mug", "beside", ("kettle",))}
    starts = sorted(d.span.start for d in sink.items if d.code == "nlp-not-words")
    assert starts == [text.index("\x07"), text.index("\x1b")]


def test_emoji_are_left_out_with_a_warning_that_names_one():
    ir, sink = compile_text("A dog \U0001f415 sleeps on the rug \U0001f60d\u2764\ufe0f.")
    assert triples(ir) == {("dog", "on", ("rug",))} and set(counts(ir)) == {"dog", "rug"}
    assert "\U0001f415" in _warning(sink, "nlp-not-words").message
