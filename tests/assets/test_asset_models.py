"""Assets: model files normalised to avdtc's frame, colours from the file, USD, collision and its cache."""

from __future__ import annotations

import os
import stat

import numpy as np
import pytest

from avdt_compiler.catalog import decompose, load_catalog
from avdt_compiler.catalog.asset_model import axes_rotation, first_hit_from_above
from avdt_compiler.diagnostics import Sink
from avdt_compiler.ir import Attributes

from asset_files import teapot_folder, teapot_mesh, write_box_obj, write_manifest, write_usd_box


def _load(folder, noun="teapot", **attrs):
    sink = Sink()
    catalog = load_catalog((str(folder),), [], sink)
    return catalog.model_for(noun, Attributes(**attrs), sink), sink


def _bounds(meshes):
    return (np.min([m.bounds[0] for m in meshes], axis=0), np.max([m.bounds[1] for m in meshes], axis=0))


@pytest.mark.parametrize(
    "up, front",
    [
        ((0, 1, 0), (0, 0, -1)),
        ((0, 1, 0), (0, 0, 1)),
        ((0, 0, 1), (0, -1, 0)),
        ((1, 0, 0), (0, 1, 0)),
        ((0, -1, 0), (1, 0, 0)),
    ],
)
def test_axes_rotation_takes_up_to_z_and_front_to_minus_y(up, front):
    r = axes_rotation(up, front)
    assert np.allclose(r @ up, (0, 0, 1)) and np.allclose(r @ front, (0, -1, 0))
    assert np.allclose(r @ r.T, np.eye(3)) and np.isclose(np.linalg.det(r), 1.0)


def test_teapot_is_normalised_to_height_frame_and_front(tmp_path, decomposer):
    model, sink = _load(teapot_folder(tmp_path))
    assert not sink.items and model.how == "asset" and not model.placeholder
    ref = teapot_mesh()
    ref_size = ref.extents
    lo, hi = _bounds([p.mesh for p in model.parts])
    factor = 0.25 / ref_size[2]
    # the tight box is the dims, centred on the origin in x/y with its bottom at z = 0
    assert np.allclose(hi - lo, model.dims, atol=1e-9) and np.isclose(model.dims[2], 0.25)
    assert np.allclose(lo, (-model.dims[0] / 2, -model.dims[1] / 2, 0), atol=1e-9)
    assert np.allclose(model.dims, ref_size * factor, rtol=1e-6)  # cm → m, uniformly from the height
    # the spout was the front: the frontmost vertices (lowest y) are high up, where the spout is
    verts = np.vstack([p.mesh.vertices for p in model.parts])
    front = verts[verts[:, 1] < lo[1] + 0.01]
    assert front[:, 2].min() > 0.5 * model.dims[2]
    assert model.mass == pytest.approx(0.8) and model.asset_file == os.path.abspath(tmp_path / "teapot.obj")
    t = np.array(model.asset_transform)
    raw = np.asarray(__import__("trimesh").load(tmp_path / "teapot.obj", force="mesh").vertices)
    moved = raw @ t[:3, :3].T + t[:3, 3]
    assert np.allclose(moved.min(axis=0), lo, atol=1e-6) and np.allclose(moved.max(axis=0), hi, atol=1e-6)


def test_collision_pieces_are_convex_and_inside_the_box(tmp_path, decomposer):
    model, _ = _load(teapot_folder(tmp_path))
    assert decomposer.calls == 1 and len(model.collision) == 2
    lo, hi = _bounds(model.collision)
    assert all(c.is_convex for c in model.collision)
    assert np.all(lo >= -np.array(model.dims) / 2 * [1, 1, 0] - 1e-9) and hi[2] <= model.dims[2] + 1e-9


def test_the_decomposition_is_cached_and_the_asset_folder_is_not_written(tmp_path, cache_home, decomposer):
    folder = teapot_folder(tmp_path / "lib")
    before = sorted(os.listdir(folder))
    folder.chmod(stat.S_IRUSR | stat.S_IXUSR)  # read-only (root ignores it: hence the listing check)
    try:
        first, _ = _load(folder)
        files = os.listdir(cache_home / "avdtc" / "collision")
        assert decomposer.calls == 1 and len(files) == 1 and files[0].endswith(".npz")
        second, _ = _load(folder)  # a new catalog, as in the next compile
        assert decomposer.calls == 1
        assert [np.allclose(a.vertices, b.vertices) for a, b in zip(first.collision, second.collision)] == [True, True]
        bigger, _ = _load(folder, size="large")  # another size scales the same pieces
        assert decomposer.calls == 1 and bigger.dims[2] == pytest.approx(0.35)
    finally:
        folder.chmod(stat.S_IRWXU)
    assert sorted(os.listdir(folder)) == before


def test_an_unwritable_cache_still_compiles(tmp_path, monkeypatch, decomposer):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))
    model, sink = _load(teapot_folder(tmp_path / "lib"))
    assert len(model.collision) == 2 and not sink.items


