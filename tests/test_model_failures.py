"""What real model APIs do, and what the backends make of it: each case against a scripted server.

Every case runs ``run_agent`` with the real SDK client (Anthropic, Ollama) talking to a scripted
server on 127.0.0.1 (tests/llm_servers.py) that misbehaves the way services do: it chats instead of
calling tools, drops ``usage``, serves an HTML page, never answers, trickles, asks to retry in an
hour, is overloaded for good, resets the connection, truncates a tool call, sends a string as tool
input, floods the turn with tool calls, sends megabytes of text or bytes that are not UTF-8. The
tool calls reach a real ``graft serve`` over stdio. Each test is bounded in time (``bounded``).
"""

from __future__ import annotations

import asyncio
import json
import time
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from typing import Any

import pytest

from console.agent.claude import ClaudeAgent
from console.agent.loop import AgentOutcome, run_agent
from console.agent.ollama import OllamaAgent
from console.agent.tooluse import AgentError
from console.session import RobotSession
from console.settings import ModelSettings
from tests.llm_servers import (AnthropicServer, Hang, OllamaServer, Raw, Reset, Trickle, api_error, chat, message,
                               text, tool_use)
from tests.trees import pick_from
from tests.robot_sessions import fresh, robot  # noqa: F401 (fixtures)

pytestmark = pytest.mark.asyncio(loop_scope="module")

KEY = "sk-ant-test"
PROMPT = "Bring me the bread from the pantry."
GOOD = {"root": pick_from("pantry", "bread")}
#: Fast limits for the tests: small waits, so a retry storm takes well under a second.
FAST = ModelSettings(timeout_s=10, retries=3, backoff_s=0.05, backoff_max_s=0.2, retry_after_cap_s=0.3,
                     max_tool_calls=4, text_cap=500)
HTML = Raw(200, b"<html><body><h1>Welcome to nginx!</h1></body></html>", "text/html")
NOT_UTF8 = b'{"id": "msg_1", "type": "message", "content": [{"type": "text", "text": "caf\xe9"}]}'


@asynccontextmanager
async def bounded(seconds: float) -> AsyncIterator[dict[str, float]]:
    """Fail (instead of hanging the suite) when the body takes longer than ``seconds``."""
    clock = {"start": time.monotonic()}
    async with asyncio.timeout(seconds):
        yield clock
    clock["elapsed"] = time.monotonic() - clock["start"]


def claude(server: AnthropicServer, limits: ModelSettings = FAST, **options: Any) -> ClaudeAgent:
    return ClaudeAgent(api_key=KEY, base_url=server.url, limits=limits, **options)


def ollama(server: OllamaServer, limits: ModelSettings = FAST, **options: Any) -> OllamaAgent:
    return OllamaAgent(host=server.url, limits=limits, **options)


async def run(fresh: RobotSession, agent: Any, events: list[tuple[str, dict[str, Any]]] | None = None,
              prompt: str = PROMPT) -> AgentOutcome:
    sink = (lambda event: events.append((event.kind, event.data()))) if events is not None else None
    return await run_agent(fresh, agent, prompt, max_retries=3, on_event=sink, intent_check="off")


def overloaded(**headers: str) -> Raw:
    return Raw.json(529, {"type": "error", "error": {"type": "overloaded_error", "message": "Overloaded"}}, **headers)


# --- honest outcomes ----------------------------------------------------------------------------


async def test_claude_chat_only_is_not_a_refusal(fresh: RobotSession) -> None:
    async with bounded(20):
        with AnthropicServer([message(text("Bread is in the pantry. You could fetch it yourself."))]) as server:
            outcome = await run(fresh, claude(server))
    assert outcome.kind == "chat_only" and outcome.attempts == 0
    assert "fetch it yourself" in (outcome.reason or "")


async def test_claude_refusal_stop_reason_is_a_refusal(fresh: RobotSession) -> None:
    async with bounded(20):
        with AnthropicServer([message(text(""), stop_reason="refusal")]) as server:
            outcome = await run(fresh, claude(server))
    assert outcome.kind == "refused" and outcome.reason == "the model declined the task"


async def test_ollama_chat_only_is_not_a_refusal(fresh: RobotSession) -> None:
    async with bounded(20):
        with OllamaServer([chat("Sure! Bread is great.")]) as server:
            outcome = await run(fresh, ollama(server))
    assert outcome.kind == "chat_only" and outcome.attempts == 0


# --- malformed replies --------------------------------------------------------------------------


