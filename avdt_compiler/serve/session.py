"""Serve: the one warm compiler behind `avdtc serve` — the served file, its versions, the last stage.

A `Session` owns the `.scene` file: every change (a PUT from the page, a pin, an edit on disk)
becomes a new version, is written atomically (except a disk edit, which is already there) and is
compiled in this process, with the relation registry, the catalog and the layout's imports warm.
A text with errors is still saved (it is the user's); its diagnostics are answered and the last
good stage is kept for the view. A crash inside a compile is a diagnostic, never a dead server.
"""

from __future__ import annotations

import hashlib
import math
import os
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from ..diagnostics import Diagnostic, Sink, Source
from ..options import Options
from ..relations import load_registry


class Stale(Exception):
    """The request was made against a version that is no longer the current one."""


@dataclass
class Compiled:
    """What one version compiled to: diagnostics, the objects' poses, the settled stage. Its GLB is
    made when first asked for (GET /api/scene.glb), so a version superseded before the page
    fetches it, or a PUT from a script that wants the diagnostics only, costs no export."""

    version: int
    text: str
    diagnostics: list[dict] = field(default_factory=list)
    objects: list[dict] = field(default_factory=list)
    layout: object | None = None  # None: this version did not compile; the last good stage is kept
    provenance: dict = field(default_factory=dict)
    options: Options | None = None
    ground: tuple[float, float] | None = None
    millis: float = 0.0
    _glb: bytes | None = None
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    @property
    def ok(self) -> bool:
        return self.layout is not None

    def glb(self) -> bytes | None:
        """The stage as GLB (`--emit glb`'s bytes), exported once."""
        from ..export import export

        if self.layout is None:
            return None
        with self._lock:
            if self._glb is None:
                self._glb = export("glb", self.layout, self.provenance, self.options)
            return self._glb


