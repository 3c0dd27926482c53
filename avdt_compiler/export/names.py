"""Stage export: the one mangling of instance keys into names for USD prims, MJCF bodies and glTF nodes.

USD prim names must be identifiers ([A-Za-z_][A-Za-z0-9_]*); MuJoCo and glTF accept more, but a
tool that joins the three outputs (a dataset script, Isaac Sim's MJCF importer, Blender) should find
the same name for the same instance in each. So every writer uses `safe_names` (docs/usd.md):

* "#" between an id and its instance number becomes "_" ("apple#2" → "apple_2");
* accented letters lose their accents (NFKD: "télé#1" → "tele_1"), and a few letters without a
  decomposition are spelled out (ß → ss, æ → ae, ø → o, ł → l, …);
* any other character outside [A-Za-z0-9_] becomes "u" plus its code point in hex ("東" → "u6771"),
  so that different scripts still give different names; runs of "_" from the replacements collapse;
* a name starting with a digit gets a leading "_"; an empty one is "object";
* a name already taken (by an earlier key, or a reserved name) gets "_2", "_3", … in key order.

The original id is always kept beside the name: `avdt:object` in USD, the node's `extras` in glTF.
"""

from __future__ import annotations

import re
import unicodedata

RESERVED = frozenset({"world", "ground"})  # MuJoCo's world body and avdtc's ground geom, in every format
_SPELLED = {
    "ß": "ss",
    "æ": "ae",
    "Æ": "AE",
    "ø": "o",
    "Ø": "O",
    "œ": "oe",
    "Œ": "OE",
    "ł": "l",
    "Ł": "L",
    "đ": "d",
    "Đ": "D",
    "þ": "th",
    "Þ": "Th",
    "ð": "d",
    "Ð": "D",
    "ı": "i",
}
_ALLOWED = re.compile(r"[A-Za-z0-9_]")


def safe_name(text: str) -> str:
    """The ASCII identifier of `text` under the rules above (without the uniqueness suffix)."""
    out = []
    for ch in unicodedata.normalize("NFKD", text.replace("#", "_")):
        if _ALLOWED.match(ch):
            out.append(ch)
        elif unicodedata.combining(ch):
            continue  # the accent of a decomposed letter
        elif ch in _SPELLED:
            out.append(_SPELLED[ch])
        elif ch.isspace() or ch in "-.:/\\'\"()[]{},;+*&|!?@$%^=<>~`":
            out.append("_")
        else:
            out.append(f"u{ord(ch):04x}")
    name = re.sub(r"_{2,}", "_", "".join(out))
    if not name.strip("_"):
        return "object"
    return "_" + name if name[0].isdigit() else name


def safe_names(keys: list[str], reserved: frozenset[str] = RESERVED) -> list[str]:
    """A unique `safe_name` per key, in order; a clash gets a numbered suffix ("a_1" and "a#1")."""
    taken = set(reserved)
    names = []
    for key in keys:
        base = safe_name(key)
        name, n = base, 2
        while name in taken:
            name, n = f"{base}_{n}", n + 1
        taken.add(name)
        names.append(name)
    return names
