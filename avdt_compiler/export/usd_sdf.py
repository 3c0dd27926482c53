"""Stage export: small helpers that author USD specs straight into an Sdf layer.

Authoring through Sdf inside one `Sdf.ChangeBlock` is about five times faster than the Usd schema
API, whose every call recomposes part of the stage (measured: 3,000 meshes in 0.15 s against 0.75 s),
and it writes exactly what the schema classes would: the tests read the result back through the
Usd API and run UsdValidation on it.
"""

from __future__ import annotations

from pxr import Gf, Sdf, Vt

T = Sdf.ValueTypeNames


def prim(
    parent: Sdf.PrimSpec, name: str, type_name: str = "", *, kind: str | None = None, apis: tuple[str, ...] = ()
) -> Sdf.PrimSpec:
    """A `def` prim spec named `name` under `parent` (a layer's pseudo-root for root prims)."""
    spec = Sdf.PrimSpec(parent, name, Sdf.SpecifierDef, type_name)
    if kind:
        spec.kind = kind
    if apis:
        apply_api(spec, *apis)
    return spec


def apply_api(spec: Sdf.PrimSpec, *schemas: str) -> None:
    """Prepend applied API schemas (as `UsdAPISchemaBase.Apply` does), keeping earlier ones first."""
    current = list(spec.GetInfo("apiSchemas").prependedItems) if spec.HasInfo("apiSchemas") else []
    items = current + [s for s in schemas if s not in current]
    spec.SetInfo("apiSchemas", Sdf.TokenListOp.Create(prependedItems=items))


def attr(
    spec: Sdf.PrimSpec, name: str, type_name, value=None, *, uniform: bool = False, custom: bool = False, **info
) -> Sdf.AttributeSpec:
    """An attribute with an optional default value and optional metadata (interpolation, …)."""
    variability = Sdf.VariabilityUniform if uniform else Sdf.VariabilityVarying
    a = Sdf.AttributeSpec(spec, name, type_name, variability, custom)
    if value is not None:
        a.default = value
    for key, v in info.items():
        a.SetInfo(key, v)
    return a


def connect(spec: Sdf.PrimSpec, name: str, type_name, source: Sdf.Path) -> Sdf.AttributeSpec:
    """An attribute connected to `source` (a shader output, for instance)."""
    a = attr(spec, name, type_name)
    a.connectionPathList.explicitItems = [source]
    return a


def rel(spec: Sdf.PrimSpec, name: str, target: Sdf.Path, **info) -> Sdf.RelationshipSpec:
    r = Sdf.RelationshipSpec(spec, name, False)
    r.targetPathList.explicitItems = [target]
    for key, v in info.items():
        r.SetInfo(key, v)
    return r


def set_pose(spec: Sdf.PrimSpec, t, q) -> None:
    """The world pose as translate then orient, the xformOps tools expect for rigid bodies."""
    w, x, y, z = map(float, q)
    attr(spec, "xformOp:translate", T.Double3, Gf.Vec3d(*map(float, t)))
    attr(spec, "xformOp:orient", T.Quatd, Gf.Quatd(w, Gf.Vec3d(x, y, z)))
    attr(spec, "xformOpOrder", T.TokenArray, Vt.TokenArray(["xformOp:translate", "xformOp:orient"]), uniform=True)
