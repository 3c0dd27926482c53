"""Shared helpers of the command-line tests: run the installed `avdtc` as a subprocess."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
AVDTC = Path(sys.executable).with_name("avdtc")
LIVING = ROOT / "examples" / "living_room.scene"


def avdtc(*args, stdin: bytes | None = None, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    """Run `avdtc ARGS`; `.out` and `.err` hold the decoded streams, and no run may end in a traceback."""
    proc = subprocess.run([str(AVDTC), *map(str, args)], input=stdin, capture_output=True, cwd=cwd, timeout=120)
    proc.out, proc.err = proc.stdout.decode("utf-8"), proc.stderr.decode("utf-8", "replace")
    assert "Traceback" not in proc.err, proc.err
    return proc


def without_spans(doc):
    """An IR JSON document without its `source` spans, for comparing content."""
    if isinstance(doc, dict):
        return {k: without_spans(v) for k, v in doc.items() if k != "source"}
    if isinstance(doc, list):
        return [without_spans(v) for v in doc]
    return doc
