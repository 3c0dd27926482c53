"""English front end, paper §3.1.2 "Roles" and "Ordering": turn a block's items into reordered facts.

The paper reads every block as Preposition → Supporter → Dependent, whatever order the text
used: the supporter is the noun right after a relation phrase (two for "between X and Y"), the
dependent is the other noun. So "On the table is a vase" and "The vase is on the table" give the
same `Fact`. A second support phrase right after a supporter places that supporter ("the books
are on the shelf above the desk"); a passive "surrounded by" swaps the roles; "not" marks the
relations negated. With / of / has constructions are read first (`constructions`).
"""

from __future__ import annotations

from ..ir import Span
from ..relations import ANY_SIDE, Registry
from . import lexicon as lx
from .block_meaning import HOLDING, SOURCE, Fact, RelationPosi
from .constructions import as_part_phrases, bind_holder, holding_subject, of_constructions, with_constructions
from .coordination import region_of_place
from .dress import FINITE_VERBS, WEARING, dressed_in_colours, wear_marks, worn_plurals
from .ellipsis import mark_ellipses
from .framing import mark_frames
from .holding import fits_on_top
from .nounphrase import Item, NounPosi
from .phrases import RelationMark, approximates, is_particle, is_passive
from .room import places_dependent
from .tokens import Word, make_span


def read_facts(items: list[Item], span: Span, has_verb: bool, registry: Registry, words: list[Word]) -> list[Fact]:
    """The main fact of a block, then the facts of its with / of / has constructions."""
    extra: list[Fact] = []
    mark_frames(items, words)
    items, away = _turned_away(items, registry, words)
    facts = _read_facts(items, span, has_verb, registry, words, extra)
    facts[0].unknown += away
    return facts


def _read_facts(
    items: list[Item], span: Span, has_verb: bool, registry: Registry, words: list[Word], extra: list[Fact]
) -> list[Fact]:
    items = _writing_surfaces(_sources(items, words), registry)
    items = _twin_idioms(_looks(items, registry, words, extra), registry, words, extra)
    items = _implicit_them(_reciprocals(_supporting_one(_elided_one(items))), registry)
    items = wear_marks(dressed_in_colours(worn_plurals(items, words, registry), registry), registry)
    items = of_constructions(as_part_phrases(items, extra), extra, registry)
    last = max(_nps(items), key=lambda np: np.first, default=None)
    items = mark_ellipses(items, words, registry)
    named = max((np for np in _nps(items) if np.ellipsis is None), key=lambda np: np.first, default=None)
    before = len(extra)
    items = with_constructions(items, extra, registry, words)
    holding = holding_subject(items)
    if holding is None:
        main = _assign_roles(items, span, has_verb, registry, words, None, extra)
        main.held_by = (
            next(
                (
                    f.relations[0].supporters[0]
                    for f in extra[before:]
                    if f.dependents and f.dependents[0] is last and f.relations and f.relations[0].name == HOLDING
                ),
                None,
            )
            or next(  # "a house with a blue front, …": a side of the holder, left out, opens its list too
                (f.held_by for f in extra[before:] if f.dependents and f.dependents[0] is last and f.held_by),
                None,
            )
        )
        # "a cabinet with a TV on top (and a plant beside)": the holder of the list the block ends in
        main.list_holder = main.held_by or next(
            (
                f.relations[0].supporters[0]
                for f in extra[before:]
                if f.dependents and f.dependents[0] is named and f.relations and len(f.relations[0].supporters) == 1
            ),
            None,
        )
        return [main] + extra
    holder, verb = holding
    own = items[:verb]  # "the bowl on the table (contains apples)": the holder's own relations
    if any(isinstance(x, RelationMark) for x in own):
        extra.append(_assign_roles(own, span, has_verb, registry, words, None, extra))
    inside = isinstance(items[verb], Word) and items[verb].lemma.lower() in lx.CONTAINING_VERBS
    contains = registry.supporting("inside") if inside else None  # "the suitcase contains a cat": in it
    rest = items[verb + 1 :]
    # "a girl holding a balloon stands beside a bench": the later verb's relations are the girl's;
    # "a girl is holding a balloon beside a bench": where a person holds a thing is where the person
    # is, the thing held (a relation to "it", or one in the air, stays the thing's)
    clause = _holders_clause(rest, words)
    held_so = isinstance(items[verb], Word) and items[verb].lemma.lower() in lx.HOLDING_IN_HAND
    if clause is None and held_so and lx.is_being(holder.lemma) and _holders_relations(rest, registry, words):
        clause = next(k for k, x in enumerate(rest) if isinstance(x, RelationMark))
    if clause is not None:
        extra.append(_assign_roles([holder] + rest[clause:], span, has_verb, registry, words, None, extra))
        rest = rest[:clause]
    main = _assign_roles(
        [holder] + rest,
        span,
        has_verb,
        registry,
        words,
        holder,
        extra,
        contains.name if contains is not None else HOLDING,
    )
    main.holder = holder
    if clause is None and not any(s is holder for r in main.relations for s in r.supporters):
        main.standalone.append(holder)  # "a boy holds a kite above the trees": the boy stays in the scene
    main.list_holder = holder  # "the shelf holds books on top and boxes inside": the shelf's too
    return [main] + extra


# what a phrase after it does not place: a place that sets the scene, an arrangement
_NO_PLACE = frozenset({"place", "formation"})


def _a_formation(np: NounPosi) -> bool:
    """ "in a row", "in a long queue": how some stand; "in the last row", "in the second row" is a
    row of seats one sits in, a place in a room or a bus."""
    if np.drop not in (None, "non-physical", "abstract") or np.pronoun or np.part or np.ordinal is not None:
        return False
    return np.det in ("indef", "bare") and lx.is_formation(np.lemma)


def _owned_body(np: NounPosi, words: list[Word]) -> bool:
    """A part of a person's body named with a possessive pronoun of a person ("on his back", "in
    her arms"; "its head" may be an animal's or a picture's)."""
    return np.drop == "body" and words[np.first].tag == "PRP$" and words[np.first].lower in _PERSONS_POSSESSIVES


_PERSONS_POSSESSIVES = frozenset({"his", "her", "their", "my", "your", "our"})


def _holders_clause(rest: list[Item], words: list[Word]) -> int | None:
    """Where a later clause of the holder starts after what it holds: a verb, or a relation phrase
    opening with a participle ("standing beside"), after a noun."""
    seen = False
    for j, x in enumerate(rest):
        if isinstance(x, NounPosi):
            seen = True
        elif seen and isinstance(x, Word) and _is_verb(x) and x.tag != "VBN":
            return j
        elif seen and isinstance(x, RelationMark) and words[x.first].tag in ("VBG", "VBZ", "VBP", "VBD"):
            return j
        elif isinstance(x, RelationMark):
            return None
    return None


def _holders_relations(rest: list[Item], registry: Registry, words: list[Word]) -> bool:
    """Whether the relation phrases after what a person holds are the person's: none is to "it"
    or "them" (the held thing's holder) or to what the holder has ("in her left hand"), none puts
    a thing in the air, and a noun is held before them."""
    marks = [(k, x) for k, x in enumerate(rest) if isinstance(x, RelationMark)]
    if not marks or not any(isinstance(x, NounPosi) for x in rest[: marks[0][0]]):
        return False
    for k, mark in marks:
        spec = registry.get(mark.name)
        nxt = rest[k + 1] if k + 1 < len(rest) else None
        # "at the back": a scene region's stand-in, no "it" of the held thing
        region = isinstance(nxt, NounPosi) and nxt.ellipsis is not None and nxt.ellipsis.region
        if spec is None or spec.support == "hanging" or (isinstance(nxt, NounPosi) and nxt.pronoun and not region):
            return False
        if isinstance(nxt, NounPosi) and words[nxt.first].tag == "PRP$":
            return False
    return True


