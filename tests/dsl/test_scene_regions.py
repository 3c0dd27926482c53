"""The scene language and relations of arity 0 (docs/architecture.md §15): a region is written with no supporter,
printed back the same, checked for arity, and round-trips like any other relation."""

from __future__ import annotations

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.dsl import check, parse
from avdt_compiler.dsl import format as format_scene

from scene_strategies import REGISTRY, RELATIONS


def _parse(text: str):
    source = Source("t.scene", text)
    sink = Sink(source)
    ir = parse(source, sink, REGISTRY)
    check(ir, sink, REGISTRY)
    return ir, sink


def test_the_round_trip_strategy_draws_regions_too():
    assert {n for n, arity in RELATIONS.items() if arity == 0} >= {
        "on_left",
        "on_right",
        "in_background",
        "in_foreground",
        "in_centre",
    }


def test_a_region_after_another_relation_and_before_a_feature():
    ir, sink = _parse("table\nlamp on table in_background color red\nsofa on_left, in_foreground\n")
    assert not sink.items
    got = [(r.dependent, r.relation, r.supporters) for r in ir.relations]
    assert got == [
        ("lamp", "on", ["table"]),
        ("lamp", "in_background", []),
        ("sofa", "on_left", []),
        ("sofa", "in_foreground", []),
    ]
    text = format_scene(ir)
    assert text == "table\nlamp  color red  on table  in_background\nsofa  on_left  in_foreground\n"
    back, sink = _parse(text)
    assert back == ir and not sink.items


def test_a_supporter_after_a_region_is_an_arity_error():
    _, sink = _parse("table\nsofa on_left table\n")
    (d,) = sink.errors
    assert d.code == "arity" and "'on_left' takes no supporter (on_left), found 1" in d.message
