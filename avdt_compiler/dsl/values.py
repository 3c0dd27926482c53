"""Stage dsl: the words of the scene language — names, implicit nouns, quoted strings, numbers with units.

Shared by the parser and the printer so that what one writes the other reads back exactly
(`parse(format(ir)) == ir`): numbers print as their shortest round-tripping repr, lengths in
metres, angles in degrees, and a word value is bare only when reading it back gives the same text.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from decimal import Decimal, InvalidOperation

from ..relations import RESERVED

# Keep in step with NAME in grammar/scene.lark: a letter, then letters, digits or `_`.
NAME_RE = re.compile(r"[^\W\d_]\w*")
KEYWORDS = RESERVED  # the grammar's keywords; a relation may not take one of these names either
_NUMBER_RE = re.compile(r"([-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)(.*)", re.S)
_TRAILING_INDEX = re.compile(r"_[0-9]+$")

LENGTH_UNITS = {"m": 1, "cm": 100, "mm": 1000}  # divisor to metres
ANGLE_UNITS = {"deg": 1, "°": 1}


class ValueProblem(Exception):
    """A quantity that reads but means nothing (`3km`, `5deg` as a length); the message says why."""

    def __init__(self, message: str, code: str) -> None:
        super().__init__(message)
        self.code = code


# ── names and nouns ───────────────────────────────────────────────────────────────────────────


def implicit_noun(id_: str) -> str:
    """The noun an id stands for: `coffee_table` → "coffee table", `loudspeaker_2` → "loudspeaker"."""
    return _TRAILING_INDEX.sub("", id_).replace("_", " ")


def is_name(text: str) -> bool:
    return NAME_RE.fullmatch(text) is not None


def fresh_id(noun: str, taken: Iterable[str], relation_names: Iterable[str] = ()) -> str:
    """A new, valid object id for `noun` that is not in `taken` ("loudspeaker" → "loudspeaker_2").

    For producers of IRs (the English front end): the id is never a keyword or a relation name,
    and where possible its implicit noun is `noun`, so the printer need not write `: noun`.
    """
    taken = set(taken)
    banned = set(KEYWORDS) | set(relation_names)
    base = re.sub(r"\W+", "_", noun.strip()).strip("_") or "object"
    if not NAME_RE.match(base):
        base = "object_" + base
    if base not in taken and base not in banned:
        return base
    n = 1 if base in banned else 2
    while f"{base}_{n}" in taken:
        n += 1
    return f"{base}_{n}"


# ── strings and word values ───────────────────────────────────────────────────────────────────

_ESCAPES = {"\\": "\\\\", '"': '\\"', "\n": "\\n", "\t": "\\t", "\r": "\\r"}
_UNESCAPES = {"\\": "\\", '"': '"', "n": "\n", "t": "\t", "r": "\r"}
_ESCAPE_RE = re.compile(r"\\(.)", re.S)


def quote(text: str) -> str:
    return '"' + "".join(_ESCAPES.get(ch, ch) for ch in text) + '"'


def unquote(token: str) -> str:
    """The text of a STRING token; an unknown escape (`\\m` in a Windows path) stays as written."""
    return _ESCAPE_RE.sub(lambda m: _UNESCAPES.get(m.group(1), m.group(0)), token[1:-1])


def read_word(token_type: str, text: str) -> str:
    """A noun, colour, size, material or model: a bare word's `_` stands for a space."""
    return unquote(text) if token_type == "STRING" else text.replace("_", " ")


def word_repr(value: str) -> str:
    bare = value.replace(" ", "_")
    if "_" not in value and is_name(bare):
        return bare
    return quote(value)


def name_repr(value: str) -> str:
    """A scene name is taken literally; quote it when it is not a plain name or is a keyword."""
    return value if is_name(value) and value not in KEYWORDS else quote(value)


# ── numbers and units ─────────────────────────────────────────────────────────────────────────


def number(x: float) -> str:
    """Shortest text that reads back as the same float (`1.2`, `30`, `1e-07`), without float noise."""
    if x == 0:
        return "0"
    if float(x).is_integer() and abs(x) < 1e16:
        return str(int(x))
    return repr(float(x))


def length(x: float) -> str:
    return number(x) + ("m" if x != 0 else "")


def angle(x: float) -> str:
    return number(x) + ("deg" if x != 0 else "")


def _split(text: str) -> tuple[str, str]:
    m = _NUMBER_RE.fullmatch(text)
    if m is None:  # the grammar only hands over QUANTITY tokens, which always match
        raise ValueProblem(f"'{text}' is not a number", "bad-number")
    return m.group(1), m.group(2)


def _scaled(digits: str, divisor: int) -> float:
    try:
        value = float(digits) if divisor == 1 else float(Decimal(digits) / divisor)
    except (InvalidOperation, OverflowError):
        value = math.inf
    if not math.isfinite(value):
        raise ValueProblem(f"'{digits}' is too large a number", "bad-number")
    return value


def read_length(text: str) -> float:
    """Metres from `1.2m`, `75cm`, `5mm` or a bare number (metres)."""
    digits, unit = _split(text)
    if unit in ANGLE_UNITS:
        raise ValueProblem(f"expected a length, found the angle '{text}' (lengths take m, cm or mm)", "expected-length")
    if unit and unit not in LENGTH_UNITS:
        raise ValueProblem(
            f"unknown unit '{unit}' in '{text}': lengths take m, cm or mm (a bare number is metres)", "unknown-unit"
        )
    return _scaled(digits, LENGTH_UNITS.get(unit, 1))


def read_angle(text: str) -> float:
    """Degrees from `30deg`, `30°` or a bare number (degrees)."""
    digits, unit = _split(text)
    if unit in LENGTH_UNITS:
        raise ValueProblem(f"expected an angle, found the length '{text}' (angles take deg)", "expected-angle")
    if unit and unit not in ANGLE_UNITS:
        raise ValueProblem(
            f"unknown unit '{unit}' in '{text}': angles take deg (a bare number is degrees)", "unknown-unit"
        )
    return _scaled(digits, 1)


def read_plain(text: str, what: str) -> float:
    """A number without a unit (the `distance` ratio c_d)."""
    digits, unit = _split(text)
    if unit:
        raise ValueProblem(f"{what} takes a plain number without a unit, found '{text}'", "unexpected-unit")
    return _scaled(digits, 1)


def read_whole(text: str, what: str, limit: int) -> int:
    """A whole number 0 ≤ n < limit (the seed)."""
    if not text.isdigit() or not text.isascii():
        raise ValueProblem(f"{what} takes a whole number, found '{text}'", "bad-number")
    if len(text) > len(str(limit)) or int(text) >= limit:
        raise ValueProblem(f"{what} {text} is too large (at most {limit - 1})", "bad-number")
    return int(text)
