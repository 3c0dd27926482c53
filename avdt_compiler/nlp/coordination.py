"""English front end: join the facts of one sentence that the block cuts separated.

Cutting at every comma and "and" (paper §3.1.2) also cuts coordinated nouns and stacked relation
phrases apart; this stage puts them back together, sentence by sentence:

* nouns that are not objects (places, feelings, regions) leave their fact, with a warning;
* a bare noun fragment joins its neighbour in the role of the neighbour's last noun: "a pen and
  a notebook lie on the desk" (two dependents), "in front of the sofa and the armchair" (two
  supporters);
* relations without a dependent take the previous clause's dependent ("a lamp is on the desk,
  behind the laptop"), or the next clause's when none comes before ("On the desk, behind the
  laptop, is a lamp").
"""

from __future__ import annotations

from dataclasses import replace

from ..diagnostics import Sink
from ..ir import ROOM_PARTS
from ..relations import Registry
from . import lexicon as lx
from .block_meaning import HOLDING, Fact, RelationPosi
from .both_sides import is_both_sides, side_walls
from .ellipsis import bind_ellipses
from .holding import (
    fits_on_top,
    footprint_ratios,
    held_relation,
    is_building_kind,
    is_own_part,
    is_raised_ground,
    region_side,
)
from .nounphrase import NounPosi

_DROP_MESSAGES = {
    "non-physical": "'{}' is not a physical object; it is left out of the scene",
    "place": "'{}' is a place that sets the scene, not an object; it is left out",
    "time": "'{}' says when, not where; it is left out of the scene",
    "part": "'{}' names a part or side of something, not an object; it is left out",
    "negated": "'{}' is negated ('no {}'); it is left out of the scene",
    "room": None,  # the room noun sets the scene's room (nlp/room.py): nothing is lost, nothing to say
    "said place": None,  # "it" for a place that sets the scene (`constructions`): the place's note says it
    "frame": "'{}' frames the description (the picture, the view or the viewer), not an object in it; it is left out",
    "taken": "'{}' is the photograph someone is taking, not an object of the scene; it is left out",
    "depicted": "'{}' is what a picture (a poster, a map, a statue) shows, not an object of its own; it is left out",
    "worn": "'{}' is worn: clothes people wear are not modelled",
    "on-clothes": "'{}' is on clothes someone wears (a print, a badge), part of them: clothes are not modelled; "
    "it is left out",
    "written": "'{}' is written on what has it (part of it), not an object of its own; it is left out",
    "foreign": "'{}' is not English (words of another language where a noun would be), not an object; it is "
    "left out of the scene with what the sentence says of it",
    "substance": "'{}' is a substance, not an object to place; it is left out",
    "body": "'{}' is a part of a body, not an object of its own; it is left out",
    "posture": "'{}' says how someone holds themselves, not an object; it is left out",
    "condition": "'{}' says how it is lit or what the weather is, not where it is; it is left out",
    "measure": "'{}' says how what follows it comes (a crowd of, a kind of), not an object; it is left out",
    "of": "'{}' is said of the noun before 'of', not an object of its own; it is left out",
    "look": "'{}' says how something looks (a shape, a style), which avdtc does not model; it is left out",
    "idiom": "'{}' says that some are close together, but names no one before it to be so; it is left out",
    "formation": "'{}' says how they are arranged (in a row, in a circle), not an object; it is left out",
    "purpose": "'{}' is whom or what it is meant for ('set for', 'for four'), not an object in the scene; it is "
    "left out",
}


# how the text was read, not a loss
_INFORMATIONAL = {
    "place",
    "frame",
    "taken",
    "time",
    "depicted",
    "written",
    "on-clothes",
    "substance",
    "posture",
    "measure",
    "of",
    "condition",
    "formation",
    "purpose",
}


def join_sentence(facts: list[Fact], extras: list[Fact], sink: Sink, registry: Registry) -> list[Fact]:
    """The facts of one sentence after dropping non-objects and joining fragments; `extras` (from
    with / of / has constructions) are cleaned too and come last, unjoined."""
    warned: set[int] = set()
    _holders_before_commas(facts)  # "a small table by the window, with a lamp and a clock on top"
    bind_ellipses(facts, extras, registry)  # "… with palm trees, lamps and flags in front": of the holder
    _name_elided_holders(facts, extras, registry)
    placed = {id(np) for f in facts + extras for np in f.dependents}  # nouns a relation of their own places
    room = _room_noun(facts + extras)
    for fact in facts + extras:
        _drop_non_objects(fact, sink, warned, registry, placed, room)
        for phrase, span in fact.unknown:
            sink.warning(
                f"'{phrase}': avdtc has no relation for this spatial phrase; it is placed without it",
                span,
                code="nlp-unknown-relation",
            )
        _report_with_part(fact, sink)
    # a construction whose holder went ("in a hilly landscape with a river"): what it held stays
    # in the scene, without the relation
    kept = [f for f in extras if (f.dependents and (f.relations or f.placed)) or (f.standalone and not f.relations)]
    # a construction whose dependent went ("clouds with a plane above the roofs"): what it named
    # after its relation phrases stays in the scene, without the relation
    lost = [Fact([], [], f.span, standalone=_named(f)) for f in extras if not f.dependents and _named(f)]
    joined = _drop_parts(_walls_named_apart(_join(facts, sink, registry, extras)), sink)
    joined = _not_in_what_is_smaller(_not_hung_with(joined, sink, registry), sink, registry)
    for fact in joined:
        _report_with_part(fact, sink)  # "…, red doors and brown bricks below the windows"
    _share_holders_support(joined, kept, registry)
    _region_of_the_list(joined, kept, registry)
    # "a bowl with two apples, one is red": the one is linked once what it is one of is
    held = {id(np) for f in kept for np in f.dependents}
    later = [f for f in joined if any(id(np.antecedent) in held for np in f.dependents if np.antecedent)]
    moved = {id(f) for f in later}
    return [f for f in joined if id(f) not in moved] + kept + later + lost


def _region_of_the_list(facts: list[Fact], extras: list[Fact], registry: Registry) -> None:
    """ "a house and a green fence with a gate in the background", "a barn and a shed with a
    tractor on the left": a scene region after the "with" of a list's last noun ends the whole
    list, and places each of its nouns (a single holder's companion keeps it alone: "two girls
    with a mountain in the background"). The companion goes with its holder: it keeps the region
    when it stands beside or around the holder, on the ground the region is on; on or in the
    holder it is where the holder is (`RelationPosi.inherited`, the linker decides)."""
    for fact in extras:
        if not fact.relations or fact.relations[0].name != HOLDING or len(fact.relations[0].supporters) != 1:
            continue
        holder = fact.relations[0].supporters[0]
        regions = [
            r
            for r in fact.relations[1:]
            if not r.supporters and not r.negated and getattr(registry.get(r.name), "arity", None) == 0
        ]
        listing = next((f for f in facts if any(np is holder for np in f.dependents)), None)
        if not regions or listing is None or len(listing.dependents) < 2 or listing.relations or listing.placed:
            continue
        listing.relations = [RelationPosi(r.name, [], r.span, phrase=r.phrase) for r in regions]
        fact.relations = [r if r not in regions else replace(r, inherited=True) for r in fact.relations]


def _walls_named_apart(facts: list[Fact]) -> list[Fact]:
    """ "in front of a brick wall and a blue wall": two walls one relation names side by side are
    two walls, which the room's one unspecific `wall` cannot be (a wall named by its side is that
    wall): free-standing walls, the catalog's kind, like a wall that is itself placed
    (`_free_standing_walls`, docs/architecture.md §13)."""
    for fact in facts:
        for r in fact.relations:
            # "a red brick wall and a blue wall": a brick wall is the catalog's kind already
            walls = [s for s in r.supporters if not s.pronoun and (s.part or s.lemma).split()[-1] == "wall"]
            if len(walls) >= 2:
                for s in walls:
                    s.part = None if s.part == "wall" else s.part
    return facts


