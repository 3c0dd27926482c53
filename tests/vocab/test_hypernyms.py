"""Open vocabulary: mapping nouns a catalog lacks to its nearest kind through WordNet."""

from __future__ import annotations

import pytest

from avdt_compiler.vocab import nearest_kind

from vocab_kinds import HELD_OUT, KINDS

# The issue's own examples and the brief's: each must map exactly.
NAMED = {
    "loveseat": "sofa",
    "pine": "tree",
    "hatchback": "car",
    "terrier": "dog",
    "mansion": "house",
    "armchair": "chair",
    "beagle": "dog",
    "tulip": "plant",
    "sedan": "car",
    "oak": "tree",
    "recliner": "chair",
    "skyscraper": "building",
    "daisy": "flower",
    "kitten": "cat",
}


def test_kind_list_is_realistic_and_held_out_nouns_are_missing_from_it():
    assert len(KINDS) >= 120 and len(set(KINDS)) == len(KINDS)
    assert len(HELD_OUT) >= 25
    assert not set(HELD_OUT) & set(KINDS)


@pytest.mark.parametrize(("noun", "kind"), sorted(NAMED.items()))
def test_named_examples(noun, kind):
    assert nearest_kind(noun, KINDS) == (kind, "hypernym")


def test_held_out_accuracy_at_least_90_percent():
    wrong = {}
    for noun, acceptable in HELD_OUT.items():
        found = nearest_kind(noun, KINDS)
        if found is None or found[0] not in acceptable:
            wrong[noun] = found
    right = len(HELD_OUT) - len(wrong)
    assert right / len(HELD_OUT) >= 0.90, f"{right}/{len(HELD_OUT)} right; wrong: {wrong}"


def test_exact_and_plural_names_are_exact():
    assert nearest_kind("sofa", KINDS) == ("sofa", "exact")
    assert nearest_kind("Chairs", KINDS) == ("chair", "exact")
    assert nearest_kind("coffee tables", KINDS) == ("coffee table", "exact")


def test_wordnet_synonyms_are_synonyms_and_names_come_back_as_given():
    assert nearest_kind("couch", ["Sofa", "Chair"]) == ("Sofa", "synonym")
    # "speaker" is mostly a person who talks; a catalog with loudspeakers means the device.
    assert nearest_kind("speaker", KINDS) == ("loudspeaker", "synonym")


def test_names_in_another_spelling_and_compounds_wordnet_lacks():
    # WordNet spells it "wineglass"; the catalog's "wine glass" is the same synset.
    assert nearest_kind("wineglass", ["wine glass", "cup"]) == ("wine glass", "synonym")
    # "stuffed animal" is not in WordNet; its head must not make every animal a teddy bear.
    assert nearest_kind("salmon", ["stuffed animal", "fish"]) == ("fish", "hypernym")
    assert nearest_kind("wolf", ["stuffed animal"]) is None


def test_synonym_names_passed_by_the_caller_are_matched():
    # The catalog passes kind names and synonyms; the caller maps a synonym back to its kind.
    assert nearest_kind("recliner", ["seat", "table"]) == ("seat", "hypernym")


def test_generic_ancestors_are_never_answers():
    # Everything is an object or an artifact; a catalog naming those must not swallow all nouns.
    assert nearest_kind("hatchback", ["object", "artifact", "whole", "entity"]) is None
    assert nearest_kind("beagle", ["organism", "living thing"]) is None


def test_abstract_and_unknown_nouns_have_no_kind():
    assert nearest_kind("joy", KINDS) is None
    assert nearest_kind("idea", KINDS) is None
    assert nearest_kind("blorptron", KINDS) is None


def test_marginal_senses_do_not_lead_astray():
    # "mug" also names a chump and a face; it must not become a person.
    assert nearest_kind("mug", KINDS) is None or nearest_kind("mug", KINDS)[0] != "person"
    # "lamb": the young sheep, not the untagged "sweet innocent person".
    assert nearest_kind("lamb", KINDS) == ("sheep", "hypernym")


def test_cousins_through_a_small_shared_ancestor():
    assert nearest_kind("ottoman", ["chair", "table", "person"]) == ("chair", "hypernym")
    assert nearest_kind("bin", ["trash can", "table"]) == ("trash can", "hypernym")
    # The shared ancestor of a canoe and a car is "conveyance": too broad to answer with.
    assert nearest_kind("canoe", ["car", "truck"]) is None


