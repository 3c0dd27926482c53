"""Stage physics: the room's walls, floor and ceiling as static geoms of the world body (docs/architecture.md §13).

Each rectangle of the shell (layout.room_shell: walls built around the openings of windows and
doors) is a box collider; with `visual`, a coloured box in the visible group too — except the front
wall and the ceiling, which go into a hidden group so that the preview and the viewer look into
the room from the viewer's side (MuJoCo's viewer shows them with group 4 switched on).
"""

from __future__ import annotations

from ..layout.room_shell import PART_LOOK, shell
from .mujoco_setup import COLLISION_GROUP, GROUND_FRICTION, ROLLING, TORSION, VISUAL_GROUP

CUT_AWAY_GROUP = 4  # hidden by default in MuJoCo's renderers
CUT_AWAY = ("wall_front", "ceiling")
FLOOR_LIFT = 0.002  # the floor's visual top sits just above the ground plane (no z-fighting)


def room_geoms(layout, visual: bool) -> list[tuple[str, dict]]:
    """(name, MJCF geom attributes) of the static box geoms of the layout's room; none outdoors."""
    frame = getattr(layout, "room", None)
    if frame is None:
        return []
    from .scene import srgb

    out = []
    for part, boxes in shell(frame).items():
        for i, b in enumerate(boxes):
            size = [max((h - lo) / 2, 1e-4) for lo, h in zip(b.lo, b.hi)]
            pos = [(lo + h) / 2 for lo, h in zip(b.lo, b.hi)]
            wall = {"type": "box", "size": size, "pos": pos, "group": COLLISION_GROUP}
            wall["friction"] = [GROUND_FRICTION, TORSION, ROLLING]
            out.append((f"room_{part}_{i}", wall))
            if not visual:
                continue
            color = srgb(PART_LOOK[b.label][0]) + [1.0]
            wall["rgba"] = color
            if part == "floor":
                size, pos = list(size), list(pos)
                pos[2] += FLOOR_LIFT / 2
                size[2] += FLOOR_LIFT / 2
            look = {"type": "box", "size": size, "pos": pos, "contype": 0, "conaffinity": 0, "density": 0.0}
            look["group"] = CUT_AWAY_GROUP if part in CUT_AWAY else VISUAL_GROUP
            look["rgba"] = color
            out.append((f"room_{part}_{i}_visual", look))
    return out
