"""The simulated Panther: kinematics, Nav2-like skills, the detector, scenarios and variants, and
BT.CPP trees run on it through the gate and the runtime."""

from __future__ import annotations

import math
import threading
import time

import pytest

from robot.backends.panther import SCENARIO_DIR, PantherBackend, Scenario, World, scenario_names
from robot.contract import load_contract
from robot.gate import Gate
from robot.robots import open_backend
from robot.runtime import Execution
from robot.world import WorldVariant


@pytest.fixture
def base() -> PantherBackend:
    backend = PantherBackend()
    yield backend
    backend.shutdown()


@pytest.fixture(scope="module")
def gate() -> Gate:
    return Gate(load_contract("panther"), PantherBackend().vocabulary())


def xml(body: str) -> str:
    return f'<root BTCPP_format="4"><BehaviorTree ID="MainTree">{body}</BehaviorTree></root>'


def run(gate: Gate, base: PantherBackend, body: str, scenario: str | None = None, **variant):
    verdict = gate.validate(xml(body))
    assert verdict.valid, verdict.errors
    base.reset(WorldVariant(scenario=scenario, **variant))
    return Execution(verdict.tree, base, verdict.tree_id, timeout_s=30).run()


def test_open_backend_and_vocabulary(base) -> None:
    backend = open_backend("panther")
    vocabulary = backend.vocabulary()
    assert vocabulary.waypoints == sorted(["nrg_entrance", "lab_entrance", "kitchen_entrance", "vending_machine",
                                           "elevator", "staircase", "hallway_east", "hallway_west"])
    assert vocabulary.detection_classes == ["person", "chair", "backpack"]
    assert vocabulary.names("waypoint") == vocabulary.waypoints and vocabulary.rooms == []
    state = backend.world_state()
    assert state.robot_location == "nrg_entrance" and state.mobile_base.home == "nrg_entrance"
    assert (state.robot_pose.x, state.robot_pose.y, state.robot_pose.yaw) == (0.0, 0.0, 0.0)
    assert backend.lockstep and not PantherBackend(realtime=True).lockstep
    geometry = backend.geometry()
    assert {s.name for s in geometry.locations} == set(vocabulary.waypoints) and geometry.hallways


def test_navigate_drives_along_the_corridor_and_settles_to_the_waypoint_heading(base) -> None:
    outcome = base.run_skill("Navigate", {"goal": "elevator"})
    assert outcome.success and outcome.outputs["waypoint"] == "elevator"
    state = base.world_state()
    goal = base.world.waypoints["elevator"]
    assert math.hypot(state.robot_pose.x - goal.x, state.robot_pose.y - goal.y) <= base.world.goal_tolerance
    assert abs(state.robot_pose.yaw - goal.yaw) <= base.world.yaw_tolerance
    record = state.mobile_base
    assert record.visited == ["elevator"] and record.current_waypoint == "elevator" and record.last_waypoint == "elevator"
    assert 20 < record.distance_m < 22 and record.nav_attempts == {"elevator": 1}
    assert 20 < record.sim_time < 26  # about 21 m at 1 m/s plus the turns
    assert [e.event for e in record.events if e.event in ("nav_start", "arrived")] == ["nav_start", "arrived"]


def test_spin_backup_forward_and_wait(base) -> None:
    assert base.run_skill("Spin", {"angle": math.pi / 2, "speed": 0.5}).success
    assert base.world_state().robot_pose.yaw == pytest.approx(math.pi / 2, abs=0.01)
    assert base.t == pytest.approx(math.pi, abs=0.11)  # pi/2 rad at 0.5 rad/s
    assert base.run_skill("Spin", {"angle": -math.pi}).success
    assert base.world_state().robot_pose.yaw == pytest.approx(-math.pi / 2, abs=0.01)
    assert base.run_skill("BackUp", {"distance": 0.5}).success
    assert base.world_state().robot_pose.y == pytest.approx(0.5, abs=0.01)  # backwards while facing south
    assert base.run_skill("MoveForward", {"distance": 1.0, "speed": 0.5}).success
    assert base.world_state().robot_pose.y == pytest.approx(-0.5, abs=0.01)
    before = base.t
    assert base.run_skill("Wait", {"seconds": 2.5}).success
    assert base.t - before == pytest.approx(2.5, abs=0.05)
    counts = base.world_state().mobile_base.skill_counts
    assert counts == {"Spin": 2, "BackUp": 1, "MoveForward": 1, "Wait": 1}


def test_a_spin_with_a_direction_runs_until_halted(base) -> None:
    handle = base.start_skill("Spin", {"direction": "right", "speed": 0.5})
    for _ in range(40):
        base.step(0.1)
    assert not handle.done()
    assert base.world_state().robot_pose.yaw == pytest.approx(-2.0, abs=0.01)
    handle.cancel()
    outcome = handle.result()
    assert outcome.status == "CANCELED" and not outcome.success
    yaw = base.yaw
    base.step(0.1)
    assert base.yaw == yaw  # stopped


