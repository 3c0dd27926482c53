"""Stage physics: a model whose even mass spread overhangs its footprint still stands up."""

from __future__ import annotations

import math

import numpy as np
import trimesh

from avdt_compiler.catalog.kind_types import Kind, ObjectModel, Part
from avdt_compiler.diagnostics import Sink
from avdt_compiler.ir import Settings
from avdt_compiler.layout.poses import Layout
from avdt_compiler.physics.settler import settle_mujoco
from avdt_compiler.physics.shapes import classify
from avdt_compiler.physics.stability import standing_inertial

from layout_fixtures import apple_model, instance, place, table_model


def box(extents, centre):
    m = trimesh.creation.box(extents=extents)
    m.apply_translation(centre)
    return m


def desk_lamp() -> ObjectModel:
    """A small base and a long, heavy arm reaching forward: evenly spread, it tips over."""
    base = box((0.12, 0.12, 0.02), (0, 0.15, 0.01))
    arm = box((0.04, 0.40, 0.04), (0, -0.02, 0.30))
    post = box((0.03, 0.03, 0.28), (0, 0.15, 0.16))
    kind = Kind("desk lamp", (0.12, 0.42, 0.32))
    return ObjectModel(
        kind,
        kind.dims,
        tuple(Part(f"p{i}", m, (0.2, 0.2, 0.2)) for i, m in enumerate((base, arm, post))),
        (base, arm, post),
        kind.color,
        "metal",
        0.6,
        1.2,
    )


def standing(model):
    pieces = list(model.collision)
    return standing_inertial(pieces, [classify(p) for p in pieces], model.mass)


def tilt_deg(q) -> float:
    return math.degrees(2 * math.acos(min(1.0, math.sqrt(q[0] ** 2 + q[3] ** 2))))


def test_an_overhanging_model_gets_its_centre_of_mass_over_its_foot_and_stands():
    lamp = desk_lamp()
    inertial = standing(lamp)
    assert inertial is not None and abs(inertial.com[1] - 0.15) < 0.01 and inertial.mass == lamp.mass
    out = settle_mujoco(Layout([place(instance("lamp"), lamp, 0, 0, 0.005)], Settings(), 0), Sink())
    assert tilt_deg(out.placed[0].rotation) < 2.0


def test_ordinary_and_rounded_models_keep_the_even_spread():
    table = table_model()
    assert standing(table) is None  # stands on four legs
    apple = apple_model()
    assert standing(apple) is None  # a point of contact


def test_footprint_is_the_convex_hull_of_the_lowest_points():
    from avdt_compiler.physics.stability import footprint

    legs = table_model().collision
    foot = footprint(list(legs))
    assert len(foot) == 4 and abs(abs(foot[:, 0]).max() - 0.575) < 1e-9  # the four outer leg corners
    xs, ys = foot[:, 0], foot[:, 1]
    assert (xs @ np.roll(ys, -1) - ys @ np.roll(xs, -1)) > 0  # counter-clockwise
    assert footprint(list(apple_model().collision)) is None
