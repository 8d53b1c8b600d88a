"""The replay screen: the main screen, fed from a session log instead of a robot.

It *is* a :class:`MainScreen` (same widgets, same reducer); a worker reads the logged events and
applies them with the recorded pauses divided by the speed. The app's replay bindings (space:
pause, n: step, + / -: speed) drive it, also while the recorded confirm modal is on top.
"""

from __future__ import annotations

import asyncio
from typing import Any

from textual import work
from textual.binding import Binding

from console.log import LogEvent
from console.replay import recorded_gap
from console.screens.main import MainScreen

SPEEDS = (0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0)


class ReplayScreen(MainScreen):
    """Replays ``events``; ``speed`` 0 applies them all at once (tests, --speed 0)."""

    BINDINGS = [Binding("escape,q", "close_replay", "Close replay", id="graft.replay.close")]

    def __init__(self, events: list[LogEvent], speed: float = 1.0, name: str = "", paused: bool = False,
                 **kwargs: Any) -> None:
        super().__init__(live=False, **kwargs)
        self.events = events
        self.speed = speed
        self.source_name = name
        self.paused = paused
        self.position = 0
        self.finished = False
        self._wake = asyncio.Event()
        self._steps = 0

    def on_mount(self) -> None:
        super().on_mount()
        self.command.display = False  # nothing to type: replay never talks to a robot
        self._show_progress()
        self.play()

    @work(exclusive=True, group="replay")
    async def play(self) -> None:
        previous: float | None = None
        while self.position < len(self.events):
            event = self.events[self.position]
            await self._wait(recorded_gap(previous, event.t))
            self.position += 1
            previous = event.t
            self.apply(event.kind, event.data, event.t)
            self._show_progress()
        self.finished = True
        self._show_progress()

    async def _wait(self, gap: float) -> None:
        waited = 0.0
        while not self.paused and self.speed > 0 and waited * self.speed < gap:
            await asyncio.sleep(0.02)
            waited += 0.02
        while self.paused and self._steps == 0:
            self._wake.clear()
            await self._wake.wait()
        if self._steps:
            self._steps -= 1

    def action_close_replay(self) -> None:
        """Back to the live console (a replay opened from the palette), or quit (graft replay)."""
        if getattr(self.app, "main", None) is self:
            self.app.exit()
        else:
            self.dismiss(None)

    def toggle_pause(self) -> None:
        self.paused = not self.paused
        self._wake.set()
        self._show_progress()

    def step(self) -> None:
        if not self.paused:
            self.paused = True
        else:
            self._steps += 1
        self._wake.set()
        self._show_progress()

    def change_speed(self, faster: bool) -> None:
        speeds = list(SPEEDS)
        current = min(range(len(speeds)), key=lambda i: abs(speeds[i] - (self.speed or 16.0)))
        self.speed = speeds[min(len(speeds) - 1, current + 1) if faster else max(0, current - 1)]
        self._show_progress()

    def _show_progress(self) -> None:
        if not self.is_mounted:
            return
        state = "finished" if self.finished else ("paused" if self.paused else "playing")
        speed = "instant" if self.speed <= 0 else f"{self.speed:g}×"
        self.status.connection = "replay"
        self.status.activity = f"replay {self.source_name} · {state} · {self.position}/{len(self.events)} · {speed}"
