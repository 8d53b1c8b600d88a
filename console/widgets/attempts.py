"""Every attempt of the current command: the retry timeline and each attempt's validation errors.

The timeline reads "attempt 1 failed: 2 errors → attempt 2 valid". Below it, one line per error
(code, node, message, hint); highlighting an error posts :class:`AttemptsPanel.ErrorSelected`,
and the main screen shows that attempt's tree with the node selected.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.containers import Vertical
from textual.message import Message
from textual.widgets import OptionList, Static
from textual.widgets.option_list import Option

from robot.text import printable


@dataclass
class AttemptRecord:
    n: int
    tree: Any = None
    by: str = "agent"
    valid: bool | None = None
    tree_id: str | None = None
    errors: list[dict[str, Any]] = field(default_factory=list)
    warnings: list[dict[str, Any]] = field(default_factory=list)


class AttemptsPanel(Vertical):
    """The attempts of one command, newest last."""

    BORDER_TITLE = "attempts"

    class ErrorSelected(Message):
        """An error line was highlighted or chosen: show its attempt's tree, select the node."""

        def __init__(self, attempt: int, node_id: str, chosen: bool) -> None:
            self.attempt = attempt
            self.node_id = node_id
            self.chosen = chosen
            super().__init__()

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.prompt = ""
        self.synth = ""
        self.attempts: dict[int, AttemptRecord] = {}
        self.verdict = ""
        self.result = ""

    def compose(self) -> ComposeResult:
        yield Static("", id="timeline")
        yield OptionList(id="errors")

    # --- state ---------------------------------------------------------------------------

    def start(self, prompt: str, synth: str) -> None:
        self.prompt, self.synth = prompt, synth
        self.attempts = {}
        self.verdict = self.result = ""
        self._render_all()

    def submitted(self, n: int, tree: Any, by: str = "agent") -> None:
        self.attempts[n] = AttemptRecord(n=n, tree=tree, by=by)
        self._render_timeline()

    def rejected(self, n: int, errors: list[dict[str, Any]]) -> None:
        record = self.attempts.setdefault(n, AttemptRecord(n=n))
        record.valid, record.errors = False, list(errors)
        self._render_all()

    def accepted(self, n: int, tree_id: str | None, warnings: list[dict[str, Any]]) -> None:
        record = self.attempts.setdefault(n, AttemptRecord(n=n))
        record.valid, record.tree_id, record.warnings = True, tree_id, list(warnings)
        self._render_all()

    def finished(self, kind: str, reason: str | None) -> None:
        self.verdict = {"valid": "", "refused": f"refused: {reason or 'no reason given'}",
                        "never_valid": f"no valid tree: {reason or 'the gate rejected every attempt'}",
                        "not_started": f"not started: {reason or 'the synthesizer could not start'}"}.get(kind, kind)
        self._render_timeline()

    def declined(self) -> None:
        """The operator cancelled the confirmation: recorded under the attempts."""
        self.result = "declined by the operator: nothing moved"
        self._render_timeline()

    def set_result(self, text: str) -> None:
        self.result = text
        self._render_timeline()

    def tree_of(self, n: int) -> Any:
        record = self.attempts.get(n)
        return record.tree if record else None

    def timeline(self) -> str:
        """The retry timeline as one line of text."""
        steps = []
        for n in sorted(self.attempts):
            record = self.attempts[n]
            who = " (edited)" if record.by == "operator" else ""
            if record.valid is None:
                steps.append(f"attempt {n}{who} at the gate…")
            elif record.valid:
                warn = f" ({len(record.warnings)} warning{'s' if len(record.warnings) != 1 else ''})" if record.warnings else ""
                steps.append(f"attempt {n}{who} valid{warn}")
            else:
                count = len(record.errors)
                steps.append(f"attempt {n}{who} failed: {count} error{'s' if count != 1 else ''}")
        return " → ".join(steps)

    def error_lines(self) -> list[str]:
        return [str(option.prompt.plain if isinstance(option.prompt, Text) else option.prompt)
                for option in self.query_one("#errors", OptionList).options]

    # --- rendering -----------------------------------------------------------------------

    def _render_all(self) -> None:
        self._render_timeline()
        self._render_errors()

    def _render_timeline(self) -> None:
        if not self.is_mounted:
            return
        theme = self.app.current_theme
        text = Text()
        if self.prompt:
            text.append("» ", style=f"bold {theme.accent}")
            text.append(printable(self.prompt), style="bold")
            text.append(printable(f"  ({self.synth})") + "\n" if self.synth else "\n", style="dim")
        timeline = self.timeline()
        lines: list[tuple[str, str]] = []
        if timeline or not self.verdict:  # a refusal before any attempt says so, not "no attempts yet"
            lines.append((timeline or "no attempts yet", "" if timeline else "dim"))
        if self.verdict:
            lines.append((self.verdict, f"bold {theme.error}"))
        if self.result:
            ok = self.result.startswith("SUCCESS")
            declined = self.result.startswith("declined")
            lines.append((self.result, f"bold {theme.warning if declined else theme.success if ok else theme.error}"))
        for index, (line, style) in enumerate(lines):
            text.append(("\n" if index else "") + printable(line), style=style)
        self.query_one("#timeline", Static).update(text)

    def _render_errors(self) -> None:
        if not self.is_mounted:
            return
        theme = self.app.current_theme
        options: list[Option] = []
        for n in sorted(self.attempts):
            record = self.attempts[n]
            for index, error in enumerate(record.errors + record.warnings):
                warning = index >= len(record.errors)
                line = Text()
                line.append(f"#{n} ", style="dim")
                line.append(printable(error.get("code", "?")), style=f"bold {theme.warning if warning else theme.error}")
                line.append(printable(f" {error.get('node') or 'root'}"), style=f"{theme.primary}")
                line.append(printable(f": {error.get('message', '')}"))
                if error.get("hint"):
                    line.append(printable(f" — {error['hint']}"), style="italic dim")
                options.append(Option(line, id=f"{n}|{error.get('node') or 'root'}|{index}"))
        errors = self.query_one("#errors", OptionList)
        errors.clear_options()
        errors.add_options(options)
        errors.display = bool(options)

    def on_mount(self) -> None:
        self._render_all()

    def _selected(self, option_id: str | None, chosen: bool) -> None:
        if not option_id:
            return
        n, node, _ = option_id.split("|", 2)
        self.post_message(self.ErrorSelected(int(n), node, chosen))

    @on(OptionList.OptionHighlighted, "#errors")
    def _highlighted(self, event: OptionList.OptionHighlighted) -> None:
        event.stop()
        self._selected(event.option_id, chosen=False)

    @on(OptionList.OptionSelected, "#errors")
    def _chosen(self, event: OptionList.OptionSelected) -> None:
        event.stop()
        self._selected(event.option_id, chosen=True)
