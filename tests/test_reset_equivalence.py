"""A reset restores the loaded world instead of rebuilding it: it must be indistinguishable from a
fresh load, for every kind of variant, and so must be what the skills do afterwards.

"Fresh load" is ``reset(variant, rebuild=True)`` on a new backend: the world rebuilt from its YAML
with the seeded RNGs, as every reset did before. The restored backend is reused across all the
variants below and dirtied by an episode before each reset, so one variant's leftovers (a removed
object, a closed hallway, a held object) would show in the next comparison.
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
from pyrobosim.core.locations import ObjectSpawn
from pyrobosim.core.world import World
from pyrobosim.navigation.rrt import RRTPlanner
from pyrobosim.utils.pose import Pose
from pyrobosim.utils.world_collision import is_connectable

from robot.backends import pyrobosim_planning
from robot.backends.pyrobosim import PyRoboSimBackend
from robot.backends.pyrobosim_planning import CachingRRTPlanner, IndexedWorld
from robot.world import WorldVariant

VARIANTS: list[dict[str, Any]] = [
    {},
    {"remove": ["bread"]},
    {"remove": ["waste"]},  # two objects, on two spawns
    {"move": {"soda": "table_tabletop"}},
    {"move": {"bread": "fridge"}},  # a location: the spawn is drawn from the RNG
    {"move": {"butter": "desk", "snacks": "table_tabletop"}},
    {"close": ["fridge"]},
    {"close": ["fridge", "pantry"]},
    {"move": {"soda": "table_tabletop"}, "close": ["fridge"]},
    {"fail": {"pick": 2}},
    {"fail": {"navigate": 1}},
    {"close": ["hall_dining_kitchen"]},  # a hallway: the collision geometry changes
    {"remove": ["snacks"], "move": {"bread": "table"}, "close": ["pantry", "hall_dining_trash"]},
    {},
]

EPISODE: list[tuple[str, dict[str, Any]]] = [
    ("navigate", {"target_location": "pantry"}),
    ("detect", {}),
    ("pick", {}),
    ("navigate", {"target_location": "table"}),
    ("place", {}),
    ("navigate", {"target_location": "fridge"}),
    ("open", {}),
    ("detect", {"object": "soda"}),
    ("pick", {"object": "soda"}),
    ("close", {}),
    ("navigate", {"target_location": "desk"}),
    ("navigate", {"target_location": "kitchen"}),
]
"""Drives, picks, places, opens and closes: what a task does to a world, and what it reads."""


def _pose(pose: Pose) -> tuple[float, ...]:
    return (pose.x, pose.y, pose.z, *map(float, pose.q))


def _name(entity: Any) -> str | None:
    return None if entity is None else str(entity.name)


def _grasp(grasp: Any) -> Any:
    if grasp is None:
        return None
    world = grasp.origin_wrt_world
    return (_pose(grasp.origin_wrt_object), None if world is None else _pose(world), grasp.face, grasp.direction)


def deep_state(backend: PyRoboSimBackend) -> dict[str, Any]:
    """Much more than ``world_state()``: exact poses and polygons, containment order, flags,
    counters, the robot's inner state and both global RNG states."""
    world, robot = backend.sim_world, backend.sim_robot
    openables = [*world.locations, *world.object_spawns, *world.hallways]
    numpy_rng = np.random.get_state()
    return {
        "objects": [(o.name, o.category, o.parent.name if o.parent else None, _pose(o.pose), o.polygon.wkb,
                     o.collision_polygon.wkb, o.is_open, o.is_locked, tuple(o.centroid), o.height)
                    for o in world.objects],
        "spawns": {s.name: [c.name for c in s.children] for s in world.object_spawns},
        "flags": {e.name: (e.is_open, e.is_locked) for e in openables},
        "names": sorted(world.name_to_entity),
        "counters": (world.num_objects, dict(world.object_instance_counts)),
        "polygons": [p.wkb for p in (world.total_internal_polygon, world.total_sensing_polygon,
                                     world.total_external_polygon)],
        "robot": (_pose(robot.get_pose()), robot.polygon.wkb, robot.location.name if robot.location else None,
                  robot.battery_level, _name(robot.manipulated_object), [c.name for c in robot.children],
                  [o.name for o in robot.last_detected_objects], sorted(o.name for o in robot.known_objects),
                  robot.is_busy(), robot.current_action, robot.last_nav_result.status, _grasp(robot.last_grasp_selection),
                  robot.total_internal_polygon.wkb, robot.dynamics.velocity.tolist()),
        "fail_counts": dict(backend._fail_counts),
        "rng": (numpy_rng[1].tobytes(), numpy_rng[2:], random.getstate()),
    }


