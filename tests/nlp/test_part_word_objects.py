"""English front end: a noun that is also a room part id ("the wall of a house") is an object with an id of its own."""

from avdt_compiler.ir import ROOM_PARTS

from nlp_helpers import compile_text


def test_a_wall_that_belongs_to_a_house_gets_an_id_that_is_not_a_part_id():
    ir, sink = compile_text("Grey wall of a cottage on the right with a green bush in front.")
    assert not sink.has_errors()
    assert not any(o.id in ROOM_PARTS for o in ir.objects)
