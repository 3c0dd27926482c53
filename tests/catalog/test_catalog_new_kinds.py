"""Catalog: the aircraft, rail, ships, towers, fish, small animals, footwear, hats, bags and wind
instruments — built from their parts, fronts at −Y, sizes in proportion, and reached from their
hyponyms through WordNet (the generic mesh and collision checks run over every kind elsewhere)."""

from __future__ import annotations

import numpy as np
import pytest

from avdt_compiler.catalog import lookup, names
from avdt_compiler.catalog.index import SPECS

NEW = (
    "airplane",
    "helicopter",
    "train",
    "ship",
    "tower",
    "fish",
    "donkey",
    "squirrel",
    "shoe",
    "boot",
    "hat",
    "bag",
    "trumpet",
    "flute",
    "aquarium",
)


def _centre(model, part_name):
    part = next(p for p in model.parts if p.name == part_name)
    return part.mesh.bounds.mean(axis=0)


@pytest.mark.parametrize(
    "name, part, side",
    [
        ("airplane", "spinner", -1),
        ("airplane", "fin", +1),
        ("helicopter", "windows", -1),
        ("helicopter", "tail_rotor", +1),
        ("train", "cab", -1),
        ("ship", "hatches", -1),
        ("ship", "funnel", +1),
        ("fish", "eyes", -1),
        ("fish", "tail", +1),
        ("squirrel", "head", -1),
        ("squirrel", "tail", +1),
        ("donkey", "snout", -1),
        ("shoe", "laces", -1),
        ("shoe", "opening", +1),
        ("boot", "opening", +1),
        ("trumpet", "bell", -1),
        ("trumpet", "mouthpiece", +1),
        ("tower", "door", -1),
    ],
)
def test_fronts_face_minus_y(name, part, side, built):
    assert np.sign(_centre(built[name], part)[1]) == side


@pytest.mark.parametrize(
    "name, parts",
    [
        ("airplane", {"fuselage", "wing", "tailplane", "fin", "propeller", "wheels"}),
        ("helicopter", {"cabin", "skids", "tail_boom", "rotor", "tail_rotor"}),
        ("train", {"body", "cab", "bogies", "wheels", "buffers", "pantograph"}),
        ("ship", {"hull", "superstructure", "bridge", "funnel"}),
        ("tower", {"plinth", "shaft", "gallery", "lantern", "roof"}),
        ("hat", {"brim", "crown", "band"}),
        ("shoe", {"sole", "upper", "opening"}),
        ("boot", {"sole", "upper", "opening"}),
        ("bag", {"body", "handles"}),
        ("trumpet", {"bell", "valves", "mouthpiece"}),
        ("fish", {"body", "tail", "fins"}),
    ],
)
def test_kinds_are_built_from_their_parts(name, parts, built):
    assert parts <= {p.name for p in built[name].parts}


def test_the_wing_sets_the_span_and_the_rotor_the_helicopters_width(built):
    plane, heli = built["airplane"], built["helicopter"]
    wing = next(p for p in plane.parts if p.name == "wing").mesh.extents
    assert wing[0] == pytest.approx(plane.dims[0]) and wing[1] < 0.4 * plane.dims[1]
    rotor = next(p for p in heli.parts if p.name == "rotor").mesh.extents
    assert rotor[0] == pytest.approx(heli.dims[0])


def test_sizes_are_in_proportion():
    dims = {n: SPECS[n].kind.dims for n in (*NEW, "boat", "horse", "bus", "house", "cat", "car")}
    assert dims["ship"][1] > 10 * dims["boat"][1] and dims["train"][1] > dims["bus"][1]
    assert dims["donkey"][2] < dims["horse"][2] and dims["squirrel"][1] < dims["cat"][1]
    assert dims["tower"][2] > 2 * dims["house"][2] and dims["airplane"][0] > 5 * dims["car"][0]
    assert dims["boot"][2] > 2 * dims["shoe"][2] and dims["fish"][1] < dims["cat"][1]


@pytest.mark.parametrize(
    "name", ["fish", "squirrel", "shoe", "boot", "hat", "bag", "trumpet", "flute", "airplane", "helicopter"]
)
def test_they_rest_level_where_they_are_put(name, built):
    """Settled alone on the ground they neither tip nor sink: the collision pieces carry them
    (a trumpet on its bell's rim and its valve caps, an aircraft on its wheels or skids)."""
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


def test_a_bag_is_a_container_and_what_is_worn_is_not():
    assert SPECS["bag"].kind.container and SPECS["aquarium"].kind.container
    assert not any(SPECS[n].kind.container or SPECS[n].kind.surface for n in ("hat", "shoe", "boot"))


@pytest.mark.parametrize(
    "noun, kind",
    [
        ("tower", "tower"),
        ("computer tower", "computer"),
        ("bag", "bag"),
        ("school bag", "backpack"),
        ("tram", "train"),
        ("city bus", "bus"),
        ("plane", "airplane"),
        ("chopper", "helicopter"),
        ("fish", "fish"),
        ("water tower", "tower"),
        ("burro", "donkey"),
        ("fish tank", "aquarium"),
    ],
)
def test_names_and_synonyms(noun, kind):
    assert lookup(noun)[0] == kind


# Hyponyms a user may write, none of them a catalog name: WordNet's hypernyms (or a close
# sibling) must reach the new kinds. Kept honest: a miss counts against the rate, not pruned.
HYPONYMS = {
    "jet": "airplane",
    "airliner": "airplane",
    "glider": "airplane",
    "bomber": "airplane",
    "seaplane": "airplane",
    "trout": "fish",
    "salmon": "fish",
    "goldfish": "fish",
    "shark": "fish",
    "sardine": "fish",
    "carp": "fish",
    "sneaker": "shoe",
    "sandal": "shoe",
    "slipper": "shoe",
    "loafer": "shoe",
    "clog": "shoe",
    "riding boot": "boot",
    "beret": "hat",
    "sombrero": "hat",
    "fedora": "hat",
    "cap": "hat",
    "bonnet": "hat",
    "purse": "bag",
    "handbag": "bag",
    "tote": "bag",
    "lighthouse": "tower",
    "silo": "tower",
    "steeple": "tower",
    "belfry": "tower",
    "tanker": "ship",
    "destroyer": "ship",
    "battleship": "ship",
    "submarine": "ship",
    "tuba": "trumpet",
    "trombone": "trumpet",
    "piccolo": "flute",
    "chipmunk": "squirrel",
    "locomotive": "train",
}


def test_hyponyms_reach_the_new_kinds():
    assert not set(HYPONYMS) & set(names())
    wrong = {noun: lookup(noun) for noun, kind in HYPONYMS.items() if lookup(noun)[0] != kind}
    assert (len(HYPONYMS) - len(wrong)) / len(HYPONYMS) >= 0.9, wrong
    assert all(lookup(noun)[1] in ("hypernym", "synonym") for noun in HYPONYMS if noun not in wrong)
