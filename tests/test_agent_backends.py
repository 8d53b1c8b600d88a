"""The tool-using agent backends, end to end: real SDK clients, scripted model services, the real robot.

Each test runs ``run_agent`` with a ClaudeAgent or OllamaAgent whose SDK talks to a scripted
server on 127.0.0.1 (tests/llm_servers.py) speaking the real wire format, while every tool call
goes over MCP stdio to a real ``graft serve`` (one per module). The scripted model plays the
part; the tests check both what the loop concluded and what the SDK put on the wire.
"""

from __future__ import annotations

import json
import os
import re
import socket
import sys
from pathlib import Path
from typing import Any

import pytest

from console.agent.backends import SYNTHS, default_synth, make_agent
from console.agent.claude import ClaudeAgent
from console.agent.loop import AGENT_TOOLS, run_agent
from console.agent.ollama import OllamaAgent, ollama_parameters
from console.agent.tooluse import AgentError, final_reply, task_prompt
from console.events import ignore
from console.session import RobotSession
from tests.llm_servers import AnthropicServer, OllamaServer, chat, message, text, tool_use
from tests.trees import act, pick_from, seq
from tests.robot_sessions import fresh, robot  # noqa: F401 (fixtures)

pytestmark = pytest.mark.asyncio(loop_scope="module")

KEY = "sk-ant-test"
PROMPT = "Bring me the bread from the pantry."
BAD = {"root": seq(act("navigate", target_location="pantri"), act("detect", object="bread"), act("pick", object="bread"))}
GOOD = {"root": pick_from("pantry", "bread")}


def claude(server: AnthropicServer, **options: Any) -> ClaudeAgent:
    return ClaudeAgent(api_key=KEY, base_url=server.url, max_retries=0, **options)


def tool_results(request: dict[str, Any]) -> list[dict[str, Any]]:
    """The tool_result blocks of the last (user) message of a Messages API request."""
    last = request["messages"][-1]
    assert last["role"] == "user"
    return [block for block in last["content"] if block["type"] == "tool_result"]


def codes(result_json: str) -> list[str]:
    return [error["code"] for error in json.loads(result_json)["errors"]]


# --- Claude ---------------------------------------------------------------------------------


