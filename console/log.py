"""The session log: every event of a console session, one JSON line each, on disk at once.

Each line is ``{"seq", "t" (unix time), "kind", "data"}``. A line is written, flushed and synced
before ``append`` returns, so a crash (even ``kill -9``) loses at most the line being written;
:func:`read_events` stops cleanly at a torn last line. Replay reads these files and never talks to
a robot.
"""

from __future__ import annotations

import json
import os
import threading
import time
from collections.abc import Iterator
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from platformdirs import user_data_dir
from pydantic import BaseModel, Field


class LogEvent(BaseModel):
    """One logged event."""

    seq: int
    t: float
    kind: str
    data: dict[str, Any] = Field(default_factory=dict)


def sessions_dir() -> Path:
    """Where session logs live: $GRAFT_DATA_DIR/sessions, else the user data dir."""
    base = os.environ.get("GRAFT_DATA_DIR") or user_data_dir("graft", appauthor=False)
    return Path(base) / "sessions"


class SessionLog:
    """Append-only JSONL writer; safe to call from the app's workers (one lock per log)."""

    def __init__(self, path: Path | None = None, sync: bool = True) -> None:
        if path is None:
            stamp = datetime.now(timezone.utc).strftime("%Y%m%d-%H%M%S")
            path = sessions_dir() / f"session-{stamp}-{os.getpid()}.jsonl"
        path.parent.mkdir(parents=True, exist_ok=True)
        self.path = path
        self.sync = sync
        self._lock = threading.Lock()
        self._seq = 0
        self._file = path.open("a", encoding="utf-8")

    def append(self, kind: str, data: dict[str, Any] | None = None) -> LogEvent:
        with self._lock:
            self._seq += 1
            event = LogEvent(seq=self._seq, t=time.time(), kind=kind, data=data or {})
            line = json.dumps(event.model_dump(), ensure_ascii=False, default=str)
            self._file.write(line + "\n")
            self._file.flush()
            if self.sync:
                os.fsync(self._file.fileno())
            return event

    def close(self) -> None:
        with self._lock:
            if not self._file.closed:
                self._file.close()

    def __enter__(self) -> SessionLog:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def read_events(path: Path) -> Iterator[LogEvent]:
    """Every whole event in a log, in order; a torn or corrupt line ends the log there."""
    with path.open("r", encoding="utf-8", errors="replace") as handle:
        for line in handle:
            if not line.endswith("\n"):
                return  # the last line was being written when the console died
            try:
                yield LogEvent.model_validate_json(line)
            except ValueError:
                return


def latest_log() -> Path | None:
    logs = sorted(sessions_dir().glob("session-*.jsonl"))
    return logs[-1] if logs else None