def fresh(variant: WorldVariant | None) -> PyRoboSimBackend:
    backend = PyRoboSimBackend()
    backend.reset(variant, rebuild=True)
    return backend


@pytest.fixture(scope="module")
def restored() -> Iterator[PyRoboSimBackend]:
    backend = PyRoboSimBackend()
    yield backend
    backend.shutdown()


def run_episode(backend: PyRoboSimBackend) -> list[tuple[str, str, dict[str, Any]]]:
    return [(skill, (o := backend.run_skill(skill, params, timeout=30)).status, o.outputs)
            for skill, params in EPISODE]


def trace(backend: PyRoboSimBackend) -> list[Any]:
    """The full state after the reset, then every skill's outcome and the full state after it.
    The RNGs are global to the process, so one backend's trace is taken before the other's
    starts (each from its own reset)."""
    out: list[Any] = [backend.world_state(), deep_state(backend)]
    for skill, params in EPISODE:
        outcome = backend.run_skill(skill, params, timeout=30)
        out += [(skill, outcome.status, outcome.message, outcome.outputs), deep_state(backend)]
    return out


@pytest.mark.parametrize("spec", VARIANTS, ids=lambda spec: ",".join(spec) or "none")
def test_reset_is_a_fresh_load_for_every_variant(restored: PyRoboSimBackend, spec: dict[str, Any]) -> None:
    variant = WorldVariant(**spec) if spec else None
    run_episode(restored)  # dirty it, whatever the previous test left
    restored.reset(variant)
    got = trace(restored)
    reference = fresh(variant)
    try:
        want = trace(reference)
    finally:
        reference.shutdown()
    assert got[0] == want[0]  # world_state()
    for step, (a, b) in enumerate(zip(got, want)):
        assert a == b, f"differs after step {(step - 1) // 2} of the episode"
    assert len(got) == len(want)


def test_rebuild_and_restore_agree(restored: PyRoboSimBackend) -> None:
    run_episode(restored)
    restored.reset(WorldVariant(move={"bread": "fridge"}))
    by_restore = deep_state(restored)
    restored.reset(WorldVariant(move={"bread": "fridge"}), rebuild=True)
    assert deep_state(restored) == by_restore
    assert isinstance(restored.sim_robot.path_planner, CachingRRTPlanner)


def test_realtime_resets_rebuild() -> None:
    backend = PyRoboSimBackend(realtime=True)
    try:
        world = backend.sim_world
        backend.reset()
        assert backend.sim_world is not world
    finally:
        backend.shutdown()


# ---------------------------------------------------------------------- the planner's hot path


def _plans(planner_type: type[RRTPlanner], goals: list[str], settings: dict[str, Any]) -> list[Any]:
    """Plan to each goal in turn from the robot's start, on a world loaded with seed 0 (the
    backends run one after the other: the RNG they draw from is global)."""
    backend = PyRoboSimBackend()
    try:
        robot = backend.sim_robot
        stock = robot.path_planner
        assert stock is not None
        planner = planner_type(**{**{k: v for k, v in stock.to_dict().items() if k != "type"}, **settings})
        robot.set_path_planner(planner)
        out = []
        for goal in goals:
            path = robot.plan_path(goal=goal)
            assert path is not None
            out.append(([_pose(p) for p in path.poses], np.random.get_state()[1].tobytes()))
        return out
    finally:
        backend.shutdown()


