"""The command line's output rules (docs/architecture.md §11): the format follows -o, where each file went, -q.

The rules are the command's, not the process's: its `main` runs in this process (cli_helpers), and
the last test, standard input to a file in the working folder, runs the installed `avdtc`."""

import json
import os
from pathlib import Path

import pytest
from cli_helpers import avdtc, avdtc_in_process

from avdt_compiler.commands.outputs import format_of

SCENE = "table\nbowl on table\n"


@pytest.fixture
def scene(tmp_path) -> Path:
    path = tmp_path / "room.scene"
    path.write_text(SCENE)
    return path


def test_the_extension_of_o_picks_the_format(scene, tmp_path):
    for name, magic in (("x.usdc", b"PXR-USDC"), ("x.usd", b"PXR-USDC"), ("x.glb", b"glTF"), ("x.usda", b"#usda")):
        proc = avdtc_in_process(scene, "--no-physics", "-o", tmp_path / name)
        assert proc.returncode == 0, proc.err
        assert (tmp_path / name).read_bytes().startswith(magic), name
    proc = avdtc_in_process(scene, "-o", tmp_path / "x.json")
    assert proc.returncode == 0 and json.loads((tmp_path / "x.json").read_text())["version"] == 1
    assert avdtc_in_process(scene, "-o", tmp_path / "x.scene", "--force").returncode == 0
    assert (tmp_path / "x.scene").read_text().startswith("table\nbowl  on table\n")


def test_an_extension_that_disagrees_with_emit_is_a_usage_error(scene, tmp_path):
    proc = avdtc_in_process(scene, "--emit", "usda", "-o", tmp_path / "x.usdc")
    assert proc.returncode == 2 and "means usdc" in proc.err and not (tmp_path / "x.usdc").exists()
    assert avdtc_in_process(scene, "--emit", "usdc", "-o", tmp_path / "y.usd", "--no-physics").returncode == 0


def test_an_unknown_extension_without_emit_is_a_usage_error_listing_the_known_ones(scene, tmp_path):
    proc = avdtc_in_process(scene, "-o", tmp_path / "x.txt")
    assert proc.returncode == 2 and ".usdc" in proc.err and ".glb" in proc.err and ".xml (mjcf)" in proc.err
    assert not (tmp_path / "x.txt").exists()
    # with --emit, -o may be any name
    assert avdtc_in_process(scene, "--emit", "json", "-o", tmp_path / "x.txt").returncode == 0
    assert json.loads((tmp_path / "x.txt").read_text())["version"] == 1


def test_the_layout_extension_names_the_layout_format():
    assert format_of("out/poses.layout.json") == "layout" and format_of("out/poses.json") == "json"
    assert format_of("x.XML") == "mjcf" and format_of("x.usd") == "usdc" and format_of("x.txt") is None


def test_several_formats_take_o_as_the_stem_and_say_where_each_went(scene, tmp_path):
    proc = avdtc_in_process(scene, "--no-physics", "--emit", "usda,json", "-o", tmp_path / "multi.usda")
    assert proc.returncode == 0, proc.err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["multi.json", "multi.usda", "room.scene"]
    assert proc.err.splitlines() == [
        f"avdtc: wrote {tmp_path / 'multi.usda'}",
        f"avdtc: wrote {tmp_path / 'multi.json'}",
    ]
    quiet = avdtc_in_process(scene, "--no-physics", "--emit", "usda,json", "-o", tmp_path / "multi", "-q")
    assert quiet.returncode == 0 and quiet.err == ""


def test_o_naming_a_folder_writes_the_input_stem_into_it(scene, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    assert avdtc_in_process(scene, "--no-physics", "-o", out).returncode == 0
    assert (out / "room.usda").read_bytes().startswith(b"#usda")
    proc = avdtc_in_process(scene, "--no-physics", "--emit", "json,usda", "-o", f"{tmp_path / 'new'}/")
    assert proc.returncode == 0 and {p.name for p in (tmp_path / "new").iterdir()} == {"room.json", "room.usda"}


def test_standard_input_without_o_says_where_it_wrote(tmp_path):
    proc = avdtc("-", "--from", "scene", "--no-physics", stdin=SCENE.encode(), cwd=tmp_path)
    assert proc.returncode == 0 and (tmp_path / "scene.usda").is_file()
    assert "avdtc: wrote scene.usda" in proc.err and "standard input" in proc.err


def _read_in_background(path, got):
    import threading

    def read():
        with open(path, "rb") as f:
            got.append(f.read())

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    return reader


def test_an_output_that_is_a_pipe_or_a_device_is_written_into_not_replaced(tmp_path):
    import stat

    from avdt_compiler.sources import atomic_write

    fifo = tmp_path / "pipe.usda"
    os.mkfifo(fifo)
    got: list[bytes] = []
    reader = _read_in_background(fifo, got)
    atomic_write(fifo, b"#usda 1.0\n")
    reader.join(timeout=10)
    assert stat.S_ISFIFO(fifo.stat().st_mode) and got == [b"#usda 1.0\n"]
    target = tmp_path / "real.json"
    target.write_text("old")
    (tmp_path / "link.json").symlink_to(target)
    atomic_write(tmp_path / "link.json", b"new")
    assert (tmp_path / "link.json").is_symlink() and target.read_text() == "new"


def test_a_scene_output_that_is_no_regular_file_is_not_read_for_its_marker(tmp_path):
    import threading

    from avdt_compiler.sources import scene_edited

    fifo = tmp_path / "pipe.scene"
    os.mkfifo(fifo)  # reading it would wait for a writer (and /dev/zero would be read forever)
    answer: list = []
    asking = threading.Thread(target=lambda: answer.append(scene_edited(fifo)), daemon=True)
    asking.start()
    asking.join(timeout=10)
    assert answer == [None]
