"""The agent loop, the same for every synthesizer: contract -> synthesize -> gate -> repair.

Every tree an agent submits to the robot's gate (validate_bt, or send_to_robot) is an *attempt*;
Valid@1 means the very first one passed. The loop allows ``1 + max_retries`` attempts, then the
robot tools refuse more. The outcome says what happened, in one vocabulary for ``graft run``,
``graft eval``, the log and the console (:data:`OUTCOMES`): a valid tree (with its tree_id), an
explicit refusal (the model's REFUSE: line, the API's refusal stop reason, or the intent check),
never-valid (with the last errors), or what kept the model from finishing: it only chatted, its
reply was cut off, it ran out of turns, its service failed, or it ran out of time. Only
``refused`` is a refusal: an answer in words is not one.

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

import asyncio
import time
from typing import Any, Literal, Protocol

from pydantic import BaseModel, Field

from console.agent.intent import IntentReport, cross_check
from console.agent.modelcall import ModelError, ModelFailure, cap_text, cost_of, unexpected
from console.contract_view import ContractView
from console.events import (AttemptErrors, AttemptNotGated, AttemptSubmitted, AttemptValid, EventSink, IntentChecked,
                            ModelReply, SynthesisFinished, SynthesisStarted, ToolCall, ignore)
from console.session import RobotError, RobotSession

IntentMode = Literal["refuse", "warn", "off"]
Ending = Literal["done", "refused", "chat_only", "truncated", "turn_limit", "model_error", "timeout", "error"]
"""How an agent stopped: ``done`` (a tree was accepted, or it gave up after trying), or why not
(``error``: the robot failed under it)."""
OutcomeKind = Literal["valid", "refused", "never_valid", "chat_only", "truncated", "turn_limit", "model_error",
                      "timeout", "error"]
OUTCOMES: dict[str, str] = {
    "valid": "a tree passed the gate (and the intent check, where it refuses)",
    "refused": "an explicit refusal: the model's REFUSE: line, the API's refusal stop reason, the intent check",
    "never_valid": "trees were submitted, none passed the gate within the attempts",
    "chat_only": "the model answered in words: no tree and no refusal",
    "truncated": "the model's reply was cut off (max_tokens / length), even with more room",
    "turn_limit": "the model used all its turns without finishing",
    "model_error": "the model service failed, or answered something that is not a reply",
    "timeout": "the model call or the synthesis took longer than its wall-clock limit",
    "error": "the robot failed during synthesis",
}
"""Every outcome kind and what it means (the README's table says the same)."""
#: Outcomes in which the model did not finish its job: failures of their own, never refusals.
MODEL_FAILURES = ("chat_only", "truncated", "turn_limit", "model_error", "timeout")
USAGE_KEYS = ("input_tokens", "output_tokens", "cache_read_input_tokens", "cache_creation_input_tokens")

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
    usage: dict[str, int] = Field(default_factory=dict)
    """The tokens the model spent on the turns that led to this attempt (since the previous one)."""


class AgentReply(BaseModel):
    """What an agent says when it stops: free text, and how it stopped."""

    text: str = ""
    ending: Ending = "done"
    notes: list[str] = Field(default_factory=list)
    error: ModelError | None = None

    @property
    def refused(self) -> bool:
        return self.ending == "refused"


class AgentOutcome(BaseModel):
    """The loop's result for one command."""

    prompt: str
    synth: str
    kind: OutcomeKind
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
    """Tokens over the whole synthesis: input, output, cache read and cache write."""
    cost_usd: float | None = None
    """What those tokens cost (console/agent/prices.yaml; Claude Code's own figure), None: not known."""
    turns: list[dict[str, Any]] = Field(default_factory=list)
    """One entry per model turn: ``{turn, stop_reason, usage}``."""
    history: list[Attempt] = Field(default_factory=list)
    intent: IntentReport | None = None
    """The intent check's verdict on the valid tree (None when it did not run)."""
    model_error: ModelError | None = None
    """What the model service did (model_error, timeout): the service, its HTTP status, its error type."""


class RobotTools:
    """The robot's tools as an agent sees them: every submission counted, every step an event."""

    def __init__(self, session: RobotSession, max_attempts: int, on_event: EventSink) -> None:
        self.session = session
        self.max_attempts = max_attempts
        self.on_event = on_event
        self.attempts: list[Attempt] = []
        self.usage: dict[str, int] = {}
        self.turns: list[dict[str, Any]] = []
        self._unattributed: dict[str, int] = {}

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
        """Add tokens to the synthesis' totals and to the next attempt's share."""
        for key, value in tokens.items():
            amount = _tokens(value)
            self.usage[key] = self.usage.get(key, 0) + amount
            self._unattributed[key] = self._unattributed.get(key, 0) + amount

    def model_turn(self, turn: int, usage: dict[str, Any] | None, stop_reason: str | None = None,
                   **extra: Any) -> None:
        """One model reply: its tokens are counted (a reply without usage counts nothing and says
        so) and logged as a ``model_reply`` event, so the accounting survives an error or Ctrl-C."""
        tokens = {key: _tokens((usage or {}).get(key)) for key in USAGE_KEYS if (usage or {}).get(key) is not None}
        self.record_usage(**tokens)
        entry = {"turn": turn, "stop_reason": stop_reason, "usage": tokens, **extra}
        if usage is None:
            entry["note"] = "the reply carried no usage"
        self.turns.append(entry)
        self.on_event(ModelReply(**entry, total=dict(self.usage)))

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
        self.on_event(ToolCall(tool=name, arguments=arguments))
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
        self.on_event(AttemptSubmitted(n=n, tool=name, tree=tree, format=fmt))
        started = time.perf_counter()
        try:
            result = await self.session.call(name, {**arguments, "format": fmt})
        except RobotError as exc:  # refused before the gate (no bt, a bad format): not an attempt, n is reused
            self.on_event(AttemptNotGated(n=n, message=str(exc)))
            raise
        verdict = result.get("validation", result)
        attempt = Attempt(n=n, tree=tree, format=fmt, valid=bool(verdict.get("valid")),
                          tree_id=verdict.get("tree_id"), errors=list(verdict.get("errors", [])),
                          warnings=list(verdict.get("warnings", [])), normalized=verdict.get("tree"),
                          ms=round((time.perf_counter() - started) * 1000, 2), usage=dict(self._unattributed))
        self._unattributed = {}
        self.attempts.append(attempt)
        if attempt.valid:
            self.on_event(AttemptValid(n=n, tree_id=attempt.tree_id, warnings=attempt.warnings, ms=attempt.ms,
                                       usage=attempt.usage))
        else:
            self.on_event(AttemptErrors(n=n, errors=attempt.errors, ms=attempt.ms, usage=attempt.usage))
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
                return AgentReply(text=synthesis.refusal or "no tree", ending="refused", notes=notes)
            fmt = getattr(synthesis, "format", None) or tools.contract.format
            attempt = await tools.submit(synthesis.tree, fmt)
            if attempt.valid:
                return AgentReply(text="valid tree", notes=notes)
            if feedback == attempt.errors:
                break  # the same errors again: repairing is not converging
            feedback = attempt.errors
        return AgentReply(text="gave up: the tree did not pass the gate", notes=notes)


async def run_agent(session: RobotSession, agent: Agent, prompt: str, max_retries: int = 5,
                    on_event: EventSink | None = None, intent_check: IntentMode = "refuse",
                    synthesis_timeout_s: float | None = None) -> AgentOutcome:
    """One command through the loop, then the intent check on its tree. Never raises for a
    robot-side refusal, a bad tree, or anything the model or its service does: a failure inside a
    backend is an outcome (``model_error``, ``timeout``), never a traceback. ``synthesis_timeout_s``
    (default: the agent's ``limits.synthesis_timeout_s``, when it has limits) bounds the whole
    synthesis. Ctrl-C (a cancellation) still ends it, after ``synthesis_finished`` is logged with
    the tokens and attempts spent so far."""
    sink = on_event or ignore
    if session.contract is None:
        session.contract = await session.fetch_contract()
    tools = RobotTools(session, max_attempts=1 + max_retries, on_event=sink)
    sink(SynthesisStarted(prompt=prompt, synth=agent.name, max_attempts=tools.max_attempts))
    limits = getattr(agent, "limits", None)
    deadline = synthesis_timeout_s if synthesis_timeout_s is not None else getattr(limits, "synthesis_timeout_s", None)
    text_cap = int(getattr(limits, "text_cap", 2000) or 2000)
    started = time.perf_counter()
    try:
        reply = await _run_bounded(agent, prompt, tools, deadline)
    except asyncio.CancelledError:
        elapsed = round((time.perf_counter() - started) * 1000, 2)
        sink(SynthesisFinished(outcome="interrupted", attempts=len(tools.attempts), tree_id=None,
                               valid_at_1=bool(tools.attempts and tools.attempts[0].valid),
                               reason="interrupted by the operator", ms=elapsed, usage=dict(tools.usage), notes=[]))
        raise
    elapsed = round((time.perf_counter() - started) * 1000, 2)
    outcome = _outcome(prompt, agent.name, tools, reply, elapsed, text_cap, getattr(agent, "model", None))
    if outcome.kind == "valid" and intent_check != "off":
        outcome = await check_outcome(outcome, tools, intent_check, sink)
    sink(SynthesisFinished(outcome=outcome.kind, attempts=outcome.attempts, tree_id=outcome.tree_id,
                           valid_at_1=outcome.valid_at_1, reason=outcome.reason, ms=elapsed, usage=outcome.usage,
                           cost_usd=outcome.cost_usd, notes=outcome.notes,
                           model_error=outcome.model_error.model_dump() if outcome.model_error else None))
    return outcome


async def _run_bounded(agent: Agent, prompt: str, tools: RobotTools, deadline_s: float | None) -> AgentReply:
    """``agent.run`` within the synthesis deadline; every way it can fail becomes a reply."""
    from console.agent.tooluse import AgentError  # tooluse builds on this module

    service = getattr(agent, "service", None) or agent.name
    scope = asyncio.timeout(deadline_s)
    try:
        async with scope:
            return await agent.run(prompt, tools)
    except TimeoutError as exc:
        if not scope.expired():  # a timeout of the backend's own, not the synthesis deadline
            error = unexpected(service, exc)
            return AgentReply(text=error.message, ending="model_error", error=error)
        error = ModelError(service=service, error_type="timeout",
                           message=f"the synthesis took longer than {deadline_s:g} s (its wall-clock limit)")
        return AgentReply(text=error.message, ending="timeout", error=error)
    except ModelFailure as exc:
        return AgentReply(text=exc.error.message, ending=exc.kind, error=exc.error)
    except RobotError as exc:
        return AgentReply(text=str(exc), ending="error")
    except AgentError as exc:  # the backend cannot go on (Claude Code without a result, ...)
        error = ModelError(service=service, error_type="AgentError", message=str(exc))
        return AgentReply(text=error.message, ending="model_error", error=error)
    except Exception as exc:  # noqa: BLE001 - a bug in a backend is an outcome, never a traceback
        error = unexpected(service, exc)
        return AgentReply(text=error.message, ending="model_error", error=error)


async def check_outcome(outcome: AgentOutcome, tools: RobotTools, mode: IntentMode, sink: EventSink) -> AgentOutcome:
    """The intent check on a valid outcome's tree, against the robot's world state now. With
    ``mode="refuse"`` a mismatch makes the outcome a refusal: the tree is kept for the record, its
    tree_id dropped so that nothing executes it."""
    world = await tools.world_state()
    report = cross_check(outcome.prompt, tools.contract, outcome.normalized or outcome.tree, world)
    sink(IntentChecked(cross_checked=report.cross_checked, mismatches=[m.message for m in report.mismatches],
                       unread=report.unread, reason=report.reason, mode=mode))
    update: dict[str, Any] = {"intent": report}
    if report.mismatches and mode == "refuse":
        update.update(kind="refused", reason=report.refusal(), tree_id=None)
    return outcome.model_copy(update=update)


def _outcome(prompt: str, synth: str, tools: RobotTools, reply: AgentReply, elapsed_ms: float,
             text_cap: int = 2000, model: str | None = None) -> AgentOutcome:
    common = dict(prompt=prompt, synth=synth, attempts=len(tools.attempts), synthesis_ms=elapsed_ms,
                  usage=dict(tools.usage), cost_usd=_cost(model, tools), turns=list(tools.turns),
                  history=list(tools.attempts),
                  notes=[cap_text(note, text_cap) or "" for note in reply.notes], model_error=reply.error,
                  valid_at_1=bool(tools.attempts and tools.attempts[0].valid))
    reason = cap_text(reply.text, text_cap)
    valid = tools.valid
    if valid is not None:
        return AgentOutcome(kind="valid", tree=valid.tree, normalized=valid.normalized, tree_id=valid.tree_id,
                            format=valid.format, **common)
    last = tools.attempts[-1] if tools.attempts else None
    tried = dict(tree=last.tree, errors=last.errors, format=last.format) if last is not None else {}
    if reply.ending == "refused":
        return AgentOutcome(kind="refused", reason=reason or "the agent refused without a reason", **common)
    if reply.ending in MODEL_FAILURES and not (reply.ending == "chat_only" and last is not None):
        return AgentOutcome(kind=reply.ending, reason=reason or reply.ending, **tried, **common)
    if reply.ending == "error":
        return AgentOutcome(kind="error", reason=reason, **tried, **common)
    if last is None:
        return AgentOutcome(kind="chat_only", reason=reason or "the agent submitted no tree", **common)
    return AgentOutcome(kind="never_valid", reason=reason or None, **tried, **common)


def _cost(model: str | None, tools: RobotTools) -> float | None:
    """The synthesis' cost: the service's own figure when it gives one (Claude Code), else priced."""
    reported = [turn["cost_usd"] for turn in tools.turns if isinstance(turn.get("cost_usd"), (int, float))]
    return round(sum(reported), 6) if reported else cost_of(model, tools.usage)


def _tokens(value: Any) -> int:
    """A token count from a reply, whatever it holds (None, a string, a float): never raises."""
    try:
        return max(0, int(value or 0))
    except (TypeError, ValueError):
        return 0
