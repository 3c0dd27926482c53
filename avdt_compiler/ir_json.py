"""Front end for avdtc's own IR JSON (`--emit json`, docs/architecture.md §4): read it back through the pydantic model.

A pipeline that edits the JSON and compiles it again gets the same diagnostics as a `.scene`
file: a syntax error or a field the model refuses is an error at its position in the JSON text.
The spans the JSON carries point into the text it was extracted from, which is not this input,
so every node's span is replaced by the span of its JSON object: later warnings (an unknown
noun, no free spot) then underline the object in the file being compiled.
"""

from __future__ import annotations

import json
import re
from json.decoder import scanstring
from json.scanner import NUMBER_RE

from pydantic import ValidationError

from .diagnostics import Sink, Source
from .ir import IR_VERSION, SceneIR, Span

# Fields a writer derives from the catalog rather than from the input (docs/architecture.md §4 allows a `kind`);
# they are dropped on reading, since the compile derives them again.
DERIVED_OBJECT_FIELDS = ("kind",)
_WS = re.compile(r"[ \t\n\r]*")
_LITERAL = re.compile(r"true|false|null|NaN|-?Infinity")
Path = tuple[str | int, ...]


def load_ir(source: Source, sink: Sink) -> SceneIR | None:
    """The SceneIR of a JSON document, or None after reporting why it is not one."""
    try:
        doc = json.loads(source.text)
    except json.JSONDecodeError as exc:
        sink.error(f"invalid JSON: {exc.msg}", Span(start=exc.pos, end=exc.pos + 1), code="invalid-json")
        return None
    spans = value_spans(source.text)
    if not isinstance(doc, dict):
        sink.error(
            "not avdtc's scene IR: the document must be a JSON object (see `avdtc schema`)",
            spans[()],
            code="invalid-ir",
        )
        return None
    if doc.get("version", IR_VERSION) != IR_VERSION:
        sink.error(
            f"IR version {doc.get('version')!r} is not supported; this avdtc reads version {IR_VERSION}",
            spans.get(("version",)),
            code="invalid-ir",
        )
        return None
    _locate(doc, spans)
    try:
        return SceneIR.model_validate(doc)
    except ValidationError as exc:
        for err in exc.errors():
            loc = tuple(err["loc"])
            where = ".".join(str(p) for p in loc) or "document"
            sink.error(f"not avdtc's scene IR: {where}: {err['msg']}", _nearest(spans, loc), code="invalid-ir")
        return None


def _locate(doc: dict, spans: dict[Path, Span]) -> None:
    """Drop the derived fields and point every node's spans into this JSON text (see the module docstring)."""
    for key, fields in (("objects", ("id", "noun", "count")), ("relations", ())):
        items = doc.get(key)
        for i, node in enumerate(items if isinstance(items, list) else []):
            if not isinstance(node, dict):
                continue
            if key == "objects":
                for name in DERIVED_OBJECT_FIELDS:
                    node.pop(name, None)
            node["source"] = _span_dict(spans[(key, i)])
            for name in fields:
                if (key, i, name) in spans:
                    node[f"{name}_span"] = _span_dict(spans[(key, i, name)])
    for key in ("settings", "room"):
        if isinstance(doc.get(key), dict):
            doc[key]["source"] = _span_dict(spans[(key,)])


def _span_dict(span: Span) -> dict[str, int]:
    return {"start": span.start, "end": span.end}


def _nearest(spans: dict[Path, Span], loc: Path) -> Span:
    """The span of the deepest JSON value on the error's path (pydantic may name a field that is missing)."""
    for n in range(len(loc), -1, -1):
        if loc[:n] in spans:
            return spans[loc[:n]]
    return spans[()]


def value_spans(text: str) -> dict[Path, Span]:
    """The span of every value of a well-formed JSON text, keyed by its path (keys and list indices)."""
    spans: dict[Path, Span] = {}

    def value(i: int, path: Path) -> int:
        i = _WS.match(text, i).end()
        start, ch = i, text[i]
        if ch in "{[":
            close, i = "}" if ch == "{" else "]", _WS.match(text, i + 1).end()
            n = 0
            while text[i] != close:
                if ch == "{":
                    key, i = scanstring(text, i + 1)
                    i = _WS.match(text, i).end() + 1  # the ':'
                    i = value(i, (*path, key))
                else:
                    i = value(i, (*path, n))
                    n += 1
                i = _WS.match(text, i).end()
                if text[i] == ",":
                    i = _WS.match(text, i + 1).end()
            i += 1
        elif ch == '"':
            i = scanstring(text, i + 1)[1]
        else:
            i = (NUMBER_RE.match(text, i) or _LITERAL.match(text, i)).end()
        spans[path] = Span(start=start, end=i)
        return i

    value(0, ())
    return spans