def _not_hung_with(facts: list[Fact], sink: Sink, registry: Registry) -> list[Fact]:
    """ "kids and posters on the wall", "rows of desks and a map on the wall": people and
    floor-standing things (`_stands_on_the_floor`) listed with things on the room's wall (the wall
    is the room's because things are on it, `_free_standing_walls`) are not hung there with them;
    they keep the clause's other relations, and the wall one is left out for them, with a warning.
    So with the relation that holds things in the air: "a shower, a sink and a small window above
    the toilet", "a table and a lamp above it" put no shower, sink or table in the air."""
    on_top, in_air = registry.supporting("top"), registry.supporting("hanging")
    out: list[Fact] = []
    for fact in facts:
        out.append(fact)
        if on_top is None or len(fact.dependents) < 2:
            continue
        walls = [
            r for r in fact.relations if r.name == on_top.name and r.supporters and all(s.is_wall for s in r.supporters)
        ]
        air = in_air is not None and not walls
        if air:
            walls = [r for r in fact.relations if r.name == in_air.name and r.supporters and not r.negated]
        if not walls:
            continue
        standing = [np for np in fact.dependents if not np.pronoun and _stands_on_the_floor(np.lemma)]
        if not standing or not any(np not in standing and not lx.is_being(np.lemma) for np in fact.dependents):
            continue
        fact.dependents = [np for np in fact.dependents if np not in standing]
        for np in standing:
            what = "a person" if lx.is_person(np.lemma) else "a thing that stands on the floor"
            landmark = "the wall" if not air else _landmark_words(walls[0])
            where = (
                "on the wall: not hung there too" if not air else f"{walls[0].phrase} {landmark}: not in the air too"
            )
            sink.warning(
                f"'{np.lemma}' is {what}, listed with things {where}; '{walls[0].phrase} {landmark}' is left out for it",
                np.noun_span,
                code="nlp-implausible",
            )
        out.append(Fact(standing, [r for r in fact.relations if r not in walls], fact.span, fact.has_verb))
    return out


def _landmark_words(r: RelationPosi) -> str:
    """ "the toilet", "it": how a warning names the relation's landmarks."""
    return " and ".join(s.pronoun or f"the {s.lemma}" for s in r.supporters)


FAR_BIGGER = 1.5  # a thing wider both ways than this many times a holder is far bigger than it


def _not_in_what_is_smaller(facts: list[Fact], sink: Sink, registry: Registry) -> list[Fact]:
    """ "a market stall with fruit and vegetables in baskets": a thing listed with others in or on
    something far smaller than itself (the catalog's sizes: a stall in no basket) is not there with
    them; it keeps the clause's other relations, and that one is left out for it, with a warning."""
    out: list[Fact] = []
    for fact in facts:
        out.append(fact)
        if len(fact.dependents) < 2:
            continue
        small = [r for r in fact.relations if _smaller_support(r, registry)]
        if not small:
            continue
        big = [np for np in fact.dependents if not np.pronoun and any(_too_big_for(np, r) for r in small)]
        if not big or len(big) == len(fact.dependents):
            continue
        fact.dependents = [np for np in fact.dependents if np not in big]
        for np in big:
            r = next(r for r in small if _too_big_for(np, r))
            why = "is set into a wall" if _an_opening(np) else f"is far bigger than '{r.supporters[0].lemma}'"
            sink.warning(
                f"'{np.lemma}' {why}, listed with things {r.phrase} it: "
                f"not {r.phrase} it too; '{r.phrase} the {r.supporters[0].lemma}' is left out for it",
                np.noun_span,
                code="nlp-implausible",
            )
        out.append(Fact(big, [r for r in fact.relations if not any(_too_big_for(np, r) for np in big)], fact.span))
    return out


def _smaller_support(r: RelationPosi, registry: Registry) -> bool:
    """A relation that holds its dependent on or in one known thing that is no ground nor rug."""
    if getattr(registry.get(r.name), "support", None) not in _STANDS or r.negated or len(r.supporters) != 1:
        return False
    s = r.supporters[0]
    base = None if (s.pronoun or s.part or s.drop is not None) else lx.kind_like(s.lemma)
    return base is not None and not (base.flat or base.ground)


def _too_big_for(np: NounPosi, r: RelationPosi) -> bool:
    """Whether the noun cannot be on or in the relation's one thing with the others listed there: it
    is far bigger (a stall in no basket), or it is an opening set into a wall ("a shop window with
    shoes and bags on shelves": the window is on no shelf)."""
    kind, base = lx.kind_like(np.lemma), lx.kind_like(r.supporters[0].lemma)
    if kind is None or base is None:
        return False
    return kind.opening or min(footprint_ratios(kind, base)) > FAR_BIGGER


def _an_opening(np: NounPosi) -> bool:
    return bool(getattr(lx.kind_like(np.lemma), "opening", False))


def _stands_on_the_floor(lemma: str) -> bool:
    """A person, or a thing the catalog stands on the floor that never hangs on a wall (a desk, a
    bed, a wardrobe: furniture, vehicles, buildings; not a shelf or a TV, which may, nor a window
    or a door, which are set into the wall)."""
    if lx.is_person(lemma):
        return True
    kind = lx.kind_like(lemma)
    return (
        kind is not None
        and not lx.hangs_on_wall(lemma)
        and not kind.opening
        and (kind.backs_to_wall or kind.category in ("furniture", "vehicle", "building"))
    )


_STANDS = frozenset({"top", "inside"})  # the supports a thing stands on or in


def _share_holders_support(facts: list[Fact], extras: list[Fact], registry: Registry) -> None:
    """ "a pool with sun loungers on a terrace": what the holder stands on or in, its companions
    stand on or in too when they are beside or around it (the linker decides:
    `RelationPosi.inherited`); plates that are on the table are not on the rug the table is on."""
    supports: dict[int, list[RelationPosi]] = {}
    for fact in facts + extras:
        for r in fact.relations:
            if (
                r.supporters
                and not r.negated
                and getattr(registry.get(r.name), "support", None) in _STANDS
                and not any(s.pronoun or lx.is_clothing(s.lemma) for s in r.supporters)  # "in a dress": worn
            ):
                for np in fact.dependents:
                    supports.setdefault(id(np), []).append(r)
    if not supports:
        return  # most sentences
    for fact in facts + extras:
        if not (fact.dependents and fact.relations and fact.relations[0].name == HOLDING) or fact.holder is not None:
            continue  # what someone holds or carries ("a girl holding a teddy") is in hand, not by them
        holders = fact.relations[0].supporters
        if len(holders) == 1 and id(holders[0]) in supports and _by_its_side(holders[0], fact.dependents, registry):
            fact.relations += [
                RelationPosi(r.name, list(r.supporters), r.span, phrase=r.phrase, inherited=True)
                for r in supports[id(holders[0])]
            ]


def _report_with_part(fact: Fact, sink: Sink) -> None:
    for noun, holder, span, part in fact.with_part:
        if part:  # "a cottage with shutters beside the windows"
            message = f"this says where on '{holder}' its part '{noun}' is; it is left out with '{noun}'"
        else:  # "a farmhouse with a bench under the window"
            message = (
                f"this places '{noun}' by a part of '{holder}', which is no object of its own; "
                f"'{noun}' goes with '{holder}' without it"
            )
        sink.warning(message, span, code="nlp-part")
    fact.with_part = []


def _drop_parts(facts: list[Fact], sink: Sink) -> list[Fact]:
    """A room part a fragment named that the join did not make a supporter ("a sofa, and a wall")
    is no object: left out, with a warning, never silently."""
    for fact in facts:
        for np in [np for np in fact.dependents if np.part]:
            fact.dependents.remove(np)
            sink.warning(
                f"'{np.lemma}' is a part of the room, not an object of its own; it is left out",
                np.noun_span,
                code="nlp-part",
            )
    return [f for f in facts if f.dependents or f.relations or f.standalone or f.described]


def _named(fact: Fact) -> list[NounPosi]:
    return [s for r in fact.relations for s in r.supporters if not (s.pronoun or s.part or s.drop)]


def _holders_before_commas(facts: list[Fact]) -> None:
    """ "a small table by the window, with a lamp and a clock on top", "a white cloth on the table,
    with two glasses": a block that opens with "with" and names things, no relation of their own,
    has its holder in the clause before, that clause's subject (not the last landmark: the lamp is
    not by the window, nor a further landmark of it); its list goes on as any "with" list."""
    for n, (previous, fact) in enumerate(zip(facts, facts[1:]), start=1):
        if not fact.opens_with or fact.relations or fact.has_verb or fact.standalone or not fact.dependents:
            continue
        if _list_ends_in_a_region(facts[n + 1 :]):
            continue  # "houses in the foreground, with a hill and rocks in the background": the scene's
        if any(np.pronoun or np.part or np.elided for np in fact.dependents):
            continue
        holder = next((np for np in previous.dependents if not (np.pronoun or np.part or np.elided)), None)
        if holder is None or not holder.lemma or holder.drop not in (None, "building"):
            continue
        fact.relations = [RelationPosi(HOLDING, [holder], fact.span)]
        fact.held_by = fact.list_holder = holder


