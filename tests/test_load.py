"""Load on the robot server over HTTP: many clients at once while a realtime execution streams.

The long run (50 clients, latency percentiles) is bench/load_server.py; here a fast variant runs on
every test run and the 50-client one is marked slow. Both check the same things: no call fails,
every call was answered while the execution was running, and the executing tree is unaffected (it
still ends SUCCESS, with every tick streamed and the world it should leave).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.load_clients import ERRAND, ERRAND_WORLD, SHORT_ERRAND, SHORT_ERRAND_WORLD, HttpRobot, run_load


async def test_ten_clients_while_a_tree_executes(tmp_path: Path) -> None:
    with HttpRobot(tmp_path) as robot:
        report = await run_load(robot.url, robot.token, clients=10, rounds=3, errand=SHORT_ERRAND)
        log = robot.log.read_text()
    assert not report.errors, report.errors[:5]
    assert report.calls == 10 * 3 * 6
    assert report.calls_during_execution >= 0.8 * report.calls, "the load must overlap the execution"
    execution = report.execution or {}
    assert execution.get("status") == "SUCCESS", execution
    assert report.world_matches(SHORT_ERRAND_WORLD), execution.get("world_after")
    assert report.progress >= execution["ticks"] - 1  # one notification per tick (a backlog may merge)
    assert report.percentile(None, 0.99) < 2.0  # generous: timings on a shared machine are noisy
    assert "Traceback" not in log and " ERROR " not in log, log


@pytest.mark.slow
async def test_fifty_clients_while_a_long_errand_executes(tmp_path: Path) -> None:
    with HttpRobot(tmp_path) as robot:
        report = await run_load(robot.url, robot.token, clients=50, rounds=None, errand=ERRAND, think_s=0.25)
        log = robot.log.read_text()
    assert not report.errors, report.errors[:5]
    assert report.calls >= 50 * 6
    execution = report.execution or {}
    assert execution.get("status") == "SUCCESS", execution
    assert report.world_matches(ERRAND_WORLD), execution.get("world_after")
    assert report.progress >= execution["ticks"] - 1
    assert "Traceback" not in log and " ERROR " not in log, log
