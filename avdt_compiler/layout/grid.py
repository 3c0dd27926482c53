"""Stage layout: a uniform hash grid on XY over the placed boxes, so a candidate is tested against
its neighbours only (near-linear layout cost instead of all-pairs checks)."""

from __future__ import annotations

import math

MAX_CELLS = 4096  # a body covering more cells than this (a 100 m field) is kept in a short list


class Grid:
    def __init__(self, cell: float) -> None:
        self.cell = max(cell, 1e-3)
        self.cells: dict[tuple[int, int], list[str]] = {}
        self.big: list[str] = []
        self.boxes: dict[str, tuple] = {}  # key → (lo, hi) world box
        self._where: dict[str, list[tuple[int, int]] | None] = {}
        self._ext: list[float] | None = None  # running XY bound of everything ever inserted

    def _range(self, lo, hi):
        c = self.cell
        return (math.floor(lo[0] / c), math.floor(hi[0] / c), math.floor(lo[1] / c), math.floor(hi[1] / c))

    def insert(self, key: str, lo, hi) -> None:
        lo, hi = tuple(float(v) for v in lo), tuple(float(v) for v in hi)  # plain floats compare fast
        self.boxes[key] = (lo, hi)
        e = self._ext
        self._ext = (
            [lo[0], lo[1], hi[0], hi[1]]
            if e is None
            else [min(e[0], lo[0]), min(e[1], lo[1]), max(e[2], hi[0]), max(e[3], hi[1])]
        )
        i0, i1, j0, j1 = self._range(lo, hi)
        if (i1 - i0 + 1) * (j1 - j0 + 1) > MAX_CELLS:
            self.big.append(key)
            self._where[key] = None
            return
        where = [(i, j) for i in range(i0, i1 + 1) for j in range(j0, j1 + 1)]
        for ij in where:
            self.cells.setdefault(ij, []).append(key)
        self._where[key] = where

    def remove(self, key: str) -> None:
        where = self._where.pop(key, None)
        self.boxes.pop(key, None)
        if where is None:
            if key in self.big:
                self.big.remove(key)
            return
        for ij in where:
            self.cells[ij].remove(key)

    def near(self, lo, hi, margin: float = 0.0) -> list[str]:
        """Keys whose boxes may overlap [lo, hi] grown by `margin` on XY, in insertion order of
        first sight (deterministic)."""
        i0, i1, j0, j1 = self._range((lo[0] - margin, lo[1] - margin), (hi[0] + margin, hi[1] + margin))
        seen: dict[str, None] = {}
        if (i1 - i0 + 1) * (j1 - j0 + 1) > MAX_CELLS:
            keys = list(self.boxes)
        else:
            keys = [k for i in range(i0, i1 + 1) for j in range(j0, j1 + 1) for k in self.cells.get((i, j), ())]
        for k in keys + self.big:
            seen.setdefault(k)
        return list(seen)

    def overlapping(self, lo, hi, eps: float, ignore=()) -> list[str]:
        """Keys whose boxes interpenetrate [lo, hi] by more than `eps` on every axis."""
        x0, y0, z0 = (float(v) + eps for v in lo)
        x1, y1, z1 = (float(v) - eps for v in hi)
        out = []
        for k in self.near(lo, hi):
            if k in ignore:
                continue
            (a0, b0, c0), (a1, b1, c1) = self.boxes[k]
            if a0 < x1 and x0 < a1 and b0 < y1 and y0 < b1 and c0 < z1 and z0 < c1:
                out.append(k)
        return out

    def extent(self):
        """((x0, y0), (x1, y1)) bounding everything inserted so far, or None when empty."""
        e = self._ext
        return None if e is None else ((e[0], e[1]), (e[2], e[3]))