def _turned_away(items: list[Item], registry: Registry, words: list[Word]) -> tuple[list[Item], list]:
    """ "facing directly away from the horse", "turned slightly away from the fire": a turn, an
    adverb, then "away from" (which alone is `far_from`): the whole is the relation whose phrase is
    the turn and "away from" ("facing away from", "turned away from") when the registry has one;
    else, after a relation that turns its dependent, a phrase without a relation, reported (the
    turn is the other way round; not `far_from` either)."""
    out: list[Item] = []
    away: list[tuple[str, Span]] = []
    names: dict[str, str] | None = None
    for k, x in enumerate(items):
        if not (isinstance(x, RelationMark) and words[x.first].lower in lx.TURNED_AWAY and out):
            out.append(x)
            continue
        j = len(out) - 1
        while j > 0 and isinstance(out[j], Word) and out[j].pos == "ADV" and out[j].relation is None:
            j -= 1  # "directly", "slightly"
        head = out[j]
        tail = " ".join(w.lower for w in words[x.first : x.last + 1])
        if isinstance(head, RelationMark):
            turns = [" ".join(w.lower for w in words[head.first : head.last + 1])]
            first = head.first
        elif isinstance(head, Word) and head.is_verbish:
            turns, first = [head.lower, head.lemma.lower()], head.i
        else:
            out.append(x)
            continue
        if names is None:
            names = dict(registry.phrases())
        name = next((names[f"{t} {tail}"] for t in turns if f"{t} {tail}" in names), None)
        if name is not None:
            out[j:] = [RelationMark(first, x.last, name, make_span(words[first].start, x.span.end))]
            continue
        spec = registry.get(head.name) if isinstance(head, RelationMark) else None
        if spec is None or not spec.orients:
            out.append(x)
            continue
        nxt = items[k + 1] if k + 1 < len(items) else None
        noun = nxt.lemma if isinstance(nxt, NounPosi) else ""
        end = nxt.span.end if isinstance(nxt, NounPosi) else x.span.end
        phrase = " ".join(w.lower for w in words[head.first : x.last + 1])
        away.append((f"{phrase} the {noun}".strip(), make_span(head.span.start, end)))
        del out[j:]  # both phrases go; the noun stays, unrelated
    return out, away


SOURCE_PHRASES = (("out", "of"), ("from",))


def _sources(items: list[Item], words: list[Word]) -> list[Item]:
    """ "kids eating out of bowls", "a girl drinks from a bottle", "a man takes a cake out of the
    box": "out of" or "from" after a verb of eating, drinking or taking (its object between, or
    none) is what it is done from, SOURCE (the linker puts that with the one who does it), not
    `outside` nor a phrase without a relation."""
    out: list[Item] = []
    for k, x in enumerate(items):
        if isinstance(x, RelationMark) and words[x.first].lower == "out":
            first, last = x.first, x.last
        elif isinstance(x, Word) and x.lower == "from" and x.relation is None:
            first = last = x.i
        else:
            out.append(x)
            continue
        if tuple(w.lower for w in words[first : last + 1]) in SOURCE_PHRASES and _after_source_verb(items, k):
            out.append(RelationMark(first, last, SOURCE, make_span(words[first].start, words[last].end)))
        else:
            out.append(x)
    return out


def _after_source_verb(items: list[Item], k: int) -> bool:
    """Whether item k follows a verb of eating, drinking or taking, with at most its object between."""
    nouns = 0
    for x in reversed(items[:k]):
        if isinstance(x, NounPosi):
            nouns += 1
            if nouns > 1 or lx.shows_things(x.lemma):
                return False  # "she takes a photo from the bridge": where she takes it from
        elif isinstance(x, RelationMark):
            return False
        elif isinstance(x, Word) and (x.is_verbish or x.tag.startswith("VB")) and x.pos != "AUX":
            return x.lemma.lower() in lx.SOURCE_VERBS or x.lower in lx.SOURCE_VERBS
    return False


def _writing_surfaces(items: list[Item], registry: Registry) -> list[Item]:
    """ "a teacher is writing on the blackboard", "a woman paints on a canvas": "on" right after a
    verb of making marks is the surface the marks go on; the one who
    makes them stands in front of it, never on it. A ground ("drawing on the floor", "chalk on the
    pavement") is where one kneels or stands: "on" stays."""
    front: str | None = None
    out: list[Item] = []
    for k, x in enumerate(items):
        nxt = items[k + 1] if k + 1 < len(items) else None
        spec = registry.get(x.name) if isinstance(x, RelationMark) else None
        if _written_in(items, k, spec):
            # "a girl writing in her exercise book", "drawing in a sketchbook": what one writes in
            # is what it is done in (SOURCE: on what the writer is at, else with the writer), no
            # place the writer is in
            out.append(RelationMark(x.first, x.last, SOURCE, x.span))
            continue
        if (
            spec is None
            or spec.support != "top"
            or x.first != x.last  # one word of the relation of a top: "on", "upon", "onto"
            or not isinstance(nxt, NounPosi)
            or nxt.pronoun
            or nxt.drop not in (None, "abstract")  # "on the form": a thing, once its role is known
            or lx.is_ground_kind(nxt.lemma)
            or not _after_writing_verb(items, k)
        ):
            out.append(x)
            continue
        if front is None:
            front = dict(registry.phrases()).get("in front of", "")
        out.append(RelationMark(x.first, x.last, front, x.span) if front else x)
    return out


def _written_in(items: list[Item], k: int, spec) -> bool:
    """Whether item k is the one word of the relation of an inside ("in") right after a verb of
    making marks, before a thing smaller than a person: "writing in her notebook" (but "writing
    in the car", "drawing in the sand": there the one who writes is)."""
    x, nxt = items[k], items[k + 1] if k + 1 < len(items) else None
    return (
        spec is not None
        and spec.support == "inside"
        and x.first == x.last
        and isinstance(nxt, NounPosi)
        and not nxt.pronoun
        and nxt.drop is None
        and not lx.is_ground_kind(nxt.lemma)
        and _smaller_than(nxt.lemma, WRITER)
        and _after_writing_verb(items, k)
    )


WRITER = "person"  # the catalog kind of one who writes (what is written in is smaller)


def _after_writing_verb(items: list[Item], k: int) -> bool:
    """Whether item k follows right after a verb of making marks in the active ("writes", "is
    drawing"; not "painted on the wall", what is on it), or after its object when that is no thing
    to place ("writing a sentence on the board", left out with its note). With a thing between
    ("drawing a picture on the wall", "writes a letter on the desk") the phrase is the thing's."""
    for x in reversed(items[:k]):
        if isinstance(x, NounPosi) and x.drop in (None, "abstract", "part", "building", "place", "room", "body"):
            return False
        elif isinstance(x, RelationMark):
            return False
        elif isinstance(x, Word) and (x.is_verbish or x.tag.startswith("VB")) and x.pos != "AUX":
            return x.tag != "VBN" and x.lemma.lower() in lx.WRITING_VERBS
    return False


def _looks(items: list[Item], registry: Registry, words: list[Word], extra: list[Fact]) -> list[Item]:
    """ "a flag in the shape of a heart", "a cake in the form of a star", "a villa in the style of
    a castle": "in" a noun of how a thing looks, "of" and a noun is the thing's look, no place (the
    heart is no object to put the flag in); avdtc models no shapes, so the phrase is left out with
    a warning. A group's noun ("in a line of cars", "in a circle of chairs") stays a group."""
    out: list[Item] = []
    k = 0
    while k < len(items):
        x = items[k]
        spec = registry.get(x.name) if isinstance(x, RelationMark) and x.first == x.last else None
        if spec is not None and spec.support == "inside" and k + 3 < len(items):
            look, of, what = items[k + 1], items[k + 2], items[k + 3]
            if (
                isinstance(look, NounPosi)
                and isinstance(of, Word)
                and of.lower == "of"
                and isinstance(what, NounPosi)
                and not (look.pronoun or look.part or what.pronoun or what.part)
                and look.lemma not in lx.QUANTITY_NOUNS
                and lx.is_look(look.lemma)
            ):
                span = make_span(x.span.start, what.span.end)
                what.lemma = " ".join(w.lower for w in words[x.first : what.last + 1])
                what.drop, what.noun_span = "look", span
                extra.append(Fact([what], [], span))  # only for its warning
                k += 4
                continue
        out.append(x)
        k += 1
    return out


