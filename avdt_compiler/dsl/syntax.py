"""Stage dsl: the lark parser of one `.scene` line (built once per process) and plain-language syntax errors.

The grammar lives in `grammar/scene.lark`, found through `importlib.resources` so an installed
(non-editable) avdtc finds it as package data. lark's UnexpectedInput names terminals; `explain`
turns it into what a user can act on: what was expected where, with an example.
"""

from __future__ import annotations

import re
from functools import lru_cache
from importlib import resources

# What each construct takes, shown when its arguments are missing or wrong.
USAGE = {
    "SEED": "seed takes a whole number, e.g. seed 7",
    "DISTANCE": "distance takes a number, e.g. distance 1.7",
    "JITTER": "jitter takes an angle, e.g. jitter 15deg",
    "GROUND": "ground takes two lengths (x y), e.g. ground 20m 20m",
    "ASSETS": 'assets takes one or more quoted folders, e.g. assets "models"',
    "COLOR": 'color takes a word or a quoted string, e.g. color red or color "light blue"',
    "COLOUR": "colour takes a word or a quoted string, e.g. colour red",
    "SIZE": "size takes a word, e.g. size large",
    "MATERIAL": "material takes a word, e.g. material wood",
    "MODEL": 'model takes a catalog kind or a quoted path, e.g. model "chairs/eames.glb"',
    "DIMS": "dims takes three lengths (width depth height), e.g. dims 1.2m 0.6m 75cm",
    "AT": "at takes three lengths (x y z), e.g. at 1.2m 0.5m 0, or the id it stands at, e.g. at desk",
    "YAW": "yaw takes an angle, e.g. yaw 30deg",
    "COLON": "':' is followed by the noun, e.g. loudspeaker_2 : loudspeaker",
    "ROOM": "room takes a kind and, optionally, three lengths (width depth height), e.g. room bedroom 4m 3.5m 2.6m",
}
_WHAT = {
    "NAME": "a name",
    "STRING": "a quoted string",
    "QUANTITY": "a number",
    "COUNT": "a count such as x2",
    "COMMENT": "a comment",
    "$END": "the end of the line",
    "COLON": "':'",
    "COMMA": "','",
}
_SETTINGS = ("seed", "distance", "jitter", "ground", "assets")


class LineSyntaxError(Exception):
    """A syntax error in one line: columns [start, end) into the line and a plain-language message."""

    def __init__(self, start: int, end: int, message: str) -> None:
        super().__init__(message)
        self.start, self.end, self.message = start, end, message


@lru_cache(maxsize=1)
def _parser():
    from lark import Lark

    text = resources.files("grammar").joinpath("scene.lark").read_text(encoding="utf-8")
    # cache=True stores lark's grammar analysis in the temp folder: a cold `avdtc check` skips it.
    return Lark(text, parser="lalr", lexer="contextual", maybe_placeholders=True, cache=True)


def parse_line(line: str):
    """The lark tree of one line (no newline in it); raises LineSyntaxError."""
    found = _parsed(line)
    if isinstance(found, LineSyntaxError):
        raise LineSyntaxError(found.start, found.end, found.message)
    return found


@lru_cache(maxsize=50_000)
def _parsed(line: str):
    """Remembered per line text (a tree's positions are relative to its line), so that an editor
    re-reading a 2,000-line file after one keystroke parses one line, not all of them."""
    from lark.exceptions import UnexpectedInput

    try:
        return _parser().parse(line)
    except UnexpectedInput as exc:
        return explain(exc, line)


def keywords() -> set[str]:
    """The words the grammar reserves (kept equal to relations.RESERVED by a test)."""
    from lark.lexer import PatternStr

    return {
        t.pattern.value for t in _parser().terminals if isinstance(t.pattern, PatternStr) and t.pattern.value.isalpha()
    }


# ── error messages ────────────────────────────────────────────────────────────────────────────


def _accepted(exc) -> set[str]:
    state = getattr(exc, "state", None)
    if state is None:
        return set(getattr(exc, "expected", None) or getattr(exc, "allowed", None) or ())
    row = state.parse_conf.parse_table.states[state.position]
    return {name for name in row if name == "$END" or name.isupper()}


def _open_keyword(exc) -> str | None:
    """The keyword (or ':') whose arguments were being read when the error came."""
    from lark import Token

    state = getattr(exc, "state", None)
    stack = list(state.value_stack if state is not None else ())
    for n in range(len(stack) - 1, -1, -1):
        value = stack[n]
        if not isinstance(value, Token):  # a finished construct: no keyword is open
            return None
        if value.type in USAGE:
            return value.type
        if value.type == "NAME" and n == 1 and stack[0].type == "ROOM":
            continue  # `room bedroom 4m`: the kind is one of the room line's arguments
        if value.type not in ("QUANTITY", "STRING"):  # the arguments read so far
            return None
    return None