@pytest.mark.parametrize("settings", [{}, {"bidirectional": False}, {"rrt_connect": True},
                                      {"rrt_star": True, "max_nodes_sampled": 300}, {"compress_path": True}],
                         ids=lambda s: ",".join(s) or "world's")
def test_our_rrt_finds_the_same_paths(monkeypatch: pytest.MonkeyPatch, settings: dict[str, Any]) -> None:
    monkeypatch.setattr(pyrobosim_planning, "PATH_CACHE_SIZE", 0)
    goals = ["pantry", "desk", "charger", "dumpster", "fridge", "table", "bin"]
    assert _plans(CachingRRTPlanner, goals, settings) == _plans(RRTPlanner, goals, settings)


def test_vectorised_connection_test_agrees(restored: PyRoboSimBackend) -> None:
    rng = np.random.default_rng(3)
    for variant in (None, WorldVariant(close=["hall_dining_kitchen", "hall_kitchen_office"])):
        restored.reset(variant)
        world, robot = restored.sim_world, restored.sim_robot
        for _ in range(1500):
            a = Pose(x=float(rng.uniform(*world.x_bounds)), y=float(rng.uniform(*world.y_bounds)))
            b = Pose(x=a.x + float(rng.normal(0, 0.8)), y=a.y + float(rng.normal(0, 0.8)))
            for bot, limit in ((robot, 1.0), (None, None)):
                assert pyrobosim_planning.connectable(a, b, world, bot, 0.025, limit) == \
                    is_connectable(a, b, world, bot, 0.025, limit)


def test_remembered_plans_are_the_plans_and_leave_the_rng_where_planning_did(
        restored: PyRoboSimBackend) -> None:
    restored.reset()
    planner = restored.sim_robot.path_planner
    assert isinstance(planner, CachingRRTPlanner)
    first = [restored.run_skill("navigate", {"target_location": t}).status for t in ("desk", "pantry")]
    state = deep_state(restored)
    hits = planner.hits
    restored.reset()
    again = [restored.run_skill("navigate", {"target_location": t}).status for t in ("desk", "pantry")]
    assert again == first == ["SUCCESS", "SUCCESS"]
    assert planner.hits == hits + 2
    assert deep_state(restored) == state


def test_a_remembered_plan_is_a_copy(restored: PyRoboSimBackend) -> None:
    restored.reset()
    robot = restored.sim_robot
    first = robot.plan_path(goal="desk")
    assert first is not None
    first.poses[1].x += 100.0  # a caller (or PyRoboSim itself) mutating the path it got
    restored.reset()
    again = robot.plan_path(goal="desk")
    assert again is not None and again.poses[1].x < 50.0


def test_place_lookups_match_pyrobosim(restored: PyRoboSimBackend) -> None:
    world = restored.sim_world
    assert isinstance(world, IndexedWorld)
    rng = np.random.default_rng(7)
    xs, ys = world.x_bounds, world.y_bounds
    poses = [Pose(x=float(rng.uniform(*xs)), y=float(rng.uniform(*ys)), yaw=float(rng.uniform(-3, 3)))
             for _ in range(400)]
    for entity in [*world.rooms, *world.locations, *world.object_spawns, *world.hallways]:
        for nav in getattr(entity, "nav_poses", []):
            poses += [nav, Pose(x=nav.x + 3e-7, y=nav.y, q=list(nav.q)), Pose(x=nav.x, y=nav.y - 2e-6, q=list(nav.q)),
                      Pose(x=nav.x, y=nav.y, yaw=nav.get_yaw() + 0.5)]
    for pose in poses:
        for room in world.rooms:
            assert world.get_location_in_room(pose, room) is World.get_location_in_room(world, pose, room)
        for hallway in world.hallways:
            assert world.get_location_in_hallway(pose, hallway) is World.get_location_in_hallway(world, pose, hallway)
    assert any(isinstance(world.get_location_from_pose(p), ObjectSpawn) for p in poses)
