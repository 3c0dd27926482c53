"""Benchmark of stage layout: resolve + lay_out of generated scenes of 10, 100, 1,000 and 5,000
objects with mixed relations (on, in, under, above, the four sides, beside, around, between),
using the embedded catalog when it loads (else the tests' fake one).

Prints the time per size, the time per object and the log-log slope of time against size
(target: slope ≤ 1.2, 1,000 objects under 5 s), plus how many relations hold on the result.
Not a timed test: run `python bench/layout_scale.py [SIZES…]`.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SIZES = (10, 100, 1000, 5000)
ROOMS_PER_HOUSE = 8  # rooms chained by a side relation: components of ~110 objects

# One room: (id, noun, count, relations as (relation, supporter ids…)); ids get a room suffix.
ROOM = [
    ("table", "table", 1, []),
    ("rug", "rug", 1, [("under", "table")]),
    ("bowl", "bowl", 1, [("on", "table")]),
    ("apple", "apple", 2, [("in", "bowl")]),
    ("plate", "plate", 1, [("on", "table")]),
    ("spoon", "spoon", 1, [("left_of", "plate")]),
    ("lamp", "lamp", 1, [("above", "table")]),
    ("chair", "chair", 2, [("in_front_of", "table")]),
    ("shelf", "shelving", 1, [("behind", "table")]),
    ("vase", "vase", 1, [("on", "shelf")]),
    ("sofa", "sofa", 1, [("behind", "shelf")]),
    ("box", "box", 1, [("beside", "sofa")]),
    ("bench", "bench", 1, [("right_of", "table")]),
    ("cat", "cat", 1, [("under", "bench")]),
    ("stool", "stool", 1, [("between", "bench", "shelf")]),
    ("pit", "fire pit", 1, [("in_front_of", "bench")]),
    ("stone", "stone", 4, [("around", "pit")]),
]
PER_ROOM = sum(o[2] for o in ROOM)


def generate(n: int):
    """A SceneIR of exactly n instances: whole rooms, each house's rooms chained left to right."""
    from avdt_compiler.ir import Relation, SceneIR, SceneObject, Span

    objects, relations, total, room = [], [], 0, 0
    while total < n:
        sfx = f"_{room}"
        for oid, noun, count, rels in ROOM:
            count = min(count, n - total)
            if count <= 0:
                break
            objects.append(SceneObject(id=oid + sfx, noun=noun, count=count, source=Span(start=0, end=1)))
            total += count
            for rel, *sups in rels:
                if all(any(o.id == s + sfx for o in objects) for s in sups):
                    relations.append(
                        Relation(
                            dependent=oid + sfx,
                            relation=rel,
                            supporters=[s + sfx for s in sups],
                            source=Span(start=0, end=1),
                        )
                    )
        if room % ROOMS_PER_HOUSE and any(o.id == f"table{sfx}" for o in objects):
            relations.append(
                Relation(
                    dependent=f"table{sfx}",
                    relation="right_of",
                    supporters=[f"bench_{room - 1}"],
                    source=Span(start=0, end=1),
                )
            )
        room += 1
    return SceneIR(objects=objects, relations=relations)


def catalog():
    from avdt_compiler.diagnostics import Sink

    try:
        from avdt_compiler.catalog import load_catalog

        t0 = time.perf_counter()
        cat = load_catalog((), [], Sink())
        return cat, f"embedded catalog (loaded in {time.perf_counter() - t0:.2f} s)"
    except ImportError:
        sys.path.insert(0, str(ROOT / "tests" / "layout"))
        from fakes import FakeCatalog

        return FakeCatalog(), "the tests' fake catalog"


def run(n: int, cat, registry, check: bool):
    from avdt_compiler.diagnostics import Sink
    from avdt_compiler.layout import lay_out
    from avdt_compiler.layout.verify import check_layout
    from avdt_compiler.resolve import resolve

    ir = generate(n)
    sink = Sink()
    t0, c0 = time.perf_counter(), time.process_time()
    graph = resolve(ir, sink, registry)
    layout = lay_out(graph, cat, 0, sink, registry)
    dt, cpu = time.perf_counter() - t0, time.process_time() - c0
    rep = check_layout(layout, graph, registry) if check else None
    warns = sum(1 for d in sink.warnings if d.code.startswith("layout-"))
    return dt, cpu, len(layout.placed), rep, warns


def slope(points) -> float:
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def main(argv: list[str]) -> int:
    from avdt_compiler.relations import load_registry

    sizes = tuple(int(a) for a in argv) or SIZES
    registry = load_registry()
    cat, which = catalog()
    print(f"layout scale benchmark, {which}, {PER_ROOM} objects per room, {ROOMS_PER_HOUSE} rooms per house")
    run(20, cat, registry, False)  # warm-up: imports, first meshes
    # Wall time is what a user waits for; CPU time is the same number on an idle machine and
    # stays meaningful when other jobs share the cores, so the slope is fitted on it.
    points, walls = [], {}
    for n in sizes:
        dt, cpu, placed, rep, warns = run(n, cat, registry, check=n <= 1000)
        points.append((placed, cpu))
        walls[placed] = dt
        held = (
            f"relations {rep.held}/{rep.total}, overlaps {len(rep.overlaps)}, below ground {len(rep.below_ground)}"
            if rep
            else "relations not checked (all-pairs check)"
        )
        print(
            f"{placed:6d} objects  wall {dt:8.3f} s  cpu {cpu:8.3f} s  {1000 * cpu / placed:7.3f} ms/object  "
            f"{warns} warnings  {held}"
        )
    if len(points) >= 2:
        big = [p for p in points if p[0] >= 100] or points
        print(
            f"log-log slope of cpu time against size: {slope(points):.2f} over all sizes, "
            f"{slope(big) if len(big) >= 2 else float('nan'):.2f} from 100 objects up (target ≤ 1.2)"
        )
    t1000 = next((t for n, t in points if n == 1000), None)
    if t1000 is not None:
        print(f"1,000 objects in {t1000:.2f} s cpu, {walls[1000]:.2f} s wall (target < 5 s)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
