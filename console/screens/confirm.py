"""The confirmation modal: what the robot will do, in plain words, and Execute / Edit / Cancel.

The intent check's warnings (a step the command asked for that the tree lacks, or that the tree
was not cross-checked with the command) stand on lines of their own above the notes. Nothing moves
without Execute. In replay the modal is shown as it was, but its buttons do nothing:
the recorded decision closes it (esc closes the replay).
"""

from __future__ import annotations

from typing import Any

from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Button, Label, Static

from robot.text import printable


class ConfirmScreen(ModalScreen[str | None]):
    """Shows a validated plan; dismisses with "execute", "edit" or "cancel"."""

    BINDINGS = [
        Binding("x", "choose('execute')", "Execute", id="graft.confirm.execute"),
        Binding("e", "choose('edit')", "Edit", id="graft.confirm.edit"),
        Binding("escape,c", "choose('cancel')", "Cancel", id="graft.confirm.cancel"),
        Binding("left", "app.focus_previous", "previous", show=False, id="graft.confirm.previous"),
        Binding("right", "app.focus_next", "next", show=False, id="graft.confirm.next"),
    ]

    def __init__(self, plan: dict[str, Any], interactive: bool = True) -> None:
        super().__init__()
        self.plan = plan
        self.interactive = interactive

    def compose(self) -> ComposeResult:
        plan = self.plan
        with Vertical(id="confirm-dialog"):
            yield Label("The robot will:" if self.interactive else "The robot will:  (replay)", id="confirm-title")
            with VerticalScroll(id="confirm-body"):
                yield Static(self._summary(), id="confirm-summary")
            if plan.get("intent"):
                yield Static(self._intent(), id="confirm-intent")
            if plan.get("notes") or plan.get("warnings"):
                yield Static(self._notes(), id="confirm-notes")
            yield Static(Text(printable(f"tree_id {plan.get('tree_id')}  ·  {plan.get('synth', '')}  ·  "
                                        f"attempt {plan.get('attempts', '?')}"), style="dim"), id="confirm-meta")
            with Horizontal(id="confirm-buttons"):
                yield Button("Execute (x)", variant="success", id="execute", disabled=not self.interactive)
                yield Button("Edit (e)", variant="primary", id="edit", disabled=not self.interactive)
                yield Button("Cancel (esc)", variant="error", id="cancel", disabled=not self.interactive)

    def on_mount(self) -> None:
        if self.interactive:
            self.query_one("#execute", Button).focus()

    def _summary(self) -> Text:
        text = Text()
        for index, line in enumerate(self.plan.get("summary") or ["(no summary)"]):
            if index:
                text.append("\n")
            text.append(printable(line))
        return text

    def _intent(self) -> Text:
        """The intent check's warnings: what in the tree does not match the command (or that the
        tree was not cross-checked), each on a line of its own, above everything else."""
        theme = self.app.current_theme
        text = Text()
        for line in self.plan.get("intent") or []:
            text.append("warning: ", style=f"bold {theme.error}")
            text.append(printable(line) + "\n", style="bold")
        text.rstrip()
        return text

    def _notes(self) -> Text:
        theme = self.app.current_theme
        text = Text()
        for note in self.plan.get("notes") or []:
            text.append("note: ", style=f"bold {theme.warning}")
            text.append(printable(note) + "\n")
        for warning in self.plan.get("warnings") or []:
            text.append("warning: ", style=f"bold {theme.warning}")
            text.append(printable(f"{warning.get('node')}: {warning.get('message')}") + "\n")
        text.rstrip()
        return text

    def action_choose(self, choice: str) -> None:
        if self.interactive:
            self.dismiss(choice)
        elif choice == "cancel":  # a replayed modal: esc closes the replay it belongs to
            from console.screens.replay import ReplayScreen

            replay = next((s for s in reversed(self.app.screen_stack) if isinstance(s, ReplayScreen)), None)
            if replay is not None:
                replay.close()

    @on(Button.Pressed)
    def _pressed(self, event: Button.Pressed) -> None:
        event.stop()
        self.action_choose(str(event.button.id))
