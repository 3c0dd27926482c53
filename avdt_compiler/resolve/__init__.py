"""Stage resolve: SceneIR → SceneGraph (instances, dependent → supporter edges, roots, components)."""

from .graph_builder import components_of, resolve, roots_of
from .graph import Edge, Instance, SceneGraph

__all__ = ["resolve", "roots_of", "components_of", "SceneGraph", "Instance", "Edge"]
