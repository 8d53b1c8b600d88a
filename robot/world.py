"""World models shared by the backends, the gate and the server.

These are plain data: a backend fills them from its simulator (or real robot), the gate checks
tree parameters against a :class:`WorldVocabulary`, the server publishes them over MCP, and the
evaluator compares :class:`WorldState` snapshots taken before and after an execution. Nothing here
imports a simulator, so a ROS 2 / Nav2 backend can produce the same models.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

VocabularyClass = Literal["room", "location", "spawn", "object", "category", "hallway", "waypoint", "detection_class"]
"""The classes of world names a contract parameter may draw from (see ``robot/contract.py``)."""

SKILL_STATUSES = (
    "SUCCESS",
    "PRECONDITION_FAILURE",
    "PLANNING_FAILURE",
    "EXECUTION_FAILURE",
    "POSTCONDITION_FAILURE",
    "INVALID_ACTION",
    "CANCELED",
    "UNKNOWN",
    "ERROR",
)
"""Status names a :class:`SkillOutcome` may carry: PyRoboSim's ``ExecutionStatus`` names plus
``ERROR`` for a simulator exception. Kept as strings so a non-PyRoboSim backend can use them."""


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


class WorldVocabulary(_Model):
    """The names an agent may use for this world, and nothing more.

    Published with the contract so that trees name real places and things. It lists names only —
    never where an object currently is — so an agent must still navigate and detect; a backend
    computes it from the world as loaded, before any variant, so that a variant (e.g. bread
    removed) is not given away by a missing name.
    """

    rooms: list[str] = Field(default_factory=list)
    """Room names, e.g. ``kitchen``."""
    locations: list[str] = Field(default_factory=list)
    """Furniture / location names, e.g. ``pantry``."""
    spawns: list[str] = Field(default_factory=list)
    """Object spawn names (the surfaces objects rest on), e.g. ``pantry_storage``."""
    objects: list[str] = Field(default_factory=list)
    """Object instance names, e.g. ``bread0``."""
    categories: list[str] = Field(default_factory=list)
    """Object categories, e.g. ``bread``."""
    hallways: list[str] = Field(default_factory=list)
    """Hallway names, e.g. ``hall_dining_kitchen``."""
    openable: list[str] = Field(default_factory=list)
    """Locations that are meant to be opened and closed (doors, e.g. ``fridge``)."""
    spawn_parents: dict[str, str] = Field(default_factory=dict)
    """Spawn name -> its location name (``pantry_storage`` -> ``pantry``); static furniture
    structure, not object placement, so ``place(target_location="pantry")`` can be checked."""
    location_rooms: dict[str, str] = Field(default_factory=dict)
    """Location name -> the room it stands in (``pantry`` -> ``kitchen``); static furniture
    structure, so "the bread in the kitchen" can be searched for where it could be, not everywhere."""
    waypoints: list[str] = Field(default_factory=list)
    """Named navigation goals of a mobile base (Nav2-style), e.g. ``kitchen_entrance``."""
    detection_classes: list[str] = Field(default_factory=list)
    """Classes the robot's detector reports, e.g. ``person``."""

    def names(self, vocab_class: VocabularyClass) -> list[str]:
        """The names of one vocabulary class, as named in contract parameter specs."""
        field = {
            "room": self.rooms,
            "location": self.locations,
            "spawn": self.spawns,
            "object": self.objects,
            "category": self.categories,
            "hallway": self.hallways,
            "waypoint": self.waypoints,
            "detection_class": self.detection_classes,
        }
        return field[vocab_class]


class WorldVariant(_Model):
    """A perturbation applied to a freshly reset world, to test that a tree copes.

    Evaluation suites use variants for the "world differs from the operator's belief" cases:
    an object missing, moved, a door closed, or a skill that fails a few times.
    """

    remove: list[str] = Field(default_factory=list)
    """Object categories (or instance names) whose objects are deleted."""
    move: dict[str, str] = Field(default_factory=dict)
    """Category (or instance name) -> location or spawn name; every matching object moves there."""
    close: list[str] = Field(default_factory=list)
    """Locations (or hallways) to close."""
    fail: dict[str, int] = Field(default_factory=dict)
    """Skill name -> how many of its next invocations fail with EXECUTION_FAILURE."""
    scenario: str | None = None
    """A scripted scenario of the backend's world (who appears where and when, which goals are
    blocked), by name; backends without scenarios refuse one."""
    fail_goals: dict[str, int] = Field(default_factory=dict)
    """Navigation goal -> how many of the next attempts to reach it fail (a mobile base's blocked
    corridor); backends without named goals refuse this."""

    def is_empty(self) -> bool:
        """True if applying this variant changes nothing."""
        return not (self.remove or self.move or self.close or self.fail or self.scenario or self.fail_goals)


class Pose2D(_Model):
    """A planar pose in the world frame: metres and radians."""

    x: float
    y: float
    yaw: float = 0.0


class ObjectState(_Model):
    """Where one object instance is."""

    category: str
    location: str | None = None
    """Spawn name the object rests on, or None while it is held."""
    room: str | None = None
    """Room the object is in (the robot's room while held)."""


class ScenarioInfo(_Model):
    """One scripted episode a backend offers (``reset_world`` variant ``{"scenario": name}``)."""

    name: str
    description: str = ""
    horizon_s: float | None = None
    """Simulated seconds until the episode is over."""
    people: int = 0
    """How many people appear in it."""
    things: int = 0
    """How many other detectable things (chairs, backpacks) it places."""