def _found(token) -> str:
    kind, text = token.type, str(token)
    if kind == "$END":
        return "the line ends"
    if kind == "QUANTITY":
        return f"found the number '{text}'"
    if kind == "STRING":
        return f"found the string {text}"
    if kind == "COMMENT":
        return "found a comment"
    return f"found '{text}'"


def _list(names) -> str:
    words = sorted(_WHAT.get(n, f"'{n.lower()}'") for n in names)
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " or " + words[-1]


def explain(exc, line: str) -> LineSyntaxError:
    from lark.exceptions import UnexpectedCharacters

    if isinstance(exc, UnexpectedCharacters):
        return _bad_character(exc.pos_in_stream, line)
    token, accepted = exc.token, _accepted(exc)
    if token.type == "$END":
        start = len(line.rstrip(" \t\f\v\r"))
        end = start + 1
    else:
        start, end = token.start_pos, token.end_pos
    return LineSyntaxError(start, end, _message(token, accepted, _open_keyword(exc)))


def _message(token, accepted: set[str], keyword: str | None) -> str:
    if token.type == "QUANTITY" and accepted & {"NAME", "STRING"} and (word := _digit_word(str(token))):
        return (
            f"'{word}' is not a name: names start with a letter; a noun that starts with a digit "
            f'goes in quotes (: "{word}")'
        )
    found = _found(token)
    if keyword == "ROOM" and token.type in ("COLON", "COUNT"):
        return (
            f"{found}: 'room' is the room itself, a part id, and cannot be declared as an object; "
            f"{USAGE['ROOM']}; an object needs an id of its own"
        )
    if accepted <= {"QUANTITY", "NAME", "STRING"} and keyword in USAGE:
        problem = "the line ends too early" if token.type == "$END" else f"{found}, expected {_list(accepted)}"
        return f"{problem}: {USAGE[keyword]}"
    if "SCENE" in accepted:
        hint = " (a count goes after the id: apple x3)" if token.type == "QUANTITY" else ""
        return f"a line starts with an object id, 'scene' or a '#' comment; {found}{hint}"
    if "SEED" in accepted:
        from ..diagnostics import did_you_mean

        return f"{found} in the scene line: expected a setting ({', '.join(_SETTINGS)})" + (
            did_you_mean(str(token), _SETTINGS) if token.type == "NAME" else ""
        )
    if "YAW" in accepted:
        return f"{found}: {_declaration_hint(token)}"
    return f"{found}; expected {_list(accepted)}"


def _digit_word(text: str) -> str | None:
    """`3d_printer`, lexed as the number 3 with the unit `d_printer`, when its letters are no unit
    (`2m` stays a number): what the user meant as a word."""
    from .values import ANGLE_UNITS, LENGTH_UNITS

    m = re.fullmatch(r"[-+]?[\d.]+([^\W\d]\w*)", text)
    return text if m and m.group(1) not in LENGTH_UNITS and m.group(1) not in ANGLE_UNITS else None


def _declaration_hint(token) -> str:
    if token.type == "QUANTITY":
        return "numbers follow dims, at or yaw; a count is written x2"
    if token.type == "STRING":
        return "relations name object ids without quotes; a quoted noun goes after ':' (lamp : \"desk lamp\")"
    if token.type == "COLON":
        return "the noun (': noun') comes right after the id"
    if token.type == "COUNT":
        return "the count comes right after the id or the noun"
    return (
        "after the id come ': noun', a count (x2), attributes (color, size, dims, material, model, "
        "at, yaw) and relations (on table)"
    )


def _bad_character(pos: int, line: str) -> LineSyntaxError:
    ch = line[pos]
    if ch == '"':
        return LineSyntaxError(pos, len(line.rstrip()), "unterminated string: this '\"' is not closed on its line")
    if ch == "'":
        return LineSyntaxError(pos, pos + 1, 'unexpected character "\'": strings take double quotes')
    if not ch.isprintable() or ch.isspace():
        return LineSyntaxError(
            pos, pos + 1, f"unexpected character U+{ord(ch):04X} (not allowed outside a comment or a string)"
        )
    if ch in "“”„‘’‚«»":
        return LineSyntaxError(
            pos, pos + 1, f"unexpected character '{ch}': strings take straight double quotes (\"red\")"
        )
    if ch in "-*•+" and not line[:pos].strip():
        return LineSyntaxError(
            pos, pos + 1, f"unexpected character '{ch}': a line starts with an id, not a list marker"
        )
    if ch == "_" or ch.isdigit():
        return LineSyntaxError(pos, pos + 1, f"unexpected character '{ch}': names start with a letter")
    return LineSyntaxError(pos, pos + 1, f"unexpected character '{ch}'")
