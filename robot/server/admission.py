"""Who may hold a connection to the HTTP robot: connections that have not shown the token are few
and short-lived, so they can never crowd out the owner's (and its cancel_execution).

Without this, anyone who reaches the port could open a few hundred sockets and send nothing
(uvicorn has no timeout before the first request, and no cap that spares the owner): under a
256-descriptor limit a legitimate call timed out after 8 s. Here a connection is *unproven* until
one of its requests passes the bearer-token check. Unproven connections

- are closed :data:`HEADER_TIMEOUT_S` after they opened (the request line and headers of an honest
  client arrive within milliseconds);
- are at most :data:`MAX_UNPROVEN` at a time: one more closes the oldest unproven one, so a flood
  cycles through its own sockets while a new honest connection, which proves itself at once, stays.

Proven connections are the owner's: they keep uvicorn's own keep-alive timeout and are not capped
here, which is the headroom a cancel needs while the port is flooded. The total stays bounded by
the unproven cap plus the owner's own connections, well under the process's descriptor limit.
"""

from __future__ import annotations

import asyncio
import logging
from collections import OrderedDict
from typing import Any

from uvicorn.protocols.http.h11_impl import H11Protocol

log = logging.getLogger("graft.server")

#: Seconds a connection may stay open without a request that carried the token.
HEADER_TIMEOUT_S = 10.0
#: Connections without a proven request at a time; one more closes the oldest of them.
MAX_UNPROVEN = 64
#: uvicorn's own idle timeout between two requests of a proven connection (its default, stated).
KEEP_ALIVE_S = 5.0

Peer = tuple[str, int]


class Admission:
    """The unproven connections of one server, oldest first."""

    def __init__(self, max_unproven: int = MAX_UNPROVEN, header_timeout_s: float = HEADER_TIMEOUT_S) -> None:
        self.max_unproven = max_unproven
        self.header_timeout_s = header_timeout_s
        self._unproven: OrderedDict[Peer, tuple[asyncio.Transport, asyncio.TimerHandle]] = OrderedDict()
        self.closed = 0

    def opened(self, peer: Peer | None, transport: asyncio.Transport, loop: asyncio.AbstractEventLoop) -> None:
        if peer is None:  # not a TCP peer (a Unix socket): nobody else can reach it
            return
        timer = loop.call_later(self.header_timeout_s, self._expire, peer)
        self._unproven[peer] = (transport, timer)
        while len(self._unproven) > self.max_unproven:
            oldest, (old_transport, old_timer) = self._unproven.popitem(last=False)
            old_timer.cancel()
            self._close(oldest, old_transport, "more unproven connections than allowed")

    def proven(self, peer: Peer | None) -> None:
        """A request of this connection carried the token: it is the owner's from now on."""
        entry = self._unproven.pop(peer, None) if peer is not None else None
        if entry is not None:
            entry[1].cancel()

    def gone(self, peer: Peer | None) -> None:
        entry = self._unproven.pop(peer, None) if peer is not None else None
        if entry is not None:
            entry[1].cancel()

    @property
    def unproven(self) -> int:
        return len(self._unproven)

    def _expire(self, peer: Peer) -> None:
        entry = self._unproven.pop(peer, None)
        if entry is not None:
            self._close(peer, entry[0], f"no authorized request within {self.header_timeout_s:g} s")

    def _close(self, peer: Peer, transport: asyncio.Transport, why: str) -> None:
        self.closed += 1
        if self.closed == 1 or self.closed % 100 == 0:  # a flood is worth a line, not a line per socket
            log.warning("closing a connection from %s: %s (%d closed so far)", peer[0], why, self.closed)
        transport.abort()


def admitting_protocol(admission: Admission) -> type[H11Protocol]:
    """uvicorn's h11 protocol, telling ``admission`` when a connection opens and closes."""

    class AdmittingProtocol(H11Protocol):
        def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
            super().connection_made(transport)
            admission.opened(self.client, transport, self.loop)

        def connection_lost(self, exc: Exception | None) -> None:
            admission.gone(self.client)
            super().connection_lost(exc)

    return AdmittingProtocol


def peer_of(scope: dict[str, Any]) -> Peer | None:
    client = scope.get("client")
    return (str(client[0]), int(client[1])) if client else None
