"""Stage export: the MJCF loads back in MuJoCo with a body per instance at its settled pose."""

from __future__ import annotations

import numpy as np
import pytest

from avdt_compiler.diagnostics import Sink
from avdt_compiler.export.mjcf import export_mjcf
from avdt_compiler.physics import settle
from avdt_compiler.physics.mujoco_setup import COLLISION_GROUP, VISUAL_GROUP, load_mujoco
from avdt_compiler.physics.scene import body_names

from layout_fixtures import kitchen_layout

PROVENANCE = {"generator": "avdtc test", "seed": 0}


@pytest.fixture(scope="module")
def layout():
    return settle(kitchen_layout(gap=0.02), Sink())


@pytest.fixture(scope="module")
def model(layout):
    mujoco = load_mujoco()
    return mujoco.MjModel.from_xml_string(export_mjcf(layout, PROVENANCE).decode("utf-8"))


def test_a_body_per_instance_with_free_joints_on_the_dynamic_ones(layout, model):
    mujoco = load_mujoco()
    names = body_names([p.key for p in layout.placed])
    assert model.nbody == len(layout.placed) + 1  # and the world
    for p in layout.placed:
        body = model.body(names[p.key])
        joints = [j for j in range(model.njnt) if model.jnt_bodyid[j] == body.id]
        if p.static:
            assert joints == [], p.key
        else:
            assert len(joints) == 1 and model.jnt_type[joints[0]] == mujoco.mjtJoint.mjJNT_FREE, p.key
    assert names["lamp#1"] == "lamp_1" and names["apple#3"] == "apple_3"


def test_geoms_per_collision_piece_and_visual_part(layout, model):
    names = body_names([p.key for p in layout.placed])
    for p in layout.placed:
        bid = model.body(names[p.key]).id
        groups = model.geom_group[model.geom_bodyid == bid]
        assert (groups == COLLISION_GROUP).sum() == len(p.model.collision), p.key
        assert (groups == VISUAL_GROUP).sum() == len(p.model.parts), p.key
    visual = model.geom_group == VISUAL_GROUP
    assert (model.geom_contype[visual] == 0).all() and (model.geom_conaffinity[visual] == 0).all()


def test_bodies_sit_at_their_settled_poses_and_stay_there(layout, model):
    mujoco = load_mujoco()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    names = body_names([p.key for p in layout.placed])
    for p in layout.placed:
        assert np.allclose(data.xpos[model.body(names[p.key]).id], p.position, atol=2e-5), p.key
    start = data.xpos.copy()
    mujoco.mj_step(model, data, nstep=100)  # a settled scene is at rest: nothing goes anywhere
    assert np.abs(data.xpos - start).max() < 0.01


def test_provenance_comment_and_stage_dressing(layout):
    xml = export_mjcf(layout, PROVENANCE).decode("utf-8")
    assert xml.startswith("<!-- generator: avdtc test; seed: 0; settled: yes -->")
    assert '<camera name="front"' in xml and 'type="directional"' in xml and "<mesh " in xml
    assert export_mjcf(layout, PROVENANCE).decode("utf-8") == xml


def test_meshes_mujoco_would_refuse_still_export():
    """A lone-triangle visual part, a part without area and a flat collision piece (a canvas):
    MuJoCo wants ≥ 4 vertices, some area, and volume for its hulls."""
    import dataclasses

    import trimesh

    from avdt_compiler.catalog.kind_types import Part
    from avdt_compiler.ir import Settings
    from avdt_compiler.layout.poses import Layout
    from avdt_compiler.physics.settler import settle_mujoco

    from layout_fixtures import crate_model, instance, place

    tri = trimesh.Trimesh(vertices=[[0, 0, 0.5], [0.3, 0, 0.5], [0.3, 0, 0.8]], faces=[[0, 1, 2]], process=False)
    dot = trimesh.Trimesh(vertices=[[0, 0, 0]] * 3 + [[0, 0, 1e-9]], faces=[[0, 1, 2], [1, 2, 3]], process=False)
    canvas = trimesh.Trimesh(
        vertices=[[0, 0, 0.5], [0.3, 0, 0.5], [0.3, 0, 0.8], [0, 0, 0.8]], faces=[[0, 1, 2], [0, 2, 3]], process=False
    )
    crate = crate_model()
    model = dataclasses.replace(
        crate,
        parts=crate.parts + (Part("tri", tri, (1, 0, 0)), Part("dot", dot, (0, 1, 0))),
        collision=crate.collision + (canvas,),
    )
    layout = Layout([place(instance("box"), model, 0, 0, 0)], Settings(), 0)
    sink = Sink()
    settle_mujoco(layout, sink)
    assert not sink.items
    mujoco = load_mujoco()
    m = mujoco.MjModel.from_xml_string(export_mjcf(layout, PROVENANCE).decode("utf-8"))
    assert (m.geom_group == VISUAL_GROUP).sum() == 2  # the body and the triangle; the dot has no area


