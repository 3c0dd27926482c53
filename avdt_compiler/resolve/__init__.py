"""Stage resolve: SceneIR → SceneGraph (instances, dependent → supporter edges, roots, components)."""

from .graph import Edge, Instance, SceneGraph
from .graph_builder import components_of, resolve, roots_of

__all__ = ["resolve", "roots_of", "components_of", "SceneGraph", "Instance", "Edge"]
