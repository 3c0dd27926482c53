"""English front end: the room (docs/architecture.md §13) — room nouns, their size, the room's parts, doors and windows.

Runs on each sentence's words before the relation phrases are matched, and annotates them:

* a room noun ("bedroom", "hotel room", "in the bar") heads a noun phrase that sets the room: its
  head word gets `part = "room"`, so the phrase is no object and "in the bedroom" gives no relation;
* a room part ("the wall", "the back wall", "the far left corner", "the ceiling") heads a phrase
  whose head word gets its part id (`wall_back`, `corner_back_left`, …): a supporter, never an object;
* the room's size ("a 5 by 4 metre room", "five metres wide and four deep", "a small kitchen") is
  read and its words removed, so "metres" is no object and "by" no relation;
* a door or window that is not part of something else ("the door of the house", "a house with a
  bench in front of the door": a building's "with" named before it) makes a room.

`mark_mounting` reads "hangs from the ceiling" and "mounted to the wall" as `on`; `finish` writes
the room into the IR. The room kinds and their sizes are the catalog's (`catalog/rooms.py`).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

from ..catalog import lookup
from ..catalog.rooms import INDEX, LONGEST, default_dims, room_kind, sized
from ..diagnostics import Sink
from ..ir import ROOM_PARTS, WALLS, Room, SceneIR, Span
from ..relations import Registry
from . import lexicon as lx
from .phrases import RelationMark
from .retag import counted_compound
from .tokens import Sentence, Word, make_span

PART_NOUNS = {
    "wall": "wall",
    "walls": "wall",
    "corner": "corner",
    "corners": "corner",
    "ceiling": "ceiling",
    "ceilings": "ceiling",
    "floor": "floor",
    "floors": "floor",
}
# The side word "the opposite wall" maps to: a reading of the text before, not a fixed side.
ACROSS = "across"
# Side words of a wall or corner, in the viewer's frame: the far wall is the one the viewer faces.
# The keys are English adjectives of a wall ("the opposite wall", "the facing wall"), not relations.
SIDE_WORDS = {
    "back": "back",
    "far": "back",
    "rear": "back",
    "opposite": ACROSS,  # English adjective: the wall across from the one named last (`_part_id`), else the back
    "facing": "back",  # English adjective: "the facing wall" is the one the viewer faces
    "end": "back",
    "front": "front",
    "near": "front",
    "nearest": "front",
    "entrance": "front",
    "left": "left",
    "lefthand": "left",
    "right": "right",
    "righthand": "right",
}
# "the opposite wall": the side across from the wall named last.
OPPOSITE_SIDE = {"wall_back": "front", "wall_front": "back", "wall_left": "right", "wall_right": "left"}
_SIDE_GLUE = frozenset({"hand", "-", "side"})  # "left-hand wall", "right side wall"
# After the one-word phrases of the relation that holds things inside ("in the bar", "inside the
# shop") or after "the corner of" a building is a room (but "in front of the garage" is beside it).
_INSIDE_SUPPORT = "inside"
_INSIDE_OF = frozenset(PART_NOUNS) | {"middle", "centre", "center", "inside", "interior"}
_NP_WORDS = frozenset({"DET", "ADJ", "NUM", "NOUN", "PROPN"})
# The first words of the room nouns ("children" of "children's room"), to skip the other words fast.
_FIRST_WORDS = frozenset(re.match(r"\w+", name).group() for name in INDEX)
# The supports of a thing held by its supporter ("a door in the wall", "a lamp on the desk"): such a
# door or window belongs to something, and what is held there is no second placing of the clause.
_HELD = ("top", "inside")
# English words, not relation names: "the wall on / to / at the left"; "5 by 4 metres in size".
_SIDE_PREPOSITIONS = frozenset("on to at in".split())
_SIDES_AFTER = {"left": "left", "right": "right", "back": "back", "front": "front"}
_SIDES_AFTER |= {"background": "back", "foreground": "front"}  # "the wall in the background"
_SIDED = frozenset({"wall", "corner"})  # the parts a side phrase after them names one of
_SIZE_TAIL = tuple("in size large big".split())

# Verbs whose "from" / "to" means `on`: "hangs from the ceiling", "mounted to the wall".
_MOUNT_VERBS = {
    "from": frozenset({"hang", "suspend", "dangle", "swing", "hung"}),
    "to": frozenset(
        {
            "mount",
            "attach",
            "fix",
            "fasten",
            "nail",
            "pin",
            "screw",
            "tape",
            "glue",
            "bolt",
            "stick",
            "affix",
            "hang",
            "clip",
            "tack",
        }
    ),
}
_OPENINGS = frozenset({"door", "window"})  # catalog kinds that make a room when they belong to nothing else

# ── lengths ───────────────────────────────────────────────────────────────────────────────────
_UNITS = {
    "m": 1.0,
    "metre": 1.0,
    "metres": 1.0,
    "meter": 1.0,
    "meters": 1.0,
    "cm": 0.01,
    "centimetre": 0.01,
    "centimetres": 0.01,
    "centimeter": 0.01,
    "centimeters": 0.01,
    "mm": 0.001,
    "ft": 0.3048,
    "foot": 0.3048,
    "feet": 0.3048,
    "'": 0.3048,
    "yard": 0.9144,
    "yards": 0.9144,
}
_AXES = {
    "wide": 0,
    "width": 0,
    "across": 0,
    "broad": 0,
    "deep": 1,
    "depth": 1,
    "long": 1,
    "length": 1,
    "high": 2,
    "tall": 2,
    "height": 2,
}
_BY = frozenset({"by", "x", "×", "*", "times"})
_SQUARE = frozenset({"square", "sq", "sq.", "m2", "m²", "sqm"})
_MEASURE_WORDS = frozenset(lx.NUMBER_WORDS) - {"a", "an", "single"}  # the number words `_number` reads
_GLUED = re.compile(r"^(\d+(?:[.,]\d+)?)(m|cm|mm|ft|')?(?:[x×](\d+(?:[.,]\d+)?)(m|cm|mm|ft|')?)?$")


@dataclass
class _Measure:
    """A size said in one sentence: the token indices it covers and the lengths per axis."""

    tokens: list[int]
    dims: dict[int, float] = field(default_factory=dict)  # axis (0 W, 1 D, 2 H) -> metres
    area: float | None = None


@dataclass
class RoomReader:
    """What the text says about its room, sentence by sentence; one per `extract` call."""

    sink: Sink
    registry: Registry
    noun: str | None = None
    span: Span | None = None
    comment: str | None = None
    size_words: list[str] = field(default_factory=list)
    dims: dict[int, float] = field(default_factory=dict)
    area: float | None = None
    buildings: bool = False  # the text names a building that is not the room (`_openings`)
    free_openings: set[int] = field(default_factory=set)  # start offsets of door/window words of no owner
    _last_only_room: bool = False  # the previous sentence named the room and nothing else ("It is 4 m wide")
    last_wall: str | None = None  # the last wall the text named by its side ("the left wall"): `_part_id`

    # ── one sentence ──────────────────────────────────────────────────────────────────────────
    def read(self, sentence: Sentence) -> None:
        """Annotate the room nouns and parts of one sentence and take out the words of its size."""
        words = sentence.words
        self._split_glued(words)
        _merge_hands(words)
        rooms = self._room_nouns(words, sentence)
        said = []  # "the wall in the background": the side phrase names the wall, it places nothing
        for k in self._part_heads(words):
            words[k].part = self._part_id(words, k)
            if words[k].part in WALLS:
                self.last_wall = words[k].part
            if words[k].part not in ("wall", "corner") and PART_NOUNS[words[k].lower] in _SIDED:
                said += _side_phrase_after(words, k)[1]
        if said:
            _remove(words, said)
        self._openings(words)
        if self._last_only_room:  # "A bedroom. It is 4 m wide; in it stands a bed": "it" is the room
            for w in words:
                if w.is_nounish:
                    break  # "… the bed, and a lamp is to its left": the bed's
                if w.lower == "it" and w.pos == "PRON":
                    w.part = "room"
        measures = [m for m in _measures(words) if self._owner_is_room(words, m)]
        for m in measures:
            self.dims.update(m.dims)
            self.area = m.area if m.area is not None else self.area
        if measures:
            _remove(words, sorted({k for m in measures for k in m.tokens}))
        self._last_only_room = bool(rooms) and not any(w.is_nounish and w.part != "room" for w in words)

    def _room_nouns(self, words: list[Word], sentence: Sentence) -> list[int]:
        found = []
        k = 0
        while k < len(words):
            w = words[k]
            lemma = w.lemma.lower()
            if w.lower not in _FIRST_WORDS and lemma not in _FIRST_WORDS and not _names_building(w):
                k += 1  # starts no room noun and is no building (most words): `_room_name_at` is 0
                continue
            n = _room_name_at(words, k)
            if n == 0 and not _names_building(w):
                k += 1
                continue
            head = k + max(n, 1) - 1
            name = _joined(words[k : head + 1])
            kind = room_kind(name)
            building = kind is None or kind.building  # a building the catalog has no room kind for
            building = building or _compound_building(words, k, name)
            if (
                (_heads_phrase(words, head) or _names_part_of_it(words, head))
                and (
                    not building
                    or _after_inside(words, k, self._inside_words(), self._top_words())
                    or _holds_things(words, head)
                    or _furnished_with(words, head)
                    or _furnished_by_its_walls(words, head)
                )
                and (name != "room" or _determined(words, k))
            ):
                words[head].part = "room"
                found.append(head)
                self._set_room(name, words, k, head, sentence)
            k = head + 1
        return found

    def _inside_words(self) -> frozenset[str]:
        return self._one_words(_INSIDE_SUPPORT)

    def _top_words(self) -> frozenset[str]:
        return self._one_words("top")

    def _one_words(self, support: str) -> frozenset[str]:
        """The one-word phrases of the relation that holds its dependent `support` (inside, top)."""
        spec = self.registry.supporting(support)
        return frozenset(p for p in (spec.phrases if spec is not None else ()) if " " not in p)

    def _set_room(self, name: str, words: list[Word], first: int, head: int, sentence: Sentence) -> None:
        noun = lx.singular(name) if words[head].tag in ("NNS", "NNPS") else name
        span = make_span(words[first].start, words[head].end)
        if self.noun is None or (self.noun == "room" and noun != "room"):
            self.noun, self.span, self.comment = noun, span, sentence.comment
        elif noun not in ("room", self.noun) and room_kind(noun) is not room_kind(self.noun):
            self.sink.warning(
                f"a second room, '{noun}': a scene has one room, so everything is placed in the {self.noun}",
                span,
                code="nlp-second-room",
            )
            return
        self.size_words += [w.lower for w in _premodifiers(words, first)] + [w.lower for w in words[first:head]]

    def _part_heads(self, words: list[Word]) -> list[int]:
        return [
            k
            for k, w in enumerate(words)
            if w.lower in PART_NOUNS
            and w.is_nounish
            and _heads_phrase(words, k)
            and not any(
                m.is_nounish
                and m.part != "room"
                and m.lower not in SIDE_WORDS
                and m.lower not in _SIDE_GLUE
                and not lx.material_of(m.lower)
                for m in _premodifiers(words, k)
            )
        ]

    def _part_id(self, words: list[Word], k: int) -> str:
        """`wall_back` for "the far wall", `corner_front_left` for "the front left corner".

        Two readings depend on what the text said before (docs/scene-language.md, Rooms): "the
        opposite wall" is the wall across from the wall named last ("a door in the left wall …
        against the opposite wall" is `wall_right`), the back wall when none was named; "the left
        corner" is the left corner on the side of the back or front wall named last, else the back
        one (the viewer faces it): `corner_back_left`, after "the front wall" `corner_front_left`."""
        base = PART_NOUNS[words[k].lower]
        sides = {SIDE_WORDS[m.lower] for m in _premodifiers(words, k) if m.lower in SIDE_WORDS}
        sides |= _sides_after(words, k)
        if ACROSS in sides:
            sides.discard(ACROSS)
            if base == "wall" and not sides:
                sides.add(OPPOSITE_SIDE.get(self.last_wall, "back"))
        lr = next((s for s in ("left", "right") if s in sides), None)
        bf = next((s for s in ("back", "front") if s in sides), None)
        if base == "wall":
            side = lr or bf
            return f"wall_{side}" if side else "wall"
        if base == "corner":
            if lr:
                last = self.last_wall if self.last_wall in ("wall_back", "wall_front") else "wall_back"
                return f"corner_{bf or last.removeprefix('wall_')}_{lr}"
            if bf and _side_phrase_after(words, k)[1]:
                # "a corner at the back of the room": one of the back corners; the one by the side
                # wall named last, else the left one (the reading order of the viewer's frame)
                last = self.last_wall if self.last_wall in ("wall_left", "wall_right") else "wall_left"
                return f"corner_{bf}_{last.removeprefix('wall_')}"
            return "corner"
        return base

    def _openings(self, words: list[Word]) -> None:
        """Door and window words that belong to nothing else: "the door of the house", "the car's
        window", "a garage door" belong to the house, the car, the garage."""
        for k, w in enumerate(words):
            if w.is_nounish and w.part is None and _heads_phrase(words, k) and lx.reads_as_building(w.lemma.lower()):
                self.buildings = True  # "shutters on the windows of yellow houses": an outdoor scene
            if not (w.is_nounish and _heads_phrase(words, k) and _opening_kind(w)):
                continue
            owner = _owner_after(words, k) or _possessor(words, k) or _compound_owner(words, k) or _with_owner(words, k)
            if owner is None:
                self.free_openings.add(_word_start(words, k))

    def _owner_is_room(self, words: list[Word], m: _Measure) -> bool:
        """A size before a noun is that noun's ("a 2 m tall wardrobe", "a 5 by 4 metre room");
        after the verb, the subject's ("the kitchen is 4 m wide", "the ceiling is 3 m high")."""
        last = max(m.tokens)
        after = next((w for w in words[last + 1 :] if w.is_nounish), None)
        if after is not None and all(x.pos in ("ADJ", "NOUN", "PROPN") for x in words[last + 1 : after.i]):
            return after.part == "room" or (after.part == "ceiling" and set(m.dims) == {2})
        before = next((w for w in reversed(words[: min(m.tokens)]) if w.is_nounish or w.part == "room"), None)
        if before is not None and before.part == "ceiling":
            return set(m.dims) <= {2}  # "the ceiling is 3 m high": the room's height
        return before is not None and before.part == "room"

    @staticmethod
    def _split_glued(words: list[Word]) -> None:
        """ "5m" and "4x3m" are tokens spaCy may keep whole: their numbers and units are read by
        `_measures`, which sees the token text, so nothing is rebuilt here but the tags."""
        for w in words:
            # `_GLUED` starts with a digit: the other words are answered without the expression
            if w.lower[:1].isdigit() and _GLUED.match(w.lower) and not w.lower.isdigit():
                w.pos, w.tag = "NUM", "CD"

    # ── after the relation phrases ────────────────────────────────────────────────────────────
    def mark_mounting(self, words: list[Word], marks: list[RelationMark], registry: Registry) -> list[RelationMark]:
        """ "hangs from the ceiling", "a TV mounted to the wall": the `from` / `to` of such a verb
        is the relation that holds a thing on a top (`on`)."""
        spec = registry.supporting("top")
        if spec is None:
            return marks
        name = spec.name
        added = []
        for k, w in enumerate(words):
            verbs = _MOUNT_VERBS.get(w.lower)
            if verbs is None or w.relation is not None or k + 1 >= len(words):
                continue
            head = words[w.head] if 0 <= w.head < len(words) else None
            if head is not None and head.lemma.lower() in verbs or (k > 0 and words[k - 1].lemma.lower() in verbs):
                w.relation, w.pos, w.phrase_start = name, "ADP", True
                added.append(RelationMark(k, k, name, w.span))
        return sorted(marks + added, key=lambda m: m.first) if added else marks

    # ── the whole text ────────────────────────────────────────────────────────────────────────
    def finish(self, ir: SceneIR) -> SceneIR:
        """The IR with the room the text described, and "a window in the wall" read as on it."""
        on_top = self.registry.supporting("top")
        for r in ir.relations:
            if (
                on_top is not None
                and self._support(r.relation) == "inside"
                and len(r.supporters) == 1
                and r.supporters[0] in WALLS + ("wall", "ceiling", "floor")
            ):
                r.relation = on_top.name  # a window *in* the wall is set into it: on it (docs/architecture.md §13)
        if self.noun is not None:
            ir.room = Room(noun=self.noun, dims=self._dims(), comment=self.comment, source=self.span)
        elif ir.room is None and self._has_free_opening(ir):
            ir.room = Room(
                source=next(o.source for o in ir.objects if o.source and o.source.start in self.free_openings)
            )
        elif ir.room is not None and self.dims:
            ir.room = Room(dims=self._dims(), source=ir.room.source)
        return ir

    def _dims(self) -> tuple[float, float, float] | None:
        noun = self.noun or "room"
        if not self.dims and self.area is None:
            return sized(noun, self.size_words)
        w, d, h = default_dims(noun)
        if self.area is not None and not ({0, 1} & set(self.dims)):
            w, d = math.sqrt(self.area * w / d), math.sqrt(self.area * d / w)
        got = [self.dims.get(0, w), self.dims.get(1, d), self.dims.get(2, h)]
        if self.area is not None and len({0, 1} & set(self.dims)) == 1:
            axis = 0 if 0 in self.dims else 1
            got[1 - axis] = self.area / got[axis]
        return tuple(round(v, 3) for v in got)

    def _support(self, name: str) -> str | None:
        return getattr(self.registry.get(name), "support", None)

    def _has_free_opening(self, ir: SceneIR) -> bool:
        held = {
            r.dependent
            for r in ir.relations
            if self._support(r.relation) in _HELD and not all(s in ROOM_PARTS for s in r.supporters)
        }
        if self.buildings or any(lx.reads_as_building(o.noun) for o in ir.objects):
            # "an alley with yellow houses and shutters on the windows": the windows and doors of
            # an outdoor scene with buildings in it are the buildings', no room's
            return False
        return any(
            o.source is not None and o.source.start in self.free_openings and o.id not in held for o in ir.objects
        )


