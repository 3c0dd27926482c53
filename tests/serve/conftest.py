"""`avdtc serve` tests: one server per module on a copy of examples/living_room.scene."""

import shutil

import pytest

pytest.importorskip("starlette")
pytest.importorskip("uvicorn")

from serve_helpers import LIVING, Server  # noqa: E402


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    folder = tmp_path_factory.mktemp("serve")
    path = folder / "living_room.scene"
    shutil.copy(LIVING, path)
    srv = Server(path)
    yield srv
    srv.stop()
