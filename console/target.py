"""Which robot the console talks to, from its settings: a spawned server (stdio) or a URL (HTTP).

Headless (no Textual): ``graft tui`` builds the target before the app exists, and the app builds
it again when a palette command changes the robot's settings.
"""

from __future__ import annotations

import os
from pathlib import Path

from console.session import RobotTarget
from console.settings import Settings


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
