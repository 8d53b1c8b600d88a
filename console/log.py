"""The session log: every event of a console session, one JSON line each, on disk at once.

Each line is ``{"v", "seq", "t" (unix time), "kind", "data"}``: ``kind`` and ``data`` are one event of
the union in console/events.py, ``v`` the version of that union (a line without one is of the
first version, which :func:`console.events.event_from` still reads). A line is written, flushed and synced
before ``append`` returns, so a crash (even ``kill -9``) loses at most the line being written;
:func:`read_events` stops cleanly at a torn last line. Replay reads these files and never talks to
a robot.

A log that cannot be written never stops what it records: a log that cannot be created is a
:class:`LogUnwritable` for the command to report (a usage error: the operator chose the place); a
write that fails later (a full disk, a removed mount) is reported once to ``on_failure`` and the
log stops there, so its last line is at worst torn, never followed by more.
"""

from __future__ import annotations

import json
import os
import threading
import time
from collections.abc import Callable, Iterator
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from platformdirs import user_data_dir
from pydantic import BaseModel, Field

from console.events import SCHEMA_VERSION, SessionEvent, event_from


class LogEvent(BaseModel):
    """One logged event, as the line holds it (:meth:`typed` is the event it records)."""

    #: The schema version of the line (1: written before the events were typed, without ``"v"``).
    v: int = 1
    seq: int
    t: float
    kind: str
    data: dict[str, Any] = Field(default_factory=dict)
    #: The line of the file it was read from (not written: a log line does not name itself).
    line: int | None = Field(default=None, exclude=True)

    def typed(self) -> SessionEvent:
        """The event this line records (old names translated); raises ValidationError when its
        data is not the shape of its kind."""
        return event_from(self.kind, self.data)


class BadLine(BaseModel):
    """A line of a log that is not an event: its number and why."""

    line: int
    reason: str


def sessions_dir() -> Path:
    """Where session logs live: $GRAFT_DATA_DIR/sessions, else the user data dir."""
    base = os.environ.get("GRAFT_DATA_DIR") or user_data_dir("graft", appauthor=False)
    return Path(base) / "sessions"


class LogUnwritable(OSError):
    """The session log cannot be created where it was asked for; the message names the path."""

    def __init__(self, path: Path, reason: OSError) -> None:
        super().__init__(f"cannot write the session log {path}: {reason.strerror or reason}")
        self.path = path


class SessionLog:
    """Append-only JSONL writer; safe to call from the app's workers (one lock per log)."""

    def __init__(self, path: Path | None = None, sync: bool = True,
                 on_failure: Callable[[OSError], None] | None = None) -> None:
        if path is None:
            stamp = datetime.now(timezone.utc).strftime("%Y%m%d-%H%M%S")
            path = sessions_dir() / f"session-{stamp}-{os.getpid()}.jsonl"
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            self._file = path.open("a", encoding="utf-8")
        except OSError as exc:
            raise LogUnwritable(path, exc) from None
        self.path = path
        self.sync = sync
        self.on_failure = on_failure
        #: The write that failed (None while the log is whole); nothing is written after it.
        self.failure: OSError | None = None
        self._lock = threading.Lock()
        self._seq = 0

    def append(self, event: SessionEvent) -> LogEvent:
        """Write one event (flushed and synced); never raises for the disk's sake."""
        return self._write(event.kind, event.data())

    def _write(self, kind: str, data: dict[str, Any]) -> LogEvent:
        with self._lock:
            self._seq += 1
            event = LogEvent(v=SCHEMA_VERSION, seq=self._seq, t=time.time(), kind=kind, data=data)
            if self.failure is not None:
                return event
            line = json.dumps(event.model_dump(), ensure_ascii=False, default=str)
            try:
                self._file.write(line + "\n")
                self._file.flush()
                if self.sync:
                    os.fsync(self._file.fileno())
            except OSError as exc:
                self.failure = exc
                self._close_quietly()
                if self.on_failure is not None:
                    self.on_failure(exc)
            return event

    def _close_quietly(self) -> None:
        try:
            self._file.close()
        except OSError:  # the buffered rest cannot be written either
            pass

    def close(self) -> None:
        with self._lock:
            if not self._file.closed:
                self._close_quietly()

    def __enter__(self) -> SessionLog:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def read_events(path: Path) -> Iterator[LogEvent]:
    """Every whole event in a log, in order; a torn last line (the console died writing it) and
    corrupt lines are skipped (:func:`read_log` says which)."""
    for item in read_log(path):
        if isinstance(item, LogEvent):
            yield item


def read_log(path: Path) -> Iterator[LogEvent | BadLine]:
    """Each line of a log as its event, or as a :class:`BadLine` saying why it is none: a corrupt
    line in the middle costs that line only, never the rest of the log."""
    with path.open("r", encoding="utf-8", errors="replace") as handle:
        for number, line in enumerate(handle, 1):
            if not line.endswith("\n"):
                yield BadLine(line=number, reason="torn: the writer stopped in the middle of it")
                return
            if not line.strip():
                continue
            try:
                event = LogEvent.model_validate_json(line)
            except ValueError as exc:
                yield BadLine(line=number, reason=_first_error(exc))
                continue
            event.line = number
            yield event


def _first_error(exc: ValueError) -> str:
    errors = getattr(exc, "errors", None)
    if callable(errors):
        first = errors()[0]
        where = ".".join(str(part) for part in first.get("loc", ())) or "line"
        return f"not an event: {where}: {first.get('msg')}"
    return f"not an event: {exc}"


def latest_log() -> Path | None:
    logs = sorted(sessions_dir().glob("session-*.jsonl"))
    return logs[-1] if logs else None