def test_one_mesh_asset_many_geoms(layout, model):
    """Instances of one model share their mesh assets: as many assets as distinct meshes, and the
    apples' visual geoms all use one; the arena is sized from the scene (`<size memory=…>`)."""
    from avdt_compiler.export.prototypes import ModelKeys

    keys = ModelKeys()
    meshes = {keys.mesh(part.mesh) for p in layout.placed for part in p.model.parts}
    mesh_geoms = model.geom_dataid[model.geom_type == load_mujoco().mjtGeom.mjGEOM_MESH]
    assert model.nmesh <= len(meshes) + sum(len(p.model.collision) for p in layout.placed)
    assert len(mesh_geoms) > model.nmesh  # shared: more mesh geoms than mesh assets
    names = body_names([p.key for p in layout.placed])
    apples = {
        int(model.geom_dataid[g])
        for p in layout.placed
        if p.model.kind.name == "apple"
        for g in np.flatnonzero((model.geom_bodyid == model.body(names[p.key]).id) & (model.geom_group == VISUAL_GROUP))
    }
    assert len(apples) == 1
    assert "memory=" in export_mjcf(layout, PROVENANCE).decode("utf-8")


def room_layout():
    """A furnished room (walls, floor, catalog models) laid out without physics."""
    from pathlib import Path

    from avdt_compiler.diagnostics import Source
    from avdt_compiler.ir_json import load_ir
    from avdt_compiler.options import Options
    from avdt_compiler.pipeline import Context, to_layout

    path = Path(__file__).resolve().parents[1] / "golden" / "rooms" / "hotel_room.json"
    source = Source(path.name, path.read_text())
    sink = Sink(source)
    return to_layout(load_ir(source, sink), sink, Context(options=Options(physics=False)))


COMPARED = (
    *("body_pos body_quat body_mass body_ipos body_inertia jnt_type jnt_bodyid".split()),
    *("geom_type geom_bodyid geom_size geom_pos geom_quat geom_friction geom_condim geom_contype".split()),
    *("geom_conaffinity geom_group geom_rgba geom_dataid geom_matid mesh_vertnum mesh_vert mesh_face".split()),
    *(
        "cam_pos cam_quat cam_fovy light_pos light_dir light_castshadow light_diffuse tex_type tex_data mat_texuniform".split()
    ),
)


@pytest.mark.parametrize("which", ["kitchen", "room"])
def test_the_written_xml_is_the_model_the_spec_builder_makes(which, layout):
    """The MJCF text and the viewer's MjSpec come from one walk (physics.scene.walk) through two
    sinks: compiled, they are the same model, to the 9 digits the text keeps."""
    from avdt_compiler.export.mjcf import build_mjcf_spec

    mujoco = load_mujoco()
    lay = layout if which == "kitchen" else room_layout()
    text = mujoco.MjModel.from_xml_string(export_mjcf(lay, PROVENANCE).decode("utf-8"))
    spec = build_mjcf_spec(lay).spec.compile()
    assert (text.nbody, text.njnt, text.ngeom, text.nmesh, text.nlight, text.ncam) == (
        spec.nbody,
        spec.njnt,
        spec.ngeom,
        spec.nmesh,
        spec.nlight,
        spec.ncam,
    )
    assert [text.body(i).name for i in range(text.nbody)] == [spec.body(i).name for i in range(spec.nbody)]
    assert [text.geom(i).name for i in range(text.ngeom)] == [spec.geom(i).name for i in range(spec.ngeom)]
    for field in COMPARED:
        a, b = getattr(text, field), getattr(spec, field)
        assert np.allclose(a, b, rtol=1e-6, atol=1e-7), field
    if which == "room":
        assert (text.geom_group == 4).any()  # the cut-away front wall and ceiling are there
        assert text.body_mass[1:].min() > 0
    for name in ("timestep", "integrator", "cone", "enableflags", "sleep_tolerance"):
        assert getattr(text.opt, name) == getattr(spec.opt, name), name
    assert text.narena == spec.narena and text.vis.global_.cameraid == spec.vis.global_.cameraid
    assert np.allclose(text.stat.center, spec.stat.center) and np.isclose(text.stat.extent, spec.stat.extent)
    assert np.allclose(text.vis.headlight.ambient, spec.vis.headlight.ambient)
