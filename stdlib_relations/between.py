"""Relation `between` (stage: relation library): the dependent stands on the segment between two supporters."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "between", "in between",
)

RELATION = RelationSpec(
    name="between",
    phrases=PHRASES,
    arity=2,
    support=False,
    doc="the dependent stands on the segment between two supporters.",
    module=__name__,
)
