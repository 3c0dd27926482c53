"""English front end (paper §3, docs/architecture.md §6): `extract(source, sink, registry) -> SceneIR`.

spaCy is imported only when `extract` runs, so importing this package stays light.
"""

from .extract import extract

__all__ = ["extract"]
