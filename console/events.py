"""Every event of an operator session, one pydantic model per kind, in one union on ``kind``.

Whoever emits builds one of these models (the robot session, the agent loop and its backends,
the console, ``graft run``); the session log writes its data, replay reads it back into the same
model, and the console's screen, its event log and ``graft run``'s printer take the model, never a
``(kind, dict)`` pair, so a kind or a field that drifts is a type error, not a silent miss.

A session log is a file: it may be old, edited, truncated or crafted. Reading a line goes through
:func:`event_from`: the names older logs used are translated first (:func:`upgrade`), then the data
is checked against the model of its kind, so a list where an object belongs, a string for
``world_after`` or numbers for ``notes`` is a :class:`pydantic.ValidationError` (replay reports the
line and skips it), never a traceback in a view. The models type what readers rely on and allow
every other key (logs of newer versions keep replaying); a kind this version does not know is an
:class:`UnknownEvent` that every reader passes over.

Each model also says what it means in words (:meth:`SessionEvent.words`): the console's event log,
headless replay and ``graft run`` print the same line for the same event.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Annotated, Any, ClassVar, Literal, Union, get_args

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, TypeAdapter, ValidationError

Number = int | float

#: The version of the session log's lines (``"v"``): 1 is every log written before the kinds were
#: typed (no ``"v"`` in its lines; graft run's "decision"/"result" names), 2 is this union.
SCHEMA_VERSION = 2

#: Kinds older logs used for what is now one kind (graft run logged its own names).
OLD_KINDS = {"result": "execution_finished"}


# --- shapes inside events: checked, but handed on as the dicts the views read ---------------------


class _Shape(BaseModel):
    model_config = ConfigDict(extra="allow")


class _World(_Shape):
    robot_pose: dict[str, Number | None] | None = None
    robot_room: str | None = None
    robot_location: str | None = None
    held_object: str | None = None
    held_category: str | None = None
    objects: dict[str, dict[str, Any]] | None = None
    open_locations: list[str] | None = None
    closed_locations: list[str] | None = None
    closed_hallways: list[str] | None = None
    mobile_base: dict[str, Any] | None = None


class _Problem(_Shape):
    code: str | None = None
    node: str | None = None
    message: str | None = None
    hint: str | None = None


def _shaped(shape: type[_Shape]) -> Callable[[dict[str, Any]], dict[str, Any]]:
    """A validator that checks a dict against ``shape`` and keeps the dict (the widgets read dicts)."""

    def check(value: dict[str, Any]) -> dict[str, Any]:
        try:
            shape.model_validate(value)
        except ValidationError as exc:  # said in one line, as the event's own fields are
            raise ValueError(validation_problem(exc)) from None
        return value

    return check


World = Annotated[dict[str, Any], AfterValidator(_shaped(_World))]
Problem = Annotated[dict[str, Any], AfterValidator(_shaped(_Problem))]
Tree = dict[str, Any] | str  # PyTrees JSON (an object) or BT.CPP XML (a string)


# --- the base ------------------------------------------------------------------------------------


class SessionEvent(BaseModel):
    """One event. Its data on the log is its fields (as given) and any extra keys it came with."""

    model_config = ConfigDict(extra="allow")

    kind: str
    #: Python field -> the key its data has on the log (a field may not be called ``kind``).
    WIRE_NAMES: ClassVar[dict[str, str]] = {}

    @classmethod
    def from_data(cls, data: dict[str, Any]) -> SessionEvent:
        """The event from its logged data (validated)."""
        back = {wire: field for field, wire in cls.WIRE_NAMES.items()}
        fields = {back.get(key, key): value for key, value in data.items()}
        return cls.model_validate({**fields, "kind": cls.model_fields["kind"].default})

    def data(self) -> dict[str, Any]:
        """What the log writes: the fields that were given and the extra keys, under their wire names."""
        dumped = self.model_dump(exclude={"kind"}, exclude_unset=True)
        return {self.WIRE_NAMES.get(key, key): value for key, value in dumped.items()}

    def words(self) -> str | None:
        """One line for the event log (None: nothing to say)."""
        return None

    def tone(self) -> str | None:
        """How the event log colours it: "success", "warning", "error" or None."""
        return None


def duration(ms: Any) -> str:
    """12.3 ms, 9.9 s: run times as people read them."""
    try:
        value = float(ms)
    except (TypeError, ValueError):
        return "?"
    return f"{value / 1000:.1f} s" if value >= 1000 else f"{value:.0f} ms"


def error_text(error: dict[str, Any]) -> str:
    """One gate problem in words: ``code node: message``."""
    return f"{error.get('code')} {error.get('node')}: {error.get('message')}"


# --- the session and the connection --------------------------------------------------------------


class SessionStarted(SessionEvent):
    kind: Literal["session_started"] = "session_started"
    target: str | None = None
    robot: str | None = None
    transport: str | None = None
    synth: str | None = None
    rootstocks: bool = True
    scenario: str | None = None
    rootstocks_remembered: bool = False
    log: str | None = None
    mode: str | None = None

    def words(self) -> str:
        return f"session: {self.target} · synthesizer {self.synth} · {'M-Core' if self.rootstocks else 'B1'}"


class Connected(SessionEvent):
    kind: Literal["connected"] = "connected"
    target: str | None = None
    attempt: int = 0

    def words(self) -> str:
        return f"connected to the robot ({self.target})"

    def tone(self) -> str:
        return "success"


class Reconnected(SessionEvent):
    kind: Literal["reconnected"] = "reconnected"
    target: str | None = None
    attempt: int = 0

    def words(self) -> str:
        return f"reconnected to the robot ({self.target})"

    def tone(self) -> str:
        return "success"


class Disconnected(SessionEvent):
    kind: Literal["disconnected"] = "disconnected"
    target: str | None = None

    def words(self) -> str:
        return f"the robot server dropped ({self.target}); reconnecting…"

    def tone(self) -> str:
        return "warning"


class ConnectionFailed(SessionEvent):
    """The first connection failed (a refusal: the server said no; else it could not be reached)."""

    kind: Literal["connection_failed"] = "connection_failed"
    message: str | None = None
    refused: bool = False
    status: int | None = None

    def words(self) -> str:
        return str(self.message) if self.refused else f"cannot reach the robot: {self.message}"

    def tone(self) -> str:
        return "error"


class Refused(SessionEvent):
    """The server refused a reconnect (its token changed): the session stops trying."""

    kind: Literal["refused"] = "refused"
    target: str | None = None
    status: int | None = None
    message: str | None = None

    def words(self) -> str:
        return f"{self.message}; not trying again"

    def tone(self) -> str:
        return "error"


class ContractFetched(SessionEvent):
    kind: Literal["contract_fetched"] = "contract_fetched"
    robot: str | None = None
    skills: list[str] = []
    operators: list[str] = []
    rootstocks: list[str] = []
    ms: Number | None = None

    def words(self) -> str:
        return (f"contract: {self.robot}: {len(self.skills)} skills, {len(self.operators)} operators, "
                f"{len(self.rootstocks)} rootstocks")


class ContractPublished(SessionEvent):
    """The whole contract view, for the screens (and replay) to read."""

    kind: Literal["contract"] = "contract"
    view: dict[str, Any] = {}


class Geometry(SessionEvent):
    kind: Literal["geometry"] = "geometry"
    geometry: dict[str, Any] | None = None

    def words(self) -> str | None:
        return None if self.geometry else "no map: the robot publishes no world geometry"


class SessionEnded(SessionEvent):
    kind: Literal["session_ended"] = "session_ended"

    def words(self) -> str:
        return "session ended"


# --- the world -----------------------------------------------------------------------------------


class WorldState(SessionEvent):
    kind: Literal["world"] = "world"
    state: World | None = None


class WorldChanged(SessionEvent):
    """Some fields of the world changed (the robot moved)."""

    kind: Literal["world_changed"] = "world_changed"
    changes: dict[str, Any] | None = None


class WorldReset(SessionEvent):
    kind: Literal["world_reset"] = "world_reset"
    state: World | None = None
    message: str | None = None

    def words(self) -> str:
        return "world reset"


# --- a command and its synthesis -----------------------------------------------------------------


class CommandQueued(SessionEvent):
    kind: Literal["command_queued"] = "command_queued"
    prompt: str = ""

    def words(self) -> str:
        return f"not connected yet: « {self.prompt} » is queued and runs once the robot is connected"

    def tone(self) -> str:
        return "warning"


class Command(SessionEvent):
    kind: Literal["command"] = "command"
    prompt: str = ""
    synth: str | None = None

    def words(self) -> str:
        return f"» {self.prompt}"


class SynthesisStarted(SessionEvent):
    kind: Literal["synthesis_started"] = "synthesis_started"
    prompt: str = ""
    synth: str | None = None
    max_attempts: int | None = None

    def words(self) -> str:
        return f"synthesizing with {self.synth} (up to {self.max_attempts} attempts)"


class ToolCall(SessionEvent):
    kind: Literal["tool_call"] = "tool_call"
    tool: str | None = None
    arguments: dict[str, Any] = {}


class _Numbered(SessionEvent):
    n: int = 0


class AttemptSubmitted(_Numbered):
    kind: Literal["attempt_submitted"] = "attempt_submitted"
    tool: str = "validate_bt"
    tree: Tree | None = None
    format: str | None = None
    by: str | None = None

    def words(self) -> str:
        who = "operator's edit" if self.by == "operator" else f"attempt {self.n}"
        return f"{who}: submitted to the gate ({self.tool})"


class AttemptNotGated(_Numbered):
    """Refused before the gate (no tree, a bad format): not an attempt."""

    kind: Literal["attempt_not_gated"] = "attempt_not_gated"
    message: str | None = None

    def words(self) -> str:
        return f"attempt {self.n}: not examined by the gate (not counted): {self.message}"


class AttemptErrors(_Numbered):
    kind: Literal["attempt_errors"] = "attempt_errors"
    errors: list[Problem] = []

    def words(self) -> str:
        count = len(self.errors)
        more = f" (+{count - 1} more)" if count > 1 else ""
        return (f"attempt {self.n}: rejected, {count} error{'s' if count != 1 else ''}: "
                f"{error_text(self.errors[0] if self.errors else {})}{more}")

    def tone(self) -> str:
        return "error"


class AttemptValid(_Numbered):
    kind: Literal["attempt_valid"] = "attempt_valid"
    tree_id: str | None = None
    warnings: list[Problem] = []

    def words(self) -> str:
        return f"attempt {self.n}: valid, tree_id {str(self.tree_id)[:12]}"

    def tone(self) -> str:
        return "success"


class ModelCall(SessionEvent):
    kind: Literal["model_call"] = "model_call"
    synth: str | None = None
    model: str | None = None
    turn: int | None = None
    max_tokens: int | None = None

    def words(self) -> str:
        room = f", up to {self.max_tokens} tokens" if self.max_tokens else ""
        return f"asking {self.model} (turn {self.turn}{room})…"


class ModelReply(SessionEvent):
    """One model reply's tokens, and the synthesis' totals so far (kept if it ends in an error)."""

    kind: Literal["model_reply"] = "model_reply"
    turn: int | None = None
    stop_reason: str | None = None
    usage: dict[str, int] = {}
    total: dict[str, int] = {}


class ModelRetry(SessionEvent):
    kind: Literal["model_retry"] = "model_retry"
    service: str | None = None
    status: int | None = None
    error_type: str | None = None
    message: str | None = None
    wait_s: Number | None = None
    attempt: int | None = None
    attempts: int | None = None
    line: str | None = None

    def words(self) -> str:
        return str(self.line or f"{self.service}: {self.message}; retrying in {self.wait_s} s")


class ModelTruncated(SessionEvent):
    kind: Literal["model_truncated"] = "model_truncated"
    turn: int | None = None
    limit: int | None = None
    room: int | None = None
    retry: bool = False

    def words(self) -> str:
        if self.retry:
            return f"the model's reply was cut off at {self.limit} tokens: asking again with {self.room}"
        return f"the model's reply was cut off again at {self.limit} tokens"


class IntentChecked(SessionEvent):
    kind: Literal["intent_checked"] = "intent_checked"
    cross_checked: bool = False
    mismatches: list[str] = []
    unread: list[Any] = []
    reason: str | None = None
    mode: str | None = None


class SynthesisFinished(SessionEvent):
    """How a synthesis ended; ``outcome`` is logged as the data's ``kind`` (valid, refused, ...)."""

    kind: Literal["synthesis_finished"] = "synthesis_finished"
    outcome: str | None = None
    attempts: int = 0
    tree_id: str | None = None
    reason: str | None = None
    WIRE_NAMES: ClassVar[dict[str, str]] = {"outcome": "kind"}

    def words(self) -> str | None:
        if self.outcome == "not_started":
            return None  # nothing was tried: the notice before it said why
        if self.outcome == "valid":
            return f"synthesis done: valid after {self.attempts} attempt(s)"
        return f"synthesis done: {self.outcome}: {self.reason}"


