"""`avdtc serve`: every row of the API table of docs/serve.md through a plain HTTP client, on a copy of
examples/living_room.scene — 409s, pins with comments kept, a disk edit announced on
/api/events, traversal refused, loopback only, and the warm round trip of a one-line edit."""

import json
import os
import socket
import struct
import threading
import time

import pytest

from serve_helpers import LIVING, wait_for


def current(server):
    return server.request("GET", "/api/scene").json


def glb_nodes(data: bytes) -> list[dict]:
    magic, _, _ = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF"
    length, kind = struct.unpack_from("<I4s", data, 12)
    assert kind == b"JSON"
    return json.loads(data[20 : 20 + length])["nodes"]


def test_first_line_names_the_url(server):
    assert server.first_line == f"serving http://127.0.0.1:{server.port}/\n"


def test_get_scene_has_the_text_and_every_object_with_its_line(server):
    doc = current(server)
    assert doc["text"] == server.path.read_text()
    assert isinstance(doc["version"], int) and doc["diagnostics"] == []
    lines = doc["text"].splitlines()
    apples = [o for o in doc["objects"] if o["id"] == "apple"]
    assert [a["instance"] for a in apples] == [1, 2]
    for obj in doc["objects"]:
        assert set(obj) >= {"id", "instance", "kind", "position", "yaw", "line"}
        assert len(obj["position"]) == 3 and all(isinstance(v, float) for v in obj["position"])
        assert lines[obj["line"] - 1].split()[0].split(":")[0] == obj["id"]
    assert next(o for o in doc["objects"] if o["id"] == "tv")["position"][2] > 0.3  # on the shelving


def test_glb_is_the_settled_stage_named_by_object_ids(server):
    resp = server.request("GET", "/api/scene.glb")
    assert resp.status == 200 and resp.getheader("Content-Type") == "model/gltf-binary"
    extras = [n.get("extras", {}) for n in glb_nodes(resp.raw)]
    named = {f"{e['avdt:object']}#{e['avdt:instance']}" for e in extras if "avdt:object" in e}
    ids = {o["key"] for o in current(server)["objects"]}
    assert ids == named, ids ^ named


def test_put_writes_recompiles_and_answers_the_new_version(server):
    doc = current(server)
    text = doc["text"] + "lamp  color red  on table  # added over HTTP\n"
    resp = server.request("PUT", "/api/scene", {"text": text, "version": doc["version"]})
    assert resp.status == 200, resp.raw
    new = resp.json
    assert new["version"] == doc["version"] + 1 and new["text"] == text
    assert server.path.read_text() == text
    assert any(o["id"] == "lamp" for o in new["objects"])


def test_put_with_a_stale_version_is_409_and_writes_nothing(server):
    doc = current(server)
    before = server.path.read_bytes()
    resp = server.request("PUT", "/api/scene", {"text": "carpet\n", "version": doc["version"] - 1})
    assert resp.status == 409
    assert server.path.read_bytes() == before and current(server)["version"] == doc["version"]


def test_a_broken_text_is_saved_with_diagnostics_and_the_last_good_stage_kept(server):
    doc = current(server)
    glb_before = server.request("GET", "/api/scene.glb")
    broken = doc["text"] + "chair  left_of sofaa\n"
    new = server.request("PUT", "/api/scene", {"text": broken, "version": doc["version"]}).json
    assert server.path.read_text() == broken
    (err,) = [d for d in new["diagnostics"] if d["severity"] == "error"]
    assert err["line"] == len(broken.splitlines()) and "sofa" in err["message"]
    assert new["objects"] == doc["objects"]  # the view keeps the last good stage
    glb_after = server.request("GET", "/api/scene.glb")
    assert glb_after.raw == glb_before.raw and glb_after.getheader("X-Avdt-Version") == str(doc["version"])
    fixed = server.request("PUT", "/api/scene", {"text": doc["text"], "version": new["version"]}).json
    assert fixed["diagnostics"] == [] and fixed["version"] == new["version"] + 1


