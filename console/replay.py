"""Replay a logged console session: in the console (same views) or headless (as text).

A session log (console/log.py) holds every event the console applied to its screen, in order.
The console's main screen is a function of that stream (``MainScreen.apply(event)``), so
replaying = reading the log back into the typed events (console/events.py, old names translated)
and feeding them to the same ``apply``, with the recorded pauses divided by the speed. Replay never
talks to a robot.

This module is the text half: each event's words made printable (shared with the console's event
log and ``graft run``'s live output), the pacing of a replay, and ``graft replay FILE --headless``.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import Any, TextIO

from pydantic import ValidationError

from console.events import (AttemptErrors, ExecutionFinished, Notice, Plan, SessionEvent, Tick, error_text,
                            validation_problem)
from console.log import BadLine, LogEvent, read_log
from robot.text import printable

#: The longest pause replay keeps between two events, in recorded seconds (before the speed):
#: an operator who looked at the confirm modal for a minute does not make the replay wait a minute.
MAX_GAP_S = 1.5

#: How many of a rejected attempt's errors are put into words (the event's own line counts the rest).
ERRORS_SHOWN = 8


def load(path: Path) -> list[LogEvent]:
    """Every event of a log file that has the shape of its kind, under this version's names (an old
    log's ``result`` is an ``execution_finished``), without the idle ticks of older logs (a tick
    that changed no node's status shows nothing; the console no longer logs them).

    A line that is not such an event becomes, in its place, a warning ``notice`` naming its number
    and what is wrong with it, so the rest plays and the operator sees what was skipped."""
    events: list[LogEvent] = []
    for item in read_log(Path(path)):
        if isinstance(item, LogEvent):
            try:
                event = item.typed()
            except ValidationError as exc:
                item = BadLine(line=item.line or 0,
                               reason=f"{item.kind!r} event of the wrong shape: {validation_problem(exc)}")
            else:
                if not is_idle(event):
                    events.append(item.model_copy(update={"kind": event.kind, "data": event.data()}))
                continue
        events.append(skipped_notice(item, events[-1] if events else None))
    return events


def skipped_notice(bad: BadLine, previous: LogEvent | None) -> LogEvent:
    """The notice replay shows where a line of the log was skipped."""
    notice = Notice(level="warning", message=f"log line {bad.line} skipped: {bad.reason}", skipped_line=bad.line)
    return LogEvent(seq=previous.seq if previous else 0, t=previous.t if previous else 0.0, kind=notice.kind,
                    data=notice.data(), line=bad.line)


def is_idle(event: SessionEvent) -> bool:
    """A tick snapshot in which no node changed its status."""
    return isinstance(event, Tick) and not event.statuses


def recorded_gap(previous_t: float | None, t: float, max_gap_s: float = MAX_GAP_S) -> float:
    """Seconds between two logged events, capped so an idle stretch (a long drive, the operator
    reading the confirmation) plays in at most ``max_gap_s`` at 1×."""
    return 0.0 if previous_t is None else max(0.0, min(t - previous_t, max_gap_s))


def gaps(events: list[LogEvent], speed: float = 1.0, max_gap_s: float = MAX_GAP_S) -> list[float]:
    """Seconds to wait before each event: the recorded gap, capped, divided by the speed."""
    speed = speed if speed > 0 else 1.0
    out: list[float] = []
    previous: float | None = None
    for event in events:
        out.append(recorded_gap(previous, event.t, max_gap_s) / speed)
        previous = event.t
    return out


def describe_event(event: SessionEvent) -> str | None:
    """One line for the event log (None: nothing to say), always printable: the words come from the
    robot, a model or a log file, and none of them may drive the operator's terminal."""
    line = event.words()
    return None if line is None else printable(line)