def _twin_idioms(items: list[Item], registry: Registry, words: list[Word], extra: list[Fact]) -> list[Item]:
    """ "two girls walk arm in arm", "they stand side by side", "hand in hand": a body part or a
    side, a preposition and the same noun again, bare, is an idiom of being close together, not a
    thing in another: the nouns before it stand beside each other (the relation of the idiom with
    "with" after it when the registry has one: "face to face" as "face to face with"). With no
    noun before it in its block (", arm in arm") it names no one: left out, with a warning."""
    out: list[Item] = []
    k = 0
    while k < len(items):
        if not _twin_at(items, k):
            out.append(items[k])
            k += 1
            continue
        a, b = items[k], items[k + 2]
        span = make_span(a.span.start, b.span.end)
        phrase = " ".join(w.lower for w in words[a.first : b.last + 1])
        name = dict(registry.phrases()).get(f"{phrase} with")
        beside = registry.at_side(ANY_SIDE)
        name = name or (beside.name if beside is not None else None)
        after = items[k + 3] if k + 3 < len(items) else None
        if name is not None and isinstance(after, Word) and after.lower == "with" and after.i == b.last + 1:
            # "a bench stands side by side with a table": beside the table
            out.append(RelationMark(a.first, after.i, name, make_span(a.span.start, after.end)))
            k += 4
            continue
        if name is None or not any(isinstance(x, NounPosi) and x.drop != "frame" for x in out):
            a.lemma, a.drop, a.noun_span = phrase, "idiom", span
            extra.append(Fact([a], [], span))  # only for its warning
        else:
            out.append(RelationMark(a.first, b.last, name, span))
            out.append(NounPosi.unnamed(span, first=b.first, last=b.last, det="def", pronoun=lx.RECIPROCAL))
        k += 3
    return out


def _twin_at(items: list[Item], k: int) -> bool:
    """Whether items k, k+1, k+2 are one bare singular noun, a one-word preposition and that noun
    again, word after word, the noun a body part or a side ("arm in arm", "side by side")."""
    if k + 2 >= len(items):
        return False
    a, mid, b = items[k], items[k + 1], items[k + 2]
    if not (isinstance(a, NounPosi) and isinstance(b, NounPosi)) or a.pronoun or b.pronoun:
        return False
    if isinstance(mid, RelationMark):
        first, last = mid.first, mid.last
    elif isinstance(mid, Word) and mid.pos == "ADP":
        first = last = mid.i
    else:
        return False
    if not (first == last and a.last + 1 == first and last + 1 == b.first and a.first == a.last == b.first - 2):
        return False
    if a.lemma != b.lemma or a.det != "bare" or b.det != "bare" or a.plural or b.plural or a.count or b.count:
        return False
    return a.lemma in lx.PARTS or lx.is_body_part(a.lemma)


def _reciprocals(items: list[Item]) -> list[Item]:
    """ "face each other", "opposite one another": after a relation phrase, one reciprocal pronoun."""
    out: list[Item] = []
    k = 0
    while k < len(items):
        x = items[k]
        pair = items[k : k + 2]
        after_phrase = k > 0 and isinstance(items[k - 1], RelationMark)  # the words are read only there
        words = [getattr(y, "lower", None) or getattr(y, "lemma", None) for y in pair] if after_phrase else []
        if after_phrase and words in (["each", "other"], ["one", "another"]):
            last = pair[1]
            span = make_span(pair[0].span.start, last.span.end)
            out.append(
                NounPosi.unnamed(
                    span,
                    first=items[k - 1].last + 1,
                    last=span_last(last),
                    det="def",
                    pronoun=lx.RECIPROCAL,
                )
            )
            k += 2
            continue
        out.append(x)
        k += 1
    return out


def span_last(x: Item) -> int:
    return x.last if isinstance(x, (NounPosi, RelationMark)) else x.i


def _implicit_them(items: list[Item], registry: Registry) -> list[Item]:
    """ "two beds with a nightstand in between": a two-place relation with no noun after it
    is between the things just named, as if "them" followed (docs/architecture.md §6)."""
    out: list[Item] = []
    for k, x in enumerate(items):
        out.append(x)
        spec = registry.get(x.name) if isinstance(x, RelationMark) else None
        if spec is not None and spec.arity >= 2 and not any(isinstance(y, NounPosi) for y in items[k + 1 :]):
            out.append(
                NounPosi.unnamed(
                    x.span,
                    first=x.last,
                    last=x.last,
                    det="def",
                    pronoun="them",
                )
            )
    return out


def _elided_one(items: list[Item]) -> list[Item]:
    """ "two cups, one on the table", "two men, one in a red shirt …", "the first one wearing a
    cap", "the other one is holding a spade", "one is red", "the fourth wearing a cap": "one"
    opening a block (after "the", an ordinal, "other" or "another"; "the" and an ordinal or
    "other" need none) right before a relation phrase, a verb or a colour, size or
    material word stands for a noun named before (an elided noun, named by `coordination`:
    `_name_elided`, else by the linker from the sentences before), and the phrase is about it —
    not about the next noun, a garment. "one" (or "the one") picks one of a plural named before,
    "the first one" that one, "the other one" the one not yet picked, "another one" a new one."""
    if len(items) == 1 and _coloured_one(items[0]):
        np = items[0]  # "two chairs: one red, one blue", "the second one metal": the model's noun "red"
        np.attrs, np.lemma, np.count, np.elided = _attributes_of_words([np]), "", None, True
        np.drop = None  # no "yellow" thing, so the reader dropped it
        np.det = "def" if np.ordinal is not None else "one"
        return items
    lead: list[Word] = []
    for x in items:
        if not isinstance(x, Word):
            break
        lead.append(x)
    definite = bool(lead) and lead[0].lower in lx.DEFINITE_DETS
    k = 1 if definite or (lead and lead[0].lower in ("a", "an")) else 0
    ordinal = lx.ordinal_value(lead[k].lower) if k < len(lead) else None
    other = (
        k < len(lead)
        and ordinal is None
        and lead[k].lower in (("other",) if definite else ("another",) if k == 0 else ())
    )
    det = "def" if ordinal is not None else lead[k].lower if other else "one"
    k += ordinal is not None or other
    start = k
    while k < len(lead) and lx.describes(lead[k].text):  # "a red one", "the big one"
        k += 1
    attrs = _attributes_of_words(lead[start:k])
    end = k  # the item the phrase ends with
    if k < len(lead) and lead[k].lower == "one" and (attrs or lead[0].lower not in ("a", "an")):
        j = k + 1
        pronoun = items[j + 1] if j + 1 < len(items) and j == len(lead) - 1 and lead[j].lower == "of" else None
        if isinstance(pronoun, NounPosi) and pronoun.pronoun in lx.PRONOUNS_PLURAL and not (ordinal or other):
            end, j = j + 1, j + 2  # "one of them is holding a box"
    elif k == 2 and definite and (ordinal is not None or other):
        k = end = 1  # "the fourth wearing a cap", "the other in a red coat": no "one" said
        j = 2
    else:
        return items
    while j < len(items) and isinstance(items[j], Word) and items[j].lemma.lower() == "be":
        j += 1  # "one is wearing a cap"
    said = items[j:]
    if said and all(isinstance(x, Word) and lx.describes(x.text) for x in said):
        attrs = {**_attributes_of_words(said), **attrs}  # "two chairs: one red, one blue"
        said = []
    after = said[0] if said else None
    if not (
        isinstance(after, RelationMark)
        or (isinstance(after, Word) and (_is_verb(after) or (j > k + 1 and lx.describes(after.text))))
        or (after is None and attrs)  # "…, a red one and a blue one.", "one red"
    ):
        return items
    last = items[end]
    span = make_span(lead[0].start, last.span.end if isinstance(last, NounPosi) else last.end)
    one = NounPosi.unnamed(span, first=lead[0].i, last=span_last(last), det=det, elided=True)
    one.ordinal, one.attrs = ordinal, attrs
    return [one, *items[end + 1 :]]


