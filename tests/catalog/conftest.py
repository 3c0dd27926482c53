"""Catalog tests: every kind built once per session (building all of them is the slow part)."""

from __future__ import annotations

import pytest

from avdt_compiler.catalog import Catalog
from avdt_compiler.catalog.index import SPECS
from avdt_compiler.diagnostics import Sink
from avdt_compiler.ir import Attributes


@pytest.fixture(scope="session")
def catalog() -> Catalog:
    return Catalog()


@pytest.fixture(scope="session")
def built(catalog):
    """kind name → ObjectModel at the typical size, default attributes."""
    sink = Sink()
    models = {name: catalog.model_for(name, Attributes(), sink, None) for name in sorted(SPECS)}
    assert not sink.items
    return models
