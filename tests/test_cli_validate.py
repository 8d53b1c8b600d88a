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
                                     "pointer": "/root/params/target_location",
                                     "message": "'pantri' is not a room or location or spawn in this world",
                                     "hint": records[1]["errors"][0]["hint"]}]
    assert [r["robot"] for r in records] == ["pyrobosim"] * 3
    assert "did you mean 'pantry'" in records[1]["errors"][0]["hint"]
    assert records[2]["errors"][0]["code"] == "syntax"


def test_missing_file_exits_two_and_says_so_on_stderr(tmp_path: Path) -> None:
    done = graft("validate", str(EXAMPLE), str(tmp_path / "nope.json"))
    assert done.returncode == 2
    assert "cannot read" in done.stderr and "cannot read" not in done.stdout
    assert "1 valid, 0 invalid, 1 unreadable of 2 file(s)" in done.stdout


def test_unknown_command_is_a_usage_error() -> None:
    done = graft("fly")
    assert done.returncode == 2 and "unknown command 'fly'" in done.stderr and not done.stdout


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
    mixed = graft("validate", str(xml), str(EXAMPLE), "--json")
    assert mixed.returncode == 0, mixed.stdout + mixed.stderr
    assert [(r["robot"], r["valid"]) for r in json.loads(mixed.stdout)] == [("panther", True), ("pyrobosim", True)], \
        "mixed formats: each file goes to the robot that reads its format"


def test_a_directory_is_every_tree_under_it_each_to_its_robot(tmp_path: Path) -> None:
    (tmp_path / "xml").mkdir()
    (tmp_path / "xml" / "react.xml").write_bytes((EXAMPLE.parent.parent / "panther" / "panther_react_03.xml").read_bytes())
    (tmp_path / "fetch.json").write_bytes(EXAMPLE.read_bytes())
    (tmp_path / "notes.txt").write_text("not a tree")
    done = graft("validate", str(tmp_path))
    assert done.returncode == 0, done.stdout + done.stderr
    lines = done.stdout.splitlines()
    assert any("fetch.json" in line and "→ pyrobosim" in line for line in lines), lines
    assert any("react.xml" in line and "→ panther" in line for line in lines), lines
    assert lines[-1] == "2 valid, 0 invalid of 2 file(s), robots panther, pyrobosim"
    empty = tmp_path / "empty"
    empty.mkdir()
    nothing = graft("validate", str(empty))
    assert nothing.returncode == 2 and "no tree files" in nothing.stderr


def test_warnings_are_labelled_and_not_counted_as_errors(tmp_path: Path) -> None:
    """One error and two warnings: "1 error(s)", and each line says which it is."""
    tree = {"root": {"type": "sequence", "memory": True, "children": [
        {"type": "action", "action": "navigate", "params": {"target_loc": "pantri"}},
        {"type": "condition", "key": "seen", "operator": "truthy"}]}}
    path = tmp_path / "warned.json"
    path.write_text(json.dumps(tree))
    done = graft("validate", str(path))
    assert done.returncode == 1
    lines = done.stdout.splitlines()
    assert lines[0].endswith("1 error(s)  2 warning(s)"), lines
    assert [line.split()[0] for line in lines if line.startswith("    ") and not line.startswith("        ")] == \
        ["error", "warning", "warning"], lines
    assert any(line.startswith("    warning renamed_param root/0:") for line in lines)
    assert lines[-1] == "0 valid, 1 invalid of 1 file(s), 2 warning(s), robot pyrobosim"


def test_dash_reads_a_tree_from_stdin_json_or_xml() -> None:
    for text, robot in ((EXAMPLE.read_text(), "pyrobosim"),
                        ((EXAMPLE.parent.parent / "panther" / "panther_nav_01.xml").read_text(), "panther")):
        done = subprocess.run([sys.executable, "-m", "graft", "validate", "-", "--json"], input=text,
                              capture_output=True, text=True, timeout=120)
        assert done.returncode == 0, done.stdout + done.stderr
        (record,) = json.loads(done.stdout)
        assert record["file"] == "<stdin>" and record["robot"] == robot and record["valid"]


def test_xml_problems_name_the_node_and_the_line(tmp_path: Path) -> None:
    path = tmp_path / "bad.xml"
    path.write_text('<root BTCPP_format="4">\n<BehaviorTree ID="M">\n<Sequence>\n<Navigate goal="lab_entrance"/>\n'
                    '<Navigat goal="lab_entrance"/>\n</Sequence>\n</BehaviorTree>\n</root>\n')
    done = graft("validate", str(path))
    assert done.returncode == 1
    assert "error unknown_skill root/1 (line 5): 'Navigat' is not a skill of this robot" in done.stdout
    (record,) = json.loads(graft("validate", str(path), "--json").stdout)
    assert (record["errors"][0]["node"], record["errors"][0]["pointer"]) == ("root/1", "line 5")


def test_a_far_off_name_gets_no_did_you_mean(tmp_path: Path) -> None:
    """'garage' is nothing like any place of the world: the hint lists the places, and guesses none."""
    far, near = tmp_path / "far.json", tmp_path / "near.json"
    far.write_text(json.dumps({"root": {"type": "action", "action": "navigate", "params": {"target_location": "garage"}}}))
    near.write_text(json.dumps({"root": {"type": "action", "action": "navigate", "params": {"target_location": "kichen"}}}))
    records = json.loads(graft("validate", str(far), str(near), "--json").stdout)
    far_hint, near_hint = (r["errors"][0]["hint"] for r in records)
    assert "did you mean" not in far_hint and far_hint.startswith("allowed: ")
    assert near_hint.startswith("did you mean 'kitchen'?")
