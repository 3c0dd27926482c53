"""Relation `beside` (stage: relation library): the dependent is on a random free side of the supporter (paper Table 2)."""

from avdt_compiler.relations import ANY_SIDE, RelationSpec

PHRASES = (
    "beside",
    "next to",
    "near",
    "by",
    "nearby",
    "close to",
    "alongside",
    "alongside of",
    "along",
    "adjacent to",
    "at the side of",
    "by the side of",
    "on the side of",
    "near to",
    "on either side of",
    "on each side of",
    "on both sides of",
    "to the side of",
    "at each side of",
    "at either side of",
    "at both sides of",
    # what is tied to a thing is right by it, not on it ("a boat tied to a post", "a dog chained to
    # a tree"); what is attached or fixed to a thing is on it (`on`)
    "tied to",
    "tied up to",
    "chained to",
    "moored to",
    "tethered to",
)


RELATION = RelationSpec(
    name="beside",
    phrases=PHRASES,
    arity=1,
    side=ANY_SIDE,  # a random free side, unused sides first: the standard side placement and predicate
    inverse="beside",
    doc="the dependent is on a random free side of the supporter (paper Table 2).",
    module=__name__,
)
