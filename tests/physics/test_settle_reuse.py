"""Stage physics: a warm caller's settle reuses the MuJoCo run of an identical model, and only then."""

from __future__ import annotations

from dataclasses import replace

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.physics.settler import SettleReport, settle_mujoco

from layout_fixtures import KITCHEN, kitchen_layout


def settled(layout):
    report, sink = SettleReport(), Sink(Source("kitchen.txt", KITCHEN))
    out = settle_mujoco(layout, sink, report)
    return out, report, sink


def poses(layout):
    return [(p.key, p.position, p.rotation) for p in layout.placed]


def test_an_identical_model_reuses_the_run_and_gives_the_same_poses():
    cold, cold_report, _ = settled(kitchen_layout(gap=0.02))  # no cache: MuJoCo steps
    cache: dict = {}
    first, first_report, _ = settled(replace(kitchen_layout(gap=0.02), cache=cache))
    again, again_report, sink = settled(replace(kitchen_layout(gap=0.02), cache=cache))
    assert not cold_report.reused and not first_report.reused and again_report.reused
    assert again_report.steps == first_report.steps > 0 and again_report.reason == first_report.reason
    assert poses(again) == poses(first) == poses(cold)
    assert poses(again) != poses(kitchen_layout(gap=0.02))  # it did settle: the bowl came down


def test_a_colour_is_not_physics_but_a_pose_or_a_mass_is():
    cache: dict = {}
    settled(replace(kitchen_layout(), cache=cache))
    base = kitchen_layout()
    recoloured = replace(base, placed=list(base.placed), cache=cache)
    recoloured.placed[2] = replace(base.placed[2], model=replace(base.placed[2].model, color=(0.1, 0.2, 0.9)))
    assert settled(recoloured)[1].reused
    moved = replace(base, placed=list(base.placed), cache=cache)
    x, y, z = base.placed[5].position
    moved.placed[5] = replace(base.placed[5], position=(x + 0.01, y, z))  # the chair, 1 cm to the side
    heavier = replace(base, placed=list(base.placed), cache=cache)
    heavier.placed[1] = replace(base.placed[1], model=replace(base.placed[1].model, mass=40.0))  # the table
    for layout in (moved, heavier):
        out, report, _ = settled(layout)
        assert not report.reused
        assert poses(out) == poses(settled(replace(layout, cache=None))[0])  # as a cold settle gives


def test_the_warnings_are_worded_for_the_compile_at_hand():
    """A reused run still warns, with the instances (and spans) of the layout being settled."""
    cache: dict = {}
    far = kitchen_layout(apples_at=[(0.0, -0.045, 1.5), (0.05, 0.035, 0.82), (-0.05, 0.035, 0.82)])
    _, first, sink1 = settled(replace(far, cache=cache))
    _, again, sink2 = settled(replace(far, cache=cache))
    assert again.reused and first.moved == again.moved
    assert [d.message for d in sink1.in_order()] == [d.message for d in sink2.in_order()]
