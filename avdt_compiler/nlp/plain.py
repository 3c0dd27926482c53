"""English front end: what in a text is no writing of words — HTML markup, control and invisible characters, emoji.

Descriptions are pasted from web pages, chats and terminals: "a table &amp; a chair",
"<p>A cup is on the table.</p>", a zero-width space inside "ta\u200bble", an ANSI colour code,
an emoji after a noun. spaCy reads each of them as (part of) a word, so they became nouns of the
scene ("amp", "cup&nbsp;is", "room.</p><br/><b") or spoiled the word they sat in ("table.\u200b",
an unknown noun). `plain_text` gives the text spaCy reads: of the same length as the input, so that
every offset still points into the user's file (as `lines` blanks list markers), with

* an HTML character reference replaced by the character it stands for, padded with spaces
  ("&amp;" → "&    "; "&nbsp;" is a space);
* an HTML tag blanked; a tag that breaks the flow of text (p, br, li, div, h1, tr, …) becomes a
  blank line, which ends a sentence (`lines`);
* an ANSI escape sequence and any other control character blanked;
* an invisible formatting character (zero-width space and joiner, soft hyphen, direction marks)
  taken out of its word, the word closed up and padded after its end ("ta\u200bble" → "table ");
* an emoji blanked: avdtc reads words, not pictures; a web or mail address blanked too;
* scare quotes round lower-case words inside a noun phrase ("a ‘vintage’ lamp") blanked;
* fullwidth letters and signs ("Ａ table．") and hyphens written as U+2010, U+2011 or a minus sign
  read as their ASCII forms (the same characters: no warning).

Each kind that was found is reported once, with the position of its first occurrence, saying
what avdtc did (a warning: the text was read, not as written). A text with none of them is
returned as it is after one regular-expression search.
"""

from __future__ import annotations

import html
import re
import unicodedata

from ..diagnostics import Sink
from .tokens import make_span

_ENTITY = r"&(?:#[0-9]{1,7}|#[xX][0-9a-fA-F]{1,6}|[a-zA-Z][a-zA-Z0-9]{1,31});"
_TAG = r"</?[a-zA-Z][a-zA-Z0-9]*(?:\s[^<>]*)?/?>|<!--.*?-->"
_ANSI = r"\x1b\[[0-9;?]*[ -/]*[@-~]"
_CONTROL = r"[\x01-\x08\x0b\x0e-\x1f\x7f-\x9f]"  # NUL is refused by `sources.decode`; \t \n \f \r are white space
_INVISIBLE = "\u00ad\u180e\u200b-\u200f\u202a-\u202e\u2060-\u2064\u2066-\u206f\ufeff"
_EMOJI = "\u2600-\u27bf\u2b00-\u2bff\ufe0e\ufe0f\U0001f000-\U0001faff"
# a web or mail address, its closing punctuation left to the sentence ("see www.x.com.")
# (each starts where a word starts: tried inside every long word, it took time quadratic in its length)
_ADDRESS = (
    r"(?<![\w.+/-])(?:https?://|www\.)[^\s<>\"]*[^\s<>\".,;:!?)\]'’”]"
    r"|(?<![\w.+-])[\w.+-]+@[\w-]+(?:\.[\w-]+)*\.[a-zA-Z]{2,}"
)
# the same characters in another form: fullwidth ASCII ("Ａ", "．"), hyphens that are no
# dashes (U+2010, U+2011 non-breaking, U+2212 minus): read as their ASCII forms, said by no warning
_VARIANT = "\u2010\u2011\u2212\uff01-\uff5e"
_ANY = re.compile(f"['‘\"“]|{_ENTITY}|{_TAG}|{_ANSI}|{_CONTROL}|{_ADDRESS}|[{_INVISIBLE}{_EMOJI}{_VARIANT}]", re.S)
_MARKUP = re.compile(
    f"(?P<entity>{_ENTITY})|(?P<tag>{_TAG})|(?P<ansi>{_ANSI})|(?P<control>{_CONTROL})|(?P<address>{_ADDRESS})", re.S
)
_VARIANTS = re.compile(f"[{_VARIANT}]")
# "a ‘vintage’ lamp", "the 'rustic' chair": scare quotes round lower-case words between a
# determiner and the rest of the noun phrase say how the word is meant, no writing (a capitalised
# quotation, "a 'Fragile' label", may be the label's text: `written`); the marks are blanked
_SCARE = re.compile(
    r"(?i:\b(?:a|an|the|this|that|these|those|some|my|your|his|her|its|our|their))\s+"
    r"(?P<open>['‘\"“])(?P<words>[a-z][a-z-]*(?: [a-z][a-z-]*){0,2})(?P<close>['’\"”])(?=\s+[a-z])"
)
_WORD_WITH_INVISIBLE = re.compile(f"(?<!\\S)[^\\s{_INVISIBLE}]*[{_INVISIBLE}]\\S*")
_INVISIBLE_CHAR = re.compile(f"[{_INVISIBLE}]")
_EMOJI_RUN = re.compile(f"[{_EMOJI}]+")
# Tags that end a line of text in a browser: one of them ends a sentence here as well.
BLOCK_TAGS = frozenset(
    "p br li ul ol div h1 h2 h3 h4 h5 h6 tr td th table section article header footer blockquote pre hr dt dd".split()
)
_TAG_NAME = re.compile(r"</?([a-zA-Z][a-zA-Z0-9]*)")


