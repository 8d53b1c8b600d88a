"""PyRoboSim backend: a simulated mobile manipulator behind the :class:`RobotBackend` interface.

Loads any PyRoboSim world YAML (default: PyRoboSim's ROSCon 2024 workshop world) and runs the six
contract skills — navigate, detect, pick, place, open, close — in worker threads. By default it
runs as fast as it can (evaluation runs hundreds of trees); ``realtime=True`` keeps PyRoboSim's
own constant-velocity executor at real-time speed, for demos and cancel tests.

PyRoboSim facts this module works around (see ``_prepare_world_dict`` and friends):

- ``start_sensor_threads: true`` starts Lidar2D threads that are not daemons, so the process
  never exits; we force it off (the lidar is only needed for partial hallway observability).
- Its loggers (named after the world and the robot, e.g. ``robot``) reset themselves to INFO on
  every construction; a logger filter is the only switch that sticks across resets.
- Every world load re-parses the location/object metadata YAML in pure Python (~40 % of a
  load); we load it once and reinstall it, since it is class-level state anyway.
- The constant-velocity executor sleeps 0.1 s at the end of every path even with
  ``realtime_factor=-1``; :class:`FastPathExecutor` follows paths without sleeping.
- ``Robot.pick_object(None)`` raises ``UnboundLocalError``; pick without an object is resolved
  here, to an object at the robot's spawn.
- A cancel flag raised while the robot is still planning is cleared when path following starts;
  the skill handle re-raises it until the worker exits.
- Loading a world re-merges every polygon after each entity (~35 ms for the default world, about
  n^1.8 in its size); a reset restores a snapshot of what an episode can change instead
  (``pyrobosim_episode``), keeping the static geometry.
- Its bidirectional RRT deep-copies tree nodes with their ancestors, and its place lookup compares
  every nav pose through numpy; ``pyrobosim_planning`` gives the same answers cheaper and
  remembers plans an episode repeats.
"""

from __future__ import annotations

import copy
import logging
import random
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pyrobosim.core.hallway import Hallway
from pyrobosim.core.locations import Location, ObjectSpawn
from pyrobosim.core.objects import Object
from pyrobosim.core.robot import Robot
from pyrobosim.core.room import Room
from pyrobosim.core.types import Entity, EntityMetadata
from pyrobosim.core.world import World
from pyrobosim.core.yaml_utils import WorldYamlLoader
from pyrobosim.navigation.types import PathExecutor
from pyrobosim.planning.actions import ExecutionResult, ExecutionStatus, TaskAction
from pyrobosim.utils.general import get_data_folder
from pyrobosim.utils.knowledge import query_to_entity
from pyrobosim.utils.path import Path as SimPath
from pyrobosim.utils.pose import Pose
from pyrobosim.utils.world_collision import check_occupancy, is_path_collision_free

from robot.backends import pyrobosim_episode
from robot.backends.base import (
    CompletedSkillHandle,
    RobotBackend,
    SkillHandle,
    ThreadSkillHandle,
)
from robot.backends.pyrobosim_planning import CachingRRTPlanner, IndexedWorld, install_planner
from robot.world import (
    LocationShape,
    NamedPolygon,
    ObjectState,
    Pose2D,
    SkillOutcome,
    WorldGeometry,
    WorldState,
    WorldVariant,
    WorldVocabulary,
)

DEFAULT_WORLD_NAME = "roscon_2024_workshop_world.yaml"
SKILLS = ("navigate", "detect", "pick", "place", "open", "close")
SKILL_PARAMS: dict[str, tuple[str, ...]] = {
    "navigate": ("target_location", "pose", "path"),
    "detect": ("object",),
    "pick": ("object",),
    "place": ("target_location",),
    "open": ("target_location",),
    "close": ("target_location",),
}
"""Accepted parameters per skill; anything else is refused, so a typo never passes silently."""


