"""Replay: a recorded session log reproduces the live screens, in the console and as text.

One live session (the real robot over stdio, a synthesizer that needs one repair, executed) is
recorded once for the module; every test replays that log without any robot.
"""

from __future__ import annotations

import asyncio
import io
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from app_helpers import PROMPT, TypoSynthesizer, console_settings, ready, wait_until
from console.app import make_app
from console.log import read_events
from console.replay import gaps, headless
from console.screens.confirm import ConfirmScreen
from console.screens.replay import ReplayScreen

SIZE = (120, 40)


@pytest.fixture(scope="module")
def recorded(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, Any]]:
    """Run one live session and keep its log and the screen state it ended with."""
    base = tmp_path_factory.mktemp("recorded")
    saved = {key: os.environ.get(key) for key in ("GRAFT_CONFIG_DIR", "GRAFT_DATA_DIR")}
    os.environ["GRAFT_CONFIG_DIR"] = str(base / "config")
    os.environ["GRAFT_DATA_DIR"] = str(base / "data")

    async def live() -> dict[str, Any]:
        app = make_app(settings=console_settings(), agent=TypoSynthesizer(), remember=False)
        async with app.run_test(size=SIZE) as pilot:
            await ready(pilot)
            app.main.command.focus()
            app.main.command.value = PROMPT
            await pilot.press("enter")
            await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen))
            confirm_state = app.main.state()
            await pilot.press("x")
            await wait_until(pilot, lambda: app.main.attempts.result)
            await pilot.pause(0.2)
            return {"path": app.log_path, "state": app.main.state(), "confirm_state": confirm_state,
                    "entries": list(app.main.event_log.entries)}

    try:
        yield asyncio.run(live())
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


async def test_replay_reproduces_the_live_screens(recorded: dict[str, Any]) -> None:
    app = make_app(replay=recorded["path"], speed=0)
    async with app.run_test(size=SIZE) as pilot:
        screen = app.main
        assert isinstance(screen, ReplayScreen)
        await wait_until(pilot, lambda: screen.finished)
        await pilot.pause()
        assert app.session is None, "replay never talks to a robot"
        assert screen.state() == recorded["state"]
        assert screen.event_log.entries == [*recorded["entries"], "session ended"]
        assert len(app.screen_stack) == 2, "the recorded decision closed the recorded modal"
        assert screen.contract is not None and "navigate" in screen.contract.skills


async def test_replay_pauses_steps_and_shows_the_confirm_modal_as_recorded(recorded: dict[str, Any]) -> None:
    events = list(read_events(recorded["path"]))
    plan_at = next(i for i, e in enumerate(events) if e.kind == "plan")
    app = make_app(replay=recorded["path"], speed=0, paused=True)
    async with app.run_test(size=SIZE) as pilot:
        app_screen = app.main
        assert isinstance(app_screen, ReplayScreen)
        await pilot.pause()  # held at the start: walk up to the plan one event at a time
        start = app_screen.position
        await pilot.press("n")
        await wait_until(pilot, lambda: app_screen.position == start + 1)
        while app_screen.position <= plan_at:
            await pilot.press("n")
            await pilot.pause(0.02)
        modal = await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen) and app.screen)
        assert not modal.interactive
        assert app_screen.state() == recorded["confirm_state"]
        await pilot.press("x")  # the replayed modal does not execute anything
        assert isinstance(app.screen, ConfirmScreen)
        await pilot.press("space")  # resume: the recorded decision closes the modal, the run plays out
        assert not app_screen.paused
        await wait_until(pilot, lambda: app_screen.finished)
        assert app_screen.state() == recorded["state"]
        assert "finished" in app_screen.status.activity


def test_replay_headless_prints_the_session(recorded: dict[str, Any]) -> None:
    out = io.StringIO()
    assert headless(recorded["path"], out=out) == 0
    text = out.getvalue()
    for expected in ("» " + PROMPT, "attempt 1: rejected, 1 error: unknown_vocabulary root/0", "attempt 2: valid",
                     "1. go to pantry", "operator: Execute", "result: SUCCESS", "holding: bread0 (bread)",
                     "changed: holding nothing → bread0"):
        assert expected in text, expected
    rejected = next(line for line in text.splitlines() if "attempt 1: rejected" in line)
    assert "did you mean 'pantry'?" in rejected, "the first error's hint stands on the attempt's line"


def test_graft_replay_command(recorded: dict[str, Any], capsys: pytest.CaptureFixture[str]) -> None:
    from graft.cli import main

    assert main(["replay", str(recorded["path"]), "--headless"]) == 0
    assert "result: SUCCESS" in capsys.readouterr().out
    assert main(["replay", str(Path(recorded["path"]).with_name("missing.jsonl")), "--headless"]) == 2


def test_replay_pacing_caps_long_pauses_and_follows_the_speed(recorded: dict[str, Any]) -> None:
    events = list(read_events(recorded["path"]))
    waits = gaps(events, speed=2.0, max_gap_s=1.0)
    assert waits[0] == 0.0 and all(0 <= w <= 0.5 for w in waits)
    assert gaps(events, speed=1.0) != gaps(events, speed=4.0)
