"""Packaging: a non-editable `pip install .` finds grammar/ and stdlib_relations/ at run time."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    target = tmp_path_factory.mktemp("site")
    proc = subprocess.run(
        [sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(target), str(ROOT)],
        capture_output=True,
        text=True,
        cwd=tmp_path_factory.mktemp("elsewhere"),
    )
    if proc.returncode != 0:
        pytest.fail(f"pip install . failed:\n{proc.stderr[-2000:]}")
    return target


def run_installed(target, *args, cwd):
    env = dict(os.environ, PYTHONPATH=str(target))
    return subprocess.run(
        [sys.executable, "-m", "avdt_compiler", *args], capture_output=True, text=True, cwd=cwd, env=env
    )


def test_installed_package_runs_outside_the_source_tree(installed, tmp_path):
    scene = tmp_path / "room.scene"
    scene.write_text((ROOT / "examples" / "living_room.scene").read_text())
    where = subprocess.run(
        [
            sys.executable,
            "-c",
            "import avdt_compiler, grammar, stdlib_relations;"
            "print(avdt_compiler.__file__, grammar.__file__, stdlib_relations.__file__)",
        ],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=dict(os.environ, PYTHONPATH=str(installed)),
    )
    assert all(p.startswith(str(installed)) for p in where.stdout.split()), where.stdout + where.stderr
    assert (installed / "grammar" / "scene.lark").is_file()
    proc = run_installed(installed, "check", str(scene), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    proc = run_installed(installed, str(scene), "--emit", "json", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert '"relation": "on"' in proc.stdout
