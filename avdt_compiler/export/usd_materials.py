"""Stage export: USD materials — a UsdPreviewSurface per (colour, material word) and a physics
material per friction value, created once and shared under /World/Looks."""

from __future__ import annotations

from pxr import Gf, Sdf, Tf

from .usd_sdf import T, apply_api, attr, connect, prim, rel

# material word → (roughness, metallic, opacity) of UsdPreviewSurface; values in the spirit of the
# physically based tables renderers ship (metals metallic 1, dielectrics 0; polish lowers roughness).
SURFACES: dict[str, tuple[float, float, float]] = {
    "plastic": (0.45, 0.0, 1.0),
    "rubber": (0.9, 0.0, 1.0),
    "wood": (0.65, 0.0, 1.0),
    "wooden": (0.65, 0.0, 1.0),
    "bamboo": (0.6, 0.0, 1.0),
    "wicker": (0.8, 0.0, 1.0),
    "cork": (0.9, 0.0, 1.0),
    "paper": (0.85, 0.0, 1.0),
    "cardboard": (0.9, 0.0, 1.0),
    "metal": (0.35, 1.0, 1.0),
    "metallic": (0.35, 1.0, 1.0),
    "steel": (0.3, 1.0, 1.0),
    "stainless steel": (0.25, 1.0, 1.0),
    "iron": (0.5, 1.0, 1.0),
    "aluminium": (0.3, 1.0, 1.0),
    "aluminum": (0.3, 1.0, 1.0),
    "chrome": (0.05, 1.0, 1.0),
    "copper": (0.3, 1.0, 1.0),
    "brass": (0.3, 1.0, 1.0),
    "bronze": (0.35, 1.0, 1.0),
    "gold": (0.2, 1.0, 1.0),
    "golden": (0.2, 1.0, 1.0),
    "silver": (0.2, 1.0, 1.0),
    "glass": (0.05, 0.0, 0.35),
    "crystal": (0.02, 0.0, 0.3),
    "ceramic": (0.25, 0.0, 1.0),
    "porcelain": (0.2, 0.0, 1.0),
    "clay": (0.85, 0.0, 1.0),
    "terracotta": (0.85, 0.0, 1.0),
    "stone": (0.8, 0.0, 1.0),
    "marble": (0.2, 0.0, 1.0),
    "granite": (0.5, 0.0, 1.0),
    "concrete": (0.9, 0.0, 1.0),
    "brick": (0.85, 0.0, 1.0),
    "fabric": (0.95, 0.0, 1.0),
    "cloth": (0.95, 0.0, 1.0),
    "cotton": (0.95, 0.0, 1.0),
    "wool": (1.0, 0.0, 1.0),
    "woolen": (1.0, 0.0, 1.0),
    "linen": (0.9, 0.0, 1.0),
    "silk": (0.4, 0.0, 1.0),
    "velvet": (1.0, 0.0, 1.0),
    "leather": (0.55, 0.0, 1.0),
    "foam": (0.95, 0.0, 1.0),
    "wax": (0.4, 0.0, 1.0),
    "organic": (0.6, 0.0, 1.0),
    "plant": (0.7, 0.0, 1.0),
    "skin": (0.5, 0.0, 1.0),
    "fur": (1.0, 0.0, 1.0),
    "ground": (0.95, 0.0, 1.0),
}
DEFAULT_SURFACE = (0.5, 0.0, 1.0)
GLASS_IOR = 1.5


def surface_of(material: str | None) -> tuple[float, float, float]:
    """(roughness, metallic, opacity) of a material word; unknown words get a neutral dielectric."""
    return SURFACES.get((material or "").strip().lower(), DEFAULT_SURFACE)


def _colour_key(color) -> tuple[float, float, float]:
    return tuple(round(min(max(float(c), 0.0), 1.0), 3) for c in color)


class Looks:
    """The material library of one stage: one Material per distinct look, named from its content
    so the same scene always gets the same names."""

    def __init__(self, world: Sdf.PrimSpec) -> None:
        self.scope = prim(world, "Looks", "Scope")
        self._visual: dict[tuple, Sdf.Path] = {}
        self._physics: dict[float, Sdf.Path] = {}
        self._names: set[str] = set()

    def _name(self, text: str) -> str:
        """A valid prim name from `text`, unique in the library ("stainless steel" and
        "stainless_steel" would otherwise both be stainless_steel)."""
        base = Tf.MakeValidIdentifier(text)
        name, n = base, 2
        while name in self._names:
            name, n = f"{base}_{n}", n + 1
        self._names.add(name)
        return name

    def visual(self, color, material: str | None) -> Sdf.Path:
        key = (_colour_key(color), (material or "").strip().lower())
        if key not in self._visual:
            self._visual[key] = self._preview_surface(*key)
        return self._visual[key]

    def physics(self, friction: float) -> Sdf.Path:
        key = round(float(friction), 3)
        if key not in self._physics:
            self._physics[key] = self._physics_material(key)
        return self._physics[key]

    def _preview_surface(self, rgb: tuple[float, float, float], word: str) -> Sdf.Path:
        hexcode = "".join(f"{round(c * 255):02x}" for c in rgb)
        material = prim(self.scope, self._name(f"{word or 'default'}_{hexcode}"), "Material")
        shader = prim(material, "PreviewSurface", "Shader")
        attr(shader, "info:id", T.Token, "UsdPreviewSurface", uniform=True)
        roughness, metallic, opacity = surface_of(word)
        attr(shader, "inputs:diffuseColor", T.Color3f, Gf.Vec3f(*rgb))
        attr(shader, "inputs:roughness", T.Float, roughness)
        attr(shader, "inputs:metallic", T.Float, metallic)
        if opacity < 1.0:  # only transparent looks say so: an opaque default stays unauthored
            attr(shader, "inputs:opacity", T.Float, opacity)
            attr(shader, "inputs:ior", T.Float, GLASS_IOR)
        attr(shader, "outputs:surface", T.Token)
        connect(material, "outputs:surface", T.Token, shader.path.AppendProperty("outputs:surface"))
        return material.path

    def _physics_material(self, friction: float) -> Sdf.Path:
        name = self._name(f"physics_friction_{friction:.3f}")
        material = prim(self.scope, name, "Material", apis=("PhysicsMaterialAPI",))
        attr(material, "physics:staticFriction", T.Float, friction)
        attr(material, "physics:dynamicFriction", T.Float, friction)
        attr(material, "physics:restitution", T.Float, 0.0)  # scenes settle; nothing should bounce
        return material.path


def bind_visual(spec: Sdf.PrimSpec, material: Sdf.Path) -> None:
    apply_api(spec, "MaterialBindingAPI")
    rel(spec, "material:binding", material)


def bind_physics(spec: Sdf.PrimSpec, material: Sdf.Path) -> None:
    """Physics-purpose binding: PhysX and other readers resolve it for the colliders below `spec`."""
    apply_api(spec, "MaterialBindingAPI")
    rel(spec, "material:binding:physics", material, bindMaterialAs="weakerThanDescendants")
