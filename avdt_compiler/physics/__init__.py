"""Stage physics: settle a Layout so that everything rests on what supports it (docs/architecture.md §9).

    settle(layout, sink) -> Layout        # the pipeline's entry point (MuJoCo)

The simulator sits behind the small `Settler` interface: `MujocoSettler` is the real one,
`NoPhysics` returns the layout as laid out (the CLI's `--no-physics` simply skips this stage).
MuJoCo is imported only when a scene is actually settled.
"""

from __future__ import annotations

from typing import Protocol

from ..diagnostics import Sink
from ..layout.poses import Layout


class Settler(Protocol):
    """A physics backend: a new Layout with every dynamic instance at rest."""

    def settle(self, layout: Layout, sink: Sink) -> Layout: ...


class MujocoSettler:
    """Settles with MuJoCo 4.0.1 (free joints, static ground, convex collision pieces)."""

    def settle(self, layout: Layout, sink: Sink) -> Layout:
        # (the module is not called `settle`: importing it would shadow this package's function)
        from .settler import settle_mujoco

        return settle_mujoco(layout, sink)


class NoPhysics:
    """Leaves every pose as laid out: for fast tests and for `--no-physics`-like callers."""

    def settle(self, layout: Layout, sink: Sink) -> Layout:
        return layout


def settle(layout: Layout, sink: Sink, settler: Settler | None = None) -> Layout:
    """Settle `layout` (MuJoCo unless another `settler` is given); the input is not changed."""
    return (settler or MujocoSettler()).settle(layout, sink)


__all__ = ["MujocoSettler", "NoPhysics", "Settler", "settle"]
