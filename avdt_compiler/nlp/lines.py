"""English front end: where the layout of the text ends a sentence — blank lines, list items, one item per line.

spaCy ends sentences at punctuation and reads a line break as a space, so three lines without
full stops ("A table", "A carpet", "A lamp on the table") would become one sentence. This module
looks at the lines before spaCy does and returns the offsets where a sentence must begin; the
parser keeps those boundaries (docs/architecture.md §6). A list marker ("- ", "• ", "2. ", "3) ")
is blanked out (replaced by spaces, so every offset still points into the original text).

The rule, per paragraph (lines between blank lines):

* a blank line always ends a sentence;
* a line that starts with a list marker starts a sentence;
* otherwise a line starts a sentence only when it starts like an item (a capital letter, a digit,
  a determiner or number word) and the line before ends neither with sentence punctuation (spaCy
  cuts there itself) nor with a word or sign that goes on ("of", "the", "and", ",", "-"), and the
  paragraph is laid out as a list: none of its lines ends with sentence punctuation, or the line
  before is short enough that the first word of this line would have fitted on it. Hard-wrapped
  prose fails both tests — its paragraph ends with a full stop, and a wrapped line is broken only
  where the next word did not fit (the widest line of the paragraph bounds the wrap width from
  below) — so it is never cut.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

_BLANK = re.compile(r"\n[ \t\r\f\v]*\n\s*")
# "- ", "* ", "• ", "‣ ", "◦ ", "– ", "— ", "· ", "+ ", "1. ", "12) ", "(3) ", "a) ", "(b) ".
_MARKER = re.compile(r"[ \t]*(?P<m>[-*•‣◦–—·+]|\(?\d{1,3}[.)]|\(?[a-zA-Z]\))[ \t]+(?=\S)")
_FINAL = re.compile(r"[.!?…][\"'”’)\]]*$")
# The words a sentence does not end with: a line ending in one goes on on the next line.
CONTINUING = frozenset(
    """a an the this that these those my your his her its our their some any each every no
    of on in at to by with from for into onto under over above below behind beside besides between
    near next beneath against along around across through toward towards inside outside upon
    and or but nor than as while where which who whose whom is are was were be been being has have
    had stands stand lies lie sits sit hangs hang there""".split()
)
_GOES_ON = re.compile(r"[,;&/(\-–—]$")
ITEM_WORDS = frozenset("a an the one two three four five six seven eight nine ten eleven twelve some another".split())


@dataclass(frozen=True)
class Lines:
    """The text handed to spaCy (list markers blanked, same length) and the offsets where a sentence starts."""

    text: str
    starts: tuple[int, ...]


def sentence_starts(text: str) -> Lines:
    """Blank the list markers of `text` and find the offsets where its layout starts a sentence."""
    chars = list(text)
    starts: list[int] = []
    for p_start, p_end in _paragraphs(text):
        if p_start > 0:
            starts.append(p_start)
        lines = _lines(text, p_start, p_end)
        items = [_MARKER.match(line) for _, line in lines]
        for (offset, _), m in zip(lines, items):
            if m:
                chars[offset + m.start("m") : offset + m.end("m")] = " " * (m.end("m") - m.start("m"))
        bodies = [
            (offset + (m.end() if m else len(line) - len(line.lstrip())), line)
            for (offset, line), m in zip(lines, items)
        ]
        unpunctuated = not any(_FINAL.search(line.rstrip()) for _, line in lines)
        width = max(len(line.rstrip()) for _, line in lines)
        for i in range(1, len(lines)):
            body_at, line = bodies[i]
            prev = lines[i - 1][1].rstrip()
            first = text[body_at:].split(None, 1)[0] if text[body_at:].strip() else ""
            if items[i] or _starts_item(first, prev, unpunctuated, width):
                starts.append(body_at)
    return Lines("".join(chars), tuple(sorted(set(starts))))


def _starts_item(first: str, prev: str, unpunctuated: bool, width: int) -> bool:
    if not first or not prev or _FINAL.search(prev) or _GOES_ON.search(prev):
        return False
    if prev.split()[-1].lower().strip("\"'”’)") in CONTINUING:
        return False
    if not (first[0].isupper() or first[0].isdigit() or first.lower() in ITEM_WORDS):
        return False
    return unpunctuated or len(prev) + 1 + len(first) <= width


def _paragraphs(text: str):
    """(start, end) of each run of non-blank lines."""
    pos = 0
    for m in _BLANK.finditer(text):
        if text[pos : m.start()].strip():
            yield pos + _lead(text[pos : m.start()]), m.start()
        pos = m.end()
    if text[pos:].strip():
        yield pos + _lead(text[pos:]), len(text)


def _lead(s: str) -> int:
    return len(s) - len(s.lstrip())


def _lines(text: str, start: int, end: int) -> list[tuple[int, str]]:
    """(offset, line) of the non-empty lines of text[start:end]."""
    out, pos = [], start
    for line in text[start:end].split("\n"):
        if line.strip():
            out.append((pos, line))
        pos += len(line) + 1
    return out
