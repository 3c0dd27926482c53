"""Assets in USD output: a user's USD model is referenced (usda/usdc) or inlined (usdz), same place either way."""

from __future__ import annotations

import io
import zipfile

import numpy as np
import pytest

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.options import Options
from avdt_compiler.pipeline import Context, compile_source

from asset_files import write_manifest, write_usd_box


def visible_box(stage, path: str):
    """World box of the visible (default/render purpose) mesh points below `path`, references composed."""
    from pxr import Usd, UsdGeom

    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for p in Usd.PrimRange(stage.GetPrimAtPath(path), Usd.TraverseInstanceProxies()):
        if p.IsA(UsdGeom.Mesh) and UsdGeom.Imageable(p).ComputePurpose() in ("default", "render"):
            m = np.array(UsdGeom.Xformable(p).ComputeLocalToWorldTransform(Usd.TimeCode.Default()))
            pts = np.asarray(UsdGeom.Mesh(p).GetPointsAttr().Get(), float) @ m[:3, :3] + m[3, :3]
            lo, hi = np.minimum(lo, pts.min(0)), np.maximum(hi, pts.max(0))
    return lo, hi


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("usdlib")
    write_usd_box(folder / "crate.usda", meters_per_unit=0.01, up="Y")
    write_manifest(folder, '[[model]]\nnoun = "crate"\nfile = "crate.usda"\nheight = 0.3\n')
    source = Source("t.scene", "table\ncrate on table\n")
    sink = Sink(source)
    out = compile_source(source, "scene", ["usda", "usdz"], sink, Context(options=Options(assets=(str(folder),))))
    assert not sink.errors, sink.items
    return folder, out


def _open(data: bytes, tmp_path, name: str):
    from pxr import Usd

    path = tmp_path / name
    path.write_bytes(data)
    return Usd.Stage.Open(str(path))


def test_usda_references_the_users_file_at_the_model_frame(outputs, tmp_path):
    from avdt_compiler.export.usd_package import validation_errors

    folder, out = outputs
    stage = _open(out["usda"], tmp_path, "x.usda")
    crate = stage.GetPrimAtPath("/World/Objects/crate_1")
    proto = crate.GetChild("model").IsInstance()  # the instance references its prototype, which references the file
    layer = stage.GetRootLayer()
    (target,) = layer.GetPrimAtPath("/World/Objects/crate_1/model").referenceList.prependedItems
    refs = layer.GetPrimAtPath(target.primPath.AppendPath("asset/file")).referenceList.prependedItems
    assert proto and [(r.assetPath, str(r.primPath)) for r in refs] == [(str(folder / "crate.usda"), "/Model")]
    prototype = layer.GetPrimAtPath(target.primPath)
    assert not any(c.typeName == "Mesh" for c in prototype.nameChildren)  # nothing inlined
    lo, hi = visible_box(stage, str(crate.GetPath()))
    table_lo, table_hi = visible_box(stage, "/World/Objects/table_1")
    assert hi[2] - lo[2] == pytest.approx(0.3, abs=1e-3) and lo[2] == pytest.approx(table_hi[2], abs=0.03)
    assert validation_errors(stage) == []


def test_usdz_inlines_the_model_in_the_same_place(outputs, tmp_path):
    _, out = outputs
    referenced = visible_box(_open(out["usda"], tmp_path, "x.usda"), "/World/Objects/crate_1")
    names = zipfile.ZipFile(io.BytesIO(out["usdz"])).namelist()
    assert len(names) == 1  # self-contained: no referenced file to carry along
    inlined = visible_box(_open(out["usdz"], tmp_path, "x.usdz"), "/World/Objects/crate_1")
    assert np.allclose(referenced[0], inlined[0], atol=1e-4) and np.allclose(referenced[1], inlined[1], atol=1e-4)
