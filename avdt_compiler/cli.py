"""Command line (DESIGN §11): compile, fmt, check, schema, kinds, view.

Exit status: 0 on success (warnings included), 1 on an input error, an unwritable output or a
`fmt --check` finding, 2 on a usage error. Diagnostics go to standard error, outputs to files or
standard output; files are written atomically and never half-written.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from . import __version__
from .diagnostics import CompileError, Sink, Source, render, to_json

SUBCOMMANDS = ("fmt", "check", "schema", "kinds", "view", "batch")
GENERATED_MARK = "# avdtc-generated sha256:"


class UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse exits 2 itself; keep its wording and status
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(2)


# ── reading inputs ────────────────────────────────────────────────────────────────────────────

def read_source(path: str, sink_for) -> Source | None:
    """Decode a file (or '-' for standard input) as UTF-8; undecodable bytes are an error with a position."""
    name = "<stdin>" if path == "-" else path
    try:
        data = sys.stdin.buffer.read() if path == "-" else Path(path).read_bytes()
    except FileNotFoundError:
        raise UsageError(f"{path}: no such file")
    except IsADirectoryError:
        raise UsageError(f"{path}: is a directory")
    except OSError as exc:
        raise UsageError(f"{path}: cannot read: {exc.strerror}")
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        good = data[: exc.start].decode("utf-8")
        source = Source(name, good + "\ufffd")
        sink = sink_for(source)
        from .ir import Span

        sink.error(f"invalid UTF-8: byte 0x{data[exc.start]:02x} at byte offset {exc.start} cannot be decoded "
                   "(save the file as UTF-8)", Span(start=len(good), end=len(good) + 1), code="invalid-utf8")
        return None
    if "\x00" in text:
        source = Source(name, text)
        sink = sink_for(source)
        from .ir import Span

        i = text.index("\x00")
        sink.error("NUL byte in input: this is not a text file", Span(start=i, end=i + 1), code="binary-input")
        return None
    return Source(name, text.replace("\r\n", "\n"))


def language_of(path: str, from_: str | None) -> str:
    if path == "-":
        return from_ or "text"
    if from_:
        return from_
    return "scene" if path.endswith(".scene") else "text"


# ── diagnostics ───────────────────────────────────────────────────────────────────────────────

class Reporter:
    """Prints every sink's diagnostics to standard error as text or JSON lines."""

    def __init__(self, json_lines: bool, werror: bool) -> None:
        self.json_lines, self.werror = json_lines, werror
        self.sinks: list[Sink] = []

    def sink(self, source: Source | None) -> Sink:
        s = Sink(source)
        self.sinks.append(s)
        return s

    def flush(self) -> bool:
        """Print and forget; True if any error was reported."""
        failed = False
        for s in self.sinks:
            if self.werror:
                s.promote_warnings()
            for d in s.items:
                print(to_json(d, s.source) if self.json_lines else render(d, s.source), file=sys.stderr)
            failed |= s.has_errors()
        self.sinks.clear()
        return failed


# ── writing outputs ───────────────────────────────────────────────────────────────────────────

def atomic_write(path: Path, data: bytes) -> None:
    import tempfile

    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600 files; outputs get the usual permissions
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def body_hash(text: str) -> str:
    import hashlib

    body = "".join(l for l in text.splitlines(keepends=True) if not l.startswith(GENERATED_MARK))
    return hashlib.sha256(body.encode("utf-8")).hexdigest()[:16]


def mark_generated(scene_text: str) -> str:
    """Append the hash line that lets a later compile see whether the user edited the file."""
    return scene_text + f"{GENERATED_MARK}{body_hash(scene_text)}\n"


def scene_edited(path: Path) -> str | None:
    """Why overwriting `path` would lose the user's work, or None if it is safe."""
    if not path.exists():
        return None
    text = path.read_text(encoding="utf-8", errors="replace")
    marks = [l for l in text.splitlines() if l.startswith(GENERATED_MARK)]
    if not marks:
        return "it was not generated by avdtc"
    if marks[-1][len(GENERATED_MARK):].strip() != body_hash(text):
        return "it was edited since avdtc generated it"
    return None


def output_paths(formats: list[str], output: str | None, input_path: str) -> dict[str, Path | None]:
    """Where each format goes (DESIGN §11); None means standard output."""
    from .pipeline import EXTENSIONS

    if output is not None and len(formats) == 1:
        return {formats[0]: None if output == "-" else Path(output)}
    if output is not None:
        return {f: Path(output + EXTENSIONS[f]) for f in formats}
    stem = Path("scene") if input_path == "-" else Path(input_path).with_suffix("")
    return {f: None if f in ("dsl", "json") else Path(str(stem) + EXTENSIONS[f]) for f in formats}


