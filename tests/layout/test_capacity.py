"""Stage layout: a container the text overfills grows (uniformly, within limits); a given size never changes."""

import math
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

from avdt_compiler.layout.capacity import MAX_GROWTH, growth

sys.path.insert(0, str(Path(__file__).parents[1] / "e2e"))
from test_compile_scenes import compile_case  # noqa: E402


def model(dims, category="toy", inner_floor=0.05, flat=False, ground=False, plateau=None):
    return SimpleNamespace(
        dims=dims,
        kind=SimpleNamespace(
            inner_floor=inner_floor,
            flat=flat,
            surface=flat or ground,
            ground=ground,
            plateau=plateau,
            category=category,
            keeps_upright=category in ("animal", "furniture"),
        ),
    )


def test_a_ground_grows_in_plan_for_what_stands_on_its_level_top():
    knoll = model((4.0, 4.0, 1.0), category="garden", ground=True, plateau=0.5)  # a 2 x 2 m top
    crowns = [model((3.0, 3.0, 5.0), category="plant")] * 2
    scale = growth(knoll, crowns)
    assert scale > 1.5  # one crown alone is wider than the top
    assert growth(knoll, [model((0.5, 0.5, 0.9), category="furniture")]) == 1.0
    many = [model((0.5, 0.5, 0.9), category="furniture")] * 1000
    assert growth(model((6.0, 4.0, 0.15), ground=True), many) == 4.0  # at most GROUND_GROWTH


def test_room_to_spare_needs_no_growth():
    assert growth(model((0.4, 0.3, 0.3)), [model((0.05, 0.05, 0.05))] * 3) == 1.0


def test_the_floor_area_contents_need_sets_the_scale():
    box = model((0.4, 0.3, 0.3))
    flat = [model((0.3, 0.2, 0.1))] * 4  # 0.24 m² lying flat, piled 2 high in a 0.285 m deep box
    expected = math.sqrt(0.24 / 0.6 / 2 / (0.8 * 0.12))
    assert growth(box, flat) == pytest.approx(expected)
    assert growth(box, flat * 10) == MAX_GROWTH  # never more


def test_the_opening_takes_the_widest_content():
    # an upright animal stands on its 0.32 × 0.32 base: the floor area would do, the opening not
    assert growth(model((1.0, 0.3, 0.4)), [model((0.32, 0.32, 0.5), "animal")]) == pytest.approx(0.32 / (0.85 * 0.3))


def test_a_box_of_toys_grows_to_hold_them_and_says_so():
    text = "A box of toys stands on the carpet. A teddy bear sits in the box."
    _, _, layout, _, sink = compile_case(text, physics=False)
    box = layout.by_key()["box#1"]
    assert box.model.dims[0] > 0.4 * 1.15
    assert any(d.code == "container-grown" for d in sink.warnings)
    assert not [d for d in sink.warnings if "no free spot" in d.message]


def test_a_size_the_user_gave_is_kept():
    _, _, layout, _, sink = compile_case(
        "A small box of toys stands on the carpet. A teddy bear sits in the box.", physics=False
    )
    assert layout.by_key()["box#1"].model.dims[0] < 0.4
    assert not any(d.code == "container-grown" for d in sink.warnings)


def test_a_rug_grows_for_the_furniture_that_stands_on_it():
    rug = model((1.6, 1.0, 0.012), flat=True)
    armchair = model((0.87, 0.87, 0.9), "furniture")
    assert growth(rug, [armchair]) == 1.0
    assert growth(rug, [armchair] * 2) == pytest.approx(math.sqrt(2 * 0.87 * 0.87 / 0.6 / 1.6))
    _, _, layout, _, sink = compile_case(
        "A rug lies in front of the fireplace. Two armchairs stand on the rug.", physics=False
    )
    assert layout.by_key()["rug#1"].model.dims[0] > 1.6 and not [d for d in sink.warnings if "free spot" in d.message]


def test_flowers_stand_on_their_stems_and_do_not_grow_the_vase():
    _, _, layout, _, sink = compile_case("A vase with 7 flowers stands on the table.", physics=False)
    assert layout.by_key()["vase#1"].model.dims == (0.16, 0.16, 0.3)
    assert not any(d.code == "container-grown" for d in sink.warnings)
