"""Diagnostics shared by every stage: spans, a sink that collects them, and rendering with carets.

Stages never print and never raise for user errors: they add `Diagnostic`s to the `Sink` they
were handed. The CLI renders them (`file:line:col: error: message`, the line, a caret) or as JSON
lines, and decides the exit status (docs/architecture.md §11: errors exit 1, warnings exit 0).
"""

from __future__ import annotations

import bisect
import json
from dataclasses import dataclass, field
from enum import Enum

from .ir import Span


class Severity(str, Enum):
    ERROR = "error"
    WARNING = "warning"
    NOTE = "note"


@dataclass(frozen=True)
class Source:
    """A decoded input text with its display name; maps offsets to 1-based line and column."""

    name: str
    text: str
    _line_starts: tuple[int, ...] = field(default=(), compare=False, repr=False)

    def __post_init__(self) -> None:
        # found with `str.find` (a C scan) rather than a look at each character in Python
        starts, at = [0], self.text.find("\n")
        while at >= 0:
            starts.append(at + 1)
            at = self.text.find("\n", at + 1)
        object.__setattr__(self, "_line_starts", tuple(starts))

    def line_col(self, offset: int) -> tuple[int, int]:
        offset = max(0, min(offset, len(self.text)))
        line = bisect.bisect_right(self._line_starts, offset) - 1
        return line + 1, offset - self._line_starts[line] + 1

    def line_text(self, line: int) -> str:
        start = self._line_starts[line - 1]
        end = self.text.find("\n", start)
        return self.text[start:] if end < 0 else self.text[start:end]


@dataclass(frozen=True)
class Note:
    message: str
    span: Span | None = None


@dataclass(frozen=True)
class Diagnostic:
    severity: Severity
    message: str
    span: Span | None = None
    notes: tuple[Note, ...] = ()
    code: str = ""  # a short stable name, e.g. "undefined-id", for tools and tests


class Sink:
    """Collects diagnostics for one source; passed explicitly to every stage."""

    def __init__(self, source: Source | None = None) -> None:
        self.source = source
        self.items: list[Diagnostic] = []

    def error(self, message: str, span: Span | None = None, *, code: str = "", notes=()) -> None:
        self.items.append(Diagnostic(Severity.ERROR, message, span, tuple(notes), code))

    def warning(self, message: str, span: Span | None = None, *, code: str = "", notes=()) -> None:
        """Something avdtc recovered from, and says how (`--Werror` makes it an error)."""
        self.items.append(Diagnostic(Severity.WARNING, message, span, tuple(notes), code))

    def note(self, message: str, span: Span | None = None, *, code: str = "", notes=()) -> None:
        """Information only: how avdtc read the input (a place noun that set the scene), nothing to
        fix; `--Werror` leaves notes alone."""
        self.items.append(Diagnostic(Severity.NOTE, message, span, tuple(notes), code))

    def in_order(self) -> list[Diagnostic]:
        """The diagnostics by position in the source (those without a span first), so a reader meets
        them line by line whichever stage found them; equal positions keep the order reported."""
        return sorted(self.items, key=lambda d: -1 if d.span is None else d.span.start)

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.items if d.severity is Severity.ERROR]

    @property
    def warnings(self) -> list[Diagnostic]:
        return [d for d in self.items if d.severity is Severity.WARNING]

    def has_errors(self) -> bool:
        return any(d.severity is Severity.ERROR for d in self.items)

    def promote_warnings(self) -> None:
        """--Werror: every warning becomes an error."""
        self.items = [
            Diagnostic(Severity.ERROR, d.message, d.span, d.notes, d.code) if d.severity is Severity.WARNING else d
            for d in self.items
        ]


class CompileError(Exception):
    """Raised by a stage that cannot go on; its diagnostics are already in the sink."""


CARET_WINDOW = 120  # columns of a source line echoed under a diagnostic; a longer line is cut around the span
ELLIPSIS = "…"


def _caret_block(source: Source, span: Span) -> list[str]:
    line, col = source.line_col(span.start)
    text = source.line_text(line).replace("\t", " ")
    end_line, end_col = source.line_col(max(span.start, span.end - 1) if span.end > span.start else span.start)
    width = (end_col - col + 1) if end_line == line and span.end > span.start else 1
    width = max(1, min(width, max(1, len(text) - col + 1)))
    text, col, width = _window(text, col, width)
    return [f"  {text}", "  " + " " * (col - 1) + "^" + "~" * (width - 1)]


def _window(text: str, col: int, width: int) -> tuple[str, int, int]:
    """At most CARET_WINDOW columns of `text` around the span (1-based `col`, `width` columns), with
    `…` where the line was cut: a 200 KB one-line text must not echo the whole line per diagnostic."""
    if len(text) <= CARET_WINDOW:
        return text, col, width
    width = min(width, CARET_WINDOW - 2)
    start = max(0, min(col - 1 - (CARET_WINDOW - width) // 2, len(text) - CARET_WINDOW))
    end = start + CARET_WINDOW
    head, tail = (ELLIPSIS if start > 0 else ""), (ELLIPSIS if end < len(text) else "")
    return head + text[start:end] + tail, col - start + len(head), width


def render(diag: Diagnostic, source: Source | None) -> str:
    """`file:line:col: severity: message`, the source line and a caret, then notes likewise."""
    return "\n".join(
        _render_one(diag.severity.value, diag.message, diag.span, source)
        + [l for n in diag.notes for l in _render_one("note", n.message, n.span, source)]
    )


def _render_one(severity: str, message: str, span: Span | None, source: Source | None) -> list[str]:
    name = source.name if source is not None else "<input>"
    if span is None or source is None:
        return [f"{name}: {severity}: {message}"]
    line, col = source.line_col(span.start)
    return [f"{name}:{line}:{col}: {severity}: {message}", *_caret_block(source, span)]


def to_json(diag: Diagnostic, source: Source | None) -> str:
    """One JSON line per diagnostic (`--diagnostics json`)."""
    d: dict = {
        "severity": diag.severity.value,
        "message": diag.message,
        "code": diag.code,
        "file": source.name if source is not None else None,
    }
    if diag.span is not None:
        d["start"], d["end"] = diag.span.start, diag.span.end
        if source is not None:
            d["line"], d["column"] = source.line_col(diag.span.start)
    if diag.notes:
        d["notes"] = [
            {
                "message": n.message,
                **(
                    {}
                    if n.span is None
                    else {
                        "start": n.span.start,
                        "end": n.span.end,
                        **dict(zip(("line", "column"), source.line_col(n.span.start) if source else (None, None))),
                    }
                ),
            }
            for n in diag.notes
        ]
    return json.dumps(d, ensure_ascii=False)


# How alike (difflib's ratio) a choice must be to be suggested. Nouns and keys: 0.6. Ids and
# relation names are short and many look alike, so they need 0.7 (`tabel` → table, but no
# `plate` → apple when both are ids).
NEAR = 0.6
NEARER = 0.7


def suggest(word: str, choices, cutoff: float = NEAR) -> str | None:
    """The closest choice, if close enough to be a likely misspelling; else None."""
    import difflib

    best = difflib.get_close_matches(word, list(choices), n=1, cutoff=cutoff)
    return best[0] if best else None


def did_you_mean(word: str, choices, cutoff: float = NEAR) -> str:
    """ "; did you mean 'x'?" for the closest choice, or ''."""
    best = suggest(word, choices, cutoff)
    return f"; did you mean '{best}'?" if best else ""
