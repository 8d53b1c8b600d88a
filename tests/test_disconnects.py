"""Which HTTP requests the disconnect watch treats as running a tree, and that it hands every
request on unchanged (the end-to-end case, a SIGKILLed client, is in test_server_http.py)."""

from __future__ import annotations

import json
from typing import Any

import pytest

from robot.server.disconnects import MAX_WATCHED_BODY, _read_request, _replay


def chunks(body: bytes, size: int = 7) -> list[dict[str, Any]]:
    parts = [body[i:i + size] for i in range(0, len(body), size)] or [b""]
    return [{"type": "http.request", "body": part, "more_body": i < len(parts) - 1} for i, part in enumerate(parts)]


def channel(messages: list[dict[str, Any]]):
    pending = list(messages)

    async def receive() -> dict[str, Any]:
        return pending.pop(0) if pending else {"type": "http.disconnect"}

    return receive


def call(name: str, **extra: Any) -> bytes:
    return json.dumps({"jsonrpc": "2.0", "id": 7, "method": "tools/call",
                       "params": {"name": name, "arguments": {"tree_id": "abc"}}, **extra}).encode()


def escaped(text: bytes) -> bytes:
    """The tool name written with JSON escapes, as any client may write it."""
    return text.replace(b'"execute_bt"', b'"execute\\u005fbt"').replace(b'"send_to_robot"', b'"\\u0073end_to_robot"')


@pytest.mark.parametrize("body, expected", [
    (call("execute_bt"), [7]),
    (call("send_to_robot"), [7]),
    (call("validate_bt"), []),
    (json.dumps({"jsonrpc": "2.0", "method": "tools/call", "params": {"name": "execute_bt"}}).encode(), []),
    (b'{"method": "tools/call", "params": {"name": "execute_bt"', []),
    (json.dumps([json.loads(call("execute_bt")), {**json.loads(call("send_to_robot")), "id": "b"},
                 json.loads(call("validate_bt"))]).encode(), [7, "b"]),
    (b"\xff\xfe execute_bt", []),
    (escaped(call("execute_bt")), [7]),
    (escaped(call("send_to_robot")), [7]),
    (call("execute_bt").decode().encode("utf-16"), []),  # the SDK reads UTF-8 only: nothing of it runs
    (call("execute_bt").replace(b'"tools/call"', b'"tools\\/call"'), [7]),
], ids=["execute", "send", "validate", "notification", "torn-json", "batch", "not-utf8", "escaped-execute",
        "escaped-send", "utf-16", "escaped-method"])
async def test_only_a_tree_running_call_is_watched_and_the_body_is_replayed_whole(body: bytes, expected: Any) -> None:
    messages = chunks(body)
    read, request_id = await _read_request(channel(messages))
    assert request_id == expected
    replay = _replay(read, channel([]))
    again = [await replay() for _ in read]
    assert b"".join(m["body"] for m in again) == body
    assert (await replay())["type"] == "http.disconnect", "after the body, the live channel takes over"


async def test_an_oversized_body_is_passed_on_unread() -> None:
    body = call("execute_bt") + b" " * (2 * MAX_WATCHED_BODY)
    messages = chunks(body, size=1024 * 1024)
    read, request_id = await _read_request(channel(messages))
    assert request_id == [] and len(read) < len(messages)
    replay = _replay(read, channel(messages[len(read):]))
    assert b"".join([(await replay())["body"] for _ in messages]) == body
