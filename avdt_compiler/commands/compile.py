"""Command line: `avdtc INPUT [--emit FMT[,…]] [-o OUTPUT] …` — compile one input (docs/architecture.md §11)."""

from __future__ import annotations

import sys

from .. import __version__
from ..sources import display_name, not_an_input, read_bytes, scene_edited
from .common import Parser, Reporter, add_lang_check, parse_size
from .outputs import choose_formats, output_paths, write_outputs


def parser() -> Parser:
    from ..pipeline import ALL_FORMATS
    from . import COMMANDS

    p = Parser(
        prog="avdtc",
        description="Compile descriptive English (.txt), the scene language (.scene) or "
        "avdtc's IR JSON (.json) into a scene file or a settled 3D stage.",
        epilog=f"subcommands: {', '.join(COMMANDS)} (avdtc SUBCOMMAND --help)",
    )
    p.add_argument(
        "input", metavar="INPUT", help="a .txt (English), .scene or .json (IR) file, or - for standard input"
    )
    p.add_argument(
        "--emit",
        help=f"output format(s), comma-separated: {'|'.join(ALL_FORMATS)} "
        "(default: what the extension of -o names, else usda)",
    )
    p.add_argument(
        "-o",
        "--output",
        help="output file (one format: its extension names the format), path without extension (several), or a folder",
    )
    p.add_argument(
        "--from",
        dest="from_",
        choices=("text", "scene", "json"),
        help="language of the input (default: by extension; text for standard input)",
    )
    p.add_argument("--seed", type=int, help="random seed (default: the scene's seed setting, else 0)")
    add_lang_check(p)
    p.add_argument("--no-physics", action="store_true", help="emit the laid-out stage without settling it")
    p.add_argument("--size", default="1280x720", help="PNG preview size WxH (default 1280x720)")
    p.add_argument("--assets", action="append", default=[], metavar="DIR", help="a folder of user models (repeatable)")
    p.add_argument("--force", action="store_true", help="overwrite a .scene file that was edited by hand")
    p.add_argument(
        "--diagnostics", choices=("text", "json"), default="text", help="diagnostics format on standard error"
    )
    p.add_argument("--Werror", action="store_true", dest="werror", help="treat warnings as errors (notes stay notes)")
    p.add_argument("-q", "--quiet", action="store_true", help="do not say where each output file went")
    p.add_argument("--timings", action="store_true", help="print the time per stage on standard error")
    p.add_argument("--version", action="version", version=f"avdtc {__version__}")
    return p


def run(argv: list[str]) -> int:
    from ..options import Options
    from ..pipeline import compile_text
    from ..sources import language_of

    args = parser().parse_args(argv)
    formats = choose_formats(args.emit, args.output)
    if args.input != "-" and not _is_file(args.input):
        raise not_an_input(args.input)
    options = Options(
        seed=args.seed,
        physics=not args.no_physics,
        image_size=parse_size(args.size),
        assets=tuple(args.assets),
        werror=args.werror,
        lang_check=args.lang_check,
    )
    paths = output_paths(formats, args.output, args.input)
    for fmt, path in paths.items():  # refuse before compiling, so nothing is half-done
        if fmt == "dsl" and path is not None and not args.force and (why := scene_edited(path)):
            print(f"avdtc: error: refusing to overwrite {path}: {why} (use --force to overwrite)", file=sys.stderr)
            return 1
    result = compile_text(
        display_name(args.input), read_bytes(args.input), language_of(args.input, args.from_), formats, options
    )
    rep = Reporter(args.diagnostics == "json", args.werror)
    rep.add(result.sinks)
    warned = result.warnings > 0
    if rep.flush() or (args.werror and warned) or result.failed:
        return 1
    if not write_outputs(result.outputs, paths, quiet=args.quiet, unnamed=args.input == "-" and args.output is None):
        return 1
    if args.timings:
        for stage, secs in result.ctx.timings.items():
            print(f"  {stage:<14} {secs * 1000:9.1f} ms", file=sys.stderr)
    return 0


def _is_file(path: str) -> bool:
    from pathlib import Path

    return Path(path).is_file()
