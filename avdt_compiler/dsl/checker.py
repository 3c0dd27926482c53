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
from ..ir import MAX_COUNT, ROOM_PARTS, Relation, SceneIR, SceneObject, Span
from ..relations import Registry
from . import values

_WORD_RE = re.compile(r"[^\s,]+")


def check(ir: SceneIR, sink: Sink, registry: Registry) -> None:
    """Add every semantic error of `ir` to `sink`, in source order."""
    found: list[Diagnostic] = []
    text = sink.source.text if sink.source is not None else None
    declared = _check_objects(ir.objects, registry, text, found)
    _check_settings(ir, found)
    _check_room(ir, found)
    for r in ir.relations:
        _check_relation(r, declared, registry, text, found)
    for cycle in find_cycles(ir):
        found.append(_cycle_error(cycle, text))
    found.sort(key=lambda d: (d.span is None, d.span.start if d.span else 0))
    sink.items.extend(found)


def _error(found: list, message: str, span: Span | None, code: str, notes=()) -> None:
    found.append(Diagnostic(Severity.ERROR, message, span, tuple(notes), code))


# ── objects ───────────────────────────────────────────────────────────────────────────────────


def _check_objects(
    objects: list[SceneObject], registry: Registry, text: str | None, found: list
) -> dict[str, SceneObject]:
    declared: dict[str, SceneObject] = {}
    for obj in objects:
        where = obj.id_span or obj.source
        if not values.is_name(obj.id):
            _error(
                found,
                f"'{obj.id}' is not a valid id: an id is a letter followed by letters, digits or '_'",
                where,
                "invalid-id",
            )
        elif obj.id in ROOM_PARTS:
            _error(
                found,
                f"'{obj.id}' is a part of the room and cannot be an id: the room's parts need no "
                f"declaration ({_part_example(obj.id)}); an object of its own needs another id "
                f"({obj.id}_1 : {values.word_repr(obj.noun)})",
                where,
                "reserved-id",
            )
        elif obj.id in values.KEYWORDS:
            _error(
                found,
                f"'{obj.id}' is a keyword of the scene language and cannot be an id "
                f"(write {obj.id}_1, or {obj.id}_1 : {obj.id})",
                where,
                "reserved-id",
            )
        elif obj.id in registry:
            _error(
                found,
                f"'{obj.id}' is the name of a relation and cannot be an id "
                f"(write {obj.id}_1 : {values.word_repr(obj.noun)})",
                where,
                "reserved-id",
            )
        if obj.id in declared:
            first = declared[obj.id]
            _error(
                found,
                f"'{obj.id}' is declared twice (give the second one another id, or use a count: {obj.id} x2)",
                where,
                "duplicate-id",
                [Note("first declared here", first.id_span or first.source)],
            )
        else:
            declared[obj.id] = obj
        if not obj.noun.strip():
            _error(found, f"'{obj.id}' has an empty noun", obj.noun_span or where, "empty-noun")
        if not 1 <= obj.count <= MAX_COUNT:
            _error(
                found,
                f"count {_written_count(obj, text)} is out of range: a count is between 1 and {MAX_COUNT}",
                obj.count_span or where,
                "count",
            )
        _check_numbers(obj, where, found)
    return declared


def _part_example(part: str) -> str:
    if part == "room":
        return "the room itself is declared with a 'room' line: room bedroom 4m 3.5m 2.6m"
    example = {"corner": "plant in", "floor": "rug on", "ceiling": "lamp on"}.get(part.split("_")[0], "picture on")
    return f"write '{example} {part}'"


def _written_count(obj: SceneObject, text: str | None) -> str:
    """The count as the file wrote it (`x99999999999999999999` is more than the parser keeps)."""
    span = obj.count_span
    if text is not None and span is not None and text[span.start : span.start + 1] == "x":
        return text[span.start + 1 : span.end]
    return str(obj.count)


def _check_numbers(obj: SceneObject, where: Span | None, found: list) -> None:
    """Values the parser already vets; an IR from elsewhere may still carry them."""
    dims = obj.attributes.dimensions
    if dims is not None and not all(math.isfinite(v) and v > 0 for v in dims):
        _error(found, f"'{obj.id}': dimensions must be finite and greater than 0", where, "bad-value")
    numbers = list(obj.at or ()) + ([obj.yaw] if obj.yaw is not None else [])
    if not all(math.isfinite(v) for v in numbers):
        _error(found, f"'{obj.id}': a pinned position or yaw is not a finite number", where, "bad-value")


def _check_room(ir: SceneIR, found: list) -> None:
    """Values the parser already vets (a positive size); an IR from elsewhere may still carry them."""
    room = ir.room
    if room is None:
        return
    if not room.noun.strip():
        _error(found, "the room has an empty kind", room.source, "empty-noun")
    if room.dims is not None and not all(math.isfinite(v) and v > 0 for v in room.dims):
        _error(found, "the room's dimensions must be finite and greater than 0", room.source, "bad-value")