# ── helpers on words ──────────────────────────────────────────────────────────────────────────


def _joined(words: list[Word]) -> str:
    """The lower-case text of a run of words, the last as its lemma ("hotel rooms" → "hotel room")."""
    texts = [w.lower for w in words[:-1]] + [words[-1].lemma.lower() if words[-1].is_nounish else words[-1].lower]
    out = ""
    for t in texts:
        out += t if (t.startswith("'") or not out) else " " + t
    return out


def _room_name_at(words: list[Word], k: int) -> int:
    """How many words from k name a room kind (the longest), 0 if none."""
    if words[k].lower not in _FIRST_WORDS and words[k].lemma.lower() not in _FIRST_WORDS:
        return 0  # no room noun starts with this word: most words, answered without joining runs
    for n in range(min(LONGEST + 1, len(words) - k), 0, -1):
        run = words[k : k + n]
        if run[-1].is_nounish and room_kind(_joined(run)) is not None:
            return n
    return 0


def _compound_building(words: list[Word], k: int, name: str) -> bool:
    """ "a town hall", "the guild hall": the noun before the room noun at k makes a compound that
    WordNet reads as a building, not a room kind of the catalog: a building to stand in front of,
    a room only once it is entered or holds things, like any building."""
    if k == 0 or not words[k - 1].is_nounish or words[k - 1].part is not None:
        return False
    compound = f"{words[k - 1].lower} {name}"
    return room_kind(compound) is None and lx.reads_as_building(compound)


