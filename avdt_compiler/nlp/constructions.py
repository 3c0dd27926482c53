"""English front end: constructions that relate nouns without a relation phrase.

* "a basket with two loaves", "a bowl full of apples", "a glass filled with …": what follows is
  held (`in` a container, `on` anything else; a bare singular such as "water" is a substance);
* "the desk has a monitor (on it)", "the bowl contains apples": the subject holds the object;
* NP1 of NP2: a quantity ("a pair of shoes", "a dozen"), a part ("the edge of the desk" is the
  desk), contents ("a vase of flowers"), a material ("made of oak"), what a picture shows
  ("pictures of cats, dogs and birds": the whole list), or just the outer noun ("two loaves of
  bread").

Each becomes a `Fact` of its own next to the block's main fact.
"""

from __future__ import annotations

from dataclasses import replace

from ..ir import Span
from ..relations import ANY_SIDE, Registry
from . import lexicon as lx
from .block_meaning import HOLDING, Fact, RelationPosi
from .both_sides import side_walls
from .ellipsis import list_ends_in_ellipsis, list_ends_on_ground, list_ends_on_it
from .holding import held_relation, is_building_kind, is_own_part, is_wordnet_part, middle_relation
from .nounphrase import Item, NounPosi
from .phrases import RelationMark
from .tokens import Word, make_span

_IT = lx.PRONOUNS_SINGULAR | lx.PRONOUNS_PLURAL  # "on it", "in them"


def _is_word(x: Item, *lowers: str) -> bool:
    return isinstance(x, Word) and x.lower in lowers


def is_mass(np: NounPosi) -> bool:
    """A bare singular after "with" / "of" is a substance, not an object: "filled with water"; a
    name written in the plural is a thing ("with jeans", "with sunglasses", "with binoculars")."""
    return np.det == "bare" and not np.plural and np.count is None and not np.pronoun and not lx.plural_only(np.lemma)


def _holding_fact(held: NounPosi, holder: NounPosi, name: str, span: Span) -> Fact:
    held.role, holder.role = "dependent", "supporter"
    return Fact([held], [RelationPosi(name, [holder], span)], span)


def as_part_phrases(items: list[Item], extra: list[Fact]) -> list[Item]:
    """ "The bicycle has as a part the wheel": a part-of relation, which avdtc does not have; the
    phrase is reported (an extra fact's unknown phrase) and the nouns are placed without it, not
    the wheel on the bicycle as "has" alone would say."""
    if not any(_is_word(x, "as") for x in items):
        return list(items)  # the phrase needs its "as": most blocks
    out: list[Item] = []
    k = 0
    while k < len(items):
        x = items[k]
        if (
            k + 3 < len(items)
            and isinstance(x, Word)
            and x.lemma.lower() in lx.HOLDING_VERBS
            and _is_word(items[k + 1], "as")
            and isinstance(items[k + 2], NounPosi)
            and items[k + 2].lemma == "part"
            and isinstance(items[k + 3], NounPosi)
        ):
            whole = items[k + 3]
            span = make_span(x.start, whole.span.end)
            extra.append(Fact([], [], span, unknown=[(f"{x.lower} as a part the {whole.lemma}", span)]))
            k += 3  # the part stays as a noun of the block
            continue
        out.append(x)
        k += 1
    return out


def of_constructions(items: list[Item], extra: list[Fact], registry: Registry | None = None) -> list[Item]:
    """NP1 of NP2: a quantity ("a pair of shoes"), a part ("the edge of the desk"), contents."""
    if not any(_is_word(x, "of") for x in items):
        return list(items)  # every construction below has its "of": most blocks
    out: list[Item] = []
    k = 0
    while k < len(items):
        x = items[k]
        if (  # "made out of oak" reads as "made of oak"
            isinstance(x, Word)
            and x.lower in lx.MADE_WORDS
            and k + 3 < len(items)
            and _is_word(items[k + 1], "out")
            and _is_word(items[k + 2], "of")
            and isinstance(items[k + 3], NounPosi)
        ):
            _made_of(out, items[k + 3])
            k += 4
            continue
        if k + 2 < len(items) and _is_word(items[k + 1], "of") and isinstance(items[k + 2], NounPosi):
            inner = items[k + 2]
            if isinstance(x, NounPosi) and not x.pronoun:
                got = _of_pair(x, inner, extra)
                if got is inner and x.drop in _NAMED_NO_THING and registry is not None:
                    _by_what_it_is_of(out, registry)
                out.append(got)
                k += 3
                continue
            if isinstance(x, Word) and (x.pos == "NUM" or x.lower in lx.DISTRIBUTIVE_DETS):
                out.append(_one_of(x, inner))  # "one of the chairs", "each of the lamps"
                k += 3
                continue
            if isinstance(x, Word) and x.lower in lx.MADE_WORDS:
                _made_of(out, inner)  # "made of wood": a material, not an object
                k += 3
                continue
        out.append(x)
        k += 1
    return out


