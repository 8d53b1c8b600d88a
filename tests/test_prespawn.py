"""The robot server started before the MCP client (``console/prespawn.py``): the SDK's stdio
transport takes exactly that process, or spawns its own and the early one is stopped."""

from __future__ import annotations

import asyncio
import sys

import pytest
from mcp.client import stdio

from console.prespawn import EarlyServer, install_adoption, spawn_early
from console.session import RobotSession
from console.target import SDK_INHERITED_ENV, RobotTarget, spawn_env


def test_the_environment_is_the_one_the_sdk_would_pass() -> None:
    """An early server must see what a server the SDK spawns sees, or adopting it changes things."""
    if sys.platform != "win32":
        assert tuple(stdio.DEFAULT_INHERITED_ENV_VARS) == SDK_INHERITED_ENV
    from console.target import server_env_extra

    assert spawn_env() == stdio.get_default_environment() | server_env_extra()


def test_this_sdk_has_the_spawn_step_to_wrap() -> None:
    """Without it every early server is stopped and a second one spawned: slower, not wrong."""
    assert install_adoption()
    assert getattr(stdio._create_platform_compatible_process, "graft_adopts", False)


def test_an_http_robot_is_not_spawned() -> None:
    assert spawn_early(RobotTarget(transport="http", url="http://127.0.0.1:9/mcp")) is None


def _run(coroutine):  # noqa: ANN001, ANN202 - a small driver for the async bodies below
    return asyncio.run(asyncio.wait_for(coroutine, timeout=90))


def test_the_session_talks_to_the_server_started_early() -> None:
    target = RobotTarget()
    with open("/dev/null", "w", encoding="utf-8") as errlog:
        early = spawn_early(target, errlog)
        assert early is not None

        async def body() -> None:
            async with RobotSession(target, errlog=errlog, early=early) as session:
                assert early.adopted and early.popen.poll() is None
                assert "navigate" in session.contract.skills
                state = await session.call("get_world_state")
                assert state.get("robot_room") or state.get("robot")

        _run(body())
    assert early.popen.poll() is not None  # the SDK's shutdown stopped it, and it was reaped


def test_a_server_for_another_command_is_stopped_and_the_sdk_spawns_its_own() -> None:
    target = RobotTarget()
    with open("/dev/null", "w", encoding="utf-8") as errlog:
        other = RobotTarget(rootstocks=False)
        early = EarlyServer(other.server_command(), spawn_env(), errlog)

        async def body() -> None:
            async with RobotSession(target, errlog=errlog, early=early) as session:
                assert not early.adopted
                assert session.contract.rootstocks  # the target's server, not the early one

        _run(body())
    assert early.popen.poll() is not None


def test_a_session_closed_before_connecting_stops_its_early_server() -> None:
    target = RobotTarget()
    with open("/dev/null", "w", encoding="utf-8") as errlog:
        early = spawn_early(target, errlog)
        assert early is not None
        _run(RobotSession(target, errlog=errlog, early=early).close())
    assert early.popen.poll() is not None


@pytest.mark.parametrize("errlog_given", [False, True])
def test_fits_only_the_exact_spawn(errlog_given: bool) -> None:
    with open("/dev/null", "w", encoding="utf-8") as errlog:
        log = errlog if errlog_given else None
        command = [sys.executable, "-c", "import sys; sys.stdin.read()"]
        early = EarlyServer(command, spawn_env(), log)
        try:
            wanted = log if log is not None else sys.stderr
            assert early.fits(command[0], command[1:], spawn_env(), wanted, None)
            assert not early.fits(command[0], [*command[1:], "x"], spawn_env(), wanted, None)
            assert not early.fits(command[0], command[1:], {**spawn_env(), "X": "1"}, wanted, None)
            assert not early.fits(command[0], command[1:], spawn_env(), wanted, "/tmp")
        finally:
            early.discard()
        assert early.popen.poll() is not None
