"""Serve: `avdtc serve FILE` — a local page that shows the settled scene beside its `.scene` text (DESIGN §16).

    FILE.scene ──Session (warm compiler, versions, watch)──▶ app (HTTP + SSE) ──▶ the page (three.js, CodeMirror)

An English `room.txt` is served as the `room.scene` generated beside it (the no-clobber rule of
DESIGN §11: a `room.scene` edited by hand is served as it is, never regenerated). Needs the
`serve` extra (starlette, uvicorn).
"""

from __future__ import annotations

import argparse
import socket
import sys
import threading
from pathlib import Path

LOOPBACK = ("127.0.0.1", "localhost", "::1")


def serve_command(argv: list[str], parser_class=argparse.ArgumentParser) -> int:
    p = parser_class(prog="avdtc serve", description="Serve a local page that shows the settled scene while "
                     "you edit it; drag objects to pin them.")
    p.add_argument("file", metavar="FILE", help="a .scene file, or an English .txt (its FILE.scene is served)")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1: this machine only)")
    p.add_argument("--port", type=int, default=8000, help="port (default 8000; 0 picks a free one)")
    p.add_argument("--no-open", action="store_true", help="do not open a browser")
    p.add_argument("--seed", type=int, help="random seed (default: the scene's seed setting, else 0)")
    p.add_argument("--no-physics", action="store_true", help="show the laid-out stage without settling it")
    args = p.parse_args(argv)
    try:
        import uvicorn  # noqa: F401
        import starlette  # noqa: F401
    except ImportError:
        print("avdtc: error: `avdtc serve` needs the serve extra: pip install 'avdt-compiler[serve]'", file=sys.stderr)
        return 1
    path = Path(args.file)
    if not path.is_file():
        print(f"avdtc: error: {args.file}: no such file", file=sys.stderr)
        return 2
    if path.suffix != ".scene":
        path = scene_for_text(path)
        if path is None:
            return 1
    if not 0 <= args.port <= 65535:
        print(f"avdtc: error: --port {args.port}: expected 0..65535", file=sys.stderr)
        return 2
    return run(path.resolve(), args)


def scene_for_text(txt: Path) -> Path | None:
    """The `.scene` beside an English text, generated now unless the user edited it (then kept)."""
    from ..cli import Reporter, mark_generated, read_source, scene_edited, atomic_write
    from ..diagnostics import CompileError
    from ..pipeline import Context, compile_source

    scene = txt.with_suffix(".scene")
    why = scene_edited(scene)
    if scene.exists() and why is not None:
        print(f"avdtc serve: note: serving {scene} as it is ({why}); it is not regenerated from {txt}",
              file=sys.stderr)
        return scene
    rep = Reporter(False, False)
    source = read_source(str(txt), rep.sink)
    if source is None:
        rep.flush()
        return None
    sink = rep.sink(source)
    try:
        out = compile_source(source, "text", ["dsl"], sink, Context())
    except CompileError:
        rep.flush()
        return None
    rep.flush()
    atomic_write(scene, mark_generated(out["dsl"].decode("utf-8")).encode("utf-8"))
    print(f"avdtc serve: wrote {scene} from {txt}", file=sys.stderr)
    return scene


def run(path: Path, args) -> int:
    import uvicorn

    from ..options import Options
    from .app import create_app
    from .session import Session

    session = Session(path, Options(seed=args.seed, physics=not args.no_physics))
    session.load()  # compile once before listening: spaCy-free, catalog and layout warm
    loopback = args.host in LOOPBACK or args.host.startswith("127.")
    family = socket.AF_INET6 if ":" in args.host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((args.host, args.port))
    except OSError as exc:
        print(f"avdtc: error: cannot listen on {args.host}:{args.port}: {exc.strerror or exc}", file=sys.stderr)
        return 1
    sock.listen(64)
    port = sock.getsockname()[1]
    shown = f"[{args.host}]" if family == socket.AF_INET6 else args.host
    url = f"http://{shown}:{port}/"
    print(f"serving {url}", flush=True)
    if not loopback:
        print(f"avdtc serve: warning: listening on {args.host}, not only this machine: anyone who can reach it "
              f"can read and change {path.name}", file=sys.stderr, flush=True)
    if not args.no_open:
        import webbrowser

        threading.Timer(0.5, webbrowser.open, (url,)).start()
    config = uvicorn.Config(create_app(session, loopback=loopback), log_level="warning", lifespan="on",
                            timeout_graceful_shutdown=1)
    server = uvicorn.Server(config)
    try:
        server.run(sockets=[sock])
    except KeyboardInterrupt:
        pass
    return 0
