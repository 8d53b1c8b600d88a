"""`graft run` as an operator runs it: a real process spawning the real robot server over stdio."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from console.log import read_events

PICK_AND_RETURN = "Search pantry, then fridge for bread. If found, pick it up and return to dining."


def graft_run(*args: str, log: Path | None = None) -> tuple[int, dict]:
    command = [sys.executable, "-m", "graft", "run", *args, "--json"]
    command += ["--log", str(log)] if log else ["--no-log"]
    done = subprocess.run(command, capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    return done.returncode, json.loads(done.stdout)


@pytest.mark.parametrize("flags", [[], ["--no-rootstocks"]], ids=["m-core", "b1"])
def test_pick_and_return_ends_in_dining_holding_bread(flags: list[str], tmp_path: Path) -> None:
    code, record = graft_run(PICK_AND_RETURN, "--yes", *flags, log=tmp_path / "session.jsonl")
    assert code == 0, record
    assert record["outcome"] == "executed" and record["synth"] == "offline" and record["attempts"] == 1
    assert record["result"]["status"] == "SUCCESS"
    assert record["world_after"]["robot_room"] == "dining" and record["world_after"]["holding"] == "bread"
    tree_text = json.dumps(record["tree"])
    assert ("search for bread" in tree_text) and ("selector" in tree_text)
    kinds = [event.kind for event in read_events(tmp_path / "session.jsonl")]
    for expected in ("session_started", "connected", "contract_fetched", "command", "attempt_submitted",
                     "attempt_valid", "decision", "tick", "result"):
        assert expected in kinds, expected
    assert kinds.index("decision") < kinds.index("tick")


def test_out_of_contract_prompt_is_refused_with_its_reason() -> None:
    code, record = graft_run("Please sing happy birthday to the guests.", "--yes")
    assert code == 3
    assert record["outcome"] == "refused" and record["attempts"] == 0
    assert "sing" in record["reason"] or "speak" in record["reason"]
    assert record["result"] is None


def test_without_a_terminal_or_yes_nothing_moves(tmp_path: Path) -> None:
    code, record = graft_run("Go to the office.", log=tmp_path / "session.jsonl")
    assert code == 5 and record["outcome"] == "declined"
    events = list(read_events(tmp_path / "session.jsonl"))
    assert [e.data["decision"] for e in events if e.kind == "decision"] == ["cancel"]
    assert not [e for e in events if e.kind in ("tick", "result")]


def test_unreachable_robot_is_a_clear_error() -> None:
    code, record = graft_run("Go to the office.", "--yes", "--url", "http://127.0.0.1:9/mcp")
    assert code == 2 and record["outcome"] == "error"
    assert "could not connect" in record["reason"]
