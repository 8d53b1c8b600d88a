"""A local model served by Ollama as a tool-using agent (``/api/chat`` with ``tools``).

The same loop as the Claude agent over Ollama's wire format: the robot's tools are offered as
``{"type": "function", "function": {name, description, parameters}}``, the model answers with
``message.tool_calls``, and each result goes back as a ``{"role": "tool", "tool_name": ...}``
message. The paper ran Gemma4:31b this way.

Calls go through :func:`console.agent.modelcall.call_model` (a wall-clock deadline, the one retry
policy: Ollama's 503 "server busy" and reset connections are retried). A reply cut off by the
context (``done_reason: length``) is retried once with twice the context, and the model told.
"""

from __future__ import annotations

import json
import os
from typing import Any

from console.agent.loop import AgentReply, RobotTools
from console.agent.modelcall import (ModelError, ModelFailure, ServiceTrouble, call_model, check_request_size,
                                     unexpected, with_overrides)
from console.events import ModelCall, ModelTruncated
from console.agent.tooluse import (agent_tools, call_tool, final_reply, over_the_cap, should_stop, system_prompt,
                                   task_prompt, truncation_note, turn_limit)
from console.settings import ModelSettings

DEFAULT_MODEL = "gemma4:31b"
DEFAULT_HOST = "http://127.0.0.1:11434"
#: Ollama's own default context (a few thousand tokens) cannot hold a contract; ask for more.
DEFAULT_NUM_CTX = 32768
#: The wall-clock limit of one model call when the settings set none: a large model on a local
#: machine can take minutes for one reply (the limit the Ollama backend always had).
CALL_TIMEOUT_S = 600.0


