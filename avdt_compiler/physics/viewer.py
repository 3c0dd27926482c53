"""Stage physics: `avdtc view FILE` — MuJoCo's interactive viewer on the settled scene (DESIGN §11).

The paper's interactive stage: fly around, double-click an object and drag it with Ctrl + the
mouse; the simulation runs live. The scene is compiled like any other input (English or `.scene`),
settled unless `--no-physics`, dressed like the MJCF output, and opened in a window. Without a
display there is no window to open: the command says so and exits 1.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path


def has_display() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def view_command(args) -> int:
    """Compile `args.input` and open the viewer on it; 0 when the window closes, 1 on an input
    error or when no display is available."""
    from ..cli import UsageError

    if args.input != "-" and not Path(args.input).is_file():  # a usage error (exit 2) comes first
        raise UsageError(f"{args.input}: no such file")
    if not has_display():
        print("avdtc view: error: no display (neither DISPLAY nor WAYLAND_DISPLAY is set), so the interactive "
              "viewer cannot open a window; use `avdtc FILE --emit png` for a picture or `--emit mjcf` to open "
              "the scene in MuJoCo elsewhere", file=sys.stderr)
        return 1
    if "mujoco" not in sys.modules:  # the viewer draws with GLFW; MUJOCO_GL is read once, at import
        os.environ["MUJOCO_GL"] = "glfw"
    layout = compile_for_view(args)
    if layout is None:
        return 1
    return view_layout(layout)


def compile_for_view(args):
    """The (settled) Layout of `args.input`, or None after printing the diagnostics of a failure."""
    # cli and pipeline import this module's package lazily; importing them here avoids a cycle.
    from ..cli import Reporter, language_of, read_source
    from ..diagnostics import CompileError
    from ..options import Options
    from ..pipeline import Context, to_ir, to_layout

    rep = Reporter(json_lines=False, werror=False)
    source = read_source(args.input, rep.sink)
    if source is None:
        rep.flush()
        return None
    sink = rep.sink(source)
    ctx = Context(options=Options(seed=args.seed, physics=not args.no_physics))
    try:
        ir = to_ir(source, language_of(args.input, args.from_), sink, ctx)
        layout = to_layout(ir, sink, ctx)
    except CompileError:
        rep.flush()
        return None
    rep.flush()
    return layout


def view_layout(layout, launch=None) -> int:
    """Open `launch(model, data)` (default: mujoco.viewer.launch, which blocks until the window
    closes) on the dressed model of `layout`; it opens looking through the "front" camera."""
    from ..export.mjcf import build_mjcf_spec
    from .engine import load_mujoco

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
        why = f": {exc}" if str(exc) and not isinstance(exc, SystemExit) else f" on display {os.environ.get('DISPLAY') or os.environ.get('WAYLAND_DISPLAY')}"
        print(f"avdtc view: error: the viewer could not open a window{why}", file=sys.stderr)
        return 1
    return 0