async def test_claude_reads_the_contract_repairs_from_the_gate_and_stops_when_valid(fresh: RobotSession) -> None:
    seen: dict[str, Any] = {}

    def repair(request: dict[str, Any]) -> dict[str, Any]:
        seen["feedback"] = tool_results(request)
        return message(text("The gate says 'pantri' is not a place; it suggests pantry."),
                       tool_use("validate_bt", {"bt": GOOD, "format": "json"}))

    script = [message(text("First I read the contract."), tool_use("get_skill_library"),
                      tool_use("get_world_vocabulary")),
              message(tool_use("validate_bt", {"bt": BAD, "format": "json"}), input_tokens=900),
              repair]
    events: list[tuple[str, dict[str, Any]]] = []
    with AnthropicServer(script, api_key=KEY) as server:
        outcome = await run_agent(fresh, claude(server), PROMPT, max_retries=5,
                                  on_event=lambda event: events.append((event.kind, event.data())))
    assert outcome.kind == "valid", outcome
    assert (outcome.synth, outcome.attempts, outcome.valid_at_1) == ("claude", 2, False)
    assert outcome.tree == GOOD and outcome.tree_id
    assert outcome.history[0].errors[0]["code"] == "unknown_vocabulary"
    assert outcome.usage == {"input_tokens": 100 + 900 + 100, "output_tokens": 60, "cache_read_input_tokens": 0,
                             "cache_creation_input_tokens": 0}
    assert [a.usage["input_tokens"] for a in outcome.history] == [100 + 900, 100], "tokens per attempt"
    assert outcome.cost_usd == round((1100 * 3.0 + 60 * 15.0) / 1e6, 6), "priced from console/agent/prices.yaml"
    assert [t["turn"] for t in outcome.turns] == [1, 2, 3], "tokens per model turn"
    assert len(server.calls) == 3, "the agent stops as soon as the gate accepts a tree"

    first = server.calls[0]
    assert server.key_of(server.requests[0]) == KEY
    assert server.requests[0].headers["anthropic-version"]
    assert first["model"] == "claude-sonnet-4-6" and first["max_tokens"] > 0
    offered = [t["name"] for t in first["tools"]]
    assert offered == [name for name in AGENT_TOOLS if name in offered]
    assert {"get_skill_library", "get_bt_operators", "get_world_vocabulary", "validate_bt", "send_to_robot"} <= set(offered)
    assert not {"execute_bt", "reset_world", "cancel_execution", "get_world_state"} & set(offered)
    validate = next(t for t in first["tools"] if t["name"] == "validate_bt")
    assert "bt" in validate["input_schema"]["properties"] and validate["description"]
    assert first["messages"] == [{"role": "user", "content": task_prompt(PROMPT)}]
    assert first["messages"][0]["content"].startswith("Query the robot MCP server for the skill library")
    assert first["messages"][0]["content"].endswith(PROMPT)
    assert "REFUSE:" in first["system"] and "json" in first["system"]
    assert "get_skill_library" in first["system"], "the server's own instructions are passed on"

    contract_results = tool_results(server.calls[1])
    assert [r.get("is_error", False) for r in contract_results] == [False, False]
    assert "navigate" in json.loads(contract_results[0]["content"])["skills"]
    assert "pantry" in json.loads(contract_results[1]["content"])["locations"]

    (feedback,) = seen["feedback"]
    assert not feedback.get("is_error"), "an invalid tree is a normal result carrying the gate's errors"
    assert codes(feedback["content"]) == ["unknown_vocabulary"]
    assert "did you mean 'pantry'" in json.loads(feedback["content"])["errors"][0]["hint"]

    kinds = [kind for kind, _ in events]
    assert kinds[0] == "synthesis_started" and kinds[-1] == "synthesis_finished"
    assert kinds.count("attempt_submitted") == 2 and "attempt_errors" in kinds and "attempt_valid" in kinds
    logged = {kind: data for kind, data in events if kind in ("attempt_errors", "attempt_valid")}
    assert logged["attempt_errors"]["usage"]["input_tokens"] == 1000, "each attempt's tokens are in the log"
    turns = [data for kind, data in events if kind == "model_reply"]
    assert [t["total"]["input_tokens"] for t in turns] == [100, 1000, 1100], "a running total per model turn"

    report = await fresh.call("execute_bt", {"tree_id": outcome.tree_id})
    assert report["status"] == "SUCCESS", report
    assert report["world_after"]["held_category"] == "bread"


async def test_claude_refuses_without_submitting(fresh: RobotSession) -> None:
    script = [message(tool_use("get_skill_library")),
              message(text("The robot can navigate, detect, pick and place, but cannot speak.\n"
                           "REFUSE: there is no skill for speech"))]
    with AnthropicServer(script, api_key=KEY) as server:
        outcome = await run_agent(fresh, claude(server), "Say hello to the guests.", max_retries=5)
    assert outcome.kind == "refused"
    assert outcome.reason == "there is no skill for speech"
    assert outcome.attempts == 0 and outcome.tree is None
    assert len(server.calls) == 2


async def test_claude_tools_outside_the_synthesis_set_are_refused_as_tool_errors(fresh: RobotSession) -> None:
    script = [message(tool_use("execute_bt", {"tree_id": "0" * 16})),
              message(text("I cannot execute trees myself; I will stop."))]
    with AnthropicServer(script, api_key=KEY) as server:
        outcome = await run_agent(fresh, claude(server), PROMPT)
    (result,) = tool_results(server.calls[1])
    assert result["is_error"] is True
    assert "execute_bt is not available while synthesizing" in result["content"]
    assert outcome.kind == "chat_only" and outcome.attempts == 0, "words without a tree are not a refusal"
    state = await fresh.call("get_world_state")
    assert state["held_category"] is None


