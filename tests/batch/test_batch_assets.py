"""Batch stage: a re-run recompiles the files whose asset manifests or models changed, only those."""

import json
from pathlib import Path

import pytest

from batch_helpers import run

MANIFEST = '[[model]]\nnoun = "{noun}"\nfile = "{noun}.obj"\nheight = {height}\ncollision = "hull"\n'


def write_model(folder: Path, noun: str = "teapot", height: float = 0.25, size: float = 1.0) -> None:
    import trimesh

    folder.mkdir(parents=True, exist_ok=True)
    trimesh.creation.box(extents=(size, 0.8 * size, size)).export(folder / f"{noun}.obj")
    (folder / "assets.toml").write_text(MANIFEST.format(noun=noun, height=height), encoding="utf-8")


@pytest.fixture
def tree(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    write_model(tmp_path / "lib")  # given on the command line
    write_model(tmp_path / "in/near", "mug", 0.1)  # named by a .scene file, relative to it
    (tmp_path / "in/cli.scene").write_text("table\nteapot on table\n", encoding="utf-8")
    (tmp_path / "in/own.scene").write_text(
        'scene own assets "near"\n\ntable\nmug on table\nteapot on table\n', encoding="utf-8"
    )
    (tmp_path / "in/plain.scene").write_text("table\nbowl on table\n", encoding="utf-8")
    assert run(tmp_path, "in", "-o", "out", "--assets", "lib", "--emit", "usda", "--quiet", "-j", "1") == 0
    return tmp_path


def statuses(root: Path) -> dict[str, str]:
    doc = json.loads((root / "out/avdtc-batch.json").read_text(encoding="utf-8"))
    return {Path(r["input"]).name: r["status"] for r in doc["files"]}


def again(root: Path) -> dict[str, str]:
    assert run(root, "in", "-o", "out", "--assets", "lib", "--emit", "usda", "--quiet", "-j", "1") == 0
    return statuses(root)


def test_the_manifest_records_the_asset_files_each_output_was_made_from(tree):
    doc = json.loads((tree / "out/avdtc-batch.json").read_text(encoding="utf-8"))
    depends = {Path(r["input"]).name: r.get("depends", {}) for r in doc["files"]}
    lib, near = (tree / "lib").resolve(), (tree / "in/near").resolve()
    assert sorted(depends["cli.scene"]) == [str(lib / "assets.toml"), str(lib / "teapot.obj")]
    # own.scene reads both manifests, its own folder's mug and the command line's teapot
    assert sorted(depends["own.scene"]) == sorted(
        [str(near / "assets.toml"), str(near / "mug.obj"), str(lib / "assets.toml"), str(lib / "teapot.obj")]
    )
    assert sorted(depends["plain.scene"]) == [str(lib / "assets.toml")]  # the manifest, no model
    assert all(len(h) == 64 for d in depends.values() for h in d.values())


def test_an_unchanged_library_is_skipped(tree):
    assert again(tree) == {"cli.scene": "skipped", "own.scene": "skipped", "plain.scene": "skipped"}


def test_a_changed_model_recompiles_the_files_that_used_it(tree):
    write_model(tree / "lib", size=2.0)  # same manifest, other bytes in the model
    assert again(tree) == {"cli.scene": "ok", "own.scene": "ok", "plain.scene": "skipped"}


def test_a_changed_manifest_recompiles_every_file_that_read_it(tree):
    before = (tree / "out/cli.usda").read_text(encoding="utf-8")
    (tree / "lib/assets.toml").write_text(MANIFEST.format(noun="teapot", height=0.4), encoding="utf-8")
    assert again(tree) == {"cli.scene": "ok", "own.scene": "ok", "plain.scene": "ok"}
    assert (tree / "out/cli.usda").read_text(encoding="utf-8") != before


def test_a_scene_asset_folder_is_found_relative_to_the_scene_whatever_the_workers_directory(tree):
    before = (tree / "out/own.usda").read_text(encoding="utf-8")
    write_model(tree / "in/near", "mug", 0.2)
    assert again(tree) == {"cli.scene": "skipped", "own.scene": "ok", "plain.scene": "skipped"}
    assert (tree / "out/own.usda").read_text(encoding="utf-8") != before
