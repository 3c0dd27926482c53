"""Hypothesis strategies for the scene language tests: valid Scene IRs and mutated `.scene` texts."""

from __future__ import annotations

from hypothesis import strategies as st

from avdt_compiler.dsl.values import KEYWORDS, implicit_noun
from avdt_compiler.ir import MAX_COUNT, Attributes, Relation, SceneIR, SceneObject, Settings
from avdt_compiler.relations import load_registry

REGISTRY = load_registry()
RELATIONS = {spec.name: spec.arity for spec in REGISTRY}

# Ids look like what people and the front end write, plus a few non-ASCII letters and digits.
_ids = st.from_regex(r"[a-zéßøç][a-z0-9_éß]{0,10}", fullmatch=True).filter(
    lambda s: s not in KEYWORDS and s not in RELATIONS)
# Any text: quotes, backslashes, '#', tabs, newlines, non-ASCII — the printer must quote it right.
_text = st.text(st.characters(exclude_categories=("Cs",)), max_size=12)
_comment = st.text(st.characters(exclude_categories=("Cs",), exclude_characters="\n"), max_size=20).map(str.rstrip)
_comments = st.lists(_comment, max_size=3)
_finite = st.floats(allow_nan=False, allow_infinity=False)
_positive = st.floats(min_value=0, exclude_min=True, allow_infinity=False)
_keywordish = st.sampled_from(sorted(KEYWORDS | set(RELATIONS) | {"x2", "x", "scene_1", "a_b", "light blue"}))
_word = st.one_of(_text, _keywordish)


def _noun(id_: str):
    return st.one_of(st.just(implicit_noun(id_)), _text.filter(lambda s: s.strip()), _keywordish)


@st.composite
def attributes(draw) -> Attributes:
    maybe = lambda s: draw(st.one_of(st.none(), s))  # noqa: E731
    return Attributes(color=maybe(_word), size=maybe(_word), material=maybe(_word), model=maybe(_word),
                      dimensions=maybe(st.tuples(_positive, _positive, _positive)))


@st.composite
def settings(draw) -> Settings:
    maybe = lambda s: draw(st.one_of(st.none(), s))  # noqa: E731
    return Settings(name=maybe(st.one_of(_text, _keywordish, _ids)), seed=maybe(st.integers(0, 2**64 - 1)),
                    distance=maybe(_positive), jitter=maybe(st.floats(min_value=0, allow_infinity=False)),
                    ground=maybe(st.tuples(_positive, _positive)), assets=draw(st.lists(_text, max_size=2)))


@st.composite
def scene_irs(draw, max_objects: int = 8) -> SceneIR:
    """A valid IR: unique valid ids, registered relations with the right arity over declared ids."""
    ids = draw(st.lists(_ids, min_size=0, max_size=max_objects, unique=True))
    objects = []
    for id_ in ids:
        objects.append(SceneObject(
            id=id_, noun=draw(_noun(id_)), count=draw(st.integers(1, MAX_COUNT)),
            attributes=draw(attributes()),
            at=draw(st.one_of(st.none(), st.tuples(_finite, _finite, _finite))),
            yaw=draw(st.one_of(st.none(), _finite)),
            comment=draw(st.one_of(st.none(), _comment)), comments_before=draw(_comments),
            blank_before=draw(st.booleans())))
    relations = []
    if ids:
        for id_ in ids:
            for name in draw(st.lists(st.sampled_from(sorted(RELATIONS)), max_size=3)):
                supporters = draw(st.lists(st.sampled_from(ids), min_size=RELATIONS[name], max_size=RELATIONS[name]))
                relations.append(Relation(dependent=id_, relation=name, supporters=supporters))
    return SceneIR(settings=draw(settings()), objects=objects, relations=relations,
                   header=draw(_comments), footer=draw(_comments))