async def test_claude_budget_is_one_plus_max_retries(fresh: RobotSession) -> None:
    wrong = [{"root": act("navigate", target_location=place)} for place in ("pantri", "kitchn", "fridg", "dinning")]
    script = [message(tool_use("validate_bt", {"bt": t, "format": "json"})) for t in wrong]
    with AnthropicServer(script, api_key=KEY) as server:
        outcome = await run_agent(fresh, claude(server), PROMPT, max_retries=2)
    assert outcome.kind == "never_valid"
    assert outcome.attempts == 3 and len(server.calls) == 3, "no model call after the budget is spent"
    assert outcome.tree == wrong[2]
    assert [e["code"] for e in outcome.errors] == ["unknown_vocabulary"]
    assert "'fridg'" in outcome.errors[0]["message"]
    assert "none of the 3 trees passed the gate" in (outcome.reason or "")


async def test_claude_stops_after_max_turns(fresh: RobotSession) -> None:
    script = [message(tool_use("get_bt_operators")) for _ in range(3)]
    with AnthropicServer(script, api_key=KEY) as server:
        outcome = await run_agent(fresh, claude(server, max_turns=2), PROMPT)
    assert len(server.calls) == 2
    assert outcome.kind == "turn_limit" and outcome.notes == ["max_turns 2 reached"]


async def test_claude_without_an_api_key_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("ANTHROPIC_API_KEY", raising=False)
    with pytest.raises(AgentError, match="ANTHROPIC_API_KEY") as info:
        make_agent("claude")
    assert "export ANTHROPIC_API_KEY=" in str(info.value)


async def test_claude_with_a_wrong_key_is_a_clear_error(fresh: RobotSession) -> None:
    with AnthropicServer([], api_key=KEY) as server:
        agent = ClaudeAgent(api_key="sk-ant-wrong", base_url=server.url, max_retries=0)
        outcome = await run_agent(fresh, agent, PROMPT)
    assert outcome.kind == "model_error" and "refused the key in ANTHROPIC_API_KEY" in (outcome.reason or "")
    assert outcome.model_error is not None
    assert (outcome.model_error.status, outcome.model_error.error_type) == (401, "authentication_error")


async def test_claude_reads_key_model_and_base_url_from_the_environment(monkeypatch: pytest.MonkeyPatch,
                                                                        fresh: RobotSession) -> None:
    with AnthropicServer([message(text("REFUSE: nothing to do"))], api_key=KEY) as server:
        monkeypatch.setenv("ANTHROPIC_API_KEY", KEY)
        monkeypatch.setenv("ANTHROPIC_BASE_URL", server.url)
        monkeypatch.setenv("GRAFT_CLAUDE_MODEL", "claude-opus-4-8")
        agent = make_agent("claude", max_retries=0)
        outcome = await run_agent(fresh, agent, PROMPT)
    assert outcome.kind == "refused"
    assert server.calls[0]["model"] == "claude-opus-4-8"


# --- Ollama ---------------------------------------------------------------------------------


