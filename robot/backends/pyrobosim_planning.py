"""PyRoboSim's navigation hot path, made cheaper without changing a single path or placement.

Profiled on a typical Core task, planning was ~75 % of execution and following ~20 %. Three costs
had nothing to do with the answer:

- :class:`CachingRRTPlanner`: PyRoboSim's bidirectional RRT deep-copies the target node on every
  connection attempt (``try_connect_until``), and the copy drags along the node's whole parent
  chain and neighbour set, i.e. a large part of the other tree, only for the parent to be
  overwritten. Here the copy is a new node with a copy of the pose and the cost — what the deep
  copy was used for.
- The same planner remembers its successful answers. RRT is a function of (start, goal, the
  collision geometry, the planner's settings, numpy's RNG state): the key holds all of them and
  the entry holds the path and the RNG state planning left behind. A hit returns a copy of the
  path and leaves the RNG exactly where planning would have left it, so everything that follows
  samples the same numbers. Every episode starts from the same seeded state, so an episode that
  repeats another's opening drives (most evaluation tasks start "go to the pantry") plans once.
  Failures are not remembered: RRT gives up on wall-clock time, so a failure is not a function of
  the key.
- :class:`IndexedWorld`: ``Robot.set_pose`` looks up the robot's place for every waypoint, and
  ``World.get_location_in_room`` compares the pose with every nav pose of every location of the
  room through ``Pose.is_approx`` (numpy arrays and a quaternion comparison per call). A plain
  float comparison first rules out the nav poses that cannot match; ``is_approx`` still decides
  the rest, so the answer is the same entity.
"""

from __future__ import annotations

import copy
import hashlib
from collections import OrderedDict
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely
from pyrobosim.core.hallway import Hallway
from pyrobosim.core.room import Room
from pyrobosim.core.types import Entity
from pyrobosim.core.world import World
from pyrobosim.navigation.rrt import RRTPlanner
from pyrobosim.utils.graph_types import Node
from pyrobosim.utils.path import Path
from pyrobosim.utils.pose import Pose
from pyrobosim.utils.world_collision import is_connectable

PATH_CACHE_SIZE = 512
"""Successful plans remembered per planner (least recently used dropped first); an entry is a
path of a few dozen poses and an RNG state of 2.5 kB. 0 turns remembering off (benchmarks)."""
_APPROX_TOL = 1e-5
"""Looser than ``Pose.is_approx``'s 1e-6 tolerances, so the float pre-check never rules out a
pose that ``is_approx`` would accept."""


@dataclass(frozen=True)
class _Plan:
    poses: tuple[Pose, ...]
    rng_after: Any