def test_the_detector_sees_only_what_is_in_its_field_of_view(base) -> None:
    base.reset(WorldVariant(scenario="person_behind"))
    for _ in range(90):  # the person appears behind the robot at 8 s
        base.step(0.1)
    assert not base.run_skill("CheckDetection", {"class": "person"}).success
    assert base.run_skill("WaitForDetection", {"class": "person", "timeout": 1.0}).status == "FAILURE"
    outcome = base.run_skill("Spin", {"angle": math.pi})
    assert outcome.success
    seen = base.run_skill("CheckDetection", {"class": "person"})
    assert seen.success and abs(seen.outputs["bearing"]) < base.world.fov / 2 and seen.outputs["distance"] > 3
    record = base.world_state().mobile_base
    assert "person" in record.first_seen and record.sightings["visitor"].first_seen_s is not None


def test_heading_controller_faces_the_person_until_they_leave(base) -> None:
    base.reset(WorldVariant(scenario="visitor_stays"))
    assert base.run_skill("HeadingController", {"class": "person"}).status == "FAILURE"  # nobody yet
    assert base.run_skill("WaitForDetection", {"class": "person"}).success
    handle = base.start_skill("HeadingController", {"class": "person"})
    for _ in range(50):
        base.step(0.1)
    assert not handle.done()
    visitor = next(a for a in base._actors if a.spec.id == "visitor")
    assert abs(base.bearing(visitor)) < 0.05  # turned to face them
    for _ in range(700):  # they leave 60 s after appearing
        base.step(0.1)
        if handle.done():
            break
    assert handle.result().success and "left" in handle.result().message
    sighting = base.world_state().mobile_base.sightings["visitor"]
    assert sighting.left and sighting.faced_s > 0.9 * sighting.seen_s > 50


def test_scenarios_script_people_and_navigation_failures(base) -> None:
    assert {"quiet", "person_behind", "elevator_blocked", "greeter"} <= set(scenario_names())
    for name in scenario_names():
        Scenario.load(SCENARIO_DIR / f"{name}.yaml", base.world)  # every shipped scenario loads
    base.reset(WorldVariant(scenario="elevator_blocked"))
    outcome = base.run_skill("Navigate", {"goal": "elevator"})
    assert outcome.status == "EXECUTION_FAILURE" and "blocked" in outcome.message
    assert base.t == pytest.approx(3.0, abs=0.11) and base.world_state().mobile_base.distance_m > 1  # drove part-way
    assert base.run_skill("Navigate", {"goal": "lab_entrance"}).success
    record = base.world_state().mobile_base
    assert record.nav_attempts == {"elevator": 1, "lab_entrance": 1} and record.nav_failures == {"elevator": 1}
    base.reset(WorldVariant(scenario="person_in_hallway"))
    assert base.run_skill("Navigate", {"goal": "hallway_east"}).success
    assert "visitor" in base.world_state().mobile_base.sightings  # appeared when the robot came near


def test_variants_fail_skills_and_goals_and_bad_variants_are_refused(base) -> None:
    base.reset(WorldVariant(fail={"Navigate": 1}, fail_goals={"kitchen_entrance": 2}))
    assert base.run_skill("Navigate", {"goal": "lab_entrance"}).status == "EXECUTION_FAILURE"
    assert base.run_skill("Navigate", {"goal": "lab_entrance"}).success
    assert not base.run_skill("Navigate", {"goal": "kitchen_entrance"}).success
    assert not base.run_skill("Navigate", {"goal": "kitchen_entrance"}).success
    assert base.run_skill("Navigate", {"goal": "kitchen_entrance"}).success
    for bad, fragment in ((WorldVariant(scenario="nope"), "unknown scenario"),
                          (WorldVariant(scenario="../world"), "unknown scenario"),
                          (WorldVariant(fail={"Fly": 1}), "unknown skill"),
                          (WorldVariant(fail_goals={"moon": 1}), "unknown waypoint"),
                          (WorldVariant(remove=["bread"]), "no objects")):
        with pytest.raises(ValueError, match=fragment):
            base.reset(bad)
    base.reset()
    assert base.world_state().mobile_base.nav_attempts == {}


def test_refusals_and_pre_emption(base) -> None:
    assert base.start_skill("Fly", {}).result().status == "INVALID_ACTION"
    assert base.start_skill("Navigate", {"goal": "moon"}).result().status == "INVALID_ACTION"
    assert base.start_skill("Spin", {"angle": 1, "wobble": 2}).result().status == "INVALID_ACTION"
    spin = base.start_skill("Spin", {"direction": "left"})
    wait = base.start_skill("Wait", {"seconds": 1})
    base.step(0.1)
    assert not spin.done() and not wait.done()  # a wait runs beside a motion skill
    backup = base.start_skill("BackUp", {"distance": 0.2})
    assert spin.result().status == "CANCELED" and "Pre-empted" in spin.result().message
    while not backup.done():
        base.step(0.1)
    assert backup.result().success and wait.done()