_ONE_DETS = frozenset({"the", "a", "an", "this", "that"})


def _supporting_one(items: list[Item]) -> list[Item]:
    """ "a small box is on the big one", "one chair is beside the other one", "the first cup is
    beside the second one": "one" after a relation phrase, with "the", an ordinal, "other" or a
    colour, size or material word before it, stands for a noun named before, as a supporter (an
    elided noun, named by `coordination`); the relation had no supporter and was lost."""
    out = list(items)
    for n in range(len(out) - 1, 0, -1):
        if not isinstance(out[n - 1], RelationMark):
            continue
        k = n
        while k < len(out) and isinstance(out[k], Word) and out[k].lower != "one":
            k += 1
        if k >= len(out) or not isinstance(out[k], Word) or k == n:
            continue
        lead = [x for x in out[n:k] if isinstance(x, Word)]
        rest = [w for w in lead if w.lower not in _ONE_DETS]
        ordinal = next((v for w in rest if (v := lx.ordinal_value(w.lower)) is not None), None)
        other = any(w.lower in ("other", "another") for w in rest)
        shown = [w for w in rest if lx.describes(w.text)]
        if len(rest) != len(shown) + (ordinal is not None) + other or not (rest or lead[0].lower == "the"):
            continue  # "on one", "beside some one"
        det = "another" if any(w.lower == "another" for w in rest) else "other" if other else "def"
        last = out[k]
        span = make_span(lead[0].start, last.end)
        one = NounPosi.unnamed(span, first=lead[0].i, last=last.i, det=det, elided=True)
        one.ordinal, one.attrs = ordinal, _attributes_of_words(shown)
        out[n : k + 1] = [one]
    return out


def _coloured_one(x: Item) -> bool:
    """A block that is only "one" and a colour, size or material word the model read as a noun
    ("one red", "the second one metal"), which names no thing of the catalog ("one orange" may)."""
    if not isinstance(x, NounPosi) or x.pronoun or x.count != 1 or " " in x.lemma or not lx.describes(x.lemma):
        return False
    return (x.det == "one" or x.ordinal is not None) and lx.kind_of(x.lemma) is None


def _attributes_of_words(words: list[Item]) -> dict[str, str]:
    """The colour, size and material the words say ("big red"), the first of each."""
    attrs: dict[str, str] = {}
    for w in words:
        text = w.lemma if isinstance(w, NounPosi) else w.text
        for key, value in lx.attribute_readings(text):
            if key not in attrs:
                attrs[key] = value
                break
    return attrs


def _the_other(items: list[Item]) -> NounPosi | None:
    """ "the other" opening a block with no noun of its own: an elided noun, named before."""
    if len(items) < 3 or not all(isinstance(x, Word) for x in items[:2]):
        return None
    the, other = items[0], items[1]
    if the.lower not in lx.DEFINITE_DETS or other.lower != "other":
        return None
    span = make_span(the.start, other.end)
    return NounPosi.unnamed(span, first=the.i, last=other.i, det="other", elided=True)


def _nps(items: list[Item]) -> list[NounPosi]:
    return [x for x in items if isinstance(x, NounPosi)]


def _supporters_after(items: list[Item], k: int, registry: Registry) -> list[NounPosi]:
    """The noun right after the phrase; for a two-place relation also the one after "and"."""
    sups = []
    spec = registry.get(items[k].name)
    if spec is not None and spec.arity == 0:  # a scene region: "in the background a house"
        return sups
    if k + 1 < len(items) and isinstance(items[k + 1], NounPosi):
        sups.append(items[k + 1])
        if (
            spec is not None
            and spec.arity >= 2
            and k + 3 < len(items)
            and isinstance(items[k + 3], NounPosi)
            and isinstance(items[k + 2], Word)
            and (items[k + 2].pos == "CCONJ" or items[k + 2].tag == "CC")
        ):
            sups.append(items[k + 3])
    return sups


