"""Relation `in_front_of` (stage: relation library): the dependent is between the viewer (-Y) and the supporter."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "in front of",
    "before",
    "at the front of",
    "on the front side of",
    "in the front of",
    "ahead of",
    "at the foot of",
)


RELATION = RelationSpec(
    name="in_front_of",
    phrases=PHRASES,
    arity=1,
    side=(1, -1),  # no place/holds hooks: the standard side placement and predicate read this
    inverse="behind",
    own_frame=True,  # docs/architecture.md §14: in the supporter's own frame when its orientation is explicit
    doc="the dependent is between the viewer (-Y) and the supporter.",
    module=__name__,
)
