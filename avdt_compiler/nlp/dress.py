"""English front end: what people wear — "a girl in a red vest and jeans", "a boy wearing a cap".

Clothes a person wears are not objects of the scene (the catalog's people are one figure, see
`Linker._wear`): they are read as `in` relations from the person to the clothes, which the linker
turns into wearing. Two things need more than one block:

* a wear verb ("wearing a cap") relates the noun before it to the clothes after, like `in` (the
  relation that holds its dependent inside, docs/architecture.md §5);
* the cut at "and" / "," splits a list of clothes: "a girl in a grey top and red pants is standing
  in front of the wall" — the pants are worn too, and the relation after them is the girl's; so
  is the holding verb after them ("… and black boots is holding a cup": the girl holds it);
* a bare colour word after `in` is what the dependent is dressed (or painted) in, not a thing it
  is inside: "a man in red", "the children are dressed in green" give the colour;
* a list of clothes after "with" is held (worn) as a whole: "a man with a cap, a coat and boots
  is standing by the door" — the coat and the boots are no people standing by the door.
"""

from __future__ import annotations

import itertools
from dataclasses import replace

from ..relations import Registry
from . import lexicon as lx
from .block_meaning import HOLDING, Fact, RelationPosi
from .nounphrase import Item, NounPosi
from .phrases import RelationMark
from .tokens import Word

WEAR_VERBS = frozenset({"wear", "sport", "don"})
WEARING = "inside"  # the support of the relation the linker reads as wearing when a person is in clothes


def _clothing(x: Item) -> bool:
    return isinstance(x, NounPosi) and not x.pronoun and x.drop is None and lx.is_clothing(x.lemma)


def _wearable(x: Item) -> bool:
    """Clothing, or what a person said to be in it or to wear it, or listed with their clothes,
    wears ("a cloak", "a hair band", "a tracksuit")."""
    return isinstance(x, NounPosi) and not x.pronoun and x.drop is None and lx.can_wear(x.lemma)


def worn_plurals(items: list[Item], words: list[Word], registry: Registry) -> list[Item]:
    """ "a man wearing glasses", "a woman with glasses": a plural that WordNet has as a noun of its
    own one wears, whose singular is no such thing ("glasses", not two drinking glasses), is that
    one worn thing after a wear verb, or after "with" / "in" that follow a person; elsewhere ("glasses
    on the shelf") the plural of its singular."""
    for k, x in enumerate(items):
        if not (isinstance(x, NounPosi) and x.plural and x.count is None and not x.pronoun and k > 0):
            continue
        after = items[k + 1] if k + 1 < len(items) else None
        placed = isinstance(after, RelationMark) and not words[after.first].tag.startswith("VB")  # not "sitting at"
        if (isinstance(after, Word) and after.lower == "of") or placed:
            continue  # "glasses of juice", "a waiter with glasses on a tray": what is drunk from
        before = items[k - 1]
        # "in glasses": the one word of the relation a person is dressed by (WEARING)
        dressed = (
            isinstance(before, RelationMark)
            and before.first == before.last
            and getattr(registry.get(before.name), "support", None) == WEARING
        )
        plain = isinstance(before, Word) and before.relation is None
        wear = plain and before.lemma.lower() in WEAR_VERBS
        person = any(isinstance(y, NounPosi) and not y.pronoun and lx.is_person(y.lemma) for y in items[: k - 1])
        if not (wear or ((dressed or (plain and before.lower == "with")) and person)):
            continue
        written = words[x.last].lower if 0 <= x.last < len(words) else ""
        if written and written != x.lemma and lx.is_worn_plural(written):
            x.lemma, x.plural = written, False
    return items


