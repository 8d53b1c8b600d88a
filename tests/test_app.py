"""The operator console, driven by Textual's headless pilot against the real embedded robot.

Every app here spawns the real PyRoboSim server over stdio (``graft serve``, fast simulation);
the synthesizer is the real offline one unless a test injects its own through ``make_app(agent=)``.
"""

from __future__ import annotations

import json
import os
import signal
from pathlib import Path
from typing import Any

import pytest
from textual.message import Message
from textual.widgets import TextArea
from textual.widgets._footer import FooterKey

from app_helpers import PROMPT, TypoSynthesizer, console_settings, isolated_dirs, ready, wait_until  # noqa: F401
from console.app import make_app
from console.theming import load_themes
from console.commands import PROVIDERS
from console.log import read_events
from console.screens.confirm import ConfirmScreen
from console.screens.contract import ContractScreen
from console.screens.edit import EditScreen
from console.settings import Settings, config_path, load_settings, save_settings
from console.widgets.command_input import CommandInput
from console.widgets.tree_view import BTView
from robot.formats import btcpp_xml
from robot.ir import Action

SIZE = (120, 40)


async def type_command(pilot: Any, prompt: str = PROMPT, keys: bool = False) -> None:
    """Enter a command: key by key (the scenario test), or pasted into the input (faster)."""
    app = pilot.app
    app.main.command.focus()
    if keys:
        await pilot.press(*prompt)
    else:
        app.main.command.value = prompt
    await pilot.press("enter")


async def until_confirm(pilot: Any) -> ConfirmScreen:
    return await wait_until(pilot, lambda: isinstance(pilot.app.screen, ConfirmScreen) and pilot.app.screen)


def footer_actions(app: Any) -> set[str]:
    """The actions the footer shows right now, as the operator reads them."""
    return {key.action for key in app.screen.query(FooterKey)}


def logged(app: Any) -> list[str]:
    return [e.kind for e in read_events(app.log_path)]


async def test_command_to_a_tree_confirm_execute_success_and_holding_bread() -> None:
    messages: list[Message] = []
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=SIZE, message_hook=messages.append) as pilot:
        await ready(pilot)
        assert app.main.command.has_focus, "the input is focused and ready for a command"
        assert "connected" in app.main.status.plain() and "M-Core" in app.main.status.plain()
        await type_command(pilot, keys=True)
        assert any(isinstance(m, CommandInput.Command) and m.prompt == PROMPT for m in messages)
        confirm = await until_confirm(pilot)
        summary = "\n".join(confirm.plan["summary"])
        assert "pantry" in summary and "bread" in summary
        lines = app.main.bt.lines()
        assert any("navigate target_location=pantry" in line for line in lines)
        assert any("pick object=bread" in line for line in lines)
        await pilot.press("x")
        await wait_until(pilot, lambda: app.main.attempts.result)
        await pilot.pause()
        tree = app.main.bt
        assert tree.ir is not None
        ids = list(tree._bt_nodes)
        assert ids and all(tree.statuses.get(node_id) == "SUCCESS" for node_id in ids), tree.statuses
        label = tree._bt_nodes["root"].label
        assert any(app.current_theme.success.lower() in str(span.style).lower() for span in label.spans), \
            "a SUCCESS node is drawn in the theme's success colour"
        assert app.main.attempts.result.startswith("SUCCESS")
        world = "\n".join(app.main.world.lines())
        assert "holding: bread0 (bread)" in world
        assert "holding nothing → bread0" in world
    kinds = logged(app)
    for kind in ("session_started", "contract_fetched", "contract", "command", "attempt_submitted", "attempt_valid",
                 "plan", "decision", "execution_started", "tick", "execution_finished", "session_ended"):
        assert kind in kinds, kind


