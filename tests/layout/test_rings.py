"""Stage layout: a ring round a holder on the holder's own support ("a table with chairs on the
rug": the chairs stand around the table and on the rug) — the holder goes where the ring fits,
a rug or a ground grows to hold it, and a support that may not grow says which relation failed."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parents[1] / "e2e"))
from test_compile_scenes import compile_case  # noqa: E402

from avdt_compiler.diagnostics import Sink, Source  # noqa: E402
from avdt_compiler.layout.verify import check_layout  # noqa: E402
from avdt_compiler.options import Options  # noqa: E402
from avdt_compiler.pipeline import Context, to_ir, to_layout  # noqa: E402
from avdt_compiler.resolve import resolve  # noqa: E402


def _scene(text: str, seed: int = 0):
    ctx = Context(options=Options(seed=seed, physics=False))
    sink = Sink(Source("case.scene", text))
    ir = to_ir(sink.source, "scene", sink, ctx)
    graph = resolve(ir, Sink(), ctx.registry)
    return graph, to_layout(ir, sink, ctx), ctx, sink


def _ring_on_support(layout, holder: str, member: str, support: str):
    by = layout.by_key()
    sup = by[f"{support}#1"]
    members = [p for k, p in by.items() if k.startswith(member + "#")]
    w, d = sup.model.dims[:2]
    inside = all(
        abs(p.position[0] - sup.position[0]) <= w / 2 and abs(p.position[1] - sup.position[1]) <= d / 2 for p in members
    )
    return by[f"{holder}#1"], sup, members, inside


def test_the_ring_round_a_table_on_a_carpet_stands_on_the_carpet_too():
    text = "A dining table with five stools on a large carpet."
    ir, graph, layout, ctx, sink = compile_case(text, physics=False, seed=0)
    rels = {(r.dependent, r.relation, tuple(r.supporters)) for r in ir.relations}
    assert ("stool", "around", ("dining_table",)) in rels and ("stool", "on", ("carpet",)) in rels
    rep = check_layout(layout, graph, ctx.registry)
    assert rep.clean, str(rep)
    table, carpet, stools, inside = _ring_on_support(layout, "dining_table", "stool", "carpet")
    assert len(stools) == 5 and inside
    assert carpet.model.dims[0] > 1.6 * 1.4  # "large" did not stop it from growing for the ring
    assert carpet.model.dims[2] < 0.03  # in plan only: as thin as a rug
    assert any("around the 'dining table'" in d.message for d in sink.warnings)


def test_a_ring_on_a_ground_grows_the_ground_and_centres_its_holder():
    for seed in (0, 3):
        graph, layout, ctx, sink = _scene("meadow\ntent on meadow\nhorse x4 around tent on meadow\n", seed)
        rep = check_layout(layout, graph, ctx.registry)
        assert rep.clean, str(rep)
        tent, meadow, horses, inside = _ring_on_support(layout, "tent", "horse", "meadow")
        assert inside and meadow.model.dims[0] > 8.0
        assert abs(tent.position[0]) < 0.05 and abs(tent.position[1]) < 0.05  # the middle leaves the most room
        assert not [d for d in sink.warnings if "could not place" in d.message]


def test_a_ring_that_cannot_fit_on_a_small_rug_is_a_warning_naming_the_rug():
    graph, layout, ctx, sink = _scene("rug size small\ntable on rug\nchair x6 around table on rug\n")
    assert layout.by_key()["rug#1"].model.dims[0] < 1.6  # a small rug stays small
    unmet = [d for d in sink.warnings if d.code == "layout-relation-unmet"]
    assert unmet and "'chair' on 'rug'" in unmet[0].message


def test_without_a_shared_support_nothing_is_reserved():
    graph, layout, ctx, sink = _scene("rug\ntable on rug\nchair x4 around table\n")
    assert layout.by_key()["rug#1"].model.dims[:2] == (1.6, 1.0)
