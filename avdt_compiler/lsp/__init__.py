"""Stage lsp: `avdtc lsp`, a language server for `.scene` files over stdio (docs/architecture.md §16).

    editor ──LSP──▶ server ──▶ document.analyse (= `avdtc check`) ──▶ diagnostics, completion,
                                hover, definition, references, rename, symbols, formatting, fixes

A thin face over the stages: parsing, checking, the printer and the catalog index are the very
functions the command line runs. Light on start: no spaCy, MuJoCo, usd-core or trimesh.
"""

from __future__ import annotations

import sys

INSTALL_HINT = "avdtc lsp needs the 'lsp' extra: pip install 'avdt-compiler[lsp]'"


def lsp_command(argv: list[str]) -> int:
    """`avdtc lsp [--stdio]`: serve until the client exits; exit 1 when pygls is missing."""
    import argparse

    p = argparse.ArgumentParser(prog="avdtc lsp", description="A language server for .scene files (stdio).")
    p.add_argument("--stdio", action="store_true", help="talk over standard input and output (the default)")
    p.parse_args(argv)
    try:
        from .server import main
    except ImportError as exc:
        print(f"avdtc: error: {INSTALL_HINT} ({exc})", file=sys.stderr)
        return 1
    return main()
