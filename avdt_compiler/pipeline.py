"""The one place where the stages are chained (docs/architecture.md §1).

    English .txt ──extract──▶ SceneIR ──format──▶ .scene text
    .scene text ──parse──▶ SceneIR ──check──▶ ──resolve──▶ SceneGraph ──lay_out──▶ Layout
                ──settle──▶ Layout ──export──▶ usda | usdc | usdz | glb | mjcf | png | json

Each stage is a plain function from one typed value to the next, handed the diagnostics sink
explicitly; heavy dependencies (spaCy, trimesh, MuJoCo, usd-core) are imported inside the stage
that needs them, so `avdtc fmt` and `avdtc check` stay light.
"""

from __future__ import annotations

import hashlib
import os
import time
from dataclasses import dataclass, field

from . import __version__
from .diagnostics import CompileError, Sink, Source
from .ir import SceneIR, Span
from .options import Options
from .relations import Registry, load_registry

SCENE_FORMATS = ("dsl", "json")
STAGE_FORMATS = ("usda", "usdc", "usdz", "glb", "mjcf", "png", "layout")
ALL_FORMATS = SCENE_FORMATS + STAGE_FORMATS
EXTENSIONS = {
    "dsl": ".scene",
    "json": ".json",
    "usda": ".usda",
    "usdc": ".usdc",
    "usdz": ".usdz",
    "glb": ".glb",
    "mjcf": ".xml",
    "png": ".png",
    "layout": ".layout.json",
}


@dataclass
class Context:
    """What one compile carries besides the values: options, registry, timings, and the files
    besides the input that the outputs were made from (asset manifests and models, path →
    sha256), so that `avdtc batch` can tell when a re-run must recompile."""

    options: Options = field(default_factory=Options)
    registry: Registry = field(default_factory=load_registry)
    timings: dict[str, float] = field(default_factory=dict)
    dependencies: dict[str, str] = field(default_factory=dict)
    base_dir: str | None = None  # where a .scene's relative paths point; None: beside the source's name
    # A warm caller (`avdtc serve`) passes a dict here to keep the catalog, and the models it built,
    # from one compile to the next while the asset folders and files are unchanged.
    catalogs: dict | None = None

    def timed(self, stage: str, fn, *args, **kwargs):
        t0 = time.perf_counter()
        try:
            return fn(*args, **kwargs)
        finally:
            self.timings[stage] = self.timings.get(stage, 0.0) + time.perf_counter() - t0


