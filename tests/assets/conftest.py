"""Asset tests: helpers next to the tests; every test gets its own cache directory, and a fast
stand-in for V-HACD unless it asks for the real one (decomposing takes seconds)."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))


class FakeDecomposer:
    """Splits the mesh's box into two convex halves along x; counts its calls."""

    def __init__(self) -> None:
        self.calls = 0

    def __call__(self, mesh):
        import trimesh

        self.calls += 1
        (x0, y0, z0), (x1, y1, z1) = mesh.bounds
        xm = (x0 + x1) / 2
        return [
            trimesh.creation.box(bounds=[(x0, y0, z0), (xm, y1, z1)]),
            trimesh.creation.box(bounds=[(xm, y0, z0), (x1, y1, z1)]),
        ]


@pytest.fixture(autouse=True)
def cache_home(tmp_path, monkeypatch):
    home = tmp_path / "cache"
    monkeypatch.setenv("XDG_CACHE_HOME", str(home))
    return home


@pytest.fixture
def decomposer(monkeypatch):
    from avdt_compiler.catalog import decompose

    fake = FakeDecomposer()
    monkeypatch.setattr(decompose, "_run_vhacd", fake)
    return fake
