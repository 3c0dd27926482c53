"""Scene language fuzz: mutated `.scene` texts never make parse + check raise; only diagnostics come out.

Seeds are the examples, the identity file and the diagnostics cases; mutations insert, delete and
replace characters and bytes, add junk and unbalanced quotes. A mutant that checks clean must also
round-trip through the printer.
"""

from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from avdt_compiler.diagnostics import CompileError, Sink, Source, render
from avdt_compiler.dsl import check, parse
from avdt_compiler.dsl import format as format_scene

from scene_strategies import REGISTRY

ROOT = Path(__file__).resolve().parents[2]
SEEDS = [
    p.read_text(encoding="utf-8")
    for p in sorted(
        [*ROOT.glob("examples/*.scene"), ROOT / "tests/dsl/identity.scene", *ROOT.glob("tests/dsl/diagnostics/*.scene")]
    )
]
JUNK = [
    '"',
    "'",
    "#",
    ":",
    ",",
    "x",
    "x0",
    "\\",
    "\n",
    "\t",
    "\r",
    "\x00",
    "\x1b",
    "\u00a0",
    "\u2028",
    "\ufeff",
    "é",
    "°",
    "1e999",
    "-",
    ".",
    "_",
    "scene ",
    " on ",
    " between ",
    " color ",
    " dims 1 2",
    " at",
    "\ufffd",
]


# Built once: hypothesis validates every new strategy object, which would dominate the run.
_ops = st.sampled_from(["insert", "delete", "replace", "bytes", "quote", "line"])
_insert = st.one_of(st.sampled_from(JUNK), st.text(max_size=4))
_lengths = st.integers(1, 8)
_chars = st.characters()
_bytes = st.binary(min_size=1, max_size=6)


@st.composite
def mutants(draw) -> str:
    text = draw(st.sampled_from(SEEDS))
    for _ in range(draw(st.integers(1, 6))):
        pos = draw(st.integers(0, len(text)))
        op = draw(_ops)
        if op == "insert":
            text = text[:pos] + draw(_insert) + text[pos:]
        elif op == "delete":
            text = text[:pos] + text[pos + draw(_lengths) :]
        elif op == "replace":
            text = text[:pos] + draw(_chars) + text[pos + 1 :]
        elif op == "bytes":  # raw bytes, decoded as the CLI would after replacing what is not UTF-8
            text = text[:pos] + draw(_bytes).decode("utf-8", "replace") + text[pos:]
        elif op == "quote":
            text = text[:pos] + '"' + text[pos:]
        else:  # duplicate or drop a whole line
            lines = text.split("\n")
            i = pos % len(lines)
            lines[i : i + 1] = [] if draw(st.booleans()) else [lines[i], lines[i]]
            text = "\n".join(lines)
    return text


@settings(max_examples=2000, deadline=None, suppress_health_check=list(HealthCheck))
@given(mutants())
def test_mutated_scenes_give_only_diagnostics(text):
    source = Source("fuzz.scene", text)
    sink = Sink(source)
    try:
        ir = parse(source, sink, REGISTRY)
        check(ir, sink, REGISTRY)
    except CompileError:  # the one exception a stage may raise, its diagnostics already in the sink
        assert sink.has_errors()
        return
    for d in sink.items:
        assert d.span is None or 0 <= d.span.start <= d.span.end <= len(text) + 1
        assert render(d, source)
    if not sink.has_errors():  # what reads clean prints canonically and reads back the same
        out = format_scene(ir)
        again = Sink(Source("fmt.scene", out))
        assert parse(again.source, again, REGISTRY) == ir and not again.items