def wear_marks(items: list[Item], registry: Registry) -> list[Item]:
    """ "a boy wearing a cap": the verb becomes an `in` mark when clothes follow and a noun comes before."""
    spec = registry.supporting(WEARING)
    if spec is None:
        return items
    out: list[Item] = []
    k = 0
    while k < len(items):
        x = items[k]
        wear = isinstance(x, Word) and x.lemma.lower() in WEAR_VERBS and x.relation is None
        j = _garment_after(items, k + 1) if wear else k + 1
        if (
            wear
            and j < len(items)
            and _wearable(items[j])
            # "a girl, wearing a skirt, …": a wear verb opening its block is the previous noun's
            and (k == 0 or any(isinstance(y, NounPosi) for y in items[:k]))
        ):
            out.append(RelationMark(x.i, x.i, spec.name, x.span))
            k = j  # the words of the noun phrase its reader left out are the garment's
        else:
            out.append(x)
            k += 1
    return out


_LEFT_OUT = frozenset({"DT", "PDT", "RB", "JJ", "VBN", "VBG"})


def _garment_after(items: list[Item], j: int) -> int:
    """Where the noun after a wear verb is: past the words of its phrase that the noun phrase
    reader left out ("wearing a slightly torn coat", "a woolly hat" tagged as an adverb)."""
    k = j
    while k < len(items) and k - j < 3 and isinstance(items[k], Word) and items[k].tag in _LEFT_OUT:
        k += 1
    return k if k < len(items) and isinstance(items[k], NounPosi) else j


def _outfit(fact: Fact, registry: Registry, antecedent: NounPosi | None = None) -> RelationPosi | None:
    """The wearing relation of a fact about one person: `in` with clothes only. "The other one in a
    green shirt": a noun left unsaid is a person when it is in clothes (not just wearable things).
    "A man who is wearing a coat": the relative pronoun's person is its `antecedent`."""
    if len(fact.dependents) != 1:
        return None
    person = fact.dependents[0]
    if person.pronoun in lx.RELATIVE_PRONOUNS and antecedent is not None:
        person = antecedent
    elif person.pronoun:
        return None
    worn = _wearable if lx.is_person(person.lemma) else _clothing if not person.lemma else None
    if worn is None:
        return None
    return next(
        (
            r
            for r in fact.relations
            if getattr(registry.get(r.name), "support", None) == WEARING
            and r.supporters
            and all(worn(s) for s in r.supporters)
        ),
        None,
    )


def continue_outfits(facts: list[Fact], registry: Registry, words: list[Word] | None = None) -> list[Fact]:
    """Clothes listed after an outfit are worn too; their block's other relations are the wearer's.
    So is a noun the list makes a garment (`_worn_in_list`: "a coat and runners")."""
    wearer: tuple[Fact, RelationPosi] | None = None
    person: NounPosi | None = None  # the wearer's noun ("a man who is wearing …": the man)
    named: NounPosi | None = None  # the last noun named before, for a relative pronoun
    for fact in facts:
        if not fact.dependents and not fact.relations and not fact.standalone or _all_dropped(fact):
            continue  # "… with prints of cars, boats and planes and grey shorts": the planes are shown
        outfit = _outfit(fact, registry, named)
        previous, named = named, next((d for d in reversed(fact.dependents) if not d.pronoun), named)
        if outfit is not None and _goes_on_after_the_clothes(fact, outfit, facts):
            # "a boy in a jumper stands in front of a brick wall and a blue wall": what follows
            # "and" goes on with the block's last phrase, not with the clothes
            wearer = None
            continue
        if outfit is not None:
            wearer = (fact, outfit)
            person = fact.dependents[0] if not fact.dependents[0].pronoun else previous
            continue
        if wearer is not None and _wear_leading_garment(fact, wearer[1]):
            wearer = None  # "… and black pants with braces is sitting at her desk": the pants are worn
            continue
        if wearer is not None and fact.holder is not None and _wearable(fact.holder):
            _hand_holding_to_wearer(fact, wearer)  # "… and black boots is holding a cup"
            wearer = None
            continue
        if wearer is not None and _wear_leading_clothes(fact, wearer[1], words):
            wearer = None  # "… and black jeans is watching her": the jeans are worn, she is watched
            continue
        if wearer is not None and _companions(fact):
            _list_with_wearer(fact, facts)  # "a man in a coat, a dog and a cat": no dog in the coat
            continue
        if wearer is None or not _only_clothes(fact, words, person):
            wearer = None
            continue
        owner, worn = wearer
        clothes = _take_clothes(fact)
        for np in clothes:
            if not _wearable(np):
                np.drop = "worn"  # "runners": a garment here, which the lexicon does not know; its note says so
        worn.supporters.extend(clothes)
        for r in fact.relations:
            if all(_wearable(s) for s in r.supporters):
                worn.supporters.extend(r.supporters)  # "a light shirt below a pink shirt": both worn
            else:
                owner.relations.append(r)
        for np in worn.supporters:
            np.role = "supporter"
        fact.relations = []
    return facts


