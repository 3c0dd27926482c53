"""Relations `on_left`, `on_right`, `in_background`, `in_foreground`, `in_centre` (stage: relation
library): scene regions, arity 0 (docs/architecture.md §15). They take no supporter: the dependent stands in a
third of the stage, read in the viewer frame against the room's interior, or without a room
against the extent of everything on the ground. Each only declares its `region`; the standard
region placement and predicate read it."""

from avdt_compiler.relations import RelationSpec

ON_LEFT = RelationSpec(
    name="on_left",
    phrases=(
        "on the left",
        "to the left",
        "at the left",
        "on the left side",
        "on the left-hand side",
        "at the left side",
    ),
    arity=0,
    region=(0, None),
    doc="the dependent stands in the left third of the scene (no supporter).",
    module=__name__,
)
ON_RIGHT = RelationSpec(
    name="on_right",
    phrases=(
        "on the right",
        "to the right",
        "at the right",
        "on the right side",
        "on the right-hand side",
        "at the right side",
    ),
    arity=0,
    region=(2, None),
    doc="the dependent stands in the right third of the scene (no supporter).",
    module=__name__,
)
IN_BACKGROUND = RelationSpec(
    name="in_background",
    phrases=("in the background", "far back", "in the back", "at the back", "in the distance", "at the far end"),
    arity=0,
    region=(None, 2),
    doc="the dependent stands in the back third of the scene, away from the viewer (no supporter).",
    module=__name__,
)
IN_FOREGROUND = RelationSpec(
    name="in_foreground",
    phrases=("in the foreground", "in the front", "at the front", "up front"),
    arity=0,
    region=(None, 0),
    doc="the dependent stands in the front third of the scene, near the viewer (no supporter).",
    module=__name__,
)
IN_CENTRE = RelationSpec(
    name="in_centre",
    phrases=("in the middle", "in the centre", "in the center", "at the centre", "at the center", "in the very middle"),
    arity=0,
    region=(1, 1),
    doc="the dependent stands in the middle third of the scene on both axes (no supporter).",
    module=__name__,
)
