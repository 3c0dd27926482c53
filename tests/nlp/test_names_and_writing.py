"""English front end on names, written text and noun forms in real descriptions (nlp/written.py,
nlp/dress.py `on_worn_clothes`, nounphrase's lemmas): what a sign or a noun of writing says, a
name set after a noun, foreign words where a noun would be, prints on worn clothes, plurals the
tagger reads as singular nouns and hyphenated nouns. Own sentences of the kinds the external
sets show."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, counts, triples


def _messages(sink, code: str) -> list[str]:
    return [d.message for d in sink.items if d.code == code]


@pytest.mark.parametrize(
    "text, expected, text_said",
    [
        (
            "There is a mirror above the sink, and the words Hola amigos between the mirror and the shelf.",
            ("word", "between", ("mirror", "shelf")),
            "Hola amigos",
        ),
        (
            "The lettering Panaderia Central is above the counter.",
            ("lettering", "above", ("counter",)),
            "Panaderia Central",
        ),
        ("The inscription Ora et labora hangs over the gate.", ("inscription", "above", ("gate",)), "Ora et labora"),
        ("The letters ABC stand on the shelf.", ("letter", "on", ("shelf",)), "ABC"),
    ],
)
def test_the_text_after_a_noun_of_writing_is_no_object_and_the_relation_is_the_nouns(text, expected, text_said):
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    nouns = {o.noun for o in ir.objects}
    assert not any(w.lower() in nouns or any(w.lower() in n.split() for n in nouns) for w in text_said.split())
    assert any(f"'{text_said}'" in m for m in _messages(sink, "nlp-text"))


def test_a_common_noun_after_a_number_is_no_text():
    ir, sink = compile_text("The number 9 bus waits beside the kiosk.")
    assert "bus" in counts(ir)


def test_after_a_foreign_function_word_the_text_goes_on():
    ir, sink = compile_text("The words hola y adios are above the door.")
    assert "adios" not in counts(ir) and "nlp-non-physical" not in codes(sink)
    assert ("word", "above", ("door",)) in triples(ir)


def test_two_unknown_words_in_lower_case_are_an_unknown_thing_not_foreign_words():
    ir, sink = compile_text("Tourists riding tuk tuks are in front of the temple.")
    assert "nlp-foreign" not in codes(sink)


def test_written_words_are_one_piece_of_writing_not_three():
    ir, _ = compile_text("The letters Feliz Navidad hang above the fireplace.")
    assert counts(ir).get("letter") == 1


def test_words_written_on_a_thing_are_part_of_it():
    ir, sink = compile_text("A board with the words Fresh Bread stands beside the door.")
    assert {o.noun for o in ir.objects} == {"board", "door"}
    assert ("board", "beside", ("door",)) in triples(ir)
    assert "nlp-written" in codes(sink) and "nlp-text" in codes(sink)


def test_a_quoted_text_on_a_label_keeps_the_sentence_whole():
    ir, sink = compile_text('A box with the label "Books and Toys" on it stands under the desk.')
    assert triples(ir) == {("box", "under", ("desk",))}
    assert any("'Books and Toys'" in m for m in _messages(sink, "nlp-text"))


@pytest.mark.parametrize(
    "text, expected, said",
    [
        ("A plate saying Welcome Home hangs above the door.", ("plate", "above", ("door",)), "Welcome Home"),
        ("A flag that reads Go Team stands beside the gate.", ("flag", "beside", ("gate",)), "Go Team"),
        ('A mug reading "Best Dad" is on the desk.', ("mug", "on", ("desk",)), "Best Dad"),
    ],
)
def test_what_a_thing_says_after_a_verb_of_saying_is_its_text(text, expected, said):
    ir, sink = compile_text(text)
    assert triples(ir) == {expected}
    assert any(f"'{said}'" in m for m in _messages(sink, "nlp-text"))


def test_a_person_reading_a_book_reads_a_book():
    ir, _ = compile_text("A girl reading a book sits on the sofa.")
    assert "book" in counts(ir)


def test_a_name_set_after_a_noun_is_its_name():
    ir, sink = compile_text("The cat Felix sleeps on the sofa.")
    assert triples(ir) == {("cat", "on", ("sofa",))}
    assert any("'Felix'" in m for m in _messages(sink, "nlp-name"))


def test_a_name_with_a_short_word_inside_is_one_name():
    ir, sink = compile_text("Pigeons sit on the Fuente de Neptuno beside the bench.")
    assert "neptuno" not in counts(ir)
    assert ("pigeon", "on", ("fuente",)) in triples(ir)
    assert "nlp-name" in codes(sink)


def test_a_heading_is_no_noun_with_a_name():
    ir, sink = compile_text("Dining Room\n\nA table stands under the lamp.")
    assert "nlp-name" not in codes(sink)


def test_foreign_words_where_a_noun_would_be_are_no_silent_object():
    ir, sink = compile_text("A poster hangs on the wall, and bonjour et bienvenue on the door.")
    nouns = {o.noun for o in ir.objects}
    assert not nouns & {"bonjour", "et", "bienvenue", "bonjour et bienvenue"}
    assert ("poster", "on", ("door",)) not in triples(ir)
    assert any("'bonjour et bienvenue'" in m for m in _messages(sink, "nlp-foreign"))


def test_foreign_words_after_writing_are_more_of_it():
    ir, sink = compile_text(
        "A clock hangs above the door, and the words Buenos dias between the clock and the window, "
        "and hasta luego y gracias on the left wall."
    )
    assert ("word", "between", ("clock", "window")) in triples(ir)
    assert ("word", "on", ("wall_left",)) in triples(ir)
    assert ("clock", "on", ("wall_left",)) not in triples(ir)


def test_an_unknown_noun_with_an_article_is_still_a_noun():
    ir, sink = compile_text("A Kachelofen stands beside the sofa.")
    assert ("kachelofen", "beside", ("sofa",)) in triples(ir)
    assert "nlp-foreign" not in codes(sink)


def test_an_english_sentence_read_with_foreign_words_is_read_whole():
    ir, sink = compile_text("The vase stands on the table and the cat sits under the chair.")
    assert not {"nlp-foreign", "nlp-text", "nlp-name"} & set(codes(sink))


@pytest.mark.parametrize(
    "text, person, relation, landmark, printed",
    [
        (
            "A boy in a green sweater (with a laughing Goofy on it) is standing in front of a door.",
            "boy",
            "in_front_of",
            "door",
            "goofy",
        ),
        (
            "A woman in a yellow raincoat with a big flower on it is sitting on a bench.",
            "woman",
            "on",
            "bench",
            "flower",
        ),
        (
            "A girl wearing a white cap with a red dragon on it stands next to a tree.",
            "girl",
            "beside",
            "tree",
            "dragon",
        ),
    ],
)
def test_what_is_on_worn_clothes_is_part_of_them_and_the_clause_is_the_wearers(
    text, person, relation, landmark, printed
):
    ir, sink = compile_text(text)
    assert (person, relation, (landmark,)) in triples(ir)
    assert not any(printed in o.noun for o in ir.objects)
    assert "nlp-on-clothes" in codes(sink)


def test_a_thing_on_clothes_nobody_wears_stays():
    ir, _ = compile_text("A jacket lies on the bed with a wallet on it.")
    assert "wallet" in counts(ir)


@pytest.mark.parametrize(
    "text, noun, n",
    [
        ("Some tourists are waiting beside their taxis.", "taxi", 3),
        ("Three buses stand behind the canvases.", "bus", 3),
    ],
)
def test_a_plural_is_read_as_its_singular_by_the_lexicon(text, noun, n):
    ir, _ = compile_text(text)
    assert counts(ir).get(noun) == n


@pytest.mark.parametrize(
    "text, noun, code",
    [
        ("A woman with sunglasses is sitting on the bench.", "sunglasses", "nlp-worn"),
        ("A boy with binoculars stands beside the fence.", "binoculars", None),
    ],
)
def test_a_name_written_in_the_plural_after_with_is_a_thing_not_a_mass(text, noun, code):
    ir, sink = compile_text(text)
    assert noun in counts(ir) or any(noun in d.message for d in sink.items if d.code == code)
    assert noun[:-1] not in counts(ir)


def test_a_plural_of_its_own_stays():
    ir, _ = compile_text("Four pupils sit on the stairs. Some clothes lie on the chair.")
    assert counts(ir).get("stairs") == 1
    assert "clothes" in counts(ir) and "clothe" not in counts(ir)


@pytest.mark.parametrize(
    "text, noun",
    [
        ("A brown brief-case is standing beside the desk.", "brief-case"),
        ("A dog sleeps in front of a brick-wall.", "brick-wall"),
        ("A cat sits beside the glass-window.", "glass-window"),
        ("A tee-shirt lies on the sofa.", "tee-shirt"),
    ],
)
def test_a_hyphenated_noun_is_the_whole_word(text, noun):
    ir, _ = compile_text(text)
    assert noun in counts(ir)


def test_a_hyphenated_window_is_still_a_window_of_the_room():
    ir, _ = compile_text("A desk stands under the glass-window.")
    assert ir.room is not None


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A well-known chapel stands on the hill.", ("chapel", "on", ("hill",))),
        ("A well-preserved church is behind the fountain.", ("church", "behind", ("fountain",))),
    ],
)
def test_an_adverb_hyphened_to_a_participle_is_inside_the_noun_phrase(text, expected):
    # "a well-known chapel" is one phrase with its article: read as a bare "chapel" it was the
    # situation "at chapel", a place, and the chapel left the scene
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    assert "nlp-place" not in codes(sink)


@pytest.mark.parametrize(
    "text",
    [
        "A light-skinned, fair-haired boy is standing in front of the gate.",
        "A pale-faced boy is standing in front of the gate.",
    ],
)
def test_hyphened_adjectives_make_no_noun_and_no_relation(text):
    # "light-skinned, fair-haired": two adjectives of the boy, the first one's "light" no lamp and
    # the comma no cut; "pale-faced": the "faced" of an adjective, no `facing`
    ir, sink = compile_text(text)
    assert triples(ir) == {("boy", "in_front_of", ("gate",))}
    assert {o.noun for o in ir.objects} == {"boy", "gate"}
