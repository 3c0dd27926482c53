"""Stage catalog: the room kinds — what a room noun is and its typical interior size (docs/architecture.md §13).

The English front end reads a room noun ("a small kitchen") into the IR's `room`; the layout
asks `room_dims` for the size of a room whose text gave none. Sizes are interiors, width (x,
wall to wall as the viewer sees it) × depth (y, towards the back wall) × height (z), in metres,
typical of European homes, hotels and schools (Neufert, Architects' Data; UK DfE Building
Bulletin 103 for classrooms). No heavy imports: `avdtc check` reads this table.
"""

from __future__ import annotations

from dataclasses import dataclass

NEUFERT = "Neufert, Architects' Data (room sizes)"
BB103 = "DfE Building Bulletin 103 (classroom areas)"
HOTEL = "hotel design guides typical (standard double room)"


@dataclass(frozen=True)
class RoomKind:
    """One room kind: its noun, interior size, other nouns for it, and whether it is a building
    as well (a bar, a studio), which is a room only when something is in it ("in the bar")."""

    noun: str
    dims: tuple[float, float, float]
    synonyms: tuple[str, ...] = ()
    building: bool = False
    source: str = NEUFERT


def _r(noun: str, w: float, d: float, h: float, syn: str = "", building: bool = False, src: str = NEUFERT) -> RoomKind:
    return RoomKind(noun, (w, d, h), tuple(s.strip() for s in syn.split(",") if s.strip()), building, src)


ROOM_KINDS: tuple[RoomKind, ...] = (
    _r("room", 4.5, 4.0, 2.6),
    _r("bedroom", 4.0, 3.5, 2.6, "master bedroom, guest room, guest bedroom, spare room, bedchamber, sleeping room"),
    _r("nursery", 3.2, 3.0, 2.6, "children's room, kids room, kids' room, child's room, playroom, baby room"),
    _r(
        "living room",
        5.5,
        4.5,
        2.6,
        "lounge, sitting room, family room, drawing room, parlour, parlor, salon, front room, tv room",
    ),
    _r("dining room", 4.5, 3.8, 2.6, "breakfast room"),
    _r("kitchen", 4.0, 3.0, 2.6, "kitchenette, galley"),
    _r("bathroom", 3.0, 2.5, 2.5, "washroom, restroom, shower room, lavatory, powder room"),
    _r("laundry room", 2.5, 2.2, 2.5, "utility room, wash room"),
    _r("hotel room", 4.0, 5.0, 2.7, "guestroom, motel room, hotel bedroom, suite", src=HOTEL),
    _r("office", 4.0, 3.5, 2.7, "home office, study, workroom"),
    _r("meeting room", 6.0, 4.0, 2.7, "conference room, boardroom, board room"),
    _r("waiting room", 5.0, 4.0, 2.7, "reception room"),
    _r("classroom", 9.0, 7.0, 3.0, "class room, schoolroom, school room", src=BB103),
    # a school for the youngest: its group room, a room only when something is in it ("in the
    # kindergarten"), the building otherwise
    _r("kindergarten", 9.0, 7.0, 3.0, "preschool, nursery school, playschool", building=True, src=BB103),
    _r("hall", 5.0, 3.0, 2.7, "entrance hall, foyer, vestibule"),
    _r("hallway", 6.0, 1.8, 2.6, "corridor, landing"),
    _r("attic", 6.0, 4.0, 2.4, "loft, garret"),
    _r("basement", 6.0, 5.0, 2.3, "cellar"),
    _r("sunroom", 4.0, 3.5, 2.5, "conservatory"),
    _r("dormitory", 6.0, 4.0, 2.7, "dorm, dorm room"),
    _r("pantry", 2.0, 1.5, 2.5, "larder, storeroom, store room, storage room"),
    # Buildings that are a room as well when something is *in* them ("a man stands in the bar").
    _r("studio", 6.0, 5.0, 3.0, "atelier", building=True),
    _r("bar", 8.0, 6.0, 3.0, "pub, tavern", building=True),
    _r("cafe", 8.0, 6.0, 3.0, "café, coffee shop", building=True),
    _r("restaurant", 10.0, 8.0, 3.0, "diner", building=True),
    _r("shop", 8.0, 6.0, 3.0, "store, boutique", building=True),
    _r("library", 8.0, 6.0, 3.0, "reading room", building=True),
    _r("gym", 10.0, 8.0, 3.5, "gymnasium, fitness room", building=True),
    _r("garage", 3.0, 6.0, 2.5, "carport", building=True),
    _r("workshop", 6.0, 5.0, 3.0, "shed", building=True),
)

INDEX: dict[str, RoomKind] = {}
for _kind in ROOM_KINDS:
    for _name in (_kind.noun, *_kind.synonyms):
        INDEX.setdefault(_name, _kind)
LONGEST = max(len(name.split()) for name in INDEX)  # words in the longest room noun ("children's room")

# Size words of a room and the factors on (W, D, H): "a small kitchen", "a spacious living room".
SIZE_FACTORS: dict[str, tuple[float, float, float]] = {
    "tiny": (0.6, 0.6, 1.0),
    "cramped": (0.7, 0.7, 1.0),
    "small": (0.75, 0.75, 1.0),
    "little": (0.75, 0.75, 1.0),
    "compact": (0.8, 0.8, 1.0),
    "cosy": (0.85, 0.85, 1.0),
    "cozy": (0.85, 0.85, 1.0),
    "big": (1.3, 1.3, 1.0),
    "large": (1.3, 1.3, 1.0),
    "spacious": (1.35, 1.35, 1.05),
    "roomy": (1.3, 1.3, 1.0),
    "huge": (1.7, 1.7, 1.15),
    "enormous": (1.8, 1.8, 1.2),
    "vast": (1.8, 1.8, 1.2),
    "grand": (1.6, 1.6, 1.25),
    "narrow": (0.65, 1.0, 1.0),
    "wide": (1.3, 1.0, 1.0),
    "long": (1.0, 1.4, 1.0),
    "deep": (1.0, 1.3, 1.0),
    "high": (1.0, 1.0, 1.2),
    "lofty": (1.0, 1.0, 1.25),
    "low": (1.0, 1.0, 0.9),
}


def room_kind(noun: str) -> RoomKind | None:
    """The kind a room noun names ("lounge" → living room), None for a noun that is no room."""
    return INDEX.get(noun.lower().strip())


def default_dims(noun: str) -> tuple[float, float, float]:
    """The typical interior of a room noun; a noun that names no kind is a generic room."""
    kind = room_kind(noun) or INDEX["room"]
    return kind.dims


def room_dims(room) -> tuple[float, float, float]:
    """The interior W × D × H of an IR `Room`: its own dims, else its kind's typical size."""
    return tuple(room.dims) if room.dims is not None else default_dims(room.noun)


def sized(noun: str, words: list[str]) -> tuple[float, float, float] | None:
    """The typical size of `noun` scaled by its size words ("small", "spacious"); None without any."""
    factors = [SIZE_FACTORS[w] for w in words if w in SIZE_FACTORS]
    if not factors:
        return None
    w, d, h = default_dims(noun)
    for fw, fd, fh in factors:
        w, d, h = w * fw, d * fd, h * fh
    return round(w, 2), round(d, 2), round(h, 2)
