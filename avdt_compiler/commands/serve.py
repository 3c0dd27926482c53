"""Command line: `avdtc serve FILE [--host H] [--port N] [--no-open]` — the local page of docs/architecture.md §16.

An English `room.txt` is served as the `room.scene` generated beside it (the no-clobber rule of
docs/architecture.md §11: a `room.scene` edited by hand is served as it is, never regenerated).
"""

from __future__ import annotations

import sys
from pathlib import Path

from ..sources import (
    UsageError,
    atomic_write,
    display_name,
    language_of,
    mark_generated,
    not_an_input,
    read_bytes,
    scene_edited,
)
from .common import Parser, Reporter


def run(argv: list[str]) -> int:
    p = Parser(
        prog="avdtc serve",
        description="Serve a local page that shows the settled scene while you edit "
        "it; drag objects to pin them (needs the serve extra: pip install 'avdt-compiler[serve]').",
    )
    p.add_argument("file", metavar="FILE", help="a .scene file, or an English .txt (its FILE.scene is served)")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1: this machine only)")
    p.add_argument("--port", type=int, default=8000, help="port (default 8000; 0 picks a free one)")
    p.add_argument("--no-open", action="store_true", help="do not open a browser")
    p.add_argument("--seed", type=int, help="random seed (default: the scene's seed setting, else 0)")
    p.add_argument("--no-physics", action="store_true", help="show the laid-out stage without settling it")
    args = p.parse_args(argv)
    if not 0 <= args.port <= 65535:
        raise UsageError(f"--port {args.port}: expected 0..65535")
    path = Path(args.file)
    if not path.is_file():
        raise not_an_input(args.file)
    try:
        import starlette  # noqa: F401
        import uvicorn  # noqa: F401
    except ImportError:
        print("avdtc: error: `avdtc serve` needs the serve extra: pip install 'avdt-compiler[serve]'", file=sys.stderr)
        return 1
    if path.suffix != ".scene":
        path = scene_for_text(path)
        if path is None:
            return 1
    from ..options import Options
    from ..serve import serve

    return serve(
        path.resolve(), args.host, args.port, not args.no_open, Options(seed=args.seed, physics=not args.no_physics)
    )


def scene_for_text(txt: Path) -> Path | None:
    """The `.scene` beside an English text: generated now, unless the user edited it (then kept)."""
    from ..pipeline import compile_text

    scene = txt.with_suffix(".scene")
    why = scene_edited(scene)
    if scene.exists() and why is not None:
        print(f"avdtc serve: note: serving {scene} as it is ({why}); it is not regenerated from {txt}", file=sys.stderr)
        return scene
    result = compile_text(display_name(str(txt)), read_bytes(str(txt)), language_of(str(txt), None), ("dsl",))
    rep = Reporter(json_lines=False, werror=False)
    rep.add(result.sinks)
    if rep.flush() or "dsl" not in result.outputs:
        return None
    atomic_write(scene, mark_generated(result.outputs["dsl"].decode("utf-8")).encode("utf-8"))
    print(f"avdtc serve: wrote {scene} from {txt}", file=sys.stderr)
    return scene
