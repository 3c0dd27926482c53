"""`avdtc serve` without HTTP: the Session (versions, stale writes, a crash as a diagnostic), the
asset list (no symlinks), the pin printer, and the command line (a .txt served as its .scene)."""

import os
import shutil
import subprocess

import pytest

from avdt_compiler.relations import load_registry
from avdt_compiler.serve import app as serve_app
from avdt_compiler.serve.pins import PinError, pin
from avdt_compiler.serve.session import Session, Stale

from serve_helpers import AVDTC, LIVING, Server


@pytest.fixture
def session(tmp_path):
    path = tmp_path / "room.scene"
    path.write_text("scene seed 2\n\ntable  # the table\nbowl  on table  # a bowl\n")
    s = Session(path)
    s.load()
    return s


def test_versions_count_up_and_a_stale_put_writes_nothing(session):
    assert session.version == 1 and [o["id"] for o in session.current.objects] == ["table", "bowl"]
    session.put(session.text + "cup  on table\n", 1)
    assert session.version == 2 and "cup" in session.path.read_text()
    with pytest.raises(Stale):
        session.put("table\n", 1)
    assert "cup" in session.path.read_text()


def test_an_edit_on_disk_is_a_new_version_and_makes_older_requests_stale(session):
    os.utime(session.path, ns=(1, 1))  # an mtime surely different from the last write's
    assert not session.poll()  # touched, not changed: no new version
    session.path.write_text(session.text + "lamp\n")
    assert session.poll() and session.version == 2 and session.text.endswith("lamp\n")
    with pytest.raises(Stale):
        session.put("x\n", 1)


def test_a_crash_inside_a_compile_is_a_diagnostic_and_the_session_goes_on(session, monkeypatch):
    import avdt_compiler.pipeline as pipeline

    def boom(*a, **k):
        raise RuntimeError("a bug in a stage")

    monkeypatch.setattr(pipeline, "to_layout", boom)
    got = session.put(session.text + "cup  on table\n", 1)
    (diag,) = got.diagnostics
    assert diag["severity"] == "error" and diag["code"] == "internal" and "a bug in a stage" in diag["message"]
    assert not got.ok and got.glb() is None and session.last_good.version == 1
    monkeypatch.undo()
    assert session.put(session.text, 2).glb()[:4] == b"glTF"


def test_the_page_assets_are_a_fixed_list_without_symlinks(tmp_path, monkeypatch):
    (tmp_path / "index.html").write_text("<p>page</p>")
    (tmp_path / "app.js").write_text("1")
    (tmp_path / "secret.py").write_text("x")
    os.symlink("/etc/hostname", tmp_path / "linked.js")
    monkeypatch.setattr(serve_app, "STATIC", tmp_path)
    assert sorted(serve_app.assets()) == ["app.js", "index.html"]


def test_pin_keeps_comments_and_other_lines_byte_for_byte():
    text = "# head\nscene seed 1\n\ntable     # the table\nbowl      on table   # hand-aligned\napple x3  in bowl\n"
    reg = load_registry()
    new = pin(text, reg, "table", None, (1.23449, -0.5, 0), -190.0)
    assert new.splitlines()[3] == "table     at 1.234m -0.5m 0  yaw 170deg  # the table"  # the block's alignment
    assert new.splitlines()[:3] == text.splitlines()[:3] and new.splitlines()[4:] == text.splitlines()[4:]
    split = pin(text, reg, "apple", 3, (0, 0, 1), None)
    assert split.splitlines()[-2:] == ["apple x2  in bowl", "apple_2   at 0 0 1m  in bowl"]
    with pytest.raises(PinError) as err:
        pin(text, reg, "apple", 4, (0, 0, 0), None)
    assert err.value.status == 404
    with pytest.raises(PinError) as err:
        pin(text + "broken line with ( junk\n", reg, "table", None, (0, 0, 0), None)
    assert err.value.status == 422


def test_a_text_is_served_as_its_generated_scene_and_an_edited_one_is_kept(tmp_path):
    txt = tmp_path / "room.txt"
    txt.write_text("A bowl stands on a table.\n")
    srv = Server(txt)
    try:
        scene = tmp_path / "room.scene"
        doc = srv.request("GET", "/api/scene").json
        assert (
            scene.exists()
            and doc["text"] == scene.read_text()
            and {"bowl", "table"} <= {o["id"] for o in doc["objects"]}
        )
        srv.request("PUT", "/api/scene", {"text": doc["text"] + "cup  on table\n", "version": doc["version"]})
    finally:
        srv.stop()
    edited = scene.read_text()
    srv = Server(txt)  # the hand edit is served as it is, never regenerated over
    try:
        assert srv.request("GET", "/api/scene").json["text"] == edited
    finally:
        srv.stop()
    assert "not regenerated" in srv.proc.stderr.read().decode()


def test_another_host_is_a_warning_and_a_missing_file_a_usage_error(tmp_path):
    proc = subprocess.run(
        [str(AVDTC), "serve", str(tmp_path / "nothere.scene"), "--no-open"], capture_output=True, timeout=60
    )
    assert proc.returncode == 2 and b"no such file" in proc.stderr
    path = tmp_path / "room.scene"
    shutil.copy(LIVING, path)
    proc = subprocess.Popen(
        [str(AVDTC), "serve", str(path), "--host", "0.0.0.0", "--port", "0", "--no-open"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    try:
        first = proc.stdout.readline().decode()
        assert first.startswith("serving http://0.0.0.0:")
        assert b"warning: listening on 0.0.0.0" in proc.stderr.readline()
    finally:
        proc.kill()
        proc.wait()