@pytest.mark.parametrize("usage", ["missing", "null"])
async def test_claude_reply_without_usage_counts_nothing_and_goes_on(fresh: RobotSession, usage: str) -> None:
    first = message(tool_use("validate_bt", {"bt": GOOD, "format": "json"}))
    if usage == "missing":
        del first["usage"]
    else:
        first["usage"] = None
    async with bounded(20):
        with AnthropicServer([first]) as server:
            outcome = await run(fresh, claude(server))
    assert outcome.kind == "valid" and outcome.attempts == 1
    assert outcome.usage == {}
    assert outcome.turns[0]["note"] == "the reply carried no usage"


async def test_claude_reply_with_null_content_is_a_model_error(fresh: RobotSession) -> None:
    reply = message(text("x"))
    reply["content"] = None
    async with bounded(20):
        with AnthropicServer([reply]) as server:
            outcome = await run(fresh, claude(server))
    assert outcome.kind == "model_error" and outcome.model_error is not None
    assert outcome.model_error.error_type == "no_content" and "no content" in (outcome.reason or "")
    assert outcome.usage["input_tokens"] == 100, "the tokens of the broken reply are still counted"


async def test_claude_html_page_with_200_is_a_model_error_naming_the_base_url(fresh: RobotSession) -> None:
    async with bounded(20):
        with AnthropicServer([HTML]) as server:
            outcome = await run(fresh, claude(server))
    assert outcome.kind == "model_error"
    assert "is not a Messages API reply" in (outcome.reason or "") and "ANTHROPIC_BASE_URL" in (outcome.reason or "")
    assert "\n" not in (outcome.reason or ""), "one line"


async def test_claude_body_that_is_not_utf8_is_a_model_error(fresh: RobotSession) -> None:
    async with bounded(20):
        with AnthropicServer([Raw(200, NOT_UTF8)]) as server:
            outcome = await run(fresh, claude(server))
    assert outcome.kind == "model_error" and "not valid UTF-8" in (outcome.reason or "")


async def test_ollama_null_message_html_and_bad_bytes_are_model_errors(fresh: RobotSession) -> None:
    broken = chat("x")
    broken["message"] = None
    async with bounded(30):
        for entry, words in ((broken, "has no message"), (HTML, "not JSON"), (Raw(200, b'{"message": "\xff"}'),
                                                                            "not valid UTF-8")):
            with OllamaServer([entry]) as server:
                outcome = await run(fresh, ollama(server))
            assert outcome.kind == "model_error", (words, outcome)
            assert words in (outcome.reason or ""), outcome.reason


async def test_claude_string_tool_input_is_a_tool_error_never_echoed_back(fresh: RobotSession) -> None:
    bad = tool_use("validate_bt")
    bad["input"] = '{"bt": {"root": '  # what a model sends when its JSON broke
    script = [message(bad), message(tool_use("validate_bt", {"bt": GOOD, "format": "json"}))]
    async with bounded(20):
        with AnthropicServer(script) as server:
            outcome = await run(fresh, claude(server))
            second = server.calls[1]
    assert outcome.kind == "valid" and outcome.attempts == 1, "the broken call is not an attempt"
    echoed = second["messages"][1]["content"][0]
    assert echoed["type"] == "tool_use" and echoed["input"] == {}, "the invalid input is not sent back"
    result = second["messages"][2]["content"][0]
    assert result["is_error"] and "must be a JSON object, got a string" in result["content"]


async def test_ollama_string_tool_arguments_are_a_tool_error(fresh: RobotSession) -> None:
    script = [chat("", ("validate_bt", "{not json")),  # the SDK's own models would refuse the whole reply
              chat("", ("validate_bt", json.dumps({"bt": GOOD, "format": "json"})))]  # a JSON string is read
    async with bounded(20):
        with OllamaServer(script) as server:
            outcome = await run(fresh, ollama(server))
            second = server.calls[1]["messages"]
    assert outcome.kind == "valid" and outcome.attempts == 1
    assert second[2]["tool_calls"][0]["function"]["arguments"] == {}
    assert second[3]["role"] == "tool" and "must be a JSON object, got a string" in second[3]["content"]


async def test_claude_unknown_tool_is_a_tool_error(fresh: RobotSession) -> None:
    script = [message(tool_use("make_coffee", {"strength": 3})), message(text("REFUSE: no coffee skill"))]
    async with bounded(20):
        with AnthropicServer(script) as server:
            outcome = await run(fresh, claude(server))
            result = server.calls[1]["messages"][2]["content"][0]
    assert result["is_error"] and "make_coffee is not available" in result["content"]
    assert outcome.kind == "refused"


