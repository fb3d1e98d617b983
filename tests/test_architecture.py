"""The layering that docs/architecture.md states: common knows no role, worker no master,
and a problem's module reaches a role's side only when that role asks for it."""

from __future__ import annotations

import ast
import itertools

import pytest

from tests.conftest import ROOT

# Which of our packages each package may import (besides itself). Every layer may read the
# registry of problems; a problem's module holds each role's side of it.
ALLOWED = {
    "common": {"problems"},
    "worker": {"common", "problems"},
    "master": {"common", "worker", "problems"},
    "analysis": {"common", "worker", "master", "problems"},
    "problems": {"common", "worker", "master", "analysis"},
}
# The master reaches the worker only to evaluate in its own processes.
MASTER_USES_WORKER_IN = {"evaluators.py", "pool_process.py"}


def _our_imports(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                 else [node.module] if isinstance(node, ast.ImportFrom) and node.module
                 else [])
        for name in names:
            parts = name.split(".")
            if parts[0] == "snakebot" and len(parts) > 1 and parts[1] in ALLOWED:
                yield parts[1]


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_each_package_imports_only_the_layers_below_it(package):
    for path in sorted((ROOT / package).rglob("*.py")):
        for imported in _our_imports(path):
            if imported == package:
                continue
            assert imported in ALLOWED[package], f"{path.relative_to(ROOT)} imports {imported}"
            if package == "master" and imported == "worker":
                assert path.name in MASTER_USES_WORKER_IN, f"{path.relative_to(ROOT)}"


def _top_level_imports(path):
    """Our packages a module imports when it is imported (not inside its functions)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in tree.body:
        if isinstance(node, ast.ImportFrom) and node.module:
            parts = node.module.split(".")
            if parts[0] == "snakebot" and len(parts) > 1:
                yield parts[1]


def test_a_problem_module_loads_only_common_code_until_a_role_asks_for_its_side():
    modules = sorted((ROOT / "problems").glob("*.py"))
    assert {p.stem for p in modules} >= {"__init__", "base", "snakebot", "hexapod", "mjcf"}
    for path in modules:
        for imported in _top_level_imports(path):
            assert imported in ("common", "problems"), f"{path.relative_to(ROOT)} imports " \
                                                         f"{imported} when it is imported"


def test_no_master_module_starts_the_command_line():
    """A master starts its children through their roles' module entries (master/process.py,
    worker/process.py, common/router.py), never through the CLI's flags."""
    for path in sorted((ROOT / "master").rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, (ast.List, ast.Tuple)):
                words = [e.value for e in node.elts if isinstance(e, ast.Constant)]
                assert not any(a == "-m" and b == "snakebot" for a, b in itertools.pairwise(words)), \
                    f"{path.relative_to(ROOT)} builds a 'python -m snakebot' command line"
