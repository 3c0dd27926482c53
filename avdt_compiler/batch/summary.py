"""Batch stage, step 4: the summary file OUTDIR/avdtc-batch.json, which is also the re-run manifest.

It records, for the last run, avdtc's version, the options that change outputs, and per file its
input, outputs (relative to OUTDIR), status, diagnostics, input sha256, seconds, and the files
the outputs were made from besides the input ("depends": asset manifests and the model files
read, path → sha256). A re-run skips a file whose previous record was successful, whose input
bytes and every dependency hash the same, whose options and avdtc version are unchanged, and
whose outputs all still exist.
"""

from __future__ import annotations

import json
from pathlib import Path

from .. import __version__
from ..pipeline import file_hash
from ..sources import atomic_write
from .work import Settings

MANIFEST = "avdtc-batch.json"
MANIFEST_VERSION = 1


def fingerprint(settings: Settings) -> dict:
    """The options a file's outputs depend on (the order of --emit does not matter)."""
    o = settings.options
    return {
        "formats": sorted(settings.formats),
        "seed": o.seed,
        "physics": o.physics,
        "lang_check": o.lang_check,
        "assets": list(o.assets),
        "size": list(o.image_size) if "png" in settings.formats else None,
    }


class Previous:
    """The records of the last run in OUTDIR, usable only if version and options match this run."""

    def __init__(self, outdir: Path, settings: Settings) -> None:
        self.outdir = outdir
        self.records: dict[str, dict] = {}
        self.problem = ""
        doc = self._load(outdir / MANIFEST)
        if doc and doc.get("avdtc") == __version__ and doc.get("options") == fingerprint(settings):
            self.records = {r["input"]: r for r in doc.get("files", []) if isinstance(r, dict) and "input" in r}

    def _load(self, path: Path) -> dict | None:
        try:
            doc = json.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            return None
        except (OSError, ValueError) as exc:  # a damaged manifest only costs a full recompile
            self.problem = f"{path}: cannot read the previous run's manifest ({exc}); recompiling everything"
            return None
        return doc if isinstance(doc, dict) and doc.get("manifest") == MANIFEST_VERSION else None

    def fresh(self, input_path: str, sha256: str) -> dict | None:
        """The previous record if the file's outputs are up to date, else None."""
        rec = self.records.get(input_path)
        if rec is None or rec.get("status") not in ("ok", "skipped") or rec.get("input_sha256") != sha256:
            return None
        outputs = rec.get("outputs") or {}
        if not outputs or not all((self.outdir / p).is_file() for p in outputs.values()):
            return None
        depends = rec.get("depends") or {}
        if not isinstance(depends, dict) or any(file_hash(p) != h for p, h in depends.items()):
            return None  # an asset manifest or model changed (or is gone) since
        return rec


def record(
    input_path: str,
    status: str,
    outputs: dict[str, str],
    sha256: str | None,
    diagnostics: str = "",
    seconds: float = 0.0,
    **extra,
) -> dict:
    rec = {
        "input": input_path,
        "outputs": outputs,
        "status": status,
        "diagnostics": diagnostics,
        "input_sha256": sha256,
        "seconds": round(seconds, 4),
    }
    rec.update({k: v for k, v in extra.items() if v})
    return rec


def write(outdir: Path, settings: Settings, records: list[dict], seconds: float, startup: float, executor: str) -> Path:
    counts = {s: sum(r["status"] == s for r in records) for s in ("ok", "failed", "skipped")}
    doc = {
        "manifest": MANIFEST_VERSION,
        "avdtc": __version__,
        "options": fingerprint(settings),
        "executor": executor,
        "counts": counts,
        "seconds": round(seconds, 3),
        "startup_seconds": round(startup, 3),
        "files": records,
    }
    path = outdir / MANIFEST
    atomic_write(path, (json.dumps(doc, indent=1, ensure_ascii=False) + "\n").encode("utf-8"))
    return path
