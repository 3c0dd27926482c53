"""Relation `facing` (stage: relation library): the dependent's front points at the supporter (DESIGN §14).

Phrases, arity and meaning only; the placement hook and the predicate come with the room layout.
"""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "face", "faces", "facing", "facing towards", "facing toward", "face towards", "face toward",
    "turned towards", "turned toward", "turn towards", "turn toward", "look at", "looking at", "looks at",
    "looking towards", "looking toward", "pointed at", "pointed towards", "oriented towards", "facing to",
)

RELATION = RelationSpec(
    name="facing",
    phrases=PHRASES,
    arity=1,
    support=False,
    doc="the dependent's front points at the supporter's centre.",
    module=__name__,
)
