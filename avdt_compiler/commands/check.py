"""Command line: `avdtc check FILE…` — parse and check inputs, report every diagnostic, write nothing."""

from __future__ import annotations

from pathlib import Path

from ..sources import display_name, language_of, not_an_input, read_bytes
from .common import Parser, Reporter


def run(argv: list[str]) -> int:
    p = Parser(
        prog="avdtc check",
        description="Parse and check .scene (or English .txt, or IR .json) files; report every diagnostic.",
    )
    p.add_argument("files", nargs="+", metavar="FILE")
    p.add_argument("--from", dest="from_", choices=("text", "scene", "json"))
    p.add_argument("--diagnostics", choices=("text", "json"), default="text")
    p.add_argument("--Werror", action="store_true", dest="werror")
    args = p.parse_args(argv)
    from ..pipeline import Context, check_text

    rep = Reporter(args.diagnostics == "json", args.werror)
    ctx = Context()
    for i, path in enumerate(args.files):
        if path != "-" and not Path(path).is_file():
            raise not_an_input(path)
        language = language_of(path, args.from_ or ("scene" if path == "-" else None))
        result = check_text(
            display_name(path), read_bytes(path), language, ctx=ctx, report_plugins=i == 0
        )  # a plug-in that failed to load: once per run
        rep.add(result.sinks)
    return int(rep.flush())
