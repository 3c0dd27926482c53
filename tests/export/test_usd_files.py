"""Stage export (USD): the file formats — zero UsdValidation findings for usda and usdz, usdz
packaging, byte-identical repeated exports, and a scene → USDA golden (AVDTC_UPDATE_GOLDENS=1 rewrites it)."""

from __future__ import annotations

import io
import os
import zipfile
from pathlib import Path

import pytest
from pxr import Usd

from avdt_compiler.export import export
from avdt_compiler.export.usd import build_stage, export_usd
from avdt_compiler.export.usd_package import USDZ_ALIGN, validation_errors, validation_report
from avdt_compiler.ir import Settings
from avdt_compiler.layout.poses import Layout
from avdt_compiler.options import Options

try:  # tests/export may or may not become a package; the builders live in test_usd either way
    from .test_usd import PROVENANCE, instance_prims, scene_layout
except ImportError:
    from test_usd import PROVENANCE, instance_prims, scene_layout

GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "usd" / "table_bowl_apples.usda"


@pytest.fixture(scope="module")
def layout():
    return scene_layout()


@pytest.fixture(scope="module")
def stage(layout, tmp_path_factory):
    path = tmp_path_factory.mktemp("usd") / "scene.usda"
    path.write_bytes(export_usd(layout, PROVENANCE, "usda"))
    return Usd.Stage.Open(str(path))


def test_zero_validation_errors_usda_and_usdz(stage, layout, tmp_path):
    assert validation_errors(stage) == []
    assert validation_report(stage) == []  # not even a warning
    path = tmp_path / "scene.usdz"
    path.write_bytes(export_usd(layout, PROVENANCE, "usdz"))
    assert validation_report(Usd.Stage.Open(str(path))) == []
    assert len(instance_prims(Usd.Stage.Open(str(path)))) == len(layout.placed)


def test_validation_finds_a_planted_error(layout):
    """Negative control: the validators do run and do report errors."""
    from pxr import UsdShade

    broken = build_stage(layout, PROVENANCE)
    broken.GetPrimAtPath("/World/Objects/table_1").RemoveAPI(UsdShade.MaterialBindingAPI)
    assert any("MissingMaterialBindingAPI" in e for e in validation_errors(broken))


def test_usdz_is_stored_aligned_and_timeless(layout):
    data = export_usd(layout, PROVENANCE, "usdz")
    import io

    with zipfile.ZipFile(io.BytesIO(data)) as zf:
        infos = zf.infolist()
        assert [i.filename for i in infos] == ["scene.usdc"]
        for info in infos:
            assert info.compress_type == zipfile.ZIP_STORED and info.date_time == (1980, 1, 1, 0, 0, 0)
            start = info.header_offset + 30 + len(info.filename) + len(info.extra)
            assert start % USDZ_ALIGN == 0
            assert data[start : start + 8] == b"PXR-USDC"


@pytest.mark.parametrize("fmt", ["usda", "usdc", "usdz"])
def test_two_exports_give_identical_bytes(fmt):
    a = export(fmt, scene_layout(), PROVENANCE, Options())
    b = export(fmt, scene_layout(), PROVENANCE, Options())
    assert isinstance(a, bytes) and a == b


def test_scene_to_usda_golden(layout):
    text = export_usd(layout, PROVENANCE, "usda")
    if os.environ.get("AVDTC_UPDATE_GOLDENS"):
        GOLDEN.parent.mkdir(parents=True, exist_ok=True)
        GOLDEN.write_bytes(text)
    assert GOLDEN.exists(), "run with AVDTC_UPDATE_GOLDENS=1 to create the golden file"
    assert text == GOLDEN.read_bytes(), "USDA differs from the golden file (AVDTC_UPDATE_GOLDENS=1 rewrites it)"


def test_unaligned_usdz_is_reported(layout, tmp_path):
    """Negative control for the packer: the same layer zipped without padding fails validation."""
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as zf:
        zf.writestr(zipfile.ZipInfo("scene.usdc"), export_usd(layout, PROVENANCE, "usdc"))
    path = tmp_path / "bad.usdz"
    path.write_bytes(out.getvalue())
    assert any("ByteMisalignment" in e for e in validation_errors(Usd.Stage.Open(str(path))))


def test_usdc_opens_with_the_same_prims(layout, tmp_path):
    data = export("usdc", layout, PROVENANCE, Options())
    assert data.startswith(b"PXR-USDC")
    path = tmp_path / "scene.usdc"
    path.write_bytes(data)
    assert len(instance_prims(Usd.Stage.Open(str(path)))) == len(layout.placed)


def test_an_empty_layout_still_gives_a_valid_stage():
    stage = build_stage(Layout(placed=[], settings=Settings(), seed=0), PROVENANCE)
    assert validation_errors(stage) == [] and instance_prims(stage) == []
    assert stage.GetPrimAtPath("/World/Camera").IsValid() and stage.GetPrimAtPath("/World/Ground").IsValid()
