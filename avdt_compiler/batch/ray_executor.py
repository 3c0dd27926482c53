"""Batch stage, step 3 (Ray): run the jobs as Ray tasks, on a cluster or on a local Ray instance.

One task per file runs the same `work.compile_job` as a local worker; it gets the input's bytes
and returns the outputs' bytes, so the driver writes everything and the cluster's nodes need no
disk shared with it (they need avdt-compiler installed, like any Ray dependency). Ray reuses its
worker processes, so each one builds its Context and loads spaCy once, on its first file. A task
whose worker or node dies is retried once by Ray, then recorded as failed; the batch goes on.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable, Iterable, Iterator

from .work import ExecutorError, Job, Result, Settings, compile_job, failed, version

INSTALL_HINT = "--executor ray needs Ray: pip install 'avdt-compiler[ray]'"


class RayUnavailable(ExecutorError):
    """Ray is not installed or the cluster cannot be reached; the message says which."""


def import_ray():
    try:
        import ray
    except ImportError:
        raise RayUnavailable(INSTALL_HINT) from None
    return ray


class RayExecutor:
    """`map(jobs)` yields one Result per job as tasks finish; Ray is started here unless already up."""

    name = "ray"

    def __init__(
        self,
        settings: Settings,
        address: str | None,
        jobs: int | None,
        task: Callable[[Job, Settings], Result] = compile_job,
    ) -> None:
        self.settings, self.address, self.jobs, self.task = settings, address, jobs, task
        self.ray = import_ray()
        self.startup_seconds = 0.0
        self._owned = False  # shut Ray down at the end only if this executor started it

    def __enter__(self) -> RayExecutor:
        return self

    def __exit__(self, *exc) -> None:
        if self._owned:
            self.ray.shutdown()
            self._owned = False

    def start(self, files: int | None = None) -> None:
        t0 = time.perf_counter()
        if self.address and (why := unreachable(self.address)):
            raise RayUnavailable(
                f"cannot reach the Ray cluster at {self.address}: {why} "
                "(is `ray start --head` running there, and is the port open?)"
            )
        if not self.ray.is_initialized():  # else this process is already a Ray driver: use its cluster
            self._init()
            self._owned = True
        self._check_workers()
        self.startup_seconds = time.perf_counter() - t0

    def _check_workers(self) -> None:
        """One probe task first: a cluster without avdtc (or with another version) fails once, clearly."""
        from .. import __version__

        try:
            theirs = self.ray.get(self.ray.remote(num_cpus=1)(version).remote())
        except self.ray.exceptions.RayError as exc:
            raise RayUnavailable(
                "the Ray workers cannot run avdtc (install avdt-compiler on every node): "
                f"{type(exc).__name__}: {_gist(exc)}"
            ) from None
        if theirs != __version__:
            raise RayUnavailable(
                f"the Ray workers run avdtc {theirs} and this driver avdtc {__version__}: "
                "install the same version on every node"
            )

    def _init(self) -> None:
        ray = self.ray
        try:
            if self.address:
                ray.init(address=self.address, log_to_driver=False)
            else:  # a private local instance: no dashboard, workers' output not echoed here
                ray.init(num_cpus=self.jobs, include_dashboard=False, log_to_driver=False)
        except Exception as exc:  # ConnectionError, a timeout, a bad address: say where and why
            where = f"the Ray cluster at {self.address}" if self.address else "a local Ray instance"
            raise RayUnavailable(f"cannot start or reach {where}: {type(exc).__name__}: {exc}") from None

    def map(self, jobs: Iterable[Job]) -> Iterator[Result]:
        ray = self.ray
        if not ray.is_initialized():
            self.start()
        task = ray.remote(num_cpus=1, max_retries=1)(self.task)
        settings = ray.put(self.settings)
        # a bounded window keeps the driver's memory and Ray's bookkeeping flat for huge batches
        window = max(8, 2 * int(ray.cluster_resources().get("CPU", 1)))
        pending = iter(jobs)
        inflight: dict = {}
        while True:
            while len(inflight) < window and (job := next(pending, None)) is not None:
                inflight[task.remote(job, settings)] = job
            if not inflight:
                return
            done, _ = ray.wait(list(inflight), num_returns=1)
            for ref in done:
                yield self._result(ref, inflight.pop(ref))

    def _result(self, ref, job: Job) -> Result:
        try:
            return self.ray.get(ref)
        except self.ray.exceptions.RayError as exc:  # worker crashed, node lost, object lost
            return failed(job, f"the Ray task failed: {type(exc).__name__}: {_gist(exc)}", tb=str(exc))


def unreachable(address: str) -> str:
    """Why nothing answers at HOST:PORT, or '' (also for 'auto' and ray:// addresses, left to Ray).

    Ray itself keeps retrying a dead address for minutes; one TCP connection tells in seconds."""
    import socket

    host, _, port = address.rpartition(":")
    if "://" in address or not host or not port.isdigit():
        return ""
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=5).close()
    except OSError as exc:
        return exc.strerror or str(exc) or type(exc).__name__
    return ""


def _gist(exc: Exception) -> str:
    """The line of a Ray error that says what went wrong: its last, without terminal colours
    (the first names the task and the worker's pid)."""
    lines = [line.strip() for line in re.sub(r"\x1b\[[0-9;]*m", "", str(exc)).splitlines() if line.strip()]
    return lines[-1] if lines else type(exc).__name__
