"""Catalog: attributes — size words, explicit dimensions, colours, materials; placeholders and warnings; caching."""

from __future__ import annotations

import numpy as np
import pytest

from avdt_compiler.catalog import Catalog, load_catalog
from avdt_compiler.catalog.words import COLORS, MATERIALS, color_rgb, material, size_factors
from avdt_compiler.diagnostics import Sink
from avdt_compiler.ir import Attributes, Span


def _model(catalog, noun, span=None, **attrs):
    sink = Sink()
    return catalog.model_for(noun, Attributes(**attrs), sink, span), sink


def _size(model):
    lo = np.min([p.mesh.bounds[0] for p in model.parts], axis=0)
    hi = np.max([p.mesh.bounds[1] for p in model.parts], axis=0)
    return hi - lo


@pytest.mark.parametrize(
    "word, factors",
    [
        ("small", (0.7,) * 3),
        ("large", (1.4,) * 3),
        ("tiny", (0.5,) * 3),
        ("huge", (2.0,) * 3),
        ("tall", (1, 1, 1.3)),
        ("big", (1.4,) * 3),
    ],
)
def test_size_words_scale_the_bounds(catalog, built, word, factors):
    model, sink = _model(catalog, "chair", size=word)
    expected = np.array(built["chair"].dims) * factors
    assert np.allclose(model.dims, expected) and np.allclose(_size(model), expected, atol=1e-6)
    assert not sink.items


def test_size_scales_the_mass_with_the_volume(catalog, built):
    big, _ = _model(catalog, "egg", size="large")  # a solid: mass grows with the cube
    assert big.mass == pytest.approx(built["egg"].mass * 1.4**3, rel=1e-3)
    box, _ = _model(catalog, "box", size="large")  # a shell keeps its wall thickness
    assert built["box"].mass * 1.4**2 * 0.95 < box.mass < built["box"].mass * 1.4**3


def test_explicit_dimensions_set_the_size(catalog):
    model, sink = _model(catalog, "table", dimensions=(2.0, 1.0, 0.9))
    assert model.dims == (2.0, 1.0, 0.9) and np.allclose(_size(model), (2.0, 1.0, 0.9))
    odd, _ = _model(catalog, "laptop", dimensions=(1.0, 1.0, 1.0))  # far from its proportions: still exact
    assert np.allclose(_size(odd), (1.0, 1.0, 1.0))
    assert not sink.items


def test_colour_words_set_the_main_colour(catalog, built):
    model, sink = _model(catalog, "box", color="blue")
    assert model.color == COLORS["blue"]
    assert any(p.color == COLORS["blue"] for p in model.parts)
    chair, _ = _model(catalog, "chair", color="dark green")
    assert chair.color == color_rgb("dark green") and chair.color[1] < COLORS["green"][1]
    assert built["box"].color != COLORS["blue"] and not sink.items


def test_material_words_set_material_friction_and_density(catalog, built):
    steel, sink = _model(catalog, "table", material="steel")
    assert steel.material == "steel" and steel.friction == MATERIALS["steel"].friction
    assert steel.mass > built["table"].mass * 3.9  # wood → steel, capped at ×4
    rubber, _ = _model(catalog, "mat", material="rubber")
    assert rubber.friction == pytest.approx(0.9)
    glass, _ = _model(catalog, "table", material="glass")
    assert glass.color == MATERIALS["glass"].color  # no colour word: the material tints it
    wooden, _ = _model(catalog, "chair", material="wooden", color="red")
    assert wooden.material == "wood" and wooden.color == COLORS["red"]
    assert not sink.items


def test_unknown_noun_becomes_a_placeholder_with_a_warning(catalog):
    span = Span(start=2, end=6)
    model, sink = _model(catalog, "zorb", span=span)
    assert model.placeholder and model.how == "placeholder" and model.dims == (0.5, 0.5, 0.5)
    assert len(model.parts) == 1 and np.allclose(_size(model), (0.5, 0.5, 0.5))
    (diag,) = sink.warnings
    assert diag.span == span and diag.code == "unknown-noun"
    assert diag.message.startswith("unknown noun 'zorb': placed as a 0.5 m box")
    _, sink = _model(catalog, "sofx", span=span)
    assert "did you mean 'sofa'?" in sink.warnings[0].message
    small, _ = _model(catalog, "zorb", size="small")
    assert np.allclose(small.dims, (0.35,) * 3)