async def test_the_navigation_base_runs_its_xml_tree_and_the_world_panel_speaks_for_it() -> None:
    """The second robot through the same console: BT.CPP XML from its contract, a map of its
    corridor and waypoints, and a world panel with what a mobile base has (no gripper)."""
    settings = console_settings()
    settings.robot.robot = "panther"
    app = make_app(settings=settings, remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        assert "panther" in app.main.status.plain()
        await type_command(pilot, "Stop by the vending machine first, then head back to the NRG entrance.")
        confirm = await until_confirm(pilot)
        assert confirm.plan["tree_id"] and "vending_machine" in "\n".join(confirm.plan["summary"])
        assert any("Navigate" in line and "vending_machine" in line for line in app.main.bt.lines())
        await pilot.press("x")
        await wait_until(pilot, lambda: app.main.attempts.result, timeout=60)
        assert app.main.attempts.result.startswith("SUCCESS"), app.main.attempts.result
        world = app.main.world.lines()
        assert world[0].startswith("robot: nrg_entrance")
        assert not any(line.startswith("holding") for line in world), "a base without a gripper holds nothing"
        assert any(line.startswith("visited: ") and "vending_machine" in line for line in world)
        assert any(line.startswith("driven: ") and not line.startswith("driven: 0.0 m") for line in world)
        world_map = app.main.world.query_one("#map")
        assert world_map.display, "the corridor and waypoints are drawn"
        assert "⠀" in world_map.render().plain and world_map.render().plain.strip("⠀\n ")


async def test_cancel_at_the_confirm_step_moves_nothing() -> None:
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        before = await app.session.call("get_world_state")
        await type_command(pilot)
        await until_confirm(pilot)
        await pilot.press("escape")
        await wait_until(pilot, lambda: not isinstance(app.screen, ConfirmScreen))
        await pilot.pause(0.3)
        after = await app.session.call("get_world_state")
        assert before == after
        assert not app.executing
        assert "operator: Cancel — nothing moved" in app.main.event_log.entries
    kinds = logged(app)
    assert "decision" in kinds and "execution_started" not in kinds


async def test_an_invalid_first_tree_shows_the_error_and_the_retry() -> None:
    synthesizer = TypoSynthesizer()
    messages: list[Message] = []
    app = make_app(settings=console_settings(), agent=synthesizer, remember=False)
    async with app.run_test(size=SIZE, message_hook=messages.append) as pilot:
        await ready(pilot)
        assert "synth typo-then-fix" in app.main.status.plain()
        await type_command(pilot)
        confirm = await until_confirm(pilot)
        assert synthesizer.feedback[0] is None and synthesizer.feedback[1], "the gate's errors were fed back"
        assert any("corrected 'pantri'" in note for note in confirm.plan["notes"])
        panel = app.main.attempts
        assert panel.timeline() == "attempt 1 failed: 1 error → attempt 2 valid"
        errors = panel.error_lines()
        assert len(errors) == 1 and "unknown_vocabulary" in errors[0] and "root/0" in errors[0]
        assert "pantry" in errors[0], "the hint names the right place"
        # Leave the modal, pick the error: the tree shows attempt 1 with that node selected.
        await pilot.press("escape")
        await wait_until(pilot, lambda: not isinstance(app.screen, ConfirmScreen))
        await pilot.press("ctrl+o")
        await pilot.press("down", "enter")
        await pilot.pause()
        from console.widgets.attempts import AttemptsPanel

        chosen = [m for m in messages if isinstance(m, AttemptsPanel.ErrorSelected) and m.chosen]
        assert chosen and (chosen[-1].attempt, chosen[-1].node_id) == (1, "root/0")
        tree = app.main.bt
        assert tree.cursor_node_id() == "root/0"
        assert any("target_location=pantri" in line and "1 error" in line for line in tree.lines())
        assert tree.has_focus


async def test_edit_goes_back_through_the_gate_and_to_the_modal() -> None:
    app = make_app(settings=console_settings(), agent=TypoSynthesizer(), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await type_command(pilot)
        confirm = await until_confirm(pilot)
        first_id = confirm.plan["tree_id"]
        await pilot.press("e")
        edit = await wait_until(pilot, lambda: isinstance(app.screen, EditScreen) and app.screen)
        area = edit.query_one(TextArea)
        area.text = area.text.replace('"pantry"', '"kitchn"')
        await pilot.press("ctrl+s")
        await wait_until(pilot, lambda: "rejected" in str(edit.query_one("#edit-errors").render()))
        assert isinstance(app.screen, EditScreen), "an invalid edit stays in the editor"
        assert app.main.attempts.timeline().endswith("attempt 3 (edited) failed: 1 error")
        area.text = area.text.replace('"kitchn"', '"fridge"')
        await pilot.press("ctrl+s")
        confirm = await until_confirm(pilot)
        assert confirm.plan["tree_id"] != first_id
        assert any("fridge" in line for line in confirm.plan["summary"])
        assert app.main.attempts.timeline().endswith("attempt 4 (edited) valid")


async def test_cancel_during_execution_stops_the_robot() -> None:
    app = make_app(settings=console_settings(realtime=True), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await type_command(pilot)
        await until_confirm(pilot)
        await pilot.press("x")
        await wait_until(pilot, lambda: app.main.bt.statuses.get("root/0") == "RUNNING")
        await wait_until(pilot, lambda: "cancel_run" in footer_actions(app))  # offered while it runs
        await pilot.press("escape")
        await wait_until(pilot, lambda: app.main.attempts.result, timeout=20)
        assert app.main.attempts.result.startswith("CANCELLED")
        await wait_until(pilot, lambda: "cancel_run" not in footer_actions(app))
        assert app.main.bt.statuses.get("root/0") == "HALTED", "the node that was running shows it was stopped"
        status = await app.session.call("get_execution_status")
        assert status["running"] is False
    kinds = logged(app)
    assert kinds.index("cancel_requested") < kinds.index("execution_finished")


def _server_pids() -> list[int]:
    """The robot servers this test process spawned (children running `graft serve`)."""
    me, pids = os.getpid(), []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            cmdline = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode()
        except OSError:
            continue
        if int(stat[1]) == me and "graft serve" in cmdline:
            pids.append(int(entry.name))
    return pids


@pytest.mark.skipif(not Path("/proc").exists(), reason="finds the spawned server through /proc")
async def test_the_console_reconnects_when_the_server_drops_and_says_so() -> None:
    app = make_app(settings=console_settings(), remember=False)
    app.heartbeat_s = 0.2
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        pids = _server_pids()
        assert len(pids) == 1
        os.kill(pids[0], signal.SIGKILL)
        await wait_until(pilot, lambda: "reconnected" in app.main.status.plain(), timeout=30)
        entries = app.main.event_log.entries
        assert any("dropped" in e for e in entries) and any(e.startswith("reconnected") for e in entries)
        assert (await app.session.call("get_world_state"))["robot_room"] == "dining"


async def test_contract_side_screen_rootstocks_toggle_and_palette_commands() -> None:
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await pilot.press("f2")
        screen = await wait_until(pilot, lambda: isinstance(app.screen, ContractScreen) and app.screen)
        skills = screen.query_one("#skills-tree")
        names = [node.label.plain.split()[0] for node in skills.root.children]
        assert {"navigate", "detect", "pick", "place", "open", "close"} <= set(names)
        await pilot.press("3")
        assert screen.query_one("#rootstocks-tree").root.children, "M-Core publishes rootstocks"
        await pilot.press("escape")
        await wait_until(pilot, lambda: not isinstance(app.screen, ContractScreen))

        names = []
        for provider in PROVIDERS:
            names += [name for name, _, _ in provider(app.screen).items()]
        for expected in ("theme: graft-dark", "theme: graft-light", "robot: reset world", "robot: rootstocks off (B1)",
                         "synth: offline", "export: JSON"):
            assert expected in names

        # replay: this very session's log, opened from the palette over the live screen
        from console.screens.replay import ReplayScreen

        replay_names = [name for name, _, _ in PROVIDERS[-1](app.screen).items()]
        assert any(app.log_path.name in name for name in replay_names)
        await pilot.pause(0.3)  # let the log writer catch up
        app.open_replay(app.log_path)
        replay = await wait_until(pilot, lambda: isinstance(app.screen, ReplayScreen) and app.screen)
        await pilot.press("plus", "plus", "plus")
        await wait_until(pilot, lambda: replay.finished)
        assert replay.contract is not None and app.session is not None
        await pilot.press("escape")
        await wait_until(pilot, lambda: app.screen is app.main)

        old = app.session
        app.toggle_rootstocks()
        await wait_until(pilot, lambda: app.ready.is_set() and app.session not in (None, old))
        assert "B1" in app.main.status.plain()
        assert app.contract is not None and not app.contract.rootstocks
        assert "--no-rootstocks" in app.target.server_command()


async def test_theme_switch_from_the_palette_is_remembered(isolated_dirs: Path) -> None:
    assert {t.name for t in load_themes()} >= {"graft-dark", "graft-light"}
    app = make_app(settings=console_settings(), remember=True)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        assert app.theme == "graft-dark"
        await pilot.press("ctrl+p")
        await pilot.pause(0.3)
        await pilot.press(*"theme: graft-light")
        await pilot.pause(0.5)
        await pilot.press("enter")
        await wait_until(pilot, lambda: app.theme == "graft-light")
    assert config_path().is_relative_to(isolated_dirs)
    assert load_settings().appearance.theme == "graft-light"


async def test_export_json_writes_the_confirmed_tree(isolated_dirs: Path) -> None:
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await type_command(pilot)
        confirm = await until_confirm(pilot)
        await pilot.press("escape")
        await wait_until(pilot, lambda: not isinstance(app.screen, ConfirmScreen))
        await pilot.press("f3")
        await pilot.pause()
        files = list((isolated_dirs / "data" / "exports").glob("*.json"))
        assert len(files) == 1
        assert json.loads(files[0].read_text()) == confirm.plan["tree"]
        app.export("XML")  # the palette's "export: XML": the same tree as BT.CPP v4 XML
        await pilot.pause()
        (xml,) = (isolated_dirs / "data" / "exports").glob("*.xml")
        exported, problems = btcpp_xml.parse(xml.read_text())
        assert exported is not None, problems
        assert [n.skill for n in exported.walk() if isinstance(n, Action)] == ["navigate", "detect", "pick"]


async def test_f3_exports_a_navigation_base_tree_as_bt_cpp_xml(isolated_dirs: Path) -> None:
    settings = console_settings()
    settings.robot.robot = "panther"
    app = make_app(settings=settings, remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await type_command(pilot, "Stop by the vending machine first, then head back to the NRG entrance.")
        await until_confirm(pilot)
        await pilot.press("escape")
        await wait_until(pilot, lambda: not isinstance(app.screen, ConfirmScreen))
        await pilot.press("f3")
        await pilot.pause()
        (xml,) = (isolated_dirs / "data" / "exports").glob("*.xml")
        text = xml.read_text()
        assert 'BTCPP_format="4"' in text and 'goal="vending_machine"' in text
        assert not list((isolated_dirs / "data" / "exports").glob("*.json"))


# --- widgets and settings on their own (no robot) ------------------------------------------

async def test_command_input_history_and_vocabulary_completion() -> None:
    from textual.app import App, ComposeResult

    class Host(App[None]):
        def compose(self) -> ComposeResult:
            yield CommandInput(history=["first command", "second command"])

    app = Host()
    async with app.run_test() as pilot:
        field = app.query_one(CommandInput)
        field.set_vocabulary(["pantry", "pantry_storage", "bread", "kitchen"])
        field.focus()
        await pilot.press(*"go to pan")
        await wait_until(pilot, lambda: field._suggestion == "go to pantry")
        await pilot.press("tab")
        assert field.value == "go to pantry"
        await pilot.press(*" and kit", "right")
        assert field.value == "go to pantry and kitchen"
        field.value = ""
        await pilot.press("up")
        assert field.value == "second command"
        await pilot.press("up")
        assert field.value == "first command"
        await pilot.press("down", "down")
        assert field.value == ""


def test_settings_file_and_environment_overrides(isolated_dirs: Path) -> None:
    settings = Settings()
    settings.appearance.theme = "graft-light"
    settings.robot.rootstocks = False
    save_settings(settings)
    assert "graft-light" in config_path().read_text()
    loaded = load_settings(environ={})
    assert loaded.appearance.theme == "graft-light" and loaded.robot.rootstocks is False
    env = {"GRAFT_APPEARANCE__THEME": "graft-dark", "GRAFT_ROBOT__ROOTSTOCKS": "true", "GRAFT_SYNTH__MAX_RETRIES": "2",
           "GRAFT_SYNTH__NOPE": "x"}
    overridden = load_settings(environ=env)
    assert overridden.appearance.theme == "graft-dark" and overridden.robot.rootstocks is True
    assert overridden.synth.max_retries == 2
    config_path().write_text("this is not toml [")
    garbage = load_settings(environ={})
    assert garbage.model_dump() == Settings().model_dump()
    assert len(garbage.problems) == 1 and garbage.problems[0].startswith(f"{config_path()}: not TOML"), garbage.problems


def test_every_binding_has_an_id() -> None:
    from console.app import GraftApp
    from console.screens.main import MainScreen
    from console.screens.replay import ReplayScreen

    for cls in (GraftApp, MainScreen, ReplayScreen, ConfirmScreen, EditScreen, ContractScreen, CommandInput):
        for binding in cls.__dict__.get("BINDINGS", []):
            assert binding.id and binding.id.startswith("graft."), (cls.__name__, binding)


def test_braille_map_draws_the_world_geometry_and_the_robot() -> None:
    from robot.backends.pyrobosim import PyRoboSimBackend

    from console.widgets.braille import BrailleCanvas
    from console.widgets.world import WorldMap

    canvas = BrailleCanvas(2, 1)
    canvas.dot(0, 0)
    canvas.dot(3, 3)
    assert canvas.plain() == "\u2801\u2880"
    backend = PyRoboSimBackend()
    try:
        geometry = backend.geometry().model_dump(mode="json")
        state = backend.world_state().model_dump(mode="json")
    finally:
        backend.shutdown()

    from textual.app import App, ComposeResult

    class MapApp(App[None]):
        def compose(self) -> ComposeResult:
            yield WorldMap()

    async def draw() -> tuple[str, str]:
        app = MapApp()
        async with app.run_test(size=(60, 16)) as pilot:
            world_map = app.query_one(WorldMap)
            world_map.geometry = geometry
            world_map.state = state
            await pilot.pause()
            first = world_map.draw(48, 12).plain
            moved = dict(state, robot_pose={"x": state["robot_pose"]["x"] + 2.0, "y": state["robot_pose"]["y"], "yaw": 0})
            world_map.state = moved
            return first, world_map.draw(48, 12).plain

    import asyncio

    first, moved = asyncio.run(draw())
    assert any(0x2800 < ord(c) <= 0x28FF for c in first), "walls are drawn in braille"
    assert "kitchen"[:3] in first
    assert first != moved, "the map moves with the robot"


def test_tree_view_updates_only_changed_nodes() -> None:
    from textual.app import App, ComposeResult

    from app_helpers import fetch_tree

    class Host(App[None]):
        def compose(self) -> ComposeResult:
            yield BTView()

    async def run() -> None:
        app = Host()
        async with app.run_test() as pilot:
            view = app.query_one(BTView)
            view.show_tree(fetch_tree("pantry"))
            assert len(view.lines()) == 4
            assert view.apply_statuses({"root": "RUNNING", "root/0": "RUNNING", "root/1": "IDLE"}) == 2
            assert view.apply_statuses({"root": "RUNNING", "root/0": "SUCCESS"}) == 1
            assert view.apply_statuses({"root/0": "SUCCESS"}) == 0
            assert view.lines()[1].startswith("  ✔ navigate")
            assert view.apply_statuses({"root/0": "IDLE", "root/1": "FAILURE"}) == 1  # a reset keeps the result
            assert view.lines()[1].startswith("  ✔ navigate")
            assert view.apply_statuses({"root/1": "IDLE", "root/0": "RUNNING"}) == 1  # until it runs again
            assert view.lines()[2].startswith("  ✘")
            assert view.select_node_id("root/2/params/object") and view.cursor_node_id() == "root/2"
            await pilot.pause()

    import asyncio

    asyncio.run(run())
