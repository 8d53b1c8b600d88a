"""The contract side screen: what the robot published, fetched once at start-up, to browse.

Four tabs — skills (with typed parameters and outputs), operators, rootstocks (with slots) and the
world vocabulary — each a tree the operator can expand with the keyboard. A line that does not fit
the panel ends in "…"; the details area under the tabs says everything about the highlighted line,
wrapped to the panel's width (a skill: its description, every parameter, what it writes).
"""

from __future__ import annotations

from typing import Any

from rich.style import Style
from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Vertical, VerticalScroll
from textual.screen import ModalScreen
from textual import on
from textual.widgets import Label, Static, TabbedContent, TabPane, Tree
from textual.widgets.tree import TreeNode

from console.contract_view import ContractView
from console.render import plain


class ContractTree(Tree[Any]):
    """A contract tree whose lines end in "…" at the panel's edge instead of being cut off."""

    def process_label(self, label: str | Text) -> Text:
        """Names and descriptions come from the robot: shown as written, never read as markup (a
        ``[/]`` in a world name would raise) and never with a control character."""
        return plain(label)

    def render_label(self, node: TreeNode[Any], base_style: Style, style: Style) -> Text:
        text = super().render_label(node, base_style, style)
        depth, parent = 0, node.parent
        while parent is not None:  # the line's indentation: one guide per ancestor (as Tree draws it)
            depth, parent = depth + 1, parent.parent
        room = self.scrollable_content_region.width - depth * self.guide_depth - 1
        if room > 8 and text.cell_len > room:
            text.truncate(room, overflow="ellipsis")
        return text


