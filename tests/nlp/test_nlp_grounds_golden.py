"""English → .scene golden for grounds (docs/architecture.md §6): a hill, a plaza, a patio, a meadow,
a schoolyard and a lawn are objects with what is on or in them; a garden and a street are places.

Rewrite after a reviewed change with AVDTC_UPDATE_GOLDENS=1.
"""

from __future__ import annotations

from nlp_helpers import check_scene_golden, compile_text


def test_grounds_text_to_scene_golden():
    sink = check_scene_golden("grounds")
    # only the two places are left out, each with a note
    notes = [d.message for d in sink.items]
    assert len(notes) == 2 and all("place that sets the scene" in n for n in notes), notes
    assert {d.severity.value for d in sink.items} == {"note"}


def test_in_a_ground_keeps_in_and_on_a_ground_keeps_on():
    ir, _ = compile_text("A cat sleeps in the courtyard. A dog sits on the courtyard. A hat lies in the grass.")
    got = {(r.dependent.split("#")[0], r.relation, r.supporters[0]) for r in ir.relations}
    assert {("cat", "in", "courtyard"), ("dog", "on", "courtyard"), ("hat", "in", "grass")} <= got, got
