"""Helpers of the English front-end tests: compile a text, parse one sentence, score cases."""

from __future__ import annotations

import functools
import json
import re
from pathlib import Path

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.nlp import extract
from avdt_compiler.nlp.phrases import PhraseMatcher, mark_relations
from avdt_compiler.nlp.spacy_model import load_pipeline, parse
from avdt_compiler.relations import load_registry

HERE = Path(__file__).parent
SHARED_CASES = HERE.parents[2] / "shared" / "cases"


@functools.lru_cache(maxsize=1)
def registry():
    return load_registry()


def compile_text(text: str, name: str = "t.txt"):
    """(SceneIR, Sink) for an English text."""
    source = Source(name, text)
    sink = Sink(source)
    return extract(source, sink, registry()), sink


def check_scene_golden(name: str) -> Sink:
    """Compile `golden/NAME.txt` and compare its canonical scene with `golden/NAME.scene` (rewritten
    instead with AVDTC_UPDATE_GOLDENS=1, after a reviewed change); the diagnostics, for more checks."""
    import os

    from avdt_compiler.dsl import format as format_scene

    golden = HERE / "golden"
    ir, sink = compile_text((golden / f"{name}.txt").read_text(encoding="utf-8"), name=f"{name}.txt")
    got = format_scene(ir)
    path = golden / f"{name}.scene"
    if os.environ.get("AVDTC_UPDATE_GOLDENS"):
        path.write_text(got, encoding="utf-8")
    assert got == path.read_text(encoding="utf-8")
    return sink


def sentence_of(text: str):
    """The first sentence of `text`, parsed, with its relation phrases marked; and the marks."""
    sentence = next(parse(text, load_pipeline()))
    marks = mark_relations(sentence.words, PhraseMatcher(registry()))
    return sentence, marks


def codes(sink: Sink) -> list[str]:
    return [d.code for d in sink.items]


def counts(ir) -> dict[str, int]:
    """noun → total instances, as the shared scorer counts them."""
    out: dict[str, int] = {}
    for o in ir.objects:
        out[o.noun] = out.get(o.noun, 0) + o.count
    return out


def triples(ir) -> set[tuple[str, str, tuple[str, ...]]]:
    """Noun-level relation triples (dependent noun, relation, sorted supporter nouns); a room part
    (`wall_back`) stands for itself, as in the shared scorer."""
    noun = {o.id: o.noun for o in ir.objects}
    return {(noun[r.dependent], r.relation, tuple(sorted(noun.get(s, s) for s in r.supporters))) for r in ir.relations}


def load_cases(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


_ALIASES = {"left": "left_of", "right": "right_of", "front": "in_front_of", "below": "under", "next to": "beside"}


def gold(case: dict):
    """(noun → count or [lo, hi], triples) of a case, normalised like the shared scorer."""

    def norm(s: str) -> str:
        return re.sub(r"\s+", " ", s.lower().replace("_", " ").replace("-", " ")).strip()

    objs = {norm(k): v for k, v in case["objects"].items()}
    rels = set()
    for dep, rel, sup in case["relations"]:
        sups = tuple(sorted(norm(s) for s in (sup if isinstance(sup, list) else [sup])))
        rels.add((norm(dep), _ALIASES.get(rel, rel), sups))
    return objs, rels


def counts_match(expected: dict, got: dict) -> bool:
    if set(expected) != set(got):
        return False
    for noun, want in expected.items():
        have = got[noun]
        if isinstance(want, list) and not want[0] <= have <= want[1]:
            return False
        if not isinstance(want, list) and have != want:
            return False
    return True
