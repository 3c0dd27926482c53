"""Stage export: USD bytes on disk formats — usda text, usdc crate, a deterministic usdz package —
and validation of a stage with UsdValidation (usd-core 26.11 has no ComplianceChecker)."""

from __future__ import annotations

import io
import struct
import tempfile
import zipfile
from pathlib import Path

from pxr import Usd, UsdValidation

USDZ_ALIGN = 64  # the USDZ spec: every file's data starts at a multiple of 64 bytes from the archive start
ZIP_TIME = (1980, 1, 1, 0, 0, 0)  # the zip epoch: no wall-clock time in the bytes (docs/architecture.md §10)
PAD_HEADER_ID = 0x1986  # the extra-field id Pixar's own usdz writer uses for its alignment padding
ROOT_LAYER = "scene.usdc"


def stage_bytes(stage: Usd.Stage, fmt: str) -> bytes:
    """The root layer of `stage` as `fmt` bytes ("usda", "usdc" or "usdz")."""
    layer = stage.GetRootLayer()
    if fmt == "usda":
        return layer.ExportToString().encode("utf-8")
    if fmt == "usdc":
        return _crate_bytes(layer)
    if fmt == "usdz":
        return pack_usdz({ROOT_LAYER: _crate_bytes(layer)})
    raise ValueError(f"not a USD format: {fmt!r}")


def _crate_bytes(layer) -> bytes:
    # Sdf writes crate files only to a path; the temporary directory never outlives the call.
    with tempfile.TemporaryDirectory(prefix="avdtc-usd-") as tmp:
        path = Path(tmp) / ROOT_LAYER
        if not layer.Export(str(path)):
            raise RuntimeError("usd-core could not write the usdc layer")
        return path.read_bytes()


def pack_usdz(files: dict[str, bytes]) -> bytes:
    """A usdz archive of `files` in the given order (the first is the root layer): stored, not
    compressed, data 64-byte aligned through padding in each local header's extra field, and the
    fixed zip epoch as every entry's time, so equal inputs give equal bytes."""
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_STORED, allowZip64=False) as zf:
        for name, data in files.items():
            info = zipfile.ZipInfo(name, date_time=ZIP_TIME)
            info.compress_type = zipfile.ZIP_STORED
            info.create_system = 3  # unix, whatever the host: the same bytes on every machine
            info.external_attr = 0o644 << 16
            info.extra = _padding(out.tell(), name)
            zf.writestr(info, data)
    return out.getvalue()


def _padding(header_offset: int, name: str) -> bytes:
    """An extra field that pushes the entry's data to the next USDZ_ALIGN boundary."""
    data_start = header_offset + 30 + len(name.encode("utf-8")) + 4  # local header, name, extra id+size
    pad = -data_start % USDZ_ALIGN
    return struct.pack("<HH", PAD_HEADER_ID, pad) + b"\0" * pad


def validation_errors(stage: Usd.Stage) -> list[str]:
    """Every error (not warning) that the registered UsdValidation validators report on `stage`."""
    return sorted(
        e.GetErrorAsString() for e in _findings(stage) if e.GetType() == UsdValidation.ValidationErrorType.Error
    )


def validation_report(stage: Usd.Stage) -> list[str]:
    """Every finding (errors and warnings) of the registered validators, for tests and debugging."""
    return sorted(e.GetErrorAsString() for e in _findings(stage))


def _findings(stage: Usd.Stage):
    validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
    return [e for e in UsdValidation.ValidationContext(validators).Validate(stage) if not e.HasNoError()]