def _of_pair(outer: NounPosi, inner: NounPosi, extra: list[Fact]) -> NounPosi:
    if outer.lemma in _HEAPS and inner.drop is None and is_mass(inner):
        material = lx.material_of(inner.lemma)
        if material or lx.is_substance(inner.lemma):
            # "a pile of wood", "a heap of sand": a stuff has no count, the heap is the thing there
            # (made of the stuff when that is a material); "a pile of bricks" is bricks
            if material:
                outer.attrs.setdefault("material", material)
            inner.drop = "substance"
            extra.append(Fact([inner], [], inner.span))  # only for its note
            return outer
    if outer.lemma in lx.QUANTITY_NOUNS:
        per = lx.QUANTITY_NOUNS[outer.lemma]
        if outer.lemma == "pair" and lx.plural_only(inner.lemma):
            per = 1  # "a pair of jeans" is one pair of jeans; "a pair of shoes" two shoes
        if per is not None and not (outer.plural and outer.count is None):
            inner.count = per * (outer.count or 1)
        elif inner.count is None:
            inner.plural = True  # "a stack of books", "some slices of bread": several, how many unsaid
        inner.det = outer.det if outer.det != "bare" else "indef"
        inner.span = make_span(outer.span.start, inner.span.end)
        return inner
    if outer.drop in ("frame", "taken"):
        extra.append(Fact([outer], [], outer.span))  # only for its note: the sentence drops it
        return inner  # "a photo of a room", "taking a photo of a girl": the room, the girl
    if outer.lemma == "part" and outer.det == "bare" and not outer.plural:
        # "the wheel is part of the bicycle": a part-of relation, which avdtc does not have
        span = make_span(outer.span.start, inner.span.end)
        extra.append(Fact([], [], span, unknown=[(f"part of the {inner.lemma}", span)]))
        return inner
    if outer.drop == "part" or (outer.part and inner.drop != "room"):
        inner.of_part = outer.lemma
        return inner  # "the edge of the desk", "the wall of the house": the desk, the house
    if outer.part:
        return outer  # "the corner of the bedroom": the room's corner
    if lx.shows_things(outer.lemma) and inner.drop is None and not inner.part:
        # "pictures of trees on the wall": the trees are what the pictures show, not on them
        inner.drop = "depicted"
        extra.append(Fact([inner], [], inner.span))  # only for its note
        return outer
    light = outer.drop in (None, "non-physical") and not outer.pronoun and lx.is_condition(outer.lemma)
    if (outer.drop in _NO_THING or light) and inner.drop in (None, "building") and not (inner.pronoun or inner.part):
        # "a crowd of people", "a kind of bench", "the shadow of the tree", "the shade of a palm":
        # what is there is the second
        if light:
            outer.drop = "condition"  # light or weather one is in (`lexicon.is_condition`): a note
        elif outer.drop == "non-physical":
            outer.drop = "measure"  # nothing is lost: a note, not the warning of a dropped thing
        extra.append(Fact([outer], [], outer.span))  # only for its note
        inner.span = make_span(outer.span.start, inner.span.end)
        return inner
    whole = _whole_of(outer, inner) and not (_is_building_noun(inner) and _is_opening_noun(outer))
    # ("the door of the house is red": the door, the house's opening, docs/architecture.md §13)
    if whole and (
        lx.is_component(outer.lemma)
        or lx.builds_part(inner.lemma, outer.lemma)  # "the shelves of the bookcase": its own model's
        or (lx.is_building_material(outer.lemma) and is_building_kind(inner.lemma))
    ):
        inner.of_part = outer.lemma
        # "a bird on the roof of the house", "the wheel of the bicycle", "on the brickwork of a
        # house" (what it is built of), "snow on the roofs of the houses" (several wholes, no
        # contents): the whole; a part WordNet alone knows stays a landmark by its whole ("the
        # flag at the stern of the boat")
        return inner
    if inner.plural and inner.drop is None:
        extra.append(_holding_fact(inner, outer, HOLDING, make_span(outer.span.start, inner.span.end)))
    elif whole:
        # "the steps of a building", "the entrance of the hotel": both are things, the first by the second
        extra.append(_holding_fact(outer, inner, HOLDING, make_span(outer.span.start, inner.span.end)))
    elif inner.drop is None and is_mass(inner) and lx.is_substance(inner.lemma):
        inner.drop = "substance"  # "a cup of tea": what the cup holds is said, not placed
        extra.append(Fact([inner], [], inner.span))  # only for its note
    elif inner.drop in (None, "building") and not (inner.pronoun or inner.part or is_mass(inner)):
        # "a model of a ship": said of the model; "the door of the bakery": of a building, which
        # names the door's owner; never silently gone
        inner.drop = "of"
        extra.append(Fact([inner], [], inner.span))  # only for its note
    return outer  # "loaves of bread", "a cup of tea": the outer noun is the object


_HEAPS = frozenset({"pile", "heap", "stack", "mound"})  # quantity nouns that are things of their own for a stuff
_NO_THING = frozenset({"non-physical", "place"})  # drop reasons of an outer noun that names no thing
_NAMED_NO_THING = frozenset({"measure", "place", "condition"})  # the same, once `_of_pair` has read the outer noun


def _by_what_it_is_of(out: list[Item], registry: Registry) -> None:
    """ "a girl in the backyard of a house", "a cat in the shadow of the car", "a man in a crowd of
    people": in a place or a stretch that is no object, of a thing, is by that thing, not inside it
    (the outer noun went for the second, `_of_pair`)."""
    mark = out[-1] if out else None
    spec = registry.get(mark.name) if isinstance(mark, RelationMark) else None
    beside = registry.at_side(ANY_SIDE)
    if spec is not None and spec.support == "inside" and beside is not None:
        out[-1] = replace(mark, name=beside.name)


def _whole_of(outer: NounPosi, inner: NounPosi) -> bool:
    """ "the roof of the house", "the steps of a building": a singular thing of another thing (not
    its contents, which are bare: "a bottle of wine"), which the text names and the scene keeps;
    also of several definite ones ("the roofs of the houses"), which no contents are."""
    if outer.drop is not None or outer.det != "def" or outer.pronoun or inner.pronoun or inner.part:
        return False
    if inner.plural and inner.det != "def":
        return False
    return inner.drop in (None, "building") and inner.det != "bare"


def _is_building_noun(np: NounPosi) -> bool:
    return np.drop == "building" or is_building_kind(np.lemma)


def _is_opening_noun(np: NounPosi) -> bool:
    kind = lx.kind_of(np.lemma)
    return kind is not None and kind.opening


def _made_of(out: list[Item], material: NounPosi) -> None:
    nouns = [x for x in out if isinstance(x, NounPosi)]
    value = lx.material_of(material.lemma)
    if nouns and value is not None:
        nouns[-1].attrs.setdefault("material", value)