# --- the plan, the operator's decision and the execution -----------------------------------------


class Plan(SessionEvent):
    kind: Literal["plan"] = "plan"
    tree: Tree | None = None
    tree_id: str | None = None
    summary: list[str] = []
    notes: list[str] = []
    intent: list[str] = []
    warnings: list[Problem] = []

    def words(self) -> str:
        return f"plan ready: {len(self.summary)} step line(s); waiting for the operator"


class Decision(SessionEvent):
    """The operator's answer to a plan (old logs of graft run name it ``decision``, see :func:`upgrade`)."""

    kind: Literal["decision"] = "decision"
    choice: str | None = None
    tree_id: str | None = None
    confirmed_by: str | None = None

    def words(self) -> str:
        return {"execute": "operator: Execute", "edit": "operator: Edit the tree",
                "cancel": "operator: Cancel — nothing moved"}.get(str(self.choice), f"operator: {self.choice}")


class ExecutionStarted(SessionEvent):
    kind: Literal["execution_started"] = "execution_started"
    tree_id: str | None = None

    def words(self) -> str:
        return f"executing tree {str(self.tree_id)[:12]}…"


class Tick(SessionEvent):
    """One tick snapshot: the statuses of the nodes that changed (all of them when ``full``)."""

    kind: Literal["tick"] = "tick"
    tick: Number | None = None
    statuses: dict[str, str] = {}
    blackboard: dict[str, Any] = {}

    def words(self) -> str | None:
        changed = ", ".join(f"{node}={status}" for node, status in self.statuses.items() if status != "IDLE")
        return f"tick {self.tick}: {changed}" if changed else None


