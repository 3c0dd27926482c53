"""Benchmark of `avdtc serve`'s edit loop: a warm edit of the living room, and the PNG preview.

Measured side by side in one run on examples/living_room.scene, each the median of several:
  * parse + check of the file (the floor: what any edit costs at least);
  * a warm edit as the server does it (Session.put: atomic write, compile, settle; its GLB is made
    when the page asks for it) with one object changed (its colour: no physics changes, so the
    settle reuses the last MuJoCo run), the same through HTTP (PUT /api/scene on a running
    `avdtc serve`), and the warm edit with its GLB;
  * a warm edit that moves one object (a new `at` pin each time, as a drag writes): the layout,
    the MuJoCo run and everything after it are redone;
  * a cold compile of the same file to GLB in this process (new catalog each time, as before serve kept one);
  * the PNG preview (`--emit png`, export/png.py) of the settled stage, warm.
Targets: the warm edit ≤ 100 ms, the PNG ≤ 150 ms. Wall and CPU times are both printed (and the
load average of the machine, before and after),
because on a shared machine the wall time says as much about the neighbours as about avdtc;
the ratios compare runs made under the same load. Not a timed test: `make bench` runs it.
"""

from __future__ import annotations

import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
ROOT = Path(__file__).resolve().parents[1]
LIVING = ROOT / "examples" / "living_room.scene"
REPEATS = 7


def timed(fn, repeats: int = REPEATS) -> tuple[float, float]:
    """Median wall and CPU milliseconds of `fn()` (after one warm-up call)."""
    fn(0)
    wall, cpu = [], []
    for i in range(1, repeats + 1):
        c0, t0 = time.process_time(), time.perf_counter()
        fn(i)
        wall.append((time.perf_counter() - t0) * 1000)
        cpu.append((time.process_time() - c0) * 1000)
    return statistics.median(wall), statistics.median(cpu)


def edited(text: str, i: int) -> str:
    """The living room with one object changed (the statue's colour, alternating)."""
    return text.replace("statue         left_of tv", f"statue         left_of tv  color {('red', 'blue')[i % 2]}")


def dragged(text: str, i: int) -> str:
    """The living room with the second loudspeaker pinned a little further right each time."""
    return text.replace(
        "loudspeaker_2  right_of shelving", f"loudspeaker_2  at {1250 + 5 * i}mm 1361mm 0 right_of shelving"
    )


def main() -> int:
    from avdt_compiler.diagnostics import Sink, Source
    from avdt_compiler.dsl import check, parse
    from avdt_compiler.export.png import export_png
    from avdt_compiler.options import Options
    from avdt_compiler.pipeline import Context, compile_text
    from avdt_compiler.relations import load_registry
    from avdt_compiler.serve.session import Session

    load0 = " / ".join(f"{v:.2f}" for v in os.getloadavg())
    text = LIVING.read_text()
    registry = load_registry()
    work = Path(tempfile.mkdtemp(prefix="avdtc-edit-loop-"))
    try:
        path = work / "living_room.scene"
        shutil.copy(LIVING, path)

        def parse_check(i):
            source = Source(path.name, edited(text, i))
            sink = Sink(source)
            check(parse(source, sink, registry), sink, registry)

        session = Session(path)
        session.load()

        def warm_edit(i):
            done = session.put(edited(text, i), session.version)
            assert done.ok, done.diagnostics

        def warm_drag(i):
            done = session.put(dragged(text, i), session.version)
            assert done.ok, done.diagnostics

        def warm_edit_glb(i):
            assert session.put(edited(text, i), session.version).glb()[:4] == b"glTF"

        def cold_compile(i):
            result = compile_text(path.name, edited(text, i), "scene", ("glb",), ctx=Context(registry=registry))
            assert not result.failed

        layout = compile_text(path.name, text, "scene", ("glb",)).layout

        def png(i):
            export_png(layout, {}, Options())

        rows = [
            ("parse + check", timed(parse_check)),
            ("warm edit (Session.put)", timed(warm_edit)),
            ("warm edit over HTTP (PUT)", http_put(work, text)),
            ("warm edit, one object moved", timed(warm_drag)),
            ("cold compile to GLB", timed(cold_compile)),
            ("PNG preview, warm", timed(png)),
            ("warm edit + its GLB", timed(warm_edit_glb)),
        ]
    finally:
        shutil.rmtree(work, ignore_errors=True)
    floor = rows[0][1]
    load = " / ".join(f"{v:.2f}" for v in os.getloadavg())
    print(f"load average (1, 5, 15 min) at the start: {load0}; at the end: {load}")
    print(f"edit loop on {LIVING.relative_to(ROOT)} (median of {REPEATS}; wall / CPU ms; ratio to parse + check)")
    for name, (wall, cpu) in rows:
        print(f"  {name:<28} {wall:8.1f} / {cpu:7.1f} ms   ×{wall / floor[0]:7.1f} wall  ×{cpu / floor[1]:7.1f} cpu")
    edit, cold, picture = rows[1][1], rows[4][1], rows[5][1]
    print(f"  warm edit vs cold compile: ×{cold[0] / edit[0]:.2f} faster (wall), ×{cold[1] / edit[1]:.2f} (CPU)")
    print(
        f"  targets: warm edit ≤ 100 ms → {edit[0]:.0f} ms wall, {edit[1]:.0f} ms CPU; "
        f"PNG ≤ 150 ms → {picture[0]:.0f} ms wall, {picture[1]:.0f} ms CPU"
    )
    return 0


def http_put(work: Path, text: str) -> tuple[float, float]:
    """Median round trip of PUT /api/scene on a real `avdtc serve` (CPU: the server's, from /proc)."""
    import http.client

    path = work / "served.scene"
    path.write_text(text)
    avdtc = Path(sys.executable).with_name("avdtc")
    proc = subprocess.Popen(
        [str(avdtc), "serve", str(path), "--port", "0", "--no-open"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL
    )
    try:
        port = int(proc.stdout.readline().decode().rsplit(":", 1)[1].strip().rstrip("/"))

        def request(method, body=None):
            conn = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
            conn.request(method, "/api/scene", body=None if body is None else json.dumps(body))
            doc = json.loads(conn.getresponse().read())
            conn.close()
            return doc

        version = request("GET")["version"]
        wall, cpu = [], []
        for i in range(REPEATS + 1):
            c0, t0 = _cpu_of(proc.pid), time.perf_counter()
            version = request("PUT", {"text": edited(text, i), "version": version})["version"]
            if i:  # the first is the warm-up
                wall.append((time.perf_counter() - t0) * 1000)
                cpu.append((_cpu_of(proc.pid) - c0) * 1000)
        return statistics.median(wall), statistics.median(cpu)
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def _cpu_of(pid: int) -> float:
    """User + system seconds of a process so far (its threads included)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


if __name__ == "__main__":
    sys.exit(main())
