"""The scene language docs stay true: their examples check clean and the vocabulary matches the registry."""

import os
import re
from pathlib import Path

import pytest

from avdt_compiler.diagnostics import Sink, Source, render
from avdt_compiler.dsl import check, parse
from avdt_compiler.dsl import format as format_scene
from avdt_compiler.dsl.values import KEYWORDS

from scene_strategies import REGISTRY

DOCS = Path(__file__).resolve().parents[2] / "docs"
BLOCKS = [
    (doc.name, i, block)
    for doc in (DOCS / "scene-language.md", DOCS / "relations.md")
    for i, block in enumerate(re.findall(r"```scene\n(.*?)```", doc.read_text(encoding="utf-8"), re.S))
]


@pytest.mark.parametrize("doc,i,block", BLOCKS, ids=[f"{d}-{i}" for d, i, _ in BLOCKS])
def test_every_scene_example_in_the_docs_checks_clean(doc, i, block):
    source = Source(f"{doc}#{i}", block)
    sink = Sink(source)
    check(parse(source, sink, REGISTRY), sink, REGISTRY)
    assert not sink.items, "\n".join(render(d, source) for d in sink.items)


def test_the_first_example_is_canonical():
    _, _, block = BLOCKS[0]
    assert format_scene(parse(Source("x", block), Sink(), REGISTRY)) == block


def relations_table() -> str:
    """The vocabulary table of docs/relations.md, from the standard library in the registry."""
    rows = ["| relation | supporters | English phrases | meaning | at a wall |", "|---|---|---|---|---|"]
    for spec in sorted(REGISTRY, key=lambda s: STDLIB_ORDER.index(s.name) if s.name in STDLIB_ORDER else 99):
        if spec.module.startswith("stdlib_relations"):
            wall = spec.wall_reading if spec.arity == 1 else "–"
            rows.append(f"| `{spec.name}` | {spec.arity} | {', '.join(spec.phrases)} | {spec.doc} | {wall} |")
    return "\n".join(rows)


STDLIB_ORDER = [
    "on",
    "in",
    "under",
    "above",
    "left_of",
    "right_of",
    "in_front_of",
    "behind",
    "beside",
    "around",
    "between",
    "against",
    "facing",
]
TABLE_RE = re.compile(r"(<!-- generated from the registry[^\n]*-->\n)(.*?)(\n<!-- end of generated table -->)", re.S)


def test_relations_doc_lists_every_registered_relation_with_its_phrases():
    path = DOCS / "relations.md"
    text = path.read_text(encoding="utf-8")
    if os.environ.get("AVDTC_UPDATE_GOLDENS"):
        text = TABLE_RE.sub(lambda m: m.group(1) + relations_table() + m.group(3), text)
        path.write_text(text, encoding="utf-8")
    m = TABLE_RE.search(text)
    assert m, "docs/relations.md lost its generated-table markers"
    assert m.group(2) == relations_table(), (
        "the relation registry changed: regenerate the table with "
        "AVDTC_UPDATE_GOLDENS=1 pytest tests/dsl/test_scene_docs.py"
    )


def room_kinds_table() -> str:
    """The room kinds table of docs/scene-language.md, from the catalog's room kinds."""
    from avdt_compiler.catalog.rooms import ROOM_KINDS

    rows = ["| kind | width × depth × height | also read as |", "|---|---|---|"]
    for kind in ROOM_KINDS:
        size = " × ".join(f"{v:g}" for v in kind.dims)
        also = ", ".join(kind.synonyms) + (" (only with something in it)" if kind.building else "")
        rows.append(f"| `{kind.noun.replace(' ', '_')}` | {size} | {also} |")
    return "\n".join(rows)


ROOMS_RE = re.compile(r"(<!-- generated from the room kinds[^\n]*-->\n)(.*?)(<!-- end of generated table -->)", re.S)


def test_language_doc_lists_every_room_kind_with_its_size():
    path = DOCS / "scene-language.md"
    text = path.read_text(encoding="utf-8")
    if os.environ.get("AVDTC_UPDATE_GOLDENS"):
        text = ROOMS_RE.sub(lambda m: m.group(1) + room_kinds_table() + "\n" + m.group(3), text)
        path.write_text(text, encoding="utf-8")
    m = ROOMS_RE.search(text)
    assert m, "docs/scene-language.md lost its generated room-kinds markers"
    assert m.group(2) == room_kinds_table() + "\n", (
        "the room kinds changed: regenerate the table with AVDTC_UPDATE_GOLDENS=1 pytest tests/dsl/test_scene_docs.py"
    )


def test_language_doc_names_every_keyword():
    text = (DOCS / "scene-language.md").read_text()
    assert all(f"`{k}" in text or f" {k} " in text for k in KEYWORDS)
