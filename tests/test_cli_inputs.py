"""The command line on what a new user feeds it: avdtc's own JSON, wrong files, long lines, notes (docs/architecture.md §11).

What a command does with its input is tested through its `main` in this process (cli_helpers);
the installed `avdtc` as a process is tested in test_cli_scene.py and test_cli_outputs.py."""

import json
import os
import subprocess
import sys

from cli_helpers import LIVING, ROOT, avdtc_in_process, without_spans

from avdt_compiler.diagnostics import Sink, Source, render
from avdt_compiler.ir import Span

# ── avdtc's own IR JSON read back ─────────────────────────────────────────────────────────────


def test_the_ir_json_compiles_back_to_the_same_scene(tmp_path):
    kit = tmp_path / "kit.json"
    assert avdtc_in_process(LIVING, "-o", kit).returncode == 0
    back = avdtc_in_process(kit, "--emit", "json")
    assert back.returncode == 0 and back.err == ""
    assert without_spans(json.loads(back.out)) == without_spans(json.loads(kit.read_text()))
    piped = avdtc_in_process("-", "--from", "json", "--emit", "dsl", stdin=kit.read_bytes())
    assert piped.returncode == 0 and any(
        line.split()[:4] == ["apple", "x2", "in", "bowl"] for line in piped.out.splitlines()
    )
    stage = avdtc_in_process(kit, "--no-physics", "-o", tmp_path / "kit.usda")
    assert stage.returncode == 0 and b'avdt:noun = "apple"' in (tmp_path / "kit.usda").read_bytes()


def test_bad_json_and_bad_ir_are_errors_at_their_position(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"version": 1, "objects": [\n  {"id": "a",, }]}\n')
    proc = avdtc_in_process(bad, "--emit", "usda", "-o", tmp_path / "x.usda")
    assert proc.returncode == 1 and f"{bad}:2:14: error: invalid JSON" in proc.err and proc.out == ""
    wrong = tmp_path / "wrong.json"
    wrong.write_text('{"version": 1,\n "objects": [{"id": "cup", "noun": "cup", "count": "two"}]}\n')
    proc = avdtc_in_process("check", wrong)
    assert proc.returncode == 1 and f"{wrong}:2:52: error: not avdtc's scene IR: objects.0.count" in proc.err
    derived = tmp_path / "derived.json"  # a catalog kind the writer may add is not an input field
    derived.write_text('{"version": 1, "objects": [{"id": "cup", "noun": "cup", "kind": "mug"}]}')
    assert avdtc_in_process("check", derived).returncode == 0
    english = tmp_path / "notes.json"
    english.write_text('["A bowl is on the table."]')
    proc = avdtc_in_process("check", english)
    assert proc.returncode == 1 and "must be a JSON object" in proc.err


def test_json_diagnostics_point_into_the_json_file(tmp_path):
    doc = {
        "version": 1,
        "objects": [{"id": "bowl", "noun": "bowl"}, {"id": "table", "noun": "table"}],
        "relations": [
            {"dependent": "bowl", "relation": "on", "supporters": ["tabel"], "source": {"start": 900, "end": 950}}
        ],
    }
    path = tmp_path / "k.json"
    path.write_text(json.dumps(doc, indent=1))
    proc = avdtc_in_process("check", "--diagnostics", "json", path)
    (diag,) = [json.loads(line) for line in proc.err.splitlines()]
    text = path.read_text()
    assert (
        diag["code"] == "undefined-id"
        and text[diag["start"] : diag["end"]].startswith("{")
        and '"tabel"' in text[diag["start"] : diag["end"]]
    )


# ── wrong files, order, wording ───────────────────────────────────────────────────────────────


def test_fmt_of_an_english_file_says_fmt_takes_scene_files(tmp_path):
    txt = tmp_path / "room.txt"
    txt.write_text("A bowl is on the table.\n")
    proc = avdtc_in_process("fmt", txt)
    assert proc.returncode == 2 and "fmt takes .scene files" in proc.err and "unexpected character" not in proc.err
    assert txt.read_text() == "A bowl is on the table.\n"


def test_diagnostics_come_in_line_order_and_a_syntax_error_hides_nothing_else(tmp_path):
    scene = tmp_path / "a.scene"
    scene.write_text("rug\nlamp on tabel\nbed on rugg color\na1 : 3d_printer\n")
    proc = avdtc_in_process("check", scene)
    heads = [line for line in proc.err.splitlines() if ": error: " in line]
    assert [h.split(": error: ")[0] for h in heads] == [f"{scene}:2:9", f"{scene}:3:8", f"{scene}:3:18", f"{scene}:4:6"]
    assert "undefined id 'rugg'; did you mean 'rug'?" in heads[1]
    assert "found the number" not in proc.err and "'3d_printer' is not a name" in heads[3]