def _assign_roles(
    items: list[Item],
    span: Span,
    has_verb: bool,
    registry: Registry,
    words: list[Word],
    holder: NounPosi | None,
    extra: list[Fact],
    held: str = HOLDING,
) -> Fact:
    """Supporters follow their relation phrase; the dependent is the noun that follows none."""
    relations, taken, passive, last_supporter = [], set(), False, None
    for k, x in enumerate(items):
        if isinstance(x, RelationMark):
            sups = _supporters_after(items, k, registry)
            end = sups[-1].span.end if sups else x.span.end
            rel = RelationPosi(
                x.name,
                sups,
                make_span(x.span.start, end),
                phrase=" ".join([w.lower for w in words[x.first : x.last + 1]]),
                participle=words[x.first].tag in ("VBG", "VBN"),
            )
            rel.name = _along_a_wall(rel, registry)
            taken.update(map(id, sups))
            inside = getattr(registry.get(rel.name), "support", None) == "inside"
            if inside and sups and all(_a_formation(s) for s in sups):
                for s in sups:
                    s.drop = "formation"  # "children sitting in a row (on a wall)": how they sit
            if is_passive(words, x, registry):
                passive = passive or rel  # the relation a passive ("surrounded by") names the other way
                rel.passive = True
            # "a balloon in the sky above the tree": a place sets the scene and is no object, so
            # the phrase after it places the balloon, not the sky
            stacked = last_supporter is not None and last_supporter[0] == k - 1 and items[k - 1].drop not in _NO_PLACE
            worn = stacked and _worn_by_holder(registry, last_supporter[1], rel)
            # "a woman in a red jacket on a bench": what someone wears is on no bench, the woman is
            # ("a shirt underneath a pullover": a layer under another one stays the garment's)
            stacked = stacked and not (_dresses(registry, last_supporter[1]) and not _dresses_too(rel))
            if stacked and _owned_body(items[k - 1], words):
                # "a man carrying a girl on his shoulders on a bridge", "a man with a boy on his
                # lap on a bench": the second phrase places the one whose body it is (the holder,
                # else the clause's own dependent), not his shoulders, nor the boy he holds
                if holder is not None and not holder.pronoun and lx.is_being(holder.lemma):
                    extra.append(Fact([holder], [rel], rel.span))
                else:
                    relations.append(rel)
                last_supporter = None
                continue
            if (
                worn
                or (
                    stacked
                    and _both_support(registry, last_supporter[1], rel)
                    and not places_dependent(last_supporter[1], rel, registry)
                )
                or (
                    stacked
                    and (
                        _region_of_holder(registry, last_supporter[1], rel)
                        or _side_of_holder(registry, last_supporter[1], rel)
                        or _ground_of_holder(registry, last_supporter[1], rel)
                        or _support_of_what_is_faced(registry, last_supporter[1], rel)
                        or _hung_on_the_wall(registry, last_supporter[1], rel, items)
                        or _holder_backs_to_wall(registry, last_supporter[1], rel)
                        or _source_placed(registry, last_supporter[1], rel)
                    )
                )
            ):
                # "on the shelf above the desk": the second phrase places the shelf, not the books;
                # "clouds in a grey sky in the background": the sky is in the background;
                # "kids at their desks in the background": the desks are (the kids with them);
                # "women on a bench in front of a wall": the bench is in front of the wall;
                # "a man at a table in the middle of a square": the table is in the square's middle;
                # "kids looking at a poster on the wall": the poster is on it
                # (or, the square a ground of the scene, in the square); "a dog next to a man in a
                # coat": the man wears it
                extra.append(Fact([items[k - 1]], [rel], rel.span))
            else:
                relations.append(rel)
            last_supporter = (k + len(sups) * 2 - 1, rel) if sups else None
            if worn:
                last_supporter = None  # "beside a woman in a poncho on a hill": the hill is not the poncho's
    nps = _nps(items)  # the list of items is not changed below
    candidates = [np for np in nps if id(np) not in taken]
    for np in candidates:
        if np.lemma == "one" and np.det in ("other", "another"):
            # "the other one is standing", "another one is walking": a noun named before (a new
            # one of it after "another", docs/architecture.md §6)
            np.elided, np.drop = True, None
        elif np.lemma == "one" and (np.det == "def" or (np.det == "indef" and np.attrs)) and not np.plural:
            # "the one in the front", "the second one wearing a hat", "a yellow one": one of the
            # nouns named before
            if np.count is None or np.det == "indef":
                np.elided, np.drop, np.count = True, None, None
                np.det = "def" if np.ordinal is not None else "one"
    candidates = _predicate_material(items, candidates)
    _meant_for(items)
    if not candidates and relations and (other := _the_other(items)) is not None:
        candidates = [other]  # "one bed stands under the window, the other by the door"
    if holder is not None:
        relations = bind_holder(holder, relations, candidates, held, extra)
    dependents, standalone = _choose_dependents(items, candidates, relations, words, registry)
    if holder is not None:
        dependents, standalone = _not_held_past(items, dependents, standalone)
    for rel in relations:
        rel.name = _on_an_edge(rel, dependents, registry)
    if passive and len(relations) == 1 and dependents:
        # "the table is surrounded by chairs": the chairs are around the table
        relations[0].supporters, dependents = dependents, relations[0].supporters
        relations[0].passive = False  # turned round here
    elif passive and passive in relations and passive.supporters and dependents:
        # "the table is in the middle of the room, surrounded by four chairs": only the passive
        # phrase turns round; the table keeps its place
        relations.remove(passive)
        passive.passive = False
        others, passive.supporters = passive.supporters, list(dependents)
        for np in others:
            np.role = "dependent"
        extra.append(Fact(others, [passive], passive.span))
    _to_body_owners(relations, dependents, words)
    for np in dependents + standalone:
        np.role = "dependent"
    for r in relations:
        for s in r.supporters:
            s.role = "supporter"
    negated = any(isinstance(x, Word) and (x.lower in lx.NEGATIONS or x.dep == "neg") for x in items) or any(
        np.det == "none" for np in nps
    )
    for r in relations:
        r.negated = negated
    if negated:
        _negated_existence(items, dependents + standalone, words)
    _predicative_attributes(items, dependents)
    last_role = nps[-1].role if nps and nps[-1].role else "dependent"
    fact = Fact(dependents, relations, span, has_verb, last_role, standalone)
    fact.unknown = _unknown_phrases(items, registry, words)
    if has_verb:
        fact.verb_at = next((x.i for x in items if isinstance(x, Word) and x.is_verbish and x.relation is None), None)
        fact.plural_verb = _plural_verb(items)
    return fact


_OWNER_PRONOUNS = {"his": "him", "her": "her", "their": "them"}


def _to_body_owners(relations: list[RelationPosi], dependents: list[NounPosi], words: list[Word]) -> None:
    """ "his dog lying at his feet", "a cat sleeping on her lap": a relation to a part of a
    person's body named with a possessive pronoun is to that person (the pronoun's), when what it
    places is no person, whose body it would be ("a man lying on his back" says how he lies; the
    part is left out with its note). avdtc does not model bodies (`NounPosi.body_of`)."""
    if not dependents or any(d.pronoun or lx.is_person(d.lemma) for d in dependents):
        return
    for rel in relations:
        if len(rel.supporters) != 1 or not _owned_body(rel.supporters[0], words):
            continue
        part = rel.supporters[0]
        pronoun = _OWNER_PRONOUNS.get(words[part.first].lower)
        if pronoun is None:
            continue
        owner = NounPosi.unnamed(
            part.span,
            first=part.first,
            last=part.last,
            det="def",
            pronoun=pronoun,
            block=part.block,
            body_of=(part.lemma, part.noun_span),
        )
        rel.supporters = [owner]


def _negated_existence(items: list[Item], nps: list[NounPosi], words: list[Word]) -> None:
    """ "There aren't any chairs", "there is not a single cup on the desk", "no … nor any lamp": a
    negated clause that says there is the thing, or names it with "any", says there is none of it
    — as "no chairs" does. ("A lamp isn't on the desk" keeps the lamp: only its relation is negated.)"""
    there = any(isinstance(x, Word) and x.lower == "there" and x.dep == "expl" for x in items)
    for np in nps:
        if np.drop is None and not np.pronoun and (there or words[np.first].lower == "any"):
            np.det, np.drop = "none", "negated"


ALONG = frozenset({"along", "alongside"})


def _along_a_wall(rel: RelationPosi, registry: Registry) -> str:
    """ "a bathtub along the back wall": along a wall is with the back to it, touching it (the
    relation whose wall reading that is, docs/architecture.md §13); along a thing is beside it."""
    if rel.phrase not in ALONG or not rel.supporters or not all(s.is_wall for s in rel.supporters):
        return rel.name
    spec = registry.first(lambda s: s.wall_reading == "back" and s.arity == 1)
    return rel.name if spec is None else spec.name


def _on_an_edge(rel: RelationPosi, dependents: list[NounPosi], registry: Registry) -> str:
    """ "a cup at the edge of the table", "a candle near the corner of the desk": by the edge of a
    thing's top is on that top, for what fits there; "a chair at the end of the table" stays at it."""
    spec = registry.get(rel.name)
    if (
        spec is None
        or spec.support
        or spec.arity != 1
        or spec.fixed_side is not None
        or spec.groups
        or len(rel.supporters) != 1
        or rel.supporters[0].of_part not in lx.TOP_EDGES
        or not dependents
    ):
        return rel.name
    base = lx.kind_like(rel.supporters[0].lemma)
    if base is None or not base.surface:
        return rel.name
    if any(lx.is_being(d.lemma) or not fits_on_top(base, lx.kind_like(d.lemma)) for d in dependents):
        return rel.name
    top = registry.supporting("top")
    return rel.name if top is None else top.name


def _unknown_phrases(items: list[Item], registry: Registry, words: list[Word]) -> list[tuple[str, Span]]:
    """ "through the ring", "across the river": a spatial preposition that names no relation, with
    its noun, so that the linker's caller can say so (the noun is still placed, unrelated)."""
    if not any(
        isinstance(x, Word) and x.relation is None and (x.pos == "ADP" or x.lower in lx.SPATIAL_HEADS) for x in items
    ):
        return []  # no word either loop below starts from: most blocks
    one_word = registry.one_word_phrases()  # with lx.SPATIAL_PREPOSITIONS: the words tested below
    unknown, heads = [], set()
    for head, before, np in zip(items, items[1:], items[2:]):
        if (  # "out of the car", "parallel to the wall": a two-word phrase no relation has
            isinstance(np, NounPosi)
            and not np.pronoun
            and isinstance(head, Word)
            and head.relation is None
            and head.lower in lx.SPATIAL_HEADS
            and isinstance(before, Word)
            and before.relation is None
            and before.lower in lx.SPATIAL_HEAD_LINKS
        ):
            unknown.append((f"{head.lower} {before.lower} the {np.lemma}", make_span(head.start, np.span.end)))
            heads.add(id(before))
    for before, np in zip(items, items[1:]):
        if id(before) in heads:
            continue
        if (
            isinstance(np, NounPosi)
            and not np.pronoun
            and isinstance(before, Word)
            and before.relation is None
            and before.pos == "ADP"
            and (before.lower in lx.SPATIAL_PREPOSITIONS or before.lower in one_word)
            and not approximates(words, before)
            and not is_particle(words, before)
        ):
            unknown.append((f"{before.lower} the {np.lemma}", make_span(before.start, np.span.end)))
    return unknown


