"""English front end: the shared paper and phenomenon cases, our own held-out-style cases, and goldens.

Each case is compiled with `extract` and compared as the shared scorer does: noun counts and
noun-level relation triples. The paper cases also have JSON goldens of the whole IR (spans
included) and of the warnings; set AVDTC_UPDATE_GOLDENS=1 to rewrite them after a reviewed change.
"""

from __future__ import annotations

import json
import os

import pytest

from nlp_helpers import HERE, SHARED_CASES, compile_text, counts, counts_match, gold, load_cases, triples

GOLDEN = HERE / "golden"


def _cases(path):
    return load_cases(path) if path.exists() else []


PAPER = _cases(SHARED_CASES / "paper.jsonl")
PHENOMENA = _cases(SHARED_CASES / "phenomena.jsonl")
EXTRA = _cases(HERE / "extra_cases.jsonl")


def _check(case):
    ir, _ = compile_text(case["text"] + "\n", name=f"{case['id']}.txt")
    want_objects, want_relations = gold(case)
    got = counts(ir)
    assert counts_match(want_objects, got), f"objects: want {want_objects}, got {got}"
    assert triples(ir) == want_relations
    for noun, attrs in (case.get("attrs") or {}).items():
        objs = [o for o in ir.objects if o.noun == noun]
        for key, value in attrs.items():
            assert any(getattr(o.attributes, key) == value for o in objs), (noun, key, value)


@pytest.mark.skipif(not PAPER, reason="shared cases not found")
@pytest.mark.parametrize("case", PAPER, ids=lambda c: c["id"])
def test_paper_case(case):
    _check(case)


@pytest.mark.skipif(not PHENOMENA, reason="shared cases not found")
@pytest.mark.parametrize("case", PHENOMENA, ids=lambda c: c["id"])
def test_phenomenon_case(case):
    _check(case)


@pytest.mark.parametrize("case", EXTRA, ids=lambda c: c["id"])
def test_extra_case(case):
    _check(case)


def test_extra_cases_cover_every_phenomenon_tag():
    tags = {t for c in PHENOMENA for t in c.get("tags", [])}
    ours = {t for c in EXTRA for t in c.get("tags", [])}
    assert tags <= ours, sorted(tags - ours)


def _golden_doc(case) -> dict:
    ir, sink = compile_text(case["text"] + "\n", name=f"{case['id']}.txt")
    doc = ir.to_json_dict()
    doc["header"] = ir.header
    doc["warnings"] = [
        {"code": d.code, "message": d.message, "span": None if d.span is None else [d.span.start, d.span.end]}
        for d in sink.items
    ]
    return doc


@pytest.mark.skipif(not PAPER, reason="shared cases not found")
@pytest.mark.parametrize("case", PAPER, ids=lambda c: c["id"])
def test_paper_golden(case):
    path = GOLDEN / f"{case['id']}.json"
    doc = _golden_doc(case)
    if os.environ.get("AVDTC_UPDATE_GOLDENS"):
        GOLDEN.mkdir(exist_ok=True)
        path.write_text(json.dumps(doc, indent=1, ensure_ascii=False) + "\n")
    assert doc == json.loads(path.read_text())


def test_fig13_both_word_orders_give_the_same_ir():
    a, _ = compile_text("The vase is on the table.")
    b, _ = compile_text("On the table is a vase.")
    for o in a.objects + b.objects:
        o.comment = None  # the sentences differ, nothing else may
    assert a == b
