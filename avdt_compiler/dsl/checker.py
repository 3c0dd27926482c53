"""Stage dsl: `check` — the semantic errors of a SceneIR, from a `.scene` file or from English.

Ids (valid, not keywords or relation names, declared once), counts, relation names and arity,
undefined supporters, self-relations and cycles of dependent → supporter edges (found by
`avdt_compiler.cycles`, which the resolver uses too). Spans point wherever the IR came from; when a relation's span is a
`.scene` call (`between bed wardrobe`), each supporter word gets its own caret.
"""

from __future__ import annotations

import math
import re

from ..cycles import RelationEdge, find_cycles
from ..diagnostics import NEARER, Diagnostic, Note, Severity, Sink, did_you_mean, suggest
from ..ir import MAX_COUNT, Relation, SceneIR, SceneObject, Span
from ..relations import Registry
from . import values

_WORD_RE = re.compile(r"[^\s,]+")


def check(ir: SceneIR, sink: Sink, registry: Registry) -> None:
    """Add every semantic error of `ir` to `sink`, in source order."""
    found: list[Diagnostic] = []
    text = sink.source.text if sink.source is not None else None
    declared = _check_objects(ir.objects, registry, text, found)
    _check_settings(ir, found)
    for r in ir.relations:
        _check_relation(r, declared, registry, text, found)
    for cycle in find_cycles(ir):
        found.append(_cycle_error(cycle, text))
    found.sort(key=lambda d: (d.span is None, d.span.start if d.span else 0))
    sink.items.extend(found)


def _error(found: list, message: str, span: Span | None, code: str, notes=()) -> None:
    found.append(Diagnostic(Severity.ERROR, message, span, tuple(notes), code))


# ── objects ───────────────────────────────────────────────────────────────────────────────────

def _check_objects(objects: list[SceneObject], registry: Registry, text: str | None,
                   found: list) -> dict[str, SceneObject]:
    declared: dict[str, SceneObject] = {}
    for obj in objects:
        where = obj.id_span or obj.source
        if not values.is_name(obj.id):
            _error(found, f"'{obj.id}' is not a valid id: an id is a letter followed by letters, digits or '_'",
                   where, "invalid-id")
        elif obj.id in values.KEYWORDS:
            _error(found, f"'{obj.id}' is a keyword of the scene language and cannot be an id "
                   f"(write {obj.id}_1, or {obj.id}_1 : {obj.id})", where, "reserved-id")
        elif obj.id in registry:
            _error(found, f"'{obj.id}' is the name of a relation and cannot be an id "
                   f"(write {obj.id}_1 : {values.word_repr(obj.noun)})", where, "reserved-id")
        if obj.id in declared:
            first = declared[obj.id]
            _error(found, f"'{obj.id}' is declared twice (give the second one another id, or use a count: "
                   f"{obj.id} x2)", where, "duplicate-id", [Note("first declared here", first.id_span or first.source)])
        else:
            declared[obj.id] = obj
        if not obj.noun.strip():
            _error(found, f"'{obj.id}' has an empty noun", obj.noun_span or where, "empty-noun")
        if not 1 <= obj.count <= MAX_COUNT:
            _error(found, f"count {_written_count(obj, text)} is out of range: a count is between 1 and {MAX_COUNT}",
                   obj.count_span or where, "count")
        _check_numbers(obj, where, found)
    return declared


def _written_count(obj: SceneObject, text: str | None) -> str:
    """The count as the file wrote it (`x99999999999999999999` is more than the parser keeps)."""
    span = obj.count_span
    if text is not None and span is not None and text[span.start:span.start + 1] == "x":
        return text[span.start + 1:span.end]
    return str(obj.count)


def _check_numbers(obj: SceneObject, where: Span | None, found: list) -> None:
    """Values the parser already vets; an IR from elsewhere may still carry them."""
    dims = obj.attributes.dimensions
    if dims is not None and not all(math.isfinite(v) and v > 0 for v in dims):
        _error(found, f"'{obj.id}': dimensions must be finite and greater than 0", where, "bad-value")
    numbers = list(obj.at or ()) + ([obj.yaw] if obj.yaw is not None else [])
    if not all(math.isfinite(v) for v in numbers):
        _error(found, f"'{obj.id}': a pinned position or yaw is not a finite number", where, "bad-value")


def _check_settings(ir: SceneIR, found: list) -> None:
    s, where = ir.settings, ir.settings.source
    checks = [(s.seed is None or s.seed >= 0, "the seed must not be negative"),
              (s.distance is None or (math.isfinite(s.distance) and s.distance > 0), "distance must be greater than 0"),
              (s.jitter is None or (math.isfinite(s.jitter) and s.jitter >= 0), "jitter must not be negative"),
              (s.ground is None or all(math.isfinite(v) and v > 0 for v in s.ground), "the ground size must be positive")]
    for ok, message in checks:
        if not ok:
            _error(found, message, where, "bad-value")