# --- bounded waits and retries ------------------------------------------------------------------


async def test_claude_server_that_never_answers_ends_at_the_model_timeout(fresh: RobotSession) -> None:
    limits = FAST.model_copy(update={"timeout_s": 2})
    async with bounded(20) as clock:
        with AnthropicServer([Hang(60)]) as server:
            outcome = await run(fresh, claude(server, limits))
    assert outcome.kind == "timeout"
    assert clock["elapsed"] < 6, clock
    assert "did not answer within 2 s" in (outcome.reason or "")


async def test_claude_trickling_server_ends_at_the_model_timeout(fresh: RobotSession) -> None:
    limits = FAST.model_copy(update={"timeout_s": 2})
    slow = Trickle(Raw.json(200, message(text("REFUSE: too slow"))), interval=0.2)
    async with bounded(20) as clock:
        with AnthropicServer([slow]) as server:
            outcome = await run(fresh, claude(server, limits))
    assert outcome.kind == "timeout" and clock["elapsed"] < 6, (outcome, clock)


async def test_ollama_hang_and_trickle_end_at_the_model_timeout(fresh: RobotSession) -> None:
    limits = FAST.model_copy(update={"timeout_s": 2})
    async with bounded(30) as clock:
        for entry in (Hang(60), Trickle(Raw.json(200, chat("REFUSE: slow")), interval=0.2)):
            with OllamaServer([entry]) as server:
                outcome = await run(fresh, ollama(server, limits))
            assert outcome.kind == "timeout", outcome
    assert clock["elapsed"] < 12, clock


async def test_the_whole_synthesis_has_a_deadline(fresh: RobotSession) -> None:
    limits = FAST.model_copy(update={"timeout_s": 30, "synthesis_timeout_s": 1.5})
    slow_turns = [lambda _: (time.sleep(0.6), message(tool_use("get_bt_operators")))[1] for _ in range(10)]
    async with bounded(20) as clock:
        with AnthropicServer(slow_turns) as server:
            outcome = await run(fresh, claude(server, limits))
    assert outcome.kind == "timeout" and "the synthesis took longer than 1.5 s" in (outcome.reason or "")
    assert clock["elapsed"] < 6


async def test_claude_retry_after_an_hour_is_capped_and_shown(fresh: RobotSession) -> None:
    limited = Raw.json(429, {"type": "error", "error": {"type": "rate_limit_error", "message": "slow down"}},
                       retry_after="3600")
    events: list[tuple[str, dict[str, Any]]] = []
    async with bounded(20) as clock:
        with AnthropicServer([limited, message(tool_use("validate_bt", {"bt": GOOD}))]) as server:
            outcome = await run(fresh, claude(server), events)
    assert outcome.kind == "valid"
    assert clock["elapsed"] < 5, "retry-after: 3600 is not obeyed past the cap"
    (retry,) = [data for kind, data in events if kind == "model_retry"]
    assert retry["wait_s"] <= FAST.retry_after_cap_s
    assert retry["line"].startswith("Anthropic API rate limited, retrying in 0 s (2/4)")


async def test_claude_overload_storm_ends_as_a_model_error_with_status_and_type(fresh: RobotSession) -> None:
    events: list[tuple[str, dict[str, Any]]] = []
    async with bounded(20) as clock:
        with AnthropicServer([overloaded()], repeat=True) as server:
            outcome = await run(fresh, claude(server), events)
            tries = len(server.calls)
    assert outcome.kind == "model_error" and outcome.model_error is not None
    assert (outcome.model_error.service, outcome.model_error.status, outcome.model_error.error_type) == \
        ("Anthropic API", 529, "overloaded_error")
    assert tries == FAST.retries + 1 and "gave up after 4 tries" in (outcome.reason or "")
    lines = [data["line"] for kind, data in events if kind == "model_retry"]
    assert len(lines) == 3 and all("Anthropic API overloaded, retrying in" in line for line in lines)
    assert clock["elapsed"] < 5


async def test_claude_retries_stop_when_the_deadline_leaves_no_room(fresh: RobotSession) -> None:
    limits = FAST.model_copy(update={"timeout_s": 1.0, "retries": 10, "backoff_s": 0.4, "backoff_max_s": 0.8})
    async with bounded(20) as clock:
        with AnthropicServer([overloaded()], repeat=True) as server:
            outcome = await run(fresh, claude(server, limits))
    # either the next wait would pass the limit, or the limit ran out during the last try
    assert (outcome.kind == "model_error" and "no time left for another try" in (outcome.reason or "")) or \
        (outcome.kind == "timeout" and "before that: the Anthropic API answered 529" in (outcome.reason or "")), outcome
    assert len(server.calls) < 6 and clock["elapsed"] < 3


