"""Clients of one HTTP robot are separate sessions: graft's client names its session on every
request, and attempt limits, tree registries and resets are per session. A cancel by another
session is allowed (an emergency stop) and logged with who cancelled.

Real ``graft serve --transport http`` processes, reached by the console's own RobotSession.
"""

from __future__ import annotations

import re
from collections.abc import AsyncIterator, Iterator
from contextlib import asynccontextmanager
from pathlib import Path

import anyio
import pytest

from console.session import RobotError, RobotSession, RobotTarget
from tests.test_server import FAR_AND_BACK, PICK_BREAD
from tests.test_server_http import HttpServer, start_server
from tests.trees import act, tree


@pytest.fixture(scope="module")
def capped(tmp_path_factory: pytest.TempPathFactory) -> Iterator[HttpServer]:
    server = start_server(tmp_path_factory.mktemp("capped"), "--max-attempts", "2")
    yield server
    server.stop()


@asynccontextmanager
async def client(server: HttpServer) -> AsyncIterator[RobotSession]:
    target = RobotTarget(transport="http", url=server.url, token=server.token)
    async with RobotSession(target) as session:
        yield session


async def test_attempt_limits_are_per_client(capped: HttpServer) -> None:
    async with client(capped) as a, client(capped) as b, client(capped) as c:
        for _ in range(2):
            await a.call("validate_bt", {"bt": PICK_BREAD})
        with pytest.raises(RobotError, match="attempt limit reached"):
            await a.call("validate_bt", {"bt": PICK_BREAD})
        assert (await b.call("validate_bt", {"bt": PICK_BREAD}))["attempt"] == 1, "b is not a's session"
        await c.call("reset_world")
        with pytest.raises(RobotError, match="attempt limit reached"):
            await a.call("validate_bt", {"bt": PICK_BREAD})  # another client's reset is not a's new episode
        await a.call("reset_world")
        assert (await a.call("validate_bt", {"bt": PICK_BREAD}))["attempt"] == 1


async def test_a_tree_id_is_known_only_to_its_session(capped: HttpServer) -> None:
    async with client(capped) as a, client(capped) as b:
        await a.call("reset_world")
        tree_id = (await a.call("validate_bt", {"bt": PICK_BREAD}))["tree_id"]
        with pytest.raises(RobotError, match="unknown tree_id .*this session never validated it"):
            await b.call("execute_bt", {"tree_id": tree_id})
        assert (await a.call("execute_bt", {"tree_id": tree_id}))["status"] == "SUCCESS"


async def test_the_registry_evicts_per_session(tmp_path: Path) -> None:
    server = start_server(tmp_path)
    try:
        async with client(server) as a, client(server) as b:
            kept = (await a.call("validate_bt", {"bt": PICK_BREAD}))["tree_id"]
            for n in range(520):  # more than a registry holds (512), all from another session
                await b.call("validate_bt", {"bt": tree(act("navigate", target_location="pantry"), n=n)})
            assert (await a.call("execute_bt", {"tree_id": kept}))["status"] == "SUCCESS"
    finally:
        server.stop()


async def test_a_server_may_share_tree_ids_when_told_to(tmp_path: Path) -> None:
    server = start_server(tmp_path, "--share-trees")
    try:
        async with client(server) as a, client(server) as b:
            tree_id = (await a.call("validate_bt", {"bt": PICK_BREAD}))["tree_id"]
            assert (await b.call("execute_bt", {"tree_id": tree_id}))["status"] == "SUCCESS"
    finally:
        server.stop()


async def test_a_cancel_by_another_session_is_allowed_and_logged(capped: HttpServer) -> None:
    long_tree = {"root": {**FAR_AND_BACK["root"], "num_success": 1000}}
    async with client(capped) as a, client(capped) as b:
        await a.call("reset_world")
        tree_id = (await a.call("validate_bt", {"bt": long_tree}))["tree_id"]
        async with anyio.create_task_group() as tg:
            ran: dict = {}

            async def run() -> None:
                ran.update(await a.call("execute_bt", {"tree_id": tree_id}))

            tg.start_soon(run)
            with anyio.fail_after(20):
                while not (await b.call("get_execution_status"))["running"]:
                    await anyio.sleep(0.05)
            report = await b.call("cancel_execution")
        assert report["cancelled"] is True and ran["status"] == "CANCELLED"
    assert re.search(rf"is cancelled by session meta:{b.session_id}", capped.log()), capped.log()[-1500:]
    assert f"session meta:{a.session_id}" in capped.log()