def default_world_file() -> Path:
    """PyRoboSim's ROSCon 2024 workshop world, shipped in its data folder."""
    return Path(get_data_folder()) / DEFAULT_WORLD_NAME


class FastPathExecutor(PathExecutor):
    """Follows a path by stepping the robot through its waypoints without sleeping.

    PyRoboSim's ``ConstantVelocityExecutor`` interpolates at ``dt`` and sleeps 0.1 s at the end
    of every path even when asked to run as fast as possible, which makes navigation dominate
    every evaluated tree. Without a clock, interpolation adds nothing: the robot visits the same
    waypoints, uses battery for the same distance and ends exactly on the last pose (so PyRoboSim
    recognises the spawn it reached). Cancel is honoured between waypoints.
    """

    def __init__(self) -> None:
        super().__init__()
        self.following_path = False
        self.cancel_execution = False

    def execute(
        self, path: SimPath, realtime_factor: float = 1.0, battery_usage: float = 0.0
    ) -> ExecutionResult:
        """Moves the robot along ``path``; ``realtime_factor`` is ignored (no clock)."""
        robot = self.robot
        if robot is None:
            return _result(ExecutionStatus.PRECONDITION_FAILURE, "No robot attached.")
        if path.num_poses < 2:
            return _result(
                ExecutionStatus.PRECONDITION_FAILURE, "Not enough waypoints in path to execute."
            )
        self.cancel_execution = False  # like the stock executor: a stale flag must not leak
        self.following_path = True
        result = self._follow(robot, path.poses, battery_usage)
        self.following_path = False
        self.cancel_execution = False
        robot.last_nav_result = result
        return result

    def _follow(self, robot: Robot, poses: list[Pose], battery_usage: float) -> ExecutionResult:
        prev = poses[0]
        for pose in poses:
            if self.cancel_execution:
                return _result(ExecutionStatus.CANCELED, "Trajectory execution canceled by user.")
            robot.set_pose(pose)
            if robot.manipulated_object is not None:
                robot.manipulated_object.set_pose(pose)
            robot.battery_level -= battery_usage * pose.get_linear_distance(prev)
            if robot.battery_level <= 0.0:
                robot.battery_level = 0.0
                return _result(
                    ExecutionStatus.EXECUTION_FAILURE, "Battery depleted while navigating."
                )
            prev = pose
        return _result(ExecutionStatus.SUCCESS, "")

    def validate_sensors_for_partial_obs_hallways(self) -> None:
        """Not supported: hallway sensing needs a lidar thread and a clock."""
        if self.robot is not None:
            self.robot.logger.warning("FastPathExecutor does not sense hallway states.")

    def to_dict(self) -> dict[str, Any]:
        """Serialises as the executor it stands in for, so a saved world stays loadable."""
        return {"type": "constant_velocity"}


def _result(status: ExecutionStatus, message: str) -> ExecutionResult:
    return ExecutionResult(status=status, message=message)


class _LevelFilter(logging.Filter):
    """Drops records below a level. PyRoboSim's ``create_logger`` resets the level of its loggers
    to INFO whenever a world or robot is built, but it leaves filters alone."""

    def __init__(self, level: int) -> None:
        super().__init__()
        self.level = level

    def filter(self, record: logging.LogRecord) -> bool:
        return record.levelno >= self.level


class _CachedMetadataLoader(WorldYamlLoader):
    """A world loader that reinstalls already-parsed location/object metadata instead of
    re-reading the metadata YAML files, which is the slowest part of a load, and builds an
    :class:`IndexedWorld` (PyRoboSim's world with cheaper place lookups)."""

    def __init__(self, metadata: tuple[EntityMetadata, EntityMetadata] | None) -> None:
        self._metadata = metadata

    def create_world(self, world: World | None = None) -> None:
        if world is not None:
            super().create_world(world)
            return
        metadata = self._metadata
        if metadata is None:  # let PyRoboSim parse the metadata files once, into class state
            super().create_world(None)
            metadata = (Location.metadata, Object.metadata)
        self.world = IndexedWorld(**self.data.get("params", {}))  # its constructor clears metadata
        Location.metadata, Object.metadata = metadata