def _list_ends_in_a_region(later: list[Fact]) -> bool:
    """Whether the bare noun blocks that go on after an "and" end in a block placed by scene regions
    only ("…, with a hill and rocks in the background")."""
    for fact in later:
        if not fact.and_right_before or fact.has_verb:
            return False
        if fact.relations:
            return all(not r.supporters and not r.negated for r in fact.relations)
    return False


def _name_elided_holders(facts: list[Fact], extras: list[Fact], registry: Registry) -> None:
    """ "three houses, one with a yellow roof, the other with a grey one": what "one" comes with
    belongs to the noun named last before it. A part of that noun (a roof, a balcony) is no
    object; anything else stays in the scene, unrelated (which one of them holds it is unsaid)."""
    named = [np for f in facts for np in f.dependents if not (np.elided or np.pronoun or np.part or np.lemma == "")]
    for fact in extras:
        if len(fact.relations) < 1 or fact.relations[0].name != HOLDING or len(fact.relations[0].supporters) != 1:
            continue
        holder = fact.relations[0].supporters[0]
        if not (holder.elided and holder.lemma == ""):
            continue
        before = [np for np in named if np.last < holder.first]
        fact.relations.pop(0)
        for held in fact.dependents:
            if before and held_relation(before[-1].lemma, held.lemma, held.quantity, registry) is None:
                held.drop = "part"  # "one with a red roof": the house's roof
        if not fact.relations:
            fact.standalone, fact.dependents = fact.dependents, []


def _name_elided(facts: list[Fact], extras: list[Fact]) -> None:
    """ "One bed stands under the window, the other by the door": "the other" (one) is a bed, the
    noun of the latest dependent before it in the sentence; with none, "the other" names nothing.
    A "one" that picks one of several ("two cups, one on the table", "the one on the left") is
    one of the latest plural or counted noun before it, a subject before an object of a verb
    ("five women …, two are preparing food using bowls, one is …": a woman), what a "with" holds
    too ("a bowl with two apples, one is red"); one after nouns named together ("a man and a
    woman are on the bench, one is reading") is the latest of them, no new one. A "one" who is
    dressed ("one in a red shirt") or holds something ("the other one is holding a spade") is of
    the latest person, when one was named."""
    mentions: list[tuple[NounPosi, bool, bool]] = []  # (noun, a subject, named with others)
    for n, fact in enumerate(facts + extras):
        # "a boy and a girl are …": the nouns of one list, in one fact or a fragment and the next
        together = len(fact.dependents) > 1 or (
            n < len(facts) and fact.after_and and n > 0 and _is_fragment(facts[n - 1])
        )
        for np in fact.dependents:
            if not (np.elided or np.pronoun) and np.drop is None:
                mentions.append((np, fact.verb_at is None or np.first < fact.verb_at, together))
    mentions.sort(key=lambda m: m[0].first)

    def name(np: NounPosi, dressed: bool) -> None:
        before = [m for m in mentions if m[0].last < np.first]
        # "two men sitting on chairs in front of a shop, another one is standing at the door": a
        # landmark that a later phrase placed ("the chairs are in front of the shop") is where the
        # clause's things are, not one of them: "one" is of what the text is about, when it named one
        placed = [m for m in before if m[0].role != "supporter"]
        before = placed or before
        people = [m for m in before if lx.is_person(m[0].lemma)]
        groups = [m for m in before if m[0].quantity >= 2]
        if dressed and people:
            found = people[-1]
        elif np.det in ("one", "def") and groups:
            found = ([m for m in groups if m[1]] or groups)[-1]
        else:
            found = before[-1] if before else None
        if found is None:
            np.lemma = np.lemma or "one"  # the linker names it from the sentences before, or warns
            return
        antecedent, _, together = found
        np.lemma, np.plural, np.count, np.elided = antecedent.lemma, False, None, False
        np.antecedent = antecedent
        if np.det == "one" and antecedent.quantity == 1 and together and not np.attrs:
            np.det = "def"  # "a man and a woman …, one is reading": one of them, the woman

    for fact in facts:
        dressed = any(r.supporters and all(lx.is_clothing(s.lemma) for s in r.supporters) for r in fact.relations)
        if fact.holder is not None and fact.holder.elided:
            name(fact.holder, True)  # "…, the one on the right is holding a book": the holder
        for np in fact.dependents + fact.standalone:
            if np.elided:
                name(np, dressed)
        for np in (s for r in fact.relations for s in r.supporters):
            if np.elided:  # "a small box is on the big one" (`posi._supporting_one`)
                name(np, False)


