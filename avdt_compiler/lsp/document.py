"""Stage lsp: one open document analysed by the code `avdtc check` runs — its IR, diagnostics and where each id is.

`analyse` calls `pipeline.check_text` (parse, check, the catalog's noun and value checks), so
what the editor shows and what `avdtc check` prints cannot differ. It adds only an index of the
words an editor points at: declarations, references to ids, relation names and nouns, by offset.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass, field

from ..diagnostics import Diagnostic, Source
from ..ir import ROOM_PARTS, SceneIR, SceneObject, Span


@dataclass(frozen=True)
class Word:
    """A word of the text an editor may ask about: what it is and, for ids, which object."""

    span: Span
    role: str  # "declaration" | "reference" | "part" | "relation" | "noun"
    name: str  # the id, the relation name or the noun
    obj: SceneObject | None = None  # the declared object an id or noun belongs to


class Lines:
    """Offsets (code points, as spans are) ↔ LSP positions (line, column in the client's units)."""

    def __init__(self, text: str, encoding: str = "utf-16") -> None:
        self.text, self.encoding = text, encoding
        self.starts = [0] + [i + 1 for i, ch in enumerate(text) if ch == "\n"]

    def _units(self, chars: str) -> int:
        if self.encoding == "utf-32":
            return len(chars)
        if self.encoding == "utf-8":
            return len(chars.encode("utf-8"))
        return len(chars) + sum(1 for ch in chars if ord(ch) > 0xFFFF)

    def position(self, offset: int) -> tuple[int, int]:
        offset = max(0, min(offset, len(self.text)))
        line = bisect.bisect_right(self.starts, offset) - 1
        return line, self._units(self.text[self.starts[line] : offset])

    def offset(self, line: int, column: int) -> int:
        if line >= len(self.starts):
            return len(self.text)
        start = self.starts[max(0, line)]
        end = self.text.find("\n", start)
        end = len(self.text) if end < 0 else end
        units = 0
        for i in range(start, end):
            if units >= column:
                return i
            units += self._units(self.text[i])
        return end

    def line_text(self, line: int) -> str:
        start = self.starts[line]
        end = self.text.find("\n", start)
        return self.text[start:] if end < 0 else self.text[start:end]


@dataclass
class Analysis:
    """Everything the server answers from, for one version of one document."""

    text: str
    path: str
    ir: SceneIR
    diagnostics: list[Diagnostic]
    lines: Lines
    words: list[Word] = field(default_factory=list)  # sorted by start
    base_dir: str | None = None

    def word_at(self, offset: int) -> Word | None:
        """The word whose span holds `offset` (its end included, where an editor's cursor sits after typing)."""
        i = bisect.bisect_right([w.span.start for w in self.words], offset) - 1
        for w in self.words[max(0, i - 1) : i + 1][::-1]:
            if w.span.start <= offset <= w.span.end:
                return w
        return None

    def uses(self, id_: str) -> list[Word]:
        """The declaration of an id and every reference to it, in text order."""
        return [w for w in self.words if w.name == id_ and w.role in ("declaration", "reference")]

    def declared(self) -> dict[str, SceneObject]:
        found: dict[str, SceneObject] = {}
        for obj in self.ir.objects:
            found.setdefault(obj.id, obj)
        return found


def analyse(text: str, path: str, ctx, encoding: str = "utf-16") -> Analysis:
    """Analyse one document as `avdtc check` would a file of that name (`ctx`: a pipeline.Context).

    The checker reads CRLF as LF; lines and columns are the same either way (a '\r' only ends a
    line), so positions are computed on the text as the checker read it."""
    from ..pipeline import base_dir_of, check_text

    result = check_text(path, text, "scene", ctx=ctx)
    source = result.source or Source(path, text.replace("\r\n", "\n"))
    diagnostics = [d for sink in result.sinks for d in sink.items]
    analysis = Analysis(
        source.text,
        path,
        result.ir or SceneIR(),
        diagnostics,
        Lines(source.text, encoding),
        base_dir=base_dir_of(source, ctx),
    )
    analysis.words = _index(analysis.ir, analysis.text)
    return analysis


def _word_spans(r, text: str) -> list[Span] | None:
    """Like checker.word_spans, without building a validated Span per word (a 2,000-line file
    has thousands); None when the relation's span is not that call in the text."""
    from ..dsl.checker import _WORD_RE

    if r.source is None:
        return None
    words = list(_WORD_RE.finditer(text, r.source.start, r.source.end))
    if [m.group() for m in words] != [r.relation, *r.supporters]:
        return None
    return [Span.model_construct(start=m.start(), end=m.end()) for m in words]


def _index(ir: SceneIR, text: str) -> list[Word]:

    declared: dict[str, SceneObject] = {}
    words: list[Word] = []
    for obj in ir.objects:
        declared.setdefault(obj.id, obj)
        if obj.id_span is not None:
            words.append(Word(obj.id_span, "declaration", obj.id, obj))
        if obj.noun_span is not None:
            words.append(Word(obj.noun_span, "noun", obj.noun, obj))
    for r in ir.relations:
        spans = _word_spans(r, text)
        if spans is None:  # not a `.scene` call: nothing to point at word by word
            continue
        words.append(Word(spans[0], "relation", r.relation, declared.get(r.dependent)))
        for name, span in zip(r.supporters, spans[1:]):
            role = "part" if name in ROOM_PARTS and name not in declared else "reference"
            words.append(Word(span, role, name, declared.get(name)))
    words.sort(key=lambda w: w.span.start)
    return words
