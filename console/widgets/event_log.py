"""The event log: one timestamped line per event the screen applied (live or replayed).

A line is wrapped to the width the log has when it is written; when that width changes (a resize,
or the panel coming back on a narrow screen after lines arrived while it was hidden) every line is
wrapped again, so nothing stays folded into a ten-column strip."""

from __future__ import annotations

import time
from typing import Any

from rich.text import Text
from textual import events
from textual.widgets import RichLog

from console.events import SessionEvent
from console.replay import describe_event


MAX_LINES = 2000


class EventLog(RichLog):
    """Everything that happened, newest at the bottom."""

    BORDER_TITLE = "events"

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(wrap=True, markup=False, highlight=False, max_lines=MAX_LINES, min_width=10, **kwargs)
        self.entries: list[str] = []
        self._texts: list[Text] = []
        self._flow_width = 0

    def add(self, event: SessionEvent, t: float | None = None) -> None:
        """One line for the event, in the colour of its tone."""
        line = describe_event(event)
        if line is None:
            return
        self.entries.append(line)
        level = event.tone()
        theme = self.app.current_theme
        colour = {"warning": theme.warning, "error": theme.error, "success": theme.success}.get(str(level), "")
        clock = getattr(self.app, "clock", time.time)
        stamp = time.strftime("%H:%M:%S", time.localtime(t if t is not None else clock()))
        text = Text.assemble((stamp + " ", "dim"), (line, colour))
        self._texts = [*self._texts[-(MAX_LINES - 1):], text]
        self._write(text)

    def _write(self, text: Text) -> None:
        width = self.scrollable_content_region.width
        if width > self.min_width:
            self._flow_width = width
            self.write(text)
        elif self._flow_width:  # hidden (a narrow screen shows another panel): the width it had
            self.write(text, width=self._flow_width)
        else:
            self.write(text)  # not laid out yet: RichLog waits for its size

    def on_resize(self, event: events.Resize) -> None:
        width = self.scrollable_content_region.width
        if width <= self.min_width or width == self._flow_width:
            return
        self._flow_width = width
        if self._texts:
            self.clear()
            for text in self._texts:
                self.write(text)
