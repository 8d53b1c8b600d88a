"""Access control beyond tests/test_server_http.py: who may reach the robot, and what may run on it.

test_server_http.py already covers: no/wrong/Basic/empty token -> 401, a foreign Host with the
token -> 421, 0.0.0.0 without a token refused, token files, the token never logged. Here:
rebinding variants (look-alike Host names, foreign Origins), the token check coming first, tokens
in the wrong place; tree ids that this server did not issue in this life (another server, a
restarted one, a hash computed by the client itself); one execution at a time when many clients
race for the robot; and the bind rules for every kind of address.
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator
from typing import Any

import anyio
import httpx2
import pytest
from mcp import Client
from mcp.client.streamable_http import streamable_http_client

from robot.backends.pyrobosim import PyRoboSimBackend
from robot.gate import tree_hash
from robot.server import create_server
from tests.test_server import FAR_AND_BACK, PICK_BREAD, call, error_text, structured
from tests.test_server_http import INITIALIZE, MCP_HEADERS, ROOT, HttpServer, authorized, free_port, start_server
from tests.trees import act, tree


@pytest.fixture(scope="module")
def realtime_http(tmp_path_factory: pytest.TempPathFactory) -> Iterator[HttpServer]:
    server = start_server(tmp_path_factory.mktemp("access"), "--realtime")
    yield server
    server.stop()


def port_of(server: HttpServer) -> int:
    return int(server.url.rsplit(":", 1)[1].split("/", 1)[0])


def http_client(server: HttpServer, **kwargs: Any) -> Client:
    return Client(streamable_http_client(server.url, http_client=authorized(server.token)), cache=None, **kwargs)


# --- who may reach the robot --------------------------------------------------------------------


@pytest.mark.parametrize("host", ["evil.example", "evil.example:{port}", "127.0.0.1.evil.example:{port}",
                                  "localhost.evil.example:{port}", "127.0.0.2:{port}", "127.0.0.1", "0.0.0.0:{port}",
                                  "[::ffff:127.0.0.1]:{port}"])
async def test_a_host_header_that_does_not_name_this_server_is_refused(realtime_http: HttpServer, host: str) -> None:
    """DNS rebinding: a page on evil.example whose name now resolves to 127.0.0.1 makes the browser
    send Host: evil.example. Look-alikes and other loopback spellings are refused the same way."""
    headers = {**MCP_HEADERS, "Host": host.format(port=port_of(realtime_http))}
    async with authorized(realtime_http.token) as http:
        response = await http.post(realtime_http.url, json=INITIALIZE, headers=headers)
    assert response.status_code == 421, response.text


@pytest.mark.parametrize("host", ["127.0.0.1:{port}", "localhost:{port}"])
async def test_the_names_of_this_server_are_accepted(realtime_http: HttpServer, host: str) -> None:
    headers = {**MCP_HEADERS, "Host": host.format(port=port_of(realtime_http)),
               "Origin": f"http://{host.format(port=port_of(realtime_http))}"}
    async with authorized(realtime_http.token) as http:
        assert (await http.post(realtime_http.url, json=INITIALIZE, headers=headers)).status_code == 200


@pytest.mark.parametrize("origin", ["http://evil.example", "http://evil.example:{port}", "null",
                                    "http://127.0.0.1.evil.example:{port}", "https://localhost.evil.example"])
async def test_a_foreign_origin_is_refused_even_with_the_right_host_and_token(realtime_http: HttpServer, origin: str) -> None:
    headers = {**MCP_HEADERS, "Origin": origin.format(port=port_of(realtime_http))}
    async with authorized(realtime_http.token) as http:
        response = await http.post(realtime_http.url, json=INITIALIZE, headers=headers)
    assert response.status_code == 403, response.text


async def test_the_token_is_checked_before_anything_else(realtime_http: HttpServer) -> None:
    """Without the token a request learns nothing, not even whether its Host or Origin would pass."""
    async with httpx2.AsyncClient() as http:
        for extra in ({"Host": "evil.example"}, {"Origin": "http://evil.example"}, {}):
            response = await http.post(realtime_http.url, json=INITIALIZE, headers={**MCP_HEADERS, **extra})
            assert response.status_code == 401 and "mcp" not in response.text.lower()
        in_query = await http.post(f"{realtime_http.url}?token={realtime_http.token}", json=INITIALIZE, headers=MCP_HEADERS)
        assert in_query.status_code == 401  # only the Authorization header counts
        cookie = await http.post(realtime_http.url, json=INITIALIZE,
                                 headers={**MCP_HEADERS, "Cookie": f"token={realtime_http.token}"})
        assert cookie.status_code == 401
        for wrong in (realtime_http.token + "x", realtime_http.token[:-1], realtime_http.token.swapcase(),
                      "x" + realtime_http.token, realtime_http.token[:16]):
            response = await http.post(realtime_http.url, json=INITIALIZE,
                                       headers={**MCP_HEADERS, "Authorization": f"Bearer {wrong}"})
            assert response.status_code == 401, wrong
        two = [("Authorization", "Bearer not-the-token-0123456789"), ("Authorization", f"Bearer {realtime_http.token}"),
               *MCP_HEADERS.items()]
        assert (await http.post(realtime_http.url, json=INITIALIZE, headers=two)).status_code == 401


@pytest.mark.parametrize("host", ["::", "192.0.2.10", "127.0.0.1"])
def test_the_server_never_listens_without_a_token(host: str) -> None:
    """No token, no HTTP: on a wildcard, on a specific LAN address, and even on loopback."""
    env = {k: v for k, v in os.environ.items() if k != "GRAFT_TOKEN"}
    done = subprocess.run([sys.executable, "-m", "graft", "serve", "--transport", "http", "--host", host,
                           "--port", str(free_port())], capture_output=True, text=True, env=env, cwd=ROOT, timeout=60)
    assert done.returncode == 2, done.stderr
    assert "refusing to serve HTTP" in done.stderr and "GRAFT_TOKEN" in done.stderr
    if host != "127.0.0.1":
        assert "not a loopback address" in done.stderr
    assert "Uvicorn running" not in done.stderr and "startup complete" not in done.stderr


def test_a_weak_token_is_refused_too() -> None:
    env = {**os.environ, "GRAFT_TOKEN": "tiny-t0ken"}
    done = subprocess.run([sys.executable, "-m", "graft", "serve", "--transport", "http", "--host", "0.0.0.0",
                           "--port", str(free_port())], capture_output=True, text=True, env=env, cwd=ROOT, timeout=60)
    assert done.returncode == 2 and "shorter than 16" in done.stderr and "tiny-t0ken" not in done.stderr


# --- what may run on it -------------------------------------------------------------------------


async def test_only_ids_this_server_issued_are_executed() -> None:
    """Two servers on one robot do not share ids, and knowing the content hash is not enough: the
    id must have come out of this server's gate."""
    backend = PyRoboSimBackend()
    try:
        async with Client(create_server(backend=backend)) as first, Client(create_server(backend=backend)) as second:
            issued = (await call(first, "validate_bt", bt=PICK_BREAD))["tree_id"]
            refused = error_text(await second.call_tool("execute_bt", {"tree_id": issued}))
            assert "unknown tree_id" in refused and "never validated" in refused
            from robot.contract import load_contract
            from robot.gate import Gate

            verdict = Gate(load_contract("pyrobosim"), backend.vocabulary()).validate(tree(act("navigate", target_location="desk")))
            assert verdict.tree_id == tree_hash(verdict.tree)  # what a client could compute by itself
            assert "unknown tree_id" in error_text(await first.call_tool("execute_bt", {"tree_id": verdict.tree_id}))
            for junk in ("", "../" * 20, "0" * 16, "' OR 1=1 --", "\u202e" * 10):
                assert "unknown tree_id" in error_text(await first.call_tool("execute_bt", {"tree_id": junk}))
            too_long = await first.call_tool("execute_bt", {"tree_id": "a" * 10_000})
            assert too_long.is_error
            assert backend.world_state().robot_room == "dining"  # nothing moved
            ran = await call(first, "execute_bt", tree_id=issued)
            assert ran["status"] == "SUCCESS" and ran["world_after"]["held_category"] == "bread"
    finally:
        backend.shutdown()


