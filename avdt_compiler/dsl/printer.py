"""Stage dsl: `format` — the canonical `.scene` text of a SceneIR (what `avdtc fmt` writes).

Deterministic and the inverse of `parse`: `parse(format(ir)) == ir` for every valid IR, and
formatting twice changes nothing. Layout: the header comments, the scene line, a blank line,
then one line per object — head (`id : noun xN`) padded to the widest head of its block (capped),
attributes, relations, two spaces and `# comment`. Blocks are the runs of objects between blank lines.
"""

from __future__ import annotations

import re

from ..ir import Attributes, Relation, Room, SceneIR, SceneObject, Settings, names_part
from . import values

HEAD_CAP = 24  # wider heads are not padded, so one long id does not push every line right
GAP = "  "


def format(ir: SceneIR) -> str:  # noqa: A001 - the stage's verb, as in the pipeline
    lines = [_comment(c) for c in ir.header]
    top = [scene_line(ir.settings)] if not ir.settings.is_default() else []
    room = _room_lines(ir)
    if ir.header and room and not top:  # the header stays apart from the room's own comments
        lines.append("")
    lines += top + room
    if ir.objects and (top or room or ir.header):
        lines.append("")
    elif ir.header and not (top or room):  # a blank line is what makes leading comments the header
        lines.append("")
    lines += _object_lines(ir)
    lines += [_comment(c) for c in ir.footer]
    return "".join(line + "\n" for line in lines)


def _comment(text: str) -> str:
    # A comment is one line; an IR from elsewhere (an English sentence that wrapped) may hold a
    # line break, which must not end the comment and leave the rest as a broken declaration.
    if "\n" in text:
        text = re.sub(r"\r?\n", " ", text).rstrip()
    return "# " + text if text else "#"


def scene_line(s: Settings) -> str:
    parts = ["scene"]
    if s.name is not None:
        parts.append(values.name_repr(s.name))
    if s.seed is not None:
        parts.append(f"seed {s.seed}")
    if s.distance is not None:
        parts.append(f"distance {values.number(s.distance)}")
    if s.jitter is not None:
        parts.append(f"jitter {values.angle(s.jitter)}")
    if s.ground is not None:
        parts.append("ground " + " ".join(values.length(v) for v in s.ground))
    if s.assets:
        parts.append("assets " + " ".join(values.quote(a) for a in s.assets))
    return " ".join(parts)


def _room_lines(ir: SceneIR) -> list[str]:
    """The room's comments and line; none for the room that the part ids imply anyway."""
    if ir.room is None or (ir.room.is_implied() and names_part(ir.relations)):
        return []
    text = room_line(ir.room)
    if ir.room.comment is not None:
        text += GAP + _comment(ir.room.comment)
    return [_comment(c) for c in ir.room.comments_before] + [text]


def room_line(room: Room) -> str:
    parts = ["room"]
    if room.noun != Room().noun:
        parts.append(values.word_repr(room.noun))
    if room.dims is not None:
        parts += [values.length(v) for v in room.dims]
    return " ".join(parts)


def head(obj: SceneObject) -> str:
    text = obj.id
    if obj.noun != values.implicit_noun(obj.id):
        text += " : " + values.word_repr(obj.noun)
    if obj.count != 1:
        text += f" x{obj.count}"
    return text


def _attribute_parts(a: Attributes) -> list[str]:
    parts = []
    if a.color is not None:
        parts.append("color " + values.word_repr(a.color))
    if a.size is not None:
        parts.append("size " + values.word_repr(a.size))
    if a.dimensions is not None:
        parts.append("dims " + " ".join(values.length(v) for v in a.dimensions))
    if a.material is not None:
        parts.append("material " + values.word_repr(a.material))
    if a.model is not None:
        parts.append("model " + values.word_repr(a.model))
    return parts


def body(obj: SceneObject, relations: list[Relation]) -> str:
    parts = _attribute_parts(obj.attributes)
    if obj.at is not None:
        parts.append("at " + " ".join(values.length(v) for v in obj.at))
    if obj.yaw is not None:
        parts.append("yaw " + values.angle(obj.yaw))
    parts += [" ".join([r.relation, *r.supporters]) for r in relations]
    return GAP.join(parts)


def _blocks(objects: list[SceneObject]) -> list[list[SceneObject]]:
    blocks: list[list[SceneObject]] = []
    for i, obj in enumerate(objects):
        if i == 0 or obj.blank_before:
            blocks.append([])
        blocks[-1].append(obj)
    return blocks


def _object_lines(ir: SceneIR) -> list[str]:
    by_dependent: dict[str, list[Relation]] = {}
    for r in ir.relations:
        by_dependent.setdefault(r.dependent, []).append(r)
    lines: list[str] = []
    for n, block in enumerate(_blocks(ir.objects)):
        if n:
            lines.append("")
        rows = [(head(o), body(o, by_dependent.pop(o.id, [])), o) for o in block]
        width = min(HEAD_CAP, max((len(h) for h, b, _ in rows if b), default=0))
        for h, b, obj in rows:
            lines += [_comment(c) for c in obj.comments_before]
            text = (h.ljust(width) + GAP + b) if b else h
            if obj.comment is not None:
                text += GAP + _comment(obj.comment)
            lines.append(text)
    return lines
