"""Stage layout: the relation hooks' predicates agree with ../shared/tools/check_geometry.py on
random boxes; world boxes are tight; the piece tests and the spatial grid behave."""

from __future__ import annotations

import importlib.util
import math
import random
from pathlib import Path

import numpy as np
import pytest

from avdt_compiler.layout.boxes import Box, box_of, world_box
from avdt_compiler.layout.geometry import Geom
from avdt_compiler.layout.grid import Grid
from avdt_compiler.layout.poses import Placed
from avdt_compiler.layout.rotation import facing_yaw, matrix, random_quat, yaw_quat

from fakes import FakeCatalog, registry

CHECKER = Path("/work/shared/tools/check_geometry.py")


def _checker():
    if not CHECKER.exists():
        pytest.skip("the shared geometry checker is not available")
    spec = importlib.util.spec_from_file_location("check_geometry", CHECKER)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _random_box(rng, near=None):
    if near is None:
        lo = [rng.uniform(-1, 1), rng.uniform(-1, 1), rng.choice([0.0, rng.uniform(0, 1)])]
    else:  # close to `near`, so the relations hold often enough to test both answers
        lo = [
            near.lo[0] + rng.uniform(-1.2, 1.2),
            near.lo[1] + rng.uniform(-1.2, 1.2),
            rng.choice([near.lo[2], near.hi[2], near.hi[2] + rng.uniform(0, 0.2), rng.uniform(0, 1)]),
        ]
    size = [rng.uniform(0.05, 1.5), rng.uniform(0.05, 1.5), rng.uniform(0.01, 1.0)]
    return [a for a in lo], [a + s for a, s in zip(lo, size)]


def test_predicates_match_the_shared_checker_on_random_boxes():
    cg = _checker()
    rng = random.Random(4)
    reg = registry()
    agree = {
        name: [0, 0]
        for name in ("on", "in", "under", "above", "left_of", "right_of", "in_front_of", "behind", "beside", "between")
    }
    for _ in range(3000):
        s_lo, s_hi = _random_box(rng)
        d_lo, d_hi = _random_box(rng, Box.of(s_lo, s_hi))
        t_lo, t_hi = _random_box(rng, Box.of(s_lo, s_hi))
        for name in agree:
            sups = [cg.Box(s_lo, s_hi)] + ([cg.Box(t_lo, t_hi)] if name == "between" else [])
            mine = [Box.of(s_lo, s_hi)] + ([Box.of(t_lo, t_hi)] if name == "between" else [])
            theirs = cg.holds(name, cg.Box(d_lo, d_hi), sups)
            ours = reg.get(name).holds(Box.of(d_lo, d_hi), mine)
            assert ours == theirs, (name, d_lo, d_hi, s_lo, s_hi)
            agree[name][int(ours)] += 1
    assert all(t > 20 and f > 20 for f, t in agree.values()), agree  # both answers were exercised


def test_around_matches_the_shared_checker():
    cg = _checker()
    rng = random.Random(9)
    around = registry().get("around").holds
    for _ in range(60):
        s = ([-0.5, -0.5, 0.0], [0.5, 0.5, 0.4])
        k = rng.randint(1, 8)
        r = rng.uniform(0.6, 1.2)
        deps = []
        for i in range(k):
            a = 2 * math.pi * i / k + rng.uniform(-0.6, 0.6)
            rr = r * rng.uniform(0.8, 1.25)
            c = (rr * math.cos(a), rr * math.sin(a))
            deps.append(([c[0] - 0.1, c[1] - 0.1, 0.0], [c[0] + 0.1, c[1] + 0.1, 0.2]))
        ours = around(Box.of(*deps[0]), [Box.of(*s)], group=[Box.of(*d) for d in deps])
        theirs = cg.around_holds([cg.Box(*d) for d in deps], cg.Box(*s))
        assert ours == theirs


def test_world_box_is_the_box_of_the_turned_vertices():
    cat = FakeCatalog()
    from avdt_compiler.diagnostics import Sink
    from avdt_compiler.ir import Attributes
    from avdt_compiler.resolve.graph import Instance

    model = cat.model_for("chair", Attributes(), Sink(), None)
    q = yaw_quat(30.0)
    placed = Placed(Instance("chair#1", "chair", "chair", 1, Attributes()), model, (1.0, 2.0, 0.0), q)
    lo, hi = world_box(placed)
    pts = np.vstack([p.mesh.vertices for p in model.parts]) @ matrix(q).T + np.array([1.0, 2.0, 0.0])
    assert np.allclose(lo, pts.min(0)) and np.allclose(hi, pts.max(0))
    # Tight: smaller than the turned local box, which would be boxed again.
    assert box_of(placed).size(0) < 0.45 * (math.cos(math.radians(30)) + math.sin(math.radians(30))) + 1e-9
    geom = Geom(model)
    glo, ghi = geom.box(matrix(q))
    assert np.allclose(glo + [1, 2, 0], lo) and np.allclose(ghi + [1, 2, 0], hi)  # hull points suffice


def test_pieces_touching_do_not_hit_and_overlapping_do():
    a = Geom(FakeCatalog().model_for("box", None, None, None)).pieces[0]  # 0.4 m cube at the origin
    b_touch = a.moved(np.eye(3), np.array([0.4, 0.0, 0.0]))
    b_deep = a.moved(np.eye(3), np.array([0.35, 0.0, 0.0]))
    # A cube turned 45° reaches 0.2·√2 = 0.283 from its centre: at 0.45 its corner is 3 cm into
    # the other cube, at 0.49 it stays 7 mm short, and their boxes overlap either way.
    into = a.moved(matrix(yaw_quat(45.0)), np.array([0.45, 0.0, 0.0]))
    short = a.moved(matrix(yaw_quat(45.0)), np.array([0.49, 0.0, 0.0]))
    assert not a.hits_piece(b_touch) and a.hits_piece(b_deep) and a.hits_piece(into)
    assert not a.hits_piece(short)
    assert not a.hits_piece(into.moved(np.eye(3), np.array([0.0, 0.0, 0.4])))  # stacked on top


def test_grid_finds_neighbours_only():
    g = Grid(0.5)
    g.insert("a", (0, 0, 0), (1, 1, 1))
    g.insert("b", (5, 5, 0), (6, 6, 1))
    g.insert("field", (-200, -200, 0), (200, 200, 0.01))  # too big for cells: the short list
    assert g.overlapping((0.5, 0.5, 0.5), (0.7, 0.7, 0.7), 1e-3) == ["a"]
    assert g.overlapping((1.0, 0.0, 0.01), (2.0, 1.0, 1.0), 1e-3) == []  # touching "a", standing on "field"
    assert g.overlapping((3, 3, 0), (4, 4, 0.005), 1e-3) == ["field"]
    g.remove("a")
    assert g.overlapping((0.5, 0.5, 0.5), (0.7, 0.7, 0.7), 1e-3) == []


def test_rotation_helpers():
    assert facing_yaw((0, 0), (1, 0)) == pytest.approx(90.0)  # front −Y turned towards +X
    assert facing_yaw((0, 0), (0, -1)) == pytest.approx(0.0)
    rng = random.Random(1)
    for _ in range(50):
        m = matrix(random_quat(rng))
        assert np.allclose(m @ m.T, np.eye(3), atol=1e-9) and np.linalg.det(m) == pytest.approx(1.0)
    q = random_quat(rng, 0.0)
    assert abs(q[1]) < 1e-12 and abs(q[2]) < 1e-12