def _names_building(w: Word) -> bool:
    """ "the warehouse", "the barn": a building (lexicon), a room once it is entered or holds things."""
    if not (w.is_nounish and w.part is None):
        return False
    lemma = w.lemma.lower()
    return lx.is_building(lemma) or lx.is_establishment(lemma)


def _holds_things(words: list[Word], k: int) -> bool:
    """ "The warehouse has a large shelf", "the barn contains bales": the building at k is the
    subject of a holding verb, so what it holds is inside it: it is the scene's room."""
    if _premodifiers(words, k) and k - len(_premodifiers(words, k)) > 0:
        before = words[k - len(_premodifiers(words, k)) - 1]
        if before.pos == "ADP":
            return False  # "beside the barn has …" is no subject
    j = k + 1
    while j < len(words) and (words[j].pos in ("AUX", "ADV", "PART") or words[j].dep == "aux"):
        j += 1
    return (
        j < len(words)
        and j + 1 < len(words)
        and words[j].is_verbish
        and words[j].lemma.lower() in lx.HOLDING_VERBS
        and any(w.is_nounish for w in words[j + 1 :])
    )


def _furnished_with(words: list[Word], k: int) -> bool:
    """ "A school with a big blackboard", "a bar with a long counter": the building at k, named as a
    thing (no landmark: "in front of a school with …" stands by it), comes with what only a room's
    walls hold — a thing mounted on a wall or one that backs onto a wall (docs/architecture.md
    §13) — and nothing says where that is: the text looks inside the building, its room."""
    mods = _premodifiers(words, k)
    at = k - len(mods) - 1
    if (at >= 0 and words[at].pos == "ADP") or k + 2 >= len(words) or words[k + 1].lower != "with":
        return False
    j = k + 2
    while j < len(words) and not words[j].is_nounish and words[j].pos in _NP_WORDS:
        j += 1
    while j + 1 < len(words) and words[j + 1].is_nounish:
        j += 1  # the head of a compound: "a chalk board"
    if j >= len(words) or not words[j].is_nounish:
        return False
    if j + 1 < len(words) and words[j + 1].pos == "ADP":
        return False  # "a school with a blackboard in front of it": placed where it stands
    kind = lx.kind_like(words[j].lemma.lower())
    return kind is not None and (kind.wall_mount or kind.backs_to_wall)


