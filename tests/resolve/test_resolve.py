"""Stage resolve: instances per count, instance edges, roots, components, cycles with spans."""

from __future__ import annotations

from avdt_compiler.diagnostics import Sink
from avdt_compiler.ir import Relation, SceneIR, SceneObject, Span
from avdt_compiler.relations import load_registry
from avdt_compiler.resolve import resolve

REGISTRY = load_registry()


def ir(objects, relations):
    objs = [
        SceneObject(
            id=o[0], noun=o[1], count=o[2], comment=(o[3] if len(o) > 3 else None), source=Span(start=i, end=i + 1)
        )
        for i, o in enumerate(objects)
    ]
    rels = [
        Relation(
            dependent=r[0], relation=r[1], supporters=list(r[2:]), source=Span(start=100 + 10 * i, end=105 + 10 * i)
        )
        for i, r in enumerate(relations)
    ]
    return SceneIR(objects=objs, relations=rels)


def run(objects, relations):
    sink = Sink()
    return resolve(ir(objects, relations), sink, REGISTRY), sink


def pairs(graph):
    return [(e.dependent, e.relation, e.supporters) for e in graph.edges]


def test_instances_per_count_keep_declaration_order_and_sentence():
    g, sink = run([("table", "table", 1, " On the table stands a bowl."), ("apple", "apple", 3)], [])
    assert list(g.instances) == ["table#1", "apple#1", "apple#2", "apple#3"]
    assert [i.instance for i in g.instances.values()] == [1, 1, 2, 3]
    assert g.instances["table#1"].sentence == "On the table stands a bowl."
    assert g.instances["apple#2"].object_id == "apple" and g.instances["apple#2"].noun == "apple"
    assert not sink.items


def test_equal_counts_pair_index_wise():
    g, _ = run([("desk", "desk", 2), ("lamp", "lamp", 2)], [("lamp", "on", "desk")])
    assert pairs(g) == [("lamp#1", "on", ("desk#1",)), ("lamp#2", "on", ("desk#2",))]


def test_single_supporter_takes_all_and_other_counts_go_round_robin():
    g, _ = run([("bowl", "bowl", 1), ("apple", "apple", 3)], [("apple", "in", "bowl")])
    assert [e.supporters for e in g.edges] == [("bowl#1",)] * 3
    g, _ = run([("table", "table", 2), ("cup", "cup", 5)], [("cup", "on", "table")])
    assert [e.supporters[0] for e in g.edges] == ["table#1", "table#2", "table#1", "table#2", "table#1"]


def test_between_one_plural_object_names_two_of_its_instances():
    g, sink = run([("sofa", "sofa", 2), ("side", "side table", 1)], [("side", "between", "sofa", "sofa")])
    assert pairs(g) == [("side#1", "between", ("sofa#1", "sofa#2"))]
    _, sink = run([("sofa", "sofa", 1), ("side", "side table", 1)], [("side", "between", "sofa", "sofa")])
    assert sink.has_errors()


def test_between_two_objects_and_around_keeps_one_circle():
    g, _ = run(
        [("bed", "bed", 1), ("wardrobe", "wardrobe", 1), ("mirror", "mirror", 1)],
        [("mirror", "between", "bed", "wardrobe")],
    )
    assert pairs(g) == [("mirror#1", "between", ("bed#1", "wardrobe#1"))]
    g, _ = run([("pit", "fire pit", 2), ("stone", "stone", 4)], [("stone", "around", "pit")])
    assert {e.supporters for e in g.edges} == {("pit#1",)}


def test_roots_and_components_in_declaration_order():
    g, _ = run(
        [
            ("table", "table", 1),
            ("plate", "plate", 1),
            ("man", "man", 1),
            ("chair", "chair", 1),
            ("rack", "rack", 1),
            ("bowl", "bowl", 1),
        ],
        [("plate", "on", "table"), ("man", "behind", "chair"), ("bowl", "on", "rack")],
    )
    assert g.roots == ["table#1", "chair#1", "rack#1"]
    assert g.components == [["table#1", "plate#1"], ["man#1", "chair#1"], ["rack#1", "bowl#1"]]


def test_components_merge_through_shared_dependents():
    g, _ = run(
        [("bed", "bed", 1), ("wardrobe", "wardrobe", 1), ("mirror", "mirror", 1), ("lamp", "lamp", 1)],
        [("mirror", "between", "bed", "wardrobe")],
    )
    assert g.components == [["bed#1", "wardrobe#1", "mirror#1"], ["lamp#1"]]
    assert g.edges_of("mirror#1")[0].relation == "between"
    assert [e.dependent for e in g.dependents_of("bed#1")] == ["mirror#1"]


def test_a_cycle_is_an_error_naming_every_edge_span():
    g, sink = run(
        [("a", "box", 1), ("b", "box", 1), ("c", "box", 1)],
        [("a", "on", "b"), ("b", "left_of", "c"), ("c", "under", "a")],
    )
    errors = sink.errors
    assert len(errors) == 1 and errors[0].code == "cycle"
    assert "a on b" in errors[0].message and "c under a" in errors[0].message
    assert sorted(n.span.start for n in errors[0].notes) == [100, 110, 120]
    assert errors[0].span is not None


def test_two_cycles_are_reported_once_each_and_self_relations_too():
    _, sink = run(
        [("a", "box", 1), ("b", "box", 1), ("c", "box", 1)], [("a", "on", "b"), ("b", "on", "a"), ("c", "beside", "c")]
    )
    assert [len(e.notes) for e in sink.errors] == [2, 1]


def test_a_long_chain_is_no_cycle_and_does_not_recurse():
    n = 3000
    objs = [(f"o{i}", "box", 1) for i in range(n)]
    rels = [(f"o{i + 1}", "on", f"o{i}") for i in range(n - 1)]
    g, sink = run(objs, rels)
    assert not sink.items and g.roots == ["o0#1"] and len(g.components) == 1


def test_unknown_ids_and_relations_are_errors_not_crashes():
    _, sink = run([("a", "box", 1)], [("a", "on", "nowhere")])
    assert [e.code for e in sink.errors] == ["undefined-id"]
    _, sink = run([("a", "box", 1), ("b", "box", 1)], [("a", "levitates", "b")])
    assert [e.code for e in sink.errors] == ["unknown-relation"]
