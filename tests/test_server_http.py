"""`graft serve --transport http`: bearer token, DNS-rebinding protection, clean shutdown."""

from __future__ import annotations

import json
import os
import re
import secrets
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import anyio
import httpx2
import pytest
from mcp import Client
from mcp.client.streamable_http import streamable_http_client

from robot.server.auth import TokenError, is_loopback, load_token
from tests.test_server import PICK_BREAD, TOOLS, structured

ROOT = Path(__file__).resolve().parent.parent
INITIALIZE = {"jsonrpc": "2.0", "id": 1, "method": "initialize",
              "params": {"protocolVersion": "2025-06-18", "capabilities": {},
                         "clientInfo": {"name": "probe", "version": "0"}}}
MCP_HEADERS = {"content-type": "application/json", "accept": "application/json, text/event-stream"}


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@dataclass
class HttpServer:
    process: subprocess.Popen[bytes]
    url: str
    token: str
    stderr: Path

    def log(self) -> str:
        return self.stderr.read_text()

    def stop(self, signum: int = signal.SIGTERM, timeout: float = 15) -> int:
        if self.process.poll() is None:
            self.process.send_signal(signum)
            try:
                self.process.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        return self.process.returncode


def start_server(tmp: Path, *args: str, token: str | None = None, log_level: str = "info",
                 fd_limit: int | None = None) -> HttpServer:
    """``graft serve --transport http`` on a free port; ``fd_limit`` caps its open descriptors."""
    import resource

    def limit() -> None:
        if fd_limit is not None:
            resource.setrlimit(resource.RLIMIT_NOFILE, (fd_limit, fd_limit))

    port = free_port()
    token = token or secrets.token_urlsafe(32)
    env = {**os.environ, "GRAFT_TOKEN": token, "PYTHONUNBUFFERED": "1"}
    stderr = tmp / f"serve-{port}.log"
    with stderr.open("w") as errlog:
        process = subprocess.Popen(
            [sys.executable, "-m", "graft", "serve", "--transport", "http", "--port", str(port),
             "--log-level", log_level, *args],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=errlog, env=env, cwd=ROOT, preexec_fn=limit)
    server = HttpServer(process, f"http://127.0.0.1:{port}/mcp", token, stderr)
    deadline = time.monotonic() + 30
    while "Application startup complete" not in server.log():
        if process.poll() is not None or time.monotonic() > deadline:
            server.stop()
            raise RuntimeError(f"graft serve did not start:\n{server.log()}")
        time.sleep(0.05)
    return server


@pytest.fixture(scope="module")
def http_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[HttpServer]:
    server = start_server(tmp_path_factory.mktemp("http"))
    yield server
    server.stop()


def authorized(token: str) -> httpx2.AsyncClient:
    return httpx2.AsyncClient(headers={"Authorization": f"Bearer {token}"}, timeout=httpx2.Timeout(30.0))


async def call(client: Client, tool: str, **arguments: Any) -> dict[str, Any]:
    return structured(await client.call_tool(tool, arguments))


async def test_with_the_token_the_sdk_client_works_and_runs_a_pick(http_server: HttpServer) -> None:
    async with Client(streamable_http_client(http_server.url, http_client=authorized(http_server.token)),
                      cache=None) as client:
        assert {t.name for t in (await client.list_tools()).tools} == TOOLS
        assert "pantry" in (await call(client, "get_world_vocabulary"))["locations"]
        await call(client, "reset_world")
        ticks: list[float] = []

        async def on_progress(value: float, total: float | None, message: str | None) -> None:
            ticks.append(value)

        result = structured(await client.call_tool("send_to_robot", {"bt": PICK_BREAD}, progress_callback=on_progress))
        assert result["execution"]["status"] == "SUCCESS"
        assert result["execution"]["world_after"]["held_category"] == "bread"
        assert ticks


