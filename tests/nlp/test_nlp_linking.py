"""English front end: Table 1's linking rules, instances, pronouns and the discourse state."""

from __future__ import annotations

from avdt_compiler.ir import Span
from avdt_compiler.nlp.discourse import Discourse, identifier

from nlp_helpers import codes, compile_text, counts, registry, triples


def rels(ir):
    return [(r.dependent, r.relation, r.supporters) for r in ir.relations]


def test_repeated_supporter_and_dependent_turned_supporter_share_an_object():
    ir, _ = compile_text("On the table is a plate. Beside the plate is a spoon. A cup is on the table.")
    assert counts(ir) == {"table": 1, "plate": 1, "spoon": 1, "cup": 1}
    assert ("spoon", "beside", ["plate"]) in rels(ir) and ("cup", "on", ["table"]) in rels(ir)


def test_indefinite_repeated_dependent_is_new_unless_an_exact_repetition():
    ir, sink = compile_text("A cat sits on the mat. A cat sits under the table. A cat sits on the mat.")
    assert counts(ir)["cat"] == 2
    assert codes(sink) == ["nlp-repetition"]
    ir, sink = compile_text("A red ball is on the rug. A blue ball is on the rug.")
    assert counts(ir)["ball"] == 2 and not sink.items  # other attributes: not a repetition


def test_indefinite_dependent_known_only_as_supporter_is_that_object():
    ir, _ = compile_text("On the table is a plate. A table stands on the rug.")
    assert counts(ir)["table"] == 1
    assert ("table", "on", ["rug"]) in rels(ir)


def test_linguistic_cycle_gives_a_second_object_but_a_side_relation_does_not():
    ir, _ = compile_text("A book is on the desk. The book is next to the lamp. The book is under the desk.")
    assert rels(ir) == [("book", "on", ["desk"]), ("book", "beside", ["lamp"]), ("book_2", "under", ["desk"])]


def test_a_relation_closing_a_cycle_is_dissolved_by_a_new_object():
    ir, _ = compile_text("The cat is left of the dog. The dog is left of the cat.")
    assert counts(ir) == {"cat": 1, "dog": 2}
    assert rels(ir) == [("cat", "left_of", ["dog"]), ("dog_2", "left_of", ["cat"])]


def test_another_is_new_and_the_other_picks_the_later_one():
    ir, _ = compile_text(
        "A lamp stands left of the sofa. Another lamp stands right of the sofa. A hat hangs on the other lamp."
    )
    assert ("hat", "on", ["lamp_2"]) in rels(ir)


def test_ordinal_splits_an_instance_out_of_its_group():
    ir, _ = compile_text("Three boxes are on the shelf. On the third box is a cat.")
    assert [(o.id, o.count) for o in ir.objects if o.noun == "box"] == [("box", 2), ("box_3", 1)]
    assert ("box_3", "on", ["shelf"]) in rels(ir) and ("cat", "on", ["box_3"]) in rels(ir)


def test_one_and_the_other_of_a_group():
    ir, _ = compile_text("Two chairs stand by the table. On one chair sits a cat and on the other chair sits a dog.")
    cat = next(r for r in ir.relations if r.dependent == "cat")
    dog = next(r for r in ir.relations if r.dependent == "dog")
    assert cat.supporters != dog.supporters
    assert counts(ir)["chair"] == 2


def test_each_distributes_over_the_instances():
    ir, _ = compile_text("There are three tables. On every table stands a vase.")
    assert counts(ir) == {"table": 3, "vase": 3}


def test_plural_supporter_of_between_names_two_instances():
    ir, _ = compile_text("Between the two windows hangs a mirror.")
    assert rels(ir) == [("mirror", "between", ["window", "window_2"])]
    ir, _ = compile_text(
        "A sofa stands left of the rug. Another sofa stands right of the rug. Between the sofas is a table."
    )
    assert ("table", "between", ["sofa", "sofa_2"]) in rels(ir)


def test_pronouns():
    ir, _ = compile_text("A crate stands beside the truck. On it lies a tarp.")
    assert ("tarp", "on", ["crate"]) in rels(ir)
    ir, _ = compile_text("Two boxes stand by the door. On them lies a blanket.")
    assert ("blanket", "on", ["box"]) in rels(ir)
    ir, _ = compile_text("A lamp stands on the desk, which is next to the window.")
    assert ("desk", "beside", ["window"]) in rels(ir)
    ir, _ = compile_text("Two cats sleep on the sofa. Next to it stands a lamp.")  # not the cats: the sofa
    assert ("lamp", "beside", ["sofa"]) in rels(ir)
    ir, sink = compile_text("On it lies a tarp.")
    assert "nlp-pronoun" in codes(sink) and counts(ir) == {"tarp": 1}


def test_negated_relation_is_dropped_but_its_objects_stay():
    ir, sink = compile_text("The cat is not on the sofa. It is under the sofa.")
    assert rels(ir) == [("cat", "under", ["sofa"])]
    assert codes(sink) == ["nlp-negation"]


def test_attributes_tell_objects_of_one_noun_apart():
    ir, _ = compile_text("A red ball lies on the rug. A blue ball lies on the bed. The red ball is next to a shoe.")
    assert ("ball", "beside", ["shoe"]) in rels(ir)
    assert [o.attributes.color for o in ir.objects if o.noun == "ball"] == ["red", "blue"]


def test_unconnected_graphs_are_all_kept():
    ir, _ = compile_text("On the table is a plate. The man is standing behind the chair. On the rack is a bowl.")
    assert triples(ir) == {("plate", "on", ("table",)), ("man", "behind", ("chair",)), ("bowl", "on", ("rack",))}


def test_holding_relation_follows_the_holder():
    ir, _ = compile_text("A bowl stands on the desk. It contains pears. A tray has cups.")
    assert ("pear", "in", ["bowl"]) in rels(ir) and ("cup", "on", ["tray"]) in rels(ir)


# ── the discourse state on its own ─────────────────────────────────────────────────────────────


def _obj(state, noun, count=1):
    return state.new_object(noun, count, {}, Span(start=0, end=1), "")


def test_ids_are_readable_unique_and_never_keywords():
    state = Discourse(registry())
    ids = [_obj(state, n).id for n in ["coffee table", "coffee table", "model", "on", "café", "3d printer", "!!"]]
    assert ids == ["coffee_table", "coffee_table_2", "model_1", "on_1", "cafe", "n_3d_printer", "object"]
    assert identifier("Coffee  Table") == "coffee_table"


def test_split_copies_the_groups_relations_and_cycles_are_seen():
    state = Discourse(registry())
    shelf, boxes = _obj(state, "shelf"), _obj(state, "box", 3)
    state.add_relation(boxes, "on", (shelf.id,), Span(start=0, end=1))
    third = state.instance("box", {}, 3)
    assert (boxes.count, third.count, third.id) == (2, 1, "box_3")
    assert [(r.dependent, r.name, r.supporters) for r in state.relations] == [
        ("box", "on", ("shelf",)),
        ("box_3", "on", ("shelf",)),
    ]
    assert state.would_cycle(shelf, (third.id,)) and not state.would_cycle(third, (shelf.id,))
    assert [o.id for o in state.objects] == ["shelf", "box", "box_3"]
