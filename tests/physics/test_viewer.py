"""Stage physics: `avdtc view` opens MuJoCo's viewer on the settled scene, or says why it cannot."""

from __future__ import annotations

import argparse

import numpy as np

from avdt_compiler.commands.view import view as view_command
from avdt_compiler.diagnostics import Sink
from avdt_compiler.physics import settle
from avdt_compiler.physics.viewer import view_layout

from layout_fixtures import kitchen_layout


def args(path: str, no_physics: bool = False) -> argparse.Namespace:
    return argparse.Namespace(input=path, from_=None, seed=None, no_physics=no_physics)


def test_without_a_display_it_says_so_and_exits_1(monkeypatch, capsys, tmp_path):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    (tmp_path / "k.txt").write_text("A bowl is on the table.\n")
    assert view_command(args(str(tmp_path / "k.txt"))) == 1
    err = capsys.readouterr().err
    assert "no display" in err and "--emit png" in err


def test_the_viewer_gets_the_settled_dressed_model():
    layout = settle(kitchen_layout(gap=0.02), Sink())
    seen = {}

    def fake_launch(model, data):
        seen["model"], seen["data"] = model, data

    assert view_layout(layout, launch=fake_launch) == 0
    model, data = seen["model"], seen["data"]
    assert model.body("bowl_1").id > 0 and model.ncam == 1 and model.vis.global_.cameraid == 0
    assert np.allclose(data.xpos[model.body("bowl_1").id], layout.by_key()["bowl#1"].position, atol=1e-5)


def test_a_window_that_cannot_open_is_an_error_not_a_traceback(capsys):
    def broken(model, data):
        raise RuntimeError("GLFW: failed to create window")

    assert view_layout(kitchen_layout(), launch=broken) == 1
    assert "could not open a window" in capsys.readouterr().err


def test_view_compiles_the_input_through_the_pipeline(monkeypatch, tmp_path):
    monkeypatch.setenv("DISPLAY", ":99")
    seen = []
    monkeypatch.setattr("avdt_compiler.physics.viewer.view_layout", lambda layout: seen.append(layout) or 0)
    (tmp_path / "k.txt").write_text("On the table stands a bowl and in the bowl lie 3 apples.\n")
    assert view_command(args(str(tmp_path / "k.txt"))) == 0
    assert seen and seen[0].settled and any(p.instance.noun == "apple" for p in seen[0].placed)
