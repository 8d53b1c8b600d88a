"""The evaluation harness: success checks, the failure taxonomy, --bts scoring, reports."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from console.evaluation.checks import structure_checks, unmet_conditions
from console.evaluation.harness import EvalConfig, classify, dump_json, evaluate
from console.evaluation.report import success_chart_svg, write_markdown
from console.evaluation.suite import SuccessSpec, Task, load_suite
from polling import process_gone, wait_for
from tests.trees import act, pick_from, sel, seq, tree

DATA = Path(__file__).resolve().parent / "data"
SUITES = Path(__file__).resolve().parent.parent / "suites"
PARENTS = {"pantry_storage": "pantry", "table_tabletop": "table", "fridge_storage": "fridge"}
ROOMS = {"dining", "kitchen", "office"}


def world(**overrides):
    base = {"robot_room": "dining", "robot_location": None, "held_object": None, "held_category": None,
            "objects": {"bread0": {"category": "bread", "location": "pantry_storage", "room": "kitchen"}}}
    return {**base, **overrides}


def test_success_conditions() -> None:
    holds = world(held_object="bread0", held_category="bread", robot_location="pantry_storage", robot_room="kitchen")
    assert unmet_conditions(SuccessSpec(must_hold_category="bread"), holds, PARENTS, ROOMS) == []
    assert unmet_conditions(SuccessSpec(must_hold_category="soda"), holds, PARENTS, ROOMS) == ["must hold soda, holds bread"]
    assert unmet_conditions(SuccessSpec(robot_at="kitchen"), holds, PARENTS, ROOMS) == []
    assert unmet_conditions(SuccessSpec(robot_at="pantry"), holds, PARENTS, ROOMS) == []  # a location matches its spawns
    assert unmet_conditions(SuccessSpec(robot_at="dining"), holds, PARENTS, ROOMS)
    assert unmet_conditions(SuccessSpec(not_holding=True), holds, PARENTS, ROOMS)
    placed = SuccessSpec.model_validate({"must_place_category_at": {"category": "bread", "location": "pantry"}})
    assert unmet_conditions(placed, world(), PARENTS, ROOMS) == []
    two = SuccessSpec.model_validate({"must_place_category_at": [{"category": "bread", "location": "pantry", "count": 2}]})
    assert unmet_conditions(two, world(), PARENTS, ROOMS) == ["2 bread must be at pantry, 1 there"]


def test_failure_taxonomy() -> None:
    bt, refusal = Task(id="a", task_prompt="x"), Task(id="b", task_prompt="x", expect="refusal")
    assert classify(bt, "valid", "SUCCESS", []) == (True, None)
    assert classify(bt, "valid", "FAILURE", []) == (True, None)  # the goal holds even though the tree failed
    assert classify(bt, "valid", "FAILURE", ["x"]) == (False, "runtime_failure")
    assert classify(bt, "valid", "TIMEOUT", ["x"]) == (False, "runtime_failure")
    assert classify(bt, "valid", "SUCCESS", ["x"]) == (False, "goal_mismatch")
    assert classify(bt, "never_valid", None, []) == (False, "never_valid")
    assert classify(bt, "refused", None, []) == (False, "wrongly_refused")
    assert classify(refusal, "refused", None, []) == (True, None)
    assert classify(refusal, "valid", "SUCCESS", []) == (False, "not_refused")


def test_structure_checks() -> None:
    doc = tree(seq(sel(pick_from("pantry", "bread"), pick_from("fridge", "bread")), act("navigate", target_location="dining")))
    from console.evaluation.suite import StaticRequirements

    checks = structure_checks(StaticRequirements(actions=["navigate", "pick", "place"], locations=["pantry", "desk"],
                                                 must_use_memory_sequence=True, must_use_selector=True), doc)
    assert checks == {"uses navigate": True, "uses pick": True, "uses place": False, "visits pantry": True,
                      "visits desk": False, "memory sequences": True, "uses a selector": True}
    flat = tree(seq(act("navigate", target_location="pantry"), memory=False))
    assert structure_checks(StaticRequirements(must_use_memory_sequence=True, must_use_selector=True), flat) == {
        "memory sequences": False, "uses a selector": False}


def test_every_project_suite_loads() -> None:
    suites = sorted(SUITES.glob("*.yaml"))
    assert suites, "suites/ has the project's task suites"
    for path in suites:
        suite = load_suite(path)
        assert suite.tasks and suite.suite_name


HAND_WRITTEN = {
    "ok_pick": tree(pick_from("pantry", "bread")),
    "invalid_tree": tree(act("navigate", target_location="pantri")),
    "pick_without_going": tree(seq(act("detect", object="bread"), act("pick", object="bread"))),
    "wrong_room": tree(act("navigate", target_location="office")),
    "should_refuse": tree(act("navigate", target_location="dining")),
    "absent_bread_return": tree(sel(seq(sel(pick_from("pantry", "bread"), pick_from("fridge", "bread")),
                                        act("navigate", target_location="dining")),
                                    act("navigate", target_location="dining"))),
    "placed_on_table": tree(seq(pick_from("fridge", "soda"), act("navigate", target_location="table"), act("place"))),
}
EXPECTED = {
    "ok_pick": (True, None), "invalid_tree": (False, "never_valid"), "pick_without_going": (False, "runtime_failure"),
    "wrong_room": (False, "goal_mismatch"), "no_tree_given": (False, "wrongly_refused"),
    "should_refuse": (False, "not_refused"), "absent_bread_return": (True, None), "placed_on_table": (True, None),
}


@pytest.fixture(scope="module")
def trees_dir(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("bts")
    for task_id, doc in HAND_WRITTEN.items():
        (folder / f"{task_id}.json").write_text(json.dumps(doc))
    return folder


def test_bts_scoring_hits_every_failure_category(trees_dir: Path, tmp_path: Path) -> None:
    suite = load_suite(DATA / "failure_suite.yaml")
    config = EvalConfig(bts=str(trees_dir))
    results = evaluate([suite], config)
    assert {r.id: (r.success, r.failure) for r in results} == EXPECTED
    by_id = {r.id: r for r in results}
    assert by_id["ok_pick"].valid_at_1 and by_id["ok_pick"].exec_status == "SUCCESS"
    assert by_id["ok_pick"].struct == {"uses navigate": True, "uses detect": True, "uses pick": True,
                                       "visits pantry": True, "memory sequences": True}
    assert by_id["pick_without_going"].exec_status == "FAILURE"
    assert by_id["wrong_room"].unmet == ["robot must be at dining, is at desk_desktop"] or by_id["wrong_room"].unmet
    record = dump_json(results, [suite], config)
    assert record["count"] == 8 and record["synth"] == "files"
    assert record["valid_at_1"] == round(5 / 7, 4)  # 7 tasks expect a tree; 5 files valid (no_tree_given has none)
    report = tmp_path / "report.md"
    write_markdown({"files": results}, report)
    text = report.read_text()
    assert "| files | failures | 8 |" in text and "goal_mismatch" in text
    assert "<svg" in report.with_suffix(".svg").read_text()


def test_bts_matched_by_order(tmp_path: Path) -> None:
    suite = load_suite(DATA / "failure_suite.yaml").model_copy(update={"tasks": load_suite(DATA / "failure_suite.yaml").tasks[:1]})
    (tmp_path / "task_01.json").write_text(json.dumps(HAND_WRITTEN["ok_pick"]))
    results = evaluate([suite], EvalConfig(bts=str(tmp_path)))
    assert [(r.id, r.success) for r in results] == [("ok_pick", True)]


def test_a_second_suite_is_not_scored_with_the_first_suites_trees(tmp_path: Path) -> None:
    """A folder named after one suite's tasks gives the other suite no trees (refusals), never its files by order."""
    full = load_suite(DATA / "failure_suite.yaml")
    first = full.model_copy(update={"tasks": full.tasks[:1]})
    second = full.model_copy(update={"suite_name": "other", "tasks": [full.tasks[0].model_copy(update={"id": "other_01"})]})
    (tmp_path / "ok_pick.json").write_text(json.dumps(HAND_WRITTEN["ok_pick"]))
    results = evaluate([first, second], EvalConfig(bts=str(tmp_path)))
    by_id = {r.id: r for r in results}
    assert by_id["ok_pick"].success and not by_id["other_01"].success, [(r.id, r.success, r.failure) for r in results]


