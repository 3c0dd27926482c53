"""Stage layout: whole scenes — the paper's Fig. 14 fix, several relations on one object, the
around circle, between, under lifting, unconnected graphs (Fig. 7), pins, the no-free-spot
warning, determinism, and a mixed scene with nothing below ground and nothing interpenetrating."""

from __future__ import annotations

import math

import pytest

from avdt_compiler.layout.boxes import box_of

from fakes import assert_clean, lay, layout_warnings, real_catalog, report, scene

FIG14 = (
    [("table", "table", 1), ("vase", "vase", 1), ("plate", "plate", 1), ("spoon", "spoon", 1)],
    [("vase", "on", "table"), ("plate", "beside", "vase"), ("spoon", "left_of", "plate")],
)


def boxes(layout):
    return {p.key: box_of(p) for p in layout.placed}


@pytest.mark.parametrize("real", [False, True])
@pytest.mark.parametrize("seed", range(4))
def test_fig14_plate_and_spoon_stay_on_the_table(seed, real):
    layout, graph, sink = lay(scene(*FIG14), seed=seed, catalog=real_catalog() if real else None)
    assert_clean(layout, graph, sink)
    b = boxes(layout)
    top = b["table#1"].hi[2]
    for key in ("vase#1", "plate#1", "spoon#1"):
        assert abs(b[key].lo[2] - top) < 0.02, key
        assert b["table#1"].inside_xy(b[key].c, margin=0.0), key


@pytest.mark.parametrize("seed", range(4))
def test_a_root_referenced_from_a_surface_joins_it(seed):
    """ "A lamp is on the desk, behind the laptop": the laptop goes onto the desk too."""
    ir = scene(
        [("lamp", "lamp", 1), ("desk", "desk", 1), ("laptop", "laptop", 1)],
        [("lamp", "on", "desk"), ("lamp", "behind", "laptop")],
    )
    for catalog in (None, real_catalog()):
        layout, graph, sink = lay(ir, seed=seed, catalog=catalog)
        assert_clean(layout, graph, sink)
        b = boxes(layout)
        assert abs(b["laptop#1"].lo[2] - b["desk#1"].hi[2]) < 0.02


def test_several_relations_on_one_object_all_hold():
    ir = scene(
        [("desk", "desk", 1), ("chair", "chair", 1), ("box", "box", 1), ("lamp", "lamp", 1)],
        [
            ("chair", "in_front_of", "desk"),
            ("box", "right_of", "chair"),
            ("box", "in_front_of", "desk"),
            ("lamp", "on", "desk"),
            ("lamp", "beside", "box"),
        ],
    )
    for seed in range(4):
        layout, graph, sink = lay(ir, seed=seed)
        rep = report(layout, graph)
        # lamp beside box cannot hold (the lamp is on the desk, the box on the floor): it is the one
        # relation allowed to fail, with a warning naming it.
        assert rep.held >= rep.total - 1 and not rep.overlaps and not rep.below_ground, str(rep)
        held = {f.split(" does not")[0] for f in rep.failures}
        assert held <= {"lamp beside box"}
        if held:
            assert any("lamp" in d.message for d in layout_warnings(sink))


@pytest.mark.parametrize("real", [False, True])
def test_eight_stones_around_the_fire_pit(real):
    ir = scene([("pit", "fire pit", 1), ("stone", "stone", 8)], [("stone", "around", "pit")])
    for seed in range(3):
        layout, graph, sink = lay(ir, seed=seed, catalog=real_catalog() if real else None)
        assert_clean(layout, graph, sink)
        b = boxes(layout)
        pit = b["pit#1"]
        stones = [b[f"stone#{i}"] for i in range(1, 9)]
        radii = [math.hypot(s.c[0] - pit.c[0], s.c[1] - pit.c[1]) for s in stones]
        assert max(radii) - min(radii) <= 0.25 * sum(radii) / 8
        angles = sorted(math.atan2(s.c[1] - pit.c[1], s.c[0] - pit.c[0]) for s in stones)
        gaps = [b_ - a for a, b_ in zip(angles, angles[1:])] + [angles[0] + 2 * math.pi - angles[-1]]
        assert max(gaps) <= 1.6 * 2 * math.pi / 8
        for s in stones:  # outside the pit's footprint
            assert s.overlap(pit, 0) <= 0.0 or s.overlap(pit, 1) <= 0.0


def test_between_two_roots_and_between_two_instances():
    for objs, rels in (
        (
            [("bed", "bed", 1), ("wardrobe", "wardrobe", 1), ("mirror", "mirror", 1)],
            [("mirror", "between", "bed", "wardrobe")],
        ),
        ([("sofa", "sofa", 2), ("side", "table", 1)], [("side", "between", "sofa", "sofa")]),
        ([("sofa", "sofa", 1), ("fp", "shelf", 1), ("rug", "rug", 1)], [("rug", "between", "sofa", "fp")]),
    ):
        for seed in range(3):
            layout, graph, sink = lay(scene(objs, rels), seed=seed)
            assert_clean(layout, graph, sink)


