"""`avdtc serve` test helpers: a real server in a subprocess, spoken to in plain HTTP."""

import http.client
import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
AVDTC = Path(sys.executable).with_name("avdtc")
LIVING = ROOT / "examples" / "living_room.scene"


class Server:
    """One `avdtc serve FILE --port 0 --no-open` process; `request` speaks plain HTTP/1.1 to it."""

    def __init__(self, path: Path, *extra: str) -> None:
        self.path = path
        env = dict(os.environ, MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))
        self.proc = subprocess.Popen(
            [str(AVDTC), "serve", str(path), "--port", "0", "--no-open", *extra],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            env=env,
        )
        line = self.proc.stdout.readline().decode()
        assert line.startswith("serving http://127.0.0.1:"), (line, self.proc.stderr.read().decode())
        self.first_line = line
        self.port = int(line.rsplit(":", 1)[1].strip().rstrip("/"))

    def request(self, method: str, path: str, body=None, headers=None, timeout: float = 60):
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=timeout)
        data = None if body is None else (body if isinstance(body, bytes) else json.dumps(body).encode())
        conn.request(method, path, body=data, headers=headers or {})
        resp = conn.getresponse()
        raw = resp.read()
        conn.close()
        resp.raw = raw
        ctype = resp.getheader("Content-Type") or ""
        resp.json = json.loads(raw) if ctype.startswith("application/json") else None
        return resp

    def raw(self, request_bytes: bytes) -> bytes:
        """A hand-written request (paths that http.client would not send as they are)."""
        with socket.create_connection(("127.0.0.1", self.port), timeout=30) as s:
            s.sendall(request_bytes)
            out = b""
            while chunk := s.recv(65536):
                out += chunk
        return out

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


def wait_for(predicate, timeout: float = 20.0, step: float = 0.05):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        got = predicate()
        if got:
            return got
        time.sleep(step)
    return predicate()
