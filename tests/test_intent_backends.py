"""The intent check on the trees of tool-using models: real SDK clients, scripted model services
(tests/llm_servers.py), the real robot server. A model tree that passes the gate but misses the
place the operator named is refused in ``graft run`` (exit 3, the reason names the place) and in
the agent loop for every backend, and warned on the console's confirmation before Execute."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from typing import Any

import pytest

from app_helpers import console_settings, isolated_dirs, ready, wait_until  # noqa: F401
from console.agent.claude import ClaudeAgent
from console.agent.loop import run_agent
from console.agent.ollama import OllamaAgent
from console.app import make_app
from console.screens.confirm import ConfirmScreen
from console.session import RobotSession, RobotTarget
from tests.llm_servers import AnthropicServer, OllamaServer, chat, message, text, tool_use
from tests.trees import act, pick_from, seq

KEY = "sk-ant-test"
#: The operator names a destination; the model's tree fetches the butter and stops at the fridge.
PROMPT = "Take the butter out of the fridge and set it down on the office desk."
MISSES = {"root": pick_from("fridge", "butter")}
DELIVERS = {"root": seq(pick_from("fridge", "butter"), act("navigate", target_location="desk"), act("place"))}


def claude_script(doc: dict[str, Any]) -> list[Any]:
    return [message(text("I read the contract and submit the tree."), tool_use("validate_bt", {"bt": doc, "format": "json"})),
            message(text("The tree is valid."))]


def test_graft_run_refuses_a_claude_tree_that_misses_the_destination() -> None:
    with AnthropicServer(claude_script(MISSES), api_key=KEY) as server:
        env = {**os.environ, "ANTHROPIC_API_KEY": KEY, "ANTHROPIC_BASE_URL": server.url}
        done = subprocess.run([sys.executable, "-m", "graft", "run", PROMPT, "--synth", "claude", "--yes", "--json",
                               "--no-log"], capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL, env=env)
    assert done.returncode == 3, done.stdout + done.stderr
    record = json.loads(done.stdout)
    assert record["outcome"] == "refused" and record["attempts"] == 1 and record["result"] is None
    assert "the tree does not do what was asked" in record["reason"] and "'desk'" in record["reason"]
    assert record["intent"]["cross_checked"] is True
    assert record["intent"]["mismatches"] == ["the command names 'desk' ('office desk'), but the tree never goes there"]
    assert record["tree"] == MISSES, "the refused tree is kept in the record"


def test_graft_run_without_the_intent_check_executes_the_same_tree() -> None:
    with AnthropicServer(claude_script(MISSES), api_key=KEY) as server:
        env = {**os.environ, "ANTHROPIC_API_KEY": KEY, "ANTHROPIC_BASE_URL": server.url}
        done = subprocess.run([sys.executable, "-m", "graft", "run", PROMPT, "--synth", "claude", "--yes", "--json",
                               "--no-log", "--no-intent-check"], capture_output=True, text=True, timeout=120,
                              stdin=subprocess.DEVNULL, env=env)
    record = json.loads(done.stdout)
    assert done.returncode == 0 and record["outcome"] == "executed", record
    assert record["intent"] is None and record["world_after"]["holding"] == "butter"


@pytest.fixture
async def robot() -> Any:
    session = RobotSession(RobotTarget())
    await session.start()
    try:
        yield session
    finally:
        await session.close()


async def test_every_backend_s_tree_goes_through_the_check(robot: RobotSession) -> None:
    with AnthropicServer(claude_script(MISSES), api_key=KEY) as server:
        refused = await run_agent(robot, ClaudeAgent(api_key=KEY, base_url=server.url, max_retries=0), PROMPT)
    assert refused.kind == "refused" and refused.tree_id is None and refused.attempts == 1
    assert refused.intent is not None and [m.rule for m in refused.intent.mismatches] == ["place"]
    with AnthropicServer(claude_script(MISSES), api_key=KEY) as server:
        warned = await run_agent(robot, ClaudeAgent(api_key=KEY, base_url=server.url, max_retries=0), PROMPT,
                                 intent_check="warn")
    assert warned.kind == "valid" and warned.tree_id and warned.intent and not warned.intent.ok
    ollama = [chat("", ("validate_bt", {"bt": MISSES, "format": "json"})), chat("Done.")]
    with OllamaServer(ollama) as server:
        local = await run_agent(robot, OllamaAgent(host=server.url), PROMPT)
    assert local.kind == "refused" and "'desk'" in (local.reason or "")
    with AnthropicServer(claude_script(DELIVERS), api_key=KEY) as server:
        right = await run_agent(robot, ClaudeAgent(api_key=KEY, base_url=server.url, max_retries=0), PROMPT)
    assert right.kind == "valid" and right.intent is not None and right.intent.ok and right.intent.cross_checked


async def test_the_console_warns_on_the_confirmation_before_execute() -> None:
    with AnthropicServer(claude_script(MISSES), api_key=KEY) as server:
        agent = ClaudeAgent(api_key=KEY, base_url=server.url, max_retries=0)
        app = make_app(settings=console_settings(), agent=agent, remember=False)
        async with app.run_test(size=(120, 40)) as pilot:
            await ready(pilot)
            app.main.command.value = PROMPT
            await pilot.press("enter")
            confirm = await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen) and app.screen)
            assert confirm.plan["tree_id"], "the console keeps the tree: the operator decides"
            assert confirm.plan["intent"] == ["the command names 'desk' ('office desk'), but the tree never goes there"]
            shown = str(confirm.query_one("#confirm-intent").render())
            assert "warning:" in shown and "never goes there" in shown
            await pilot.press("escape")
            await wait_until(pilot, lambda: not isinstance(app.screen, ConfirmScreen))


class _Fixed:
    """A tree synthesizer that answers every command with the same tree."""

    name = "fixed"

    def __init__(self, doc: dict[str, Any]) -> None:
        self.doc = doc

    def synthesize(self, prompt: str, feedback: Any = None, world: Any = None) -> Any:
        from app_helpers import Synthesis

        return Synthesis(self.doc)


async def test_the_confirmation_says_when_the_tree_was_not_cross_checked() -> None:
    app = make_app(settings=console_settings(), agent=_Fixed(DELIVERS), remember=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await ready(pilot)
        app.main.command.value = "Do the usual, you know what I mean."
        await pilot.press("enter")
        confirm = await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen) and app.screen)
        assert any("not cross-checked" in line for line in confirm.plan["intent"])
        assert "not cross-checked" in str(confirm.query_one("#confirm-intent").render())
        await pilot.press("escape")
