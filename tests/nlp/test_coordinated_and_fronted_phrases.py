"""English front end: relation phrases that descriptions coordinate ("P1 X and P2 Y") or set in
front of what they place ("On the shelf, a jar"), and the mis-tags that lost them. Own sentences
of the kinds the external sets show; each is a mechanism that failed before."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, triples


@pytest.mark.parametrize(
    "text, expected",
    [
        ("On the shelf, a jar.", {("jar", "on", ("shelf",))}),
        (
            "on the right (behind the sofa) a tall lamp and a plant.",
            {
                ("lamp", "on_right", ()),
                ("lamp", "behind", ("sofa",)),
                ("plant", "on_right", ()),
                ("plant", "behind", ("sofa",)),
            },
        ),
        (
            "beside the well, under an oak, a bucket.",
            {("bucket", "beside", ("well",)), ("bucket", "under", ("oak",))},
        ),
        (
            "on the counter, a kettle, a toaster and a bowl.",
            {("kettle", "on", ("counter",)), ("toaster", "on", ("counter",)), ("bowl", "on", ("counter",))},
        ),
    ],
)
def test_phrases_set_in_front_place_the_noun_phrase_after_the_comma(text, expected):
    ir, sink = compile_text(text)
    assert triples(ir) == expected
    assert "nlp-no-dependent" not in codes(sink)


def test_an_and_after_a_fronted_phrase_still_names_a_second_supporter():
    ir, _ = compile_text("behind the bed and the wardrobe, a cat.")
    assert triples(ir) == {("cat", "behind", ("bed",)), ("cat", "behind", ("wardrobe",))}
