"""End to end: flowers in a narrow vase stand in it — feet on its floor, leaning within its opening."""

import math

import pytest
from test_compile_scenes import compile_case


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_flowers_stand_in_the_vase_and_stay_there_when_settled(seed):
    text = "A vase with 5 flowers stands on the table."
    for physics in (False, True):
        _, _, layout, _, _ = compile_case(text, physics=physics, seed=seed)
        vase = next(p for p in layout.placed if p.key.startswith("vase"))
        floor = vase.position[2] + vase.model.kind.inner_floor * vase.model.dims[2]
        radius = vase.model.dims[0] / 2
        flowers = [p for p in layout.placed if p.key.startswith("flower")]
        assert len(flowers) == 5
        for f in flowers:
            # the model's origin is the stem's foot: inside the opening, on the inner floor
            assert math.dist(f.position[:2], vase.position[:2]) < 0.5 * radius, (physics, f.key)
            assert f.position[2] == pytest.approx(floor, abs=0.01)
            if not physics:
                assert f.keep_pose  # the lean is deliberate: settling keeps it
            w, x, y, _ = f.rotation
            tilt = math.degrees(2 * math.asin(min(1.0, math.hypot(x, y))))
            assert tilt < 20.0, (physics, f.key, tilt)