def test_under_lifts_a_supporter_too_low_and_makes_it_static():
    """A 60 cm dog under a table whose top is 71 cm up fits; under a 45 cm sofa-like box it does not:
    the supporter (and the plate on it) is lifted and made static."""
    ir = scene(
        [("table", "table", 1), ("plate", "plate", 1), ("dog", "dog", 1)],
        [("plate", "on", "table"), ("dog", "under", "table")],
    )
    layout, graph, sink = lay(ir)
    assert_clean(layout, graph, sink)
    by = layout.by_key()
    assert box_of(by["table#1"]).lo[2] == pytest.approx(0.0, abs=1e-9) and not by["table#1"].static

    ir = scene(
        [("box", "box", 1), ("plate", "plate", 1), ("dog", "dog", 1)], [("plate", "on", "box"), ("dog", "under", "box")]
    )
    for seed in range(3):
        layout, graph, sink = lay(ir, seed=seed)
        assert_clean(layout, graph, sink)
        b, by = boxes(layout), layout.by_key()
        assert b["box#1"].lo[2] >= b["dog#1"].hi[2] - 1e-6
        assert by["box#1"].static
        assert abs(b["plate#1"].lo[2] - b["box#1"].hi[2]) < 0.01  # it moved up with its supporter


def test_a_rug_under_a_table_lifts_it_onto_the_rug_not_into_the_air():
    ir = scene(
        [("table", "table", 1), ("rug", "rug", 1), ("chair", "chair", 2)],
        [("rug", "under", "table"), ("chair", "in_front_of", "table")],
    )
    for seed in range(3):
        layout, graph, sink = lay(ir, seed=seed)
        assert_clean(layout, graph, sink)
        b, by = boxes(layout), layout.by_key()
        assert b["table#1"].lo[2] == pytest.approx(b["rug#1"].hi[2], abs=0.005)
        assert not by["table#1"].static  # it rests on the rug


def test_a_bench_under_a_tree_stands_clear_of_the_trunk():
    ir = scene([("tree", "tree", 1), ("bench", "bench", 1)], [("bench", "under", "tree")])
    for seed in range(3):
        layout, graph, sink = lay(ir, seed=seed)
        assert_clean(layout, graph, sink)
        b = boxes(layout)
        assert b["tree#1"].lo[2] == pytest.approx(0.0, abs=1e-9)  # the crown is high enough: no lift


def test_unconnected_graphs_stand_side_by_side_without_overlap():
    ir = scene(
        [
            ("table", "table", 1),
            ("plate", "plate", 1),
            ("man", "man", 1),
            ("chair", "chair", 1),
            ("shelf", "shelf", 1),
            ("bowl", "bowl", 1),
        ],
        [("plate", "on", "table"), ("man", "behind", "chair"), ("bowl", "on", "shelf")],
    )
    for seed in range(3):
        layout, graph, sink = lay(ir, seed=seed)
        assert_clean(layout, graph, sink)
        b = boxes(layout)
        groups = [[b[k] for k in comp] for comp in graph.components]
        spans = [
            (min(x.lo[0] for x in g), max(x.hi[0] for x in g), min(x.lo[1] for x in g), max(x.hi[1] for x in g))
            for g in groups
        ]
        for i in range(len(spans)):
            for j in range(i + 1, len(spans)):
                a, c = spans[i], spans[j]
                apart = a[1] <= c[0] or c[1] <= a[0] or a[3] <= c[2] or c[3] <= a[2]
                assert apart, (i, j, spans)
        gx, gy = layout.ground
        for box in b.values():
            assert abs(box.lo[0]) < gx / 2 and abs(box.hi[0]) < gx / 2 and abs(box.hi[1]) < gy / 2


def test_pins_are_honoured_and_static():
    extra = {"at": (2.0, 1.0, 0.0), "yaw": 30.0}
    ir = scene(
        [("table", "table", 1), ("chair", "chair", 1, extra), ("cup", "cup", 1)],
        [("chair", "left_of", "table"), ("cup", "on", "chair")],
    )
    for seed in range(3):
        layout, graph, sink = lay(ir, seed=seed)
        chair = layout.by_key()["chair#1"]
        assert chair.position == pytest.approx((2.0, 1.0, 0.0))
        w, _, _, z = chair.rotation
        assert math.degrees(2 * math.atan2(z, w)) == pytest.approx(30.0)
        assert chair.static
        b = boxes(layout)
        assert b["chair#1"].inside_xy(b["cup#1"].c)  # its dependents follow the pin
        assert not report(layout, graph).overlaps