def _join(facts: list[Fact], sink: Sink, registry: Registry, extras: list[Fact] | None = None) -> list[Fact]:
    _name_elided(facts, extras or [])
    # "two men, one in a red shirt …": the elided one is one of the nouns before, no co-dependent
    # ("a blue car and a red one are parked …" is)
    picking = {
        id(f)
        for f in facts
        if any(
            np.det in ("one", "def") and np.antecedent is not None and np.antecedent.quantity >= 2
            for np in f.dependents
        )
    }
    _hand_place_to_holder(facts, registry)
    joined: list[Fact] = []
    going_on: set[int] = set()  # the facts that go on with a "with" list (`_goes_on_with_list`)
    closed: set[int] = set()  # the holders whose "with" list an "and" went on with
    broken: set[int] = set()  # the holders whose list the sentence's own list came after
    waiting_nouns: list[NounPosi] = []
    waiting_closed = False  # the waiting list ended in an "and": "sofas and armchairs"
    holders: set[int] = set()  # the waiting nouns that hold a "with" list: "a lake with reeds …"
    for n, fact in enumerate(facts):
        if not (fact.dependents or fact.relations or fact.standalone):
            if fact.described:
                joined.append(fact)  # "the back wall is white": nothing to place, a wall for "it"
            continue  # "In the garden," once the place has left
        holder = joined[-1].held_by if joined else None
        # "a building with palm trees, benches and flags": a list after a comma is the holder's
        # while its "with" list has no "and" yet and the list goes on to one
        comma = holder is not None and id(holder) not in closed and _list_ahead(facts, n, holder, registry)
        if joined and _goes_on_with_list(joined[-1], fact, registry, comma):
            # the list's own nouns are held, up to its first "and": "with columns and arches and the
            # high-rise buildings of a city" names the city's buildings, no companions of its own
            hold = id(holder) not in broken and id(holder) not in closed
            if fact.and_right_before:
                closed.add(id(holder))
            # "two desks, each with a lamp and a chair": one of every listed noun apiece, too
            each = any(
                r.name == HOLDING and r.each and len(r.supporters) == 1 and r.supporters[0] is holder
                for f in extras or []
                for r in f.relations
            )
            listed = _held_too(fact, holder, registry, hold, each)  # "a church with towers and windows"
            going_on.update(id(f) for f in listed)
            joined.extend(listed)
            continue
        if _is_fragment(fact) and fact.placed:
            # "a man on a street, a forest in the background", "a bench on the left, two dogs in the
            # park": the place that went placed its block's nouns (and the bare nouns waiting before
            # them, "a boy and a girl on the street"); they wait for no later relation, and are no
            # supporters of the block before
            fact.dependents[:0] = waiting_nouns
            waiting_nouns = []
            joined.append(fact)
            continue
        if _is_fragment(fact) and id(fact) in picking:
            if waiting_nouns:  # "two chairs: one red, one blue": the chairs come first
                joined.append(Fact(waiting_nouns, [], waiting_nouns[0].span))
                waiting_nouns = []
            joined.append(fact)  # "two cars …, a red one and a blue one": each is one of them
            continue
        if _is_fragment(fact):
            if fact.opens_with and not waiting_nouns and _list_ends_in_a_region(facts[n + 1 :]):
                # "cottages in the foreground, with a lake and hills in the background": the list's
                # region is the lake's too, the scene's parts the "with" adds
                waiting_nouns.extend(fact.dependents)
                waiting_closed = fact.and_right_before
            elif joined and _after_fronted(joined, fact):
                # "On the table, a vase", "on the left (before the man) a desk and a vase": the
                # phrases set in front are the fragment's; it is no further supporter of the last one
                fact.last_role, fact.fronted = "dependent", True
                joined.append(fact)
            elif joined and _after_part(joined[-1], fact):
                joined.append(fact)  # "a whiteboard on the front wall and twenty desks": the desks are not on it
            elif joined and id(joined[-1]) in going_on:
                # "a castle with towers and arches, a river": the river is the sentence's, not the castle's
                main = next((f for f in reversed(joined) if id(f) not in going_on), None)
                if joined[-1].held_by is not None:
                    broken.add(id(joined[-1].held_by))  # "… and trees": the river's list, not the castle's
                if main is None:
                    joined.append(fact)
                else:
                    _append_fragment(main, fact, registry)
            elif joined and _placed_item_before(joined[-1], registry):
                joined.append(fact)  # "a shower on the left, a toilet and a sink": the toilet is not on the left
            elif joined and joined[-1].relations and joined[-1].last_role == "supporter" and _has_company(fact, extras):
                # "a bookshelf next to the door, an armchair with a lamp behind it": a noun its own
                # "with" places things by is an item of its own, no further landmark of the last
                joined.append(fact)
            elif joined and not (joined[-1].placed and not joined[-1].relations):
                # (after nouns placed where avdtc cannot say, the fragment waits for its own list:
                # "the roofs below, the sea and two islands in the distance")
                _append_fragment(joined[-1], fact, registry)
            elif n + 1 < len(facts) and _goes_on_with_list(
                fact,
                facts[n + 1],
                registry,
                fact.held_by is not None and _list_ahead(facts, n + 1, fact.held_by, registry),
            ):
                # "a landscape with trees and houses in the background": what comes after the
                # "with" list goes on with that list, not with the landscape
                joined.append(fact)
            else:
                waiting_nouns.extend(fact.dependents)
                waiting_closed = fact.and_right_before
                if fact.held_by is not None or fact.list_holder is not None:
                    holders.update(id(np) for np in fact.dependents)
            continue
        if waiting_nouns and fact.of_place and not fact.dependents and any(id(np) in holders for np in waiting_nouns):
            # "a lake with reeds in the foreground and snowy peaks in the background": the region
            # was the peaks', which set the scene; not the lake's, whose list it ends (as after a
            # holder that has its place, `_share_dependents`)
            joined.append(Fact(waiting_nouns, [], waiting_nouns[0].span))
            joined.append(Fact([], [], fact.span, standalone=_named(fact)))
            waiting_nouns = []
            continue
        if waiting_nouns and (_refers_back(fact) or _names_again(waiting_nouns, fact) or id(fact) in picking):
            joined.append(Fact(waiting_nouns, [], waiting_nouns[0].span))  # "a sofa and a TV, and between them …"
            waiting_nouns = []
        elif waiting_nouns and _described_apart(waiting_nouns, fact):
            # "a blackboard and more kids sitting at their desks": the participle is the kids'
            joined.append(Fact(waiting_nouns, [], waiting_nouns[0].span))
            waiting_nouns = []
        elif waiting_nouns and (
            _item_of_its_own(fact, waiting_closed, facts[n + 1 :]) or _placed_its_company(waiting_nouns, fact, extras)
        ):
            # "a hall with sofas and armchairs, a piano on the left", "a wardrobe, a lamp on the desk
            # and a rug on the floor": the place is the piano's, the lamp's, not the whole list's
            joined.append(Fact(waiting_nouns, [], waiting_nouns[0].span))
            waiting_nouns = []
        elif waiting_nouns and (by_part := _holder_by_its_part(waiting_nouns, holders, fact)) is not None:
            # "a car with bikes and boxes on the roof", "a house with a bench and pots under the
            # window": where on its holder the list's last item is, which says nothing of where the
            # holder is (as `constructions` reads one item); the holder is not on its own roof
            joined.append(Fact(waiting_nouns, [], waiting_nouns[0].span))
            waiting_nouns = []
            fact.with_part = [(fact.dependents[0].lemma, by_part.lemma, r.span, False) for r in fact.relations]
            fact.relations, fact.held_by = [RelationPosi(HOLDING, [by_part], fact.span)], by_part
        elif waiting_nouns and _support_not_for_holder(waiting_nouns, holders, fact, registry):
            # "a restaurant with tables and chairs on a terrace": the list's last things stand on
            # what the holder does not stand on (`_takes_support`); the holder stays out of it
            joined.append(Fact(waiting_nouns, [], waiting_nouns[0].span))
            waiting_nouns = []
        elif waiting_nouns:
            fact.dependents[:0] = waiting_nouns
            waiting_nouns = []
        if _completes_previous(joined, fact):
            # "There are three apples and two pears in the basket": both are in the basket
            joined[-1].dependents.extend(fact.dependents)
            joined[-1].relations = fact.relations
            continue
        joined.append(fact)
    if waiting_nouns:
        joined.append(Fact(waiting_nouns, [], waiting_nouns[0].span))
    return _turn_passives(_share_dependents(joined, sink))


