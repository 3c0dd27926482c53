"""The room in the scene language: the `room` line, part ids as supporters, the room they imply, fmt, JSON."""

import json

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.dsl import check, parse
from avdt_compiler.dsl import format as format_scene
from avdt_compiler.ir import ROOM_PARTS, Relation, Room, SceneIR, SceneObject

from scene_strategies import REGISTRY


def compile_scene(text: str) -> tuple[SceneIR, Sink]:
    source = Source("r.scene", text)
    sink = Sink(source)
    ir = parse(source, sink, REGISTRY)
    check(ir, sink, REGISTRY)
    return ir, sink


def test_the_room_line_reads_kind_and_size_with_units():
    ir, sink = compile_scene('room "living room" 550cm 4.5m 2600mm\nsofa  against wall_back\n')
    assert not sink.items
    assert ir.room == Room(noun="living room", dims=(5.5, 4.5, 2.6))
    assert ir.to_json_dict()["room"] == {
        "noun": "living room",
        "dims": [5.5, 4.5, 2.6],
        "source": {"start": 0, "end": 36},
    }


def test_a_room_without_kind_or_size():
    assert compile_scene("room\n")[0].room == Room(noun="room", dims=None)
    assert compile_scene("room 5m 4m 3m\n")[0].room == Room(noun="room", dims=(5.0, 4.0, 3.0))


def test_part_ids_need_no_declaration_and_imply_a_room():
    ir, sink = compile_scene("bed  against wall_back\nlamp  on ceiling\nplant  in corner\n")
    assert not sink.items
    assert ir.room == Room()  # no kind, typical size
    assert [r.supporters for r in ir.relations] == [["wall_back"], ["ceiling"], ["corner"]]
    # fmt writes no room line for it: the part ids imply it again
    assert format_scene(ir).splitlines()[0].startswith("bed")


def test_a_scene_without_room_or_part_ids_has_no_room():
    ir, _ = compile_scene("table\nlamp on table\n")
    assert ir.room is None and ir.to_json_dict()["room"] is None


def test_every_part_id_is_usable_as_a_supporter():
    text = "".join(f"thing_{n}  beside {part}\n" for n, part in enumerate(sorted(ROOM_PARTS)))
    _, sink = compile_scene(text)
    assert not sink.items


def test_fmt_moves_the_room_line_to_the_top_and_keeps_its_comments():
    text = "scene seed 3\nbed  against wall_back\n# the room\nroom bedroom  # mine\n"
    ir, sink = compile_scene(text)
    assert not sink.items
    out = format_scene(ir)
    assert out.splitlines()[:4] == ["scene seed 3", "# the room", "room bedroom  # mine", ""]
    assert format_scene(compile_scene(out)[0]) == out


def test_the_implied_room_from_english_prints_no_line_but_a_kind_does():
    objects = [SceneObject(id="bed", noun="bed")]
    relations = [Relation(dependent="bed", relation="against", supporters=["wall"])]
    assert "room" not in format_scene(SceneIR(objects=objects, relations=relations))
    ir = SceneIR(room=Room(noun="bedroom"), objects=objects, relations=relations)
    assert format_scene(ir).startswith("room bedroom\n\nbed")


def test_room_errors():
    _, sink = compile_scene("room bedroom 0 3m 2m\nroom kitchen\nwall\nbed against wall_bakc\n")
    codes = [(d.code, d.message) for d in sink.errors]
    assert codes[0][0] == "bad-value" and "greater than 0" in codes[0][1]
    assert codes[1][0] == "room-line"
    assert codes[2][0] == "reserved-id" and "part of the room" in codes[2][1] and "wall_1 : wall" in codes[2][1]
    assert codes[3] == ("undefined-id", "undefined id 'wall_bakc'; did you mean 'wall_back'?")


def test_a_room_from_elsewhere_with_bad_dims_is_an_error():
    source = Source("x.json", "")
    sink = Sink(source)
    check(SceneIR(room=Room(noun="kitchen", dims=(4.0, -1.0, 2.5))), sink, REGISTRY)
    assert [d.code for d in sink.errors] == ["bad-value"]


def test_json_of_an_implied_room_names_its_source():
    ir, _ = compile_scene("lamp\nbed  against wall\n")
    doc = json.loads(json.dumps(ir.to_json_dict()))
    assert doc["room"]["noun"] == "room" and doc["room"]["dims"] is None
    assert doc["room"]["source"] == {"start": 10, "end": 22}  # `against wall`
