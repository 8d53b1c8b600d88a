"""The event log: one timestamped line per event the screen applied (live or replayed).

A line is wrapped to the width the log has when it is written; when that width changes (a resize,
or the panel coming back on a narrow screen after lines arrived while it was hidden) every line is
wrapped again, so nothing stays folded into a ten-column strip.

What a line keeps is bounded by the lines the log holds (:data:`MAX_LINES`), and is kept small:
Textual's ``RichLog`` lets each stored line keep every strip derived from it (``Strip`` caches its
padded, cropped and styled copies on itself: ~5 strips of ~1.3 kB each for one line drawn once,
one of them the result of a padding ``write`` computes and throws away), and caches 1024 drawn
lines. Over a few hundred commands that was ~12 MB held for 2000 lines. Here a stored line is a
:class:`StoredLine` (the same segments, caching nothing: drawing it makes fresh strips), and the
cache of drawn lines holds :data:`DRAWN_LINES` (a few screenfuls)."""

from __future__ import annotations

import time
from typing import Any

from rich.text import Text
from textual import events
from textual.cache import FIFOCache, LRUCache
from textual.strip import Strip
from textual.widgets import RichLog

from console.events import SessionEvent
from console.replay import describe_event


MAX_LINES = 2000
#: Drawn lines kept for redraws (the log's own cache held 1024, each with its styled copy).
DRAWN_LINES = 256


class _Uncached:
    """Stands in for a strip's caches: keeps nothing (``Strip`` only gets and sets them)."""

    __slots__ = ()

    def get(self, key: Any, default: Any = None) -> Any:
        return default

    def __setitem__(self, key: Any, value: Any) -> None:
        pass

    def __len__(self) -> int:
        return 0

    def clear(self) -> None:
        pass


_UNCACHED = _Uncached()


class StoredLine(Strip):
    """A line as the log stores it: the strip's segments, without caches of derived strips."""

    __slots__ = ()

    def __init__(self, strip: Strip) -> None:
        super().__init__(list(strip), strip.cell_length)
        for name in Strip.__slots__:
            if isinstance(getattr(self, name, None), FIFOCache):
                setattr(self, name, _UNCACHED)


class EventLog(RichLog):
    """Everything that happened, newest at the bottom."""

    BORDER_TITLE = "events"

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(wrap=True, markup=False, highlight=False, max_lines=MAX_LINES, min_width=10, **kwargs)
        self._line_cache = LRUCache(DRAWN_LINES)
        #: The lines shown (the newest :data:`MAX_LINES`; the session log on disk has them all).
        self.entries: list[str] = []
        #: What each entry is drawn from (stamp, line, colour), to wrap it again on a resize.
        self._texts: list[tuple[str, str, str]] = []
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
        self._texts.append((stamp, line, colour))
        if len(self._texts) > MAX_LINES:
            del self._texts[:-MAX_LINES], self.entries[:-MAX_LINES]
        self._write(_text(stamp, line, colour))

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
            for stamp, line, colour in self._texts:
                self.write(_text(stamp, line, colour))

    def write(self, content: Any, width: int | None = None, expand: bool = False, shrink: bool = True,
              scroll_end: bool | None = None, animate: bool = False) -> EventLog:
        """RichLog's write, storing the new lines as :class:`StoredLine` (see the module)."""
        count, start = len(self.lines), self._start_line
        super().write(content, width=width, expand=expand, shrink=shrink, scroll_end=scroll_end, animate=animate)
        added = len(self.lines) - count + (self._start_line - start)
        for index in range(max(0, len(self.lines) - added), len(self.lines)):
            self.lines[index] = StoredLine(self.lines[index])
        return self


def _text(stamp: str, line: str, colour: str) -> Text:
    """One entry as the log draws it: the time dimmed, the line in its level's colour."""
    return Text.assemble((stamp + " ", "dim"), (line, colour))