def _drop_non_objects(
    fact: Fact, sink: Sink, warned: set[int], registry: Registry, placed: set[int], room: NounPosi | None = None
) -> None:
    _only_a_body_part(fact)
    for r in fact.relations:
        if is_both_sides(r.phrase):  # "on both sides of the corridor"
            r.supporters = [(side_walls(s, s) if s.part == "room" else None) or s for s in r.supporters]
        elif room is not None and not fact.standalone and sink.source is not None:
            # "in the corridor, benches on both sides": a room's sides only where nothing else in
            # the clause may be what has them ("a bed stands with a nightstand on each side")
            text = sink.source.text
            r.supporters = [(side_walls(room, s) if _names_both_sides(r, s, text) else None) or s for s in r.supporters]
    for r in fact.relations:
        spec = registry.get(r.name)
        inside = spec is not None and spec.support == "inside"
        for s in r.supporters:
            if r.phrase in lx.TEMPORAL_PREPOSITIONS and _an_occasion(s):
                s.drop = "time"  # "before noon", "before the match", "before dinner": when, not where
            elif s.drop == "building":
                # "in the library" vs "behind the garage"; "at the bakery" too is where one is, for
                # an establishment WordNet reads as a place ("a taxi at the hotel" stands by a building)
                at_place = r.name == "at" and lx.is_establishment(s.lemma)
                s.drop = "place" if inside or at_place else None
            elif s.drop == "non-physical" and lx.is_time(s.lemma):
                s.drop = "time"  # "at night", "in the morning": when, not where
            elif inside and s.drop in (None, "non-physical") and not (s.pronoun or s.part) and lx.is_condition(s.lemma):
                s.drop = "condition"  # "a church in the sun", "a gate in the shade": light, not a place
            elif inside and _the_view(s, placed):
                # "cows in a green landscape", "a deer in the scenery", "a girl in the photo": the
                # view itself, whatever the catalog models for the noun (its landscape is a painting)
                s.drop = "frame"
    for np in fact.nouns:
        if np.drop == "abstract":
            # a noun with a physical reading that stands in a spatial relation means that reading
            related = bool(fact.relations) and (np in fact.dependents or np.role == "supporter")
            np.drop = None if related else "non-physical"
    for np in fact.nouns:
        for attr, report, code, message in (
            (
                "likeness",
                sink.note,
                "nlp-look",
                "'{}' says what '{}' looks like, which avdtc does not model; it is left out",
            ),
            (
                "unshown_colour",
                sink.warning,
                "nlp-colour",
                "'{}' names no one colour avdtc can show; '{}' keeps its own colour",
            ),
        ):
            said = getattr(np, attr)
            if said is not None and np.drop is None:
                setattr(np, attr, None)  # said once
                report(message.format(said[0], np.lemma), said[1], code=code)
        if np.count_said is not None and np.drop is None:
            said, span = np.count_said
            np.count_said = None  # said once
            if np.count_rounded:  # "2.5 apples": no whole count was said
                sink.warning(
                    f"'{said}' is no whole number of things; avdtc makes {np.quantity} '{np.lemma}'",
                    span,
                    code="nlp-count-rounded",
                )
            else:  # "twenty or so", "20-30": a rough count, read as its number (the larger of a range)
                sink.note(
                    f"'{said}' is a rough count; avdtc makes {np.quantity} '{np.lemma}'", span, code="nlp-count-rough"
                )
        if np.body_of is not None and np.drop is None:
            part, span = np.body_of
            np.body_of = None  # said once
            for r in fact.relations:
                if getattr(registry.get(r.name), "support", None) == "inside" and np in r.supporters:
                    r.name = HOLDING  # "a baby in the woman's arms": held by her, not inside her
            who = f"'{np.lemma}'" if np.lemma else f"the one '{np.pronoun}' names"  # "at his feet"
            sink.note(
                f"'{part}' is a part of the body of {who}, which avdtc does not model; the relation is to {who}",
                span,
                code="nlp-body-owner",
            )
    for np in fact.nouns:
        if np.drop == "building":
            np.drop = None
        if np.drop is not None and id(np) not in warned and _DROP_MESSAGES[np.drop] is not None:
            warned.add(id(np))
            template = _DROP_MESSAGES[np.drop]
            # a place that sets the scene is how the text was read, not a loss: a note, which
            # --Werror leaves alone; the other drops lose something the user wrote
            report = sink.note if np.drop in _INFORMATIONAL else sink.warning
            report(template.format(np.lemma, np.lemma), np.noun_span, code=f"nlp-{np.drop}")
    _free_standing_walls(fact, registry)
    had_dependents = bool(fact.dependents) and not all(np.drop == "body" for np in fact.dependents)
    shown = any(np.drop == "depicted" for np in fact.dependents)
    places = bool(fact.dependents) and all(np.drop == "place" for np in fact.dependents)
    foreign = had_dependents and all(np.drop == "foreign" for np in fact.dependents)
    # a wall or a corner is never an object: only a supporter; a bare fragment keeps it, for the
    # join may make it one ("in front of a brick wall and a blue wall", `_drop_parts`)
    fragment = _is_fragment(fact)
    for np in fact.dependents:
        if np.drop is None and np.part and not fragment and np.part != "room":
            # "the walls are painted blue": what the clause says of the room's part is not modelled
            sink.warning(
                f"'{np.lemma}' is a part of the room, not an object of its own; what this says of it is left out",
                np.noun_span,
                code="nlp-part",
            )
            if not (np.plural or (np.count or 1) > 1):  # "the walls are white": no one wall for "it"
                fact.described.append(np.part)  # "… and a clock hangs on it": the wall
    fact.dependents = [np for np in fact.dependents if np.drop is None and not (np.part and not fragment)]
    if foreign:
        # "higiene es salud on the side wall": the relations were the foreign words'; what they
        # named stays in the scene, unrelated (no one else's dependent takes them)
        fact.standalone += [s for r in fact.relations for s in r.supporters if not (s.pronoun or s.part or s.drop)]
        fact.relations = []
    # "a blue sky in the background": the relations placed the place, which sets the scene
    fact.of_place = places and not fact.standalone
    fact.standalone = [np for np in fact.standalone if np.drop is None and not np.part]
    opens = min((r.span.start for r in fact.relations), default=0)
    # only a noun before the relations: "someone in the second row looking out of the window" —
    # the window, the object of a later participle, is not in the row; nor does a picture take
    # over the relations of what it shows ("a poster shows a horse in front of a barn")
    heirs = [np for np in fact.standalone if np.span.end <= opens]
    if had_dependents and not fact.dependents and heirs and fact.relations and not shown:
        # "A lamp hangs from the ceiling above the table": with the place gone, the relation is
        # the lamp's (the thing the clause is about), not lost with the place
        np = heirs[-1]
        fact.standalone.remove(np)
        np.role = "dependent"
        fact.dependents = [np]
    kept = []
    for r in fact.relations:
        gone = [s for s in r.supporters if s.drop is not None]
        lost = bool(gone)
        r.supporters = [s for s in r.supporters if s.drop is None]
        spec = registry.get(r.name)
        if lost and not r.supporters and (region := region_of_place(registry, r.phrase)) is not None:
            # "in the middle of the room", "at the back of the garden": the scene's own region
            r.name = region
            kept.append(r)
        elif r.supporters or (spec is not None and spec.arity == 0):
            kept.append(r)
        elif lost and (region := _region_of_a_places_part(registry, r, gone)) is not None:
            r.name = region  # "at the centre of the square": the scene's own centre
            kept.append(r)
        elif lost:
            fact.placed = True
            for s in gone:
                if s.of_part and s.drop in _NO_OBJECT_PLACES:
                    # "lanterns at the corners of the yard": no room's corners, no object's corners
                    room = f" (nor is it a room's {s.of_part})" if s.of_part in ROOM_PARTS else ""
                    sink.warning(
                        f"the {s.of_part} of the {s.lemma}, which sets the scene, is no object to place by{room}; "
                        f"'{r.phrase}' is left out",
                        r.span,
                        code="nlp-place-part",
                    )
        else:
            sink.warning(
                f"the relation '{r.name}' has no object after it; it is ignored", r.span, code="nlp-no-supporter"
            )
            # "the roofs of the old town below, the sea and two islands in the distance": the text
            # said where its nouns are, unmodelled; they are no items of the list after them
            fact.placed = bool(fact.dependents)
    fact.relations = kept


_NO_OBJECT_PLACES = frozenset({"place", "frame"})  # the scene itself or the view of it: no object to be by


def _region_of_a_places_part(registry: Registry, r: RelationPosi, gone: list[NounPosi]) -> str | None:
    """The scene region a part of a place that sets the scene names with the relation's phrase
    ("at the centre of the square", "on the left side of the park"), when there is one."""
    if r.supporters or not gone or any(not (s.of_part and s.drop in _NO_OBJECT_PLACES) for s in gone):
        return None
    return region_of_place(registry, f"{r.phrase} the {gone[0].of_part} of")


def _names_both_sides(r: RelationPosi, np: NounPosi, text: str) -> bool:
    """Whether a relation phrase and its side noun with no "of" say both sides ("on both sides")."""
    if np.drop != "part" or np.of_part or np.pronoun or np.lemma not in ("side", "sides"):
        return False
    return is_both_sides(f"{r.phrase} {' '.join(text[np.span.start : np.span.end].lower().split())}")


def _room_noun(facts: list[Fact]) -> NounPosi | None:
    """The room noun a sentence names ("in the corridor"), if any."""
    for fact in facts:
        for np in [*fact.dependents, *fact.standalone, *(s for r in fact.relations for s in r.supporters)]:
            if np.part == "room" and not np.pronoun:
                return np
    return None


def _an_occasion(np: NounPosi) -> bool:
    """A time or an event after a preposition that says when too (`lexicon.TEMPORAL_PREPOSITIONS`):
    one WordNet reads so ("the wedding", "the match"), or a bare situation ("before dinner",
    "before school"), not a thing the catalog models ("before the fire")."""
    if np.pronoun or np.part:
        return False
    if np.drop == "place":  # "sunset" is a place too (the west), but mostly a time
        return (np.det == "bare" and np.lemma in lx.SITUATIONS) or lx.is_time(np.lemma)
    return np.drop in (None, "non-physical", "abstract", "time") and lx.is_occasion(np.lemma)


def _the_view(np: NounPosi, placed: set[int]) -> bool:
    """A view (`lexicon.is_view`) things are in, which no relation of its own places: the view the
    text describes ("cows in the landscape"), not a photo that is a thing ("in the photo on the desk")."""
    return np.drop is None and not (np.pronoun or np.part) and id(np) not in placed and lx.is_view(np.lemma.split()[-1])


def region_of_place(registry: Registry, phrase: str) -> str | None:
    """The scene region (arity 0) whose phrase is `phrase` without its "of" ("in the middle of" →
    in_centre), when the place it names is the scene itself; None otherwise."""
    if not phrase.endswith(" of"):
        return None
    bare = phrase[: -len(" of")]
    # "along the left side of the road" is no region's phrase, but "the left side" is only
    # "on the left side" or "at the left side": that region's (`phrases.side_tails`)
    tail = bare.split(" ", 1)[-1] if bare.count(" ") >= 2 else None
    tails = set()
    for candidate, name in registry.phrases():
        spec = registry.get(name)
        if spec is None or spec.arity != 0:
            continue
        if candidate == bare:
            return name
        if tail is not None and candidate.split(" ", 1)[-1] == tail:
            tails.add(name)
    return tails.pop() if len(tails) == 1 else None


