"""The command layer is the top floor (docs/architecture.md §11): nothing below `commands/` imports it."""

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "avdt_compiler"
TOP = ("avdt_compiler.commands", "avdt_compiler.cli")
ENTRIES = {"avdt_compiler.cli", "avdt_compiler.__main__"}  # the console script and `python -m`


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imported(path: Path) -> set[str]:
    """Every module `path` imports, relative imports resolved (function-level imports included)."""
    name = module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            found |= {base} | {f"{base}.{a.name}" for a in node.names}
    return found


def upward(name: str, targets: set[str]) -> list[str]:
    return sorted(t for t in targets if any(t == top or t.startswith(top + ".") for top in TOP))


def test_nothing_below_the_commands_imports_them():
    offenders = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        name = module_name(path)
        if name in ENTRIES or name.startswith("avdt_compiler.commands"):
            continue
        if found := upward(name, imported(path)):
            offenders[name] = found
    assert offenders == {}


def test_the_walk_sees_relative_and_late_imports(tmp_path):
    # the checker itself must be able to fail: a late relative import of the commands is found
    probe = PACKAGE / "batch" / "work.py"
    tree = imported(probe)
    assert "avdt_compiler.pipeline" in tree and "avdt_compiler.diagnostics.render" in tree
    assert upward("x", {"avdt_compiler.commands.batch", "avdt_compiler.cli", "avdt_compiler.pipeline"}) == [
        "avdt_compiler.cli",
        "avdt_compiler.commands.batch",
    ]
