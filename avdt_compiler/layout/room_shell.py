"""Stage layout: the room's shell as boxes — walls (built from rectangles around the openings of
windows and doors: no booleans), floor and ceiling — the one description of the room that physics
and every exporter build their geometry from (docs/architecture.md §13)."""

from __future__ import annotations

from dataclasses import dataclass

from .room import WALL_AXES, WALL_THICKNESS, RoomFrame, along_axis

MIN_PIECE = 1e-3  # slivers thinner than this are left out

# Colours (linear RGB) and material words of the shell: warm white walls, a wooden floor.
PART_LOOK = {
    "wall": ((0.78, 0.75, 0.7), "plaster"),
    "floor": ((0.45, 0.3, 0.18), "wood"),
    "ceiling": ((0.85, 0.85, 0.84), "plaster"),
}


@dataclass(frozen=True)
class ShellBox:
    part: str  # the part id: wall_back, floor, ceiling, …
    lo: tuple[float, float, float]
    hi: tuple[float, float, float]

    @property
    def label(self) -> str:
        """The semantic class: wall, floor or ceiling."""
        return "wall" if self.part.startswith("wall") else self.part


def shell(frame: RoomFrame, t: float = WALL_THICKNESS) -> dict[str, list[ShellBox]]:
    """Part id → its boxes, in a fixed order: the four walls, the floor, the ceiling. The walls
    stand outside the interior; the back and front walls run past the corners, so the shell is
    closed."""
    W, D, H = frame.dims
    out: dict[str, list[ShellBox]] = {}
    for wall in ("wall_back", "wall_left", "wall_right", "wall_front"):
        axis, sign = WALL_AXES[wall]
        a = along_axis(wall)
        half = frame.dims[a] / 2 + (t if a == 0 else 0.0)  # back/front walls cover the corners
        plane = frame.plane(wall)
        across = sorted((plane, plane + sign * t))
        holes = [
            (max(-half, o.lo), min(half, o.hi), max(0.0, o.bottom), min(H, o.top))
            for o in frame.openings
            if o.wall == wall
        ]
        out[wall] = [_box(wall, axis, across, a, span, z) for span, z in _rectangles(-half, half, H, holes)]
    lo_xy, hi_xy = (-W / 2 - t, -D / 2 - t), (W / 2 + t, D / 2 + t)
    out["floor"] = [ShellBox("floor", (*lo_xy, -t), (*hi_xy, 0.0))]
    out["ceiling"] = [ShellBox("ceiling", (*lo_xy, H), (*hi_xy, H + t))]
    return out


def _box(part: str, axis: int, across, a: int, span, z) -> ShellBox:
    lo, hi = [0.0, 0.0, z[0]], [0.0, 0.0, z[1]]
    lo[axis], hi[axis] = across
    lo[a], hi[a] = span
    return ShellBox(part, tuple(lo), tuple(hi))


def _rectangles(start: float, end: float, height: float, holes):
    """The wall's face [start, end] × [0, height] minus the holes (along0, along1, z0, z1), as
    rectangles ((a0, a1), (z0, z1)): columns between the holes' edges, each split in height."""
    cuts = sorted({start, end, *(v for h in holes for v in h[:2] if start < v < end)})
    out = []
    for a0, a1 in zip(cuts, cuts[1:]):
        if a1 - a0 < MIN_PIECE:
            continue
        blocked = sorted((h[2], h[3]) for h in holes if h[0] <= a0 + 1e-9 and h[1] >= a1 - 1e-9)
        z = 0.0
        for z0, z1 in blocked:
            if z0 - z >= MIN_PIECE:
                out.append(((a0, a1), (z, z0)))
            z = max(z, z1)
        if height - z >= MIN_PIECE:
            out.append(((a0, a1), (z, height)))
    return out


def box_mesh(boxes: list[ShellBox]):
    """One trimesh of the boxes (visual geometry for USD, glTF and the preview)."""
    import trimesh

    meshes = [trimesh.creation.box(bounds=[b.lo, b.hi]) for b in boxes]
    return trimesh.util.concatenate(meshes) if meshes else None
