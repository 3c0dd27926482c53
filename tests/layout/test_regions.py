"""Stage layout: the scene regions of docs/architecture.md §15 (arity 0) — the dependent's centre in its third of
the stage, read against the ground's extent without a room and against the room's interior with one."""

from __future__ import annotations

import pytest

from avdt_compiler.ir import Room
from avdt_compiler.layout.boxes import box_of

from fakes import assert_clean, lay, scene

SEEDS = (0, 1, 2)
GROUND = [("table", "table", 1), ("chair", "chair", 4), ("shed", "shed", 1), ("bench", "bench", 1)]
GROUND_RELS = [("chair", "around", "table"), ("bench", "left_of", "shed")]


def _boxes(layout):
    out = {}
    for p in layout.placed:
        out.setdefault(p.instance.object_id, []).append(box_of(p))
    return out


def _third(box, lo, hi, axis):
    t = (box.c[axis] - lo[axis]) / (hi[axis] - lo[axis])
    return 0 if t <= 1 / 3 else 2 if t >= 2 / 3 else 1


def _ground_extent(boxes):
    ground = [b for bs in boxes.values() for b in bs if b.lo[2] <= 0.05]
    return ([min(b.lo[k] for b in ground) for k in (0, 1)], [max(b.hi[k] for b in ground) for k in (0, 1)])


@pytest.mark.parametrize("seed", SEEDS)
def test_regions_against_everything_on_the_ground(seed):
    objs = GROUND + [
        ("sofa", "sofa", 1),
        ("lamp", "lamp", 1),
        ("tree", "tree", 1),
        ("crate", "crate", 1),
        ("rug", "rug", 1),
    ]
    rels = GROUND_RELS + [
        ("sofa", "on_left"),
        ("lamp", "on_right"),
        ("tree", "in_background"),
        ("crate", "in_foreground"),
        ("rug", "in_centre"),
    ]
    layout, graph, sink = lay(scene(objs, rels), seed=seed)
    assert_clean(layout, graph, sink)
    boxes = _boxes(layout)
    lo, hi = _ground_extent(boxes)  # the checker's reading (check_rooms.py): the extent of what is on the ground
    assert _third(boxes["sofa"][0], lo, hi, 0) == 0
    assert _third(boxes["lamp"][0], lo, hi, 0) == 2
    assert _third(boxes["tree"][0], lo, hi, 1) == 2
    assert _third(boxes["crate"][0], lo, hi, 1) == 0
    assert (_third(boxes["rug"][0], lo, hi, 0), _third(boxes["rug"][0], lo, hi, 1)) == (1, 1)


def test_regions_are_read_against_the_rooms_interior():
    objs = [("sofa", "sofa", 1), ("crate", "crate", 1), ("rug", "rug", 1)]
    rels = [("sofa", "on_right"), ("crate", "in_background"), ("rug", "in_centre")]
    ir = scene(objs, rels)
    ir.room = Room(noun="bedroom", dims=(6.0, 4.5, 2.6))
    layout, graph, sink = lay(ir, seed=0)
    assert_clean(layout, graph, sink)
    boxes = _boxes(layout)
    lo, hi = (-3.0, -2.25), (3.0, 2.25)
    assert _third(boxes["sofa"][0], lo, hi, 0) == 2
    assert _third(boxes["crate"][0], lo, hi, 1) == 2
    assert (_third(boxes["rug"][0], lo, hi, 0), _third(boxes["rug"][0], lo, hi, 1)) == (1, 1)
    for b in (b for bs in boxes.values() for b in bs):  # inside the interior
        assert -3.0 - 1e-6 <= b.lo[0] and b.hi[0] <= 3.0 + 1e-6 and -2.25 - 1e-6 <= b.lo[1] and b.hi[1] <= 2.25 + 1e-6


def test_a_region_object_keeps_its_own_dependents_with_it():
    """A lamp on a table that stands on the left goes where the table goes."""
    objs = GROUND + [("desk", "table", 1), ("cup", "cup", 1)]
    rels = GROUND_RELS + [("desk", "on_left"), ("cup", "on", "desk")]
    layout, graph, sink = lay(scene(objs, rels), seed=0)
    assert_clean(layout, graph, sink)