def _goes_on_after_the_clothes(fact: Fact, outfit: RelationPosi | None, facts: list[Fact], garment=None) -> bool:
    """Whether the block of an outfit (or one naming a `garment`) ends with a phrase of its own,
    not the clothes, and the next block, right after "and", is a bare noun phrase that goes on
    with that phrase."""
    if not fact.relations or fact.relations[-1] is outfit or fact.last_role != "supporter":
        return False
    if garment is not None and any(s is garment for s in fact.relations[-1].supporters):
        return False
    after = facts[facts.index(fact) + 1 :]
    return bool(after) and after[0].after_and and not after[0].relations and not after[0].has_verb


def _all_dropped(fact: Fact) -> bool:
    return bool(fact.nouns) and all(np.drop is not None for np in fact.nouns)


def wear_layers(facts: list[Fact], extras: list[Fact], registry: Registry) -> None:
    """ "a man wearing a shirt underneath a jacket": a worn garment's relation to another garment
    layers the clothes, and the other garment is worn too — no relation between objects."""
    outfits = [(fact, worn) for fact in facts if (worn := _outfit(fact, registry)) is not None]
    if not outfits:
        return  # nothing worn: nothing to layer
    for fact in facts + extras:
        if not fact.dependents or fact.holder is not None:
            continue
        worn = next(
            (w for _, w in outfits if all(any(d is s for s in w.supporters) for d in fact.dependents)),
            None,
        )
        if worn is None or not fact.relations or not all(_wearable(s) for r in fact.relations for s in r.supporters):
            continue
        for r in fact.relations:
            for garment in r.supporters:
                garment.role = "supporter"
                worn.supporters.append(garment)
        fact.dependents, fact.relations = [], []


ON_CLOTHES = ("top",)  # the support of what is on a garment ("on it"); what is in a worn bag is not printed


def on_worn_clothes(facts: list[Fact], extras: list[Fact], registry: Registry) -> None:
    """ "a girl in a pink pullover (with a smiling Mickey Mouse on it) is standing in front of a
    wall": what is on a garment someone wears is printed, stitched or pinned on it, part of the
    clothes (not modelled, `on-clothes`), not a thing of the scene; the relation of the clause
    after it is the wearer's. "It" names the garment when a garment is the noun right before."""
    garments = [g for fact in facts if (worn := _outfit(fact, registry)) is not None for g in worn.supporters]
    if not garments:
        return
    nouns = sorted(
        (np for f in facts + extras for np in f.nouns if not np.pronoun and np.lemma), key=lambda np: np.first
    )
    for fact in facts + extras:
        if not fact.dependents or not fact.relations or fact.holder is not None or _outfit(fact, registry):
            continue
        if any(d.pronoun or any(d is g for g in garments) for d in fact.dependents):
            continue  # "it is on the shirt", and the garments themselves (`wear_layers`)
        if not all(_on_garment(r, garments, nouns, fact, registry) for r in fact.relations):
            continue
        for np in fact.dependents:
            np.drop = "on-clothes"
        fact.relations = []


