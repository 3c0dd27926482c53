"""Stage export: dispatch a Layout to the writer of one output format (DESIGN §10).

Every writer returns bytes and writes nothing itself (the CLI writes files atomically). The writer
modules import usd-core, trimesh or MuJoCo, so they are imported here only when their format is
asked for: `avdtc check` and `avdtc fmt` never pay for them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ..layout.model import Layout
    from ..options import Options

USD_FORMATS = ("usda", "usdc", "usdz")
FORMATS = USD_FORMATS + ("glb", "mjcf", "png")


def export(fmt: str, layout: "Layout", provenance: dict, options: "Options") -> bytes:
    """The bytes of `layout` in format `fmt` (one of FORMATS); `provenance` goes into the file's
    metadata where the format has a place for it."""
    if fmt in USD_FORMATS:
        from .usd import export_usd

        return export_usd(layout, provenance, fmt)
    if fmt == "glb":
        from .glb import export_glb

        return export_glb(layout, provenance)
    if fmt == "mjcf":
        from .mjcf import export_mjcf

        return export_mjcf(layout, provenance)
    if fmt == "png":
        from .png import export_png

        return export_png(layout, provenance, options)
    raise ValueError(f"unknown output format {fmt!r}; expected one of {', '.join(FORMATS)}")
