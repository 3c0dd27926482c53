"""Assets: the manifest — every key checked, errors as diagnostics naming manifest and entry, override order."""

from __future__ import annotations

import os

import pytest

from avdt_compiler.catalog import Catalog, load_catalog
from avdt_compiler.catalog.asset_manifest import AXES, read_manifest
from avdt_compiler.catalog.assets import asset_folders, load_asset_folders
from avdt_compiler.diagnostics import CompileError, Sink
from avdt_compiler.ir import Attributes

from asset_files import TEAPOT_ENTRY, teapot_folder, write_box_obj, write_manifest, write_teapot_obj


def _errors(folder) -> list[str]:
    sink = Sink()
    read_manifest(str(folder), sink)
    return [d.message for d in sink.errors]


def test_a_good_manifest_reads_every_key(tmp_path):
    write_teapot_obj(tmp_path)
    write_manifest(
        tmp_path,
        TEAPOT_ENTRY
        + """color = "#ff0000"
material = "ceramic"
friction = 0.4
category = "kitchen"
surface = true
surface_height = 0.9
collision = "hull"
""",
    )
    sink = Sink()
    (entry,) = read_manifest(str(tmp_path), sink)
    assert not sink.items
    assert entry.noun == "teapot" and entry.synonyms == ("kettle",)
    assert entry.file == os.path.join(str(tmp_path), "teapot.obj") and entry.sizes == (None, None, 0.25)
    assert entry.up == (0, 1, 0) and entry.front == (0, 0, -1) and entry.mass == 0.8
    assert entry.color == (1.0, 0.0, 0.0) and entry.material == "ceramic" and entry.friction == 0.4
    assert entry.surface and entry.surface_height == 0.9 and not entry.container and entry.collision == "hull"
    assert entry.manifest == os.path.join(str(tmp_path), "assets.toml")


@pytest.mark.parametrize(
    "change, expected",
    [
        (('file = "teapot.obj"', 'file = "missing.obj"'), "model 'teapot': file 'missing.obj' not found"),
        (('up = "Y"', 'up = "W"'), "model 'teapot': unknown axis 'W' for 'up' (use X, Y, Z, -X, -Y or -Z)"),
        (('front = "-Z"', 'front = "-Y"'), "model 'teapot': 'front' -Y must be perpendicular to 'up' Y"),
        (("height = 0.25", "height = -0.25"), "model 'teapot': 'height' = -0.25 must be positive (metres)"),
        (("height = 0.25", "scale = 0"), "model 'teapot': 'scale' = 0 must be positive (a factor)"),
        (("height = 0.25", "height = 0.25\nscale = 2"), "model 'teapot': give either 'scale' or sizes"),
        (("mass = 0.8", "mass = 0.8\ndensity = 900"), "model 'teapot': give either 'mass' or 'density', not both"),
        (('noun = "teapot"\n', ""), "model #1: missing 'noun'"),
        (('noun = "teapot"', 'noun = ""'), "model #1: 'noun' must be a non-empty string"),
        (('file = "teapot.obj"\n', ""), "model 'teapot': missing 'file'"),
        (("container = false", "container = 1"), "model 'teapot': 'container' must be true or false, not 1"),
        (('synonyms = ["kettle"]', 'synonyms = "kettle"'), "model 'teapot': 'synonyms' must be a list of words"),
        (("mass = 0.8", 'color = "blurple"'), "model 'teapot': unknown colour 'blurple'"),
        (("mass = 0.8", 'material = "unobtainium"'), "model 'teapot': unknown material 'unobtainium'"),
        (("mass = 0.8", "inner_floor = 1.5"), "model 'teapot': 'inner_floor' = 1.5 must be between 0 and 1"),
        (
            ("mass = 0.8", 'collision = "exact"'),
            "model 'teapot': 'collision' = 'exact': use one of decompose, hull, box",
        ),
        (("height = 0.25", 'height = "tall"'), "model 'teapot': 'height' must be a number, not 'tall'"),
    ],
)
def test_each_manifest_error_names_manifest_and_entry(tmp_path, change, expected):
    write_teapot_obj(tmp_path)
    old, new = change
    assert old in TEAPOT_ENTRY
    write_manifest(tmp_path, TEAPOT_ENTRY.replace(old, new))
    manifest = os.path.join(str(tmp_path), "assets.toml")
    (message,) = _errors(tmp_path)
    assert message.startswith(f"{manifest}: {expected}"), message


def test_unsupported_format_and_toml_syntax(tmp_path):
    (tmp_path / "chair.fbx").write_bytes(b"binary")
    write_manifest(tmp_path, '[[model]]\nnoun = "chair"\nfile = "chair.fbx"\n')
    (message,) = _errors(tmp_path)
    assert "model 'chair': file 'chair.fbx': unsupported format '.fbx'" in message
    write_manifest(tmp_path, '[[model]]\nnoun = "chair\nfile = "chair.obj"\n')
    (message,) = _errors(tmp_path)
    assert message.startswith(f"{tmp_path}/assets.toml: TOML syntax: ") and "line 2" in message