def _furnished_by_its_walls(words: list[Word], k: int) -> bool:
    """ "A restaurant with round tables and a bar along the back wall", "a bookshop with shelves
    along the walls", "a shop with a mirror on the right wall": the building at k, named as a thing
    (no landmark), comes with things the same clause places against a part of a room (a wall, a
    corner, the ceiling, the floor: the object of a preposition, not "with white walls"): the
    text is inside the building, its room, not looking at it in a room (docs/architecture.md §13)."""
    mods = _premodifiers(words, k)
    at = k - len(mods) - 1
    if (at >= 0 and words[at].pos == "ADP") or k + 2 >= len(words) or words[k + 1].lower != "with":
        return False
    for j in range(k + 2, len(words)):
        w = words[j]
        if w.tag in ("VBZ", "VBP", "VBD") or w.lower in (";", "."):
            return False  # a clause of its own: what it places is its own
        if w.lower not in PART_NOUNS or not w.is_nounish or not _heads_phrase(words, j):
            continue
        b = j - len(_premodifiers(words, j)) - 1
        if b > k + 1 and (words[b].pos == "ADP" or words[b].tag == "IN") and words[b].lower not in ("of", "with"):
            return True
    return False


def _heads_phrase(words: list[Word], k: int) -> bool:
    """The word ends its noun phrase: "the kitchen" and "the kitchen's door", not "the kitchen table"."""
    if k + 1 >= len(words):
        return True
    nxt = words[k + 1]
    if nxt.tag == "POS":
        return True
    return not (nxt.is_nounish or nxt.text == "-") or (
        nxt.lower in lx.POSITION_VERBS and not counted_compound(words, k + 1)
    )


