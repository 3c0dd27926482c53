"""Catalog coverage: every object noun of the docs' scene blocks and of examples/ maps to a kind of its
own (bench/noun_coverage.py collects them; the bench also reports the shared cases), and the nouns
people name in a workshop or a bathroom are real kinds, not boxes or a neighbour's mesh."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from avdt_compiler.catalog import lookup
from avdt_compiler.catalog.index import SPECS

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "bench"))

import noun_coverage  # noqa: E402 - bench/ is put on the path above

WORKSHOP_AND_BATH = (
    "toothbrush",
    "screwdriver",
    "saw",
    "hammer",
    "wrench",
    "drill",
    "toolbox",
    "workbench",
    "helmet",
    "forklift",
    "pallet",
    "ladder",
    "bucket",
    "broom",
    "towel rail",
    "soap",
)


def test_the_collector_sees_the_docs_and_the_examples():
    sources = list(noun_coverage.repository_sources())
    assert {where.split(":")[0] for where, _, _ in sources} >= {"docs/scene-language.md", "examples/living_room.txt"}
    assert "sofa" in noun_coverage.nouns_of("scene", "sofa\nlamp  beside sofa\n")
    assert set(noun_coverage.nouns_of("text", "A zorblax stands beside the sofa.")) == {"sofa", "zorblax"}
    assert noun_coverage.placeholders([("t", "text", "A zorblax stands beside the sofa.")]) == {"zorblax": ["t"]}


def test_no_noun_of_the_docs_or_the_examples_falls_back_to_a_box():
    assert noun_coverage.placeholders(noun_coverage.repository_sources()) == {}


@pytest.mark.parametrize("noun", WORKSHOP_AND_BATH)
def test_workshop_and_bathroom_nouns_are_kinds_of_their_own(noun):
    assert lookup(noun) == (noun, "exact")


@pytest.mark.parametrize(
    ("noun", "kind"),
    [
        ("spanner", "wrench"),
        ("claw hammer", "hammer"),
        ("hard hat", "helmet"),
        ("bicycle helmet", "helmet"),
        ("power drill", "drill"),
        ("tool box", "toolbox"),
        ("euro pallet", "pallet"),
        ("fork lift", "forklift"),
        ("towel bar", "towel rail"),
        ("hacksaw", "saw"),
        ("sledgehammer", "hammer"),
    ],
)
def test_their_synonyms(noun, kind):
    assert lookup(noun)[0] == kind


def test_sizes_are_real_and_in_proportion():
    dims = {n: SPECS[n].kind.dims for n in (*WORKSHOP_AND_BATH, "car", "table", "hat", "knife")}
    assert dims["pallet"] == (1.2, 0.8, 0.144)  # EN 13698-1
    assert dims["forklift"][1] > dims["car"][1] * 0.6 and dims["forklift"][2] > 2.0
    assert 0.85 <= dims["workbench"][2] <= 0.95 and dims["workbench"][2] > dims["table"][2]
    assert dims["toothbrush"][1] < dims["screwdriver"][1] < dims["hammer"][1] < dims["saw"][1]
    assert dims["soap"][0] < 0.12 and dims["helmet"][2] > dims["hat"][2]
    assert dims["broom"][2] > 1.2 and dims["towel rail"][0] >= 0.5


def test_what_holds_things_holds_them():
    assert SPECS["toolbox"].kind.container and SPECS["bucket"].kind.container
    assert SPECS["workbench"].kind.surface and SPECS["pallet"].kind.surface
    assert SPECS["towel rail"].kind.wall_mount and SPECS["towel rail"].kind.hangs
    assert not any(SPECS[n].kind.container or SPECS[n].kind.surface for n in ("hammer", "helmet", "soap", "drill"))


@pytest.mark.parametrize(
    ("name", "parts"),
    [
        ("forklift", {"forks", "mast", "carriage", "overhead_guard", "counterweight", "wheels", "seat"}),
        ("workbench", {"top", "legs", "shelf", "vise"}),
        ("pallet", {"boards", "blocks", "deck"}),
        ("hammer", {"handle", "head", "claw"}),
        ("wrench", {"ring", "handle", "head", "jaws"}),
        ("drill", {"battery", "grip", "body", "chuck"}),
        ("saw", {"blade", "handle"}),
        ("screwdriver", {"handle", "shaft", "tip"}),
        ("toothbrush", {"handle", "head", "bristles"}),
        ("helmet", {"brim", "shell", "ridge"}),
        ("broom", {"bristles", "head", "handle"}),
        ("towel rail", {"bar", "arms", "roses"}),
        ("toolbox", {"box", "handle"}),
    ],
)
def test_they_are_built_from_their_parts(name, parts, built):
    assert parts <= {p.name for p in built[name].parts}


@pytest.mark.parametrize(
    ("name", "part", "side"),
    [
        ("forklift", "forks", -1),
        ("forklift", "counterweight", +1),
        ("drill", "chuck", -1),
        ("hammer", "head", +1),
        ("saw", "handle", -1),
        ("toothbrush", "bristles", +1),
        ("helmet", "brim", -1),
        ("towel rail", "roses", +1),
    ],
)
def test_fronts_and_working_ends(name, part, side, built):
    centre = next(p for p in built[name].parts if p.name == part).mesh.bounds.mean(axis=0)
    assert (centre[1] > 0) == (side > 0)


@pytest.mark.parametrize(
    "name",
    ["drill", "broom", "toolbox", "hammer", "saw", "wrench", "pallet", "forklift", "helmet", "soap", "toothbrush"],
)
def test_they_rest_level_where_they_are_put(name, built):
    """Settled alone on the ground they neither tip nor sink (the drill on its battery, the broom on
    its bristles, the hand tools on their flat sides)."""
    import numpy as np

    from avdt_compiler.diagnostics import Sink
    from avdt_compiler.ir import Settings
    from avdt_compiler.layout.poses import Layout
    from avdt_compiler.physics.settler import settle_mujoco

    from layout_fixtures import instance, place

    p = place(instance("x", noun=name), built[name], 0.0, 0.0, 0.0, yaw=25.0)
    out = settle_mujoco(Layout([p], Settings(), 0, ground=(20.0, 20.0)), Sink()).placed[0]
    w, x, y, z = out.rotation
    tilt = np.degrees(2 * np.arcsin(min(1.0, float(np.hypot(x, y)))))
    assert tilt < 3.0 and abs(out.position[2]) < 0.005, (tilt, out.position)