class CancelRequested(SessionEvent):
    kind: Literal["cancel_requested"] = "cancel_requested"
    reason: str | None = None

    def words(self) -> str:
        return "cancel requested: stopping the robot"

    def tone(self) -> str:
        return "warning"


class ExecutionFinished(SessionEvent):
    """How an execution ended (old logs of graft run name it ``result``, see :func:`upgrade`)."""

    kind: Literal["execution_finished"] = "execution_finished"
    status: str | None = None
    message: str | None = None
    ticks: int | None = None
    runtime_ms: Number | None = None
    statuses: dict[str, str] = {}
    world_before: World | None = None
    world_after: World | None = None

    def words(self) -> str:
        return f"result: {self.status}: {self.message or ''} ({self.ticks} ticks, {duration(self.runtime_ms)})"

    def tone(self) -> str:
        return "success" if self.status == "SUCCESS" else "error"


# --- the operator's settings and palette ---------------------------------------------------------


class SynthChanged(SessionEvent):
    kind: Literal["synth_changed"] = "synth_changed"
    synth: str | None = None

    def words(self) -> str:
        return f"synthesizer: {self.synth}"


class ModelChanged(SessionEvent):
    kind: Literal["model_changed"] = "model_changed"
    synth: str | None = None
    model: str | None = None

    def words(self) -> str:
        return f"model: {self.model or 'the default'} ({self.synth})"


