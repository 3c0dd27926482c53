"""Catalog: household textiles and clothes — real sizes, the folds/flat flags the layout reads, tops
at +Y, folded looks for garments the layout folds, and WordNet's hyponyms reaching them (the
generic mesh and collision checks run over every kind in test_catalog_meshes.py)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from avdt_compiler.catalog import lookup, names
from avdt_compiler.catalog.index import SPECS

TEXTILES = ("towel", "hand towel", "napkin", "tablecloth", "bed sheet", "curtain")
GARMENTS = ("shirt", "sweater", "robe", "jacket", "trousers", "dress", "skirt", "scarf", "sock", "glove")
LIES_FLAT = (
    "towel",
    "hand towel",
    "napkin",
    "tablecloth",
    "bed sheet",
    "jacket",
    "trousers",
    "dress",
    "skirt",
    "scarf",
)
FOLDED = ("shirt", "sweater", "robe")  # folded already: things do not stand on them


def _kind(name):
    return SPECS[name].kind


def _centre(model, part_name):
    part = next(p for p in model.parts if p.name == part_name)
    return part.mesh.bounds.mean(axis=0)


def test_sizes_are_real():
    dims = {n: _kind(n).dims for n in (*TEXTILES, *GARMENTS, "table", "bed", "shoe", "blanket")}
    assert dims["towel"] == (0.7, 1.4, 0.01)  # a bath towel, 70 × 140 cm
    assert dims["hand towel"][0] * dims["hand towel"][1] < 0.6 * dims["towel"][0] * dims["towel"][1]
    assert dims["tablecloth"][:2] == dims["table"][:2] and dims["tablecloth"][2] < 0.005  # covers the top
    sheet, bed = dims["bed sheet"], dims["bed"]
    assert sheet[0] <= bed[0] and sheet[1] <= bed[1] and sheet[2] < 0.01  # lies on the bed unfolded
    assert all(0.2 <= v <= 0.4 for v in dims["shirt"][:2]) and 0.02 <= dims["shirt"][2] <= 0.06  # folding board
    assert dims["sweater"][2] > dims["shirt"][2]  # a knit folds thicker
    assert dims["trousers"][1] > 2 * dims["trousers"][0] and 0.9 <= dims["trousers"][1] <= 1.15
    assert 1.5 <= dims["scarf"][1] <= 2.0 and dims["scarf"][0] <= 0.35
    assert dims["sock"][1] < dims["shoe"][1] + 0.05 and dims["curtain"][2] >= 2.2
    assert max(dims["napkin"][:2]) <= 0.3


def test_masses_are_real():
    mass = {n: SPECS[n].mass for n in (*TEXTILES, *GARMENTS)}
    assert 0.4 <= mass["towel"] <= 0.8 and mass["napkin"] <= 0.05 and mass["sock"] <= 0.08
    assert mass["shirt"] < mass["sweater"] < mass["jacket"]


def test_cloth_that_lies_flat_is_flat_and_cloth_a_person_folds_folds():
    for name in LIES_FLAT:
        assert _kind(name).flat and _kind(name).folds, name
    for name in FOLDED:
        assert _kind(name).folds and not _kind(name).flat, name
    # small things need no folding and nothing is put down on them; a curtain hangs
    for name in ("sock", "glove", "curtain"):
        assert not _kind(name).folds and not _kind(name).flat, name
    assert _kind("curtain").hangs


def test_no_textile_holds_things_like_a_rug_or_a_container():
    """flat + surface is a floor covering the layout grows for furniture; cloth must not be one."""
    for name in (*TEXTILES, *GARMENTS):
        k = _kind(name)
        assert not k.surface and not k.container, name


def test_categories():
    assert all(_kind(n).category == "clothing" for n in GARMENTS)
    assert {_kind(n).category for n in TEXTILES} <= {"decor", "kitchen"}


@pytest.mark.parametrize(
    "name, part, axis, side",
    [
        ("shirt", "collar", 1, +1),
        ("shirt", "placket", 1, -1),
        ("sweater", "opening", 1, +1),
        ("sweater", "ribs", 1, -1),
        ("robe", "collar", 1, +1),
        ("jacket", "collar", 1, +1),
        ("jacket", "pockets", 1, -1),
        ("trousers", "waistband", 1, +1),
        ("trousers", "legs", 1, -1),
        ("dress", "bodice", 1, +1),
        ("dress", "skirt", 1, -1),
        ("skirt", "waistband", 1, +1),
        ("bed sheet", "hem", 1, +1),
        ("curtain", "rod", 1, +1),
        ("glove", "fingers", 1, +1),
        ("glove", "cuffs", 1, -1),
        ("sock", "cuff", 1, +1),
        ("sock", "toe", 0, +1),
        ("sock", "heel", 0, -1),
    ],
)
def test_tops_face_plus_y(name, part, axis, side, built):
    """Garments lie the right way up for the viewer at −Y: collar or waistband at +Y."""
    assert np.sign(_centre(built[name], part)[axis]) == side


@pytest.mark.parametrize(
    "name, parts",
    [
        ("towel", {"body", "bands"}),
        ("tablecloth", {"body", "stripes"}),
        ("napkin", {"body", "fold"}),
        ("curtain", {"rod", "panel"}),
        ("shirt", {"body", "collar", "placket"}),
        ("sweater", {"neck", "opening"}),
        ("jacket", {"body", "sleeves", "lapels", "buttons"}),
        ("trousers", {"hips", "legs", "waistband"}),
        ("dress", {"bodice", "skirt", "sleeves"}),
        ("glove", {"fingers", "cuffs"}),
        ("scarf", {"body", "fringe"}),
    ],
)
def test_kinds_are_built_from_their_parts(name, parts, built):
    assert parts <= {p.name for p in built[name].parts}


def test_the_gloves_are_a_pair_with_thumbs_inwards(built):
    fingers = next(p for p in built["glove"].parts if p.name == "fingers").mesh
    xs = fingers.vertices[:, 0]
    assert xs.min() < -0.05 and xs.max() > 0.05 and not np.any(np.abs(xs) < 0.01)  # two hands, a gap between


def test_meshes_stay_small(built):
    for name in (*TEXTILES, *GARMENTS):
        assert sum(len(p.mesh.faces) for p in built[name].parts) <= 500, name
        assert len(built[name].collision) <= 4, name


def test_a_folded_flat_garment_looks_folded(catalog):
    """Folded by the layout (thicker than its kind), a jacket is a folded jacket, not a squashed outline."""
    from avdt_compiler.diagnostics import Sink
    from avdt_compiler.ir import Attributes

    w, d, h = _kind("jacket").dims
    model = catalog.model_for("jacket", Attributes(dimensions=(w / 2, d, 2 * h)), Sink(), None)
    got = {p.name for p in model.parts}
    assert "lapels" in got and "sleeves" not in got
    lo = np.min([p.mesh.bounds[0] for p in model.parts], axis=0)
    hi = np.max([p.mesh.bounds[1] for p in model.parts], axis=0)
    assert np.allclose(hi - lo, (w / 2, d, 2 * h), atol=1e-6)


def _compile(text):
    sys.path.insert(0, str(Path(__file__).parents[1] / "e2e"))
    from test_compile_scenes import compile_case

    _ir, _graph, layout, _ctx, sink = compile_case(text, physics=False)
    return layout.by_key(), [d.code for d in sink.warnings]


def test_the_layout_folds_a_towel_onto_a_stool_and_leaves_a_tablecloth_spread_on_its_table():
    placed, warnings = _compile("A towel lies on the stool.")
    stool = placed["stool#1"].model.dims
    towel = placed["towel#1"].model.dims
    assert "folded" in warnings and max(towel[:2]) <= max(stool[:2]) and towel[2] > _kind("towel").dims[2]
    placed, warnings = _compile("A tablecloth lies on the table.")
    assert "folded" not in warnings and placed["tablecloth#1"].model.dims == _kind("tablecloth").dims


@pytest.mark.parametrize(
    "noun, kind",
    [
        ("towel", "towel"),
        ("bath towel", "towel"),
        ("tea towel", "hand towel"),
        ("bedsheet", "bed sheet"),
        ("sheet", "paper"),
        ("t-shirt", "shirt"),
        ("jumper", "sweater"),
        ("pullover", "sweater"),
        ("hoodie", "sweater"),
        ("coat", "jacket"),
        ("pants", "trousers"),
        ("jeans", "trousers"),
        ("gloves", "glove"),
        ("shawl", "scarf"),
        ("duvet", "blanket"),
        ("pillow", "cushion"),
        ("socks", "sock"),
        ("curtains", "curtain"),
    ],
)
def test_names_and_synonyms(noun, kind):
    assert lookup(noun)[0] == kind


# Hyponyms a user may write, none of them a catalog name: WordNet's hypernyms (or a close
# sibling) must reach the new kinds. Kept honest: a miss counts against the rate, not pruned
# (tuxedo is formalwear in WordNet, away from the jacket; handkerchief and doily reach the towel).
HYPONYMS = {
    "blouse": ("shirt", "dress"),
    "cardigan": ("sweater",),
    "parka": ("jacket",),
    "blazer": ("jacket",),
    "tuxedo": ("jacket",),
    "bathrobe": ("robe",),
    "handkerchief": ("napkin", "hand towel"),
    "doily": ("napkin", "tablecloth"),
    "sweatshirt": ("sweater",),
    "turtleneck": ("sweater",),
    "polo shirt": ("shirt",),
    "dress shirt": ("shirt",),
    "overcoat": ("jacket",),
    "raincoat": ("jacket",),
    "trench coat": ("jacket",),
    "kimono": ("robe",),
    "dressing gown": ("robe",),
    "shorts": ("trousers",),
    "slacks": ("trousers",),
    "sweatpants": ("trousers",),
    "mitten": ("glove",),
    "gauntlet": ("glove",),
    "stocking": ("sock",),
    "knee sock": ("sock",),
    "muffler": ("scarf",),
    "stole": ("scarf",),
    "neckerchief": ("scarf",),
    "miniskirt": ("skirt",),
    "kilt": ("skirt",),
    "gown": ("dress",),
    "sundress": ("dress",),
    "pillowcase": ("bed sheet",),
    "fitted sheet": ("bed sheet",),
    "washcloth": ("hand towel", "towel"),
    "shower curtain": ("curtain",),
    "serviette": ("napkin",),
}


def test_hyponyms_reach_the_new_kinds():
    assert not set(HYPONYMS) & set(names())
    wrong = {noun: lookup(noun) for noun, kinds in HYPONYMS.items() if lookup(noun)[0] not in kinds}
    assert (len(HYPONYMS) - len(wrong)) / len(HYPONYMS) >= 0.85, wrong
    assert all(lookup(noun)[1] in ("hypernym", "synonym") for noun in HYPONYMS if noun not in wrong)
