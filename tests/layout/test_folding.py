"""Stage layout: a textile on a smaller top is folded to fit it; one that fits, or has given dimensions, is not."""

import sys
from pathlib import Path

import pytest

from avdt_compiler.layout.folding import MAX_FOLDS, folded

sys.path.insert(0, str(Path(__file__).parents[1] / "e2e"))
from test_compile_scenes import compile_case  # noqa: E402


def test_cloth_that_fits_stays_spread_out():
    assert folded((1.5, 2.0, 0.02), (1.6, 2.1)) == ((1.5, 2.0, 0.02), 0)
    assert folded((1.5, 2.0, 0.02), (2.1, 1.6)) == ((1.5, 2.0, 0.02), 0)  # either way round


def test_each_fold_halves_the_longer_side_and_doubles_the_thickness():
    assert folded((1.5, 2.0, 0.02), (2.1, 0.9)) == ((0.75, 1.0, 0.08), 2)


def test_folding_stops_after_max_folds():
    dims, folds = folded((1.5, 2.0, 0.02), (0.05, 0.05))
    assert folds == MAX_FOLDS and dims[2] == pytest.approx(0.02 * 2**MAX_FOLDS)


def test_a_blanket_on_the_sofa_is_folded_and_holds():
    from avdt_compiler.layout.verify import check_layout

    ir, graph, layout, ctx, sink = compile_case("A blanket is on the sofa.", physics=True)
    blanket = layout.by_key()["blanket#1"]
    assert max(blanket.model.dims[:2]) <= 2.1 and min(blanket.model.dims[:2]) <= 0.9
    assert [d.code for d in sink.warnings] == ["folded"]
    assert check_layout(layout, graph, ctx.registry).clean


def test_given_dimensions_are_kept():
    from avdt_compiler.diagnostics import Sink, Source
    from avdt_compiler.options import Options
    from avdt_compiler.pipeline import Context, to_ir, to_layout

    text = "sofa\nblanket dims 1.5 2 0.02  on sofa\n"
    ctx = Context(options=Options(seed=1, physics=False))
    sink = Sink(Source("s.scene", text))
    layout = to_layout(to_ir(sink.source, "scene", sink, ctx), sink, ctx)
    assert layout.by_key()["blanket#1"].model.dims == (1.5, 2.0, 0.02)
    assert "folded" not in [d.code for d in sink.warnings]
