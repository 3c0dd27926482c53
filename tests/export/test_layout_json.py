"""Stage export: `--emit layout` — the settled poses of every instance, matching the USD stage, and
its JSON Schema from `avdtc schema --layout`."""

from __future__ import annotations

import json

import jsonschema
import numpy as np
import pytest
from pxr import Usd, UsdGeom

from avdt_compiler.cli import main
from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.export.layout_json import LayoutFile
from avdt_compiler.options import Options
from avdt_compiler.pipeline import Context, compile_source

SCENE = "scene shop seed 3\n\ntable\nlamp above table\nbowl on table\napple x3 in bowl\nchair dims 0.9m 0.9m 1.8m left_of table\n"


@pytest.fixture(scope="module")
def outputs():
    sink = Sink()
    out = compile_source(Source("shop.scene", SCENE), "scene", ["layout", "usda"], sink, Context(options=Options()))
    assert not sink.has_errors()
    return out


def test_every_instance_with_its_settled_pose_as_the_stage_has_it(outputs, tmp_path):
    doc = json.loads(outputs["layout"])
    assert doc["settled"] is True and doc["rotation_order"] == "wxyz" and doc["up_axis"] == "Z"
    keys = [i["key"] for i in doc["instances"]]
    assert keys == ["table#1", "lamp#1", "bowl#1", "apple#1", "apple#2", "apple#3", "chair#1"]
    path = tmp_path / "shop.usda"
    path.write_bytes(outputs["usda"])
    stage = Usd.Stage.Open(str(path))
    for inst in doc["instances"]:
        prim = stage.GetPrimAtPath(f"/World/Objects/{inst['name']}")
        assert prim.GetAttribute("avdt:object").Get() == inst["id"]
        assert prim.GetAttribute("avdt:instance").Get() == inst["instance"]
        m = np.array(UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default()))
        np.testing.assert_allclose(m[3, :3], inst["position"], atol=1e-9)
        q = prim.GetAttribute("xformOp:orient").Get()
        np.testing.assert_allclose([q.GetReal(), *q.GetImaginary()], inst["rotation"], atol=1e-9)
        assert np.linalg.norm(inst["rotation"]) == pytest.approx(1.0, abs=1e-6)
        lo, hi = np.array(inst["box"]["min"]), np.array(inst["box"]["max"])
        xy = np.array(inst["position"][:2])
        assert np.all(lo < hi) and np.all(lo[:2] - 1e-6 <= xy) and np.all(xy <= hi[:2] + 1e-6)
    by = {i["key"]: i for i in doc["instances"]}
    assert by["lamp#1"]["static"] is True and by["apple#2"]["static"] is False
    assert by["apple#1"]["box"]["min"][2] >= by["bowl#1"]["box"]["min"][2]  # in the bowl, not under it
    assert by["chair#1"]["scale"][2] > 1.5 and by["table#1"]["scale"] == [1.0, 1.0, 1.0]


def test_the_file_validates_against_the_printed_schema(outputs, capsys):
    assert main(["schema", "--layout"]) == 0
    schema = json.loads(capsys.readouterr().out)
    doc = json.loads(outputs["layout"])
    jsonschema.validate(doc, schema)
    LayoutFile.model_validate(doc)
    doc["instances"][0]["rotation"] = [1, 0, 0]  # the schema can fail: a quaternion has four numbers
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(doc, schema)