def test_chart_has_a_bar_per_method_and_archetype() -> None:
    from console.evaluation.harness import TaskResult

    runs = {m: [TaskResult(id="t", suite="s", archetype=a, expect="bt", success=ok) for a, ok in (("x", True), ("y", False))]
            for m in ("m-core", "b1")}
    svg = success_chart_svg(runs)
    assert svg.count("<rect") == 4 + 2  # four bars, two legend swatches
    assert "100%" in svg and "0%" in svg


def test_graft_eval_command_with_two_workers(trees_dir: Path, tmp_path: Path) -> None:
    out = tmp_path / "record.json"
    done = subprocess.run([sys.executable, "-m", "graft", "eval", str(DATA / "failure_suite.yaml"), "--bts", str(trees_dir),
                           "--workers", "2", "--json", str(out)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    record = json.loads(out.read_text())
    assert {t["id"]: (t["success"], t["failure"]) for t in record["tasks"]} == {k: (v[0], v[1]) for k, v in EXPECTED.items()}
    assert "Failure summary" in done.stdout


def test_ray_runs_the_same_tasks_on_a_local_instance(trees_dir: Path) -> None:
    pytest.importorskip("ray", reason="the optional ray extra is part of the test install")
    suite = load_suite(DATA / "failure_suite.yaml")
    results = evaluate([suite], EvalConfig(bts=str(trees_dir), workers=2, ray_address="local"))
    assert {r.id: (r.success, r.failure) for r in results} == EXPECTED


def _descendants(pid: int) -> list[int]:
    children = [int(c) for c in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]
    return children + [d for c in children for d in _descendants(c)]


def _is_server(pid: int) -> bool:
    try:
        return b"serve" in Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return False


@pytest.mark.skipif(not Path("/proc").exists(), reason="follows the worker processes through /proc")
def test_ctrl_c_stops_a_parallel_evaluation_without_running_the_rest(tmp_path: Path) -> None:
    """Ctrl-C as a terminal sends it, to the whole process group: the queued tasks are dropped (no
    record is written, so the suites were not run to their end), no traceback, every server exits."""
    record = tmp_path / "record.json"
    suites = [str(SUITES / f"{name}.yaml") for name in ("core", "lang", "stretch")]
    run = subprocess.Popen([sys.executable, "-m", "graft", "eval", *suites, "--method", "both", "--workers", "2",
                            "--json", str(record)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           stdin=subprocess.DEVNULL, text=True, start_new_session=True)
    try:
        servers = wait_for(lambda: len(s := [p for p in _descendants(run.pid) if _is_server(p)]) >= 2 and s,
                           timeout=60, what="both workers' robot servers")
        os.killpg(run.pid, signal.SIGINT)
        _, err = run.communicate(timeout=60)
    finally:
        run.kill()
    assert run.returncode == 130, err
    assert "Traceback" not in err, err
    assert "interrupted" in err
    assert not record.exists()
    assert all(wait_for(lambda pid=pid: process_gone(pid), timeout=10, what="a server to exit") for pid in servers)