def test_no_free_spot_warns_with_the_relation_span_and_places_the_rest_nearby():
    ir = scene(
        [("table", "table", 1), ("plate", "plate", 1), ("apple", "apple", 50)],
        [("plate", "on", "table"), ("apple", "on", "plate")],
    )
    layout, graph, sink = lay(ir, seed=1)
    warns = layout_warnings(sink)
    assert warns and all(w.span is not None for w in warns)
    assert any(
        w.code == "layout-no-free-spot" and w.span.start == 101 and "of 50 instances" in w.message for w in warns
    )
    rep = report(layout, graph)
    assert not rep.below_ground and not rep.overlaps
    b = boxes(layout)
    on_plate = sum(
        1
        for i in range(1, 51)
        if b["plate#1"].inside_xy(b[f"apple#{i}"].c, 0.0) and b[f"apple#{i}"].lo[2] >= b["plate#1"].hi[2] - 0.01
    )
    assert on_plate >= 6  # the plate is filled before anything spills over


def test_same_seed_same_layout_other_seed_other_layout():
    objs, rels = FIG14

    def poses(seed):
        layout, _, _ = lay(scene(objs, rels), seed=seed)
        return [(p.key, p.position, p.rotation, p.static) for p in layout.placed]

    assert poses(5) == poses(5)
    assert poses(5) != poses(6)


def test_a_mixed_room_is_clean():
    ir = scene(
        [
            ("carpet", "carpet", 1),
            ("table", "table", 1),
            ("sofa", "sofa", 1),
            ("shelf", "shelf", 1),
            ("tv", "tv", 1),
            ("box", "box", 2),
            ("bowl", "bowl", 1),
            ("apple", "apple", 2),
            ("lamp", "lamp", 1),
            ("chair", "chair", 2),
            ("cat", "cat", 1),
        ],
        [
            ("table", "on", "carpet"),
            ("sofa", "left_of", "carpet"),
            ("shelf", "behind", "carpet"),
            ("tv", "on", "shelf"),
            ("box", "beside", "shelf"),
            ("bowl", "on", "table"),
            ("apple", "in", "bowl"),
            ("lamp", "above", "table"),
            ("chair", "in_front_of", "table"),
            ("cat", "under", "table"),
        ],
    )
    for seed in range(3):
        layout, graph, sink = lay(ir, seed=seed)
        assert_clean(layout, graph, sink)
        assert layout.by_key()["lamp#1"].static


def test_an_empty_graph_gives_an_empty_layout():
    layout, graph, sink = lay(scene([], []))
    assert layout.placed == [] and not sink.items


@pytest.mark.parametrize("seed", range(3))
def test_a_second_root_goes_where_its_waiting_dependent_can_meet_both(seed):
    """ "The chair is left of the desk. The chair is in front of the window.": the window (a root)
    is placed behind the chair's likely spot, so both relations hold."""
    ir = scene(
        [("desk", "desk", 1), ("window", "box", 1), ("chair", "chair", 1)],
        [("chair", "left_of", "desk"), ("chair", "in_front_of", "window")],
    )
    for catalog in (None, real_catalog()):
        layout, graph, sink = lay(ir, seed=seed, catalog=catalog)
        assert_clean(layout, graph, sink)


def test_a_root_too_big_for_the_surface_stays_on_the_floor_and_support_wins():
    """A lamp on a stool, left of the sofa: the sofa is not put onto the stool; the lamp cannot be
    on the stool and level with the sofa at once, so it stands on the stool (with a warning)."""
    ir = scene(
        [("sofa", "sofa", 1), ("stool", "box", 1), ("lamp", "lamp", 1)],
        [("lamp", "left_of", "sofa"), ("lamp", "on", "stool")],
    )
    for seed in range(3):
        layout, graph, sink = lay(ir, seed=seed)
        b = boxes(layout)
        assert b["sofa#1"].lo[2] == pytest.approx(0.0, abs=1e-9)
        assert abs(b["lamp#1"].lo[2] - b["stool#1"].hi[2]) < 0.01 and b["stool#1"].inside_xy(b["lamp#1"].c)
        assert [f.split(" does not")[0] for f in report(layout, graph).failures] == ["lamp left_of sofa"]
        assert any(w.code == "layout-relation-unmet" for w in layout_warnings(sink))


