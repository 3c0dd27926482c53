"""Batch stage on Ray: the same batch on a local Ray instance gives the local executor's bytes."""

import json
import sys

import pytest

from batch_helpers import EMIT, run, scene, tree_bytes

ray = pytest.importorskip("ray", reason="Ray is an optional extra: pip install 'avdt-compiler[ray]'")


@pytest.fixture(scope="module")
def ray_instance():
    # a private, cheap instance: 2 CPUs, no dashboard, workers' output not echoed into the test
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


def test_ray_compiles_the_twelve_file_batch_to_the_local_executors_bytes(ray_instance, twelve):
    root, *_ = twelve
    assert run(root, "in", "-o", "ray", "--executor", "ray", *EMIT) == 1
    local, remote = tree_bytes(root / "out2"), tree_bytes(root / "ray")
    assert len(remote) == 22 and remote == local
    doc = json.loads((root / "ray/avdtc-batch.json").read_text())
    assert doc["executor"] == "ray" and doc["counts"] == {"ok": 11, "failed": 1, "skipped": 0}
    junk = next(r for r in doc["files"] if r["input"] == "in/bad/junk.scene")
    assert "invalid UTF-8" in junk["diagnostics"]
    assert ray.is_initialized()  # a Ray instance the batch did not start is left running


def scenes(root, n=3):
    (root / "in").mkdir()
    for i in range(n):
        (root / f"in/s{i}.scene").write_text(scene(i), encoding="utf-8")


def test_a_rerun_on_ray_skips_what_is_up_to_date(ray_instance, tmp_path):
    scenes(tmp_path)
    assert run(tmp_path, "in", "-o", "out", "--executor", "ray", *EMIT) == 0
    (tmp_path / "in/s1.scene").write_text(scene(1) + "plate on table\n", encoding="utf-8")
    assert run(tmp_path, "in", "-o", "out", "--executor", "ray", *EMIT) == 0
    counts = json.loads((tmp_path / "out/avdtc-batch.json").read_text())["counts"]
    assert counts == {"ok": 1, "failed": 0, "skipped": 2}


def test_another_driver_joins_the_instance_by_address(ray_instance, tmp_path):
    """What `avdtc batch … --executor ray --address HEAD:6379` does on a real cluster."""
    import subprocess

    scenes(tmp_path)
    address = ray.get_runtime_context().gcs_address
    code = "import sys; from avdt_compiler.commands.batch import batch_command; sys.exit(batch_command(sys.argv[1:]))"
    proc = subprocess.run(
        [sys.executable, "-c", code, "in", "-o", "out", "--executor", "ray", "--address", address, *EMIT],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    assert "3 ok, 0 with warnings, 0 failed, 0 skipped" in proc.stderr
    assert len(tree_bytes(tmp_path / "out")) == 6


def test_a_ray_worker_that_dies_fails_only_its_own_file(ray_instance):
    import hashlib

    from avdt_compiler.batch.ray_executor import RayExecutor
    from avdt_compiler.batch.work import Job, Settings
    from avdt_compiler.options import Options

    import batch_helpers

    ray.cloudpickle.register_pickle_by_value(batch_helpers)  # Ray's workers do not see tests/ on sys.path
    jobs = [Job(f"f{i}", "scene", d, hashlib.sha256(d).hexdigest()) for i, d in enumerate([b"a", b"DIE", b"c", b"d"])]
    with RayExecutor(Settings(Options(), ("json",)), None, None, task=batch_helpers.echo_or_die) as ex:
        results = {r.input: r for r in ex.map(jobs)}
    assert results["f1"].status == "failed"
    assert "the Ray task failed: WorkerCrashedError: The worker died" in results["f1"].diagnostics
    assert [results[f].outputs["json"] for f in ("f0", "f2", "f3")] == [b"a", b"c", b"d"]


def test_an_address_where_no_cluster_listens_fails_fast_and_clearly(tmp_path, capsys):
    import socket

    with socket.socket() as s:  # a port that was free a moment ago
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    scenes(tmp_path)
    assert run(tmp_path, "in", "-o", "out", "--executor", "ray", "--address", f"127.0.0.1:{port}", *EMIT) == 1
    assert f"cannot reach the Ray cluster at 127.0.0.1:{port}" in capsys.readouterr().err