def _names_part_of_it(words: list[Word], k: int) -> bool:
    """ "the kitchen wall", "the bathroom window": a room noun before one of its parts names the room."""
    nxt = words[k + 1] if k + 1 < len(words) else None
    return nxt is not None and (nxt.lower in PART_NOUNS or nxt.lemma.lower() in _OPENINGS)


def _premodifiers(words: list[Word], k: int) -> list[Word]:
    """The words of the noun phrase before its head at k: determiners, numbers, adjectives, compounds."""
    j = k
    while j > 0:
        w = words[j - 1]
        if not (
            w.pos in _NP_WORDS
            or w.tag in ("PRP$", "DT")
            or w.lower in SIDE_WORDS
            or w.text == "-"
            or w.lower in _SIDE_GLUE
        ):
            break
        if w.relation is not None:
            break
        j -= 1
        if w.pos == "DET" or w.tag in ("PRP$", "DT"):
            break  # the determiner opens the phrase
    return words[j:k]


def _after_inside(words: list[Word], k: int, inside: frozenset[str], top: frozenset[str] = frozenset()) -> bool:
    mods = _premodifiers(words, k)
    at = k - len(mods) - 1
    if at >= 1 and words[at].lower == "of":
        part = at - 1
        if words[part].lower not in _INSIDE_OF:
            return False
        if PART_NOUNS.get(words[part].lower) in _SIDED:
            # "a bench at the corner of the church", "a ladder against the wall of the barn": a
            # corner or a wall a building also has outside; inside it only after an inside phrase
            # ("in the corner of the barn") or "on" ("a poster on the wall of the shed")
            before = part - len(_premodifiers(words, part)) - 1
            if before >= 0 and (words[before].pos == "ADP" or words[before].tag == "IN"):
                return words[before].lower in inside or words[before].lower in top
        return True
    return at >= 0 and words[at].lower in inside


