"""Assets end to end: "A teapot is on the table." with a user's teapot, through the installed `avdtc`."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from asset_files import teapot_folder, write_manifest

AVDTC = Path(sys.executable).with_name("avdtc")


def avdtc(*args, cwd: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl"), "XDG_CACHE_HOME": str(cwd / "cache")}
    proc = subprocess.run([str(AVDTC), *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=300, env=env)
    assert "Traceback" not in proc.stderr, proc.stderr
    return proc


def world_boxes(path: Path) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """kind → (min, max) of each instance's visible meshes in world space (guides excluded)."""
    from pxr import Usd, UsdGeom

    stage = Usd.Stage.Open(str(path))
    cache = UsdGeom.BBoxCache(Usd.TimeCode.Default(), [UsdGeom.Tokens.default_, UsdGeom.Tokens.render])
    out = {}
    for prim in stage.GetPrimAtPath("/World/Objects").GetChildren():
        box = cache.ComputeWorldBound(prim).ComputeAlignedRange()
        out[prim.GetAttribute("avdt:kind").Get()] = (np.array(box.GetMin()), np.array(box.GetMax()))
    return out


@pytest.fixture(scope="module")
def compiled(tmp_path_factory):
    """One compile to USD, GLB and MJCF with the real V-HACD (a few seconds, then cached)."""
    work = tmp_path_factory.mktemp("teapot")
    teapot_folder(work / "lib")
    (work / "t.txt").write_text("A teapot is on the table.\n", encoding="utf-8")
    proc = avdtc("t.txt", "--emit", "usda,glb,mjcf", "-o", "out/x", "--assets", "lib", cwd=work)
    return work, proc


def test_a_users_teapot_at_its_declared_height_rests_on_the_table(compiled):
    work, proc = compiled
    assert proc.returncode == 0, proc.stderr
    boxes = world_boxes(work / "out" / "x.usda")
    (t_lo, t_hi), (p_lo, p_hi) = boxes["table"], boxes["teapot"]
    assert abs((p_hi[2] - p_lo[2]) - 0.25) <= 0.001  # the manifest's height, to a millimetre
    assert abs(p_lo[2] - t_hi[2]) <= 0.03  # resting on the top: neither floating nor sunk
    centre = (p_lo + p_hi) / 2
    assert t_lo[0] <= centre[0] <= t_hi[0] and t_lo[1] <= centre[1] <= t_hi[1]


def test_the_teapot_reaches_every_exporter(compiled):
    work, _ = compiled
    usda = (work / "out" / "x.usda").read_text(encoding="utf-8")
    assert 'string avdt:kind = "teapot"' in usda and "teapot_obj" in usda  # the file's mesh, by name
    assert len(os.listdir(work / "cache" / "avdtc" / "collision")) == 1  # decomposed once, cached
    import trimesh

    glb = trimesh.load(work / "out" / "x.glb")
    assert any("teapot" in name for name in glb.graph.nodes)
    mjcf = (work / "out" / "x.xml").read_text(encoding="utf-8")
    assert "teapot" in mjcf


def test_a_manifest_error_fails_the_compile_with_a_diagnostic(tmp_path):
    write_manifest(tmp_path / "lib", '[[model]]\nnoun = "teapot"\nfile = "teapot.obj"\n')
    (tmp_path / "t.scene").write_text("table\nteapot on table\n", encoding="utf-8")
    proc = avdtc("t.scene", "--emit", "usda", "-o", "x.usda", "--assets", "lib", cwd=tmp_path)
    assert proc.returncode == 1 and not (tmp_path / "x.usda").exists()
    assert "error: lib/assets.toml: model 'teapot': file 'teapot.obj' not found" in proc.stderr
