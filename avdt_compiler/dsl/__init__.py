"""Stage dsl: the `.scene` language — `parse` (text → SceneIR), `check` (semantic errors), `format` (canonical text).

    .scene text ──parse──▶ SceneIR ──check──▶ (diagnostics)      SceneIR ──format──▶ .scene text

The grammar is `grammar/scene.lark`; relation names come from the registry, not the grammar.
"""

from ..cycles import find_cycles
from .builder import parse
from .checker import check, check_catalog, check_nouns, check_values
from .printer import format
from .values import fresh_id, implicit_noun

__all__ = [
    "parse",
    "check",
    "check_catalog",
    "check_nouns",
    "check_values",
    "format",
    "find_cycles",
    "fresh_id",
    "implicit_noun",
]
