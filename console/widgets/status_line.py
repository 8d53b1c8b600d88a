"""The status line: robot server, transport, synthesizer, M-Core/B1, connection state."""

from __future__ import annotations

from typing import Any

from rich.text import Text
from textual.reactive import reactive
from textual.widgets import Static

from console.render import plain


class StatusLine(Static):
    """One line at the top of the main screen."""

    robot: reactive[str] = reactive("pyrobosim")
    transport: reactive[str] = reactive("stdio")
    synth: reactive[str] = reactive("…")
    rootstocks: reactive[bool] = reactive(True)
    #: B1 comes from the config file (the palette's "rootstocks off" is remembered): said so.
    rootstocks_remembered: reactive[bool] = reactive(False)
    scenario: reactive[str] = reactive("")
    """The episode's scenario (a Panther's); empty for a robot without scenarios."""
    connection: reactive[str] = reactive("connecting")
    activity: reactive[str] = reactive("")
    mode: reactive[str] = reactive("live")

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("", **kwargs)

    def render(self) -> Text:
        """The line as it fits: the words ("robot", "synth", the transport) go before the facts do."""
        width = self.content_size.width if self.is_mounted else 0
        for level in range(3):
            text = self._line(level)
            if not width or text.cell_len <= width:
                return plain(text)
        return plain(text)

    def _line(self, level: int) -> Text:
        theme = self.app.current_theme
        colour = {"connected": theme.success, "connecting": theme.warning, "reconnecting": theme.warning,
                  "disconnected": theme.error, "not": theme.error, "refused": theme.error,
                  "replay": theme.secondary}.get(self.connection.split(" ")[0], theme.warning)
        full = level == 0
        parts: list[tuple[str, str]] = [
            ("graft  " if full else "", f"bold {theme.accent}"),
            (f"robot {self.robot}" if full else self.robot, "bold"),
            (f" · {self.transport}" if level < 2 else "", ""),
            (f" · synth {self.synth}" if full else f" · {self.synth}", ""),
            (" · ", ""),
            ("M-Core" if self.rootstocks else "B1", f"bold {theme.primary}"),
            (" (remembered)" if self.rootstocks_remembered and not self.rootstocks else "", str(theme.primary)),
            *([(f" · scenario {self.scenario}" if level < 2 else f" · {self.scenario}", "")] if self.scenario else []),
            (" · ● ", f"bold {colour}"),
            (self.connection, str(colour)),
        ]
        if self.activity:
            parts.append((f"  │ {self.activity}" if full else f" │ {self.activity}", f"bold {theme.warning}"))
        return Text.assemble(*parts, no_wrap=True, overflow="ellipsis")

    def plain(self) -> str:
        """Everything the line says, in full (whatever the width)."""
        return self._line(0).plain
