"""Stage catalog: read and check one asset folder's `assets.toml` into `AssetEntry` values.

Light (tomllib and the catalog's word tables only): the files themselves are read later, by
`asset_mesh`, and only for the models a scene uses. Every problem is a diagnostic naming the
manifest and the entry's noun (docs/assets.md lists the keys); an entry with an error is left out.
"""

from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass

from ..diagnostics import Sink, did_you_mean
from .words import _linear, color_rgb, material

MANIFEST = "assets.toml"
MESH_SUFFIXES = (".glb", ".gltf", ".obj", ".stl", ".ply", ".off")  # read with trimesh
USD_SUFFIXES = (".usd", ".usda", ".usdc", ".usdz")  # read with usd-core
AXES = {
    f"{sign}{name}": tuple(float(s) if i == axis else 0.0 for i in range(3))
    for axis, name in enumerate("XYZ")
    for sign, s in (("", 1), ("+", 1), ("-", -1))
}
FLAGS = ("container", "surface", "hangs", "flat", "rolls")
FRACTIONS = ("surface_height", "inner_floor")
SIZES = ("width", "depth", "height")
POSITIVE = (*SIZES, "scale", "mass", "density")
COLLISION = ("decompose", "hull", "box")
KEYS = (
    "noun",
    "synonyms",
    "file",
    "up",
    "front",
    "collision",
    "color",
    "material",
    "friction",
    "category",
    *POSITIVE,
    *FLAGS,
    *FRACTIONS,
)


@dataclass(frozen=True)
class AssetEntry:
    """One `[[model]]` of a manifest, checked; sizes in metres, axes as unit vectors."""

    noun: str
    file: str  # the path to read (the folder joined with the entry's `file`)
    manifest: str  # the manifest's path as shown in diagnostics
    synonyms: tuple[str, ...] = ()
    sizes: tuple[float | None, float | None, float | None] = (None, None, None)  # width, depth, height
    scale: float | None = None  # file units → metres (after a USD file's own metersPerUnit)
    up: tuple[float, float, float] | None = None  # None: the format's convention (docs/assets.md)
    front: tuple[float, float, float] | None = None
    collision: str = "decompose"
    color: tuple[float, float, float] | None = None  # linear RGB, used where the file has none
    material: str | None = None
    friction: float | None = None
    mass: float | None = None
    density: float | None = None
    category: str = "asset"
    container: bool = False
    surface: bool = False
    hangs: bool = False
    flat: bool = False
    rolls: bool = False
    surface_height: float | None = None  # fractions of the height; None: measured on the mesh
    inner_floor: float | None = None

    @property
    def is_usd(self) -> bool:
        return self.file.lower().endswith(USD_SUFFIXES)


class EntryError(Exception):
    """One problem with one entry; the message names the key."""


def read_manifest(folder: str, sink: Sink) -> list[AssetEntry] | None:
    """The checked entries of `folder`/assets.toml (None when the folder or manifest is unusable)."""
    path = os.path.join(folder, MANIFEST)
    if not os.path.isdir(folder):
        sink.error(f"asset folder '{folder}' not found", code="asset-folder")
        return None
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except FileNotFoundError:
        sink.error(f"{path}: no manifest: an asset folder needs an {MANIFEST} (docs/assets.md)", code="asset-manifest")
        return None
    except (OSError, UnicodeDecodeError) as exc:
        sink.error(f"{path}: cannot read the manifest: {exc}", code="asset-manifest")
        return None
    except tomllib.TOMLDecodeError as exc:
        sink.error(f"{path}: TOML syntax: {exc}", code="asset-manifest")
        return None
    return _entries(data, folder, path, sink)


def _entries(data: dict, folder: str, path: str, sink: Sink) -> list[AssetEntry]:
    for key in data:
        if key != "model":
            sink.warning(f"{path}: unknown table '{key}' ignored (models are [[model]] tables)", code="asset-manifest")
    models = data.get("model", [])
    if not isinstance(models, list) or not all(isinstance(m, dict) for m in models):
        sink.error(f"{path}: 'model' must be an array of tables ([[model]])", code="asset-manifest")
        return []
    entries: list[AssetEntry] = []
    claimed: dict[str, str] = {}  # name → the noun of the entry that claimed it in this manifest
    for n, raw in enumerate(models, 1):
        noun = raw.get("noun")
        label = f"model '{noun}'" if isinstance(noun, str) and noun.strip() else f"model #{n}"
        try:
            entry = _entry(raw, folder, path, sink, label)
            _claim(entry, claimed)
        except EntryError as exc:
            sink.error(f"{path}: {label}: {exc}", code="asset-manifest")
            continue
        entries.append(entry)
    return entries


def _claim(entry: AssetEntry, claimed: dict[str, str]) -> None:
    for name in (entry.noun, *entry.synonyms):
        if name in claimed:
            raise EntryError(f"'{name}' is already claimed by model '{claimed[name]}' in this manifest")
    claimed.update({name: entry.noun for name in (entry.noun, *entry.synonyms)})


