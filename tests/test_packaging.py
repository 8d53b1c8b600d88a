"""A wheel built from this checkout carries everything an installed ``graft`` reads at run time.

Development uses the editable install, which runs from the source tree: there ``contracts/`` and
``themes/`` are top-level folders beside the packages. A regular install has only what the wheel
carries. So this builds the wheel, checks what it lists, unpacks it outside the checkout and runs
the unpacked copy, with the venv's dependencies but without the editable install's import hook
(which would quietly serve from the checkout whatever the wheel lacks).
"""

from __future__ import annotations

import configparser
import json
import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("graft", "robot", "console")


def _not_source(directory: str, names: list[str]) -> set[str]:
    """What the build must not see: VCS data, venvs, caches and earlier build output."""
    skip = {n for n in names if n == "__pycache__" or n.endswith(".egg-info")}
    if Path(directory) == ROOT:
        skip |= {n for n in names if n.startswith(".") or n in ("build", "dist") or (ROOT / n / "pyvenv.cfg").exists()}
    return skip


@pytest.fixture(scope="module")
def work(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("packaging")


@pytest.fixture(scope="module")
def wheel(work: Path) -> Path:
    """The wheel, built from a copy of the checkout.

    pip builds a local project in place, so building the checkout itself would leave ``build/`` and
    ``*.egg-info`` in it, and a stale ``build/lib`` would leak deleted files into later wheels. No
    build isolation: the build uses this venv's setuptools and wheel (the ``test`` extra), and
    ``--check-build-dependencies`` fails if they do not satisfy ``[build-system] requires``.
    """
    source = work / "source"
    shutil.copytree(ROOT, source, ignore=_not_source)
    dist = work / "dist"
    done = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--check-build-dependencies",
         "--disable-pip-version-check", "--no-input", "-w", str(dist), str(source)],
        capture_output=True, text=True, timeout=180)
    assert done.returncode == 0, done.stdout + done.stderr
    [built] = dist.glob("graft-*.whl")
    return built


@pytest.fixture(scope="module")
def unpacked(wheel: Path, work: Path) -> Path:
    """The wheel's contents, laid out as an installer would put them in site-packages."""
    site = work / "site"
    with zipfile.ZipFile(wheel) as archive:
        archive.extractall(site)
    return site


