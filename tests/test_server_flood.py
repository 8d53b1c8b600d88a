"""A flood of connections that never prove themselves cannot keep the owner from stopping the robot.

A few hundred sockets are opened to a real ``graft serve --transport http`` running under a
256-descriptor limit (the attack that made a legitimate call time out after 8 s): half of them send
nothing, half a request line and one header and then nothing (slow loris). Meanwhile the owner's
client opens a session and calls cancel_execution, which must answer within a second. The flood
stops by itself: every socket is closed at the end, and the server's header timeout bounds it too.
"""

from __future__ import annotations

import socket
import time
from pathlib import Path

import anyio
import httpx2
from mcp import Client
from mcp.client.streamable_http import streamable_http_client

from robot.server.admission import MAX_UNPROVEN
from tests.test_server_http import start_server

FLOOD = 300
FD_LIMIT = 256


def _flood(port: int, count: int) -> list[socket.socket]:
    sockets: list[socket.socket] = []
    for n in range(count):
        sock = socket.socket()
        sock.settimeout(2.0)
        try:
            sock.connect(("127.0.0.1", port))
            if n % 2:
                sock.sendall(b"POST /mcp HTTP/1.1\r\nHost: 127.0.0.1\r\n")
        except OSError:  # the backlog is full: that is the flood working
            sock.close()
            continue
        sockets.append(sock)
    return sockets


async def test_cancel_answers_within_a_second_under_a_connection_flood(tmp_path: Path) -> None:
    server = start_server(tmp_path, fd_limit=FD_LIMIT)
    port = int(server.url.rsplit(":", 1)[1].split("/")[0])
    sockets: list[socket.socket] = []
    try:
        sockets = await anyio.to_thread.run_sync(_flood, port, FLOOD)
        assert len(sockets) >= FLOOD // 2, "the flood did not even connect"
        http = httpx2.AsyncClient(headers={"Authorization": f"Bearer {server.token}"}, timeout=httpx2.Timeout(5.0))
        with anyio.fail_after(20):
            async with Client(streamable_http_client(server.url, http_client=http), cache=None) as client:
                started = time.perf_counter()
                result = await client.call_tool("cancel_execution", {})
                elapsed = time.perf_counter() - started
        assert not result.is_error, result
        assert elapsed < 1.0, f"cancel_execution took {elapsed:.2f} s under the flood"
        assert "more unproven connections than allowed" in server.log(), server.log()[-2000:]
    finally:
        for sock in sockets:
            sock.close()
        server.stop()
    assert MAX_UNPROVEN < FD_LIMIT // 2, "the cap leaves the owner room below the descriptor limit"
