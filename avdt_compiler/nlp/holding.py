"""English front end: what "with" (and "has", "holds") makes of the noun it adds to its holder.

* a companion stands on the holder when the holder has a top that things stand on (the catalog's
  holding surface, `lexicon.has_usable_top`) and it is small enough for that top ("a nightstand
  with a lamp"), in it when the holder is a container ("a vase with flowers"), and beside it
  otherwise ("a table with a chair", "a locomotive with a carriage": a vehicle's, a building's, a
  tree's top holds nothing), around it when there are several ("a table with four chairs", "an
  office building with palm trees"); an unknown holder is the catalog's placeholder box;
* a flat ground has its companions in it ("a meadow with sheep", "a courtyard with a fountain":
  as "in the courtyard" reads), a raised one on it ("a hill with a chapel");
* a person or an animal has its companions beside it ("a boy with a dog"); a person wears the
  clothes it comes with, a hat too (`WEAR`: "a girl with a red scarf", "a boy with a cap": the
  catalog's person is one figure); an animal has a hat on its head ("a dog with a party hat");
* a part of the holder ("a house with a red roof", "a statue with spread arms", "a mug with a
  handle", WordNet's meronymy: "a tower with three levels") is no object of its own: None, and
  the linker leaves it out with a note; so is what a building is built of ("a cottage with grey
  bricks"), and the window of a door ("a red door with a glass window");
* cloth that folds lies on any top ("a bed with a bedspread", "a stool with a towel");
* so are the doors and windows of a building ("a house with two windows"), and what a garment
  comes with ("a pullover with a name tag"), unless that is worn too ("jeans
  with braces", "a vest with a brooch"): WEAR, and the linker dresses the garment's wearer.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

from ..relations import ANY_SIDE, Registry, RelationSpec
from . import lexicon as lx

WEAR = "<wear>"  # the held noun is clothing its holder wears: not an object (see Linker._wear)

ON_TOP_SHARE = 1.0  # a companion no wider (both ways) than the holder's top stands on it
NOT_ON_TOP = frozenset({"furniture", "person", "animal", "vehicle", "building"})


@dataclass(frozen=True)
class _Box:
    dims: tuple[float, float, float]


@functools.cache
def _placeholder() -> _Box:
    """The box an unknown holder becomes (the catalog's placeholder; imported late, it is heavy)."""
    from ..catalog.catalog import PLACEHOLDER_SIZE

    return _Box((PLACEHOLDER_SIZE,) * 3)


def held_relation(holder: str, held: str, count: int, registry: Registry) -> str | None:
    """The relation of `count` `held` things to their `holder`; WEAR for clothes, None for a part.
    The relations are chosen by what they mean (docs/architecture.md §5): the one that holds a
    thing on a top or inside, the side relation of any free side, the one that groups around."""
    if lx.is_component(held):
        return None
    if lx.is_building_material(held) and is_building_kind(holder):
        return None  # "a house with red bricks": what it is built of
    if lx.is_clothing(holder):
        return WEAR if lx.is_clothing(held) else None
    if lx.kind_of(held) is None and is_wordnet_part(holder, held):
        # "a bed with a headboard": a part of it the catalog has no kind of its own for, whatever
        # kind a hypernym reaches (a headboard is a panel, as a windowpane is: no window)
        return None
    if _is_opening(held):
        # "a house with two windows": the catalog's house is one model, its openings with it, and
        # so is a door's ("a red door with a glass window": its pane, not a window of the room);
        # "the car has a red door": set into what holds it, as a window is on a wall
        return None if is_building_kind(holder) or _is_opening(holder) else _name(registry.supporting("top"))
    beside = registry.at_side(ANY_SIDE)
    ground = lx.kind_of(held)
    if ground is not None and ground.ground and not getattr(lx.kind_of(holder), "ground", False):
        return _name(beside)  # "houses with a hill behind them": a hill is never on a house
    if lx.is_being(holder):
        if lx.is_person(holder) and (lx.is_clothing(held) or lx.is_worn_plural(held)):
            return WEAR  # "a girl with a red scarf", "a man with glasses"
        return _name(registry.supporting("top") if lx.is_worn(held) else beside)
    if is_wordnet_part(holder, held):
        return None  # "a tower with three levels", "a bookcase with four shelves": parts of it
    if lx.is_container(holder):
        return _name(registry.supporting("inside"))
    # sizes decide, so a kind the catalog gives through a hypernym or a compound's head counts
    # ("a school desk with a chair" is a desk's size); an unknown holder is the catalog's
    # placeholder box ("a flagpole with flags": on it; "a swimming pool with deck chairs": around)
    if lx.is_ground_kind(holder):
        # a ground grows for all that stands on it: "a meadow with a tent" is a tent in the meadow,
        # as "a fountain in the courtyard" is; a raised one holds it on top ("a hill with a tower")
        return _name(registry.supporting("top" if _raised(holder) else "inside"))
    top = lx.has_usable_top(holder)
    kind = lx.kind_like(held)
    if not top and kind is not None and (kind.wall_mount or kind.mountable):
        return _name(registry.supporting("top"))  # "a wooden wall with pictures": they hang on it
    if top and fits_on_top(lx.kind_like(holder) or _placeholder(), kind):
        return _name(registry.supporting("top"))
    # no top that things stand on (a building, a tree, a vehicle, a dam) or too small a one:
    # "an office building with two palm trees", "a locomotive with one carriage"
    return _name(registry.first(lambda s: s.groups) if count >= 2 else beside)


def middle_relation(holder: str, registry: Registry) -> str | None:
    """The relation of a thing in the middle of `holder` ("a lake with an island in the middle"):
    as `held_relation` holds things by a ground, inside one that is flat land (a square, a
    meadow), on top of a raised one (a hill) or of any other thing with a top to use (a table, a
    pond the catalog models flat), else inside it."""
    if lx.is_ground_kind(holder):
        top = _raised(holder)
    else:
        top = lx.has_usable_top(holder)
    return _name(registry.supporting("top" if top else "inside"))


RAISED_GROUND = 0.2  # metres: a ground higher than a kerb (a hill, a stage) is one things are on


def is_raised_ground(lemma: str) -> bool:
    """A ground that rises above the land around it (`_raised`): a hill, a dune, a stage."""
    return lx.is_ground_kind(lemma) and _raised(lemma)


def _raised(lemma: str) -> bool:
    """A ground that rises above the land around it (a hill, a dune, a stage), not flat land one
    is in (a meadow, a courtyard, a lawn, a square): the catalog kind's height."""
    kind = lx.kind_like(lemma)
    return kind is not None and kind.dims[2] > RAISED_GROUND


def is_own_part(holder: str, lemma: str, room_part: bool = False) -> bool:
    """A part of the holder wherever the text names it, also as a landmark ("… below the
    windows", "… on the roof"): a component, or a building's opening or material (not just
    anything a garment comes with, which `held_relation` leaves out too). A noun that names a part
    of the room (`room_part`: "in front of a grey wall") is the room's, unless a building holds it."""
    from .room import PART_NOUNS

    if (room_part or lemma.split()[-1] in PART_NOUNS) and not is_building_kind(holder):
        return False
    if lx.is_component(lemma) or (not lx.is_being(holder) and is_wordnet_part(holder, lemma)):
        return True
    return is_building_kind(holder) and (_is_opening(lemma) or lx.is_building_material(lemma))


def is_wordnet_part(holder: str, held: str) -> bool:
    """Whether WordNet reads `held` as a part of `holder` (`lexicon.is_part_of`): a storey of a
    tower (the catalog's building), a shelf of a bookcase, the trunk of a tree. A ground the
    catalog models is a place of its own ("a house with a courtyard"), never a part."""
    if not holder or not held or getattr(lx.kind_of(held), "ground", False):
        return False
    kind = lx.kind_like(holder)  # "a lighthouse with three storeys": the catalog's tower, a building
    return lx.is_part_of(held, holder, building=is_building_kind(holder) or getattr(kind, "category", "") == "building")


def is_building_kind(lemma: str) -> bool:
    """A building by the lexicon (an establishment too: "a bakery with a red door") or by the
    catalog kind it becomes."""
    kind = lx.kind_of(lemma)
    return lx.is_building(lemma) or lx.is_establishment(lemma) or (kind is not None and kind.category == "building")


def _is_opening(lemma: str) -> bool:
    """A door or a window (the catalog's openings, which a room's walls hold), also through a
    hypernym or a compound's head ("an entrance", "a shop window", "a glasswindow")."""
    kind = lx.kind_like(lemma)
    if kind is None and (tail := lx.closed_compound_tail(lemma)) is not None:
        kind = lx.kind_like(tail)
    return kind is not None and kind.opening


def _name(spec: RelationSpec | None) -> str:
    return "" if spec is None else spec.name  # "": no such relation here, the linker falls back


def fits_on_top(base, kind) -> bool:
    """Whether a thing of `kind` (None: unknown, a small placeholder) stands on the top of `base`."""
    if kind is None:
        return True
    if kind.category in NOT_ON_TOP:
        return False
    if kind.folds:
        return True  # cloth lies folded to fit the top ("a bed with a blanket", layout/folding.py)
    return max(footprint_ratios(kind, base)) <= ON_TOP_SHARE


def footprint_ratios(kind, base) -> tuple[float, float]:
    """How many times the narrower and the wider side of `kind`'s footprint go into `base`'s (both
    sorted, so a table turned either way compares alike): what "fits on", "fits in" and "far
    bigger than" ask of the catalog's sizes."""
    w, d = sorted(kind.dims[:2])
    bw, bd = sorted(base.dims[:2])
    return w / bw, d / bd


def region_side(spec: RelationSpec | None) -> tuple[int, int] | None:
    """The side of a holder that a left or right scene region names when a companion of that
    holder has it ("a van with bikes on the left": (0, -1), the side of `left_of`); None for any
    other relation (a row of the scene, its middle, a relation with a supporter)."""
    if spec is None or spec.region is None or spec.region[1] is not None or spec.region[0] not in (0, 2):
        return None
    return (0, -1) if spec.region[0] == 0 else (0, 1)
