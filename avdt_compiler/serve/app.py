"""Serve: the HTTP face of a Session — the page, its assets and the API of docs/architecture.md §16.

    GET  /                 the page            GET /assets/NAME   its bundled scripts and styles
    GET  /api/scene        text, version, diagnostics, objects
    GET  /api/scene.glb    the settled stage of the last version that compiled
    PUT  /api/scene        {"text", "version"} → the new version (409 when stale, nothing written)
    POST /api/pin          {"id", "instance"?, "at", "yaw"?, "version"} → the new version (409, 404)
    GET  /api/events       server-sent events, one {"version": n} per new version

Anything else is 404. The assets are a fixed list read from the package at start-up (never a
path from the request, so no `..`, encoded or not, and no symlink reaches the disk). Bound to a
loopback address, requests must name a loopback host too (a page elsewhere cannot reach it
through DNS rebinding).
"""

from __future__ import annotations

import asyncio
import json
import math
from pathlib import Path

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException
from starlette.requests import Request
from starlette.responses import JSONResponse, Response, StreamingResponse
from starlette.routing import Route

from .pins import PinError, pin
from .session import Session, Stale

STATIC = Path(__file__).with_name("static")
TYPES = {
    ".html": "text/html; charset=utf-8",
    ".js": "text/javascript; charset=utf-8",
    ".css": "text/css; charset=utf-8",
    ".txt": "text/plain; charset=utf-8",
}
MAX_BODY = 8 * 1024 * 1024  # a .scene of 100,000 objects is about 5 MB
POLL_SECONDS = 0.25  # how often the file is looked at for edits made elsewhere
KEEPALIVE_SECONDS = 15.0
LOOPBACK_NAMES = frozenset({"127.0.0.1", "localhost", "::1", "[::1]"})
NO_STORE = {"Cache-Control": "no-store"}


def assets() -> dict[str, tuple[bytes, str]]:
    """name → (bytes, content type) of the page's own files: regular files only, no symlinks."""
    out = {}
    for p in sorted(STATIC.iterdir()):
        if p.is_symlink() or not p.is_file() or p.suffix not in TYPES:
            continue
        out[p.name] = (p.read_bytes(), TYPES[p.suffix])
    return out


