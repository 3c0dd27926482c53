"""Stage physics in the pipeline: the issue's kitchen sentence, compiled and settled end to end."""

from __future__ import annotations

import math

import numpy as np
import pytest

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.options import Options
from avdt_compiler.physics.scene import pose_matrix

TEXT = (
    "A lamp hangs above the table. On the table stands a bowl and in the bowl lie 3 apples. "
    "A chair is in front of the table."
)


def _pipeline():
    from avdt_compiler.pipeline import Context, compile_source, to_ir, to_layout

    return Context, compile_source, to_ir, to_layout


def bounds(p):
    m = pose_matrix(p.position, p.rotation)
    pts = np.vstack([np.asarray(part.mesh.vertices) @ m[:3, :3].T + m[:3, 3] for part in p.model.parts])
    return pts.min(axis=0), pts.max(axis=0)


@pytest.fixture(scope="module")
def layouts():
    Context, _, to_ir, to_layout = _pipeline()
    out = {}
    for physics in (False, True):
        source = Source("kitchen.txt", TEXT)
        sink = Sink(source)
        ctx = Context(options=Options(physics=physics))
        out[physics] = to_layout(to_ir(source, "text", sink, ctx), sink, ctx), sink
    return out


def test_apples_in_the_bowl_and_the_lamp_above_the_table_after_settling(layouts):
    layout, sink = layouts[True]
    assert layout.settled and not [d for d in sink.items if d.code.startswith("settle")]
    by_noun = {}
    for p in layout.placed:
        by_noun.setdefault(p.instance.noun, []).append(p)
    (bowl,), (table,), (lamp,) = by_noun["bowl"], by_noun["table"], by_noun["lamp"]
    blo, bhi = bounds(bowl)
    assert len(by_noun["apple"]) == 3
    for apple in by_noun["apple"]:
        lo, hi = bounds(apple)
        c = (lo + hi) / 2
        assert blo[0] <= c[0] <= bhi[0] and blo[1] <= c[1] <= bhi[1], apple.key
        assert blo[2] - 0.01 <= lo[2] <= bhi[2], apple.key
    tlo, thi = bounds(table)
    assert abs(blo[2] - thi[2]) < 0.01  # the bowl stands on the table top
    assert bounds(lamp)[0][2] >= thi[2] + 0.05


def test_settling_moves_bodies_but_nothing_jumps(layouts):
    laid, settled = layouts[False][0], layouts[True][0]
    assert not laid.settled
    moves = [math.dist(a.position, b.position) for a, b in zip(laid.placed, settled.placed)]
    assert max(moves) > 0.0 and max(moves) < 0.05
    for p in settled.placed:
        assert bounds(p)[0][2] > -0.005 and all(math.isfinite(v) for v in (*p.position, *p.rotation))


def test_every_stage_format_from_one_settled_layout():
    Context, compile_source, _, _ = _pipeline()
    from avdt_compiler.physics.mujoco_setup import load_mujoco

    source = Source("kitchen.txt", TEXT)
    out = compile_source(
        source, "text", ["glb", "mjcf", "png"], Sink(source), Context(options=Options(image_size=(320, 180)))
    )
    assert out["glb"][:4] == b"glTF" and out["png"][:8] == b"\x89PNG\r\n\x1a\n"
    model = load_mujoco().MjModel.from_xml_string(out["mjcf"].decode("utf-8"))
    assert model.nbody == 1 + 1 + 1 + 1 + 3 + 1  # world, lamp, table, bowl, 3 apples, chair
