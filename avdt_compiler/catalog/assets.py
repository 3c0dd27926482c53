"""Stage catalog: the seam for user asset folders (glTF/OBJ/STL/USD files plus a manifest; issue 6).

`load_asset_folders` is where folders given with `--assets DIR` or the scene's `assets` setting
become an `AssetIndex`; the catalog asks the index first, then its built-in table. Loading the
files is not implemented yet: non-empty folders get one warning and an empty index.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..diagnostics import Sink
from .model import ObjectModel


@dataclass(frozen=True)
class AssetIndex:
    """User models by noun; empty until asset loading lands."""

    models: dict[str, ObjectModel] = field(default_factory=dict)

    def find(self, noun: str) -> ObjectModel | None:
        return self.models.get(noun)

    def names(self) -> list[str]:
        return sorted(self.models)


def load_asset_folders(folders: list[str], sink: Sink) -> AssetIndex:
    """One warning for all given folders (they are not read yet), then an empty index."""
    if folders:
        listed = ", ".join(f"'{f}'" for f in folders)
        sink.warning(f"asset folders are not supported yet: ignoring {listed}; using the built-in catalog",
                     code="assets-unsupported")
    return AssetIndex()