def _prepare_world_dict(raw: dict[str, Any]) -> dict[str, Any]:
    """A copy of a world YAML dict with sensor threads off: PyRoboSim's Lidar2D threads are
    non-daemon and would keep the process alive after exit."""
    data = copy.deepcopy(raw)
    for robot_data in data.get("robots", []) or []:
        robot_data["start_sensor_threads"] = False
    return data


def _logger_names(data: dict[str, Any]) -> list[str]:
    """Names of the loggers PyRoboSim creates for this world (global, world, robots)."""
    names = ["pyrobosim", str(data.get("params", {}).get("name", "world"))]
    for index, robot_data in enumerate(data.get("robots", []) or []):
        names.append(str(robot_data.get("name", f"robot{index}")))
    return names


class _SkillError(Exception):
    """A skill ends early with a given status; raised inside skill bodies to keep them flat."""

    def __init__(self, status: str, message: str) -> None:
        super().__init__(message)
        self.status = status
        self.message = message


@dataclass
class _NavGoal:
    """A parsed navigate request: exactly one of a place name, a pose or a path."""

    target: str | None = None
    pose: Pose | None = None
    path: list[Pose] = field(default_factory=list)


class PyRoboSimBackend(RobotBackend):
    """The PyRoboSim simulator as a Graft robot backend.

    One skill runs at a time (the robot has one base and one arm); starting another while one
    runs ends at once with PRECONDITION_FAILURE. ``seed`` seeds numpy's and Python's global RNGs
    at every reset, so start pose, planner samples and placements repeat run to run.
    """

    name = "pyrobosim"
    skills = SKILLS

    def __init__(
        self,
        world_file: str | Path | None = None,
        realtime: bool = False,
        seed: int = 0,
        log_level: int = logging.WARNING,
        robot_name: str | None = None,
    ) -> None:
        self.world_file = Path(world_file) if world_file is not None else default_world_file()
        self.realtime = realtime
        self.seed = seed
        self._robot_name = robot_name
        self._world_dict = _prepare_world_dict(yaml.safe_load(self.world_file.read_text()))
        self._install_log_filters(log_level)
        self._metadata: tuple[EntityMetadata, EntityMetadata] | None = None
        self._lock = threading.RLock()
        self._active: SkillHandle | None = None
        self._fail_counts: dict[str, int] = {}
        self._world, self._robot = self._build_world()
        self._snapshot = self._take_snapshot()
        self._vocabulary = self._compute_vocabulary()

    @property
    def sim_world(self) -> World:
        """The live PyRoboSim world: an escape hatch for tests, benchmarks and debugging only."""
        return self._world

    @property
    def sim_robot(self) -> Robot:
        """The live PyRoboSim robot: an escape hatch for tests, benchmarks and debugging only."""
        return self._robot

    # ------------------------------------------------------------------ world lifecycle

    def _install_log_filters(self, level: int) -> None:
        self._log_filter = _LevelFilter(level)
        self._filtered_loggers = [logging.getLogger(n) for n in _logger_names(self._world_dict)]
        for logger in self._filtered_loggers:
            logger.addFilter(self._log_filter)

    def _build_world(self) -> tuple[World, Robot]:
        """A fresh world from the cached YAML dict, with seeded randomness."""
        np.random.seed(self.seed)
        random.seed(self.seed)
        previous = getattr(self, "_world", None)
        loader = _CachedMetadataLoader(self._metadata)
        world = loader.from_yaml(copy.deepcopy(self._world_dict), self.world_file.parent)
        world.source_yaml_file = self.world_file
        if self._metadata is None:
            self._metadata = (Location.metadata, Object.metadata)
        for index, sim_robot in enumerate(world.robots):
            install_planner(sim_robot, cache_from=_planner_of(previous, index))
        robot = self._select_robot(world)
        if not self.realtime:
            robot.set_path_executor(FastPathExecutor())
        return world, robot

    def _take_snapshot(self) -> pyrobosim_episode.WorldSnapshot | None:
        """What a reset restores, taken right after a load. None in real time: PyRoboSim's own
        executor keeps thread state across a cancel, so a real-time reset rebuilds the world."""
        return None if self.realtime else pyrobosim_episode.take(self._world)

    def _select_robot(self, world: World) -> Robot:
        if not world.robots:
            raise ValueError(f"World {self.world_file} has no robot.")
        if self._robot_name is None:
            return world.robots[0]
        robot = world.get_robot_by_name(self._robot_name)
        if robot is None:
            raise ValueError(f"World {self.world_file} has no robot {self._robot_name!r}.")
        return robot

    def reset(self, variant: WorldVariant | None = None, *, rebuild: bool = False) -> None:
        """Restore the world as loaded, then apply ``variant``. A variant that names things the
        world does not have raises ValueError before anything changes.

        The static geometry is kept: only what an episode changes (objects, open/closed, the
        robot, the RNG state) is put back from the snapshot taken at load, which is observably
        the same as a fresh load and ~30 times cheaper than rebuilding. ``rebuild=True`` (and
        real-time mode, and a skill that would not stop) rebuilds from the cached YAML instead."""
        if variant is not None:
            self._check_variant(variant)
        with self._lock:
            stopped = self._cancel_active()
            if self._snapshot is not None and stopped and not rebuild:
                pyrobosim_episode.restore(self._snapshot)
                self._robot.path_executor = self._snapshot_executor()
            else:
                self._stop_world_threads(self._world)
                self._world, self._robot = self._build_world()
                self._snapshot = self._take_snapshot()
            self._fail_counts = {}
            if variant is not None:
                self._apply_variant(variant)

    def _snapshot_executor(self) -> FastPathExecutor:
        """A fresh fast executor for the restored robot (no flag of the last episode left)."""
        executor = FastPathExecutor()
        executor.robot = self._robot
        return executor

    def shutdown(self) -> None:
        """Cancel any running skill and stop every thread PyRoboSim started."""
        with self._lock:
            self._cancel_active()
            self._stop_world_threads(self._world)

    def _cancel_active(self) -> bool:
        """Cancel the running skill; False if its worker would not stop (the world it may still
        touch must then be replaced, not restored under it)."""
        active, self._active = self._active, None
        if active is None:
            return True
        active.cancel()
        return active.done()

    @staticmethod
    def _stop_world_threads(world: World) -> None:
        """Stop sensor threads and join executor helper threads (validation, lidar), which are
        not daemons in PyRoboSim."""
        for robot in world.robots:
            robot.stop_sensor_threads()
            executor = robot.path_executor
            for attr in ("validation_timer", "lidar_sensor_timer"):
                thread = getattr(executor, attr, None)
                if isinstance(thread, threading.Thread) and thread.is_alive():
                    thread.join()

    # ------------------------------------------------------------------ variants

    def _check_variant(self, variant: WorldVariant) -> None:
        vocab = self._vocabulary
        things = set(vocab.categories) | set(vocab.objects)
        places = set(vocab.locations) | set(vocab.spawns)
        problems = [f"remove: unknown object or category {n!r}" for n in variant.remove
                    if n not in things]
        problems += [f"move: unknown object or category {n!r}" for n in variant.move
                     if n not in things]
        problems += [f"move: unknown location or spawn {t!r}" for t in variant.move.values()
                     if t not in places]
        problems += [f"close: unknown location or hallway {n!r}" for n in variant.close
                     if n not in set(vocab.locations) | set(vocab.hallways)]
        problems += [f"fail: unknown skill {s!r}" for s in variant.fail if s not in SKILLS]
        problems += [f"fail: negative count for {s!r}" for s, n in variant.fail.items() if n < 0]
        if problems:
            raise ValueError("Invalid world variant: " + "; ".join(problems))

    def _apply_variant(self, variant: WorldVariant) -> None:
        world = self._world
        for name in variant.remove:
            for obj in self._matching_objects(name):
                world.remove_object(obj)
        for name, target in variant.move.items():
            for obj in self._matching_objects(name):
                if not world.update_object(obj, loc=target):
                    raise ValueError(f"Invalid world variant: cannot move {obj.name} to {target}.")
        for name in variant.close:
            result = world.close_location(name)
            if not result.is_success():
                raise ValueError(f"Invalid world variant: cannot close {name}: {result.message}")
        self._fail_counts = dict(variant.fail)

    def _matching_objects(self, name: str) -> list[Object]:
        return [o for o in list(self._world.objects) if name in (o.name, o.category)]

    # ------------------------------------------------------------------ inspection

    def vocabulary(self) -> WorldVocabulary:
        """Names of the world as loaded (before any variant), so variants stay hidden."""
        return self._vocabulary.model_copy(deep=True)

    def _compute_vocabulary(self) -> WorldVocabulary:
        world = self._world
        declared = {
            str(loc.get("name"))
            for loc in self._world_dict.get("locations", []) or []
            if "is_open" in loc or "is_locked" in loc
        }
        openable = {loc.name for loc in world.locations if loc.name in declared or not loc.is_open}
        categories = set(Object.metadata.get_categories()) | {
            str(o.category) for o in world.objects
        }
        spawns = world.get_object_spawns()
        return WorldVocabulary(
            rooms=sorted(world.get_room_names()),
            locations=sorted(world.get_location_names()),
            spawns=sorted(s.name for s in spawns),
            objects=sorted(world.get_object_names()),
            categories=sorted(categories),
            hallways=sorted(world.get_hallway_names()),
            openable=sorted(openable),
            spawn_parents={s.name: s.parent.name for s in spawns if s.parent is not None},
            location_rooms={loc.name: loc.parent.name for loc in world.locations
                            if isinstance(loc.parent, Room)},
        )

    def world_state(self) -> WorldState:
        world, robot = self._world, self._robot
        room, here = _robot_place(robot)
        held = robot.manipulated_object
        pose = robot.get_pose()
        objects = {
            obj.name: _object_state(obj, room) for obj in sorted(world.objects, key=_name)
        }
        return WorldState(
            robot_room=room,
            robot_location=here,
            robot_pose=Pose2D(x=round(pose.x, 3), y=round(pose.y, 3), yaw=round(pose.get_yaw(), 3)),
            held_object=held.name if held is not None else None,
            held_category=held.category if held is not None else None,
            objects=objects,
            open_locations=sorted(loc.name for loc in world.locations if loc.is_open),
            closed_locations=sorted(loc.name for loc in world.locations if not loc.is_open),
            closed_hallways=sorted(h.name for h in world.hallways if not h.is_open),
        )

    def geometry(self) -> WorldGeometry:
        world = self._world
        xs = world.x_bounds or [0.0, 0.0]
        ys = world.y_bounds or [0.0, 0.0]
        return WorldGeometry(
            rooms=[NamedPolygon(name=r.name, polygon=_ring(r.polygon)) for r in world.rooms],
            hallways=[NamedPolygon(name=h.name, polygon=_ring(h.polygon)) for h in world.hallways],
            locations=[
                LocationShape(
                    name=loc.name,
                    polygon=_ring(loc.polygon),
                    centre=(round(loc.pose.x, 3), round(loc.pose.y, 3)),
                )
                for loc in world.locations
            ],
            bounds=(float(xs[0]), float(ys[0]), float(xs[1]), float(ys[1])),
        )

    # ------------------------------------------------------------------ skills

    def start_skill(self, skill: str, params: dict[str, Any]) -> SkillHandle:
        """Start ``skill``; returns at once. Refusals (unknown skill, bad parameters, busy robot,
        a simulated failure) come back as an already-finished handle."""
        with self._lock:
            refusal = self._refusal(skill, params)
            if refusal is not None:
                return CompletedSkillHandle(refusal)
            args = {k: v for k, v in params.items() if v is not None}
            handle = ThreadSkillHandle(
                skill,
                target=lambda cancel: self._execute(skill, args, cancel),
                interrupt=self._interrupt,
            )
            self._active = handle
            return handle

    def _refusal(self, skill: str, params: dict[str, Any]) -> SkillOutcome | None:
        """The outcome of a skill that must not start, or None if it may."""
        if skill not in SKILLS:
            return self._outcome(
                "INVALID_ACTION",
                f"Unknown skill {skill!r}; this robot's skills are: {', '.join(SKILLS)}.",
            )
        unknown = sorted(set(params) - set(SKILL_PARAMS[skill]))
        if unknown:
            accepted = ", ".join(SKILL_PARAMS[skill])
            return self._outcome(
                "INVALID_ACTION",
                f"{skill} got unknown parameter(s) {', '.join(unknown)}; it accepts: {accepted}.",
            )
        if self._active is not None and not self._active.done():
            return self._outcome(
                "PRECONDITION_FAILURE", "The robot is busy with another skill; cancel it first."
            )
        if self._fail_counts.get(skill, 0) > 0:
            self._fail_counts[skill] -= 1
            return self._outcome("EXECUTION_FAILURE", f"Simulated {skill} failure.")
        return None

    def _interrupt(self) -> None:
        """Ask the path executor to stop; harmless when the robot is not driving."""
        executor = self._robot.path_executor
        if executor is not None:
            executor.cancel_execution = True

    def _execute(self, skill: str, args: dict[str, Any], cancel: threading.Event) -> SkillOutcome:
        """Worker-thread body: run one skill; never raises."""
        bodies: dict[str, Callable[[dict[str, Any], threading.Event], ExecutionResult]] = {
            "navigate": self._navigate,
            "detect": self._detect,
            "pick": self._pick,
            "place": self._place,
            "open": self._open,
            "close": self._close,
        }
        try:
            result = bodies[skill](args, cancel)
            return self._outcome(result.status.name, result.message or "")
        except _SkillError as err:
            return self._outcome(err.status, err.message)
        except Exception as exc:
            return self._outcome("ERROR", str(exc) or type(exc).__name__)

    def _run_action(self, action: TaskAction) -> ExecutionResult:
        """Run a PyRoboSim action (it keeps the robot's busy flags and execution options)."""
        realtime_factor = 1.0 if self.realtime else -1.0
        return self._robot.execute_action(action, realtime_factor=realtime_factor)

    def _navigate(self, args: dict[str, Any], cancel: threading.Event) -> ExecutionResult:
        goal = _parse_nav_goal(args)
        path = self._plan(goal)
        if cancel.is_set():
            return _result(ExecutionStatus.CANCELED, "Canceled before the robot moved.")
        return self._run_action(TaskAction("navigate", target_location=goal.target, path=path))

    def _plan(self, goal: _NavGoal) -> SimPath:
        """A path for a navigate goal; planner exceptions (A*/PRM raise on no path with
        ``compress_path``) become PLANNING_FAILURE."""
        robot, world = self._robot, self._world
        if goal.path:
            return self._given_path(goal.path)
        if goal.target is not None:
            if query_to_entity(world, goal.target, mode="location", robot=robot,
                               resolution_strategy="nearest") is None:
                raise _SkillError(
                    "PRECONDITION_FAILURE",
                    f"Unknown navigation target {goal.target!r}: not a room, location, spawn, "
                    "hallway or object of this world.",
                )
        elif goal.pose is not None and check_occupancy(goal.pose, world, robot):
            raise _SkillError("PLANNING_FAILURE", f"Goal pose {_fmt_pose(goal.pose)} is occupied.")
        try:
            path = robot.plan_path(goal=goal.target if goal.target is not None else goal.pose)
        except Exception as exc:
            raise _SkillError("PLANNING_FAILURE", f"Path planner failed: {exc}") from exc
        if path is None or path.num_poses == 0:
            where = goal.target if goal.target is not None else _fmt_pose(goal.pose)
            raise _SkillError("PLANNING_FAILURE", f"Failed to plan a path to {where}.")
        return path

    def _given_path(self, poses: list[Pose]) -> SimPath:
        """A caller's path, starting from where the robot is (so it never teleports) and
        checked against walls and furniture."""
        start = self._robot.get_pose()
        if not poses[0].is_approx(start, abs_tol=1e-3):
            poses = [start, *poses]
        if len(poses) < 2:
            poses = [start, start]
        path = SimPath(poses=poses)
        if not is_path_collision_free(path, self._robot, step_dist=0.025):
            raise _SkillError("PRECONDITION_FAILURE", "The given path is in collision.")
        return path

    def _detect(self, args: dict[str, Any], cancel: threading.Event) -> ExecutionResult:
        return self._run_action(TaskAction("detect", object=_opt_str(args, "object")))

    def _pick(self, args: dict[str, Any], cancel: threading.Event) -> ExecutionResult:
        query = _opt_str(args, "object") or self._default_pick()
        return self._run_action(TaskAction("pick", object=query))

    def _default_pick(self) -> str:
        """With no object named, pick one at the robot's spawn: a detected one first."""
        robot = self._robot
        loc = robot.location
        if not isinstance(loc, ObjectSpawn):
            raise _SkillError("PRECONDITION_FAILURE", "Robot is not at an object spawn; nothing to pick.")
        here = [c for c in loc.children if isinstance(c, Object)]
        detected = [o for o in robot.last_detected_objects if o in here]
        candidates = detected or sorted(here, key=_name)
        if not candidates:
            raise _SkillError("PRECONDITION_FAILURE", f"No object at {loc.name} to pick.")
        return str(candidates[0].name)

    def _place(self, args: dict[str, Any], cancel: threading.Event) -> ExecutionResult:
        self._require_at(_opt_str(args, "target_location"))
        return self._run_action(TaskAction("place"))

    def _open(self, args: dict[str, Any], cancel: threading.Event) -> ExecutionResult:
        self._require_at(_opt_str(args, "target_location"))
        return self._run_action(TaskAction("open"))

    def _close(self, args: dict[str, Any], cancel: threading.Event) -> ExecutionResult:
        self._require_at(_opt_str(args, "target_location"))
        return self._run_action(TaskAction("close"))

    def _require_at(self, target: str | None) -> None:
        """place/open/close never drive: with a target, the robot must already be there."""
        if target is None:
            return
        loc = self._robot.location
        if target in _place_names(loc):
            return
        here = loc.name if loc is not None else "no named place"
        raise _SkillError(
            "PRECONDITION_FAILURE",
            f"Robot is at {here}, not at {target}; navigate to {target} first.",
        )

    def _outcome(self, status: str, message: str) -> SkillOutcome:
        """A SkillOutcome with every output key filled from the robot's current state."""
        robot = self._robot
        held = robot.manipulated_object
        detected = sorted(robot.last_detected_objects, key=_name)
        _, here = _robot_place(robot)
        outputs: dict[str, Any] = {
            "detected_objects": [o.name for o in detected],
            "detected_categories": sorted({str(o.category) for o in detected}),
            "robot_location": here,
            "held_object": held.name if held is not None else None,
            "held_category": held.category if held is not None else None,
        }
        return SkillOutcome(
            success=status == "SUCCESS", status=status, message=message, outputs=outputs
        )


