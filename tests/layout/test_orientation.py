"""Stage layout: `opposite` and `far_from` (docs/architecture.md §14), and the frame rule — in_front_of / behind a
supporter whose orientation is explicit are read in its own frame, not the viewer's."""

from __future__ import annotations

import math

import pytest

from avdt_compiler.layout.boxes import box_of
from avdt_compiler.layout.predicates import angle_between

from fakes import assert_clean, lay, scene

SEEDS = (0, 1, 2)


def _boxes(layout):
    return {p.instance.key: box_of(p) for p in layout.placed}


@pytest.mark.parametrize("seed", SEEDS)
def test_opposite_stands_apart_and_faces_the_supporter(seed):
    layout, graph, sink = lay(scene([("bed", "bed", 1), ("desk", "desk", 1)], [("desk", "opposite", "bed")]), seed=seed)
    assert_clean(layout, graph, sink)
    b = _boxes(layout)
    desk, bed = b["desk#1"], b["bed#1"]
    assert desk.gap_xy(bed) >= 0.3
    assert angle_between(desk.front, desk.c, bed.c) <= 25.0


@pytest.mark.parametrize("seed", SEEDS)
def test_far_from_is_three_metres_box_to_box(seed):
    layout, graph, sink = lay(
        scene([("pond", "pond", 1), ("tent", "tent", 2)], [("tent", "far_from", "pond")]), seed=seed
    )
    assert_clean(layout, graph, sink)
    b = _boxes(layout)
    assert all(b[f"tent#{i}"].gap_xy(b["pond#1"]) >= 3.0 for i in (1, 2))


@pytest.mark.parametrize("seed", SEEDS)
def test_in_front_of_an_oriented_supporter_is_read_in_its_own_frame(seed):
    """The armchair faces the tv across the room (its orientation is explicit); the footstool in
    front of the armchair stands where the armchair looks, not towards the viewer."""
    objs = [("tv", "tv", 1), ("armchair", "armchair", 1), ("footstool", "footstool", 1)]
    rels = [("armchair", "opposite", "tv"), ("footstool", "in_front_of", "armchair")]
    layout, graph, sink = lay(scene(objs, rels), seed=seed)
    assert_clean(layout, graph, sink)  # the checker reads the same frame (verify.oriented_objects)
    b = _boxes(layout)
    chair, stool = b["armchair#1"], b["footstool#1"]
    assert chair.front[1] > 0.5  # it faces away from the viewer, towards the tv behind it
    assert angle_between(chair.front, chair.c, stool.c) <= 45.0  # in the viewer's frame: 180°


def test_without_an_explicit_orientation_in_front_of_is_the_viewers_side():
    layout, graph, sink = lay(
        scene([("armchair", "armchair", 1), ("footstool", "footstool", 1)], [("footstool", "in_front_of", "armchair")]),
        seed=0,
    )
    assert_clean(layout, graph, sink)
    b = _boxes(layout)
    assert b["footstool#1"].hi[1] <= b["armchair#1"].lo[1] + 0.02  # towards the viewer (−Y)
    assert not math.isclose(b["footstool#1"].c[1], b["armchair#1"].c[1])


@pytest.mark.parametrize("seed", SEEDS)
def test_facing_away_turns_its_back_to_the_supporter(seed):
    layout, graph, sink = lay(
        scene([("tv", "tv", 1), ("armchair", "armchair", 1)], [("armchair", "facing_away", "tv")]), seed=seed
    )
    assert_clean(layout, graph, sink)
    b = _boxes(layout)
    chair, tv = b["armchair#1"], b["tv#1"]
    assert chair.gap_xy(tv) > 0.0
    assert angle_between(chair.front, chair.c, tv.c) >= 155.0  # its back, not its front, to the tv


@pytest.mark.parametrize("seed", SEEDS)
def test_outside_stands_out_of_the_supporter_close_by_at_its_level(seed):
    """Out of the bowl's footprint, but by it (not `far_from`), and on the bowl's level: an apple
    outside a bowl on a table is on the table, not on the floor beneath."""
    objs = [("table", "table", 1), ("bowl", "bowl", 1), ("apple", "apple", 2)]
    rels = [("bowl", "on", "table"), ("apple", "outside", "bowl")]
    layout, graph, sink = lay(scene(objs, rels), seed=seed)
    assert_clean(layout, graph, sink)
    b = _boxes(layout)
    bowl = b["bowl#1"]
    for i in (1, 2):
        apple = b[f"apple#{i}"]
        assert apple.overlap(bowl, 0) <= 0.02 or apple.overlap(bowl, 1) <= 0.02
        assert apple.gap_xy(bowl) <= 3.0
        assert abs(apple.lo[2] - bowl.lo[2]) <= 0.05
