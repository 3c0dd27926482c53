"""Issue 6: WordNet decides which nouns are physical in the front end; `avdtc kinds` maps unknown nouns."""

import subprocess
import sys

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.nlp import extract
from avdt_compiler.relations import load_registry


def nouns(text):
    sink = Sink(Source("t.txt", text))
    ir = extract(sink.source, sink, load_registry())
    return sorted(o.noun for o in ir.objects), sink


def test_abstract_nouns_are_dropped_with_warnings():
    got, sink = nouns("With joy and hope, a boy with an idea stands beside a tree.")
    assert got == ["boy", "tree"]
    dropped = " ".join(d.message for d in sink.warnings)
    assert all(w in dropped for w in ("joy", "hope"))


def test_a_noun_the_catalog_models_is_an_object_even_if_wordnet_reads_it_as_a_place():
    got, _ = nouns("Eight stones lie around the fire pit. A sign stands beside the bench.")
    assert "fire pit" in got and "sign" in got


def test_kinds_command_maps_nouns_through_hypernyms():
    p = subprocess.run(
        [sys.executable, "-m", "avdt_compiler", "kinds", "beagles", "skyscraper", "hope", "coffee table"],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert lines[0] == "beagles -> dog (hypernym)"
    assert lines[1] == "skyscraper -> house (hypernym)"
    assert lines[2] == "hope -> - (not physical)"
    assert len(lines) == 4
