"""Snapshot tests of the console's main screens, in both themes (pytest-textual-snapshot).

The confirm modal and the contract side screen are taken live (the real robot over stdio; the
event log's clock is fixed). "Main after a run" is the replay of a recorded session
(tests/data/console-session.jsonl), so its run times are fixed too — which also shows that a
replay draws the same screen a live run does. Regenerate the images with
``pytest tests/test_snapshots.py --snapshot-update`` and look at them before committing;
re-record the session with ``python tests/test_snapshots.py record``.
"""

from __future__ import annotations

import asyncio
import json
import os
import sys
import time
from pathlib import Path
from typing import Any

import pytest
from textual.widgets import Input

sys.path.insert(0, str(Path(__file__).resolve().parent))

from app_helpers import PROMPT, TypoSynthesizer, console_settings, ready, wait_until  # noqa: E402
from console.app import make_app  # noqa: E402
from console.screens.confirm import ConfirmScreen  # noqa: E402
from console.screens.contract import ContractScreen  # noqa: E402

SIZE = (120, 40)
SESSION = Path(__file__).resolve().parent / "data" / "console-session.jsonl"
EPOCH = 1_767_225_600.0  # 2026-01-01 00:00:00 UTC: where the recorded session's clock starts
THEMES = ("graft-dark", "graft-light")


@pytest.fixture(autouse=True)
def fixed_environment(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GRAFT_CONFIG_DIR", str(tmp_path / "config"))
    monkeypatch.setenv("GRAFT_DATA_DIR", str(tmp_path / "data"))
    monkeypatch.setenv("TZ", "UTC")
    time.tzset()
    for key in ("ANTHROPIC_API_KEY", "OLLAMA_HOST"):
        monkeypatch.delenv(key, raising=False)


def still(app: Any) -> None:
    """No blinking cursors: the same pixels every time."""
    for widget in app.screen.query("*"):
        if hasattr(widget, "cursor_blink"):
            widget.cursor_blink = False
    for screen in app.screen_stack:
        for widget in screen.query(Input):
            widget.cursor_blink = False


def live_app(theme: str) -> Any:
    app = make_app(settings=console_settings(theme=theme), agent=TypoSynthesizer(), remember=False, write_log=False)
    app.clock = lambda: EPOCH
    app.heartbeat_s = 3600
    return app


@pytest.mark.parametrize("theme", THEMES)
def test_confirm_modal(snap_compare: Any, theme: str) -> None:
    app = live_app(theme)

    async def run_before(pilot: Any) -> None:
        await ready(pilot)
        app.main.command.focus()
        app.main.command.value = PROMPT
        await pilot.press("enter")
        await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen))
        await wait_until(pilot, lambda: not any(w.group == "synthesis" and w.is_running for w in app.workers))
        still(app)
        await pilot.pause(0.2)

    assert snap_compare(app, terminal_size=SIZE, run_before=run_before)


@pytest.mark.parametrize("theme", THEMES)
def test_contract_screen(snap_compare: Any, theme: str) -> None:
    app = live_app(theme)

    async def run_before(pilot: Any) -> None:
        await ready(pilot)
        await pilot.press("f2")
        await wait_until(pilot, lambda: isinstance(app.screen, ContractScreen))
        await pilot.press("down", "enter")  # open the first skill
        still(app)
        await pilot.pause(0.2)

    assert snap_compare(app, terminal_size=SIZE, run_before=run_before)


@pytest.mark.parametrize("theme", THEMES)
def test_main_after_a_run(snap_compare: Any, theme: str) -> None:
    from console.settings import Settings

    settings = Settings()
    settings.appearance.theme = theme
    app = make_app(replay=SESSION, speed=0, settings=settings, remember=False)

    async def run_before(pilot: Any) -> None:
        await wait_until(pilot, lambda: app.main.finished)
        still(app)
        await pilot.pause(0.2)

    assert snap_compare(app, terminal_size=SIZE, run_before=run_before)


def record() -> None:
    """Record tests/data/console-session.jsonl from a live run (typo, repair, execute)."""
    import tempfile

    from console.log import read_events

    with tempfile.TemporaryDirectory() as tmp:
        os.environ["GRAFT_CONFIG_DIR"] = os.environ["GRAFT_DATA_DIR"] = tmp

        async def live() -> Path:
            app = make_app(settings=console_settings(), agent=TypoSynthesizer(), remember=False)
            async with app.run_test(size=SIZE) as pilot:
                await ready(pilot)
                app.main.command.focus()
                await pilot.press(*PROMPT, "enter")
                await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen))
                await pilot.press("x")
                await wait_until(pilot, lambda: app.main.attempts.result)
            return app.log_path

        events = list(read_events(asyncio.run(live())))
    start = events[0].t
    lines = []
    for event in events:
        data = event.model_dump()
        data["t"] = round(EPOCH + (event.t - start), 3)
        if data["kind"] == "session_started":
            data["data"]["log"] = None
        lines.append(json.dumps(data, ensure_ascii=False))
    SESSION.parent.mkdir(parents=True, exist_ok=True)
    SESSION.write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(f"recorded {len(lines)} events to {SESSION}")


if __name__ == "__main__" and sys.argv[1:] == ["record"]:
    record()
