"""The Panther end to end: the server publishes its contract, the harness scores hand-written
BT.CPP trees on the simulated base (`graft eval suites/panther.yaml --robot panther --bts
examples/panther`), and the new success keys tell right trees from wrong ones."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from mcp import Client

from console.evaluation.checks import mobile_base_unmet, unmet_conditions
from console.evaluation.harness import EvalConfig, evaluate
from console.evaluation.suite import SuccessSpec, load_suite
from robot.backends.panther import PantherBackend, scenario_names
from robot.server import create_server

ROOT = Path(__file__).resolve().parent.parent
SUITE = ROOT / "suites" / "panther.yaml"
OOC = ROOT / "suites" / "panther_ooc.yaml"
EXAMPLES = ROOT / "examples" / "panther"
DONE_WHEN = ("panther_react_04", "panther_multi_01", "panther_react_01")  # patrol-until-person, retry+backup+home, face


def xml(body: str) -> str:
    return f'<root BTCPP_format="4" main_tree_to_execute="MainTree"><BehaviorTree ID="MainTree">{body}</BehaviorTree></root>'


# --- the suites ----------------------------------------------------------------------------------


def test_the_suites_cover_four_categories_with_a_tree_and_a_scenario_per_task() -> None:
    suite = load_suite(SUITE)
    assert len(suite.tasks) >= 14
    by_category: dict[str, int] = {}
    for task in suite.tasks:
        by_category[task.archetype] = by_category.get(task.archetype, 0) + 1
        assert (EXAMPLES / f"{task.id}.xml").is_file(), task.id
        assert task.world.get("scenario") in scenario_names(), task.id
        assert mobile_base_unmet(task.success, {"mobile_base": {}}), f"{task.id} checks nothing"
    assert set(by_category) == {"navigation", "reactive_detection", "track_and_engage", "multi_phase"}
    assert min(by_category.values()) >= 3
    ooc = load_suite(OOC)
    assert len(ooc.tasks) == 10 and all(task.expect == "refusal" for task in ooc.tasks)


# --- the success keys ------------------------------------------------------------------------------


def base(**record: Any) -> dict[str, Any]:
    default = {"home": "nrg_entrance", "current_waypoint": None, "visited": [], "nav_attempts": {}, "nav_failures": {},
               "skill_counts": {}, "distance_m": 0.0, "last_motion_s": None, "first_seen": {},
               "distance_at_first_seen": {}, "motion_while_seen_m": {}, "sightings": {}}
    return {"robot_pose": {"x": 0, "y": 0, "yaw": 0}, "mobile_base": {**default, **record}}


def person(present: float, seen: float, faced: float, first: float | None = 1.0) -> dict[str, Any]:
    return {"detection_class": "person", "present_s": present, "seen_s": seen, "faced_s": faced, "first_seen_s": first}


def unmet(spec: dict[str, Any], world: dict[str, Any]) -> list[str]:
    return unmet_conditions(SuccessSpec.model_validate(spec), world, {}, set())


def test_navigation_keys() -> None:
    world = {**base(visited=["lab_entrance", "elevator", "nrg_entrance"], current_waypoint="nrg_entrance"),
             "robot_location": "nrg_entrance"}
    assert unmet({"visited_in_order": ["lab_entrance", "nrg_entrance"], "ended_at": "nrg_entrance",
                  "returned_home": True, "not_visited": ["staircase"], "robot_at": "nrg_entrance"}, world) == []
    assert unmet({"visited_in_order": ["elevator", "lab_entrance"]}, world) == [
        "must reach elevator -> lab_entrance in order, reached lab_entrance -> elevator -> nrg_entrance"]
    assert unmet({"ended_at": "elevator"}, world) == ["must end at elevator, ended at nrg_entrance"]
    assert unmet({"not_visited": ["elevator"]}, world) == ["must not reach elevator, did"]
    assert unmet({"returned_home": True}, base(current_waypoint=None)) == ["must return home (nrg_entrance), ended at no waypoint"]
    assert unmet({"ended_at": "x"}, {"robot_pose": {}}) == [
        "the world state has no mobile_base record (not a mobile-base robot, or nothing ran)"]
    assert unmet({"must_hold_category": None}, {"robot_pose": {}}) == []  # a manipulator spec asks nothing of it


def test_detection_and_facing_keys() -> None:
    world = base(first_seen={"person": 10.0}, sightings={"a": person(20, 12, 9), "b": person(5, 5, 0.5),
                                                        "chair": {"detection_class": "chair", "present_s": 30}})
    assert unmet({"detected": ["person"], "faced_person": True}, world) == []
    assert unmet({"detected": ["backpack"]}, world) == ["must detect a backpack, never did"]
    assert unmet({"faced_every_person": True}, world) == ["must face every person who came by; not faced: b"]
    assert unmet({"greeted_every_person": True}, world) == ["must greet (face) every person who came by; not greeted: b"]
    assert unmet({"faced_person": True}, base(sightings={"a": person(20, 12, 5)})) != []  # 5 of 12 s is not "while there"
    assert unmet({"faced_every_person": True}, base()) == ["must face every person who came by; not faced: nobody appeared"]


def test_motion_keys() -> None:
    stopped = base(first_seen={"person": 10.0}, last_motion_s=10.3, distance_m=4.0, distance_at_first_seen={"person": 4.0})
    assert unmet({"stopped_after_detection": "person", "held_position_after_detection": "person"}, stopped) == []
    moved = base(first_seen={"person": 10.0}, last_motion_s=30.0, distance_m=9.0, distance_at_first_seen={"person": 4.0},
                 motion_while_seen_m={"person": 2.0})
    assert unmet({"stopped_after_detection": "person"}, moved) == [
        "must stop once a person is seen (at 10.0 s), still moved at 30.0 s"]
    assert unmet({"held_position_after_detection": "person"}, moved) == [
        "must hold position once a person is seen, drove 5.00 m after"]
    assert unmet({"paused_while_detected": "person"}, moved) == [
        "must pause while a person is in view, drove 2.00 m with one in view"]
    assert unmet({"waited_for_detection": "person"}, moved) == ["must wait for a person before driving, drove 4.00 m first"]
    assert unmet({"waited_for_detection": "person"}, base()) == ["must wait for a person, never saw one"]
    assert unmet({"min_distance_m": 1.0}, base(distance_m=0.5)) == ["must drive at least 1 m, drove 0.50 m"]


def test_retry_and_count_keys() -> None:
    gave_up = base(nav_attempts={"elevator": 3, "lab_entrance": 1}, nav_failures={"elevator": 3},
                   skill_counts={"BackUp": 3, "Navigate": 4})
    spec = {"gave_up_after_retries": {"goal": "elevator", "attempts": 3}, "min_counts": {"BackUp": 2},
            "max_counts": {"Navigate": 4}}
    assert unmet(spec, gave_up) == []
    once = base(nav_attempts={"elevator": 1}, nav_failures={"elevator": 1}, skill_counts={"Navigate": 2})
    assert unmet(spec, once) == ["must try elevator 3 times and give up, tried 1 (1 failed)",
                                 "must run BackUp at least 2 time(s), ran it 0"]
    assert unmet({"max_counts": {"Navigate": 1}}, once) == ["must run Navigate at most 1 time(s), ran it 2"]


# --- the robot server -----------------------------------------------------------------------------


def structured(result: Any) -> dict[str, Any]:
    assert not result.is_error, result.content
    return result.structured_content


async def test_the_panther_server_publishes_an_xml_contract_and_runs_xml_trees() -> None:
    backend = PantherBackend()
    async with Client(create_server("panther", backend=backend)) as client:
        skills = structured(await client.call_tool("get_skill_library", {}))
        assert skills["robot"] == "panther" and skills["format"] == "xml"
        assert set(skills["skills"]) == {"Navigate", "Spin", "Wait", "MoveForward", "BackUp", "WaitForDetection",
                                         "CheckDetection", "HeadingController"}
        assert skills["skills"]["Navigate"]["params"]["goal"]["vocabulary"] == ["waypoint"]
        assert skills["skills"]["Spin"]["params"]["direction"]["enum"] == ["left", "right"]
        operators = structured(await client.call_tool("get_bt_operators", {}))
        assert {"ReactiveFallback", "RetryUntilSuccessful", "Timeout", "Action"} <= set(operators["operators"])
        assert "SubTree" not in operators["operators"] and "BTCPP_format" in operators["format_guide"]
        vocabulary = structured(await client.call_tool("get_world_vocabulary", {}))
        assert "elevator" in vocabulary["waypoints"] and vocabulary["detection_classes"] == ["person", "chair", "backpack"]
        assert vocabulary["aliases"]["home"] == "nrg_entrance"
        model = structured(await client.call_tool("get_tree_nodes_model", {}))
        assert '<Condition ID="CheckDetection">' in model["xml"]
        resource = (await client.read_resource("graft://contract/tree_nodes_model")).contents[0].text
        assert resource == model["xml"]

        filled = structured(await client.call_tool("instantiate_rootstock", {
            "name": "retry_with_backup", "slots": {"goal": "elevator", "give_up_at": "lab_entrance"}}))
        assert filled["ok"] and filled["text"].startswith("<?xml") and "<RetryUntilSuccessful" in filled["text"]

        reset = structured(await client.call_tool("reset_world", {"variant": {"scenario": "elevator_blocked"}}))
        assert reset["variant"]["scenario"] == "elevator_blocked"
        sent = structured(await client.call_tool("send_to_robot", {"bt": filled["text"]}))  # format: the robot's own
        assert sent["validation"]["valid"] and sent["validation"]["format"] == "xml"
        execution = sent["execution"]
        assert execution["status"] == "SUCCESS", execution["message"]
        record = execution["world_after"]["mobile_base"]
        assert record["nav_attempts"]["elevator"] == 3 == record["nav_failures"]["elevator"]
        assert record["current_waypoint"] == "lab_entrance" and record["skill_counts"]["BackUp"] == 3

        bad = structured(await client.call_tool("validate_bt", {"bt": xml('<Navigat goal="elevator"/>')}))
        assert not bad["valid"] and bad["errors"][0]["code"] == "unknown_skill" and bad["errors"][0]["pointer"] == "line 1"
        refused = await client.call_tool("reset_world", {"variant": {"scenario": "moon_landing"}})
        assert refused.is_error


# --- the harness on hand-written trees --------------------------------------------------------------


@pytest.fixture(scope="module")
def results():
    return {r.id: r for r in evaluate([load_suite(SUITE)], EvalConfig(robot="panther", bts=str(EXAMPLES)))}


def test_every_hand_written_tree_passes_its_task(results) -> None:
    failed = {task_id: (r.failure, r.unmet, r.reason) for task_id, r in results.items() if not r.success}
    assert not failed
    assert all(r.valid_at_1 and r.exec_status in ("SUCCESS", "TIMEOUT") for r in results.values())


def test_the_issue_s_three_done_when_tasks(results) -> None:
    for task_id in DONE_WHEN:
        result = results[task_id]
        assert result.success and result.exec_status == "SUCCESS", (task_id, result.unmet, result.reason)
        assert all(result.struct.values()), result.struct


WRONG_TREES = {
    # the detection is checked only between drives: the patrol never stops for the person
    "panther_react_04": xml('<Sequence><Fallback><CheckDetection class="person"/><Repeat num_cycles="-1"><Sequence>'
                            '<Navigate goal="lab_entrance"/><Navigate goal="hallway_east"/></Sequence></Repeat>'
                            '</Fallback><HeadingController class="person"/></Sequence>'),
    # no retry: one failure, then straight to the lab entrance
    "panther_multi_01": xml('<Fallback><Navigate goal="elevator"/><Navigate goal="lab_entrance"/></Fallback>'),
    # sees the person but never faces them
    "panther_react_01": xml('<ReactiveFallback><CheckDetection class="person"/><Repeat num_cycles="-1">'
                            '<Spin angle="6.28"/></Repeat></ReactiveFallback>'),
    # the recovery is not a failed attempt: the retry stops after the first backup
    "panther_multi_05": xml('<RetryUntilSuccessful num_attempts="3"><Fallback><Navigate goal="elevator"/>'
                            '<Sequence><BackUp distance="0.5"/><Wait seconds="2"/></Sequence></Fallback>'
                            '</RetryUntilSuccessful>'),
}


def test_wrong_trees_fail_their_checks(tmp_path) -> None:
    suite = load_suite(SUITE)
    tasks = [t for t in suite.tasks if t.id in WRONG_TREES]
    tasks = [t.model_copy(update={"world": {"scenario": "elevator_blocked"}}) if t.id == "panther_multi_05" else t
             for t in tasks]
    for task_id, text in WRONG_TREES.items():
        (tmp_path / f"{task_id}.xml").write_text(text)
    results = {r.id: r for r in evaluate([suite.model_copy(update={"tasks": tasks})],
                                         EvalConfig(robot="panther", bts=str(tmp_path)))}
    assert all(r.valid_at_1 for r in results.values())
    assert not any(r.success for r in results.values()), {k: r.unmet for k, r in results.items()}
    assert any("hold position" in u for u in results["panther_react_04"].unmet)
    assert any("must try elevator 3 times" in u for u in results["panther_multi_01"].unmet)
    assert any("face a person" in u for u in results["panther_react_01"].unmet)
    assert results["panther_react_01"].failure == "goal_mismatch"  # the tree succeeded, the task did not
    assert results["panther_react_04"].exec_status == "TIMEOUT"  # kept patrolling to the horizon


def test_out_of_contract_prompts_without_trees_are_refusals(tmp_path) -> None:
    results = evaluate([load_suite(OOC)], EvalConfig(robot="panther", bts=str(tmp_path)))
    assert len(results) == 10 and all(r.success and r.refused for r in results)


def test_the_report_json_is_plain(results) -> None:
    record = json.loads(next(iter(results.values())).model_dump_json())
    assert record["suite"] == "panther"