def _region_of_holder(registry: Registry, first: RelationPosi, second: RelationPosi) -> bool:
    """A scene region right after the one supporter of a relation places that supporter, the
    nearest noun (what rests on it, sits at it or stands by it is there too), unless the supporter
    is a place or a room part, which the region cannot place (docs/architecture.md §15). "In the
    middle of a square" after it is such a region too: the region of a place, read once the place
    has left (`coordination`)."""
    spec, region = registry.get(first.name), registry.get(second.name)
    if spec is None or region is None or len(first.supporters) != 1:
        return False
    if region.arity != 0 and not _region_of_a_place(registry, second):
        return False
    holder = first.supporters[0]
    inside = spec.support == "inside"  # "people in a church": the church is a place to be in
    if inside and lx.is_clothing(holder.lemma):
        return False  # "a man in a red coat in the background": what he wears is where he is
    return (
        (holder.drop is None or (holder.drop == "building" and not inside)) and not holder.part and not holder.pronoun
    )


def _region_of_a_place(registry: Registry, rel: RelationPosi) -> bool:
    """ "in the middle of a square", "at the back of the room": a phrase that, with its place (or
    the room) gone, names a scene region."""
    return (
        bool(rel.supporters)
        and all(s.drop in ("place", "room") for s in rel.supporters)
        and region_of_place(registry, rel.phrase) is not None
    )


def _side_of_holder(registry: Registry, first: RelationPosi, second: RelationPosi) -> bool:
    """A side phrase (or "between") right after the supporter of a supporting relation places that
    supporter, unless what it names could stand on that supporter too: "three women on a bench in
    front of a wall" (the bench is in front of it), "a man on a motorbike in front of a shop", "a
    man in a hammock between two palm trees" (what has no top that things stand on holds only its
    own dependent), but "a lamp on the desk behind the laptop" (the laptop is on the desk as well,
    docs/architecture.md §7). After what one sits or stands at, a much bigger landmark beside or
    above it places that thing: "a girl at a desk in front of a building", "tourists at a table
    under a tree". After "around" a thing, the phrase places the thing, the ring with it: "chairs
    around a table by the window", "tourists around a guide in front of the cathedral"."""
    spec, side = registry.get(first.name), registry.get(second.name)
    if spec is None or side is None:
        return False
    sided = side.side is not None or (side.arity == 2 and side.support is None and not side.groups)
    close = spec.orients and spec.arity == 1 and spec.support is None and spec.side is None
    if not (sided or (close and side.support == "below")):
        return False
    ring = spec.groups and spec.arity == 1 and sided  # "tourists around a guide in front of the cathedral"
    if spec.support not in ("top", "inside") and not close and not ring:
        return False
    if len(first.supporters) != 1 or not second.supporters or (len(second.supporters) != 1 and side.arity != 2):
        return False
    holder, others = first.supporters[0], second.supporters
    if holder.drop is not None or holder.part or holder.pronoun:
        return False
    if any(o.pronoun or o.drop not in (None, "building") for o in others):
        return False
    if ring:  # what stands around a thing goes with it: the thing is there ("chairs around a table by the window")
        return True
    if close and side.support == "below":
        # "tourists at a table under a tree", "a boy at the desk under the window": what one sits
        # at stands under it (a person or a door one stands at is under nothing of its own)
        kind = lx.kind_like(holder.lemma)
        return kind is not None and not kind.opening and not lx.is_being(holder.lemma)
    if close:  # "a girl sitting at a desk in front of a building": the desk is in front of it
        return all(_much_bigger(o.lemma, holder.lemma) for o in others)
    base = lx.kind_like(holder.lemma)
    if base is None:
        return False
    # a building or a ground (a terrace, a meadow) stands on no one's top: "sheep in the meadow
    # behind the terrace" puts the meadow behind it
    if all(lx.is_building(o.lemma) or lx.is_ground_kind(o.lemma) for o in others):
        return True
    if base.ground or base.flat:
        # "a girl on the grass next to her dog": the dog is on the grass as well; "men on a lawn
        # in front of a house": a house stands on no lawn, the lawn is in front of it
        return all((kind := lx.kind_like(o.lemma)) is not None and kind.category == "building" for o in others)
    if not base.surface and spec.support == "top":
        return True  # "a man on a horse next to a fountain": nothing else stands on a horse
    # "kids in a car in front of a house" (the car is), "a dog in the car next to a suitcase" (a
    # suitcase is in a car too: the dog is beside it)
    return not any(fits_on_top(base, lx.kind_like(o.lemma)) for o in others)


def _ground_of_holder(registry: Registry, first: RelationPosi, second: RelationPosi) -> bool:
    """A support phrase naming a ground (a square, a terrace, a lawn) right after the supporter of
    a relation that does not hold its dependent up places that supporter: "a man sitting at a
    bench in a square", "a dog beside a bench on the lawn" (the bench is in, on it; the man and the
    dog stand by it, at its level)."""
    spec, sup = registry.get(first.name), registry.get(second.name)
    if spec is None or sup is None or spec.support or spec.arity != 1 or sup.support not in ("top", "inside"):
        return False
    if len(first.supporters) != 1 or len(second.supporters) != 1:
        return False
    holder, ground = first.supporters[0], second.supporters[0]
    if holder.drop is not None or holder.part or holder.pronoun or lx.is_being(holder.lemma):
        return False
    return ground.drop is None and not ground.pronoun and lx.is_ground_kind(ground.lemma)


def _support_of_what_is_faced(registry: Registry, first: RelationPosi, second: RelationPosi) -> bool:
    """A support phrase right after what a relation turns the dependent to from a distance
    (facing, opposite: "looking at", "watching") places that thing, when it can be so placed:
    "three kids looking at a poster on the wall", "a man looks at a photo of his dog on the desk",
    "a cat watching a bird in the cage" (the poster is on the wall, the kids look at it), but "a
    cat facing the window on the sofa" (no window stands on a sofa: the cat is on it)."""
    spec, sup = registry.get(first.name), registry.get(second.name)
    if spec is None or sup is None or spec.wall_reading not in ("face", "across") or sup.support is None:
        return False
    if len(first.supporters) != 1 or len(second.supporters) != 1:
        return False
    faced, place = first.supporters[0], second.supporters[0]
    if faced.drop is not None or faced.part or faced.pronoun or place.pronoun or place.drop is not None:
        return False
    if place.part:
        return place.part != "floor"  # a thing on a wall, under the ceiling; on the floor is anyone's
    kind = lx.kind_of(faced.lemma)
    if kind is not None and kind.opening:
        return False  # a window or a door stands on nothing: "a cat facing the window on the sofa"
    if sup.support in ("top", "inside"):
        return not _smaller_than(place.lemma, faced.lemma)  # "a parrot on the branch", "a TV on the dresser"
    return True  # under, above: what is looked at is there


