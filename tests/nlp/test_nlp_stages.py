"""English front end, stage by stage: phrases (Fig. 4), blocks, retagging, noun POSIs, roles, joins."""

from __future__ import annotations

import pytest

from avdt_compiler.diagnostics import Sink
from avdt_compiler.nlp.block_meaning import HOLDING
from avdt_compiler.nlp.blocks import cut_blocks
from avdt_compiler.nlp.coordination import join_sentence
from avdt_compiler.nlp.nounphrase import NounPosi, read_items
from avdt_compiler.nlp.phrases import PhraseMatcher
from avdt_compiler.nlp.posi import read_facts
from avdt_compiler.nlp.retag import repair_tags
from avdt_compiler.relations import Registry, RelationSpec

from nlp_helpers import registry, sentence_of


def blocks_of(text):
    sentence, marks = sentence_of(text)
    blocks = cut_blocks(sentence.words, marks, registry())
    for b in blocks:
        repair_tags(b)
    return sentence, marks, blocks


def block_texts(text):
    return [" ".join(w.text for w in b.words) for b in blocks_of(text)[2]]


def nouns_of(text) -> list[NounPosi]:
    sentence, marks, blocks = blocks_of(text)
    by_first = {m.first: m for m in marks}
    return [x for k, b in enumerate(blocks) for x in read_items(b.words, by_first, k) if isinstance(x, NounPosi)]


def facts_of(text, sink=None):
    sentence, marks, blocks = blocks_of(text)
    by_first = {m.first: m for m in marks}
    mains, extras = [], []
    for k, b in enumerate(blocks):
        main, *more = read_facts(read_items(b.words, by_first, k), b.span, b.has_verb, registry(), sentence.words)
        mains.append(main)
        extras.extend(more)
    return join_sentence(mains, extras, sink or Sink(), registry())


def summary(facts):
    """[(dependent lemmas, [(relation, supporter lemmas)])] of facts."""
    return [
        ([d.lemma for d in f.dependents], [(r.name, [s.lemma for s in r.supporters]) for r in f.relations])
        for f in facts
    ]


# ── phrases (Fig. 4) ─────────────────────────────────────────────────────────────────────────────


def test_compound_phrase_is_one_preposition():
    sentence, marks = sentence_of("On the left side of the carpet is a sofa.")
    assert [(m.name, sentence.words[m.first].text, sentence.words[m.last].text) for m in marks] == [
        ("left_of", "On", "of")
    ]
    assert all(w.pos == "ADP" for w in sentence.words[marks[0].first : marks[0].last + 1])


def test_left_read_as_the_verb_leave_still_names_the_relation():
    sentence, marks = sentence_of("A spoon is left to the plate.")
    assert [m.name for m in marks] == ["left_of"]


def test_longest_phrase_wins_and_single_words_must_be_prepositions():
    assert [m.name for m in sentence_of("A couch is in front of the carpet.")[1]] == ["in_front_of"]
    assert [m.name for m in sentence_of("A round table stands on the rug.")[1]] == ["on"]  # not 'around'
    assert [m.name for m in sentence_of("Chairs surround the table.")[1]] == ["around"]  # a verb phrase


def test_phrases_come_only_from_the_registry():
    custom = Registry([RelationSpec(name="facing", phrases=("across from",))])
    sentence, _ = sentence_of("The sofa is across from the TV, on the rug.")
    marks = PhraseMatcher(custom).find(sentence.words)
    assert [m.name for m in marks] == ["facing"]


# ── blocks ───────────────────────────────────────────────────────────────────────────────────────


def test_blocks_cut_at_conjunctions_and_punctuation():
    assert block_texts("On the table stands a bowl and in the bowl lie 2 apples.") == [
        "On the table stands a bowl",
        "in the bowl lie 2 apples",
    ]
    assert block_texts("A lamp is on the desk, behind the laptop.") == ["A lamp is on the desk", "behind the laptop"]
    assert block_texts(
        "On the left side of the cottage are 2 trees and 3 trees are growing on the right side of the cottage."
    )[1].startswith("3 trees")