# ── relations ─────────────────────────────────────────────────────────────────────────────────

def word_spans(r: Relation, text: str | None) -> list[Span | None]:
    """Spans of the relation name and each supporter, when r.source is that call in a `.scene` text."""
    fallback = [r.source] * (1 + len(r.supporters))
    if r.source is None or text is None:
        return fallback
    words = list(_WORD_RE.finditer(text, r.source.start, r.source.end))
    if [m.group() for m in words] != [r.relation, *r.supporters]:
        return fallback  # an English sentence, say: every caret points at the whole span
    return [Span(start=m.start(), end=m.end()) for m in words]


def _check_relation(r: Relation, declared: dict, registry: Registry, text: str | None, found: list) -> None:
    spans = word_spans(r, text)
    spec = registry.get(r.relation)
    if spec is None:
        _error(found, _unknown_relation(r.relation, declared, registry), spans[0], "unknown-relation")
        return
    if r.dependent not in declared:
        _error(found, f"relation '{r.relation}' of an undeclared object '{r.dependent}'", r.source, "undefined-id")
    args = r.supporters
    if len(args) > spec.arity and args[spec.arity] not in declared and relation_like(args[spec.arity], registry):
        # `on desk bheind laptop`: the extra word is a misspelt relation, not a supporter
        word = args[spec.arity]
        _error(found, _unknown_relation(word, declared, registry), spans[1 + spec.arity], "unknown-relation")
        args = args[: spec.arity]
    elif len(args) != spec.arity:
        _error(found, _arity_message(spec.name, spec.arity, len(args)), r.source, "arity")
    for arg, span in zip(args, spans[1:]):
        if arg == r.dependent:
            _error(found, f"'{arg}' is related to itself ({r.relation} {arg})", span, "self-relation")
        elif arg not in declared:
            _error(found, f"undefined id '{arg}'{did_you_mean(arg, declared, NEARER)}", span, "undefined-id")


def relation_like(word: str, registry: Registry) -> str | None:
    return suggest(word, registry.names(), NEARER)


def _unknown_relation(word: str, declared: dict, registry: Registry) -> str:
    if (best := relation_like(word, registry)) is not None:
        return f"unknown relation '{word}'; did you mean '{best}'?"
    if re.fullmatch(r"x[0-9]+", word):
        return f"unknown relation '{word}': a count is written once, right after the id or the noun (apple x2)"
    if word in declared:
        return (f"unknown relation '{word}': '{word}' is an object; a relation names the relation first, "
                f"then its supporters (on {word})")
    return f"unknown relation '{word}' (known relations: {', '.join(registry.names())})"


def _arity_message(name: str, arity: int, got: int) -> str:
    example = " ".join([name, *("A", "B", "C", "D")[:arity]]) if arity <= 4 else name
    takes = "no supporter" if arity == 0 else "one supporter" if arity == 1 else f"{arity} supporters"
    if got == 0:
        return f"'{name}' needs {takes} ({example})"
    hint = " (each relation starts with its name: on desk behind laptop)" if got > arity else ""
    return f"'{name}' takes {takes} ({example}), found {got}{hint}"


# ── cycles ────────────────────────────────────────────────────────────────────────────────────

def _cycle_error(cycle: list[RelationEdge], text: str | None) -> Diagnostic:
    names = " → ".join([e.dependent for e in cycle] + [cycle[0].dependent])
    notes = []
    for e in cycle:
        spans = word_spans(e.relation, text)
        i = e.relation.supporters.index(e.supporter)
        span = e.relation.source if spans[0] is e.relation.source else Span(start=spans[0].start, end=spans[1 + i].end)
        notes.append(Note(f"{e.dependent} {e.relation.relation} {e.supporter}", span))
    return Diagnostic(Severity.ERROR, f"cycle in the relations: {names} (every object must rest on something "
                      "that does not depend on it; remove or change one of these relations)",
                      notes[0].span, tuple(notes), "cycle")


def check_nouns(ir: SceneIR, sink: Sink) -> None:
    """Warn about nouns the catalog has no kind for (they become placeholder boxes), with "did you
    mean". `avdtc check` runs this; a compile gets the same warning from the catalog when it builds
    the model, so the two never both fire for one run."""
    from ..catalog import lookup, names

    for obj in ir.objects:
        if obj.attributes.model is not None:
            continue  # an explicit model override names the model; the catalog judges it later
        kind, how = lookup(obj.noun)
        if kind is None:
            what = "is not a physical object" if how == "not physical" else "is not in the catalog"
            sink.warning(f"unknown noun '{obj.noun}': it {what}; it will be placed as a placeholder box"
                         f"{did_you_mean(obj.noun, names())}", obj.noun_span or obj.source, code="unknown-noun")
