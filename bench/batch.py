"""Benchmark of the batch stage: files per second at --jobs 1 and --jobs 2, measured in one run.

Generates 200 English scene descriptions (seeded, so every run compiles the same texts), compiles
them with `avdtc batch` once per job count, as a user would, and reads the timings back from the
batch summary. Two rates are printed: end to end (including start-up: the forkserver loading
spaCy and the native libraries once, and the workers forking from it), and after start-up (the
steady rate a long batch runs at); the target is ≥ 1.7× on 2 cores. Start-up is a fixed cost of
~3 s whatever the job count, so the end-to-end ratio depends on the batch's length: 200 files
(~40 s at one job) is short for a dataset run, long enough that start-up is not the measurement.

What the machine itself gives is measured in the same run: the ratio of a pure-Python CPU loop run
in N processes at once against one, and, on Linux, the share of busy CPU time the hypervisor took
("steal") during each batch. On a virtual machine whose host is busy, two CPU-bound processes may
get far less than two cores (seen here: 39 % steal, 1.25× for the loop); the batch's ratio is then
best read against the loop's ("efficiency": 100 % = as parallel as this machine allowed), or
with each run's rate divided by the share of CPU time it was not robbed of ("steal-adjusted": an
estimate of the ratio on dedicated cores, labelled as such). s/file is the mean time one file took inside
its worker: if it grows with the job count, the workers compete for something (cores, memory
bandwidth, another program). Not a timed test.

    .venv/bin/python bench/batch.py [--files 200] [--emit usda] [--jobs 1,2] [--rounds 1]
"""

from __future__ import annotations

import argparse
import json
import random
import subprocess
import sys
import tempfile
from pathlib import Path

SURFACES = ["table", "desk", "shelf", "bench", "bed"]
SMALL = ["bowl", "plate", "book", "vase", "cup", "laptop", "box"]
BESIDE = ["chair", "lamp", "plant", "sofa", "cabinet", "dog", "cat"]
SIDES = ["to the left of", "to the right of", "in front of", "behind", "next to"]


def text(rng: random.Random) -> str:
    """A short room: a carpet, a surface on it, things on and beside the surface, fruit in a bowl."""
    surface = rng.choice(SURFACES)
    lines = [f"A {surface} is standing on the carpet."]
    for thing in rng.sample(SMALL, rng.randint(1, 3)):
        lines.append(f"On the {surface} is a {thing}.")
    if "bowl" in " ".join(lines):
        lines.append(f"In the bowl lie {rng.randint(2, 4)} apples.")
    for thing in rng.sample(BESIDE, rng.randint(1, 3)):
        lines.append(f"A {thing} is {rng.choice(SIDES)} the {surface}.")
    return " ".join(lines) + "\n"


def generate(folder: Path, n: int) -> None:
    rng = random.Random(2011)
    for i in range(n):
        path = folder / f"room_{i // 10}" / f"scene_{i:03}.txt"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text(rng), encoding="utf-8")


def run_batch(inputs: Path, out: Path, emit: str, jobs: int) -> dict:
    code = "import sys; from avdt_compiler.commands.batch import batch_command; sys.exit(batch_command(sys.argv[1:]))"
    argv = [
        sys.executable,
        "-c",
        code,
        str(inputs),
        "-o",
        str(out),
        "--emit",
        emit,
        "--jobs",
        str(jobs),
        "--force",
        "--quiet",
    ]
    proc = subprocess.run(argv, capture_output=True, text=True)
    if proc.returncode not in (0, 1):
        sys.exit(f"avdtc batch failed ({proc.returncode}):\n{proc.stderr}")
    return json.loads((out / "avdtc-batch.json").read_text(encoding="utf-8"))


SPIN = "x = 0\nfor i in range(12_000_000):\n    x += i * i\n"  # ~2 s of pure-Python work


def spin_ratio(n: int) -> float:
    """Throughput of n concurrent CPU-bound processes over one: what this machine gives right now."""
    import time

    def wall(k: int) -> float:
        t0 = time.perf_counter()
        procs = [subprocess.Popen([sys.executable, "-c", SPIN]) for _ in range(k)]
        for proc in procs:
            proc.wait()
        return time.perf_counter() - t0

    one = wall(1)
    return n * one / wall(n)


