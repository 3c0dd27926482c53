"""Stage export: which instances share one model — the content key every writer instances by.

Instances of one object share their ObjectModel, but two objects can resolve to the same model too
(a sofa and a couch, two loudspeakers): the writers group instances by what they would write — the
kind, the material and the content of every visual part and collision piece, or the user's asset
file for a model that is referenced rather than inlined — so each distinct model is written once.
"""

from __future__ import annotations

import hashlib
from typing import TYPE_CHECKING

import numpy as np

from .names import safe_name

if TYPE_CHECKING:
    from ..catalog.kind_types import ObjectModel


class ModelKeys:
    """Content keys of models and meshes, each hashed once per export (meshes are kept alive while
    the cache lives, so `id` stays unique)."""

    def __init__(self, reference_assets: bool = False) -> None:
        self.reference_assets = reference_assets
        self._mesh: dict[int, tuple[object, str]] = {}
        self._model: dict[int, tuple[object, str]] = {}

    def mesh(self, tm) -> str:
        """A content hash of a trimesh's vertices and faces."""
        hit = self._mesh.get(id(tm))
        if hit is None:
            h = hashlib.blake2b(digest_size=12)
            h.update(np.ascontiguousarray(tm.vertices, dtype=np.float64).tobytes())
            h.update(np.ascontiguousarray(tm.faces, dtype=np.int64).tobytes())
            hit = self._mesh[id(tm)] = (tm, h.hexdigest())
        return hit[1]

    def model(self, model: ObjectModel) -> str:
        """The content key of everything a writer puts into a model's prototype."""
        hit = self._model.get(id(model))
        if hit is None:
            h = hashlib.blake2b(digest_size=16)
            h.update(repr((model.kind.name, (model.material or "").strip().lower())).encode())
            if self.reference_assets and model.asset_prim:
                h.update(repr(("asset", model.asset_file, model.asset_prim, model.asset_transform)).encode())
            else:
                for part in model.parts:
                    h.update(repr(("part", part.name, tuple(round(float(c), 6) for c in part.color))).encode())
                    h.update(self.mesh(part.mesh).encode())
            for piece in model.collision:
                h.update(b"collision" + self.mesh(piece).encode())
            hit = self._model[id(model)] = (model, h.hexdigest())
        return hit[1]


class Prototypes:
    """Distinct models in first-use order, each with a unique name made from its kind ("tree",
    then "tree_2" for a second, different tree)."""

    def __init__(self, keys: ModelKeys) -> None:
        self.keys = keys
        self.names: dict[str, str] = {}  # content key → prototype name
        self._taken: set[str] = set()

    def name_of(self, model: ObjectModel) -> tuple[str, bool]:
        """(prototype name, whether it is new) for `model`."""
        key = self.keys.model(model)
        if key in self.names:
            return self.names[key], False
        base = safe_name(model.kind.name)
        name, n = base, 2
        while name in self._taken:
            name, n = f"{base}_{n}", n + 1
        self._taken.add(name)
        self.names[key] = name
        return name, True
