"""Stage export: the settled poses as JSON (`--emit layout`, `.layout.json`) for tools that place,
simulate or label the scene without parsing USD; its JSON Schema is `avdtc schema --layout`.

Every instance in layout order: its key and the name it has in USD, MJCF and glTF (names.py), the
IR id, instance number, noun and catalog kind, the settled position (metres) and rotation (a unit
quaternion in w, x, y, z order), the world box of its visible parts, its scale against the catalog
kind's typical size and whether it is static (pinned or hanging: no rigid body). Frames are
docs/architecture.md §2's: Z up, the viewer at −Y. Numbers are rounded like the USD stage's, so equal layouts give
equal bytes and the values match the stage's.
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Literal

from pydantic import BaseModel, ConfigDict, Field

from . import usd_geometry as geo
from .names import safe_names

if TYPE_CHECKING:
    from ..layout.poses import Layout, Placed

Vec3 = tuple[float, float, float]


class Box(BaseModel):
    """An axis-aligned world box."""

    model_config = ConfigDict(extra="forbid")
    min: Vec3
    max: Vec3


class InstancePose(BaseModel):
    """One instance of one object, where settling left it."""

    model_config = ConfigDict(extra="forbid")
    key: str = Field(description="instance key: the IR id, '#', the instance number")
    name: str = Field(description="the instance's name in USD (prim), MJCF (body) and glTF (node)")
    id: str = Field(description="the IR object id (avdt:object)")
    instance: int = Field(ge=1, description="instance number within its object, from 1 (avdt:instance)")
    noun: str
    kind: str = Field(description="the catalog kind the noun resolved to (avdt:kind)")
    position: Vec3 = Field(description="metres; the model's origin, its bottom centre, in world space")
    rotation: tuple[float, float, float, float] = Field(description="unit quaternion (w, x, y, z)")
    box: Box = Field(description="world box of the visible parts")
    scale: Vec3 = Field(description="size (x, y, z) relative to the catalog kind's typical size")
    static: bool = Field(description="pinned or hanging: a collider without a rigid body")
    placeholder: bool = Field(False, description="an unknown noun shown as a box")


class LayoutFile(BaseModel):
    """The `.layout.json` file."""

    model_config = ConfigDict(extra="forbid")
    format: Literal["avdtc-layout"] = "avdtc-layout"
    version: Literal[1] = 1
    up_axis: Literal["Z"] = "Z"
    meters_per_unit: float = 1.0
    rotation_order: Literal["wxyz"] = "wxyz"
    settled: bool
    seed: int
    provenance: dict[str, str | int | float | bool] = Field(default_factory=dict)
    instances: list[InstancePose]


def layout_schema() -> dict:
    """The JSON Schema of the `.layout.json` format."""
    schema = LayoutFile.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    return schema


def _scale(placed: Placed) -> Vec3:
    typical = placed.model.kind.dims
    return tuple(round(float(a) / float(b), 6) if b else 1.0 for a, b in zip(placed.model.dims, typical))


def _pose(placed: Placed, name: str) -> InstancePose:
    t, q = geo.pose(placed)
    pts = geo.world_points(placed)
    lo, hi = (pts.min(0), pts.max(0)) if len(pts) else (t, t)
    inst = placed.instance
    return InstancePose(
        key=placed.key,
        name=name,
        id=inst.object_id,
        instance=int(inst.instance),
        noun=inst.noun,
        kind=placed.model.kind.name,
        position=tuple(map(float, t)),
        rotation=tuple(map(float, q)),
        box=Box(min=tuple(map(float, geo.rounded(lo))), max=tuple(map(float, geo.rounded(hi)))),
        scale=_scale(placed),
        static=bool(placed.static),
        placeholder=bool(placed.model.placeholder),
    )


def export_layout(layout: Layout, provenance: dict) -> bytes:
    """The `.layout.json` bytes of `layout`."""
    names = safe_names([p.key for p in layout.placed])
    prov = {str(k): v if isinstance(v, (bool, int, float)) else str(v) for k, v in provenance.items()}
    doc = LayoutFile(
        settled=bool(layout.settled),
        seed=int(layout.seed),
        provenance=prov,
        instances=[_pose(p, n) for p, n in zip(layout.placed, names)],
    )
    return (json.dumps(doc.model_dump(mode="json"), indent=1, ensure_ascii=False) + "\n").encode("utf-8")
