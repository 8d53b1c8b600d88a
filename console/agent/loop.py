"""The agent loop, the same for every synthesizer: contract -> synthesize -> gate -> repair.

Every tree an agent submits to the robot's gate (validate_bt, or send_to_robot) is an *attempt*;
Valid@1 means the very first one passed. The loop allows ``1 + max_retries`` attempts, then the
robot tools refuse more. The outcome is one of: a valid tree (with its tree_id), a refusal (the
agent submitted nothing and said why), or never-valid (with the last errors).

Two kinds of agents fit this loop:

* a *tree synthesizer* (the offline one) writes a tree from the prompt and the previous errors;
  :class:`TreeSynthesizerAgent` submits it and feeds the errors back;
* a *tool-using model* (Claude, Ollama) gets the robot's MCP tools and calls them itself; every
  call passes through :class:`RobotTools`, which counts attempts and emits the same events.

Nothing here executes a tree: in the console the operator confirms first, so ``send_to_robot``
is offered to agents with execution held back.

After the gate, the *intent check* (``console/agent/intent.py``) compares the valid tree with what
the prompt grounds to and with the robot's world state, whatever agent wrote it. ``intent_check``
says what a mismatch does: ``"refuse"`` turns the outcome into a refusal with the mismatches as its
reason (``graft run``, ``graft eval``), ``"warn"`` keeps the tree and leaves the report on the
outcome for the confirmation to show (the console), ``"off"`` skips the check.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any, Literal, Protocol

from pydantic import BaseModel, Field

from console.agent.intent import IntentReport, cross_check
from console.contract_view import ContractView
from console.session import RobotError, RobotSession

EventSink = Callable[[str, dict[str, Any]], None]
IntentMode = Literal["refuse", "warn", "off"]

#: Tools an agent may call while synthesizing. Execution, cancel and reset are the operator's.
AGENT_TOOLS = ("get_skill_library", "get_bt_operators", "get_rootstocks", "get_world_vocabulary",
               "validate_bt", "send_to_robot", "instantiate_rootstock")
SUBMIT_TOOLS = frozenset({"validate_bt", "send_to_robot"})


class Attempt(BaseModel):
    """One tree submitted to the gate."""

    n: int
    tree: Any
    format: str = "json"
    valid: bool
    tree_id: str | None = None
    errors: list[dict[str, Any]] = Field(default_factory=list)
    warnings: list[dict[str, Any]] = Field(default_factory=list)
    normalized: dict[str, Any] | None = None
    ms: float = 0.0


class AgentReply(BaseModel):
    """What an agent says when it stops: free text, and whether it declines the task."""

    text: str = ""
    refused: bool = False
    notes: list[str] = Field(default_factory=list)


class AgentOutcome(BaseModel):
    """The loop's result for one command."""

    prompt: str
    synth: str
    kind: Literal["valid", "refused", "never_valid"]
    tree: Any = None
    normalized: dict[str, Any] | None = None
    tree_id: str | None = None
    format: str = "json"
    attempts: int = 0
    valid_at_1: bool = False
    reason: str | None = None
    errors: list[dict[str, Any]] = Field(default_factory=list)
    notes: list[str] = Field(default_factory=list)
    synthesis_ms: float = 0.0
    usage: dict[str, int] = Field(default_factory=dict)
    history: list[Attempt] = Field(default_factory=list)
    intent: IntentReport | None = None
    """The intent check's verdict on the valid tree (None when it did not run)."""


