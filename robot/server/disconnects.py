"""Stop the robot when an HTTP client drops the request that is running its tree.

A 2025-protocol (stateful) streamable-HTTP session outlives its connections on purpose: a client
may lose a stream and resume it, so the MCP server keeps a tool call running when the POST that
carries it disconnects. For a tree that drives a robot that is the wrong default — a client that
was killed would leave the robot moving until the tree's timeout. This ASGI middleware watches
the POSTs that run a tree (``tools/call`` of execute_bt or send_to_robot); when one drops before
its answer was sent, it delivers, on the client's behalf, the ``notifications/cancelled`` a client
sends when it gives up a request. The server then halts the tree as for any cancel. (This server
keeps no event store, so a dropped stream could not be resumed in any case.)

Which requests run a tree is read from the JSON-RPC body itself, parsed (bounded by the SDK's own
body limit) with the parser the SDK itself uses, whatever its escapes: a name written
``"execute\u005fbt"``, a body sent in chunks, a batch are all watched. Matching the tool name as bytes was not enough.

Sessionless (2026) requests need none of this: the SDK cancels such a request when its connection
goes, and they carry no ``Mcp-Session-Id``, so they pass straight through.
"""

from __future__ import annotations

import json
import logging
from typing import Any

import anyio
import pydantic_core
from starlette.types import ASGIApp, Message, Receive, Scope, Send

log = logging.getLogger("graft.server")

#: The tools whose request runs a tree on the robot.
RUNS_A_TREE = frozenset({"execute_bt", "send_to_robot"})

#: A request body larger than this is passed on unread (a tree is at most 1 MB of text, and the
#: server refuses more; an oversized body is not a tree that will run).
MAX_WATCHED_BODY = 4 * 1024 * 1024

SESSION_HEADER = b"mcp-session-id"


class CancelOnDisconnect:
    """ASGI middleware: a dropped tree-running POST of a stateful session is cancelled."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope.get("method") != "POST" or not _header(scope, SESSION_HEADER):
            await self.app(scope, receive, send)
            return
        buffered, request_ids = await _read_request(receive)
        if not request_ids:
            await self.app(scope, _replay(buffered, receive), send)
            return
        answered = False

        async def watch_send(message: Message) -> None:
            nonlocal answered
            if message["type"] == "http.response.body" and not message.get("more_body", False):
                answered = True
            await send(message)

        async with anyio.create_task_group() as tg:
            replay = _replay(buffered, receive)

            async def watch_receive() -> Message:
                message = await replay()
                if message["type"] == "http.disconnect" and not answered:
                    for request_id in request_ids:
                        tg.start_soon(self._cancel, scope, request_id)
                return message

            await self.app(scope, watch_receive, watch_send)

    async def _cancel(self, scope: Scope, request_id: Any) -> None:
        session = _header(scope, SESSION_HEADER).decode("latin-1")
        log.warning("the HTTP client of session %s dropped tree request %r before its answer; cancelling it",
                    session[:64], request_id)
        body = json.dumps({"jsonrpc": "2.0", "method": "notifications/cancelled",
                           "params": {"requestId": request_id, "reason": "the client's connection was lost"}}).encode()
        replaced = {b"content-length", b"content-type", b"accept"}
        headers = [(k, v) for k, v in scope["headers"] if k.lower() not in replaced]
        headers += [(b"content-type", b"application/json"), (b"accept", b"application/json, text/event-stream"),
                    (b"content-length", str(len(body)).encode())]
        status: list[int] = []

        async def send(message: Message) -> None:
            if message["type"] == "http.response.start":
                status.append(int(message["status"]))

        try:
            await self.app({**scope, "headers": headers}, _replay([_body(body)], None), send)
        except Exception:  # noqa: BLE001 - the server is going away too; nothing is left to stop
            log.exception("could not cancel the dropped request %r", request_id)
            return
        if status and status[0] >= 400:
            log.error("cancelling the dropped request %r was refused (HTTP %d)", request_id, status[0])


async def _read_request(receive: Receive) -> tuple[list[Message], list[Any]]:
    """Read the request body (up to a bound); return the messages read and the JSON-RPC ids of the
    tree-running tool calls in it (a batch may hold several; none for anything else)."""
    messages: list[Message] = []
    size, more = 0, True
    while more:
        message = await receive()
        messages.append(message)
        if message["type"] != "http.request":
            return messages, []
        size += len(message.get("body", b""))
        more = bool(message.get("more_body", False))
        if size > MAX_WATCHED_BODY:  # the SDK answers 413 to it: nothing will run
            return messages, []
    body = b"".join(m.get("body", b"") for m in messages)
    if _plainly_not_a_tree_call(body):
        return messages, []
    try:
        # The parser the SDK reads the body with, so that the two cannot disagree about what a
        # body asks for: whatever the SDK would run, this sees.
        request = pydantic_core.from_json(body)
    except ValueError:
        return messages, []
    requests = request if isinstance(request, list) else [request]
    return messages, [item["id"] for item in requests if _runs_a_tree(item)]


def _plainly_not_a_tree_call(body: bytes) -> bool:
    """True when the body cannot name a tree-running tool, known without parsing it: text with no
    escape at all (no backslash) and no NUL byte spells a name only literally."""
    return b"\\" not in body and b"\x00" not in body and not any(name.encode() in body for name in RUNS_A_TREE)


def _runs_a_tree(request: Any) -> bool:
    if not isinstance(request, dict) or request.get("method") != "tools/call" or "id" not in request:
        return False
    params = request.get("params")
    return isinstance(params, dict) and params.get("name") in RUNS_A_TREE


def _replay(messages: list[Message], receive: Receive | None) -> Receive:
    """A receive channel that gives back what was already read, then the live one (or, for a
    synthetic request, a disconnect: nothing more will come)."""
    pending = list(messages)

    async def replayed() -> Message:
        if pending:
            return pending.pop(0)
        if receive is None:
            return {"type": "http.disconnect"}
        return await receive()

    return replayed


def _body(body: bytes) -> Message:
    return {"type": "http.request", "body": body, "more_body": False}


def _header(scope: Scope, name: bytes) -> bytes:
    return next((v for k, v in scope.get("headers", []) if k.lower() == name), b"")
