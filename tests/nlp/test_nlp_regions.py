"""English front end: scene regions (docs/architecture.md §15) and the relations of §14 come from the registry's
phrases; a region takes no supporter, and "in the middle of the room" is the scene's own middle."""

from __future__ import annotations

import pytest

from nlp_helpers import codes, compile_text, triples

CASES = [
    (
        "A bench stands on the left and a fountain on the right.",
        {("bench", "on_left", ()), ("fountain", "on_right", ())},
    ),
    (
        "Bushes in the background, a wagon in the foreground.",
        {("bush", "in_background", ()), ("wagon", "in_foreground", ())},
    ),
    ("In the background there is a windmill.", {("windmill", "in_background", ())}),
    ("On the right stands a tall cupboard.", {("cupboard", "on_right", ())}),
    ("A carpet lies in the centre of the room.", {("carpet", "in_centre", ())}),
    ("A vase stands in the middle of the table.", {("vase", "on", ("table",))}),  # still on the table
    ("The bookcase is opposite the sofa.", {("bookcase", "opposite", ("sofa",))}),
    ("An armchair stands across from the fireplace.", {("armchair", "opposite", ("fireplace",))}),
    ("The two players sit face to face with the chessboard.", {("player", "opposite", ("chessboard",))}),
    ("A caravan is parked far from the river.", {("caravan", "far_from", ("river",))}),
    ("A shed stands away from the house.", {("shed", "far_from", ("house",))}),
    # the parser reads "the right and green ones" as one noun phrase: the side ends at "and";
    (
        # and it is the side of a with-holder that is an object (a lane is no dropped place): its side
        "A lane with red tents on the right and green tents on the left.",
        {("tent", "right_of", ("lane",)), ("tent", "left_of", ("lane",))},
    ),
]


@pytest.mark.parametrize("text, want", CASES)
def test_region_phrases(text, want):
    ir, sink = compile_text(text)
    assert triples(ir) == want, (triples(ir), [d.message for d in sink.items])
    assert "nlp-no-supporter" not in codes(sink)


def test_a_region_relation_has_no_supporters_in_the_ir():
    ir, _ = compile_text("A scarecrow stands in the background.")
    (r,) = ir.relations
    assert r.supporters == [] and r.relation == "in_background"
