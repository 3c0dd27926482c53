"""Command line: `avdtc lsp` — the language server for `.scene` files over stdio (avdt_compiler/lsp/, docs/architecture.md §16)."""

from __future__ import annotations


def run(argv: list[str]) -> int:
    from ..lsp import lsp_command

    return lsp_command(argv)