# ---------------------------------------------------------------------- helpers


def _name(entity: Entity) -> str:
    return str(entity.name)


def _planner_of(world: World | None, index: int) -> CachingRRTPlanner | None:
    """The caching planner of robot ``index`` of an older load of the same world, if any."""
    if world is None or index >= len(world.robots):
        return None
    planner = world.robots[index].path_planner
    return planner if isinstance(planner, CachingRRTPlanner) else None


def _robot_place(robot: Robot) -> tuple[str | None, str | None]:
    """(room, spawn-or-location) of the robot; a hallway has neither."""
    loc = robot.location
    if loc is None:
        return None, None
    room = loc.get_room_name()
    here = loc.name if isinstance(loc, (ObjectSpawn, Location)) else None
    return room, here


def _place_names(loc: Entity | None) -> set[str]:
    """Names that identify where the robot stands: a spawn also answers to its location's
    name (``pantry`` for ``pantry_storage``), a hallway to its reversed name."""
    if loc is None:
        return set()
    names = {loc.name}
    if isinstance(loc, ObjectSpawn) and loc.parent is not None:
        names.add(loc.parent.name)
    if isinstance(loc, Hallway):
        names.add(loc.reversed_name)
    return names


def _object_state(obj: Object, robot_room: str | None) -> ObjectState:
    parent = obj.parent
    if isinstance(parent, ObjectSpawn):
        return ObjectState(category=str(obj.category), location=parent.name, room=obj.get_room_name())
    return ObjectState(category=str(obj.category), location=None, room=robot_room)


