"""Open vocabulary: the shipped WordNet table, physical/place/container decisions, plurals."""

from __future__ import annotations

import subprocess
import sys

import pytest

from avdt_compiler.vocab import is_container, is_physical, is_place, lemmatize_noun
from avdt_compiler.vocab.categories import (
    ABSTRACT,
    NEUTRAL,
    PHYSICAL,
    is_clothing,
    is_ground,
    is_scenery,
    is_view,
    is_wearable,
    sense_class,
)
from avdt_compiler.vocab.table import wordnet


def test_table_loads_whole_wordnet_noun_lexicon():
    wn = wordnet()
    assert len(wn) > 117_000  # WordNet 3.0 has 117,798 noun lemmas
    assert wn.synset_count > 82_000
    assert "living room" in wn and "living_room" not in wn  # underscores became spaces


def test_table_sense_one_of_table_is_the_data_table():
    # The reason for weighing: WordNet's most frequent sense of "table" is not the furniture.
    first, *rest = wordnet().senses("table")
    assert (first.lexname, first.count) == ("noun.group", 52)
    assert sense_class(first) == NEUTRAL
    furniture = [s for s in rest if s.lexname == "noun.artifact"]
    assert sum(s.count for s in furniture) == 30


@pytest.mark.parametrize(
    "noun",
    [
        "table",
        "chair",
        "apple",
        "man",
        "tree",
        "bed",
        "carpet",
        "cup",
        "lamp",
        "dog",
        "boy",
        "book",
        "dictionary",
        "mug",
        "light",
        "person",
        "people",
        "coffee table",
        "apples",
    ],
)
def test_physical_nouns(noun):
    assert is_physical(noun)


@pytest.mark.parametrize(
    "noun",
    [
        "joy",
        "hope",
        "idea",
        "silence",
        "evening",
        "happiness",
        "thought",
        "love",
        "truth",
        "music",
        "question",
        "week",
        "crowd",
    ],
)
def test_abstract_nouns(noun):
    assert not is_physical(noun)


def test_hope_is_abstract_despite_its_person_sense():
    senses = wordnet().senses("hope")
    assert any(s.lexname == "noun.person" and s.count > 0 for s in senses)
    assert not is_physical("hope")


def test_unknown_words_count_as_physical_so_the_catalog_can_place_a_placeholder():
    assert "minifig" not in wordnet()
    assert is_physical("minifig")
    assert is_physical("blorptron 3000")
    assert not is_place("minifig") and not is_container("minifig")


def test_sentence_nouns_from_spacy():
    spacy = pytest.importorskip("spacy")
    from avdt_compiler.nlp.spacy_model import model_name

    nlp = spacy.load(model_name(), exclude=["ner"])
    doc = nlp("With joy and hope, a boy with an idea stands beside a tree.")
    nouns = [t.lemma_.lower() for t in doc if t.pos_ == "NOUN"]
    assert {"joy", "hope", "idea", "boy", "tree"} <= set(nouns)
    assert [n for n in nouns if is_physical(n)] == ["boy", "tree"]


@pytest.mark.parametrize(
    "noun",
    [
        "kitchen",
        "garden",
        "room",
        "park",
        "yard",
        "living room",
        "bedroom",
        "hallway",
        "basement",
        "street",
        "field",
        "forest",
        "floor",
        "ground",
        "shop",
    ],
)
def test_places(noun):
    assert is_place(noun)


@pytest.mark.parametrize(
    "noun",
    [
        "hill",
        "knoll",
        "dune",
        "slope",
        "hillside",
        "terrace",
        "patio",
        "courtyard",
        "square",
        "piazza",
        "meadow",
        "lawn",
        "beach",
        "schoolyard",
    ],
)
def test_grounds_are_things_not_places(noun):
    # landforms and bounded grounds stand in the scene with what is on them (docs/architecture.md §6)
    assert is_ground(noun) and not is_place(noun)


@pytest.mark.parametrize(
    "noun",
    ["garden", "park", "yard", "backyard", "street", "field", "mountain", "valley", "coast", "bank", "city", "forest"],
)
def test_enclosing_areas_are_no_grounds(noun):
    assert not is_ground(noun)


@pytest.mark.parametrize(
    "noun",
    [
        "table",
        "bench",
        "bed",
        "chair",
        "carpet",
        "house",
        "cottage",
        "tree",
        "car",
        "fireplace",
        "window",
        "door",
        "wardrobe",
        "cabinet",
        "tent",
        "minifig",
        "joy",
    ],
)
def test_not_places(noun):
    assert not is_place(noun)