def test_without_vhacdx_the_hull_stands_in_with_a_warning(tmp_path, monkeypatch):
    def missing(mesh):
        raise ImportError("No module named 'vhacdx'")

    monkeypatch.setattr(decompose, "_run_vhacd", missing)
    model, sink = _load(teapot_folder(tmp_path))
    assert len(model.collision) == 1 and model.collision[0].is_convex
    (warning,) = sink.warnings
    assert warning.code == "asset-collision" and "pip install vhacdx" in warning.message
    assert "assets.toml: model 'teapot':" in warning.message


def test_convex_meshes_and_collision_hull_or_box_skip_the_decomposition(tmp_path, decomposer):
    write_box_obj(tmp_path, "box.obj")
    write_manifest(
        tmp_path,
        '[[model]]\nnoun = "box"\nfile = "box.obj"\nup = "Y"\nfront = "-Z"\n'
        '[[model]]\nnoun = "teapot"\nfile = "pot.obj"\ncollision = "box"\n',
    )
    teapot_mesh().export(tmp_path / "pot.obj")
    box, _ = _load(tmp_path, "box")
    assert len(box.collision) == 1 and np.allclose(box.dims, (0.3, 0.2, 0.1))
    pot, _ = _load(tmp_path)
    assert len(pot.collision) == 1 and np.allclose(pot.collision[0].extents, pot.dims)
    assert decomposer.calls == 0


def test_real_vhacd_keeps_a_bowl_hollow(tmp_path):
    pytest.importorskip("vhacdx")
    import trimesh

    bowl = trimesh.creation.revolve(
        [(0, 0), (0.08, 0), (0.1, 0.06), (0.095, 0.06), (0.075, 0.006), (0, 0.006)], sections=24
    )
    bowl.export(tmp_path / "bowl.stl")
    write_manifest(tmp_path, '[[model]]\nnoun = "bowl"\nfile = "bowl.stl"\ncontainer = true\n')
    model, sink = _load(tmp_path, "bowl")
    assert not sink.items and len(model.collision) > 2
    centre = (0.0, 0.0, 0.03)
    assert not any(c.contains([centre])[0] for c in model.collision)
    assert model.kind.container and model.kind.inner_floor == pytest.approx(0.006 / 0.06, abs=1e-6)


def test_colours_come_from_the_file_else_the_manifest_else_grey(tmp_path, decomposer):
    import trimesh
    from trimesh.visual.material import PBRMaterial

    red = trimesh.creation.box(extents=(0.2, 0.2, 0.2))
    red.visual = trimesh.visual.TextureVisuals(material=PBRMaterial(baseColorFactor=[0.8, 0.1, 0.1, 1.0]))
    plain = trimesh.creation.box(extents=(0.1, 0.1, 0.1))
    plain.apply_translation((0, 0.15, 0))
    trimesh.Scene({"body": red, "knob": plain}).export(tmp_path / "thing.glb")
    write_box_obj(tmp_path, "grey.obj")
    write_manifest(
        tmp_path,
        '[[model]]\nnoun = "thing"\nfile = "thing.glb"\ncolor = "blue"\ncollision = "hull"\n'
        '[[model]]\nnoun = "slab"\nfile = "grey.obj"\n',
    )
    thing, sink = _load(tmp_path, "thing")
    colors = {p.name: p.color for p in thing.parts}
    assert not sink.items and set(colors) == {"body", "knob"}
    assert np.allclose(colors["body"], (0.8, 0.1, 0.1), atol=0.01)  # glTF base colour (linear)
    from avdt_compiler.catalog.words import COLORS

    assert colors["knob"] == COLORS["blue"]  # no colour in the file: the manifest's
    # glTF is Y-up, front +Z: the knob (glTF +Y) is on top
    knob = next(p for p in thing.parts if p.name == "knob").mesh
    assert knob.bounds[1][2] == pytest.approx(thing.dims[2])
    slab, _ = _load(tmp_path, "slab")
    assert slab.parts[0].color == (0.6, 0.6, 0.6)
    tinted, _ = _load(tmp_path, "thing", color="green")  # a colour word recolours the largest part
    assert {p.name: p.color for p in tinted.parts}["body"] == COLORS["green"]


def test_usd_models_read_points_world_transforms_units_and_colours(tmp_path, decomposer):
    write_usd_box(tmp_path / "crate.usda", meters_per_unit=0.01, up="Y")
    write_manifest(tmp_path, '[[model]]\nnoun = "crate"\nfile = "crate.usda"\ncontainer = true\n')
    model, sink = _load(tmp_path, "crate")
    assert not sink.items
    # 30 × 10 × 20 units, ×2 by the default prim's scale, centimetres; Y up: height is the Y extent
    assert np.allclose(model.dims, (0.6, 0.4, 0.2))
    assert np.allclose(model.parts[0].color, (0.8, 0.1, 0.1))
    assert model.asset_prim == "/Model" and model.asset_file.endswith("crate.usda")
    t = np.array(model.asset_transform)
    # from the file's world space (its prims' own transforms applied): up → +Z, front +Z → −Y, cm → m
    assert np.allclose(t[:3, :3], [[0.01, 0, 0], [0, 0, -0.01], [0, 0.01, 0]])


