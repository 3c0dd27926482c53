"""Scene language round trip: parse(format(ir)) == ir for generated IRs, idempotent fmt, the identity file."""

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings

from avdt_compiler.diagnostics import Sink, Source, render
from avdt_compiler.dsl import format as format_scene
from avdt_compiler.dsl import parse
from avdt_compiler.ir import Attributes, SceneIR, SceneObject

from scene_strategies import REGISTRY, scene_irs

HERE = Path(__file__).parent


def parse_clean(text: str, name: str = "t.scene") -> SceneIR:
    source = Source(name, text)
    sink = Sink(source)
    ir = parse(source, sink, REGISTRY)
    assert not sink.items, "\n".join(render(d, source) for d in sink.items)
    return ir


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scene_irs())
def test_parse_of_format_is_the_ir_and_format_is_idempotent(ir):
    text = format_scene(ir)
    back = parse_clean(text)
    assert back == ir, text
    assert format_scene(back) == text


def identity_cases() -> list[tuple[int, str]]:
    """The identity file holds canonical scenes separated by lines of `# ----`."""
    text = (HERE / "identity.scene").read_text(encoding="utf-8")
    cases, start = [], 1
    for chunk in text.split("# ----\n"):
        cases.append((start, chunk))
        start += chunk.count("\n") + 1
    return cases


@pytest.mark.parametrize("line,case", identity_cases(), ids=lambda v: str(v) if isinstance(v, int) else "")
def test_identity_file_prints_back_unchanged(line, case):
    assert format_scene(parse_clean(case, f"identity.scene:{line}")) == case


def test_implicit_nouns_and_written_nouns():
    ir = parse_clean('coffee_table\nloudspeaker_2\nlamp_1 : desk_lamp\nbox : "3d printer"\nsofa : couch\n')
    assert [o.noun for o in ir.objects] == ["coffee table", "loudspeaker", "desk lamp", "3d printer", "couch"]
    assert format_scene(ir) == 'coffee_table\nloudspeaker_2\nlamp_1 : desk_lamp\nbox : "3d printer"\nsofa : couch\n'


def test_units_are_converted_to_metres_and_degrees():
    ir = parse_clean("desk dims 1.2m 60cm 750mm at -1 .5 0 yaw 30°\n")
    desk = ir.objects[0]
    assert desk.attributes.dimensions == (1.2, 0.6, 0.75)
    assert desk.at == (-1.0, 0.5, 0.0) and desk.yaw == 30.0
    assert format_scene(ir) == "desk  dims 1.2m 0.6m 0.75m  at -1m 0.5m 0  yaw 30deg\n"


def test_relation_words_split_by_the_registry():
    ir = parse_clean(
        "desk\nlaptop\nbed\nwardrobe\nlamp on desk behind laptop\nmirror between bed wardrobe\n"
        "vase on desk, beside lamp\n"
    )
    got = [(r.dependent, r.relation, r.supporters) for r in ir.relations]
    assert got == [
        ("lamp", "on", ["desk"]),
        ("lamp", "behind", ["laptop"]),
        ("mirror", "between", ["bed", "wardrobe"]),
        ("vase", "on", ["desk"]),
        ("vase", "beside", ["lamp"]),
    ]


def test_spans_point_at_the_declaration_id_and_call():
    text = "# c\nbowl : dish x2  color red  on table  # note\ntable\n"
    ir = parse_clean(text)
    bowl = ir.objects[0]
    cut = lambda span: text[span.start : span.end]  # noqa: E731
    assert cut(bowl.source) == "bowl : dish x2  color red  on table"
    assert (cut(bowl.id_span), cut(bowl.noun_span), cut(bowl.count_span)) == ("bowl", "dish", "x2")
    assert cut(ir.relations[0].source) == "on table"
    assert bowl.comment == "note" and bowl.comments_before == ["c"]


def test_comments_blank_lines_header_and_footer_survive_fmt():
    text = (
        "# header\nscene seed 3  # about the seed\n\n# first\ntable\n\n\n# group two\nbowl   on table  #tail\n"
        "# the end\n"
    )
    out = format_scene(parse_clean(text))
    assert out == (
        "# header\n# about the seed\nscene seed 3\n\n# first\ntable\n\n# group two\nbowl  on table  # tail\n# the end\n"
    )
    assert format_scene(parse_clean(out)) == out


def test_header_without_a_scene_line_is_the_block_above_a_blank_line():
    ir = parse_clean("# file header\n\n# about the table\ntable\n")
    assert ir.header == ["file header"] and ir.objects[0].comments_before == ["about the table"]
    ir = parse_clean("# about the table\ntable\n")
    assert ir.header == [] and ir.objects[0].comments_before == ["about the table"]


def test_heads_are_padded_per_block_and_capped():
    red = Attributes(color="red")
    ir = SceneIR(
        objects=[
            SceneObject(id="a", noun="a", attributes=red),
            SceneObject(id="carpet_long", noun="rug"),
            SceneObject(id="b" * 30, noun="b" * 30, attributes=red),
            SceneObject(id="c", noun="c", attributes=Attributes(size="big"), blank_before=True),
            SceneObject(id="dd", noun="dd", attributes=red),
        ]
    )
    assert format_scene(ir).splitlines() == [
        "a".ljust(24) + "  color red",
        "carpet_long : rug",
        "b" * 30 + "  color red",
        "",
        "c   size big",
        "dd  color red",
    ]


def test_numbers_print_without_float_noise():
    ir = SceneIR(
        objects=[
            SceneObject(
                id="a",
                noun="a",
                at=(0.1 + 0.2, 1e-7, -0.0),
                yaw=1e300,
                attributes=Attributes(dimensions=(1.0, 2.5, 1e16)),
            )
        ]
    )
    line = format_scene(ir)
    assert line == "a  dims 1m 2.5m 1e+16m  at 0.30000000000000004m 1e-07m 0  yaw 1e+300deg\n"
    assert parse_clean(line) == ir


def test_a_comment_with_a_line_break_stays_one_comment():
    ir = SceneIR(
        objects=[
            SceneObject(
                id="table", noun="table", comment="A table is\nstanding here.\r\n", comments_before=["two\nlines  "]
            )
        ]
    )
    assert format_scene(ir) == "# two lines\ntable  # A table is standing here.\n"


@pytest.mark.parametrize(
    "ir",
    [
        SceneIR(footer=[""]),
        SceneIR(header=["a"]),
        SceneIR(header=["a"], footer=["b"]),
        SceneIR(footer=["b"]),
        SceneIR(),
    ],
)
def test_scenes_without_objects_round_trip(ir):
    assert parse_clean(format_scene(ir)) == ir


def test_grammar_keywords_are_the_reserved_words_relations_may_not_take():
    from avdt_compiler.dsl.syntax import keywords
    from avdt_compiler.relations import RESERVED

    assert keywords() == set(RESERVED)
