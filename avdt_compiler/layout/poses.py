"""Stage layout: the Layout value — one pose and one model per instance."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..catalog.kind_types import ObjectModel
from ..ir import Settings
from ..resolve.graph import Instance


@dataclass
class Placed:
    """An instance with its model and world pose (the model's origin is its bottom centre)."""

    instance: Instance
    model: ObjectModel
    position: tuple[float, float, float]
    rotation: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)  # unit quaternion w, x, y, z
    static: bool = False  # pinned, hanging (`above`) or ground-fixed: no free joint in physics
    keep_pose: bool = False  # a deliberate lean (flowers in a vase): settling keeps it near this pose

    @property
    def key(self) -> str:
        return self.instance.key


@dataclass
class Layout:
    placed: list[Placed]  # in instance declaration order
    settings: Settings
    seed: int
    ground: tuple[float, float] = (10.0, 10.0)  # ground size x, y in metres, centred on the origin
    settled: bool = False
    room: object | None = None  # layout.room.RoomFrame: the room's size and openings, None outdoors
    # Derived data of the models (collision pieces, shaded meshes) that a warm caller keeps from one
    # compile to the next (the catalog's `derived`); None: nothing outlives this compile.
    cache: dict | None = field(default=None, repr=False, compare=False)

    def by_key(self) -> dict[str, Placed]:
        return {p.key: p for p in self.placed}