def test_an_empty_scene_warns_like_an_empty_text(tmp_path):
    for name in ("empty.scene", "empty.txt"):
        (tmp_path / name).write_text("# nothing yet\n" if name.endswith(".scene") else "")
        proc = avdtc_in_process(tmp_path / name, "--no-physics", "-o", tmp_path / "out.usda")
        assert proc.returncode == 0 and ": warning: " in proc.err, (name, proc.err)
    assert avdtc_in_process(tmp_path / "empty.scene", "--Werror", "-o", tmp_path / "out.usda").returncode == 1


def test_a_place_that_sets_the_scene_is_a_note_that_werror_leaves_alone(tmp_path):
    text = tmp_path / "park.txt"
    text.write_text("In the park a bicycle stands beside the bench.\n")
    proc = avdtc_in_process(text, "--emit", "json", "--Werror")
    assert proc.returncode == 0, proc.err
    assert ": note: 'park' is a place" in proc.err and ": warning:" not in proc.err
    assert {o["noun"] for o in json.loads(proc.out)["objects"]} == {"bicycle", "bench"}


# ── rendering ─────────────────────────────────────────────────────────────────────────────────


def test_carets_show_a_window_of_a_long_line():
    text = "word " * 40000 + "zorb " + "word " * 100
    start = text.index("zorb")
    sink = Sink(Source("long.txt", text))
    sink.warning("unknown noun 'zorb'", Span(start=start, end=start + 4))
    out = render(sink.items[0], sink.source)
    head, line, caret = out.splitlines()
    assert head.startswith("long.txt:1:200001: warning:") and len(line) < 140 and len(caret) < 140
    assert line.startswith("  …") and line.endswith("…")
    assert line[caret.index("^") : caret.index("^") + 4] == "zorb" and caret.endswith("^~~~")
    short = render(Diagnostic_for("a zorb here", 2, 6), Source("s.txt", "a zorb here"))
    assert short.splitlines()[1:] == ["  a zorb here", "    ^~~~"]


def Diagnostic_for(text, start, end):
    sink = Sink(Source("s.txt", text))
    sink.error("x", Span(start=start, end=end))
    return sink.items[0]


# ── batch workers without a display ───────────────────────────────────────────────────────────


def test_the_batch_preload_chooses_egl_before_mujoco_without_a_display():
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "MUJOCO_GL")}
    code = "import os, avdt_compiler.batch.preload, sys; print(os.environ.get('MUJOCO_GL'), 'mujoco' in sys.modules)"
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=ROOT, timeout=120)
    assert proc.stdout.split() == ["egl", "True"], proc.stderr


def test_a_flood_of_one_kind_of_warning_is_cut_to_a_count_and_json_keeps_them_all(tmp_path):
    scene = tmp_path / "junk.scene"
    scene.write_text("".join(f"zorbex{i}\n" for i in range(25)) + "table\n")
    text = avdtc_in_process("check", scene)
    assert text.returncode == 0
    lines = [line for line in text.err.splitlines() if ": warning: " in line]
    assert len(lines) == 10 and lines[-1].startswith(f"{scene}:10:1:")
    (summary,) = [line for line in text.err.splitlines() if ": note: " in line]
    assert summary.startswith(f"{scene}:11:1: note: 15 more warnings like the ones above")
    assert len(avdtc_in_process("check", scene, "--diagnostics", "json").err.splitlines()) == 25


def test_scene_files_written_as_people_write_say_what_to_change(tmp_path):
    cases = {
        "curly.scene": (
            "shelf\njar on shelf color \u201cblue\u201d\n",
            "curly.scene:2:20: error:",
            "straight double quotes",
        ),
        "list.scene": ("- shelf\n- jar on shelf\n", "list.scene:1:1: error:", "not a list marker"),
        "caps.scene": ("SHELF\nJAR ON SHELF\n", "caps.scene:2:5: error:", "did you mean 'on'?"),
        "prose.scene": ("A jar is on the shelf.\n", "prose.scene:1:1: note:", "reads like English"),
    }
    for name, (text, where, says) in cases.items():
        (tmp_path / name).write_text(text, encoding="utf-8")
        proc = avdtc_in_process(tmp_path / name, "--emit", "dsl", "-o", tmp_path / f"{name}.out.scene")
        line = next((line for line in proc.err.splitlines() if line.startswith(f"{tmp_path / where}")), "")
        assert proc.returncode == 1 and says in line, proc.err
        assert not (tmp_path / f"{name}.out.scene").exists()
    proc = avdtc_in_process(tmp_path / "curly.scene", "--emit", "dsl")
    assert "reads like English" not in proc.err


def test_an_input_that_is_no_regular_file_is_a_usage_error_that_says_what_it_is(tmp_path):
    os.mkfifo(tmp_path / "pipe.txt")
    for args, says in (
        ((tmp_path / "pipe.txt", "--emit", "dsl"), "not a regular file (use - to read standard input)"),
        (("check", tmp_path / "pipe.txt"), "not a regular file"),
        ((tmp_path, "--emit", "dsl"), "is a directory"),
        ((tmp_path / "missing.txt",), "no such file"),
    ):
        proc = avdtc_in_process(*args)
        assert proc.returncode == 2 and says in proc.err, proc.err
