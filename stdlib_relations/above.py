"""Relation `above` (stage: relation library): the dependent hangs in the air above the supporter's centre."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "above", "over", "overhead of", "high above",
)

RELATION = RelationSpec(
    name="above",
    phrases=PHRASES,
    arity=1,
    support=True,
    doc="the dependent hangs in the air above the supporter's centre.",
    module=__name__,
)