def _determined(words: list[Word], k: int) -> bool:
    """ "a room", "the room", "my room", "a large room"; not "there is room for"."""
    return bool(_premodifiers(words, k))


def _sides_after(words: list[Word], k: int) -> set[str]:
    side, _ = _side_phrase_after(words, k)
    return {side} if side else set()


def _side_phrase_after(words: list[Word], k: int) -> tuple[str | None, list[int]]:
    """The side and the word indices of "on the left", "to the right", "in the background" after
    the part word at k: "the wall on the left", "a corner at the back of the room" (without "of"
    but that of the room, which makes a relation: "the wall at the back of the house")."""
    run = [w.lower for w in words[k + 1 : k + 5]]
    if len(run) < 3 or run[0] not in _SIDE_PREPOSITIONS or run[1] not in ("the", "your", "its"):
        return None, []
    if run[2] not in _SIDES_AFTER:
        return None, []
    end = k + 4
    if len(run) >= 4 and run[3] == "of":
        room = next((j for j in range(k + 5, min(k + 8, len(words))) if words[j].part == "room"), None)
        if room is None or not all(words[j].pos == "DET" for j in range(k + 5, room)):
            return None, []
        end = room + 1
    return _SIDES_AFTER[run[2]], list(range(k + 1, end))


def _opening_kind(w: Word) -> bool:
    kind, _ = lookup(w.lemma.lower())
    return kind in _OPENINGS


def _word_start(words: list[Word], k: int) -> int:
    """Where the written word of token k starts: "glass-window" (one noun) at "glass"."""
    while k >= 2 and words[k - 1].text == "-" and not words[k - 1].space_after and not words[k - 2].space_after:
        k -= 2
    return words[k].start


def _owner_after(words: list[Word], k: int) -> Word | None:
    """ "the door of the house", "the door of the shop": the building (a room owns nothing: "the
    door of the kitchen"; a building that is a room kind too owns it unless it is the room)."""
    if k + 1 < len(words) and words[k + 1].lower == "of":
        for w in words[k + 2 : k + 7]:
            if w.is_nounish and _heads_phrase(words, w.i):
                kind = room_kind(w.lemma.lower())
                return None if w.part == "room" or (kind is not None and not kind.building) else w
    return None


