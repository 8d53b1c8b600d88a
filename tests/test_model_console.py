"""The console while a model service misbehaves: the waits are shown live, the outcome is said.

The console runs headless (Textual's pilot) on the real embedded robot, with a ClaudeAgent whose
real SDK talks to a scripted Anthropic server (tests/llm_servers.py) that is overloaded first and
then only chats.
"""

from __future__ import annotations

from typing import Any

from app_helpers import console_settings, isolated_dirs, ready, wait_until  # noqa: F401
from console.agent.claude import ClaudeAgent
from console.app import make_app
from console.settings import ModelSettings
from tests.llm_servers import AnthropicServer, Raw, message, text

SIZE = (120, 40)


async def test_the_console_shows_the_model_waits_and_says_chat_only_is_no_tree() -> None:
    overloaded = Raw.json(529, {"type": "error", "error": {"type": "overloaded_error", "message": "Overloaded"}})
    limits = ModelSettings(timeout_s=20, retries=2, backoff_s=1.0, backoff_max_s=1.0)
    with AnthropicServer([overloaded, message(text("Happy to chat about bread!"))]) as server:
        agent = ClaudeAgent(api_key="sk-ant-test", base_url=server.url, limits=limits)
        app = make_app(settings=console_settings(), agent=agent, remember=False)
        async with app.run_test(size=SIZE) as pilot:
            await ready(pilot)
            app.main.command.value = "Bring me the bread from the pantry."
            await pilot.press("enter")
            status: Any = await wait_until(pilot, lambda: "retrying in" in app.main.status.activity
                                           and app.main.status.activity, timeout=20)
            assert status.startswith("Anthropic API overloaded, retrying in")
            entries = app.main.event_log.entries
            assert any(e.startswith("asking claude-sonnet-4-6 (turn 1") for e in entries)
            await wait_until(pilot, lambda: not app.main.synthesizing, timeout=20)
            assert any(e.startswith("Anthropic API overloaded, retrying in") for e in app.main.event_log.entries)
            assert app.main.bt.border_subtitle == "no tree: the model only chatted"
            assert any("synthesis done: chat_only" in e for e in app.main.event_log.entries)


async def test_the_palette_chooses_the_model_from_the_service_s_own_list(monkeypatch: Any) -> None:
    from tests.llm_servers import OllamaServer, chat

    with OllamaServer([chat("REFUSE: no singing")], models=("gemma4:31b", "qwen3:8b")) as server:
        monkeypatch.setenv("OLLAMA_HOST", server.url)
        app = make_app(settings=console_settings(), synth="ollama", remember=False)
        async with app.run_test(size=SIZE) as pilot:
            await ready(pilot)
            await pilot.press("ctrl+p")
            await pilot.pause(0.3)
            await pilot.press(*"model: qwen3")
            await pilot.pause(0.8)
            await pilot.press("enter")
            await wait_until(pilot, lambda: app.settings.synth.model == "qwen3:8b")
            assert "model: qwen3:8b (ollama)" in app.main.event_log.entries
            app.main.command.value = "Sing a song."
            await pilot.press("enter")
            await wait_until(pilot, lambda: server.calls and not app.main.synthesizing, timeout=20)
            assert server.calls[0]["model"] == "qwen3:8b"
            app.set_synth("offline")
            assert app.settings.synth.model is None, "a model belongs to its synthesizer"