def _on_garment(r: RelationPosi, garments: list[NounPosi], nouns: list[NounPosi], fact: Fact, registry) -> bool:
    if getattr(registry.get(r.name), "support", None) not in ON_CLOTHES or len(r.supporters) != 1:
        return False
    s = r.supporters[0]
    if s.pronoun in lx.PRONOUNS_SINGULAR:  # "on it": the noun right before, not the fact's own
        before = [np for np in nouns if np.last < s.first and not any(np is d for d in fact.dependents)]
        s = before[-1] if before else s
    return any(s is g for g in garments)


def _companions(fact: Fact) -> bool:
    """A bare list of things nobody wears, right after an outfit ("…, a dog and a cat")."""
    return (
        fact.holder is None
        and bool(fact.dependents)
        and not fact.relations
        and not fact.standalone
        and not fact.has_verb
        and not any(np.pronoun or _wearable(np) for np in fact.dependents)
    )


def _list_with_wearer(fact: Fact, facts: list[Fact]) -> None:
    """The list after an outfit names things beside the wearer, not more clothes: they are
    subjects of the next clause's relation when the list goes on to one ("…, a man and a dog are
    sitting on the bench"), else things of their own (the join would put them in the clothes)."""
    later = facts[facts.index(fact) + 1 :]
    for other in later:
        if _companions(other):
            continue
        if other.relations and other.dependents and other.holder is None and not any(map(_wearable, other.dependents)):
            other.dependents[:0] = fact.dependents
            fact.dependents = []
            return
        break
    fact.standalone, fact.dependents = fact.dependents, []


def _wear_leading_garment(fact: Fact, worn: RelationPosi) -> bool:
    """The block goes on with a garment that the block's own reading left without a relation
    (its clause is about something else): the garment is worn too."""
    if not fact.standalone or not _wearable(fact.standalone[0]):
        return False
    garment = fact.standalone[0]
    if any(np.first < garment.first for np in fact.dependents):
        return False
    fact.standalone.remove(garment)
    worn.supporters.append(garment)
    garment.role = "supporter"
    return True


def _wear_leading_clothes(fact: Fact, worn: RelationPosi, words: list[Word] | None) -> bool:
    """The block goes on with garments, then a verb and its object ("… and black jeans is watching
    her"): the garments are worn too, and only the object after the verb is the block's own."""
    if words is None or fact.holder is not None or not fact.has_verb:
        return False
    lead = list(itertools.takewhile(_wearable, fact.dependents))
    rest = fact.dependents[len(lead) :]
    if not lead or not rest:
        return False
    verb = next((w for w in words[lead[-1].last + 1 :] if w.pos in ("VERB", "AUX") or w.tag.startswith("VB")), None)
    if verb is None or any(np.first < verb.i for np in rest):
        return False
    for garment in lead:
        garment.role = "supporter"
    worn.supporters.extend(lead)
    fact.dependents = rest
    return True


def _hand_holding_to_wearer(fact: Fact, wearer: tuple[Fact, RelationPosi]) -> None:
    """The last garment of an outfit is the subject of a holding verb: the garment is worn, the
    person holds the thing."""
    owner, worn = wearer
    if len(owner.dependents) != 1:
        return
    garment, person = fact.holder, owner.dependents[0]
    worn.supporters.append(garment)
    garment.role = "supporter"
    fact.holder = person
    for r in fact.relations:
        r.supporters = [person if s is garment else s for s in r.supporters]


def _with_holder(extra: Fact) -> NounPosi | None:
    """The one holder of a construction fact "X with Y" (Y held by X), else None."""
    if len(extra.relations) != 1 or extra.relations[0].name != HOLDING or len(extra.relations[0].supporters) != 1:
        return None
    return extra.relations[0].supporters[0]


