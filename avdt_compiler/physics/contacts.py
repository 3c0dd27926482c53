"""Stage physics: who touches whom in a MuJoCo state — for overlaps the layout meant and for telling
an object that fell off its supporter from one that merely sank onto it."""

from __future__ import annotations

import numpy as np

from ..layout.poses import Layout
from .scene import BuiltScene, collision_meshes, pose_matrix

GROUND = "(ground)"
TOUCH = 0.001  # m: contacts closer than this count as touching
MEANT_OVERLAP = 0.02  # m: a deeper overlap of two things in one container is the layout's intent


def body_keys(model, built: BuiltScene) -> np.ndarray:
    """Instance key per body id (the world, holding the ground, is GROUND)."""
    keys = np.empty(model.nbody, dtype=object)
    keys[0] = GROUND
    for key, name in built.names.items():
        keys[model.body(name).id] = key
    return keys


def pair_depths(model, data, keys: np.ndarray) -> dict[tuple[str, str], float]:
    """The smallest contact distance per pair of instances in contact (negative: overlap)."""
    n = data.ncon
    if n == 0:
        return {}
    bodies = model.geom_bodyid[np.asarray(data.contact.geom[:n])]
    dist = np.asarray(data.contact.dist[:n], dtype=np.float64)
    out: dict[tuple[str, str], float] = {}
    for (b1, b2), d in zip(bodies.tolist(), dist.tolist()):
        pair = tuple(sorted((keys[b1], keys[b2])))
        if d < out.get(pair, np.inf):
            out[pair] = d
    return out


def touching(depths: dict[tuple[str, str], float], within: float = TOUCH) -> dict[str, set[str]]:
    """For every instance, the instances (or GROUND) it touches, or comes closer to than `within`."""
    out: dict[str, set[str]] = {}
    for (a, b), d in depths.items():
        if d < within:
            out.setdefault(a, set()).add(b)
            out.setdefault(b, set()).add(a)
    return out


def meant_overlaps(layout: Layout, depths: dict[tuple[str, str], float], dynamic: set[str]) -> list[tuple[str, str]]:
    """Pairs laid out deep inside each other on purpose, which are excluded from colliding with
    each other: physics would push them apart and out of place.

    * two things within one container (a bunch of flowers in a vase; measured: flowers overlapping
      by 7 cm rose 9 cm out of the vase);
    * one thing held inside another that is solid to the physics (a duck in a pond, a dog in its
      kennel: measured, the kennel and the dog flew 1.3 and 2.6 m apart). Without the pair's
      contacts the inner one can sink no lower than the outer one's own support, so it stays in.
    """
    deep = [
        (a, b)
        for (a, b), d in depths.items()
        if d < -MEANT_OVERLAP and (a in dynamic or b in dynamic) and GROUND not in (a, b)
    ]
    if not deep:
        return []
    boxes = {p.key: world_box(p) for p in layout.placed}
    containers = [boxes[p.key] for p in layout.placed if p.model.kind.container]

    def siblings(a, b) -> bool:
        return a in dynamic and b in dynamic and any(_holds(c, boxes[a]) and _holds(c, boxes[b]) for c in containers)

    return [(a, b) for a, b in deep if siblings(a, b) or _holds(boxes[a], boxes[b]) or _holds(boxes[b], boxes[a])]


def world_box(placed) -> tuple[np.ndarray, np.ndarray]:
    m = pose_matrix(placed.position, placed.rotation)
    pts = np.vstack([np.asarray(mesh.vertices) @ m[:3, :3].T + m[:3, 3] for mesh in collision_meshes(placed)])
    return pts.min(axis=0), pts.max(axis=0)


def _holds(container, box) -> bool:
    """Does the container's box hold this box: its centre over the container, its bottom inside?"""
    (clo, chi), (lo, hi) = container, box
    centre = (lo + hi) / 2.0
    return bool(clo[0] <= centre[0] <= chi[0] and clo[1] <= centre[1] <= chi[1] and clo[2] - 0.01 <= lo[2] <= chi[2])
