"""Relation `in` (stage: relation library): the dependent lies inside the supporter, on its inner bottom."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "in", "inside", "inside of", "within", "into", "in the middle of", "in the inside of",
    "in the center of", "in the centre of",
)

RELATION = RelationSpec(
    name="in",
    phrases=PHRASES,
    arity=1,
    support=True,
    doc="the dependent lies inside the supporter, on its inner bottom.",
    module=__name__,
)
