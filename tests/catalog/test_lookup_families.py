"""Catalog: the open vocabulary answers with a kind of the noun's own family, or with a labelled
placeholder; never a named river's "mobile", a room's "toilet" or a far cousin's mesh."""

from __future__ import annotations

import pytest

from avdt_compiler.catalog import lookup
from avdt_compiler.catalog.index import CATEGORY_CLASSES, SPECS, kind_class
from avdt_compiler.vocab.hypernyms import kind_family
from avdt_compiler.vocab.table import wordnet

# Nouns whose old answer came through a wrong mechanism, each with what it must not become:
# a proper name's sense claimed by a synonym (rivers → smartphone), a place sense claimed by a
# fixture (rooms → toilet), a food matched to an animal kind, a synonym's broader sense gathering
# siblings (even-toed ungulates → pig via "swine"), far cousins, a rare reading's far ancestor.
NOT = {
    "thames": "smartphone",
    "danube": "smartphone",
    "seine": "smartphone",
    "classroom": "toilet",
    "ballroom": "toilet",
    "pork": "bird",
    "veal": "bird",
    "mutton": "bird",
    "camel": "pig",
    "alpaca": "pig",
    "hippopotamus": "pig",
    "crater": "bed",
    "abyss": "window",
    "microscope": "game console",
    "baboon": "drill",
    "air": "campfire",
    "honey": "person",
    "cereal": "plant",
}


@pytest.mark.parametrize(("noun", "wrong"), sorted(NOT.items()))
def test_a_wrong_family_gives_a_placeholder(noun, wrong):
    assert lookup(noun)[0] != wrong
    assert lookup(noun) == (None, "placeholder")


# Answers the family rules must keep: hypernyms, near cousins among organisms, a synonym one
# step above its kind (the catalog's house answers to "building").
KEEP = {
    "zebra": "horse",
    "mule": "horse",
    "leopard": "cat",
    "trout": "fish",
    "steeple": "tower",
    "cathedral": "house",
    "wharf": "platform",
    "seat": "chair",
    "crib": "bed",
    "toast": "loaf",
    "warthog": "pig",
}


@pytest.mark.parametrize(("noun", "kind"), sorted(KEEP.items()))
def test_near_answers_stay(noun, kind):
    assert lookup(noun) == (kind, "hypernym")


def test_wordnet_marks_instances_which_its_lower_case_lemmas_cannot():
    wn = wordnet()
    assert all(wn.is_instance(s.synset) for s in wn.senses("danube"))
    assert not any(wn.is_instance(s.synset) for s in wn.senses("river"))
    # "mobile": the Mobile River and the city are instances; the hanging sculpture is a thing.
    assert sorted(wn.is_instance(s.synset) for s in wn.senses("mobile")) == [False, True, True]


def test_every_kind_has_a_family_and_categories_declare_classes():
    assert CATEGORY_CLASSES["animal"] == "noun.animal" and kind_class("mouse") == "noun.artifact"
    for name in SPECS:
        assert kind_family(name, kind_class(name)), name
    # The category wins where WordNet files the name there too: the catalog's palm is the tree,
    # not the hand's palm; its lawn is no plant in WordNet, so its own reading (a location) says.
    assert kind_family("palm", kind_class("palm")) == {"noun.plant"}
    assert kind_family("lawn", kind_class("lawn")) == {"noun.location"}
    assert kind_family("smartphone", kind_class("smartphone")) == {"noun.artifact"}
