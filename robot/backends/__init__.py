"""Robot backends: adapters between Graft and a simulator or a real robot.

``base`` holds the interface; ``pyrobosim`` is imported lazily by callers that need it, because
importing PyRoboSim costs most of a second.
"""

from robot.backends.base import (
    CompletedSkillHandle,
    RobotBackend,
    SkillHandle,
    ThreadSkillHandle,
)

__all__ = [
    "CompletedSkillHandle",
    "RobotBackend",
    "SkillHandle",
    "ThreadSkillHandle",
    "PyRoboSimBackend",
]


def __getattr__(name: str) -> object:
    """``from robot.backends import PyRoboSimBackend`` without importing PyRoboSim eagerly."""
    if name == "PyRoboSimBackend":
        from robot.backends.pyrobosim import PyRoboSimBackend

        return PyRoboSimBackend
    raise AttributeError(f"module 'robot.backends' has no attribute {name!r}")
