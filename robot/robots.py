"""Which backend drives which robot: the one table to extend when a robot is added."""

from __future__ import annotations

from robot.backends.base import RobotBackend

#: The robots whose backends offer scripted scenarios (``--scenario NAME``).
SCENARIO_ROBOTS = ("panther",)


def open_backend(robot: str, world: str | None = None, realtime: bool = False,
                 scenario: str | None = None) -> RobotBackend:
    """Start the backend for ``robot`` (its world loaded, ready to run skills). ``scenario``
    names the episode every reset starts (unless a reset names another)."""
    if scenario is not None and robot not in SCENARIO_ROBOTS:
        raise ValueError(no_scenarios(robot))
    if robot == "pyrobosim":
        from robot.backends.pyrobosim import PyRoboSimBackend

        return PyRoboSimBackend(world_file=world, realtime=realtime)
    if robot == "panther":
        from robot.backends.panther import PantherBackend

        return PantherBackend(world_file=world, realtime=realtime, scenario=scenario)
    raise ValueError(f"no backend for robot {robot!r}")


def no_scenarios(robot: str) -> str:
    return f"robot {robot} has no scenarios (scenarios are for: {', '.join(SCENARIO_ROBOTS)})"


def scenario_problem(robot: str, scenario: str) -> str | None:
    """Why ``scenario`` cannot be chosen for ``robot`` (naming the known ones), or None."""
    if robot not in SCENARIO_ROBOTS:
        return no_scenarios(robot)
    from robot.backends.panther import scenario_names, unknown_scenario

    return None if scenario in scenario_names() else unknown_scenario(scenario)


def world_problem(world: str) -> str | None:
    """Why ``world`` cannot be a world file (missing, or a Panther scenario file), or None."""
    from pathlib import Path

    from robot.backends.panther import SCENARIO_DIR, is_scenario_file, scenario_names

    path = Path(world)
    if not path.is_file():
        return f"no world file {world}"
    if not is_scenario_file(path):
        return None
    if path.stem in scenario_names():
        how = f"choose it with --scenario {path.stem}"
    else:
        how = f"scenarios are chosen by name from {SCENARIO_DIR} (--scenario NAME)"
    return f"{world} is a scenario, not a world file: {how}; --world takes a map such as the contract's world.yaml"