def _one_of(word: Word, inner: NounPosi) -> NounPosi:
    value = lx.number_value(word.lower)
    if word.lower in lx.DISTRIBUTIVE_DETS:
        inner.det = "each"
    elif value == 1:
        inner.det, inner.count, inner.plural = "one", 1, False
    elif value is not None:
        inner.count = value
    inner.span = make_span(word.start, inner.span.end)
    return inner


def with_constructions(
    items: list[Item], extra: list[Fact], registry: Registry | None = None, words: list[Word] | None = None
) -> list[Item]:
    """NP1 [filled] with NP2 [REL it]: NP2 in/on NP1. Without NP1 right before, NP2 just comes along.
    A scene region right after NP2 places NP2, the nearest noun, unless NP2 is a part of NP1.
    `words` (the sentence) let a list that goes on in later blocks say where it is."""
    out: list[Item] = []
    k = 0
    while k < len(items):
        x = items[k]
        step = 2 if _is_word(x, "full") and k + 1 < len(items) and _is_word(items[k + 1], "of") else 1
        opens = _is_word(x, "with") or step == 2
        while opens and k + step < len(items) and _modifier_left_out(items, k + step, k + 1):
            step += 1  # "with outstretched arms": a participle the noun phrase did not take in
        if not opens or k + step >= len(items) or not isinstance(items[k + step], NounPosi):
            out.append(x)
            k += 1
            continue
        held = items[k + step]
        filled = _is_word(x, "full") or _after_filling(out)  # "full of", "loaded with": on it or in it
        article = items[k + 1] if step > 1 and getattr(items[k + 1], "tag", None) == "DT" else None
        if article is not None and held.det == "bare":  # "with a blue and white blanket": one blanket
            held.det = "indef" if article.lower in ("a", "an") else "def"
        holder = (
            _whose_own(
                out,
                held,
                words,
                _held_relation(items, k + step + 1)[0] == HOLDING,
                _on_a_body(items, k + step + 1, words),
            )
            or _filled_held(items, k, out)
            or _holder_before(out)
            or _holder_before_verb(out, items, k + step + 1)
        )
        to_it = _held_relation(items, k + step + 1)[0] != HOLDING or _person_after(items, k + step + 1) is not None
        if holder is None and to_it:
            # "boats in a harbour with a castle behind them", "a man in the street with a dog beside him"
            holder = _subject_of_a_place(out)
        # "a shed with a bike behind (it)", "a barn with three horses on a hill": where the held
        # thing is, or where the building stands, makes the building an object to stand by
        placed = _held_relation(items, k + step + 1)[0] != HOLDING or _ground_after(items, k + step + 1)
        # "taxis in front of a hotel with a sign above the entrance": where the held thing is, by a
        # thing named after it, when the building is itself a landmark of its block
        placed = placed or _placed_after_a_landmark(out, items, k + step + 1)
        # "a hotel with palm trees, lamps and flags in front": the list ends where they are
        placed = placed or (words is not None and isinstance(x, Word) and list_ends_in_ellipsis(words, x.i))
        # "a cafe with tables and parasols in front of it": the list ends where they all are
        placed = placed or (words is not None and isinstance(x, Word) and list_ends_on_it(words, x.i))
        # "a restaurant with tables and chairs on a terrace": the list ends on a ground, as one item does
        placed = placed or (words is not None and isinstance(x, Word) and list_ends_on_ground(words, x.i))
        if holder is not None and holder.drop == "building" and not placed and not _is_part(holder, held, registry):
            holder = None  # "a school with ten pupils": a building's own parts only, no companions
        each = holder is None and _each_holder(out)
        holder = holder or each or None
        k += step + 1
        if holder is None and (elided := _elided_holder(out)) is not None:
            # "three houses, one with a red roof, the other with a grey one": the holder is a noun
            # named before, which `coordination` finds; what it comes with is no co-dependent here
            out = [x for x in out if not _is_elided_word(x)]
            fact = _holding_fact(held, elided, HOLDING, make_span(elided.span.start, held.span.end))
            extra.append(fact)
            continue
        owner = holder or next((x for x in out if isinstance(x, NounPosi) and not x.pronoun), None)
        if owner is not None and _posture(owner, held):
            # "a boy standing with his hands in his pockets in front of a wall": how he holds
            # himself; the phrase after the body part is its own, the rest of the clause his
            posed = [held]
            if k + 1 < len(items) and isinstance(items[k], RelationMark) and isinstance(items[k + 1], NounPosi):
                posed.append(items[k + 1])
                k += 2
            for np in posed:
                np.drop = "posture"
            extra.append(Fact(posed, [], held.span))  # only for their notes
            continue
        if holder is None:
            if to_it:
                _pronoun_is_the_place(items, k, out)
                _side_of_the_room(items, k, out)
            if not any(isinstance(y, NounPosi) for y in out):
                _stand_in_as_it(items, k)
            out.append(held)  # "a man stands with a dog beside the car": a co-dependent
            continue
        if held.writing and not holder.writing:
            # "a sign with the words Open Daily", "a cap with the script NY": what is written on a
            # thing is part of it (`written`); "with the words … on it" says no more
            held.drop, held.role = "written", "dependent"
            extra.append(Fact([held], [], held.span))  # only for its note
            _, k = _held_relation(items, k)
            continue
        room_part = held.part not in (None, "room")  # "a house with a kitchen" is the scene's room
        own = is_wordnet_part(holder.lemma, held.lemma) or (
            held.drop == "place" and is_building_kind(holder.lemma) and is_own_part(holder.lemma, held.lemma)
        )  # "a house with a balcony": the building's own, no place that sets the scene
        if (held.drop == "place" or room_part) and holder.drop != "room" and own:
            # "a house with five storeys": a part of it (the linker's note), no scene-setting place;
            # "a house with three floors": its storeys, not the room's floor
            held.drop, held.part = None, None
        person = _person_after(items, k)
        if person is not None:  # "… under a tree with her dog beside her": beside the person she is
            k += 2
            if _comes_along(held, extra):
                extra.append(
                    _holding_fact(held, person, items[k - 2].name, make_span(held.span.start, person.span.end))
                )
            continue
        name, k = _held_relation(items, k)
        said = name != HOLDING  # "with a vase on it": the text's own relation, not what filling holds by
        if name == HOLDING and filled:
            name = _filled_relation(holder, held, registry)
        kept = _comes_along(held, extra, holder)
        if not kept and held.drop == "part":
            extra[-1].held_by = holder  # "a house with a blue front, red doors …": the list goes on
        if name == HOLDING and (kept or held.drop == "part") and _by_a_part(holder, items, k):
            # "a cottage with shutters beside the windows": where a part is on its holder, which the
            # part's landmark is a part of too, says nothing of where the holder is
            phrase = make_span(items[k].span.start, items[k + 1].span.end)
            target = extra[-1] if not kept else None
            k += 2
            if target is None:
                target = _holding_fact(held, holder, name, make_span(holder.span.start, held.span.end))
                extra.append(target)
            target.with_part.append((held.lemma, holder.lemma, phrase, not kept or _is_part(holder, held, registry)))
            continue
        if not said and kept and (own := _held_own_relation(out, holder, items, k, registry, words)) is not None:
            # "taxis in front of a hotel with a sign above the entrance": the phrase after the
            # held noun of a holder that is itself a landmark places the held noun, not the taxis
            extra.append(Fact([held], [own], make_span(held.span.start, own.span.end)))
            held.role = "dependent"
            k += 2
            continue
        stand_in = items[k - 1].ellipsis if said else None
        region = None
        if stand_in is not None and stand_in.region and lx.is_ground_kind(holder.lemma):
            # "a stage with drums at the back": at the back on the stage, which is the scene's back
            name, region = HOLDING, RelationPosi(stand_in.name, [], items[k - 2].span)
            region.in_scene = _region_at(items, k, registry)  # "on the left at the back"
        elif said and items[k - 1].ellipsis is not None and not kept:
            name, k = HOLDING, k - 2  # no object to place there: the phrase stays the block's, and is reported
        elif said and items[k - 1].ellipsis is not None and _is_part(holder, held, registry):
            name = HOLDING  # "a house with a chimney on top": a part of the house wherever it is
        elif said:
            # "a coat rack by the door with jackets hanging on it": "it" may be the clause's subject;
            # "a woman in front of a stall full of vegetables" is the stall's, which nothing names
            holder = _subject_for_it(out, holder, getattr(items[k - 1], "pronoun", None))
        if (
            region is None
            and name == HOLDING
            and k < len(items)
            and not _is_part(holder, held, registry)  # "a tower with two windows in the centre": its own
            and (middle := _middle_of(holder, items[k], registry))
        ):
            # "a lake with an island in the middle", "a table with a vase in the centre": the
            # middle of the holder, not of the scene; in or on it (DESIGN §15: "in the middle of
            # the table" is on the table)
            name, k = middle, k + 1
        if region is None and name == HOLDING and k < len(items) and _is_region(items[k], registry):
            if not _is_part(holder, held, registry):
                # "two girls with a mountain in the background": the mountain's, the nearest noun;
                # "a house with a red roof in the background": the house's, the roof is of it
                region = RelationPosi(items[k].name, [], items[k].span)
                k += 1
                region.in_scene = _region_at(items, k, registry)  # "on the left at the back"
        if kept:  # "a house with a shed behind": a building too
            fact = _holding_fact(held, holder, name, make_span(holder.span.start, held.span.end))
            fact.relations[0].each = each is holder
            if name != HOLDING and stand_in is not None:
                # "a bed with a nightstand on each side": the phrase's own span, which says both sides
                fact.relations[0].span = items[k - 2].span
            if region is not None:
                fact.relations.append(region)
                fact.span = make_span(fact.span.start, region.span.end)
            extra.append(fact)
    return out


