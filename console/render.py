"""How a tree node reads on one line, shared by the CLI (rich) and the console's tree view."""

from __future__ import annotations

from typing import Any

from rich.text import Text
from rich.tree import Tree as RichTree

from robot.formats import json_spec
from robot.ir import Action, Composite, Condition, Decorator, Node, Tree
from robot.text import printable, unsafe_character

#: Status -> rich style, the same palette the console's theme variables use.
STATUS_STYLES = {"IDLE": "dim", "RUNNING": "bold yellow", "SUCCESS": "bold green", "FAILURE": "bold red"}
STATUS_MARKS = {"IDLE": "·", "RUNNING": "▶", "SUCCESS": "✔", "FAILURE": "✘"}


def parse_tree(doc: dict[str, Any] | str) -> Tree | None:
    """A tree the robot returned (normalized JSON spec) as IR, for display only."""
    tree, _ = json_spec.parse(doc)
    return tree


def plain(text: Any) -> Text:
    """Text from a robot or a model as a rich Text: never read as markup, and any control or format
    character shown as its escape (``\x1b``), never passed to the terminal."""
    if isinstance(text, Text):  # built here: its own line breaks are layout, kept
        if unsafe_character(text.plain.replace("\n", "")) is None:
            return text
        return Text("\n").join(line if unsafe_character(line.plain) is None else Text(printable(line.plain), style=line.style)
                                for line in text.split("\n"))
    return Text(printable(text))


def node_label(node: Node) -> str:
    """'action navigate target_location=pantry' — type, skill and parameters, as the operator reads
    them; always printable (the gate refuses control characters, older logs may still hold them)."""
    return printable(_node_label(node))


def _node_label(node: Node) -> str:
    if isinstance(node, Action):
        params = " ".join(f"{k}={_short(p.value if p.source == 'literal' else '{' + str(p.key) + '}')}"
                          for k, p in node.params.items())
        name = f" “{node.name}”" if node.name and node.name not in (node.skill,) else ""
        return f"{node.skill} {params}".rstrip() + name
    if isinstance(node, Condition):
        value = "" if node.comparison == "truthy" else f" {node.value!r}"
        return f"condition {node.key} {node.comparison}{value}"
    if isinstance(node, Decorator):
        fields = " ".join(f"{k}={v}" for k, v in node.fields.items())
        return f"{node.operator} {fields}".rstrip()
    assert isinstance(node, Composite)
    fields = " ".join(f"{k}={v}" for k, v in node.fields.items() if k != "memory" or v is False)
    name = f" “{node.name}”" if node.name else ""
    return f"{node.operator} {fields}".rstrip() + name


def _short(value: Any) -> str:
    text = str(value)
    return text if len(text) <= 40 else text[:37] + "..."


def rich_tree(tree: Tree, statuses: dict[str, str] | None = None) -> RichTree:
    """The tree as a rich renderable, each node marked and coloured by its status."""
    statuses = statuses or {}

    def label(node: Node) -> Text:
        status = statuses.get(node.id, "IDLE")
        return Text.assemble((STATUS_MARKS[status] + " ", STATUS_STYLES[status]), node_label(node),
                             (f"  {node.id}", "dim"))

    root = RichTree(label(tree.root))
    stack = [(tree.root, root)]
    while stack:
        node, branch = stack.pop()
        for child in node.children:
            stack.append((child, branch.add(label(child))))
    return root
