"""Replay a logged console session: in the console (same views) or headless (as text).

A session log (console/log.py) holds every event the console applied to its screen, in order.
The console's main screen is a function of that stream (``MainScreen.apply(kind, data)``), so
replaying = reading the log and feeding the same events to the same ``apply``, with the recorded
pauses divided by the speed. Replay never talks to a robot.

This module is the text half: what each event says in words (shared with the console's event
log and ``graft run``'s live output), the pacing of a replay, and ``graft replay FILE --headless``.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import Any, TextIO

from console.events import shape_problem
from console.log import BadLine, LogEvent, read_log
from robot.text import printable

#: The longest pause replay keeps between two events, in recorded seconds (before the speed):
#: an operator who looked at the confirm modal for a minute does not make the replay wait a minute.
MAX_GAP_S = 1.5

#: Events that are bookkeeping, not part of what the operator saw.
QUIET_KINDS = frozenset({"world", "world_changed", "geometry", "contract", "tool_call"})

#: How many of a rejected attempt's errors are put into words (the event's own line counts the rest).
ERRORS_SHOWN = 8


def load(path: Path) -> list[LogEvent]:
    """Every event of a log file that has the shape of its kind, without the idle ticks of older
    logs (a tick that changed no node's status shows nothing; the console no longer logs them).

    A line that is not such an event becomes, in its place, a warning ``notice`` naming its number
    and what is wrong with it, so the rest plays and the operator sees what was skipped."""
    events: list[LogEvent] = []
    for item in read_log(Path(path)):
        if isinstance(item, LogEvent):
            problem = shape_problem(item.kind, item.data)
            if problem is None:
                if not is_idle(item):
                    events.append(item)
                continue
            item = BadLine(line=item.line or 0, reason=f"{item.kind!r} event of the wrong shape: {problem}")
        events.append(skipped_notice(item, events[-1] if events else None))
    return events


def skipped_notice(bad: BadLine, previous: LogEvent | None) -> LogEvent:
    """The notice replay shows where a line of the log was skipped."""
    return LogEvent(seq=previous.seq if previous else 0, t=previous.t if previous else 0.0, kind="notice",
                    data={"level": "warning", "message": f"log line {bad.line} skipped: {bad.reason}",
                          "skipped_line": bad.line}, line=bad.line)


def is_idle(event: LogEvent) -> bool:
    """A tick snapshot in which no node changed its status."""
    return event.kind == "tick" and not (event.data.get("statuses") or {})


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


def describe_event(kind: str, data: dict[str, Any]) -> str | None:
    """One line for the event log (None: nothing to say), always printable: the words come from the
    robot, a model or a log file, and none of them may drive the operator's terminal."""
    line = _describe(kind, data)
    return None if line is None else printable(line)


def _describe(kind: str, data: dict[str, Any]) -> str | None:
    d = data
    if kind == "session_started":
        return f"session: {d.get('target')} · synthesizer {d.get('synth')} · {'M-Core' if d.get('rootstocks', True) else 'B1'}"
    if kind == "connected":
        return f"connected to the robot ({d.get('target')})"
    if kind == "disconnected":
        return f"the robot server dropped ({d.get('target')}); reconnecting…"
    if kind == "reconnected":
        return f"reconnected to the robot ({d.get('target')})"
    if kind == "connection_failed":
        return str(d.get("message")) if d.get("refused") else f"cannot reach the robot: {d.get('message')}"
    if kind == "refused":
        return f"{d.get('message')}; not trying again"
    if kind == "command_queued":
        return f"not connected yet: « {d.get('prompt')} » is queued and runs once the robot is connected"
    if kind == "contract_fetched":
        return (f"contract: {d.get('robot')}: {len(d.get('skills') or [])} skills, {len(d.get('operators') or [])} operators, "
                f"{len(d.get('rootstocks') or [])} rootstocks")
    if kind == "geometry":
        return None if d.get("geometry") else "no map: the robot publishes no world geometry"
    if kind == "command":
        return f"» {d.get('prompt')}"
    if kind == "synthesis_started":
        return f"synthesizing with {d.get('synth')} (up to {d.get('max_attempts')} attempts)"
    if kind == "attempt_submitted":
        who = "operator's edit" if d.get("by") == "operator" else f"attempt {d.get('n')}"
        return f"{who}: submitted to the gate ({d.get('tool', 'validate_bt')})"
    if kind == "attempt_errors":
        errors = d.get("errors") or []
        more = f" (+{len(errors) - 1} more)" if len(errors) > 1 else ""
        return (f"attempt {d.get('n')}: rejected, {len(errors)} error{'s' if len(errors) != 1 else ''}: "
                f"{error_text(errors[0] if errors else {})}{more}")
    if kind == "attempt_not_gated":
        return f"attempt {d.get('n')}: not examined by the gate (not counted): {d.get('message')}"
    if kind == "attempt_valid":
        return f"attempt {d.get('n')}: valid, tree_id {str(d.get('tree_id'))[:12]}"
    if kind == "model_call":
        room = f", up to {d['max_tokens']} tokens" if d.get("max_tokens") else ""
        return f"asking {d.get('model')} (turn {d.get('turn')}{room})…"
    if kind == "model_retry":
        return str(d.get("line") or f"{d.get('service')}: {d.get('message')}; retrying in {d.get('wait_s')} s")
    if kind == "model_truncated":
        if d.get("retry"):
            return f"the model's reply was cut off at {d.get('limit')} tokens: asking again with {d.get('room')}"
        return f"the model's reply was cut off again at {d.get('limit')} tokens"
    if kind == "synthesis_finished":
        if d.get("kind") == "not_started":
            return None  # nothing was tried: the notice before it said why
        if d.get("kind") == "valid":
            return f"synthesis done: valid after {d.get('attempts')} attempt(s)"
        return f"synthesis done: {d.get('kind')}: {d.get('reason')}"
    if kind == "plan":
        return f"plan ready: {len(d.get('summary') or [])} step line(s); waiting for the operator"
    if kind == "decision":  # the console logs its "choice", graft run its "decision"
        choice = d.get("choice", d.get("decision"))
        return {"execute": "operator: Execute", "edit": "operator: Edit the tree",
                "cancel": "operator: Cancel — nothing moved"}.get(str(choice), f"operator: {choice}")
    if kind == "execution_started":
        return f"executing tree {str(d.get('tree_id'))[:12]}…"
    if kind == "tick":
        changed = ", ".join(f"{k}={v}" for k, v in (d.get("statuses") or {}).items() if v != "IDLE")
        return f"tick {d.get('tick')}: {changed}" if changed else None
    if kind == "cancel_requested":
        return "cancel requested: stopping the robot"
    if kind in ("execution_finished", "result"):  # the console logs "execution_finished", graft run "result"
        return f"result: {d.get('status')}: {d.get('message') or ''} ({d.get('ticks')} ticks, {duration(d.get('runtime_ms'))})"
    if kind == "world_reset":
        return "world reset"
    if kind == "synth_changed":
        return f"synthesizer: {d.get('synth')}"
    if kind == "model_changed":
        return f"model: {d.get('model') or 'the default'} ({d.get('synth')})"
    if kind == "rootstocks_changed":
        kept = ", remembered for the next sessions" if d.get("remembered") else ""
        return f"rootstocks {'on (M-Core)' if d.get('rootstocks') else 'off (B1)'}{kept}: restarting the robot session"
    if kind == "exported":
        return f"exported the tree as {d.get('format')} to {d.get('path')}"
    if kind == "notice":
        return str(d.get("message"))
    if kind == "session_ended":
        return "session ended"
    if kind == "error":
        return f"error: {d.get('message')}"
    return None


def error_text(error: dict[str, Any]) -> str:
    """One gate problem in words: ``code node: message``."""
    return f"{error.get('code')} {error.get('node')}: {error.get('message')}"


def error_lines(data: dict[str, Any]) -> list[tuple[str, str]]:
    """The errors of an ``attempt_errors`` event as (words, hint), at most ERRORS_SHOWN. The first is
    the one the event's own line names: a printer adds its hint to that line and lists the others."""
    return [(printable(error_text(error)), printable(error.get("hint") or ""))
            for error in (data.get("errors") or [])[:ERRORS_SHOWN]]


def duration(ms: Any) -> str:
    """12.3 ms, 9.9 s: run times as people read them."""
    try:
        value = float(ms)
    except (TypeError, ValueError):
        return "?"
    return f"{value / 1000:.1f} s" if value >= 1000 else f"{value:.0f} ms"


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


def _print_event(console: Any, event: LogEvent, tree: Any, statuses: dict[str, str]) -> tuple[Any, dict[str, str]]:
    """Print one event of a headless replay; returns the tree and statuses shown so far."""
    from console.render import parse_tree, rich_tree
    from console.widgets.world import world_change, world_lines

    kind, data = event.kind, event.data
    line = describe_event(kind, data)
    if kind == "tick":
        _merge(statuses, data.get("statuses") or {})
        return tree, statuses  # the tree with its final statuses is printed at the end of the execution
    errors = error_lines(data) if kind == "attempt_errors" else []
    if line:
        console.print(f"[dim]{event.seq:>4}[/] {_escape(line)}{hint_markup(errors[0][1] if errors else '')}")
    for text, hint in errors[1:]:
        console.print(f"       {_escape(text)}{hint_markup(hint)}")
    if kind == "plan":
        tree, statuses = data.get("tree"), {}
        parsed = parse_tree(tree) if tree is not None else None
        if parsed is not None:
            console.print(rich_tree(parsed))
        for step in data.get("summary") or []:
            console.print("       " + _escape(step))
        for note in data.get("notes") or []:
            console.print(f"       [yellow]note:[/] {_escape(note)}")
    elif kind in ("execution_finished", "result"):
        parsed = parse_tree(tree) if tree is not None else None
        if parsed is not None:
            console.print(rich_tree(parsed, _merge(statuses, data.get("statuses") or {})))
        for change in world_change(data.get("world_before"), data.get("world_after")):
            console.print(f"       changed: {_escape(change)}")
        for world in world_lines(data.get("world_after")):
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
