"""A local model served by Ollama as a tool-using agent (``/api/chat`` with ``tools``).

The same loop as the Claude agent over Ollama's wire format: the robot's tools are offered as
``{"type": "function", "function": {name, description, parameters}}``, the model answers with
``message.tool_calls``, and each result goes back as a ``{"role": "tool", "tool_name": ...}``
message. The paper ran Gemma4:31b this way.
"""

from __future__ import annotations

import os
from typing import Any

from console.agent.loop import AgentReply, RobotTools
from console.agent.tooluse import (AgentError, agent_tools, call_tool, final_reply, should_stop, system_prompt,
                                   task_prompt)

DEFAULT_MODEL = "gemma4:31b"
DEFAULT_HOST = "http://127.0.0.1:11434"
#: Ollama's own default context (a few thousand tokens) cannot hold a contract; ask for more.
DEFAULT_NUM_CTX = 32768


class OllamaAgent:
    """A model on an Ollama server driving the robot's tools."""

    name = "ollama"

    def __init__(self, model: str | None = None, host: str | None = None, max_turns: int = 30,
                 num_ctx: int | None = DEFAULT_NUM_CTX, temperature: float | None = None,
                 think: bool | str | None = None, keep_alive: str | float | None = None,
                 timeout_s: float = 600.0) -> None:
        self.model = model or os.environ.get("GRAFT_OLLAMA_MODEL") or DEFAULT_MODEL
        self.host = host or os.environ.get("OLLAMA_HOST") or DEFAULT_HOST
        self.max_turns = max_turns
        self.num_ctx = num_ctx
        self.temperature = temperature
        self.think = think
        self.keep_alive = keep_alive
        self.timeout_s = timeout_s

    def _client(self) -> Any:
        import ollama

        return ollama.AsyncClient(host=self.host, timeout=self.timeout_s)

    def _options(self) -> dict[str, Any] | None:
        options: dict[str, Any] = {}
        if self.num_ctx:
            options["num_ctx"] = self.num_ctx
        if self.temperature is not None:
            options["temperature"] = self.temperature
        return options or None

    async def run(self, prompt: str, tools: RobotTools) -> AgentReply:
        offered = [{"type": "function", "function": {"name": t.name, "description": t.description,
                                                     "parameters": ollama_parameters(t.input_schema)}}
                   for t in agent_tools(tools)]
        messages: list[dict[str, Any]] = [{"role": "system", "content": system_prompt(tools)},
                                          {"role": "user", "content": task_prompt(prompt)}]
        client = self._client()
        text = ""
        try:
            for turn in range(1, self.max_turns + 1):
                tools.on_event("model_call", {"synth": self.name, "model": self.model, "turn": turn})
                response = await self._chat(client, messages, offered)
                tools.record_usage(input_tokens=response.prompt_eval_count or 0,
                                   output_tokens=response.eval_count or 0)
                message = response.message
                said = (message.content or "").strip()
                text = said or text
                calls = list(message.tool_calls or [])
                assistant: dict[str, Any] = {"role": "assistant", "content": message.content or ""}
                if message.thinking:
                    assistant["thinking"] = message.thinking
                if calls:
                    assistant["tool_calls"] = [{"function": {"name": c.function.name,
                                                             "arguments": dict(c.function.arguments or {})}}
                                               for c in calls]
                messages.append(assistant)
                if not calls:
                    return final_reply(text, tools)
                for c in calls:
                    content, _ = await call_tool(tools, c.function.name, dict(c.function.arguments or {}))
                    messages.append({"role": "tool", "content": content, "tool_name": c.function.name})
                stop = should_stop(tools)
                if stop is not None:
                    return AgentReply(text=(said + "\n" + stop).strip() if said else stop)
            return final_reply(text or f"stopped after {self.max_turns} model turns", tools,
                               notes=[f"max_turns {self.max_turns} reached"])
        finally:
            await _close(client)

    async def _chat(self, client: Any, messages: list[dict[str, Any]], offered: list[dict[str, Any]]) -> Any:
        import httpx
        import ollama

        try:
            return await client.chat(model=self.model, messages=messages, tools=offered, stream=False,
                                     options=self._options(), think=self.think, keep_alive=self.keep_alive)
        except ollama.ResponseError as exc:
            if exc.status_code == 404 and "not found" in str(exc.error).lower():
                raise AgentError(f"the Ollama server at {self.host} has no model {self.model!r}: "
                                 f"run `ollama pull {self.model}`{await _available(client)}") from exc
            if exc.status_code == 400 and "does not support tools" in str(exc.error).lower():
                raise AgentError(f"model {self.model!r} on {self.host} cannot call tools: "
                                 f"choose a model with tool support (e.g. {DEFAULT_MODEL})") from exc
            raise AgentError(f"the Ollama server at {self.host} answered {exc.status_code}: {exc.error}") from exc
        except ConnectionError as exc:
            raise AgentError(f"cannot reach the Ollama server at {self.host}: start it with `ollama serve`, "
                             "or set OLLAMA_HOST to where it runs") from exc
        except httpx.TimeoutException as exc:
            raise AgentError(f"the Ollama server at {self.host} did not answer within {self.timeout_s:g} s "
                             f"(is {self.model!r} still loading?)") from exc
        except httpx.HTTPError as exc:
            raise AgentError(f"talking to the Ollama server at {self.host} failed: {exc}") from exc