def test_pin_writes_at_and_yaw_into_the_line_keeping_every_comment(server):
    doc = current(server)
    before = doc["text"].splitlines()
    resp = server.request(
        "POST", "/api/pin", {"id": "sofa", "at": [-2.5, 0.25, 0.0], "yaw": 90.0, "version": doc["version"]}
    )
    assert resp.status == 200, resp.raw
    after = server.path.read_text().splitlines()
    assert resp.json["text"].splitlines() == after and resp.json["version"] == doc["version"] + 1
    changed = [(a, b) for a, b in zip(before, after) if a != b]
    assert len(after) == len(before) and len(changed) == 1
    line = changed[0][1]
    assert "at -2.5m 0.25m 0" in line and "yaw 90deg" in line and "left_of carpet" in line
    assert line.endswith("# On the left side of the carpet is a sofa.")
    assert [l for l in after if l.startswith("#")] == [l for l in before if l.startswith("#")]
    sofa = next(o for o in resp.json["objects"] if o["id"] == "sofa")
    assert sofa["position"][:2] == [-2.5, 0.25] and abs(sofa["yaw"] - 90.0) < 0.01


def test_pin_one_instance_of_a_counted_object_splits_it_off(server):
    doc = current(server)
    bowl = next(o for o in doc["objects"] if o["id"] == "bowl")
    at = [bowl["position"][0], bowl["position"][1], bowl["position"][2] + 0.05]
    resp = server.request(
        "POST", "/api/pin", {"id": "apple", "instance": 2, "at": at, "yaw": 0, "version": doc["version"]}
    )
    assert resp.status == 200, resp.raw
    lines = resp.json["text"].splitlines()
    i = next(i for i, l in enumerate(lines) if l.startswith("apple "))
    assert lines[i].split()[:3] == ["apple", "in", "bowl"]  # the count went from 2 to 1
    new = lines[i + 1].split()
    assert new[0] == "apple_2" and "in" in new and "bowl" in new and "at" in new
    assert {o["id"] for o in resp.json["objects"]} >= {"apple", "apple_2"}


def test_pin_stale_is_409_whatever_else_and_unknown_id_is_404(server):
    doc = current(server)
    before = server.path.read_bytes()
    stale = server.request("POST", "/api/pin", {"id": "nothere", "at": [0, 0, 0], "version": doc["version"] - 1})
    assert stale.status == 409
    unknown = server.request("POST", "/api/pin", {"id": "nothere", "at": [0, 0, 0], "version": doc["version"]})
    assert unknown.status == 404
    bad = server.request("POST", "/api/pin", {"id": "sofa", "at": [0, "x", 0], "version": doc["version"]})
    assert bad.status == 400
    assert server.path.read_bytes() == before and current(server)["version"] == doc["version"]


class Events:
    """Reads /api/events in a thread; `versions` collects every announced version."""

    def __init__(self, server):
        self.sock = socket.create_connection(("127.0.0.1", server.port), timeout=30)
        self.sock.sendall(b"GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\nAccept: text/event-stream\r\n\r\n")
        self.versions: list[int] = []
        self.connected = threading.Event()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        buf = b""
        try:
            while chunk := self.sock.recv(4096):
                buf += chunk
                if b": connected" in buf:
                    self.connected.set()
                for line in buf.split(b"\n"):
                    if line.startswith(b"data: "):
                        v = json.loads(line[6:])["version"]
                        if v not in self.versions:
                            self.versions.append(v)
        except OSError:
            pass

    def close(self):
        self.sock.close()


