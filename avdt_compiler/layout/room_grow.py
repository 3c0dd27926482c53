"""Stage layout: a room too small for what the text puts in it grows (DESIGN §13) — the layout is
redone in a room larger by a step per side, centred at the origin, at most twice the size, with a
warning that says so."""

from __future__ import annotations

from dataclasses import replace

from ..diagnostics import Sink
from .room import MAX_GROWTH, RoomFrame


def grown_layout(make_engine, frame: RoomFrame, sink: Sink, step: float):
    """`make_engine(frame, sink).run()` in `frame`, or in the smallest grown frame where every
    instance found a spot inside; the warnings of the tries that were given up are dropped."""
    scale = 1.0
    while True:
        trial = replace(frame, dims=(frame.W * scale, frame.D * scale, frame.H), openings=[], grown=scale > 1.0)
        local = Sink(sink.source)
        engine = make_engine(trial, local)
        layout = engine.run()
        if not engine.overflow or scale >= MAX_GROWTH - 1e-9:
            break
        scale = min(MAX_GROWTH, scale * step)
    if scale > 1.0:
        msg = (f"the {frame.noun} ({frame.W:g} m × {frame.D:g} m) is too small for what the text puts in it; "
               f"it grew to {trial.W:.2f} m × {trial.D:.2f} m")
        if engine.overflow:
            msg += f" and still holds not everything ({len(engine.overflow)} instance(s) stand outside it)"
        room = getattr(engine.graph, "room", None)
        sink.warning(msg, getattr(room, "source", None), code="layout-room-grown")
    sink.items.extend(local.items)
    return layout
