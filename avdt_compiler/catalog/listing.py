"""Stage catalog: `avdtc kinds NOUN…` — which kind each noun maps to, or the whole catalog (no heavy imports)."""

from __future__ import annotations

import sys

from ..diagnostics import Sink, did_you_mean, render
from .index import SPECS, lookup, names, normalize
from .model import Kind


def _flags(kind: Kind) -> str:
    out = []
    if kind.container:
        out.append(f"container@{kind.inner_floor:g}")
    if kind.surface:
        out.append(f"surface@{kind.surface_height:g}")
    out += [f for f in ("hangs", "flat", "rolls") if getattr(kind, f)]
    return ",".join(out) or "-"


def _row(kind: Kind) -> str:
    w, d, h = kind.dims
    syn = ", ".join(kind.synonyms[:4]) + (", …" if len(kind.synonyms) > 4 else "")
    return f"{kind.name:<16} {w:6.3f} x {d:6.3f} x {h:6.3f} m  {kind.category:<11} {kind.material:<10} " \
           f"{_flags(kind):<22} {syn}"


def kinds_command(nouns: list[str], assets: tuple[str, ...]) -> int:
    """Print `NOUN -> KIND (how)` per noun, or one row per kind (name, dims, category, material, flags)."""
    if assets:
        from .assets import load_asset_folders

        sink = Sink()
        load_asset_folders(list(assets), sink)
        for diag in sink.items:
            print(render(diag, None), file=sys.stderr)
    if not nouns:
        print(f"{'kind':<16} {'width x depth x height':<28} {'category':<11} {'material':<10} {'flags':<22} synonyms")
        for name in sorted(SPECS):
            print(_row(SPECS[name].kind))
        print(f"{len(SPECS)} kinds, {len(names()) - len(SPECS)} synonyms")
        return 0
    for noun in nouns:
        kind, how = lookup(noun)
        if kind is None:
            print(f"{noun} -> placeholder box (placeholder{did_you_mean(normalize(noun), names())})")
        else:
            print(f"{noun} -> {kind} ({how})")
    return 0
