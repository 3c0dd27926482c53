"""Relation `on` (stage: relation library): the dependent rests on the supporter's top."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "on", "on top of", "onto", "upon", "atop", "on the top of", "at the top of",
)

RELATION = RelationSpec(
    name="on",
    phrases=PHRASES,
    arity=1,
    support=True,
    doc="the dependent rests on the supporter's top.",
    module=__name__,
)
