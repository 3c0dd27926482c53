"""Stage layout: where a dependent can rest — the ground, a supporter's holding surface (its top:
a table top, a chair seat, a mattress) or a container's inner floor (inside) — as a region in the
supporter's own frame plus the solid pieces that rise above it (a backrest, a bowl's wall)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .geometry import Piece

INSET = 0.005  # keep resting footprints 5 mm inside the supporter's outline: no overhang, no fall
SNAP = 0.025  # a collision piece whose top is this close to the nominal level is the real surface
# Support modes; TOP and INSIDE are the `support` kinds of RelationSpec that rest on these regions.
TOP, INSIDE = "top", "inside"


@dataclass
class Support:
    """A level that things rest on; `host` is the supporting body's key (None for the ground)."""

    mode: str  # "ground" | TOP | INSIDE | "air"
    z: float
    host: str | None = None
    rim: float | None = None  # INSIDE: the container's top; contents start below it
    rot: np.ndarray | None = None  # the host's frame
    pos: np.ndarray | None = None
    lo2: np.ndarray | None = None  # region in the host frame
    hi2: np.ndarray | None = None
    blockers: list[Piece] = field(default_factory=list)  # world pieces rising above the level
    peaked: bool = False  # the band along a ridge (a gable roof): what stands there is held in place

    @property
    def bounded(self) -> bool:
        return self.lo2 is not None

    def to_world(self, xy) -> np.ndarray:
        return self.rot[:2, :2] @ np.asarray(xy, dtype=float) + self.pos[:2]

    def carries_pose(self, geom, rot, pos, fit: str = "full") -> bool:
        """Does a model turned by `rot` at `pos` rest inside the region (`full`), or its centre over
        it (`centre`)? Measured exactly in the host frame: the world box of a turned egg in a turned
        carton would be too large twice over."""
        if not self.bounded or fit == "none":
            return True
        lo, hi = geom.box(self.rot.T @ rot)
        origin = self.rot.T @ (np.asarray(pos) - self.pos)
        return self._inside(origin[:2] + lo[:2], origin[:2] + hi[:2], fit)

    def _inside(self, llo, lhi, fit: str) -> bool:
        # in Python floats: the same comparisons as numpy's, without its per-call cost (hot: every candidate)
        (x0, y0), (x1, y1) = self.lo2.tolist(), self.hi2.tolist()
        if fit == "centre":
            cx, cy = ((llo + lhi) / 2).tolist()
            return x0 <= cx <= x1 and y0 <= cy <= y1
        (a0, b0), (a1, b1) = llo.tolist(), lhi.tolist()
        return a0 >= x0 - 1e-9 and b0 >= y0 - 1e-9 and a1 <= x1 + 1e-9 and b1 <= y1 + 1e-9

    def sample(self, rng, half) -> np.ndarray | None:
        """A random world point for a box centre whose host-frame half extents are `half`, such that
        the box stays inside the region; None when it cannot fit."""
        lo, hi = self.lo2 + half, self.hi2 - half
        if np.any(lo > hi + 1e-9):
            return None
        return self.to_world([rng.uniform(lo[0], max(lo[0], hi[0])), rng.uniform(lo[1], max(lo[1], hi[1]))])

    def lattice(self, half, gap: float = 0.002) -> list[np.ndarray]:
        """Box centres packed row by row over the region, spread out to its edges (dense fallback
        after random tries). Where only one fits across, the middle and both edges are offered:
        an armchair at one end of a rug leaves the other end for the second one."""
        step = 2 * half + gap
        lo, hi = self.lo2 + half, self.hi2 - half
        if np.any(lo > hi + 1e-9):
            return []
        counts = np.minimum(np.floor((hi - lo) / step + 1e-9).astype(int) + 1, 64)
        axes = [
            np.linspace(lo[k], hi[k], counts[k])
            if counts[k] > 1
            else np.array(sorted({float((lo[k] + hi[k]) / 2), float(lo[k]), float(hi[k])}))
            for k in (0, 1)
        ]
        return [self.to_world([x, y]) for y in axes[1] for x in axes[0]]


GROUND = Support("ground", 0.0)


def _snap(level: float, pieces, centre) -> float:
    """The top of the piece nearest the nominal level that lies under the region's centre (a seat
    cushion, a bowl's floor); the nominal level when none is that close."""
    tops = [float(p.hi[2]) for p in pieces if abs(p.hi[2] - level) <= SNAP and _covers(p, centre)]
    return max(tops) if tops else level


def _covers(piece, centre) -> bool:
    return bool(piece.lo[0] <= centre[0] <= piece.hi[0] and piece.lo[1] <= centre[1] <= piece.hi[1])


