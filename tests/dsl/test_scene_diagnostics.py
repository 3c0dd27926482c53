"""Scene language diagnostics goldens: each `diagnostics/NAME.scene` renders exactly `NAME.expected`.

Regenerate after an intended change with `AVDTC_UPDATE_GOLDENS=1 pytest tests/dsl` and review the diff.
"""

import os
from pathlib import Path

import pytest

from avdt_compiler.diagnostics import Sink, Source, render
from avdt_compiler.dsl import check, parse
from avdt_compiler.ir import Relation, SceneIR, SceneObject, Span

from scene_strategies import REGISTRY

CASES = sorted((Path(__file__).parent / "diagnostics").glob("*.scene"))


def diagnose(name: str, text: str) -> tuple[str, Sink]:
    source = Source(name, text)
    sink = Sink(source)
    ir = parse(source, sink, REGISTRY)
    check(ir, sink, REGISTRY)
    return "".join(render(d, source) + "\n" for d in sink.in_order()), sink


@pytest.mark.parametrize("case", CASES, ids=lambda p: p.stem)
def test_diagnostics_golden(case):
    got, sink = diagnose(case.name, case.read_bytes().decode("utf-8"))
    expected = case.with_suffix(".expected")
    if os.environ.get("AVDTC_UPDATE_GOLDENS"):
        expected.write_text(got, encoding="utf-8")
    assert sink.has_errors(), "every diagnostics case holds at least one error"
    assert got == expected.read_text(encoding="utf-8")


def test_every_error_of_a_file_is_reported_in_one_run():
    text = "a on b\nb on c\nc on d\nd\ne bheind a\nf x0\n"
    _, sink = diagnose("t.scene", text)
    assert [d.code for d in sink.errors] == ["unknown-relation", "count"]
    lines = [sink.source.line_col(d.span.start)[0] for d in sink.errors]
    assert lines == [5, 6]


def test_a_bad_line_does_not_hide_the_next_or_undeclare_its_id():
    _, sink = diagnose("t.scene", "table color\nbowl on table dims 1\nlamp on table\n")
    assert [(d.code, sink.source.line_col(d.span.start)[0]) for d in sink.items] == [("syntax", 1), ("syntax", 2)]


def test_checker_runs_on_an_ir_from_english_with_spans_into_the_text():
    text = "A bowl is on the tabel. The bowl is in the bowl."
    ir = SceneIR(
        objects=[SceneObject(id="bowl", noun="bowl", source=Span(start=2, end=6))],
        relations=[
            Relation(dependent="bowl", relation="on", supporters=["tabel"], source=Span(start=0, end=22)),
            Relation(dependent="bowl", relation="in", supporters=["bowl"], source=Span(start=24, end=47)),
        ],
    )
    source = Source("room.txt", text)
    sink = Sink(source)
    check(ir, sink, REGISTRY)
    assert [(d.code, d.span) for d in sink.errors] == [
        ("undefined-id", Span(start=0, end=22)),
        ("self-relation", Span(start=24, end=47)),
    ]


def test_english_ids_that_cannot_be_printed_are_errors():
    ir = SceneIR(
        objects=[
            SceneObject(id="coffee table", noun="coffee table"),
            SceneObject(id="under", noun="under"),
            SceneObject(id="size", noun="size"),
        ]
    )
    sink = Sink(None)
    check(ir, sink, REGISTRY)
    assert [d.code for d in sink.errors] == ["invalid-id", "reserved-id", "reserved-id"]
