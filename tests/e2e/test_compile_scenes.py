"""End to end: English → settled Layout → USD for whole scenes; docs/architecture.md §5 predicates on the result."""

import json
from pathlib import Path

import pytest

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.layout.verify import check_layout
from avdt_compiler.options import Options
from avdt_compiler.pipeline import Context, to_ir, to_layout
from avdt_compiler.resolve import resolve

HERE = Path(__file__).parent
CASES = [json.loads(l) for l in (HERE / "scenes.jsonl").read_text().splitlines() if l.strip()]
PAPER = [
    json.loads(l) for l in (HERE.parents[1] / "examples" / "paper_cases.jsonl").read_text().splitlines() if l.strip()
]


def compile_case(text: str, physics: bool = True, seed: int = 1):
    ctx = Context(options=Options(seed=seed, physics=physics))
    sink = Sink(Source("case.txt", text))
    ir = to_ir(sink.source, "text", sink, ctx)
    graph = resolve(ir, Sink(), ctx.registry)
    return ir, graph, to_layout(ir, sink, ctx), ctx, sink


def _marked(case):
    if case.get("xfail"):  # a known defect stays visible in the report (not strict: settled poses vary by CPU)
        return pytest.param(case, marks=pytest.mark.xfail(reason=case["xfail"], strict=False), id=case["id"])
    return pytest.param(case, id=case["id"])


@pytest.mark.parametrize("case", [_marked(c) for c in CASES + PAPER])
def test_settled_scene_keeps_every_relation(case):
    ir, graph, layout, ctx, sink = compile_case(case["text"])
    assert layout.settled
    rep = check_layout(layout, graph, ctx.registry)
    assert rep.total >= 1
    assert rep.clean, str(rep)


def test_settling_moves_bodies_but_keeps_the_kitchen_together():
    text = CASES[0]["text"]
    _, _, raw, _, _ = compile_case(text, physics=False)
    _, graph, settled, ctx, _ = compile_case(text, physics=True)
    moved = [
        a.key
        for a, b in zip(raw.placed, settled.placed)
        if max(abs(x - y) for x, y in zip(a.position, b.position)) > 1e-4
    ]
    assert moved, "settling changed no pose"
    keys = {p.key for p in settled.placed}
    assert {"apple#1", "apple#2", "apple#3"} <= keys
    assert check_layout(settled, graph, ctx.registry).clean


def test_same_seed_same_usd_bytes_other_seed_other_layout():
    from avdt_compiler.export import export

    text = CASES[1]["text"]
    a = compile_case(text, seed=3)
    b = compile_case(text, seed=3)
    c = compile_case(text, seed=4)
    prov = {"generator": "test", "seed": 3}
    assert export("usda", a[2], prov, Options()) == export("usda", b[2], prov, Options())
    assert [p.position for p in a[2].placed] != [p.position for p in c[2].placed]
