"""End to end: things on and in grounds (a hill, a terrace, a meadow) stand upright on their level
top after settling and keep docs/architecture.md §5's predicates (docs/architecture.md §6, §7)."""

import math

import pytest
from test_compile_scenes import compile_case

from avdt_compiler.layout.verify import check_layout


def tilt(placed) -> float:
    _, x, y, _ = placed.rotation
    return math.degrees(2 * math.asin(min(1.0, math.hypot(x, y))))


@pytest.mark.parametrize(
    "text",
    [
        "Two birches and a bench stand on the knoll.",
        "Four goats and a donkey graze in the meadow.",
        "A parasol and six chairs are in the patio.",
        "A lamp post and a mailbox stand on the sidewalk.",
    ],
)
def test_what_stands_on_or_in_a_ground_keeps_its_relations_after_settling(text):
    for seed in (1, 2):
        _, graph, layout, ctx, sink = compile_case(text, physics=True, seed=seed)
        rep = check_layout(layout, graph, ctx.registry)
        assert rep.total >= 2 and rep.clean, (seed, str(rep), [d.message for d in sink.items])
        ground = next(p for p in layout.placed if p.model.kind.ground)
        for p in layout.placed:
            if p is not ground:
                assert tilt(p) < 12.0, (seed, p.key)  # upright, not tumbled as in a container


def test_things_on_a_hill_stay_on_its_level_top():
    _, _, layout, _, _ = compile_case("Five sheep stand on the hill.", physics=True, seed=3)
    hill = next(p for p in layout.placed if p.model.kind.name == "hill")
    top = hill.position[2] + hill.model.dims[2]
    for p in layout.placed:
        if p is not hill:
            # standing at the hilltop's height: none slid down a slope
            assert abs(p.position[2] - top) < 0.05, (p.key, p.position, top)