def _held_outfit(extra: Fact) -> NounPosi | None:
    """The person of a construction fact "a man with a cap": what one person comes with, a list
    that may go on with clothes ("with a cap, a coat and boots"). So does a list that opens with
    no thing ("with a sceptic look, a cap and …", the note's `noted_for`), with the person's own
    body ("with curly hair, …") or with what the person carries ("with a backpack, a cap and
    jeans"): the linker tells what is worn from what is carried (`holding.held_relation`)."""
    person = _with_holder(extra) or extra.noted_for
    if person is None or not lx.is_person(person.lemma):
        return None
    return person


def _held_by_garment(extra: Fact) -> NounPosi | None:
    """The garment of a construction fact "a shirt with a collar": what it comes with is its part."""
    garment = _with_holder(extra)
    return garment if garment is not None and not lx.is_person(garment.lemma) and _wearable(garment) else None


def _only_clothes(fact: Fact, words: list[Word] | None = None, wearer: NounPosi | None = None) -> bool:
    """Does this block name clothes and nothing else, held by no one ("…, a coat and boots")? A
    word read as a noun that names no thing does not count ("a claret vest": a colour, left for its
    note, `_take_clothes`)."""
    things = [np for np in fact.dependents if np.drop is None]
    if fact.holder is not None or not things:
        return False
    return all(
        _wearable(np) or (words is not None and wearer is not None and _worn_in_list(np, words, wearer))
        for np in things
    )


def _take_clothes(fact: Fact) -> list[NounPosi]:
    """The clothes of a block of clothes (`_only_clothes`), which leaves it; the words that name no
    thing stay its dependents, without relations, for their notes."""
    things = [np for np in fact.dependents if np.drop is None]
    fact.dependents = [np for np in fact.dependents if np.drop is not None]
    return things


def _worn_in_list(np: NounPosi, words: list[Word], wearer: NounPosi) -> bool:
    """ "a man wearing a blue coat and runners is standing at a kiosk": a noun whose main readings
    are people ("runner", "trainer") but which also names a made thing is a garment in a list of
    clothes when the sentence says it is no one of its own: the parse joins it to a garment
    ("coat … and runners"), or a plural noun goes on with a singular verb ("runners is standing":
    the subject is the wearer). A person after a garment is a person ("a coat and a boy are …"),
    and so are plural ones a plural verb makes the wearer's company ("a woman wearing a dress and
    two runners are standing …": one woman is no "are")."""
    if np.pronoun or np.drop is not None or not lx.is_artifact_too(np.lemma):
        return False
    after = next((x for x in words[np.last + 1 :] if x.tag.startswith("VB") or x.pos in ("VERB", "AUX")), None)
    one_wearer = not wearer.plural and (wearer.count or 1) == 1
    if after is not None and after.tag == "VBP" and one_wearer:
        return False
    w = words[np.last]
    if w.dep == "conj" and 0 <= w.head < len(words) and w.head != w.i and lx.can_wear(words[w.head].lemma.lower()):
        return True
    return np.plural and after is not None and after.tag == "VBZ"


def _only_garment_parts(fact: Fact) -> bool:
    """Does this block name clothes or parts of them and nothing else ("…, a white collar")?"""
    return (
        fact.holder is None
        and bool(fact.dependents)
        and all(_wearable(np) or (not np.pronoun and lx.is_component(np.lemma)) for np in fact.dependents)
    )


