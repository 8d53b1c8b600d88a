"""What every tool-using model backend shares: the prompts, the offered tools, one tool call.

A tool-using agent (Claude, Ollama, Claude Code) is given the robot's own MCP tools, filtered to
:data:`console.agent.loop.AGENT_TOOLS`, and calls them itself; every call goes through
:class:`~console.agent.loop.RobotTools`, which counts the attempts. The backends differ only in
the wire format of their model service.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

from console.agent.loop import AGENT_TOOLS, AgentReply, RobotTools
from console.session import RobotError

PROMPTS_FILE = Path(__file__).with_name("prompts.yaml")


class AgentError(RuntimeError):
    """A model backend cannot run: no API key, a base URL that cannot work, no CLI.

    Raised when a backend is built, it propagates to the caller (nothing was tried). Raised while
    it runs, the loop makes it a ``model_error`` outcome. Not a RobotError on purpose: a backend
    that cannot reach its model has not refused anything, and the robot did not fail.
    """


@dataclass(frozen=True)
class ToolSpec:
    """One robot tool as a model sees it."""

    name: str
    description: str
    input_schema: dict[str, Any]


@lru_cache(maxsize=1)
def prompts() -> dict[str, str]:
    with PROMPTS_FILE.open(encoding="utf-8") as fh:
        data = yaml.safe_load(fh)
    return {key: str(value) for key, value in data.items()}


def _fill(template: str, **values: Any) -> str:
    for key, value in values.items():
        template = template.replace("{" + key + "}", str(value))
    return template


def system_prompt(tools: RobotTools) -> str:
    """The system prompt for one command, with the robot's format, budget and self-description."""
    p = prompts()
    server = (tools.session.instructions or "").strip()
    extra = _fill(p["instructions"], instructions=server) if server else ""
    return _fill(p["system"], format=tools.contract.format, max_attempts=tools.max_attempts,
                 instructions=extra).strip() + "\n"


def task_prompt(prompt: str) -> str:
    """The paper's prompt: query the contract, then construct and send a BT for ``prompt``."""
    return _fill(prompts()["task"], task=prompt.strip()).strip()


def agent_tools(tools: RobotTools) -> list[ToolSpec]:
    """The robot's MCP tools an agent may call while synthesizing, in AGENT_TOOLS order."""
    listed = {getattr(tool, "name", None): tool for tool in tools.session.tools}
    specs = []
    for name in AGENT_TOOLS:
        tool = listed.get(name)
        if tool is None:
            continue  # the robot does not offer it (e.g. no instantiate_rootstock): not offered on
        schema = getattr(tool, "input_schema", None) or getattr(tool, "inputSchema", None) or {}
        schema = dict(schema) if isinstance(schema, dict) else {}
        schema.setdefault("type", "object")
        schema.setdefault("properties", {})
        specs.append(ToolSpec(name=name, description=(getattr(tool, "description", None) or name).strip(),
                              input_schema=schema))
    if not specs:
        raise RobotError("the robot server offers none of the synthesis tools "
                         f"({', '.join(AGENT_TOOLS)}); is it a Graft robot server?")
    return specs


async def call_tool(tools: RobotTools, name: str, arguments: Any) -> tuple[str, bool]:
    """One tool call from the model: (the result as JSON text, is_error). Never raises a RobotError."""
    if not isinstance(arguments, dict):
        return (f"the call was not run: the arguments of {name} must be a JSON object, "
                f"got {_json_type(arguments)}"), True
    try:
        result = await tools.call(name, arguments)
    except RobotError as exc:
        return str(exc), True
    return json.dumps(result, ensure_ascii=False, default=str), False


def _json_type(value: Any) -> str:
    return {str: "a string", list: "an array", int: "a number", float: "a number", bool: "a boolean",
            type(None): "null"}.get(type(value), type(value).__name__)


def should_stop(tools: RobotTools) -> str | None:
    """Why the conversation ends now (a tree was accepted, the budget is spent), or None."""
    valid = tools.valid
    if valid is not None:
        return f"valid tree accepted (tree_id {valid.tree_id})"
    if tools.budget_left <= 0:
        return f"gave up: none of the {tools.max_attempts} trees passed the gate"
    return None


def final_reply(text: str, tools: RobotTools, notes: list[str] | None = None) -> AgentReply:
    """The agent's last words. Only a reply with a REFUSE: line is a refusal; a reply in words
    without any submission is ``chat_only`` (the paper's chat responses), not a refusal."""
    text = (text or "").strip()
    prefix = prompts()["refuse_prefix"]
    refusal = _refusal(text, prefix)
    if refusal is not None:
        return AgentReply(text=refusal or "the agent refused without a reason", ending="refused", notes=notes or [])
    if not tools.attempts:
        return AgentReply(text=text or "the agent submitted no tree", ending="chat_only", notes=notes or [])
    return AgentReply(text=text, notes=notes or [])


def turn_limit(text: str, max_turns: int, tools: RobotTools) -> AgentReply:
    """The conversation used every turn without finishing (a REFUSE: in the last words still counts)."""
    reply = final_reply(text, tools, notes=[f"max_turns {max_turns} reached"])
    if reply.ending == "refused":
        return reply
    return AgentReply(text=f"stopped after {max_turns} model turns" + (f": {text.strip()}" if text.strip() else ""),
                      ending="turn_limit", notes=reply.notes)


def over_the_cap(n: int, limit: int) -> str:
    """The error a tool call past the per-turn cap gets instead of running."""
    return _fill(prompts()["tool_call_cap"], limit=limit, n=n)


def truncation_note(limit: int, room: int) -> str:
    """Told to the model when its reply was cut off and discarded (it gets ``room`` next)."""
    return _fill(prompts()["truncated"], limit=limit, room=room)


def _refusal(text: str, prefix: str) -> str | None:
    """The reason after a REFUSE: line (the model may think aloud before it), or None."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        stripped = line.strip().lstrip("*_#> ").strip()
        if stripped.upper().startswith(prefix.upper()):
            rest = [stripped[len(prefix):].strip().strip("*_").strip()] + [ln.strip() for ln in lines[i + 1:]]
            return " ".join(part for part in rest if part).strip()
    return None
