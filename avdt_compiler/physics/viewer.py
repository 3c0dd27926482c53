"""Stage physics: MuJoCo's interactive viewer on the settled scene (`avdtc view FILE`, docs/architecture.md §11).

The paper's interactive stage: fly around, double-click an object and drag it with Ctrl + the
mouse; the simulation runs live. The scene is compiled like any other input (English or `.scene`),
settled unless `--no-physics`, dressed like the MJCF output, and opened in a window. Without a
display there is no window to open: the command says so and exits 1.
"""

from __future__ import annotations

import os
import sys


def has_display() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def prepare_window_backend() -> None:
    """The viewer draws in a GLFW window (called before anything imports mujoco)."""
    from .mujoco_setup import choose_gl_backend

    choose_gl_backend(window=True)


def compile_for_view(name: str, data: bytes, language: str, options):
    """Compile an input for the viewer: a `pipeline.Compiled` whose `layout` is the (settled) stage;
    it is None when the compile failed, and the diagnostics say why."""
    from ..pipeline import compile_text

    return compile_text(name, data, language, [], options, layout=True)


def view_layout(layout, launch=None) -> int:
    """Open `launch(model, data)` (default: mujoco.viewer.launch, which blocks until the window
    closes) on the dressed model of `layout`; it opens looking through the "front" camera."""
    from ..export.mjcf import build_mjcf_spec
    from .mujoco_setup import load_mujoco

    mujoco = load_mujoco()
    model = build_mjcf_spec(layout).spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    if launch is None:
        import mujoco.viewer

        launch = mujoco.viewer.launch
    try:
        launch(model, data)
    except (Exception, SystemExit) as exc:  # GLFW could not open a window (mujoco's viewer exits then)
        why = (
            f": {exc}"
            if str(exc) and not isinstance(exc, SystemExit)
            else f" on display {os.environ.get('DISPLAY') or os.environ.get('WAYLAND_DISPLAY')}"
        )
        print(f"avdtc view: error: the viewer could not open a window{why}", file=sys.stderr)
        return 1
    return 0