# Drop reasons `coordination` settles once the noun's role is known: a building or a noun with
# a physical sense that a companion of something is an object ("a square with a church").
_DECIDED_BY_ROLE = frozenset({"building", "abstract"})


def _posture(holder: NounPosi, held: NounPosi) -> bool:
    """ "with his hands in his pockets", "with her arms crossed": a part of the holder's own body
    named with its owner ("with a pigtail" is a part of the holder, `held_relation`'s)."""
    return held.drop == "body" and lx.is_being(holder.lemma)


def _comes_along(held: NounPosi, extra: list[Fact], holder: NounPosi | None = None) -> bool:
    """Whether the noun after "with" is an object that comes along with its holder. One that is
    not still reaches the linker for its note, never silently: a place ("a lake with mountains"),
    a substance written bare ("a glass with water": `drop` "substance"). A bare singular that is
    no substance is a thing ("a plate with bread", "a stall with fruit")."""
    if held.drop in _DECIDED_BY_ROLE:
        return True
    if held.drop is None and is_mass(held) and lx.is_substance(held.lemma):
        held.drop = "substance"
    if held.drop is not None:
        # only for its note; its holder's "with" list may go on ("with a happy smile, a red cap and …")
        extra.append(Fact([held], [], held.span, noted_for=holder))
        return False
    return True


def _by_a_part(holder: NounPosi, items: list[Item], k: int) -> bool:
    """A relation phrase at `k` whose landmark is a part of the holder ("a house with bricks below
    the windows", "a chapel with a chimney on the roof", "a cottage with ivy on the walls"): it
    says where on the holder, not where the holder is."""
    if not (k + 1 < len(items) and isinstance(items[k], RelationMark) and isinstance(items[k + 1], NounPosi)):
        return False
    landmark = items[k + 1]
    if landmark.pronoun or holder.pronoun or landmark.drop is not None:
        return False  # "on the edge", "in her hair": a side or a body part, left out with its own note
    return is_own_part(holder.lemma, landmark.lemma, bool(landmark.part))