def plain_text(text: str, sink: Sink) -> str:
    """`text` as spaCy should read it, of the same length; warnings for what was changed."""
    if _ANY.search(text) is None:
        return text
    chars = list(text)
    first: dict[str, tuple[int, int, str]] = {}  # kind → the span and text of its first occurrence

    def put(start: int, end: int, replacement: str) -> None:
        chars[start:end] = replacement.ljust(end - start)

    for m in _MARKUP.finditer(text):
        kind, start, end = m.lastgroup, m.start(), m.end()
        if kind == "entity":
            value = html.unescape(m.group()).replace("\xa0", " ")
            if value == m.group() or len(value) > end - start:
                continue  # not a character reference HTML knows
            put(start, end, value)
        elif kind == "tag":
            name = _TAG_NAME.match(m.group())
            block = name is not None and name.group(1).lower() in BLOCK_TAGS
            put(start, end, "\n\n" if block and end - start >= 2 else "")
        else:  # an escape code, a control character, an address: no words of the scene
            put(start, end, "")
        first.setdefault(kind, (start, end, m.group()))
    for m in _SCARE.finditer(text):
        chars[m.start("open")] = chars[m.start("close")] = " "
    for m in _VARIANTS.finditer(text):
        chars[m.start()] = "-" if m.group() in "\u2010\u2011\u2212" else chr(ord(m.group()) - 0xFEE0)
    now = "".join(chars)
    for m in _WORD_WITH_INVISIBLE.finditer(now) if _INVISIBLE_CHAR.search(now) else ():
        word = m.group()
        put(m.start(), m.end(), _INVISIBLE_CHAR.sub("", word))
        at = _INVISIBLE_CHAR.search(word).start()
        first.setdefault("invisible", (m.start() + at, m.start() + at + 1, word[at]))
    now = "".join(chars)
    for m in _EMOJI_RUN.finditer(now):
        put(m.start(), m.end(), "")
        first.setdefault("emoji", (m.start(), m.end(), m.group()))
    _report(first, sink)
    return "".join(chars)


def _report(first: dict[str, tuple[int, int, str]], sink: Sink) -> None:
    what = {
        "entity": lambda s: f"HTML character references such as '{s}' were read as the characters they stand for",
        "tag": lambda s: f"HTML tags such as '{_short(s)}' were left out; the words between them were read",
        "ansi": lambda s: "terminal escape codes (colours) were left out",
        "control": lambda s: f"control characters such as {_code(s)} were read as spaces",
        "invisible": lambda s: f"invisible characters such as {_code(s)} were taken out of the words they were in",
        "emoji": lambda s: f"emoji such as '{s}' were left out: avdtc reads words, not pictures",
        "address": lambda s: f"web and mail addresses such as '{_short(s)}' were left out: they name no thing to place",
    }
    for kind, (start, end, seen) in sorted(first.items(), key=lambda kv: kv[1][0]):
        sink.warning(what[kind](seen), make_span(start, end), code="nlp-not-words")


def _code(ch: str) -> str:
    name = unicodedata.name(ch, "")
    return f"U+{ord(ch):04X}" + (f" ({name})" if name else "")


def _short(s: str) -> str:
    return s if len(s) <= 20 else s[:19] + "…"