def test_an_edit_on_disk_is_picked_up_and_announced(server):
    events = Events(server)
    try:
        assert events.connected.wait(10)
        doc = current(server)
        text = doc["text"] + "plant  right_of sofa  # written by another editor\n"
        time.sleep(0.05)
        server.path.write_text(text)
        got = wait_for(lambda: current(server)["version"] > doc["version"] and current(server))
        assert got["text"] == text and any(o["id"] == "plant" for o in got["objects"])
        assert wait_for(lambda: got["version"] in events.versions)
        # a PUT made against the version before the disk edit is stale
        assert server.request("PUT", "/api/scene", {"text": "x\n", "version": doc["version"]}).status == 409
        put = server.request("PUT", "/api/scene", {"text": doc["text"], "version": got["version"]}).json
        assert wait_for(lambda: put["version"] in events.versions)
    finally:
        events.close()


def test_anything_else_is_404_and_no_path_leaves_the_package(server):
    for path in ("/nothing", "/api", "/api/scene.usda", "/living_room.scene", "/assets/", "/assets/nothere.js"):
        assert server.request("GET", path).status == 404, path
    assert server.request("DELETE", "/api/scene").status == 404
    assert server.request("GET", "/api/pin").status == 404
    for raw in (
        b"/assets/../../../../etc/passwd",
        b"/assets/%2e%2e/%2e%2e/session.py",
        b"/assets/..%2fapp.py",
        b"/assets/%2E%2E%2F%2E%2E%2Fcli.py",
        b"/%2e%2e/%2e%2e/etc/passwd",
        b"/assets/....//app.py",
    ):
        resp = server.raw(b"GET " + raw + b" HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")
        status = resp.split(b"\r\n", 1)[0]
        assert b" 404 " in status + b" ", (raw, status)
        assert b"import" not in resp and b"root:" not in resp
    assert server.request("GET", "/assets/app.js").status == 200


def test_only_loopback_listens_and_answers(server):
    assert server.request("GET", "/api/scene", headers={"Host": "attacker.example:80"}).status == 404
    assert server.request("GET", "/api/scene", headers={"Host": f"localhost:{server.port}"}).status == 200
    # the listening socket itself, from the kernel's table (no packet is sent anywhere)
    listening = []
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            rows = open(table).read().splitlines()[1:]
        except OSError:
            continue
        for row in rows:
            local, state = row.split()[1], row.split()[3]
            addr, port = local.rsplit(":", 1)
            if state == "0A" and int(port, 16) == server.port:  # 0A: LISTEN
                listening.append(addr)
    if not listening:
        pytest.skip("no /proc/net/tcp to read the listening address from")
    assert listening == ["0100007F"], listening  # 127.0.0.1, little-endian hex; not 0.0.0.0 or another address


def test_a_warm_one_line_edit_round_trips_within_250ms(server):
    doc = current(server)
    text, version = doc["text"], doc["version"]
    best = best_cpu = float("inf")
    for i in range(5):  # the best of five: the machine is shared, the target is the compiler's
        new = text.replace(
            "statue         left_of tv", f"statue         left_of tv  color {'red' if i % 2 else 'blue'}"
        )
        c0, t0 = server_cpu(server), time.perf_counter()
        resp = server.request("PUT", "/api/scene", {"text": new, "version": version})
        best = min(best, time.perf_counter() - t0)
        best_cpu = min(best_cpu, server_cpu(server) - c0)
        assert resp.status == 200 and not [d for d in resp.json["diagnostics"] if d["severity"] == "error"]
        assert resp.json["text"] == new and server.path.read_text() == new
        version = resp.json["version"]
    # The budget is the server's own CPU time for the request: on a shared machine the wall clock
    # measures the other jobs too (tests never assert on wall-clock time); the wall time is reported.
    assert best_cpu < 0.25, f"best warm PUT: {best_cpu * 1000:.0f} ms of server CPU ({best * 1000:.0f} ms wall)"


def server_cpu(server) -> float:
    """User + system seconds the server process has used so far."""
    fields = open(f"/proc/{server.proc.pid}/stat").read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def test_the_original_example_is_untouched(server):
    assert server.path != LIVING and "lamp" not in LIVING.read_text()