def continue_held_outfits(facts: list[Fact], extras: list[Fact]) -> list[Fact]:
    """ "a man with a cap, a coat and boots is standing by the door": the clothes listed after the
    held ones are held too, and the relations of their blocks are the wearer's. So are the parts
    listed after what a garment comes with: "a boy in a shirt with short sleeves, a round collar
    and a zip is standing by the door" — the collar and the zip are the shirt's, the boy stands."""
    by_person = {id(p): x for x in extras if (p := _held_outfit(x)) is not None}
    by_garment = {id(g): x for x in extras if (g := _held_by_garment(x)) is not None}
    if not by_person and not by_garment:
        return facts  # no one and nothing holds clothes or parts: no list to go on with
    wearer: tuple[Fact, Fact, bool] | None = None
    for fact in facts:
        if not fact.dependents and not fact.relations and not fact.standalone:
            continue  # a block whose garments went to the outfit before it
        if wearer is not None and not wearer[2] and _all_dropped(fact) and not fact.relations:
            continue  # "with a red cap, a big smile and a coat": the smile is no thing, the list goes on
        held = next((by_person[id(d)] for d in fact.dependents if id(d) in by_person), None)
        if held is not None and len(fact.dependents) == 1:
            wearer = (fact, held, False)
            continue
        named = [*fact.dependents, *(s for r in fact.relations for s in r.supporters)]
        garment = next((g for g in named if id(g) in by_garment), None)
        if garment is not None and _goes_on_after_the_clothes(fact, None, facts, garment):
            wearer = None  # "… in a jumper with a hood stands in front of a brick wall and a blue wall"
            continue
        if garment is not None:
            wearer = (fact, by_garment[id(garment)], True)
            continue
        if wearer is None or not (_only_garment_parts(fact) if wearer[2] else _only_clothes(fact)):
            wearer = None
            continue
        owner, outfit, _ = wearer
        if not outfit.relations:  # the list opened with no thing (`noted_for`): the clothes are held from here
            person = outfit.noted_for
            outfit = Fact([], [RelationPosi(HOLDING, [person], fact.span)], fact.span)
            extras.append(outfit)
            wearer = (owner, outfit, False)
        parts = wearer[2]  # "a shirt with short sleeves, a round collar": all the shirt's
        outfit.dependents.extend(fact.dependents if parts else _take_clothes(fact))
        if parts:
            fact.dependents = []
        for r in fact.relations:
            if r.supporters and all(_wearable(s) for s in r.supporters):
                for garment in r.supporters:  # "…, a vest under a large cloth": both worn
                    if _clothing(garment):
                        outfit.dependents.append(garment)
                    else:
                        garment.drop = "worn"  # "with" holds it only if it is clothes: worn all the same
                        outfit.standalone.append(garment)  # for its note
            else:
                owner.relations.append(r)
        fact.relations = []
    return facts


def _colour_word(x: Item) -> str | None:
    """The colour a bare colour word names, whatever the tagger made of it ("in red", "in orange")."""
    if isinstance(x, NounPosi):
        return lx.color_of(x.lemma) if x.det == "bare" and not x.pronoun and x.count is None else None
    return lx.color_of(x.text) if isinstance(x, Word) else None


def dressed_in_colours(items: list[Item], registry: Registry) -> list[Item]:
    """ "a man in red", "others in orange": `in` a bare colour word, with no noun after it, is the
    colour of the noun before, not a thing it is inside."""
    out: list[Item] = []
    k = 0
    while k < len(items):
        x = items[k]
        # only a wearing phrase is looked at further (most items are not)
        wearing = isinstance(x, RelationMark) and getattr(registry.get(x.name), "support", None) == WEARING
        colour = _colour_word(items[k + 1]) if wearing and k + 1 < len(items) else None
        after = items[k + 2] if k + 2 < len(items) else None
        if (
            wearing
            and colour is not None
            and not isinstance(after, NounPosi)  # "in red boots": the colour of the boots
        ):
            owner = next((y for y in reversed(out) if isinstance(y, NounPosi) and not y.pronoun), None)
            if owner is not None:  # "some are dressed in blue": no noun to colour, and no object "blue"
                owner.attrs.setdefault("color", colour)
            k += 2
            continue
        out.append(x)
        k += 1
    return out


