"""Stage physics: split a big scene into groups that settle apart — bodies that cannot touch while
settling need not share one MuJoCo model.

MuJoCo 4.0.1 builds, compiles and steps one model in time and memory that grow with the square of
its bodies (every spec edit re-serialises the tree; island discovery keeps a dense tree × tree
matrix: 4,000 free bodies take ~30 s to compile and 64 MB of arena at rest, measured here). So the
settler clusters bodies whose boxes (grown by REACH) overlap, packs whole clusters into groups of
at most GROUP_BODIES dynamic bodies, and settles each group as its own model: linear in the scene.
A static body (pinned, hanging) is copied into every group it touches; it never moves.

A cluster larger than MAX_CLUSTER — 2,500 boxes on one 60 m rug — is broken at its hubs: the
dynamic body that touches the most others is held in place while settling (a rug on the ground
barely moves anyway) and the cluster is split again; what is still too big after that settles its
first MAX_CLUSTER bodies and holds the rest as laid out. Both are reported (`Grouping.held`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..layout.poses import Layout
from .scene import collision_meshes, pose_matrix

REACH = 0.1  # m: farther apart than this, two bodies do not meet while they settle
GROUP_BODIES = 128  # dynamic bodies per MuJoCo model: well below where the quadratic costs show
MAX_CLUSTER = 1000  # dynamic bodies that must settle together in one model (~3 s to compile here)
HUB_DEGREE = 8  # a body touching more bodies than this may be held in place to split its cluster


@dataclass
class Grouping:
    """Index lists into `layout.placed`, one per MuJoCo model, and what was held in place."""

    groups: list[list[int]]
    hubs: list[int] = field(default_factory=list)  # dynamic bodies held in place to split a cluster
    overflow: list[int] = field(default_factory=list)  # dynamic bodies past MAX_CLUSTER, held as laid out

    @property
    def held(self) -> set[int]:
        return set(self.hubs) | set(self.overflow)


def world_boxes(layout: Layout) -> np.ndarray:
    """(n, 2, 3) world boxes of every instance's collision pieces (those are what touch)."""
    out = np.zeros((len(layout.placed), 2, 3))
    cache: dict[int, np.ndarray] = {}
    for i, p in enumerate(layout.placed):
        pts = cache.get(id(p.model))
        if pts is None:
            pts = cache[id(p.model)] = np.vstack([np.asarray(m.vertices, dtype=float) for m in collision_meshes(p)])
        m = pose_matrix(p.position, p.rotation)
        w = pts @ m[:3, :3].T + m[:3, 3]
        out[i] = w.min(axis=0), w.max(axis=0)
    return out


def overlapping_pairs(boxes: np.ndarray, reach: float = REACH) -> list[tuple[int, int]]:
    """Pairs (i < j) whose boxes, grown by `reach`, overlap: a sweep along x, O(n log n + pairs)."""
    lo, hi = boxes[:, 0] - reach / 2, boxes[:, 1] + reach / 2
    order = np.argsort(lo[:, 0], kind="stable")
    pairs: list[tuple[int, int]] = []
    active = np.zeros(0, dtype=np.int64)
    for i in order:
        active = active[hi[active, 0] >= lo[i, 0]]
        hit = active[np.all(lo[i] <= hi[active], axis=1) & np.all(lo[active] <= hi[i], axis=1)]
        pairs.extend((int(min(i, j)), int(max(i, j))) for j in hit)
        active = np.append(active, i)
    return sorted(pairs)


def _clusters(members: list[int], pairs: list[tuple[int, int]]) -> list[list[int]]:
    """Connected components of `members` under `pairs` (union–find), each sorted, in first-index order."""
    parent = {i: i for i in members}

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for a, b in pairs:
        if a in parent and b in parent:
            ra, rb = find(a), find(b)
            if ra != rb:
                parent[max(ra, rb)] = min(ra, rb)
    comps: dict[int, list[int]] = {}
    for i in sorted(members):
        comps.setdefault(find(i), []).append(i)
    return sorted(comps.values(), key=lambda c: c[0])


def plan(layout: Layout, group_bodies: int = GROUP_BODIES, max_cluster: int = MAX_CLUSTER) -> Grouping:
    """The groups to settle `layout` in (one group holding everything when it is small)."""
    dynamic = [i for i, p in enumerate(layout.placed) if not p.static]
    if len(dynamic) <= group_bodies:
        return Grouping([list(range(len(layout.placed)))])
    pairs = overlapping_pairs(world_boxes(layout))
    grouping = Grouping([])
    moving = set(dynamic)
    clusters = _clusters(sorted(moving), pairs)
    while True:  # hold the busiest hub of each oversize cluster until every cluster fits
        big = [c for c in clusters if len(c) > max_cluster]
        if not big:
            break
        split = False
        for c in big:
            members = set(c)
            degree: dict[int, int] = {}
            for a, b in pairs:
                if a in members and b in members:
                    degree[a] = degree.get(a, 0) + 1
                    degree[b] = degree.get(b, 0) + 1
            hub = max(sorted(degree), key=lambda i: degree[i]) if degree else None
            if hub is not None and degree[hub] > HUB_DEGREE:
                moving.discard(hub)
                grouping.hubs.append(hub)
                split = True
            else:  # no hub to break it at: the bodies past the limit keep their laid-out poses
                for i in c[max_cluster:]:
                    moving.discard(i)
                    grouping.overflow.append(i)
        clusters = _clusters(sorted(moving), pairs)
        if not split:
            break
    fixed = [i for i in range(len(layout.placed)) if i not in moving]  # static, hubs and overflow
    touching: dict[int, set[int]] = {}
    for a, b in pairs:
        touching.setdefault(a, set()).add(b)
        touching.setdefault(b, set()).add(a)
    groups, current, count = [], set(), 0
    for c in clusters:
        if count and count + len(c) > group_bodies:
            groups.append(current)
            current, count = set(), 0
        current.update(c)
        count += len(c)
    if current:
        groups.append(current)
    fixed_set = set(fixed)
    out = []
    for g in groups:  # the fixed bodies each group's bodies touch come along, as obstacles
        neighbours = {j for i in g for j in touching.get(i, ()) if j in fixed_set}
        out.append(sorted(g | neighbours))
    grouping.groups = out
    grouping.hubs.sort()
    grouping.overflow.sort()
    return grouping
