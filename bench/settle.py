"""Benchmark of stage physics: what settling costs beyond MuJoCo's own stepping, and how it scales.

    .venv/bin/python bench/settle.py [--sizes 10,100,1000] [--repeat 3] [--no-text]

For each generated scene (tables with a bowl of 3 apples, crates on the ground; bowls, apples and
crates laid out 2 cm above their supports) it settles once with `settle_mujoco`, then steps a fresh
MjData of the very same model the same number of steps with nothing else around it, in the same
run: once as one `mj_step(nstep=N)` C call (the cheapest possible loop), once as a Python loop of
single `mj_step` calls. The ratio bare / settle over the stepping phase is the bookkeeping cost
(target ≥ 0.8: rest checks, depenetration and readback cost under 25 %); the model build and
compile are reported separately, since any MuJoCo user pays them. Last, the living-room text end
to end (text → settled USD + PNG) with the time per stage, when the whole pipeline is present.
Not a timed test: numbers vary with the machine and its load; the best of --repeat runs is shown.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))  # layout_fixtures: the tests' hand-made layouts


def bare_step_times(layout, steps: int) -> tuple[float, float]:
    """(one nstep call, Python loop of mj_step) seconds for `steps` steps of the layout's model."""
    from avdt_compiler.physics.mujoco_setup import load_mujoco
    from avdt_compiler.physics.scene import build_spec

    mujoco = load_mujoco()
    model = build_spec(layout, settling=True).spec.compile()  # the model settle_mujoco steps
    data = mujoco.MjData(model)
    t0 = time.perf_counter()
    mujoco.mj_step(model, data, nstep=steps)
    one_call = time.perf_counter() - t0
    mujoco.mj_resetData(model, data)
    t0 = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(model, data)
    return one_call, time.perf_counter() - t0


def settle_once(layout):
    from avdt_compiler.diagnostics import Sink
    from avdt_compiler.physics.settler import SettleReport, settle_mujoco

    report, sink = SettleReport(), Sink()
    t0 = time.perf_counter()
    settle_mujoco(layout, sink, report)
    return time.perf_counter() - t0, report, len(sink.items)


def bench_size(n: int, repeat: int) -> None:
    """Settle and bare stepping alternate `repeat` times; the best of each is compared (the
    machine is shared, so single timings are noisy)."""
    from layout_fixtures import generated_layout

    layout = generated_layout(n, gap=0.02)
    runs, bare = [], []
    for _ in range(max(repeat, 200 // n)):  # small scenes take milliseconds: more runs against noise
        total, report, warnings = settle_once(layout)
        runs.append((report.step_s, total, report, warnings))
        bare.append(bare_step_times(layout, report.steps + report.depenetration_steps))
    step_s, total, r, warnings = min(runs, key=lambda row: row[0])
    one_call, py_loop = min(b[0] for b in bare), min(b[1] for b in bare)
    steps = r.steps + r.depenetration_steps
    print(
        f"{n:>5} objects  {steps:>4} steps ({r.reason:<6})  settle {total * 1e3:8.1f} ms  "
        f"[build {r.build_s * 1e3:7.1f}  compile {r.compile_s * 1e3:7.1f}  step+checks {step_s * 1e3:7.1f}  "
        f"readback {r.readback_s * 1e3:6.1f}]  bare: nstep {one_call * 1e3:7.1f} ms, loop {py_loop * 1e3:7.1f} ms  "
        f"ratio {one_call / step_s:4.2f} (vs loop {py_loop / step_s:4.2f})  warnings {warnings}"
    )


def bench_text(path: Path) -> None:
    """The living-room text through every stage, settled, to USD and PNG."""
    try:
        from avdt_compiler.diagnostics import CompileError, Sink, Source, render
        from avdt_compiler.options import Options
        from avdt_compiler.pipeline import Context, compile_source

        source = Source(str(path), path.read_text(encoding="utf-8"))
        sink = Sink(source)
        ctx = Context(options=Options())
        t0 = time.perf_counter()
        out = compile_source(source, "text", ["usda", "png"], sink, ctx)
        total = time.perf_counter() - t0
    except CompileError:
        print(f"{path.name}: compile failed:", *(render(d, sink.source) for d in sink.items), sep="\n")
        return
    except ImportError as exc:  # another stage of the pipeline is not in this checkout yet
        print(f"{path.name}: skipped, the pipeline is incomplete: {exc}")
        return
    print(
        f"{path.name} end to end: {total * 1e3:.1f} ms, usda {len(out['usda'])} B, png {len(out['png'])} B, "
        f"{len(sink.items)} diagnostics"
    )
    for stage, secs in ctx.timings.items():
        print(f"  {stage:<14} {secs * 1e3:9.1f} ms")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", default="10,100,1000")
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--no-text", action="store_true")
    args = p.parse_args()
    from layout_fixtures import generated_layout

    settle_once(generated_layout(5))  # warm-up: imports and MuJoCo's first model
    for n in (int(v) for v in args.sizes.split(",")):
        bench_size(n, args.repeat)
    if not args.no_text:
        bench_text(ROOT / "examples" / "living_room.txt")


if __name__ == "__main__":
    main()
