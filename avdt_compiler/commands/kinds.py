"""Command line: `avdtc kinds [NOUN…]` — which catalog kind each noun maps to, or the whole catalog."""

from __future__ import annotations

import sys

from .common import Parser


def run(argv: list[str]) -> int:
    p = Parser(prog="avdtc kinds", description="Show which catalog kind each noun maps to; no noun lists the catalog.")
    p.add_argument("nouns", nargs="*", metavar="NOUN")
    p.add_argument("--assets", action="append", default=[], metavar="DIR")
    args = p.parse_args(argv)
    return kinds(args.nouns, tuple(args.assets))


def kinds(nouns: list[str], assets: tuple[str, ...]) -> int:
    """One line per noun (a multi-word noun is one argument), or the whole catalog; asset folders
    (relative to the working directory) are laid over it. Exit 1 on a manifest error."""
    from ..catalog.assets import AssetIndex, load_asset_folders
    from ..catalog.catalog import Catalog
    from ..catalog.listing import describe, list_catalog
    from ..diagnostics import Sink

    sink = Sink()
    index = load_asset_folders(list(assets), sink) if assets else AssetIndex()
    for diag in sink.items:
        print(f"avdtc kinds: {diag.severity.value}: {diag.message}", file=sys.stderr)
    if sink.has_errors():
        return 1
    if not nouns:
        list_catalog(index)
        return 0
    catalog = Catalog(index)
    for noun in nouns:
        print(describe(catalog, noun))
    return 0