def test_blocks_keep_between_x_and_y_and_coordinated_adjectives():
    assert len(block_texts("Between the bed and the wardrobe stands a mirror.")) == 1
    assert len(block_texts("A black and white cat sleeps on the sofa.")) == 1
    assert len(block_texts("A big, red ball is under the chair.")) == 1


def test_a_relative_clause_is_a_block_of_its_own():
    assert block_texts("A cat sits in the box that is on the table.") == [
        "A cat sits in the box",
        "that is on the table",
    ]


# ── retagging the small model's traps ─────────────────────────────────────────────────────────


def test_position_verb_read_as_noun_is_a_verb_again():
    sentence, _, blocks = blocks_of("In the sink lie three plates.")
    lie = next(w for w in sentence.words if w.lower == "lie")
    assert lie.pos == "VERB"
    assert [n.lemma for n in nouns_of("A pen and a notebook lie on the desk.")] == ["pen", "notebook", "desk"]


def test_a_noun_named_like_a_verb_stays_a_noun():
    assert "tv stand" in [n.lemma for n in nouns_of("On the TV stand is a lamp.")]


# ── noun POSIs ───────────────────────────────────────────────────────────────────────────────────


@pytest.mark.parametrize(
    "text, lemma, quantity",
    [
        ("Four glasses stand on the counter.", "glass", 4),
        ("A dozen eggs are in the carton.", "egg", 12),
        ("Two dozen eggs are in the carton.", "egg", 24),
        ("Half a dozen eggs are in the carton.", "egg", 6),
        ("On the shelf stand twenty-one books.", "book", 21),
        ("A hundred marbles are in the jar.", "marble", 100),
        ("In the bowl lie 2 apples.", "apple", 2),
        ("Flowers are in the vase.", "flower", 3),  # a bare plural: more than one
    ],
)
def test_quantities(text, lemma, quantity):
    np = next(n for n in nouns_of(text) if n.lemma == lemma)
    assert np.quantity == quantity


def test_compounds_attributes_and_lemmas():
    box, chair = nouns_of("A big blue box is beside the small green chair.")
    assert (box.lemma, box.attrs) == ("box", {"size": "large", "color": "blue"})
    assert (chair.lemma, chair.attrs) == ("chair", {"size": "small", "color": "green"})
    assert [n.lemma for n in nouns_of("A dining table stands near the fire pits.")] == ["dining table", "fire pit"]
    assert nouns_of("The TV is on the shelving.")[0].lemma == "tv"
    vase = nouns_of("A wooden vase stands on the tiny glass table.")
    assert vase[0].attrs == {"material": "wood"}
    assert (vase[1].lemma, vase[1].attrs) == ("table", {"size": "small", "material": "glass"})


@pytest.mark.parametrize(
    "text, det, ordinal",
    [
        ("Another chair is right of the desk.", "another", None),
        ("On each desk stands a lamp.", "each", None),
        ("A cushion lies on the other chair.", "other", None),
        ("On the third box is a cat.", "def", 3),
        ("On the last box is a cat.", "def", -1),
        ("One chair stands by the door.", "one", None),
    ],
)
def test_determiners_and_ordinals(text, det, ordinal):
    np = next(n for n in nouns_of(text) if n.lemma in ("chair", "desk", "box"))
    assert (np.det, np.ordinal) == (det, ordinal)


@pytest.mark.parametrize(
    "text, lemma, reason",
    [
        ("Full of hope, a girl stands in front of the door.", "hope", "non-physical"),
        ("In the garden, a bench stands under the tree.", "garden", "place"),
        ("A sofa is in the living room.", "living room", "place"),
        ("A cat sits on the edge.", "edge", "part"),  # "on the left" is a scene region (on_left)
        ("There is no lamp on the desk.", "lamp", "negated"),
    ],
)
def test_non_objects_are_marked(text, lemma, reason):
    np = next(n for n in nouns_of(text) if n.lemma == lemma)
    assert np.drop == reason