# ── commands ──────────────────────────────────────────────────────────────────────────────────

def compile_parser() -> argparse.ArgumentParser:
    from .pipeline import ALL_FORMATS

    p = _Parser(prog="avdtc", description="Compile descriptive English (.txt) or the scene language (.scene) "
                "into a scene file or a settled 3D stage.",
                epilog=f"subcommands: {', '.join(SUBCOMMANDS)} (avdtc SUBCOMMAND --help)")
    p.add_argument("input", metavar="INPUT", help="a .txt (English) or .scene file, or - for standard input")
    p.add_argument("--emit", default="usda", help=f"output format(s), comma-separated: {'|'.join(ALL_FORMATS)} (default usda)")
    p.add_argument("-o", "--output", help="output file (one format) or path without extension (several)")
    p.add_argument("--from", dest="from_", choices=("text", "scene"), help="language of standard input (default text)")
    p.add_argument("--seed", type=int, help="random seed (default: the scene's seed setting, else 0)")
    p.add_argument("--no-physics", action="store_true", help="emit the laid-out stage without settling it")
    p.add_argument("--size", default="1280x720", help="PNG preview size WxH (default 1280x720)")
    p.add_argument("--assets", action="append", default=[], metavar="DIR", help="a folder of user models (repeatable)")
    p.add_argument("--force", action="store_true", help="overwrite a .scene file that was edited by hand")
    p.add_argument("--diagnostics", choices=("text", "json"), default="text", help="diagnostics format on standard error")
    p.add_argument("--Werror", action="store_true", dest="werror", help="treat warnings as errors")
    p.add_argument("--timings", action="store_true", help="print the time per stage on standard error")
    p.add_argument("--version", action="version", version=f"avdtc {__version__}")
    return p


def parse_size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise UsageError(f"--size {text!r}: expected WxH, e.g. 1280x720")
    if not (16 <= w <= 8192 and 16 <= h <= 8192):
        raise UsageError(f"--size {text!r}: width and height must be between 16 and 8192")
    return w, h


def cmd_compile(argv: list[str]) -> int:
    from .options import Options
    from .pipeline import ALL_FORMATS, Context, compile_source

    args = compile_parser().parse_args(argv)
    formats = [f.strip() for f in args.emit.split(",") if f.strip()]
    bad = [f for f in formats if f not in ALL_FORMATS]
    if bad or not formats:
        raise UsageError(f"--emit {args.emit!r}: unknown format {', '.join(bad) or '(none)'}; "
                         f"choose from {', '.join(ALL_FORMATS)}")
    if args.input != "-" and not Path(args.input).is_file():
        raise UsageError(f"{args.input}: no such file")
    options = Options(seed=args.seed, physics=not args.no_physics, image_size=parse_size(args.size),
                      assets=tuple(args.assets), werror=args.werror)
    rep = Reporter(args.diagnostics == "json", args.werror)
    paths = output_paths(formats, args.output, args.input)
    for fmt, path in paths.items():  # refuse before compiling, so nothing is half-done
        if fmt == "dsl" and path is not None and not args.force and (why := scene_edited(path)):
            print(f"avdtc: error: refusing to overwrite {path}: {why} (use --force to overwrite)", file=sys.stderr)
            return 1
    source = read_source(args.input, rep.sink)
    if source is None:
        rep.flush()
        return 1
    sink = rep.sink(source)
    ctx = Context(options=options)
    for problem in ctx.registry.problems:
        sink.warning(problem, code="plugin")
    try:
        outputs = compile_source(source, language_of(args.input, args.from_), formats, sink, ctx)
    except CompileError:
        rep.flush()
        return 1
    if args.werror and sink.warnings:
        rep.flush()
        return 1
    failed = rep.flush()
    if failed:
        return 1
    if "dsl" in outputs and paths["dsl"] is not None:
        outputs["dsl"] = mark_generated(outputs["dsl"].decode("utf-8")).encode("utf-8")
    for fmt, data in outputs.items():
        path = paths[fmt]
        if path is None:
            sys.stdout.buffer.write(data)
            sys.stdout.flush()
            continue
        try:
            atomic_write(path, data)
        except OSError as exc:
            print(f"avdtc: error: cannot write {path}: {exc.strerror or exc}", file=sys.stderr)
            return 1
    if args.timings:
        for stage, secs in ctx.timings.items():
            print(f"  {stage:<14} {secs * 1000:9.1f} ms", file=sys.stderr)
    return 0