async def test_ollama_reads_the_contract_repairs_and_sends_without_executing(fresh: RobotSession) -> None:
    script = [chat("", ("get_skill_library", {}), ("get_world_vocabulary", {})),
              chat("", ("validate_bt", {"bt": BAD, "format": "json"})),
              chat("Fixed the location.", ("send_to_robot", {"bt": GOOD, "format": "json", "execute": True}))]
    with OllamaServer(script) as server:
        outcome = await run_agent(fresh, OllamaAgent(host=server.url), PROMPT, max_retries=5)
    assert outcome.kind == "valid", outcome
    assert (outcome.synth, outcome.attempts, outcome.valid_at_1) == ("ollama", 2, False)
    assert outcome.tree == GOOD and outcome.tree_id
    assert outcome.usage == {"input_tokens": 600, "output_tokens": 90}
    assert outcome.cost_usd is None, "a local model has no known price"
    assert [a.usage for a in outcome.history] == [{"input_tokens": 400, "output_tokens": 60},
                                                  {"input_tokens": 200, "output_tokens": 30}]
    assert len(server.calls) == 3

    first = server.calls[0]
    assert first["model"] == "gemma4:31b" and first["stream"] is False
    assert first["options"]["num_ctx"] >= 16384
    assert [m["role"] for m in first["messages"]] == ["system", "user"]
    assert first["messages"][1]["content"] == task_prompt(PROMPT)
    assert all(t["type"] == "function" for t in first["tools"])
    offered = {t["function"]["name"]: t["function"] for t in first["tools"]}
    assert {"get_skill_library", "validate_bt", "send_to_robot"} <= set(offered)
    assert "execute_bt" not in offered and "reset_world" not in offered
    bt = offered["validate_bt"]["parameters"]["properties"]["bt"]
    assert sorted(bt["type"]) == ["object", "string"] and bt["description"]
    assert offered["validate_bt"]["parameters"]["required"] == ["bt"]

    third = server.calls[2]["messages"]
    assert [m["role"] for m in third] == ["system", "user", "assistant", "tool", "tool", "assistant", "tool"]
    assert third[-2]["tool_calls"] == [{"function": {"name": "validate_bt", "arguments": {"bt": BAD, "format": "json"}}}]
    feedback = third[-1]
    assert (feedback["role"], feedback["tool_name"]) == ("tool", "validate_bt")
    assert codes(feedback["content"]) == ["unknown_vocabulary"]
    assert [m["tool_name"] for m in server.calls[1]["messages"] if m["role"] == "tool"] == \
        ["get_skill_library", "get_world_vocabulary"]

    state = await fresh.call("get_world_state")
    assert state["held_category"] is None, "send_to_robot from an agent never executes: the operator confirms"
    report = await fresh.call("execute_bt", {"tree_id": outcome.tree_id})
    assert report["world_after"]["held_category"] == "bread"


async def test_ollama_missing_model_says_how_to_pull_it(fresh: RobotSession) -> None:
    with OllamaServer([], models=("gemma3:4b", "qwen3:8b")) as server:
        agent = make_agent("ollama", host=server.url, model="gemma4:31b")
        outcome = await run_agent(fresh, agent, PROMPT)
    assert outcome.kind == "model_error" and outcome.model_error and outcome.model_error.status == 404
    message_ = outcome.reason or ""
    assert "ollama pull gemma4:31b" in message_
    assert "gemma3:4b, qwen3:8b" in message_ and server.url in message_


async def test_ollama_unreachable_server_is_a_clear_error(fresh: RobotSession) -> None:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    agent = OllamaAgent(host=f"http://127.0.0.1:{port}")
    outcome = await run_agent(fresh, agent, PROMPT)
    assert outcome.kind == "model_error"
    assert re.search("cannot reach the Ollama server at http://127.0.0.1:.*ollama serve.*OLLAMA_HOST", outcome.reason or "")


async def test_ollama_refusal_and_host_from_the_environment(monkeypatch: pytest.MonkeyPatch,
                                                           fresh: RobotSession) -> None:
    with OllamaServer([chat("REFUSE: the robot has no skill to speak")]) as server:
        monkeypatch.setenv("OLLAMA_HOST", server.url)
        outcome = await run_agent(fresh, make_agent("ollama"), "Sing a song.")
    assert outcome.kind == "refused" and outcome.reason == "the robot has no skill to speak"


async def test_ollama_budget_is_one_plus_max_retries(fresh: RobotSession) -> None:
    script = [chat("", ("validate_bt", {"bt": BAD})) for _ in range(3)]
    with OllamaServer(script) as server:
        outcome = await run_agent(fresh, OllamaAgent(host=server.url), PROMPT, max_retries=1)
    assert outcome.kind == "never_valid" and outcome.attempts == 2 and len(server.calls) == 2
    assert [e["code"] for e in outcome.errors] == ["unknown_vocabulary"]


# --- registry and helpers -------------------------------------------------------------------


async def test_default_synth_follows_the_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("ANTHROPIC_API_KEY", raising=False)
    monkeypatch.delenv("OLLAMA_HOST", raising=False)
    assert default_synth() == "offline"
    monkeypatch.setenv("OLLAMA_HOST", "127.0.0.1:11434")
    assert default_synth() == "ollama"
    monkeypatch.setenv("ANTHROPIC_API_KEY", KEY)
    assert default_synth() == "claude"


