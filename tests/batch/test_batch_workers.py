"""Batch stage: the local executor survives a worker that dies, and a job never raises."""

import hashlib
import time

from avdt_compiler.batch.local import CRASHED, LocalExecutor
from avdt_compiler.batch.work import Job, Settings, compile_job
from avdt_compiler.options import Options

import batch_helpers

SETTINGS = Settings(Options(), ("json",))


def _job(name: str, data: bytes) -> Job:
    return Job(name, "scene", data, hashlib.sha256(data).hexdigest())


def test_a_worker_that_dies_fails_only_its_own_file():
    jobs = [_job(f"f{i}.scene", b"DIE" if i == 3 else f"x{i}".encode()) for i in range(8)]
    with LocalExecutor(SETTINGS, 2, warm_nlp=False, task=batch_helpers.echo_or_die) as ex:
        results = {r.input: r for r in ex.map(jobs)}
    assert sorted(results) == sorted(j.input for j in jobs)
    assert results["f3.scene"].status == "failed" and CRASHED in results["f3.scene"].diagnostics
    for j in jobs:
        if j.input != "f3.scene":
            assert results[j.input].status == "ok", results[j.input].diagnostics
            assert results[j.input].outputs == {"json": j.data}


def test_a_pool_that_breaks_while_results_are_read_loses_no_file():
    # the first result comes back while SLOWDIE is still running; the reader holds on to it until
    # that worker has died, so the next files are handed to a pool that is already broken
    jobs = [_job("slow.scene", b"SLOWDIE")] + [_job(f"f{i}.scene", f"x{i}".encode()) for i in range(9)]
    results = {}
    with LocalExecutor(SETTINGS, 2, warm_nlp=False, task=batch_helpers.echo_or_die) as ex:
        for r in ex.map(jobs):
            if not results:
                time.sleep(1.0)
            results[r.input] = r
    assert sorted(results) == sorted(j.input for j in jobs)
    assert results["slow.scene"].status == "failed" and CRASHED in results["slow.scene"].diagnostics
    assert all(results[j.input].status == "ok" for j in jobs[1:]), {k: r.diagnostics for k, r in results.items()}


def test_start_up_brings_up_every_worker_before_work_starts():
    with LocalExecutor(SETTINGS, 2, warm_nlp=False, task=batch_helpers.echo_or_die) as ex:
        ex.start(files=5)
        assert len(ex.worker_pids) == 2 and ex.startup_seconds > 0
        assert [r.status for r in ex.map([_job("a.scene", b"a")])] == ["ok"]
    with LocalExecutor(SETTINGS, 4, warm_nlp=False, task=batch_helpers.echo_or_die) as ex:
        ex.start(files=1)  # no more workers than files
        assert len(ex.worker_pids) == 1


def test_a_job_reports_undecodable_bytes_as_a_diagnostic_not_an_exception():
    result = compile_job(_job("junk.txt", b"ok\xff\xfe\x00"), SETTINGS)
    assert result.status == "failed" and result.errors == 1 and not result.outputs
    assert result.diagnostics.startswith("junk.txt:1:3: error: invalid UTF-8")
    assert result.sha256 == hashlib.sha256(b"ok\xff\xfe\x00").hexdigest()
