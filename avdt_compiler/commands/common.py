"""Command line: what several commands share — the argument parser's error style, printing diagnostics, --size."""

from __future__ import annotations

import argparse
import sys

from ..diagnostics import Diagnostic, Severity, Sink, Source, render, to_json
from ..sources import UsageError


class Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse exits 2 itself; keep its wording and status
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(2)


MAX_ALIKE = 10  # warnings (or notes) of one kind shown as text; the rest are counted in one line


class Reporter:
    """Prints every sink's diagnostics to standard error, as text or JSON lines, in source order.
    As text, a kind of warning or note (its code) is shown MAX_ALIKE times per input, then one line
    says how many more there are: 200 repeated sentences or 900 bodies held while settling must not
    bury the one error or the other warnings. JSON lines carry every diagnostic."""

    def __init__(self, json_lines: bool, werror: bool) -> None:
        self.json_lines, self.werror = json_lines, werror
        self.sinks: list[Sink] = []

    def sink(self, source: Source | None) -> Sink:
        s = Sink(source)
        self.sinks.append(s)
        return s

    def add(self, sinks: list[Sink]) -> None:
        self.sinks.extend(sinks)

    def flush(self) -> bool:
        """Print and forget; True if any error was reported."""
        failed = False
        for s in self.sinks:
            if self.werror:
                s.promote_warnings()
            shown: dict[str, int] = {}
            hidden: dict[str, list[Diagnostic]] = {}
            for d in s.in_order():
                if not self.json_lines and d.code and d.severity is not Severity.ERROR:
                    shown[d.code] = shown.get(d.code, 0) + 1
                    if shown[d.code] > MAX_ALIKE:
                        hidden.setdefault(d.code, []).append(d)
                        continue
                print(to_json(d, s.source) if self.json_lines else render(d, s.source), file=sys.stderr)
            for code, more in hidden.items():
                first = more[0]
                kind = f"{first.severity.value}s" if len(more) > 1 else first.severity.value
                summary = Diagnostic(
                    Severity.NOTE,
                    f"{len(more)} more {kind} like the ones above ({code}) are not shown, the first here "
                    "(--diagnostics json lists them all)",
                    first.span,
                )
                print(render(summary, s.source), file=sys.stderr)
            failed |= s.has_errors()
        self.sinks.clear()
        return failed


def add_lang_check(p: argparse.ArgumentParser) -> None:
    """--lang-check, shared by the commands that compile English (docs/architecture.md §11)."""
    p.add_argument(
        "--lang-check",
        choices=("error", "warn", "off"),  # --lang-check's values, not the relation `off`
        default="error",
        help="a text that is not English: an error (default), a warning per skipped sentence (warn), "
        "or read as English anyway (off)",
    )


def parse_size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise UsageError(f"--size {text!r}: expected WxH, e.g. 1280x720") from None
    if not (16 <= w <= 8192 and 16 <= h <= 8192):
        raise UsageError(f"--size {text!r}: width and height must be between 16 and 8192")
    return w, h


def parse_formats(text: str) -> list[str]:
    """The formats of `--emit a,b`, in order, each once; an unknown one is a usage error."""
    from ..pipeline import ALL_FORMATS

    formats = [f.strip() for f in text.split(",") if f.strip()]
    bad = [f for f in formats if f not in ALL_FORMATS]
    if bad or not formats:
        raise UsageError(
            f"--emit {text!r}: unknown format {', '.join(bad) or '(none)'}; choose from {', '.join(ALL_FORMATS)}"
        )
    return list(dict.fromkeys(formats))
