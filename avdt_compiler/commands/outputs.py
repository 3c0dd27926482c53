"""Command line: where each output goes — the format follows `-o` (docs/architecture.md §11) — and writing it.

Without `--emit`, the extension of `-o` picks the format; with one `--emit` format, `-o` names the
file and an extension that means another format is a usage error; with several, `-o` is the path
without extension (a known extension on it is dropped). `-o DIR/` or an existing folder receives
`DIR/<input stem>.<ext>`. Without `-o`, dsl and json go to standard output and the other formats
next to the input (`./scene.<ext>` for standard input).
"""

from __future__ import annotations

import sys
from pathlib import Path

from ..sources import UsageError, atomic_write, mark_generated

# The extensions that name a format, longest first so that `.layout.json` wins over `.json`.
SUFFIXES = {
    ".layout.json": "layout",
    ".usda": "usda",
    ".usdc": "usdc",
    ".usd": "usdc",
    ".usdz": "usdz",
    ".glb": "glb",
    ".xml": "mjcf",
    ".png": "png",
    ".scene": "dsl",
    ".json": "json",
}
TO_STDOUT = ("dsl", "json")


def format_of(path: str) -> str | None:
    """The format an output file name asks for, or None."""
    low = path.lower()
    return next((fmt for suffix, fmt in SUFFIXES.items() if low.endswith(suffix)), None)


def _known(path: str) -> str:
    """`path` without its format extension, if it has one."""
    low = path.lower()
    suffix = next((s for s in SUFFIXES if low.endswith(s)), "")
    return path[: len(path) - len(suffix)] if suffix and len(path) > len(suffix) else path


def _listing() -> str:
    return ", ".join(f"{s} ({f})" if s[1:] != f else s for s, f in SUFFIXES.items())


def choose_formats(emit: str | None, output: str | None) -> list[str]:
    """The formats to make: `--emit` when given (checked against `-o`), else the one `-o` names, else usda."""
    from ..pipeline import ALL_FORMATS
    from .common import parse_formats

    named = format_of(output) if output not in (None, "-") and not _is_folder(output) else None
    if emit is None:
        if output in (None, "-") or _is_folder(output):
            return ["usda"]
        if named is None:
            raise UsageError(
                f"-o {output}: the extension does not name a format; use one of {_listing()}, "
                "or say the format with --emit"
            )
        if named not in ALL_FORMATS:
            raise UsageError(f"-o {output}: the {named} format is not available in this avdtc")
        return [named]
    formats = parse_formats(emit)
    if len(formats) == 1 and named is not None and named != formats[0]:
        raise UsageError(
            f"--emit {formats[0]} -o {output}: the extension of -o means {named}; "
            f"drop --emit or give -o the {formats[0]} extension"
        )
    return formats


def _is_folder(output: str) -> bool:
    return output.endswith(("/", "\\")) or Path(output).is_dir()


def output_paths(formats: list[str], output: str | None, input_path: str) -> dict[str, Path | None]:
    """Where each format goes; None means standard output."""
    from ..pipeline import EXTENSIONS

    stem = "scene" if input_path == "-" else Path(input_path).with_suffix("").name
    if output is not None and output != "-" and _is_folder(output):
        return {f: Path(output, stem + EXTENSIONS[f]) for f in formats}
    if output is not None and len(formats) == 1:
        return {formats[0]: None if output == "-" else Path(output)}
    if output is not None:
        if output == "-":
            raise UsageError("-o -: standard output takes one format; name a path for several")
        return {f: Path(_known(output) + EXTENSIONS[f]) for f in formats}
    beside = Path("scene") if input_path == "-" else Path(input_path).with_suffix("")
    return {f: None if f in TO_STDOUT else Path(str(beside) + EXTENSIONS[f]) for f in formats}


def write_outputs(outputs: dict[str, bytes], paths: dict[str, Path | None], *, quiet: bool, unnamed: bool) -> bool:
    """Write each output (a `.scene` file gets the generated-file marker) and say where it went on
    standard error unless `quiet` (`unnamed`: standard input without -o, written as ./scene.*);
    False after an unwritable output (already reported)."""
    for fmt, path in paths.items():  # in --emit order
        if fmt not in outputs:  # an output its engine could not make, already warned about
            continue
        data = outputs[fmt]
        if path is None:
            sys.stdout.buffer.write(data)
            sys.stdout.flush()
            continue
        if fmt == "dsl":
            data = mark_generated(data.decode("utf-8")).encode("utf-8")
        try:
            atomic_write(path, data)
        except OSError as exc:
            print(f"avdtc: error: cannot write {path}: {exc.strerror or exc}", file=sys.stderr)
            return False
        if not quiet:
            why = " (standard input has no name: -o chooses one)" if unnamed else ""
            print(f"avdtc: wrote {path}{why}", file=sys.stderr)
    return True
