"""Stage layout: `parallel_to`, `perpendicular_to` (the long sides line up, or cross) and `off` (down
from the supporter, close by), on objects and at a room's walls (docs/architecture.md §14)."""

from __future__ import annotations

import pytest
import test_rooms as rooms

from avdt_compiler.layout.boxes import Box, box_of
from avdt_compiler.layout.predicates import axes_angle, long_axis, main_axis
from avdt_compiler.relations import load_registry

from fakes import assert_clean, lay, real_catalog, scene

SEEDS = (0, 1, 2)


def _boxes(layout):
    return {p.instance.key: box_of(p) for p in layout.placed}


def test_long_axis_reads_the_own_width_and_depth_from_the_world_box():
    # a 2 × 0.5 bench, front −Y: long along X; turned a quarter (front +X): long along Y
    assert long_axis(Box.of((0, 0, 0), (2, 0.5, 1), front=(0.0, -1.0))) == (1.0, -0.0)
    assert axes_angle(long_axis(Box.of((0, 0, 0), (0.5, 2, 1), front=(1.0, 0.0))), (0.0, 1.0)) < 1e-6
    # a car 4.5 long (its depth, along its front) turned to face +X: long along X
    assert axes_angle(long_axis(Box.of((0, 0, 0), (4.5, 1.8, 1.4), front=(1.0, 0.0))), (1.0, 0.0)) < 1e-6
    assert long_axis(Box.of((0, 0, 0), (1, 1.05, 1), front=(0.0, -1.0))) is None  # about square
    assert main_axis(Box.of((0, 0, 0), (1, 1.05, 1), front=(0.0, -1.0))) == (1.0, 0.0)  # its width


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize(("relation", "cross"), [("parallel_to", 0.0), ("perpendicular_to", 90.0)])
def test_the_long_sides_line_up_or_cross(seed, relation, cross):
    """A bench by a table: along the table's length (parallel) or across it (perpendicular)."""
    objs = [("table", "table", 1), ("bench", "bench", 1)]
    layout, graph, sink = lay(scene(objs, [("bench", relation, "table")]), seed=seed, catalog=real_catalog())
    assert_clean(layout, graph, sink)
    b = _boxes(layout)
    bench, table = b["bench#1"], b["table#1"]
    assert abs(axes_angle(long_axis(bench), long_axis(table)) - cross) <= 15.0
    assert bench.gap_xy(table) <= 1.0  # on a side of it, close by
    holds = load_registry().get(relation).holds
    other = load_registry().get("perpendicular_to" if cross == 0.0 else "parallel_to").holds
    assert holds(bench, [table]) and not other(bench, [table])


@pytest.mark.parametrize("seed", SEEDS)
def test_parallel_to_a_turned_supporter_follows_its_turn(seed):
    """A car parked parallel to a bus that faces another car: the car's length follows the bus's."""
    objs = [("bus", "bus", 1), ("van", "van", 1), ("car", "car", 1)]
    rels = [("bus", "facing", "van"), ("car", "parallel_to", "bus")]
    layout, graph, sink = lay(scene(objs, rels), seed=seed, catalog=real_catalog())
    assert_clean(layout, graph, sink)
    b = _boxes(layout)
    assert axes_angle(main_axis(b["car#1"]), main_axis(b["bus#1"])) <= 15.0


@pytest.mark.parametrize("seed", SEEDS)
def test_off_is_down_from_the_supporter_close_by(seed):
    """A cup off the table: on the floor by the table, not on its top."""
    objs = [("table", "table", 1), ("cup", "cup", 1)]
    layout, graph, sink = lay(scene(objs, [("cup", "off", "table")]), seed=seed, catalog=real_catalog())
    assert_clean(layout, graph, sink)
    b = _boxes(layout)
    cup, table = b["cup#1"], b["table#1"]
    assert cup.lo[2] <= 0.02 and cup.gap_xy(table) <= 1.0
    assert cup.overlap(table, 0) <= 0.02 or cup.overlap(table, 1) <= 0.02


def test_off_does_not_hold_on_the_top():
    holds = load_registry().get("off").holds
    table = Box.of((0, 0, 0), (1.2, 0.8, 0.75))
    assert not holds(Box.of((0.5, 0.3, 0.75), (0.6, 0.4, 0.85)), [table])  # resting on it
    assert holds(Box.of((1.3, 0.3, 0.0), (1.4, 0.4, 0.1)), [table])  # on the floor beside it
    assert not holds(Box.of((4.0, 0.3, 0.0), (4.1, 0.4, 0.1)), [table])  # far from it


@pytest.mark.parametrize(("relation", "along"), [("parallel_to", True), ("perpendicular_to", False)])
@pytest.mark.parametrize("seed", (1, 2))
def test_at_a_wall_the_long_side_runs_along_it_or_across_it(relation, along, seed):
    """A bed parallel to the left wall lies along it (its length on Y); perpendicular, its length
    goes into the room (on X); within 0.6 m of the wall either way."""
    ir = rooms.scene(
        [("bed", "bed", 1)], [("bed", relation, ["wall_left"])], room=("bedroom", (4.0, 4.0, 2.6)), seed=seed
    )
    layout, sink = rooms.lay(ir)
    assert not sink.has_errors()
    bed = box_of(rooms.placed(layout, "bed")[0])
    assert (bed.size(1) > bed.size(0)) == along
    assert rooms.gap(layout, "wall_left", bed) <= 0.6