class OllamaAgent:
    """A model on an Ollama server driving the robot's tools."""

    name = "ollama"

    def __init__(self, model: str | None = None, host: str | None = None, max_turns: int = 30,
                 num_ctx: int | None = DEFAULT_NUM_CTX, temperature: float | None = None,
                 think: bool | str | None = None, keep_alive: str | float | None = None,
                 timeout_s: float | None = None, max_retries: int | None = None,
                 limits: ModelSettings | None = None) -> None:
        self.model = model or os.environ.get("GRAFT_OLLAMA_MODEL") or DEFAULT_MODEL
        self.host = host or os.environ.get("OLLAMA_HOST") or DEFAULT_HOST
        self.max_turns = max_turns
        self.num_ctx = num_ctx
        self.temperature = temperature
        self.think = think
        self.keep_alive = keep_alive
        self.limits = with_overrides(limits, CALL_TIMEOUT_S, timeout_s=timeout_s, retries=max_retries)

    @property
    def service(self) -> str:
        return f"Ollama server at {self.host}"

    def _client(self) -> Any:
        import ollama

        return ollama.AsyncClient(host=self.host, timeout=self.limits.timeout_s)

    def _options(self, num_ctx: int | None) -> dict[str, Any] | None:
        options: dict[str, Any] = {}
        if num_ctx:
            options["num_ctx"] = num_ctx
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
        num_ctx, widened = self.num_ctx, False
        try:
            for turn in range(1, self.max_turns + 1):
                check_request_size(messages, self.limits, self.service)
                tools.on_event(ModelCall(synth=self.name, model=self.model, turn=turn))
                reply = await self._chat(client, messages, offered, num_ctx, tools)
                message = reply.get("message") if isinstance(reply.get("message"), dict) else None
                done_reason = reply.get("done_reason")
                tools.model_turn(turn, _usage(reply), done_reason)
                if message is None:
                    raise ModelFailure("model_error", ModelError(
                        service=self.service, status=200, error_type="no_message",
                        message=f"the {self.service} reply has no message (message: {reply.get('message')!r})"))
                content = message.get("content") if isinstance(message.get("content"), str) else ""
                said = content.strip()
                if done_reason == "length":
                    if not widened:  # once, with twice the context; the model is told
                        room = (num_ctx or DEFAULT_NUM_CTX) * 2
                        tools.on_event(ModelTruncated(turn=turn, limit=num_ctx, room=room, retry=True))
                        messages.append({"role": "user", "content": truncation_note(num_ctx or DEFAULT_NUM_CTX, room)})
                        num_ctx, widened = room, True
                        continue
                    tools.on_event(ModelTruncated(turn=turn, limit=num_ctx, retry=False))
                    return AgentReply(text=f"the reply was cut off (done_reason length, num_ctx {num_ctx})"
                                      + (f": {said}" if said else ""), ending="truncated")
                text = said or text
                calls = [c for c in (message.get("tool_calls") or []) if isinstance(c, dict)]
                assistant: dict[str, Any] = {"role": "assistant", "content": content}
                if isinstance(message.get("thinking"), str) and message["thinking"]:
                    assistant["thinking"] = message["thinking"]
                if calls:
                    assistant["tool_calls"] = [{"function": {"name": _call_name(c),
                                                             "arguments": _arguments(c)[0]}} for c in calls]
                messages.append(assistant)
                if not calls:
                    return final_reply(text, tools)
                for n, c in enumerate(calls, start=1):
                    name = _call_name(c)
                    if n > self.limits.max_tool_calls:
                        result = over_the_cap(n, self.limits.max_tool_calls)
                    else:
                        arguments, raw = _arguments(c)
                        result, _ = await call_tool(tools, name, arguments if raw is None else raw)
                    messages.append({"role": "tool", "content": result, "tool_name": name or "unknown"})
                stop = should_stop(tools)
                if stop is not None:
                    return AgentReply(text=(said + "\n" + stop).strip() if said else stop)
            return turn_limit(text, self.max_turns, tools)
        finally:
            await _close(client)

    async def _chat(self, client: Any, messages: list[dict[str, Any]], offered: list[dict[str, Any]],
                    num_ctx: int | None, tools: RobotTools) -> dict[str, Any]:
        """One /api/chat call through the SDK's request building and error handling, read leniently:
        the SDK would validate the reply into its models and fail the whole reply on one tool call
        whose arguments are not an object, so the JSON is read here and such a call kept, to be
        answered with a tool error the model can repair from."""
        from ollama._types import ChatRequest

        request = ChatRequest(model=self.model, messages=messages, tools=offered, stream=False,
                              options=self._options(num_ctx), think=self.think,
                              keep_alive=self.keep_alive).model_dump(exclude_none=True)

        async def post() -> dict[str, Any]:
            response = await client._request_raw("POST", "/api/chat", json=request)
            data = json.loads(response.content.decode("utf-8"))
            if not isinstance(data, dict):
                raise ValueError(f"the reply is JSON but not an object ({type(data).__name__})")
            return data

        try:
            return await call_model(post, service=self.service, policy=self.limits, classify=self._classify,
                                    on_event=tools.on_event)
        except ModelFailure as failure:
            if failure.error.status == 404 and "not found" in failure.error.message.lower():
                failure.error.message = (f"the {self.service} has no model {self.model!r}: run `ollama pull "
                                         f"{self.model}`{await _available(client)}")
            raise

    def _classify(self, exc: BaseException) -> ServiceTrouble:
        import httpx
        import ollama

        if isinstance(exc, ollama.ResponseError):
            status, error = exc.status_code, " ".join(str(exc.error).split())[:300]
            if status == 400 and "does not support tools" in error.lower():
                return ServiceTrouble(f"model {self.model!r} on {self.host} cannot call tools: choose a model with "
                                      f"tool support (e.g. {DEFAULT_MODEL})", status=status, error_type="no_tools")
            if status == 404 and "not found" in error.lower():
                return ServiceTrouble(f"model not found: {error}", status=status, error_type="model_not_found")
            return ServiceTrouble(f"the {self.service} answered {status}: {error}",
                                  retryable=status in (408, 429) or status >= 500, status=status,
                                  error_type="server_busy" if status == 503 else None)
        if isinstance(exc, ConnectionError):
            return ServiceTrouble(f"cannot reach the {self.service}: start it with `ollama serve`, "
                                  "or set OLLAMA_HOST to where it runs", error_type="connection_refused")
        if isinstance(exc, httpx.TimeoutException):
            return ServiceTrouble(f"the {self.service} did not answer within {self.limits.timeout_s or 0:g} s "
                                  f"(is {self.model!r} still loading?)", timeout=True, error_type="timeout")
        if isinstance(exc, httpx.TransportError):
            detail = " ".join(str(exc).split()) or type(exc).__name__
            return ServiceTrouble(f"the connection to the {self.service} failed: {detail}", retryable=True,
                                  error_type=type(exc).__name__)
        if isinstance(exc, (UnicodeDecodeError, json.JSONDecodeError)):
            return ServiceTrouble(f"the {self.service} answered with a body that is not "
                                  f"{'valid UTF-8' if isinstance(exc, UnicodeDecodeError) else 'JSON'}"
                                  " (is OLLAMA_HOST an Ollama server?)", status=200, error_type=type(exc).__name__)
        error = unexpected(self.service, exc)
        return ServiceTrouble(error.message, error_type=error.error_type)


def _usage(reply: dict[str, Any]) -> dict[str, Any] | None:
    """The tokens of one reply (prompt_eval_count, eval_count); None when it reports neither."""
    if reply.get("prompt_eval_count") is None and reply.get("eval_count") is None:
        return None
    return {"input_tokens": reply.get("prompt_eval_count"), "output_tokens": reply.get("eval_count")}


def _call_name(call: dict[str, Any]) -> str:
    function = call.get("function") if isinstance(call.get("function"), dict) else {}
    return str(function.get("name") or "")


def _arguments(call: dict[str, Any]) -> tuple[dict[str, Any], Any]:
    """A tool call's arguments as an object, and the raw value when they were not one (a string
    that holds a JSON object is read as that object). The raw value is never sent back."""
    function = call.get("function") if isinstance(call.get("function"), dict) else {}
    raw = function.get("arguments")
    if raw is None:
        return {}, None
    if isinstance(raw, str):
        try:
            parsed = json.loads(raw)
        except json.JSONDecodeError:
            parsed = None
        if isinstance(parsed, dict):
            return parsed, None
    return (raw, None) if isinstance(raw, dict) else ({}, raw)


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
