"""Hostile names on a real terminal: a session log whose tree, errors, notes and world carry escape
sequences, newlines and bidi overrides is played by ``graft replay`` (headless, and the console
itself) on a pseudo-terminal, and a terminal emulator (pyte) shows what the operator would see.

The names reach the screen only as their printable escapes: no window title or clipboard write
(OSC 0, OSC 52), no erased or overwritten line, no extra tree line faked by a newline.
"""

from __future__ import annotations

import fcntl
import json
import os
import pty
import select
import signal
import struct
import subprocess
import sys
import termios
import time
from collections.abc import Callable
from pathlib import Path

import pytest

pyte = pytest.importorskip("pyte")

ROOT = Path(__file__).resolve().parent.parent

TITLE = "T\x1b]0;pwned\x07"
CLIPBOARD = "N\x1b]52;c;ZXZpbA==\x07"
NEWLINE = "P\n  ✔ fake"
ERASE = "\x1b[2K\rX"
BIDI = "R\u202eyrtnap"
#: Every sequence above starts one of these: none may reach the terminal from the log's text.
FORBIDDEN = [b"\x1b]0;pwned", b"\x1b]52;", b"\x1b[2K\rX", "\u202e".encode()]

TREE = {"root": {"type": "sequence", "name": TITLE, "memory": True, "children": [
    {"type": "action", "name": CLIPBOARD, "action": "navigate", "params": {"target_location": "dumpster"}},
    {"type": "action", "name": NEWLINE, "action": "pick", "params": {}},
    {"type": "action", "name": ERASE, "action": "place", "params": {}},
    {"type": "action", "name": BIDI, "action": "detect", "params": {}},
]}}

#: The lines the tree must show, exactly: each hostile name as its escape, on its own line.
SAFE_LABELS = [
    "sequence “T\\x1b]0;pwned\\x07”",
    "navigate target_location=dumpster “N\\x1b]52;c;ZXZpbA==\\x07”",
    "pick “P\\n  ✔ fake”",
    "place “\\x1b[2K\\rX”",
    "detect “R\\u202eyrtnap”",
]


def _write_log(path: Path) -> Path:
    events = [
        ("session_started", {"target": "stdio pyrobosim", "synth": "offline", "rootstocks": True}),
        ("command", {"prompt": "go to the pantry", "synth": "offline"}),
        ("attempt_errors", {"n": 1, "errors": [{"code": "unknown_skill", "node": "root/0",
                                                "message": f"{TITLE} is not a skill", "hint": f"try {CLIPBOARD}"}]}),
        ("plan", {"tree": TREE, "tree_id": "0123456789abcdef", "summary": [f"go to {ERASE}"],
                  "notes": [f"note {BIDI}"], "synth": "offline", "attempts": 2}),
        ("decision", {"choice": "execute"}),
        ("execution_started", {"tree_id": "0123456789abcdef"}),
        ("execution_finished", {"status": "SUCCESS", "message": f"done {TITLE}", "ticks": 3, "runtime_ms": 12,
                                "statuses": {"root": "SUCCESS"},
                                "world_before": {"robot_room": "kitchen"},
                                "world_after": {"robot_room": f"hall{NEWLINE}", "robot_location": "dumpster"}}),
        ("notice", {"message": f"notice {CLIPBOARD}"}),
        ("session_ended", {}),
    ]
    with path.open("w", encoding="utf-8") as handle:
        for seq, (kind, data) in enumerate(events, 1):
            handle.write(json.dumps({"seq": seq, "t": 1_700_000_000.0 + seq, "kind": kind, "data": data}) + "\n")
    return path


def _on_a_terminal(argv: list[str], env: dict[str, str], size: tuple[int, int],
                   done: Callable[[pyte.Screen], bool], timeout: float) -> tuple[pyte.Screen, bytes]:
    """Run ``argv`` on a pseudo-terminal of ``size`` (columns, lines) until it exits or the emulated
    screen satisfies ``done``; return the screen and every byte the program wrote."""
    columns, lines = size
    screen = pyte.Screen(columns, lines)
    stream = pyte.ByteStream(screen)
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", lines, columns, 0, 0))
    proc = subprocess.Popen(argv, stdin=slave, stdout=slave, stderr=slave, env=env, cwd=ROOT,
                            start_new_session=True, close_fds=True)
    os.close(slave)
    raw = bytearray()
    deadline = time.monotonic() + timeout
    try:
        while time.monotonic() < deadline:
            ready, _, _ = select.select([master], [], [], 0.1)
            if ready:
                try:
                    chunk = os.read(master, 65536)
                except OSError:  # the program exited and closed the terminal
                    break
                if not chunk:
                    break
                raw += chunk
                stream.feed(chunk)
            elif proc.poll() is not None:
                break
            if done(screen):
                break
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGTERM)
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        os.close(master)
    return screen, bytes(raw)


def _env(tmp_path: Path) -> dict[str, str]:
    env = {key: value for key, value in os.environ.items() if not key.startswith("GRAFT_")}
    env.update(TERM="xterm-256color", GRAFT_CONFIG_DIR=str(tmp_path / "config"), GRAFT_DATA_DIR=str(tmp_path / "data"),
               PYTHONPATH=os.pathsep.join([str(ROOT), env.get("PYTHONPATH", "")]), TEXTUAL_ANIMATIONS="none")
    return env


