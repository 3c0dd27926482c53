"""Batch stage: the progress display on standard error (a tqdm bar, plain lines, or nothing).

The bar is shown only when standard error is a terminal and --quiet is not given, so logs and CI
output stay clean; messages (a failed file's diagnostics) are printed either way, above the bar.
tqdm is not a dependency of avdtc of its own but comes with spaCy; without it, a terminal gets
one short line per file instead.
"""

from __future__ import annotations

import sys
from typing import TextIO


class Progress:
    def __init__(self, enabled: bool, stream: TextIO | None = None) -> None:
        self.enabled, self.stream = enabled, stream or sys.stderr
        self.total = self.done = self.failed = 0
        self.bar, self.lines = None, False

    def start(self, total: int) -> None:
        """Called once the plan knows how many files will be compiled (skipped ones are not counted)."""
        self.total = total
        self.bar = self._bar() if self.enabled and total else None
        self.lines = self.enabled and self.bar is None

    def _bar(self):
        try:
            from tqdm import tqdm
        except ImportError:
            return None
        return tqdm(total=self.total, file=self.stream, unit="file", dynamic_ncols=True, leave=False)

    def advance(self, name: str, status: str) -> None:
        self.done += 1
        self.failed += status == "failed"
        if self.bar is not None:
            self.bar.set_postfix_str(f"{self.failed} failed" if self.failed else "", refresh=False)
            self.bar.update(1)
        elif self.lines:
            print(f"[{self.done}/{self.total}] {status:<6} {name}", file=self.stream, flush=True)

    def write(self, text: str) -> None:
        if self.bar is not None:
            self.bar.write(text, file=self.stream)
        else:
            print(text, file=self.stream, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None


def should_show(quiet: bool, stream: TextIO | None = None) -> bool:
    stream = stream or sys.stderr
    return not quiet and hasattr(stream, "isatty") and stream.isatty()
