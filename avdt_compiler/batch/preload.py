"""Batch stage, step 3 (local): what the forkserver loads once, before it forks any worker.

Imported by the forkserver process itself (`set_forkserver_preload`), so every local worker
starts as a copy of a process that already holds spaCy's English pipeline and the stages'
native libraries: a worker's start-up is a fork instead of a 2–3 s load, the model's memory is
shared copy-on-write, and `--jobs 2` starts as fast as `--jobs 1`. Only imports and the model
load happen here; nothing that starts threads or opens a GPU context (USD's work pool, MuJoCo's
renderer), which a fork would not carry over safely. Any failure is swallowed: the forkserver
ignores only ImportError, and a worker then loads what it needs itself, reporting real errors
against the first file that needs the failing stage.
"""

from __future__ import annotations


def _preload() -> None:
    try:
        from ..physics.mujoco_setup import choose_gl_backend

        choose_gl_backend()  # before mujoco's import reads MUJOCO_GL (a worker inherits what it chose)
        import mujoco  # noqa: F401
        import numpy  # noqa: F401
        import trimesh  # noqa: F401
        from pxr import Sdf, Usd, UsdGeom  # noqa: F401

        from .. import pipeline  # noqa: F401  (the stages' own modules)
        from ..nlp.spacy_model import load_pipeline

        load_pipeline()
    except Exception:  # noqa: BLE001 - see the module docstring
        pass


_preload()