class RobotTools:
    """The robot's tools as an agent sees them: every submission counted, every step an event."""

    def __init__(self, session: RobotSession, max_attempts: int, on_event: EventSink) -> None:
        self.session = session
        self.max_attempts = max_attempts
        self.on_event = on_event
        self.attempts: list[Attempt] = []
        self.usage: dict[str, int] = {}

    @property
    def contract(self) -> ContractView:
        assert self.session.contract is not None, "the session fetches the contract at start"
        return self.session.contract

    @property
    def valid(self) -> Attempt | None:
        """The first valid attempt: the tree that will be executed (Success is judged on it)."""
        return next((a for a in self.attempts if a.valid), None)

    @property
    def budget_left(self) -> int:
        return self.max_attempts - len(self.attempts)

    def record_usage(self, **tokens: int) -> None:
        for key, value in tokens.items():
            self.usage[key] = self.usage.get(key, 0) + int(value or 0)

    async def submit(self, tree: Any, format: str = "json") -> Attempt:
        """Submit a tree to the gate (validate_bt: a dry run, nothing moves)."""
        await self._submit("validate_bt", {"bt": tree, "format": format})
        return self.attempts[-1]

    async def world_state(self) -> dict[str, Any] | None:
        """The robot's current world state (what it holds, where it is, what is open), or None
        when the robot does not publish one; read once per command, before synthesis."""
        try:
            return await self.session.call("get_world_state")
        except RobotError:
            return None

    async def call(self, name: str, arguments: dict[str, Any]) -> dict[str, Any]:
        """Any agent tool call. Raises RobotError for unknown tools, errors and an exhausted budget."""
        if name not in AGENT_TOOLS:
            raise RobotError(f"{name} is not available while synthesizing; tools: {', '.join(AGENT_TOOLS)}")
        if name in SUBMIT_TOOLS:
            return await self._submit(name, arguments)
        self.on_event("tool_call", {"tool": name, "arguments": arguments})
        return await self.session.call(name, arguments)

    async def _submit(self, name: str, arguments: dict[str, Any]) -> dict[str, Any]:
        if self.budget_left <= 0:
            raise RobotError(f"attempt budget exhausted: {self.max_attempts} trees were submitted")
        if self.valid is not None:
            raise RobotError(f"a valid tree was already accepted (tree_id {self.valid.tree_id}); stop and report it")
        arguments = dict(arguments)
        if name == "send_to_robot":
            arguments["execute"] = False  # the operator confirms before anything moves
        n = len(self.attempts) + 1
        tree, fmt = arguments.get("bt"), str(arguments.get("format", self.contract.format))
        self.on_event("attempt_submitted", {"n": n, "tool": name, "tree": tree, "format": fmt})
        started = time.perf_counter()
        result = await self.session.call(name, {**arguments, "format": fmt})
        verdict = result.get("validation", result)
        attempt = Attempt(n=n, tree=tree, format=fmt, valid=bool(verdict.get("valid")),
                          tree_id=verdict.get("tree_id"), errors=list(verdict.get("errors", [])),
                          warnings=list(verdict.get("warnings", [])), normalized=verdict.get("tree"),
                          ms=round((time.perf_counter() - started) * 1000, 2))
        self.attempts.append(attempt)
        if attempt.valid:
            self.on_event("attempt_valid", {"n": n, "tree_id": attempt.tree_id, "warnings": attempt.warnings,
                                            "ms": attempt.ms})
        else:
            self.on_event("attempt_errors", {"n": n, "errors": attempt.errors, "ms": attempt.ms})
        return result


class Agent(Protocol):
    """A synthesis backend. ``run`` returns when it has a valid tree, gives up, or refuses."""

    name: str

    async def run(self, prompt: str, tools: RobotTools) -> AgentReply: ...


class TreeSynthesizer(Protocol):
    """A backend that writes whole trees: the offline synthesizer."""

    name: str

    def synthesize(self, prompt: str, feedback: list[dict[str, Any]] | None = None,
                   world: dict[str, Any] | None = None) -> Any: ...


