"""A warm session with the embedded PyRoboSim robot server, shared by the tests of one module.

Import the fixtures into a test module (``from tests.robot_sessions import fresh, robot``): the
server is started once per module, and ``fresh`` resets its world before each test.
"""

from __future__ import annotations

from collections.abc import AsyncIterator

import pytest_asyncio

from console.session import RobotSession, RobotTarget


@pytest_asyncio.fixture(scope="module", loop_scope="module")
async def robot() -> AsyncIterator[RobotSession]:
    session = RobotSession(RobotTarget())
    await session.start()
    try:
        yield session
    finally:
        await session.close()


@pytest_asyncio.fixture(loop_scope="module")
async def fresh(robot: RobotSession) -> RobotSession:
    await robot.call("reset_world")
    return robot
