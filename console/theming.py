"""The console's themes: Textual themes defined as data, one TOML file each.

Apart from the app so that what a theme is, and where the files are found, reads on its own (and
packaging checks can find them without building the console).
"""

from __future__ import annotations

import tomllib
from pathlib import Path

from textual.theme import Theme


def _themes_dir() -> Path:
    """The theme files: ``themes/`` at the top of the checkout, ``console/themes/`` installed.

    Designers author the themes in a top-level data folder. A wheel carries it inside this package
    (pyproject.toml maps it there), so an installed ``graft`` finds it next to this module; a
    checkout or an editable install runs from the source tree, where it is one level up. (The robot
    side finds ``contracts/`` the same way, in robot/contract.py; the console does not import it.)
    """
    here = Path(__file__).resolve().parent
    installed = here / "themes"
    return installed if installed.is_dir() else here.parent / "themes"


THEMES_DIR = _themes_dir()


def load_themes(directory: Path = THEMES_DIR) -> list[Theme]:
    """Every theme defined as data in ``themes/*.toml``."""
    themes = []
    for path in sorted(directory.glob("*.toml")):
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
            themes.append(Theme(**data))
        except (OSError, tomllib.TOMLDecodeError, TypeError, ValueError):
            continue
    return themes
