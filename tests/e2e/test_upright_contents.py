"""End to end: what has an upright keeps it in a container or pond; loose small things may tumble."""

import math

import pytest
from test_compile_scenes import compile_case


def tilt(placed) -> float:
    _, x, y, _ = placed.rotation
    return math.degrees(2 * math.asin(min(1.0, math.hypot(x, y))))


@pytest.mark.parametrize(
    "text,key",
    [
        ("A boat is in the pond.", "boat#1"),
        ("A duck swims in the pond.", "duck#1"),
        ("A dog sleeps in the doghouse.", "dog#1"),
    ],
)
def test_boats_animals_and_people_stay_upright_in_what_holds_them(text, key):
    for seed in (1, 2, 3):
        _, _, layout, _, sink = compile_case(text, physics=True, seed=seed)
        assert tilt(layout.by_key()[key]) < 12.0, (seed, [d.message for d in sink.warnings])


def test_loose_fruit_in_a_box_is_still_laid_any_way_up():
    tilts = []
    for seed in (1, 2, 3):
        _, _, layout, _, _ = compile_case("In the box lie 6 apples.", physics=False, seed=seed)
        tilts += [tilt(p) for p in layout.placed if p.key.startswith("apple")]
    assert len(tilts) == 18 and max(tilts) > 20.0
