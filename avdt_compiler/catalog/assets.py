"""Stage catalog: the user's asset folders — manifests read in order, later folders first.

`load_asset_folders` reads each folder's `assets.toml` (light: no mesh is read yet) into an
`AssetIndex`: the checked entries by noun, and a name layer (nouns and synonyms) that the
catalog lays over its built-in names. A model file is read, normalised and decomposed the first
time a scene uses it (`AssetIndex.geometry`).
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

from ..diagnostics import Sink
from .asset_manifest import AssetEntry, read_manifest
from .index import Entry


@dataclass
class AssetIndex:
    """User models by noun; `layer` maps every asset name (noun or synonym) to its noun."""

    entries: dict[str, AssetEntry] = field(default_factory=dict)
    layer: dict[str, Entry] = field(default_factory=dict)
    folders: tuple[str, ...] = ()
    _geometry: dict[str, object] = field(default_factory=dict, repr=False)

    by_file: dict[str, str] = field(default_factory=dict)  # `file` as a manifest writes it → noun

    def add(self, entry: AssetEntry) -> None:
        """Add (or replace: a later folder overrides) the model for entry's noun."""
        self.entries[entry.noun] = entry
        for name in (*entry.synonyms, entry.noun):
            self.layer[name] = Entry(entry.noun, "asset", True)
        relative = os.path.relpath(entry.file, os.path.dirname(entry.manifest) or ".")
        self.by_file[relative.replace(os.sep, "/")] = entry.noun

    def file_entry(self, path: str, base_dir: str | None) -> Entry | None:
        """The asset a `model "path"` attribute names: a file some manifest lists (as it writes
        it), else a model file next to the scene, read with its format's conventions (metres)."""
        from .asset_manifest import MESH_SUFFIXES, USD_SUFFIXES
        from .index import normalize

        if path.replace("\\", "/") in self.by_file:
            return Entry(self.by_file[path.replace("\\", "/")], "asset", True)
        full = os.path.normpath(path if os.path.isabs(path) or base_dir is None else os.path.join(base_dir, path))
        if not full.lower().endswith(MESH_SUFFIXES + USD_SUFFIXES) or not os.path.isfile(full):
            return None
        key = f"file:{full}"
        if key not in self.entries:
            stem = normalize(os.path.splitext(os.path.basename(full))[0])
            self.entries[key] = AssetEntry(noun=stem or "model", file=full, manifest="")
        return Entry(key, "asset", True)

    def entry(self, noun: str) -> AssetEntry | None:
        return self.entries.get(noun)

    def names(self) -> list[str]:
        return sorted(self.layer)

    def dependencies(self) -> list[str]:
        """The files this index's compiles depend on: every folder's manifest and the model files
        read so far (an unused model cannot change an output), as absolute paths."""
        from .asset_manifest import MANIFEST

        manifests = [os.path.join(folder, MANIFEST) for folder in self.folders]
        models = [self.entries[noun].file for noun in self._geometry if noun in self.entries]
        return sorted({os.path.abspath(p) for p in (*manifests, *models) if os.path.isfile(p)})

    def geometry(self, noun: str):
        """The normalised model (an `asset_model.AssetGeometry`) of an asset noun, built once;
        raises `asset_mesh.AssetFileError` (every time) for a file that cannot be read."""
        if noun not in self._geometry:
            from .asset_mesh import AssetFileError
            from .asset_model import build

            try:
                self._geometry[noun] = build(self.entries[noun])
            except AssetFileError as exc:
                self._geometry[noun] = exc
        found = self._geometry[noun]
        if isinstance(found, Exception):
            raise found
        return found


def asset_folders(cli_assets, scene_assets, base_dir: str | None = None) -> list[str]:
    """The folders in override order: the scene's (relative to its directory), then the command
    line's (relative to the working directory), so `--assets` has the last word."""
    scene = [
        a if base_dir is None or os.path.isabs(a) else os.path.normpath(os.path.join(base_dir, a)) for a in scene_assets
    ]
    return [*scene, *cli_assets]


def load_asset_folders(folders: list[str], sink: Sink) -> AssetIndex:
    """Every folder's manifest, checked and layered in order; problems go to `sink`."""
    index = AssetIndex(folders=tuple(folders))
    for folder in folders:
        for entry in read_manifest(folder, sink) or ():
            index.add(entry)
    return index
