"""Tree exporters: one entry per format, so a format (BT.CPP XML) is one more entry.

Each exporter turns the tree document the gate returned (PyTrees JSON spec) into text with a file
suffix. The command palette offers "export: NAME" for every entry in :data:`EXPORTERS`.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robot.formats import btcpp_xml, json_spec


@dataclass(frozen=True)
class Exporter:
    name: str
    suffix: str
    render: Callable[[Any], str]
    description: str = ""


def _json(tree: Any) -> str:
    return json.dumps(tree, indent=2, ensure_ascii=False) + "\n"


def _xml(tree: Any) -> str:
    parsed, problems = json_spec.parse(tree)
    if parsed is None:
        raise ValueError("; ".join(p.message for p in problems[:3]) or "the tree could not be read")
    return btcpp_xml.dumps(parsed)


EXPORTERS: dict[str, Exporter] = {
    "JSON": Exporter("JSON", ".json", _json, "PyTrees JSON spec, as the gate normalized it"),
    "XML": Exporter("XML", ".xml", _xml, "BehaviorTree.CPP v4 XML (opens in Groot2)"),
}

#: The exporter for a robot's own tree format (what F3 writes).
NATIVE = {"json": "JSON", "xml": "XML"}


def export_tree(tree: Any, format: str, directory: Path, stem: str) -> Path:
    """Write ``tree`` in ``format`` to ``directory/stem<suffix>``; returns the path."""
    exporter = EXPORTERS[format]
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{stem}{exporter.suffix}"
    path.write_text(exporter.render(tree), encoding="utf-8")
    return path
