"""The relation contract (docs/relations.md, docs/architecture.md §5): the core decides by RelationSpec
fields, never by a relation's name, and the placement context offers what its protocol promises."""

from __future__ import annotations

import re
import tokenize
from pathlib import Path

import pytest

from avdt_compiler.layout.context import PlaceContext
from avdt_compiler.relations import ANY_SIDE, CALL_KEYWORDS, PlacementContext, RelationSpec, load_registry

PACKAGE = Path(__file__).resolve().parents[1] / "avdt_compiler"
# Every relation the standard library registers, the scene regions and §14's relations included;
# not `at`, which is also the scene language's pin keyword, the IR's `at` field and an English
# word: its literal is one of those (a test of the relation's name is caught below instead).
_SCANNED = sorted(map(re.escape, set(load_registry().names()) - CALL_KEYWORDS), key=len, reverse=True)
NAMES = re.compile("[\"'](" + "|".join(_SCANNED) + ")[\"']")
NAME_TESTS = re.compile(r"""relation\w*\s*(?:[!=]=|\bin\b)\s*[({\[]?\s*["'](""" + "|".join(CALL_KEYWORDS) + """)["']""")


def quoted_relation_names(path: Path, root: Path = PACKAGE) -> list[str]:
    """The lines of `path` with a string literal that is exactly a relation's name (comments and
    docstrings mention relations freely; a literal like "behind" in code is a test of a name)."""
    hits = []
    with path.open("rb") as f:
        for tok in tokenize.tokenize(f.readline):
            if tok.type == tokenize.STRING and NAMES.fullmatch(tok.string):
                hits.append(f"{path.relative_to(root)}:{tok.start[0]}: {tok.line.strip()}")
    return hits


def test_the_core_quotes_almost_no_relation_name():
    hits = [h for p in sorted(PACKAGE.rglob("*.py")) for h in quoted_relation_names(p)]
    # English words that are also relation names ("off", "outside", "opposite": the preposition
    # lists of nlp/lexicon.py, --lang-check's value "off", the room's "facing wall"), each commented
    assert len(hits) <= 9, "\n".join(hits)
    # each one that is left says why it is no test of a relation's name
    assert all("#" in h for h in hits), "\n".join(h for h in hits if "#" not in h)


def test_the_core_tests_no_relation_by_a_keyword_name():
    """`at` is both a keyword and a relation: the core never compares a relation with it."""
    hits = [
        f"{p.relative_to(PACKAGE)}:{n}: {line.strip()}"
        for p in sorted(PACKAGE.rglob("*.py"))
        for n, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1)
        if NAME_TESTS.search(line)
    ]
    assert not hits, "\n".join(hits)
    assert NAME_TESTS.search('if edge.relation == "at":') and NAME_TESTS.search("if r.relation in ('at', 'on'):")


def test_the_contract_scan_finds_a_quoted_name(tmp_path):
    """The scan itself can fail: a module that branches on a relation's name is caught."""
    module = tmp_path / "fake.py"
    module.write_text('"""Mentions "behind" in a docstring."""\nif rel == "behind":  # a test of a name\n    pass\n')
    assert quoted_relation_names(module, tmp_path) == ['fake.py:2: if rel == "behind":  # a test of a name']


def test_the_placement_context_implements_its_protocol():
    members = {n for n in vars(PlacementContext) if not n.startswith("_")} | set(PlacementContext.__annotations__)
    missing = sorted(n for n in members if not hasattr(PlaceContext, n) and n not in ("settings", "memo"))
    assert not missing


def test_the_standard_relations_describe_themselves():
    reg = load_registry()
    sides = {s.name: s.side for s in reg if s.side is not None}
    assert sides == {
        "left_of": (0, -1),
        "right_of": (0, 1),
        "in_front_of": (1, -1),
        "behind": (1, 1),
        "beside": ANY_SIDE,
    }
    assert all(reg.get(reg.get(n).inverse).inverse == n for n in ("left_of", "right_of", "in_front_of", "behind"))
    assert {s.name: s.support for s in reg if s.support} == {
        "on": "top",
        "in": "inside",
        "under": "below",
        "above": "hanging",
    }
    assert [s.name for s in reg if s.groups] == ["around"]
    assert {s.name for s in reg if s.own_frame} == {"in_front_of", "behind"}
    assert {s.name for s in reg if s.orients} == {
        "against",
        "at",
        "facing",
        "facing_away",
        "opposite",
        "parallel_to",
        "perpendicular_to",
    }
    assert {s.name for s in reg if s.arity == 0} == {
        "on_left",
        "on_right",
        "in_background",
        "in_foreground",
        "in_centre",
    }
    assert reg.supporting("inside").name == "in" and reg.at_side((0, -1)).name == "left_of"
    assert {s.name: s.wall_reading for s in reg if s.wall_reading != "near"} == {
        "on": "mount",
        "in": "mount",
        "against": "back",
        "facing": "face",
        "opposite": "across",
        "under": "below",
        "parallel_to": "along",
        "perpendicular_to": "end",
    }


@pytest.mark.parametrize(
    "fields, message",
    [
        ({"side": (2, 1)}, "side must be"),
        ({"side": (0, 1), "support": "top"}, "a side relation"),
        ({"support": "floating"}, "support must be one of"),
        ({"region": (0, None)}, "region must be"),  # a region on a relation with a supporter
        ({"arity": -1}, "arity"),
        ({"wall_reading": "lean"}, "wall_reading must be"),
    ],
)
def test_bad_fields_are_refused(fields, message):
    with pytest.raises(ValueError, match=message):
        RelationSpec(name="odd", phrases=(), **fields)


def test_an_old_plugin_that_said_support_false_still_loads():
    assert RelationSpec(name="facing_it", phrases=(), support=False).support is None