def _region(body, mode: str, level_local: float, rim_world: float | None, plateau: float | None = None) -> Support:
    """`plateau`: the share of the footprint that is level (a hill's top); its slopes hold nothing."""
    g = body.geom
    centre = (g.lo[:2] + g.hi[:2]) / 2
    lo2, hi2 = g.lo[:2] + INSET, g.hi[:2] - INSET
    if plateau is not None:
        half = 0.5 * plateau * (g.hi[:2] - g.lo[:2])
        lo2, hi2 = centre - half + INSET, centre + half - INSET
    level_local = _snap(level_local, g.pieces, centre)
    # A piece over the region's centre that rises above the level is the body itself (a solid
    # placeholder box, one merged hull): it cannot be a wall, so it does not block.
    rising = [p for p in g.pieces if p.hi[2] > level_local + 0.01 and not _covers(p, centre)]
    return Support(
        mode,
        float(body.pos[2] + level_local),
        body.key,
        rim_world,
        body.rot,
        body.pos,
        lo2,
        hi2,
        [p.moved(body.rot, body.pos) for p in rising],
    )


def surface_of(body) -> Support:
    """The holding surface of `body` (TOP): Kind.surface_height × h, else its top — or, when the
    top under its centre is a ridge (a gable roof, below its chimney), the band along the ridge."""
    if not body.upright:
        return _flat_top(body, TOP)
    g, frac = body.geom, body.kind.surface_height
    if frac is None and body.kind.plateau is None:
        ridge = _ridge(g)
        if ridge is not None:
            level, lo2, hi2 = ridge
            sup = _region(body, TOP, level, None)
            sup.lo2, sup.hi2 = np.maximum(sup.lo2, lo2 + INSET), np.minimum(sup.hi2, hi2 - INSET)
            sup.peaked = True
            return sup
    level = g.hi[2] if frac is None else g.lo[2] + frac * g.size[2]
    return _region(body, TOP, float(level), None, body.kind.plateau)


RIDGE_DROP = 0.12  # the band along a ridge: where the roof lies at most this far below it
RIDGE_GRID = 161  # samples per axis of a piece's footprint (once per model: a house of 9 m, every 6 cm)


def _ridge(g):
    """(level, lo2, hi2) of the band along the top of the highest piece over the model's centre,
    when that top is a ridge (its band covers less than half the piece's footprint), else None.
    Cached on the geometry."""
    got = getattr(g, "_ridge", False)
    if got is not False:
        return got
    got = None
    centre = (g.lo[:2] + g.hi[:2]) / 2
    under = [p for p in g.pieces if _covers(p, centre) and p.hi[2] > g.lo[2] + 0.5 * g.size[2]]
    if under:
        p = max(under, key=lambda q: float(q.hi[2]))
        planes = p.planes
        up = planes[planes[:, 2] > 1e-6]
        if len(up):
            xs = np.linspace(p.lo[0], p.hi[0], RIDGE_GRID)
            ys = np.linspace(p.lo[1], p.hi[1], RIDGE_GRID)
            X, Y = np.meshgrid(xs, ys)
            pts = np.column_stack([X.ravel(), Y.ravel()])
            tops = ((-up[:, 3][None, :] - pts @ up[:, :2].T) / up[:, 2][None, :]).min(axis=1)
            band = tops >= float(p.hi[2]) - RIDGE_DROP
            if 0 < band.sum() < 0.5 * len(pts):
                lo2, hi2 = pts[band].min(0), pts[band].max(0)
                got = (float(p.hi[2]), lo2, hi2)
    g._ridge = got
    return got


def cavity_of(body) -> Support:
    """The inner floor of `body` (INSIDE): Kind.inner_floor × h above its bottom, below its rim."""
    if not body.upright:
        return _flat_top(body, INSIDE, floor=True)
    g = body.geom
    level = g.lo[2] + body.kind.inner_floor * g.size[2]
    return _region(body, INSIDE, float(level), float(body.hi[2]))


def _flat_top(body, mode: str, floor: bool = False) -> Support:
    """A tumbled body (an apple in a bowl) holds things on its world box, in world axes."""
    eye = np.eye(3)
    z = float(body.lo[2] if floor else body.hi[2])
    return Support(
        mode,
        z,
        body.key,
        float(body.hi[2]) if floor else None,
        eye,
        np.zeros(3),
        np.asarray(body.lo[:2]) + INSET,
        np.asarray(body.hi[:2]) - INSET,
        [],
    )


def under_spots(body, dep_half, dep_height: float, n: int = 7):
    """Spots under `body` for a dependent of host-frame half extents `dep_half` and height
    `dep_height`, each with the lift `body` needs so nothing of it is in the way, least lift
    first, central spots first among equals: [(local xy, lift)]."""
    g = body.geom
    centre = (g.lo[:2] + g.hi[:2]) / 2
    spots = []
    for fx in np.linspace(-0.5, 0.5, n):
        for fy in np.linspace(-0.5, 0.5, n):
            xy = centre + np.array([fx, fy]) * g.size[:2] * 0.9
            lo, hi = xy - dep_half, xy + dep_half
            lift = 0.0
            for p in g.pieces:
                if p.lo[0] < hi[0] and p.hi[0] > lo[0] and p.lo[1] < hi[1] and p.hi[1] > lo[1]:
                    lift = max(lift, dep_height + 0.004 - float(p.lo[2] - g.lo[2]))
            spots.append((round(lift, 4), abs(fx) + abs(fy), xy))
    spots.sort(key=lambda s: (s[0], s[1]))
    return [(xy, lift) for lift, _, xy in spots]