async def test_claude_connection_reset_is_retried(fresh: RobotSession) -> None:
    async with bounded(20):
        with AnthropicServer([Reset(), message(tool_use("validate_bt", {"bt": GOOD}))]) as server:
            outcome = await run(fresh, claude(server))
    assert outcome.kind == "valid" and len(server.calls) == 2


async def test_ollama_busy_and_reset_are_retried(fresh: RobotSession) -> None:
    events: list[tuple[str, dict[str, Any]]] = []
    script = [(503, {"error": "server busy, please try again.  maximum pending requests exceeded"}), Reset(),
              chat("", ("validate_bt", {"bt": GOOD}))]
    async with bounded(20):
        with OllamaServer(script) as server:
            outcome = await run(fresh, ollama(server), events)
    assert outcome.kind == "valid" and len(server.calls) == 3
    lines = [data["line"] for kind, data in events if kind == "model_retry"]
    assert lines[0].startswith(f"Ollama server at {server.url} busy (503), retrying in")
    assert "failed: " in lines[1] or "dropped the connection" in lines[1]
    assert not any(line.rstrip().endswith("failed:") for line in lines)


async def test_ollama_busy_for_good_is_a_model_error(fresh: RobotSession) -> None:
    async with bounded(20):
        with OllamaServer([(503, {"error": "server busy"})], repeat=True) as server:
            outcome = await run(fresh, ollama(server))
    assert outcome.kind == "model_error" and outcome.model_error and outcome.model_error.status == 503
    assert len(server.calls) == FAST.retries + 1


async def test_a_wrong_key_is_not_retried(fresh: RobotSession) -> None:
    async with bounded(20):
        with AnthropicServer([]) as server:
            agent = ClaudeAgent(api_key="sk-ant-wrong", base_url=server.url, limits=FAST)
            outcome = await run(fresh, agent)
    assert outcome.kind == "model_error" and len(server.requests) == 1


# --- truncation -------------------------------------------------------------------------------


async def test_claude_truncated_tool_call_is_retried_with_more_room_and_never_gated(fresh: RobotSession) -> None:
    cut = message(tool_use("validate_bt", {"bt": {"root": {"type": "sequence"}}}), stop_reason="max_tokens")
    script = [cut, message(tool_use("validate_bt", {"bt": GOOD}))]
    async with bounded(20):
        with AnthropicServer(script) as server:
            outcome = await run(fresh, claude(server, max_tokens=1000))
            second = server.calls[1]
    assert outcome.kind == "valid" and outcome.attempts == 1, "the truncated call was not an attempt"
    assert second["max_tokens"] == 2000
    note = second["messages"][-1]["content"][-1]
    assert note["type"] == "text" and "cut off at the output limit (1000 tokens)" in note["text"]
    assert len(second["messages"]) == 1, "the cut-off turn is not sent back"


async def test_claude_truncated_twice_is_truncated(fresh: RobotSession) -> None:
    cut = message(text("Let me think about this at great length"), stop_reason="max_tokens")
    async with bounded(20):
        with AnthropicServer([cut, cut, cut]) as server:
            outcome = await run(fresh, claude(server, max_tokens=1000))
    assert outcome.kind == "truncated" and outcome.attempts == 0
    assert [c["max_tokens"] for c in server.calls] == [1000, 2000], "one retry with more room, not a series"


async def test_ollama_length_is_retried_with_more_context_then_truncated(fresh: RobotSession) -> None:
    cut = chat("", ("validate_bt", {"bt": {"root": {}}}), done_reason="length")
    async with bounded(20):
        with OllamaServer([cut, cut]) as server:
            outcome = await run(fresh, ollama(server, num_ctx=8192))
            calls = server.calls
    assert outcome.kind == "truncated" and outcome.attempts == 0
    assert [c["options"]["num_ctx"] for c in calls] == [8192, 16384]
    assert "cut off" in calls[1]["messages"][-1]["content"]


# --- limits -------------------------------------------------------------------------------------


