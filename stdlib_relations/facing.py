"""Relation `facing` (stage: relation library): the dependent's front points at the supporter's centre (docs/architecture.md §14)."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "facing",
    "faces",
    "facing towards",
    "facing toward",
    "turned towards",
    "turned toward",
    "turned to",
    "looks at",
    "looking at",
    "looks towards",
    "looking towards",
    "pointed at",
    "pointing at",
    "oriented towards",
    "directed at",
    "face",
    "face towards",
    "face toward",
    "turn towards",
    "turn toward",
    "look at",
    "looking toward",
    "pointed towards",
    "facing to",
)
# Gaze and gesture verbs aimed at someone or something ("a girl smiling at a boy", "a man waving
# at a dog", "a child points at a bird"): turned to it, as "looks at" is (docs/architecture.md §14).
# A call or a bark at a thing may say where one is ("a dog barks at the gate"): those stay `at`.
# The lemma ("smile at") matches every form the tagger reads as a verb; the -s and -ing forms are
# listed too, for the small model tags them as nouns in fragments ("a baby pointing at …").
AIMED = (
    ("smile", "smiles", "smiling"),
    ("grin", "grins", "grinning"),
    ("laugh", "laughs", "laughing"),
    ("wave", "waves", "waving"),
    ("point", "points", "pointing"),
    ("stare", "stares", "staring"),
    ("gaze", "gazes", "gazing"),
    ("glance", "glances", "glancing"),
    ("peer", "peers", "peering"),
    ("glare", "glares", "glaring"),
    ("wink", "winks", "winking"),
    ("nod", "nods", "nodding"),
)
PHRASES += tuple(f"{form} at" for forms in AIMED for form in forms if f"{form} at" not in PHRASES)


def place(ctx, item, edge, rng):
    """In front of the supporter (its own front) at a natural viewing distance, turned to it."""
    from avdt_compiler.layout.placing import facing_spots

    yield from facing_spots(ctx, item, edge.supporters[0], rng)


def holds(d, sups, group=None, tol=0.02):
    """Not inside the supporter; the turn itself is set by `orient` (boxes carry no front)."""
    from avdt_compiler.layout.predicates import outside_xy

    return outside_xy(d, sups[0], tol)


def orient(ctx, item, edge, centre_xy):
    """The yaw that points the front at the supporter's centre."""
    from avdt_compiler.layout.rotation import facing_yaw

    return facing_yaw(centre_xy, ctx.box(edge.supporters[0]).c[:2])


RELATION = RelationSpec(
    name="facing",
    phrases=PHRASES,
    arity=1,
    orients=True,  # it turns its dependent: an explicit orientation (docs/architecture.md §14 frame rule)
    doc="the dependent's front points at the supporter's centre (docs/architecture.md §14).",
    place=place,
    holds=holds,
    orient=orient,
    wall_reading="face",  # its front turned to the wall (docs/architecture.md §13)
    module=__name__,
)
