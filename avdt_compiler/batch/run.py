"""Batch stage, driver: plan (skip what is up to date), run the executor, write outputs, record.

Only the driver touches OUTDIR: it hashes each input, decides whether to compile it, hands the
bytes to the executor, writes the returned outputs atomically and keeps one record per file. The
manifest is written at the end, every minute of a long run, and on Ctrl-C, so an interrupted
batch resumes where it stopped.
"""

from __future__ import annotations

import hashlib
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from ..pipeline import EXTENSIONS
from ..sources import atomic_write, mark_generated, scene_edited
from . import summary
from .inputs import Input
from .progress import Progress
from .work import Job, Result, Settings

CHECKPOINT_SECONDS = 60.0


@dataclass
class Summary:
    records: list[dict]
    seconds: float
    startup_seconds: float
    manifest_path: Path | None = None
    compiled: int = 0
    counts: dict[str, int] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.counts = {s: sum(r["status"] == s for r in self.records) for s in ("ok", "failed", "skipped")}

    @property
    def warned(self) -> int:
        """Files compiled in this run with warnings (counted apart from the clean ones)."""
        return sum(bool(r.get("warnings")) for r in self.records if r["status"] == "ok")


class Batch:
    """One run: the inputs, where their outputs go, and the records so far (keyed by input path)."""

    def __init__(self, inputs: list[Input], outdir: Path, settings: Settings, force: bool, progress: Progress) -> None:
        self.inputs, self.outdir, self.settings, self.force, self.progress = inputs, outdir, settings, force, progress
        self.records: dict[str, dict] = {}
        self.compiled = 0  # files that went through the executor, for the files/s figure
        self.targets = {i.path: {f: i.stem + EXTENSIONS[f] for f in settings.formats} for i in inputs}

    # ── planning ──────────────────────────────────────────────────────────────────────────────

    def plan(self, previous: summary.Previous | None) -> list[Input]:
        """Record skipped and unrunnable files; return the ones to compile."""
        claimed = {summary.MANIFEST: "the batch manifest"}
        todo = []
        for inp in self.inputs:
            if why := self._collision(inp, claimed):
                self._fail(inp.path, why, None)
                continue
            try:
                sha = _sha256(Path(inp.path).read_bytes())
            except OSError as exc:
                self._fail(inp.path, f"cannot read: {exc.strerror or exc}", None)
                continue
            if previous is not None and (prev := previous.fresh(inp.path, sha)):
                self.records[inp.path] = summary.record(
                    inp.path,
                    "skipped",
                    prev["outputs"],
                    sha,
                    prev.get("diagnostics", ""),
                    warnings=prev.get("warnings", 0),
                    depends=prev.get("depends"),
                )
            elif why := self._edited_scene(inp):
                self._fail(inp.path, why, sha)
            else:
                todo.append(inp)
        return todo

    def _collision(self, inp: Input, claimed: dict[str, str]) -> str:
        for target in self.targets[inp.path].values():
            if target in claimed:
                return (
                    f"its output {self.outdir / target} would overwrite that of {claimed[target]}; rename one of them"
                )
        claimed.update({t: inp.path for t in self.targets[inp.path].values()})
        return ""

    def _edited_scene(self, inp: Input) -> str:
        if self.force or "dsl" not in self.settings.formats:
            return ""
        path = self.outdir / self.targets[inp.path]["dsl"]
        why = scene_edited(path)
        return f"refusing to overwrite {path}: {why} (use --force to overwrite)" if why else ""

    def _fail(self, path: str, message: str, sha: str | None) -> None:
        self.records[path] = summary.record(path, "failed", {}, sha, f"{path}: error: {message}", errors=1)
        self.progress.write(self.records[path]["diagnostics"])

    # ── running ───────────────────────────────────────────────────────────────────────────────

    def jobs(self, todo: list[Input]) -> Iterator[Job]:
        """Read each input just before it is handed out, so a huge batch is never all in memory."""
        for inp in todo:
            try:
                data = Path(inp.path).read_bytes()
            except OSError as exc:
                self._fail(inp.path, f"cannot read: {exc.strerror or exc}", None)
                self.progress.advance(inp.path, "failed")
                continue
            yield Job(inp.path, inp.language, data, _sha256(data), str(Path(inp.path).resolve().parent))

    def accept(self, result: Result) -> None:
        """Write one file's outputs and record it; an unwritable output fails that file only."""
        self.compiled += 1
        written: dict[str, str] = {}
        diagnostics, status = result.diagnostics, result.status
        for fmt, data in result.outputs.items() if status == "ok" else ():
            target = self.targets[result.input][fmt]
            if fmt == "dsl":  # lets a later run see whether the user edited the file (as `avdtc -o`)
                data = mark_generated(data.decode("utf-8")).encode("utf-8")
            try:
                atomic_write(self.outdir / target, data)
            except OSError as exc:
                status = "failed"
                diagnostics = "\n".join(
                    filter(
                        None,
                        [
                            diagnostics,
                            f"{result.input}: error: cannot write {self.outdir / target}: {exc.strerror or exc}",
                        ],
                    )
                )
                break
            written[fmt] = target
        self.records[result.input] = summary.record(
            result.input,
            status,
            written,
            result.sha256,
            diagnostics,
            result.seconds,
            errors=result.errors + (status != result.status),
            warnings=result.warnings,
            traceback=result.traceback,
            depends=result.dependencies if status == "ok" else None,
        )
        if status == "failed" and diagnostics:
            self.progress.write(diagnostics)
        self.progress.advance(result.input, status)

    def ordered_records(self) -> list[dict]:
        return [self.records[i.path] for i in self.inputs if i.path in self.records]


def run_batch(batch: Batch, executor, executor_name: str) -> Summary:
    """Compile what needs compiling with `executor`; the manifest is written however the run ends."""
    t0 = time.perf_counter()
    previous = None if batch.force else summary.Previous(batch.outdir, batch.settings)
    if previous is not None and previous.problem:
        batch.progress.write(f"avdtc batch: warning: {previous.problem}")
    todo = batch.plan(previous)
    batch.progress.start(len(todo))
    last = time.monotonic()
    startup = 0.0

    def save() -> Path:
        return summary.write(
            batch.outdir, batch.settings, batch.ordered_records(), time.perf_counter() - t0, startup, executor_name
        )

    try:
        if todo:
            executor.start(len(todo))
            startup = executor.startup_seconds
            for result in executor.map(batch.jobs(todo)):
                batch.accept(result)
                if time.monotonic() - last > CHECKPOINT_SECONDS:
                    save()
                    last = time.monotonic()
    finally:
        batch.progress.close()
        path = save()
    return Summary(batch.ordered_records(), time.perf_counter() - t0, startup, path, batch.compiled)


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()