class ContractScreen(ModalScreen[None]):
    """A side panel over the main screen; escape (or F2) closes it."""

    #: Narrower than this, the panel takes the whole width.
    HORIZONTAL_BREAKPOINTS = [(0, "-narrow"), (100, "-wide")]

    BINDINGS = [
        Binding("escape,f2", "dismiss_screen", "Close", id="graft.contract.close"),
        Binding("1", "tab('skills')", "Skills", show=False, id="graft.contract.skills"),
        Binding("2", "tab('operators')", "Operators", show=False, id="graft.contract.operators"),
        Binding("3", "tab('rootstocks')", "Rootstocks", show=False, id="graft.contract.rootstocks"),
        Binding("4", "tab('vocabulary')", "Vocabulary", show=False, id="graft.contract.vocabulary"),
    ]

    def __init__(self, contract: ContractView | None) -> None:
        super().__init__()
        self.contract = contract

    def compose(self) -> ComposeResult:
        contract = self.contract
        with Vertical(id="contract-panel"):
            title = (f"contract: {contract.robot} · format {contract.format} · {len(contract.skills)} skills · "
                     f"{len(contract.operators)} operators · {len(contract.rootstocks)} rootstocks"
                     if contract else "contract: not fetched yet")
            yield Label(plain(title), id="contract-title")
            yield Label("esc close · 1-4 tabs · enter expands · the highlighted line in full below",
                        id="contract-help")
            with TabbedContent(initial="skills"):
                with TabPane("1 Skills", id="skills"):
                    yield self._skills()
                with TabPane("2 Operators", id="operators"):
                    yield self._operators()
                with TabPane("3 Rootstocks", id="rootstocks"):
                    yield self._rootstocks()
                with TabPane("4 Vocabulary", id="vocabulary"):
                    yield self._vocabulary()
            with VerticalScroll(id="contract-detail"):
                yield Static("", id="contract-detail-text")

    def on_mount(self) -> None:
        for tree in self.query(Tree):
            if tree.root.children:
                tree.move_cursor(tree.root.children[0])
        self.query_one("#skills-tree", Tree).focus()
        self._show_detail(self.query_one("#skills-tree", Tree).cursor_node)

    def _active_tree(self) -> Tree[Any] | None:
        active = self.query_one(TabbedContent).active
        return self.query_one(f"#{active}-tree", Tree) if active else None

    @on(Tree.NodeHighlighted)
    def _highlighted(self, event: Tree.NodeHighlighted[Any]) -> None:
        if event.control is self._active_tree():  # the other tabs' trees move their cursors too
            self._show_detail(event.node)

    @on(TabbedContent.TabActivated)
    def _tab_changed(self, event: TabbedContent.TabActivated) -> None:
        tree = self._active_tree()
        if tree is not None:
            self._show_detail(tree.cursor_node)

    def _show_detail(self, node: TreeNode[Any] | None) -> None:
        detail: Any = "" if node is None else node.data if node.data is not None else node.label
        self.query_one("#contract-detail-text", Static).update(plain(detail))
        self.query_one("#contract-detail", VerticalScroll).scroll_home(animate=False)

    def detail_text(self) -> str:
        """The details area as plain text (tests)."""
        content = self.query_one("#contract-detail-text", Static).content
        return content.plain if isinstance(content, Text) else str(content)

    def action_dismiss_screen(self) -> None:
        self.dismiss(None)

    def action_tab(self, tab: str) -> None:
        self.query_one(TabbedContent).active = tab
        self.query_one(f"#{tab}-tree", Tree).focus()

    def _tree(self, name: str) -> Tree[Any]:
        tree: Tree[Any] = ContractTree(name, id=f"{name}-tree")
        tree.show_root = False
        tree.guide_depth = 2
        return tree

    def _skills(self) -> Tree[Any]:
        tree = self._tree("skills")
        for name, skill in sorted((self.contract.skills if self.contract else {}).items()):
            node = tree.root.add(Text.assemble((name, "bold"), ("  " + skill.description, "dim")),
                                 data=skill_detail(name, skill))
            for pname, param in skill.params.items():
                req = "required" if param.required else "optional"
                line = Text.assemble((pname, "bold"), f": {param.type} ({req})",
                                     (f"  {param.description}" if param.description else "", "dim"))
                detail = Text.assemble((f"{name}.{pname}", "bold"), f": {param.type} ({req})",
                                       f"\n{param.description}" if param.description else "",
                                       ("\nfrom the vocabulary: " + ", ".join(param.vocabulary)) if param.vocabulary else "")
                pnode = node.add(line, data=detail) if param.vocabulary else node.add_leaf(line, data=detail)
                if param.vocabulary:
                    pnode.add_leaf("from the vocabulary: " + ", ".join(param.vocabulary), data=detail)
            for group in skill.exactly_one_of:
                node.add_leaf(f"exactly one of: {', '.join(group)}")
            if skill.outputs:
                node.add_leaf("writes: " + ", ".join(skill.outputs))
            for template in skill.summary[:1]:
                node.add_leaf(Text("reads as: " + template, style="italic"))
        return tree

    def _operators(self) -> Tree[Any]:
        tree = self._tree("operators")
        for name, op in sorted((self.contract.operators if self.contract else {}).items(), key=lambda kv: (kv[1].kind, kv[0])):
            label = Text.assemble((name, "bold"), f" ({op.kind})", ("  " + op.description, "dim"))
            detail = Text.assemble((name, "bold"), f" ({op.kind})\n{op.description}",
                                   *[f"\n  {fname}: {spec}" for fname, spec in op.fields.items()],
                                   ("\nalso written: " + ", ".join(op.aliases)) if op.aliases else "")
            if op.fields or op.aliases:
                node = tree.root.add(label, data=detail)
                for fname, spec in op.fields.items():
                    node.add_leaf(f"{fname}: {spec}")
                if op.aliases:
                    node.add_leaf("also written: " + ", ".join(op.aliases))
            else:
                tree.root.add_leaf(label, data=detail)
        return tree

    def _rootstocks(self) -> Tree[Any]:
        tree = self._tree("rootstocks")
        rootstocks = self.contract.rootstocks if self.contract else {}
        if not rootstocks:
            tree.root.add_leaf(Text("no rootstocks published (B1, or the robot has none)", style="dim italic"))
        for name, stock in sorted(rootstocks.items()):
            node = tree.root.add(Text.assemble((name, "bold"), ("  " + stock.description, "dim")),
                                 data=Text.assemble(
                                     (name, "bold"), f"\n{stock.description}",
                                     f"\nwhen to use: {stock.when_to_use}" if stock.when_to_use else "",
                                     f"\nnot for: {stock.anti_pattern}" if stock.anti_pattern else "",
                                     *[f"\n  {sname}: {slot.type}{' (required)' if slot.required else ''}"
                                       f"{'  ' + slot.description if slot.description else ''}"
                                       for sname, slot in stock.slots.items()]))
            if stock.when_to_use:
                node.add_leaf("when to use: " + stock.when_to_use)
            if stock.anti_pattern:
                node.add_leaf("not for: " + stock.anti_pattern)
            for sname, slot in stock.slots.items():
                node.add_leaf(Text.assemble((sname, "bold"), f": {slot.type}{' (required)' if slot.required else ''}",
                                            (f"  {slot.description}" if slot.description else "", "dim")))
        return tree

    def _vocabulary(self) -> Tree[Any]:
        tree = self._tree("vocabulary")
        vocabulary = self.contract.vocabulary if self.contract else None
        if vocabulary is None:
            return tree
        for field in ("rooms", "locations", "spawns", "objects", "categories", "hallways", "openable"):
            names = getattr(vocabulary, field)
            node = tree.root.add(Text.assemble((field, "bold"), f" ({len(names)})"), expand=field in ("rooms", "locations"),
                                 data=Text.assemble((f"{field} ({len(names)})", "bold"), "\n" + ", ".join(names)))
            for name in names:
                node.add_leaf(name)
        if vocabulary.aliases:
            node = tree.root.add(Text.assemble(("aliases", "bold"), f" ({len(vocabulary.aliases)})"))
            for word, name in sorted(vocabulary.aliases.items()):
                node.add_leaf(f"{word} → {name}")
        return tree


def skill_detail(name: str, skill: Any) -> Text:
    """Everything about one skill, for the details area: description, parameters, outputs."""
    text = Text.assemble((name, "bold"), "\n" + skill.description)
    for pname, param in skill.params.items():
        text.append(f"\n  {pname}", style="bold")
        text.append(f": {param.type} ({'required' if param.required else 'optional'})")
        if param.description:
            text.append(f"  {param.description}", style="dim")
    for group in skill.exactly_one_of:
        text.append(f"\n  exactly one of: {', '.join(group)}")
    if skill.outputs:
        text.append("\n  writes: " + ", ".join(skill.outputs))
    for template in skill.summary[:1]:
        text.append("\n  reads as: " + template, style="italic")
    return text
