"""A session log that cannot be written never stops the display or the run.

Where the log cannot be created at all, that is the operator's choice of place to fix: a usage
error (exit 2) naming the path and the override. A disk that fills up (``/dev/full`` answers every
write with ENOSPC) is said once, and the run goes on to its own result and exit code.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from app_helpers import console_settings, ready, wait_until
from console.app import make_app
from console.events import Tick
from console.log import LogUnwritable, SessionLog

ROOT = Path(__file__).resolve().parent.parent
FULL = Path("/dev/full")
needs_dev_full = pytest.mark.skipif(not FULL.exists(), reason="needs /dev/full")


def graft(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "graft", *args], capture_output=True, text=True, timeout=120,
                          stdin=subprocess.DEVNULL, cwd=ROOT, env={**os.environ, **(env or {})})


def test_an_unwritable_data_dir_is_a_usage_error_naming_the_path(tmp_path: Path) -> None:
    blocker = tmp_path / "not-a-dir"
    blocker.write_text("a file where the data directory should be")
    done = graft("run", "go to the pantry", "--yes", env={"GRAFT_DATA_DIR": str(blocker)})
    assert done.returncode == 2, done.stderr
    assert "Traceback" not in done.stderr
    assert f"cannot write the session log {blocker}/sessions/" in done.stderr
    assert "--log FILE" in done.stderr and "--no-log" in done.stderr


def test_the_console_with_an_unwritable_data_dir_is_a_usage_error(tmp_path: Path) -> None:
    blocker = tmp_path / "not-a-dir"
    blocker.write_text("")
    done = graft("tui", env={"GRAFT_DATA_DIR": str(blocker), "GRAFT_CONFIG_DIR": str(tmp_path / "config")})
    assert done.returncode == 2, done.stderr
    assert "Traceback" not in done.stderr and f"cannot write the session log {blocker}/sessions/" in done.stderr


def full_disk(tmp_path: Path) -> Path:
    """A log path on a full disk: every write fails with ENOSPC (the server's log beside it is fine)."""
    path = tmp_path / "session.jsonl"
    path.symlink_to(FULL)
    return path


@needs_dev_full
def test_a_full_disk_is_said_once_and_the_run_ends_with_its_own_code(tmp_path: Path) -> None:
    log = full_disk(tmp_path)
    done = graft("run", "go to the pantry", "--yes", "--log", str(log))
    assert "Traceback" not in done.stderr and "progress callback raised" not in done.stderr, done.stderr
    assert done.returncode == 0, (done.stdout, done.stderr)
    assert done.stderr.count("cannot be written") == 1, done.stderr
    assert f"the session log {log} cannot be written (No space left on device)" in done.stderr
    assert "result: SUCCESS" in done.stdout, done.stdout


@needs_dev_full
def test_a_failed_write_stops_the_log_without_raising(tmp_path: Path) -> None:
    failures: list[OSError] = []
    log = SessionLog(FULL, on_failure=failures.append)
    for n in range(3):
        assert log.append(Tick(tick=n)).seq == n + 1
    log.close()
    assert len(failures) == 1 and log.failure is failures[0]
    (tmp_path / "file").write_text("")
    with pytest.raises(LogUnwritable, match="cannot write the session log"):
        SessionLog(tmp_path / "file" / "log.jsonl")


@needs_dev_full
async def test_the_console_says_once_that_its_log_failed_and_carries_on(tmp_path: Path) -> None:
    app = make_app(settings=console_settings(), log_path=full_disk(tmp_path), remember=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await ready(pilot)
        await wait_until(pilot, lambda: any("session.jsonl cannot be written" in line
                                            for line in app.main.event_log.entries))
        entries = app.main.event_log.entries
        assert sum("cannot be written" in line and "session log" in line for line in entries) == 1, entries
        assert app.session is not None and app.ready.is_set(), "the session goes on"
