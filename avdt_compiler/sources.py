"""Inputs and outputs below the commands: decoding bytes into a `Source`, atomic writes, the generated-file marker.

Every face of avdtc (the command line, `avdtc batch`, the viewer, the coming servers) reads and
writes through this module, so an input decodes the same way (BOM, invalid UTF-8, NUL bytes,
CRLF) and an output is written the same way (atomically; a hand-edited `.scene` is never lost)
whichever face received it. Nothing here imports a stage.
"""

from __future__ import annotations

import hashlib
import os
import stat
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

from .diagnostics import Sink, Source
from .ir import Span

GENERATED_MARK = "# avdtc-generated sha256:"
LANGUAGES = ("text", "scene", "json")


class UsageError(Exception):
    """The command was called wrongly (a missing file, a bad flag value): exit 2, docs/architecture.md §11."""


# ── reading inputs ────────────────────────────────────────────────────────────────────────────


def display_name(path: str) -> str:
    return "<stdin>" if path == "-" else path


def not_an_input(path: str) -> UsageError:
    """The usage error for an input path that is no regular file: missing, or a folder, a device or
    a pipe (which avdtc does not read: /dev/zero never ends; '-' reads standard input)."""
    p = Path(path)
    if not p.exists():
        return UsageError(f"{path}: no such file")
    if p.is_dir():
        return UsageError(f"{path}: is a directory")
    return UsageError(f"{path}: not a regular file (use - to read standard input)")


def read_bytes(path: str) -> bytes:
    """The bytes of a file, or of standard input for '-'; a file that cannot be read is a usage error."""
    try:
        return sys.stdin.buffer.read() if path == "-" else Path(path).read_bytes()
    except FileNotFoundError:
        raise UsageError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise UsageError(f"{path}: is a directory") from None
    except OSError as exc:
        raise UsageError(f"{path}: cannot read: {exc.strerror}") from None


_UTF16_BOMS = ((b"\xff\xfe", "utf-16-le"), (b"\xfe\xff", "utf-16-be"))


def decode(name: str, data: bytes | str, sink_for: Callable[[Source], Sink]) -> Source | None:
    """Decode an input as UTF-8 (a leading BOM dropped; CRLF and a lone CR, old Mac line ends,
    read as LF). A file with a UTF-16 byte order mark (Windows Notepad's "Unicode") is decoded as
    UTF-16 with a warning; undecodable bytes and NUL bytes are errors with a position, reported to
    `sink_for(source)`, and give None."""
    utf16 = None
    if isinstance(data, str):
        text = data
    else:
        if data.startswith(b"\xef\xbb\xbf"):
            data = data[3:]
        utf16 = next((enc for bom, enc in _UTF16_BOMS if data.startswith(bom)), None)
        try:
            text = data[2:].decode(utf16) if utf16 else data.decode("utf-8")
        except UnicodeDecodeError as exc:
            if utf16:
                good = data[2 : 2 + exc.start - exc.start % 2].decode(utf16)
                sink_for(Source(name, good + "\ufffd")).error(
                    f"invalid UTF-16 (the file starts with a UTF-16 byte order mark): bytes at byte offset "
                    f"{exc.start + 2} cannot be decoded (save the file as UTF-8)",
                    Span(start=len(good), end=len(good) + 1),
                    code="invalid-utf16",
                )
                return None
            good = data[: exc.start].decode("utf-8")
            sink_for(Source(name, good + "\ufffd")).error(
                f"invalid UTF-8: byte 0x{data[exc.start]:02x} at byte offset {exc.start} cannot be decoded "
                "(save the file as UTF-8)",
                Span(start=len(good), end=len(good) + 1),
                code="invalid-utf8",
            )
            return None
    if "\x00" in text:
        i = text.index("\x00")
        sink_for(Source(name, text)).error(
            "NUL byte in input: " + (_utf16_hint(data) or "this is not a text file"),
            Span(start=i, end=i + 1),
            code="binary-input",
        )
        return None
    source = Source(name, text.replace("\r\n", "\n").replace("\r", "\n"))
    if utf16:
        sink_for(source).warning(
            f"the file is UTF-16 ({utf16[-2:].upper()}, by its byte order mark); it was read as such, but avdtc "
            "expects UTF-8 (save the file as UTF-8)",
            Span(start=0, end=min(1, len(source.text))),
            code="utf16-input",
        )
    return source


def _utf16_hint(data: bytes | str) -> str:
    """What to say of NUL bytes in a file that looks like UTF-16 without a byte order mark (every
    other byte NUL, as ASCII text saved as UTF-16), else ''."""
    if isinstance(data, str) or len(data) < 2:
        return ""
    even, odd = data[0::2], data[1::2]
    for nuls, chars, kind in ((odd, even, "LE"), (even, odd, "BE")):
        if nuls.count(0) >= 0.9 * len(nuls) and chars.count(0) < 0.1 * len(chars):
            return f"the file looks like UTF-16 ({kind}) without a byte order mark; save it as UTF-8"
    return ""


def read_source(path: str, sink_for: Callable[[Source], Sink]) -> Source | None:
    """`decode` of a file, or of standard input for '-'."""
    return decode(display_name(path), read_bytes(path), sink_for)


def language_of(path: str, from_: str | None) -> str:
    """The input language: `--from` when given, else by extension (`.scene`, `.json`), else English;
    standard input is English unless `--from` says otherwise."""
    if from_:
        return from_
    if path == "-":
        return "text"
    if path.endswith(".scene"):
        return "scene"
    return "json" if path.endswith(".json") else "text"


# ── writing outputs ───────────────────────────────────────────────────────────────────────────


def atomic_write(path: Path, data: bytes) -> None:
    """Write through a temporary file in the same folder and rename it: never a half-written file.
    A path that is no regular file — a device (`-o /dev/null`, `/dev/stdout`) or a named pipe — is
    written into as it is: renaming over it would replace the device with a file. A symbolic link is
    written through, to the file it points at."""
    if _is_special(path):
        with open(path, "wb") as f:
            f.write(data)
        return
    if path.is_symlink():
        path = path.resolve()
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600 files; outputs get the usual permissions
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def body_hash(text: str) -> str:
    body = "".join(line for line in text.splitlines(keepends=True) if not line.startswith(GENERATED_MARK))
    return hashlib.sha256(body.encode("utf-8")).hexdigest()[:16]


def mark_generated(scene_text: str) -> str:
    """Append the hash line that lets a later compile see whether the user edited the file."""
    return scene_text + f"{GENERATED_MARK}{body_hash(scene_text)}\n"


def _is_special(path: Path) -> bool:
    """Whether `path` exists and is neither a regular file nor a folder (a device, a pipe, a socket)."""
    try:
        mode = path.stat().st_mode
    except OSError:
        return False
    return not (stat.S_ISREG(mode) or stat.S_ISDIR(mode))


def scene_edited(path: Path) -> str | None:
    """Why overwriting `path` would lose the user's work, or None if it is safe. Only a regular file
    is read: /dev/zero or /dev/full would be read forever, a named pipe would block."""
    if not path.is_file():
        return None
    text = path.read_text(encoding="utf-8", errors="replace")
    marks = [line for line in text.splitlines() if line.startswith(GENERATED_MARK)]
    if not marks:
        return "it was not generated by avdtc"
    if marks[-1][len(GENERATED_MARK) :].strip() != body_hash(text):
        return "it was edited since avdtc generated it"
    return None
