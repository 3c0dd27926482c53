"""`avdtc lsp` starts light (no spaCy, MuJoCo, usd-core or trimesh), and its answers come from
the same functions `avdtc check` and `avdtc fmt` run; the Pygments lexer reads every ```scene block in docs/."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HEAVY = ("spacy", "mujoco", "pxr", "trimesh")


def test_the_server_and_every_feature_import_nothing_heavy():
    pytest.importorskip("pygls")
    probe = f"""
import sys
from avdt_compiler.lsp import server, completion, hover, navigation, edits
from avdt_compiler.lsp.document import analyse
text = open({str(ROOT / "examples" / "living_room.scene")!r}).read() + "sofaa on tabel  color lightblu\\n"
a = analyse(text, "living.scene", server.server.ctx)
cat = server.server.catalog(a)
assert any(d.code == "unknown-color" for d in a.diagnostics)
completion.items(a, len(text) - 1, server.server.ctx.registry, cat)
hover.hover_text(a, text.index("table"), server.server.ctx.registry, cat)
navigation.rename(a, text.index("carpet"), "rug_1", server.server.ctx.registry)
assert edits.formatted(text, "living.scene", server.server.ctx).startswith("# The paper")
print(sorted({{m.split('.')[0] for m in sys.modules}} & set({HEAVY!r})))
"""
    proc = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"


def test_lsp_usage_error_and_help():
    proc = subprocess.run([sys.executable, "-m", "avdt_compiler", "lsp", "--bogus"], capture_output=True, text=True)
    assert proc.returncode == 2 and "unrecognized arguments: --bogus" in proc.stderr


def scene_blocks():
    for md in sorted((ROOT / "docs").rglob("*.md")) + [ROOT / "README.md"]:
        for m in re.finditer(r"```scene\n(.*?)```", md.read_text(encoding="utf-8"), re.S):
            yield md.relative_to(ROOT), m.group(1)


def test_the_pygments_lexer_reads_every_scene_block_in_the_docs():
    pygments = pytest.importorskip("pygments")
    from pygments.lexers import get_lexer_by_name
    from pygments.token import Error, Keyword, Name

    lexer = get_lexer_by_name("scene")  # through the entry point, as MkDocs and Sphinx find it
    blocks = list(scene_blocks())
    assert len(blocks) >= 5
    for where, block in blocks:
        tokens = list(lexer.get_tokens(block))
        assert [v for tok, v in tokens if tok in Error] == [], where
        assert "".join(v for _, v in tokens) == block if block.endswith("\n") else True
    tokens = list(lexer.get_tokens('lamp : "desk lamp" x2  color red  on table, between a b  # c\n'))
    kinds = {v: tok for tok, v in tokens}
    assert kinds["lamp"] in Name.Variable and kinds['"desk lamp"'] in Name.Class and kinds["color"] in Keyword
    assert kinds["on"] in Name.Function and kinds["between"] in Name.Function and kinds["table"] in Name.Variable
    assert kinds["red"] in Name.Constant and pygments.__version__


def test_positions_count_utf16_units_by_default_and_code_points_in_utf32():
    from avdt_compiler.lsp.document import Lines

    text = 'lamp : "\U0001fa94 lamp"  on tabel\nbed\n'
    at = text.index("tabel")
    utf16, utf32 = Lines(text), Lines(text, "utf-32")
    assert utf16.position(at) == (0, at + 1) and utf32.position(at) == (0, at)  # the lamp emoji is 2 UTF-16 units
    assert utf16.offset(0, at + 1) == at and utf32.offset(0, at) == at
    assert Lines(text, "utf-8").position(at) == (0, at + 3)
    assert utf16.position(text.index("bed")) == (1, 0) and utf16.offset(5, 0) == len(text)
