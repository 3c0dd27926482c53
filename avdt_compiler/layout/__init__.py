"""Stage layout: SceneGraph → Layout — collision-free placement per relation (paper §4, docs/architecture.md §5, §7).

This package module stays light (the relation library imports `layout.predicates` while the
registry loads): the engine, numpy and trimesh load when `lay_out` is first called.
"""

from __future__ import annotations


def lay_out(graph, catalog, seed: int, sink, registry):
    """Place every instance of `graph` (see `layout.engine`)."""
    from .scene_layout import lay_out as _lay_out

    return _lay_out(graph, catalog, seed, sink, registry)


__all__ = ["lay_out"]
