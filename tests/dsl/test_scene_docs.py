"""The scene language docs stay true: their examples check clean and the vocabulary matches the registry."""

import re
from pathlib import Path

import pytest

from avdt_compiler.diagnostics import Sink, Source, render
from avdt_compiler.dsl import check, format as format_scene, parse
from avdt_compiler.dsl.values import KEYWORDS
from scene_strategies import REGISTRY

DOCS = Path(__file__).resolve().parents[2] / "docs"
BLOCKS = [(doc.name, i, block) for doc in (DOCS / "scene-language.md", DOCS / "relations.md")
          for i, block in enumerate(re.findall(r"```scene\n(.*?)```", doc.read_text(encoding="utf-8"), re.S))]


@pytest.mark.parametrize("doc,i,block", BLOCKS, ids=[f"{d}-{i}" for d, i, _ in BLOCKS])
def test_every_scene_example_in_the_docs_checks_clean(doc, i, block):
    source = Source(f"{doc}#{i}", block)
    sink = Sink(source)
    check(parse(source, sink, REGISTRY), sink, REGISTRY)
    assert not sink.items, "\n".join(render(d, source) for d in sink.items)


def test_the_first_example_is_canonical():
    _, _, block = BLOCKS[0]
    assert format_scene(parse(Source("x", block), Sink(), REGISTRY)) == block


def test_relations_doc_lists_every_registered_relation_with_its_phrases():
    rows = {m.group(1): m.group(0) for m in re.finditer(r"^\| `(\w+)` \|.*$", (DOCS / "relations.md").read_text(), re.M)}
    for spec in REGISTRY:
        if not spec.module.startswith("stdlib_relations"):
            continue
        assert spec.name in rows, f"docs/relations.md has no table row for '{spec.name}'"
        cells = [c.strip() for c in rows[spec.name].split("|")]
        assert cells[2] == str(spec.arity), f"docs/relations.md: wrong arity for '{spec.name}'"
        listed = {p.strip() for p in cells[3].split(",")}
        assert listed == set(spec.phrases), f"docs/relations.md: phrases of '{spec.name}' differ from the registry"


def test_language_doc_names_every_keyword():
    text = (DOCS / "scene-language.md").read_text()
    assert all(f"`{k}" in text or f" {k} " in text for k in KEYWORDS)