def _ground_after(items: list[Item], k: int) -> bool:
    """A relation phrase and a ground the catalog models (a hill, a lawn, a square) at `k`."""
    return (
        k + 1 < len(items)
        and isinstance(items[k], RelationMark)
        and isinstance(items[k + 1], NounPosi)
        and items[k + 1].drop is None
        and lx.is_ground_kind(items[k + 1].lemma)
    )


def _is_region(x: Item, registry: Registry | None) -> bool:
    """A relation phrase of a scene region (arity 0, docs/architecture.md §15)."""
    spec = registry.get(x.name) if registry is not None and isinstance(x, RelationMark) else None
    return spec is not None and spec.arity == 0


def _placed_after_a_landmark(out: list[Item], items: list[Item], k: int) -> bool:
    """A relation phrase and a named noun at `k`, in a block whose last noun before the "with" is a
    landmark (a relation phrase comes before it)."""
    if not (k + 1 < len(items) and isinstance(items[k], RelationMark) and isinstance(items[k + 1], NounPosi)):
        return False
    if items[k + 1].pronoun or items[k + 1].ellipsis is not None:
        return False
    nouns = [n for n, y in enumerate(out) if isinstance(y, NounPosi)]
    return bool(nouns) and any(isinstance(y, RelationMark) for y in out[: nouns[-1]])


def _held_own_relation(
    out: list[Item], holder: NounPosi, items: list[Item], k: int, registry: Registry | None, words: list[Word] | None
) -> RelationPosi | None:
    """The relation of a phrase and its noun right after a "with" noun, when the holder is a
    landmark of its block (a relation phrase comes before it) and the phrase places something by a
    named thing, no scene region nor "it": the held noun's own, not the block's dependent's."""
    if not (k + 1 < len(items) and isinstance(items[k], RelationMark) and isinstance(items[k + 1], NounPosi)):
        return None
    landmark = items[k + 1]
    if landmark.pronoun or landmark.ellipsis is not None or _is_region(items[k], registry):
        return None
    if k + 2 < len(items) and _is_word(items[k + 2], "of"):
        return None  # "… on the corner of the street": the of-construction is read later
    at = next((n for n, y in enumerate(out) if y is holder), None)
    if at is None or not any(isinstance(y, RelationMark) for y in out[:at]):
        return None
    mark = items[k]
    landmark.role = "supporter"
    phrase = " ".join(w.lower for w in words[mark.first : mark.last + 1]) if words is not None else ""
    return RelationPosi(mark.name, [landmark], make_span(mark.span.start, landmark.span.end), phrase=phrase)


def _stand_in_as_it(items: list[Item], k: int) -> None:
    """ "a small table by the window, with a lamp on top": a "with" that opens its block after a
    comma has its holder in the clause before, so the landmark it leaves unsaid (`ellipsis`'s
    stand-in) is read as a plain "it", as "with a lamp on it" is: what that clause is about."""
    j = k
    while j < len(items) and isinstance(items[j], Word) and items[j].tag in ("VBG", "VBN"):
        j += 1
    if j + 1 < len(items) and isinstance(items[j], RelationMark) and isinstance(items[j + 1], NounPosi):
        stand_in = items[j + 1]
        if stand_in.ellipsis is not None and not stand_in.ellipsis.region:
            stand_in.ellipsis = None


def _middle_of(holder: NounPosi, x: Item, registry: Registry | None) -> str | None:
    """The relation that puts a companion in the middle of its holder, when `x` is the scene region
    of the middle ("in the middle", "in the centre") and the holder a thing the catalog models (no
    place, room, view or being, whose middle is the scene's): `holding.middle_relation`."""
    spec = registry.get(x.name) if registry is not None and isinstance(x, RelationMark) else None
    if spec is None or spec.arity != 0 or spec.region != (1, 1):
        return None
    if holder.pronoun or holder.part or holder.drop is not None or not holder.lemma:
        return None
    if lx.is_being(holder.lemma) or lx.is_view(holder.lemma) or lx.kind_like(holder.lemma) is None:
        return None
    return middle_relation(holder.lemma, registry)


def _region_at(items: list[Item], k: int, registry: Registry | None) -> bool:
    """A scene region's phrase at `k`, or one `ellipsis` read as a side of a holder left unsaid
    ("at the back" before its stand-in "it")."""
    if k >= len(items):
        return False
    after = items[k + 1] if k + 1 < len(items) else None
    stand_in = getattr(after, "ellipsis", None) if isinstance(items[k], RelationMark) else None
    return _is_region(items[k], registry) or (stand_in is not None and stand_in.region)


def _modifier_left_out(items: list[Item], j: int, first: int) -> bool:
    """A word of the held noun phrase that the noun phrase reader did not take in: a participle
    or an adjective ("with outstretched arms"), the article before them and the "and" between
    them ("with a blue and white striped blanket"), and an adverb grading the participle or
    adjective after it ("with a slightly torn sleeve")."""
    x = items[j]
    if not isinstance(x, Word):
        return False
    if x.tag in ("VBN", "VBG", "JJ"):
        return True
    if x.tag == "DT" and j == first:
        return True
    after = items[j + 1] if j + 1 < len(items) else None
    if x.tag == "RB" and isinstance(after, Word) and after.tag in ("VBN", "VBG", "JJ"):
        return True
    return (
        x.tag == "CC"
        and j > first
        and getattr(items[j - 1], "tag", None) == "JJ"
        and isinstance(after, Word)
        and after.tag in ("JJ", "VBN")
    )


