"""English front end: "with" tells the parts of a thing (no objects, left out with a note) from its
companions (objects: on its top when they fit there, beside or around it otherwise). Parts are
WordNet's meronymy (vocab.categories.is_part_of), companions' places the catalog's sizes. Own
sentences of the kinds the external sets show."""

from __future__ import annotations

import pytest

from avdt_compiler.nlp import lexicon as lx
from avdt_compiler.vocab.categories import is_part_of

from nlp_helpers import codes, compile_text, counts, triples


@pytest.mark.parametrize(
    "text, holder, part",
    [
        # a storey is a part of a building, a tower or a lighthouse is one by the catalog
        ("A clock tower with four levels stands beside a lake.", "clock tower", "level"),
        ("An old lighthouse with three storeys stands on a rock.", "lighthouse", "storey"),
        ("A narrow brick house with three storeys.", "brick house", "storey"),
        ("A tall office building with twelve floors.", "office building", "floor"),  # not the room's
        # a mast is a spar, which WordNet has as a part of a ship
        ("A sailboat with a tall mast lies in the harbour.", "sailboat", "mast"),
        # a window of a door is its pane, not a window of the room (also run together)
        ("A green door with a small glass window.", "door", "window"),
        ("A shed door with a glasswindow.", "door", "glasswindow"),
    ],
)
def test_a_part_after_with_is_no_object_and_is_noted(text, holder, part):
    ir, sink = compile_text(text)
    assert counts(ir).get(holder, 0) == 1
    assert part not in counts(ir)
    assert any(d.code == "nlp-part" and f"'{part}'" in d.message for d in sink.items)


def test_what_a_building_is_built_of_is_the_building_for_who_stands_on_it():
    ir, _ = compile_text("Two workers are standing on the stonework of a church.")
    assert triples(ir) == {("worker", "on", ("church",))}
    assert "stonework" not in counts(ir)


@pytest.mark.parametrize(
    "text, cover, holder",
    [
        # cloth folds to fit the top it lies on, however wide it is laid out
        ("A narrow bed with a green bedspread stands under the window.", "bedspread", "bed"),
        ("A double bed with a white quilt and a lamp beside it.", "quilt", "double bed"),
        ("A small stool with a bath towel.", "bath towel", "stool"),
    ],
)
def test_a_cover_comes_on_its_holder_not_beside_it(text, cover, holder):
    ir, _ = compile_text(text)
    assert (cover, "on", (holder,)) in triples(ir)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("A bedside table with a clock.", ("clock", "on", ("bedside table",))),
        ("A computer with a keyboard stands on the desk.", ("keyboard", "beside", ("computer",))),
        ("A car with a red door.", ("door", "on", ("car",))),
        ("A cottage with a courtyard.", ("courtyard", "beside", ("cottage",))),
    ],
)
def test_a_companion_stays_an_object(text, expected):
    ir, sink = compile_text(text)
    assert expected in triples(ir)
    assert "nlp-part" not in codes(sink)


def test_wordnet_meronymy_picks_the_sense_of_the_part_by_its_whole():
    assert is_part_of("storey", "house")
    assert is_part_of("handle", "mug")
    assert not is_part_of("level", "tower", every_sense=True)  # a tower is no building in WordNet
    assert is_part_of("level", "tower", every_sense=True, also=("building",))
    assert not is_part_of("level", "tower", also=("building",))  # a spirit level, first
    assert not is_part_of("chair", "table", every_sense=True)
    assert not is_part_of("lamp", "nightstand", every_sense=True)
    # every made thing has segments and pieces: a whole that generic says nothing
    assert not is_part_of("segment", "table", every_sense=True)


def test_a_part_the_catalog_models_as_a_thing_of_its_own_is_an_object():
    assert is_part_of("keyboard", "computer")  # WordNet's computer is the whole system
    assert not lx.is_part_of("keyboard", "computer")  # the catalog's is the tower
    assert lx.is_part_of("level", "tower", building=True)
