"""The `graft` command as a new user meets it: one argument tree, clear usage errors on stderr,
robots and scenarios checked before anything is spawned, a closed pipe, shell completion.
Real subprocesses; the scenario runs spawn the real Panther server over stdio."""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from graft.cli import build_parser

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "contracts" / "panther" / "scenarios"
COMMANDS = ["tui", "run", "eval", "replay", "serve", "validate"]
PATROL_UNTIL_SEEN = "Patrol between the lab entrance and the east end of the hallway until you see a person, then face them."


def graft(*args: str, env: dict[str, str] | None = None, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "graft", *args], capture_output=True, text=True, timeout=timeout,
                          stdin=subprocess.DEVNULL, env={**os.environ, **(env or {})})


# --- one argument tree ----------------------------------------------------------------------


def test_help_lists_every_command_including_tui() -> None:
    done = graft("--help")
    assert done.returncode == 0, done.stderr
    listed = [line.split()[0] for line in done.stdout.splitlines() if line[:4] == "    " and line[4:5].isalpha()]
    assert listed == COMMANDS, done.stdout


def test_an_unknown_command_says_unknown_command() -> None:
    done = graft("bogus")
    assert done.returncode == 2 and not done.stdout
    assert "unknown command 'bogus'" in done.stderr and "validate" in done.stderr
    assert "did you mean" not in done.stderr
    typo = graft("valdate", "x.json")
    assert typo.returncode == 2 and "did you mean 'validate'?" in typo.stderr


def _actions(parser: argparse.ArgumentParser, path: str = "graft"):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from _actions(sub, f"{path} {name}")
        else:
            yield path, action


def test_every_option_and_argument_has_help_text() -> None:
    missing = [f"{path} {action.option_strings or action.dest}" for path, action in _actions(build_parser())
               if not action.help or action.help == argparse.SUPPRESS]
    assert not missing, missing
    assert {path for path, _ in _actions(build_parser())} == {"graft", *(f"graft {c}" for c in COMMANDS)}


def test_run_help_gives_the_exit_codes_and_the_timeout() -> None:
    done = graft("run", "--help")
    assert done.returncode == 0
    text = done.stdout
    assert "exit codes:" in text
    for code in ("0", "1", "2", "3", "4", "5", "130"):
        assert any(line.split()[:1] == [code] for line in text.splitlines()), code
    assert "default 120" in text and "as fast as it can" in text


@pytest.mark.parametrize("command", [["run", "go to the office"], ["tui"], [], ["eval", "suites/panther.yaml"],
                                     ["serve"], ["validate", "x.json"]],
                         ids=["run", "tui", "bare", "eval", "serve", "validate"])
def test_robot_takes_only_the_known_robots(command: list[str]) -> None:
    done = graft(*command, "--robot", "marsrover")
    assert done.returncode == 2 and not done.stdout
    assert "invalid choice: 'marsrover'" in done.stderr and "panther" in done.stderr and "pyrobosim" in done.stderr


# --- scenarios, checked before a robot is spawned ----------------------------------------------


@pytest.mark.parametrize("command", [["run", "go to the elevator", "--robot", "panther"], ["--robot", "panther"],
                                     ["serve", "--robot", "panther"], ["eval", "suites/panther.yaml"]],
                         ids=["run", "tui", "serve", "eval"])
def test_a_scenario_typo_names_the_known_scenarios(command: list[str]) -> None:
    done = graft(*command, "--scenario", "persn_behind", timeout=60)
    assert done.returncode == 2, done.stdout + done.stderr
    assert "unknown scenario 'persn_behind'; did you mean 'person_behind'?" in done.stderr
    assert "greeter" in done.stderr and "person_in_hallway" in done.stderr
    assert "Connection closed" not in done.stderr + done.stdout


def test_a_robot_without_scenarios_says_so() -> None:
    done = graft("run", "go to the office", "--scenario", "greeter", "--yes")
    assert done.returncode == 2 and "robot pyrobosim has no scenarios" in done.stderr


@pytest.mark.parametrize("command", [["run", "go to the elevator", "--yes", "--json", "--no-log"], ["serve"]],
                         ids=["run", "serve"])
def test_world_given_a_scenario_file_says_so(command: list[str]) -> None:
    done = graft(*command, "--robot", "panther", "--world", str(SCENARIOS / "greeter.yaml"), timeout=60)
    assert done.returncode == 2
    assert "is a scenario, not a world file: choose it with --scenario greeter" in done.stderr
    assert "Connection closed" not in done.stderr + done.stdout


def test_patrol_until_a_person_is_seen_ends_in_success_with_a_visitor(tmp_path: Path) -> None:
    done = graft("run", "--robot", "panther", "--scenario", "person_in_hallway", PATROL_UNTIL_SEEN, "--yes", "--json",
                 "--log", str(tmp_path / "run.jsonl"))
    assert done.returncode == 0, done.stdout + done.stderr
    record = json.loads(done.stdout)
    assert record["result"]["status"] == "SUCCESS", record["result"]
    started = [json.loads(line) for line in (tmp_path / "run.jsonl").read_text().splitlines()][0]
    assert started["kind"] == "session_started" and started["data"]["scenario"] == "person_in_hallway"