def test_size_words_and_dimensions_apply_to_assets(tmp_path, decomposer):
    folder = teapot_folder(tmp_path)
    base, _ = _load(folder)
    small, _ = _load(folder, size="small")
    assert np.allclose(small.dims, np.array(base.dims) * 0.7)
    assert small.mass == pytest.approx(0.8 * 0.7**3, rel=1e-3)
    sized, _ = _load(folder, dimensions=(0.4, 0.3, 0.2))
    assert np.allclose(
        _bounds([p.mesh for p in sized.parts])[1] - _bounds([p.mesh for p in sized.parts])[0], (0.4, 0.3, 0.2)
    )
    steel, _ = _load(folder, material="steel")
    assert steel.material == "steel" and steel.mass > base.mass


def test_a_broken_file_is_an_error_once_and_the_built_in_or_a_box_stands_in(tmp_path):
    (tmp_path / "junk.obj").write_bytes(b"\x00\x01 this is not an obj")
    (tmp_path / "empty.stl").write_bytes(b"")
    write_manifest(
        tmp_path, '[[model]]\nnoun = "teapot"\nfile = "junk.obj"\n[[model]]\nnoun = "zorblet"\nfile = "empty.stl"\n'
    )
    sink = Sink()
    catalog = load_catalog((str(tmp_path),), [], sink)
    teapot = catalog.model_for("teapot", Attributes(), sink)
    catalog.model_for("teapot", Attributes(color="red"), sink)
    zorblet = catalog.model_for("zorblet", Attributes(), sink)
    assert teapot.kind.name == "teapot" and teapot.asset_file is None and zorblet.placeholder
    assert not sink.warnings  # the error says it all: no "unknown noun" on top
    messages = [d.message for d in sink.errors]
    assert len(messages) == 2 and all(d.code == "asset-file" for d in sink.errors)
    assert messages[0].startswith(f"{tmp_path}/assets.toml: model 'teapot': file 'junk.obj': ")
    assert messages[1] == f"{tmp_path}/assets.toml: model 'zorblet': file 'empty.stl': it holds no triangles"


def test_surface_heights_are_measured_at_the_footprint_centre():
    import trimesh

    table = trimesh.util.concatenate(
        [
            trimesh.creation.box(bounds=[(-0.5, -0.5, 0.7), (0.5, 0.5, 0.75)]),
            trimesh.creation.box(bounds=[(-0.45, -0.45, 0), (-0.4, -0.4, 0.7)]),
        ]
    )
    assert first_hit_from_above(table) == pytest.approx(0.75)
    assert first_hit_from_above(table, 2.0, 2.0) is None


def test_assets_are_listed_by_avdtc_kinds(tmp_path, capsys):
    from avdt_compiler.commands.kinds import kinds as kinds_command

    teapot_folder(tmp_path)
    assert kinds_command(["kettle", "teapots", "china teapot", "sofa"], (str(tmp_path),)) == 0
    assert capsys.readouterr().out.splitlines() == [
        "kettle -> teapot (asset)",
        "teapots -> teapot (asset)",
        "china teapot -> teapot (asset)",
        "sofa -> sofa (exact)",
    ]
    assert kinds_command([], (str(tmp_path),)) == 0
    out = capsys.readouterr().out.splitlines()
    assert any(r.startswith("teapot ") and "(replaced by an asset)" in r for r in out)
    assert any(r.startswith("teapot ") and "0.250 m" in r and "teapot.obj]" in r for r in out)
    assert out[-1].endswith(", 1 assets")


def test_a_model_attribute_names_an_asset_by_its_file_or_a_file_next_to_the_scene(tmp_path, decomposer):
    teapot_folder(tmp_path / "lib")
    write_box_obj(tmp_path / "scene" / "props", "crate.obj", extents=(0.5, 0.4, 0.3))
    sink = Sink()
    catalog = load_catalog((str(tmp_path / "lib"),), [], sink, base_dir=str(tmp_path / "scene"))
    by_file = catalog.model_for("thing", Attributes(model="teapot.obj"), sink)
    assert by_file.how == "asset" and by_file.kind.name == "teapot" and by_file.dims[2] == pytest.approx(0.25)
    loose = catalog.model_for("box", Attributes(model="props/crate.obj"), sink)
    # no manifest: OBJ conventions (Y up, front +Z), metres, the file's stem as the kind
    assert loose.how == "asset" and loose.kind.name == "crate" and np.allclose(loose.dims, (0.5, 0.4, 0.3))
    assert not sink.items
    missing = catalog.model_for("box", Attributes(model="props/none.obj"), sink)
    assert missing.kind.name == "box" and [d.code for d in sink.warnings] == ["unknown-model"]
