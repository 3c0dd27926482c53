"""Stage layout: each relation's docs/architecture.md §5 predicate holds on the laid-out tight boxes, for several
seeds, with the fake catalog and with the embedded one; nothing below ground, no interpenetration."""

from __future__ import annotations

import math

import pytest

from avdt_compiler.layout.boxes import box_of

from fakes import assert_clean, lay, real_catalog, scene

SEEDS = (0, 1, 2, 3)

SCENES = {
    "on": ([("table", "table", 1), ("cup", "cup", 3)], [("cup", "on", "table")]),
    "on_seat": ([("chair", "chair", 1), ("cat", "cat", 1)], [("cat", "on", "chair")]),
    "on_flat": ([("carpet", "carpet", 1), ("table", "table", 1)], [("table", "on", "carpet")]),
    "in": (
        [("table", "table", 1), ("bowl", "bowl", 1), ("apple", "apple", 2)],
        [("bowl", "on", "table"), ("apple", "in", "bowl")],
    ),
    "in_dense": ([("carton", "carton", 1), ("egg", "egg", 12)], [("egg", "in", "carton")]),
    "in_slender": ([("vase", "vase", 1), ("flower", "flower", 4)], [("flower", "in", "vase")]),
    "under": ([("table", "table", 1), ("dog", "dog", 1)], [("dog", "under", "table")]),
    "above": ([("counter", "counter", 1), ("lamp", "lamp", 2)], [("lamp", "above", "counter")]),
    "left_of": ([("desk", "desk", 1), ("chair", "chair", 1)], [("chair", "left_of", "desk")]),
    "right_of": ([("desk", "desk", 1), ("chair", "chair", 1)], [("chair", "right_of", "desk")]),
    "in_front_of": ([("counter", "counter", 1), ("chair", "chair", 3)], [("chair", "in_front_of", "counter")]),
    "behind": ([("sofa", "sofa", 1), ("shelf", "shelf", 1)], [("shelf", "behind", "sofa")]),
    "beside": ([("bed", "bed", 1), ("box", "box", 3)], [("box", "beside", "bed")]),
    "around": ([("fire pit", "fire pit", 1), ("stone", "stone", 8)], [("stone", "around", "fire pit")]),
    "between": (
        [("bed", "bed", 1), ("wardrobe", "wardrobe", 1), ("mirror", "mirror", 1)],
        [("mirror", "between", "bed", "wardrobe")],
    ),
}

# The embedded catalog's own shapes (a vessel bowl, a seat at 54 %, a shade lamp, …).
REAL = ("on", "on_seat", "in", "in_dense", "under", "above", "left_of", "in_front_of", "beside", "around", "between")


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("name", sorted(SCENES))
def test_relation_holds_with_the_fake_catalog(name, seed):
    objs, rels = SCENES[name]
    layout, graph, sink = lay(scene(objs, rels), seed=seed)
    assert_clean(layout, graph, sink)


@pytest.mark.parametrize("seed", SEEDS[:2])
@pytest.mark.parametrize("name", REAL)
def test_relation_holds_with_the_embedded_catalog(name, seed):
    objs, rels = SCENES[name]
    layout, graph, sink = lay(scene(objs, rels), seed=seed, catalog=real_catalog())
    assert_clean(layout, graph, sink)


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("relation", ("in_front_of", "behind", "left_of"))
def test_one_side_of_two_landmarks_holds_for_both(relation, seed):
    """ "A dog is lying in front of the sofa and the chair": the second landmark stands beside the
    first, so that one spot is on that side of both."""
    objs = [("sofa", "sofa", 1), ("chair", "chair", 1), ("dog", "dog", 1)]
    layout, graph, sink = lay(scene(objs, [("dog", relation, "sofa"), ("dog", relation, "chair")]), seed=seed)
    assert_clean(layout, graph, sink)


def test_side_dependents_face_their_supporter():
    """Rotation heuristic: a chair left of the desk turns its front (−Y at yaw 0) towards +X."""
    for seed in SEEDS:
        layout, _, _ = lay(
            scene([("desk", "desk", 1), ("chair", "chair", 1)], [("chair", "left_of", "desk")]), seed=seed
        )
        w, _, _, z = layout.by_key()["chair#1"].rotation
        yaw = math.degrees(2 * math.atan2(z, w))
        assert abs(yaw - 90.0) <= 15.0 + 1e-6  # facing +X, plus at most c_r of jitter


def test_jitter_zero_aligns_and_distance_grows_with_the_dependent():
    """c_r = 0 removes the untidiness; the distance heuristic puts a big dependent further away."""
    layout, _, _ = lay(scene([("desk", "desk", 1), ("chair", "chair", 1)], [("chair", "left_of", "desk")], jitter=0.0))
    w, _, _, z = layout.by_key()["chair#1"].rotation
    assert abs(math.degrees(2 * math.atan2(z, w)) - 90.0) < 1e-6

    def gap(noun, seed):
        layout, _, _ = lay(scene([("cup", "cup", 1), ("d", noun, 1)], [("d", "left_of", "cup")], jitter=0.0), seed=seed)
        by = layout.by_key()
        return box_of(by["cup#1"]).lo[0] - box_of(by["d#1"]).hi[0]

    assert min(gap("wardrobe", s) for s in SEEDS) > max(gap("spoon", s) for s in SEEDS)


def test_in_gets_a_random_3d_rotation_when_there_is_room():
    layout, graph, sink = lay(
        scene([("basket", "basket", 1), ("apple", "apple", 1)], [("apple", "in", "basket")]), seed=3
    )
    assert_clean(layout, graph, sink)
    w, x, y, z = layout.by_key()["apple#1"].rotation
    assert abs(x) + abs(y) > 1e-3  # tilted, not only turned about Z


def test_a_spoon_too_long_to_lie_in_a_jar_stands_in_it():
    for seed in SEEDS:
        layout, graph, sink = lay(
            scene([("jar", "jar", 1), ("spoon", "spoon", 1)], [("spoon", "in", "jar")]), seed=seed
        )
        assert_clean(layout, graph, sink)
        box = box_of(layout.by_key()["spoon#1"])
        assert box.size(2) > 0.15  # on its end, not lying across the rim
