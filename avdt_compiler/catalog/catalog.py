"""Stage catalog: the Catalog — resolves a noun and its attributes to an ObjectModel, cached.

Size words scale the kind's typical dims, explicit dimensions replace them; a colour word sets
the display colour of the object's main parts; a material word sets the material, the friction
and (moderately) the density. An unknown noun becomes a placeholder box with a warning.
"""

from __future__ import annotations

from dataclasses import replace

from ..diagnostics import Sink, did_you_mean
from ..ir import Attributes, Span
from .assets import AssetIndex
from .index import SPECS, lookup, names, normalize
from .model import Kind, ObjectModel
from .spec import Spec
from .words import MATERIALS, color_rgb, material, size_factors

PLACEHOLDER_SIZE = 0.5  # metres, the side of an unknown noun's box
# Recipes build solid primitives where real objects are hollow or framed, so a material word
# scales the kind's effective density by the ratio of material densities, but only this far.
MATERIAL_DENSITY_RANGE = (0.25, 4.0)


class Catalog:
    """The embedded catalog plus any user assets; models are built once per (noun, attributes)."""

    def __init__(self, assets: AssetIndex | None = None) -> None:
        self.assets = assets or AssetIndex()
        self._models: dict[tuple, tuple[ObjectModel, list[tuple[str, str]]]] = {}
        self._density: dict[str, float] = {}
        self._warned: set[tuple] = set()

    def kind(self, name: str) -> Kind:
        return SPECS[name].kind

    def lookup(self, noun: str) -> tuple[str | None, str]:
        return lookup(noun)

    def model_for(self, noun: str, attributes: Attributes, sink: Sink, span: Span | None = None) -> ObjectModel:
        a = attributes
        key = (normalize(noun), a.color, a.size, a.dimensions, a.material, a.model)
        if key not in self._models:
            self._models[key] = self._build(key[0], a)
        model, notes = self._models[key]
        for message, code in notes:  # once per object (span), however many instances ask
            if (key, message, span) not in self._warned:
                self._warned.add((key, message, span))
                sink.warning(message, span, code=code)
        return model

    def _build(self, noun: str, a: Attributes) -> tuple[ObjectModel, list[tuple[str, str]]]:
        notes: list[tuple[str, str]] = []
        name, how = self._resolve(noun, a.model, notes)
        asset = self.assets.find(normalize(a.model or noun))
        if asset is not None:
            return replace(asset, how="asset"), notes
        spec = SPECS[name] if name else None
        base = spec.kind if spec else None
        typical = base.dims if base else (PLACEHOLDER_SIZE,) * 3
        dims = _dims(typical, a, notes)
        mat_name, friction, density_factor, mat_color = _material(base, a, notes)
        rgb = _color(a.color, notes) or mat_color or (base.color if base else None)
        from .build import PLACEHOLDER_COLOR, geometry, placeholder_kind

        geo = geometry(spec, dims, rgb or PLACEHOLDER_COLOR)
        if spec is not None and dims == tuple(spec.kind.dims) and spec.kind.name not in self._density:
            self._density[spec.kind.name] = spec.mass / geo.volume  # the typical build: no second one
        if spec is None:
            notes.append((f"unknown noun '{noun}': placed as a {PLACEHOLDER_SIZE:g} m box"
                          f"{did_you_mean(noun, names())}", "unknown-noun"))
            kind = placeholder_kind(noun, typical)
            density = kind.density
        else:
            density = self._effective_density(spec) * density_factor
            kind = replace(spec.kind, density=density)
        model = ObjectModel(kind=kind, dims=dims, parts=geo.parts, collision=geo.collision,
                            color=tuple(rgb or PLACEHOLDER_COLOR), material=mat_name or kind.material,
                            friction=friction if friction is not None else kind.friction,
                            mass=round(density * geo.volume, 6), placeholder=spec is None, how=how)
        return model, notes

    def _resolve(self, noun: str, override: str | None, notes) -> tuple[str | None, str]:
        if override:
            name, how = lookup(override)
            if name or self.assets.find(normalize(override)):
                return name, how
            notes.append((f"unknown model '{override}': using the noun '{noun}'{did_you_mean(override, names())}",
                          "unknown-model"))
        return lookup(noun)

    def _effective_density(self, spec: Spec) -> float:
        """kg/m³ that gives the kind's typical mass at its typical dims (recipes are mostly solid)."""
        name = spec.kind.name
        if name not in self._density:
            from .build import geometry

            volume = geometry(spec, spec.kind.dims, spec.kind.color).volume
            self._density[name] = spec.mass / volume if volume > 0 else spec.kind.density
        return self._density[name]


def _dims(typical, a: Attributes, notes) -> tuple[float, float, float]:
    if a.dimensions is not None:
        if all(v > 0 for v in a.dimensions):
            return tuple(float(v) for v in a.dimensions)
        notes.append((f"dimensions {tuple(a.dimensions)} must be positive: using the typical size", "bad-dimensions"))
    if a.size:
        factors = size_factors(a.size)
        if factors is None:
            notes.append((f"unknown size word '{a.size}': using the typical size", "unknown-size"))
        else:
            return tuple(round(v * f, 6) for v, f in zip(typical, factors))
    return tuple(typical)


def _color(word: str | None, notes):
    if not word:
        return None
    rgb = color_rgb(word)
    if rgb is None:
        notes.append((f"unknown colour '{word}': using the default colour", "unknown-color"))
    return rgb


def _material(base: Kind | None, a: Attributes, notes):
    """(material name, friction, density factor, display colour hint) for the material word, if any."""
    if not a.material:
        return None, None, 1.0, None
    mat = material(a.material)
    if mat is None:
        notes.append((f"unknown material '{a.material}': using the default material", "unknown-material"))
        return None, None, 1.0, None
    own = MATERIALS.get(base.material) if base else None
    lo, hi = MATERIAL_DENSITY_RANGE
    factor = min(hi, max(lo, mat.density / own.density)) if own else 1.0
    return mat.name, mat.friction, factor, mat.color


def load_catalog(cli_assets: tuple[str, ...], scene_assets: list[str], sink: Sink) -> Catalog:
    """The catalog for one compile: user asset folders (CLI first, then the scene's) over the built-in table."""
    from .assets import load_asset_folders

    return Catalog(load_asset_folders([*cli_assets, *scene_assets], sink))
