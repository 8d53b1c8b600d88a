"""Where the robot server is, and how a spawned one is started: no MCP import here.

Kept apart from ``console/session.py`` (which imports the MCP SDK, ~0.4 s) so that ``graft run``
and the console can start the robot server first and import the client while it boots
(``console/prespawn.py``).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, Field

from console.settings import Settings

#: What the MCP SDK's stdio transport passes on to a server it spawns on POSIX
#: (``mcp.client.stdio.DEFAULT_INHERITED_ENV_VARS``; ``tests/test_prespawn.py`` keeps them equal).
SDK_INHERITED_ENV = ("HOME", "LOGNAME", "PATH", "SHELL", "TERM", "USER")
#: Environment the spawned server needs (paths), never secrets the console holds.
PASSTHROUGH_ENV = ("PATH", "HOME", "PYTHONPATH", "VIRTUAL_ENV", "LANG", "LC_ALL", "TMPDIR", "GRAFT_LOG_LEVEL")


class RobotTarget(BaseModel):
    """Where the robot server is: a command to spawn (stdio) or a URL (streamable HTTP)."""

    transport: Literal["stdio", "http"] = "stdio"
    robot: str = "pyrobosim"
    world: str | None = None
    rootstocks: bool = True
    scenario: str | None = Field(default=None, description="the scripted episode to start (a spawned server starts "
                                                            "with it; an HTTP robot is reset with it once connected)")
    command: list[str] = Field(default_factory=list, description="stdio: the server command (default: graft serve).")
    url: str | None = Field(default=None, description="http: the server's MCP endpoint, e.g. http://127.0.0.1:8765/mcp")
    token: str | None = Field(default=None, repr=False, description="http: bearer token (never logged).")
    server_log_level: str = Field(default="warning", description="stdio: the spawned server's stderr log level.")

    def server_command(self) -> list[str]:
        if self.command:
            return list(self.command)
        command = [sys.executable, "-m", "graft", "serve", "--robot", self.robot, "--log-level", self.server_log_level]
        if self.world:
            command += ["--world", self.world]
        if not self.rootstocks:
            command.append("--no-rootstocks")
        if self.scenario:
            command += ["--scenario", self.scenario]
        return command

    def describe(self) -> str:
        return f"http {self.url}" if self.transport == "http" else f"stdio ({self.robot})"


def server_env_extra() -> dict[str, str]:
    """What the console adds to the SDK's inherited environment for a spawned server."""
    return {"PYTHONUNBUFFERED": "1", **passthrough_env()}


def passthrough_env() -> dict[str, str]:
    """Environment the spawned server needs (paths), never secrets the console holds."""
    return {k: v for k, v in os.environ.items() if k in PASSTHROUGH_ENV}


def spawn_env() -> dict[str, str]:
    """The whole environment the SDK's stdio transport gives a server it spawns for this console:
    its inherited variables (shell functions skipped, as it does) with :func:`server_env_extra` on top."""
    inherited = {key: value for key in SDK_INHERITED_ENV
                 if (value := os.environ.get(key)) is not None and not value.startswith("()")}
    return inherited | server_env_extra()


def target_from_settings(settings: Settings) -> RobotTarget:
    """The robot target the settings name; a token file is read here (OSError when it cannot be)."""
    robot = settings.robot
    if robot.url:
        token = None
        if robot.token_file:
            token = Path(robot.token_file).expanduser().read_text(encoding="utf-8").strip()
        return RobotTarget(transport="http", url=robot.url, token=token or os.environ.get("GRAFT_TOKEN"), robot=robot.robot,
                           scenario=robot.scenario)
    target = RobotTarget(robot=robot.robot, world=robot.world, rootstocks=robot.rootstocks, scenario=robot.scenario)
    if robot.realtime:
        target = target.model_copy(update={"command": [*target.server_command(), "--realtime"]})
    return target