def input_hash(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


_FILE_HASHES: dict[tuple[str, int, int], str] = {}


def file_hash(path: str) -> str:
    """sha256 of a file's bytes, remembered per (path, size, mtime) so that a batch worker reads
    a shared model once, not once per scene that uses it; "" if it cannot be read."""
    try:
        st = os.stat(path)
        key = (path, st.st_size, st.st_mtime_ns)
        if key not in _FILE_HASHES:
            with open(path, "rb") as f:
                _FILE_HASHES[key] = hashlib.file_digest(f, "sha256").hexdigest()
        return _FILE_HASHES[key]
    except OSError:
        return ""


def read_ir(source: Source, language: str, sink: Sink, ctx: Context) -> SceneIR:
    """The front end alone: English (`text`), the scene language (`scene`) or avdtc's own IR JSON
    (`json`) → an unchecked SceneIR (what `avdtc fmt` needs). Raises CompileError when nothing usable came out."""
    if language == "text":
        from .nlp import extract

        return ctx.timed("extract", extract, source, sink, ctx.registry, ctx.options.lang_check)
    if language == "json":
        from .ir_json import load_ir

        ir = ctx.timed("read json", load_ir, source, sink)
        if ir is None:
            raise CompileError()
    else:
        from .dsl import parse

        ir = ctx.timed("parse", parse, source, sink, ctx.registry)
        if sink.has_errors() and (first := _reads_as_english(source.text)) is not None:
            sink.note(
                "this file reads like English, not the scene language: English descriptions go in a .txt "
                "file (or `--from text`)",
                first,
                code="scene-looks-english",
            )
    if not ir.objects and ir.room is None and not sink.has_errors():  # as an empty English text warns
        span = Span(start=0, end=len(source.text)) if source.text.strip() else None
        sink.warning("the scene declares no objects; the stage is empty", span, code="scene-empty")
    return ir


_ARTICLES = frozenset({"a", "an", "the", "is", "are", "there"})


def _reads_as_english(text: str) -> Span | None:
    """The first line of a `.scene` text that is English prose, when most of its lines are (they
    end with a full stop or another sentence mark and have an article or "is" in them), else None."""
    lines, at, first, prose = [], 0, None, 0
    for line in text.split("\n"):
        body = line.split("#", 1)[0].strip()
        if body:
            lines.append(body)
            if body[-1] in ".!?" and _ARTICLES & set(body.lower().rstrip(".!?").split()):
                prose += 1
                first = first or Span(start=at, end=at + len(line))
        at += len(line) + 1
    return first if lines and 2 * prose > len(lines) else None


def to_ir(source: Source, language: str, sink: Sink, ctx: Context) -> SceneIR:
    """Front half: English, `.scene` or IR JSON text → checked SceneIR. Raises CompileError on errors."""
    ir = read_ir(source, language, sink, ctx)
    from .dsl import check

    ctx.timed("check", check, ir, sink, ctx.registry)
    if sink.has_errors():
        raise CompileError()
    return ir


def base_dir_of(source: Source | None, ctx: Context) -> str | None:
    """Where a .scene's relative paths (`assets "dir"`, `model "file"`) point: beside the file."""
    name = source.name if source is not None else "<stdin>"
    return ctx.base_dir or (None if name.startswith("<") else (os.path.dirname(name) or "."))


def to_layout(ir: SceneIR, sink: Sink, ctx: Context):
    """Back half up to the stage: SceneIR → SceneGraph → Layout → settled Layout."""
    from .layout import lay_out
    from .resolve import resolve

    graph = ctx.timed("resolve", resolve, ir, sink, ctx.registry)
    if sink.has_errors():
        raise CompileError()
    base_dir = base_dir_of(sink.source, ctx)
    catalog = ctx.timed("catalog", _catalog, ctx, ir, sink, base_dir)
    from .dsl.checker import check_model_files

    check_model_files(ir, sink, catalog, base_dir)
    if sink.has_errors():  # a broken asset manifest or a missing model file stops the compile before any work
        raise CompileError()
    seed = ctx.options.seed_for(ir.settings.seed)
    layout = ctx.timed("layout", lay_out, graph, catalog, seed, sink, ctx.registry)
    ctx.dependencies.update({path: file_hash(path) for path in catalog.assets.dependencies()})
    if sink.has_errors():  # e.g. an unreadable model file found when the layout first needs it
        raise CompileError()
    if ctx.options.physics:
        from .physics import settle

        layout = ctx.timed("settle", settle, layout, sink)
    if sink.has_errors():
        raise CompileError()
    return layout


def _catalog(ctx: Context, ir: SceneIR, sink: Sink, base_dir: str | None):
    from .catalog import load_catalog

    if ctx.catalogs is None:
        return load_catalog(ctx.options.assets, ir.settings.assets, sink, base_dir)
    key = (ctx.options.assets, tuple(ir.settings.assets), base_dir)
    kept = ctx.catalogs.get(key)
    if kept is not None:  # files first read by the last compile are checked from now on
        kept[1].update({p: file_hash(p) for p in kept[0].assets.dependencies() if p not in kept[1]})
    if kept is not None and all(file_hash(p) == h for p, h in kept[1].items()):
        kept[0].begin()
        return kept[0]
    catalog = load_catalog(ctx.options.assets, ir.settings.assets, sink, base_dir)
    ctx.catalogs.clear()  # one warm catalog: a scene switching its asset folders starts afresh
    ctx.catalogs[key] = (catalog, {p: file_hash(p) for p in catalog.assets.dependencies()})
    return catalog


def provenance(source: Source, seed: int) -> dict[str, str | int]:
    return {
        "generator": f"avdtc {__version__}",
        "seed": seed,
        "input": source.name,
        "input_sha256": input_hash(source.text),
    }


def compile_source(source: Source, language: str, formats: list[str], sink: Sink, ctx: Context) -> dict[str, bytes]:
    """Compile one input to every requested format; returns format → bytes (nothing is written)."""
    return emit(to_ir(source, language, sink, ctx), source, formats, sink, ctx)


def emit(ir: SceneIR, source: Source, formats, sink: Sink, ctx: Context, layout=None) -> dict[str, bytes]:
    """The requested outputs of a checked IR; the stage is laid out (and settled) only when a
    stage format needs it, unless `layout` is given already."""
    out: dict[str, bytes] = {}
    if "dsl" in formats:
        from .dsl import format as format_scene

        out["dsl"] = format_scene(ir).encode("utf-8")
    if "json" in formats:
        import json

        out["json"] = (json.dumps(ir.to_json_dict(), indent=2, ensure_ascii=False) + "\n").encode("utf-8")
    stage_formats = [f for f in formats if f in STAGE_FORMATS]
    if stage_formats:
        from .export import OutputSkipped, export

        layout = layout if layout is not None else to_layout(ir, sink, ctx)
        prov = provenance(source, layout.seed)
        for fmt in stage_formats:
            try:
                out[fmt] = ctx.timed(f"export {fmt}", export, fmt, layout, prov, ctx.options)
            except OutputSkipped as exc:  # the other outputs are still written
                sink.warning(f"{exc}; it is not written", code="output-skipped")
    return out


@dataclass
class Compiled:
    """What one in-memory compile gives back; nothing is printed or written. `sinks` hold every
    diagnostic (one sink per source: the decoding's, then the compile's), `source` is None when the
    bytes could not be decoded, and `ir` / `layout` are what the stages got to."""

    source: Source | None
    sinks: list[Sink]
    ctx: Context
    outputs: dict[str, bytes] = field(default_factory=dict)
    ir: SceneIR | None = None
    layout: object | None = None

    @property
    def failed(self) -> bool:
        return self.source is None or any(s.has_errors() for s in self.sinks)

    @property
    def warnings(self) -> int:
        return sum(len(s.warnings) for s in self.sinks)


def compile_text(
    name: str,
    text: str | bytes,
    language: str,
    formats=("usda",),
    options: Options | None = None,
    *,
    ctx: Context | None = None,
    checked: bool = True,
    layout: bool = False,
    report_plugins: bool = True,
) -> Compiled:
    """The one entry point of every face (the CLI, batch, the viewer, servers): decode `text` (bytes
    by the input rules of `sources.decode`), report the relation plug-ins that failed to load
    (unless `report_plugins` is False, for a caller that reported them once already), compile it
    in `language` (text, scene or json) and return the outputs of `formats` with the diagnostics.

    `checked=False` stops after the front end (`avdtc fmt` rewrites a file whose references are not
    right yet); `layout=True` lays out and settles even when no stage format is asked for (the viewer).
    """
    from .sources import decode

    ctx = ctx if ctx is not None else Context(options=options or Options())
    sinks: list[Sink] = []

    def sink_for(source: Source) -> Sink:
        sinks.append(Sink(source))
        return sinks[-1]

    source = decode(name, text, sink_for)
    result = Compiled(source, sinks, ctx)
    if source is None:
        return result
    sink = sink_for(source)
    if report_plugins:
        for problem in ctx.registry.problems:
            sink.warning(problem, code="plugin")
    try:
        if not checked:
            result.ir = read_ir(source, language, sink, ctx)
            if not sink.has_errors():
                result.outputs = emit(result.ir, source, [f for f in formats if f in SCENE_FORMATS], sink, ctx)
            return result
        result.ir = to_ir(source, language, sink, ctx)
        if layout or any(f in STAGE_FORMATS for f in formats):
            result.layout = to_layout(result.ir, sink, ctx)
        result.outputs = emit(result.ir, source, formats, sink, ctx, result.layout)
    except CompileError:
        pass
    if sink.has_errors():
        result.outputs = {}
    return result


def check_text(
    name: str, text: str | bytes, language: str, *, ctx: Context | None = None, report_plugins: bool = True
) -> Compiled:
    """What `avdtc check` and `avdtc lsp` report, all of it even when some of it is an error: the
    front end's diagnostics, the semantic checks, and what the catalog would say about nouns and
    attribute values (unknown colours, missing model files, …). Nothing is laid out or written."""
    result = compile_text(name, text, language, [], ctx=ctx, checked=False, report_plugins=report_plugins)
    if result.ir is not None:
        from .dsl import check, check_catalog

        sink, ctx = result.sinks[-1], result.ctx
        ctx.timed("check", check, result.ir, sink, ctx.registry)
        ctx.timed("check catalog", check_catalog, result.ir, sink, base_dir_of(result.source, ctx))
    return result
