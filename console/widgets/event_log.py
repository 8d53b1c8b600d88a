"""The event log: one timestamped line per event the screen applied (live or replayed)."""

from __future__ import annotations

import time
from typing import Any

from rich.text import Text
from textual.widgets import RichLog

from console.replay import describe_event

_LEVEL = {"disconnected": "warning", "attempt_errors": "error", "notice": "warning", "cancel_requested": "warning",
          "reconnected": "success", "attempt_valid": "success", "connected": "success",
          "connection_failed": "error", "refused": "error", "command_queued": "warning"}


class EventLog(RichLog):
    """Everything that happened, newest at the bottom."""

    BORDER_TITLE = "events"

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(wrap=True, markup=False, highlight=False, max_lines=2000, min_width=10, **kwargs)
        self.entries: list[str] = []

    def add(self, kind: str, data: dict[str, Any], t: float | None = None) -> None:
        line = describe_event(kind, data)
        if line is None:
            return
        self.entries.append(line)
        level = data.get("level") if kind == "notice" else _LEVEL.get(kind)
        if kind == "execution_finished":
            level = "success" if data.get("status") == "SUCCESS" else "error"
        theme = self.app.current_theme
        colour = {"warning": theme.warning, "error": theme.error, "success": theme.success}.get(str(level), "")
        clock = getattr(self.app, "clock", time.time)
        stamp = time.strftime("%H:%M:%S", time.localtime(t if t is not None else clock()))
        self.write(Text.assemble((stamp + " ", "dim"), (line, colour)))