def _described_apart(nouns: list[NounPosi], fact: Fact) -> bool:
    """A participle phrase after a coordination ("X and Y sitting at …") describes the nearest
    noun, not X, when X is not the kind of noun Y is: a thing and people or animals, who sit,
    stand and wait; "a man and a woman sitting at a table" are both at it."""
    if not (fact.dependents and fact.relations and fact.relations[0].participle) or fact.has_verb:
        return False
    beings = {lx.is_being(np.lemma) for np in fact.dependents if not np.pronoun}
    return len(beings) == 1 and all(not np.pronoun and lx.is_being(np.lemma) not in beings for np in nouns)


def _item_of_its_own(fact: Fact, closed: bool, later: list[Fact]) -> bool:
    """A comma sets the fact apart from the bare nouns waiting before it, and its relation is its
    own item's, not the whole list's: the waiting list was `closed` by an "and" ("sofas and
    armchairs, a piano on the left"), or an "and" goes on after it with one more item, which makes
    it a middle item of the list ("a wardrobe, a lamp on the desk and a rug on the floor", "a
    stove, a sink under the window and a fridge"). After the list's last item the list shares it
    ("sand, stones and boulders in the background")."""
    if fact.and_right_before or fact.has_verb or not fact.dependents:
        return False
    if closed:
        return True
    following = next((f for f in later if f.dependents or f.relations or f.standalone), None)
    return bool(
        following is not None and following.and_right_before and following.dependents and not following.has_verb
    )


def _hand_place_to_holder(facts: list[Fact], registry: Registry) -> None:
    """ "a bowl with apples and bananas on the table", "a vase with roses and tulips on the
    windowsill": after a "with" list, "and" and one more thing the holder holds on or in it, the
    place is the holder's (a bowl stands on a table), and the thing goes on with the list (in the
    bowl); only where the holder plausibly takes that place (`_takes_support`), so "a stall with
    fruit and vegetables in baskets" keeps the baskets for the vegetables."""
    for previous, fact in zip(facts, facts[1:]):
        holder = previous.held_by
        if (
            holder is None
            or holder not in previous.dependents
            or previous.relations
            or previous.has_verb
            or not fact.and_right_before
            or fact.has_verb
            or fact.standalone
            or not fact.dependents
            or not fact.relations
        ):
            continue
        if lx.is_being(holder.lemma) or any(np.pronoun or np.part or lx.is_being(np.lemma) for np in fact.dependents):
            continue
        if not all(_held_on_or_in(holder, np, registry) for np in fact.dependents):
            continue
        if not all(_takes_support(holder, r, registry) or _stands_by(holder, r, registry) for r in fact.relations):
            continue
        previous.relations, fact.relations = fact.relations, [RelationPosi(HOLDING, [holder], fact.span)]
        fact.held_by = holder


def _held_on_or_in(holder: NounPosi, np: NounPosi, registry: Registry) -> bool:
    name = held_relation(holder.lemma, np.lemma, np.quantity, registry)
    return getattr(registry.get(name) if name else None, "support", None) in _STANDS


def _takes_support(holder: NounPosi, r: RelationPosi, registry: Registry) -> bool:
    """Whether the holder, a thing the catalog knows, stands on or in the relation's one supporter,
    a thing the catalog knows with a top or an inside it fits on or in."""
    support = getattr(registry.get(r.name), "support", None)
    if support not in _STANDS or r.negated or len(r.supporters) != 1:
        return False
    s = r.supporters[0]
    kind = lx.kind_like(holder.lemma)
    if s.pronoun or s.drop is not None or kind is None:
        return False
    if s.part:
        return s.part == "floor" or s.part.startswith("corner")  # "… and books in the corner": the box's
    base = lx.kind_like(s.lemma)
    if base is None:
        return False
    building = is_building_kind(holder.lemma) or kind.category == "building"  # "an inn": the catalog's house
    if base.ground and building and not is_raised_ground(s.lemma):
        # "a restaurant with tables and chairs on a terrace": a building's flat ground (a terrace, a
        # courtyard) is where its list stands, not what the building stands on (a hill is)
        return False
    if base.flat or base.ground:
        return True  # a rug, a terrace, a meadow: what stands on the floor stands on it
    if support == "top":
        return base.surface and fits_on_top(base, kind)
    return base.container and max(footprint_ratios(kind, base)) <= 1.0


def _stands_by(holder: NounPosi, r: RelationPosi, registry: Registry) -> bool:
    """Whether the relation is a side one ("next to", "in front of") to one supporter that would not
    fit on the holder's top, a thing the catalog knows or a window or door: "a desk with a lamp and
    a telephone next to the window" is a desk by the window (the telephone is on it); "a table with
    a cup and a plate next to the vase" keeps the plate by the vase, on the table."""
    spec = registry.get(r.name)
    if spec is None or spec.side is None or spec.support or r.negated or len(r.supporters) != 1:
        return False
    s, kind = r.supporters[0], lx.kind_like(holder.lemma)
    if s is holder or s.pronoun or s.part or s.drop is not None or kind is None or kind.ground or kind.flat:
        return False
    base = lx.kind_like(s.lemma)
    if base is None or base.ground:
        return False
    return not fits_on_top(kind, base) or base.opening or base.wall_mount


def _goes_on_with_list(previous: Fact, fact: Fact, registry: Registry, comma: bool = False) -> bool:
    """A verbless block right after a "with" list names more of what the holder comes with ("a
    church with towers and windows", "a field with bushes and barns in the background"): things,
    not people or animals, which are the holder's companions in the clause ("a man with a hat
    and a woman"). After a comma only when `comma` (`_list_ahead`)."""
    holder = previous.held_by
    if holder is None or not holder.lemma or fact.has_verb or fact.standalone or not fact.dependents:
        return False
    if not (fact.and_right_before or comma):
        return False  # "a castle with towers and arches, a river and trees": the sentence's own list
    regions = all(not r.supporters for r in fact.relations)  # only scene regions, or none
    if not regions and not _among_parts(fact, holder, registry):
        return False  # "a sofa with cushions and a lamp beside it", "… and a table by the window"
    return all(not (np.pronoun or np.part or np.elided) and not lx.is_being(np.lemma) for np in fact.dependents)


def _list_ahead(facts: list[Fact], n: int, holder: NounPosi, registry: Registry) -> bool:
    """Whether the blocks from the `n`-th on are a bare list of things that ends after an "and"
    ("…, benches and flags", "…, lamps and flags in front" once that names the holder), with no
    verb, no relation of its own (a scene region aside) and no people or animals."""
    for fact in facts[n:]:
        if fact.has_verb or fact.standalone or not fact.dependents:
            return False
        if any(r.supporters and not all(s is holder for s in r.supporters) for r in fact.relations) and not (
            _among_parts(fact, holder, registry)
        ):
            return False  # "a bag with boxes of tea, a pen and a card on a table": the sentence's
        if any(np.pronoun or np.part or np.elided or lx.is_being(np.lemma) for np in fact.dependents):
            return False
        if fact.and_right_before or _all_parts(fact, holder, registry):
            return True  # "…, red doors, …": the holder's parts are in no list but the holder's
    return False


def _by_its_side(holder: NounPosi, held: list[NounPosi], registry: Registry) -> bool:
    """Whether what a holder comes with stands beside or around it, not on or in it, nor worn."""
    if holder.pronoun:
        return True  # the linker knows what "it" is, and decides
    for np in held:
        name = held_relation(holder.lemma, np.lemma, np.quantity, registry)
        spec = registry.get(name) if name else None
        if spec is None or spec.support:
            return False
    return True


def _all_parts(fact: Fact, holder: NounPosi, registry: Registry) -> bool:
    """Whether the block names only parts of the holder (a body part only of a being: a leaflet
    in a bag is no part of it)."""
    return bool(holder.lemma) and all(
        not np.pronoun
        and held_relation(holder.lemma, np.lemma, np.quantity, registry) is None
        and (lx.is_being(holder.lemma) or not lx.is_body_part(np.lemma))
        for np in fact.dependents
    )


def _among_parts(fact: Fact, holder: NounPosi, registry: Registry) -> bool:
    """A block of parts of the holder placed against its parts ("…, red doors and brown bricks
    below the windows"): where on the holder they are, which makes it a part of the holder's list."""
    if holder.pronoun or not holder.lemma or not fact.dependents or not fact.relations:
        return False
    return _all_parts(fact, holder, registry) and all(
        r.supporters and all(_own_part(holder, s) for s in r.supporters) for r in fact.relations
    )


def _own_part(holder: NounPosi, np: NounPosi) -> bool:
    if np.pronoun:
        return False
    return np.drop is None and is_own_part(holder.lemma, np.lemma, bool(np.part))


