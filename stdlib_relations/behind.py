"""Relation `behind` (stage: relation library): the dependent is on the far side (+Y) of the supporter from the viewer."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "behind",
    "at the back of",
    "in back of",
    "on the back side of",
    "at the rear of",
    "in the rear of",
    "to the rear of",
    "on the far side of",
    "back of",
    "beyond",
)


RELATION = RelationSpec(
    name="behind",
    phrases=PHRASES,
    arity=1,
    side=(1, 1),  # no place/holds hooks: the standard side placement and predicate read this
    inverse="in_front_of",
    own_frame=True,  # docs/architecture.md §14: in the supporter's own frame when its orientation is explicit
    doc="the dependent is on the far side (+Y) of the supporter from the viewer.",
    module=__name__,
)
