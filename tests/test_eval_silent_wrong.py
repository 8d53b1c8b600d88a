"""graft eval: silent wrongs listed first, a suite's environment picks its robot, the intent check.

Harness level and through the command, with the real robot servers: a suite written for the
Panther runs on the Panther without ``--robot`` (before, it silently ran on PyRoboSim), a
contradicting ``--robot`` is an error, and suites of two robots in one call each run on their own.
"""

from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from rich.console import Console

from console.evaluation.harness import EvalConfig, dump_json, evaluate, is_silent_wrong
from console.evaluation.report import COLUMNS, failure_rows, print_report, write_markdown
from console.evaluation.suite import load_suite
from tests.trees import act, pick_from, seq, tree


def write_suite(folder: Path, name: str, environment: str | None, tasks: list[dict]) -> Path:
    data = {"suite_name": name, "runtime": {"timeout_s": 30}, "tasks": tasks}
    if environment:
        data["environment"] = environment
    path = folder / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


PANTHER_TASK = {"id": "tiny_drive", "task_prompt": "Roll over to the elevator.", "archetype": "navigation",
                "world": {"scenario": "quiet"}, "success": {"visited_in_order": ["elevator"], "ended_at": "elevator"}}
PANTHER_TREE = ('<root BTCPP_format="4" main_tree_to_execute="MainTree"><BehaviorTree ID="MainTree">'
                '<Navigate goal="elevator"/></BehaviorTree></root>')
ARM_TASK = {"id": "tiny_fetch", "task_prompt": "Get the bread out of the pantry.", "archetype": "fetch",
            "success": {"must_hold_category": "bread"}}


@pytest.fixture(scope="module")
def trees(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("trees")
    (folder / "tiny_drive.xml").write_text(PANTHER_TREE)
    (folder / "tiny_fetch.json").write_text(json.dumps(tree(pick_from("pantry", "bread"))))
    return folder


def graft_eval(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "graft", "eval", *args], capture_output=True, text=True, timeout=300,
                          stdin=subprocess.DEVNULL)


def test_a_panther_suite_runs_on_the_panther_without_robot(trees: Path, tmp_path: Path) -> None:
    suite = write_suite(tmp_path, "tiny_panther", "panther", [PANTHER_TASK])
    record = tmp_path / "record.json"
    done = graft_eval(str(suite), "--bts", str(trees), "--json", str(record))
    assert done.returncode == 0, done.stdout + done.stderr
    data = json.loads(record.read_text())
    assert data["robots"] == {"tiny_panther": "panther"}
    (task,) = data["tasks"]
    assert task["robot"] == "panther" and task["success"] and task["valid_at_1"], task


def test_a_robot_that_contradicts_the_environment_is_an_error(trees: Path, tmp_path: Path) -> None:
    suite = write_suite(tmp_path, "tiny_panther", "panther", [PANTHER_TASK])
    done = graft_eval(str(suite), "--bts", str(trees), "--robot", "pyrobosim")
    assert done.returncode == 2, done.stdout + done.stderr
    assert "written for the panther robot (environment: panther)" in done.stderr, "a usage error, on stderr"
    assert "--robot pyrobosim" in done.stderr and "Traceback" not in done.stderr and not done.stdout
    with pytest.raises(ValueError, match="environment: panther"):
        evaluate([load_suite(suite)], EvalConfig(robot="pyrobosim", bts=str(trees)))


def test_suites_of_two_robots_each_run_on_their_own(trees: Path, tmp_path: Path) -> None:
    arm = write_suite(tmp_path, "tiny_arm", None, [ARM_TASK])  # no environment: the PyRoboSim robot
    base = write_suite(tmp_path, "tiny_panther", "panther", [PANTHER_TASK])
    results = evaluate([load_suite(arm), load_suite(base)], EvalConfig(bts=str(trees)))
    assert [(r.id, r.robot, r.success) for r in results] == [("tiny_fetch", "pyrobosim", True),
                                                             ("tiny_drive", "panther", True)]
    with pytest.raises(ValueError, match="one robot's world"):
        evaluate([load_suite(arm), load_suite(base)], EvalConfig(bts=str(trees), world="some_world.yaml"))


