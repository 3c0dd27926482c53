"""Stage layout: a room too small for what the text puts in it grows (docs/architecture.md §13) — the layout is
redone in a room larger by a step per side, centred at the origin, at most twice the size, with a
warning that says so. Too small means: something found no spot inside at all, or something that
only asks for a wall or a corner found none free there ("two beds against the back wall")."""

from __future__ import annotations

from dataclasses import replace

from ..diagnostics import Sink
from .room import MAX_GROWTH, WALL_AXES, RoomFrame, along_axis


def grown_layout(make_engine, frame: RoomFrame, sink: Sink, step: float):
    """`make_engine(frame, sink).run()` in `frame`, or in the smallest grown frame where every
    instance found a spot inside; the warnings of the tries that were given up are dropped."""
    scale = [1.0, 1.0]
    while True:
        trial = replace(
            frame, dims=(frame.W * scale[0], frame.D * scale[1], frame.H), openings=[], grown=max(scale) > 1.0
        )
        local = Sink(sink.source)
        engine = make_engine(trial, local)
        layout = engine.run()
        axes = _short_axes(engine)
        if not axes or all(scale[a] >= MAX_GROWTH - 1e-9 for a in axes):
            break
        for a in axes:
            scale[a] = min(MAX_GROWTH, scale[a] * step)
    if max(scale) > 1.0:
        msg = (
            f"the {frame.noun} ({frame.W:g} m × {frame.D:g} m) is too small for what the text puts in it; "
            f"it grew to {trial.W:.2f} m × {trial.D:.2f} m"
        )
        if engine.overflow:
            msg += f" and still holds not everything ({len(engine.overflow)} instance(s) stand outside it)"
        room = getattr(engine.graph, "room", None)
        sink.warning(msg, getattr(room, "source", None), code="layout-room-grown")
    sink.items.extend(local.items)
    return layout


def _short_axes(engine) -> set[int]:
    """The axes along which the room is too short: a wall that had no room runs along its axis
    (two beds against the back wall need a wider room); anything else grows both."""
    if engine.overflow:
        return {0, 1}
    axes: set[int] = set(engine.short_axes)  # a between with both ends at one wall, no room between
    for key in engine.cramped:
        for e in engine.items[key].edges:
            for s in e.supporters:
                axes |= {along_axis(s)} if s in WALL_AXES else {0, 1}
    return axes