def _ring(polygon: Any) -> list[tuple[float, float]]:
    """Exterior ring of a shapely polygon, rounded to millimetres to keep payloads small."""
    exterior = getattr(polygon, "exterior", None)
    if exterior is None:
        return []
    return [(round(float(x), 3), round(float(y), 3)) for x, y in exterior.coords]


def _fmt_pose(pose: Pose | None) -> str:
    if pose is None:
        return "(no pose)"
    return f"(x={pose.x:.2f}, y={pose.y:.2f}, yaw={pose.get_yaw():.2f})"


def _opt_str(args: dict[str, Any], key: str) -> str | None:
    value = args.get(key)
    if value is None:
        return None
    if not isinstance(value, str) or not value.strip():
        raise _SkillError("INVALID_ACTION", f"Parameter {key} must be a non-empty string.")
    return value.strip()


def _parse_pose(value: Any) -> Pose:
    """A pose from ``{x, y, yaw}`` (yaw optional, radians)."""
    if not isinstance(value, dict) or not {"x", "y"} <= set(value):
        raise _SkillError("INVALID_ACTION", f"A pose must be {{x, y, yaw}}, got {value!r}.")
    try:
        return Pose(x=float(value["x"]), y=float(value["y"]), yaw=float(value.get("yaw", 0.0)))
    except (TypeError, ValueError) as exc:
        raise _SkillError("INVALID_ACTION", f"Invalid pose {value!r}: {exc}") from exc


def _parse_nav_goal(args: dict[str, Any]) -> _NavGoal:
    """navigate takes exactly one of target_location (a name, or a pose/path for convenience), pose,
    or path."""
    given = [k for k in ("target_location", "pose", "path") if k in args]
    if len(given) != 1:
        raise _SkillError(
            "INVALID_ACTION", "navigate needs exactly one of target_location, pose or path."
        )
    value = args[given[0]]
    if isinstance(value, str):
        return _NavGoal(target=_opt_str(args, given[0]))
    if isinstance(value, dict):
        return _NavGoal(pose=_parse_pose(value))
    if isinstance(value, list) and value:
        return _NavGoal(path=[_parse_pose(p) for p in value])
    raise _SkillError(
        "INVALID_ACTION",
        f"navigate {given[0]} must be a place name, a pose {{x, y, yaw}} or a non-empty path.",
    )
