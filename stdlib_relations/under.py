"""Relation `under` (stage: relation library): the dependent stands below the supporter; the supporter is lifted if needed."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "under", "underneath", "below", "beneath", "underneath of", "at the bottom of",
)

RELATION = RelationSpec(
    name="under",
    phrases=PHRASES,
    arity=1,
    support=True,
    doc="the dependent stands below the supporter; the supporter is lifted if needed.",
    module=__name__,
)
