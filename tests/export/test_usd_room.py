"""Stage export of a room (docs/architecture.md §13): /World/Room with avdt:room, avdt:interior and one prim per
part (avdt:part, semantic labels, a visual mesh with the openings left out, box colliders), MuJoCo's
static walls, and an IR → USDA golden (AVDTC_UPDATE_GOLDENS=1 rewrites it; review the diff)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from pxr import Usd, UsdGeom

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.export import export
from avdt_compiler.export.usd import export_usd
from avdt_compiler.export.usd_package import validation_errors
from avdt_compiler.ir_json import load_ir
from avdt_compiler.layout.room_shell import shell
from avdt_compiler.options import Options
from avdt_compiler.pipeline import Context, to_layout

HERE = Path(__file__).resolve().parents[1] / "golden" / "rooms"
PROVENANCE = {"generator": "avdtc test", "seed": 3, "input": "hotel_room.json", "input_sha256": "0" * 64}
PARTS = ("wall_back", "wall_left", "wall_right", "wall_front", "floor", "ceiling")


@pytest.fixture(scope="module")
def layout():
    source = Source("hotel_room.json", (HERE / "hotel_room.json").read_text())
    sink = Sink(source)
    ir = load_ir(source, sink)
    assert ir is not None and not sink.has_errors()
    return to_layout(ir, sink, Context(options=Options(physics=False)))


@pytest.fixture(scope="module")
def stage(layout, tmp_path_factory):
    path = tmp_path_factory.mktemp("room") / "room.usda"
    path.write_bytes(export_usd(layout, PROVENANCE, "usda"))
    return Usd.Stage.Open(str(path))


def test_the_room_prim_and_its_parts(stage):
    room = stage.GetPrimAtPath("/World/Room")
    assert room.IsValid() and room.GetAttribute("avdt:room").Get() == "hotel room"
    assert tuple(round(v, 3) for v in room.GetAttribute("avdt:interior").Get()) == (5.5, 4.0, 2.6)
    for part in PARTS:
        p = stage.GetPrimAtPath(f"/World/Room/{part}")
        assert p.GetAttribute("avdt:part").Get() == part
        label = "wall" if part.startswith("wall") else part
        assert list(p.GetAttribute("semantics:labels:class").Get()) == [label]
        assert UsdGeom.Mesh(stage.GetPrimAtPath(f"/World/Room/{part}/visual")).GetPointsAttr().Get()
        hulls = [c for c in Usd.PrimRange(p) if c.HasAPI("PhysicsCollisionAPI")]
        assert hulls and all(UsdGeom.Imageable(h).ComputePurpose() == UsdGeom.Tokens.guide for h in hulls)
    assert not room.HasAttribute("avdt:object")  # tools that collect instances skip the room
    assert validation_errors(stage) == []


def test_windows_and_doors_cut_their_openings(layout):
    boxes = shell(layout.room)
    assert {o.kind for o in layout.room.openings} == {"window", "door"}
    for op in layout.room.openings:
        axis = 1 if op.wall in ("wall_back", "wall_front") else 0  # the axis the wall runs along
        mid_a, mid_z = (op.lo + op.hi) / 2, (op.bottom + op.top) / 2
        for b in boxes[op.wall]:  # no rectangle of the wall covers the middle of the opening
            along = b.lo[1 - axis], b.hi[1 - axis]
            assert not (along[0] < mid_a < along[1] and b.lo[2] < mid_z < b.hi[2])
        assert len(boxes[op.wall]) >= 3


def test_the_mjcf_has_static_walls_floor_and_ceiling(layout):
    xml = export("mjcf", layout, PROVENANCE, Options()).decode()
    for part in PARTS:
        assert f'name="room_{part}_0"' in xml
    assert xml.count('name="room_') >= 2 * len(PARTS)  # a collider and a visual box each


def test_an_outdoor_scene_has_no_room(tmp_path):
    from avdt_compiler.ir import Relation, SceneIR, SceneObject

    ir = SceneIR(
        objects=[SceneObject(id="table", noun="table"), SceneObject(id="cup", noun="cup")],
        relations=[Relation(dependent="cup", relation="on", supporters=["table"])],
    )
    layout = to_layout(ir, Sink(Source("t", "")), Context(options=Options(physics=False)))
    path = tmp_path / "t.usda"
    path.write_bytes(export_usd(layout, PROVENANCE, "usda"))
    assert layout.room is None and not Usd.Stage.Open(str(path)).GetPrimAtPath("/World/Room").IsValid()


def test_room_to_usda_golden(layout):
    text = export_usd(layout, PROVENANCE, "usda")
    golden = HERE / "hotel_room.usda"
    if os.environ.get("AVDTC_UPDATE_GOLDENS"):
        golden.write_bytes(text)
    assert golden.exists(), "run with AVDTC_UPDATE_GOLDENS=1 to create the golden file"
    assert text == golden.read_bytes(), "USDA differs from the golden file (AVDTC_UPDATE_GOLDENS=1 rewrites it)"