def _hung_on_the_wall(registry: Registry, first: RelationPosi, second: RelationPosi, items: list[Item]) -> bool:
    """ "three boys looking at a picture on the wall", "a sofa under a painting on the wall": "on"
    a room's wall right after a thing that hangs on walls hangs that thing there, unless the
    clause is about a thing that hangs on walls itself ("a mirror above the shelf on the wall":
    the mirror is on it, docs/architecture.md §13). People and sofas are not mounted on walls."""
    spec = registry.get(second.name)
    if spec is None or spec.support != "top" or not second.supporters or not all(s.is_wall for s in second.supporters):
        return False
    if len(first.supporters) != 1:
        return False
    thing = first.supporters[0]
    if thing.drop is not None or thing.part or thing.pronoun or not lx.hangs_on_wall(thing.lemma):
        return False
    mark = next((n for n, x in enumerate(items) if isinstance(x, RelationMark)), len(items))
    subject = next((x for x in reversed(items[:mark]) if isinstance(x, NounPosi) and not x.pronoun), None)
    return subject is None or not lx.hangs_on_wall(subject.lemma)


def _holder_backs_to_wall(registry: Registry, first: RelationPosi, second: RelationPosi) -> bool:
    """ "books on a shelf against the wall", "a vase on a table along the left wall", "cups in a
    cabinet against the back wall": a relation that puts a thing's back to a room's wall, right
    after the one supporter a thing stands on or in, places that supporter (what stands on a top
    or in a container touches no wall of the room: its holder does, docs/architecture.md §13). Not a
    verb's ("a photo on the shelf leaning against the wall" leans), nor the floor's."""
    spec, back = registry.get(first.name), registry.get(second.name)
    if spec is None or back is None or spec.support not in ("top", "inside") or back.wall_reading != "back":
        return False
    if second.participle or len(first.supporters) != 1 or not second.supporters:
        return False
    if not all(s.is_wall for s in second.supporters):
        return False
    holder = first.supporters[0]
    return holder.drop is None and not holder.part and not holder.pronoun and lx.kind_like(holder.lemma) is not None


def _source_placed(registry: Registry, first: RelationPosi, second: RelationPosi) -> bool:
    """ "two kids eat out of a bowl on the table": a support phrase right after what one eats or
    drinks from (SOURCE) places that thing, not the eaters (the linker leaves a placed source
    where the text put it)."""
    support = registry.get(second.name)
    if first.name != SOURCE or support is None or support.support not in ("top", "inside"):
        return False
    if len(first.supporters) != 1 or not second.supporters:
        return False
    source = first.supporters[0]
    return source.drop is None and not source.pronoun and all(s.drop in (None, "building") for s in second.supporters)


def _dresses(registry: Registry, r: RelationPosi) -> bool:
    """A relation that puts its dependent in clothes ("in a red jacket"; nlp/dress.py reads it)."""
    spec = registry.get(r.name)
    return (
        spec is not None
        and spec.support == WEARING
        and bool(r.supporters)
        and all(s.drop is None and not s.pronoun and lx.can_wear(s.lemma) for s in r.supporters)
    )


def _dresses_too(r: RelationPosi) -> bool:
    return bool(r.supporters) and all(not s.pronoun and lx.can_wear(s.lemma) for s in r.supporters)


def _worn_by_holder(registry: Registry, first: RelationPosi, second: RelationPosi) -> bool:
    """Clothes right after a person who is the landmark are what that person wears: "a dog sitting
    next to a man in a red coat" (the man is in the coat, not the dog; nlp/dress.py)."""
    spec, worn = registry.get(first.name), registry.get(second.name)
    if spec is None or worn is None or worn.support != WEARING or len(first.supporters) != 1:
        return False
    person = first.supporters[0]
    if person.drop is not None or person.part or person.pronoun or not lx.is_person(person.lemma):
        return False
    return bool(second.supporters) and all(
        s.drop is None and not s.pronoun and lx.can_wear(s.lemma) for s in second.supporters
    )


BIGGER = 2.0  # a landmark with this many times the footprint of another is a bigger landmark


def _much_bigger(big: str, small: str) -> bool:
    """Whether `big` is clearly a bigger landmark than `small`: a building beside a thing, or a
    thing with BIGGER times the footprint (the catalog's); never a person or an animal, by whom
    the dependent stands itself ("a boy at the desk beside his sister")."""
    if lx.is_being(big) or lx.is_being(small):
        return False
    if lx.is_building(big):
        return not lx.is_building(small)
    a, b = lx.kind_like(big), lx.kind_like(small)  # sizes decide: "a picnic table" is a table's
    if a is None or b is None:
        return False
    return a.dims[0] * a.dims[1] >= BIGGER * b.dims[0] * b.dims[1]


def _both_support(registry: Registry, first: RelationPosi, second: RelationPosi) -> bool:
    specs = registry.get(first.name), registry.get(second.name)
    return all(spec is not None and spec.support for spec in specs) and len(first.supporters) == 1


def _choose_dependents(
    items: list[Item], candidates: list[NounPosi], relations: list[RelationPosi], words: list[Word], registry: Registry
):
    """One dependent per block: the noun nearest before the first relation phrase, else the first
    after — unless that nearest noun belongs to a verb after the clause's subject and the phrase
    does not (`_verb_subject`)."""
    if len(candidates) <= 1 or not relations:
        return candidates, []
    k = next((n for n, x in enumerate(items) if isinstance(x, RelationMark)), None)
    if k is None:
        return candidates, []
    first_mark = items[k].first
    before = [np for np in candidates if np.last < first_mark]
    chosen = before[-1] if before else _not_an_object(items, candidates, first_mark)
    if before and (subject := _verb_subject(items, k, chosen, candidates, words, registry)) is not None:
        chosen = subject
    return [chosen], [np for np in candidates if np is not chosen]


def _not_held_past(
    items: list[Item], dependents: list[NounPosi], standalone: list[NounPosi]
) -> tuple[list[NounPosi], list[NounPosi]]:
    """ "a waiter carrying a tray through the restaurant", "a woman carrying a jug past the well",
    "a boy carrying plates to the table":
    a noun after a spatial preposition that names no relation is where one goes, not what the
    holder holds; it stays in the scene unrelated (its phrase is reported), the held thing before
    it keeps the holding."""
    after_preposition = {
        id(np)
        for prev, np in zip(items, items[1:])
        if isinstance(np, NounPosi)
        and isinstance(prev, Word)
        and prev.relation is None
        and prev.pos == "ADP"
        and (prev.lower in lx.SPATIAL_PREPOSITIONS or prev.lower in lx.GOAL_PREPOSITIONS)
    }
    held = [np for np in dependents if id(np) not in after_preposition]
    if not held or len(held) == len(dependents):
        return dependents, standalone
    return held, standalone + [np for np in dependents if id(np) in after_preposition]


def _not_an_object(items: list[Item], candidates: list[NounPosi], first_mark: int) -> NounPosi:
    """The first noun after the phrase ("in the bowl lie 2 apples"), but not the object of a
    participle after it: in "someone in the second row looking out of the window" the window is
    what is looked out of, not what is in the row — the noun of another clause of the sentence."""
    for np in candidates:
        between = [x for x in items if isinstance(x, Word) and first_mark < x.i < np.first]
        if not any(_is_participle(w) for w in between):
            return np
    return candidates[0]


def _is_participle(w: Word) -> bool:
    """A participle of its own ("looking", "holding"), not one a relation phrase or a noun holds."""
    return w.relation is None and w.tag in ("VBG", "VBN") and w.dep != "amod"


def _is_verb(w: Word) -> bool:
    return w.relation is None and (w.is_verbish or w.tag.startswith("VB")) and w.dep not in ("amod", "compound")


