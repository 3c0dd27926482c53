"""Stage catalog: the Catalog — resolves a noun and its attributes to an ObjectModel, cached.

A noun resolves over the user's assets laid over the built-in names (index.resolve: the name,
its normal forms, its head, WordNet). Size words scale the kind's typical dims, explicit
dimensions replace them; a colour word sets the display colour of the object's main parts; a
material word sets the material, the friction and (moderately) the density. An unknown or
abstract noun becomes a placeholder box with a warning; a model file that cannot be read is an
error (and a placeholder, so the rest of the scene still lays out).
"""

from __future__ import annotations

import os
from dataclasses import replace

from ..diagnostics import Sink, did_you_mean
from ..ir import Attributes, Span
from .assets import AssetIndex
from .index import BUILTIN, NOT_PHYSICAL, SPECS, Entry, normalize, resolve
from .kind_types import Kind, ObjectModel
from .spec import Spec
from .words import MATERIALS, color_rgb, material, size_factors

PLACEHOLDER_SIZE = 0.5  # metres, the side of an unknown noun's box
# Recipes build solid primitives where real objects are hollow or framed, so a material word
# scales the kind's effective density by the ratio of material densities, but only this far.
MATERIAL_DENSITY_RANGE = (0.25, 4.0)
ASSET_DENSITY = 500.0  # kg/m³ of an asset whose manifest names neither mass, density nor material


class Catalog:
    """The embedded catalog plus any user assets; models are built once per (noun, attributes)."""

    def __init__(self, assets: AssetIndex | None = None, base_dir: str | None = None) -> None:
        self.assets = assets or AssetIndex()
        self.base_dir = base_dir  # where `model "path"` attributes are read from (the .scene's directory)
        # A built-in's own names reach the asset that replaces it: with a user's "sofa", a couch
        # is that sofa too (still found as a synonym).
        replaced = {
            name: Entry(e.target, e.how, True) for name, e in BUILTIN.entries.items() if e.target in self.assets.entries
        }
        self.table = BUILTIN.over({**replaced, **self.assets.layer})
        self._models: dict[tuple, tuple[ObjectModel, list[tuple[str, str]]]] = {}
        self._density: dict[str, float] = {}
        self._warned: set[tuple] = set()
        self._resolved: dict[str, tuple[Entry | None, str]] = {}
        # What later stages derive from these models (the layout's geometry), for a caller that
        # keeps one catalog warm across compiles (`avdtc serve`); it lives and dies with the models.
        self.derived: dict[str, object] = {}

    def begin(self) -> None:
        """A new compile with this catalog: its notes (an unknown noun, …) are said again."""
        self._warned.clear()

    def kind(self, name: str) -> Kind:
        return SPECS[name].kind

    def resolve(self, noun: str) -> tuple[Entry | None, str]:
        key = normalize(noun)
        if key not in self._resolved:
            self._resolved[key] = resolve(key, self.table)
        return self._resolved[key]

    def lookup(self, noun: str) -> tuple[str | None, str]:
        """The kind (or asset noun) a noun names and how: exact | synonym | hypernym | asset |
        placeholder | not physical."""
        entry, how = self.resolve(noun)
        return (entry.target if entry else None), how

    def names(self) -> list[str]:
        return list(self.table.names)

    def model_for(self, noun: str, attributes: Attributes, sink: Sink, span: Span | None = None) -> ObjectModel:
        a = attributes
        key = (normalize(noun), a.color, a.size, a.dimensions, a.material, a.model)
        if key not in self._models:
            self._models[key] = self._build(key[0], a, sink)
        model, notes = self._models[key]
        for message, code in notes:  # once per object (span), however many instances ask
            if (key, message, span) not in self._warned:
                self._warned.add((key, message, span))
                sink.warning(message, span, code=code)
        return model

    def _build(self, noun: str, a: Attributes, sink: Sink) -> tuple[ObjectModel, list[tuple[str, str]]]:
        notes: list[tuple[str, str]] = []
        entry, how = self._resolve(noun, a.model, notes)
        if entry is not None and entry.asset:
            model = self._asset_model(entry.target, how, a, notes, sink)
            if model is not None:
                return model, notes
            # The unreadable file is an error already: stand in the built-in kind, else a box.
            entry, how = resolve(noun, BUILTIN)
            entry, how = (entry, how) if entry is not None else (None, "asset-error")
        spec = SPECS[entry.target] if entry else None
        base = spec.kind if spec else None
        typical = base.dims if base else (PLACEHOLDER_SIZE,) * 3
        dims = _dims(typical, a, notes)
        mat_name, friction, density_factor, mat_color = _material(base, a, notes)
        rgb = _color(a.color, notes) or mat_color or (base.color if base else None)
        from .kind_meshes import PLACEHOLDER_COLOR, geometry, placeholder_kind

        geo = geometry(spec, dims, rgb or PLACEHOLDER_COLOR)
        if spec is not None and dims == tuple(spec.kind.dims) and spec.kind.name not in self._density:
            self._density[spec.kind.name] = spec.mass / geo.volume  # the typical build: no second one
        if spec is None:
            if how != "asset-error":
                notes.append(self._placeholder_note(noun, how))
            kind = placeholder_kind(noun, typical)
            density = kind.density
        else:
            density = self._effective_density(spec) * density_factor
            kind = replace(spec.kind, density=density)
        model = ObjectModel(
            kind=kind,
            dims=dims,
            parts=geo.parts,
            collision=geo.collision,
            color=tuple(rgb or PLACEHOLDER_COLOR),
            material=mat_name or kind.material,
            friction=friction if friction is not None else kind.friction,
            mass=round(density * geo.volume, 6),
            placeholder=spec is None,
            how="placeholder" if spec is None else how,
        )
        return model, notes

    def _placeholder_note(self, noun: str, how: str) -> tuple[str, str]:
        size = f"placed as a {PLACEHOLDER_SIZE:g} m box"
        if how == NOT_PHYSICAL:
            return f"'{noun}' does not name a physical thing: {size}", "not-physical"
        return f"unknown noun '{noun}': {size}{did_you_mean(noun, self.table.names)}", "unknown-noun"

    def _resolve(self, noun: str, override: str | None, notes) -> tuple[Entry | None, str]:
        if override:
            entry = self.assets.file_entry(override, self.base_dir)
            if entry is not None:
                return entry, "asset"
            entry, how = self.resolve(override)
            if entry is not None:
                return entry, how
            notes.append(
                (
                    f"unknown model '{override}': using the noun '{noun}'"
                    f"{did_you_mean(normalize(override), self.table.names)}",
                    "unknown-model",
                )
            )
        return self.resolve(noun)

    def _asset_model(self, noun: str, how: str, a: Attributes, notes, sink: Sink) -> ObjectModel | None:
        """The model of a user asset at the attributes' size, colour and material (None if its
        file cannot be read: that is an error, reported once per asset)."""
        from .asset_mesh import AssetFileError
        from .asset_model import resized

        entry = self.assets.entries[noun]
        try:
            base = self.assets.geometry(noun)
        except AssetFileError as exc:
            if ("asset-error", noun) not in self._warned:
                self._warned.add(("asset-error", noun))
                if entry.manifest:
                    file = os.path.relpath(entry.file, os.path.dirname(entry.manifest) or ".")
                    sink.error(f"{entry.manifest}: model '{noun}': file '{file}': {exc}", code="asset-file")
                else:
                    sink.error(f"model file '{entry.file}': {exc}", code="asset-file")
            return None
        for warning in base.warnings:
            notes.append((f"{entry.manifest or entry.file}: model '{entry.noun}': {warning}", "asset-collision"))
        kind = _asset_kind(entry, base)
        geo = resized(base, _dims(base.dims, a, notes))
        mat_name, friction, density_factor, mat_color = _material(kind, a, notes)
        rgb = _color(a.color, notes) or mat_color
        parts = _recolored(geo.parts, rgb) if rgb else geo.parts
        if entry.mass is not None:
            mass = entry.mass * geo.volume / max(base.volume, 1e-12) * density_factor
        else:
            mass = kind.density * geo.volume * density_factor
        return ObjectModel(
            kind=kind,
            dims=geo.dims,
            parts=parts,
            collision=geo.collision,
            color=tuple(rgb or kind.color),
            material=mat_name or kind.material,
            friction=friction if friction is not None else kind.friction,
            mass=round(mass, 6),
            how=how,
            asset_file=os.path.abspath(entry.file),
            asset_prim=geo.usd_prim if entry.is_usd else None,
            asset_transform=tuple(tuple(float(v) for v in row) for row in geo.transform),
        )

    def _effective_density(self, spec: Spec) -> float:
        """kg/m³ that gives the kind's typical mass at its typical dims (recipes are mostly solid)."""
        name = spec.kind.name
        if name not in self._density:
            from .kind_meshes import geometry

            volume = geometry(spec, spec.kind.dims, spec.kind.color).volume
            self._density[name] = spec.mass / volume if volume > 0 else spec.kind.density
        return self._density[name]