def _check_settings(ir: SceneIR, found: list) -> None:
    s, where = ir.settings, ir.settings.source
    checks = [
        (s.seed is None or s.seed >= 0, "the seed must not be negative"),
        (s.distance is None or (math.isfinite(s.distance) and s.distance > 0), "distance must be greater than 0"),
        (s.jitter is None or (math.isfinite(s.jitter) and s.jitter >= 0), "jitter must not be negative"),
        (s.ground is None or all(math.isfinite(v) and v > 0 for v in s.ground), "the ground size must be positive"),
    ]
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
    return [Span.model_construct(start=m.start(), end=m.end()) for m in words]  # valid by construction


def _check_relation(r: Relation, declared: dict, registry: Registry, text: str | None, found: list) -> None:
    spans = word_spans(r, text)
    spec = registry.get(r.relation)
    if spec is None:
        _error(found, _unknown_relation(r.relation, declared, registry), spans[0], "unknown-relation")
        return
    if r.dependent not in declared:
        _error(found, f"relation '{r.relation}' of an undeclared object '{r.dependent}'", r.source, "undefined-id")
    args = r.supporters
    if (
        len(args) > spec.arity
        and args[spec.arity] not in declared
        and args[spec.arity] not in ROOM_PARTS
        and relation_like(args[spec.arity], registry)
    ):
        # `on desk bheind laptop`: the extra word is a misspelt relation, not a supporter
        word = args[spec.arity]
        _error(found, _unknown_relation(word, declared, registry), spans[1 + spec.arity], "unknown-relation")
        args = args[: spec.arity]
    elif len(args) != spec.arity:
        _error(found, _arity_message(spec.name, spec.arity, len(args)), r.source, "arity")
    for arg, span in zip(args, spans[1:]):
        if arg == r.dependent:
            _error(found, f"'{arg}' is related to itself ({r.relation} {arg})", span, "self-relation")
        elif arg not in declared and arg not in ROOM_PARTS:  # the room's parts need no declaration
            _error(
                found,
                f"undefined id '{arg}'{did_you_mean(arg, [*declared, *sorted(ROOM_PARTS)], NEARER)}",
                span,
                "undefined-id",
            )


def relation_like(word: str, registry: Registry) -> str | None:
    """The relation name `word` is likely a misspelling of ("ON" of on: names are lower case)."""
    return suggest(word, registry.names(), NEARER) or suggest(word.lower(), registry.names(), NEARER)


def _unknown_relation(word: str, declared: dict, registry: Registry) -> str:
    if (best := relation_like(word, registry)) is not None:
        return f"unknown relation '{word}'; did you mean '{best}'?"
    if re.fullmatch(r"x[0-9]+", word):
        return f"unknown relation '{word}': a count is written once, right after the id or the noun (apple x2)"
    if word in declared:
        return (
            f"unknown relation '{word}': '{word}' is an object; a relation names the relation first, "
            f"then its supporters (on {word})"
        )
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
    return Diagnostic(
        Severity.ERROR,
        f"cycle in the relations: {names} (every object must rest on something "
        "that does not depend on it; remove or change one of these relations)",
        notes[0].span,
        tuple(notes),
        "cycle",
    )


def check_nouns(ir: SceneIR, sink: Sink, catalog=None) -> None:
    """Warn about nouns the catalog has no kind for (they become placeholder boxes), with "did you
    mean". `avdtc check` runs this; a compile gets the same warning from the catalog when it builds
    the model, so the two never both fire for one run. `catalog` (a `catalog.Catalog`, light to
    build) lays the scene's assets over the built-in kinds; without it, the built-ins only."""
    if catalog is None:
        from ..catalog import Catalog

        catalog = Catalog()
    for obj in ir.objects:
        if obj.attributes.model is not None:
            continue  # an explicit model override names the model; check_values judges it
        if obj.id in ROOM_PARTS:
            continue  # declaring a part id is already an error; its noun is no second finding
        kind, how = catalog.lookup(obj.noun)
        if kind is None:
            what = "is not a physical object" if how == "not physical" else "is not in the catalog"
            # an implied noun is the id's doing: underline the id, not the whole line
            sink.warning(
                f"unknown noun '{obj.noun}': it {what}; it will be placed as a placeholder box"
                f"{did_you_mean(obj.noun, catalog.names())}",
                obj.noun_span or obj.id_span or obj.source,
                code="unknown-noun",
            )


# ── attribute values (colour, size, material, model) ─────────────────────────────────────────

VALUE_KEYWORDS = {"color": "color", "colour": "color", "size": "size", "material": "material", "model": "model"}
_FILE_SUFFIX_RE = re.compile(r"\.[A-Za-z0-9]{1,5}$")
_TOKEN_RE = re.compile(r'"(?:[^"\\\n]|\\.)*"|[:,]|[^\s,:"#]+')


