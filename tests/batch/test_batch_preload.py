"""Batch stage: local workers fork from a forkserver that preloaded spaCy and the native libraries."""

import multiprocessing
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif(
    "forkserver" not in multiprocessing.get_all_start_methods(), reason="no forkserver here"
)
# The forkserver is one per process and keeps the preload it started with, so the check runs in
# a fresh interpreter: earlier tests in this session may have started one without it.
SCRIPT = """
import hashlib
from avdt_compiler.batch.local import LocalExecutor
from avdt_compiler.batch.work import Job, Settings
from avdt_compiler.options import Options
import batch_helpers

jobs = [Job(f"f{i}", "text", b"x", hashlib.sha256(b"x").hexdigest()) for i in range(4)]
with LocalExecutor(Settings(Options(), ("json",)), 2, warm_nlp=WARM, task=batch_helpers.forkserver_libraries) as ex:
    for r in ex.map(jobs):
        print(r.outputs["json"].decode(), "|", r.outputs["loaded"].decode())
"""


def _run(warm: bool) -> list[str]:
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(Path(__file__).parent), *sys.path]))
    p = subprocess.run(
        [sys.executable, "-c", SCRIPT.replace("WARM", str(warm))], capture_output=True, text=True, env=env, timeout=300
    )
    assert p.returncode == 0, p.stderr
    return p.stdout.splitlines()


def _workers(warm: bool) -> list[tuple[list[str], str]]:
    """Per job: the heavy libraries its worker's forkserver has mapped, and whether the worker
    held spaCy's pipeline ("1") or not ("0")."""
    lines = _run(warm)
    assert len(lines) == 4
    return [(libraries.split(), loaded.strip()) for libraries, loaded in (line.split("|") for line in lines)]


def test_workers_fork_from_a_forkserver_that_loaded_the_libraries_once():
    assert _workers(True) == [(["libmujoco", "libusd_", "_multiarray_umath"], "1")] * 4


def test_a_scene_only_batch_does_not_preload_the_english_model():
    for libraries, loaded in _workers(False):
        assert "libmujoco" not in libraries and loaded == "0"  # spaCy never loaded at all
