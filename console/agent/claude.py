"""Claude as a tool-using agent: it reads the contract and submits trees itself (Anthropic Messages API).

The robot's MCP tools (the synthesis subset) are offered to the model as Anthropic tools; every
``tool_use`` block is answered by calling that tool through :class:`RobotTools` and sending back
a ``tool_result`` (``is_error`` on a robot-side error, with the gate's structured errors in the
content of a failed validation). The conversation ends when a tree is accepted, the attempt
budget is spent, the model stops calling tools, or after ``max_turns`` model calls.
"""

from __future__ import annotations

import contextlib
import json
import os
from typing import Any

from console.agent.loop import USAGE_KEYS, AgentReply, RobotTools
from console.agent.modelcall import (ModelError, ModelFailure, ServiceTrouble, call_model, check_request_size,
                                     unexpected, with_overrides)
from console.events import ModelCall, ModelTruncated
from console.agent.tooluse import (AgentError, agent_tools, call_tool, final_reply, over_the_cap, should_stop,
                                   system_prompt, task_prompt, truncation_note, turn_limit)
from console.settings import ModelSettings

#: The paper ran Sonnet 4.6; override with ``model=`` or GRAFT_CLAUDE_MODEL.
DEFAULT_MODEL = "claude-sonnet-4-6"
#: The wall-clock limit of one model call when the settings set none.
CALL_TIMEOUT_S = 180.0
#: The most output room a truncated reply is retried with.
MAX_OUTPUT_TOKENS = 64000
NO_KEY = ("Claude needs an Anthropic API key: set ANTHROPIC_API_KEY (export ANTHROPIC_API_KEY=sk-ant-...; "
          "keys are at https://console.anthropic.com/settings/keys), or choose another synthesizer "
          "(--synth offline or --synth ollama).")