def _is_part(holder: NounPosi, held: NounPosi, registry: Registry | None) -> bool:
    """Whether `held` is a part of `holder` ("a house with a red roof", "a church with windows")."""
    if registry is None or held.pronoun or holder.pronoun:
        return False
    return held_relation(holder.lemma, held.lemma, held.quantity, registry) is None


# "one with", "the other (one) with", "the rest with", "some with", "others with": the words of
# a noun named before (English determiners and pronouns, not nouns of the scene)
_ELIDED_WORDS = frozenset({"one", "other", "others", "rest", "some", "another"})
_ELIDED_LEADS = frozenset({"the"})


def _is_elided_word(x: Item) -> bool:
    if isinstance(x, NounPosi):
        return not x.pronoun and x.lemma in _ELIDED_WORDS
    # "two with red roofs": a number standing for its noun
    return isinstance(x, Word) and (x.lower in _ELIDED_WORDS | _ELIDED_LEADS or x.pos == "NUM")


def _elided_holder(out: list[Item]) -> NounPosi | None:
    """A stand-in holder for "one with a red roof", "the other one with …", "the rest with …" opening
    a block: an elided noun (`NounPosi.elided`), named by `coordination` from the sentence before."""
    if not out or len(out) > 3 or not all(_is_elided_word(x) for x in out):
        return None
    if not any((x.lemma if isinstance(x, NounPosi) else x.lower) != "the" for x in out):
        return None
    first, last = out[0], out[-1]
    span = make_span(first.span.start if isinstance(first, NounPosi) else first.start, last.span.end)
    at = first.first if isinstance(first, NounPosi) else first.i
    end = last.last if isinstance(last, NounPosi) else last.i
    return NounPosi.unnamed(span, first=at, last=end, det="one", elided=True)


def _each_holder(out: list[Item]) -> NounPosi | None:
    """ "twelve desks, each with a chair": the plural noun before "[,] each with" holds one apiece."""
    tail = list(out)
    if not (tail and _is_word(tail[-1], *lx.DISTRIBUTIVE_DETS)):
        return None
    nouns = [x for x in tail if isinstance(x, NounPosi) and not x.drop and not x.pronoun and not x.part]
    # the nearest plural ("four tables stand in the hall, each with a lamp": the hall is no object)
    return next((x for x in reversed(nouns) if x.plural or (x.count or 1) > 1), None)


def _holder_before(out: list[Item]) -> NounPosi | None:
    """The noun right before "with", or before "[is] filled with" / "full of"."""
    tail = list(out)
    if tail and isinstance(tail[-1], Word) and tail[-1].lower in lx.FILLING_WORDS:
        tail.pop()
        while tail and isinstance(tail[-1], Word) and (tail[-1].is_verbish or tail[-1].pos == "ADV"):
            tail.pop()  # "the glass is (completely) filled with"
    # a building is an object here ("a church with two towers"), a place only to be inside
    return tail[-1] if tail and isinstance(tail[-1], NounPosi) and tail[-1].drop in (None, "building") else None


def _holder_before_verb(out: list[Item], items: list[Item], k: int) -> NounPosi | None:
    """The subject right before a verb of stance and "with" ("a bed stands with a lamp on each
    side", "a sofa is placed with a cushion on top") when what comes with it is placed against a
    landmark left unsaid (a stand-in "it", `ellipsis`): the stand-in can only be the subject's.
    With a landmark named ("a man stands with a dog beside the car") the held noun is a co-dependent."""
    j = k
    while j < len(items) and isinstance(items[j], Word) and items[j].tag in ("VBG", "VBN"):
        j += 1
    after = items[j + 1] if j + 1 < len(items) else None
    if not (isinstance(items[j] if j < len(items) else None, RelationMark) and isinstance(after, NounPosi)):
        return None
    if after.ellipsis is None:
        return None
    tail = list(out)
    verbs = 0
    while tail and isinstance(tail[-1], Word) and (tail[-1].is_verbish or tail[-1].pos == "ADV"):
        verbs += tail[-1].is_verbish
        tail.pop()  # "stands", "is (neatly) placed"
    if not verbs or not tail or not isinstance(tail[-1], NounPosi) or tail[-1].pronoun:
        return None
    return tail[-1] if tail[-1].drop in (None, "building") else None


def _after_filling(out: list[Item]) -> bool:
    """Whether the "with" follows a filling word ("loaded with", "is completely covered with")."""
    tail = list(out)
    while tail and isinstance(tail[-1], Word) and tail[-1].pos == "ADV":
        tail.pop()
    return bool(tail) and isinstance(tail[-1], Word) and tail[-1].lower in lx.FILLING_WORDS


def _filled_relation(holder: NounPosi, held: NounPosi, registry: Registry | None) -> str:
    """What "full of" / "loaded with" holds things by: what "with" would (in a container, on a
    top), but on what has no top to stand things on either ("a truck loaded with sacks", "a cart
    full of corn": no sacks around the truck, a being's companions aside)."""
    if registry is None or holder.pronoun or held.pronoun or lx.is_being(holder.lemma) or lx.is_being(held.lemma):
        return HOLDING
    name = held_relation(holder.lemma, held.lemma, held.quantity, registry)
    spec = registry.get(name) if name else None
    on_top = registry.supporting("top")
    if spec is None or spec.support is not None or on_top is None or lx.kind_like(holder.lemma) is None:
        return HOLDING
    return on_top.name


def _filled_held(items: list[Item], k: int, out: list[Item]) -> NounPosi | None:
    """ "a vendor with a cart full of corn", "a table with a bowl filled with apples": the noun that
    a "with" before made the holder's companion (so it is not in `out`), right before "full of" /
    "[is] filled with" at `k`, holds what follows; not the first holder."""
    j = k - 1
    if j >= 0 and isinstance(items[j], Word) and items[j].lower in lx.FILLING_WORDS:
        j -= 1
        while j >= 0 and isinstance(items[j], Word) and (items[j].is_verbish or items[j].pos == "ADV"):
            j -= 1  # "a bowl (that is) completely filled with"
    elif not (isinstance(items[k], Word) and items[k].lower == "full"):
        return None
    x = items[j] if j >= 0 else None
    if isinstance(x, NounPosi) and not x.pronoun and x.drop is None and not any(y is x for y in out):
        return x
    return None


