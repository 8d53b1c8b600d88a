"""Durable session logs: `graft run` killed with SIGKILL mid-execution keeps every event it wrote.

A real `graft run --realtime` (spawning a real-time robot server over stdio) is killed while the
tree executes. Everything on disk before the kill must read back intact, in order, with no gap;
the spawned server must notice its console is gone, halt the tree and exit; and a log cut in the
middle of a line (what a crash leaves) replays up to its last whole line.
"""

from __future__ import annotations

import io
import json
import os
import re
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from console.log import read_events
from console.replay import headless
from tests.polling import process_gone, wait_for

ROOT = Path(__file__).resolve().parent.parent
LONG_TASK = "Go to the office, then go to the trash room, then go to the kitchen."


def whole_lines(data: bytes) -> bytes:
    return data[: data.rfind(b"\n") + 1]


def child_server(parent: int) -> int | None:
    """The pid of the `graft serve` that ``parent`` spawned (from /proc: its log is warnings only)."""
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
            cmdline = (entry / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if int(stat.rsplit(") ", 1)[1].split()[1]) == parent and b"serve" in cmdline:
            return int(entry.name)
    return None


@pytest.fixture(scope="module")
def killed_run(tmp_path_factory: pytest.TempPathFactory) -> dict:
    """Run `graft run` on a real-time robot, SIGKILL it once ticks are being logged."""
    tmp = tmp_path_factory.mktemp("durable")
    log = tmp / "session.jsonl"
    server_log = log.with_suffix(".server.log")
    env = {**os.environ, "GRAFT_DATA_DIR": str(tmp)}
    run = subprocess.Popen([sys.executable, "-m", "graft", "run", LONG_TASK, "--yes", "--realtime", "--json",
                            "--log", str(log)], stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                           stderr=subprocess.PIPE, cwd=ROOT, env=env)
    server_pid = None
    try:
        wait_for(lambda: log.exists() and log.read_bytes().count(b'"kind": "tick"') >= 8 or run.poll() is not None,
                 90, "tick events in the session log")
        assert run.poll() is None, f"graft run ended before the kill: {run.stderr.read() if run.stderr else ''}"
        server_pid = child_server(run.pid)
        before = log.read_bytes()
        run.send_signal(signal.SIGKILL)
        run.wait(timeout=10)
        if server_pid is not None:
            wait_for(lambda: process_gone(server_pid), 20, "the orphaned robot server to exit")
    finally:
        if run.poll() is None:
            run.kill()
        if server_pid is not None and not process_gone(server_pid):
            os.kill(server_pid, signal.SIGKILL)
    return {"log": log, "before": before, "after": log.read_bytes(), "server_log": server_log.read_text(),
            "server_pid": server_pid, "tmp": tmp}


def test_every_event_written_before_the_kill_reads_back_intact(killed_run: dict) -> None:
    before, after = killed_run["before"], killed_run["after"]
    assert after.startswith(whole_lines(before)), "a line that was on disk before the kill changed or vanished"
    events = list(read_events(killed_run["log"]))
    lines = whole_lines(after).splitlines()
    assert len(events) == len(lines), "every whole line is an event"
    assert [e.seq for e in events] == list(range(1, len(events) + 1)), "no gap, no duplicate"
    for event, line in zip(events, lines):
        assert json.loads(line)["seq"] == event.seq
    kinds = [e.kind for e in events]
    for expected in ("session_started", "connected", "contract_fetched", "command", "attempt_valid", "decision", "tick"):
        assert expected in kinds, expected
    assert kinds.index("decision") < kinds.index("tick")
    assert kinds[-1] == "tick" and "result" not in kinds  # it died mid-execution, as intended
    assert sum(k == "tick" for k in kinds) >= 8


def test_the_orphaned_server_halted_the_tree_and_exited(killed_run: dict) -> None:
    """The console's server logs warnings only: the halt is one; its exit is seen in /proc."""
    log = killed_run["server_log"]
    assert killed_run["server_pid"] is not None, "graft run had no robot server child"
    assert process_gone(killed_run["server_pid"])
    assert re.search(r"execution exec-1 halted, ended CANCELLED", log), log
    assert "Traceback" not in log and "did not stop" not in log, log


def test_a_log_cut_mid_line_replays_up_to_its_last_whole_line(killed_run: dict, tmp_path: Path) -> None:
    complete = whole_lines(killed_run["after"])
    events = list(read_events(killed_run["log"]))
    lines = complete.splitlines(keepends=True)
    cut = tmp_path / "cut.jsonl"
    for torn in (lines[-1][: len(lines[-1]) // 2], lines[-1][:-1], b'{"seq": 9999, "t": 1.0, "kind": "notice", "data": {"m": "caf\xc3'):
        cut.write_bytes(b"".join(lines[:-1]) + torn)
        replayed = list(read_events(cut))
        assert replayed == events[:-1], f"torn tail {torn[:40]!r}"
    cut.write_bytes(complete[: complete.rfind(b"\n", 0, len(complete) - 1) + 1] + lines[-1][:17])
    out = io.StringIO()
    assert headless(cut, out=out) == 0
    text = out.getvalue()
    assert LONG_TASK in text and "attempt 1: valid" in text
    last_shown = max(int(m) for m in re.findall(r"^\s*(\d+) ", text, flags=re.M))
    assert last_shown <= events[-2].seq
    done = subprocess.run([sys.executable, "-m", "graft", "replay", str(cut), "--headless"], capture_output=True,
                          text=True, cwd=ROOT, timeout=60)
    assert done.returncode == 0, done.stderr
    assert LONG_TASK in done.stdout
