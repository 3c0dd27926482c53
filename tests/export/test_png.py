"""Stage export: the PNG preview is a real picture of the scene at the requested size."""

from __future__ import annotations

import io

import numpy as np
import pytest

from avdt_compiler.diagnostics import Sink
from avdt_compiler.export.png import export_png
from avdt_compiler.options import Options
from avdt_compiler.physics import settle

from layout_fixtures import kitchen_layout


@pytest.fixture(scope="module")
def layout():
    return settle(kitchen_layout(), Sink())


@pytest.fixture(scope="module")
def png(layout):
    return export_png(layout, {}, Options())


def pixels(data: bytes) -> np.ndarray:
    from PIL import Image

    image = Image.open(io.BytesIO(data))
    assert image.format == "PNG" and image.mode == "RGB"
    return np.asarray(image)


def test_default_size_is_1280_by_720(png):
    assert pixels(png).shape == (720, 1280, 3)


def test_it_is_a_picture_not_a_blank(png):
    rgb = pixels(png).reshape(-1, 3).astype(int)
    packed = (rgb[:, 0] << 16) | (rgb[:, 1] << 8) | rgb[:, 2]
    assert len(np.unique(packed)) > 500  # shading, shadows, checker, sky
    red = (rgb[:, 0] > 120) & (rgb[:, 1] < 70) & (rgb[:, 2] < 70)  # apples and the red lamp
    brown = (rgb[:, 0] > rgb[:, 1] + 30) & (rgb[:, 1] > rgb[:, 2] + 20)  # the wooden table and chair
    assert red.sum() > 200 and brown.sum() > 20000


def test_the_camera_frames_the_scene(png):
    """The objects are in the middle of the frame, not cut off: the frame's rim is sky or ground."""
    rgb = pixels(png).astype(int)
    brown = (rgb[..., 0] > rgb[..., 1] + 30) & (rgb[..., 1] > rgb[..., 2] + 20)
    rows, cols = np.nonzero(brown)
    assert 0.3 * 1280 < cols.mean() < 0.7 * 1280 and 0.3 * 720 < rows.mean() < 0.9 * 720
    assert not brown[:, :8].any() and not brown[:, -8:].any() and not brown[:8].any()


def test_size_option_and_deterministic_bytes(layout):
    small = export_png(layout, {}, Options(image_size=(320, 200)))
    assert pixels(small).shape == (200, 320, 3)
    assert export_png(layout, {"seed": 1}, Options(image_size=(320, 200))) == small


def test_a_kept_render_context_draws_what_a_fresh_one_draws(layout):
    """The renderer is kept from one picture to the next with the same meshes: the pixels of a
    changed stage (things moved, so the shadow's clip changed) are those of a fresh renderer."""
    from dataclasses import replace

    from avdt_compiler.export.png import _Context

    moved = replace(layout, placed=list(layout.placed))
    x, y, z = layout.placed[-1].position
    moved.placed[-1] = replace(layout.placed[-1], position=(x + 0.8, y - 0.5, z))  # the chair, away
    export_png(layout, {}, Options(image_size=(320, 200)))
    kept = export_png(moved, {}, Options(image_size=(320, 200)))
    assert _Context.render is not None
    _Context.forget()
    assert export_png(moved, {}, Options(image_size=(320, 200))) == kept
    assert kept != export_png(layout, {}, Options(image_size=(320, 200)))


def test_the_png_is_a_valid_file_pillow_reads_back_exactly():
    from avdt_compiler.export.png import encode_png

    rng = np.random.default_rng(3)
    rgb = rng.integers(0, 256, size=(37, 53, 3), dtype=np.uint8)
    assert np.array_equal(pixels(encode_png(rgb)), rgb)
