"""Panther scenarios from the console: the header names the episode, the palette's ``scenario: …``
starts another, and the confirmation says when a tree can only end by being stopped. Textual's
pilot against the real Panther server spawned over stdio (fast simulation), the offline synthesizer."""

from __future__ import annotations

from typing import Any

from app_helpers import console_settings, isolated_dirs, ready, wait_until  # noqa: F401
from console.app import make_app
from console.screens.confirm import ConfirmScreen

SIZE = (120, 40)
FOREVER = "Keep patrolling between the lab entrance and the east end of the hallway."
UNTIL_SEEN = "Patrol between the lab entrance and the east end of the hallway until you see a person, then face them."


def panther(scenario: str | None = None) -> Any:
    settings = console_settings()
    settings.robot.robot = "panther"
    settings.robot.scenario = scenario
    return make_app(settings=settings, remember=False)


async def confirmation(pilot: Any, prompt: str) -> ConfirmScreen:
    app = pilot.app
    app.main.command.value = prompt
    app.main.command.focus()
    await pilot.press("enter")
    return await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen) and app.screen, timeout=60)


def shown(screen: ConfirmScreen) -> str:
    return "\n".join(str(widget.render()) for widget in screen.query("Static"))


async def test_the_header_names_the_scenario_the_robot_runs() -> None:
    app = panther("person_in_hallway")
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await wait_until(pilot, lambda: "scenario person_in_hallway" in app.main.status.plain())
        state = await app.session.call("get_world_state")
        assert state["mobile_base"]["scenario"] == "person_in_hallway"


async def test_the_palette_starts_another_scenario_and_the_header_follows() -> None:
    app = panther()
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await wait_until(pilot, lambda: "scenario default" in app.main.status.plain())
        names = {info["name"] for info in app.scenarios}
        assert {"greeter", "person_in_hallway", "quiet"} <= names
        await pilot.press("ctrl+p")
        await pilot.pause()
        await pilot.press(*"scenario: greeter")
        await pilot.pause(0.5)
        await pilot.press("enter")
        await wait_until(pilot, lambda: "scenario greeter" in app.main.status.plain(), timeout=60)
        await ready(pilot)
        state = await app.session.call("get_world_state")
        assert state["mobile_base"]["scenario"] == "greeter" and state["mobile_base"]["horizon_s"] == 220
        assert app.settings.robot.scenario == "greeter"


async def test_the_confirmation_marks_a_tree_that_only_ends_when_stopped() -> None:
    app = panther()
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        screen = await confirmation(pilot, FOREVER)
        line = "runs until stopped (or until the scenario's horizon, 300 s)"
        assert screen.plan["notes"][0] == line
        assert line in shown(screen)
        await pilot.press("escape")
        await wait_until(pilot, lambda: not isinstance(app.screen, ConfirmScreen))
        guarded = await confirmation(pilot, UNTIL_SEEN)
        assert not any("runs until stopped" in note for note in guarded.plan["notes"])
        assert "runs until stopped" not in shown(guarded)
