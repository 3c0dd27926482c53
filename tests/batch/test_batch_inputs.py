"""Batch stage: which files a batch reads and where each one's outputs go."""

from pathlib import Path, PurePosixPath

import pytest

from avdt_compiler.batch.inputs import discover, glob_root
from avdt_compiler.commands.batch import batch_command, parse_formats
from avdt_compiler.sources import UsageError


def _tree(root: Path, names: list[str]) -> None:
    for name in names:
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text("table\n", encoding="utf-8")


def test_a_folder_gives_its_txt_and_scene_files_recursively_relative_to_it(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _tree(tmp_path, ["in/a/b.txt", "in/c.scene", "in/notes.md", "in/.hidden/x.txt", "in/.y.txt", "in/a/deep/d.txt"])
    found = discover(["in"], Path("out"))
    assert [(i.path, str(i.rel)) for i in found] == [
        ("in/a/b.txt", "a/b.txt"),
        ("in/a/deep/d.txt", "a/deep/d.txt"),
        ("in/c.scene", "c.scene"),
    ]
    assert [i.stem for i in found] == ["a/b", "a/deep/d", "c"]
    assert [i.language for i in found] == ["text", "text", "scene"]


def test_a_glob_is_relative_to_its_literal_prefix(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _tree(tmp_path, ["in/a/b.txt", "in/a/c.scene", "in/d.txt"])
    assert glob_root("in/**/*.txt") == Path("in")
    assert glob_root("in/a/*.txt") == Path("in/a")
    assert glob_root("*.txt") == Path(".")
    found = discover(["in/**/*.txt"], Path("out"))
    assert [str(i.rel) for i in found] == ["a/b.txt", "d.txt"]


def test_outdir_inside_the_input_folder_is_not_read_back(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _tree(tmp_path, ["a.txt", "out/a.scene"])
    assert [i.path for i in discover(["."], Path("out"))] == ["a.txt"]


def test_the_same_file_named_twice_is_compiled_once(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _tree(tmp_path, ["in/a.txt", "in/b.txt"])
    found = discover(["in", "in/*.txt", "in/a.txt"], Path("out"))
    assert [i.path for i in found] == ["in/a.txt", "in/b.txt"]


def test_a_dotted_name_keeps_its_inner_dots():
    from avdt_compiler.batch.inputs import Input

    assert Input("x/v1.2.txt", PurePosixPath("v1.2.txt")).stem == "v1.2"


def test_missing_inputs_are_usage_errors(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(UsageError, match="no such file"):
        discover(["nope"], Path("out"))
    with pytest.raises(UsageError, match="matches no files"):
        discover(["*.txt"], Path("out"))


@pytest.mark.parametrize(
    "argv",
    [
        ["in", "-o", "out", "--emit", "json,obj"],
        ["in", "-o", "out", "--jobs", "0"],
        ["in", "-o", "out", "--address", "h:6379"],
        ["in", "-o", "out", "--executor", "spark"],
        ["in"],
        ["missing", "-o", "out"],
    ],
)
def test_usage_errors_exit_2_before_anything_is_written(tmp_path, monkeypatch, capsys, argv):
    monkeypatch.chdir(tmp_path)
    _tree(tmp_path, ["in/a.scene"])
    try:
        status = batch_command(argv)
    except SystemExit as exc:  # argparse's own errors
        status = exc.code
    assert status == 2
    assert "error" in capsys.readouterr().err
    assert not Path("out").exists()


def test_formats_are_deduplicated_in_order():
    assert parse_formats("json, dsl,json") == ("json", "dsl")


def test_the_summary_counts_each_file_once_and_rates_only_compiled_files():
    from avdt_compiler.batch.run import Summary
    from avdt_compiler.commands.batch import summary_line

    records = [{"status": "ok"}, {"status": "ok", "warnings": 2}, {"status": "failed", "warnings": 1}] + [
        {"status": "skipped", "warnings": 1}
    ] * 3
    line = summary_line(Summary(records, seconds=4.0, startup_seconds=1.0, manifest_path="out/m.json", compiled=3))
    assert line == (
        "avdtc batch: 1 ok, 1 with warnings, 1 failed, 3 skipped in 4.0 s "
        "(1.0 files/s after 1.0 s start-up); summary in out/m.json"
    )
