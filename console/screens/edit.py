"""The edit screen: the tree's source (PyTrees JSON) in a TextArea; ctrl+s sends it to the gate.

A valid edit goes back to the confirmation modal with its new summary; an invalid one stays here
with the gate's errors listed under the editor. Escape leaves without a new tree.
"""

from __future__ import annotations

import json
from collections.abc import Awaitable, Callable
from typing import Any

from rich.text import Text
from textual import work
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Vertical
from textual.screen import Screen
from textual.widgets import Label, Static, TextArea

from console.widgets.footer import Footer

Validator = Callable[[Any], Awaitable[dict[str, Any]]]


class EditScreen(Screen[dict[str, Any] | None]):
    """Edit a tree; dismisses with the gate's verdict for a valid edit, or None."""

    BINDINGS = [
        Binding("ctrl+s", "submit", "Validate", id="graft.edit.submit", priority=True),
        Binding("escape", "leave", "Back", id="graft.edit.back", priority=True),
    ]

    def __init__(self, tree: Any, validate: Validator) -> None:
        super().__init__()
        self.source = json.dumps(tree, indent=2, ensure_ascii=False)
        self.validate = validate

    def compose(self) -> ComposeResult:
        with Vertical(id="edit-body"):
            yield Label("Edit the tree (PyTrees JSON). ctrl+s: send it to the gate · esc: back", id="edit-title")
            yield TextArea(self.source, id="edit-source", show_line_numbers=True, tab_behavior="indent",
                           soft_wrap=False)
            yield Static("", id="edit-errors")
        yield Footer()

    def on_mount(self) -> None:
        self.query_one(TextArea).focus()

    def action_leave(self) -> None:
        self.dismiss(None)

    def action_submit(self) -> None:
        text = self.query_one(TextArea).text
        try:
            tree = json.loads(text)
        except json.JSONDecodeError as exc:
            self._show([{"code": "syntax", "node": f"line {exc.lineno}", "message": exc.msg,
                         "hint": "fix the JSON; nothing was sent"}])
            return
        self._submit(tree)

    @work(exclusive=True, group="edit")
    async def _submit(self, tree: Any) -> None:
        self.query_one("#edit-errors", Static).update(Text("at the gate…", style="dim"))
        verdict = await self.validate(tree)
        if verdict.get("valid"):
            self.dismiss(verdict)
        else:
            self._show(list(verdict.get("errors") or [{"code": "error", "message": verdict.get("message", "rejected")}]))

    def _show(self, errors: list[dict[str, Any]]) -> None:
        theme = self.app.current_theme
        text = Text()
        text.append(f"rejected: {len(errors)} error{'s' if len(errors) != 1 else ''}\n", style=f"bold {theme.error}")
        for error in errors[:12]:
            text.append(f"{error.get('code')} ", style=f"bold {theme.error}")
            text.append(f"{error.get('node') or 'root'}: ", style=str(theme.primary))
            text.append(str(error.get("message", "")))
            if error.get("hint"):
                text.append(f" — {error['hint']}", style="italic dim")
            text.append("\n")
        text.rstrip()
        self.query_one("#edit-errors", Static).update(text)