def _held_too(fact: Fact, holder: NounPosi, registry: Registry, hold: bool = True, each: bool = False) -> list[Fact]:
    """The facts of a block that goes on with a "with" list: its parts of the holder are held by
    it (the linker leaves them out with a note), with no region of their own (they are where
    their holder is); its other nouns keep their own relations ("a landscape with trees and
    houses in the background": the houses are in it), or, with none, are held too when `hold`
    ("a desk with a laptop and a mug": on it), and the list goes on after both."""
    among = _among_parts(fact, holder, registry)
    parts = [np for np in fact.dependents if held_relation(holder.lemma, np.lemma, np.quantity, registry) is None]
    others = [np for np in fact.dependents if np not in parts]
    out = []
    if parts:
        out.append(Fact(parts, [RelationPosi(HOLDING, [holder], fact.span)], fact.span, held_by=holder))
        if among:  # "… brown bricks below the windows": where on the holder, left out with them
            out[-1].with_part = [(parts[0].lemma, holder.lemma, r.span, True) for r in fact.relations]
            fact.relations = []
    if others:
        fact.dependents, fact.held_by = others, holder
        if hold and not fact.relations:  # "a desk with a laptop, a mug and a lamp": all of them the desk's
            fact.relations = [RelationPosi(HOLDING, [holder], fact.span, each=each)]
        elif hold and all(region_side(registry.get(r.name)) is not None for r in fact.relations):
            # "a van with small bikes on the left and big bikes on the right": the holder's too,
            # on its right (the linker reads the side against the holder: `Linker._sides_of_holder`)
            fact.relations[:0] = [RelationPosi(HOLDING, [holder], fact.span, each=each)]
        out.append(fact)
    return out


def _only_a_body_part(fact: Fact) -> None:
    """ "…, having his hands in his pockets", "a kid holding her other hand": a clause about a part
    of someone's body places nothing; its landmarks that are parts too (pockets) go with it, the
    things and people it names stay in the scene, unrelated (not handed to the clause before)."""
    if not fact.dependents or not all(np.drop == "body" for np in fact.dependents):
        return
    for r in fact.relations:
        for s in r.supporters:
            if s.drop is not None or s.pronoun or s.part:
                continue
            if lx.is_component(s.lemma):
                s.drop = "posture"  # kept among the standalone nouns for its note only
            if s not in fact.standalone:
                fact.standalone.append(s)
    fact.relations = []
    fact.placed = True


def _free_standing_walls(fact: Fact, registry: Registry) -> None:
    """A wall that is itself placed ("a house and a wall in front of it") or that people and
    animals sit or stand on ("a woman sitting on a low wall") is a free-standing wall, the
    catalog's kind: an object, not the room's wall (docs/architecture.md §13), which holds what
    hangs on it and what stands against it. A wall the text names by its side stays the room's."""
    # an outdoor place that sets the scene ("a wall in the garden", "along the road") places it
    # too: such a place sets no room (§13), so the wall cannot be a room's
    named = [s for r in fact.relations for s in r.supporters if not s.part and s.drop in (None, "place")]
    for np in fact.dependents:
        if np.part == "wall" and named:
            np.part = None
    on_top = registry.supporting("top")
    beings = [np for np in fact.dependents if np.lemma and not np.pronoun]
    if on_top is None or not beings or not all(lx.is_being(np.lemma) for np in beings):
        return
    if any(getattr(registry.get(r.name), "support", None) == "hanging" for r in fact.relations):
        return  # "a fan on the wall above the bed": hung on the room's wall over something (§13)
    for r in fact.relations:
        if r.name == on_top.name:
            for s in r.supporters:
                if s.part == "wall":
                    s.part = None


def _is_fragment(fact: Fact) -> bool:
    """A bare noun phrase between cuts: nouns, no relation, no verb of its own."""
    # "…, facing away from the fireplace": a noun after a phrase with no relation joins nothing
    return (
        bool(fact.dependents) and not fact.relations and not fact.has_verb and not fact.standalone and not fact.unknown
    )


def _completes_previous(joined: list[Fact], fact: Fact) -> bool:
    """A verbless "and NP REL NP" after a clause with nouns but no relation shares its relation."""
    if not (joined and fact.after_and and fact.relations and fact.dependents and not fact.has_verb):
        return False
    previous = joined[-1]
    # "people are in the street and a cloud in the background": the people have their place;
    # "two armchairs and a table between them": the armchairs are what the table is between
    placed = previous.placed or previous.unknown or _refers_back(fact) or _names_again(previous.dependents, fact)
    return bool(previous.dependents) and not previous.relations and previous.has_verb and not placed


def _names_again(nouns: list[NounPosi], fact: Fact) -> bool:
    """A supporter of the fact names one of `nouns` again ("two beds with a blanket and a lamp
    in between the two beds"): those nouns are its landmarks, not its co-dependents."""
    heads = {np.lemma.split()[-1] for np in nouns if np.lemma and not np.pronoun}  # "single beds" … "the beds"
    return any(
        any(s is np for np in nouns)  # "a building with lamps and flags in front": of the building itself
        or (s.det == "def" and s.lemma and s.lemma.split()[-1] in heads)
        for r in fact.relations
        for s in r.supporters
    )


def _refers_back(fact: Fact) -> bool:
    """A supporter of the fact is a pronoun ("between them", "on it"): the nouns before are its antecedents."""
    return any(s.pronoun not in (None, lx.RECIPROCAL) for r in fact.relations for s in r.supporters)


def _after_fronted(joined: list[Fact], fragment: Fact) -> bool:
    """A bare noun phrase after a comma or a bracket that follows only relation phrases, set in
    front of the sentence or of a clause of their own ("On the table, a vase", "in front of the
    house (under a tree) a bench", "…, a lamp, and behind it, a chair"): it is what they place, not
    one more of their supporters, which an "and" would join ("in front of the sofa and the armchair")."""
    if fragment.and_right_before or fragment.has_verb:
        return False
    run = 0
    for f in reversed(joined):
        if not (f.relations and not f.dependents and not f.has_verb and f.holder is None and f.held_by is None):
            break
        run += 1
    return run > 0 and (run == len(joined) or joined[-run].after_and)


def _before_fronted(facts: list[Fact], n: int) -> bool:
    """The n-th fact, phrases only, is set in front of the bare noun phrase they place (`Fact.fronted`)."""
    for fact in facts[n + 1 :]:
        if fact.dependents or not fact.relations:
            return fact.fronted
    return False


def _after_part(previous: Fact, fragment: Fact) -> bool:
    """A fragment after a room part that names no part is no second wall: a thing of its own."""
    return bool(
        previous.relations
        and previous.last_role == "supporter"
        and all(s.part for s in previous.relations[-1].supporters)
        and not any(np.part for np in fragment.dependents)
    )


def _placed_item_before(previous: Fact, registry: Registry) -> bool:
    """Whether the fact before a bare noun phrase is an item of a list that its own relation placed,
    written after its noun ("a shower on the left", "a vase on the table"): the noun phrase after
    it is the next item, not one more thing in the same place nor a second thing the vase stands
    on. A fronted relation ("on the left a shower, a toilet …"), a relation after a verb, or a side
    phrase whose landmarks the list goes on with ("a cat next to the sofa, the bed and the lamp")
    shares its place with what follows."""
    if previous.has_verb or previous.holder is not None or not previous.relations or not previous.dependents:
        return False
    last = previous.relations[-1]
    if (
        previous.last_role == "supporter"
        and last.supporters
        and getattr(registry.get(last.name), "support", None) is None
    ):
        return False
    first_relation = min(r.span.start for r in previous.relations)
    return all(np.span.end <= first_relation for np in previous.dependents)


def _append_fragment(previous: Fact, fragment: Fact, registry: Registry) -> None:
    if (
        previous.relations
        and previous.last_role == "supporter"
        and _wears_no_being(previous.relations[-1], fragment, registry)
    ):
        previous.standalone.extend(fragment.dependents)  # "… wearing a hat (except for two kids)": no kid worn
    elif previous.relations and previous.last_role == "supporter":
        previous.relations[-1].supporters.extend(fragment.dependents)
        for np in fragment.dependents:
            np.role = "supporter"
    else:
        previous.dependents.extend(fragment.dependents)