def _verb_subject(
    items: list[Item], k: int, nearest: NounPosi, candidates: list[NounPosi], words: list[Word], registry: Registry
) -> NounPosi | None:
    """The subject a relation phrase belongs to when the noun nearest before it is inside the
    phrase of a verb after that subject: "drivers are waiting for passengers outside of their
    cars" (an argument of the verb: the drivers are outside), "a girl is reading a book on the
    sofa" (a person doing something with a thing is where the thing is). None keeps the nearest
    noun: what a verb puts, holds or shows is what the phrase places ("the painting shows a sunset
    behind a hill", "a man puts a cup on the table"), a wearing relation is its garment's wearer's
    ("talking to a woman in a red coat"), a person or an animal after the verb is where the phrase
    says ("watching a bird on the fence"), and so is a thing on or in what is smaller than the
    subject ("eating soup in a bowl") or in the air ("flying a kite above the trees"). Positions decide the shape (subject, verb, object, phrase);
    the parse confirms that the verb is the subject's (its subject, or the participle on it) when
    the words between do not, so no one dependency label decides (docs/architecture.md §6)."""
    mark = items[k]
    before = [np for np in candidates if np.last < nearest.first]
    if not before:
        return None
    subject = before[-1]
    if mark.name == SOURCE and subject.drop is None and not nearest.pronoun:
        # "a man eats soup out of a bowl", "he drinks tea from a cup": what he eats or drinks from
        # (`_sources` found the verb, whatever the parse made of it: "a dog drinks water")
        return subject
    verbs = [x for x in items[:k] if isinstance(x, Word) and subject.last < x.i < nearest.first and _is_verb(x)]
    if not verbs or subject.pronoun or subject.drop is not None or nearest.pronoun:
        return None
    verb = verbs[-1]  # "is waiting", "are sitting and reading": the verb whose object the noun is
    if not _verb_of(subject, verb, items, words, candidates):
        return None
    if any(isinstance(x, RelationMark) and verb.i < x.first < nearest.first for x in items):
        return None  # the noun is a supporter's ("sitting at a table with a cup on it")
    spec = registry.get(mark.name)
    if spec is not None and spec.support == "inside" and lx.can_wear(_mark_noun(items, k)):
        return None
    if spec is not None and spec.support == "top" and _on_a_wall(items, k) and lx.hangs_on_wall(nearest.lemma):
        return None  # "a boy is painting a picture on the wall": the picture is on it, not the boy
    if verb.lemma.lower() in lx.PLACING_VERBS or verb.lower in lx.PLACING_VERBS:
        return None
    if spec is not None and spec.support == "top" and verb.lemma.lower() in lx.WRITING_VERBS:
        return None  # "a man writes a letter on the desk": what he writes is on it, not he
    if spec is not None and spec.support == "hanging":
        return None  # "a girl is flying a kite above the trees": what is up there is the thing
    between = [x for x in items if isinstance(x, Word) and verb.i < x.i < nearest.first]
    if any(w.pos == "ADP" and w.lower not in lx.SPATIAL_PREPOSITIONS for w in between):
        return subject  # "waiting for passengers": an argument of the verb, not a thing placed
    if not lx.is_being(subject.lemma) or lx.is_being(nearest.lemma):
        return None
    if spec is not None and spec.support and _smaller_than(_mark_noun(items, k), subject.lemma):
        return None
    return subject


def _verb_of(subject: NounPosi, verb: Word, items: list[Item], words: list[Word], candidates: list[NounPosi]) -> bool:
    """Whether `verb` is the subject's: the words between are auxiliaries, adverbs and the
    subject's own relation phrases ("a girl in the front row (is) watching"), or the parse says
    so (the subject's head is the verb, or the verb a participle on the subject)."""
    head = words[subject.last]
    if head.head == verb.i or verb.head == subject.last:
        return True
    for x in items:
        if isinstance(x, Word) and subject.last < x.i < verb.i:
            if not (x.pos in ("AUX", "ADV", "PART") or x.tag in ("MD", "RB")):
                return False
        elif isinstance(x, NounPosi) and subject.last < x.first < verb.i and any(x is c for c in candidates):
            return False
    return True


def _smaller_than(supporter: str, subject: str) -> bool:
    """Whether the supporter's footprint (the catalog's) is smaller than the subject's."""
    a, b = lx.kind_like(supporter) if supporter else None, lx.kind_like(subject)
    if a is None or b is None:
        return False
    return a.dims[0] * a.dims[1] < b.dims[0] * b.dims[1]


def _on_a_wall(items: list[Item], k: int) -> bool:
    nxt = items[k + 1] if k + 1 < len(items) else None
    return isinstance(nxt, NounPosi) and nxt.is_wall


def _mark_noun(items: list[Item], k: int) -> str:
    nxt = items[k + 1] if k + 1 < len(items) else None
    return nxt.lemma if isinstance(nxt, NounPosi) and not nxt.pronoun else ""


def _plural_verb(items: list[Item]) -> bool:
    """Whether the first finite verb of the items is plural: "are", "were", "stand" (not "is",
    "sits", "can sit"); a bare form with no subject before it ("…, sit on the bench") is the
    model's imperative, a plural present here."""
    for x in items:
        if isinstance(x, Word) and x.relation is None and (x.tag in FINITE_VERBS or x.tag == "VB"):
            return x.tag in ("VBP", "VB") or (x.tag == "VBD" and x.lower == "were")
    return False


def _meant_for(items: list[Item]) -> None:
    """ "a table set for four people", "a bed made up for the guests", "a table for six people":
    after a participle, or with a count of people or animals, "for" names whom or what the thing
    is meant for, not a thing in the scene (they sit there only if the text says so)."""
    for k in range(1, len(items)):
        np, before = items[k], items[k - 1]
        if not (isinstance(np, NounPosi) and isinstance(before, Word) and before.lower == "for"):
            continue
        if before.relation is not None or np.pronoun or np.part:
            continue
        j = k - 3 if k >= 3 and isinstance(items[k - 2], Word) and items[k - 2].tag == "RP" else k - 2
        verb = items[j] if j >= 0 else None  # "made up for": the participle and its particle
        after_participle = isinstance(verb, Word) and verb.tag == "VBN" and verb.relation is None
        # "a table for six people" (not "waiting for two friends", "except for three girls")
        after_thing = isinstance(verb, NounPosi) and not verb.pronoun and not lx.is_being(verb.lemma)
        counted = np.count is not None and np.count > 1 and lx.is_being(np.lemma)
        if after_participle or (after_thing and counted):
            np.drop = "purpose"


def _predicate_material(items: list[Item], candidates: list[NounPosi]) -> list[NounPosi]:
    """ "The kettle is copper", "the statue is bronze": a bare material or colour noun right after
    "be" says what the noun before is made of (or its colour), no second object."""
    for k, x in enumerate(items):
        if not (isinstance(x, NounPosi) and x in candidates and k > 0 and candidates.index(x) > 0):
            continue
        verb = items[k - 1]
        if not (isinstance(verb, Word) and verb.is_verbish and verb.lemma == "be"):
            continue
        if x.det != "bare" or x.plural or x.count is not None or x.pronoun or " " in x.lemma:
            continue
        attrs = lx.attribute_readings(x.lemma)[:1]  # a metal's colour comes with it
        if not attrs:
            continue
        owner = candidates[candidates.index(x) - 1]
        if owner.part or owner.pronoun:
            continue  # "the floor is wood": a room part has no attributes to keep
        owner.attrs.setdefault(*attrs[0])
        return [np for np in candidates if np is not x]
    return candidates


def _predicative_attributes(items: list[Item], dependents: list[NounPosi]) -> None:
    """ "The mouse is black": a colour or size after the verb describes the block's one dependent."""
    if len(dependents) != 1:
        return
    after_verb = False
    shade = None  # "the rug is dark blue": the shade word before the colour
    for x in items:
        if isinstance(x, Word) and x.is_verbish:
            after_verb = True
        elif isinstance(x, Word) and after_verb and x.pos == "ADJ":
            for key, value in lx.attribute_readings(x.text)[:1]:  # a metal's colour comes with it
                if key == "color" and shade is not None:
                    value = f"{shade} {value}"
                dependents[0].attrs.setdefault(key, value)
        if not (isinstance(x, Word) and x.text == "-" and shade is not None):  # "dark-red"
            shade = x.lower if isinstance(x, Word) and after_verb and x.lower in lx.SHADES else None
