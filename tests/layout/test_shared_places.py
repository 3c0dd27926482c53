"""Stage layout: where the other ends of a relation go when the dependent shares a place with them —
the two ends of a `between` on the top the dependent sits on, side by side at the wall in a room."""

from __future__ import annotations

import pytest

from avdt_compiler.ir import Room
from avdt_compiler.layout import predicates
from avdt_compiler.layout.boxes import box_of
from avdt_compiler.layout.room import WALL_AXES

from fakes import lay, real_catalog, scene


def boxes(layout):
    return {p.key: box_of(p) for p in layout.placed}


def in_room(ir, noun, dims=None):
    ir.room = Room(noun=noun, dims=dims)
    return ir


def codes(sink):
    return [d.code for d in sink.warnings]


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("ends, host", [("dog", "sofa"), ("cat", "couch"), ("candle", "table")])
def test_the_ends_of_a_between_join_the_top_the_dependent_sits_on(seed, ends, host):
    """ "a boy sits between two cats on a couch": the cats are on the couch too, with room for the
    boy between them (big dogs do not fit lying along the seat side by side: they sit)."""
    ir = scene(
        [("a", ends, 1), ("b", ends, 1), ("h", host, 1), ("mid", "child", 1)],
        [("mid", "between", "a", "b"), ("mid", "on", "h")],
    )
    layout, _, sink = lay(ir, seed=seed, catalog=real_catalog())
    b = boxes(layout)
    assert predicates.on(b["mid#1"], b["h#1"])
    assert predicates.between(b["mid#1"], b["a#1"], b["b#1"])
    for end in ("a#1", "b#1"):
        assert abs(b[end].lo[2] - b["mid#1"].lo[2]) < 0.02, end  # on the same top
    assert "layout-relation-unmet" not in codes(sink) and "layout-no-free-spot" not in codes(sink)


def at_wall(layout, bx) -> str | None:
    W, D, _ = layout.room.dims
    for w, (axis, sign) in WALL_AXES.items():
        plane = sign * (W, D)[axis] / 2
        if abs((plane - bx.hi[axis]) if sign > 0 else (bx.lo[axis] - plane)) <= 0.05:
            return w
    return None


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("mid, ends", [("nightstand", "bed"), ("cabinet", "wardrobe"), ("lamp", "sofa")])
def test_a_between_two_instances_in_a_room_stands_between_them(seed, mid, ends):
    """ "a bedside table between the two beds": the second bed stands at the first one's wall,
    beside it with room between, not pushed into the next corner (two sofas and a lamp do not fit
    along a 4 m wall: they stand at two walls, the lamp between them)."""
    ir = in_room(scene([("e", ends, 2), ("m", mid, 1)], [("m", "between", "e", "e")]), "bedroom", (4.0, 3.5, 2.6))
    layout, _, sink = lay(ir, seed=seed, catalog=real_catalog())
    b = boxes(layout)
    assert predicates.between(b["m#1"], b["e#1"], b["e#2"])
    if ends != "sofa":
        assert at_wall(layout, b["e#1"]) == at_wall(layout, b["e#2"]) is not None
    assert "layout-no-free-spot" not in codes(sink)


def test_a_wall_too_short_for_both_ends_and_the_gap_grows_the_room():
    """Two beds and a dining table between them do not fit along a 4 m wall: the room grows (with
    its warning) rather than leaving the table beside the beds."""
    ir = in_room(scene([("bed", "bed", 2), ("t", "table", 1)], [("t", "between", "bed", "bed")]), "hotel room")
    for seed in range(3):
        layout, _, sink = lay(ir, seed=seed, catalog=real_catalog())
        b = boxes(layout)
        assert predicates.between(b["t#1"], b["bed#1"], b["bed#2"]), seed
        assert "layout-no-free-spot" not in codes(sink)
