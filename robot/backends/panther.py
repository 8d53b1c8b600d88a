"""A simulated Husarion Panther: a skid-steer base with Nav2-like skills and a person detector.

The stand-in for the real robot's adapter (``docs/ros2.md`` maps each skill to its Nav2 action and
perception topic). It is deliberately small:

**Kinematic model.** A unicycle (x, y, yaw) commanded with a linear velocity ``v`` and a yaw rate
``w`` per step, both clamped to the Nav2 controller limits of ``world.yaml``; no dynamics, no
slip, no obstacles. A skid-steer Panther turns in place, so the path follower rotates first when
the heading error is large and drives with ``v = v_max * cos(error)`` otherwise.

**Map and planner.** Waypoints hang off one straight corridor; a Navigate path runs from the robot
onto the corridor, along it, and out to the waypoint, then turns to the waypoint's yaw (Nav2's goal
checker: position within ``goal_tolerance``, yaw within ``yaw_tolerance``).

**Detector.** A camera with a horizontal field of view and a range: a scenario actor (a person,
a chair) is detected while it is present, in range and within the field of view — the robot must
turn to see what is behind it. The bearing of the nearest detection of a class is what
HeadingController steers to.

**Time.** The simulator runs in lockstep with the behavior tree: before every tick the runtime
calls :meth:`PantherBackend.before_tick`, which advances simulated time by ``tick_s`` (0.1 s: a
10 Hz BT loop) and moves the robot and the actors. Nothing moves between ticks, so an evaluation
runs as fast as the tree can be ticked and is exactly repeatable. ``realtime=True`` advances by the
wall-clock time since the previous tick instead (demos). Timeout and Delay nodes read this clock.

**Scenarios** (``contracts/panther/scenarios/*.yaml``) script who appears where and when (at a
time, or when the robot comes near a waypoint), when they leave (after a time, or after the robot
has seen them for a while), whether they walk, which Navigate goals fail how often, the start pose
and the episode's simulated-time horizon (after which the runtime ends the execution with TIMEOUT:
"patrol forever" trees end there). Without a scenario the episode is the default one: nobody
around, every goal reachable, and a horizon of :data:`DEFAULT_HORIZON_S`.

Skills that drive the base (Navigate, Spin, MoveForward, BackUp, HeadingController) are exclusive:
starting one pre-empts the one that runs (it ends CANCELED), as a new goal to a Nav2 action server
pre-empts the old one. Wait, WaitForDetection and CheckDetection run alongside anything.
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from robot.backends.base import CompletedSkillHandle, RobotBackend, SkillHandle
from robot.contract import CONTRACTS_DIR
from robot.world import (
    BaseEvent,
    LocationShape,
    MobileBaseState,
    NamedPolygon,
    Pose2D,
    ScenarioInfo,
    Sighting,
    SkillOutcome,
    WorldGeometry,
    WorldState,
    WorldVariant,
    WorldVocabulary,
)

CONTRACT_DIR = CONTRACTS_DIR / "panther"
DEFAULT_WORLD = CONTRACT_DIR / "world.yaml"
SCENARIO_DIR = CONTRACT_DIR / "scenarios"

SKILLS = ("Navigate", "Spin", "Wait", "MoveForward", "BackUp", "WaitForDetection", "CheckDetection",
          "HeadingController")
MOTION_SKILLS = frozenset({"Navigate", "Spin", "MoveForward", "BackUp", "HeadingController"})
SKILL_PARAMS: dict[str, tuple[str, ...]] = {
    "Navigate": ("goal",),
    "Spin": ("angle", "direction", "speed"),
    "Wait": ("seconds",),
    "MoveForward": ("distance", "speed"),
    "BackUp": ("distance", "speed"),
    "WaitForDetection": ("class", "timeout"),
    "CheckDetection": ("class",),
    "HeadingController": ("class",),
}
MAX_EVENTS = 400
DEFAULT_HORIZON_S = 300.0
"""Simulated seconds of an episode without a scenario (and of a scenario file that names none):
a tree that never ends by itself ("patrol until you see a person" in an empty world) ends there."""
TWO_PI = 2.0 * math.pi


def wrap(angle: float) -> float:
    """An angle in (-pi, pi]."""
    return math.atan2(math.sin(angle), math.cos(angle))


def clamp(value: float, limit: float) -> float:
    return max(-limit, min(limit, value))


class SkillFailure(Exception):
    """A skill ends with a status; raised inside skill steps to keep them flat."""

    def __init__(self, status: str, message: str, outputs: dict[str, Any] | None = None) -> None:
        super().__init__(message)
        self.status, self.message, self.outputs = status, message, outputs or {}


# --- world and scenario files --------------------------------------------------------------


@dataclass
class Waypoint:
    name: str
    x: float
    y: float
    yaw: float | None = None


@dataclass
class World:
    """The static map of ``world.yaml``."""

    name: str
    home: str
    corridor_y: float
    corridor_x: tuple[float, float]
    corridor_half_width: float
    waypoints: dict[str, Waypoint]
    detection_classes: list[str]
    max_linear: float
    max_angular: float
    goal_tolerance: float
    yaw_tolerance: float
    fov: float
    range_m: float
    facing_tolerance: float
    things: list[dict[str, Any]]

    @classmethod
    def load(cls, path: Path) -> World:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        corridor, robot, camera = data["corridor"], data.get("robot", {}), data.get("camera", {})
        waypoints = {name: Waypoint(name, float(w["x"]), float(w["y"]), float(w["yaw"]) if "yaw" in w else None)
                     for name, w in data["waypoints"].items()}
        if data["home"] not in waypoints:
            raise ValueError(f"{path}: home {data['home']!r} is not a waypoint")
        return cls(name=str(data.get("name", path.stem)), home=str(data["home"]), corridor_y=float(corridor["y"]),
                   corridor_x=(float(corridor["x_min"]), float(corridor["x_max"])),
                   corridor_half_width=float(corridor.get("half_width", 1.5)), waypoints=waypoints,
                   detection_classes=[str(c) for c in data["detection_classes"]],
                   max_linear=float(robot.get("max_linear", 1.0)), max_angular=float(robot.get("max_angular", 1.0)),
                   goal_tolerance=float(robot.get("goal_tolerance", 0.25)),
                   yaw_tolerance=float(robot.get("yaw_tolerance", 0.2)),
                   fov=math.radians(float(camera.get("fov_deg", 70.0))), range_m=float(camera.get("range_m", 8.0)),
                   facing_tolerance=float(camera.get("facing_tolerance", 0.25)),
                   things=list(data.get("things", []) or []))

    def point(self, spec: Any, where: str) -> tuple[float, float]:
        """[x, y], a waypoint name, or {waypoint: name, offset: [dx, dy]} -> coordinates."""
        if isinstance(spec, str):
            spec = {"waypoint": spec}
        if isinstance(spec, dict):
            name = spec.get("waypoint")
            if name not in self.waypoints:
                raise ValueError(f"{where}: unknown waypoint {name!r}")
            dx, dy = (spec.get("offset") or [0.0, 0.0])
            wp = self.waypoints[name]
            return wp.x + float(dx), wp.y + float(dy)
        if isinstance(spec, list | tuple) and len(spec) == 2:
            return float(spec[0]), float(spec[1])
        raise ValueError(f"{where}: a position is [x, y], a waypoint name or {{waypoint, offset}}, got {spec!r}")


@dataclass
class ActorSpec:
    """One scripted actor of a scenario."""

    id: str
    detection_class: str
    position: tuple[float, float]
    appear_at: float | None = 0.0
    appear_near: tuple[str, float] | None = None
    leave_after: float | None = None
    leave_at: float | None = None
    leave_after_seen: float | None = None
    walk_to: tuple[float, float] | None = None
    walk_speed: float = 0.5


@dataclass
class Scenario:
    """A scenario file: start, horizon, actors and navigation failures."""

    name: str
    description: str = ""
    start: str | None = None
    start_yaw: float | None = None
    horizon_s: float | None = None
    """Simulated seconds from the reset after which the episode is over (None: no horizon)."""
    tick_s: float = 0.1
    actors: list[ActorSpec] = field(default_factory=list)
    nav_fail: dict[str, int] = field(default_factory=dict)
    nav_blocked: list[str] = field(default_factory=list)
    fail_after_s: float = 3.0

    @classmethod
    def load(cls, path: Path, world: World) -> Scenario:
        data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
        return cls.from_dict(path.stem, data, world, str(path))

    @classmethod
    def from_dict(cls, name: str, data: dict[str, Any], world: World, where: str = "scenario") -> Scenario:
        known = {"description", "start", "horizon_s", "tick_s", "people", "things", "navigation"}
        unknown = set(data) - known
        if unknown:
            raise ValueError(f"{where}: unknown keys {sorted(unknown)} (known: {sorted(known)})")
        start = data.get("start") or {}
        if isinstance(start, str):
            start = {"waypoint": start}
        if start.get("waypoint") is not None and start["waypoint"] not in world.waypoints:
            raise ValueError(f"{where}: start waypoint {start['waypoint']!r} is not a waypoint")
        nav = data.get("navigation") or {}
        for goal in list(nav.get("fail", {}) or {}) + list(nav.get("blocked", []) or []):
            if goal not in world.waypoints:
                raise ValueError(f"{where}: navigation names unknown waypoint {goal!r}")
        actors = [_actor(raw, world, f"{where}: people[{i}]", "person")
                  for i, raw in enumerate(data.get("people", []) or [])]
        actors += [_actor(raw, world, f"{where}: things[{i}]", None) for i, raw in enumerate(data.get("things", []) or [])]
        ids = [a.id for a in actors]
        if len(set(ids)) != len(ids):
            raise ValueError(f"{where}: actor ids must be unique, got {ids}")
        return cls(name=name, description=str(data.get("description", "")), start=start.get("waypoint"),
                   start_yaw=float(start["yaw"]) if "yaw" in start else None,
                   horizon_s=float(data.get("horizon_s", DEFAULT_HORIZON_S)), tick_s=float(data.get("tick_s", 0.1)),
                   actors=actors, nav_fail={str(k): int(v) for k, v in (nav.get("fail") or {}).items()},
                   nav_blocked=[str(g) for g in nav.get("blocked", []) or []],
                   fail_after_s=float(nav.get("fail_after_s", 3.0)))


def _actor(raw: dict[str, Any], world: World, where: str, default_class: str | None) -> ActorSpec:
    allowed = {"id", "class", "at", "appear", "leave", "walk"}
    if not isinstance(raw, dict) or set(raw) - allowed:
        raise ValueError(f"{where}: an actor is a mapping of {sorted(allowed)}")
    cls = str(raw.get("class", default_class or ""))
    if cls not in world.detection_classes:
        raise ValueError(f"{where}: class {cls!r} is not a detection class ({', '.join(world.detection_classes)})")
    spec = ActorSpec(id=str(raw.get("id", f"{cls}_{id(raw)}")), detection_class=cls,
                     position=world.point(raw.get("at"), where))
    appear = raw.get("appear") or {"at": 0.0}
    if "near" in appear:
        if appear["near"] not in world.waypoints:
            raise ValueError(f"{where}: appear.near names unknown waypoint {appear['near']!r}")
        spec.appear_at, spec.appear_near = None, (str(appear["near"]), float(appear.get("within", 3.0)))
    else:
        spec.appear_at = float(appear.get("at", 0.0))
    leave = raw.get("leave") or {}
    spec.leave_after = float(leave["after"]) if "after" in leave else None
    spec.leave_at = float(leave["at"]) if "at" in leave else None
    spec.leave_after_seen = float(leave["after_seen"]) if "after_seen" in leave else None
    walk = raw.get("walk")
    if walk:
        spec.walk_to = world.point(walk.get("to"), f"{where}.walk")
        spec.walk_speed = float(walk.get("speed", 0.5))
    return spec


def scenario_names() -> list[str]:
    """The scenarios shipped with the contract."""
    return sorted(p.stem for p in SCENARIO_DIR.glob("*.yaml"))


def unknown_scenario(name: str) -> str:
    """What to say of a scenario name that is not one: the close name, if any, and every known one."""
    from robot.gate import closest

    close = closest(name, scenario_names())
    guess = f"; did you mean {close!r}?" if close else ""
    return f"unknown scenario {name!r}{guess} (known: {', '.join(scenario_names())})"


def default_episode() -> Scenario:
    """The episode without a scenario: nobody around, every goal reachable, a finite horizon."""
    return Scenario(name="default", description="Nobody around; every waypoint reachable.",
                    horizon_s=DEFAULT_HORIZON_S)


def is_scenario_file(path: Path) -> bool:
    """Whether ``path`` holds a scenario (its keys) rather than a world map (``waypoints``,
    ``corridor``): ``--world`` given a scenario file is told so instead of failing to load it."""
    try:
        data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError, UnicodeDecodeError):
        return False
    if not isinstance(data, dict) or {"waypoints", "corridor", "rooms", "locations"} & set(data):
        return False
    return bool(set(data) & {"people", "things", "horizon_s", "navigation", "tick_s"})


# --- live state ------------------------------------------------------------------------------


@dataclass
class Actor:
    spec: ActorSpec
    x: float
    y: float
    present: bool = False
    appeared_at: float | None = None
    gone: bool = False
    first_seen: float | None = None
    visible: bool = False
    record: Sighting = field(default_factory=lambda: Sighting(detection_class=""))


class _Run:
    """One skill invocation: a small state machine stepped by the simulator."""

    def __init__(self, backend: PantherBackend, skill: str, params: dict[str, Any]) -> None:
        self.backend = backend
        self.skill = skill
        self.params = params
        self.elapsed = 0.0
        self.outcome: SkillOutcome | None = None
        self.done_event = threading.Event()

    # subclasses: start() may finish at once; step(dt) -> (v, w) command for this step

    def start(self) -> None:
        """Called when the skill starts (may end it at once)."""

    def step(self, dt: float) -> tuple[float, float]:
        return 0.0, 0.0

    def after_step(self) -> None:
        """Called after the world moved (detections are fresh)."""

    def finish(self, status: str, message: str = "", outputs: dict[str, Any] | None = None) -> None:
        if self.outcome is None:
            self.outcome = self.backend.outcome(status, message, outputs)
            self.done_event.set()


class _Navigate(_Run):
    def start(self) -> None:
        sim = self.backend
        self.goal = sim.world.waypoints[str(self.params["goal"])]
        sim.count_nav_attempt(self.goal.name)
        self.path = sim.plan(self.goal)
        self.index = 0
        self.fails = sim.take_nav_failure(self.goal.name)
        sim.event("nav_start", self.goal.name)

    def step(self, dt: float) -> tuple[float, float]:
        sim = self.backend
        if self.fails and self.elapsed >= sim.scenario.fail_after_s:
            raise SkillFailure("EXECUTION_FAILURE",
                               f"Navigation to {self.goal.name} aborted: the path is blocked (Nav2 would report ABORTED).")
        while self.index < len(self.path):
            tx, ty = self.path[self.index]
            final = self.index == len(self.path) - 1
            dist = math.hypot(tx - sim.x, ty - sim.y)
            if dist <= (sim.world.goal_tolerance if final else 0.15):
                self.index += 1
                continue
            error = wrap(math.atan2(ty - sim.y, tx - sim.x) - sim.yaw)
            w = clamp(2.0 * error, sim.world.max_angular)
            v = 0.0 if abs(error) > 0.6 else min(sim.world.max_linear * math.cos(error), dist / dt)
            return v, w
        if self.goal.yaw is not None:
            error = wrap(self.goal.yaw - sim.yaw)
            if abs(error) > sim.world.yaw_tolerance:
                return 0.0, clamp(2.0 * error, sim.world.max_angular)
        sim.arrived(self.goal.name)
        self.finish("SUCCESS", f"Reached {self.goal.name}.")
        return 0.0, 0.0


class _Spin(_Run):
    def start(self) -> None:
        speed = abs(float(self.params.get("speed", 0.5)))
        self.speed = min(max(speed, 0.05), self.backend.world.max_angular)
        angle = self.params.get("angle")
        if angle is not None:
            self.remaining = abs(float(angle))
            self.sign = 1.0 if float(angle) >= 0 else -1.0
        else:
            self.remaining = math.inf  # spin until halted
            self.sign = -1.0 if self.params.get("direction") == "right" else 1.0
        if self.remaining == 0.0:
            self.finish("SUCCESS", "Spun 0 rad.")

    def step(self, dt: float) -> tuple[float, float]:
        turn = min(self.speed * dt, self.remaining)
        self.remaining -= turn
        if self.remaining <= 1e-9:
            self.finish("SUCCESS", f"Spun {abs(float(self.params['angle'])):.2f} rad.")
        return 0.0, self.sign * turn / dt


class _Drive(_Run):
    direction = 1.0
    default_speed = 0.3

    def start(self) -> None:
        self.remaining = abs(float(self.params["distance"]))
        speed = abs(float(self.params.get("speed", self.default_speed)))
        self.speed = min(max(speed, 0.05), self.backend.world.max_linear)

    def step(self, dt: float) -> tuple[float, float]:
        move = min(self.speed * dt, self.remaining)
        self.remaining -= move
        if self.remaining <= 1e-9:
            self.finish("SUCCESS", f"{self.skill} {abs(float(self.params['distance'])):.2f} m done.")
        return self.direction * move / dt, 0.0


class _MoveForward(_Drive):
    direction = 1.0
    default_speed = 0.3


class _BackUp(_Drive):
    direction = -1.0
    default_speed = 0.15


class _Wait(_Run):
    def start(self) -> None:
        self.seconds = max(float(self.params["seconds"]), 0.0)
        if self.seconds == 0.0:
            self.finish("SUCCESS", "Waited 0 s.")

    def after_step(self) -> None:
        if self.elapsed >= self.seconds - 1e-9:
            self.finish("SUCCESS", f"Waited {self.seconds:g} s.")


class _WaitForDetection(_Run):
    def start(self) -> None:
        self.cls = str(self.params["class"])
        timeout = self.params.get("timeout")
        self.timeout = float(timeout) if timeout is not None else math.inf
        self.after_step()

    def after_step(self) -> None:
        target = self.backend.nearest(self.cls)
        if target is not None:
            self.finish("SUCCESS", f"Detected a {self.cls}.", self.backend.detection_outputs(target))
        elif self.elapsed >= self.timeout - 1e-9:
            self.finish("FAILURE", f"No {self.cls} detected within {self.timeout:g} s.")


class _HeadingController(_Run):
    grace_s = 0.5
    gain = 1.5

    def start(self) -> None:
        self.cls = str(self.params["class"])
        target = self.backend.nearest(self.cls)
        if target is None:
            raise SkillFailure("FAILURE", f"No {self.cls} in view to face.")
        self.target = target
        self.bearing = self.backend.bearing(target)
        self.unseen = 0.0

    def step(self, dt: float) -> tuple[float, float]:
        return 0.0, clamp(self.gain * self.bearing, self.backend.world.max_angular)

    def after_step(self) -> None:
        sim = self.backend
        if not self.target.visible:
            other = sim.nearest(self.cls)
            if other is not None:
                self.target = other
        if self.target.visible:
            self.bearing = sim.bearing(self.target)
            self.unseen = 0.0
            return
        self.unseen += sim.last_dt
        if self.unseen >= self.grace_s:
            self.finish("SUCCESS", f"The {self.cls} left the view; stopped facing it.")


RUNS: dict[str, type[_Run]] = {
    "Navigate": _Navigate, "Spin": _Spin, "Wait": _Wait, "MoveForward": _MoveForward, "BackUp": _BackUp,
    "WaitForDetection": _WaitForDetection, "HeadingController": _HeadingController,
}


class _Handle(SkillHandle):
    """A handle on a simulated skill. In lockstep, waiting in wall time never advances the world,
    so :meth:`wait` returns at once (the runtime ticks instead)."""

    def __init__(self, backend: PantherBackend, run: _Run) -> None:
        self.backend = backend
        self.run = run

    def done(self) -> bool:
        return self.run.outcome is not None

    def result(self) -> SkillOutcome | None:
        return self.run.outcome

    def cancel(self) -> None:
        self.backend.halt(self.run, "Canceled by caller.")

    def wait(self, timeout: float | None = None) -> SkillOutcome | None:
        if self.run.outcome is None and not self.backend.lockstep:
            self.run.done_event.wait(timeout)
        return self.run.outcome


# --- the backend --------------------------------------------------------------------------


class PantherBackend(RobotBackend):
    """The simulated Panther behind the :class:`RobotBackend` interface."""

    name = "panther"
    skills = SKILLS

    def __init__(self, world_file: str | Path | None = None, realtime: bool = False, scenario: str | None = None) -> None:
        self.world_file = Path(world_file) if world_file is not None else DEFAULT_WORLD
        self.world = World.load(self.world_file)
        self.realtime = realtime
        self.lockstep = not realtime
        if scenario is not None and scenario not in scenario_names():
            raise ValueError(unknown_scenario(scenario))
        self.default_scenario = scenario
        self._lock = threading.RLock()
        self._vocabulary = WorldVocabulary(waypoints=sorted(self.world.waypoints),
                                           detection_classes=list(self.world.detection_classes))
        self.reset()

    # ------------------------------------------------------------------ lifecycle

    def scenario_file(self, name: str) -> Path:
        path = SCENARIO_DIR / f"{name}.yaml"
        if not name.replace("_", "").replace("-", "").isalnum() or not path.is_file():
            raise ValueError(f"Invalid world variant: {unknown_scenario(name)}")
        return path

    def scenarios(self) -> list[ScenarioInfo]:
        """Every scenario shipped with the contract, for an operator to choose from."""
        infos = []
        for name in scenario_names():
            try:
                scenario = Scenario.load(SCENARIO_DIR / f"{name}.yaml", self.world)
            except (OSError, ValueError, yaml.YAMLError):
                continue
            infos.append(ScenarioInfo(name=name, description=" ".join(scenario.description.split()),
                                      horizon_s=scenario.horizon_s,
                                      people=sum(a.detection_class == "person" for a in scenario.actors),
                                      things=sum(a.detection_class != "person" for a in scenario.actors)))
        return infos

    def reset(self, variant: WorldVariant | None = None) -> None:
        """A fresh episode: the scenario's start, actors and failures, then the variant's."""
        variant = variant or WorldVariant()
        self._check_variant(variant)
        name = variant.scenario or self.default_scenario
        scenario = Scenario.load(self.scenario_file(name), self.world) if name else default_episode()
        with self._lock:
            for run in list(getattr(self, "_active", [])):
                self.halt(run, "Canceled: the world was reset.")
            self.scenario = scenario
            self.t = 0.0
            self.last_dt = scenario.tick_s
            self._wall = time.monotonic()
            start = self.world.waypoints[scenario.start or self.world.home]
            self.x, self.y = start.x, start.y
            self.yaw = scenario.start_yaw if scenario.start_yaw is not None else (start.yaw or 0.0)
            self._active: list[_Run] = []
            self._fail_counts = {k: v for k, v in variant.fail.items()}
            self._nav_fail = dict(scenario.nav_fail)
            for goal, count in variant.fail_goals.items():
                self._nav_fail[goal] = self._nav_fail.get(goal, 0) + count
            things = [_actor(raw, self.world, f"{self.world_file}: things", None) for raw in self.world.things]
            self._actors = [Actor(spec=spec, x=spec.position[0], y=spec.position[1],
                                  record=Sighting(detection_class=spec.detection_class))
                            for spec in things + scenario.actors]
            self.state = MobileBaseState(home=self.world.home, last_waypoint=start.name, scenario=scenario.name,
                                         horizon_s=scenario.horizon_s)
            self._update_actors(0.0)
            self._update_detections(0.0, 0.0)

    def _check_variant(self, variant: WorldVariant) -> None:
        problems = []
        if variant.remove or variant.move or variant.close:
            problems.append("remove/move/close: the Panther world has no objects or doors")
        problems += [f"fail: unknown skill {s!r}" for s in variant.fail if s not in SKILLS]
        problems += [f"fail: negative count for {s!r}" for s, n in variant.fail.items() if n < 0]
        problems += [f"fail_goals: unknown waypoint {g!r}" for g in variant.fail_goals if g not in self.world.waypoints]
        problems += [f"fail_goals: negative count for {g!r}" for g, n in variant.fail_goals.items() if n < 0]
        if problems:
            raise ValueError("Invalid world variant: " + "; ".join(problems))
        if variant.scenario:
            self.scenario_file(variant.scenario)

    def shutdown(self) -> None:
        with self._lock:
            for run in list(self._active):
                self.halt(run, "Canceled: the robot shut down.")

    # ------------------------------------------------------------------ the runtime's hooks

    def before_tick(self) -> None:
        with self._lock:
            if self.lockstep:
                dt = self.scenario.tick_s
            else:
                now = time.monotonic()
                dt = min(max(now - self._wall, 0.0), 0.25)
                self._wall = now
            if dt > 0:
                self.step(dt)

    def clock(self) -> float:
        return self.t

    def episode_over(self) -> str | None:
        horizon = self.scenario.horizon_s
        if horizon is not None and self.t >= horizon - 1e-9:
            return (f"simulated time limit of {horizon:g} s reached (scenario {self.scenario.name}); "
                    "reset_world starts a new episode")
        return None

    def step(self, dt: float) -> None:
        """Advance the world by ``dt`` simulated seconds."""
        with self._lock:
            self.last_dt = dt
            v = w = 0.0
            for run in list(self._active):
                run.elapsed += dt
                try:
                    rv, rw = run.step(dt)
                except SkillFailure as failure:
                    self._end(run, failure.status, failure.message, failure.outputs)
                    continue
                if run.skill in MOTION_SKILLS:
                    v, w = rv, rw
            seen_before = {a.spec.detection_class for a in self._actors if a.visible}
            self._move(v, w, dt, seen_before)
            self.t = round(self.t + dt, 9)
            self._update_actors(dt)
            self._update_detections(v, dt)
            for run in list(self._active):
                if run.outcome is None:
                    run.after_step()
                if run.outcome is not None:
                    self._retire(run)

    def _move(self, v: float, w: float, dt: float, seen: set[str]) -> None:
        v = clamp(v, self.world.max_linear)
        w = clamp(w, self.world.max_angular)
        if abs(v) < 1e-9 and abs(w) < 1e-9:
            return
        mid = self.yaw + 0.5 * w * dt
        self.x += v * math.cos(mid) * dt
        self.y += v * math.sin(mid) * dt
        self.yaw = wrap(self.yaw + w * dt)
        state = self.state
        state.distance_m = round(state.distance_m + abs(v) * dt, 6)
        state.rotation_rad = round(state.rotation_rad + abs(w) * dt, 6)
        state.last_motion_s = round(self.t + dt, 6)
        for cls in seen:
            state.motion_while_seen_m[cls] = round(state.motion_while_seen_m.get(cls, 0.0) + abs(v) * dt, 6)

    def _update_actors(self, dt: float) -> None:
        for actor in self._actors:
            spec = actor.spec
            if actor.gone:
                continue
            if not actor.present:
                near = spec.appear_near
                if (spec.appear_at is not None and self.t >= spec.appear_at - 1e-9) or (
                        near is not None and self._distance_to(near[0]) <= near[1]):
                    actor.present, actor.appeared_at = True, self.t
                    self.event("appeared", spec.id)
                continue
            since = self.t - (actor.appeared_at or 0.0)
            if ((spec.leave_after is not None and since >= spec.leave_after - 1e-9)
                    or (spec.leave_at is not None and self.t >= spec.leave_at - 1e-9)
                    or (spec.leave_after_seen is not None and actor.first_seen is not None
                        and self.t - actor.first_seen >= spec.leave_after_seen - 1e-9)):
                actor.present, actor.gone, actor.visible = False, True, False
                actor.record.left = True
                self.event("left", spec.id)
                continue
            if spec.walk_to is not None:
                tx, ty = spec.walk_to
                dist = math.hypot(tx - actor.x, ty - actor.y)
                move = min(spec.walk_speed * dt, dist)
                if dist > 1e-9:
                    actor.x += (tx - actor.x) / dist * move
                    actor.y += (ty - actor.y) / dist * move

    def _update_detections(self, v: float, dt: float) -> None:
        state = self.state
        for actor in self._actors:
            record = actor.record
            if actor.present:
                record.present_s = round(record.present_s + dt, 6)
                if actor.first_seen is not None:
                    record.seen_s = round(record.seen_s + dt, 6)
            visible = actor.present and self._in_view(actor)
            if visible and not actor.visible:
                self.event("seen", actor.spec.id)
            elif actor.visible and not visible and actor.present:
                self.event("lost", actor.spec.id)
            actor.visible = visible
            if visible:
                cls = actor.spec.detection_class
                if actor.first_seen is None:
                    actor.first_seen = record.first_seen_s = self.t
                if cls not in state.first_seen:
                    state.first_seen[cls] = self.t
                    state.distance_at_first_seen[cls] = state.distance_m
                if abs(self.bearing(actor)) <= self.world.facing_tolerance and dt > 0:
                    record.faced_s = round(record.faced_s + dt, 6)
            if actor.present or actor.gone:
                state.sightings[actor.spec.id] = record

    def _distance_to(self, waypoint: str) -> float:
        wp = self.world.waypoints[waypoint]
        return math.hypot(wp.x - self.x, wp.y - self.y)

    def _in_view(self, actor: Actor) -> bool:
        distance = math.hypot(actor.x - self.x, actor.y - self.y)
        return distance <= self.world.range_m and abs(self.bearing(actor)) <= self.world.fov / 2

    def bearing(self, actor: Actor) -> float:
        """The actor's direction relative to the robot's heading (radians, left positive)."""
        return wrap(math.atan2(actor.y - self.y, actor.x - self.x) - self.yaw)

    def nearest(self, cls: str) -> Actor | None:
        """The nearest detected actor of ``cls``, or None."""
        seen = [a for a in self._actors if a.visible and a.spec.detection_class == cls]
        return min(seen, key=lambda a: math.hypot(a.x - self.x, a.y - self.y)) if seen else None

    def detection_outputs(self, actor: Actor) -> dict[str, Any]:
        return {"bearing": round(self.bearing(actor), 4), "distance": round(math.hypot(actor.x - self.x, actor.y - self.y), 3)}

    # ------------------------------------------------------------------ navigation helpers

    def plan(self, goal: Waypoint) -> list[tuple[float, float]]:
        """Onto the corridor, along it, out to the goal (the corridor is the roadmap)."""
        cy = self.world.corridor_y
        lo, hi = self.world.corridor_x
        points = [(min(max(self.x, lo), hi), cy), (min(max(goal.x, lo), hi), cy), (goal.x, goal.y)]
        path: list[tuple[float, float]] = []
        last = (self.x, self.y)
        for point in points:
            if math.hypot(point[0] - last[0], point[1] - last[1]) > 0.05:
                path.append(point)
                last = point
        return path or [(goal.x, goal.y)]

    def count_nav_attempt(self, goal: str) -> None:
        self.state.nav_attempts[goal] = self.state.nav_attempts.get(goal, 0) + 1

    def take_nav_failure(self, goal: str) -> bool:
        if goal in self.scenario.nav_blocked:
            return True
        if self._nav_fail.get(goal, 0) > 0:
            self._nav_fail[goal] -= 1
            return True
        return False

    def arrived(self, goal: str) -> None:
        self.state.visited.append(goal)
        self.state.last_waypoint = goal
        self.event("arrived", goal)

    def event(self, kind: str, what: str = "") -> None:
        events = self.state.events
        if len(events) < MAX_EVENTS:
            events.append(BaseEvent(t=round(self.t, 3), event=kind, what=what))
        elif len(events) == MAX_EVENTS:
            events.append(BaseEvent(t=round(self.t, 3), event="truncated", what=f"more than {MAX_EVENTS} events"))

    # ------------------------------------------------------------------ skills

    def start_skill(self, skill: str, params: dict[str, Any]) -> SkillHandle:
        with self._lock:
            refusal = self._refusal(skill, params)
            if refusal is not None:
                return CompletedSkillHandle(refusal)
            args = {k: v for k, v in params.items() if v is not None}
            self.state.skill_counts[skill] = self.state.skill_counts.get(skill, 0) + 1
            if skill != "CheckDetection":  # a condition ticked every tick would flood the record
                self.event("skill_start", skill)
            if skill == "CheckDetection":
                cls = str(args["class"])
                target = self.nearest(cls)
                if target is None:
                    return CompletedSkillHandle(self.outcome("FAILURE", f"No {cls} detected."))
                return CompletedSkillHandle(self.outcome("SUCCESS", f"A {cls} is detected.", self.detection_outputs(target)))
            if skill in MOTION_SKILLS:
                for other in [r for r in self._active if r.skill in MOTION_SKILLS]:
                    self._end(other, "CANCELED", f"Pre-empted by {skill}.")
            run = RUNS[skill](self, skill, args)
            try:
                run.start()
            except SkillFailure as failure:
                run.finish(failure.status, failure.message, failure.outputs)
            except (KeyError, TypeError, ValueError) as exc:
                run.finish("INVALID_ACTION", f"{skill}: bad parameters ({exc}).")
            if run.outcome is None:
                self._active.append(run)
            else:
                self._record_end(run)
            return _Handle(self, run)

    def _refusal(self, skill: str, params: dict[str, Any]) -> SkillOutcome | None:
        if skill not in SKILLS:
            return self.outcome("INVALID_ACTION", f"Unknown skill {skill!r}; this robot's skills are: {', '.join(SKILLS)}.")
        unknown = sorted(set(params) - set(SKILL_PARAMS[skill]))
        if unknown:
            return self.outcome("INVALID_ACTION", f"{skill} got unknown parameter(s) {', '.join(unknown)}; "
                                                  f"it accepts: {', '.join(SKILL_PARAMS[skill])}.")
        if skill == "Navigate" and params.get("goal") not in self.world.waypoints:
            return self.outcome("INVALID_ACTION", f"Unknown goal {params.get('goal')!r}: not a waypoint of this map.")
        for key in ("class",):
            if key in SKILL_PARAMS[skill] and params.get(key) not in self.world.detection_classes:
                return self.outcome("INVALID_ACTION", f"{skill}: {params.get(key)!r} is not a detection class.")
        if self._fail_counts.get(skill, 0) > 0:
            self._fail_counts[skill] -= 1
            self.state.skill_counts[skill] = self.state.skill_counts.get(skill, 0) + 1
            if skill == "Navigate":
                self.count_nav_attempt(str(params["goal"]))
                self.state.nav_failures[str(params["goal"])] = self.state.nav_failures.get(str(params["goal"]), 0) + 1
            return self.outcome("EXECUTION_FAILURE", f"Simulated {skill} failure.")
        return None

    def halt(self, run: _Run, message: str) -> None:
        """Stop a running skill (the tree halted it, or a reset): it ends CANCELED."""
        with self._lock:
            if run.outcome is None:
                self._end(run, "CANCELED", message)

    def _end(self, run: _Run, status: str, message: str, outputs: dict[str, Any] | None = None) -> None:
        run.finish(status, message, outputs)
        self._retire(run)

    def _retire(self, run: _Run) -> None:
        if run in self._active:
            self._active.remove(run)
            self._record_end(run)

    def _record_end(self, run: _Run) -> None:
        outcome = run.outcome
        if outcome is None or run.skill != "Navigate":
            return
        goal = str(run.params.get("goal"))
        if outcome.status == "CANCELED":
            self.event("nav_halted", goal)
        elif not outcome.success:
            self.state.nav_failures[goal] = self.state.nav_failures.get(goal, 0) + 1
            self.event("nav_failed", goal)

    def outcome(self, status: str, message: str = "", outputs: dict[str, Any] | None = None) -> SkillOutcome:
        return SkillOutcome(success=status == "SUCCESS", status=status, message=message,
                            outputs={"waypoint": self._current_waypoint(), **(outputs or {})})

    def run_skill(self, skill: str, params: dict[str, Any] | None = None, timeout: float | None = None) -> SkillOutcome:
        """Start a skill and step the simulation until it ends; ``timeout`` is in simulated
        seconds (default 600). A skill still running then is canceled."""
        handle = self.start_skill(skill, dict(params or {}))
        limit = self.t + (600.0 if timeout is None else timeout)
        while not handle.done() and self.t < limit - 1e-9:
            self.step(self.scenario.tick_s)
        if not handle.done():
            handle.cancel()
        outcome = handle.result()
        assert outcome is not None
        return outcome

    # ------------------------------------------------------------------ what the world looks like

    def vocabulary(self) -> WorldVocabulary:
        return self._vocabulary.model_copy(deep=True)

    def _nearest_waypoint(self) -> tuple[Waypoint, float]:
        best = min(self.world.waypoints.values(), key=lambda w: math.hypot(w.x - self.x, w.y - self.y))
        return best, math.hypot(best.x - self.x, best.y - self.y)

    def _current_waypoint(self) -> str | None:
        best, distance = self._nearest_waypoint()
        return best.name if distance <= self.world.goal_tolerance + 0.05 else None

    def world_state(self) -> WorldState:
        with self._lock:
            state = self.state.model_copy(deep=True)
            state.sim_time = round(self.t, 3)
            state.current_waypoint = self._current_waypoint()
            nearest, distance = self._nearest_waypoint()
            state.nearest_waypoint, state.nearest_waypoint_m = nearest.name, round(distance, 3)
            state.sightings = {k: v.model_copy() for k, v in state.sightings.items()}
            return WorldState(robot_location=state.current_waypoint,
                              robot_pose=Pose2D(x=round(self.x, 3), y=round(self.y, 3), yaw=round(self.yaw, 3)),
                              mobile_base=state)

    def geometry(self) -> WorldGeometry:
        world = self.world
        lo, hi = world.corridor_x
        cy, hw = world.corridor_y, world.corridor_half_width
        corridor = [(lo, cy - hw), (hi, cy - hw), (hi, cy + hw), (lo, cy + hw), (lo, cy - hw)]
        shapes = []
        for wp in world.waypoints.values():
            r = 0.4
            shapes.append(LocationShape(name=wp.name, centre=(wp.x, wp.y),
                                        polygon=[(wp.x - r, wp.y - r), (wp.x + r, wp.y - r), (wp.x + r, wp.y + r),
                                                 (wp.x - r, wp.y + r), (wp.x - r, wp.y - r)]))
        xs = [p[0] for s in shapes for p in s.polygon] + [lo, hi]
        ys = [p[1] for s in shapes for p in s.polygon] + [cy - hw, cy + hw]
        return WorldGeometry(hallways=[NamedPolygon(name="corridor", polygon=corridor)], locations=shapes,
                             bounds=(min(xs), min(ys), max(xs), max(ys)))