def _asset_kind(entry, base) -> Kind:
    """The Kind an asset entry defines, at the file's normalised size."""
    mat = MATERIALS.get(entry.material or "")
    main = max(base.parts, key=lambda p: p.mesh.area).color
    density = (
        entry.mass / max(base.volume, 1e-12)
        if entry.mass is not None
        else (entry.density or (mat.density if mat else ASSET_DENSITY))
    )
    measured = base.surface_height
    return Kind(
        name=entry.noun,
        dims=base.dims,
        synonyms=entry.synonyms,
        category=entry.category,
        container=entry.container,
        surface=entry.surface,
        surface_height=(entry.surface_height if entry.surface_height is not None else measured)
        if entry.surface
        else None,
        inner_floor=(entry.inner_floor if entry.inner_floor is not None else measured) if entry.container else 0.0,
        hangs=entry.hangs,
        flat=entry.flat,
        rolls=entry.rolls,
        density=density,
        friction=entry.friction if entry.friction is not None else (mat.friction if mat else 0.6),
        material=entry.material or "plastic",
        color=tuple(main),
        size_source=f"asset: {entry.manifest or entry.file}",
    )


def _recolored(parts, rgb):
    """The colour word goes to the main part (the largest by area), as recipes colour their body."""
    from .kind_types import Part

    main = max(range(len(parts)), key=lambda i: parts[i].mesh.area)
    return tuple(Part(p.name, p.mesh, tuple(rgb)) if i == main else p for i, p in enumerate(parts))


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


def load_catalog(
    cli_assets: tuple[str, ...], scene_assets: list[str], sink: Sink, base_dir: str | None = None
) -> Catalog:
    """The catalog for one compile: the user's asset folders over the built-in table.

    Folders in override order: the scene's `assets` (relative to `base_dir`, the .scene file's
    directory; the working directory when None), then `--assets` (relative to the working
    directory). A manifest error stops the compile (CompileError) after every folder is read.
    """
    from ..diagnostics import CompileError
    from .assets import asset_folders, load_asset_folders

    before = len(sink.errors)
    catalog = Catalog(load_asset_folders(asset_folders(cli_assets, scene_assets, base_dir), sink), base_dir)
    if len(sink.errors) > before:
        raise CompileError()
    return catalog
