"""Catalog: every kind's meshes — tight box = dims, watertight parts, convex collision, hollow containers,
holding surfaces at their height, fronts at −Y."""

from __future__ import annotations

import numpy as np
import pytest

from avdt_compiler.catalog.index import SPECS

from catalog_helpers import inside_convex

KINDS = sorted(SPECS)


def _bounds(model):
    lo = np.min([p.mesh.bounds[0] for p in model.parts], axis=0)
    hi = np.max([p.mesh.bounds[1] for p in model.parts], axis=0)
    return lo, hi


@pytest.mark.parametrize("name", KINDS)
def test_tight_box_equals_dims_without_refit(name, catalog):
    """The recipe itself touches the six faces (no silent refit at the typical size)."""
    from avdt_compiler.catalog.kind_meshes import geometry

    spec = SPECS[name]
    w, d, h = spec.kind.dims
    lo, hi = (np.array(b) for b in geometry(spec, spec.kind.dims, spec.kind.color).raw_bounds)
    assert np.allclose(lo, [-w / 2, -d / 2, 0], atol=1e-3) and np.allclose(hi, [w / 2, d / 2, h], atol=1e-3), (lo, hi)


@pytest.mark.parametrize("name", KINDS)
def test_parts_and_collision(name, built):
    model = built[name]
    w, d, h = model.dims
    lo, hi = _bounds(model)
    assert np.allclose(lo, [-w / 2, -d / 2, 0], atol=1e-6) and np.allclose(hi, [w / 2, d / 2, h], atol=1e-6)
    for part in model.parts:
        assert part.mesh.is_watertight and part.mesh.volume > 0, part.name
        assert all(0 <= c <= 1 for c in part.color)
    assert 1 <= len(model.collision) <= 12
    for piece in model.collision:
        assert piece.is_convex and piece.volume > 0
        assert np.all(piece.bounds[0] >= [-w / 2 - 1e-3, -d / 2 - 1e-3, -1e-3])
        assert np.all(piece.bounds[1] <= [w / 2 + 1e-3, d / 2 + 1e-3, h + 1e-3])
    assert model.mass > 0 and model.friction > 0


CONTAINERS = [n for n in KINDS if SPECS[n].kind.container]
SURFACES = [n for n in KINDS if SPECS[n].kind.surface and not SPECS[n].kind.container]


def test_the_brief_containers_are_containers():
    for name in ("bowl", "vase", "box", "crate", "basket", "cup", "sink", "carton", "glass"):
        assert name in CONTAINERS


@pytest.mark.parametrize("name", CONTAINERS)
def test_containers_are_hollow(name, built):
    model = built[name]
    h = model.dims[2]
    floor = model.kind.inner_floor * h
    above = (0.0, 0.0, floor + min(0.01, 0.2 * (h - floor)))
    assert not any(inside_convex(p, above) for p in model.collision), "cavity is filled"
    assert any(inside_convex(p, (0.0, 0.0, floor * 0.5)) for p in model.collision), "no floor under the cavity"


@pytest.mark.parametrize("name", SURFACES)
def test_surfaces_hold_at_their_height(name, built):
    model = built[name]
    top = model.kind.surface_height * model.dims[2]
    eps = min(0.005, top * 0.3)
    assert any(inside_convex(p, (0.0, 0.0, top - eps)) for p in model.collision), "nothing under the surface"
    assert not any(inside_convex(p, (0.0, 0.0, top + 0.005)) for p in model.collision), "surface is covered"


def _centre(model, part_name):
    part = next(p for p in model.parts if p.name == part_name)
    return part.mesh.bounds.mean(axis=0)


@pytest.mark.parametrize(
    "name, part, side",
    [
        ("chair", "back", +1),
        ("sofa", "back", +1),
        ("bed", "headboard", +1),
        ("television", "screen", -1),
        ("monitor", "screen", -1),
        ("man", "nose", -1),
        ("dog", "snout", -1),
        ("cat", "snout", -1),
        ("car", "lights", -1),
        ("oldtimer", "grille", -1),
        ("truck", "cab", -1),
        ("speaker", "drivers", -1),
        ("cottage", "door", -1),
        ("laptop", "lid", +1),
        ("fireplace", "firebox", +1),
        ("clock", "face", -1),
    ],
)
def test_fronts_face_minus_y(name, part, side, built):
    assert np.sign(_centre(built[name], part)[1]) == side


@pytest.mark.parametrize(
    "name, parts",
    [
        ("table", {"top", "legs"}),
        ("chair", {"seat", "back", "legs"}),
        ("tree", {"trunk", "crown"}),
        ("car", {"body", "cabin", "wheels"}),
        ("man", {"legs", "torso", "arms", "head"}),
        ("lamp", {"base", "stem", "shade"}),
        ("sofa", {"base", "seat_cushions", "back", "arms"}),
        ("bed", {"frame", "mattress", "headboard"}),
        ("truck", {"cab", "cargo_box", "wheels"}),
    ],
)
def test_kinds_are_built_from_their_parts(name, parts, built):
    assert parts <= {p.name for p in built[name].parts}


def test_legs_leave_room_under_a_table(built):
    table = built["table"]
    under = (0.0, 0.0, table.dims[2] * 0.5)
    assert not any(inside_convex(p, under) for p in table.collision)
