"""Command line: `avdtc view FILE` — compile an input and open MuJoCo's interactive viewer on it."""

from __future__ import annotations

import sys
from pathlib import Path

from ..sources import display_name, language_of, not_an_input, read_bytes
from .common import Parser, Reporter


def run(argv: list[str]) -> int:
    p = Parser(prog="avdtc view", description="Open MuJoCo's interactive viewer on the settled scene.")
    p.add_argument("input", metavar="FILE")
    p.add_argument("--from", dest="from_", choices=("text", "scene", "json"))
    p.add_argument("--seed", type=int)
    p.add_argument("--no-physics", action="store_true")
    return view(p.parse_args(argv))


def view(args) -> int:
    """0 when the window closes, 1 on an input error or when no display is available."""
    from ..options import Options
    from ..physics import viewer

    if args.input != "-" and not Path(args.input).is_file():  # a usage error (exit 2) comes first
        raise not_an_input(args.input)
    if not viewer.has_display():
        print(
            "avdtc view: error: no display (neither DISPLAY nor WAYLAND_DISPLAY is set), so the interactive "
            "viewer cannot open a window; use `avdtc FILE --emit png` for a picture or `--emit mjcf` to open "
            "the scene in MuJoCo elsewhere",
            file=sys.stderr,
        )
        return 1
    viewer.prepare_window_backend()
    result = viewer.compile_for_view(
        display_name(args.input),
        read_bytes(args.input),
        language_of(args.input, args.from_),
        Options(seed=args.seed, physics=not args.no_physics),
    )
    rep = Reporter(json_lines=False, werror=False)
    rep.add(result.sinks)
    if rep.flush() or result.layout is None:
        return 1
    return viewer.view_layout(result.layout)
