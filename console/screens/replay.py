"""The replay screen: the main screen, fed from a session log instead of a robot.

It *is* a :class:`MainScreen` (same widgets, same reducer); a worker reads the logged events and
applies them with the recorded pauses (idle stretches capped, see console/replay.py) divided by the
speed. The app's replay bindings (space: pause, n: step, + / -: speed, end: jump to the end) drive
it, also while the recorded confirm modal is on top. Closing it (esc, q) stops the worker before the
screen goes, so no event is applied to a screen that is being taken down.
"""

from __future__ import annotations

import asyncio
from typing import Any

from textual import work
from textual.binding import Binding

from console.events import Notice, SessionEvent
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
        #: Set by close(): the worker stops and nothing more is applied to this screen.
        self.closing = False
        #: Set by jump_to_end(): the rest of the log is applied without pauses.
        self.to_end = False

    def compact_footer(self) -> bool:
        return True  # its own keys (end, space, n, +, -, esc) come on top of the console's

    def on_mount(self) -> None:  # (MainScreen.on_mount runs after this one, as Textual calls both)
        self.command.display = False  # nothing to type: replay never talks to a robot
        self._show_progress()
        self.play()

    @work(exclusive=True, group="replay")
    async def play(self) -> None:
        previous: float | None = None
        while self.position < len(self.events) and not self.closing:
            event = self.events[self.position]
            await self._wait(recorded_gap(previous, event.t))
            if self.closing or not self.is_attached:
                return
            self.position += 1
            previous = event.t
            self.apply_logged(event)
            if not self.to_end:
                self._show_progress()
            elif self.position % 200 == 0:
                await asyncio.sleep(0)  # a long log: let the screen breathe while jumping
        if self.closing:
            return
        self.finished = True
        self._show_progress()

    def apply_logged(self, event: LogEvent) -> None:
        """Apply one logged event; one the views cannot show (a crafted log the shapes did not
        foresee) is said in the event log and skipped, and the replay goes on."""
        try:
            self.apply(event.typed(), event.t)
        except Exception as exc:  # noqa: BLE001 - a file must not take the console down
            self.apply(Notice(level="warning",
                              message=f"log line {event.line} could not be shown ({type(exc).__name__}); skipped"))

    async def _wait(self, gap: float) -> None:
        await asyncio.sleep(0)  # always yield: a key (esc, space) is seen between any two events
        waited = 0.0
        while not self.to_end and not self.closing and not self.paused and self.speed > 0 and waited * self.speed < gap:
            await asyncio.sleep(0.02)
            waited += 0.02
        while self.paused and self._steps == 0 and not self.to_end and not self.closing:
            self._wake.clear()
            await self._wake.wait()
        if self._steps:
            self._steps -= 1

    def apply(self, event: SessionEvent, t: float | None = None) -> None:
        if self.closing or not self.is_attached:
            return
        super().apply(event, t)

    def action_close_replay(self) -> None:
        self.close()

    def close(self) -> None:
        """Back to the live console (a replay opened from the palette), or quit (graft replay).

        The worker is told first and cancelled, then the screens the replay pushed (its recorded
        confirm modal) are popped, then this screen goes."""
        if self.closing:
            return
        self.closing = True
        self._wake.set()
        self.workers.cancel_group(self, "replay")
        if getattr(self.app, "main", None) is self:
            self.app.exit()
            return
        while self.app.screen is not self and self in self.app.screen_stack:
            self.app.pop_screen()
        if self.app.screen is self:
            self.dismiss(None)

    def jump_to_end(self) -> None:
        """Apply the rest of the log at once (the recorded modal opens and closes on the way)."""
        self.to_end = True
        self._wake.set()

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
        if not self.is_mounted or self.closing:
            return
        state = ("finished" if self.finished else "jumping to the end" if self.to_end
                 else "paused" if self.paused else "playing")
        speed = "instant" if self.speed <= 0 else f"{self.speed:g}×"
        self.status.connection = "replay"
        self.status.activity = f"replay {self.source_name} · {state} · {self.position}/{len(self.events)} · {speed}"