class ClaudeAgent:
    """A Claude model driving the robot's tools through the Anthropic Messages API."""

    name = "claude"
    service = "Anthropic API"

    def __init__(self, model: str | None = None, api_key: str | None = None, base_url: str | None = None,
                 max_turns: int = 30, max_tokens: int = 8192, temperature: float | None = None,
                 timeout_s: float | None = None, max_retries: int | None = None,
                 limits: ModelSettings | None = None) -> None:
        self.model = model or os.environ.get("GRAFT_CLAUDE_MODEL") or DEFAULT_MODEL
        self.api_key = api_key or os.environ.get("ANTHROPIC_API_KEY") or None
        if not self.api_key:
            raise AgentError(NO_KEY)
        self.base_url = check_base_url(base_url or os.environ.get("ANTHROPIC_BASE_URL") or None)
        self.max_turns = max_turns
        self.max_tokens = max_tokens
        self.temperature = temperature
        self.limits = with_overrides(limits, CALL_TIMEOUT_S, timeout_s=timeout_s, retries=max_retries)

    def _client(self) -> Any:
        import anthropic

        # one retry policy for every backend (console/agent/modelcall.py): the SDK's own is off
        return anthropic.AsyncAnthropic(api_key=self.api_key, base_url=self.base_url, timeout=self.limits.timeout_s,
                                        max_retries=0)

    async def run(self, prompt: str, tools: RobotTools) -> AgentReply:
        offered = [{"name": t.name, "description": t.description, "input_schema": t.input_schema}
                   for t in agent_tools(tools)]
        system = system_prompt(tools)
        messages: list[dict[str, Any]] = [{"role": "user", "content": task_prompt(prompt)}]
        client = self._client()
        text = ""
        room, widened = self.max_tokens, False
        try:
            for turn in range(1, self.max_turns + 1):
                extra: dict[str, Any] = {} if self.temperature is None else {"temperature": self.temperature}
                check_request_size(messages, self.limits, self.service)
                tools.on_event(ModelCall(synth=self.name, model=self.model, turn=turn, max_tokens=room))

                async def create(room: int = room, extra: dict[str, Any] = extra) -> Any:
                    return await client.messages.create(model=self.model, max_tokens=room, system=system,
                                                        messages=messages, tools=offered, **extra)

                response = await call_model(create, service=self.service, policy=self.limits,
                                            classify=self._classify, on_event=tools.on_event)
                stop_reason = getattr(response, "stop_reason", None)
                tools.model_turn(turn, _usage(getattr(response, "usage", None)), stop_reason)
                content = self._content(response)
                raw_inputs: dict[str, Any] = {}
                blocks = [b for b in (_block_param(block, raw_inputs) for block in content) if b is not None]
                said = "\n".join(str(b.get("text") or "") for b in blocks if b.get("type") == "text").strip()
                if stop_reason == "max_tokens" or stop_reason == "model_context_window_exceeded":
                    if stop_reason == "max_tokens" and not widened and room < MAX_OUTPUT_TOKENS:
                        bigger = min(room * 2, MAX_OUTPUT_TOKENS)  # once, with more room; the model is told
                        tools.on_event(ModelTruncated(turn=turn, limit=room, room=bigger, retry=True))
                        _tell(messages, truncation_note(room, bigger))
                        room, widened = bigger, True
                        continue
                    tools.on_event(ModelTruncated(turn=turn, limit=room, retry=False, stop_reason=stop_reason))
                    return AgentReply(text=f"the reply was cut off ({stop_reason}, {room} tokens)"
                                      + (f": {said}" if said else ""), ending="truncated")
                messages.append({"role": "assistant", "content": blocks or [{"type": "text", "text": "(no reply)"}]})
                text = said or text
                uses = [b for b in blocks if b.get("type") == "tool_use"]
                if stop_reason == "refusal":
                    return AgentReply(text=said or "the model declined the task", ending="refused")
                if stop_reason == "pause_turn":
                    continue  # a long turn paused server-side: send it back as is to let it continue
                if not uses:
                    return final_reply(text, tools)
                messages.append({"role": "user", "content": await self._answer(uses, raw_inputs, tools)})
                stop = should_stop(tools)
                if stop is not None:
                    return AgentReply(text=(said + "\n" + stop).strip() if said else stop)
            return turn_limit(text, self.max_turns, tools)
        finally:
            with contextlib.suppress(Exception):
                await client.close()

    async def _answer(self, uses: list[dict[str, Any]], raw_inputs: dict[str, Any],
                      tools: RobotTools) -> list[dict[str, Any]]:
        """A tool_result for every tool_use (the API requires one each): the first
        ``max_tool_calls`` are run, the rest answered with an error that says so."""
        results = []
        for n, use in enumerate(uses, start=1):
            if n > self.limits.max_tool_calls:
                content, is_error = over_the_cap(n, self.limits.max_tool_calls), True
            else:
                content, is_error = await call_tool(tools, use["name"], raw_inputs.get(use["id"], use["input"]))
            results.append({"type": "tool_result", "tool_use_id": use["id"], "content": content,
                            **({"is_error": True} if is_error else {})})
        return results

    def _content(self, response: Any) -> list[Any]:
        """The reply's content blocks; a reply that is not a Messages API message is a model error."""
        if isinstance(response, (str, bytes)) or not hasattr(response, "content"):
            start = " ".join(str(response)[:60].split())
            raise ModelFailure("model_error", ModelError(
                service=self.service, status=200, error_type="not_a_message",
                message=f"the {self.service} at {self.base_url or 'api.anthropic.com'} answered with something that "
                        f"is not a Messages API reply ({start!r}…): is ANTHROPIC_BASE_URL right?"))
        content = response.content
        if not isinstance(content, list):
            raise ModelFailure("model_error", ModelError(service=self.service, status=200, error_type="no_content",
                                                         message=f"the {self.service} reply has no content "
                                                                 f"(content: {content!r})"))
        return content

    def _classify(self, exc: BaseException) -> ServiceTrouble:
        import anthropic

        where = self.base_url or "https://api.anthropic.com"
        if isinstance(exc, anthropic.APITimeoutError):
            return ServiceTrouble(f"the {self.service} at {where} did not answer in time", timeout=True,
                                  error_type="timeout")
        if isinstance(exc, anthropic.APIConnectionError):
            return ServiceTrouble(f"the connection to the {self.service} at {where} failed: {_one_line(exc)}",
                                  retryable=True, error_type="connection_error")
        if isinstance(exc, anthropic.APIStatusError):
            status, kind = exc.status_code, _error_type(exc)
            if isinstance(exc, anthropic.AuthenticationError):
                message = f"the {self.service} refused the key in ANTHROPIC_API_KEY: {_api_message(exc)}"
            elif isinstance(exc, anthropic.NotFoundError):
                message = (f"the {self.service} does not know model {self.model!r} (choose one with --model or "
                           f"GRAFT_CLAUDE_MODEL): {_api_message(exc)}")
            else:
                message = f"the {self.service} answered {status} ({kind or 'error'}): {_api_message(exc)}"
            retryable = status in (408, 409, 429) or status >= 500
            should = (getattr(getattr(exc, "response", None), "headers", None) or {}).get("x-should-retry")
            retryable = {"true": True, "false": False}.get(str(should).lower(), retryable)  # the API's own say
            return ServiceTrouble(message, retryable=retryable, status=status, error_type=kind,
                                  retry_after_s=_retry_after(getattr(exc, "response", None)))
        if isinstance(exc, (UnicodeDecodeError, json.JSONDecodeError)):
            return ServiceTrouble(f"the {self.service} at {where} answered with a body that is not "
                                  f"{'valid UTF-8' if isinstance(exc, UnicodeDecodeError) else 'JSON'}",
                                  status=200, error_type=type(exc).__name__)
        error = unexpected(self.service, exc)
        return ServiceTrouble(error.message, error_type=error.error_type)


