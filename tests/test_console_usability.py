"""The console as a new operator meets it: overlays, connecting, tokens, small terminals, the
command line, remembered settings, the contract panel, labels and replay pacing.

Each test drives the real app with Textual's pilot against the real robot server over stdio
(HTTP for the token tests), the real offline synthesizer unless a test says otherwise.
"""

from __future__ import annotations

import asyncio
import json
from pathlib import Path
from typing import Any

import pytest

from app_helpers import PROMPT, console_settings, isolated_dirs, ready, wait_until  # noqa: F401
from console.app import make_app
from console.events import Command, Notice, SessionStarted
from console.log import LogEvent, read_events
from console.screens.confirm import ConfirmScreen
from console.screens.contract import ContractScreen
from console.screens.replay import ReplayScreen
from test_app import SIZE, type_command, until_confirm
from test_app_scenarios import panther


async def start_executing(pilot: Any, prompt: str = PROMPT) -> None:
    """Enter a command, Execute its plan, and wait until the robot is on its first step."""
    await type_command(pilot, prompt)
    await until_confirm(pilot)
    await pilot.press("x")
    await wait_until(pilot, lambda: pilot.app.main.bt.statuses.get("root") == "RUNNING")


def palette_items(app: Any, provider: Any) -> dict[str, str]:
    """A palette provider's commands, name -> help text."""
    return {name: help_text for name, _, help_text in provider(app.screen).items()}


async def run_to_the_end(pilot: Any, prompt: str = PROMPT) -> None:
    app = pilot.app
    await type_command(pilot, prompt)
    await until_confirm(pilot)
    await pilot.press("x")
    await wait_until(pilot, lambda: app.main.attempts.result, timeout=60)


def logged(app: Any) -> list[LogEvent]:
    return list(read_events(app.log_path))


# --- replay opened from the palette ----------------------------------------------------------

async def test_closing_a_replay_from_the_palette_while_it_plays_fast_is_clean() -> None:
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await run_to_the_end(pilot)
        await pilot.pause(0.3)  # the log writer catches up
        # the same session as if the operator had taken two seconds per event (a fast simulation
        # leaves milliseconds between them): at 16x it plays for a while, even on a busy machine
        slow = app.log_path.with_name("slow.jsonl")
        slow.write_text("".join(json.dumps({**e.model_dump(), "t": 1000.0 + e.seq * 2}) + "\n" for e in logged(app)))
        for _ in range(3):  # close it at several moments of its play
            app.open_replay(slow)
            replay = await wait_until(pilot, lambda: isinstance(app.screen, ReplayScreen) and app.screen)
            await pilot.press("plus", "plus", "plus", "plus")
            await wait_until(pilot, lambda: replay.position > 3, step=0.01)
            assert not replay.finished, "closed while it still plays"
            await pilot.press("escape")
            await wait_until(pilot, lambda: app.screen is app.main)
            await pilot.pause(0.3)  # the worker had time to apply another event, if it were still alive
        assert app.is_running and app.return_code is None
        assert not any(isinstance(s, (ReplayScreen, ConfirmScreen)) for s in app.screen_stack)
        app.open_replay(slow)  # esc on the replayed confirm modal closes the replay too
        replay = await wait_until(pilot, lambda: isinstance(app.screen, ReplayScreen) and app.screen)
        replay.paused = True
        plan_at = next(i for i, e in enumerate(replay.events) if e.kind == "plan")
        while replay.position <= plan_at:
            await pilot.press("n")
            await pilot.pause(0.01)
        await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen))
        await pilot.press("escape")
        await wait_until(pilot, lambda: app.screen is app.main)
        assert app.return_code is None


