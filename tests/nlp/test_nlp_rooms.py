"""English front end, rooms (docs/architecture.md §13): room nouns and sizes, part ids as supporters, doors and windows.

Our own sentences (tests/nlp/rooms_cases.jsonl), compared exactly: the room's noun (`null`: no
room) and, where the text gives them, its width, depth (and height); noun counts; relation
triples with part ids as written (`wall_back` must be `wall_back`).
"""

from __future__ import annotations

import pytest

from nlp_helpers import HERE, compile_text, counts, load_cases

CASES = load_cases(HERE / "rooms_cases.jsonl")


def _triples(ir) -> set:
    noun = {o.id: o.noun for o in ir.objects}
    return {(noun[r.dependent], r.relation, tuple(sorted(noun.get(s, s) for s in r.supporters))) for r in ir.relations}


def _want(case) -> set:
    return {(d, r, tuple(sorted(s if isinstance(s, list) else [s]))) for d, r, s in case["relations"]}


@pytest.mark.parametrize("case", CASES, ids=lambda c: c["id"])
def test_room_case(case):
    ir, _ = compile_text(case["text"] + "\n", name=f"{case['id']}.txt")
    if case["room"] is None:
        assert ir.room is None
    else:
        assert ir.room is not None and ir.room.noun == case["room"]
    if "dims" in case:
        assert ir.room.dims is not None
        assert all(abs(a - b) <= 0.01 for a, b in zip(ir.room.dims, case["dims"])), ir.room.dims
    assert counts(ir) == case["objects"]
    assert _triples(ir) == _want(case)


def test_a_room_part_is_never_an_object_nor_what_it_refers_to():
    ir, _ = compile_text("A shelf hangs on the wall. A clock stands on it. The walls are white.\n")
    assert [o.noun for o in ir.objects] == ["shelf", "clock"]
    assert _triples(ir) == {("shelf", "on", ("wall",)), ("clock", "on", ("shelf",))}


def test_room_noun_gives_no_warning_but_outdoor_places_still_do():
    _, sink = compile_text("A lamp stands in the bedroom.\n")
    assert not [d for d in sink.items if d.code == "nlp-place"]
    ir, sink = compile_text("A lamp stands in the garden.\n")
    assert ir.room is None and [d.code for d in sink.items] == ["nlp-place"]


def test_compounds_of_room_words_are_objects():
    ir, _ = compile_text("A floor lamp stands next to the kitchen table. A wall clock is above the ceiling fan.\n")
    assert counts(ir) == {"floor lamp": 1, "kitchen table": 1, "wall clock": 1, "ceiling fan": 1}
    assert ir.room is None  # "the kitchen table" names no room, "a floor lamp" no floor


def test_a_compound_wordnet_reads_as_a_building_is_no_room():
    # "hall" is a room kind, "a city hall" a building: standing in front of it is a relation
    ir, sink = compile_text("A stone fountain stands in front of the old city hall.\n")
    assert ir.room is None
    assert _triples(ir) == {("fountain", "in_front_of", ("city hall",))}


def test_windows_of_an_outdoor_scene_with_buildings_make_no_room():
    # the windows and the door are the houses' (and the church's), not those of a room around them
    ir, _ = compile_text("Two red houses with flower boxes under the windows stand next to a small church.\n")
    assert ir.room is None
    ir, _ = compile_text("A bicycle leans under a window beside the blue door of a little house.\n")
    assert ir.room is None
    ir, _ = compile_text("A cat sleeps under the window.\n")
    assert ir.room is not None  # a window of nothing named is still the room's
