"""The synthesized tree as a Textual Tree: one line per node, coloured live by its status.

Each line is ``<mark> <node_label>  <node id>``: the mark and colour follow the node's status
(IDLE, RUNNING, SUCCESS, FAILURE) and a node the gate complained about carries an error mark.
Tick snapshots carry only the statuses that changed, and only those lines are relabelled.
"""

from __future__ import annotations

from typing import Any

from rich.text import Text
from textual import on
from textual.message import Message
from textual.widgets import Tree
from textual.widgets.tree import TreeNode

from console.render import STATUS_MARKS, node_label, parse_tree
from robot.ir import Node
from robot.ir import Tree as IRTree

STATUSES = ("IDLE", "RUNNING", "SUCCESS", "FAILURE")
#: Marks per status; HALTED is the view's own: a node that was RUNNING when it was stopped.
MARKS = {**STATUS_MARKS, "HALTED": "■"}


class BTView(Tree[str]):
    """The behavior tree being synthesized, confirmed or executed."""

    BORDER_TITLE = "tree"

    class NodeChosen(Message):
        """The operator selected a node (cursor + enter, or a click)."""

        def __init__(self, node_id: str) -> None:
            self.node_id = node_id
            super().__init__()

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("no tree yet", **kwargs)
        self.show_root = True
        self.guide_depth = 3
        self.doc: Any = None
        self.ir: IRTree | None = None
        self.statuses: dict[str, str] = {}
        self.errors: dict[str, int] = {}
        self.show_ids = True
        self._bt_nodes: dict[str, TreeNode[str]] = {}
        self._ir_nodes: dict[str, Node] = {}
        self.caption = ""
        self.root.allow_expand = False

    # --- state ---------------------------------------------------------------------------

    def show_tree(self, doc: Any, caption: str = "", errors: list[dict[str, Any]] | None = None) -> None:
        """Replace the tree (a JSON-spec document); every node starts IDLE."""
        self.doc = doc
        self.caption = caption
        self.ir = parse_tree(doc) if doc is not None else None
        self.statuses = {}
        self.errors = {}
        for error in errors or []:
            node = str(error.get("node") or "root")
            self.errors[node] = self.errors.get(node, 0) + 1
        self._rebuild()

    def mark_errors(self, errors: list[dict[str, Any]]) -> None:
        self.errors = {}
        for error in errors:
            node = str(error.get("node") or "root")
            self.errors[node] = self.errors.get(node, 0) + 1
        for node_id in list(self._bt_nodes):
            self._relabel(node_id)

    def reset_statuses(self) -> None:
        changed = [k for k, v in self.statuses.items() if v != "IDLE"]
        self.statuses = {}
        for node_id in changed:
            self._relabel(node_id)

    def apply_statuses(self, changed: dict[str, str]) -> int:
        """Relabel just the nodes whose status changed; returns how many lines changed."""
        count = 0
        for node_id, status in changed.items():
            before = self.statuses.get(node_id, "IDLE")
            if before == status:
                continue
            if status == "IDLE" and before in ("SUCCESS", "FAILURE"):
                continue  # a parent reset a finished child: keep showing how it ended, until it runs again
            if status == "IDLE" and before in ("RUNNING", "HALTED"):
                status = "HALTED"  # stopped while running (cancel, timeout, a preempting branch)
                if before == status:
                    continue
            self.statuses[node_id] = status
            if node_id in self._bt_nodes:
                self._relabel(node_id)
                count += 1
        return count

    def select_node_id(self, node_id: str) -> bool:
        """Move the cursor to a node (expanding its ancestors); False if there is no such node."""
        node = self._bt_nodes.get(node_id)
        while node is None and "/" in node_id:
            node_id = node_id.rsplit("/", 1)[0]  # an error below a leaf: select the nearest node
            node = self._bt_nodes.get(node_id)
        if node is None:
            return False
        parent = node.parent
        while parent is not None:
            parent.expand()
            parent = parent.parent
        self.select_node(node)
        self.move_cursor(node)
        self.scroll_to_node(node, animate=False)
        return True

    def lines(self) -> list[str]:
        """The tree as plain text lines, depth-indented (for tests and headless replay)."""
        out: list[str] = []

        def walk(node: TreeNode[str], depth: int) -> None:
            out.append("  " * depth + node.label.plain)
            for child in node.children:
                walk(child, depth + 1)

        walk(self.root, 0)
        return out

    def cursor_node_id(self) -> str | None:
        node = self.cursor_node
        return node.data if node is not None else None

    # --- rendering -----------------------------------------------------------------------

    def _rebuild(self) -> None:
        self.clear()
        self._bt_nodes = {}
        self._ir_nodes = {}
        if self.ir is None:
            self.root.set_label(Text("(the tree could not be read)" if self.doc is not None else "no tree yet",
                                     style="dim italic"))
            self.root.data = None
            self.root.allow_expand = False
            return
        self.root.allow_expand = True
        self._attach_node(self.root, self.ir.root)
        stack = [(self.root, self.ir.root)]
        while stack:
            branch, ir_node = stack.pop()
            for child in ir_node.children:
                leaf = not child.children
                added = branch.add_leaf("", data=child.id) if leaf else branch.add("", data=child.id, expand=True)
                self._attach_node(added, child)
                stack.append((added, child))
        self.root.expand()
        self.move_cursor(self.root)

    def _attach_node(self, tree_node: TreeNode[str], ir_node: Node) -> None:
        tree_node.data = ir_node.id
        self._bt_nodes[ir_node.id] = tree_node
        self._ir_nodes[ir_node.id] = ir_node
        self._relabel(ir_node.id)

    def _relabel(self, node_id: str) -> None:
        tree_node = self._bt_nodes.get(node_id)
        ir_node = self._ir_nodes.get(node_id)
        if tree_node is None or ir_node is None:
            return
        tree_node.set_label(self.label_for(ir_node))

    def status_style(self, status: str) -> str:
        theme = self.app.current_theme if self.is_attached else None
        colours = {"RUNNING": theme.warning, "SUCCESS": theme.success, "FAILURE": theme.error,
                   "HALTED": theme.warning} if theme else {}
        if status == "IDLE":
            return ""
        colour = colours.get(status) or {"RUNNING": "yellow", "SUCCESS": "green", "FAILURE": "red"}.get(status, "yellow")
        return f"{'dim ' if status == 'HALTED' else 'bold '}{colour}"

    def label_for(self, ir_node: Node) -> Text:
        status = self.statuses.get(ir_node.id, "IDLE")
        style = self.status_style(status)
        text = Text()
        text.append(MARKS.get(status, "?") + " ", style=style or "dim")
        text.append(node_label(ir_node), style=style)
        errors = self.errors.get(ir_node.id)
        if errors:
            theme = self.app.current_theme if self.is_attached else None
            text.append(f"  ✘ {errors} error{'s' if errors > 1 else ''}", style=f"bold {theme.error if theme else 'red'}")
        if self.show_ids:
            text.append(f"  {ir_node.id}", style="dim")
        return text

    def refresh_labels(self) -> None:
        """Recolour every line (after a theme change)."""
        for node_id in list(self._bt_nodes):
            self._relabel(node_id)

    @on(Tree.NodeSelected)
    def _node_selected(self, event: Tree.NodeSelected[str]) -> None:
        if event.node.data:
            self.post_message(self.NodeChosen(event.node.data))
