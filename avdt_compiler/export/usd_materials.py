"""Stage export: USD materials — a UsdPreviewSurface per (colour, material word) and a physics
material per friction value, created once and shared under /World/Looks."""

from __future__ import annotations

from pxr import Sdf, Tf, UsdPhysics, UsdShade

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

    def __init__(self, stage, root: str = "/World/Looks") -> None:
        self.stage = stage
        self.root = Sdf.Path(root)
        self.stage.DefinePrim(self.root, "Scope")
        self._visual: dict[tuple, UsdShade.Material] = {}
        self._physics: dict[float, UsdShade.Material] = {}

    def visual(self, color, material: str | None) -> UsdShade.Material:
        key = (_colour_key(color), (material or "").strip().lower())
        if key not in self._visual:
            self._visual[key] = self._preview_surface(*key)
        return self._visual[key]

    def physics(self, friction: float) -> UsdShade.Material:
        key = round(float(friction), 3)
        if key not in self._physics:
            self._physics[key] = self._physics_material(key)
        return self._physics[key]

    def _preview_surface(self, rgb: tuple[float, float, float], word: str) -> UsdShade.Material:
        hexcode = "".join(f"{round(c * 255):02x}" for c in rgb)
        name = Tf.MakeValidIdentifier(f"{word or 'default'}_{hexcode}")
        material = UsdShade.Material.Define(self.stage, self.root.AppendChild(name))
        shader = UsdShade.Shader.Define(self.stage, material.GetPath().AppendChild("PreviewSurface"))
        shader.CreateIdAttr("UsdPreviewSurface")
        roughness, metallic, opacity = surface_of(word)
        shader.CreateInput("diffuseColor", Sdf.ValueTypeNames.Color3f).Set(rgb)
        shader.CreateInput("roughness", Sdf.ValueTypeNames.Float).Set(roughness)
        shader.CreateInput("metallic", Sdf.ValueTypeNames.Float).Set(metallic)
        if opacity < 1.0:  # only transparent looks say so: an opaque default stays unauthored
            shader.CreateInput("opacity", Sdf.ValueTypeNames.Float).Set(opacity)
            shader.CreateInput("ior", Sdf.ValueTypeNames.Float).Set(GLASS_IOR)
        material.CreateSurfaceOutput().ConnectToSource(shader.ConnectableAPI(), "surface")
        return material

    def _physics_material(self, friction: float) -> UsdShade.Material:
        name = Tf.MakeValidIdentifier(f"physics_friction_{friction:.3f}")
        material = UsdShade.Material.Define(self.stage, self.root.AppendChild(name))
        api = UsdPhysics.MaterialAPI.Apply(material.GetPrim())
        api.CreateStaticFrictionAttr(friction)
        api.CreateDynamicFrictionAttr(friction)
        api.CreateRestitutionAttr(0.0)  # scenes settle; nothing should bounce
        return material


def bind_visual(prim, material: UsdShade.Material) -> None:
    UsdShade.MaterialBindingAPI.Apply(prim).Bind(material)


def bind_physics(prim, material: UsdShade.Material) -> None:
    """Physics-purpose binding: PhysX and other readers resolve it for the colliders below `prim`."""
    UsdShade.MaterialBindingAPI.Apply(prim).Bind(
        material, UsdShade.Tokens.weakerThanDescendants, "physics")
