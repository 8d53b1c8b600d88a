"""Replay of a crafted or damaged log: each event is checked against the shape of its kind; a bad
line is reported with its number and skipped, and the rest plays, headless and in the console."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from app_helpers import wait_until
from console.app import make_app
from console.log import BadLine, read_log

ROOT = Path(__file__).resolve().parent.parent

GOOD_TREE = {"root": {"type": "action", "name": "go", "action": "navigate", "params": {"target_location": "pantry"}}}
LINES = [
    {"kind": "session_started", "data": {"target": "stdio pyrobosim", "synth": "offline"}},        # 1
    {"kind": "plan", "data": {"tree": [1, 2, 3], "summary": ["go"]}},                               # 2 list for a tree
    {"kind": "attempt_errors", "data": {"n": 1, "errors": "boom"}},                                 # 3 string for errors
    {"kind": "plan", "data": {"tree": GOOD_TREE, "summary": ["go to the pantry"], "notes": [1, 2]}},  # 4 numbers for notes
    "{this line is not JSON",                                                                      # 5 corrupt
    {"kind": "execution_finished", "data": {"status": "SUCCESS", "world_after": "dining"}},         # 6 string for a world
    {"kind": "execution_finished", "data": {"status": "SUCCESS", "world_before": {"robot_room": "a"},
                                            "world_after": {"robot_room": "b", "objects": {"bread": "x"}}}},  # 7
    {"kind": "world", "data": {"state": {"robot_room": "kitchen", "mobile_base": {"sightings": [1, 2]}}}},  # 8 net
    {"kind": "notice", "data": {"message": "after the bad lines"}},                                 # 9
    {"kind": "plan", "data": {"tree": GOOD_TREE, "summary": ["go to the pantry"], "tree_id": "abc"}},  # 10
    {"kind": "session_ended", "data": {}},                                                          # 11
]
SKIPPED = {2: "'plan'", 3: "'attempt_errors'", 4: "'plan'", 5: "not an event", 6: "'execution_finished'",
           7: "'execution_finished'"}


def crafted(path: Path) -> Path:
    with path.open("w", encoding="utf-8") as handle:
        for n, line in enumerate(LINES, 1):
            text = line if isinstance(line, str) else json.dumps({"seq": n, "t": 100.0 + n, **line})
            handle.write(text + "\n")
    return path


def test_every_bad_line_is_named_by_its_number(tmp_path: Path) -> None:
    items = list(read_log(crafted(tmp_path / "log.jsonl")))
    assert [item.line for item in items if isinstance(item, BadLine)] == [5]
    assert len(items) == len(LINES), "a corrupt line in the middle no longer ends the log"


def test_headless_replay_reports_and_skips_each_bad_line(tmp_path: Path) -> None:
    log = crafted(tmp_path / "log.jsonl")
    done = subprocess.run([sys.executable, "-m", "graft", "replay", str(log), "--headless"], capture_output=True,
                          text=True, cwd=ROOT, timeout=60)
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stdout + done.stderr, done.stderr
    for number, what in SKIPPED.items():
        assert f"log line {number} skipped:" in done.stdout, (number, done.stdout)
        line = next(text for text in done.stdout.splitlines() if f"log line {number} skipped:" in text)
        assert what in line, line
    assert "after the bad lines" in done.stdout and "session ended" in done.stdout
    assert "navigate target_location=pantry" in done.stdout, "the good plan after the bad lines is shown"


async def test_the_console_replay_reports_and_skips_each_bad_line(tmp_path: Path) -> None:
    app = make_app(replay=crafted(tmp_path / "log.jsonl"), speed=0)
    async with app.run_test(size=(140, 45)) as pilot:
        await wait_until(pilot, lambda: app.main.finished)
        entries = app.main.event_log.entries
        for number in SKIPPED:
            assert any(f"log line {number} skipped:" in entry for entry in entries), (number, entries)
        assert any("log line 8 could not be shown" in entry for entry in entries), entries
        assert entries[-1] == "session ended" and "after the bad lines" in entries
        assert any("navigate target_location=pantry" in line for line in app.main.bt.lines())
