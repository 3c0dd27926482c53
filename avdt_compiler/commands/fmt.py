"""Command line: `avdtc fmt FILE.scene…` — rewrite `.scene` files canonically, keeping their comments."""

from __future__ import annotations

import sys
from pathlib import Path

from ..sources import UsageError, atomic_write, display_name, read_bytes
from .common import Parser, Reporter


def run(argv: list[str]) -> int:
    p = Parser(prog="avdtc fmt", description="Rewrite .scene files in canonical format, keeping their comments.")
    p.add_argument("files", nargs="+", metavar="FILE.scene")
    p.add_argument("--check", action="store_true", help="change nothing; exit 1 if a file would be reformatted")
    p.add_argument("--diff", action="store_true", help="with --check, print what would change")
    p.add_argument("--diagnostics", choices=("text", "json"), default="text")
    args = p.parse_args(argv)
    for path in args.files:  # before anything is read or rewritten
        if path != "-" and not path.endswith(".scene"):
            hint = (
                f"; compile English to one with `avdtc {path} -o {Path(path).with_suffix('.scene')}`"
                if path.endswith(".txt")
                else ""
            )
            raise UsageError(f"{path}: fmt takes .scene files{hint}")
    from ..pipeline import Context, compile_text

    ctx = Context()
    rep = Reporter(args.diagnostics == "json", False)
    status = 0
    for i, path in enumerate(args.files):
        result = compile_text(
            display_name(path), read_bytes(path), "scene", ["dsl"], ctx=ctx, checked=False, report_plugins=i == 0
        )  # a plug-in that failed to load: once per run
        rep.add(result.sinks)
        if result.failed:  # never rewrite a file we could not read whole
            status = 1
            continue
        old, new = result.source.text, result.outputs["dsl"].decode("utf-8")
        if new == old:
            continue
        if args.check:
            print(f"would reformat {path}", file=sys.stderr)
            if args.diff:
                import difflib

                sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), new.splitlines(True), path, path))
            status = 1
        elif path == "-":
            sys.stdout.write(new)
        else:
            atomic_write(Path(path), new.encode("utf-8"))
    return max(status, int(rep.flush()))