def cmd_fmt(argv: list[str]) -> int:
    p = _Parser(prog="avdtc fmt", description="Rewrite .scene files in canonical format, keeping their comments.")
    p.add_argument("files", nargs="+", metavar="FILE.scene")
    p.add_argument("--check", action="store_true", help="change nothing; exit 1 if a file would be reformatted")
    p.add_argument("--diff", action="store_true", help="with --check, print what would change")
    p.add_argument("--diagnostics", choices=("text", "json"), default="text")
    args = p.parse_args(argv)
    from .dsl import format as format_scene, parse
    from .relations import load_registry

    registry = load_registry()
    rep = Reporter(args.diagnostics == "json", False)
    for problem in registry.problems:  # a relation plugin that failed to load: once per run
        rep.sink(None).warning(problem, code="plugin")
    status = 0
    for path in args.files:
        source = read_source(path, rep.sink)
        if source is None:
            status = 1
            continue
        sink = rep.sink(source)
        ir = parse(source, sink, registry)
        if sink.has_errors():  # never rewrite a file we could not read whole
            status = 1
            continue
        new = format_scene(ir)
        if new == source.text:
            continue
        if args.check:
            print(f"would reformat {path}", file=sys.stderr)
            if args.diff:
                import difflib

                sys.stdout.writelines(difflib.unified_diff(source.text.splitlines(True), new.splitlines(True), path, path))
            status = 1
        elif path == "-":
            sys.stdout.write(new)
        else:
            atomic_write(Path(path), new.encode("utf-8"))
    return max(status, int(rep.flush()))


def cmd_check(argv: list[str]) -> int:
    p = _Parser(prog="avdtc check", description="Parse and check .scene (or English .txt) files; report every diagnostic.")
    p.add_argument("files", nargs="+", metavar="FILE")
    p.add_argument("--from", dest="from_", choices=("text", "scene"))
    p.add_argument("--diagnostics", choices=("text", "json"), default="text")
    p.add_argument("--Werror", action="store_true", dest="werror")
    args = p.parse_args(argv)
    from .dsl import check_nouns
    from .pipeline import Context, to_ir

    rep = Reporter(args.diagnostics == "json", args.werror)
    ctx = Context()
    for problem in ctx.registry.problems:  # a relation plugin that failed to load: once per run
        rep.sink(None).warning(problem, code="plugin")
    status = 0
    for path in args.files:
        if path != "-" and not Path(path).is_file():
            raise UsageError(f"{path}: no such file")
        source = read_source(path, rep.sink)
        if source is None:
            status = 1
            continue
        sink = rep.sink(source)
        try:
            ir = to_ir(source, language_of(path, args.from_ or ("scene" if path == "-" else None)), sink, ctx)
        except CompileError:
            continue
        check_nouns(ir, sink)
    return max(status, int(rep.flush()))


def cmd_schema(argv: list[str]) -> int:
    p = _Parser(prog="avdtc schema", description="Print the JSON Schema of the scene IR (--emit json).")
    p.parse_args(argv)
    import json

    from .ir import json_schema

    print(json.dumps(json_schema(), indent=2))
    return 0


def cmd_kinds(argv: list[str]) -> int:
    p = _Parser(prog="avdtc kinds", description="Show which catalog kind each noun maps to; no noun lists the catalog.")
    p.add_argument("nouns", nargs="*", metavar="NOUN")
    p.add_argument("--assets", action="append", default=[], metavar="DIR")
    args = p.parse_args(argv)
    from .catalog import kinds_command

    return kinds_command(args.nouns, tuple(args.assets))


def cmd_view(argv: list[str]) -> int:
    p = _Parser(prog="avdtc view", description="Open MuJoCo's interactive viewer on the settled scene.")
    p.add_argument("input", metavar="FILE")
    p.add_argument("--from", dest="from_", choices=("text", "scene"))
    p.add_argument("--seed", type=int)
    p.add_argument("--no-physics", action="store_true")
    args = p.parse_args(argv)
    from .physics.viewer import view_command

    return view_command(args)


def cmd_batch(argv: list[str]) -> int:
    from .batch.cli import batch_command

    return batch_command(argv)


COMMANDS = {"fmt": cmd_fmt, "check": cmd_check, "schema": cmd_schema, "kinds": cmd_kinds, "view": cmd_view,
            "batch": cmd_batch}


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    try:
        if argv and argv[0] in COMMANDS:
            return COMMANDS[argv[0]](argv[1:])
        return cmd_compile(argv)
    except UsageError as exc:
        print(f"avdtc: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("avdtc: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    except Exception as exc:  # a bug in avdtc: say so in one line; AVDTC_DEBUG=1 shows the traceback
        if os.environ.get("AVDTC_DEBUG"):
            raise
        print(f"avdtc: internal error: {type(exc).__name__}: {exc} (this is a bug in avdtc; "
              "rerun with AVDTC_DEBUG=1 for the traceback)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