def create_app(session: Session, loopback: bool = True) -> Starlette:
    files = assets()
    streams: set[asyncio.Queue] = set()

    async def page(request: Request) -> Response:
        body, kind = files["index.html"]
        return Response(body, media_type=kind, headers=NO_STORE)

    async def asset(request: Request) -> Response:
        name = request.path_params["name"]
        if name == "index.html" or name not in files:
            raise HTTPException(404)
        body, kind = files[name]
        return Response(body, media_type=kind)

    async def get_scene(request: Request) -> Response:
        return JSONResponse(session.answer(), headers=NO_STORE)

    async def get_glb(request: Request) -> Response:
        good = session.last_good
        data = None if good is None else await run_in_threadpool(good.glb)
        if data is None:
            raise HTTPException(404, "no version of this scene has compiled yet")
        return Response(data, media_type="model/gltf-binary", headers=NO_STORE | {"X-Avdt-Version": str(good.version)})

    async def put_scene(request: Request) -> Response:
        body = await _json_body(request)
        text, version = body.get("text"), body.get("version")
        if not isinstance(text, str) or not _is_int(version):
            return _problem(400, 'expected {"text": string, "version": integer}')
        try:
            done = await run_in_threadpool(session.put, text.replace("\r\n", "\n"), version)
        except Stale:
            return _stale()
        except OSError as exc:
            return _problem(500, f"cannot write {session.path.name}: {exc.strerror or exc}")
        return JSONResponse(session.answer(done), headers=NO_STORE)

    async def post_pin(request: Request) -> Response:
        body = await _json_body(request)
        version, obj_id, at = body.get("version"), body.get("id"), body.get("at")
        instance, yaw = body.get("instance"), body.get("yaw")
        if not _is_int(version):
            return _problem(400, 'expected an integer "version"')
        if version != session.version:
            return _stale()  # stale whatever else the request says
        if (
            not isinstance(obj_id, str)
            or not _numbers(at, 3)
            or (yaw is not None and not _numbers([yaw], 1))
            or (instance is not None and not _is_int(instance))
        ):
            return _problem(
                400,
                'expected {"id": string, "instance"?: integer, "at": [x, y, z], '
                '"yaw"?: degrees, "version": integer} with finite numbers',
            )
        try:
            done = await run_in_threadpool(
                session.edit, version, lambda text: pin(text, session.registry, obj_id, instance, at, yaw)
            )
        except Stale:
            return _stale()
        except PinError as exc:
            return _problem(exc.status, str(exc))
        except OSError as exc:
            return _problem(500, f"cannot write {session.path.name}: {exc.strerror or exc}")
        return JSONResponse(session.answer(done), headers=NO_STORE)

    async def events(request: Request) -> Response:
        queue: asyncio.Queue = asyncio.Queue()
        streams.add(queue)

        async def stream():
            try:
                yield ": connected\n\n"
                while True:
                    try:
                        version = await asyncio.wait_for(queue.get(), KEEPALIVE_SECONDS)
                    except TimeoutError:
                        yield ": keep-alive\n\n"
                        continue
                    yield f"data: {json.dumps({'version': version})}\n\n"
            finally:
                streams.discard(queue)

        return StreamingResponse(
            stream(), media_type="text/event-stream", headers=NO_STORE | {"X-Accel-Buffering": "no"}
        )

    async def not_found(request: Request, exc: Exception) -> Response:
        return _problem(404, "not found")

    async def http_error(request: Request, exc: HTTPException) -> Response:
        if exc.status_code == 405:  # a known path with another method: nothing is there either
            return _problem(404, "not found")
        return _problem(exc.status_code, exc.detail)

    routes = [
        Route("/", page, methods=["GET"]),
        Route("/assets/{name}", asset, methods=["GET"]),
        Route("/api/scene", get_scene, methods=["GET"]),
        Route("/api/scene", put_scene, methods=["PUT"]),
        Route("/api/scene.glb", get_glb, methods=["GET"]),
        Route("/api/pin", post_pin, methods=["POST"]),
        Route("/api/events", events, methods=["GET"]),
    ]

    async def watch():
        while True:
            await asyncio.sleep(POLL_SECONDS)
            try:
                await run_in_threadpool(session.poll)
            except Exception as exc:  # noqa: BLE001 - the watcher must outlive one bad read
                print(f"avdtc serve: warning: watching {session.path}: {exc}", flush=True)

    from contextlib import asynccontextmanager

    @asynccontextmanager
    async def lifespan(app):
        loop = asyncio.get_running_loop()

        def tell(version: int) -> None:  # called from the compile threads
            for q in list(streams):
                loop.call_soon_threadsafe(q.put_nowait, version)

        session.listeners.append(tell)
        task = asyncio.create_task(watch())
        try:
            yield
        finally:
            task.cancel()
            session.listeners.remove(tell)

    app = Starlette(routes=routes, lifespan=lifespan, exception_handlers={404: not_found, HTTPException: http_error})
    if loopback:
        return _LoopbackOnly(app)
    return app


class _LoopbackOnly:
    """ASGI guard: a request whose Host is not a loopback name gets 404 (DNS rebinding)."""

    def __init__(self, app) -> None:
        self.app = app

    async def __call__(self, scope, receive, send):
        if scope["type"] == "http":
            host = dict(scope.get("headers") or ()).get(b"host", b"").decode("latin-1")
            name = host.rsplit(":", 1)[0] if not host.endswith("]") else host
            if name.lower() not in LOOPBACK_NAMES:
                await _problem(404, "not found")(scope, receive, send)
                return
        await self.app(scope, receive, send)


async def _json_body(request: Request) -> dict:
    data = b""
    async for chunk in request.stream():
        data += chunk
        if len(data) > MAX_BODY:
            raise HTTPException(413, "request body too large")
    try:
        body = json.loads(data or b"null")
    except (ValueError, UnicodeDecodeError):
        raise HTTPException(400, "the request body is not JSON") from None
    if not isinstance(body, dict):
        raise HTTPException(400, "the request body must be a JSON object")
    return body


def _is_int(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _numbers(v, n: int) -> bool:
    return (
        isinstance(v, list)
        and len(v) == n
        and all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in v)
    )


def _problem(status: int, message: str) -> JSONResponse:
    return JSONResponse({"error": message}, status_code=status, headers=NO_STORE)


def _stale() -> JSONResponse:
    return _problem(409, "the scene changed since that version; reload it and try again")
