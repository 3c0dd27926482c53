"""Command line: `avdtc schema` — print the JSON Schema of the scene IR (`--emit json`, DESIGN §4)."""

from __future__ import annotations

import json

from .common import Parser


def run(argv: list[str]) -> int:
    p = Parser(prog="avdtc schema", description="Print the JSON Schema of the scene IR (--emit json).")
    p.parse_args(argv)
    from ..ir import json_schema

    print(json.dumps(json_schema(), indent=2))
    return 0