def check_base_url(url: str | None) -> str | None:
    """The base URL as the SDK wants it. One ending in /v1 would send requests to /v1/v1/messages
    (a 404 that blames the model): say so before anything is sent."""
    if url and url.rstrip("/").endswith("/v1"):
        raise AgentError(f"ANTHROPIC_BASE_URL ends in /v1 ({url}), but the Anthropic SDK adds /v1/messages itself: "
                         f"set it to {url.rstrip('/')[:-3] or url} instead")
    return url


def _tell(messages: list[dict[str, Any]], note: str) -> None:
    """Add ``note`` to the last (user) message, so the model reads it on the next turn."""
    last = messages[-1]
    content = last["content"]
    blocks = [{"type": "text", "text": content}] if isinstance(content, str) else list(content)
    last["content"] = [*blocks, {"type": "text", "text": note}]


def _usage(usage: Any) -> dict[str, Any] | None:
    """The tokens of one reply, cache reads and writes included; None when the reply has none."""
    if usage is None:
        return None
    return {key: getattr(usage, key, None) for key in USAGE_KEYS}


def _retry_after(response: Any) -> float | None:
    headers = getattr(response, "headers", None) or {}
    for key, scale in (("retry-after-ms", 0.001), ("retry-after", 1.0)):
        value = headers.get(key)
        if value is None:
            continue
        try:
            return float(value) * scale
        except ValueError:
            continue
    return None


def _error_type(exc: Any) -> str | None:
    body = getattr(exc, "body", None)
    error = body.get("error") if isinstance(body, dict) else None
    return str(error["type"]) if isinstance(error, dict) and error.get("type") else None


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split())[:300] or type(exc).__name__


def _block_param(block: Any, raw_inputs: dict[str, Any]) -> dict[str, Any] | None:
    """A response content block as a request block (to send the assistant turn back). A tool_use
    whose input is not a JSON object is sent back with an empty one (the API would refuse the
    turn otherwise) and its raw input kept aside in ``raw_inputs`` for the error the model gets."""
    kind = getattr(block, "type", None)
    if kind == "text":
        return {"type": "text", "text": str(getattr(block, "text", None) or "")}
    if kind == "tool_use":
        raw = getattr(block, "input", None)
        use = {"type": "tool_use", "id": str(getattr(block, "id", "")), "name": str(getattr(block, "name", "")),
               "input": raw if isinstance(raw, dict) else {}}
        if not isinstance(raw, dict):
            raw_inputs[use["id"]] = raw
        return use
    dump = getattr(block, "model_dump", None)
    return dump(mode="json", exclude_none=True) if dump else None  # thinking, ...: back verbatim


def _api_message(exc: Any) -> str:
    body = getattr(exc, "body", None)
    if isinstance(body, dict):
        error = body.get("error")
        if isinstance(error, dict) and error.get("message"):
            return str(error["message"])
    return str(getattr(exc, "message", None) or exc)
