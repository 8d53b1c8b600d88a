"""MCP progress as a client that draws the tree reads it: the words of each notification, and the
tick's structured snapshot from its ``_meta`` (robot/server/progress.py).

The SDK's progress callback passes only (progress, total, message); the ``_meta`` of a progress
notification reaches a client through its message handler. Over the SDK's in-process dispatcher
there is no notification at all (the server calls the callback directly), so a test that needs
the snapshot connects in-process with ``mode="legacy"`` (JSON-RPC over memory streams)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from mcp import Client
from mcp_types import ProgressNotification

from robot.server.progress import SNAPSHOT_META_KEY


@dataclass
class Tick:
    value: float
    message: str
    snapshot: dict[str, Any]


@dataclass
class ProgressLog:
    """A client's message handler that keeps every progress notification; also a progress
    callback (pass it as ``progress_callback`` so the client asks for progress at all)."""

    ticks: list[Tick] = field(default_factory=list)
    words: list[str] = field(default_factory=list)

    async def handle(self, message: Any) -> None:
        if isinstance(message, ProgressNotification):
            params = message.params
            self.ticks.append(Tick(params.progress, params.message or "", (params.meta or {}).get(SNAPSHOT_META_KEY)))

    async def callback(self, value: float, total: float | None, message: str | None) -> None:
        self.words.append(message or "")

    @property
    def snapshots(self) -> list[dict[str, Any]]:
        return [tick.snapshot for tick in self.ticks]


def progress_client(server: Any, log: ProgressLog, **options: Any) -> Client:
    """An in-process client over JSON-RPC whose progress notifications (with ``_meta``) go to ``log``."""
    return Client(server, mode="legacy", message_handler=log.handle, **options)
