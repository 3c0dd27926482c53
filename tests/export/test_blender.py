"""Stage export: Blender (Debian's 3.4, headless) imports the living room's GLB with one object per
instance, named as in USD and MJCF, at the instance's position (glTF Y-up → Blender Z-up)."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.options import Options
from avdt_compiler.pipeline import Context, compile_source

ROOT = Path(__file__).resolve().parents[2]

# Debian's numpy dropped the `numpy.bool` alias that Blender 3.4's glTF add-on still uses.
SCRIPT = """
import json, sys
import numpy
if not hasattr(numpy, "bool"):
    numpy.bool = bool
import bpy
glb, out = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
objects = {}
for o in bpy.data.objects:
    props = {k: (o[k] if isinstance(o[k], (str, int, float, bool)) else str(o[k])) for k in o.keys()}
    objects[o.name] = {"type": o.type, "location": list(o.matrix_world.translation), "props": props,
                       "parent": o.parent.name if o.parent else None}
def has_operator(group, name):  # bpy.ops makes a wrapper for any name: ask for its RNA type
    try:
        getattr(getattr(bpy.ops, group), name).get_rna_type()
        return True
    except KeyError:
        return False
json.dump({"objects": objects, "usd_import": has_operator("wm", "usd_import"),
           "obj_import": has_operator("wm", "obj_import")}, open(out, "w"))
"""


def test_blender_imports_one_object_per_instance_at_its_position(tmp_path):
    blender = shutil.which("blender")
    if blender is None:
        pytest.skip(
            "Blender is not installed (.ci/run installs Debian's `blender python3-numpy`; "
            "the install failed or this machine has no apt-get)"
        )
    source = Source("living_room.scene", (ROOT / "examples" / "living_room.scene").read_text())
    sink = Sink(source)
    out = compile_source(source, "scene", ["glb", "layout"], sink, Context(options=Options()))
    assert not sink.has_errors()
    (tmp_path / "room.glb").write_bytes(out["glb"])
    (tmp_path / "import.py").write_text(SCRIPT)
    result = tmp_path / "objects.json"
    done = subprocess.run(
        [
            blender,
            "-b",
            "--factory-startup",
            "--python",
            str(tmp_path / "import.py"),
            "--",
            str(tmp_path / "room.glb"),
            str(result),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    if not result.exists():
        pytest.fail(
            f"Blender did not import the GLB (exit {done.returncode}):\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}"
        )
    got = json.loads(result.read_text())
    objects = got["objects"]
    instances = json.loads(out["layout"])["instances"]
    tagged = {name: o for name, o in objects.items() if "avdt:object" in o["props"]}
    assert sorted(tagged) == sorted(i["name"] for i in instances)  # one object per instance, by its name
    for inst in instances:
        o = tagged[inst["name"]]
        assert o["props"]["avdt:object"] == inst["id"] and o["props"]["avdt:instance"] == inst["instance"]
        assert o["location"] == pytest.approx(inst["position"], abs=1e-4), inst["key"]  # Blender is Z-up too
        parts = [c for c in objects.values() if c["parent"] == inst["name"] and c["type"] == "MESH"]
        assert parts, inst["key"]
    # Debian's build has no USD importer (docs/usd.md says so); the probe itself sees one that exists
    assert got["usd_import"] is False and got["obj_import"] is True
