"""Stage layout in a room (docs/architecture.md §13, §14): part ids as supporters, inside the interior, the
door's clear zone, window openings, furniture with a back against a free wall, growth, and the
against / facing relations. Scenes are IR objects (the .scene and English sides produce the same IR)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.ir import Relation, Room, SceneIR, SceneObject, Settings
from avdt_compiler.layout.boxes import box_of
from avdt_compiler.layout.room import WALL_AXES
from avdt_compiler.layout.room_rules import zone_of
from avdt_compiler.options import Options
from avdt_compiler.pipeline import Context, to_layout

OPENINGS = ("window", "door")


def scene(objects, relations, room=("bedroom", None), seed=1) -> SceneIR:
    return SceneIR(
        settings=Settings(seed=seed),
        room=None if room is None else Room(noun=room[0], dims=room[1]),
        objects=[SceneObject(id=i, noun=n, count=c) for i, n, c in objects],
        relations=[Relation(dependent=d, relation=r, supporters=s) for d, r, s in relations],
    )


def lay(ir: SceneIR, physics: bool = False):
    sink = Sink(Source("room.scene", ""))
    return to_layout(ir, sink, Context(options=Options(physics=physics))), sink


def placed(layout, obj: str):
    return [p for p in layout.placed if p.instance.object_id == obj]


def front(p) -> np.ndarray:
    w, x, y, z = p.rotation
    yaw = 2 * math.atan2(z, w)
    return np.array([math.sin(yaw), -math.cos(yaw)])


def inward(wall: str) -> np.ndarray:
    axis, sign = WALL_AXES[wall]
    n = np.zeros(2)
    n[axis] = -sign
    return n


def gap(layout, wall: str, b) -> float:
    axis, sign = WALL_AXES[wall]
    plane = sign * layout.room.dims[axis] / 2
    return plane - b.hi[axis] if sign > 0 else b.lo[axis] - plane


def inside(layout, p) -> bool:
    b = box_of(p)
    W, D, H = layout.room.dims
    sunk = 0.25 if p.model.kind.name in OPENINGS else 0.0
    return (
        b.lo[0] >= -W / 2 - sunk - 1e-6
        and b.hi[0] <= W / 2 + sunk + 1e-6
        and b.lo[1] >= -D / 2 - sunk - 1e-6
        and b.hi[1] <= D / 2 + sunk + 1e-6
        and b.lo[2] >= -1e-6
        and b.hi[2] <= H + 1e-6
    )


BEDROOM = scene(
    [
        ("bed", "bed", 1),
        ("wardrobe", "wardrobe", 1),
        ("window", "window", 1),
        ("door", "door", 1),
        ("picture", "picture", 1),
        ("lamp", "pendant lamp", 1),
        ("plant", "plant", 1),
        ("desk", "desk", 1),
        ("chair", "chair", 1),
        ("sofa", "sofa", 1),
    ],
    [
        ("bed", "against", ["wall_back"]),
        ("wardrobe", "against", ["wall_left"]),
        ("window", "on", ["wall_right"]),
        ("door", "on", ["wall"]),
        ("picture", "on", ["wall"]),
        ("picture", "above", ["bed"]),
        ("lamp", "on", ["ceiling"]),
        ("plant", "in", ["corner"]),
        ("desk", "under", ["window"]),
        ("chair", "facing", ["desk"]),
    ],
    room=("bedroom", (4.0, 4.0, 2.7)),
)


@pytest.fixture(scope="module")
def bedroom():
    return lay(BEDROOM)


def test_the_room_frame_and_everything_inside_it(bedroom):
    layout, _ = bedroom
    W, D, H = layout.room.dims  # the text's 4 × 4 m, grown at most twice where it is too small
    assert 4.0 <= W <= 8.0 and 4.0 <= D <= 8.0 and H == 2.7
    assert all(inside(layout, p) for p in layout.placed)


def test_against_a_wall_touches_it_with_the_back(bedroom):
    layout, _ = bedroom
    for obj, wall in (("bed", "wall_back"), ("wardrobe", "wall_left")):
        (p,) = placed(layout, obj)
        assert 0.0 <= gap(layout, wall, box_of(p)) <= 0.05
        assert front(p) @ inward(wall) >= math.cos(math.radians(35))


def test_mounted_and_set_into_walls(bedroom):
    layout, _ = bedroom
    (window,) = placed(layout, "window")
    b = box_of(window)
    assert abs(gap(layout, "wall_right", b)) <= 0.2 and abs(b.lo[2] - 0.9) < 0.05 and window.static
    (door,) = placed(layout, "door")
    d = box_of(door)
    wall = layout.room.nearest_wall(d.lo, d.hi)
    assert abs(gap(layout, wall, d)) <= 0.2 and d.lo[2] <= 0.01 and door.static
    (picture,) = placed(layout, "picture")
    pb, (bed,) = box_of(picture), placed(layout, "bed")
    assert abs(gap(layout, "wall_back", pb)) <= 0.05 and pb.lo[2] >= box_of(bed).hi[2] + 0.05 and picture.static
    assert front(picture) @ inward("wall_back") > 0.99


def test_ceiling_corner_and_under_the_window(bedroom):
    layout, _ = bedroom
    (lamp,) = placed(layout, "lamp")
    assert abs(box_of(lamp).hi[2] - 2.7) <= 0.05 and lamp.static
    (plant,) = placed(layout, "plant")
    pb = box_of(plant)
    assert any(
        all(0 <= gap(layout, w, pb) <= 0.3 for w in pair)
        for pair in (
            ("wall_back", "wall_left"),
            ("wall_back", "wall_right"),
            ("wall_front", "wall_left"),
            ("wall_front", "wall_right"),
        )
    )
    (desk,), (window,) = placed(layout, "desk"), placed(layout, "window")
    db, wb = box_of(desk), box_of(window)
    assert db.hi[2] <= wb.lo[2] and db.overlap(wb, 1) > 0 and gap(layout, "wall_right", db) <= 0.6


def test_facing_turns_the_chair_to_the_desk(bedroom):
    layout, _ = bedroom
    (chair,), (desk,) = placed(layout, "chair"), placed(layout, "desk")
    to = np.array(box_of(desk).c[:2]) - np.array(box_of(chair).c[:2])
    assert front(chair) @ (to / np.linalg.norm(to)) >= math.cos(math.radians(25))


def test_free_furniture_with_a_back_stands_against_a_free_wall(bedroom):
    layout, _ = bedroom
    (sofa,) = placed(layout, "sofa")
    b = box_of(sofa)
    # some wall has its back (in a corner the nearest wall may be the one beside it)
    assert any(
        0.0 <= gap(layout, wall, b) <= 0.05 and front(sofa) @ inward(wall) >= math.cos(math.radians(35))
        for wall in WALL_AXES
    )


def test_the_door_zone_is_kept_clear(bedroom):
    layout, _ = bedroom
    (door_op,) = [o for o in layout.room.openings if o.kind == "door"]
    lo, hi = zone_of(layout.room, door_op)
    for p in layout.placed:
        if p.model.kind.name in OPENINGS:
            continue
        b = box_of(p)
        assert not all(min(hi[a], b.hi[a]) - max(lo[a], b.lo[a]) > 0.02 for a in range(3)), p.key


def test_an_unspecific_wall_is_the_same_for_every_instance_and_depends_on_the_seed():
    walls = set()
    for seed in range(6):
        ir = scene([("poster", "picture", 3)], [("poster", "on", ["wall"])], seed=seed)
        layout, _ = lay(ir)
        got = {layout.room.nearest_wall(box_of(p).lo, box_of(p).hi) for p in layout.placed}
        assert len(got) == 1 and "wall_front" not in got
        walls |= got
    assert len(walls) > 1


def test_against_and_facing_between_objects_outdoors():
    ir = scene(
        [("fence", "fence", 1), ("bicycle", "bicycle", 1), ("tv", "television", 1), ("sofa", "sofa", 1)],
        [("bicycle", "against", ["fence"]), ("sofa", "facing", ["tv"])],
        room=None,
    )
    layout, _ = lay(ir)
    assert layout.room is None
    (fence,), (bike,) = placed(layout, "fence"), placed(layout, "bicycle")
    fb, bb = box_of(fence), box_of(bike)
    touching = any(
        -0.02 <= g <= 0.05 for g in (fb.lo[0] - bb.hi[0], bb.lo[0] - fb.hi[0], fb.lo[1] - bb.hi[1], bb.lo[1] - fb.hi[1])
    )
    away = np.array(bb.c[:2]) - np.array(fb.c[:2])
    assert touching and front(bike) @ (away / np.linalg.norm(away)) >= math.cos(math.radians(60))
    (tv,), (sofa,) = placed(layout, "tv"), placed(layout, "sofa")
    to = np.array(box_of(tv).c[:2]) - np.array(box_of(sofa).c[:2])
    assert front(sofa) @ (to / np.linalg.norm(to)) >= math.cos(math.radians(25))
    assert 1.8 <= float(np.linalg.norm(to)) <= 3.2  # a natural viewing distance


def test_a_room_too_small_for_its_contents_grows_with_a_warning():
    ir = scene([("bed", "bed", 3), ("wardrobe", "wardrobe", 2)], [], room=("bedroom", (2.5, 2.5, 2.5)))
    layout, sink = lay(ir)
    W, D, H = layout.room.dims
    assert 2.5 < W <= 5.0 and W == D and H == 2.5
    assert any(d.code == "layout-room-grown" for d in sink.warnings)
    assert all(inside(layout, p) for p in layout.placed)


def test_a_between_at_one_wall_with_no_room_for_its_middle_grows_the_room():
    """Two beds against the back wall with a nightstand between them and a window in the right
    wall (its opening keeps the second bed from the corner): the beds stood 0.4 m apart and the
    nightstand went elsewhere with a warning; the room grows along the back wall instead."""
    objs = [("bed", "bed", 1), ("bed_2", "bed", 1), ("nightstand", "nightstand", 1), ("window", "window", 1)]
    rels = [
        ("bed", "against", ["wall_back"]),
        ("bed_2", "against", ["wall_back"]),
        ("nightstand", "between", ["bed", "bed_2"]),
        ("window", "on", ["wall_right"]),
    ]
    layout, sink = lay(scene(objs, rels, room=("hotel room", None), seed=0))
    assert not [d for d in sink.warnings if d.code == "layout-no-free-spot"], [d.message for d in sink.warnings]
    b = {p.instance.object_id: box_of(p) for p in layout.placed}
    stand = b["nightstand"]
    left, right = sorted((b["bed"], b["bed_2"]), key=lambda x: x.c[0])
    assert left.hi[0] <= stand.lo[0] + 0.02 and stand.hi[0] <= right.lo[0] + 0.02


def test_a_room_that_fits_does_not_grow():
    layout, sink = lay(scene([("bed", "bed", 1)], [], room=("bedroom", (4.0, 3.5, 2.6))))
    assert layout.room.dims == (4.0, 3.5, 2.6) and not any(d.code == "layout-room-grown" for d in sink.warnings)


def test_a_part_id_alone_makes_a_room_and_a_scene_without_parts_has_none():
    layout, _ = lay(scene([("shelf", "wall shelf", 1)], [("shelf", "on", ["wall_left"])], room=None))
    assert layout.room is not None and layout.room.noun == "room"
    layout, _ = lay(scene([("table", "table", 1)], [], room=None))
    assert layout.room is None


KINDS = ["bed", "sofa", "wardrobe", "desk", "chair", "table", "plant", "floor lamp", "bookcase", "armchair", "box"]
PARTS = ["wall", "wall_back", "wall_left", "wall_right", "corner", "corner_front_left"]
RELS = ["against", "beside", "in", "on"]


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    dims=st.tuples(st.floats(2.5, 6.0), st.floats(2.5, 6.0), st.floats(2.4, 3.2)),
    things=st.lists(
        st.tuples(st.sampled_from(KINDS), st.sampled_from(RELS), st.sampled_from(PARTS)), min_size=1, max_size=7
    ),
    door=st.booleans(),
    seed=st.integers(0, 50),
)
def test_the_layout_never_leaves_the_interior(dims, things, door, seed):
    objects = [(f"o{i}", k, 1) for i, (k, _, _) in enumerate(things)]
    relations = [(f"o{i}", r if not p.startswith("corner") else "in", [p]) for i, (_, r, p) in enumerate(things)]
    if door:
        objects.append(("door", "door", 1))
        relations.append(("door", "on", ["wall"]))
    layout, _ = lay(scene(objects, relations, room=("room", dims), seed=seed))
    assert all(inside(layout, p) for p in layout.placed)


def test_free_roots_are_reachable_and_what_is_not_is_warned(bedroom):
    """The free sofa moves rather than box anything in; what the text itself pins into a corner
    and stays out of reach is named in a warning (never silence)."""
    layout, sink = bedroom
    named = {r.dependent for r in BEDROOM.relations}
    for d in sink.warnings:
        if d.code == "layout-unreachable":
            assert any(f"'{obj}'" in d.message for obj in named), d.message
    (door_op,) = [o for o in layout.room.openings if o.kind == "door"]
    assert door_op.wall in WALL_AXES  # the flood starts from a real door


def test_a_boxed_in_root_is_reported_or_moved():
    """Six wardrobes fill a small room's walls; a free armchair must still be reachable, and what is
    not is a warning (never silence)."""
    ir = scene(
        [("door", "door", 1), ("wardrobe", "wardrobe", 6), ("armchair", "armchair", 1)],
        [("door", "on", ["wall_front"]), ("wardrobe", "against", ["wall"])],
        room=("room", (3.5, 3.5, 2.5)),
    )
    layout, sink = lay(ir)
    from avdt_compiler.layout.room_reach import PATH

    assert PATH == 0.6
    blocked = [d for d in sink.warnings if d.code == "layout-unreachable"]
    (chair,) = placed(layout, "armchair")
    assert inside(layout, chair)
    assert not any("armchair" in d.message for d in blocked)