class RootstocksChanged(SessionEvent):
    kind: Literal["rootstocks_changed"] = "rootstocks_changed"
    rootstocks: bool = False
    remembered: bool = False

    def words(self) -> str:
        kept = ", remembered for the next sessions" if self.remembered else ""
        return f"rootstocks {'on (M-Core)' if self.rootstocks else 'off (B1)'}{kept}: restarting the robot session"


class ScenarioChanged(SessionEvent):
    kind: Literal["scenario_changed"] = "scenario_changed"
    scenario: str | None = None


class Exported(SessionEvent):
    kind: Literal["exported"] = "exported"
    format: str | None = None
    path: str | None = None

    def words(self) -> str:
        return f"exported the tree as {self.format} to {self.path}"


class Notice(SessionEvent):
    """Something the operator should read: ``level`` info, warning or error."""

    kind: Literal["notice"] = "notice"
    message: str | None = None
    level: str | None = None

    def words(self) -> str:
        return str(self.message)

    def tone(self) -> str | None:
        return self.level


class Error(SessionEvent):
    """``graft run`` ended on an error (the robot, the agent, a file)."""

    kind: Literal["error"] = "error"
    message: str | None = None

    def words(self) -> str:
        return f"error: {self.message}"


class UnknownEvent(SessionEvent):
    """A kind this version does not know (a newer log): kept, shown nowhere."""