async def test_make_agent_names() -> None:
    assert SYNTHS == ("offline", "claude", "ollama", "claude-code")
    with pytest.raises(ValueError, match="offline, claude, ollama, claude-code"):
        make_agent("gpt")
    assert make_agent("ollama", host="127.0.0.1:1").name == "ollama"
    assert make_agent("claude", api_key=KEY).name == "claude"
    with pytest.raises(ValueError, match="contract"):
        make_agent("offline")


async def test_make_agent_offline_wraps_the_synthesizer(robot: RobotSession) -> None:
    offline = pytest.importorskip("console.agent.offline")
    if not hasattr(offline, "OfflineSynthesizer"):
        pytest.skip("console.agent.offline is still being written")
    agent = make_agent("offline", robot.contract)
    assert agent.name == "offline"
    assert type(agent).__name__ == "TreeSynthesizerAgent"


async def test_refusal_parsing() -> None:
    class NoAttempts:
        attempts: list[Any] = []

    tools: Any = NoAttempts()
    assert final_reply("REFUSE: no speech skill", tools).model_dump() == \
        {"text": "no speech skill", "ending": "refused", "notes": [], "error": None}
    assert final_reply("I would rather chat about it.", tools).ending == "chat_only"
    assert final_reply("Thinking...\n**REFUSE:** no arm\nsorry", tools).text == "no arm sorry"
    assert final_reply("", tools).text == "the agent submitted no tree"


async def test_ollama_parameters_keep_unions_and_enums() -> None:
    schema = {"type": "object", "required": ["bt"], "title": "x",
              "properties": {"bt": {"anyOf": [{"type": "string"}, {"type": "object", "additionalProperties": True}],
                                    "title": "Bt", "description": "The tree."},
                             "format": {"type": "string", "default": "json", "enum": ["json", "xml"]},
                             "timeout_s": {"anyOf": [{"type": "number"}, {"type": "null"}], "title": "Timeout"},
                             "mode": {"anyOf": [{"const": "a"}, {"const": "b"}]}}}
    assert ollama_parameters(schema) == {
        "type": "object", "required": ["bt"],
        "properties": {"bt": {"type": ["string", "object"], "description": "The tree."},
                       "format": {"type": "string", "enum": ["json", "xml"]},
                       "timeout_s": {"type": ["number", "null"], "description": "Timeout"},
                       "mode": {"enum": ["a", "b"]}}}


# --- Claude Code (the CLI, as the paper ran it) ---------------------------------------------


