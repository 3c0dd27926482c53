"""Stage catalog: the listing `avdtc kinds` prints — which kind each noun maps to, or the whole catalog (no heavy imports).

Reading the user's manifests is light; their model files are not opened here (a listing of a
large library must not read and decompose every mesh), so an asset row shows the sizes its
manifest declares.
"""

from __future__ import annotations

from .asset_manifest import AssetEntry
from .assets import AssetIndex
from .catalog import Catalog
from .index import NOT_PHYSICAL, SPECS, SYNONYMS, normalize
from .kind_types import Kind

HEADER = f"{'kind':<16} {'width x depth x height':<28} {'category':<11} {'material':<10} {'flags':<22} synonyms"


def _flags(kind: Kind) -> str:
    out = []
    if kind.container:
        out.append(f"container@{kind.inner_floor:g}")
    if kind.surface:
        out.append(f"surface@{kind.surface_height:g}")
    out += [f for f in ("hangs", "flat", "ground", "rolls", "folds") if getattr(kind, f)]
    out += [
        word
        for f, word in (
            ("wall_mount", "wall"),
            ("mountable", "mountable"),
            ("ceiling_mount", "ceiling"),
            ("backs_to_wall", "back"),
            ("opening", "opening"),
        )
        if getattr(kind, f)
    ]
    return ",".join(out) or "-"


def _synonyms(synonyms) -> str:
    return ", ".join(synonyms[:4]) + (", …" if len(synonyms) > 4 else "")


def _row(kind: Kind) -> str:
    w, d, h = kind.dims
    return (
        f"{kind.name:<16} {w:6.3f} x {d:6.3f} x {h:6.3f} m  {kind.category:<11} {kind.material:<10} "
        f"{_flags(kind):<22} {_synonyms(kind.synonyms)}"
    )


def _asset_row(entry: AssetEntry) -> str:
    sizes = " x ".join(f"{v:6.3f}" if v is not None else "     -" for v in entry.sizes)
    flags = ",".join(f for f in ("container", "surface", "hangs", "flat", "rolls") if getattr(entry, f)) or "-"
    return (
        f"{entry.noun:<16} {sizes} m  {entry.category:<11} {entry.material or '-':<10} {flags:<22} "
        f"{_synonyms(entry.synonyms)}  [{entry.file}]"
    )


def describe(catalog: Catalog, noun: str) -> str:
    """`NOUN -> KIND (how)`, `NOUN -> box (placeholder)` or `NOUN -> - (not physical)`."""
    target, how = catalog.lookup(noun)
    if how == NOT_PHYSICAL:
        return f"{noun} -> - (not physical)"
    if target is None:
        from ..diagnostics import did_you_mean

        return f"{noun} -> box (placeholder){did_you_mean(normalize(noun), catalog.names())}"
    return f"{noun} -> {target} ({how})"


def list_catalog(index: AssetIndex) -> None:
    print(HEADER)
    for name in sorted(SPECS):
        replaced = " (replaced by an asset)" if index.entry(name) else ""
        print(_row(SPECS[name].kind) + replaced)
    for noun in sorted(index.entries):
        print(_asset_row(index.entries[noun]))
    assets = f", {len(index.entries)} assets" if index.entries else ""
    print(f"{len(SPECS)} kinds, {len(SYNONYMS)} synonyms{assets}")