def _support_not_for_holder(nouns: list[NounPosi], holders: set[int], fact: Fact, registry: Registry) -> bool:
    """Whether the fact goes on with the "with" list of the waiting holder after an "and" and holds
    its things on or in one thing the holder would not stand on or in (`_takes_support`)."""
    holder = nouns[-1]
    if id(holder) not in holders or holder.pronoun or not holder.lemma or lx.is_being(holder.lemma):
        return False
    if not fact.and_right_before or fact.has_verb or not fact.dependents or not fact.relations:
        return False
    supports = [r for r in fact.relations if getattr(registry.get(r.name), "support", None) in _STANDS]
    return len(supports) == len(fact.relations) and not any(_takes_support(holder, r, registry) for r in supports)


def _has_company(fragment: Fact, extras: list[Fact] | None) -> bool:
    """Whether a "with" construction (`extras`) places things by a noun of the fragment."""
    nouns = {id(np) for np in fragment.dependents}
    return any(
        id(s) in nouns for f in extras or [] if f.dependents for r in f.relations if not r.negated for s in r.supporters
    )


def _holder_by_its_part(nouns: list[NounPosi], holders: set[int], fact: Fact) -> NounPosi | None:
    """The waiting holder of a "with" list that the fact goes on with after an "and", when every
    landmark of the fact is a part of that holder ("… and boxes on the roof" of a car) or its own
    ("a cupboard with plates and cups on its shelves"); else None."""
    holder = nouns[-1]
    if id(holder) not in holders or holder.pronoun or not holder.lemma or lx.is_being(holder.lemma):
        return None
    if not fact.and_right_before or fact.has_verb or fact.standalone or not fact.dependents or not fact.relations:
        return None
    if any(np.pronoun or np.part or lx.is_being(np.lemma) for np in fact.dependents):
        return None
    landmarks = [s for r in fact.relations for s in r.supporters]
    if not landmarks or any(not r.supporters or r.negated for r in fact.relations):
        return None
    # "on its shelves": the thing's own, said of what "it" is
    return holder if all(_own_part(holder, s) or s.possessive == "its" for s in landmarks) else None


def _placed_its_company(nouns: list[NounPosi], fact: Fact, extras: list[Fact] | None) -> bool:
    """ "a pier with boats on the left, a hotel on the right": the last waiting noun holds a "with"
    list that its block already placed (a region or a relation of the companions' own), so the
    block said where its things are and is an item of its own; the relation after the comma is
    the next item's, not the whole list's ("sand, stones and boulders in the background")."""
    if fact.and_right_before or fact.has_verb or not fact.dependents or not nouns:
        return False
    last = nouns[-1]
    return any(
        f.relations
        and f.relations[0].name == HOLDING
        and len(f.relations[0].supporters) == 1
        and f.relations[0].supporters[0] is last
        and any(r.name != HOLDING and not r.inherited and not r.negated for r in f.relations[1:])
        for f in extras or []
    )


def _wears_no_being(r: RelationPosi, fragment: Fact, registry: Registry) -> bool:
    """The last relation dresses someone in clothes, and the fragment after it names people or
    animals: no one wears them, they are in the scene of their own."""
    return (
        getattr(registry.get(r.name), "support", None) == "inside"
        and bool(r.supporters)
        and all(not s.pronoun and lx.can_wear(s.lemma) for s in r.supporters)
        and bool(fragment.dependents)
        and all(not np.pronoun and lx.is_being(np.lemma) for np in fragment.dependents)
    )


def _turn_passives(facts: list[Fact]) -> list[Fact]:
    """A passive phrase that found its dependent in another block ("the table is in the middle of
    the room, surrounded by four chairs", "a pond, surrounded by reeds") turns round there: the
    chairs are around the table, which keeps its other relations."""
    out: list[Fact] = []
    for fact in facts:
        out.append(fact)
        turned = [r for r in fact.relations if r.passive and r.supporters and fact.dependents]
        for r in turned:
            fact.relations.remove(r)
            others, r.supporters, r.passive = r.supporters, list(fact.dependents), False
            for np in others:
                np.role = "dependent"
            out.append(Fact(others, [r], r.span))
    return out


def _subjects_only(previous: Fact, fact: Fact) -> list[NounPosi] | None:
    """The subject of the clause before, when a clause with a verb and no subject of its own
    follows one whose verb also has objects ("… are preparing food using bowls, two are standing
    behind them"); None when the clause before has no verb, or names only its subject."""
    if not (fact.has_verb and previous.has_verb and previous.verb_at is not None and previous.dependents):
        return None
    if previous.relations or previous.holder is not None:
        return None  # what the clause before says of its objects stays theirs
    subjects = [d for d in previous.dependents if d.last < previous.verb_at]
    return subjects if subjects and len(subjects) < len(previous.dependents) else None


def _listed_before_and(facts: list[Fact], n: int) -> bool:
    """The n-th fact, phrases only, is an item of a list of phrases closed by "and" after it ("on the
    table, on the shelf and on the sill": the shelf's)."""
    for fact in facts[n + 1 :]:
        if fact.dependents or fact.has_verb or not fact.relations:
            return False
        if fact.and_right_before:
            return True
    return False


def _whole_of_picked(out: list[Fact], fact: Fact) -> Fact | None:
    """ "two men, one in a red shirt, are standing by the van": a clause with a plural verb and no
    subject after one picked out of a plural ("one", "the one on the left") is about the plural,
    the clause that named it; a singular verb ("…, one in a red shirt, is standing …") is the
    one's. The fact whose dependent that plural is, or None."""
    if not (fact.plural_verb and out and out[-1].dependents):
        return None
    picked = out[-1].dependents
    whole = picked[0].antecedent
    if whole is None or not all(np.antecedent is whole for np in picked) or whole.quantity < 2:
        return None
    return next((f for f in reversed(out[:-1]) if any(np is whole for np in f.dependents)), None)


def _share_dependents(facts: list[Fact], sink: Sink) -> list[Fact]:
    """Relations with no dependent go to the previous clause's dependent, else to the next one's."""
    out: list[Fact] = []
    pending: list[Fact] = []
    for n, fact in enumerate(facts):
        if fact.relations and not fact.dependents and fact.of_place:
            listing = bool(out) and out[-1].held_by is not None  # "a church with towers and a sky in …"
            if out and out[-1].dependents and not (out[-1].relations or out[-1].placed or listing) and not pending:
                out[-1].relations.extend(fact.relations)  # "trees, rocks and a grey sky in the background"
            else:  # "palms in the foreground and a blue sky in the background": nobody else's relations
                out.append(Fact([], [], fact.span, standalone=_named(fact)))
            continue
        if fact.relations and not fact.dependents:
            subjects = _subjects_only(out[-1], fact) if out and not pending else None
            if subjects:
                # "two of them are preparing food using four bowls, two are standing behind them":
                # a clause of its own with no subject is about the subject before, not the verb's objects
                previous = out[-1]
                previous.standalone += [d for d in previous.dependents if d not in subjects]
                previous.dependents = subjects
                previous.relations.extend(fact.relations)
            elif (whole := _whole_of_picked(out, fact)) is not None:
                whole.relations.extend(fact.relations)  # "two men, one in a red shirt, are standing …"
            elif out and out[-1].dependents and not pending and not _before_fronted(facts, n):
                if fact.after_and or _listed_before_and(facts, n):
                    # "cups in the sink and on the shelf", "on the bed, on the chair and on the
                    # floor": a place of its own, side by side with the first
                    for r in fact.relations:
                        r.coordinated = True
                out[-1].relations.extend(fact.relations)
            else:
                pending.append(fact)
            if fact.standalone:  # its other nouns stay in the scene, whoever takes its relations
                out.append(Fact([], [], fact.span, standalone=fact.standalone))
                fact.standalone = []
            continue
        if pending and fact.dependents:
            borrowed = [r for p in pending for r in p.relations]
            if fact.holder is not None:  # "On the shelf, a box has two toys in it": the box is on it
                out.append(Fact([fact.holder], borrowed, fact.span, fact.has_verb))
            else:
                fact.relations[:0] = borrowed
            pending = []
        out.append(fact)
    for p in pending:
        for r in p.relations:
            sink.warning(
                f"the relation '{r.name}' has no dependent object; it is ignored", r.span, code="nlp-no-dependent"
            )
            # "Hope is on the table": the relation goes, the table stays in the scene
            out.append(Fact([], [], r.span, standalone=[s for s in r.supporters if not (s.pronoun or s.part)]))
    return out
