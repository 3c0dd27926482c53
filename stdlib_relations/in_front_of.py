"""Relation `in_front_of` (stage: relation library): the dependent is between the viewer (-Y) and the supporter."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "in front of", "before", "at the front of", "on the front side of", "in the front of",
    "ahead of",
)

RELATION = RelationSpec(
    name="in_front_of",
    phrases=PHRASES,
    arity=1,
    support=False,
    doc="the dependent is between the viewer (-Y) and the supporter.",
    module=__name__,
)
