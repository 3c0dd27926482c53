"""Catalog: noun resolution — the shared cases' nouns, synonyms, plurals, compound heads, light imports."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from avdt_compiler.catalog import lookup, names
from avdt_compiler.catalog.index import DUPLICATES, SPECS, SYNONYMS
from avdt_compiler.commands.kinds import kinds as kinds_command
from avdt_compiler.ir import ROOM_PARTS

SHARED_CASES = Path(__file__).resolve().parents[2].parent / "shared" / "cases"
# The nouns of the shared cases at the time of writing, so the test stands without shared/ too.
CASE_NOUNS = (
    """table carpet sofa couch shelving tv loudspeaker subwoofer statue bowl apple cottage tree bench man
fence oldtimer lantern plate vase knife rack chair spoon flower glass counter rug box bed wardrobe mirror pen
notebook desk fireplace crate truck tarp shelf cat cushion dog window heater stone guitar amplifier basket loaf
monitor girl door lamp laptop sink sponge printer scanner phone clock egg carton stool cup""".split()
    + ["dining table", "desk lamp", "fire pit", "wall shelf", "side table"]
)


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
    # a region's missing supporter (None) and the room's part ids (wall, corner_back_left, …) are not nouns
    return {n for n in nouns if n is not None and n not in ROOM_PARTS}


@pytest.mark.parametrize("noun", CASE_NOUNS)
def test_every_case_noun_resolves_to_a_kind(noun):
    kind, how = lookup(noun)
    assert kind is not None and how in ("exact", "synonym", "hypernym"), (noun, how)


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


@pytest.mark.parametrize(
    "noun, kind, how",
    [
        ("couch", "sofa", "synonym"),
        ("TV", "television", "synonym"),
        ("loudspeaker", "speaker", "synonym"),
        ("sofa", "sofa", "exact"),
        ("dining table", "dining table", "exact"),
        ("garden table", "table", "hypernym"),
        ("fire pit", "fire pit", "exact"),
        ("firepit", "fire pit", "synonym"),
        ("oldtimer", "oldtimer", "exact"),
        ("vintage car", "oldtimer", "synonym"),
        ("apples", "apple", "exact"),
        ("loaves", "loaf", "exact"),
        ("children", "child", "exact"),
        ("shelves", "shelf", "exact"),
        ("big oak tree", "tree", "hypernym"),
        ("Desk-Lamp", "desk lamp", "exact"),
        ("kitchen sink", "sink", "synonym"),
        ("tv stand", "tv stand", "exact"),
        ("book shelf", "bookcase", "synonym"),
        ("red brick wall", "wall", "hypernym"),
    ],
)
def test_lookup_how(noun, kind, how):
    assert lookup(noun) == (kind, how)


def test_unknown_noun_is_a_placeholder():
    assert lookup("zorb") == (None, "placeholder")
    assert lookup("") == (None, "placeholder")


def test_lookup_imports_nothing_heavy():
    code = (
        "import sys, avdt_compiler.catalog as c; c.lookup('couch'); c.names(); "
        "from avdt_compiler.commands.kinds import kinds; kinds(['tv'], ()); heavy = [m for m in ('trimesh', 'numpy', 'scipy') if m in sys.modules]; "
        "print(heavy); sys.exit(1 if heavy else 0)"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr


def test_kinds_command_prints_one_line_per_noun(capsys):
    nouns = ["couch", "zorb", "dining table", "beagle", "hope", "coffee tables", "garden table", "sofx"]
    assert kinds_command(nouns, ()) == 0
    assert capsys.readouterr().out.splitlines() == [
        "couch -> sofa (synonym)",
        "zorb -> box (placeholder)",
        "dining table -> dining table (exact)",
        "beagle -> dog (hypernym)",
        "hope -> - (not physical)",
        "coffee tables -> coffee table (exact)",
        "garden table -> table (hypernym)",
        "sofx -> box (placeholder); did you mean 'sofa'?",
    ]


def test_kinds_command_lists_the_catalog(capsys):
    assert kinds_command([], ()) == 0
    rows = capsys.readouterr().out.splitlines()
    assert len(rows) == len(SPECS) + 2 and rows[-1] == f"{len(SPECS)} kinds, {len(SYNONYMS)} synonyms"
    sofa = next(r for r in rows if r.startswith("sofa "))
    assert "2.100 x  0.900 x  0.850 m" in sofa and "surface@0.52" in sofa and "couch" in sofa


def test_kinds_command_fails_on_a_bad_asset_folder(capsys, tmp_path):
    assert kinds_command(["sofa"], (str(tmp_path / "none"),)) == 1
    captured = capsys.readouterr()
    assert captured.out == "" and f"avdtc kinds: error: asset folder '{tmp_path / 'none'}' not found" in captured.err


# The and the brief's examples of nouns a catalog may lack, with the kind each must reach.
NAMED = {
    "loveseat": "loveseat",
    "pine": "pine",
    "hatchback": "car",
    "terrier": "dog",
    "mansion": "house",
    "recliner": "armchair",
    "beagle": "dog",
    "tulip": "flower",
    "sedan": "car",
    "oak": "tree",
}

# Nouns this catalog lacks (asserted below), each with the kinds a person would accept. Compiled
# as a mix of furniture, buildings, vehicles, animals, plants, tableware, instruments, food and
# office things; the known misses are kept in, not pruned, so the rate is an honest measure.
HELD_OUT = {
    "hammock": {"bed"},
    "throne": {"chair", "armchair"},
    "pew": {"bench"},
    "crib": {"bed", "single bed"},
    "futon": {"sofa", "bed", "single bed", "mattress"},
    "skyscraper": {"house"},
    "church": {"house"},
    "castle": {"house"},
    "garage": {"house", "shed"},
    "lighthouse": {"house", "tower"},
    "limousine": {"car"},
    "ambulance": {"car", "van", "truck"},
    "bulldozer": {"tractor", "truck"},
    "ferry": {"boat"},
    "canoe": {"boat"},
    "beagle": {"dog"},
    "collie": {"dog"},
    "owl": {"bird"},
    "eagle": {"bird"},
    "penguin": {"bird"},
    "frog": set(),
    "daffodil": {"flower", "plant"},
    "ivy": {"plant", "bush"},
    "platter": {"plate", "tray"},
    "thermos": {"bottle"},
    "spatula": {"spoon"},
    "violin": {"guitar"},
    "cello": {"guitar"},
    "harp": {"guitar"},
    "croissant": {"loaf", "bread"},
    "muffin": {"loaf", "cake"},
    "cookie": {"cake"},
    "briefcase": {"suitcase", "bag", "backpack"},
    "typewriter": {"printer", "keyboard"},
    "microphone": set(),
    "spaniel": {"dog"},
    "greyhound": {"dog"},
    "rottweiler": {"dog"},
    "tabby": {"cat"},
    "heifer": {"cow"},
    "rocker": {"armchair", "chair"},
    "convertible": {"car"},
    "decanter": {"pitcher", "bottle"},
}


@pytest.mark.parametrize(("noun", "kind"), sorted(NAMED.items()))
def test_named_open_vocabulary_examples(noun, kind):
    assert lookup(noun)[0] == kind


def test_held_out_nouns_map_to_sensible_kinds():
    assert len(HELD_OUT) >= 40 and not set(HELD_OUT) & set(names())
    wrong = {noun: lookup(noun) for noun, ok in HELD_OUT.items() if lookup(noun)[0] not in ok}
    right = len(HELD_OUT) - len(wrong)
    assert right / len(HELD_OUT) >= 0.8, f"{right}/{len(HELD_OUT)}; wrong: {wrong}"
    assert all(how in ("hypernym", "synonym", "placeholder") for _, how in map(lookup, HELD_OUT))


def test_abstract_nouns_are_not_physical_and_unknown_words_are_placeholders():
    for noun in ("joy", "idea", "silence", "hope"):
        assert lookup(noun) == (None, "not physical")
    assert lookup("blorptron") == (None, "placeholder")


def test_wordnet_answers_are_checked_against_the_class_of_the_noun():
    # "salad" reaches bowl through the catalog's synonym "dish" (a dish of food); "frog" reaches
    # pendant lamp through a braid fastener: both are worse than a labelled box.
    assert lookup("salad") == (None, "placeholder") and lookup("frog") == (None, "placeholder")
    # A compound WordNet knows is WordNet's to answer: a hot dog is not a dog; where WordNet
    # reaches no kind, the head serves if WordNet files both alike (a baby bed is furniture).
    assert lookup("hot dog")[0] != "dog" and lookup("fire engine") == ("truck", "synonym")
    assert lookup("baby bed") == ("bed", "hypernym")


@pytest.mark.parametrize("noun", ["bakery", "pharmacy", "bookshop", "grocery", "supermarket", "boutique"])
def test_what_wordnet_files_under_shop_is_the_shop_building(noun):
    # WordNet reads a shop as a place of business (a place one is in), but one that stands in a
    # street is a building: a kind may claim it, so a bakery is no 0.5 m box
    kind, how = lookup(noun)
    assert kind == "shop" and how in ("synonym", "hypernym")
    assert SPECS["shop"].kind.category == "building"


def test_rooms_and_regions_are_still_claimed_by_no_kind():
    # the place senses a kind's name has stay unclaimed: the catalog's toilet is no washroom
    assert lookup("street")[0] is None and lookup("garden")[0] is None
    assert lookup("kitchen")[0] is None


@pytest.mark.parametrize(
    "noun, kind",
    [
        ("outlet", "power socket"),
        ("power outlet", "power socket"),
        ("wall socket", "power socket"),
        ("socket", "power socket"),
        ("light switch", "light switch"),
    ],
)
def test_outlets_and_switches_are_small_things_on_a_wall(noun, kind):
    """WordNet's first sense of "outlet" is a shop (a lamp next to the outlet grew the bedroom to
    8 × 7 m round a shop), and a socket reached a tray: they are the plates on a wall."""
    from avdt_compiler.catalog.index import SPECS as specs

    found, _ = lookup(noun)
    assert found == kind
    spec = specs[kind]
    assert spec.kind.wall_mount and max(spec.kind.dims) < 0.1


@pytest.mark.parametrize("noun", ["bell", "bells", "doorbell", "button", "switch"])
def test_a_plain_switch_draws_no_bells_in(noun):
    """WordNet's switch is a push button's and a doorbell's ancestor: as a synonym of the light
    switch it made "a chapel with a bell" a room with a light switch in it."""
    assert lookup(noun)[0] != "light switch"


@pytest.mark.parametrize(
    "noun, kind, most",
    [("stall", "market stall", 2.5), ("fruit stall", "market stall", 2.5), ("newsstand", "kiosk", 3.0)],
)
def test_stalls_and_kiosks_are_not_shop_buildings(noun, kind, most):
    """WordNet files a stall and a newsstand under shop: "a woman behind a fruit stall" stood
    behind a 6 x 8 m building."""
    from avdt_compiler.catalog.index import SPECS as specs

    found, _ = lookup(noun)
    assert found == kind
    assert max(specs[kind].kind.dims) <= most
