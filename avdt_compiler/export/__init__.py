"""Stage export: dispatch a Layout to the writer of one output format (docs/architecture.md §10).

Every writer returns bytes and writes nothing itself (the CLI writes files atomically). The writer
modules import usd-core, trimesh or MuJoCo, so they are imported here only when their format is
asked for: `avdtc check` and `avdtc fmt` never pay for them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ..layout.poses import Layout
    from ..options import Options

USD_FORMATS = ("usda", "usdc", "usdz")


class OutputSkipped(Exception):
    """An output the engine behind it could not make (MuJoCo out of memory for the PNG or the
    MJCF): the compile warns and writes every other output."""


def _engine_call(fmt: str, fn, *args):
    """`fn(*args)`, with MuJoCo's resource errors turned into OutputSkipped; other errors are bugs."""
    try:
        return fn(*args)
    except Exception as exc:  # mujoco raises ValueError or FatalError, both with the engine's text
        text = str(exc)
        if "memory" in text.lower() or "allocate" in text.lower():
            raise OutputSkipped(f"MuJoCo could not make the {fmt} output ({text.strip()})") from exc
        raise


FORMATS = USD_FORMATS + ("glb", "mjcf", "png", "layout")


def export(fmt: str, layout: Layout, provenance: dict, options: Options) -> bytes:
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

        return _engine_call("mjcf", export_mjcf, layout, provenance)
    if fmt == "png":
        from .png import export_png

        return _engine_call("png", export_png, layout, provenance, options)
    if fmt == "layout":
        from .layout_json import export_layout

        return export_layout(layout, provenance)
    raise ValueError(f"unknown output format {fmt!r}; expected one of {', '.join(FORMATS)}")