def test_the_default_episode_has_a_horizon_and_a_forever_tree_is_marked() -> None:
    """No scenario: nobody ever comes, and the episode still ends (TIMEOUT at 300 s simulated);
    the summary said beforehand that this tree only ends by being stopped."""
    done = graft("run", "--robot", "panther", "Keep patrolling between the lab entrance and the east end of the hallway.",
                 "--yes", "--no-log")
    assert done.returncode == 1, done.stdout + done.stderr
    assert "  note: runs until stopped (or until the scenario's horizon, 300 s)" in done.stdout.splitlines()
    assert "result: TIMEOUT: simulated time limit of 300 s reached (scenario default)" in done.stdout
    guarded = graft("run", "--robot", "panther", "--scenario", "person_in_hallway", PATROL_UNTIL_SEEN, "--no-log")
    assert guarded.returncode == 5 and "The robot will:" in guarded.stdout
    assert "runs until stopped" not in guarded.stdout, "a check in front ends it"


# --- errors on stderr, a closed pipe ------------------------------------------------------------


def test_replay_without_a_log_says_so_on_stderr(tmp_path: Path) -> None:
    done = graft("replay", "--headless", env={"GRAFT_DATA_DIR": str(tmp_path)})
    assert done.returncode == 2 and not done.stdout
    assert "no session log found" in done.stderr
    missing = graft("replay", str(tmp_path / "nope.jsonl"), "--headless")
    assert missing.returncode == 2 and not missing.stdout and "no session log at" in missing.stderr


def test_run_errors_go_to_stderr_without_json() -> None:
    done = graft("run", "Go to the office.", "--yes", "--no-log", "--url", "http://127.0.0.1:9/mcp")
    assert done.returncode == 2
    assert "error: " in done.stderr and "could not connect" in done.stderr
    assert "error" not in done.stdout


def test_a_closed_stdout_pipe_ends_quietly(tmp_path: Path) -> None:
    """`graft run ... | head -1`: the reader goes away after one line; the run still ends as it
    would have (exit 0, the robot got there) and nothing is said about the pipe."""
    run = subprocess.Popen([sys.executable, "-m", "graft", "run", "--robot", "panther", "--yes", "--no-log",
                            "Visit the lab entrance, the kitchen entrance and the east end of the hallway, in that order."],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
    assert run.stdout is not None and run.stderr is not None
    first = run.stdout.readline()
    run.stdout.close()
    err = run.stderr.read().decode()
    assert run.wait(timeout=120) == 0, err
    assert first.startswith(b"attempt 1: valid")
    assert "BrokenPipeError" not in err and "Traceback" not in err and "Exception ignored" not in err
    validate = subprocess.run(f"{sys.executable} -m graft validate {ROOT / 'examples'} --json | head -c 10",
                              shell=True, capture_output=True, text=True, timeout=120)
    assert validate.stdout == "[\n  {\n    " and not validate.stderr, validate.stderr


# --- eval --bts, completion -------------------------------------------------------------------


def test_eval_bts_labels_its_method_as_scored_trees(tmp_path: Path) -> None:
    record = tmp_path / "record.json"
    done = graft("eval", "suites/panther.yaml", "--bts", "examples/panther", "--json", str(record), timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert json.loads(record.read_text())["method"] == "scored trees"
    assert "scored trees" in done.stdout and "m-core" not in done.stdout
    both = graft("eval", "suites/panther.yaml", "--bts", "examples/panther", "--method", "both")
    assert both.returncode == 2 and "--method applies to synthesized trees" in both.stderr


def test_shell_completion_is_generated_from_the_argument_tree() -> None:
    done = graft("--print-completion", "bash")
    assert done.returncode == 0, done.stderr
    script = done.stdout
    for word in (*COMMANDS, "--scenario", "--tree-nodes-model", "person_in_hallway", "panther"):
        assert word in script, word
    zsh = graft("--print-completion", "zsh")
    assert zsh.returncode == 0 and "person_in_hallway" in zsh.stdout
    dependencies = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    assert any(d.startswith("shtab") for d in dependencies), "a fresh install has the completion generator"


def test_eval_scenario_is_every_plain_tasks_episode_and_refused_for_a_robot_without(tmp_path: Path) -> None:
    suite = tmp_path / "suite.yaml"
    suite.write_text("suite_name: one\nenvironment: panther\ntasks:\n"
                     "  - {id: wait_for_someone, task_prompt: Wait until you see someone., archetype: reactive,\n"
                     "     success: {detected: [person]}}\n")
    trees = tmp_path / "trees"
    trees.mkdir()
    (trees / "wait_for_someone.xml").write_text('<root BTCPP_format="4"><BehaviorTree ID="M">'
                                                '<WaitForDetection class="person"/></BehaviorTree></root>')
    record = tmp_path / "record.json"
    done = graft("eval", str(suite), "--bts", str(trees), "--scenario", "visitor_stays", "--json", str(record))
    assert done.returncode == 0, done.stdout + done.stderr
    data = json.loads(record.read_text())
    assert data["scenario"] == "visitor_stays" and data["tasks"][0]["success"], data["tasks"][0]
    quiet = graft("eval", str(suite), "--bts", str(trees), "--json", str(record))
    assert quiet.returncode == 0 and not json.loads(record.read_text())["tasks"][0]["success"], "nobody comes by default"
    refused = graft("eval", "suites/core.yaml", "--scenario", "greeter")
    assert refused.returncode == 2 and "robot without scenarios" in refused.stderr
