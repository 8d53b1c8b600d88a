"""Resetting a PyRoboSim world without rebuilding it: a snapshot of what an episode can change.

Rebuilding a world from its YAML re-creates and re-merges every room, hallway and location
polygon (``World.update_polygons`` after each entity), which made a reset cost ~35 ms on the
default world and grow about n^1.8 with its size. An episode — skills plus a
:class:`~robot.world.WorldVariant` — never changes that static geometry; it changes only:

- objects: where each one is (pose, parent spawn, polygons, open flag), which spawns hold which,
  and which exist at all (a variant removes some);
- locations, their spawns and hallways: open and locked;
- the merged world polygons, when a hallway was closed or opened (kept by reference: they are
  immutable shapely geometries, so restoring the load-time ones is exact and free);
- every robot: pose, place, held object, detections, battery, busy flags, planner results;
- the global random generators (numpy's and Python's), which the load consumed and every later
  sample (object placement, RRT) continues from.

:func:`take` records all of it right after a fresh load and :func:`restore` puts it back, so a
world restored this way is observably identical to a fresh load (checked by
``tests/test_reset_equivalence.py``: full state and the behaviour of the skills that follow).
Anything else an episode could touch — a moved location, an added room — is outside what the
backend's skills and variants do; the backend keeps a full rebuild for those.
"""

from __future__ import annotations

import copy
import random
from dataclasses import dataclass
from typing import Any

import numpy as np
from pyrobosim.core.locations import ObjectSpawn
from pyrobosim.core.objects import Object
from pyrobosim.core.robot import Robot
from pyrobosim.core.types import Entity
from pyrobosim.core.world import World

_FLAGS = ("is_open", "is_locked")
"""Per-entity attributes that open/close/lock change (instance attributes shadowing class ones)."""


@dataclass
class _RobotRecord:
    robot: Robot
    attrs: dict[str, Any]
    """The robot's instance attributes as loaded (containers copied)."""
    dynamics: dict[str, Any]
    """Its dynamics' attributes (pose, velocity), deep-copied: PyRoboSim mutates poses in place."""


@dataclass
class WorldSnapshot:
    """Everything an episode can change in one loaded world, as it was right after loading."""

    world: World
    objects: list[Object]
    object_attrs: list[dict[str, Any]]
    spawn_children: list[tuple[ObjectSpawn, list[Entity]]]
    flags: list[tuple[Entity, dict[str, Any]]]
    name_to_entity: dict[str, Entity]
    num_objects: int
    object_instance_counts: dict[str, int]
    polygons: tuple[Any, Any, Any]
    robots: list[_RobotRecord]
    numpy_rng: Any
    python_rng: Any


def take(world: World) -> WorldSnapshot:
    """Record the episode-mutable state of a freshly loaded ``world`` (and the RNG states now)."""
    return WorldSnapshot(
        world=world,
        objects=list(world.objects),
        object_attrs=[_object_attrs(obj) for obj in world.objects],
        spawn_children=[(spawn, list(spawn.children)) for spawn in world.object_spawns],
        flags=[(entity, _flag_attrs(entity)) for entity in _openables(world)],
        name_to_entity=dict(world.name_to_entity),
        num_objects=world.num_objects,
        object_instance_counts=dict(world.object_instance_counts),
        polygons=(world.total_internal_polygon, world.total_sensing_polygon, world.total_external_polygon),
        robots=[_robot_record(robot) for robot in world.robots],
        numpy_rng=np.random.get_state(),
        python_rng=random.getstate(),
    )


def restore(snapshot: WorldSnapshot) -> None:
    """Put the world back as it was when ``snapshot`` was taken. The caller makes sure no skill is
    running (a worker thread would race the restore)."""
    world = snapshot.world
    world.objects = list(snapshot.objects)
    for obj, attrs in zip(snapshot.objects, snapshot.object_attrs):
        _set_attrs(obj, attrs, deep=("pose",))
    for spawn, children in snapshot.spawn_children:
        spawn.children = list(children)
    for entity, flags in snapshot.flags:
        _set_flags(entity, flags)
    world.name_to_entity = dict(snapshot.name_to_entity)
    world.num_objects = snapshot.num_objects
    world.object_instance_counts = dict(snapshot.object_instance_counts)
    world.total_internal_polygon, world.total_sensing_polygon, world.total_external_polygon = snapshot.polygons
    for record in snapshot.robots:
        _restore_robot(record)
    np.random.set_state(snapshot.numpy_rng)
    random.setstate(snapshot.python_rng)
    world.mark_changed()


def _openables(world: World) -> list[Entity]:
    """Locations, their spawns and hallways: the entities whose open/locked flags can change."""
    out: list[Entity] = []
    for loc in world.locations:
        out.append(loc)
        out.extend(child for child in loc.children if isinstance(child, ObjectSpawn))
    out.extend(world.hallways)
    return out


def _flag_attrs(entity: Entity) -> dict[str, Any]:
    return {name: entity.__dict__[name] for name in _FLAGS if name in entity.__dict__}


def _set_flags(entity: Entity, flags: dict[str, Any]) -> None:
    """Open/locked as recorded; a flag that was the class default then is the class default again."""
    for name in _FLAGS:
        if name in flags:
            entity.__dict__[name] = flags[name]
        else:
            entity.__dict__.pop(name, None)


def _object_attrs(obj: Object) -> dict[str, Any]:
    attrs = _copied(vars(obj))
    attrs["pose"] = copy.deepcopy(obj.pose)
    return attrs


def _robot_record(robot: Robot) -> _RobotRecord:
    attrs = _copied(vars(robot))
    return _RobotRecord(robot=robot, attrs=attrs, dynamics=copy.deepcopy(vars(robot.dynamics)))


def _restore_robot(record: _RobotRecord) -> None:
    """The robot's attributes as loaded; its dynamics object and path planner stay the same
    instances (the planner keeps what it learnt of the static world), planner results cleared."""
    robot = record.robot
    dynamics = robot.dynamics
    _set_attrs(robot, record.attrs)
    robot.dynamics = dynamics
    dynamics.__dict__.clear()
    dynamics.__dict__.update(copy.deepcopy(record.dynamics))
    if robot.path_planner is not None:
        robot.path_planner.reset()


def _set_attrs(target: Any, attrs: dict[str, Any], deep: tuple[str, ...] = ()) -> None:
    """Replace ``target``'s instance attributes by ``attrs``: attributes set since are dropped,
    containers are copied (so the snapshot itself never changes), ``deep`` ones deep-copied."""
    fresh = _copied(attrs)
    for name in deep:
        fresh[name] = copy.deepcopy(attrs[name])
    target.__dict__.clear()
    target.__dict__.update(fresh)


def _copied(attrs: dict[str, Any]) -> dict[str, Any]:
    return {name: value.copy() if isinstance(value, (list, set, dict)) else value
            for name, value in attrs.items()}

