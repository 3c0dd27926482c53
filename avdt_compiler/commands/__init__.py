"""Command line (docs/architecture.md §11): the top floor. One module per command, each with `run(argv) -> int`.

    avdtc INPUT …        compile.py    avdtc fmt …     fmt.py       avdtc check …   check.py
    avdtc schema         schema.py     avdtc kinds …   kinds.py     avdtc view …    view.py
    avdtc batch …        batch.py      avdtc lsp       lsp.py
    avdtc serve …        serve.py

A new command is one file here with a `run(argv)` and one line in `COMMANDS`. Commands call the
stages through `pipeline.compile_text` and read and write through `sources`; nothing below this
package imports it (tests/test_layers.py). Exit status: 0 on success (warnings included), 1 on an
input error, an unwritable output or a `fmt --check` finding, 2 on a usage error.
"""

from __future__ import annotations

import importlib
import os
import sys

from ..sources import UsageError

# name → module of this package; the module is imported only when its command runs, so
# `avdtc check` never pays for what `avdtc batch` imports
COMMANDS = {
    "fmt": "fmt",
    "check": "check",
    "schema": "schema",
    "kinds": "kinds",
    "view": "view",
    "batch": "batch",
    "lsp": "lsp",
    "serve": "serve",
}


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    try:
        name = argv[0] if argv and argv[0] in COMMANDS else None
        module = importlib.import_module(f".{COMMANDS[name] if name else 'compile'}", __name__)
        return module.run(argv[1:] if name else argv)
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
        print(
            f"avdtc: internal error: {type(exc).__name__}: {exc} (this is a bug in avdtc; "
            "rerun with AVDTC_DEBUG=1 for the traceback)",
            file=sys.stderr,
        )
        return 1
