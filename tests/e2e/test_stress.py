"""End to end: a stress corpus of everyday scenes (stress_scenes.jsonl), laid out, then settled —
settling keeps what the layout got right, and the settled scenes meet docs/architecture.md §5.

Each scene is compiled once without physics and then settled in process, so the two layouts
compared are the very same. The default run takes a representative subset (every relation,
counts, multi-relations, the upright models that used to topple); `AVDTC_STRESS=all` runs the
whole corpus and `AVDTC_STRESS_SEEDS=1,2,3` more seeds (the numbers in the report come from that).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from avdt_compiler.diagnostics import Sink, Source
from avdt_compiler.layout.verify import check_layout
from avdt_compiler.options import Options
from avdt_compiler.physics import settle
from avdt_compiler.pipeline import Context, to_ir, to_layout
from avdt_compiler.resolve import resolve

HERE = Path(__file__).parent
SCENES = [json.loads(line) for line in (HERE / "stress_scenes.jsonl").read_text().splitlines() if line.strip()]
SUBSET = (
    "living_sofa",
    "living_between",
    "living_piano",
    "kitchen_table",
    "kitchen_sink",
    "kitchen_breakfast",
    "office_desk",
    "office_laptop",
    "bedroom_bed",
    "bedroom_kid",
    "garden_pond",
    "garden_birds",
    "garden_veg",
    "street_hydrant",
    "camp_tent",
    "camp_fire",
    "farm_yard",
    "desk_stack",
    "kitchen_above",
    "living_under",
    "long_kitchen",
    "long_office",
    "long_bedroom",
    "long_camp",
)
MIN_HELD = 0.95


def chosen() -> list[dict]:
    if os.environ.get("AVDTC_STRESS") == "all":
        return SCENES
    return [s for s in SCENES if s["id"] in SUBSET]


def seeds() -> list[int]:
    return [int(v) for v in os.environ.get("AVDTC_STRESS_SEEDS", "1").split(",")]


def compile_both(text: str, seed: int):
    """(graph, registry, laid-out Layout, settled Layout, settle diagnostics)."""
    ctx = Context(options=Options(seed=seed, physics=False))
    sink = Sink(Source("scene.txt", text))
    ir = to_ir(sink.source, "text", sink, ctx)
    graph = resolve(ir, Sink(), ctx.registry)
    laid = to_layout(ir, sink, ctx)
    settle_sink = Sink(Source("scene.txt", text))
    return graph, ctx.registry, laid, settle(laid, settle_sink), settle_sink


def relations(failures: list[str]) -> set[str]:
    """ "backpack beside tent does not hold: dep …" → "backpack beside tent does not hold"."""
    return {m.split(":")[0] for m in failures}


@pytest.fixture(scope="module")
def results():
    out = {}
    for scene in chosen():
        for seed in seeds():
            graph, registry, laid, settled, sink = compile_both(scene["text"], seed)
            out[scene["id"], seed] = (check_layout(laid, graph, registry), check_layout(settled, graph, registry), sink)
    return out


def test_the_corpus_is_well_formed():
    ids = [s["id"] for s in SCENES]
    assert len(ids) == len(set(ids)) >= 40
    assert set(SUBSET) <= set(ids)
    relations = {r[1] for s in SCENES for r in s["relations"]}
    assert relations >= {
        "on",
        "in",
        "under",
        "above",
        "left_of",
        "right_of",
        "in_front_of",
        "behind",
        "beside",
        "around",
        "between",
    }
    for s in SCENES:
        assert 2 <= sum(s["objects"].values()) <= 16, s["id"]


def test_settling_keeps_every_relation_the_layout_got_right(results):
    """Per scene: nothing that held as laid out fails once settled, and settling adds nothing
    below the ground and no interpenetration."""
    broken = []
    for (sid, seed), (laid, settled, sink) in results.items():
        lost = relations(settled.failures) - relations(laid.failures)
        worse = lost or len(settled.below_ground) > len(laid.below_ground) or len(settled.overlaps) > len(laid.overlaps)
        if worse:
            broken.append(
                f"{sid} seed {seed}: {sorted(lost)} {settled.below_ground} {settled.overlaps} "
                f"{[d.message for d in sink.items]}"
            )
    assert not broken, "\n".join(broken)


def test_settled_scenes_meet_design_section_5(results):
    held = sum(s.held for _, s, _ in results.values())
    total = sum(s.total for _, s, _ in results.values())
    below = [m for _, s, _ in results.values() for m in s.below_ground]
    overlaps = [m for _, s, _ in results.values() for m in s.overlaps]
    failures = [f"{sid} seed {seed}: {m}" for (sid, seed), (_, s, _) in results.items() for m in s.failures]
    assert total >= 3 * len(results)
    assert held / total >= MIN_HELD, f"{held}/{total}\n" + "\n".join(failures)
    assert not below and not overlaps, below + overlaps
