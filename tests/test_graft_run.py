"""`graft run` as an operator runs it: a real process spawning the real robot server over stdio."""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from rich.console import Console

from console.cli import _event_printer, robot_whereabouts
from console.log import read_events
from console.events import event_from
from console.replay import describe_event, headless
from polling import process_gone, wait_for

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
                     "attempt_valid", "decision", "tick", "execution_finished"):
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
    assert [e.data["choice"] for e in events if e.kind == "decision"] == ["cancel"]
    assert not [e for e in events if e.kind in ("tick", "execution_finished")]


def test_unreachable_robot_is_a_clear_error() -> None:
    code, record = graft_run("Go to the office.", "--yes", "--url", "http://127.0.0.1:9/mcp")
    assert code == 2 and record["outcome"] == "error"
    assert "could not connect" in record["reason"]


def _children(pid: int) -> list[int]:
    return [int(c) for c in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]


@pytest.mark.skipif(not Path("/proc").exists(), reason="finds the spawned server through /proc")
def test_ctrl_c_while_the_robot_moves_stops_it_and_says_how_it_ended(tmp_path: Path) -> None:
    """A tree that never ends on its own (spin until a person shows up, and none will) is
    interrupted as an operator would: SIGINT. The robot is stopped, the record says so, no traceback.
    In real time: the default episode's 300 s horizon would otherwise end it within a few seconds."""
    log = tmp_path / "session.jsonl"
    run = subprocess.Popen([sys.executable, "-m", "graft", "run", "--robot", "panther", "--yes", "--json", "--realtime",
                            "--log", str(log), "Spin until you see a person, then face them while they stay."],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, text=True)
    try:
        wait_for(lambda: any(e.kind == "tick" for e in read_events(log)) if log.exists() else False,
                 timeout=60, what="the tree to start ticking")
        servers = _children(run.pid)
        run.send_signal(signal.SIGINT)
        out, err = run.communicate(timeout=30)
    finally:
        run.kill()
    assert run.returncode == 130, err
    assert "Traceback" not in err, err
    record = json.loads(out)
    assert record["outcome"] == "interrupted"
    assert record["result"]["status"] == "CANCELLED" and record["result"]["ticks"] > 0
    kinds = [e.kind for e in read_events(log)]
    assert kinds.index("cancel_requested") < kinds.index("execution_finished")
    assert servers and all(wait_for(lambda pid=pid: process_gone(pid), timeout=10, what="the server to exit") for pid in servers)


