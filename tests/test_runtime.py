"""The runtime on the real PyRoboSim world: validated trees run, statuses stream, halts cancel."""

from __future__ import annotations

import threading
import time
from typing import Any

import pytest

from robot.backends.pyrobosim import PyRoboSimBackend
from robot.gate import Gate
from robot.runtime import Execution, ExecutionResult, Snapshot
from robot.world import WorldVariant
from tests.trees import act, cond, deco, par, pick_from, sel, seq, tree


# backend and slow_backend (tests/conftest.py) are shared by the module and reset for each test;
# run resets the world again, with the variant, before every execution.


def run(gate: Gate, backend, doc: dict, variant: WorldVariant | None = None, **kwargs: Any) -> ExecutionResult:
    verdict = gate.validate(doc)
    assert verdict.valid, verdict.errors
    backend.reset(variant)
    return Execution(verdict.tree, backend, verdict.tree_id, **kwargs).run()


def test_detect_gated_pick(gate, backend) -> None:
    result = run(gate, backend, tree(pick_from("pantry", "bread")))
    assert result.status == "SUCCESS", result.message
    assert result.world_before.held_category is None
    assert result.world_after.held_category == "bread"
    assert result.world_after.robot_location == "pantry_storage"
    assert result.trace[-1].statuses == {"root": "SUCCESS", "root/0": "SUCCESS", "root/1": "SUCCESS", "root/2": "SUCCESS"}
    assert result.ticks == len(result.trace) >= 2


def test_every_tick_yields_a_snapshot(gate, backend) -> None:
    seen: list[Snapshot] = []
    verdict = gate.validate(tree(pick_from("pantry", "bread")))
    result = Execution(verdict.tree, backend, verdict.tree_id).run(on_tick=seen.append)
    assert [s.tick for s in seen] == list(range(1, result.ticks + 1))
    assert seen[0].statuses["root/0"] in ("RUNNING", "SUCCESS")
    assert all(set(s.statuses) == {"root", "root/0", "root/1", "root/2"} for s in seen)


def test_selector_falls_back_to_the_second_location(gate, backend) -> None:
    doc = tree(seq(sel(pick_from("pantry", "soda"), pick_from("fridge", "soda")), act("navigate", target_location="dining")))
    result = run(gate, backend, doc)
    assert result.status == "SUCCESS", result.message
    assert (result.world_after.robot_room, result.world_after.held_category) == ("dining", "soda")


def test_search_with_the_object_removed_fails_with_the_detect_message(gate, backend) -> None:
    doc = tree(sel(pick_from("pantry", "bread"), pick_from("fridge", "bread")))
    result = run(gate, backend, doc, WorldVariant(remove=["bread"]))
    assert result.status == "FAILURE"
    assert "bread" in result.message
    assert result.world_after.held_object is None


def test_outputs_reach_the_blackboard_and_conditions_read_them(gate, backend) -> None:
    doc = tree(seq(
        act("navigate", target_location="pantry"),
        act("detect", outputs={"detected_objects": "seen", "detected_categories": "cats", "status": "st"}),
        cond("seen", "contains", "bread0"),
        cond("cats", "contains", "snacks"),
        cond("st", "==", "SUCCESS"),
        cond("seen", "truthy"),
        act("pick", object="bread", outputs={"held_category": "holding"}),
        cond("holding", "in", ["bread", "butter"]),
    ))
    result = run(gate, backend, doc)
    assert result.status == "SUCCESS", result.message
    changes: dict[str, Any] = {}
    for snapshot in result.trace:
        changes.update(snapshot.blackboard)
    assert sorted(changes["seen"]) == ["bread0", "snacks0"]
    assert changes["holding"] == "bread"


def test_condition_on_a_missing_key_is_failure(gate, backend) -> None:
    result = run(gate, backend, tree(sel(cond("never_written", "truthy"), act("navigate", target_location="office"))))
    assert result.status == "SUCCESS"
    assert result.world_after.robot_room == "office"
    assert result.trace[0].statuses["root/0"] == "FAILURE"


def test_blackboard_parameter_read_at_start(gate, backend) -> None:
    doc = tree(act("navigate", target_location={"source": "blackboard", "key": "goal", "default": "kitchen"}), goal="office")
    assert run(gate, backend, doc).world_after.robot_room == "office"
    doc = tree(act("navigate", target_location={"source": "blackboard", "key": "unset_goal", "default": "kitchen"}))
    assert run(gate, backend, doc).world_after.robot_room == "kitchen"


def test_inverter_and_not_permitted_decorators_build(gate, backend) -> None:
    doc = tree(seq(act("navigate", target_location="pantry"), deco("inverter", act("detect", object="soda")), act("pick", object="bread")))
    result = run(gate, backend, doc)
    assert result.status == "SUCCESS" and result.world_after.held_category == "bread"


def test_retry_survives_injected_failures(gate, backend) -> None:
    doc = tree(deco("retry", act("navigate", target_location="desk"), num_failures=3))
    result = run(gate, backend, doc, WorldVariant(fail={"navigate": 2}))
    assert result.status == "SUCCESS", result.message
    assert result.world_after.robot_room == "office"
    result = run(gate, backend, doc, WorldVariant(fail={"navigate": 3}))
    assert result.status == "FAILURE" and "Simulated navigate failure" in result.message


def test_repeat_counts_successes(gate, backend) -> None:
    doc = tree(seq(act("navigate", target_location="pantry"), deco("repeat", act("detect", object="bread"), num_success=3)))
    result = run(gate, backend, doc)
    assert result.status == "SUCCESS"
    detect_successes = sum(1 for s in result.trace if s.statuses["root/1/0"] == "SUCCESS")
    assert detect_successes >= 3