async def test_the_console_session_over_http_gets_words_and_the_snapshot_of_each_tick(http_server: HttpServer) -> None:
    from console.session import Progress, RobotSession, RobotTarget

    ticks: list[Progress] = []

    async def on_progress(progress: Progress) -> None:
        ticks.append(progress)

    target = RobotTarget(transport="http", url=http_server.url, token=http_server.token)
    async with RobotSession(target) as session:
        await session.call("reset_world")
        verdict = await session.call("validate_bt", {"bt": PICK_BREAD})
        result = await session.call("execute_bt", {"tree_id": verdict["tree_id"]}, progress=on_progress)
    assert result["status"] == "SUCCESS" and ticks, [(t.value, t.message) for t in ticks]
    assert [t.value for t in ticks] == sorted(t.value for t in ticks), "in order"
    assert all(re.fullmatch(r".+: (RUNNING|SUCCESS|FAILURE), \d/4 nodes done", t.message or "") for t in ticks), ticks
    assert ticks[0].snapshot is not None and ticks[0].snapshot["full"] and "root/0" in ticks[0].snapshot["statuses"]
    assert ticks[-1].snapshot is not None and ticks[-1].snapshot["statuses"].get("root") == "SUCCESS"


async def test_a_legacy_session_over_http_counts_its_own_attempts(http_server: HttpServer) -> None:
    async with Client(streamable_http_client(http_server.url, http_client=authorized(http_server.token)),
                      cache=None, mode="legacy") as client:
        assert (await call(client, "validate_bt", bt=PICK_BREAD))["attempt"] == 1
        assert (await call(client, "validate_bt", bt=PICK_BREAD))["attempt"] == 2
    async with Client(streamable_http_client(http_server.url, http_client=authorized(http_server.token)),
                      cache=None, mode="legacy") as other:
        assert (await call(other, "validate_bt", bt=PICK_BREAD))["attempt"] == 1


@pytest.mark.parametrize("headers", [{}, {"Authorization": "Bearer not-the-token-at-all-0000"},
                                     {"Authorization": "Basic dXNlcjpwYXNz"}, {"Authorization": "Bearer"}],
                         ids=["none", "wrong", "basic", "empty"])
async def test_requests_without_the_right_token_get_401(http_server: HttpServer, headers: dict[str, str]) -> None:
    async with httpx2.AsyncClient() as http:
        response = await http.post(http_server.url, json=INITIALIZE, headers={**MCP_HEADERS, **headers})
        assert response.status_code == 401
        assert response.headers["www-authenticate"].startswith("Bearer")
        get = await http.get(http_server.url, headers=headers)
        assert get.status_code == 401


async def test_a_foreign_host_header_gets_421_even_with_the_token(http_server: HttpServer) -> None:
    async with authorized(http_server.token) as http:
        ok = await http.post(http_server.url, json=INITIALIZE, headers=MCP_HEADERS)
        assert ok.status_code == 200
        foreign = await http.post(http_server.url, json=INITIALIZE, headers={**MCP_HEADERS, "Host": "evil.example:80"})
        assert foreign.status_code == 421


def test_a_non_loopback_host_without_a_token_is_refused() -> None:
    env = {k: v for k, v in os.environ.items() if k != "GRAFT_TOKEN"}
    done = subprocess.run([sys.executable, "-m", "graft", "serve", "--transport", "http", "--host", "0.0.0.0",
                           "--port", str(free_port())], capture_output=True, text=True, env=env, cwd=ROOT, timeout=60)
    assert done.returncode == 2
    assert "refusing" in done.stderr and "0.0.0.0" in done.stderr and "GRAFT_TOKEN" in done.stderr


