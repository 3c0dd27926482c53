"""Batch stage, step 1: find the input files and where each one's outputs go under OUTDIR.

A folder argument contributes its `*.txt` and `*.scene` files, recursively, relative to the
folder; a glob pattern contributes the files it matches, relative to its longest literal prefix
(`in/**/*.txt` → relative to `in`); a plain file is relative to its own folder. Hidden files and
folders, and anything inside OUTDIR, are left out, so `avdtc batch . -o out` does not read back
its own `.scene` outputs on a re-run.
"""

from __future__ import annotations

import glob
import os
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from ..sources import UsageError, language_of

SUFFIXES = (".txt", ".scene")
_MAGIC = set("*?[")


@dataclass(frozen=True)
class Input:
    path: str  # as the user will see it in diagnostics and in the manifest
    rel: PurePosixPath  # its path under OUTDIR, still with the input's suffix

    @property
    def stem(self) -> str:
        """`a/b.txt` → `a/b`; each format appends its extension (`a/b.json`)."""
        return str(self.rel)[: -len(self.rel.suffix)] if self.rel.suffix else str(self.rel)

    @property
    def language(self) -> str:
        return language_of(self.path, None)


def discover(arguments: list[str], outdir: Path) -> list[Input]:
    """Every input file, in argument order and sorted within each argument, without duplicates."""
    out_real = outdir.resolve()
    seen: set[Path] = set()
    found: list[Input] = []
    for arg in arguments:
        for path, root in _expand(arg):
            real = path.resolve()
            if real in seen or real == out_real or out_real in real.parents:
                continue
            seen.add(real)
            found.append(Input(str(path), PurePosixPath(path.relative_to(root).as_posix())))
    return found


def _expand(arg: str) -> list[tuple[Path, Path]]:
    if any(ch in _MAGIC for ch in arg):
        root = glob_root(arg)
        matches = sorted(Path(m) for m in glob.glob(arg, recursive=True))
        files = [(m, root) for m in matches if m.is_file() and not _hidden(m.relative_to(root))]
        if not files:
            raise UsageError(f"{arg}: the pattern matches no files")
        return files
    path = Path(arg)
    if path.is_dir():
        return [(p, path) for p in _walk(path)]
    if path.is_file():
        return [(path, path.parent)]
    raise UsageError(f"{arg}: no such file or folder")


def glob_root(pattern: str) -> Path:
    """The folder part of a pattern before its first wildcard: outputs mirror paths below it."""
    literal: list[str] = []
    for part in Path(pattern).parts[:-1]:
        if any(ch in _MAGIC for ch in part):
            break
        literal.append(part)
    return Path(*literal) if literal else Path(".")


def _walk(folder: Path) -> list[Path]:
    # os.walk does not follow symbolic links to folders, so a link loop cannot hang discovery
    files = []
    for dirpath, dirnames, filenames in os.walk(folder):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))
        files += [Path(dirpath, f) for f in sorted(filenames) if f.endswith(SUFFIXES) and not f.startswith(".")]
    return sorted(files)  # by path components: a/b.txt before a_b.txt, the same on every OS


def _hidden(rel: Path) -> bool:
    return any(part.startswith(".") for part in rel.parts)