async def test_claude_tool_call_flood_runs_only_the_cap(fresh: RobotSession) -> None:
    flood = message(*[tool_use("get_bt_operators") for _ in range(40)])
    events: list[tuple[str, dict[str, Any]]] = []
    async with bounded(30):
        with AnthropicServer([flood, message(text("REFUSE: enough"))]) as server:
            outcome = await run(fresh, claude(server), events)
            results = server.calls[1]["messages"][2]["content"]
    assert len([1 for kind, _ in events if kind == "tool_call"]) == FAST.max_tool_calls
    assert len(results) == 40, "every tool_use gets its tool_result"
    assert sum(bool(r.get("is_error")) for r in results) == 40 - FAST.max_tool_calls
    assert "at most 4 tool calls are run per turn" in results[-1]["content"]
    assert outcome.kind == "refused"


async def test_ollama_tool_call_flood_runs_only_the_cap(fresh: RobotSession) -> None:
    flood = chat("", *[("get_bt_operators", {}) for _ in range(40)])
    events: list[tuple[str, dict[str, Any]]] = []
    async with bounded(30):
        with OllamaServer([flood, chat("REFUSE: enough")]) as server:
            outcome = await run(fresh, ollama(server), events)
    assert len([1 for kind, _ in events if kind == "tool_call"]) == FAST.max_tool_calls
    assert outcome.kind == "refused"


async def test_huge_text_is_capped_in_the_outcome(fresh: RobotSession) -> None:
    huge = "REFUSE: " + "no " * 2_000_000
    async with bounded(30):
        with AnthropicServer([message(text(huge))]) as server:
            outcome = await run(fresh, claude(server))
    assert outcome.kind == "refused"
    assert len(outcome.reason or "") < FAST.text_cap + 100 and "characters)" in (outcome.reason or "")


async def test_a_conversation_past_the_request_cap_is_not_sent(fresh: RobotSession) -> None:
    limits = FAST.model_copy(update={"max_request_bytes": 20_000})
    async with bounded(30):
        with AnthropicServer([message(tool_use("get_skill_library"))], repeat=True) as server:
            outcome = await run(fresh, claude(server, limits))
    assert outcome.kind == "model_error" and outcome.model_error and outcome.model_error.error_type == "request_too_large"


# --- configuration ------------------------------------------------------------------------------


async def test_a_base_url_ending_in_v1_is_explained() -> None:
    with pytest.raises(AgentError, match=r"ends in /v1 .*adds /v1/messages itself: set it to http://127.0.0.1:9"):
        ClaudeAgent(api_key=KEY, base_url="http://127.0.0.1:9/v1")


async def test_an_unexpected_exception_in_a_backend_is_a_model_error(fresh: RobotSession) -> None:
    class Broken(ClaudeAgent):
        def _client(self) -> Any:
            raise KeyError("surprise")

    async with bounded(20):
        outcome = await run(fresh, Broken(api_key=KEY, limits=FAST))
    assert outcome.kind == "model_error" and outcome.model_error is not None
    assert outcome.model_error.error_type == "KeyError" and "unexpected KeyError" in (outcome.reason or "")


async def test_a_submission_refused_before_the_gate_is_said_and_not_counted(fresh: RobotSession) -> None:
    events: list[tuple[str, dict[str, Any]]] = []
    script = [message(tool_use("validate_bt", {"format": "json"})), message(tool_use("validate_bt", {"bt": GOOD}))]
    async with bounded(20):
        with AnthropicServer(script) as server:
            outcome = await run(fresh, claude(server), events)
    assert outcome.kind == "valid" and outcome.attempts == 1
    kinds = [(kind, data.get("n")) for kind, data in events if kind.startswith("attempt_")]
    assert kinds == [("attempt_submitted", 1), ("attempt_not_gated", 1), ("attempt_submitted", 1),
                     ("attempt_valid", 1)]


async def test_the_api_s_x_should_retry_false_is_obeyed(fresh: RobotSession) -> None:
    no = Raw.json(529, {"type": "error", "error": {"type": "overloaded_error", "message": "Overloaded"}},
                  x_should_retry="false")
    async with bounded(20):
        with AnthropicServer([no], repeat=True) as server:
            outcome = await run(fresh, claude(server))
    assert outcome.kind == "model_error" and len(server.calls) == 1


async def test_each_backend_has_its_own_call_limit_unless_the_settings_set_one() -> None:
    assert ClaudeAgent(api_key=KEY).limits.timeout_s == 180
    assert OllamaAgent().limits.timeout_s == 600, "a large local model is slow"
    both = ModelSettings(timeout_s=42)
    assert ClaudeAgent(api_key=KEY, limits=both).limits.timeout_s == OllamaAgent(limits=both).limits.timeout_s == 42