def test_models_are_cached_and_warn_once_per_object(catalog):
    sink = Sink()
    a = catalog.model_for("blorp", Attributes(), sink, Span(start=0, end=5))
    b = catalog.model_for("blorp", Attributes(), sink, Span(start=0, end=5))  # a second instance
    catalog.model_for("blorp", Attributes(), sink, Span(start=9, end=14))  # another object
    assert a is b and len(sink.warnings) == 2
    assert catalog.model_for("sofa", Attributes(), sink, None) is catalog.model_for("sofa", Attributes(), sink, None)


@pytest.mark.parametrize(
    "attrs, code",
    [
        ({"color": "zorbish"}, "unknown-color"),
        ({"size": "enormously"}, "unknown-size"),
        ({"material": "unobtainium"}, "unknown-material"),
        ({"model": "zorb"}, "unknown-model"),
        ({"dimensions": (1.0, 0.0, 1.0)}, "bad-dimensions"),
    ],
)
def test_unknown_attribute_words_warn_and_fall_back(catalog, built, attrs, code):
    model, sink = _model(catalog, "chair", span=Span(start=0, end=5), **attrs)
    assert [d.code for d in sink.warnings] == [code]
    assert model.kind.name == "chair" and model.dims == built["chair"].dims


def test_model_override_picks_another_kind(catalog):
    model, sink = _model(catalog, "thing", model="armchair")
    assert model.kind.name == "armchair" and not model.placeholder and not sink.items


def test_how_is_recorded(catalog):
    assert _model(catalog, "couch")[0].how == "synonym"
    assert _model(catalog, "garden table")[0].how == "hypernym"
    assert _model(catalog, "sofa")[0].kind.name == "sofa"


def test_word_tables():
    assert len(COLORS) >= 30 and size_factors("very small") == pytest.approx((0.7**1.5,) * 3)
    assert size_factors("purple") is None and color_rgb("light blue")[2] > COLORS["blue"][2]
    for word in (
        "wood",
        "metal",
        "steel",
        "glass",
        "plastic",
        "stone",
        "fabric",
        "leather",
        "ceramic",
        "rubber",
        "paper",
    ):
        assert material(word) is not None
    assert all(0 <= c <= 1 for rgb in COLORS.values() for c in rgb)


def test_load_catalog_reports_missing_asset_folders_and_stops():
    from avdt_compiler.diagnostics import CompileError

    sink = Sink()
    with pytest.raises(CompileError):
        load_catalog(("models/",), ["more/"], sink)
    assert [d.code for d in sink.errors] == ["asset-folder", "asset-folder"]
    assert sink.errors[0].message == "asset folder 'more/' not found"  # the scene's first, --assets last
    quiet = Sink()
    assert isinstance(load_catalog((), [], quiet), Catalog)
    assert not quiet.items


def test_abstract_nouns_become_placeholders_with_their_own_warning(catalog):
    model, sink = _model(catalog, "hope", span=Span(start=0, end=4))
    assert model.placeholder and model.how == "placeholder"
    (diag,) = sink.warnings
    assert (
        diag.code == "not-physical" and diag.message == "'hope' does not name a physical thing: placed as a 0.5 m box"
    )


def test_open_vocabulary_nouns_get_their_nearest_kind(catalog, built):
    model, sink = _model(catalog, "beagle")
    assert model.kind.name == "dog" and model.how == "hypernym" and not model.placeholder and not sink.items
    assert model.dims == built["dog"].dims


@pytest.mark.parametrize(
    "name", ["truck", "van", "monitor", "television", "laptop", "fence", "jar", "tray", "oldtimer", "sandbox"]
)
@pytest.mark.parametrize("dims", [(0.02, 0.02, 0.02), (3.0, 3.0, 3.0), (0.1, 2.0, 0.05)])
def test_odd_dimensions_still_give_exact_sound_meshes(catalog, name, dims):
    model, sink = _model(catalog, name, dimensions=dims)
    assert np.allclose(_size(model), dims, atol=1e-6) and not sink.items
    assert all(p.mesh.is_watertight and p.mesh.volume > 0 for p in model.parts)
    assert all(c.is_convex for c in model.collision) and model.mass > 0