def test_the_live_output_speaks_the_words_of_the_event_log(tmp_path: Path) -> None:
    """Without --json, `graft run` prints what the console's event log says of the same events."""
    log = tmp_path / "session.jsonl"
    done = subprocess.run([sys.executable, "-m", "graft", "run", PICK_AND_RETURN, "--yes", "--log", str(log)],
                          capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    events = list(read_events(log))
    valid = next(e for e in events if e.kind == "attempt_valid")
    result = next(e for e in events if e.kind == "execution_finished")
    assert describe_event(valid.typed()) in lines
    assert describe_event(result.typed()) in lines
    assert str(describe_event(result.typed())).startswith("result: SUCCESS: ")
    assert "The robot will:" in lines and "robot in dining, holding bread0" in lines
    ticks = [line for line in lines if line.startswith("  tick ")]
    assert ticks and ticks[0].startswith("  tick 1: ") and "root=RUNNING" in ticks[0]
    assert ticks[-1].startswith("  tick ") and "root=SUCCESS" in ticks[-1]
    replayed = io.StringIO()  # and the log of a graft run replays in the same words
    assert headless(log, out=replayed) == 0
    for expected in ("» " + PICK_AND_RETURN, describe_event(valid.typed()), "operator: Execute",
                     describe_event(result.typed()), "holding: bread0 (bread)", "changed: holding nothing → bread0"):
        assert expected in replayed.getvalue(), expected


def printed(events: list[tuple[str, dict]], quiet: bool = False) -> list[str]:
    """What the printer prints of these events, given as a log holds them (old names included)."""
    out = Console(file=io.StringIO(), width=200, highlight=False, soft_wrap=True, force_terminal=False)
    show = _event_printer(out, quiet)
    for kind, data in events:
        show(event_from(kind, data))
    return out.file.getvalue().splitlines()


def test_the_printer_adds_the_hints_of_a_rejected_attempt() -> None:
    errors = [{"code": "unknown_vocabulary", "node": "root/0", "message": "'pantri' is not a location",
               "hint": "did you mean 'pantry'?"},
              {"code": "missing_param", "node": "root/1", "message": "detect needs 'object'", "hint": "add object"},
              {"code": "bad_type", "node": "root/2", "message": "not a string"}]
    assert printed([("attempt_errors", {"n": 1, "errors": errors})]) == [
        "attempt 1: rejected, 3 errors: unknown_vocabulary root/0: 'pantri' is not a location (+2 more) "
        "did you mean 'pantry'?",
        "    missing_param root/1: detect needs 'object' add object",
        "    bad_type root/2: not a string",
    ]
    many = [{"code": "bad_value", "node": f"root/{i}", "message": "no"} for i in range(12)]
    lines = printed([("attempt_errors", {"n": 2, "errors": many})])
    assert lines[0] == "attempt 2: rejected, 12 errors: bad_value root/0: no (+11 more)"
    assert lines[1:] == [f"    bad_value root/{i}: no" for i in range(1, 8)], "eight errors at most"


def test_the_printer_shows_what_changed_and_how_it_ended() -> None:
    tree_id = "0123456789abcdef" * 4
    lines = printed([
        ("command", {"prompt": "go", "synth": "offline"}),  # in the log only
        ("attempt_valid", {"n": 1, "tree_id": tree_id}),
        ("decision", {"decision": "execute", "tree_id": tree_id}),
        ("tick", {"tick": 1, "statuses": {"root/0": "RUNNING", "root/1": "IDLE", "root": "RUNNING"}}),
        ("tick", {"tick": 2, "statuses": {"root/0": "RUNNING", "root/1": "IDLE", "root": "RUNNING"}}),
        ("tick", {"tick": 3, "statuses": {"root/0": "SUCCESS", "root/1": "RUNNING", "root": "RUNNING"}}),
        ("disconnected", {"target": "stdio (pyrobosim)"}),
        ("reconnected", {"target": "stdio (pyrobosim)", "attempt": 1}),
        ("result", {"status": "FAILURE", "message": "pick failed", "ticks": 4, "runtime_ms": 1234.5,
                    "world_after": {"robot_room": "kitchen", "robot_location": "table", "held_object": None}}),
    ])
    assert lines == [
        "attempt 1: valid, tree_id 0123456789ab",
        "  tick 1: root/0=RUNNING, root=RUNNING",
        "  tick 3: root/0=SUCCESS, root/1=RUNNING",
        "the robot server dropped (stdio (pyrobosim)); reconnecting…",
        "reconnected to the robot (stdio (pyrobosim))",
        "result: FAILURE: pick failed (4 ticks, 1.2 s)",
        "robot in kitchen at table, holding nothing",
    ]
    assert printed([("attempt_valid", {"n": 1, "tree_id": tree_id})], quiet=True) == []


def test_a_base_between_waypoints_is_placed_by_the_nearest_waypoint_and_its_pose() -> None:
    """Not "somewhere unknown" when the pose is known; a base holds nothing, so it says nothing of holding."""
    world = {"robot_room": None, "robot_location": None, "robot_pose": {"x": 5.114, "y": -0.13, "yaw": 0.09},
             "mobile_base": {"nearest_waypoint": "lab_entrance", "nearest_waypoint_m": 2.93}}
    lines = printed([("result", {"status": "TIMEOUT", "message": "simulated time limit", "ticks": 3, "runtime_ms": 10.0,
                                 "world_after": world})])
    assert lines[-1] == "robot near lab_entrance (2.9 m away) at (5.11, -0.13), heading 0.09 rad"
    assert robot_whereabouts({"robot_location": "elevator", "robot_pose": {"x": 1, "y": 2, "yaw": 0},
                              "mobile_base": {}}) == "robot at elevator"
    assert robot_whereabouts({}) == "robot somewhere unknown, holding nothing"


@pytest.mark.skipif(not hasattr(os, "fork") or sys.platform == "win32", reason="needs a pseudo-terminal")
def test_ctrl_c_at_the_question_declines_and_nothing_moves(tmp_path: Path) -> None:
    """At a terminal, `graft run` asks before anything moves; Ctrl-C there is a no, at once."""
    import pty
    import select

    log = tmp_path / "session.jsonl"
    pid, fd = pty.fork()
    if pid == 0:  # the child: graft run on the pseudo-terminal
        os.execv(sys.executable, [sys.executable, "-m", "graft", "run", "--log", str(log), "Go to the office."])
    seen, deadline = b"", time.monotonic() + 60

    def read_until(marker: bytes | None) -> None:
        nonlocal seen
        while (marker is None or marker not in seen) and time.monotonic() < deadline:
            if not select.select([fd], [], [], 0.5)[0]:
                continue
            try:
                chunk = os.read(fd, 4096)
            except OSError:  # the child has gone: the terminal is closed
                return
            if not chunk:
                return
            seen += chunk

    def exited(within_s: float) -> int | None:
        """The child's wait status once it has gone, reading its output meanwhile; None if it has not."""
        nonlocal deadline
        deadline = time.monotonic() + within_s
        while time.monotonic() < deadline:
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                return status
            read_until_quiet()
        return None

    def read_until_quiet() -> None:
        nonlocal seen
        if select.select([fd], [], [], 0.2)[0]:
            try:
                seen += os.read(fd, 4096)
            except OSError:
                pass

    try:
        read_until(b"[y/N]")
        assert b"[y/N]" in seen, seen.decode(errors="replace")
        os.write(fd, b"\x03")  # Ctrl-C, as the terminal sends it
        status = exited(10)
        if status is None:  # never wait forever: a second press, as an operator would, then give up
            os.write(fd, b"\x03")
            status = exited(10)
        if status is None:
            os.kill(pid, 9)
            os.waitpid(pid, 0)
            pytest.fail("graft run did not end on Ctrl-C at the question: " + seen.decode(errors="replace"))
    finally:
        os.close(fd)
    assert os.waitstatus_to_exitcode(status) == 5, seen.decode(errors="replace")
    assert b"declined: nothing moved" in seen and b"Traceback" not in seen
    kinds = [e.kind for e in read_events(log)]
    assert "decision" in kinds and "tick" not in kinds
