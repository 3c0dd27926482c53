"""Stage physics: what the layout stood upright stays standing; what it tumbled may tumble on."""

from __future__ import annotations

import math

import numpy as np
import pytest
import trimesh

from avdt_compiler.catalog.kind_types import Kind, ObjectModel, Part
from avdt_compiler.diagnostics import Sink
from avdt_compiler.ir import Settings
from avdt_compiler.layout.poses import Layout
from avdt_compiler.physics.scene import build_spec
from avdt_compiler.physics.settler import settle_mujoco

from layout_fixtures import crate_model, instance, place


def tilt_deg(q) -> float:
    """How far a rotation tips the model's up axis, in degrees."""
    return math.degrees(2 * math.acos(min(1.0, math.sqrt(q[0] ** 2 + q[3] ** 2))))


def model(kind: Kind, parts, collision, mass: float) -> ObjectModel:
    return ObjectModel(kind, kind.dims, tuple(parts), tuple(collision), kind.color, "fabric", 0.6, mass)


def egg_bottomed(h: float = 0.45, r: float = 0.1, lean: float = 0.03) -> ObjectModel:
    """A tall body on a rounded bottom: an ellipsoid standing on its tip, as the catalog's
    backpack (a rounded blob) is, its top `lean` m off-centre. Evenly spread, its centre of mass
    is far above its bottom's centre of curvature: it falls over by itself."""
    body = trimesh.creation.uv_sphere(radius=1.0, count=[16, 16])  # a pole at the bottom
    body.apply_scale((r, r * 0.6, h / 2))
    body.apply_translation((0, 0, h / 2))
    body.vertices[:, 0] += lean * body.vertices[:, 2] / h
    kind = Kind("backpack", (2 * r, 1.2 * r, h))
    return model(kind, [Part("body", body, (0.9, 0.4, 0.1))], [body], 1.0)


def beaked(beak: float = 0.05) -> ObjectModel:
    """A box with a visible, non-colliding beak sticking out of one side (the catalog's birds)."""
    body = trimesh.creation.box(extents=(0.2, 0.2, 0.2))
    body.apply_translation((0, 0, 0.1))
    tip = trimesh.creation.box(extents=(0.04, beak, 0.04))
    tip.apply_translation((0, -0.1 - beak / 2, 0.1))
    kind = Kind("duck", (0.2, 0.2 + beak, 0.2))
    return model(kind, [Part("body", body, (0.5, 0.4, 0.2)), Part("beak", tip, (1.0, 0.5, 0.0))], [body], 1.2)


def settle_one(m: ObjectModel, rotation=None, z: float = 0.0):
    p = place(instance("x", noun=m.kind.name), m, 0.0, 0.0, z, yaw=25.0)
    if rotation is not None:
        from dataclasses import replace

        p = replace(p, rotation=rotation)
    sink = Sink()
    out = settle_mujoco(Layout([p], Settings(), 0, ground=(6.0, 6.0)), sink)
    return out.placed[0], sink


def test_a_rounded_bottom_falls_over_with_a_free_joint():
    """The premise: with the free joint of an export, MuJoCo topples the egg."""
    from avdt_compiler.physics.mujoco_setup import load_mujoco

    mujoco = load_mujoco()
    spec = build_spec(Layout([place(instance("x"), egg_bottomed(), 0, 0, 0, yaw=25.0)], Settings(), 0)).spec
    mm = spec.compile()
    d = mujoco.MjData(mm)
    mujoco.mj_step(mm, d, nstep=500)
    assert tilt_deg(d.xquat[1]) > 30.0


def test_a_body_laid_out_upright_stays_upright():
    p, sink = settle_one(egg_bottomed())
    assert tilt_deg(p.rotation) < 3.0
    assert abs(p.position[0]) < 0.02 and abs(p.position[1]) < 0.02
    assert not [d for d in sink.items if d.code == "settle-moved"]


def test_the_yaw_is_kept_and_a_standing_body_still_falls_onto_its_support():
    p, _ = settle_one(crate_model(), z=0.05)  # laid out 5 cm above the ground
    assert abs(p.position[2]) < 0.003
    assert abs(math.degrees(2 * math.atan2(p.rotation[3], p.rotation[0])) - 25.0) < 1.0


def test_a_tumbled_body_is_free_to_fall_flat():
    """Laid out on one edge (as `in` tumbles things), a crate falls onto a face."""
    half = math.radians(30.0) / 2
    p, _ = settle_one(crate_model(), rotation=(math.cos(half), math.sin(half), 0.0, 0.0), z=0.08)
    t = tilt_deg(p.rotation)
    assert min(abs(t - 0.0), abs(t - 90.0)) < 3.0


def test_nothing_visible_ends_below_the_ground():
    """A body tumbled onto the side of its non-colliding beak is lifted so the beak touches the
    ground instead of passing through it."""
    half = math.radians(90.0) / 2
    p, _ = settle_one(beaked(), rotation=(math.cos(half), math.sin(half), 0.0, 0.0), z=0.06)
    from avdt_compiler.physics.scene import pose_matrix

    mat = pose_matrix(p.position, p.rotation)
    low = min(
        float((np.asarray(part.mesh.vertices) @ mat[:3, :3].T + mat[:3, 3])[:, 2].min()) for part in p.model.parts
    )
    assert low > -0.003


def test_exports_keep_free_joints():
    """The settle-only joints never reach the MJCF a user simulates."""
    built = build_spec(Layout([place(instance("x"), egg_bottomed(), 0, 0, 0)], Settings(), 0), visual=True)
    xml = built.spec.to_xml()
    assert 'type="free"' in xml and "tilt" not in xml and "slide" not in xml


@pytest.mark.parametrize(
    "noun",
    [
        "backpack",
        "rabbit",
        "bird",
        "chicken",
        "duck",
        "desk lamp",
        "flower",
        "person",
        "floor lamp",
        "bicycle",
        "teddy bear",
        "suitcase",
    ],
)
def test_catalog_models_that_stand_in_real_life_stand_after_settling(noun):
    from avdt_compiler.catalog import Catalog
    from avdt_compiler.ir import Attributes

    m = Catalog().model_for(noun, Attributes(), Sink())
    p, _ = settle_one(m)
    assert tilt_deg(p.rotation) < 6.0, noun


def test_a_standing_body_half_over_an_edge_leans_on_its_limit_and_is_warned_about():
    """The layout put a crate's centre 2 cm beyond the table's edge: free, it would fall off; kept
    standing, it leans against its tilt limit on the edge, which is named in a warning."""
    from avdt_compiler.physics.settler import SettleReport

    from layout_fixtures import table_model

    layout = Layout(
        [place(instance("table"), table_model(), 0, 0, 0), place(instance("box"), crate_model(0.3), 0.62, 0.0, 0.75)],
        Settings(),
        0,
    )
    sink, report = Sink(), SettleReport()
    out = settle_mujoco(layout, sink, report)
    box = out.by_key()["box#1"]
    assert box.position[2] > 0.7 and 5.0 < tilt_deg(box.rotation) < 11.0
    assert report.leaning == ["box#1"] and [d.code for d in sink.items] == ["settle-leaning"]
    settled_on_top = settle_mujoco(
        Layout([layout.placed[0], place(instance("box"), crate_model(0.3), 0.3, 0.0, 0.75)], Settings(), 0),
        Sink(),
        report,
    )
    assert tilt_deg(settled_on_top.placed[1].rotation) < 1.0 and report.leaning == []