def _side_of_the_room(items: list[Item], k: int, out: list[Item]) -> None:
    """ "a corridor with doors on both sides", "a hall with windows on each side": after a room
    noun, the sides left unsaid are the room's (`room_sides`)."""
    room = out[-1] if out and isinstance(out[-1], NounPosi) else None
    if room is None or k + 1 >= len(items) or not isinstance(items[k], RelationMark):
        return
    stand_in = items[k + 1]
    if isinstance(stand_in, NounPosi) and (walls := room_sides(stand_in, room)) is not None:
        items[k + 1] = walls


def room_sides(stand_in: NounPosi, room: NounPosi) -> NounPosi | None:
    """The walls a stand-in for "sides" left unsaid after a room noun names ("on both sides",
    "on each side"; `both_sides.side_walls`), else None."""
    side = stand_in.ellipsis.part if stand_in.ellipsis is not None else None
    if side is None or side.lemma not in ("side", "sides"):
        return None
    return side_walls(room, stand_in)


def _pronoun_is_the_place(items: list[Item], k: int, out: list[Item]) -> None:
    """ "a harbour with boats around it", "a village with fields around it": with no subject
    before it, the place that sets the scene right before "with" is what "it" / "them" after the
    held noun's relation phrase is. The place is no object (its note says so), so neither is the
    pronoun: it stands for the place, and the relation goes with it, as "boats near the harbour"."""
    place = out[-1] if out and isinstance(out[-1], NounPosi) and out[-1].drop == "place" else None
    if place is None or k + 1 >= len(items) or not isinstance(items[k], RelationMark):
        return
    pronoun = items[k + 1]
    if not (isinstance(pronoun, NounPosi) and pronoun.pronoun in ("it", "them")):
        return
    if (pronoun.pronoun == "them") != (place.plural or place.quantity > 1):
        return
    items[k + 1] = replace(
        place,
        span=pronoun.span,
        noun_span=pronoun.noun_span,
        first=pronoun.first,
        last=pronoun.last,
        attrs={},
        drop="said place",
    )


def _subject_of_a_place(out: list[Item]) -> NounPosi | None:
    """The subject of a clause whose relation phrase right before "with" names a place that sets
    the scene ("boats in a harbour with a castle behind them") or the room ("a sofa in the living
    room with two cushions on it"): what "it" / "them" after the held noun's relation phrase is,
    the place or room being no object (`_subject_for_it`); None otherwise."""
    if not (out and isinstance(out[-1], NounPosi) and out[-1].drop in ("place", "room")):
        return None
    subject = _subject_for_it(out, out[-1])
    return subject if subject is not out[-1] else None


def _on_a_body(items: list[Item], k: int, words: list[Word] | None) -> bool:
    """Whether a relation phrase at `k` has a part of a person's body named with a possessive
    pronoun as its landmark: "with a cat on her lap", "with a baby on her back"."""
    if words is None or k + 1 >= len(items) or not isinstance(items[k], RelationMark):
        return False
    body = items[k + 1]
    return (
        isinstance(body, NounPosi)
        and body.drop == "body"
        and 0 <= body.first < len(words)
        and words[body.first].tag == "PRP$"
        and words[body.first].lower in ("her", "his", "their")
    )


def _whose_own(
    out: list[Item], held: NounPosi, words: list[Word] | None, bare: bool, on_body: bool = False
) -> NounPosi | None:
    """The person or animal named last before "with" whose companion `held` is, though another noun
    comes right before "with": a thing with a person's possessive ("a girl sitting on the grass
    with her dog", "an old man on a bench with his newspaper": not the grass's, the bench's), or on
    a part of a person's body (`on_body`: "a woman on a chair with a cat on her lap"), or,
    with no relation phrase of its own (`bare`), a person after what someone wears ("a woman in a
    red jacket with two children": no part of the jacket)."""
    nouns = [x for x in out if isinstance(x, NounPosi) and not x.pronoun and x.drop is None]
    if not nouns or lx.is_being(nouns[-1].lemma):
        return None  # the noun right before is the owner already
    owned = words is not None and 0 <= held.first < len(words) and words[held.first].lower in ("her", "his", "their")
    owned = owned or on_body
    # a person: an animal may be a print ("a pullover with a white elephant"); "a coat with a hood":
    # WordNet's hood is a person too
    worn_before = bare and lx.can_wear(nouns[-1].lemma) and not held.pronoun and lx.is_person(held.lemma)
    worn_before = worn_before and not lx.is_component(held.lemma)
    if not (owned or worn_before):
        return None
    return next((x for x in reversed(nouns) if lx.is_being(x.lemma)), None)


def _subject_for_it(out: list[Item], holder: NounPosi, pronoun: str | None = None) -> NounPosi:
    """ "A coat rack stands by the door with two jackets hanging on it": where the noun before
    "with" is the object of a relation phrase, "it" is the clause's subject (the coat rack), not
    that object; "a vase with flowers in it" keeps the vase. "It" (the `pronoun`) names no person
    ("a man stands behind a counter with bottles on it": on the counter)."""
    at = next((n for n, x in enumerate(out) if x is holder), None)
    if at is None or at == 0 or not isinstance(out[at - 1], RelationMark):
        return holder
    if lx.can_wear(holder.lemma):
        return holder  # "a boy in a jacket with a duck on it": on the jacket (`dress.on_worn_clothes`)
    for n, x in enumerate(out[:at]):
        if (
            isinstance(x, NounPosi)
            and not x.pronoun
            and x.drop is None
            and not (n > 0 and isinstance(out[n - 1], RelationMark))
        ):
            return holder if pronoun in lx.PRONOUNS_SINGULAR and lx.is_person(x.lemma) else x
    return holder


