"""English front end: what people wear — "a girl in a red vest and jeans", "a boy wearing a cap".

Clothes a person wears are not objects of the scene (the catalog's people are one figure, see
`Linker._wear`): they are read as `in` relations from the person to the clothes, which the linker
turns into wearing. Two things need more than one block:

* a wear verb ("wearing a cap") relates the noun before it to the clothes after, like `in` (the
  relation that holds its dependent inside, docs/architecture.md §5);
* the cut at "and" / "," splits a list of clothes: "a girl in a grey top and red pants is standing
  in front of the wall" — the pants are worn too, and the relation after them is the girl's.
"""

from __future__ import annotations

from ..relations import Registry
from . import lexicon as lx
from .block_meaning import Fact, RelationPosi
from .nounphrase import Item, NounPosi
from .phrases import RelationMark
from .tokens import Word

WEAR_VERBS = frozenset({"wear", "sport", "don"})
WEARING = "inside"  # the support of the relation the linker reads as wearing when a person is in clothes


def _clothing(x: Item) -> bool:
    return isinstance(x, NounPosi) and not x.pronoun and x.drop is None and lx.is_clothing(x.lemma)


def wear_marks(items: list[Item], registry: Registry) -> list[Item]:
    """ "a boy wearing a cap": the verb becomes an `in` mark when clothes follow and a noun comes before."""
    spec = registry.supporting(WEARING)
    if spec is None:
        return items
    out: list[Item] = []
    for k, x in enumerate(items):
        if (
            isinstance(x, Word)
            and x.lemma.lower() in WEAR_VERBS
            and x.relation is None
            and k + 1 < len(items)
            and _clothing(items[k + 1])
            # "a girl, wearing a skirt, …": a wear verb opening its block is the previous noun's
            and (k == 0 or any(isinstance(y, NounPosi) for y in items[:k]))
        ):
            out.append(RelationMark(x.i, x.i, spec.name, x.span))
        else:
            out.append(x)
    return out


def _outfit(fact: Fact, registry: Registry) -> RelationPosi | None:
    """The wearing relation of a fact about one person: `in` with clothes only."""
    if len(fact.dependents) != 1 or not lx.is_person(fact.dependents[0].lemma):
        return None
    return next(
        (
            r
            for r in fact.relations
            if getattr(registry.get(r.name), "support", None) == WEARING
            and r.supporters
            and all(_clothing(s) for s in r.supporters)
        ),
        None,
    )


def continue_outfits(facts: list[Fact], registry: Registry) -> list[Fact]:
    """Clothes listed after an outfit are worn too; their block's other relations are the wearer's."""
    wearer: tuple[Fact, RelationPosi] | None = None
    for fact in facts:
        outfit = _outfit(fact, registry)
        if outfit is not None:
            wearer = (fact, outfit)
            continue
        if (
            wearer is None
            or fact.holder is not None
            or not fact.dependents
            or not all(_clothing(np) for np in fact.dependents)
        ):
            wearer = None
            continue
        owner, worn = wearer
        worn.supporters.extend(fact.dependents)
        for r in fact.relations:
            if all(_clothing(s) for s in r.supporters):
                worn.supporters.extend(r.supporters)  # "a light shirt below a pink shirt": both worn
            else:
                owner.relations.append(r)
        for np in worn.supporters:
            np.role = "supporter"
        fact.dependents, fact.relations = [], []
    return facts
