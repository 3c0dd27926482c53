"""Relation `against` (stage: relation library): the dependent stands with its back to the supporter, touching it (DESIGN §14).

Phrases, arity and meaning only; the placement hook and the predicate come with the room layout.
"""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "against", "up against", "flush against", "right against", "leaning against", "lean against",
    "pushed against", "push against", "with its back against", "with its back to", "backed against",
    "back against", "touching",
)

RELATION = RelationSpec(
    name="against",
    phrases=PHRASES,
    arity=1,
    support=False,
    doc="the dependent stands with its back to the supporter (a wall or an object), touching it, facing away.",
    module=__name__,
)
