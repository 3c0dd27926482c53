"""A relation registered from outside the package, through the real `avdtc.relations` entry-point path.

The plugin is a module plus a `*.dist-info` with `entry_points.txt` in a temporary folder on
PYTHONPATH — what `pip install` of a third-party package leaves behind — and avdtc runs in a
subprocess, so nothing is registered by hand. The `.scene` file uses the new relation with no
grammar change.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

AVDTC = Path(sys.executable).with_name("avdtc")
ROOT = Path(__file__).resolve().parents[2]

PLUGIN = '''"""Relation `aligned` (a third-party plugin): the dependent stands in line with the supporter."""
from avdt_compiler.relations import RelationSpec

RELATION = RelationSpec(name="aligned", phrases=("aligned with", "in line with"), arity=1,
                        doc="stands in line with the supporter", module=__name__)
'''
SCENE = "tv\nsofa      aligned tv\narmchair  aligned sofa  left_of sofa\n"  # canonical


def install_plugin(where: Path, module: str = "avdtc_aligned", source: str = PLUGIN) -> Path:
    (where / module).mkdir(parents=True)
    (where / module / "__init__.py").write_text(source)
    info = where / f"{module}-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {module.replace('_', '-')}\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(f"[avdtc.relations]\naligned = {module}:RELATION\n")
    return where


def avdtc(*args, plugin_path: Path | None = None, cwd: Path):
    env = dict(os.environ)
    if plugin_path is not None:
        env["PYTHONPATH"] = str(plugin_path)
    proc = subprocess.run([str(AVDTC), *args], capture_output=True, text=True, cwd=cwd, env=env, timeout=60)
    assert "Traceback" not in proc.stderr
    return proc


def test_a_plugin_relation_is_usable_without_a_grammar_change(tmp_path):
    assert "aligned" not in (ROOT / "grammar" / "scene.lark").read_text()
    plugin = install_plugin(tmp_path / "site")
    scene = tmp_path / "room.scene"
    scene.write_text(SCENE)
    proc = avdtc("check", str(scene), plugin_path=plugin, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    proc = avdtc(str(scene), "--emit", "json", plugin_path=plugin, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    rels = [(r["dependent"], r["relation"], r["supporters"]) for r in json.loads(proc.stdout)["relations"]]
    assert rels == [("sofa", "aligned", ["tv"]), ("armchair", "aligned", ["sofa"]), ("armchair", "left_of", ["sofa"])]
    assert avdtc("fmt", "--check", str(scene), plugin_path=plugin, cwd=tmp_path).returncode == 0


def test_without_the_plugin_the_relation_is_unknown(tmp_path):
    scene = tmp_path / "room.scene"
    scene.write_text(SCENE)
    proc = avdtc("check", str(scene), cwd=tmp_path)
    assert proc.returncode == 1
    assert "room.scene:2:11: error: unknown relation 'aligned'" in proc.stderr


def test_a_broken_plugin_is_a_warning_and_werror_makes_it_fatal(tmp_path):
    plugin = install_plugin(tmp_path / "site", "avdtc_broken", "raise ImportError('no such thing')\n")
    scene = tmp_path / "room.scene"
    scene.write_text("tv\nsofa  in_front_of tv\n")
    proc = avdtc(str(scene), "--emit", "json", plugin_path=plugin, cwd=tmp_path)
    assert proc.returncode == 0 and "warning: relation plugin 'aligned'" in proc.stderr
    proc = avdtc(str(scene), "--emit", "json", "--Werror", plugin_path=plugin, cwd=tmp_path)
    assert proc.returncode == 1 and "error: relation plugin 'aligned'" in proc.stderr and proc.stdout == ""
    proc = avdtc("check", str(scene), str(scene), plugin_path=plugin, cwd=tmp_path)
    assert proc.returncode == 0 and proc.stderr.count("warning: relation plugin 'aligned'") == 1
    proc = avdtc("check", "--Werror", str(scene), plugin_path=plugin, cwd=tmp_path)
    assert proc.returncode == 1 and "error: relation plugin 'aligned'" in proc.stderr
