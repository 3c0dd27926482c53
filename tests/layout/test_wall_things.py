"""Rooms as people describe them (docs/architecture.md §13, §14): things that belong on a wall but
that the text only relates to other things ("a window behind the sofa", "curtains on the window",
"a picture behind the bed"), furniture the room stood against a wall as the reference of "in
front of", and what stands under a window. Each test asserts the geometric predicate on the
laid-out stage."""

from __future__ import annotations

import pytest
from test_rooms import gap, lay, placed, scene

from avdt_compiler.layout.boxes import Box, box_of
from avdt_compiler.layout.predicates import any_side, on, on_mounted, side_holds
from avdt_compiler.layout.room import WALL_AXES


def _oriented(p) -> Box:
    b = box_of(p)
    return Box(b.lo, b.hi, b.front, True)


def _wall_of(layout, b) -> str:
    return min(WALL_AXES, key=lambda w: abs(gap(layout, w, b)))


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_armchairs_in_front_of_a_fireplace_the_room_stood_against_a_wall(seed):
    # "a living room with a fireplace, two armchairs in front of it": the fireplace backs onto a
    # wall by its kind, so "in front of it" is read by its own front (§14), and both armchairs fit
    ir = scene(
        [("fireplace", "fireplace", 1), ("armchair", "armchair", 2)],
        [("armchair", "in_front_of", ["fireplace"])],
        room=("living room", None),
        seed=seed,
    )
    layout, sink = lay(ir)
    (fire,) = placed(layout, "fireplace")
    fb = _oriented(fire)
    assert min(abs(gap(layout, w, fb)) for w in WALL_AXES) <= 0.05
    chairs = placed(layout, "armchair")
    assert len(chairs) == 2
    for chair in chairs:
        assert side_holds((1, -1), True, box_of(chair), fb), (box_of(chair), fb)


@pytest.mark.parametrize("seed", [1, 2])
def test_a_window_behind_the_sofa_is_in_the_wall_at_its_sill(seed):
    ir = scene(
        [("sofa", "sofa", 1), ("window", "window", 1)],
        [("window", "behind", ["sofa"])],
        room=("living room", None),
        seed=seed,
    )
    layout, _ = lay(ir)
    (sofa,), (window,) = placed(layout, "sofa"), placed(layout, "window")
    wb, sb = box_of(window), box_of(sofa)
    w = _wall_of(layout, wb)
    assert abs(gap(layout, w, wb)) <= 0.2 and wb.lo[2] >= 0.85  # set into a wall, not on the floor
    assert window.static
    # behind the sofa along its wall: overlapping it there, the sofa's top below the sill
    along = 1 - WALL_AXES[w][0]
    assert wb.overlap(sb, along) > 0 and sb.hi[2] <= wb.lo[2]


def test_a_picture_behind_the_bed_hangs_on_the_wall_over_it():
    ir = scene(
        [("bed", "bed", 1), ("picture", "picture", 1)],
        [("picture", "behind", ["bed"])],
        seed=1,
    )
    layout, _ = lay(ir)
    (bed,), (pic,) = placed(layout, "bed"), placed(layout, "picture")
    pb, bb = box_of(pic), box_of(bed)
    w = _wall_of(layout, pb)
    assert abs(gap(layout, w, pb)) <= 0.05 and pb.lo[2] >= 0.3 and pic.static
    # not inside the bed's box (it used to land on the floor under the bed)
    assert not all(pb.overlap(bb, k) > 0.01 for k in range(3))
    # behind it, read along the wall (§14: the same-level rule does not apply to a mounted thing)
    level = Box((pb.lo[0], pb.lo[1], bb.lo[2]), (pb.hi[0], pb.hi[1], bb.lo[2] + pb.size(2)), pb.front, pb.oriented)
    assert side_holds((1, 1), True, level, _oriented(bed))


@pytest.mark.parametrize("count", [1, 2, 3])
def test_curtains_on_a_window_hang_at_it_on_its_wall(count):
    ir = scene(
        [("window", "window", 1), ("curtain", "curtain", count)],
        [("curtain", "on", ["window"])],
        seed=1,
    )
    layout, sink = lay(ir)
    (window,) = placed(layout, "window")
    wb = box_of(window)
    w = _wall_of(layout, wb)
    curtains = [box_of(c) for c in placed(layout, "curtain")]
    assert len(curtains) == count
    for cb in curtains:
        assert abs(gap(layout, w, cb)) <= 0.05, cb  # on the window's wall, not on the floor in the room
        assert on_mounted(cb, wb), (cb, wb)
        assert cb.hi[2] <= layout.room.dims[2] + 1e-6
    for i, a in enumerate(curtains):  # the panels share the window: none inside another
        for b in curtains[i + 1 :]:
            assert not all(a.overlap(b, k) > 0.01 for k in range(3))
    assert not any("could not place" in d.message or "no free spot" in d.message for d in sink.items)


