"""Standard library of spatial relations (docs/architecture.md §5), one small module per relation.

Each module exposes `RELATION`, a `RelationSpec`, and is registered through the
`avdtc.relations` entry-point group in pyproject.toml, the same path a third-party package uses.
Modules import nothing heavy at module level.
"""