def _with_owner(words: list[Word], k: int) -> Word | None:
    """ "a house with a bench in front of the door", "a church with a clock above the entrance":
    a door or window named after the "with" of a building (not a room noun) is that building's."""
    from .holding import is_building_kind

    at = next((j for j in range(k - 1, 0, -1) if words[j].lower == "with"), None)
    if at is None:
        return None
    head = words[words[at].head] if 0 <= words[at].head < len(words) else None
    if head is not None and head.is_nounish and not is_building_kind(head.lemma.lower()):
        head = _owner_after(words, head.i) or head  # "the facade of a church with a clock above the door"
    if head is None or not head.is_nounish or head.part is not None or room_kind(head.lemma.lower()) is not None:
        return None
    return head if is_building_kind(head.lemma.lower()) else None


def _possessor(words: list[Word], k: int) -> Word | None:
    for w in _premodifiers(words, k):
        if w.tag == "POS" and w.i > 0:
            owner = words[w.i - 1]
            return None if owner.part == "room" else owner
    mods = _premodifiers(words, k)
    at = k - len(mods) - 1
    if at >= 1 and words[at].tag == "POS" and words[at - 1].part != "room":
        return words[at - 1]
    return None


def _compound_owner(words: list[Word], k: int) -> Word | None:
    """ "a car door", "the garage door": a building or a thing that is not a room noun."""
    if k == 0 or not words[k - 1].is_nounish:
        return None
    mod = words[k - 1]
    if room_kind(mod.lemma.lower()) is not None and not room_kind(mod.lemma.lower()).building:
        return None  # "the kitchen door", "the bathroom window": the room's own
    if mod.lower in SIDE_WORDS or mod.lower in ("glass", "wooden", "sliding", "french", "patio", "bay", "screen"):
        return None
    return mod


def _merge_hands(words: list[Word]) -> None:
    """ "the right-hand wall" → "the right wall" (the noun-phrase reader stops at the hyphen)."""
    drop = [
        k
        for k in range(1, len(words) - 2)
        if words[k].text == "-"
        and words[k - 1].lower in ("left", "right")
        and words[k + 1].lower == "hand"
        and words[k + 2].lower in PART_NOUNS
    ]
    if drop:
        _remove(words, [i for k in drop for i in (k, k + 1)])


def _remove(words: list[Word], drop: list[int]) -> None:
    """Take the words at `drop` out of the sentence, re-indexing the rest (heads kept where they can be)."""
    gone = set(drop)
    remap = {}
    out = []
    for w in words:
        if w.i in gone:
            continue
        remap[w.i] = len(out)
        out.append(w)
    for n, w in enumerate(out):
        w.head = remap.get(w.head, n)
        w.i = n
    words[:] = out


# ── reading sizes ─────────────────────────────────────────────────────────────────────────────


def _number(words: list[Word], k: int) -> tuple[float, int] | None:
    """(value, words used) of a number at k: "5", "4.5", "2,5", "five", "four and a half"."""
    w = words[k]
    m = _GLUED.match(w.lower)
    if m is not None and m.group(2) is None and m.group(3) is None:
        value = float(m.group(1).replace(",", "."))
    elif w.lower in lx.NUMBER_WORDS and w.lower not in ("a", "an", "single"):
        value = float(lx.NUMBER_WORDS[w.lower])
    else:
        return None
    used = 1
    rest = [x.lower for x in words[k + 1 : k + 4]]
    if rest[:3] == ["and", "a", "half"]:
        value, used = value + 0.5, 4
    return value, used


def _unit(words: list[Word], k: int) -> tuple[float, int] | None:
    if k >= len(words):
        return None
    text = words[k].lower.rstrip(".") if words[k].lower != "." else "."
    if text in _UNITS:
        return _UNITS[text], 1
    if text in _SQUARE:
        return None
    return None


def _length(words: list[Word], k: int) -> tuple[float, float | None, int] | None:
    """(number, unit factor or None, words used) of "5", "5 m", "5m", "5 metres"."""
    m = _GLUED.match(words[k].lower)
    if m is not None and m.group(2) is not None and m.group(3) is None:
        return float(m.group(1).replace(",", ".")), _UNITS[m.group(2)], 1
    num = _number(words, k)
    if num is None:
        return None
    value, used = num
    unit = _unit(words, k + used)
    if unit is not None:
        return value, unit[0], used + unit[1]
    if k + used < len(words) and words[k + used].text == "-":  # "5-metre"
        unit = _unit(words, k + used + 1)
        if unit is not None:
            return value, unit[0], used + 1 + unit[1]
    return value, None, used


