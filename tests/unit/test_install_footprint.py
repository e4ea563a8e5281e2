"""The runtime install: every third-party package the package imports is declared, and no test
or lint tool is (issue #24, part 7). Reference: the imports in the sources and the
distributions that provide them (``importlib.metadata``), not a list kept by hand."""

from __future__ import annotations

import ast
import re
import sys
import tomllib
from importlib.metadata import packages_distributions
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
#: Tools of the test and lint extras, which the runtime install must not pull.
TOOLS = {"pytest", "pytest-xdist", "hypothesis", "ruff", "mypy", "import-linter", "moordyn",
         "moorpy", "jsonschema", "mhkit", "statsmodels", "scikit-learn", "pytest-benchmark"}


def _name(requirement: str) -> str:
    return re.split(r"[\[<>=!~; ]", requirement, maxsplit=1)[0].lower().replace("_", "-")


def _imported_top_levels() -> set[str]:
    names: set[str] = set()
    for f in (ROOT / "src" / "tetherdyn").rglob("*.py"):
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                names.update(a.name.split(".")[0] for a in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names.add(node.module.split(".")[0])
    return {n for n in names if n not in sys.stdlib_module_names and n != "tetherdyn"}


def test_every_imported_package_is_declared() -> None:
    runtime = {_name(r) for r in PROJECT["dependencies"]}
    # a feature's own extra (``bem``: capytaine, imported only by that feature) may hold an
    # import; the test, lint and dev extras are tools and may not
    tools = {"test", "lint", "dev"}
    optional = {_name(r) for name, extra in PROJECT["optional-dependencies"].items()
                if name not in tools for r in extra}
    dists = packages_distributions()
    undeclared = {}
    for mod in _imported_top_levels():
        provided = {d.lower().replace("_", "-") for d in dists.get(mod, [mod])}
        if not provided & (runtime | optional):
            undeclared[mod] = sorted(provided)
    assert not undeclared, f"imported but not declared in pyproject.toml: {undeclared}"


def test_runtime_install_pulls_no_test_or_lint_tool() -> None:
    runtime = {_name(r) for r in PROJECT["dependencies"]}
    assert not runtime & TOOLS, sorted(runtime & TOOLS)
    lint = {_name(r) for r in PROJECT["optional-dependencies"]["lint"]}
    test = {_name(r) for r in PROJECT["optional-dependencies"]["test"]}
    # the quick start installs "test"; the lint gates have their own extra
    assert not lint & test and {"ruff", "mypy", "import-linter"} <= lint