def error_lines(event: AttemptErrors) -> list[tuple[str, str]]:
    """The errors of an ``attempt_errors`` event as (words, hint), at most ERRORS_SHOWN. The first is
    the one the event's own line names: a printer adds its hint to that line and lists the others."""
    return [(printable(error_text(error)), printable(error.get("hint") or ""))
            for error in event.errors[:ERRORS_SHOWN]]


def headless(path: Path, out: TextIO | None = None, speed: float | None = None) -> int:
    """Print a logged session as text (no robot, no screen). Returns an exit code."""
    import time

    from rich.console import Console

    stream = out or sys.stdout
    console = Console(file=stream, highlight=False, soft_wrap=True, force_terminal=False, width=120)
    try:
        events = load(path)
    except OSError as exc:
        print(f"error: cannot read {path}: {exc}", file=sys.stderr)
        return 2
    if not events:
        print(f"error: {path} holds no events", file=sys.stderr)
        return 2
    waits = gaps(events, speed) if speed else [0.0] * len(events)
    tree: Any = None
    statuses: dict[str, str] = {}
    for event, wait in zip(events, waits):
        if wait:
            time.sleep(wait)
        try:
            tree, statuses = _print_event(console, event, tree, statuses)
        except Exception as exc:  # noqa: BLE001 - a crafted log must not end the replay; said, skipped
            console.print(f"[yellow]log line {event.line} could not be shown ({type(exc).__name__}); skipped[/]")
    return 0


def _print_event(console: Any, logged: LogEvent, tree: Any, statuses: dict[str, str]) -> tuple[Any, dict[str, str]]:
    """Print one event of a headless replay; returns the tree and statuses shown so far."""
    from console.render import parse_tree, rich_tree
    from console.world_words import world_change, world_lines

    typed = logged.typed()
    line = describe_event(typed)
    if isinstance(typed, Tick):
        _merge(statuses, typed.statuses)
        return tree, statuses  # the tree with its final statuses is printed at the end of the execution
    errors = error_lines(typed) if isinstance(typed, AttemptErrors) else []
    if line:
        console.print(f"[dim]{logged.seq:>4}[/] {_escape(line)}{hint_markup(errors[0][1] if errors else '')}")
    for text, hint in errors[1:]:
        console.print(f"       {_escape(text)}{hint_markup(hint)}")
    if isinstance(typed, Plan):
        tree, statuses = typed.tree, {}
        parsed = parse_tree(tree) if tree is not None else None
        if parsed is not None:
            console.print(rich_tree(parsed))
        for step in typed.summary:
            console.print("       " + _escape(step))
        for note in typed.notes:
            console.print(f"       [yellow]note:[/] {_escape(note)}")
    elif isinstance(typed, ExecutionFinished):
        parsed = parse_tree(tree) if tree is not None else None
        if parsed is not None:
            console.print(rich_tree(parsed, _merge(statuses, typed.statuses)))
        for change in world_change(typed.world_before, typed.world_after):
            console.print(f"       changed: {_escape(change)}")
        for world in world_lines(typed.world_after):
            console.print(f"       {_escape(world)}")
    return tree, statuses


def _merge(statuses: dict[str, str], changed: dict[str, str]) -> dict[str, str]:
    """Apply a tick's statuses, except that a node stopped while RUNNING keeps showing RUNNING
    (the halt after a cancel resets every node to IDLE; the operator wants to see where it was)."""
    for node, status in changed.items():
        if not (status == "IDLE" and statuses.get(node) == "RUNNING"):
            statuses[node] = status
    return statuses


def _escape(text: Any) -> str:
    """Text for a rich markup string: printable, and its brackets read as brackets."""
    from rich.markup import escape

    return escape(printable(text))


def hint_markup(hint: str) -> str:
    """A problem's hint as dim rich markup after its line (nothing when there is none)."""
    return f" [dim]{_escape(hint)}[/]" if hint else ""


def events_as_json(events: Iterable[LogEvent]) -> str:
    return "\n".join(json.dumps(e.model_dump(), ensure_ascii=False, default=str) for e in events)