def _measures(words: list[Word]) -> list[_Measure]:
    """Every size said in the sentence: "5 by 4 metres", "4m x 3m", "five metres wide and four deep",
    "12 square metres", "3 metres high"."""
    out, k = [], 0
    while k < len(words):
        lower = words[k].lower
        # a size starts with a numeral or a number word (`_GLUED`, `_number`; not "a", "an", "single",
        # which `_number` does not read): skip the rest unread
        m = _measure_at(words, k) if lower[:1].isdigit() or lower in _MEASURE_WORDS else None
        if m is None:
            k += 1
            continue
        out.append(m)
        k = max(m.tokens) + 1
    return out


def _measure_at(words: list[Word], k: int) -> _Measure | None:
    glued = _GLUED.match(words[k].lower)
    if glued is not None and glued.group(3) is not None:  # "4x3m"
        unit = _UNITS.get(glued.group(4) or glued.group(2) or "", None)
        used, unit2 = 1, _unit(words, k + 1)
        unit = unit or (unit2[0] if unit2 else None)
        if unit is None:
            return None
        m = _Measure(list(range(k, k + used + (1 if unit2 else 0))))
        m.dims = {0: float(glued.group(1).replace(",", ".")) * unit, 1: float(glued.group(3).replace(",", ".")) * unit}
        return m
    first = _length(words, k)
    if first is None:
        return None
    values, units, j = [first[0]], [first[1]], k + first[2]
    while j < len(words) and words[j].lower in _BY and len(values) < 3:
        nxt = _length(words, j + 1) if j + 1 < len(words) else None
        if nxt is None:
            break
        values.append(nxt[0])
        units.append(nxt[1])
        j = j + 1 + nxt[2]
    if len(values) >= 2:  # "5 by 4 metres", "5m x 4m x 2.5m": width, depth (height)
        unit = next((u for u in reversed(units) if u is not None), None)
        if unit is None:
            return None
        m = _Measure(list(range(k, j)))
        m.dims = {axis: v * (u or unit) for axis, (v, u) in enumerate(zip(values, units))}
        _eat(words, m, j, _SIZE_TAIL)
        return m
    if j < len(words) and words[j].lower in _SQUARE:  # "12 square metres", "20 m2"
        unit = _unit(words, j + 1)
        factor = unit[0] if unit else (1.0 if words[j].lower in ("m2", "m²", "sqm") else None)
        if factor is None:
            return None
        m = _Measure(list(range(k, j + 1 + (1 if unit else 0))))
        m.area = first[0] * factor * factor
        return m
    return _axis_measures(words, k)


def _axis_measures(words: list[Word], k: int) -> _Measure | None:
    """ "five metres wide and four (metres) deep", "4 m wide, 3 m long and 2.5 m high"."""
    m, j, unit = _Measure([]), k, None
    while j < len(words):
        got = _length(words, j)
        if got is None:
            break
        value, factor, used = got
        axis_at = j + used
        if axis_at >= len(words) or words[axis_at].lower not in _AXES:
            break
        unit = factor or unit
        if unit is None:
            return None if not m.dims else m
        m.dims[_AXES[words[axis_at].lower]] = value * unit
        m.tokens += list(range(j, axis_at + 1))
        j = axis_at + 1
        if j < len(words) and words[j].lower in (",", "and") and j + 1 < len(words) and _length(words, j + 1):
            nxt = _length(words, j + 1)
            if j + 1 + nxt[2] < len(words) and words[j + 1 + nxt[2]].lower in _AXES:
                m.tokens.append(j)
                j += 1
                if j < len(words) and words[j].lower == "and":
                    m.tokens.append(j)
                    j += 1
                continue
        break
    return m if m.dims else None


def _eat(words: list[Word], m: _Measure, j: int, tail: tuple[str, ...]) -> None:
    """Words that only finish the size ("5 by 4 metres in size") go with it."""
    while j < len(words) and words[j].lower in tail:
        m.tokens.append(j)
        j += 1


# ── stacked relation phrases ──────────────────────────────────────────────────────────────────


def places_dependent(first, second, registry: Registry) -> bool:
    """Whether a relation phrase right after another's supporter places the clause's dependent
    rather than that supporter. "books on the shelf above the desk": the shelf is above the desk;
    but "a picture on the wall above the bed" (a room part is placed by nothing) and "a mirror
    above the sink on the wall" (what is above a thing does not rest on it) are the picture's and
    the mirror's. `first`, `second`: the two RelationPosi."""
    if any(s.part for s in first.supporters):
        return True
    return any(s.part for s in second.supporters) and getattr(registry.get(first.name), "support", None) not in _HELD