async def test_an_id_from_before_a_restart_is_refused() -> None:
    """The same server object started twice (two lifespans, as after a restart): the second life
    has its own, empty registry. (tests/test_faults.py does the same with a real process killed
    and respawned under a console session.)"""
    backend = PyRoboSimBackend()
    try:
        server = create_server(backend=backend)
        async with Client(server) as client:
            issued = (await call(client, "validate_bt", bt=PICK_BREAD))["tree_id"]
        async with Client(server) as client:
            refused = error_text(await client.call_tool("execute_bt", {"tree_id": issued}))
            assert "unknown tree_id" in refused
            assert (await call(client, "get_world_state"))["robot_room"] == "dining"
            again = (await call(client, "validate_bt", bt=PICK_BREAD))["tree_id"]
            assert again == issued  # the same content hash, now issued by this life's gate
            assert (await call(client, "execute_bt", tree_id=again))["status"] == "SUCCESS"
    finally:
        backend.shutdown()


async def test_racing_clients_get_one_execution_and_busy_errors(realtime_http: HttpServer) -> None:
    """Eight clients (eight HTTP sessions) ask for the robot at the same moment: exactly one runs,
    the seven others are told the robot is busy, and a ninth client can cancel the one that runs."""
    racers = 8
    async with http_client(realtime_http) as setup:
        await call(setup, "reset_world")
        tree_id = (await call(setup, "validate_bt", bt=FAR_AND_BACK))["tree_id"]
    outcomes: list[tuple[str, Any]] = []
    go = anyio.Event()

    async def racer() -> None:
        async with http_client(realtime_http) as client:
            await client.list_tools()
            await go.wait()
            result = await client.call_tool("execute_bt", {"tree_id": tree_id})
            outcomes.append(("error", error_text(result)) if result.is_error else ("ran", structured(result)))

    with anyio.fail_after(60):
        async with anyio.create_task_group() as tg:
            for _ in range(racers):
                tg.start_soon(racer)
            await anyio.sleep(1.0)  # let every racer connect first
            go.set()
            async with http_client(realtime_http) as operator:
                while len(outcomes) < racers - 1:
                    await anyio.sleep(0.05)
                status = await call(operator, "get_execution_status")
                assert status["running"] and status["tree_id"] == tree_id
                assert (await call(operator, "cancel_execution"))["cancelled"] is True
    ran = [value for kind, value in outcomes if kind == "ran"]
    busy = [value for kind, value in outcomes if kind == "error"]
    assert len(ran) == 1 and ran[0]["status"] == "CANCELLED", outcomes
    assert len(busy) == racers - 1 and all("busy" in text for text in busy), busy
    async with http_client(realtime_http) as after:
        assert (await call(after, "get_execution_status"))["running"] is False
