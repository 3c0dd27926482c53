"""Stage export: the GLB loads back in trimesh with a node per instance, Y-up, and validates."""

from __future__ import annotations

import io
import json
import shutil
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest

from avdt_compiler.diagnostics import Sink
from avdt_compiler.export.glb import export_glb
from avdt_compiler.physics import settle
from avdt_compiler.physics.scene import body_names

from layout_fixtures import kitchen_layout

PROVENANCE = {"generator": "avdtc test", "seed": 0, "input": "kitchen.txt"}


@pytest.fixture(scope="module")
def layout():
    return settle(kitchen_layout(gap=0.01), Sink())


@pytest.fixture(scope="module")
def glb(layout):
    return export_glb(layout, PROVENANCE)


def gltf_json(data: bytes) -> dict:
    magic, version, _ = struct.unpack("<4sII", data[:12])
    assert magic == b"glTF" and version == 2
    n, kind = struct.unpack("<I4s", data[12:20])
    assert kind == b"JSON"
    return json.loads(data[20 : 20 + n])


def test_a_node_per_instance_named_after_its_key(layout, glb):
    import trimesh

    scene = trimesh.load(io.BytesIO(glb), file_type="glb")
    names = body_names([p.key for p in layout.placed])
    assert set(names.values()) <= set(scene.graph.nodes)
    for p in layout.placed:
        children = scene.graph.transforms.children.get(names[p.key], [])
        geoms = [c for c in children if scene.graph[c][1] is not None]
        assert len(geoms) == len(p.model.parts), p.key
    tree = gltf_json(glb)
    extras = {n["name"]: n.get("extras", {}) for n in tree["nodes"]}
    assert extras["apple_2"]["avdt:object"] == "apple" and extras["apple_2"]["avdt:instance"] == 2


def test_one_mesh_per_distinct_part_many_nodes(layout, glb):
    """Instances of one model share their glTF meshes: the file holds as many meshes as there are
    distinct (part mesh, colour) pairs, and more nodes than meshes use them."""
    tree = gltf_json(glb)
    distinct = {(p.model.kind.name, part.name, tuple(part.color)) for p in layout.placed for part in p.model.parts}
    using = [n for n in tree["nodes"] if "mesh" in n]
    assert len(tree["meshes"]) == len(distinct)
    assert len(using) == sum(len(p.model.parts) for p in layout.placed) > len(tree["meshes"])
    assert tree["scenes"][0]["extras"]["avdtc"]["settled"] is True


def test_the_scene_is_y_up_with_the_front_at_plus_z(layout, glb):
    import trimesh

    scene = trimesh.load(io.BytesIO(glb), file_type="glb")
    by = layout.by_key()
    for key in ("lamp#1", "chair#1", "apple#1"):
        x, y, z = by[key].position
        matrix, _ = scene.graph[key.replace("#", "_")]
        assert np.allclose(matrix[:3, 3], [x, z, -y], atol=1e-6), key
    lo, hi = scene.bounds
    assert lo[1] > -0.01 and hi[1] == pytest.approx(2.0, abs=0.01)  # the lamp top is the highest point
    assert hi[2] > 0.9  # the chair, in front (−Y), is at +Z


def test_materials_carry_the_part_colours(layout, glb):
    tree = gltf_json(glb)
    colours = [m["pbrMetallicRoughness"]["baseColorFactor"] for m in tree["materials"]]
    want = {tuple(part.color) for p in layout.placed for part in p.model.parts}
    for c in want:
        assert any(np.allclose(c, f[:3], atol=1 / 255 + 1e-6) for f in colours), c


def test_bytes_are_deterministic(layout, glb):
    assert export_glb(layout, PROVENANCE) == glb
    assert export_glb(layout, {**PROVENANCE, "seed": 1}) != glb


def _validator() -> Path | None:
    """The Khronos glTF validator from npm, installed once into a cache directory."""
    if not (shutil.which("node") and shutil.which("npm")):
        pytest.skip("node and npm are needed for the Khronos glTF validator (npm package gltf-validator)")
    cache = Path.home() / ".cache" / "avdtc-test"
    module = cache / "node_modules" / "gltf-validator"
    if not module.exists():
        cache.mkdir(parents=True, exist_ok=True)
        done = subprocess.run(
            ["npm", "install", "--prefix", str(cache), "gltf-validator"], capture_output=True, text=True, timeout=300
        )
        if done.returncode != 0 or not module.exists():
            pytest.skip(f"could not install gltf-validator from npm: {done.stderr.strip()[-300:]}")
    return module


VALIDATE_JS = """
const fs = require('fs');
const validator = require(process.argv[2]);
validator.validateBytes(new Uint8Array(fs.readFileSync(process.argv[3])))
  .then((r) => console.log(JSON.stringify(r.issues)))
  .catch((e) => { console.error(String(e)); process.exit(2); });
"""


def test_the_khronos_validator_finds_no_errors(glb, tmp_path):
    module = _validator()
    (tmp_path / "validate.js").write_text(VALIDATE_JS)
    (tmp_path / "scene.glb").write_bytes(glb)
    done = subprocess.run(
        ["node", str(tmp_path / "validate.js"), str(module), str(tmp_path / "scene.glb")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    issues = json.loads(done.stdout)
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"][:5]
    # negative control: a broken file is reported, so the check itself can fail
    (tmp_path / "broken.glb").write_bytes(glb[:-16])
    done = subprocess.run(
        ["node", str(tmp_path / "validate.js"), str(module), str(tmp_path / "broken.glb")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode != 0 or json.loads(done.stdout)["numErrors"] > 0