def test_parallel_policies(gate, backend) -> None:
    never = cond("never_written", "truthy")
    one = tree(seq(act("navigate", target_location="pantry"), par(act("detect", object="bread"), deco("inverter", never), policy="success_on_one")))
    assert run(gate, backend, one).status == "SUCCESS"
    both = tree(seq(act("navigate", target_location="pantry"), par(act("detect", object="bread"), never, policy="success_on_all")))
    assert run(gate, backend, both).status == "FAILURE"


@pytest.mark.parametrize("memory,expected", [(False, "FAILURE"), (True, "SUCCESS")])
def test_sequence_memory(gate, slow_backend, memory: bool, expected: str) -> None:
    """py_trees semantics: a memoryless sequence re-ticks its earlier children on every tick.

    Here the detect is re-run while the robot drives away from the table: the single-armed robot
    is busy (or no longer at the spawn) and the sequence fails; with memory it is not re-run.
    """
    doc = tree(seq(
        act("navigate", target_location="table"),
        seq(act("detect"), act("navigate", target_location="dining"), memory=memory),
    ))
    result = run(gate, slow_backend, doc, tick_hz=20)
    assert result.status == expected, result.message
    if not memory:
        assert "busy" in result.message or "spawn" in result.message


def test_timeout_decorator_halts_and_cancels_the_action(gate, slow_backend) -> None:
    doc = tree(sel(deco("timeout", act("navigate", target_location="desk"), duration=0.3), act("detect")))
    result = run(gate, slow_backend, doc)
    assert result.status == "FAILURE"  # detect in the middle of a room fails too
    assert result.world_after.robot_room != "office"
    assert result.runtime_ms < 3000
    _assert_robot_still(slow_backend)


def test_wall_clock_timeout(gate, slow_backend) -> None:
    result = run(gate, slow_backend, tree(act("navigate", target_location="desk")), timeout_s=0.3)
    assert result.status == "TIMEOUT"
    assert "timeout" in result.message
    _assert_robot_still(slow_backend)


def test_cancel_from_outside_stops_the_robot(gate, slow_backend) -> None:
    verdict = gate.validate(tree(seq(act("navigate", target_location="desk"), act("navigate", target_location="pantry"))))
    execution = Execution(verdict.tree, slow_backend, verdict.tree_id)
    results: list[ExecutionResult] = []
    worker = threading.Thread(target=lambda: results.append(execution.run()))
    worker.start()
    time.sleep(0.4)
    execution.cancel()
    worker.join(timeout=5)
    assert not worker.is_alive()
    assert results[0].status == "CANCELLED"
    assert results[0].trace[-1].statuses["root/0"] == "IDLE"  # halted, not left running
    assert results[0].world_after.robot_pose != results[0].world_before.robot_pose
    _assert_robot_still(slow_backend)


def _assert_robot_still(backend) -> None:
    before = backend.world_state().robot_pose
    time.sleep(0.3)
    assert backend.world_state().robot_pose == before
    assert not backend.sim_robot.is_busy()


class CameraFaultBackend(PyRoboSimBackend):
    """The real simulator with a detect that raises, as a broken sensor driver would."""

    def _detect(self, args, cancel):  # noqa: ANN001 - same signature as the backend's
        raise RuntimeError("camera driver crashed")


def test_simulator_exception_becomes_error(gate) -> None:
    backend = CameraFaultBackend()
    try:
        result = run(gate, backend, tree(pick_from("pantry", "bread")))
    finally:
        backend.shutdown()
    assert result.status == "ERROR"
    assert "camera driver crashed" in result.message
    assert result.world_after is not None and result.world_after.held_object is None


def test_a_branch_that_failed_shows_failure_in_the_tick_it_failed(gate, backend) -> None:
    """The selector resets the failed pantry branch as it moves on; the snapshot still says FAILURE."""
    result = run(gate, backend, tree(sel(pick_from("pantry", "soda"), pick_from("fridge", "soda"))))
    assert result.status == "SUCCESS"
    pantry_branch = [s.statuses["root/0"] for s in result.trace]
    assert "FAILURE" in pantry_branch
    assert pantry_branch[-1] in ("IDLE", "FAILURE")
    assert [s.statuses["root/0/1"] for s in result.trace].count("FAILURE") >= 1  # the detect that found no soda


def test_two_executions_in_one_process_keep_their_blackboards_apart(gate, backend) -> None:
    """py_trees' blackboard is one store per process; each execution has a namespace of its own,
    so a second run starting mid-way does not wipe or overwrite the first one's keys."""
    import py_trees

    def looping(mode: str, rounds: int) -> Any:
        verdict = gate.validate(tree(deco("repeat", cond("mode", "==", mode), num_success=rounds), mode=mode))
        assert verdict.valid, verdict.errors
        return Execution(verdict.tree, backend, verdict.tree_id, tick_hz=1000, timeout_s=20)

    first, second = looping("a", 1000), looping("b", 50)
    keys_before = set(py_trees.blackboard.Blackboard.storage)
    started = threading.Event()
    results: dict[str, ExecutionResult] = {}
    runner = threading.Thread(target=lambda: results.update(a=first.run(lambda snapshot: started.set())))
    runner.start()
    assert started.wait(10)
    results["b"] = second.run()
    runner.join(30)
    assert results["b"].status == "SUCCESS", results["b"].message
    assert results["a"].status == "SUCCESS", results["a"].message
    assert results["a"].ticks == 1000 and results["b"].ticks == 50
    assert set(py_trees.blackboard.Blackboard.storage) <= keys_before, "the runs leave no keys behind"