def _run(site: Path, cwd: Path, *args: str) -> subprocess.CompletedProcess[str]:
    """Run the venv's python on the unpacked copy, from ``cwd``.

    ``-S`` skips the ``site`` module, so no ``.pth`` file runs: the editable install's meta-path
    finder, which maps ``robot``/``console``/``graft`` (and any submodule missing elsewhere) to the
    checkout, is never installed. The venv's site-packages are then only a plain path entry for
    the dependencies, after the unpacked copy.
    """
    deps = dict.fromkeys([sysconfig.get_path("purelib"), sysconfig.get_path("platlib")])
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(site), *deps]),
           "GRAFT_CONFIG_DIR": str(cwd / "config"), "GRAFT_DATA_DIR": str(cwd / "data")}
    env.pop("PYTHONHOME", None)
    return subprocess.run([sys.executable, "-S", *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=120)


def test_wheel_lists_the_runtime_data(wheel: Path) -> None:
    names = set(zipfile.ZipFile(wheel).namelist())
    # The folders as they are in the checkout, and where the installed code looks for them.
    expected = {f"robot/contracts/{p.relative_to(ROOT / 'contracts').as_posix()}"
                for p in (ROOT / "contracts").rglob("*.yaml")}
    expected |= {f"console/themes/{p.name}" for p in (ROOT / "themes").glob("*.toml")}
    expected |= {p.relative_to(ROOT).as_posix() for p in (ROOT / "console" / "styles").glob("*.tcss")}
    expected |= {p.relative_to(ROOT).as_posix() for p in (ROOT / "console" / "agent").glob("*.yaml")}
    expected |= {p.relative_to(ROOT).as_posix() for p in (ROOT / "robot" / "server").glob("*.yaml")}
    assert {"robot/contracts/pyrobosim/contract.yaml", "robot/contracts/pyrobosim/skills.yaml",
            "robot/contracts/panther/contract.yaml", "robot/contracts/panther/world.yaml",
            "robot/contracts/panther/scenarios/quiet.yaml", "console/themes/graft-dark.toml",
            "console/themes/graft-light.toml", "console/styles/app.tcss", "console/agent/prompts.yaml",
            "robot/server/prompts.yaml"} <= expected
    assert sorted(expected - names) == []


def test_wheel_has_every_module_and_nothing_at_the_top_but_the_packages(wheel: Path) -> None:
    """``packages`` in pyproject.toml is a list; a package directory left out of it fails here."""
    names = set(zipfile.ZipFile(wheel).namelist())
    modules = {p.relative_to(ROOT).as_posix() for package in PACKAGES for p in (ROOT / package).rglob("*.py")
               if "__pycache__" not in p.parts}
    assert sorted(modules - names) == []
    top = {name.split("/", 1)[0] for name in names}
    assert {t for t in top if not t.endswith(".dist-info")} == set(PACKAGES)


PROBE = """
import json, sys
from pathlib import Path
from robot.contract import CONTRACTS_DIR, available_robots, load_contract
from robot.backends.panther import DEFAULT_WORLD, SCENARIO_DIR, PantherBackend, Scenario, scenario_names
from console.app import GraftApp
from console.theming import THEMES_DIR, load_themes
from console.settings import Settings
from robot.server.app import PROMPTS_FILE, load_prompts
from textual.css.stylesheet import Stylesheet

contracts = {name: sorted(load_contract(name).skills) for name in available_robots()}
panther = PantherBackend()
scenarios = [Scenario.load(SCENARIO_DIR / f"{name}.yaml", panther.world).name for name in scenario_names()]
app = GraftApp(settings=Settings(), replay=[], write_log=False, remember=False)
styles = Stylesheet(variables=app.get_css_variables())
styles.read_all(app.css_path)
styles.parse()
ours = ("robot", "console", "graft")
print(json.dumps({
    "contracts_dir": str(CONTRACTS_DIR), "themes_dir": str(THEMES_DIR), "world": str(DEFAULT_WORLD),
    "css": [str(p) for p in app.css_path], "rules": len(styles.rules),
    "contracts": contracts, "scenarios": scenarios, "themes": [t.name for t in load_themes()],
    "prompts_file": str(PROMPTS_FILE), "prompts": sorted(load_prompts()),
    "modules": sorted({m.__file__ for n, m in list(sys.modules.items())
                       if n.split(".")[0] in ours and getattr(m, "__file__", None)}),
    "finders": [getattr(f, "__name__", type(f).__name__) for f in sys.meta_path],
}))
"""


def test_unpacked_wheel_loads_contracts_themes_and_styles(unpacked: Path, work: Path) -> None:
    elsewhere = work / "probe"
    elsewhere.mkdir()
    done = _run(unpacked, elsewhere, "-c", PROBE)
    assert done.returncode == 0, done.stderr
    found = json.loads(done.stdout)
    assert found["modules"] and all(Path(f).is_relative_to(unpacked) for f in found["modules"]), found["modules"]
    assert not any("Editable" in name for name in found["finders"]), found["finders"]
    assert Path(found["contracts_dir"]) == unpacked / "robot" / "contracts"
    assert Path(found["themes_dir"]) == unpacked / "console" / "themes"
    assert Path(found["world"]) == unpacked / "robot" / "contracts" / "panther" / "world.yaml"
    assert [Path(p) for p in found["css"]] == [unpacked / "console" / "styles" / "app.tcss"] and found["rules"] > 0
    assert sorted(found["contracts"]) == ["panther", "pyrobosim"]
    assert "navigate" in found["contracts"]["pyrobosim"] and "Navigate" in found["contracts"]["panther"]
    assert found["scenarios"] == sorted(p.stem for p in (ROOT / "contracts" / "panther" / "scenarios").glob("*.yaml"))
    assert {"graft-dark", "graft-light"} <= set(found["themes"])
    assert Path(found["prompts_file"]) == unpacked / "robot" / "server" / "prompts.yaml"
    assert found["prompts"] == ["synthesize_bt"]


@pytest.mark.parametrize(("robot", "example"), [("pyrobosim", "pyrobosim/search_pick_return.json"),
                                                ("panther", "panther/panther_nav_01.xml")])
def test_unpacked_wheel_runs_graft_validate(unpacked: Path, work: Path, robot: str, example: str) -> None:
    """The ``graft`` console script as the wheel declares it, on an example tree, from outside the checkout."""
    [dist_info] = unpacked.glob("graft-*.dist-info")
    entry = configparser.ConfigParser()
    entry.read(dist_info / "entry_points.txt", encoding="utf-8")
    module, func = entry["console_scripts"]["graft"].split(":")
    script = (f"import sys\nfrom {module} import {func} as entry\ncode = entry()\n"
              "import robot.cli\nprint(robot.cli.__file__, file=sys.stderr)\nsys.exit(code)\n")
    elsewhere = work / f"validate-{robot}"
    elsewhere.mkdir()
    tree = elsewhere / Path(example).name  # the example, copied: nothing is read from the checkout
    shutil.copyfile(ROOT / "examples" / example, tree)
    done = _run(unpacked, elsewhere, "-c", script, "validate", tree.name, "--robot", robot, "--json")
    assert done.returncode == 0, done.stdout + done.stderr
    [record] = json.loads(done.stdout)
    assert record["valid"] and record["errors"] == [], record
    assert Path(done.stderr.strip().splitlines()[-1]) == unpacked / "robot" / "cli.py"