SILENT_TASKS = [
    {"id": "fine", "task_prompt": "Get the bread out of the pantry.", "success": {"must_hold_category": "bread"}},
    {"id": "ran_but_wrong", "task_prompt": "Go to the office.", "success": {"robot_at": "office"}},
    {"id": "failed_loudly", "task_prompt": "Get the soda.", "success": {"must_hold_category": "soda"}},
    {"id": "ran_instead_of_refusing", "task_prompt": "Juggle three oranges.", "expect": "refusal"},
]
SILENT_TREES = {
    "fine": tree(pick_from("pantry", "bread")),
    "ran_but_wrong": tree(act("navigate", target_location="kitchen")),  # SUCCESS, wrong room
    "failed_loudly": tree(seq(act("detect", object="soda"), act("pick", object="soda"))),  # FAILURE: not at a spawn
    "ran_instead_of_refusing": tree(act("navigate", target_location="dining")),
}


@pytest.fixture(scope="module")
def silent(tmp_path_factory) -> tuple[list, object, EvalConfig]:
    folder = tmp_path_factory.mktemp("silent")
    for task_id, doc in SILENT_TREES.items():
        (folder / f"{task_id}.json").write_text(json.dumps(doc))
    suite = load_suite(write_suite(folder, "silent", "pyrobosim", SILENT_TASKS))
    config = EvalConfig(bts=str(folder))
    return evaluate([suite], config), suite, config


def test_silent_wrong_is_counted_across_the_paper_s_classes(silent) -> None:
    results, _, _ = silent
    by_id = {r.id: r for r in results}
    assert {r.id: (r.failure, r.silent_wrong) for r in results} == {
        "fine": (None, False), "ran_but_wrong": ("goal_mismatch", True), "failed_loudly": ("runtime_failure", False),
        "ran_instead_of_refusing": ("not_refused", True)}
    assert by_id["ran_but_wrong"].exec_status == "SUCCESS"
    assert not is_silent_wrong("not_refused", None), "an out-of-contract task whose tree never ran is not silent"


def test_the_record_the_table_and_the_report_list_silent_wrongs_first(silent, tmp_path: Path) -> None:
    results, suite, config = silent
    record = dump_json(results, [suite], config)
    assert list(record)[0] == "silent_wrong" and record["silent_wrong"] == 2
    assert record["silent_wrong_by_suite"] == {"silent": 2}
    assert COLUMNS[0] == "silent_wrong" and failure_rows({"files": results})[0][:3] == ["files", "silent", "2/4"]
    out = io.StringIO()
    print_report({"files": results}, Console(file=out, width=200))
    printed = out.getvalue()
    assert "Silent wrong: 2" in printed and printed.index("Silent wrong") < printed.index("Valid@1 and Success")
    assert printed.index("ran_but_wrong") < printed.index("Valid@1 and Success")
    report = tmp_path / "report.md"
    write_markdown({"files": results}, report)
    markdown = report.read_text()
    assert markdown.index("**Silent wrong: 2**") < markdown.index("| method | suite | N |")
    assert "| method | suite | silent_wrong | never_valid |" in markdown
    failed = markdown.split("## Failed tasks", 1)[1]
    assert failed.index("silent_wrong: goal_mismatch") < failed.index("runtime_failure")


def test_the_intent_check_refuses_a_tree_that_misses_the_place(tmp_path: Path) -> None:
    task = {"id": "to_the_desk", "task_prompt": "Take the bread from the pantry and put it on the desk.",
            "success": {"must_place_category_at": {"category": "bread", "location": "desk"}}}
    (tmp_path / "to_the_desk.json").write_text(json.dumps(tree(seq(pick_from("pantry", "bread"),
                                                                    act("navigate", target_location="table"),
                                                                    act("place")))))
    suite = load_suite(write_suite(tmp_path, "desk", "pyrobosim", [task]))
    (unchecked,) = evaluate([suite], EvalConfig(bts=str(tmp_path)))  # files are not cross-checked by default
    assert (unchecked.failure, unchecked.silent_wrong, unchecked.cross_checked) == ("goal_mismatch", True, None)
    (checked,) = evaluate([suite], EvalConfig(bts=str(tmp_path), intent_check=True))
    assert (checked.failure, checked.silent_wrong, checked.refused) == ("wrongly_refused", False, True)
    assert checked.cross_checked and checked.intent == ["the command names 'desk', but the tree never goes there"]
    assert "the tree does not do what was asked" in (checked.reason or "")
