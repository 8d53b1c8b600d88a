"""`graft validate` as an operator runs it: a real subprocess, real files, exit codes and --json."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "pyrobosim" / "search_pick_return.json"


def graft(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "graft", *args], capture_output=True, text=True, timeout=120)


def test_valid_file_exits_zero() -> None:
    done = graft("validate", str(EXAMPLE))
    assert done.returncode == 0, done.stderr
    assert "1 valid, 0 invalid" in done.stdout


def test_invalid_file_exits_one_and_json_lists_errors(tmp_path: Path) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"root": {"type": "action", "action": "navigate", "params": {"target_location": "pantri"}}}))
    junk = tmp_path / "junk.json"
    junk.write_bytes(b"\x00\xff not json")
    done = graft("validate", str(EXAMPLE), str(bad), str(junk), "--json")
    assert done.returncode == 1, done.stderr
    records = json.loads(done.stdout)
    assert [r["valid"] for r in records] == [True, False, False]
    assert records[1]["errors"] == [{"code": "unknown_vocabulary", "node": "root",
                                     "message": "'pantri' is not a room or location or spawn in this world",
                                     "hint": records[1]["errors"][0]["hint"]}]
    assert "did you mean 'pantry'" in records[1]["errors"][0]["hint"]
    assert records[2]["errors"][0]["code"] == "syntax"


def test_missing_file_exits_two(tmp_path: Path) -> None:
    done = graft("validate", str(EXAMPLE), str(tmp_path / "nope.json"))
    assert done.returncode == 2
    assert "cannot read" in done.stdout


def test_unknown_command_is_a_usage_error() -> None:
    done = graft("fly")
    assert done.returncode == 2 and "usage: graft" in done.stderr


def test_xml_files_are_checked_against_the_robot_that_reads_xml() -> None:
    """Without --robot, BT.CPP XML goes to the one robot whose contract reads it; --robot still wins."""
    xml = EXAMPLE.parent.parent / "panther" / "panther_react_03.xml"
    done = graft("validate", str(xml))
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.rstrip().endswith("robot panther")
    forced = graft("validate", str(xml), "--robot", "pyrobosim", "--json")
    assert forced.returncode == 1
    messages = [e["message"] for e in json.loads(forced.stdout)[0]["errors"]]
    assert "'Action' is not an action of this tree format" in messages
    mixed = graft("validate", str(xml), str(EXAMPLE))
    assert mixed.stdout.rstrip().endswith("robot pyrobosim"), "mixed formats: the default robot, as before"
