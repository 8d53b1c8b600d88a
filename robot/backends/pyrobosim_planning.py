"""PyRoboSim's navigation hot path, made cheaper without changing a single path or placement.

Profiled on a typical Core task, planning was ~75 % of execution and following ~20 %. Four costs
had nothing to do with the answer:

- :class:`CachingRRTPlanner`: PyRoboSim's bidirectional RRT deep-copies the target node on every
  connection attempt (``try_connect_until``), and the copy drags along the node's whole parent
  chain and neighbour set, i.e. a large part of the other tree, only for the parent to be
  overwritten. Here the copy is a new node with a copy of the pose and the cost — what the deep
  copy was used for.
- Every connection test (``is_connectable``) builds a ``Pose`` — a quaternion from Euler angles —
  for each 2.5 cm step of the segment, to ask shapely about one point at a time: ~75 % of
  planning. :func:`connectable` asks about all the points in one vectorised call; the points and
  the predicate are the same, so is the answer.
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
import time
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
            return self._search(start, goal)
        known = self._plans.get(key)
        if known is not None:
            self._plans.move_to_end(key)
            self.hits += 1
            self.reset()
            np.random.set_state(known.rng_after)
            self.latest_path = Path(poses=[copy_pose(p) for p in known.poses])
            return self.latest_path
        self.misses += 1
        path = self._search(start, goal)
        if path.num_poses > 0:
            self._plans[key] = _Plan(poses=tuple(copy_pose(p) for p in path.poses),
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

    def _connects(self, a: Pose, b: Pose) -> bool:
        assert (self.world is not None) and (self.robot is not None)
        return connectable(a, b, self.world, self.robot, self.collision_check_step_dist, self.max_connection_dist)

    def _search(self, start: Pose, goal: Pose) -> Path:
        """``RRTPlanner.plan`` step for step (same samples, same trees, same path), with
        :func:`connectable` for its connection tests."""
        self.reset()
        t_start = time.time()
        if (self.world is None) or (self.robot is None):
            raise RuntimeError("Cannot plan without a robot or world!")
        n_start, n_goal = Node(start, parent=None), Node(goal, parent=None)
        n_goal_start_tree: Node | None = None
        n_goal_goal_tree: Node | None = None
        self.graph_start.nodes = {n_start}
        if self.bidirectional:
            self.graph_goal.nodes = {n_goal}
        if self._connects(n_start.pose, n_goal.pose):
            self.latest_path = Path(poses=[n_start.pose, n_goal.pose])
            self.latest_path.fill_yaws()
            self.latest_path.planning_time = time.time() - t_start
            return self.latest_path
        goal_found = False
        while not goal_found:
            q_sample = self.sample_configuration()
            if q_sample is None:
                self.world.logger.error("Could not sample more configurations.")
                self.latest_path = Path()
                self.latest_path.planning_time = time.time() - t_start
                return self.latest_path
            self.nodes_sampled += 1
            n_new, connected_node = self._grow(self.graph_start, q_sample)
            connected_node_goal = False
            if self.bidirectional:
                n_new_goal, connected_node_goal = self._grow(self.graph_goal, q_sample)
            if self.rrt_star:
                if connected_node:
                    self.rewire_node(self.graph_start, n_new)
                if connected_node_goal:
                    self.rewire_node(self.graph_goal, n_new_goal)
            if self.bidirectional:
                if connected_node:
                    n_goal_goal_tree = self.graph_goal.nearest(n_new.pose)
                    assert n_goal_goal_tree is not None
                    goal_found, n_goal_start_tree = self.try_connect_until(
                        self.graph_start, n_new, n_goal_goal_tree)
                if connected_node_goal and not goal_found:
                    n_goal_start_tree = self.graph_start.nearest(n_new_goal.pose)
                    assert n_goal_start_tree is not None
                    goal_found, n_goal_goal_tree = self.try_connect_until(
                        self.graph_goal, n_new_goal, n_goal_start_tree)
            elif connected_node:
                goal_found, _ = self.try_connect_until(self.graph_start, n_new, n_goal)
            planning_time = time.time() - t_start
            if planning_time > self.max_time or self.nodes_sampled > self.max_nodes_sampled:
                self.world.logger.warning("Could not find a path from start to goal.")
                self.latest_path = Path(planning_time=planning_time)
                return self.latest_path
        return self._backed_out(n_goal_start_tree if self.bidirectional else n_goal, n_goal_goal_tree, t_start)

    def _grow(self, graph: Any, q_sample: Pose) -> tuple[Node, bool]:
        """One RRT step on ``graph``: extend its nearest node towards the sample, and add the new node
        and its edge when the segment is free."""
        n_near = graph.nearest(q_sample)
        assert n_near is not None
        n_new = self.extend(n_near, q_sample)
        connected = self._connects(n_near.pose, n_new.pose)
        if connected:
            graph.add_node(n_new)
            graph.add_edge(n_near, n_new)
        return n_new, connected

    def _backed_out(self, n: Node | None, n_other: Node | None, t_start: float) -> Path:
        """The path from the start tree's root to ``n``, then (bidirectional) up the goal tree
        from ``n_other``; compressed if the planner is set to."""
        assert n is not None
        path_poses = [n.pose]
        while n is not None:
            if n.parent is not None:
                path_poses.append(n.parent.pose)
            n = n.parent
        path_poses.reverse()
        if self.bidirectional:
            n = n_other
            while n is not None:
                if n.parent is not None:
                    path_poses.append(n.parent.pose)
                n = n.parent
        if self.compress_path:
            from pyrobosim.utils.world_motion_planning import reduce_waypoints_polygon

            assert self.world is not None
            path_poses = reduce_waypoints_polygon(self.world, path_poses, self.robot, self.collision_check_step_dist)
        self.latest_path = Path(poses=path_poses, planning_time=time.time() - t_start)
        self.latest_path.fill_yaws()
        return self.latest_path

    def try_connect_until(self, graph: Any, n_curr: Node, n_tgt: Node) -> tuple[bool, Node]:
        """PyRoboSim's ``try_connect_until``, whose bidirectional copy of ``n_tgt`` is a fresh
        node (pose copied, same cost) instead of a deep copy of it and everything it links to:
        its parent is overwritten on success and the copy dropped on failure, so the copied chain
        was never read."""
        assert (self.world is not None) and (self.robot is not None)
        if self.bidirectional:
            n_tgt = Node(copy_pose(n_tgt.pose), parent=None, cost=n_tgt.cost)
        while True:
            dist = n_curr.pose.get_linear_distance(n_tgt.pose)
            if dist < self.max_connection_dist and self._connects(n_curr.pose, n_tgt.pose):
                n_tgt.parent = n_curr
                graph.nodes.add(n_tgt)
                if self.rrt_star:
                    self.rewire_node(graph, n_tgt)
                return True, n_tgt
            if not self.rrt_connect:
                return False, n_curr
            n_new = self.extend(n_curr, n_tgt.pose)
            if not self._connects(n_curr.pose, n_new.pose):
                return False, n_curr
            graph.add_node(n_new)
            n_curr = n_new


def connectable(start: Pose, goal: Pose, world: World, robot: Any, step_dist: float,
                max_dist: float | None = None) -> bool:
    """``pyrobosim.utils.world_collision.is_connectable``: the same points along the segment
    (``np.arange(0, dist, step_dist)`` past the start; PyRoboSim's own append of the end point
    is discarded, so it is not checked here either), tested against the same free-space polygon
    in one vectorised shapely call instead of one ``Pose`` and one call per point."""
    if start == goal:
        return True
    dist = start.get_linear_distance(goal, ignore_z=True)
    angle = start.get_angular_distance(goal)
    if max_dist and (dist > max_dist):
        return False
    dist_array = np.arange(0, dist, step_dist)
    if dist_array.size == 0:
        return True
    x_pts = start.x + dist_array * np.cos(angle)
    y_pts = start.y + dist_array * np.sin(angle)
    if robot is None or robot.total_internal_polygon.is_empty:
        polygon = world.total_internal_polygon
    else:
        polygon = robot.total_internal_polygon
    return bool(np.all(shapely.intersects_xy(polygon, x_pts[1:], y_pts[1:])))


def copy_pose(pose: Pose) -> Pose:
    """An independent copy of a pose (``copy.deepcopy`` is ~20 times slower): PyRoboSim mutates
    poses in place (``z`` on set_pose, yaws on fill_yaws), so shared ones would leak."""
    new = copy.copy(pose)
    for name, value in vars(pose).items():
        if isinstance(value, (np.ndarray, list)):
            setattr(new, name, value.copy())
    return new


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