def test_missing_folder_and_missing_manifest(tmp_path):
    assert _errors(tmp_path / "nope") == [f"asset folder '{tmp_path / 'nope'}' not found"]
    (tmp_path / "empty").mkdir()
    (message,) = _errors(tmp_path / "empty")
    assert message.startswith(f"{tmp_path / 'empty' / 'assets.toml'}: no manifest")


def test_an_error_stops_the_compile_but_every_entry_is_checked(tmp_path):
    write_teapot_obj(tmp_path)
    write_manifest(
        tmp_path,
        TEAPOT_ENTRY.replace("teapot.obj", "gone.obj")
        + '[[model]]\nnoun = "cup"\nfile = "teapot.obj"\nup = "Q"\n'
        + '[[model]]\nnoun = "mug"\nfile = "teapot.obj"\n',
    )
    sink = Sink()
    with pytest.raises(CompileError):
        load_catalog((str(tmp_path),), [], sink)
    assert [m.split(": ", 2)[1] for m in (d.message for d in sink.errors)] == ["model 'teapot'", "model 'cup'"]


def test_unknown_keys_and_tables_warn_with_suggestions(tmp_path):
    write_teapot_obj(tmp_path)
    write_manifest(tmp_path, TEAPOT_ENTRY.replace("height", "heigth") + "\n[settings]\nx = 1\n")
    sink = Sink()
    entries = read_manifest(str(tmp_path), sink)
    assert len(entries) == 1 and not sink.errors
    messages = [d.message for d in sink.warnings]
    assert any("unknown table 'settings'" in m for m in messages)
    assert any("model 'teapot': unknown key 'heigth' ignored; did you mean 'height'?" in m for m in messages)


def test_a_name_claimed_twice_in_one_manifest_is_an_error(tmp_path):
    write_teapot_obj(tmp_path)
    write_manifest(tmp_path, TEAPOT_ENTRY + '[[model]]\nnoun = "kettle"\nfile = "teapot.obj"\n')
    (message,) = _errors(tmp_path)
    assert "model 'kettle': 'kettle' is already claimed by model 'teapot' in this manifest" in message


def test_axes_table():
    assert AXES["Y"] == AXES["+Y"] == (0.0, 1.0, 0.0) and AXES["-Z"] == (0.0, 0.0, -1.0) and len(AXES) == 9


def test_later_folders_override_earlier_ones_and_assets_override_built_ins(tmp_path):
    first, second = tmp_path / "first", tmp_path / "second"
    write_box_obj(first, "a.obj")
    write_manifest(
        first,
        '[[model]]\nnoun = "crate"\nsynonyms = ["chest"]\nfile = "a.obj"\nheight = 0.5\n'
        'collision = "hull"\n[[model]]\nnoun = "sofa"\nfile = "a.obj"\nheight = 0.3\n'
        'collision = "hull"\n',
    )
    write_box_obj(second, "b.obj")
    write_manifest(second, '[[model]]\nnoun = "crate"\nfile = "b.obj"\nheight = 0.7\ncollision = "hull"\n')
    sink = Sink()
    index = load_asset_folders([str(first), str(second)], sink)
    assert not sink.items
    assert index.entry("crate").file.endswith("b.obj") and index.entry("sofa").file.endswith("a.obj")
    catalog = Catalog(index)
    assert catalog.lookup("crate") == ("crate", "asset") and catalog.lookup("chest") == ("crate", "asset")
    assert catalog.lookup("couch") == ("sofa", "synonym")  # a built-in synonym of a replaced kind
    crate = catalog.model_for("crate", Attributes(), sink)
    assert crate.how == "asset" and crate.dims[2] == pytest.approx(0.7) and crate.asset_file.endswith("b.obj")
    assert catalog.model_for("couch", Attributes(), sink).dims[2] == pytest.approx(0.3)  # the asset sofa
    assert catalog.model_for("table", Attributes(), sink).asset_file is None  # built-ins stay


def test_scene_folders_resolve_against_the_scene_and_the_command_line_wins(tmp_path, monkeypatch):
    scenes = tmp_path / "project" / "scenes"
    teapot_folder(scenes / "models")
    write_box_obj(tmp_path / "cli", "box.obj")
    write_manifest(tmp_path / "cli", '[[model]]\nnoun = "teapot"\nfile = "box.obj"\ncollision = "hull"\n')
    monkeypatch.chdir(tmp_path)
    assert asset_folders(("cli",), ["models"], str(scenes)) == [str(scenes / "models"), "cli"]
    assert asset_folders((), ["/abs/models"], str(scenes)) == ["/abs/models"]
    sink = Sink()
    from_scene = load_catalog((), ["models"], sink, base_dir=os.path.relpath(scenes))
    assert from_scene.assets.entry("teapot").file == os.path.join("project", "scenes", "models", "teapot.obj")
    both = load_catalog(("cli",), ["models"], sink, base_dir=str(scenes))
    assert both.assets.entry("teapot").file == os.path.join("cli", "box.obj")
    with pytest.raises(CompileError):  # without the base directory, "models" is looked up here
        load_catalog((), ["models"], Sink())