class Session:
    def __init__(self, path: Path, options: Options | None = None) -> None:
        self.path = path
        self.options = options or Options()
        self.registry = load_registry()
        self.lock = threading.RLock()  # one compile or write at a time
        self.version = 0
        self.text = ""
        self.current: Compiled | None = None
        self.last_good: Compiled | None = None
        self._disk = None  # (mtime_ns, size, sha256) of the file as we last wrote or read it
        self.listeners: list = []  # callables told each new version
        self.catalogs: dict = {}  # the warm catalog (pipeline.Context.catalogs)

    # ── versions ──────────────────────────────────────────────────────────────────────────────
    def load(self) -> Compiled:
        """Read the file from disk as a new version (start-up, or an edit made in another editor)."""
        with self.lock:
            text = self.path.read_text(encoding="utf-8", errors="replace").replace("\r\n", "\n")
            self._disk = self._stamp(text)
            return self._new_version(text)

    def put(self, text: str, version: int) -> Compiled:
        """The page's text as the next version: written atomically, then compiled; Stale when
        `version` is not the current one (nothing is written then)."""
        with self.lock:
            self.poll()  # an edit on disk that the watcher has not seen yet makes this request stale
            if version != self.version:
                raise Stale()
            self._write(text)
            return self._new_version(text)

    def edit(self, version: int, change) -> Compiled:
        """`change(text) -> text` applied to the current version (a pin); Stale like `put`."""
        with self.lock:
            self.poll()
            if version != self.version:
                raise Stale()
            return self.put(change(self.text), version)

    def poll(self) -> bool:
        """A new version if the file on disk is not what we last wrote or read; True if so."""
        with self.lock:
            try:
                st = os.stat(self.path)
            except OSError:
                return False  # gone for a moment (an editor's save-by-rename): look again later
            if self._disk is not None and (st.st_mtime_ns, st.st_size) == self._disk[:2]:
                return False
            try:
                text = self.path.read_text(encoding="utf-8", errors="replace").replace("\r\n", "\n")
            except OSError:
                return False
            stamp = self._stamp(text)
            if self._disk is not None and stamp[2] == self._disk[2]:
                self._disk = stamp  # touched, not changed
                return False
            self._disk = stamp
            self._new_version(text)
            return True

    def _stamp(self, text: str):
        st = os.stat(self.path)
        return (st.st_mtime_ns, st.st_size, hashlib.sha256(text.encode("utf-8")).hexdigest())

    def _write(self, text: str) -> None:
        from ..sources import atomic_write

        atomic_write(self.path, text.encode("utf-8"))
        self._disk = self._stamp(text)

    def _new_version(self, text: str) -> Compiled:
        compiled = self.compile(text, self.version + 1)
        # One assignment publishes the version: a GET never sees a new number with an old stage.
        self.last_good = compiled if compiled.ok else self.last_good
        self.current = compiled
        self.version, self.text = compiled.version, text
        for tell in list(self.listeners):
            tell(self.version)
        return compiled

    # ── compiling ─────────────────────────────────────────────────────────────────────────────
    def compile(self, text: str, version: int) -> Compiled:
        from ..pipeline import Context, compile_text, provenance

        t0 = time.perf_counter()
        out = Compiled(version, text)
        ctx = Context(
            options=self.options, registry=self.registry, base_dir=str(self.path.parent), catalogs=self.catalogs
        )
        result = None
        try:
            result = compile_text(self.path.name, text, "scene", (), ctx=ctx, layout=True, report_plugins=version == 1)
            if not result.failed and result.layout is not None:
                out.layout, out.options = result.layout, self.options
                out.provenance = provenance(result.source, result.layout.seed)
                out.objects = _objects(result.layout, result.ir, result.source)
                out.ground = tuple(float(v) for v in result.layout.ground)
            sinks = result.sinks
        except Exception as exc:  # noqa: BLE001 - a bug in a stage must not take the server down
            sinks = list(result.sinks) if result else []
            crash = Sink(Source(self.path.name, text))
            crash.error(
                f"internal error while compiling: {type(exc).__name__}: {exc} (this is a bug in avdtc)", code="internal"
            )
            sinks.append(crash)
            out.layout = None
        out.diagnostics = [_diagnostic(d, s.source) for s in sinks for d in s.in_order()]
        out.millis = (time.perf_counter() - t0) * 1000
        return out

    def answer(self, cur: Compiled | None = None) -> dict:
        """The body of GET /api/scene, or of the answer to the PUT or pin that made `cur`."""
        cur, good = cur or self.current, self.last_good
        if cur is None:
            return {"version": 0, "text": "", "diagnostics": [], "objects": []}
        shown = cur if cur.ok or good is None or good.version > cur.version else good
        return {
            "version": cur.version,
            "text": cur.text,
            "diagnostics": cur.diagnostics,
            "objects": shown.objects if shown else [],
            "stage_version": shown.version if shown else None,  # < version: the text has errors
            "ground": list(shown.ground) if shown and shown.ground else None,
            "compile_ms": round(cur.millis, 1),
        }


def _diagnostic(d: Diagnostic, source: Source | None) -> dict:
    out = {"severity": d.severity.value, "message": d.message, "code": d.code}
    if d.span is not None and source is not None:
        out["start"], out["end"] = d.span.start, d.span.end
        out["line"], out["column"] = source.line_col(d.span.start)
    return out


def _objects(layout, ir, source: Source) -> list[dict]:
    lines = {o.id: source.line_col(o.source.start)[0] for o in ir.objects if o.source is not None}
    out = []
    for p in layout.placed:
        w, x, y, z = p.rotation
        # the heading of the model's own x axis: a yaw for upright things, the nearest one otherwise
        yaw = math.degrees(math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))
        out.append(
            {
                "id": p.instance.object_id,
                "instance": p.instance.instance,
                "kind": p.model.kind.name,
                "noun": p.instance.noun,
                "key": p.key,
                "position": [round(float(v), 4) for v in p.position],
                "yaw": round(yaw + 0.0, 2),
                "line": lines.get(p.instance.object_id),
                "size": [round(float(v), 4) for v in p.model.dims],
                "pinned": p.instance.at is not None,
            }
        )
    return out
