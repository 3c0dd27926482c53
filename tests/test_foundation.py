"""Foundation: the IR contract, diagnostics rendering and the relation registry."""

import json

import pytest

from avdt_compiler.diagnostics import Sink, Source, render, to_json
from avdt_compiler.ir import Attributes, Relation, SceneIR, SceneObject, Span
from avdt_compiler.relations import RESERVED, Registry, RegistryError, RelationSpec, load_registry

STDLIB = {"on", "in", "under", "above", "left_of", "right_of", "in_front_of", "behind", "beside", "around", "between"}


def test_ir_equality_ignores_spans_but_not_content():
    a = SceneIR(objects=[SceneObject(id="bowl", noun="bowl", source=Span(start=3, end=7))])
    b = SceneIR(objects=[SceneObject(id="bowl", noun="bowl", source=Span(start=40, end=44))])
    c = SceneIR(objects=[SceneObject(id="bowl", noun="bowl", count=2)])
    assert a == b
    assert a != c


def test_ir_relations_are_kept_in_dependent_declaration_order():
    ir = SceneIR(
        objects=[SceneObject(id="table", noun="table"), SceneObject(id="bowl", noun="bowl")],
        relations=[
            Relation(dependent="bowl", relation="on", supporters=["table"]),
            Relation(dependent="table", relation="on", supporters=["bowl"]),
        ],
    )
    assert [r.dependent for r in ir.relations] == ["table", "bowl"]


def test_json_document_has_the_design_shape():
    ir = SceneIR(
        objects=[
            SceneObject(
                id="apple", noun="apple", count=2, attributes=Attributes(color="red"), source=Span(start=1, end=6)
            )
        ],
        relations=[Relation(dependent="apple", relation="in", supporters=["bowl"], source=Span(start=0, end=3))],
    )
    doc = json.loads(json.dumps(ir.to_json_dict()))
    assert doc["version"] == 1
    assert doc["objects"][0] == {
        "id": "apple",
        "noun": "apple",
        "count": 2,
        "attributes": {"color": "red"},
        "source": {"start": 1, "end": 6},
    }
    assert doc["relations"][0]["supporters"] == ["bowl"]


def test_render_points_a_caret_at_the_span():
    src = Source("room.scene", "table\nbowl on tabel\n")
    sink = Sink(src)
    sink.error("undefined id 'tabel'", Span(start=14, end=19))
    out = render(sink.items[0], src)
    assert out.splitlines() == ["room.scene:2:9: error: undefined id 'tabel'", "  bowl on tabel", "          ^~~~~"]
    line = json.loads(to_json(sink.items[0], src))
    assert (line["line"], line["column"], line["severity"]) == (2, 9, "error")


def test_werror_promotes_warnings():
    sink = Sink(Source("x", ""))
    sink.warning("w")
    assert not sink.has_errors()
    sink.promote_warnings()
    assert sink.has_errors()


def test_stdlib_is_registered_through_entry_points():
    reg = load_registry()
    assert STDLIB <= set(reg.names())
    assert reg.problems == []
    assert reg.get("between").arity == 2
    assert {s.name for s in reg if s.support} == {"on", "in", "under", "above"}


def test_phrases_longest_first_so_compounds_win():
    phrases = [p for p, _ in load_registry().phrases()]
    assert phrases.index("on the left side of") < phrases.index("on")
    assert dict(load_registry().phrases())["to the left of"] == "left_of"


def test_every_phrase_belongs_to_one_relation():
    pairs = load_registry().phrases()
    names = {}
    for phrase, rel in pairs:
        assert names.setdefault(phrase, rel) == rel, f"phrase {phrase!r} is claimed by two relations"


def test_registry_rejects_bad_and_duplicate_relations():
    with pytest.raises(ValueError):
        RelationSpec(name="Left Of", phrases=())
    with pytest.raises(ValueError):
        RelationSpec(name=sorted(RESERVED)[0], phrases=())
    reg = Registry([RelationSpec(name="atop_of", phrases=("atop of",))])
    with pytest.raises(RegistryError):
        reg.register(RelationSpec(name="atop_of", phrases=("x",)))
