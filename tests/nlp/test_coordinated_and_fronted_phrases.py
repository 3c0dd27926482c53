"""English front end: relation phrases that descriptions coordinate ("P1 X and P2 Y") or set in
front of what they place ("On the shelf, a jar"), and the mis-tags that lost them. Own sentences
of the kinds the external sets show; each is a mechanism that failed before."""

from __future__ import annotations

import pytest

from avdt_compiler.nlp.blocks import cut_blocks
from avdt_compiler.nlp.retag import repair_tags

from nlp_helpers import codes, compile_text, counts, registry, sentence_of, triples


@pytest.mark.parametrize(
    "text, expected",
    [
        ("On the shelf, a jar.", {("jar", "on", ("shelf",))}),
        (
            "on the right (behind the sofa) a tall lamp and a plant.",
            {
                ("lamp", "on_right", ()),
                ("lamp", "behind", ("sofa",)),
                ("plant", "on_right", ()),
                ("plant", "behind", ("sofa",)),
            },
        ),
        (
            "beside the well, under an oak, a bucket.",
            {("bucket", "beside", ("well",)), ("bucket", "under", ("oak",))},
        ),
        (
            "on the counter, a kettle, a toaster and a bowl.",
            {("kettle", "on", ("counter",)), ("toaster", "on", ("counter",)), ("bowl", "on", ("counter",))},
        ),
    ],
)
def test_phrases_set_in_front_place_the_noun_phrase_after_the_comma(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert "nlp-no-dependent" not in codes(sink)


def test_phrases_set_in_front_of_a_second_clause_place_its_noun_phrase():
    ir, _ = compile_text("Beside the sink, a towel rail, and above it, a small mirror.")
    assert ("towel rail", "beside", ("sink",)) in triples(ir)
    assert {d for d, rel, _ in triples(ir) if rel == "above"} == {"mirror"}


def test_an_and_after_a_fronted_phrase_still_names_a_second_supporter():
    ir, _ = compile_text("behind the bed and the wardrobe, a cat.")
    assert triples(ir) == {("cat", "behind", ("bed",)), ("cat", "behind", ("wardrobe",))}


@pytest.mark.parametrize(
    "text, noun, expected",
    [
        # a plural opening the sentence, read as a verb in -s
        ("lampposts at the gate and beside the bridge.", "lamppost", {"at", "beside"}),
        ("torches at the entrance and beside the stairs.", "torch", {"at", "beside"}),
        ("benches under the lime trees and beside the pond.", "bench", {"under", "beside"}),
    ],
)
def test_a_plural_opening_the_sentence_before_its_phrases_is_the_dependent(text, noun, expected):
    ir, sink = compile_text(text)
    assert counts(ir)[noun] > 1
    assert {rel for d, rel, _ in triples(ir) if d == noun} == expected
    assert len([1 for d, _, _ in triples(ir) if d == noun]) == 2
    assert "nlp-no-dependent" not in codes(sink)


def test_a_position_verb_opening_the_sentence_stays_a_verb():
    ir, _ = compile_text("Stands a statue in front of the museum.")
    assert ("statue", "in_front_of", ("museum",)) in triples(ir)


@pytest.mark.parametrize(
    "text, word, verb",
    [
        ("a gift from the nurse kneeing beside the bed.", "kneeing", "kneeing"),  # misspelt: no noun, no verb
        ("a gift from the nurse squatting beside the bed.", "squatting", "squat"),
        ("a dog near the farmer crouching behind the tractor.", "crouching", "crouch"),
    ],
)
def test_an_ing_word_read_as_a_noun_after_a_person_before_a_phrase_is_a_participle(text, word, verb):
    # the small model reads such a word as the head of a compound with the person ("volunteer
    # kneeing") in some contexts; the repair must not depend on which, so the mis-tag is set here
    sentence, marks = sentence_of(text)
    w = next(w for w in sentence.words if w.lower == word)
    w.pos, w.tag, w.dep = "NOUN", "NN", "pobj"
    for block in cut_blocks(sentence.words, marks, registry()):
        repair_tags(block)
    assert (w.pos, w.tag, w.lemma) == ("VERB", "VBG", verb)


def test_an_ing_noun_after_a_person_that_names_a_thing_is_kept():
    sentence, marks = sentence_of("a boy with the girl painting on the easel.")
    w = next(w for w in sentence.words if w.lower == "painting")
    w.pos, w.tag = "NOUN", "NN"
    for block in cut_blocks(sentence.words, marks, registry()):
        repair_tags(block)
    assert w.pos == "NOUN"


@pytest.mark.parametrize(
    "text, who, rel, whom",
    [
        ("the nurse kneeing beside the bed.", "nurse", "beside", "bed"),  # misspelt, read as a compound
        ("the farmer crouching behind the tractor.", "farmer", "behind", "tractor"),
    ],
)
def test_an_ing_word_after_a_person_before_a_phrase_is_what_they_do(text, who, rel, whom):
    ir, _ = compile_text(text)
    assert set(counts(ir)) == {who, whom}
    assert (who, rel, (whom,)) in triples(ir)


def test_an_ing_noun_that_names_a_thing_stays_a_noun():
    ir, _ = compile_text("a girl stands next to the railing by the lake.")
    assert "railing" in counts(ir)


@pytest.mark.parametrize(
    "text, noun, like",
    [
        ("a cone-like hat on the scarecrow.", "hat", "cone"),
        ("a dome-like tent beside the lake.", "tent", "dome"),
        ("a star-shaped cushion on the sofa.", "cushion", "star"),
    ],
)
def test_what_a_thing_looks_like_is_no_object_and_is_said_in_a_note(text, noun, like):
    ir, sink = compile_text(text)
    assert noun in counts(ir)
    assert like not in counts(ir)
    assert all(like not in s for _, _, s in triples(ir))
    notes = [d for d in sink.items if d.code == "nlp-look"]
    assert len(notes) == 1 and f"'{like}-" in notes[0].message


def test_a_likeness_of_a_noun_left_out_goes_with_it():
    ir, sink = compile_text("children sit in a horseshoe-like arrangement around the teacher.")
    assert set(counts(ir)) == {"child", "teacher"}
    assert ("child", "around", ("teacher",)) in triples(ir)
    assert "nlp-look" not in codes(sink)  # the arrangement's own warning says it is left out


def test_a_likeness_of_a_material_is_no_material():
    ir, _ = compile_text("a glass-like bowl on the table.")
    bowl = next(o for o in ir.objects if o.noun == "bowl")
    assert bowl.attributes.material is None


@pytest.mark.parametrize(
    "text, noun",
    [
        ("torches at the bridge and at the corners of the courtyard garden.", "torch"),
        ("a swing in the corner of the playground.", "swing"),
        ("a lamppost at the edge of the park.", "lamppost"),
    ],
)
def test_a_part_of_a_place_that_sets_the_scene_is_said_to_be_left_out(text, noun):
    ir, sink = compile_text(text)
    assert all(not s or s[0] != "corner" for d, _, s in triples(ir))  # no room corner (nor a room)
    assert ir.room is None
    lost = [d for d in sink.items if d.code == "nlp-place-part"]
    assert len(lost) == 1 and lost[0].severity == "warning"
    assert noun in counts(ir)


def test_the_centre_of_a_place_is_the_scenes_centre():
    ir, sink = compile_text("a fountain at the centre of the plaza.")
    assert ("fountain", "in_centre", ()) in triples(ir)
    assert "nlp-place-part" not in codes(sink)


@pytest.mark.parametrize(
    "text, expected, room",
    [
        # a corner or a wall a building has outside: by the building, no room of it
        ("a goat stands at the corner of the barn.", ("goat", "at", ("barn",)), None),
        ("a rake leans against the wall of the shed.", ("rake", "against", ("shed",)), None),
        # inside it: the building is the room
        ("a goat sleeps in the corner of the barn.", ("goat", "in", ("corner",)), "barn"),
        ("a fern stands in the corner of the study.", ("fern", "in", ("corner",)), "study"),
    ],
)
def test_the_corner_of_a_building_is_its_rooms_only_from_inside(text, expected, room):
    ir, _ = compile_text(text)
    assert expected in triples(ir)
    assert (ir.room.noun if ir.room else None) == room


@pytest.mark.parametrize(
    "text, expected",
    [
        ("a fountain before the museum.", ("fountain", "in_front_of", ("museum",))),
        ("a dog lies before the fireplace.", ("dog", "in_front_of", ("fireplace",))),
        ("in the foreground (before the tent) a campfire.", ("campfire", "in_front_of", ("tent",))),
    ],
)
def test_before_a_thing_is_in_front_of_it(text, expected):
    ir, _ = compile_text(text)
    assert expected in triples(ir)


@pytest.mark.parametrize(
    "text, noun",
    [
        ("a boy waits on the steps before noon.", "noon"),
        ("two girls sit on a bench before sunset.", "sunset"),
        ("a man reads on the sofa before dinner.", "dinner"),
        ("two boys kick a ball on the lawn before the match.", "match"),  # a physical reading too
        ("a limousine waits beside the chapel before the ceremony.", "ceremony"),
    ],
)
def test_before_a_time_places_nothing(text, noun):
    ir, sink = compile_text(text)
    assert noun not in counts(ir)
    assert all(rel != "in_front_of" for _, rel, _ in triples(ir))
    said = [d for d in sink.items if noun in d.message]
    assert [d.code for d in said] == ["nlp-time"] and said[0].severity == "note"


def test_before_a_thing_the_catalog_models_stays_a_place():
    ir, _ = compile_text("a cat sleeps before the fire.")
    assert ("cat", "in_front_of", ("fire",)) in triples(ir)


@pytest.mark.parametrize(
    "text, noun, n, expected",
    [
        ("around 40 pupils stand in front of the school building.", "pupil", 40, "in_front_of"),
        ("about 15 sheep graze near the fence.", "sheep", 15, "beside"),
        ("around a dozen boats lie on the beach.", "boat", 12, "on"),
        ("About six chairs stand around the table.", "chair", 6, "around"),
    ],
)
def test_around_or_about_before_a_number_is_how_many_not_a_relation(text, noun, n, expected):
    ir, _ = compile_text(text)
    assert counts(ir)[noun] == n
    rels = {(d, rel) for d, rel, _ in triples(ir)}
    assert rels == {(noun, expected)}


def test_a_group_on_two_things_at_once_is_some_on_each():
    ir, sink = compile_text("Eight mugs stand on the counter and on the windowsill.")
    on = {s: o.count for o in ir.objects for r in ir.relations if r.dependent == o.id for s in r.supporters}
    assert sorted(on) == ["counter", "windowsill"] and sum(on.values()) == 8
    assert "nlp-split-support" in codes(sink) and "nlp-second-support" not in codes(sink)


def test_a_bare_plural_on_two_things_is_several_on_each():
    ir, _ = compile_text("books lie on the bed, and on the chair.")
    assert {("book", "on", ("bed",)), ("book", "on", ("chair",))} <= triples(ir)
    assert all(o.count > 1 for o in ir.objects if o.noun == "book")


def test_one_thing_on_two_things_keeps_the_first_and_says_so():
    ir, sink = compile_text("a kitten sleeps on the rug and also on the cushion.")
    assert triples(ir) == {("kitten", "on", ("rug",))}
    assert "nlp-second-support" in codes(sink)


@pytest.mark.parametrize(
    "text, first, second",
    [
        ("jars in the cupboard and on the counter.", ("jar", "in", ("cupboard",)), ("jar", "on", ("counter",))),
        ("ducks on the jetty and in the boats.", ("duck", "on", ("jetty",)), ("duck", "in", ("boat",))),
    ],
)
def test_two_places_joined_by_and_are_no_chain_of_holders(text, first, second):
    ir, _ = compile_text(text)
    got = triples(ir)
    assert first in got and second in got
    holders = {first[2][0], second[2][0]}
    assert not any(d in holders for d, _, _ in got)  # the cupboard is not on the counter


def test_a_thing_in_its_holder_on_a_support_is_still_a_chain():
    ir, _ = compile_text("A pencil in a mug stands on the desk.")
    assert triples(ir) == {("pencil", "in", ("mug",)), ("mug", "on", ("desk",))}


def test_a_list_of_places_closed_by_and_is_some_on_each():
    ir, sink = compile_text("candles stand on the piano, on the mantelpiece and on the sideboard.")
    assert {s for d, rel, s in triples(ir) if d == "candle" and rel == "on"} == {
        ("piano",),
        ("mantelpiece",),
        ("sideboard",),
    }
    assert "nlp-second-support" not in codes(sink)


def test_a_support_the_text_did_not_coordinate_is_no_second_place():
    # the clothes' phrase of 'others' is no second place of the kids
    ir, _ = compile_text("pupils on a big lawn, some dressed in green, others in yellow.")
    assert sum(o.count for o in ir.objects if o.noun == "pupil") <= 3
