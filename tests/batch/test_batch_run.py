"""Batch stage, end to end: a folder of inputs in, a mirrored folder of outputs and a summary out."""

import contextlib
import hashlib
import json
import sys
from pathlib import Path

import pytest

from avdt_compiler.cli import main as avdtc

from batch_helpers import EMIT, run, scene, tree_bytes

ONE = [*EMIT, "--jobs", "1"]  # small batches: one worker starts faster than two


def test_twelve_files_with_one_junk_write_eleven_outputs_and_exit_1(twelve):
    root, names, status1, status2 = twelve
    assert (status1, status2) == (1, 1)
    outs = tree_bytes(root / "out2")
    assert len([n for n in outs if n.endswith(".json")]) == 11
    assert len([n for n in outs if n.endswith(".scene")]) == 11


def test_outputs_mirror_the_input_paths_with_each_formats_extension(twelve):
    root, names, *_ = twelve
    expected = {
        n.removeprefix("in/").rsplit(".", 1)[0] + ext for n in names if "junk" not in n for ext in (".json", ".scene")
    }
    assert "kitchen/deep/d_09.scene" in expected and "text_10.json" in expected
    assert set(tree_bytes(root / "out2")) == expected


def test_jobs_2_gives_the_same_bytes_as_jobs_1(twelve):
    root, *_ = twelve
    assert tree_bytes(root / "out1") == tree_bytes(root / "out2")


@pytest.mark.parametrize("index", [5, 9])  # a scene and an English text
def test_outputs_are_what_a_single_file_compile_writes(twelve, tmp_path, index):
    root, names, *_ = twelve
    with contextlib.chdir(root):
        assert avdtc([names[index], "--emit", "json,dsl", "-o", str(tmp_path / "one")]) == 0
    stem = root / "out2" / names[index].removeprefix("in/").rsplit(".", 1)[0]
    assert (tmp_path / "one.json").read_bytes() == Path(f"{stem}.json").read_bytes()
    assert (tmp_path / "one.scene").read_bytes() == Path(f"{stem}.scene").read_bytes()


def test_the_summary_records_every_file(twelve):
    root, names, *_ = twelve
    doc = json.loads((root / "out2/avdtc-batch.json").read_text())
    assert doc["counts"] == {"ok": 11, "failed": 1, "skipped": 0}
    assert doc["options"]["formats"] == ["dsl", "json"] and doc["executor"] == "local"
    records = {r["input"]: r for r in doc["files"]}
    assert sorted(records) == sorted(names)
    for name, rec in records.items():
        assert rec["input_sha256"] == hashlib.sha256((root / name).read_bytes()).hexdigest()
        assert rec["seconds"] >= 0
    junk = records["in/bad/junk.scene"]
    assert junk["status"] == "failed" and junk["outputs"] == {}
    assert junk["diagnostics"].startswith("in/bad/junk.scene:1:1: error: invalid UTF-8")
    ok = records["in/kitchen/deep/d_08.scene"]
    assert ok["status"] == "ok" and ok["diagnostics"] == ""
    assert ok["outputs"] == {"json": "kitchen/deep/d_08.json", "dsl": "kitchen/deep/d_08.scene"}


# ── re-runs ───────────────────────────────────────────────────────────────────────────────────


@pytest.fixture
def small(tmp_path):
    for i in range(3):
        (tmp_path / "in").mkdir(exist_ok=True)
        (tmp_path / f"in/s{i}.scene").write_text(scene(i), encoding="utf-8")
    assert run(tmp_path, "in", "-o", "out", *ONE) == 0
    return tmp_path


def counts(root: Path) -> dict:
    return json.loads((root / "out/avdtc-batch.json").read_text())["counts"]


def test_a_rerun_skips_files_whose_input_and_options_are_unchanged(small):
    before = {p: p.stat().st_mtime_ns for p in (small / "out").glob("s*")}
    assert run(small, "in", "-o", "out", *ONE) == 0
    assert counts(small) == {"ok": 0, "failed": 0, "skipped": 3}
    assert {p: p.stat().st_mtime_ns for p in (small / "out").glob("s*")} == before


def test_a_changed_input_or_a_lost_output_is_recompiled(small):
    (small / "in/s1.scene").write_text(scene(1) + "plate on table\n", encoding="utf-8")
    (small / "out/s2.json").unlink()
    assert run(small, "in", "-o", "out", *ONE) == 0
    assert counts(small) == {"ok": 2, "failed": 0, "skipped": 1}
    assert "plate" in (small / "out/s1.json").read_text() and (small / "out/s2.json").is_file()


def test_other_options_or_force_recompile_everything(small):
    assert run(small, "in", "-o", "out", "--emit", "json", "--quiet", "-j", "1") == 0
    assert counts(small)["ok"] == 3
    assert run(small, "in", "-o", "out", "--emit", "json", "--quiet", "-j", "1", "--force") == 0
    assert counts(small)["ok"] == 3


def test_a_hand_edited_scene_output_is_not_overwritten_without_force(small, capsys):
    (small / "out/s0.scene").write_text("table  # mine\n", encoding="utf-8")
    (small / "in/s0.scene").write_text(scene(0) + "plate on table\n", encoding="utf-8")
    assert run(small, "in", "-o", "out", *ONE) == 1
    assert "refusing to overwrite" in capsys.readouterr().err
    assert (small / "out/s0.scene").read_text() == "table  # mine\n"
    assert run(small, "in", "-o", "out", *ONE, "--force") == 0
    assert "plate" in (small / "out/s0.scene").read_text()


def test_an_unwritable_output_fails_that_file_only(small, capsys):
    (small / "in/s1.scene").write_text(scene(1) + "plate on table\n", encoding="utf-8")
    (small / "in/s2.scene").write_text(scene(2) + "plate on table\n", encoding="utf-8")
    (small / "out/s1.json").unlink()
    (small / "out/s1.json").mkdir()  # a folder where the file should go
    assert run(small, "in", "-o", "out", *ONE) == 1
    assert counts(small) == {"ok": 1, "failed": 1, "skipped": 1}
    assert "cannot write" in capsys.readouterr().err


def test_two_inputs_with_one_output_path_are_reported_not_clobbered(small, capsys):
    (small / "in/s0.txt").write_text("A bowl is on a table.\n", encoding="utf-8")
    assert run(small, "in", "-o", "out", *ONE) == 1
    assert "would overwrite that of in/s0.scene" in capsys.readouterr().err
    assert json.loads((small / "out/s0.json").read_text())["objects"][0]["id"] == "table"


def test_without_ray_installed_the_ray_executor_says_how_to_get_it(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "ray", None)  # makes `import ray` fail as if it were not installed
    (tmp_path / "in").mkdir()
    (tmp_path / "in/a.scene").write_text("table\n", encoding="utf-8")
    assert run(tmp_path, "in", "-o", "out", "--executor", "ray") == 2
    assert "pip install 'avdt-compiler[ray]'" in capsys.readouterr().err
