"""Batch stage, step 2: compile one file inside a worker, returning a record instead of raising.

The same `compile_job` runs in a local worker process and in a Ray task. It receives the input's
bytes (read by the driver, which also hashed them) and returns the outputs' bytes, so neither
executor needs a disk shared with the driver. One `Context` (relation registry, options) is
built per process and reused; spaCy is loaded once per process by the front end's cached loader.
"""

from __future__ import annotations

import time
import traceback
from dataclasses import dataclass, field

from ..diagnostics import render
from ..options import Options


class ExecutorError(Exception):
    """The executor cannot run any file (workers die at start-up, no cluster); the message says why."""


@dataclass(frozen=True)
class Settings:
    """What every job of one batch shares: the compile options and the formats to emit."""

    options: Options
    formats: tuple[str, ...]


@dataclass(frozen=True)
class Job:
    input: str  # display name: diagnostics and USD provenance name the file as the user gave it
    language: str  # "text" or "scene"
    data: bytes
    sha256: str
    # the input's folder, absolute: a .scene file's `assets`/`model` paths are relative to it, and
    # a worker's working directory is its forkserver's (or a cluster node's), not the driver's
    directory: str = ""


@dataclass
class Result:
    input: str
    status: str  # "ok" or "failed"
    diagnostics: str = ""  # rendered, `file:line:col: severity: message` with carets
    errors: int = 0
    warnings: int = 0
    outputs: dict[str, bytes] = field(default_factory=dict)
    seconds: float = 0.0
    sha256: str = ""  # of the bytes compiled, which the manifest records
    traceback: str = ""  # only for an internal error or a crashed worker
    dependencies: dict[str, str] = field(default_factory=dict)  # asset files read: path → sha256


def failed(job: Job, message: str, *, tb: str = "", seconds: float = 0.0) -> Result:
    """A record for a file that never got a diagnostic of its own (a crash, an unwritable output)."""
    return Result(
        job.input,
        "failed",
        f"{job.input}: error: {message}",
        errors=1,
        seconds=seconds,
        sha256=job.sha256,
        traceback=tb,
    )


# One Context per worker process: building the registry (entry points) and loading spaCy cost far
# more than compiling a small scene, so a worker pays for them once, not once per file.
_CONTEXT = None


def _context(options: Options):
    global _CONTEXT
    if _CONTEXT is None or _CONTEXT.options != options:
        from ..pipeline import Context

        _CONTEXT = Context(options=options)
    _CONTEXT.timings.clear()
    _CONTEXT.dependencies.clear()
    return _CONTEXT


# Native thread pools (OpenBLAS under numpy and spaCy, OpenMP, USD's work pool) size themselves
# to every CPU; with several workers that oversubscribes the machine, so each worker gets its share.
THREAD_LIMITS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "PXR_WORK_THREAD_LIMIT")


def init_worker(settings: Settings, warm_nlp: bool, threads: int) -> None:
    """Process-pool initializer: ignore Ctrl-C (the driver handles it), cap native threads (read by
    those libraries when they load, which is after this), build the Context, warm up."""
    import os
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    os.environ.update(worker_environment(threads, os.environ))
    warm_up(settings, "text" if warm_nlp else "scene")


def worker_environment(threads: int, environ) -> dict[str, str]:
    """The variables a worker process sets: each native thread pool capped to `threads`, unless
    the user set its limit (theirs wins)."""
    found = {name: str(threads) for name in THREAD_LIMITS if name not in environ}
    if "PXR_WORK_THREAD_LIMIT" in found:  # USD prints a banner for every overridden setting
        found.setdefault("TF_ENV_SETTING_ALERTS_ENABLED", environ.get("TF_ENV_SETTING_ALERTS_ENABLED", "0"))
    return found


# A tiny scene compiled once per worker before any input: it loads spaCy (English only), imports
# the stages' heavy libraries and fills their caches, so start-up is paid, and measured, apart from
# the files; which modules that takes is the pipeline's business, not the batch's.
WARM_UP = {"text": "A bowl is on a table.\n", "scene": "table\nbowl on table\n"}


def warm_up(settings: Settings, language: str) -> None:
    from ..pipeline import compile_text

    ctx = _context(settings.options)
    try:
        compile_text("<warm-up>", WARM_UP[language], language, list(settings.formats), ctx=ctx, report_plugins=False)
    except Exception:  # a broken stage is reported by the first real file that needs it
        pass


def ready() -> int:
    """A no-op task: answers, with the worker's pid, once the worker's initializer has finished."""
    import os

    time.sleep(0.02)  # hold this worker a moment so the next no-op reaches another one
    return os.getpid()


def version() -> str:
    """The avdtc version a worker runs; a cluster's nodes must run the driver's (outputs record it)."""
    from .. import __version__

    return __version__


def compile_job(job: Job, settings: Settings) -> Result:
    """Compile one input to every requested format; never raises."""
    from ..pipeline import compile_text

    t0 = time.perf_counter()
    try:
        ctx = _context(settings.options)
        ctx.base_dir = job.directory or None
        result = compile_text(job.input, job.data, job.language, list(settings.formats), ctx=ctx)
    except Exception as exc:  # a bug in avdtc must cost one file, not the batch
        return failed(
            job,
            f"internal error: {type(exc).__name__}: {exc} (this is a bug in avdtc)",
            tb=traceback.format_exc(),
            seconds=time.perf_counter() - t0,
        )
    return Result(
        input=job.input,
        status="failed" if result.failed else "ok",
        diagnostics="\n".join(render(d, s.source) for s in result.sinks for d in s.in_order()),
        errors=sum(len(s.errors) for s in result.sinks),
        warnings=result.warnings,
        outputs=result.outputs,
        seconds=time.perf_counter() - t0,
        sha256=job.sha256,
        dependencies=dict(ctx.dependencies),
    )
