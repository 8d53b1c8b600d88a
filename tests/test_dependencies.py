"""Every third-party package that robot/, console/ or graft/ imports is declared in pyproject.toml.

A package that arrives only as another's dependency (anyio through mcp, numpy through pyrobosim)
works until that other package drops or bounds it differently; declaring what the code imports keeps
an install from resolving to versions the code was never run with.
"""

from __future__ import annotations

import ast
import importlib.metadata
import re
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("robot", "console", "graft")
#: Extras an install may choose (the code that imports them says so when they are missing).
OPTIONAL_EXTRAS = ("ray",)


def _canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def _requirement_name(requirement: str) -> str:
    match = re.match(r"[A-Za-z0-9][A-Za-z0-9._-]*", requirement.strip())
    assert match, requirement
    return _canonical(match.group(0))


def declared() -> set[str]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    names = {_requirement_name(r) for r in project["dependencies"]}
    for extra in OPTIONAL_EXTRAS:
        names |= {_requirement_name(r) for r in project["optional-dependencies"][extra]}
    return names


def imported_modules() -> dict[str, set[str]]:
    """Top-level module name -> the files that import it (absolute imports, stdlib and our own left out)."""
    found: dict[str, set[str]] = {}
    for package in PACKAGES:
        for path in (ROOT / package).rglob("*.py"):
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
                if isinstance(node, ast.Import):
                    names = [alias.name for alias in node.names]
                elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                    names = [node.module]
                else:
                    continue
                for name in names:
                    top = name.partition(".")[0]
                    if top not in sys.stdlib_module_names and top not in PACKAGES:
                        found.setdefault(top, set()).add(str(path.relative_to(ROOT)))
    return found


def test_every_imported_package_is_declared() -> None:
    distributions = importlib.metadata.packages_distributions()
    wanted = declared()
    undeclared = {}
    for module, files in sorted(imported_modules().items()):
        owners = {_canonical(d) for d in distributions.get(module, [])}
        assert owners, f"{module} (imported by {sorted(files)}) is not installed, so its distribution is unknown"
        if not owners & wanted:
            undeclared[module] = (sorted(owners), sorted(files)[:3])
    assert not undeclared, f"imported but not declared in pyproject.toml: {undeclared}"


def test_the_check_sees_the_imports_it_is_about() -> None:
    modules = imported_modules()
    assert {"anyio", "starlette", "uvicorn", "httpx", "numpy", "mcp_types", "textual", "pydantic_settings"} <= set(modules)


def test_the_console_snapshots_are_pinned_to_the_textual_they_were_made_with() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    [textual] = [r for r in project["dependencies"] if _requirement_name(r) == "textual"]
    assert "<9" in textual and ">=8" in textual, textual
    assert importlib.metadata.version("textual").split(".")[0] == "8"