def _person_after(items: list[Item], k: int) -> NounPosi | None:
    """The personal pronoun of "with a dog beside her" (a relation phrase, then he/she/him/her)."""
    if (
        k + 1 < len(items)
        and isinstance(items[k], RelationMark)
        and isinstance(items[k + 1], NounPosi)
        and items[k + 1].pronoun in lx.PERSONAL_PRONOUNS
    ):
        return items[k + 1]
    return None


def _held_relation(items: list[Item], k: int) -> tuple[str, int]:
    """ "with a vase on it", "with jackets hanging on it": the relation phrase before the pronoun
    (a participle may come between); else the default holding."""
    j = k
    while j < len(items) and isinstance(items[j], Word) and items[j].tag in ("VBG", "VBN"):
        j += 1
    if (
        j + 1 < len(items)
        and isinstance(items[j], RelationMark)
        and isinstance(items[j + 1], NounPosi)
        and items[j + 1].pronoun in _IT
    ):
        return items[j].name, j + 2
    return HOLDING, k


def holding_subject(items: list[Item]) -> tuple[NounPosi, int] | None:
    """ "The desk has a monitor": (the desk, index of the verb) when a holding verb joins two nouns.
    The holder is the subject, not a supporter before the verb ("the bowl on the table contains")."""
    for k, x in enumerate(items):
        if isinstance(x, Word) and x.lemma.lower() in lx.HOLDING_VERBS and x.dep != "aux" and x.is_verbish:
            before = [
                y
                for n, y in enumerate(items[:k])
                if isinstance(y, NounPosi) and not (n > 0 and isinstance(items[n - 1], RelationMark))
            ]
            after = [y for y in items[k + 1 :] if isinstance(y, NounPosi)]
            if before and after and not isinstance(items[k - 1], RelationMark):
                return before[-1], k
    return None


def bind_holder(
    holder: NounPosi,
    relations: list[RelationPosi],
    candidates: list[NounPosi],
    held: str = HOLDING,
    extra: list[Fact] | None = None,
) -> list[RelationPosi]:
    """ "The desk has a monitor on it": the holder is the supporter of "it", or of a default relation
    (`held`: `in` for "the suitcase contains a cat", else the holding the linker decides)."""
    if holder in candidates:
        candidates.remove(holder)
    for r in relations:
        # "the desk has a lamp on top": the landmark left unsaid is the holder too, but not a scene
        # region's ("… having a hat on its head at the front": the picture's front)
        r.supporters = [
            room_sides(s, holder) or (holder if s.pronoun in _IT and not _region_stand_in(s) else s)
            for s in r.supporters
        ]
    # "a girl holding a dog in her arms": what is in someone's hands or arms is held by them
    body = [r for r in relations if r.supporters and all(s.drop == "body" for s in r.supporters)]
    if extra is not None:
        extra.extend(Fact(r.supporters, [], r.span) for r in body)  # only for their note
    relations = [r for r in relations if r not in body]
    if not relations:
        relations = [RelationPosi(held, [holder], holder.span)]
    return relations


def _region_stand_in(np: NounPosi) -> bool:
    return np.ellipsis is not None and np.ellipsis.region


def continue_depicted(facts: list[Fact], extras: list[Fact], words: list[Word]) -> list[Fact]:
    """ "a sweater with prints of cars, boats and planes": the nouns listed right after what a
    picture shows are shown too (their notes come with the join). A list that ends in a relation
    with a plural verb is the subject of that verb: in "posters of horses, a lamp and a chair
    stand in the corner" the lamp and the chair are things in the corner; with a singular verb
    ("pictures of ducks, frogs and snails is sitting …") the list is shown and the relation is
    someone else's."""
    depicted = [np for x in extras for np in x.dependents if np.drop == "depicted"]
    if not depicted:
        return facts  # no picture showed anything: no list can go on from one (most sentences)
    last: NounPosi | None = None
    run: list[Fact] = []
    for fact in [*facts, None]:
        if fact is not None and last is not None and _lists_shown(fact, last):
            run.append(fact)
            last = fact.dependents[-1]
            continue
        if fact is not None and run and _ends_shown_list(fact, last, words):
            run.append(fact)
        elif fact is not None and run and fact.relations and not all(map(_worn_thing, fact.dependents)):
            run = []  # the list goes on to the subject of a plural verb
        for np in (np for f in run for np in f.dependents):
            np.drop = "depicted"
        run = []
        nouns = fact.nouns if fact is not None else []
        block = nouns[0].block if nouns else None
        last = next((d for d in depicted if d.block == block and all(np.first < d.first for np in nouns)), None)
    return facts


def _ends_shown_list(fact: Fact, last: NounPosi, words: list[Word]) -> bool:
    """ "… and snails is sitting on the sofa": the list's last block, its verb singular after a
    plural noun (the list is no subject)."""
    deps = fact.dependents
    if len(deps) != 1 or not deps[0].plural or fact.holder is not None or deps[0].block != last.block + 1:
        return False
    if deps[0].pronoun or deps[0].drop or deps[0].part or _worn_thing(deps[0]):
        return False
    after = words[deps[0].last + 1 : deps[0].last + 3]
    return any(w.tag == "VBZ" for w in after)


def _lists_shown(fact: Fact, last: NounPosi) -> bool:
    """Does this block only name more things, right after the block that ends with `last`?"""
    return (
        bool(fact.dependents)
        and not fact.relations
        and not fact.standalone
        and fact.holder is None
        and all(np.block == last.block + 1 for np in fact.dependents)
        and not any(np.pronoun or np.drop or np.part or _worn_thing(np) for np in fact.dependents)
    )


def _worn_thing(np: NounPosi) -> bool:
    return lx.is_clothing(np.lemma)
