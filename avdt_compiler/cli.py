"""Command line entry point (`avdtc`, the console script): the commands live in `commands/` (docs/architecture.md §11)."""

from __future__ import annotations

import sys

from .commands import main

__all__ = ["main"]

if __name__ == "__main__":
    sys.exit(main())