@pytest.mark.parametrize(
    "noun",
    [
        "cup",
        "bowl",
        "box",
        "basket",
        "vase",
        "bucket",
        "mug",
        "glass",
        "jar",
        "bottle",
        "pot",
        "pan",
        "bag",
        "crate",
        "tray",
        "sink",
        "bathtub",
        "drawer",
        "teapot",
        "fridge",
        "wardrobe",
        "cupboard",
        "oven",
        "aquarium",
        "cage",
        "wheelbarrow",
        "cart",
    ],
)
def test_containers(noun):
    assert is_container(noun)


@pytest.mark.parametrize(
    "noun",
    [
        "table",
        "chair",
        "apple",
        "dog",
        "car",
        "truck",
        "bicycle",
        "pram",
        "bus",
        "lamp",
        "bed",
        "sofa",
        "tree",
        "plate",
        "shelf",
        "knife",
        "spoon",
        "man",
        "house",
        "joy",
        "minifig",
    ],
)
def test_not_containers(noun):
    assert not is_container(noun)


@pytest.mark.parametrize(
    "noun",
    [
        "cloak",
        "cloth",
        "top",
        "shawl",
        "tracksuit",
        "jogsuit",
        "hairclip",
        "hair band",
        "headband",
        "wristband",
        "overalls",
    ],
)
def test_wearable_nouns(noun):
    # what a person said to be in it or to wear it wears, though not all of these are mostly clothes
    assert is_wearable(noun)


@pytest.mark.parametrize(
    "noun", ["ring", "band", "armchair", "backpack", "car", "boat", "tub", "hammock", "row", "queue"]
)
def test_not_wearable_nouns(noun):
    # a person in a ring (of children), in an armchair, in a boat is placed, not dressed
    assert not is_wearable(noun)


@pytest.mark.parametrize(
    "noun", ["landscape", "seascape", "scenery", "view", "panorama", "vista", "backdrop", "snapshot", "photograph"]
)
def test_views(noun):
    # the scenery or the photograph of it that a description looks at, not a thing in it
    assert is_view(noun)


@pytest.mark.parametrize("noun", ["frame", "painting", "picture", "set", "hill", "lake", "garden", "poster"])
def test_not_views(noun):
    # a frame is mostly the framework, its film frame a lesser reading; a painting is a thing
    assert not is_view(noun)


def test_scenery_is_a_view_that_is_no_photograph():
    assert is_scenery("landscape") and is_scenery("vista") and is_scenery("scenery")
    assert is_view("snapshot") and not is_scenery("snapshot") and not is_scenery("photo")


def test_clothing_is_stricter_than_wearable():
    assert not is_clothing("cloak") and not is_clothing("cloth") and is_clothing("pullover")


def test_publications_filed_under_communication_are_physical():
    senses = wordnet().senses("dictionary")
    assert [s.lexname for s in senses] == ["noun.communication"]
    assert sense_class(senses[0]) == PHYSICAL
    assert sense_class(wordnet().senses("idea")[0]) == ABSTRACT


@pytest.mark.parametrize(
    ("plural", "singular"),
    [
        ("apples", "apple"),
        ("mice", "mouse"),
        ("knives", "knife"),
        ("boxes", "box"),
        ("dishes", "dish"),
        ("buses", "bus"),
        ("benches", "bench"),
        ("cherries", "cherry"),
        ("children", "child"),
        ("women", "woman"),
        ("geese", "goose"),
        ("shelves", "shelf"),
        ("couches", "couch"),
        ("glasses", "glass"),
        ("people", "person"),
        ("species", "species"),
        ("news", "news"),
        ("sheep", "sheep"),
        ("bus", "bus"),
        ("glass", "glass"),
        ("mattress", "mattress"),
        ("coffee tables", "coffee table"),
        ("living rooms", "living room"),
        ("Desk Lamps", "desk lamp"),
        ("oldtimers", "oldtimer"),
        ("TVs", "tv"),
    ],
)
def test_lemmatize_noun(plural, singular):
    assert lemmatize_noun(plural) == singular


def test_import_is_light_and_loads_nothing():
    probe = (
        "import sys, avdt_compiler.vocab as v\n"
        "from avdt_compiler.vocab.table import wordnet\n"
        "heavy = {'spacy', 'numpy', 'trimesh', 'mujoco', 'pxr', 'scipy', 'nltk', 'pydantic'}\n"
        "print(sorted(heavy & set(sys.modules)), wordnet.cache_info().currsize)\n"
    )
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["[]", "0"]
