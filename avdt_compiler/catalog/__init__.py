"""Stage catalog: what each noun becomes — dims, meshes, collision pieces, physical properties (docs/architecture.md §8).

Light on import: `lookup`/`names` (used by `avdtc check`) and the `listing` touch only the
kind tables; trimesh is imported when `Catalog.model_for` first builds a mesh.
"""

from __future__ import annotations

from .catalog import Catalog, load_catalog
from .index import lookup, names
from .kind_types import Kind, ObjectModel, Part

__all__ = ["Catalog", "Kind", "ObjectModel", "Part", "load_catalog", "lookup", "names"]