def test_the_layout_does_not_depend_on_python_hash_seeds():
    """Byte-identical outputs need a layout that never iterates a set or dict in hash order."""
    import subprocess
    import sys
    from pathlib import Path

    code = (  # noqa: UP031 - a script built with %r quoting
        "import sys; sys.path.insert(0, %r)\n"
        "from fakes import lay, scene\n"
        "ir = scene([('carpet','carpet',1),('table','table',1),('bowl','bowl',1),('apple','apple',3),"
        "('chair','chair',2),('stone','stone',5),('pit','fire pit',1),('sofa','sofa',2),('side','table',1)],"
        "[('table','on','carpet'),('bowl','on','table'),('apple','in','bowl'),('chair','beside','table'),"
        "('stone','around','pit'),('side','between','sofa','sofa')])\n"
        "layout, _, _ = lay(ir, seed=3)\n"
        "print([(p.key, p.position, p.rotation) for p in layout.placed])\n"
    ) % str(Path(__file__).parent)
    outs = [
        subprocess.run(
            [sys.executable, "-c", code],
            capture_output=True,
            text=True,
            check=True,
            env={"PYTHONHASHSEED": seed, "PATH": ""},
        ).stdout
        for seed in ("1", "2")
    ]
    assert outs[0] == outs[1] and outs[0].startswith("[('carpet#1'")


def test_what_overflows_onto_a_rug_under_a_table_does_not_go_under_the_table():
    """The rug is under the table, so the table's box is not tested against it; spoons that find
    no room on the table and land on the rug are not under the table and must keep clear of it."""
    ir = scene(
        [("table", "table", 1), ("rug", "rug", 1), ("plate", "plate", 1), ("spoon", "spoon", 12)],
        [("rug", "under", "table"), ("plate", "on", "table"), ("spoon", "left_of", "plate")],
    )
    for seed in range(3):
        layout, graph, sink = lay(ir, seed=seed)
        rep = report(layout, graph)
        assert not rep.overlaps and not rep.below_ground, str(rep)
        b = boxes(layout)
        for i in range(1, 13):
            s, t = b[f"spoon#{i}"], b["table#1"]
            if s.lo[2] < 0.5:  # on the floor or the rug: not under the table top (a corner of a
                # turned table's box, where the table is not, may reach over it a little)
                vol = math.prod(max(0.0, s.overlap(t, k)) for k in range(3))
                assert vol <= 0.2 * s.volume(), i


def test_static_bodies_and_the_ground_setting():
    ir = scene(
        [("house", "house", 1), ("box", "box", 1), ("lamp", "lamp", 1), ("cup", "cup", 1)],
        [("box", "in_front_of", "house"), ("lamp", "above", "box")],
        ground=(4.0, 4.0),
    )
    layout, graph, sink = lay(ir)
    by = layout.by_key()
    assert by["house#1"].static and by["lamp#1"].static and not by["box#1"].static and not by["cup#1"].static
    assert layout.ground == (4.0, 4.0)
    assert any(w.code == "layout-ground" for w in sink.warnings)  # an 8 m house does not fit on it
    layout, _, sink = lay(scene([("cup", "cup", 1)], []))
    gx, gy = layout.ground
    assert gx > 0.08 and gy > 0.08 and not sink.items


def test_overflow_stays_near_linear(monkeypatch):
    """300 apples for one bowl: the ones that do not fit go on along one spiral instead of
    searching the full rings again (counted in candidate tests, not in seconds)."""
    from avdt_compiler.layout import check

    calls = {"n": 0}
    admit = check.Checker.admit

    def counting(self, item, cand, siblings_ok=False):
        calls["n"] += 1
        return admit(self, item, cand, siblings_ok)

    monkeypatch.setattr(check.Checker, "admit", counting)
    layout, graph, sink = lay(
        scene(
            [("table", "table", 1), ("bowl", "bowl", 1), ("apple", "apple", 300)],
            [("bowl", "on", "table"), ("apple", "in", "bowl")],
        )
    )
    assert len(layout.placed) == 302 and not report(layout, graph).overlaps
    assert calls["n"] < 40 * 300, calls


def test_plugin_relations_without_hooks_or_with_failing_hooks_do_not_crash():
    from avdt_compiler.diagnostics import Sink
    from avdt_compiler.layout import lay_out
    from avdt_compiler.relations import RelationSpec, load_registry
    from avdt_compiler.resolve import resolve

    from fakes import FakeCatalog

    def broken(ctx, item, edge, rng):
        raise RuntimeError("boom")
        yield  # a generator, like the standard hooks

    reg = load_registry(
        extra=[
            RelationSpec("leaning_on", ("leaning on",), module="plugin.lean"),
            RelationSpec("glued_to", ("glued to",), place=broken, module="plugin.glue"),
        ]
    )
    ir = scene(
        [("wall", "box", 1), ("ladder", "box", 1), ("poster", "box", 1)],
        [("ladder", "leaning_on", "wall"), ("poster", "glued_to", "wall")],
    )
    sink = Sink()
    layout = lay_out(resolve(ir, sink, reg), FakeCatalog(), 0, sink, reg)
    assert len(layout.placed) == 3
    codes = [w.code for w in sink.warnings]
    assert "layout-plugin" in codes and any("boom" in w.message for w in sink.warnings)
