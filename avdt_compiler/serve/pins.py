"""Serve: an object's `at` / `yaw` pins written into its `.scene` line by the canonical printer.

Only the lines of the objects that change are rewritten (the rest of the file, its comments and
its alignment stay byte for byte); each new line is the printer's own line for that object, so
what the page writes is what `avdtc fmt` would write. Pinning one instance of a counted object
(`apple x2`) splits it off into a line of its own with a fresh id, the same noun, attributes and
relations, and lowers the count.
"""

from __future__ import annotations

import math

from ..diagnostics import Sink, Source
from ..dsl import format as format_scene
from ..dsl import fresh_id, parse
from ..ir import Relation, SceneIR

POSITION_DIGITS = 3  # millimetres: a drag is not more precise than that
YAW_DIGITS = 1


class PinError(Exception):
    """The pin cannot be written; `status` is the HTTP status that says why."""

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status


def pin(text: str, registry, obj_id: str, instance: int | None, at, yaw) -> str:
    """`text` with `obj_id` (or its `instance`) pinned at `at` (x, y, z metres), turned `yaw` degrees."""
    source = Source("<scene>", text)
    sink = Sink(source)
    ir = parse(source, sink, registry)
    if sink.has_errors():
        raise PinError(422, "the scene has syntax errors; fix them before pinning")
    obj = ir.object(obj_id)
    if obj is None or obj.source is None:
        raise PinError(404, f"no object '{obj_id}' in the scene")
    if instance is not None and not 1 <= instance <= obj.count:
        raise PinError(404, f"'{obj_id}' has no instance {instance} (it has {obj.count})")
    at = tuple(round(float(v), POSITION_DIGITS) + 0.0 for v in at)
    yaw = None if yaw is None else round(_wrap(float(yaw)), YAW_DIGITS) + 0.0
    new = ir.model_copy(deep=True)
    target = new.object(obj_id)
    changed = [obj_id]
    if obj.count > 1 and instance is not None:
        target = _split(new, registry, obj_id)
        changed.append(target.id)
    target.at = at
    if yaw is not None:
        target.yaw = yaw
    return _replace_lines(source, obj, _printed_lines(new, changed, registry))


def _wrap(deg: float) -> float:
    deg = math.fmod(deg, 360.0)
    return deg - 360.0 if deg > 180.0 else deg + 360.0 if deg <= -180.0 else deg


def _split(ir: SceneIR, registry, obj_id: str):
    """A copy of `obj_id` with count 1 and a fresh id right after it; the original loses one."""
    orig = ir.object(obj_id)
    taken = [o.id for o in ir.objects]
    copy = orig.model_copy(
        deep=True,
        update={
            "id": fresh_id(orig.noun, taken, registry.names()),
            "count": 1,
            "at": None,
            "yaw": orig.yaw,
            "comments_before": [],
            "blank_before": False,
            "source": None,
            "id_span": None,
            "noun_span": None,
            "count_span": None,
        },
    )
    orig.count -= 1
    ir.objects.insert(ir.objects.index(orig) + 1, copy)
    ir.relations.extend(
        Relation(dependent=copy.id, relation=r.relation, supporters=list(r.supporters)) for r in ir.relations_of(obj_id)
    )
    order = {o.id: i for i, o in enumerate(ir.objects)}
    ir.relations.sort(key=lambda r: order.get(r.dependent, len(order)))  # the IR's canonical order
    return copy


def _printed_lines(ir: SceneIR, ids: list[str], registry) -> list[str]:
    """The canonical printer's lines for `ids`, in file order (without their comments above)."""
    text = format_scene(ir)
    source = Source("<printed>", text)
    printed = parse(source, Sink(source), registry)
    out = []
    for obj in printed.objects:
        if obj.id in ids and obj.source is not None:
            out.append(source.line_text(source.line_col(obj.source.start)[0]))
    return out


def _replace_lines(source: Source, obj, lines: list[str]) -> str:
    """`source` with the line(s) of `obj`'s declaration replaced by `lines`."""
    first = source.line_col(obj.source.start)[0]
    last = source.line_col(max(obj.source.start, obj.source.end - 1))[0]
    old = source.text.split("\n")
    return "\n".join(old[: first - 1] + lines + old[last:])
