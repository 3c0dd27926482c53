"""The VS Code extension's TextMate grammar (`source.scene`) passes vscode-tmgrammar-test on its
sample file, and a wrong expectation fails it (run through npx when node and the extension's npm
packages are installed: `.ci/run` does `npm ci` in editors/vscode)."""

import json
import shutil
import subprocess
from pathlib import Path

import pytest

EXT = Path(__file__).resolve().parents[2] / "editors" / "vscode"
TOOL = EXT / "node_modules" / ".bin" / "vscode-tmgrammar-test"


def run(sample: Path) -> subprocess.CompletedProcess:
    if shutil.which("node") is None:
        pytest.skip("node is not installed")
    if not TOOL.exists():
        pytest.skip("the extension's npm packages are not installed (cd editors/vscode && npm ci)")
    return subprocess.run(
        ["npx", "--no-install", "vscode-tmgrammar-test", "-g", "syntaxes/scene.tmLanguage.json", str(sample)],
        cwd=EXT,
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_the_grammar_passes_its_sample():
    proc = run(EXT / "test" / "sample.scene")
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_a_wrong_scope_fails(tmp_path: Path):
    bad = tmp_path / "bad.scene"
    bad.write_text((EXT / "test" / "sample.scene").read_text().replace("constant.other.value.scene", "string.x"))
    proc = run(bad)
    assert proc.returncode != 0 and "constant.other.value.scene" in proc.stdout


def test_the_manifest_wires_the_grammar_and_the_language():
    pkg = json.loads((EXT / "package.json").read_text())
    assert pkg["contributes"]["grammars"][0]["scopeName"] == "source.scene"
    assert pkg["contributes"]["languages"][0]["extensions"] == [".scene"]
    assert json.loads((EXT / "language-configuration.json").read_text())["comments"]["lineComment"] == "#"
    assert {"avdtc.server.path", "avdtc.server.python"} <= set(pkg["contributes"]["configuration"]["properties"])


def test_the_grammar_names_every_standard_relation():
    """The grammar's relation pattern is written out by hand: it must list each relation of the
    standard library (`at` has its own pattern, as it is also the pin keyword)."""
    import re

    from avdt_compiler.relations import STDLIB_PACKAGE, load_registry

    grammar = json.loads((EXT / "syntaxes" / "scene.tmLanguage.json").read_text(encoding="utf-8"))
    listed: set[str] = set()

    def walk(node):
        if isinstance(node, dict):
            if node.get("name") == "support.function.relation.scene" and "match" in node:
                listed.update(re.findall(r"[a-z_]+", node["match"].replace("\\b", " ").replace("\\s", " ")))
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)

    walk(grammar)
    stdlib = {s.name for s in load_registry() if s.module.startswith(STDLIB_PACKAGE)}
    assert stdlib and stdlib <= listed, sorted(stdlib - listed)