def test_a_crash_in_the_console_exits_non_zero(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """`graft replay FILE` (and `graft`) report a crash in the exit code, not 0 after a traceback."""
    from textual.app import App

    from console.app import GraftApp
    from console.log import SessionLog
    from graft.cli import main

    with SessionLog(tmp_path / "one.jsonl") as log:
        log.append(SessionStarted(robot="pyrobosim"))
        log.append(Command(prompt="go"))

    def crash(self: ReplayScreen) -> None:
        raise RuntimeError("a defect in a screen")

    async def close(pilot: Any) -> None:
        await pilot.pause(0.2)
        await pilot.press("q")

    monkeypatch.setattr(GraftApp, "run", lambda self: App.run(self, headless=True, auto_pilot=close))
    assert main(["replay", str(tmp_path / "one.jsonl"), "--speed", "0"]) == 0
    monkeypatch.setattr(ReplayScreen, "on_mount", crash)
    assert main(["replay", str(tmp_path / "one.jsonl")]) == 1


# --- esc closes the topmost overlay first ------------------------------------------------------

async def test_escape_closes_an_overlay_and_leaves_the_run_alone() -> None:
    from textual.command import CommandPalette

    app = make_app(settings=console_settings(realtime=True), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await start_executing(pilot)
        await pilot.press("f2")
        await wait_until(pilot, lambda: isinstance(app.screen, ContractScreen))
        await pilot.press("escape")
        await wait_until(pilot, lambda: app.screen is app.main)
        await pilot.press("ctrl+p")
        await wait_until(pilot, lambda: isinstance(app.screen, CommandPalette))
        await pilot.press("escape")
        await wait_until(pilot, lambda: app.screen is app.main)
        await pilot.pause(0.3)
        assert app.executing, "the run goes on: esc closed the overlays"
        assert "cancel_requested" not in [e.kind for e in logged(app)]
        await pilot.press("escape")  # on the main screen, as the footer says, esc cancels
        await wait_until(pilot, lambda: app.main.attempts.result, timeout=20)
        assert app.main.attempts.result.startswith("CANCELLED")


# --- connecting -----------------------------------------------------------------------------

async def test_a_command_typed_while_connecting_is_queued_and_runs_once_connected(monkeypatch: pytest.MonkeyPatch) -> None:
    from console.session import RobotSession

    gate = asyncio.Event()
    start = RobotSession.start

    async def slow_start(self: RobotSession) -> Any:  # the robot takes its time to come up
        await gate.wait()
        return await start(self)

    monkeypatch.setattr(RobotSession, "start", slow_start)
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await wait_until(pilot, lambda: app.main is not None and app.main.is_mounted)
        await pilot.pause()
        assert "connecting" in app.main.status.plain()
        await type_command(pilot)
        await pilot.pause()
        entries = "\n".join(app.main.event_log.entries)
        assert "not connected yet" in entries and PROMPT in entries, entries
        assert "queued" in app.main.status.plain()
        gate.set()
        confirm = await until_confirm(pilot)
        assert "bread" in "\n".join(confirm.plan["summary"])
        assert any("running the queued command" in e for e in app.main.event_log.entries)
    kinds = [e.kind for e in logged(app)]
    assert kinds.index("command_queued") < kinds.index("connected") < kinds.index("command")


@pytest.fixture(scope="module")
def http_robot(tmp_path_factory: pytest.TempPathFactory) -> Any:
    from tests.test_server_http import start_server

    server = start_server(tmp_path_factory.mktemp("http"), token="the-right-token-0123456789")
    try:
        yield server
    finally:
        server.stop()


@pytest.mark.parametrize("token", ["a-wrong-token-0123456789", None])
async def test_a_refused_token_says_so_and_the_header_shows_the_real_state(http_robot: Any, token: str | None) -> None:
    from console.session import RobotTarget

    target = RobotTarget(transport="http", url=http_robot.url, token=token)
    app = make_app(settings=console_settings(), target=target, remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await wait_until(pilot, lambda: app.main is not None and app.main.is_mounted)
        await wait_until(pilot, lambda: any("(401)" in e for e in app.main.event_log.entries))
        entries = "\n".join(app.main.event_log.entries)
        assert "check GRAFT_TOKEN / --token-file" in entries
        assert ("refused the token (401)" if token else "none was sent (401)") in entries
        assert "Server returned an error response" not in entries
        header = app.main.status.plain()
        assert "refused (401)" in header and "connecting" not in header, header
        await type_command(pilot, "Go to the kitchen")
        await pilot.pause()
        assert app.main.command.value == "Go to the kitchen", "the command stays in the line"
        assert any(e.startswith("not connected: the robot server") for e in app.main.event_log.entries)
        assert "queued" not in app.main.status.plain()


async def test_the_session_reports_a_refused_token_as_a_robot_error(http_robot: Any) -> None:
    """The wording `graft run --url` shows too: one RobotError, said once, no retries."""
    from console.session import TOKEN_REFUSED, ConnectionRefused, RobotError, RobotSession, RobotTarget

    session = RobotSession(RobotTarget(transport="http", url=http_robot.url, token="not-the-token-0123456789"))
    with pytest.raises(RobotError) as raised:
        await session.start()
    await session.close()
    assert str(raised.value) == TOKEN_REFUSED
    assert isinstance(raised.value, ConnectionRefused) and raised.value.status == 401
    async with RobotSession(RobotTarget(transport="http", url=http_robot.url, token=http_robot.token)) as robot:
        assert (await robot.call("get_world_state"))["robot_room"]


# --- the command line ---------------------------------------------------------------------------

async def test_tab_stays_in_the_command_line_and_focusing_it_keeps_the_text() -> None:
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        line = app.main.command
        line.focus()
        await pilot.press(*"go to qq")
        await pilot.press("tab")  # nothing starts with "qq": nothing happens
        await pilot.press(*"abc")
        assert line.has_focus and line.value == "go to qqabc"
        line.value = ""
        await pilot.press(*"go to pan")
        await wait_until(pilot, lambda: line._suggestion == "go to pantry")
        await pilot.press("tab")
        assert line.value == "go to pantry"
        await pilot.press("tab")  # again: the next name with that start, and round
        assert line.value == "go to pantry_storage"
        await pilot.press("tab")
        assert line.value == "go to pantry" and line.has_focus
        await pilot.press("ctrl+t")
        assert app.main.bt.has_focus
        await pilot.press("ctrl+l")  # back to the line: the cursor at the end, nothing selected
        await pilot.press(*" now")
        assert line.has_focus and line.value == "go to pantry now"
        assert line.cursor_position == len(line.value)


async def test_the_placeholder_is_an_errand_of_the_robot_at_hand() -> None:
    app = panther()
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        placeholder = str(app.main.command.placeholder)
        assert "pantry" not in placeholder and "bread" not in placeholder, placeholder
        assert "vending machine" in placeholder
        await type_command(pilot, placeholder.split("e.g. ", 1)[1])  # and it is an errand it can do
        confirm = await until_confirm(pilot)
        assert confirm.plan["tree_id"]
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await wait_until(pilot, lambda: "pantry" in str(app.main.command.placeholder))
        assert "detect bread" in str(app.main.command.placeholder)


# --- remembered settings and synthesizers from the palette ----------------------------------

async def choose_in_palette(pilot: Any, text: str) -> None:
    from textual.command import CommandPalette

    await pilot.press("ctrl+p")
    await wait_until(pilot, lambda: isinstance(pilot.app.screen, CommandPalette))
    await pilot.press(*text)
    await pilot.pause(0.5)
    await pilot.press("enter")
    await wait_until(pilot, lambda: not isinstance(pilot.app.screen, CommandPalette))


async def test_rootstocks_off_says_it_is_remembered_and_the_header_shows_it() -> None:
    from console.commands import RobotCommands
    from console.settings import load_settings

    app = make_app(settings=console_settings(), remember=True)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        assert "(remembered)" in palette_items(app, RobotCommands)["robot: rootstocks off (B1)"]
        old = app.session
        await choose_in_palette(pilot, "rootstocks off")
        await wait_until(pilot, lambda: app.ready.is_set() and app.session not in (None, old))
        assert "B1 (remembered)" in app.main.status.plain()
        assert any("remembered for the next sessions" in e for e in app.main.event_log.entries)
    assert load_settings().robot.rootstocks is False
    app = make_app(remember=True)  # the next console, from the config file: B1, and it says why
    app.settings.robot.realtime = False
    app.target = app.target.model_copy(update={"command": []})
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        assert "--no-rootstocks" in app.target.server_command()
        assert "B1 (remembered)" in app.main.status.plain()


async def test_claude_without_a_key_is_refused_at_once_in_console_words() -> None:
    from console.commands import SynthCommands
    from console.settings import load_settings

    app = make_app(settings=console_settings(), remember=True)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        assert "ANTHROPIC_API_KEY is not set" in palette_items(app, SynthCommands)["synth: claude"]
        await choose_in_palette(pilot, "synth: claude")
        await pilot.pause()
        toasts = [n.message for n in app._notifications]
        assert any("ANTHROPIC_API_KEY" in t and "still using offline" in t for t in toasts), toasts
        assert app.synth_name == "offline" and "synth offline" in app.main.status.plain()
    assert load_settings().synth.name is None, "an unusable choice is not remembered"

    app = make_app(settings=console_settings(), synth="claude", remember=False)  # e.g. from the config file
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        assert any("ANTHROPIC_API_KEY" in e for e in app.main.event_log.entries), "warned on start"
        await type_command(pilot, "Go to the kitchen")
        await pilot.pause()
        entries = app.main.event_log.entries
        assert app.main.command.value == "Go to the kitchen", "the command stays in the line"
        said = next(e for e in entries if e.startswith("not sent: "))
        assert "ctrl+p, synth: offline" in said and "--synth" not in said
        assert not any(e.startswith("synthesis done") for e in entries)
    assert not [e for e in logged(app) if e.kind in ("command", "synthesis_finished")]


# --- the contract panel -------------------------------------------------------------------------

@pytest.mark.parametrize("size", [SIZE, (80, 24)])
async def test_the_contract_panel_ends_long_lines_in_an_ellipsis_and_shows_them_in_full(size: tuple[int, int]) -> None:
    from rich.style import Style

    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=size) as pilot:
        await ready(pilot)
        await pilot.press("f2")
        screen = await wait_until(pilot, lambda: isinstance(app.screen, ContractScreen) and app.screen)
        await pilot.pause()
        tree = screen.query_one("#skills-tree")
        first = tree.root.children[0]
        assert screen.detail_text().startswith(first.label.plain.split()[0]), "the first skill, not another tab's line"
        width = tree.scrollable_content_region.width
        detail = screen.query_one("#contract-detail")
        assert detail.region.height >= (10 if size == SIZE else 6), detail.region
        skills = app.contract.skills
        for index, node in enumerate(tree.root.children):
            line = tree.render_label(node, Style(), Style())
            assert line.cell_len <= width, (line.plain, width)
            name = node.label.plain.split()[0]
            if len(f"▶ {name}  {skills[name].description}") > width:
                assert line.plain.endswith("…"), line.plain
            if index:
                await pilot.press("down")
                await pilot.pause()
            shown = screen.detail_text()
            assert " ".join(skills[name].description.split()) in " ".join(shown.split()), (name, shown)
            for param in skills[name].params:
                assert param in shown
        await pilot.press("4")
        await pilot.pause()
        assert screen.detail_text().startswith("rooms")


# --- labels that outlive what they describe ---------------------------------------------------

def timeline_text(app: Any) -> str:
    return app.main.attempts.query_one("#timeline").content.plain


async def test_a_refusal_and_a_declined_plan_leave_no_stale_labels() -> None:
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await run_to_the_end(pilot)
        assert app.main.bt.border_subtitle == "SUCCESS"
        await type_command(pilot, "Please sing happy birthday to the guests.")
        await wait_until(pilot, lambda: app.main.attempts.verdict)
        await pilot.pause()
        assert app.main.bt.border_subtitle == "refused", app.main.bt.border_subtitle
        shown = timeline_text(app)
        assert "refused: " in shown and "no attempts yet" not in shown, shown
        assert "SUCCESS" not in shown
        await type_command(pilot)  # a plan the operator declines is recorded as declined
        confirm = await until_confirm(pilot)
        await pilot.press("escape")
        await wait_until(pilot, lambda: not isinstance(app.screen, ConfirmScreen))
        await pilot.pause()
        assert "declined by the operator: nothing moved" in timeline_text(app)
        assert app.main.bt.border_subtitle == f"tree_id {confirm.plan['tree_id'][:12]} · declined"


async def test_the_navigation_base_map_names_its_waypoints() -> None:
    app = panther()
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await pilot.pause()
        drawn = app.main.world.query_one("#map").render().plain
        named = [w for w in app.contract.vocabulary.waypoints if w.replace("_", " ").split()[0][:3] in drawn]
        assert len(named) >= len(app.contract.vocabulary.waypoints) - 1, (named, drawn)
        assert "vending machine" in drawn and "elevator" in drawn, drawn


# --- replay pacing and what a session log holds ------------------------------------------------

def with_an_idle_stretch(events: list[LogEvent], seconds: float = 20.0, period: float = 0.05) -> list[dict[str, Any]]:
    """A log as the console wrote it before: the run's ticks, and ``seconds`` of ticks that changed
    nothing after its start (a long drive), each one written."""
    out: list[dict[str, Any]] = []
    shift = 0.0
    for event in events:
        row = {**event.model_dump(), "t": event.t + shift}
        out.append(row)
        if event.kind == "execution_started":
            for i in range(int(seconds / period)):
                out.append({"seq": 0, "t": event.t + (i + 1) * period, "kind": "tick",
                            "data": {"tick": 1000 + i, "statuses": {}, "full": False, "blackboard": {}}})
            shift = seconds
    for seq, row in enumerate(out, 1):
        row["seq"] = seq
    return out


async def test_replay_caps_idle_stretches_jumps_to_the_end_and_reads_older_logs() -> None:
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await run_to_the_end(pilot)
        live = app.main.state()
        await pilot.pause(0.3)
        old = app.log_path.with_name("older.jsonl")
        old.write_text("".join(json.dumps(row) + "\n" for row in with_an_idle_stretch(logged(app))))
        app.open_replay(old)  # at 1x: 20 s of ticks that change nothing play as one capped pause
        replay = await wait_until(pilot, lambda: isinstance(app.screen, ReplayScreen) and app.screen)
        assert replay.speed == 1.0
        await wait_until(pilot, lambda: replay.finished, timeout=10)
        assert replay.state() == live
        await pilot.press("escape")
        await wait_until(pilot, lambda: app.screen is app.main)

        app.open_replay(old)  # end: the rest at once, the recorded modal opening and closing on the way
        replay = await wait_until(pilot, lambda: isinstance(app.screen, ReplayScreen) and app.screen)
        await pilot.press("space")
        await pilot.press("end")
        await wait_until(pilot, lambda: replay.finished, timeout=3)
        assert replay.state() == live
        assert not any(isinstance(s, ConfirmScreen) for s in app.screen_stack)
        assert "finished" in replay.status.activity


async def test_a_session_log_holds_status_changes_and_world_changes_not_every_tick() -> None:
    app = make_app(settings=console_settings(realtime=True), remember=False)  # a drive, stopped after a while
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await start_executing(pilot, "Go to the kitchen")
        await pilot.pause(2.0)
        await pilot.press("escape")
        await wait_until(pilot, lambda: app.main.attempts.result, timeout=20)
        live = app.main.state()
        await pilot.pause(0.3)
        events = logged(app)
        ticks = [e for e in events if e.kind == "tick"]
        finished = next(e for e in events if e.kind == "execution_finished")
        assert ticks and all(e.data["statuses"] for e in ticks), "only ticks that changed a status are logged"
        assert len(ticks) * 5 < finished.data["ticks"], (len(ticks), finished.data["ticks"])
        moves = [e for e in events if e.kind == "world_changed"]
        assert moves and all(set(e.data["changes"]) <= {"robot_pose", "robot_room", "robot_location"} for e in moves)
        app.open_replay(app.log_path)
        replay = await wait_until(pilot, lambda: isinstance(app.screen, ReplayScreen) and app.screen)
        await pilot.press("end")
        await wait_until(pilot, lambda: replay.finished, timeout=5)
        assert replay.state() == live


def test_world_changes_are_logged_as_deltas_and_a_waiting_base_logs_nothing() -> None:
    from console.world_words import only_the_clock, world_delta

    base = {"robot_location": "elevator", "robot_pose": {"x": 1.0, "y": 0.0, "yaw": 0.0},
            "mobile_base": {"sim_time": 3.0, "distance_m": 2.0, "visited": ["elevator"]}}
    waited = {**base, "mobile_base": {**base["mobile_base"], "sim_time": 4.5}}
    moved = {**waited, "robot_pose": {"x": 1.5, "y": 0.0, "yaw": 0.0}}
    assert only_the_clock(base, waited) and not only_the_clock(waited, moved)
    assert world_delta(waited, moved) == {"robot_pose": {"x": 1.5, "y": 0.0, "yaw": 0.0}}
    assert world_delta(None, moved) is None and world_delta({**moved, "gone": 1}, moved) is None


# --- small terminals ----------------------------------------------------------------------------

def inside(widget: Any, width: int, height: int) -> bool:
    region = widget.region
    return region.width > 0 and region.height > 0 and region.right <= width and region.bottom <= height


async def console_at(pilot: Any) -> Any:
    """The main screen once the robot is there, and its four panels."""
    await ready(pilot)
    await pilot.pause()
    main = pilot.app.main
    return main, (main.bt, main.attempts, main.world, main.event_log)


async def test_at_80x24_one_panel_at_a_time_fits_with_its_borders() -> None:
    from textual.widgets import Footer

    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=(80, 24)) as pilot:
        main, panels = await console_at(pilot)
        for widget in panels:  # what is shown fits, borders and all
            assert not widget.display or not widget.region.area or inside(widget, 80, 24), (widget, widget.region)
        assert main.has_class("-narrow")
        header = main.status.render().plain
        assert len(header) <= 80 and "connected" in header and "pyrobosim" in header, header
        footer = main.query_one(Footer)
        assert inside(footer, 80, 24) and footer.region.y == 23
        keys = list(footer.query("FooterKey"))
        assert keys and all(inside(key, 80, 24) for key in keys), "the footer's keys are all on screen"
        for view, shown in (("tree", (main.bt, main.attempts)), ("world", (main.world,)), ("events", (main.event_log,))):
            assert main.view == view
            for widget in shown:
                assert widget.display and inside(widget, 80, 24), (view, widget, widget.region)
            await pilot.press("f4")
            await pilot.pause()
        assert main.view == "tree"
        for _ in range(3):  # lines that arrive while the events are hidden are wrapped to the panel once shown
            app.emit(Notice(level="info", message="a line long enough to be wrapped at ten columns " * 2))
        await pilot.press("f4", "f4")
        await pilot.pause()
        assert main.view == "events"
        widths = [len(line.text.rstrip()) for line in main.event_log.lines]
        assert len(widths) <= 12, widths  # not folded into a ten-column strip
        await pilot.press("f4", "f4")
        await pilot.pause()
        world_map = main.world.query_one("#map")
        assert inside(world_map, 80, 24) and world_map.region.height >= 6
        assert "robot: dining" in "\n".join(main.world.lines())
        await type_command(pilot, "Go to the kitchen")  # a command brings the tree back
        await until_confirm(pilot)
        assert main.view == "tree" and inside(app.screen.query_one("#confirm-buttons"), 80, 24)
        await pilot.press("escape")
        await pilot.press("f2")  # the contract panel takes the whole width
        screen = await wait_until(pilot, lambda: isinstance(app.screen, ContractScreen) and app.screen)
        await pilot.pause()
        panel = screen.query_one("#contract-panel")
        assert panel.region.width == 80 and inside(screen.query_one("#contract-detail"), 80, 24)


async def test_a_wide_low_terminal_keeps_the_events_in_sight() -> None:
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=(120, 24)) as pilot:
        main, panels = await console_at(pilot)
        for widget in panels:
            assert widget.display and inside(widget, 120, 24), (widget, widget.region)
        assert main.event_log.region.height >= 5, main.event_log.region
        assert main.has_class("-wide") and main.has_class("-short")
        assert not main.query_one("#views-bar").display
