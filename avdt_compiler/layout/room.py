"""Stage layout: the room's frame (docs/architecture.md §13) — interior size, walls in the viewer frame, what the
kinds of the catalog do in a room (mount on a wall, set into it, stand with their back to one).

The interior is x ∈ [−W/2, W/2], y ∈ [−D/2, D/2], z ∈ [0, H], centred at the origin; `wall_back`
is +Y, `wall_front` −Y, `wall_left` −X, `wall_right` +X. Everything here is plain geometry with
no engine state, so physics and the exporters read the same frame the layout used.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..ir import CORNERS, ROOM_PARTS, WALLS

FALLBACK_DIMS = (4.0, 4.0, 2.7)  # a room noun without a size of its own
WALL_THICKNESS = 0.12
MAX_GROWTH = 2.0  # a room grows at most to twice its size per side when its contents do not fit

# (axis, sign) of each wall's outward normal: wall_back lies at y = +D/2.
WALL_AXES = {"wall_back": (1, 1), "wall_front": (1, -1), "wall_left": (0, -1), "wall_right": (0, 1)}
CORNER_WALLS = {
    "corner_back_left": ("wall_back", "wall_left"),
    "corner_back_right": ("wall_back", "wall_right"),
    "corner_front_left": ("wall_front", "wall_left"),
    "corner_front_right": ("wall_front", "wall_right"),
}
# The unspecific `wall` and `corner`: the viewer's side comes last (the preview cuts it away).
WALL_PREFERENCE = ("wall_back", "wall_left", "wall_right", "wall_front")
CORNER_PREFERENCE = ("corner_back_left", "corner_back_right", "corner_front_left", "corner_front_right")

# Kinds set into a wall (an opening in it) and kinds whose back belongs against a wall when the
# text leaves them free, for catalogs (users' manifests) whose kinds lack the flags `opening` and
# `backs_to_wall`.
OPENING_KINDS = frozenset({"window", "door"})
BACKED_KINDS = frozenset(
    {
        "bed",
        "single bed",
        "sofa",
        "loveseat",
        "wardrobe",
        "bookcase",
        "shelving",
        "desk",
        "dresser",
        "cabinet",
        "filing cabinet",
        "piano",
        "tv stand",
        "counter",
        "fridge",
        "stove",
        "dishwasher",
        "washing machine",
        "fireplace",
        "heater",
        "toilet",
        "sink",
        "bathtub",
        "whiteboard",
        "mirror",
    }
)
SILL = 0.9  # a window's bottom above the floor
MOUNT_CENTRE = 1.5  # a picture's or a mirror's centre above the floor


def is_part(key: str) -> bool:
    return key in ROOM_PARTS


def is_opening(kind) -> bool:
    return _kind_flag(kind, "opening") or kind.name in OPENING_KINDS


def is_backed(kind) -> bool:
    return _kind_flag(kind, "backs_to_wall") or kind.name in BACKED_KINDS


def _kind_flag(kind, name: str) -> bool:
    return bool(getattr(kind, name, False))


def mounted_variant(kind, edges, registry) -> str:
    """The catalog kind a thing becomes where the text mounts it (docs/architecture.md §13): its
    `wall_variant` on a wall ("a mirror hangs on the wall" is a wall mirror, not a standing one; a
    TV on the wall has no stand), its `ceiling_variant` on the ceiling (a lamp hanging from the
    ceiling is a pendant lamp); "" when it stays what it is."""
    for e in edges:
        part = e.supporters[0] if e.supporters else ""
        spec = registry.get(e.relation)
        if part == "ceiling" and getattr(kind, "ceiling_variant", ""):
            return kind.ceiling_variant  # the ceiling hangs whatever the text puts at it
        if walls_of(part) and spec is not None and spec.wall_reading == "mount":
            if getattr(kind, "wall_variant", ""):
                return kind.wall_variant
    return ""


def default_dims(noun: str) -> tuple[float, float, float]:
    """The interior size of a room noun: the catalog's table of room kinds when it has one."""
    try:
        from ..catalog.rooms import default_dims as kind_dims  # the table of room kinds
    except ImportError:
        return FALLBACK_DIMS
    dims = kind_dims(noun)
    return tuple(float(v) for v in dims) if dims else FALLBACK_DIMS


@dataclass
class Opening:
    """A window or a door cut into a wall: its range along the wall and in height (world units)."""

    wall: str
    lo: float  # along the wall's own axis (x for back/front walls, y for left/right ones)
    hi: float
    bottom: float
    top: float
    kind: str  # "window" | "door"
    key: str = ""


@dataclass
class RoomFrame:
    """The room a layout stands in: its noun, interior size (after growth) and openings."""

    noun: str
    dims: tuple[float, float, float]
    openings: list[Opening] = field(default_factory=list)
    grown: bool = False

    @property
    def W(self) -> float:
        return self.dims[0]

    @property
    def D(self) -> float:
        return self.dims[1]

    @property
    def H(self) -> float:
        return self.dims[2]

    def plane(self, wall: str) -> float:
        """The wall's inner plane: the coordinate on its axis."""
        axis, sign = WALL_AXES[wall]
        return sign * self.dims[axis] / 2

    def wall_gap(self, wall: str, lo, hi) -> float:
        """From a box's face to the wall's inner plane (negative: into the wall)."""
        axis, sign = WALL_AXES[wall]
        return self.plane(wall) - float(hi[axis]) if sign > 0 else float(lo[axis]) - self.plane(wall)

    def inside(self, lo, hi, sunk: float = 0.0, eps: float = 1e-6) -> bool:
        """Is the box inside the interior? `sunk`: how far a window or door may reach into a wall."""
        return (
            all(
                float(lo[a]) >= -self.dims[a] / 2 - sunk - eps and float(hi[a]) <= self.dims[a] / 2 + sunk + eps
                for a in (0, 1)
            )
            and float(lo[2]) >= -eps
            and float(hi[2]) <= self.H + eps
        )

    def nearest_wall(self, lo, hi) -> str:
        return min(WALLS, key=lambda w: abs(self.wall_gap(w, lo, hi)))


def inward_yaw(wall: str) -> float:
    """The yaw that turns a model's front (−Y) into the room, away from `wall`."""
    axis, sign = WALL_AXES[wall]
    n = [0.0, 0.0]
    n[axis] = -sign
    return math.degrees(math.atan2(n[0], -n[1]))


def along_axis(wall: str) -> int:
    """The horizontal axis a wall runs along."""
    return 1 - WALL_AXES[wall][0]


def walls_of(part: str) -> tuple[str, ...]:
    """The walls a part id may mean (all of them for the unspecific `wall`)."""
    if part == "wall":
        return WALL_PREFERENCE
    return (part,) if part in WALL_AXES else ()


def corners_of(part: str) -> tuple[str, ...]:
    if part == "corner":
        return CORNER_PREFERENCE
    return (part,) if part in CORNERS else ()


def frame_for(room, extra_parts: bool) -> RoomFrame | None:
    """The frame of an IR room (None without one); a scene that only names a part id gets a
    plain room of the fallback size."""
    if room is None:
        return RoomFrame("room", FALLBACK_DIMS) if extra_parts else None
    dims = tuple(float(v) for v in room.dims) if room.dims else default_dims(room.noun)
    return RoomFrame(room.noun, dims)
