"""Stage layout in a room (docs/architecture.md §13): what the text mounts — windows and doors only in
walls (a bad part is a warning at the relation, never a crash), a kind's wall or ceiling variant,
a thing hung above what stands under a window, and what the text put in "a corner" kept reachable."""

from __future__ import annotations

import pytest
from test_rooms import gap, placed, scene

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.layout.boxes import box_of
from avdt_compiler.layout.room import WALL_AXES
from avdt_compiler.options import Options
from avdt_compiler.pipeline import Context, to_ir, to_layout


def lay_scene(text: str):
    """A .scene text through the front end and the layout: the spans are the text's."""
    source = Source("room.scene", text)
    sink = Sink(source)
    ctx = Context(options=Options(physics=False))
    return to_layout(to_ir(source, "scene", sink, ctx), sink, ctx), sink, text


def on_some_wall(layout, p, tol=0.2) -> bool:
    b = box_of(p)
    return any(abs(gap(layout, w, b)) <= tol for w in WALL_AXES)


@pytest.mark.parametrize("kind, part", [("window", "ceiling"), ("door", "floor"), ("door", "ceiling")])
def test_an_opening_on_the_ceiling_or_the_floor_goes_on_a_wall_with_a_warning(kind, part):
    text = f"room\nshelf  against wall_back\nhatch_{kind}  model {kind}  on {part}\n"
    layout, sink, text = lay_scene(text)
    (w,) = [d for d in sink.warnings if d.code == "layout-opening-on-wall"]
    assert part in w.message and w.span is not None and text[w.span.start : w.span.end].startswith(f"on {part}")
    (p,) = placed(layout, f"hatch_{kind}")
    assert on_some_wall(layout, p) and p.static
    b = box_of(p)
    assert b.hi[2] <= layout.room.H + 1e-6 and (b.lo[2] <= 0.01 if kind == "door" else b.lo[2] >= 0.3)


def test_a_window_on_a_wall_is_no_warning():
    _, sink, _ = lay_scene("room\nwindow  on wall_left\n")
    assert not [d for d in sink.warnings if d.code == "layout-opening-on-wall"]


def test_a_mounted_thing_becomes_its_wall_or_ceiling_variant():
    ir = scene(
        [("m", "mirror", 1), ("t", "tv", 1), ("l", "lamp", 1), ("floor_mirror", "mirror", 1), ("desk", "desk", 1)],
        [("m", "on", ["wall_left"]), ("t", "on", ["wall_back"]), ("l", "on", ["ceiling"])],
        room=("bedroom", (4.0, 4.0, 2.7)),
    )
    from test_rooms import lay

    layout, _ = lay(ir)
    kinds = {p.instance.object_id: p.model.kind.name for p in layout.placed}
    assert kinds["m"] == "wall mirror" and kinds["t"] == "wall tv" and kinds["l"] == "pendant lamp"
    assert kinds["floor_mirror"] == "mirror"  # nothing mounts it: it stays the standing mirror
    (m,) = placed(layout, "m")
    assert abs(gap(layout, "wall_left", box_of(m))) <= 0.05 and box_of(m).lo[2] >= 0.3


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_thing_hung_above_what_stands_under_a_window_shares_the_wall(seed):
    """A writing table under a window, a mirror above the table: the table reaches past the window's
    edge, and the mirror hangs there, above it, clear of the window."""
    ir = scene(
        [("w", "window", 1), ("t", "desk", 1), ("m", "wall mirror", 1)],
        [("w", "on", ["wall_left"]), ("t", "under", ["w"]), ("m", "on", ["wall"]), ("m", "above", ["t"])],
        room=("office", (3.5, 3.5, 2.6)),
        seed=seed,
    )
    from test_rooms import lay

    layout, sink = lay(ir)
    (w,), (t,), (m,) = placed(layout, "w"), placed(layout, "t"), placed(layout, "m")
    wb, tb, mb = box_of(w), box_of(t), box_of(m)
    wall = layout.room.nearest_wall(mb.lo, mb.hi)
    assert abs(gap(layout, wall, mb)) <= 0.05  # on a wall: the window's, or the one the table's end meets
    assert mb.lo[2] >= tb.hi[2] + 0.03  # above the table
    assert all(tb.lo[a] - 0.3 <= mb.c[a] <= tb.hi[a] + 0.3 for a in (0, 1))  # over it, if at its end
    if wall == "wall_left":  # beside the window, not over it
        assert mb.hi[1] <= wb.lo[1] + 0.01 or mb.lo[1] >= wb.hi[1] - 0.01
    assert not [d for d in sink.warnings if d.code == "layout-relation-unmet"]


def test_a_plant_in_some_corner_is_not_boxed_in():
    """Two beds and a wardrobe fill the back of a small room; a plant the text puts in "a corner" ends
    in one a person can walk to (the room moves it rather than warn)."""
    ir = scene(
        [("door", "door", 1), ("bed", "bed", 2), ("plant", "plant", 1)],
        [("door", "on", ["wall_front"]), ("bed", "against", ["wall_back"]), ("plant", "in", ["corner"])],
        room=("bedroom", (4.2, 4.0, 2.6)),
    )
    from test_rooms import lay

    layout, sink = lay(ir)
    assert not [d for d in sink.warnings if d.code == "layout-unreachable" and "plant" in d.message]


def test_in_a_room_a_mirror_above_the_basin_hangs_flat_on_the_basin_s_wall():
    """Only "above" said: the mirror becomes the wall mirror and hangs on the wall the basin stands
    against, its back flat to it (not in the air, not with its edge on the next wall); a lamp above
    the table hangs from the ceiling. Outdoors nothing is mounted."""
    from test_rooms import lay

    ir = scene(
        [("basin", "sink", 1), ("m", "mirror", 1), ("table", "table", 1), ("l", "lamp", 1)],
        [("basin", "against", ["wall_left"]), ("m", "above", ["basin"]), ("l", "above", ["table"])],
        room=("bathroom", (3.0, 3.0, 2.5)),
    )
    layout, _ = lay(ir)
    (m,), (basin,), (lamp,) = placed(layout, "m"), placed(layout, "basin"), placed(layout, "l")
    assert m.model.kind.name == "wall mirror" and lamp.model.kind.name == "pendant lamp"
    mb, bb = box_of(m), box_of(basin)
    assert abs(gap(layout, "wall_left", mb)) <= 0.05 and mb.size(0) <= 0.06  # flat on the left wall
    assert mb.lo[2] >= bb.hi[2] + 0.03 and bb.lo[1] - 0.1 <= mb.c[1] <= bb.hi[1] + 0.1
    assert abs(box_of(lamp).hi[2] - 2.5) <= 0.05
    outdoors, _ = lay(scene([("table", "table", 1), ("l", "lamp", 1)], [("l", "above", ["table"])], room=None))
    assert placed(outdoors, "l")[0].model.kind.name == "lamp"
