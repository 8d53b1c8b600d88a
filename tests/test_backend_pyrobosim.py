"""The PyRoboSim backend against the real simulator (no mocks): skills, variants, cancel, reset."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from typing import Any

import pytest

from robot.backends.base import RobotBackend, SkillHandle
from robot.backends.pyrobosim import FastPathExecutor, PyRoboSimBackend
from robot.world import OUTPUT_KEYS, SkillOutcome, WorldState, WorldVariant


@pytest.fixture
def realtime_backend() -> Iterator[PyRoboSimBackend]:
    """A real-time backend of its own for each test (``backend``, from conftest, is the shared fast one)."""
    backend = PyRoboSimBackend(realtime=True)
    yield backend
    backend.shutdown()


def run(backend: RobotBackend, skill: str, **params: Any) -> SkillOutcome:
    return backend.run_skill(skill, params, timeout=30.0)


def skill_threads() -> list[threading.Thread]:
    return [t for t in threading.enumerate() if t.name.startswith("graft-skill-")]


def non_daemon_threads() -> list[threading.Thread]:
    return [t for t in threading.enumerate() if not t.daemon and t is not threading.main_thread()]


def wait_until_moved(backend: PyRoboSimBackend, start: WorldState, timeout: float = 5.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if backend.world_state().robot_pose != start.robot_pose:
            return
        time.sleep(0.02)
    raise AssertionError("robot never started moving")


# ---------------------------------------------------------------------- vocabulary & geometry


def test_vocabulary_lists_the_default_world_names(backend: PyRoboSimBackend) -> None:
    vocab = backend.vocabulary()
    world = backend.sim_world
    assert vocab.rooms == sorted(world.get_room_names())
    assert vocab.spawns == sorted(world.get_object_spawn_names())
    assert vocab.objects == sorted(world.get_object_names())
    assert {"kitchen", "dining", "office", "closet", "trash"} == set(vocab.rooms)
    assert {"pantry", "fridge", "table", "desk", "bin", "dumpster", "charger"} == set(
        vocab.locations
    )
    assert {"pantry_storage", "fridge_storage", "table_tabletop", "desk_desktop"} <= set(
        vocab.spawns
    )
    assert {"bread0", "snacks0", "soda0", "butter0", "waste0", "waste1"} == set(vocab.objects)
    assert vocab.categories == ["bread", "butter", "snacks", "soda", "waste"]
    assert vocab.openable == ["fridge", "pantry"]
    assert "hall_dining_kitchen" in vocab.hallways and len(vocab.hallways) == 8
    assert vocab.spawn_parents["pantry_storage"] == "pantry"
    assert vocab.location_rooms == {"table": "dining", "desk": "office", "fridge": "kitchen", "pantry": "kitchen",
                                    "bin": "office", "dumpster": "trash", "charger": "closet"}
    assert vocab.names("spawn") == vocab.spawns


def test_vocabulary_hides_variants(backend: PyRoboSimBackend) -> None:
    before = backend.vocabulary()
    backend.reset(WorldVariant(remove=["bread"]))
    assert backend.vocabulary() == before
    assert "bread0" not in backend.world_state().objects


def test_geometry_is_small_and_covers_the_world(backend: PyRoboSimBackend) -> None:
    geo = backend.geometry()
    assert {r.name for r in geo.rooms} == set(backend.vocabulary().rooms)
    assert len(geo.hallways) == 8
    pantry = next(loc for loc in geo.locations if loc.name == "pantry")
    assert pantry.centre == (-3.65, -1.5)
    assert geo.bounds == (-4.0, -3.0, 4.0, 3.0)
    assert len(geo.model_dump_json()) < 5000


# ---------------------------------------------------------------------- skills


def test_fetch_bread_from_pantry(backend: PyRoboSimBackend) -> None:
    nav = run(backend, "navigate", target_location="pantry")
    assert (nav.success, nav.status) == (True, "SUCCESS")
    assert nav.outputs["robot_location"] == "pantry_storage"
    det = run(backend, "detect", object="bread")
    assert det.success and det.outputs["detected_objects"] == ["bread0"]
    assert det.outputs["detected_categories"] == ["bread"]
    pick = run(backend, "pick", object="bread")
    assert pick.success and pick.outputs["held_object"] == "bread0"
    state = backend.world_state()
    assert state.held_category == "bread" and state.held_object == "bread0"
    assert state.objects["bread0"].location is None
    assert state.robot_room == "kitchen" and state.robot_location == "pantry_storage"


def test_every_outcome_carries_all_outputs(backend: PyRoboSimBackend) -> None:
    outcomes = [
        run(backend, "navigate", target_location="table"),
        run(backend, "detect"),
        run(backend, "pick", object="bread"),
        run(backend, "teleport"),
    ]
    for outcome in outcomes:
        assert set(OUTPUT_KEYS) <= set(outcome.outputs)
    assert outcomes[0].outputs["robot_location"] == "table_tabletop"


def test_pick_needs_no_detect_but_the_right_location(backend: PyRoboSimBackend) -> None:
    assert run(backend, "navigate", target_location="table").success
    wrong = run(backend, "pick", object="bread0")
    assert (wrong.success, wrong.status) == (False, "PRECONDITION_FAILURE")
    assert "pantry_storage" in wrong.message
    assert run(backend, "pick", object="bread").status == "PRECONDITION_FAILURE"
    assert backend.world_state().held_object is None
    assert run(backend, "navigate", target_location="pantry_storage").success
    assert run(backend, "pick", object="bread0").success


def test_pick_without_object_takes_one_at_the_spawn(backend: PyRoboSimBackend) -> None:
    assert run(backend, "pick").status == "PRECONDITION_FAILURE"  # not at a spawn
    assert run(backend, "navigate", target_location="fridge").success
    pick = run(backend, "pick")
    assert pick.success and pick.outputs["held_object"] in {"soda0", "butter0"}


def test_detect_absent_object_fails(backend: PyRoboSimBackend) -> None:
    assert run(backend, "navigate", target_location="pantry").success
    absent = run(backend, "detect", object="soda")
    assert (absent.success, absent.status) == (False, "EXECUTION_FAILURE")
    assert absent.outputs["detected_objects"] == []
    everything = run(backend, "detect")
    assert everything.success
    assert everything.outputs["detected_objects"] == ["bread0", "snacks0"]


def test_open_and_close_the_fridge(backend: PyRoboSimBackend) -> None:
    away = run(backend, "close", target_location="fridge")
    assert away.status == "PRECONDITION_FAILURE" and "navigate to fridge first" in away.message
    assert run(backend, "navigate", target_location="fridge").success
    assert run(backend, "close", target_location="fridge").success
    assert backend.world_state().closed_locations == ["fridge"]
    closed = run(backend, "detect", object="soda")
    assert closed.status == "PRECONDITION_FAILURE"
    assert run(backend, "open", target_location="fridge_storage").success
    again = run(backend, "open")
    assert again.success and "already open" in again.message
    assert backend.world_state().closed_locations == []
    assert run(backend, "pick", object="soda").success
    holding = run(backend, "close")
    assert holding.status == "PRECONDITION_FAILURE" and "holding" in holding.message


def test_place_at_table_tabletop(backend: PyRoboSimBackend) -> None:
    assert run(backend, "navigate", target_location="pantry").success
    assert run(backend, "pick", object="bread").success
    early = run(backend, "place", target_location="table_tabletop")
    assert early.status == "PRECONDITION_FAILURE"
    assert "navigate to table_tabletop first" in early.message
    assert backend.world_state().held_object == "bread0"
    assert run(backend, "navigate", target_location="table_tabletop").success
    placed = run(backend, "place", target_location="table_tabletop")
    assert placed.success and placed.outputs["held_object"] is None
    state = backend.world_state()
    assert state.objects["bread0"].location == "table_tabletop"
    assert state.objects["bread0"].room == "dining"
    assert run(backend, "place").status == "PRECONDITION_FAILURE"  # nothing held


def test_navigate_to_pose_and_along_path(backend: PyRoboSimBackend) -> None:
    nav = run(backend, "navigate", pose={"x": -1.0, "y": 0.0, "yaw": 0.5})
    assert nav.success
    pose = backend.world_state().robot_pose
    assert (pose.x, pose.y, pose.yaw) == (-1.0, 0.0, 0.5)
    path = run(backend, "navigate", path=[{"x": -1.2, "y": 0.2}, {"x": -1.3, "y": 0.3}])
    assert path.success
    assert (backend.world_state().robot_pose.x, backend.world_state().robot_pose.y) == (-1.3, 0.3)
    blocked = run(backend, "navigate", path=[{"x": -1.3, "y": 0.3}, {"x": -3.0, "y": 0.3}])
    assert blocked.status == "PRECONDITION_FAILURE" and "collision" in blocked.message
    occupied = run(backend, "navigate", pose={"x": 0.0, "y": 0.15})  # inside the table
    assert occupied.status == "PLANNING_FAILURE"


def test_navigate_bad_requests(backend: PyRoboSimBackend) -> None:
    unknown = run(backend, "navigate", target_location="garage")
    assert unknown.status == "PRECONDITION_FAILURE" and "garage" in unknown.message
    both = run(backend, "navigate", target_location="pantry", pose={"x": 0, "y": 0})
    assert both.status == "INVALID_ACTION"
    typo = run(backend, "navigate", target="pantry")
    assert typo.status == "INVALID_ACTION" and "target_location" in typo.message


def test_unknown_skill(backend: PyRoboSimBackend) -> None:
    handle = backend.start_skill("fly", {})
    assert handle.done()
    outcome = handle.result()
    assert outcome is not None
    assert (outcome.success, outcome.status) == (False, "INVALID_ACTION")
    assert "navigate" in outcome.message


def test_planner_exception_becomes_planning_failure(
    backend: PyRoboSimBackend, monkeypatch: pytest.MonkeyPatch
) -> None:
    planner = backend.sim_robot.path_planner
    assert planner is not None

    def no_path(start: Any, goal: Any) -> Any:
        raise ValueError("No path found")

    monkeypatch.setattr(planner, "plan", no_path)
    outcome = run(backend, "navigate", target_location="desk")
    assert outcome.status == "PLANNING_FAILURE" and "No path found" in outcome.message


def test_simulator_exception_becomes_error(
    backend: PyRoboSimBackend, monkeypatch: pytest.MonkeyPatch
) -> None:
    def broken(target_object: Any = None) -> Any:
        raise RuntimeError("sensor on fire")

    monkeypatch.setattr(backend.sim_robot, "detect_objects", broken)
    outcome = run(backend, "detect")
    assert (outcome.success, outcome.status, outcome.message) == (False, "ERROR", "sensor on fire")
    assert set(OUTPUT_KEYS) <= set(outcome.outputs)


def test_fast_mode_uses_our_executor_and_is_fast(backend: PyRoboSimBackend) -> None:
    assert isinstance(backend.sim_robot.path_executor, FastPathExecutor)
    start = time.perf_counter()
    assert run(backend, "navigate", target_location="desk").success
    assert time.perf_counter() - start < 1.0  # the stock executor alone sleeps 0.1 s + real time


# ---------------------------------------------------------------------- variants


def test_variant_remove_bread(backend: PyRoboSimBackend) -> None:
    backend.reset(WorldVariant(remove=["bread"]))
    assert run(backend, "navigate", target_location="pantry").success
    assert run(backend, "detect", object="bread").status == "EXECUTION_FAILURE"
    assert run(backend, "detect", object="snacks").success


def test_variant_move_bread_to_table(backend: PyRoboSimBackend) -> None:
    backend.reset(WorldVariant(move={"bread": "table"}))
    assert backend.world_state().objects["bread0"].location == "table_tabletop"
    assert run(backend, "navigate", target_location="pantry").success
    assert run(backend, "detect", object="bread").status == "EXECUTION_FAILURE"
    assert run(backend, "navigate", target_location="table").success
    assert run(backend, "detect", object="bread").success
    assert run(backend, "pick", object="bread").success


def test_variant_close_pantry(backend: PyRoboSimBackend) -> None:
    backend.reset(WorldVariant(close=["pantry"]))
    assert backend.world_state().closed_locations == ["pantry"]
    assert run(backend, "navigate", target_location="pantry").success
    assert not run(backend, "detect", object="bread").success
    assert not run(backend, "pick", object="bread").success
    assert run(backend, "open", target_location="pantry").success
    assert run(backend, "detect", object="bread").success


def test_variant_fail_navigate_twice(backend: PyRoboSimBackend) -> None:
    backend.reset(WorldVariant(fail={"navigate": 2}))
    start = backend.world_state()
    first = run(backend, "navigate", target_location="pantry")
    second = run(backend, "navigate", target_location="pantry")
    assert [first.status, second.status] == ["EXECUTION_FAILURE"] * 2
    assert first.message == "Simulated navigate failure."
    assert backend.world_state() == start  # a failed navigate does not move the robot
    assert run(backend, "navigate", target_location="pantry").success
    assert backend.world_state().robot_location == "pantry_storage"


def test_invalid_variant_is_refused_without_changing_the_world(
    backend: PyRoboSimBackend,
) -> None:
    assert run(backend, "navigate", target_location="pantry").success
    before = backend.world_state()
    with pytest.raises(ValueError, match="apple"):
        backend.reset(WorldVariant(remove=["apple"]))
    with pytest.raises(ValueError, match="fly"):
        backend.reset(WorldVariant(fail={"fly": 1}))
    assert backend.world_state() == before


# ---------------------------------------------------------------------- reset


def test_reset_restores_state_and_is_reproducible(backend: PyRoboSimBackend) -> None:
    initial = backend.world_state()
    assert initial.robot_room == "dining" and initial.held_object is None
    assert run(backend, "navigate", target_location="pantry").success
    assert run(backend, "pick", object="bread").success
    after_run = backend.world_state()
    assert after_run != initial
    backend.reset()
    assert backend.world_state() == initial
    assert run(backend, "navigate", target_location="pantry").success
    assert run(backend, "pick", object="bread").success
    assert backend.world_state() == after_run


def test_reset_is_fast(backend: PyRoboSimBackend) -> None:
    times = []
    for _ in range(5):
        start = time.perf_counter()
        backend.reset()
        times.append(time.perf_counter() - start)
    assert sorted(times)[2] < 0.25


# ---------------------------------------------------------------------- realtime & cancel


def test_start_skill_does_not_block_and_cancel_stops_the_robot(
    realtime_backend: PyRoboSimBackend,
) -> None:
    start_state = realtime_backend.world_state()
    t0 = time.perf_counter()
    handle: SkillHandle = realtime_backend.start_skill("navigate", {"target_location": "pantry"})
    assert time.perf_counter() - t0 < 0.05
    assert not handle.done() and handle.result() is None
    wait_until_moved(realtime_backend, start_state)
    busy = realtime_backend.run_skill("detect", {})
    assert busy.status == "PRECONDITION_FAILURE" and "busy" in busy.message
    handle.cancel()
    assert handle.done()
    outcome = handle.result()
    assert outcome is not None and (outcome.success, outcome.status) == (False, "CANCELED")
    assert skill_threads() == []
    stopped = realtime_backend.world_state()
    assert stopped.robot_pose != start_state.robot_pose
    assert stopped.robot_location != "pantry_storage"
    time.sleep(0.3)
    assert realtime_backend.world_state().robot_pose == stopped.robot_pose
    assert not realtime_backend.sim_robot.is_moving()
    handle.cancel()  # a second cancel is a no-op
    assert handle.result() == outcome


def test_cancel_during_planning_never_moves_the_robot(
    realtime_backend: PyRoboSimBackend,
) -> None:
    start_state = realtime_backend.world_state()
    handle = realtime_backend.start_skill("navigate", {"target_location": "desk"})
    handle.cancel()
    outcome = handle.wait(1.0)
    assert outcome is not None and outcome.status == "CANCELED"
    time.sleep(0.3)
    assert realtime_backend.world_state().robot_pose == start_state.robot_pose


def test_wait_times_out_on_a_running_skill(realtime_backend: PyRoboSimBackend) -> None:
    handle = realtime_backend.start_skill("navigate", {"target_location": "pantry"})
    assert handle.wait(0.05) is None
    realtime_backend.reset()  # reset cancels the running skill first
    assert handle.done() and handle.result() is not None
    assert handle.result().status == "CANCELED"  # type: ignore[union-attr]
    assert realtime_backend.world_state().robot_room == "dining"


# ---------------------------------------------------------------------- threads


def test_no_threads_left_after_shutdown() -> None:
    backend = PyRoboSimBackend(realtime=True)
    assert non_daemon_threads() == []  # the world YAML asks for lidar threads; we refuse
    handle = backend.start_skill("navigate", {"target_location": "pantry"})
    assert not handle.done()
    backend.shutdown()
    assert handle.done() and handle.result().status == "CANCELED"  # type: ignore[union-attr]
    assert non_daemon_threads() == []
    assert skill_threads() == []


def test_thread_handle_reports_canceled_even_if_the_action_ignored_cancel() -> None:
    from robot.backends.base import ThreadSkillHandle

    def stubborn(cancel: threading.Event) -> SkillOutcome:
        time.sleep(0.05)
        return SkillOutcome(success=True, status="SUCCESS", outputs={"held_object": "bread0"})

    handle = ThreadSkillHandle("pick", stubborn)
    handle.cancel()
    outcome = handle.result()
    assert outcome is not None and (outcome.success, outcome.status) == (False, "CANCELED")
    assert "SUCCESS" in outcome.message and outcome.outputs == {"held_object": "bread0"}