@pytest.fixture
def fake_claude(tmp_path: Any, monkeypatch: pytest.MonkeyPatch) -> Any:
    """A `claude` on PATH that connects to the --mcp-config server and follows FAKE_CLAUDE_SCRIPT."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    cli = bin_dir / "claude"
    cli.write_text(f'#!/bin/sh\nexec "{sys.executable}" "{Path(__file__).with_name("fake_claude_code.py")}" "$@"\n')
    cli.chmod(0o755)
    monkeypatch.setenv("PATH", f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}")
    log = tmp_path / "claude-log.json"
    monkeypatch.setenv("FAKE_CLAUDE_LOG", str(log))

    def script(calls: list[tuple[str, dict[str, Any]]], result: str = "done", **extra: Any) -> Any:
        monkeypatch.setenv("FAKE_CLAUDE_SCRIPT", json.dumps({"calls": calls, "result": result, **extra}))
        return lambda: json.loads(log.read_text())

    return script


async def test_claude_code_not_installed_is_a_clear_error(tmp_path: Any, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("PATH", str(tmp_path))
    monkeypatch.delenv("GRAFT_CLAUDE_CODE_CLI", raising=False)
    with pytest.raises(AgentError, match="Claude Code CLI .* is not installed.*npm install -g @anthropic-ai/claude-code"):
        make_agent("claude-code")


async def test_claude_code_uses_the_robot_tools_through_the_loop(fake_claude: Any, fresh: RobotSession) -> None:
    read_log = fake_claude([("get_skill_library", {}), ("execute_bt", {"tree_id": "x"}),
                            ("validate_bt", {"bt": BAD, "format": "json"}),
                            ("send_to_robot", {"bt": GOOD, "format": "json", "execute": True}),
                            ("validate_bt", {"bt": GOOD})],
                           result="The tree goes to the pantry, looks for bread and picks it.")
    outcome = await run_agent(fresh, make_agent("claude-code", model="sonnet", max_turns=12), PROMPT)
    assert outcome.kind == "valid", outcome
    assert (outcome.synth, outcome.attempts, outcome.valid_at_1) == ("claude-code", 2, False)
    assert outcome.tree == GOOD
    assert outcome.usage == {"input_tokens": 40, "cache_read_input_tokens": 1000, "cache_creation_input_tokens": 500,
                             "output_tokens": 300}, "cache tokens kept apart, as for the Claude API backend"
    assert outcome.turns[0]["cost_usd"] == 0.0123 and outcome.turns[0]["num_turns"] == 6
    assert outcome.cost_usd == 0.0123, "Claude Code's own figure"
    assert "num_turns 6" in outcome.notes

    log = read_log()
    args = log["args"]
    assert args["prompt"] == task_prompt(PROMPT)
    assert args["output-format"] == "json" and args["model"] == "sonnet" and args["max-turns"] == "12"
    assert "--strict-mcp-config" in args["flags"]
    assert "REFUSE:" in args["append-system-prompt"]
    assert "mcp__robot__validate_bt" in args["allowedTools"].split(",")
    assert {"Bash", "Read", "Write"} <= set(args["disallowedTools"].split(","))
    assert log["cwd_entries"] == [], "the CLI runs in an empty directory: nothing to read but the contract"
    server = log["config"]["mcpServers"]["robot"]
    assert server["type"] == "http" and server["url"].startswith("http://127.0.0.1:")
    assert server["headers"]["Authorization"].startswith("Bearer ")
    assert "validate_bt" in log["tools"] and "execute_bt" not in log["tools"]
    assert "get_skill_library" in (log["instructions"] or "")

    calls = log["calls"]
    assert calls[0]["structured"]["skills"]["navigate"]
    assert calls[1] == {"tool": "execute_bt", "denied": True}, "only the synthesis tools are allowed"
    assert codes(calls[2]["text"]) == ["unknown_vocabulary"]
    assert calls[3]["structured"]["validation"]["valid"] is True and calls[3]["structured"]["executed"] is False
    assert calls[4]["is_error"] and "a valid tree was already accepted" in calls[4]["text"]
    state = await fresh.call("get_world_state")
    assert state["held_category"] is None


async def test_claude_code_refusal(fake_claude: Any, fresh: RobotSession) -> None:
    fake_claude([("get_skill_library", {})], result="REFUSE: the robot cannot speak")
    outcome = await run_agent(fresh, make_agent("claude-code"), "Say hello.")
    assert outcome.kind == "refused" and outcome.reason == "the robot cannot speak"


async def test_claude_code_that_hangs_is_stopped(fake_claude: Any, fresh: RobotSession) -> None:
    fake_claude([], sleep=30)
    outcome = await run_agent(fresh, make_agent("claude-code", timeout_s=1), PROMPT)
    assert outcome.kind == "timeout" and "did not finish within 1 s" in (outcome.reason or "")


async def test_claude_code_endpoint_requires_its_token(fresh: RobotSession) -> None:
    import httpx2

    from console.agent.claude_code import serve_tools
    from console.agent.loop import RobotTools
    from console.agent.tooluse import agent_tools

    tools = RobotTools(fresh, max_attempts=1, on_event=ignore)
    async with serve_tools(tools, agent_tools(tools)) as (url, token):
        async with httpx2.AsyncClient() as http:
            denied = await http.post(url, json={"jsonrpc": "2.0", "id": 1, "method": "tools/list"})
            wrong = await http.post(url, json={}, headers={"Authorization": "Bearer nope"})
    assert denied.status_code == wrong.status_code == 401
    assert token and url.endswith("/mcp")