def test_reset_cancels_a_running_skill_and_restores_the_start(base) -> None:
    handle = base.start_skill("Navigate", {"goal": "staircase"})
    for _ in range(30):
        base.step(0.1)
    base.reset()
    assert handle.result().status == "CANCELED"
    state = base.world_state()
    assert (state.robot_pose.x, state.robot_pose.y) == (0.0, 0.0) and state.mobile_base.sim_time == 0.0


def test_world_file_and_scenario_validation(tmp_path) -> None:
    world = World.load(SCENARIO_DIR.parent / "world.yaml")
    with pytest.raises(ValueError, match="unknown keys"):
        Scenario.from_dict("x", {"peeple": []}, world)
    with pytest.raises(ValueError, match="not a detection class"):
        Scenario.from_dict("x", {"things": [{"id": "d", "class": "dog", "at": [0, 0]}]}, world)
    with pytest.raises(ValueError, match="unknown waypoint"):
        Scenario.from_dict("x", {"navigation": {"blocked": ["moon"]}}, world)
    scenario = Scenario.from_dict("x", {"people": [{"id": "p", "at": {"waypoint": "elevator", "offset": [1, 0]},
                                                    "appear": {"near": "elevator", "within": 2},
                                                    "walk": {"to": "lab_entrance"}}]}, world)
    assert scenario.actors[0].position == (19.0, 3.0) and scenario.actors[0].appear_near == ("elevator", 2.0)


# --- trees on the simulated base -------------------------------------------------------------------


def test_lockstep_trees_run_fast_and_repeat_exactly(gate, base) -> None:
    body = ('<Sequence><Navigate goal="vending_machine"/><Spin angle="3.14"/>'
            '<Navigate goal="nrg_entrance"/></Sequence>')
    started = time.perf_counter()
    first = run(gate, base, body)
    assert time.perf_counter() - started < 2.0
    second = run(gate, base, body)
    assert first.status == second.status == "SUCCESS"
    assert first.ticks == second.ticks > 300  # 0.1 s of simulated time per tick
    assert first.world_after == second.world_after
    assert first.world_after.mobile_base.visited == ["vending_machine", "nrg_entrance"]


def test_timeout_in_msec_reads_the_simulated_clock(gate, base) -> None:
    result = run(gate, base, '<Timeout msec="5000"><Navigate goal="elevator"/></Timeout>')
    assert result.status == "FAILURE" and result.ticks == 51  # halted at 5.0 s of simulated time
    assert result.world_after.mobile_base.visited == [] and result.world_after.mobile_base.sim_time == pytest.approx(5.1)
    assert [e.event for e in result.world_after.mobile_base.events][-1] == "nav_halted"
    delayed = run(gate, base, '<Delay delay_msec="2000"><Wait seconds="1"/></Delay>')
    assert delayed.status == "SUCCESS" and delayed.world_after.mobile_base.sim_time == pytest.approx(3.1, abs=0.11)


def test_a_reactive_fallback_halts_the_spin_when_the_person_is_seen(gate, base) -> None:
    result = run(gate, base, '<ReactiveFallback><CheckDetection class="person"/>'
                             '<Spin direction="left" speed="0.3"/></ReactiveFallback>', scenario="person_behind")
    assert result.status == "SUCCESS"
    record = result.world_after.mobile_base
    assert record.last_motion_s <= record.first_seen["person"] + 0.1
    assert record.events[-1].event != "skill_start"


def test_forever_trees_end_at_the_scenario_horizon(gate, base) -> None:
    result = run(gate, base, '<Repeat num_cycles="-1"><Spin angle="1"/></Repeat>', scenario="two_visitors")
    assert result.status == "TIMEOUT" and "simulated time limit of 60 s" in result.message
    assert result.ticks == 600


def test_outputs_reach_the_blackboard(gate, base) -> None:
    result = run(gate, base, '<Sequence><WaitForDetection class="person" bearing="{b}" distance="{d}"/>'
                             '<ScriptCondition code="d &lt; 8"/></Sequence>', scenario="visitor_stays")
    assert result.status == "SUCCESS"
    assert result.trace[-1].statuses["root"] == "SUCCESS"
    snapshot = {k: v for s in result.trace for k, v in s.blackboard.items()}
    assert 0 < snapshot["d"] < 8 and abs(snapshot["b"]) < 0.7


def test_cancel_from_another_thread_stops_the_base(gate) -> None:
    base = PantherBackend(realtime=True)  # paced by the runtime's 20 Hz, so there is time to cancel
    verdict = gate.validate(xml('<Spin direction="left"/>'))
    execution = Execution(verdict.tree, base, verdict.tree_id, timeout_s=30)
    threading.Timer(0.2, execution.cancel).start()
    result = execution.run()
    assert result.status == "CANCELLED"
    yaw = base.yaw
    base.step(0.1)
    assert base.yaw == yaw and not base._active


def test_realtime_mode_advances_with_the_wall_clock(gate) -> None:
    backend = PantherBackend(realtime=True)
    verdict = gate.validate(xml('<Wait seconds="0.3"/>'))
    started = time.perf_counter()
    result = Execution(verdict.tree, backend, verdict.tree_id, timeout_s=10).run()
    assert result.status == "SUCCESS" and 0.25 < time.perf_counter() - started < 2.0
