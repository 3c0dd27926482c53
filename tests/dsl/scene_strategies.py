"""Hypothesis strategies for the scene language tests: valid Scene IRs and mutated `.scene` texts."""

from __future__ import annotations

from hypothesis import strategies as st

from avdt_compiler.dsl.values import KEYWORDS, implicit_noun
from avdt_compiler.ir import MAX_COUNT, ROOM_PARTS, Attributes, Relation, Room, SceneIR, SceneObject, Settings
from avdt_compiler.relations import load_registry

REGISTRY = load_registry()
RELATIONS = {spec.name: spec.arity for spec in REGISTRY}

# Ids look like what people and the front end write, plus a few non-ASCII letters and digits.
_ids = st.from_regex(r"[a-zéßøç][a-z0-9_éß]{0,10}", fullmatch=True).filter(
    lambda s: s not in KEYWORDS and s not in RELATIONS and s not in ROOM_PARTS
)
# Any text: quotes, backslashes, '#', tabs, newlines, non-ASCII — the printer must quote it right.
_text = st.text(st.characters(exclude_categories=("Cs",)), max_size=12)
_comment = st.text(st.characters(exclude_categories=("Cs",), exclude_characters="\n"), max_size=20).map(str.rstrip)
_comments = st.lists(_comment, max_size=3)
_finite = st.floats(allow_nan=False, allow_infinity=False)
_positive = st.floats(min_value=0, exclude_min=True, allow_infinity=False)
_keywordish = st.sampled_from(
    sorted(KEYWORDS | set(RELATIONS) | ROOM_PARTS | {"x2", "x", "scene_1", "a_b", "light blue", "hotel room"})
)
_word = st.one_of(_text, _keywordish)


# Strategies are built once: hypothesis validates each new strategy object, which is costly per draw.
_maybe_word = st.one_of(st.none(), _word)
_maybe_dims = st.one_of(st.none(), st.tuples(_positive, _positive, _positive))
_maybe_at = st.one_of(st.none(), st.tuples(_finite, _finite, _finite))
_maybe_yaw = st.one_of(st.none(), _finite)
_maybe_comment = st.one_of(st.none(), _comment)
_written_noun = st.one_of(_text.filter(lambda s: s.strip()), _keywordish)
_relation_lists = st.lists(st.sampled_from(sorted(RELATIONS)), max_size=3)
_settings = st.builds(
    Settings,
    name=st.one_of(st.none(), _text, _keywordish, _ids),
    seed=st.one_of(st.none(), st.integers(0, 2**64 - 1)),
    distance=st.one_of(st.none(), _positive),
    jitter=st.one_of(st.none(), st.floats(min_value=0, allow_infinity=False)),
    ground=st.one_of(st.none(), st.tuples(_positive, _positive)),
    assets=st.lists(_text, max_size=2),
)
_rooms = st.one_of(
    st.none(),
    st.builds(
        Room,
        noun=st.one_of(st.just("room"), _written_noun),
        dims=_maybe_dims,
        comment=_maybe_comment,
        comments_before=_comments,
    ),
)
_parts = st.sampled_from(sorted(ROOM_PARTS))
_attributes = st.builds(
    Attributes, color=_maybe_word, size=_maybe_word, material=_maybe_word, model=_maybe_word, dimensions=_maybe_dims
)


@st.composite
def scene_irs(draw, max_objects: int = 8) -> SceneIR:
    """A valid IR: unique valid ids, registered relations with the right arity over declared ids."""
    ids = draw(st.lists(_ids, min_size=0, max_size=max_objects, unique=True))
    objects = []
    for id_ in ids:
        objects.append(
            SceneObject(
                id=id_,
                noun=draw(_written_noun) if draw(st.booleans()) else implicit_noun(id_),
                count=draw(st.integers(1, MAX_COUNT)),
                attributes=draw(_attributes),
                at=draw(_maybe_at),
                yaw=draw(_maybe_yaw),
                comment=draw(_maybe_comment),
                comments_before=draw(_comments),
                blank_before=draw(st.booleans()),
            )
        )
    relations = []
    if ids:
        pick = st.one_of(st.sampled_from(ids), _parts)  # part ids need no declaration
        for id_ in ids:
            for name in draw(_relation_lists):
                supporters = [draw(pick) for _ in range(RELATIONS[name])]
                relations.append(Relation(dependent=id_, relation=name, supporters=supporters))
    return SceneIR(
        settings=draw(_settings),
        room=draw(_rooms),
        objects=objects,
        relations=relations,
        header=draw(_comments),
        footer=draw(_comments),
    )