class TreeSynthesizerAgent:
    """Drives a tree synthesizer through the loop: submit, feed the errors back, retry."""

    def __init__(self, synthesizer: TreeSynthesizer) -> None:
        self.synthesizer = synthesizer
        self.name = synthesizer.name

    async def run(self, prompt: str, tools: RobotTools) -> AgentReply:
        feedback: list[dict[str, Any]] | None = None
        notes: list[str] = []
        world = await tools.world_state()
        while tools.budget_left > 0:
            synthesis = self.synthesizer.synthesize(prompt, feedback, world=world)
            notes = list(getattr(synthesis, "notes", []) or [])
            if synthesis.tree is None:
                return AgentReply(text=synthesis.refusal or "no tree", refused=True, notes=notes)
            fmt = getattr(synthesis, "format", None) or tools.contract.format
            attempt = await tools.submit(synthesis.tree, fmt)
            if attempt.valid:
                return AgentReply(text="valid tree", notes=notes)
            if feedback == attempt.errors:
                break  # the same errors again: repairing is not converging
            feedback = attempt.errors
        return AgentReply(text="gave up: the tree did not pass the gate", notes=notes)


async def run_agent(session: RobotSession, agent: Agent, prompt: str, max_retries: int = 5,
                    on_event: EventSink | None = None, intent_check: IntentMode = "refuse") -> AgentOutcome:
    """One command through the loop, then the intent check on its tree. Never raises for a
    robot-side refusal or a bad tree."""
    sink = on_event or (lambda kind, data: None)
    if session.contract is None:
        session.contract = await session.fetch_contract()
    tools = RobotTools(session, max_attempts=1 + max_retries, on_event=sink)
    sink("synthesis_started", {"prompt": prompt, "synth": agent.name, "max_attempts": tools.max_attempts})
    started = time.perf_counter()
    try:
        reply = await agent.run(prompt, tools)
    except RobotError as exc:
        reply = AgentReply(text=str(exc))
    elapsed = round((time.perf_counter() - started) * 1000, 2)
    outcome = _outcome(prompt, agent.name, tools, reply, elapsed)
    if outcome.kind == "valid" and intent_check != "off":
        outcome = await check_outcome(outcome, tools, intent_check, sink)
    sink("synthesis_finished", {"kind": outcome.kind, "attempts": outcome.attempts, "tree_id": outcome.tree_id,
                                "valid_at_1": outcome.valid_at_1, "reason": outcome.reason, "ms": elapsed,
                                "usage": outcome.usage, "notes": outcome.notes})
    return outcome


async def check_outcome(outcome: AgentOutcome, tools: RobotTools, mode: IntentMode, sink: EventSink) -> AgentOutcome:
    """The intent check on a valid outcome's tree, against the robot's world state now. With
    ``mode="refuse"`` a mismatch makes the outcome a refusal: the tree is kept for the record, its
    tree_id dropped so that nothing executes it."""
    world = await tools.world_state()
    report = cross_check(outcome.prompt, tools.contract, outcome.normalized or outcome.tree, world)
    sink("intent_checked", {"cross_checked": report.cross_checked, "mismatches": [m.message for m in report.mismatches],
                            "unread": report.unread, "reason": report.reason, "mode": mode})
    update: dict[str, Any] = {"intent": report}
    if report.mismatches and mode == "refuse":
        update.update(kind="refused", reason=report.refusal(), tree_id=None)
    return outcome.model_copy(update=update)


def _outcome(prompt: str, synth: str, tools: RobotTools, reply: AgentReply, elapsed_ms: float) -> AgentOutcome:
    common = dict(prompt=prompt, synth=synth, attempts=len(tools.attempts), synthesis_ms=elapsed_ms,
                  usage=dict(tools.usage), history=list(tools.attempts), notes=reply.notes,
                  valid_at_1=bool(tools.attempts and tools.attempts[0].valid))
    valid = tools.valid
    if valid is not None:
        return AgentOutcome(kind="valid", tree=valid.tree, normalized=valid.normalized, tree_id=valid.tree_id,
                            format=valid.format, **common)
    if not tools.attempts:
        return AgentOutcome(kind="refused", reason=reply.text or "the agent submitted no tree", **common)
    last = tools.attempts[-1]
    return AgentOutcome(kind="never_valid", tree=last.tree, errors=last.errors, format=last.format,
                        reason=reply.text or None, **common)
