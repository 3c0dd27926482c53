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


# A third-party pair of side relations that uses only RelationSpec's fields: no hooks, no core
# change. `east_of` is the +X side, `west_of` the −X side, each the other's inverse.
SIDES_PLUGIN = '''"""Relations `east_of` / `west_of` (a third-party plugin): sides on a map, +X and -X."""
from avdt_compiler.relations import RelationSpec

EAST_OF = RelationSpec(name="east_of", phrases=("east of", "to the east of"), side=(0, 1), inverse="west_of",
                       doc="the dependent stands east (+X) of the supporter", module=__name__)
WEST_OF = RelationSpec(name="west_of", phrases=("west of", "to the west of"), side=(0, -1), inverse="east_of",
                       doc="the dependent stands west (-X) of the supporter", module=__name__)
'''
CHECK = """import sys
from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.dsl import parse
from avdt_compiler.layout import lay_out
from avdt_compiler.layout.boxes import box_of
from avdt_compiler.layout.verify import check_layout
from avdt_compiler.relations import load_registry
from avdt_compiler.resolve import resolve
from avdt_compiler.catalog import Catalog

reg = load_registry()
source = Source("map.scene", open(sys.argv[1]).read())
sink = Sink(source)
ir = parse(source, sink, reg)
graph = resolve(ir, sink, reg)
layout = lay_out(graph, Catalog(), 0, sink, reg)
report = check_layout(layout, graph, reg)
b = {p.instance.object_id: box_of(p) for p in layout.placed}
print(report.clean, report.held, report.total)
print(b["well"].lo[0] >= b["barn"].hi[0] - 0.02, b["cart"].hi[0] <= b["barn"].lo[0] + 0.02,
      b["silo"].hi[0] <= b["cart"].lo[0] + 0.02)
"""


def test_a_plugin_side_relation_is_laid_out_from_its_fields_alone(tmp_path):
    """`side` gives the placement and the predicate; `inverse` places a root that a dependent waits
    for: the silo, declared after the cart that is east of it, goes west of the cart (without
    `inverse` it is set beside the group on the +X side, and `cart east_of silo` fails)."""
    site = tmp_path / "site"
    (site / "avdtc_compass").mkdir(parents=True)
    (site / "avdtc_compass" / "__init__.py").write_text(SIDES_PLUGIN)
    info = site / "avdtc_compass-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: avdtc-compass\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(
        "[avdtc.relations]\neast_of = avdtc_compass:EAST_OF\nwest_of = avdtc_compass:WEST_OF\n"
    )
    scene = tmp_path / "map.scene"
    scene.write_text("barn\nwell  east_of barn\ncart  west_of barn  east_of silo\nsilo\n")
    assert avdtc("check", str(scene), plugin_path=site, cwd=tmp_path).returncode == 0
    script = tmp_path / "check.py"
    script.write_text(CHECK)
    env = dict(os.environ, PYTHONPATH=str(site))
    proc = subprocess.run(
        [sys.executable, str(script), str(scene)], capture_output=True, text=True, env=env, cwd=tmp_path, timeout=120
    )
    assert proc.returncode == 0, proc.stderr
    clean, sides = proc.stdout.splitlines()
    assert clean == "True 3 3"
    assert sides == "True True True"