def ollama_parameters(schema: dict[str, Any]) -> dict[str, Any]:
    """An MCP input schema in the shape Ollama's Tool model keeps.

    The SDK validates tools into a model whose properties know only type/items/description/enum
    and silently drops anything else, so ``anyOf: [{type: object}, {type: string}]`` would arrive
    as an untyped property. Collapse such unions into a list of types and keep the rest.
    """
    properties = {}
    for name, prop in (schema.get("properties") or {}).items():
        if not isinstance(prop, dict):
            continue
        out: dict[str, Any] = {}
        types = _types(prop)
        if types:
            out["type"] = types[0] if len(types) == 1 else types
        description = prop.get("description") or prop.get("title")
        if description:
            out["description"] = str(description)
        enum = prop.get("enum") or _const_enum(prop)
        if enum:
            out["enum"] = list(enum)
        if "items" in prop:
            out["items"] = prop["items"]
        properties[name] = out
    result: dict[str, Any] = {"type": "object", "properties": properties}
    if schema.get("required"):
        result["required"] = list(schema["required"])
    return result


def _types(prop: dict[str, Any]) -> list[str]:
    kind = prop.get("type")
    if isinstance(kind, str):
        return [kind]
    if isinstance(kind, list):
        return [k for k in kind if isinstance(k, str)]
    types: list[str] = []
    for key in ("anyOf", "oneOf"):
        for option in prop.get(key) or []:
            if isinstance(option, dict):
                types += [t for t in _types(option) if t not in types]
    return types


def _const_enum(prop: dict[str, Any]) -> list[Any]:
    options = prop.get("anyOf") or prop.get("oneOf") or []
    consts = [o["const"] for o in options if isinstance(o, dict) and "const" in o]
    return consts if consts and len(consts) == len(options) else []


async def _available(client: Any) -> str:
    """`` (it has: a, b)`` from /api/tags, or nothing if that fails too."""
    try:
        listed = await client.list()
    except Exception:  # noqa: BLE001 - only a hint for the error message
        return ""
    names = [m.model for m in getattr(listed, "models", []) if getattr(m, "model", None)]
    return f" (it has: {', '.join(names)})" if names else " (it has no models yet)"


async def _close(client: Any) -> None:
    close = getattr(client, "close", None)
    if close is not None:
        try:
            await close()
        except Exception:  # noqa: BLE001 - closing must not mask the result
            pass