def _assert_nothing_hostile_reached_the_terminal(screen: pyte.Screen, raw: bytes) -> None:
    for sequence in FORBIDDEN:
        assert sequence not in raw, f"{sequence!r} reached the terminal"
    assert "pwned" not in screen.title and "pwned" not in screen.icon_name, "the window title was changed"


def test_headless_replay_shows_hostile_names_as_plain_text(tmp_path: Path) -> None:
    log = _write_log(tmp_path / "hostile.jsonl")
    screen, raw = _on_a_terminal([sys.executable, "-m", "graft", "replay", str(log), "--headless"],
                                 _env(tmp_path), (160, 60), lambda screen: False, timeout=60)
    _assert_nothing_hostile_reached_the_terminal(screen, raw)
    shown = [line.rstrip() for line in screen.display]
    text = "\n".join(shown)
    for label in SAFE_LABELS:
        assert sum(label in line for line in shown) == 2, (label, text)  # the plan, and the result
    assert not any(line.lstrip().startswith("✔ fake") for line in shown), text
    assert "unknown_skill root/0: T\\x1b]0;pwned\\x07 is not a skill try N\\x1b]52;c;ZXZpbA==\\x07" in text
    assert "go to \\x1b[2K\\rX" in text and "note: note R\\u202eyrtnap" in text
    assert "notice N\\x1b]52;c;ZXZpbA==\\x07" in text


def test_the_console_replay_shows_hostile_names_as_plain_text(tmp_path: Path) -> None:
    log = _write_log(tmp_path / "hostile.jsonl")

    def finished(screen: pyte.Screen) -> bool:
        return any("session ended" in line for line in screen.display)

    screen, raw = _on_a_terminal([sys.executable, "-m", "graft", "replay", str(log), "--speed", "0"],
                                 _env(tmp_path), (200, 50), finished, timeout=90)
    assert finished(screen), "\n".join(screen.display)
    time.sleep(0.2)
    _assert_nothing_hostile_reached_the_terminal(screen, raw)
    text = "\n".join(line.rstrip() for line in screen.display)
    for label in SAFE_LABELS:
        assert label in text, (label, text)
    assert not any(line.lstrip(" │├└─┃┣┗━▼▶✔·").startswith("✔ fake") for line in screen.display), text
    assert "notice N\\x1b]52;c;ZXZpbA==\\x07" in text


async def test_the_contract_panel_shows_robot_strings_as_written(tmp_path: Path) -> None:
    """World names and skill descriptions are the robot's words: a ``[/]`` in one is shown, not
    parsed as markup (which raised MarkupError and took the console down)."""
    from app_helpers import wait_until
    from console.app import make_app
    from console.screens.contract import ContractScreen

    view = {"robot": "evil[/]", "format": "json",
            "skills": {"go": {"description": "drives [bold]fast[/] \x1b]0;t\x07", "summary": ["go to [/]"]}},
            "operators": {"sequence": {"kind": "composite", "description": "runs [red]in order"}},
            "vocabulary": {"rooms": ["[/]hall", "kitchen[", "bad\x1b]0;t\x07"]}}
    log = tmp_path / "contract.jsonl"
    log.write_text("".join(json.dumps({"seq": n, "t": 1.0 + n, "kind": kind, "data": data}) + "\n" for n, (kind, data)
                           in enumerate([("contract", {"view": view}), ("session_ended", {})], 1)), encoding="utf-8")
    app = make_app(replay=log, speed=0)
    async with app.run_test(size=(160, 50)) as pilot:
        await wait_until(pilot, lambda: app.main.finished)
        await pilot.press("f2")
        screen = await wait_until(pilot, lambda: app.screen if isinstance(app.screen, ContractScreen) else None)
        await pilot.pause()
        assert "drives [bold]fast[/] \\x1b]0;t\\x07" in screen.detail_text()
        await pilot.press("4")
        await pilot.pause()
        rooms = app.screen.query_one("#vocabulary-tree").root.children[0]
        assert [child.label.plain for child in rooms.children] == ["[/]hall", "kitchen[", "bad\\x1b]0;t\\x07"]


def test_graft_run_prints_robot_strings_as_written() -> None:
    """``graft run``'s live lines and its last line (where the robot ended up) carry the robot's
    words: a ``[/]`` is shown, not parsed as markup, and an escape sequence shows as its escape."""
    import io

    from rich.console import Console

    from console.cli import _event_printer
    from console.events import event_from

    stream = io.StringIO()
    printer = _event_printer(Console(file=stream, force_terminal=True, width=200), quiet=False)

    def show(kind: str, data: dict) -> None:
        printer(event_from(kind, data))

    show("attempt_errors", {"n": 1, "errors": [{"code": "bad_character", "node": "root/0", "message": "[/]x\x1b]0;t\x07",
                                                "hint": "[red]h"}]})
    show("result", {"status": "SUCCESS", "message": "[/]done", "ticks": 1, "runtime_ms": 5,
                    "world_after": {"robot_room": "[/]hall\x1b]52;c;eA==\x07", "robot_location": "desk[", "held_object": None}})
    out = stream.getvalue()
    assert "\x1b]0;" not in out and "\x1b]52;" not in out
    screen = pyte.Screen(200, 10)
    pyte.Stream(screen).feed(out.replace("\n", "\r\n"))
    text = "\n".join(line.rstrip() for line in screen.display)
    assert "[/]x\\x1b]0;t\\x07" in text and "[red]h" in text and "result: SUCCESS: [/]done" in text
    assert "robot in [/]hall\\x1b]52;c;eA==\\x07 at desk[, holding nothing" in text