def cpu_times() -> list[int] | None:
    """Linux /proc/stat's aggregate CPU line (user nice system idle iowait irq softirq steal …)."""
    try:
        with open("/proc/stat", encoding="ascii") as f:
            return [int(v) for v in f.readline().split()[1:]]
    except (OSError, ValueError):
        return None


def steal_share(before: list[int] | None, after: list[int] | None) -> float | None:
    if before is None or after is None or len(before) < 8:
        return None
    d = [b - a for a, b in zip(before, after)]
    busy = d[0] + d[1] + d[2] + d[5] + d[6] + d[7]
    return d[7] / busy if busy > 0 else None


def rates(doc: dict) -> tuple[float, float, int]:
    n = doc["counts"]["ok"] + doc["counts"]["failed"]
    return n / doc["seconds"], n / max(1e-9, doc["seconds"] - doc["startup_seconds"]), doc["counts"]["failed"]


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--files", type=int, default=200)
    p.add_argument("--emit", default="usda")
    p.add_argument("--jobs", default="1,2", help="job counts to compare, comma-separated (the first is the base)")
    p.add_argument(
        "--rounds",
        type=int,
        default=1,
        help="run the job counts in turn this many times and keep "
        "each one's fastest run (on a machine shared with other work)",
    )
    args = p.parse_args()
    counts = [int(j) for j in args.jobs.split(",")]
    with tempfile.TemporaryDirectory(prefix="avdtc-bench-") as tmp:
        inputs = Path(tmp, "in")
        generate(inputs, args.files)
        best: dict[int, dict] = {}
        for _ in range(max(1, args.rounds)):  # interleaved, so a burst of other load hits both alike
            for jobs in counts:
                before = cpu_times()
                doc = run_batch(inputs, Path(tmp, f"out{jobs}"), args.emit, jobs)
                doc["steal"] = steal_share(before, cpu_times())
                if (
                    jobs not in best
                    or doc["seconds"] - doc["startup_seconds"] < best[jobs]["seconds"] - best[jobs]["startup_seconds"]
                ):
                    best[jobs] = doc
        machine = {jobs: spin_ratio(jobs) for jobs in counts if jobs > 1}  # right after the batches
        report(args, counts, best, machine)
    return 0


def report(args, counts: list[int], best: dict[int, dict], machine: dict[int, float]) -> None:
    rounds = f", fastest of {args.rounds} rounds" if args.rounds > 1 else ""
    print(f"avdtc batch: {args.files} generated English files, --emit {args.emit}{rounds}")
    print(
        f"{'jobs':>4} {'seconds':>8} {'start-up':>8} {'files/s':>8} {'after start-up':>15} {'s/file':>7} {'failed':>6}"
    )
    base = rates(best[counts[0]])
    for jobs in counts:
        doc = best[jobs]
        total, steady, failed = rates(doc)
        per_file = sum(r["seconds"] for r in doc["files"]) / max(1, len(doc["files"]))
        print(
            f"{jobs:>4} {doc['seconds']:>8.2f} {doc['startup_seconds']:>8.2f} {total:>8.2f} {steady:>15.2f} "
            f"{per_file:>7.3f} {failed:>6}   ratio {total / base[0]:.2f}x end to end, {steady / base[1]:.2f}x after start-up"
        )
        if doc.get("steal") is not None:
            adjusted = ""
            if jobs != counts[0] and best[counts[0]].get("steal") is not None:
                gain = (1 - best[counts[0]]["steal"]) / max(1e-9, 1 - doc["steal"])
                adjusted = (
                    f"; steal-adjusted ratio {total / base[0] * gain:.2f}x end to end, "
                    f"{steady / base[1] * gain:.2f}x after start-up (an estimate for dedicated cores)"
                )
            print(f"     CPU steal during this run: {100 * doc['steal']:.0f} % of busy time{adjusted}")
        if jobs in machine:
            print(
                f"     this machine now: {jobs} CPU-bound processes give {machine[jobs]:.2f}x one; batch efficiency "
                f"{100 * total / base[0] / machine[jobs]:.0f} % end to end, {100 * steady / base[1] / machine[jobs]:.0f} % "
                "after start-up"
            )
        if failed:  # a rate over failed files means little: show why the first one failed
            first = next(r for r in doc["files"] if r["status"] == "failed")
            print(f"     first failure: {first['diagnostics'].splitlines()[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
