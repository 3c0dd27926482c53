"""Stage export: one mangling of ids into names, the same USD prim, MJCF body and glTF node name."""

from __future__ import annotations

import io
import json
import struct
import xml.etree.ElementTree as ET

import pytest
from pxr import Sdf, Usd

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.export.names import safe_name, safe_names
from avdt_compiler.options import Options
from avdt_compiler.pipeline import Context, compile_source

SCENE = (
    "scene tv\n\ntélé x2\ncafé_table\ntélé_2 left_of café_table\nstraße right_of café_table\n東京 behind café_table\n"
)


@pytest.mark.parametrize(
    "text, name",
    [
        ("télé#1", "tele_1"),
        ("apple#2", "apple_2"),
        ("straße#1", "strasse_1"),
        ("Ærø#1", "AEro_1"),
        ("東京#1", "u6771u4eac_1"),
        ("3d printer#2", "_3d_printer_2"),
        ("###", "object"),
        ("a--b#1", "a_b_1"),
    ],
)
def test_the_mangling_rules(text, name):
    assert safe_name(text) == name and Sdf.Path.IsValidIdentifier(name)


def test_clashes_get_numbered_suffixes_in_key_order():
    assert safe_names(["tele#1", "télé#1", "a_1", "a#1", "world"]) == ["tele_1", "tele_1_2", "a_1", "a_1_2", "world_2"]


@pytest.fixture(scope="module")
def outputs():
    sink = Sink()
    out = compile_source(
        Source("tv.scene", SCENE), "scene", ["usda", "glb", "mjcf"], sink, Context(options=Options(physics=False))
    )
    assert not sink.has_errors()
    return out


def test_usd_mjcf_and_gltf_use_the_same_names_and_keep_the_ids(outputs, tmp_path):
    want = {
        "tele_1": "télé",
        "tele_2": "télé",
        "cafe_table_1": "café_table",
        "tele_2_1": "télé_2",
        "strasse_1": "straße",
        "u6771u4eac_1": "東京",
    }
    path = tmp_path / "tv.usda"
    path.write_bytes(outputs["usda"])
    stage = Usd.Stage.Open(str(path))
    usd = {p.GetName(): p.GetAttribute("avdt:object").Get() for p in stage.Traverse() if p.HasAttribute("avdt:object")}
    assert usd == want

    bodies = {b.get("name") for b in ET.fromstring(outputs["mjcf"].decode("utf-8").split("-->", 1)[1]).iter("body")}
    assert bodies == set(want)

    data = outputs["glb"]
    n = struct.unpack("<I", data[12:16])[0]
    tree = json.loads(data[20 : 20 + n])
    nodes = {
        node["name"]: node.get("extras", {}).get("avdt:object") for node in tree["nodes"] if "/" not in node["name"]
    }
    nodes.pop("world", None)
    assert {k: v for k, v in nodes.items() if v is not None} == want
    import trimesh

    scene = trimesh.load(io.BytesIO(data), file_type="glb")
    assert set(want) <= set(scene.graph.nodes)