def test_tokens_are_read_from_a_file_or_the_environment_and_checked(tmp_path: Path) -> None:
    token_file = tmp_path / "token"
    token_file.write_text("  s3cret-token-from-a-file-0123  \n")
    assert load_token(token_file, environ={"GRAFT_TOKEN": "ignored-when-a-file-is-given"}) == "s3cret-token-from-a-file-0123"
    assert load_token(None, environ={"GRAFT_TOKEN": "from-the-environment-0123"}) == "from-the-environment-0123"
    assert load_token(None, environ={}) is None
    for content, problem in (("abc", "shorter than"), ("", "empty"), ("two words here, long enough", "whitespace")):
        token_file.write_text(content)
        with pytest.raises(TokenError, match=problem) as raised:
            load_token(token_file, environ={})
        assert not content or content not in str(raised.value)
    with pytest.raises(TokenError, match="cannot read"):
        load_token(tmp_path / "missing", environ={})
    assert is_loopback("127.0.0.1") and is_loopback("::1") and is_loopback("localhost") and is_loopback("127.8.0.1")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.5") and not is_loopback("robot.local")


async def test_sigterm_shuts_down_cleanly_and_the_token_is_never_logged(tmp_path: Path) -> None:
    token_file = tmp_path / "token"
    token = secrets.token_hex(24)
    token_file.write_text(token + "\n")
    server = start_server(tmp_path, "--token-file", str(token_file), token="unused-env-token-0123456789",
                          log_level="debug")
    try:
        async with Client(streamable_http_client(server.url, http_client=authorized(token)), cache=None) as client:
            assert (await call(client, "send_to_robot", bt=PICK_BREAD))["executed"]
        async with httpx2.AsyncClient() as http:
            wrong = await http.post(server.url, json=INITIALIZE,
                                    headers={**MCP_HEADERS, "Authorization": f"Bearer {token[:-1]}x"})
            assert wrong.status_code == 401
            env_token = await http.post(server.url, json=INITIALIZE,
                                        headers={**MCP_HEADERS, "Authorization": "Bearer unused-env-token-0123456789"})
            assert env_token.status_code == 401  # --token-file wins over $GRAFT_TOKEN
    finally:
        code = server.stop(signal.SIGTERM)
    log = server.log()
    assert code == 0, log
    assert "exiting (signal SIGTERM)" in log and "robot pyrobosim shut down" in log
    assert token not in log and token[:-1] not in log and "unused-env-token" not in log


@pytest.mark.parametrize("mode", ["auto", "legacy"])
async def test_a_client_that_goes_away_mid_execution_halts_the_tree(http_server: HttpServer, mode: str) -> None:
    """A long tree (1000 round trips) is abandoned after a few ticks; a fresh connection must find
    the robot idle and the execution CANCELLED, not still running."""
    import anyio

    from tests.test_server import FAR_AND_BACK

    long_tree = {"root": {**FAR_AND_BACK["root"], "num_success": 1000}}
    ticking = anyio.Event()

    async def on_progress(value: float, total: float | None, message: str | None) -> None:
        if value >= 5:
            ticking.set()

    with anyio.fail_after(30):
        async with Client(streamable_http_client(http_server.url, http_client=authorized(http_server.token)),
                          cache=None, mode=mode) as client:
            await call(client, "reset_world")
            async with anyio.create_task_group() as tg:
                tg.start_soon(lambda: client.call_tool("send_to_robot", {"bt": long_tree}, progress_callback=on_progress))
                await ticking.wait()
                tg.cancel_scope.cancel()
        await anyio.sleep(0.3)
        async with Client(streamable_http_client(http_server.url, http_client=authorized(http_server.token)),
                          cache=None) as fresh:
            status = await call(fresh, "get_execution_status")
            assert status["running"] is False, status
            assert status["last_result"]["status"] == "CANCELLED"
            first = (await call(fresh, "get_world_state"))["robot_pose"]
            await anyio.sleep(0.3)
            assert (await call(fresh, "get_world_state"))["robot_pose"] == first


