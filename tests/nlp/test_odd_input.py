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


@pytest.mark.parametrize(
    "text, noun, count, said",
    [
        ("Thirty or so pigeons sit on the roof.", "pigeon", 30, "Thirty or so"),
        ("A dozen or so eggs are in the basket.", "egg", 12, "A dozen or so"),
        ("Six or more mugs are on the shelf.", "mug", 6, "Six or more"),
        ("Four or five mugs are on the shelf.", "mug", 5, "Four or five"),
        ("8 to 12 stools stand by the counter.", "stool", 12, "8 to 12"),
        ("4\u20136 pears are in the basket.", "pear", 6, "4\u20136"),
        ("10 - 15 crates stand by the wall.", "crate", 15, "10 - 15"),
    ],
)
def test_a_rough_count_is_one_count_with_a_note(text, noun, count, said):
    ir, sink = compile_text(text)
    assert counts(ir)[noun] == count and len(ir.relations) == 1
    (diag,) = [d for d in sink.items if d.code == "nlp-count-rough"]
    assert diag.severity.value == "note" and text[diag.span.start : diag.span.end] == said
    assert "nlp-non-physical" not in codes(sink)


def test_a_hyphened_number_word_is_no_range():
    ir, sink = compile_text("Thirty-two pigeons sit on the roof.")
    assert counts(ir)["pigeon"] == 32 and "nlp-count-rough" not in codes(sink)


def test_a_decimal_count_is_rounded_with_a_warning():
    ir, sink = compile_text("3.5 pears are in the basket.")
    assert counts(ir)["pear"] == 4
    assert "3.5" in _warning(sink, "nlp-count-rounded").message


def test_a_million_is_a_number_and_the_cap_says_so():
    ir, sink = compile_text("A million pebbles lie on the path by the shed.")
    assert counts(ir)["pebble"] == 10000
    assert "1000000" in _warning(sink, "nlp-count").message


@pytest.mark.parametrize(
    "text, gone, kept",
    [
        ("There aren't any stools by the counter.", "stool", "counter"),
        ("There is not a single mug on the shelf.", "mug", "shelf"),
        ("No mug is on the shelf, and there are not any cushions on the sofa.", "cushion", "sofa"),
    ],
)
def test_a_negated_there_is_or_any_says_there_is_none(text, gone, kept):
    ir, sink = compile_text(text)
    assert gone not in counts(ir) and kept in counts(ir)
    assert "nlp-negated" in codes(sink)


def test_a_negated_relation_of_a_named_thing_keeps_the_thing():
    ir, sink = compile_text("A mug isn't on the shelf.")
    assert counts(ir) == {"mug": 1, "shelf": 1} and "nlp-negation" in codes(sink)


def _objects(ir):
    return {o.noun: dict(o.attributes) for o in ir.objects}


@pytest.mark.parametrize(
    "text, noun, attrs",
    [
        ("A stool (tall) is by the counter.", "stool", {"size": "tall"}),
        ("A crate [green] is by the counter.", "crate", {"color": "green"}),
        ("A stool (a tall one) is by the counter.", "stool", {"size": "tall"}),
        ("A bench \u2014 a long pine one \u2014 is by the counter.", "bench", {"size": "long", "material": "pine"}),
    ],
)
def test_an_enclosed_aside_of_describing_words_describes_the_noun_before_it(text, noun, attrs):
    ir, _ = compile_text(text)
    assert counts(ir) == {noun: 1, "counter": 1}
    assert triples(ir) == {(noun, "beside", ("counter",))}
    assert attrs.items() <= _objects(ir)[noun].items()


def test_what_is_put_on_an_aside_noun_goes_on_the_noun_it_describes():
    ir, _ = compile_text("A bench \u2014 a long pine one \u2014 is by the counter. A jug is on it.")
    assert ("jug", "on", ("bench",)) in triples(ir) and "pine" not in counts(ir)


def test_an_aside_noun_is_another_word_for_the_thing_with_a_note():
    text = "A fruit (a pear?) lies on the counter."
    ir, sink = compile_text(text)
    assert counts(ir) == {"pear": 1, "counter": 1} and triples(ir) == {("pear", "on", ("counter",))}
    (diag,) = [d for d in sink.items if d.code == "nlp-aside"]
    assert diag.severity.value == "note" and text[diag.span.start : diag.span.end] == "a pear"


