"""Stage physics: settling with MuJoCo keeps apples in the bowl, the bowl on the table, the lamp up."""

from __future__ import annotations

import math

import numpy as np
import pytest

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.ir import Settings
from avdt_compiler.layout.poses import Layout
from avdt_compiler.physics import NoPhysics, settle
from avdt_compiler.physics.scene import pose_matrix
from avdt_compiler.physics.settler import SettleReport, settle_mujoco

from layout_fixtures import KITCHEN, apple_model, crate_model, instance, kitchen_layout, place, table_model


def bounds(p):
    """World AABB (min, max) of a Placed's visual parts."""
    m = pose_matrix(p.position, p.rotation)
    pts = np.vstack([np.asarray(part.mesh.vertices) @ m[:3, :3].T + m[:3, 3] for part in p.model.parts])
    return pts.min(axis=0), pts.max(axis=0)


def settled(layout, report=None):
    sink = Sink(Source("kitchen.txt", KITCHEN))
    out = settle_mujoco(layout, sink, report)
    return out, sink


@pytest.fixture(scope="module")
def kitchen():
    layout = kitchen_layout()
    out, sink = settled(layout)
    return layout, out, sink


def test_apples_stay_in_the_bowl(kitchen):
    _, out, sink = kitchen
    by = out.by_key()
    (blo, bhi) = bounds(by["bowl#1"])
    centre = (blo + bhi) / 2
    inner = by["bowl#1"].model.dims[0] / 2 - 0.008
    for k in ("apple#1", "apple#2", "apple#3"):
        lo, hi = bounds(by[k])
        c = (lo + hi) / 2
        assert math.hypot(c[0] - centre[0], c[1] - centre[1]) < inner, k
        assert blo[2] - 0.005 <= lo[2] < bhi[2] - 0.02, k  # down in the bowl, not on its rim
    assert not sink.items


def test_bowl_stays_on_the_table_and_the_lamp_hangs_still(kitchen):
    before, out, _ = kitchen
    by, was = out.by_key(), before.by_key()
    table_top = bounds(by["table#1"])[1][2]
    blo, bhi = bounds(by["bowl#1"])
    assert abs(blo[2] - table_top) < 0.005
    assert by["lamp#1"].position == was["lamp#1"].position and by["lamp#1"].rotation == was["lamp#1"].rotation
    assert bounds(by["lamp#1"])[0][2] >= table_top + 0.05


def test_settling_moves_bodies_down_onto_their_support():
    layout = kitchen_layout(gap=0.03)
    report = SettleReport()
    out, sink = settled(layout, report)
    was, by = layout.by_key(), out.by_key()
    assert was["bowl#1"].position[2] - by["bowl#1"].position[2] > 0.025
    assert abs(by["bowl#1"].position[2] - 0.75) < 0.004
    for k in ("apple#1", "apple#2", "apple#3"):
        assert by[k].position[2] < was[k].position[2] - 0.025
    assert report.reason in ("asleep", "slow") and report.steps > 10
    assert not sink.items


def test_no_nan_and_nothing_below_ground(kitchen):
    _, out, _ = kitchen
    for p in out.placed:
        assert all(math.isfinite(v) for v in (*p.position, *p.rotation))
        assert abs(sum(v * v for v in p.rotation) - 1.0) < 1e-9
        assert bounds(p)[0][2] >= -0.003, p.key


def test_a_thrown_out_object_is_reported_with_its_span():
    text = "On the table lies an apple."
    layout = Layout(
        [
            place(instance("table", 1, text), table_model(), 0, 0, 0),
            place(instance("apple", 1, text), apple_model(), 0.62, 0.0, 0.75),
        ],
        Settings(),
        0,
    )
    sink = Sink(Source("t.txt", text))
    out = settle_mujoco(layout, sink)
    warned = [d for d in sink.items if d.code == "settle-moved"]
    assert len(warned) == 1 and "apple#1" in warned[0].message
    assert text[warned[0].span.start : warned[0].span.end] == "apple"
    assert out.by_key()["apple#1"].position[2] < 0.1  # it fell to the floor