def value_spans(obj: SceneObject, text: str | None) -> dict[str, Span]:
    """The span of each attribute value (`color lightblu` → the span of `lightblu`) in obj's line,
    when obj comes from a `.scene` text; {} otherwise (an English sentence has no such words)."""
    if text is None or obj.source is None or obj.id_span is None:
        return {}
    tokens = list(_TOKEN_RE.finditer(text, obj.id_span.end, obj.source.end))
    i = 2 if tokens and tokens[0].group() == ":" else 0  # `: noun` may itself be a keyword word
    found: dict[str, Span] = {}
    while i < len(tokens) - 1:
        key = VALUE_KEYWORDS.get(tokens[i].group())
        if key is not None:
            found.setdefault(key, Span(start=tokens[i + 1].start(), end=tokens[i + 1].end()))
            i += 1
        i += 1
    return found


def _color_names() -> list[str]:
    from ..catalog.words import COLORS

    mods = ("light", "dark", "pale", "bright", "deep", "pastel")
    return [*COLORS, *(f"{m} {c}" for m in mods for c in COLORS)]


def check_values(ir: SceneIR, sink: Sink, catalog=None, base_dir: str | None = None) -> None:
    """What a compile would say about attribute values, said before it: an unknown colour, size
    word or material is a warning with "did you mean" (the compile falls back to a default), a
    `model "file"` that does not exist or cannot be read as a model is an error, an unknown model
    name a warning. Each points at the value itself. Light: word tables and the asset manifests."""
    from ..catalog import Catalog
    from ..catalog.words import MATERIAL_SYNONYMS, MATERIALS, SIZE_WORDS, color_rgb, material, size_factors

    catalog = catalog if catalog is not None else Catalog()
    text = sink.source.text if sink.source is not None else None
    for obj in ir.objects:
        a = obj.attributes
        if a.is_empty():
            continue
        where = lambda key, obj=obj: value_spans(obj, text).get(key) or obj.source  # spans only for a problem
        if a.color and color_rgb(a.color) is None:
            sink.warning(
                f"unknown colour '{a.color}': using the default colour{did_you_mean(a.color, _color_names())}",
                where("color"),
                code="unknown-color",
            )
        if a.size and size_factors(a.size) is None:
            sink.warning(
                f"unknown size word '{a.size}': using the typical size{did_you_mean(a.size, SIZE_WORDS)}",
                where("size"),
                code="unknown-size",
            )
        if a.material and material(a.material) is None:
            sink.warning(
                f"unknown material '{a.material}': using the default material"
                f"{did_you_mean(a.material, [*MATERIALS, *MATERIAL_SYNONYMS])}",
                where("material"),
                code="unknown-material",
            )
        if a.model and not model_file(a.model):
            _check_model_name(obj, catalog, where("model"), sink)
    check_model_files(ir, sink, catalog, base_dir)


def model_file(value: str) -> bool:
    """Whether a `model` value names a file (a path or a model-file name), not a catalog kind."""
    return "/" in value or "\\" in value or _FILE_SUFFIX_RE.search(value) is not None  # kinds have no dots


def check_model_files(ir: SceneIR, sink: Sink, catalog, base_dir: str | None = None) -> None:
    """An error for each `model "file"` that is missing or not a model format (a compile runs
    this too, before the layout: a scene must not silently lose the model its author named)."""
    text = sink.source.text if sink.source is not None else None
    for obj in ir.objects:
        if obj.attributes.model and model_file(obj.attributes.model):
            problem = _model_file_problem(obj.attributes.model, catalog, base_dir)
            if problem:
                sink.error(problem, value_spans(obj, text).get("model") or obj.source, code="model-file")


def _model_file_problem(value: str, catalog, base_dir: str | None) -> str | None:
    import os

    from ..catalog.asset_manifest import MESH_SUFFIXES, USD_SUFFIXES

    if catalog.assets.file_entry(value, base_dir) is not None:
        return None
    full = os.path.normpath(value if os.path.isabs(value) or base_dir is None else os.path.join(base_dir, value))
    if os.path.isfile(full):
        return f"model file '{value}' is not a format avdtc reads ({', '.join(MESH_SUFFIXES + USD_SUFFIXES)})"
    at = "" if full == os.path.normpath(value) else f" (no file {full})"
    return f"model file '{value}' not found{at}"


def _check_model_name(obj: SceneObject, catalog, span: Span | None, sink: Sink) -> None:
    value = obj.attributes.model
    if catalog.assets.file_entry(value, None) is not None or catalog.lookup(value)[0] is not None:
        return
    sink.warning(
        f"unknown model '{value}': using the noun '{obj.noun}'{did_you_mean(value, catalog.names())}",
        span,
        code="unknown-model",
    )


def check_catalog(ir: SceneIR, sink: Sink, base_dir: str | None = None) -> None:
    """`check_nouns` and `check_values` against the catalog a compile of `ir` would use: the
    scene's asset folders (relative to `base_dir`) over the built-in kinds. A broken manifest is
    reported as a compile reports it; the built-ins then stand alone."""
    from ..catalog import Catalog, load_catalog
    from ..diagnostics import CompileError

    try:
        catalog = (
            load_catalog((), ir.settings.assets, sink, base_dir) if ir.settings.assets else Catalog(base_dir=base_dir)
        )
    except CompileError:
        catalog = Catalog(base_dir=base_dir)
    check_nouns(ir, sink, catalog)
    check_values(ir, sink, catalog, base_dir)
