"""Stage lsp: go to definition, find references, rename and document symbols over the analysis's id index.

Renaming never changes what an object is: an id that implied its noun (`lamp`) gets an explicit
`: noun` when the new id would imply another (`reading_light : lamp`). A new name that is not a
valid id, is a keyword, a relation name, a room part or an id already declared is refused.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..dsl import values
from ..ir import ROOM_PARTS, SceneObject, Span
from .document import Analysis, Word


@dataclass(frozen=True)
class Edit:
    """Replace [start, end) of the document with `text`."""

    start: int
    end: int
    text: str


class RenameRefused(Exception):
    """A rename that would change the scene's meaning or break it; the message says why."""


def id_word(analysis: Analysis, offset: int) -> Word | None:
    word = analysis.word_at(offset)
    return word if word is not None and word.role in ("declaration", "reference") else None


def definition(analysis: Analysis, offset: int) -> Span | None:
    word = id_word(analysis, offset)
    if word is None or word.obj is None:
        return None
    return word.obj.id_span


def references(analysis: Analysis, offset: int, include_declaration: bool = True) -> list[Span]:
    word = id_word(analysis, offset)
    if word is None:
        return []
    return [w.span for w in analysis.uses(word.name) if include_declaration or w.role != "declaration"]


def prepare_rename(analysis: Analysis, offset: int) -> Word | None:
    word = id_word(analysis, offset)
    return word if word is not None and word.obj is not None else None


def rename(analysis: Analysis, offset: int, new: str, registry) -> list[Edit]:
    """The edits that rename the id at `offset` to `new` everywhere; raises RenameRefused."""
    word = prepare_rename(analysis, offset)
    if word is None:
        raise RenameRefused("there is no declared id here to rename")
    _vet(new, word.name, analysis, registry)
    edits = []
    for use in analysis.uses(word.name):
        text = new
        if use.role == "declaration" and use.obj is not None:
            text += _noun_suffix(use.obj, new)
        edits.append(Edit(use.span.start, use.span.end, text))
    return edits


def _noun_suffix(obj: SceneObject, new: str) -> str:
    if obj.noun_span is not None or values.implicit_noun(new) == obj.noun:
        return ""
    return " : " + values.word_repr(obj.noun)


def _vet(new: str, old: str, analysis: Analysis, registry) -> None:
    if new == old:
        return
    if not values.is_name(new):
        raise RenameRefused(f"'{new}' is not a valid id: an id is a letter followed by letters, digits or '_'")
    if new in values.KEYWORDS:
        raise RenameRefused(f"'{new}' is a keyword of the scene language")
    if new in registry:
        raise RenameRefused(f"'{new}' is the name of a relation")
    if new in ROOM_PARTS:
        raise RenameRefused(f"'{new}' is a part of the room (a reserved id)")
    if new in analysis.declared():
        raise RenameRefused(f"'{new}' is already declared")


@dataclass(frozen=True)
class Symbol:
    name: str
    detail: str
    line: Span  # the whole declaration
    selection: Span  # the id


def symbols(analysis: Analysis) -> list[Symbol]:
    """One symbol per declared object, named by its id, with its noun and count."""
    out = []
    for obj in analysis.ir.objects:
        if obj.id_span is None or obj.source is None:
            continue
        detail = obj.noun + (f" x{obj.count}" if obj.count != 1 else "")
        out.append(Symbol(obj.id, detail, obj.source, obj.id_span))
    return out
