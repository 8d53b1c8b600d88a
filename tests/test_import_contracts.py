"""The import contracts are an allow-list: an import the layout forbids fails ``lint-imports``.

Each case copies the three packages and pyproject.toml, adds one forbidden import to a copy, and
runs ``lint-imports`` on the copy: the contract that forbids it must break (and only the copy is
touched)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
LINT = Path(sys.executable).with_name("lint-imports")
ALLOW_LIST = "The console reaches the robot only through MCP"
HEADLESS = "No Textual outside the console's UI"


def lint(tree: Path) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(tree)}
    return subprocess.run([str(LINT)], cwd=tree, env=env, capture_output=True, text=True, timeout=120)


def copy_of_the_checkout(tmp_path: Path) -> Path:
    tree = tmp_path / "checkout"
    for package in ("console", "robot", "graft"):
        shutil.copytree(ROOT / package, tree / package, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "pyproject.toml", tree / "pyproject.toml")
    return tree


@pytest.mark.skipif(not LINT.exists(), reason="lint-imports is not installed beside this Python")
@pytest.mark.parametrize(("module", "line", "contract"), [
    ("console/contract_view.py", "import robot.world", ALLOW_LIST),
    ("console/export.py", "from robot.btcpp_contract import bind", ALLOW_LIST),
    ("console/summary.py", "from robot import contract", ALLOW_LIST),
    ("console/replay.py", "import textual.app", HEADLESS),
    ("console/cli.py", "from console.widgets.world import WorldPanel", HEADLESS),
])
def test_a_forbidden_import_fails_lint_imports(tmp_path: Path, module: str, line: str, contract: str) -> None:
    tree = copy_of_the_checkout(tmp_path)
    path = tree / module
    path.write_text(path.read_text(encoding="utf-8") + f"\n{line}  # noqa: E402\n", encoding="utf-8")
    done = lint(tree)
    assert done.returncode != 0, done.stdout
    _, _, broken = done.stdout.partition("Broken contracts")
    assert contract in broken and module.removesuffix(".py").replace("/", ".") + " -> " in broken, done.stdout
