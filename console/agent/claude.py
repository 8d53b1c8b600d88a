"""Claude as a tool-using agent: it reads the contract and submits trees itself (Anthropic Messages API).

The robot's MCP tools (the synthesis subset) are offered to the model as Anthropic tools; every
``tool_use`` block is answered by calling that tool through :class:`RobotTools` and sending back
a ``tool_result`` (``is_error`` on a robot-side error, with the gate's structured errors in the
content of a failed validation). The conversation ends when a tree is accepted, the attempt
budget is spent, the model stops calling tools, or after ``max_turns`` model calls.
"""

from __future__ import annotations

import os
from typing import Any

from console.agent.loop import AgentReply, RobotTools
from console.agent.tooluse import (AgentError, agent_tools, call_tool, final_reply, should_stop, system_prompt,
                                   task_prompt)

#: The paper ran Sonnet 4.6; override with ``model=`` or GRAFT_CLAUDE_MODEL.
DEFAULT_MODEL = "claude-sonnet-4-6"
NO_KEY = ("Claude needs an Anthropic API key: set ANTHROPIC_API_KEY (export ANTHROPIC_API_KEY=sk-ant-...; "
          "keys are at https://console.anthropic.com/settings/keys), or choose another synthesizer "
          "(--synth offline or --synth ollama).")


class ClaudeAgent:
    """A Claude model driving the robot's tools through the Anthropic Messages API."""

    name = "claude"

    def __init__(self, model: str | None = None, api_key: str | None = None, base_url: str | None = None,
                 max_turns: int = 30, max_tokens: int = 8192, temperature: float | None = None,
                 timeout_s: float = 300.0, max_retries: int = 2) -> None:
        self.model = model or os.environ.get("GRAFT_CLAUDE_MODEL") or DEFAULT_MODEL
        self.api_key = api_key or os.environ.get("ANTHROPIC_API_KEY") or None
        if not self.api_key:
            raise AgentError(NO_KEY)
        self.base_url = base_url or os.environ.get("ANTHROPIC_BASE_URL") or None
        self.max_turns = max_turns
        self.max_tokens = max_tokens
        self.temperature = temperature
        self.timeout_s = timeout_s
        self.max_retries = max_retries

    def _client(self) -> Any:
        import anthropic

        return anthropic.AsyncAnthropic(api_key=self.api_key, base_url=self.base_url, timeout=self.timeout_s,
                                        max_retries=self.max_retries)

    async def run(self, prompt: str, tools: RobotTools) -> AgentReply:
        import anthropic

        offered = [{"name": t.name, "description": t.description, "input_schema": t.input_schema}
                   for t in agent_tools(tools)]
        system = system_prompt(tools)
        messages: list[dict[str, Any]] = [{"role": "user", "content": task_prompt(prompt)}]
        client = self._client()
        text = ""
        try:
            for turn in range(1, self.max_turns + 1):
                extra: dict[str, Any] = {} if self.temperature is None else {"temperature": self.temperature}
                tools.on_event("model_call", {"synth": self.name, "model": self.model, "turn": turn})
                try:
                    response = await client.messages.create(model=self.model, max_tokens=self.max_tokens,
                                                            system=system, messages=messages, tools=offered,
                                                            **extra)
                except anthropic.AuthenticationError as exc:
                    raise AgentError(f"the Anthropic API refused the key in ANTHROPIC_API_KEY: {_api_message(exc)}") from exc
                except anthropic.NotFoundError as exc:
                    raise AgentError(f"the Anthropic API does not know model {self.model!r} "
                                     f"(set GRAFT_CLAUDE_MODEL or --model): {_api_message(exc)}") from exc
                except anthropic.APIConnectionError as exc:
                    raise AgentError(f"cannot reach the Anthropic API at {client.base_url}: {exc}") from exc
                except anthropic.APIStatusError as exc:
                    raise AgentError(f"the Anthropic API answered {exc.status_code}: {_api_message(exc)}") from exc
                usage = response.usage
                tools.record_usage(input_tokens=usage.input_tokens, output_tokens=usage.output_tokens)
                blocks = [_block_param(block) for block in response.content]
                messages.append({"role": "assistant", "content": blocks})
                said = "\n".join(b["text"] for b in blocks if b.get("type") == "text" and b.get("text")).strip()
                text = said or text
                uses = [b for b in blocks if b.get("type") == "tool_use"]
                if response.stop_reason == "refusal":
                    return AgentReply(text=said or "the model declined the task", refused=True)
                if response.stop_reason == "pause_turn":
                    continue  # a long turn paused server-side: send it back as is to let it continue
                if not uses:
                    return final_reply(text, tools)
                results = []
                for use in uses:
                    content, is_error = await call_tool(tools, use["name"], use.get("input"))
                    results.append({"type": "tool_result", "tool_use_id": use["id"], "content": content,
                                    **({"is_error": True} if is_error else {})})
                messages.append({"role": "user", "content": results})
                stop = should_stop(tools)
                if stop is not None:
                    return AgentReply(text=(said + "\n" + stop).strip() if said else stop)
            return final_reply(text or f"stopped after {self.max_turns} model turns", tools,
                               notes=[f"max_turns {self.max_turns} reached"])
        finally:
            await client.close()


def _block_param(block: Any) -> dict[str, Any]:
    """A response content block as a request block (to send the assistant turn back)."""
    kind = getattr(block, "type", None)
    if kind == "text":
        return {"type": "text", "text": block.text}
    if kind == "tool_use":
        return {"type": "tool_use", "id": block.id, "name": block.name, "input": block.input}
    return block.model_dump(mode="json", exclude_none=True)  # thinking, redacted_thinking, ...: back verbatim


def _api_message(exc: Any) -> str:
    body = getattr(exc, "body", None)
    if isinstance(body, dict):
        error = body.get("error")
        if isinstance(error, dict) and error.get("message"):
            return str(error["message"])
    return str(getattr(exc, "message", None) or exc)