def test_a_catalog_synonym_claims_only_senses_akin_to_its_kind():
    # A catalog that calls its computer case a "tower" does not mean lighthouses and silos.
    assert nearest_kind("lighthouse", {"computer": "computer", "tower": "computer"}) is None
    assert nearest_kind("lighthouse", {"tower": "tower", "computer": "computer"}) == ("tower", "hypernym")
    # A synonym one step above its kind still claims: the catalog's house answers to "building".
    assert nearest_kind("skyscraper", {"house": "house", "building": "house"}) == ("building", "hypernym")


def test_a_compound_on_the_way_up_lends_its_head():
    # crib → baby bed → furniture: no kind names "baby bed", but its head is a kind of furniture too.
    assert nearest_kind("crib", ["bed", "trash can"]) == ("bed", "hypernym")
    # The head must be kin: a hot dog's "dog" is a sandwich's word, not an animal's.
    assert nearest_kind("hot dog", ["dog"]) is None


def test_a_direct_hypernym_beats_the_synonym_of_a_rarer_reading():
    # Mostly a car with a folding roof; rarely a sofa bed.
    assert nearest_kind("convertible", ["car", "sofa bed"]) == ("car", "hypernym")


def test_siblings_under_a_mid_sized_family():
    # vessel and equine hold more than a hundred synsets each, yet are specific enough.
    assert nearest_kind("yacht", ["boat", "car"]) == ("boat", "hypernym")
    assert nearest_kind("donkey", ["horse", "dog"]) == ("horse", "hypernym")


def test_a_fruit_named_like_its_tree_is_the_fruit_unless_the_tree_is_said():
    fruit = ("apple", "pear", "orange", "lemon")
    assert nearest_kind("peach", ("tree", *fruit))[0] in fruit
    assert nearest_kind("lime", ("tree", *fruit))[0] in ("orange", "lemon")
    assert nearest_kind("oak", ("tree", *fruit)) == ("tree", "hypernym")  # no fruit reading at all
    assert nearest_kind("peach tree", ("tree", *fruit)) == ("tree", "hypernym")


def test_a_declared_class_keeps_a_name_to_its_kinds_family():
    # Without a class "mouse" and "drill" are also a rodent and a baboon; a catalog that says
    # they are made things gets no rat → mouse, no baboon → drill.
    assert nearest_kind("rat", ["mouse", "table"]) == ("mouse", "hypernym")
    assert nearest_kind("rat", ["mouse", "table"], {"mouse": "noun.artifact"}) is None
    assert nearest_kind("baboon", ["drill", "table"], {"drill": "noun.artifact"}) is None


def test_a_kind_wordnet_lacks_stands_for_what_its_synonyms_share():
    phone = {
        "smartphone": "smartphone",
        "mobile": "smartphone",
        "cell phone": "smartphone",
        "mobile phone": "smartphone",
    }
    assert nearest_kind("cellular telephone", phone) == ("mobile phone", "synonym")
    # "mobile" is also the Mobile River, an instance: no catalog name claims one.
    assert nearest_kind("danube", phone) is None


def test_a_synonyms_broader_sense_answers_below_it_not_beside_it():
    pig = {"pig": "pig", "swine": "pig"}
    assert nearest_kind("warthog", pig) == ("swine", "hypernym")
    assert nearest_kind("alpaca", pig) is None  # an even-toed ungulate beside the swine


def test_cousins_are_nearer_than_ancestors_may_be():
    # harbour → refuge → shelter → tent: three steps; a kind below a broad noun must be much of it.
    assert nearest_kind("harbour", ["tent", "table"]) is None
    assert nearest_kind("article", ["paper", "table"]) is None


def test_a_rarer_reading_of_another_class_answers_only_from_near():
    # Popcorn is mostly the food; the popcorn plant's far ancestor "plant" says nothing about it.
    assert nearest_kind("popcorn", ["plant", "table"]) is None
    assert nearest_kind("tulip", ["plant", "table"]) == ("plant", "hypernym")


def test_an_untagged_rare_reading_does_not_answer_for_a_tagged_main_one():
    # A flag is the banner (tagged 31 times); the untagged paving-stone reading must not make it a
    # stone when the banner reaches no kind. A labelled placeholder is the better answer.
    assert nearest_kind("flag", ["stone", "table"]) is None
    assert nearest_kind("bell", ["window", "table"]) is None
    # A tagged rarer reading still answers when the main one reaches nothing.
    assert nearest_kind("tulip", ["plant", "table"]) == ("plant", "hypernym")
