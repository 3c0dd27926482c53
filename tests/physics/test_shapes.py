"""Stage physics: boxes and spheres among the collision pieces become MuJoCo primitives."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from avdt_compiler.physics.scene import body_names, pose_matrix
from avdt_compiler.physics.shapes import classify


def test_a_rotated_box_is_a_box_with_the_same_corners():
    mesh = trimesh.creation.box(extents=(0.3, 0.2, 0.1))
    t = trimesh.transformations.rotation_matrix(0.4, (1, 2, 3))
    t[:3, 3] = (1.0, 2.0, 3.0)
    mesh.apply_transform(t)
    shape = classify(mesh)
    assert shape.kind == "box"
    assert np.allclose(sorted(shape.size), (0.05, 0.1, 0.15)) and abs(shape.volume - 0.006) < 1e-9
    m = pose_matrix(shape.pos, shape.quat)
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
    corners = (signs * shape.size) @ m[:3, :3].T + m[:3, 3]
    for c in corners:
        assert np.linalg.norm(mesh.vertices - c, axis=1).min() < 1e-9


def test_spheres_and_general_meshes():
    ico = trimesh.creation.icosphere(subdivisions=2, radius=0.04)
    ico.apply_translation((0, 0, 0.04))
    s = classify(ico)
    assert s.kind == "sphere" and abs(s.size[0] - 0.04) < 1e-3 and np.allclose(s.pos, (0, 0, 0.04))
    assert classify(trimesh.creation.cylinder(radius=0.1, height=0.02)).kind == "mesh"
    # a cylinder's rim vertices are all equidistant from its centre: still not a sphere
    assert classify(trimesh.creation.cylinder(radius=0.3, height=0.06, sections=24)).kind == "mesh"
    assert classify(trimesh.creation.cylinder(radius=0.1, height=0.2 * 2**0.5, sections=32)).kind == "mesh"
    assert classify(trimesh.creation.uv_sphere(radius=0.1)).kind == "sphere"
    squashed = trimesh.creation.icosphere(subdivisions=2, radius=0.04)
    squashed.apply_scale((1.0, 1.0, 0.6))  # an ellipsoid is not a sphere
    assert classify(squashed).kind == "mesh"
    sheared = trimesh.creation.box(extents=(1, 1, 1))
    sheared.vertices[:, 0] += 0.3 * sheared.vertices[:, 2]  # eight corners, not a box
    assert classify(sheared).kind == "mesh"


def test_mesh_volume_never_zero_and_cache_by_content():
    flat = trimesh.Trimesh(vertices=[[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces=[[0, 1, 2]], process=False)
    assert classify(flat).volume > 0
    cache = {}
    a, b = trimesh.creation.cylinder(radius=0.1, height=0.02), trimesh.creation.cylinder(radius=0.1, height=0.02)
    assert classify(a, cache) is classify(b, cache) and len(cache) == 1


def test_body_names_are_sanitised_and_unique():
    names = body_names(["apple#1", "apple#2", "apple_2#1", "coffee table#1", "world#1", "ground"])
    assert names["apple#2"] == "apple_2" and names["coffee table#1"] == "coffee_table_1"
    assert len(set(names.values())) == len(names) and "ground" not in names.values()


def test_mesh_pieces_carry_their_volume_and_centre_of_mass():
    cone = trimesh.creation.cone(radius=0.2, height=0.5, sections=32)
    cone.apply_translation((0.1, -0.2, 0.3))
    s = classify(cone)
    assert s.kind == "mesh"
    assert abs(s.volume - cone.volume) < 1e-9 and np.allclose(s.centroid, cone.center_mass, atol=1e-9)


def test_flat_and_thin_pieces_become_thin_boxes_mujoco_can_use():
    quad = trimesh.Trimesh(
        vertices=[[0, 0, 0.5], [0.3, 0, 0.5], [0.3, 0, 0.8], [0, 0, 0.8]], faces=[[0, 1, 2], [0, 2, 3]], process=False
    )  # a canvas in the XZ plane
    s = classify(quad)
    assert s.kind == "box" and np.allclose(sorted(s.size), (0.0005, 0.15, 0.15)) and np.allclose(s.pos, (0.15, 0, 0.65))
    wire = trimesh.Trimesh(
        vertices=[[0, 0, 0], [0, 0, 0], [0, 0, 0], [1, 1, 1]], faces=[[0, 1, 2], [0, 1, 3]], process=False
    )
    rod = classify(wire)
    assert rod.kind == "box" and max(rod.size) == pytest.approx(3**0.5 / 2) and min(rod.size) == pytest.approx(0.0005)
