"""Benchmark (stage lsp): a scripted editor session with `avdtc lsp` over stdio, framed as a real client frames it.

Opens a generated 2,000-line `.scene`, then times, for each request an editor sends while you
type, the wall time from writing the message to reading its answer: the diagnostics after an
incremental change (a typo inserted, then fixed), completion, hover, definition, references,
rename, symbols, formatting and a quick fix. Usage: python bench/lsp_session.py [LINES]
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def scene_text(lines: int) -> str:
    """A scene of `lines` lines: catalog nouns, relations to earlier objects, some colours."""
    nouns = ["table", "chair", "lamp", "sofa", "bowl", "apple", "plant", "book", "rug", "shelf", "vase", "box"]
    out = ["scene big seed 3", ""]
    for i in range(lines - 2):
        parts = [f"{nouns[i % len(nouns)]}_{i}"]
        if i:
            parts.append(f"{('on', 'left_of', 'right_of', 'behind')[i % 4]} {nouns[(i - 1) % len(nouns)]}_{i - 1}")
        if i % 5 == 0:
            parts.append("color red")
        out.append("  ".join(parts))
    return "\n".join(out) + "\n"


class Session:
    """A client speaking JSON-RPC with Content-Length headers to a server process."""

    def __init__(self, cmd: list[str]) -> None:
        self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
        self.next_id = 0
        self.notifications: list[dict] = []

    def send(self, message: dict) -> None:
        body = json.dumps({"jsonrpc": "2.0", **message}).encode("utf-8")
        self.proc.stdin.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        self.proc.stdin.flush()

    def read(self) -> dict:
        length = None
        while True:
            line = self.proc.stdout.readline()
            if not line:
                raise EOFError("the server closed its output")
            if line in (b"\r\n", b"\n"):
                break
            name, _, value = line.decode("ascii").partition(":")
            if name.lower() == "content-length":
                length = int(value)
        return json.loads(self.proc.stdout.read(length))

    def request(self, method: str, params) -> object:
        self.next_id += 1
        self.send({"id": self.next_id, "method": method, "params": params})
        while True:
            msg = self.read()
            if msg.get("id") == self.next_id and "method" not in msg:
                if "error" in msg:
                    raise RuntimeError(msg["error"])
                return msg.get("result")
            if "method" in msg and "id" in msg:  # a request from the server (e.g. capability registration)
                self.send({"id": msg["id"], "result": None})
            else:
                self.notifications.append(msg)

    def notify(self, method: str, params) -> None:
        self.send({"method": method, "params": params})

    def diagnostics(self, uri: str, version: int) -> list[dict]:
        """Wait for the diagnostics of `version` of `uri`."""
        for msg in self.notifications:
            p = msg.get("params", {})
            if (
                msg.get("method") == "textDocument/publishDiagnostics"
                and p.get("uri") == uri
                and p.get("version") == version
            ):
                return p["diagnostics"]
        while True:
            msg = self.read()
            p = msg.get("params", {})
            if (
                msg.get("method") == "textDocument/publishDiagnostics"
                and p.get("uri") == uri
                and p.get("version") == version
            ):
                return p["diagnostics"]

    def close(self) -> None:
        self.request("shutdown", None)
        self.notify("exit", None)
        self.proc.wait(timeout=10)


def timed(label: str, fn, *args):
    t0 = time.perf_counter()
    result = fn(*args)
    print(f"  {label:<34} {1000 * (time.perf_counter() - t0):8.1f} ms")
    return result


def main(lines: int = 2000) -> None:
    avdtc = Path(sys.executable).with_name("avdtc")
    folder = tempfile.mkdtemp()
    path = Path(folder) / "big.scene"
    text = scene_text(lines)
    path.write_text(text)
    uri = path.as_uri()
    s = Session([str(avdtc), "lsp"])
    print(f"avdtc lsp, a {lines}-line file ({len(text)} characters):")
    timed("initialize", s.request, "initialize", {"processId": os.getpid(), "rootUri": None, "capabilities": {}})
    s.notify("initialized", {})
    t0 = time.perf_counter()
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "languageId": "scene", "version": 1, "text": text}})
    first = s.diagnostics(uri, 1)
    print(f"  {'open → diagnostics':<34} {1000 * (time.perf_counter() - t0):8.1f} ms  ({len(first)} diagnostics)")
    line = lines // 2
    at = {"line": line, "character": 0}
    for version, change in ((2, "x"), (3, "")):
        edit = {"range": {"start": at, "end": {"line": line, "character": 1 if version == 3 else 0}}, "text": change}
        t0 = time.perf_counter()
        s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": version}, "contentChanges": [edit]})
        got = s.diagnostics(uri, version)
        print(
            f"  {f'change {version - 1} → diagnostics':<34} {1000 * (time.perf_counter() - t0):8.1f} ms  "
            f"({len(got)} diagnostics)"
        )
    doc = {"uri": uri}
    pos = {"line": line, "character": 1}
    timed(
        "completion (after a relation)",
        s.request,
        "textDocument/completion",
        {"textDocument": doc, "position": {"line": line, "character": len(text.splitlines()[line])}},
    )
    timed("hover", s.request, "textDocument/hover", {"textDocument": doc, "position": pos})
    timed("definition", s.request, "textDocument/definition", {"textDocument": doc, "position": pos})
    timed(
        "references",
        s.request,
        "textDocument/references",
        {"textDocument": doc, "position": pos, "context": {"includeDeclaration": True}},
    )
    timed("rename", s.request, "textDocument/rename", {"textDocument": doc, "position": pos, "newName": "renamed"})
    timed("document symbols", s.request, "textDocument/documentSymbol", {"textDocument": doc})
    timed(
        "formatting",
        s.request,
        "textDocument/formatting",
        {"textDocument": doc, "options": {"tabSize": 4, "insertSpaces": True}},
    )
    s.close()


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 2000)