def test_initial_overlap_is_pushed_apart_gently():
    crate = crate_model()  # 40 cm crates laid out 5 cm into each other
    layout = Layout(
        [place(instance("box", 1), crate, 0, 0, 0), place(instance("box", 2), crate, 0.35, 0, 0)], Settings(), 0
    )
    report = SettleReport()
    out, sink = settled(layout, report)
    a, b = out.placed
    assert report.depenetration_steps > 0
    assert b.position[0] - a.position[0] > 0.395  # apart
    assert abs(a.position[0]) < 0.05 and abs(b.position[0] - 0.35) < 0.05  # not launched
    assert abs(a.position[2]) < 0.003 and abs(b.position[2]) < 0.003
    assert not sink.items


def test_settle_is_deterministic_and_leaves_its_input_alone():
    layout = kitchen_layout(gap=0.02)
    before = [(p.position, p.rotation) for p in layout.placed]
    one, _ = settled(layout)
    two, _ = settled(layout)
    assert [(p.position, p.rotation) for p in one.placed] == [(p.position, p.rotation) for p in two.placed]
    assert [(p.position, p.rotation) for p in layout.placed] == before
    assert one.settled and not layout.settled
    assert [p.key for p in one.placed] == [p.key for p in layout.placed]


def test_the_public_entry_point_and_the_no_physics_backend():
    layout = kitchen_layout(gap=0.02)
    assert settle(layout, Sink()).settled
    assert settle(layout, Sink(), NoPhysics()) is layout
    empty = Layout([], Settings(), 0)
    assert settle(empty, Sink()).settled


def test_things_laid_out_into_each_other_in_one_container_stay_put():
    """Two apples overlapping by 4 cm in the bowl (as a bunch of flowers in a vase is laid out):
    pushed apart they would jump out; they are excluded from colliding with each other instead."""
    floor = 0.758
    layout = kitchen_layout(apples_at=[(0.0, -0.02, floor), (0.0, 0.02, floor)])
    report = SettleReport()
    out, sink = settled(layout, report)
    was, by = layout.by_key(), out.by_key()
    for k in ("apple#1", "apple#2"):
        assert math.dist(was[k].position, by[k].position) < 0.01, k
    assert report.depenetration_steps == 0 and not sink.items


def test_a_fall_is_told_from_sinking_onto_the_support():
    text = "On the table lies an apple."
    table = table_model()
    sink = Sink(Source("t.txt", text))
    layout = Layout(
        [
            place(instance("table", 1, text), table, 0, 0, 0),
            place(instance("apple", 1, text), apple_model(), 0.0, 0.0, 0.76),
        ],
        Settings(),
        0,
    )
    settle_mujoco(layout, sink)
    assert not sink.items  # 1 cm above the top: it lands there, no warning
    floating = Layout(
        [layout.placed[0], place(instance("apple", 1, text), apple_model(), 0.0, 0.0, 0.95)], Settings(), 0
    )
    settle_mujoco(floating, sink)
    assert [d.code for d in sink.items] == ["settle-moved"] and "fell 0.20 m" in sink.items[0].message


def test_a_thing_laid_out_inside_a_solid_one_stays_inside():
    """A crate laid out within a solid 1 m block (a duck in a pond, a dog in a kennel whose model
    is solid): pushing it out would launch both; the pair is excluded from colliding instead, and
    the crate still rests on the ground."""
    block = crate_model(1.0)
    layout = Layout(
        [place(instance("kennel", 1), block, 0, 0, 0), place(instance("dog", 1), crate_model(0.4), 0.1, 0.0, 0.02)],
        Settings(),
        0,
    )
    out, sink = settled(layout)
    was, by = layout.by_key(), out.by_key()
    assert math.dist(was["kennel#1"].position, by["kennel#1"].position) < 0.01
    dog = by["dog#1"].position
    assert abs(dog[0] - 0.1) < 0.01 and abs(dog[1]) < 0.01 and abs(dog[2]) < 0.003
    assert not sink.items
