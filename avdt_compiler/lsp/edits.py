"""Stage lsp: formatting (exactly `avdtc fmt`'s text, as minimal line edits) and the did-you-mean quick fixes."""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass

from ..dsl import values
from .document import Analysis
from .navigation import Edit, RenameRefused, rename

_SUGGESTION_RE = re.compile(r"did you mean '([^']+)'\?")


def formatted(text: str, path: str, ctx) -> str | None:
    """What `avdtc fmt` would write for this text (the same call: the front end and the printer),
    or None when it would refuse (a syntax error). `ctx`: a pipeline.Context."""
    from ..pipeline import compile_text

    result = compile_text(path, text, "scene", ["dsl"], ctx=ctx, checked=False, report_plugins=False)
    return None if result.failed else result.outputs["dsl"].decode("utf-8")


def formatting_edits(text: str, new: str, lines_of) -> list[Edit]:
    """Line-level edits that turn `text` into `new` (unchanged lines are left alone, so the
    editor keeps the cursor and folds). `lines_of` is the analysis's offset table."""
    old_lines = text.splitlines(keepends=True)
    new_lines = new.splitlines(keepends=True)
    starts = [0]
    for line in old_lines:
        starts.append(starts[-1] + len(line))
    edits = []
    matcher = difflib.SequenceMatcher(a=old_lines, b=new_lines, autojunk=False)
    for op, i1, i2, j1, j2 in matcher.get_opcodes():
        if op != "equal":
            edits.append(Edit(starts[i1], starts[i2], "".join(new_lines[j1:j2])))
    return edits


@dataclass(frozen=True)
class Fix:
    title: str
    edits: list[Edit]
    preferred: bool = False


def quick_fixes(analysis: Analysis, start: int, end: int, message: str, code: str, registry) -> list[Fix]:
    """The fixes a diagnostic's "did you mean 'x'?" offers, for the diagnostic at [start, end)."""
    m = _SUGGESTION_RE.search(message)
    if m is None:
        return []
    best, written = m.group(1), analysis.text[start:end]
    obj = next(
        (o for o in analysis.ir.objects if o.id_span is not None and o.id_span.start == start and o.id_span.end == end),
        None,
    )
    if code == "unknown-noun" and obj is not None:  # the id implies the noun: set the noun, or rename
        fixes = [
            Fix(
                f"Write the noun: {obj.id} : {values.word_repr(best)}", [Edit(end, end, " : " + values.word_repr(best))]
            )
        ]
        new_id = values.fresh_id(best, analysis.declared(), registry.names())
        try:
            fixes.insert(0, Fix(f"Rename '{obj.id}' to '{new_id}'", rename(analysis, start, new_id, registry), True))
        except RenameRefused:
            pass
        return fixes
    replacement = best if code in ("unknown-relation", "undefined-id", "syntax") else _value_repr(best, written)
    return [Fix(f"Replace '{written}' with '{replacement}'", [Edit(start, end, replacement)], True)]


def _value_repr(value: str, written: str) -> str:
    """A word value as the file would write it: quoted if the typo was, else bare (`light_blue`)."""
    return values.quote(value) if written.startswith('"') else values.word_repr(value)
