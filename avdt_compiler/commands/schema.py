"""Command line: `avdtc schema` — print the JSON Schema of the scene IR (`--emit json`, docs/architecture.md §4),
or with `--layout` that of the settled poses (`--emit layout`, docs/usd.md)."""

from __future__ import annotations

import json

from .common import Parser


def run(argv: list[str]) -> int:
    p = Parser(prog="avdtc schema", description="Print the JSON Schema of the scene IR (--emit json).")
    p.add_argument("--layout", action="store_true", help="the schema of the settled poses (--emit layout) instead")
    args = p.parse_args(argv)
    if args.layout:
        from ..export.layout_json import layout_schema

        print(json.dumps(layout_schema(), indent=2))
        return 0
    from ..ir import json_schema

    print(json.dumps(json_schema(), indent=2))
    return 0
