"""Benchmark of stage export: bytes and seconds per instance at 10, 100, 1,000 and 10,000 instances.

Each size is an orchard-like scene (trees, benches, crates and apples in the ratio 4:1:2:3, so four
distinct models whatever the size) laid out without physics, then exported to every instanced
format. Prints, per format and size, the file size and export time, both per instance, and the
log-log slope of each against the instance count (target: ≤ 1.1 — linear — for every format; the
MJCF is written as text, not through MjSpec.to_xml, which compiles the model first and grew with a
slope of 2 from 1,000 to 4,000 instances). Not a timed test: run
`python bench/export_scale.py [SIZES…] [--formats a,b]`; bench/big_scenes.py compiles the orchard
and the yard end to end.
"""

from __future__ import annotations

import math
import sys
import time

SIZES = (10, 100, 1000, 10000)
FORMATS = ("usdc", "usda", "glb", "layout", "mjcf")
MIX = (("tree", 4), ("bench", 1), ("crate", 2), ("apple", 3))


def scene_text(n: int) -> str:
    parts, total = [], sum(w for _, w in MIX)
    counts = [max(1, round(n * w / total)) for _, w in MIX]
    counts[0] += n - sum(counts)
    for (noun, _), count in zip(MIX, counts):
        parts.append(f"{noun} x{count}")
    return "scene export_bench seed 1\n\n" + "\n".join(parts) + "\n"


def layout_of(n: int):
    from avdt_compiler.diagnostics import Sink, Source
    from avdt_compiler.options import Options
    from avdt_compiler.pipeline import Context, to_ir, to_layout

    source = Source(f"bench{n}.scene", scene_text(n))
    sink = Sink(source)
    ctx = Context(options=Options(physics=False))
    return to_layout(to_ir(source, "scene", sink, ctx), sink, ctx)


def slope(xs, ys) -> float:
    lx, ly = [math.log(x) for x in xs], [math.log(max(y, 1e-9)) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def main(argv: list[str]) -> int:
    formats = list(FORMATS)
    if "--formats" in argv:
        i = argv.index("--formats")
        formats = argv[i + 1].split(",")
        argv = argv[:i] + argv[i + 2 :]
    sizes = [int(a) for a in argv] or list(SIZES)
    from avdt_compiler.export import export
    from avdt_compiler.options import Options

    results: dict[str, list[tuple[int, int, float]]] = {f: [] for f in formats}
    warm = layout_of(4)
    for fmt in formats:  # imports and first-call set-up are not per-instance costs
        export(fmt, warm, {"generator": "bench"}, Options())
    for n in sizes:
        layout = layout_of(n)
        count = len(layout.placed)
        for fmt in formats:
            t0 = time.process_time()
            data = export(fmt, layout, {"generator": "bench"}, Options())
            secs = time.process_time() - t0
            results[fmt].append((count, len(data), secs))
            print(
                f"{fmt:<7} {count:>6} instances  {len(data):>11,} B  {len(data) / count:>9.1f} B/inst  "
                f"{secs:>8.2f} s  {secs / count * 1000:>7.3f} ms/inst",
                flush=True,
            )
    print("\nlog-log slope against instances (1.0 = linear; CPU seconds, so other load does not count)")
    for fmt, rows in results.items():
        if len(rows) > 1:
            xs = [r[0] for r in rows]
            tail = rows[-2:]  # the largest two sizes: what the per-instance cost tends to
            print(
                f"{fmt:<7} bytes {slope(xs, [r[1] for r in rows]):5.2f}   seconds {slope(xs, [r[2] for r in rows]):5.2f}"
                f"   (largest two sizes: bytes {slope([r[0] for r in tail], [r[1] for r in tail]):5.2f}, "
                f"seconds {slope([r[0] for r in tail], [r[2] for r in tail]):5.2f})"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