def test_the_sill_of_a_window_clears_the_bed_under_it():
    ir = scene(
        [("window", "window", 1), ("bed", "bed", 1)],
        [("bed", "under", ["window"])],
        seed=1,
    )
    layout, _ = lay(ir)
    (bed,), (window,) = placed(layout, "bed"), placed(layout, "window")
    bb, wb = box_of(bed), box_of(window)
    w = _wall_of(layout, wb)
    assert bb.hi[2] <= wb.lo[2] and bb.overlap(wb, 1 - WALL_AXES[w][0]) > 0 and abs(gap(layout, w, bb)) <= 0.6
    assert wb.hi[2] <= layout.room.dims[2]


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_in_the_corner_next_to_the_desk_is_the_desks_corner(seed):
    # "a plant in the corner next to the desk": the desk leaves a corner free beside it
    ir = scene(
        [("desk", "desk", 1), ("plant", "plant", 1)],
        [("desk", "against", ["wall_left"]), ("plant", "in", ["corner"]), ("plant", "beside", ["desk"])],
        room=("office", (5.0, 5.0, 2.6)),
        seed=seed,
    )
    layout, _ = lay(ir)
    (desk,), (plant,) = placed(layout, "desk"), placed(layout, "plant")
    db, pb = box_of(desk), box_of(plant)
    walls = sorted(WALL_AXES, key=lambda w: gap(layout, w, pb))[:2]
    assert all(gap(layout, w, pb) <= 0.3 for w in walls)  # in a corner
    assert any_side(pb, db)  # and beside the desk
    assert gap(layout, "wall_left", db) <= 0.05


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_free_sofa_leaves_the_corner_for_the_plant_next_to_it(seed):
    ir = scene(
        [("sofa", "sofa", 1), ("plant", "plant", 1)],
        [("plant", "in", ["corner"]), ("plant", "beside", ["sofa"])],
        room=("living room", None),
        seed=seed,
    )
    layout, _ = lay(ir)
    (sofa,), (plant,) = placed(layout, "sofa"), placed(layout, "plant")
    sb, pb = box_of(sofa), box_of(plant)
    walls = sorted(WALL_AXES, key=lambda w: gap(layout, w, pb))[:2]
    assert all(gap(layout, w, pb) <= 0.3 for w in walls)
    assert any_side(pb, sb)


@pytest.mark.parametrize("seed", [0, 1, 2, 3, 4, 5])
def test_a_cat_on_the_cushion_on_the_armchair_lies_on_the_cushion(seed):
    # the cat's box lies inside the armchair's (between its arms, below its backrest's top): that
    # chain of support relations may overlap by box, as the checker allows, as long as no pieces do
    ir = scene(
        [("cushion", "cushion", 1), ("cat", "cat", 1), ("armchair", "armchair", 1)],
        [("cushion", "on", ["armchair"]), ("cat", "on", ["cushion"])],
        room=None,
        seed=seed,
    )
    layout, sink = lay(ir)
    (cat,), (cushion,) = placed(layout, "cat"), placed(layout, "cushion")
    assert on(box_of(cat), box_of(cushion)), (box_of(cat), box_of(cushion))
    assert not any("no free spot" in d.message for d in sink.items)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_sweep_along_a_side_comes_after_every_levels_random_spots(seed):
    # "a cat sleeping in a basket next to the radiator": the radiator, a root, is put beside the
    # cat's likely spot from the first few candidates of `beside`; those must still reach the
    # ground level (the sweep along each side comes last), or the radiator lands far away
    ir = scene(
        [("basket", "basket", 1), ("radiator", "radiator", 1), ("cat", "cat", 1)],
        [("cat", "in", ["basket"]), ("cat", "beside", ["radiator"])],
        room=None,
        seed=seed,
    )
    layout, _ = lay(ir)
    (cat,), (radiator,) = placed(layout, "cat"), placed(layout, "radiator")
    assert any_side(box_of(cat), box_of(radiator)), (box_of(cat), box_of(radiator))


@pytest.mark.parametrize("seed", [1, 2])
def test_a_window_something_waits_for_is_still_set_into_a_wall(seed):
    # "a plant on the stool next to the window": the window is a root the plant waits for; it
    # goes on a wall at its sill, not onto the floor beside the plant's likely spot
    ir = scene(
        [("stool", "stool", 1), ("window", "window", 1), ("plant", "plant", 1)],
        [("plant", "on", ["stool"]), ("plant", "beside", ["window"])],
        seed=seed,
    )
    layout, _ = lay(ir)
    (window,) = placed(layout, "window")
    wb = box_of(window)
    assert abs(gap(layout, _wall_of(layout, wb), wb)) <= 0.2 and wb.lo[2] >= 0.3 and window.static