@pytest.mark.parametrize(
    "text, expected",
    [
        # a clause in brackets is a clause
        ("There is a crate. (A jug is on it.)", {("jug", "on", ("crate",))}),
        # an aside with a relation keeps its relation
        ("A stool (by the counter) is red.", {("stool", "beside", ("counter",))}),
        # a dash that opens a list opens no aside
        (
            "By the counter \u2014 a stool, a crate.",
            {("stool", "beside", ("counter",)), ("crate", "beside", ("counter",))},
        ),
    ],
)
def test_brackets_and_dashes_that_hold_no_aside_are_read_as_before(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected and "nlp-aside" not in codes(sink)


def test_web_and_mail_addresses_name_no_thing():
    text = "A crate (see https://shop.example/crates?id=7) is by the door. A jug, www.jugs.example, is on it."
    ir, sink = compile_text(text + " Ask kim@mail.example.")
    assert set(counts(ir)) == {"crate", "door", "jug"} and ("jug", "on", ("crate",)) in triples(ir)
    assert text[_warning(sink, "nlp-not-words").span.start :].startswith("https://shop.example/crates?id=7)")


def test_fullwidth_forms_and_unicode_hyphens_are_their_ascii_characters():
    ir, sink = compile_text("\uff21 kettle is on the stove\uff0e A half\u2011wall is by the stove.")
    assert triples(ir) == {("kettle", "on", ("stove",)), ("half-wall", "beside", ("stove",))}
    assert "nlp-not-words" not in codes(sink)


@pytest.mark.parametrize("quoted", ["\u2018antique\u2019", "'antique'", "\u201cantique\u201d"])
def test_scare_quotes_inside_a_noun_phrase_make_no_object(quoted):
    plain, _ = compile_text("An antique clock is on the shelf.")
    ir, _ = compile_text(f"An {quoted} clock is on the shelf.")
    assert triples(ir) == triples(plain) and counts(ir) == counts(plain)


def test_a_percentage_before_a_noun_is_no_count():
    ir, _ = compile_text("A 100% cotton towel and two 80% wool rugs are on the bench.")
    assert counts(ir)["towel"] == 1 and sum(n for noun, n in counts(ir).items() if "rug" in noun) == 2


def _ids(ir):
    return {(r.dependent, r.relation, tuple(r.supporters)) for r in ir.relations}


@pytest.mark.parametrize(
    "text, relation",
    [
        ("A wide crate stands by the door. A narrow crate is on the wide one.", ("crate_2", "on", ("crate",))),
        ("There are two stools. One stool is behind the other one.", ("stool", "behind", ("stool_2",))),
        ("Two jugs are on the bench. The second jug is beside the first one.", ("jug_2", "beside", ("jug",))),
        ("A green jug is on the bench. A white jug is beside the green one.", ("jug_2", "beside", ("jug",))),
    ],
)
def test_one_after_a_relation_phrase_is_the_noun_named_before(text, relation):
    ir, sink = compile_text(text)
    assert relation in _ids(ir)
    assert "nlp-no-supporter" not in codes(sink)


def test_the_plain_text_pass_is_linear_on_one_enormous_word():
    import time

    from avdt_compiler.diagnostics import Sink
    from avdt_compiler.nlp.plain import plain_text

    for text in ("x" * 200_000, "it's " + "y" * 200_000 + "\u200b", "a." * 100_000):
        t0 = time.perf_counter()
        assert len(plain_text(text, Sink())) == len(text)
        assert time.perf_counter() - t0 < 2.0  # the address and invisible patterns were quadratic: minutes


def test_an_aside_of_signs_only_is_left_as_it_is():
    ir, _ = compile_text("A stool (*) is by the counter. A crate (-) is by the stool.")
    assert triples(ir) == {("stool", "beside", ("counter",)), ("crate", "beside", ("stool",))}


@pytest.mark.parametrize(
    "text, noun, count",
    [
        ("A jug x2 is on the bench.", "jug", 2),
        ("Mugs x6 are on the shelf.", "mug", 6),
        ("A stool (x3) stands by the counter.", "stool", 3),
    ],
)
def test_a_count_written_after_its_noun_is_its_count(text, noun, count):
    ir, _ = compile_text(text)
    assert counts(ir)[noun] == count and len(ir.relations) == 1