@pytest.mark.parametrize("mode", ["auto", "legacy"])
async def test_a_client_killed_mid_execution_over_http_stops_the_robot(tmp_path: Path, mode: str) -> None:
    """SIGKILL leaves no cancel and no session close behind. A legacy (2025, stateful) session
    outlives its connections, so the server must notice the dropped request itself."""
    server = start_server(tmp_path)
    try:
        async with Client(streamable_http_client(server.url, http_client=authorized(server.token)),
                          cache=None, mode=mode) as polite:  # a tree that ends on its own is not cancelled
            result = structured(await polite.call_tool("send_to_robot", {"bt": PICK_BREAD}))
            assert result["execution"]["status"] == "SUCCESS"
        client = subprocess.Popen([sys.executable, str(ROOT / "tests" / "http_tree_client.py"), server.url,
                                   server.token, mode], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            assert client.stdout is not None and client.stdout.readline().strip() == "ticking", client.stderr
        finally:
            client.kill()
            client.wait()
        async with Client(streamable_http_client(server.url, http_client=authorized(server.token)),
                          cache=None) as fresh:
            deadline = time.monotonic() + 10
            while (status := await call(fresh, "get_execution_status"))["running"]:
                assert time.monotonic() < deadline, f"the robot still runs the dead client's tree: {status}"
                await anyio.sleep(0.1)
            assert status["last_result"]["status"] == "CANCELLED"
            first = (await call(fresh, "get_world_state"))["robot_pose"]
            await anyio.sleep(0.3)
            assert (await call(fresh, "get_world_state"))["robot_pose"] == first
    finally:
        server.stop()
    dropped = server.log().count("dropped tree request")
    assert dropped == (1 if mode == "legacy" else 0), server.log()


@pytest.mark.parametrize("how", ["escaped", "chunked", "escaped-chunked"])
async def test_a_dropped_tree_call_is_halted_however_its_body_is_written(http_server: HttpServer, how: str) -> None:
    """A 2025 session's client writes the tool name with JSON escapes (``"send\\u005fto\\u005frobot"``)
    or sends the body in chunks, then drops the connection mid-run: the robot must stop all the same."""
    from tests.test_server import FAR_AND_BACK

    long_tree = {"root": {**FAR_AND_BACK["root"], "num_success": 1000}}
    call_body = json.dumps({"jsonrpc": "2.0", "id": 2, "method": "tools/call",
                            "params": {"name": "send_to_robot", "arguments": {"bt": long_tree},
                                       "_meta": {"progressToken": "p"}}}).encode()
    if how.startswith("escaped"):
        call_body = call_body.replace(b'"send_to_robot"', b'"send\\u005fto\\u005frobot"')
        assert b"send_to_robot" not in call_body

    async def chunked() -> Any:
        for start in range(0, len(call_body), 16):
            yield call_body[start:start + 16]

    with anyio.fail_after(30):
        async with authorized(http_server.token) as http:
            opened = await http.post(http_server.url, json=INITIALIZE, headers=MCP_HEADERS)
            session = {**MCP_HEADERS, "mcp-session-id": opened.headers["mcp-session-id"],
                       "mcp-protocol-version": "2025-06-18"}
            await http.post(http_server.url, json={"jsonrpc": "2.0", "method": "notifications/initialized"}, headers=session)
            await http.post(http_server.url, json={"jsonrpc": "2.0", "id": 1, "method": "tools/call",
                                                   "params": {"name": "reset_world", "arguments": {}}}, headers=session)
            content = chunked() if how.endswith("chunked") else call_body
            async with http.stream("POST", http_server.url, content=content, headers=session) as response:
                assert response.status_code == 200
                ticks = 0
                async for line in response.aiter_lines():
                    ticks += "notifications/progress" in line
                    if ticks >= 3:
                        break  # leaving the block drops the connection, as a killed client would
        async with Client(streamable_http_client(http_server.url, http_client=authorized(http_server.token)),
                          cache=None) as fresh:
            deadline = time.monotonic() + 10
            while (status := await call(fresh, "get_execution_status"))["running"]:
                assert time.monotonic() < deadline, f"the robot still runs the dropped tree: {status}"
                await anyio.sleep(0.1)
            assert status["last_result"]["status"] == "CANCELLED", status
    assert "dropped tree request 2" in http_server.log()
