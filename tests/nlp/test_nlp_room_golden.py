"""English → .scene golden for a room text (docs/architecture.md §13): the whole canonical scene, room line included.

Rewrite after a reviewed change with AVDTC_UPDATE_GOLDENS=1.
"""

from __future__ import annotations

from nlp_helpers import check_scene_golden


def test_bedroom_text_to_scene_golden():
    sink = check_scene_golden("room_bedroom")
    assert not sink.items, [d.message for d in sink.items]


def test_at_text_to_scene_golden():
    """The relation `at` (close by, turned to it) beside the phrases that keep their own readings
    ("at the left side of"), a time ("at night": a note) and a situation ("at home": a place)."""
    sink = check_scene_golden("at_relation")
    assert [d.severity.value for d in sink.items] == ["note", "note"], [d.message for d in sink.items]