class Sighting(_Model):
    """One tracked thing of a scenario (a person, a chair): how long it was there and faced."""

    detection_class: str
    present_s: float = 0.0
    """Simulated seconds it was in the world."""
    seen_s: float = 0.0
    """Seconds it was in the world after the robot first detected it."""
    faced_s: float = 0.0
    """Of those, seconds the robot faced it (bearing within the facing tolerance, in range)."""
    first_seen_s: float | None = None
    """Simulated time of the robot's first detection of it."""
    left: bool = False
    """Whether it has left the world."""


class BaseEvent(_Model):
    """One thing that happened to a mobile base, at simulated time ``t``."""

    t: float
    event: str
    """nav_start, arrived, nav_failed, nav_halted, skill_start, seen, lost, appeared, left."""
    what: str = ""


class MobileBaseState(_Model):
    """What a navigation-and-perception robot (the Panther) did: enough to score reactive tasks.

    Times are simulated seconds from the last reset; distances metres. Lists are in the order
    things happened.
    """

    sim_time: float = 0.0
    scenario: str | None = None
    """The episode's scenario (``default`` without one)."""
    horizon_s: float | None = None
    """Simulated seconds after which the episode is over (the runtime then ends a run with TIMEOUT)."""
    home: str | None = None
    """The waypoint the robot calls home (where it starts)."""
    current_waypoint: str | None = None
    """The waypoint the robot stands at (within the goal tolerance), or None."""
    last_waypoint: str | None = None
    """The last waypoint a Navigate reached."""
    nearest_waypoint: str | None = None
    """The waypoint closest to the robot, wherever it stands."""
    nearest_waypoint_m: float | None = None
    """How far that waypoint is, metres."""
    visited: list[str] = Field(default_factory=list)
    """Every Navigate goal reached, in order (a goal reached twice appears twice)."""
    nav_attempts: dict[str, int] = Field(default_factory=dict)
    """Goal -> Navigate invocations towards it."""
    nav_failures: dict[str, int] = Field(default_factory=dict)
    """Goal -> Navigate invocations that failed (not counting ones halted by the tree)."""
    skill_counts: dict[str, int] = Field(default_factory=dict)
    """Skill -> invocations started."""
    distance_m: float = 0.0
    """Distance driven (forward or backward)."""
    rotation_rad: float = 0.0
    """Total absolute rotation."""
    last_motion_s: float | None = None
    """When the robot last moved or turned."""
    first_seen: dict[str, float] = Field(default_factory=dict)
    """Detection class -> simulated time of its first detection."""
    distance_at_first_seen: dict[str, float] = Field(default_factory=dict)
    """Detection class -> distance driven before its first detection."""
    motion_while_seen_m: dict[str, float] = Field(default_factory=dict)
    """Detection class -> distance driven while that class was detected."""
    sightings: dict[str, Sighting] = Field(default_factory=dict)
    """Scenario actor id -> how long it was present, seen and faced."""
    events: list[BaseEvent] = Field(default_factory=list)
    """What happened, in order (bounded)."""


class WorldState(_Model):
    """An exact, cheap snapshot of everything a task can change.

    Evaluators compare snapshots before and after a run (``a == b`` works), so every field is a
    plain value: names, sorted lists, and a pose rounded to millimetres / milliradians.
    """

    robot_room: str | None = None
    """Room the robot is in; None in a hallway."""
    robot_location: str | None = None
    """Spawn (or location) the robot stands at; None when it is just somewhere in a room."""
    robot_pose: Pose2D
    held_object: str | None = None
    """Instance name of the object in the gripper."""
    held_category: str | None = None
    objects: dict[str, ObjectState] = Field(default_factory=dict)
    """Instance name -> placement, for every object in the world."""
    open_locations: list[str] = Field(default_factory=list)
    closed_locations: list[str] = Field(default_factory=list)
    closed_hallways: list[str] = Field(default_factory=list)
    """Hallways can be closed too (it changes which routes exist)."""
    mobile_base: MobileBaseState | None = None
    """A navigation-and-perception robot's record (None for a manipulator world)."""


class SkillOutcome(_Model):
    """How one skill invocation ended.

    ``outputs`` always carries the keys in :data:`OUTPUT_KEYS`, whatever the skill and result,
    so a tree can map any of them to blackboard keys without caring which skill ran.
    """

    success: bool
    status: str
    """One of :data:`SKILL_STATUSES`."""
    message: str = ""
    outputs: dict[str, Any] = Field(default_factory=dict)


OUTPUT_KEYS = (
    "detected_objects",
    "detected_categories",
    "robot_location",
    "held_object",
    "held_category",
)
"""Keys every :class:`SkillOutcome` ``outputs`` dict contains."""


class NamedPolygon(_Model):
    """A named outline for a map: a list of ``[x, y]`` vertices (exterior ring)."""

    name: str
    polygon: list[tuple[float, float]]


class LocationShape(NamedPolygon):
    """A location outline plus its centre, where a map draws its label."""

    centre: tuple[float, float]


class WorldGeometry(_Model):
    """Just enough geometry to draw a small map in the console; coordinates in metres."""

    rooms: list[NamedPolygon] = Field(default_factory=list)
    hallways: list[NamedPolygon] = Field(default_factory=list)
    locations: list[LocationShape] = Field(default_factory=list)
    bounds: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    """(xmin, ymin, xmax, ymax)."""
