"""Stage layout: where the other ends of a relation go when the dependent shares a place with them —
the two ends of a `between` on the top the dependent sits on, side by side at the wall in a room."""

from __future__ import annotations

import pytest

from avdt_compiler.diagnostics import Sink
from avdt_compiler.ir import Attributes, Room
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


def walls_at(layout, bx, reach: float = 0.05) -> set[str]:
    """The walls the box stands within `reach` of (two in a corner)."""
    W, D, _ = layout.room.dims
    out = set()
    for w, (axis, sign) in WALL_AXES.items():
        plane = sign * (W, D)[axis] / 2
        if abs((plane - bx.hi[axis]) if sign > 0 else (bx.lo[axis] - plane)) <= reach:
            out.add(w)
    return out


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
        assert walls_at(layout, b["e#1"]) & walls_at(layout, b["e#2"])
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


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize(
    "dep, how, ref",
    [("guitar", "against", "amplifier"), ("ladder", "against", "box"), ("bicycle", "beside", "cabinet")],
)
def test_what_stands_at_a_wall_brings_its_free_neighbour_to_that_wall(seed, dep, how, ref):
    """ "a ladder leans against the wall next to a box": the box, free, stands at that wall too,
    beside the ladder, not in the middle of the room."""
    ir = in_room(
        scene([("d", dep, 1), ("r", ref, 1)], [("d", how, "wall"), ("d", "beside", "r")]), "garage", (5.0, 4.0, 2.6)
    )
    layout, _, sink = lay(ir, seed=seed, catalog=real_catalog())
    b = boxes(layout)
    assert predicates.any_side(b["d#1"], b["r#1"])
    assert walls_at(layout, b["r#1"]) & walls_at(layout, b["d#1"], 0.05 if how == "against" else 0.6)


def test_a_picture_beside_a_thing_at_the_wall_still_hangs_and_in_front_of_one_stays_in_front():
    """Only what stands on the floor comes to the wall, and only along it: a picture next to the
    guitar hangs on the wall; a stool in front of the guitar is not pulled to the wall."""
    ir = in_room(
        scene(
            [("g", "guitar", 1), ("p", "picture", 1), ("s", "stool", 1)],
            [("g", "against", "wall"), ("g", "beside", "p"), ("g", "behind", "s")],
        ),
        "living room",
    )
    layout, graph, sink = lay(ir, seed=0, catalog=real_catalog())
    b = boxes(layout)
    assert b["p#1"].lo[2] >= 0.3  # on the wall, not on the floor
    assert not walls_at(layout, b["s#1"], 0.3) & walls_at(layout, b["g#1"])


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("n, who, roof", [(3, "man", "house"), (4, "man", "shed"), (2, "bird", "cottage")])
def test_all_of_a_count_stand_on_a_gable_roof_along_its_ridge_and_stay(seed, n, who, roof):
    """ "three men are standing on the roof of the house": all three on the ridge (below the
    chimney, not on the box top above it), held in place: a roof's slope would shed them."""
    ir = scene([("h", roof, 1), ("w", who, n)], [("w", "on", "h")])
    layout, _, sink = lay(ir, seed=seed, catalog=real_catalog())
    b = boxes(layout)
    house = b["h#1"]
    for i in range(1, n + 1):
        d = b[f"w#{i}"]
        assert predicates.on(d, house), i
        assert d.lo[2] < house.hi[2] - 0.05 or roof != "house"  # the ridge, under the chimney's top
        assert next(p for p in layout.placed if p.key == f"w#{i}").static
    assert "layout-no-free-spot" not in codes(sink)


def test_a_flat_top_is_no_ridge():
    """A table's or a box's top holds things over all of it; only a top that falls away from its
    highest line (a gable) is a ridge band."""
    from avdt_compiler.layout.geometry import Geom
    from avdt_compiler.layout.support import _ridge

    cat, sink = real_catalog(), Sink()
    for noun in ("table", "box", "bed"):
        assert _ridge(Geom(cat.model_for(noun, Attributes(), sink))) is None, noun
    level, lo2, hi2 = _ridge(Geom(cat.model_for("house", Attributes(), sink)))
    assert hi2[1] - lo2[1] < 0.6 and hi2[0] - lo2[0] > 5.0  # a band along the ridge (X)


def test_what_fits_a_small_top_only_turned_stands_on_its_middle():
    """A bird as long as a small stone is wide stands on it turned a quarter, on its middle (a
    random spot on a small rounded top tips it over)."""
    ir = scene([("s", "stone", 1), ("b", "bird", 1)], [("b", "on", "s")])
    for seed in range(3):
        layout, _, _ = lay(ir, seed=seed, catalog=real_catalog())
        b = boxes(layout)
        assert predicates.on(b["b#1"], b["s#1"])
        stone, bird = b["s#1"], b["b#1"]
        assert bird.size(0) > bird.size(1)  # turned: it is longer than the stone is deep
        assert abs(bird.c[0] - stone.c[0]) < 0.02 and abs(bird.c[1] - stone.c[1]) < 0.02
