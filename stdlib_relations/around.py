"""Relation `around` (stage: relation library): the dependents stand evenly on a circle around the supporter."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "around", "round", "surrounding", "all around", "encircling",
    "surround", "surrounded by", "encircle", "encircled by",
)

RELATION = RelationSpec(
    name="around",
    phrases=PHRASES,
    arity=1,
    support=False,
    doc="the dependents stand evenly on a circle around the supporter.",
    module=__name__,
)
