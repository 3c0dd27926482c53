"""Batch stage, step 3 (local): run the jobs on a pool of worker processes on this machine.

Workers start with 'forkserver' (or 'spawn' where there is none), never 'fork': a fork of a
driver that has loaded spaCy, MuJoCo or usd-core threads is not safe. The forkserver itself
preloads spaCy's model and the native libraries (`preload`), so a worker is a cheap fork of a
process that has never run a thread; each worker then builds its Context once
(`work.init_worker`). A worker that dies (a segfault in a native
library, the kernel's out-of-memory killer) breaks the whole pool and every file then in flight;
those files are re-run one at a time in a fresh single-worker pool, so only the file that kills
its worker again is recorded as crashed and all the others get their real results.
"""

from __future__ import annotations

import itertools
import multiprocessing
import os
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool

from .work import ExecutorError, Job, Result, Settings, compile_job, failed, init_worker, ready, worker_environment

CRASHED = (
    "the worker process died while compiling this file (a crash in a native library, or killed, e.g. out of memory)"
)


def start_method() -> str:
    return "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"


class LocalExecutor:
    """`map(jobs)` yields one Result per job, in completion order, whatever happens to a worker."""

    name = "local"

    def __init__(
        self, settings: Settings, jobs: int, warm_nlp: bool, task: Callable[[Job, Settings], Result] = compile_job
    ) -> None:
        self.settings, self.jobs, self.warm_nlp, self.task = settings, max(1, jobs), warm_nlp, task
        self.startup_seconds = 0.0
        self.worker_pids: set[int] = set()  # of the workers that answered at start-up
        self._pool: ProcessPoolExecutor | None = None

    def __enter__(self) -> LocalExecutor:
        return self

    def __exit__(self, *exc) -> None:
        self._close()

    def _new_pool(self, workers: int) -> ProcessPoolExecutor:
        threads = max(1, available_cpus() // workers)
        context = multiprocessing.get_context(start_method())
        if start_method() == "forkserver":
            _start_forkserver(context, threads, self.warm_nlp)
        return ProcessPoolExecutor(
            max_workers=workers,
            mp_context=context,
            initializer=init_worker,
            initargs=(self.settings, self.warm_nlp, threads),
        )

    def start(self, files: int | None = None) -> None:
        """Start the workers (no more than there are files) and wait for their initializers, so
        start-up is measured apart from work."""
        t0 = time.perf_counter()
        self.jobs = min(self.jobs, files or self.jobs)
        self._pool = self._new_pool(self.jobs)
        # the pool spawns a worker per submission while none is idle; a worker that is ready
        # first may answer several of these no-op tasks, so ask until every worker has answered
        pids = self.worker_pids
        try:
            while len(pids) < self.jobs and time.perf_counter() - t0 < 120:
                pids |= {f.result() for f in [self._pool.submit(ready) for _ in range(self.jobs - len(pids))]}
        except BrokenProcessPool:
            self._close()
            raise ExecutorError(
                "the worker processes died while starting (loading the pipeline's libraries); "
                "try `avdtc` on one file to see why"
            ) from None
        self.startup_seconds = time.perf_counter() - t0

    def map(self, jobs: Iterable[Job]) -> Iterator[Result]:
        if self._pool is None:
            self.start()
        pending = iter(jobs)
        window = 2 * self.jobs  # enough queued to keep every worker busy, few bytes held in memory
        inflight: dict = {}
        while True:
            broken = False
            batch = _take(pending, window - len(inflight))
            for n, job in enumerate(batch):
                self._pool = self._pool or self._new_pool(self.jobs)  # after a crash, only if work is left
                try:
                    inflight[self._pool.submit(self.task, job, self.settings)] = job
                except BrokenProcessPool:
                    # a worker died while the caller held the last result: these files were never
                    # handed out, so they go back to the queue for the next pool, not to the suspects
                    pending = itertools.chain(batch[n:], pending)
                    broken = True
                    break
            if not inflight:
                if broken:
                    self._close()
                    continue
                return
            done, _ = wait(inflight, return_when=FIRST_COMPLETED)
            for fut in done:
                job = inflight.pop(fut)
                try:
                    yield fut.result()
                except BrokenProcessPool:
                    broken = True
                    inflight[fut] = job  # a suspect, like every file still in flight
                except Exception as exc:  # e.g. a job that cannot be pickled
                    yield failed(job, f"internal error: {type(exc).__name__}: {exc}")
            if broken:
                suspects = []
                wait(inflight)  # a broken pool fails every remaining future promptly
                for fut, job in inflight.items():
                    exc = fut.exception()
                    if exc is None:  # finished before the pool broke: keep its result
                        yield fut.result()
                    elif isinstance(exc, BrokenProcessPool):
                        suspects.append(job)
                    else:
                        yield failed(job, f"internal error: {type(exc).__name__}: {exc}")
                inflight.clear()
                self._close()
                yield from self._isolate(suspects)

    def _isolate(self, suspects: list[Job]) -> Iterator[Result]:
        pool = None
        for job in suspects:
            pool = pool or self._new_pool(1)
            try:
                result = pool.submit(self.task, job, self.settings).result()
            except BrokenProcessPool:
                result = failed(job, CRASHED)
                pool.shutdown(wait=True, cancel_futures=True)
                pool = None
            yield result
        if pool is not None:
            pool.shutdown(wait=True)

    def _close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None


def _start_forkserver(context, threads: int, warm_nlp: bool) -> None:
    """Start this process's forkserver (once; later calls find it running) with the preload and
    with native thread pools capped to each worker's share: those libraries read the limits when
    the forkserver loads them, and a fork inherits them. The driver's environment is restored."""
    from multiprocessing import forkserver

    if warm_nlp:
        context.set_forkserver_preload([f"{__package__}.preload"])
    settings = worker_environment(threads, os.environ)
    os.environ.update(settings)
    try:
        forkserver.ensure_running()
    finally:
        for name in settings:
            os.environ.pop(name, None)


def available_cpus() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def _take(it: Iterator[Job], n: int) -> list[Job]:
    out = []
    for _ in range(max(0, n)):
        job = next(it, None)
        if job is None:
            break
        out.append(job)
    return out