def _entry(raw: dict, folder: str, path: str, sink: Sink, label: str) -> AssetEntry:
    from .index import normalize

    for key in raw:
        if key not in KEYS:
            sink.warning(
                f"{path}: {label}: unknown key '{key}' ignored{did_you_mean(key, KEYS)}", code="asset-manifest"
            )
    noun = normalize(_text(raw, "noun", required=True))
    synonyms = raw.get("synonyms", [])
    if not isinstance(synonyms, list) or not all(isinstance(s, str) and s.strip() for s in synonyms):
        raise EntryError("'synonyms' must be a list of words, e.g. synonyms = [\"kettle\"]")
    values = {key: _positive(raw, key) for key in POSITIVE}
    if values["scale"] is not None and any(values[k] is not None for k in SIZES):
        raise EntryError("give either 'scale' or sizes ('width', 'depth', 'height'), not both")
    if values["mass"] is not None and values["density"] is not None:
        raise EntryError("give either 'mass' or 'density', not both")
    up, front = _axis(raw, "up"), _axis(raw, "front")
    if up is not None and front is not None and any(a * b for a, b in zip(up, front)):
        raise EntryError(f"'front' {raw['front']} must be perpendicular to 'up' {raw['up']}")
    return AssetEntry(
        noun=noun,
        file=_model_file(raw, folder),
        manifest=path,
        synonyms=tuple(dict.fromkeys(normalize(s) for s in synonyms if normalize(s) != noun)),
        sizes=tuple(values[k] for k in SIZES),
        scale=values["scale"],
        up=up,
        front=front,
        collision=_choice(raw, "collision", COLLISION, "decompose"),
        color=_color(raw),
        material=_material(raw),
        friction=_number(raw, "friction", low=0.0),
        mass=values["mass"],
        density=values["density"],
        category=_text(raw, "category") or "asset",
        **{flag: _flag(raw, flag) for flag in FLAGS},
        **{key: _number(raw, key, low=0.0, high=1.0) for key in FRACTIONS},
    )


def _text(raw: dict, key: str, required: bool = False) -> str | None:
    value = raw.get(key)
    if value is None and not required:
        return None
    if not isinstance(value, str) or not value.strip():
        raise EntryError(f"missing '{key}'" if value is None else f"'{key}' must be a non-empty string")
    return value.strip()


def _model_file(raw: dict, folder: str) -> str:
    name = _text(raw, "file", required=True)
    path = os.path.join(folder, name)
    if not os.path.isfile(path):
        raise EntryError(f"file '{name}' not found")
    if not name.lower().endswith(MESH_SUFFIXES + USD_SUFFIXES):
        kinds = ", ".join(MESH_SUFFIXES + USD_SUFFIXES)
        raise EntryError(f"file '{name}': unsupported format '{os.path.splitext(name)[1]}' (use one of {kinds})")
    return path


def _number(raw: dict, key: str, low: float | None = None, high: float | None = None) -> float | None:
    value = raw.get(key)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise EntryError(f"'{key}' must be a number, not {value!r}")
    if (low is not None and value < low) or (high is not None and value > high):
        span = f"between {low:g} and {high:g}" if high is not None else f"at least {low:g}"
        raise EntryError(f"'{key}' = {value:g} must be {span}")
    return float(value)


UNITS = {"mass": "kg", "density": "kg/m³", "scale": "a factor", **{size: "metres" for size in SIZES}}


def _positive(raw: dict, key: str) -> float | None:
    value = _number(raw, key)
    if value is not None and value <= 0:
        raise EntryError(f"'{key}' = {value:g} must be positive ({UNITS[key]})")
    return value


def _flag(raw: dict, key: str) -> bool:
    value = raw.get(key, False)
    if not isinstance(value, bool):
        raise EntryError(f"'{key}' must be true or false, not {value!r}")
    return value


def _choice(raw: dict, key: str, choices: tuple[str, ...], default: str) -> str:
    value = raw.get(key, default)
    if value not in choices:
        raise EntryError(f"'{key}' = {value!r}: use one of {', '.join(choices)}")
    return value


def _axis(raw: dict, key: str) -> tuple[float, float, float] | None:
    value = raw.get(key)
    if value is None:
        return None
    axis = AXES.get(str(value).strip().upper()) if isinstance(value, str) else None
    if axis is None:
        raise EntryError(f"unknown axis {value!r} for '{key}' (use X, Y, Z, -X, -Y or -Z)")
    return axis


def _color(raw: dict) -> tuple[float, float, float] | None:
    """A colour word, "#rrggbb" (sRGB) or [r, g, b] in 0..1 (linear, like USD's displayColor)."""
    value = raw.get("color")
    if value is None:
        return None
    if isinstance(value, str) and value.startswith("#") and len(value) == 7:
        try:
            return _linear(*(int(value[i : i + 2], 16) for i in (1, 3, 5)))
        except ValueError:
            pass
    elif isinstance(value, str) and color_rgb(value) is not None:
        return color_rgb(value)
    elif (
        isinstance(value, list)
        and len(value) == 3
        and all(isinstance(c, (int, float)) and not isinstance(c, bool) and 0 <= c <= 1 for c in value)
    ):
        return tuple(float(c) for c in value)
    raise EntryError(f'unknown colour {value!r} (a colour word, "#rrggbb" or [r, g, b] in 0..1)')


def _material(raw: dict) -> str | None:
    word = _text(raw, "material")
    if word is None:
        return None
    found = material(word)
    if found is None:
        raise EntryError(f"unknown material '{word}'")
    return found.name