def test_posis_carry_lemma_quantity_block_position_and_role():
    """Paper Fig. 3: every noun POSI knows its lemma, quantity, block index, position and role."""
    facts = facts_of("On the table stands a bowl and in the bowl lie 2 apples.")
    posis = sorted((n for f in facts for n in f.nouns), key=lambda n: n.first)
    assert [(n.lemma, n.quantity, n.block, n.first, n.role) for n in posis] == [
        ("table", 1, 0, 1, "supporter"),
        ("bowl", 1, 0, 4, "dependent"),
        ("bowl", 1, 1, 8, "supporter"),
        ("apple", 2, 1, 11, "dependent"),
    ]


# ── roles and reordering ─────────────────────────────────────────────────────────────────────────


def test_both_word_orders_give_the_same_fact():
    assert (
        summary(facts_of("On the table is a vase."))
        == summary(facts_of("The vase is on the table."))
        == [(["vase"], [("on", ["table"])])]
    )


def test_between_takes_two_supporters():
    assert summary(facts_of("Between the bed and the wardrobe stands a mirror.")) == [
        (["mirror"], [("between", ["bed", "wardrobe"])])
    ]


def test_with_has_and_of_constructions():
    assert summary(facts_of("A basket with two loaves of bread stands on the table.")) == [
        (["basket"], [("on", ["table"])]),
        (["loaf"], [(HOLDING, ["basket"])]),
    ]
    assert summary(facts_of("The desk has a monitor on it.")) == [(["monitor"], [("on", ["desk"])])]
    # "contain" says inside, whatever the holder's model ("the suitcase contains a cat")
    assert summary(facts_of("The bowl contains four eggs.")) == [(["egg"], [("in", ["bowl"])])]
    assert summary(facts_of("A vase of flowers is on the table.")) == [
        (["vase"], [("on", ["table"])]),
        (["flower"], [(HOLDING, ["vase"])]),
    ]
    assert summary(facts_of("A cat sleeps on the edge of the desk.")) == [(["cat"], [("on", ["desk"])])]
    assert summary(facts_of("The glass is filled with water.")) == [(["glass"], [])]  # a substance


def test_passive_swaps_the_roles():
    assert summary(facts_of("The table is surrounded by chairs.")) == [(["chair"], [("around", ["table"])])]


def test_negation_marks_the_relation():
    facts = facts_of("The cat is not on the sofa.")
    assert [r.negated for r in facts[0].relations] == [True]


# ── joining a sentence's blocks ─────────────────────────────────────────────────────────────────


def test_coordinated_dependents_and_supporters():
    assert summary(facts_of("A pen and a notebook lie on the desk.")) == [(["pen", "notebook"], [("on", ["desk"])])]
    assert summary(facts_of("On the desk are a keyboard, a mouse and a monitor.")) == [
        (["keyboard", "mouse", "monitor"], [("on", ["desk"])])
    ]
    assert summary(facts_of("A rug lies in front of the sofa and the armchair.")) == [
        (["rug"], [("in_front_of", ["sofa", "armchair"])])
    ]


def test_relations_without_a_dependent_borrow_one():
    assert summary(facts_of("A lamp is on the desk, behind the laptop.")) == [
        (["lamp"], [("on", ["desk"]), ("behind", ["laptop"])])
    ]
    assert summary(facts_of("On the desk, behind the laptop, stands a lamp.")) == [
        (["lamp"], [("on", ["desk"]), ("behind", ["laptop"])])
    ]


def test_places_leave_with_a_warning_and_take_their_relation_along():
    sink = Sink()
    assert summary(facts_of("In the garden, a bench stands under the tree.", sink)) == [
        (["bench"], [("under", ["tree"])])
    ]
    assert [d.code for d in sink.items] == ["nlp-place"]