Event = Annotated[Union[
    SessionStarted, Connected, Reconnected, Disconnected, ConnectionFailed, Refused, ContractFetched,
    ContractPublished, Geometry, SessionEnded, WorldState, WorldChanged, WorldReset, CommandQueued, Command,
    SynthesisStarted, ToolCall, AttemptSubmitted, AttemptNotGated, AttemptErrors, AttemptValid, ModelCall,
    ModelReply, ModelRetry, ModelTruncated, IntentChecked, SynthesisFinished, Plan, Decision, ExecutionStarted,
    Tick, CancelRequested, ExecutionFinished, SynthChanged, ModelChanged, RootstocksChanged, ScenarioChanged,
    Exported, Notice, Error,
], Field(discriminator="kind")]
"""The union of every event kind, discriminated on ``kind``."""

EVENT_ADAPTER: TypeAdapter[Any] = TypeAdapter(Event)

#: Each kind's model.
KINDS: dict[str, type[SessionEvent]] = {
    model.model_fields["kind"].default: model for model in get_args(get_args(Event)[0])
}

#: Where events go: the session log, a screen, a printer (a callable that takes one event).
EventSink = Callable[[SessionEvent], None]


def ignore(event: SessionEvent) -> None:
    """The sink of a caller that wants no events."""


def upgrade(kind: str, data: dict[str, Any]) -> tuple[str, dict[str, Any]]:
    """The kind and data of an event as this version names them: graft run used to log its
    ``decision`` as ``{"decision": ...}`` and its execution's end as ``result``."""
    kind = OLD_KINDS.get(kind, kind)
    if kind == "decision" and "choice" not in data and "decision" in data:
        data = {"choice": data["decision"], **{k: v for k, v in data.items() if k != "decision"}}
    return kind, data


def event_from(kind: str, data: dict[str, Any]) -> SessionEvent:
    """The typed event of a logged ``kind`` and ``data`` (old names translated). Raises
    :class:`pydantic.ValidationError` when the data is not the shape of its kind."""
    kind, data = upgrade(kind, data)
    model = KINDS.get(kind)
    if model is None:
        return UnknownEvent.model_validate({**data, "kind": kind})
    return model.from_data(data)


def validation_problem(exc: ValidationError) -> str:
    """A pydantic ValidationError in one line: where in the data, what is wrong, how many more."""
    first = exc.errors()[0]
    where = ".".join(str(part) for part in first["loc"]) or "data"
    more = f" (+{exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
    return f"{where}: {first['msg']}{more}"
