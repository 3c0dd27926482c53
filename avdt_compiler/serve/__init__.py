"""Serve: `avdtc serve FILE` — a local page that shows the settled scene beside its `.scene` text (docs/architecture.md §16).

    FILE.scene ──Session (warm compiler, versions, watch)──▶ app (HTTP + SSE) ──▶ the page (three.js, CodeMirror)

The command line is `commands/serve.py`; this package needs the `serve` extra (starlette, uvicorn).
"""

from __future__ import annotations

import socket
import sys
import threading
from pathlib import Path

LOOPBACK = ("127.0.0.1", "localhost", "::1")


def serve(path: Path, host: str, port: int, open_browser: bool, options) -> int:
    """Compile `path` once, listen on host:port (0: a free port), print `serving URL` as the first
    line of standard output, and serve until interrupted; 1 when the address cannot be had."""
    import uvicorn

    from .app import create_app
    from .session import Session

    session = Session(path, options)
    session.load()  # compile once before listening: the catalog and the layout are warm from the start
    loopback = host in LOOPBACK or host.startswith("127.")
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host, port))
    except OSError as exc:
        print(f"avdtc: error: cannot listen on {host}:{port}: {exc.strerror or exc}", file=sys.stderr)
        sock.close()
        return 1
    sock.listen(64)
    url = f"http://{f'[{host}]' if family == socket.AF_INET6 else host}:{sock.getsockname()[1]}/"
    print(f"serving {url}", flush=True)
    if not loopback:
        print(
            f"avdtc serve: warning: listening on {host}, not only this machine: anyone who can reach it "
            f"can read and change {path.name}",
            file=sys.stderr,
            flush=True,
        )
    if open_browser:
        import webbrowser

        threading.Timer(0.5, webbrowser.open, (url,)).start()
    config = uvicorn.Config(
        create_app(session, loopback=loopback),
        log_level="warning",
        lifespan="on",  # uvicorn's option, not a relation name
        timeout_graceful_shutdown=1,
    )
    try:
        uvicorn.Server(config).run(sockets=[sock])
    except KeyboardInterrupt:
        pass
    return 0