class CachingRRTPlanner(RRTPlanner):
    """PyRoboSim's RRT with the same answers: no ancestor-chain deep copy, successful plans
    remembered per (start, goal, geometry, settings, RNG state)."""

    plugin_name = "graft_rrt"

    def __init__(self, **settings: Any) -> None:
        super().__init__(**settings)
        self._settings_key = tuple(sorted(settings.items()))
        self._plans: OrderedDict[tuple[Any, ...], _Plan] = OrderedDict()
        self._geometry_keys: dict[int, tuple[Any, bytes]] = {}
        self.hits = 0
        self.misses = 0

    @classmethod
    def like(cls, planner: RRTPlanner) -> CachingRRTPlanner:
        """A planner with the settings of ``planner`` (a stock RRT built from a world YAML)."""
        settings = planner.to_dict()
        settings.pop("type", None)
        return cls(**settings)

    def to_dict(self) -> dict[str, Any]:
        """Serialises as the stock RRT it stands in for, so a saved world stays loadable."""
        return {**super().to_dict(), "type": RRTPlanner.plugin_name}

    def plan(self, start: Pose, goal: Pose) -> Path:
        key = self._key(start, goal) if PATH_CACHE_SIZE > 0 else None
        if key is None:
            return super().plan(start, goal)
        known = self._plans.get(key)
        if known is not None:
            self._plans.move_to_end(key)
            self.hits += 1
            self.reset()
            np.random.set_state(known.rng_after)
            self.latest_path = Path(poses=[copy.deepcopy(p) for p in known.poses])
            return self.latest_path
        self.misses += 1
        path = super().plan(start, goal)
        if path.num_poses > 0:
            self._plans[key] = _Plan(poses=tuple(copy.deepcopy(p) for p in path.poses),
                                     rng_after=np.random.get_state())
            while len(self._plans) > PATH_CACHE_SIZE:
                self._plans.popitem(last=False)
        return path

    def _key(self, start: Pose, goal: Pose) -> tuple[Any, ...] | None:
        """Everything an RRT answer depends on, or None when the planner is not attached."""
        robot, world = self.robot, self.world
        if robot is None or world is None:
            return None
        geometry = robot.total_internal_polygon
        if geometry.is_empty:
            geometry = world.total_internal_polygon
        bounds = (tuple(world.x_bounds or ()), tuple(world.y_bounds or ()))
        return (_pose_key(start), _pose_key(goal), self._geometry_key(geometry), bounds, robot.radius,
                world.max_object_sample_tries, self._settings_key, _rng_key())

    def _geometry_key(self, geometry: Any) -> bytes:
        """A digest of the collision geometry, computed once per geometry object (the object is
        kept alive with it, so its id cannot be reused by another)."""
        known = self._geometry_keys.get(id(geometry))
        if known is not None and known[0] is geometry:
            return known[1]
        if len(self._geometry_keys) >= 64:
            self._geometry_keys.clear()
        digest = hashlib.blake2b(shapely.to_wkb(geometry), digest_size=16).digest()
        self._geometry_keys[id(geometry)] = (geometry, digest)
        return digest

    def try_connect_until(self, graph: Any, n_curr: Node, n_tgt: Node) -> tuple[bool, Node]:
        """PyRoboSim's ``try_connect_until``, whose bidirectional copy of ``n_tgt`` is a fresh
        node (pose copied, same cost) instead of a deep copy of it and everything it links to:
        its parent is overwritten on success and the copy dropped on failure, so the copied chain
        was never read."""
        assert (self.world is not None) and (self.robot is not None)
        if self.bidirectional:
            n_tgt = Node(copy.deepcopy(n_tgt.pose), parent=None, cost=n_tgt.cost)
        while True:
            dist = n_curr.pose.get_linear_distance(n_tgt.pose)
            if dist < self.max_connection_dist and is_connectable(
                n_curr.pose, n_tgt.pose, self.world, self.robot,
                self.collision_check_step_dist, self.max_connection_dist,
            ):
                n_tgt.parent = n_curr
                graph.nodes.add(n_tgt)
                if self.rrt_star:
                    self.rewire_node(graph, n_tgt)
                return True, n_tgt
            if not self.rrt_connect:
                return False, n_curr
            n_new = self.extend(n_curr, n_tgt.pose)
            if not is_connectable(
                n_curr.pose, n_new.pose, self.world, self.robot,
                self.collision_check_step_dist, self.max_connection_dist,
            ):
                return False, n_curr
            graph.add_node(n_new)
            n_curr = n_new


def _pose_key(pose: Pose) -> tuple[float, ...]:
    return (float(pose.x), float(pose.y), float(pose.z), *(float(v) for v in pose.q))


def _rng_key() -> bytes:
    """A digest of numpy's global RNG state (the only randomness RRT draws)."""
    name, keys, pos, has_gauss, cached = np.random.get_state()
    raw = keys.tobytes() + repr((name, pos, has_gauss, cached)).encode()
    return hashlib.blake2b(raw, digest_size=16).digest()


def install_planner(robot: Any, cache_from: CachingRRTPlanner | None = None) -> None:
    """Give ``robot`` a :class:`CachingRRTPlanner` in place of a stock RRT (other planners are
    left alone). ``cache_from``: a planner of the same world whose remembered plans carry over
    (a rebuilt world has the same static geometry)."""
    planner = robot.path_planner
    if type(planner) is not RRTPlanner:
        return
    ours = CachingRRTPlanner.like(planner)
    if cache_from is not None and cache_from._settings_key == ours._settings_key:
        ours._plans = cache_from._plans
    robot.set_path_planner(ours)


class IndexedWorld(World):
    """A PyRoboSim world whose place lookups skip the nav poses a pose cannot be at."""

    def get_location_in_room(self, pose: Pose, room: Room) -> Entity | None:
        if not room.is_collision_free(pose):
            return None
        x, y = float(pose.x), float(pose.y)
        for location in room.locations:
            for spawn in location.children:
                for nav_pose in spawn.nav_poses:
                    if _near(x, y, nav_pose) and pose.is_approx(nav_pose):
                        return spawn
            for nav_pose in location.nav_poses:
                if _near(x, y, nav_pose) and pose.is_approx(nav_pose):
                    return location
        return room

    def get_location_in_hallway(self, pose: Pose, hallway: Hallway) -> Hallway | None:
        x, y = float(pose.x), float(pose.y)
        for nav_pose in hallway.nav_poses:
            if _near(x, y, nav_pose) and pose.is_approx(nav_pose):
                return hallway
        if hallway.is_collision_free(pose):
            return hallway
        return None


def _near(x: float, y: float, nav_pose: Pose) -> bool:
    """False only when ``Pose.is_approx`` must be False (x or y differ beyond its tolerance)."""
    return (abs(x - nav_pose.x) <= _APPROX_TOL * (1.0 + abs(nav_pose.x))
            and abs(y - nav_pose.y) <= _APPROX_TOL * (1.0 + abs(nav_pose.y)))
