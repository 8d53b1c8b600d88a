"""Which backend drives which robot: the one table to extend when a robot is added."""

from __future__ import annotations

from robot.backends.base import RobotBackend


def open_backend(robot: str, world: str | None = None, realtime: bool = False) -> RobotBackend:
    """Start the backend for ``robot`` (its world loaded, ready to run skills)."""
    if robot == "pyrobosim":
        from robot.backends.pyrobosim import PyRoboSimBackend

        return PyRoboSimBackend(world_file=world, realtime=realtime)
    if robot == "panther":
        from robot.backends.panther import PantherBackend

        return PantherBackend(world_file=world, realtime=realtime)
    raise ValueError(f"no backend for robot {robot!r}")
