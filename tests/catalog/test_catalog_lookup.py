"""Catalog: noun resolution — the shared cases' nouns, synonyms, plurals, compound heads, light imports."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from avdt_compiler.catalog import kinds_command, lookup, names
from avdt_compiler.catalog.index import DUPLICATES, SPECS, SYNONYMS

SHARED_CASES = Path(__file__).resolve().parents[2].parent / "shared" / "cases"
# The nouns of the shared cases at the time of writing, so the test stands without shared/ too.
CASE_NOUNS = """table carpet sofa couch shelving tv loudspeaker subwoofer statue bowl apple cottage tree bench man
fence oldtimer lantern plate vase knife rack chair spoon flower glass counter rug box bed wardrobe mirror pen
notebook desk fireplace crate truck tarp shelf cat cushion dog window heater stone guitar amplifier basket loaf
monitor girl door lamp laptop sink sponge printer scanner phone clock egg carton stool cup""".split() + [
    "dining table", "desk lamp", "fire pit", "wall shelf", "side table"]


def _shared_nouns() -> set[str]:
    nouns: set[str] = set()
    for path in sorted(SHARED_CASES.glob("*.jsonl")):
        for line in path.read_text(encoding="utf-8").splitlines():
            if not line.strip():
                continue
            case = json.loads(line)
            nouns.update(case.get("objects") or {})
            for rel in case.get("relations", []):
                for n in (rel[0], rel[2]):
                    nouns.update(n if isinstance(n, list) else [n])
    return nouns


@pytest.mark.parametrize("noun", CASE_NOUNS)
def test_every_case_noun_resolves_to_a_kind(noun):
    kind, how = lookup(noun)
    assert kind is not None and how in ("exact", "synonym", "head"), (noun, how)


def test_nouns_of_the_shared_cases_resolve():
    nouns = _shared_nouns()
    if not nouns:
        pytest.skip("shared cases not found")
    unresolved = sorted(n for n in nouns if lookup(n)[0] is None)
    assert not unresolved


def test_catalog_is_big_and_unambiguous():
    assert len(SPECS) >= 120
    assert not DUPLICATES
    assert set(SPECS) <= set(names()) and set(SYNONYMS) <= set(names())
    for spec in SPECS.values():
        k = spec.kind
        assert all(v > 0 for v in k.dims) and k.size_source, k.name
        assert spec.mass > 0


@pytest.mark.parametrize("noun, kind, how", [
    ("couch", "sofa", "synonym"), ("TV", "television", "synonym"), ("loudspeaker", "speaker", "synonym"),
    ("sofa", "sofa", "exact"), ("dining table", "dining table", "exact"), ("garden table", "table", "head"),
    ("fire pit", "fire pit", "exact"), ("firepit", "fire pit", "synonym"), ("oldtimer", "oldtimer", "exact"),
    ("vintage car", "oldtimer", "synonym"), ("apples", "apple", "exact"), ("loaves", "loaf", "exact"),
    ("children", "child", "exact"), ("shelves", "shelf", "exact"), ("big oak tree", "tree", "head"),
    ("Desk-Lamp", "desk lamp", "exact"), ("kitchen sink", "sink", "synonym"), ("tv stand", "tv stand", "exact"),
    ("book shelf", "bookcase", "synonym"), ("red brick wall", "wall", "head"),
])
def test_lookup_how(noun, kind, how):
    assert lookup(noun) == (kind, how)


def test_unknown_noun_is_a_placeholder():
    assert lookup("zorb") == (None, "placeholder")
    assert lookup("") == (None, "placeholder")


def test_lookup_imports_nothing_heavy():
    code = ("import sys, avdt_compiler.catalog as c; c.lookup('couch'); c.names(); "
            "c.kinds_command(['tv'], ()); heavy = [m for m in ('trimesh', 'numpy', 'scipy') if m in sys.modules]; "
            "print(heavy); sys.exit(1 if heavy else 0)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr


def test_kinds_command_prints_one_line_per_noun(capsys):
    assert kinds_command(["couch", "zorb", "dining table"], ()) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "couch -> sofa (synonym)"
    assert out[1].startswith("zorb -> placeholder box (placeholder")
    assert out[2] == "dining table -> dining table (exact)"


def test_kinds_command_lists_the_catalog(capsys):
    assert kinds_command([], ("assets/",)) == 0
    captured = capsys.readouterr()
    rows = captured.out.splitlines()
    assert len(rows) == len(SPECS) + 2
    sofa = next(r for r in rows if r.startswith("sofa "))
    assert "2.100 x  0.900 x  0.850 m" in sofa and "surface@0.52" in sofa and "couch" in sofa
    assert "not supported yet" in captured.err
