"""The package's shape: imports flow one way, no module reaches into another's private names, the harness
imports no learned method, and every source file can be read in one sitting."""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("underactuated_env", "controllers", "training")
METHODS = ("training.cycle_clone", "training.imitation", "training.rl")
"""Packages of methods (trained policies and trainers): the harness may name them in the registry's strings,
never import them."""


def _modules() -> dict[str, Path]:
    found = {}
    for package in PACKAGES:
        for path in (ROOT / package).rglob("*.py"):
            parts = path.relative_to(ROOT).with_suffix("").parts
            found[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return found


MODULES = _modules()


def _owner(name: str) -> str | None:
    """The project module that ``name`` (a module or ``module.attribute``) lives in, if any."""
    while name and name not in MODULES:
        name = name.rpartition(".")[0]
    return name or None


def _imports(module: str) -> Iterator[tuple[str, str | None]]:
    """``(imported module, imported name or None)`` of every import in ``module``, at any depth (lazy ones too)."""
    path = MODULES[module]
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, None
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*up, base] if base else up)
            for alias in node.names:
                full = f"{base}.{alias.name}"
                yield (full, None) if full in MODULES else (base, alias.name)


def _graph() -> dict[str, set[str]]:
    graph: dict[str, set[str]] = {m: set() for m in MODULES}
    for module in MODULES:
        for target, _ in _imports(module):
            owner = _owner(target)
            # a package importing its own submodules is not a dependency of the floor above on the one below
            if owner and owner != module and not owner.startswith(module + "."):
                graph[module].add(owner)
    return graph


def _closure(graph: dict[str, set[str]], start: str) -> set[str]:
    seen, todo = set(), [start]
    while todo:
        module = todo.pop()
        if module not in seen:
            seen.add(module)
            todo.extend(graph[module])
    return seen


def test_no_import_cycle_lazy_imports_included() -> None:
    graph = _graph()
    cycles = sorted(m for m in graph for n in graph[m] if m in _closure(graph, n))
    assert not cycles, f"modules on an import cycle: {cycles}"


def test_no_private_name_is_imported_from_another_module() -> None:
    private = [
        f"{module} imports {name} from {target}"
        for module in MODULES
        for target, name in _imports(module)
        if name and name.startswith("_") and not name.startswith("__") and _owner(target) not in (None, module)
    ]
    assert not private


@pytest.mark.parametrize("command", ["evaluate", "leaderboard", "robustness", "stress", "min_time"])
def test_the_harness_imports_no_method(command: str) -> None:
    reached = _closure(_graph(), f"training.harness.{command}")
    leaks = sorted(m for m in reached if m.startswith(METHODS))
    assert not leaks, f"training.harness.{command} imports {leaks}"


def test_floors_import_only_the_floors_below() -> None:
    graph = _graph()
    env_up = sorted(
        m
        for m in graph
        if m.startswith("underactuated_env") and any(n.startswith(("controllers", "training")) for n in graph[m])
    )
    controllers_up = sorted(
        m for m in graph if m.startswith("controllers") and any(n.startswith("training") for n in graph[m])
    )
    assert not env_up and not controllers_up  # fmt: skip


def test_no_source_file_is_over_500_lines() -> None:
    sources = [*MODULES.values(), *(ROOT / "benchmarks").glob("*.py")]
    long = {str(p.relative_to(ROOT)): n for p in sources if (n := len(p.read_text().splitlines())) > 500}
    assert not long