def hand_worn_relations(facts: list[Fact], registry: Registry) -> list[Fact]:
    """Worn things are never the dependent: "a girl in white a shirt and black pants with braces is
    standing between a desk and a wall" — when the outfit's reading broke (a typo, a mis-tag), a
    block of clothes only that comes before its person's predicate holds the relation the person
    stands in. Its clothes are worn by the person named last before it, whose block has no verb
    and no relation but wearing yet, and its relations are that person's. A garment after a person
    whose clause is done is a thing of its own ("a girl sits on the bed and a coat lies on the chair")."""
    spec = registry.supporting(WEARING)
    if spec is None:
        return facts
    waiting: Fact | None = None  # the fact of a person whose predicate is still to come
    for fact in facts:
        people = [d for d in fact.dependents if not d.pronoun and lx.is_person(d.lemma)]
        if len(fact.dependents) == 1 and people:
            outfit = _outfit(fact, registry)
            own = [r for r in fact.relations if r is not outfit and r.supporters]  # "in white a shirt": none
            waiting = None if fact.has_verb or own else fact
            continue
        garments = fact.dependents
        if (
            waiting is None
            or fact.holder is not None
            or not garments
            or not all(_clothing(d) for d in garments)
            or not fact.relations
            or any(r.supporters and all(_wearable(x) for x in r.supporters) for r in fact.relations)
        ):
            if fact.dependents or fact.relations:
                waiting = None
            continue
        outfit = _outfit(waiting, registry)
        if outfit is None:
            outfit = RelationPosi(spec.name, [], garments[0].span)
            waiting.relations.insert(0, outfit)
        for g in garments:
            g.role = "supporter"
        outfit.supporters.extend(garments)
        waiting.relations.extend(fact.relations)
        fact.dependents, fact.relations = [], []
        waiting = None
    return facts


SINGULAR_VERB = "VBZ"
FINITE_VERBS = frozenset({"VBZ", "VBP", "VBD", "MD"})


def share_dressed_predicate(facts: list[Fact], registry: Registry, words: list[Word]) -> list[Fact]:
    """ "a man in a grey coat and a woman in a red dress are sitting on a bench": each person's
    outfit is their own, but the predicate after the last of them is all of theirs, as with
    "a man with a hat and a woman with a bag are sitting on a bench". The people dressed before
    the "and" (and the commas before it) whose blocks say nothing but what they wear, with no verb,
    share the relations of the block after it, whose people are the subjects of a plural verb, a
    participle ("… standing in front of a car") or no verb at all ("… in front of a church").
    A singular verb ("and a woman in a dress is sitting …") is hers alone; so is a relation to a
    pronoun ("… standing behind her"), which names one of them."""
    for n, fact in enumerate(facts):
        if n == 0 or not fact.after_and or fact.holder is not None or not fact.dependents:
            continue
        if not all(not d.pronoun and lx.is_being(d.lemma) for d in fact.dependents):
            continue
        outfit = _outfit(fact, registry)
        shared = [r for r in fact.relations if r is not outfit]
        if not shared or any(s.pronoun for r in shared for s in r.supporters) or _singular_verb(fact, words):
            continue
        for other in reversed(facts[:n]):
            if not _only_dressed(other, registry):
                break
            other.relations.extend(replace(r, supporters=list(r.supporters)) for r in shared)
    return facts


def _only_dressed(fact: Fact, registry: Registry) -> bool:
    """A block that names one person (or group) and what they wear, nothing else: "a man in a coat"."""
    outfit = _outfit(fact, registry)
    return (
        outfit is not None
        and fact.relations == [outfit]
        and not (fact.has_verb or fact.holder or fact.standalone or fact.unknown or fact.placed)
        and lx.is_person(fact.dependents[0].lemma)
    )


def _singular_verb(fact: Fact, words: list[Word]) -> bool:
    """Whether the first finite verb of the fact's block is singular ("is sitting", "sits")."""
    verbs = (
        w
        for w in words
        if fact.span.start <= w.start < fact.span.end and w.is_verbish and w.relation is None and w.tag in FINITE_VERBS
    )
    first = next(verbs, None)
    return first is not None and first.tag == SINGULAR_VERB
