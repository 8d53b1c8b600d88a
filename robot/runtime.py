"""The robot's runtime: a validated IR tree becomes a py_trees tree and is ticked to an end.

Skill leaves start the backend's action and return RUNNING until it ends (``update()`` never
blocks); halting a running leaf (a selector pre-empting it, a timeout, a cancel) cancels the robot
action. Composites and decorators are built from the table :data:`BUILDERS` — one row per contract
operator: the PyTrees JSON operators are py_trees' own, the BT.CPP v4 ones (``Sequence``,
``ReactiveFallback``, ``RetryUntilSuccessful``...) are the BT.CPP semantics of ``robot.btcpp``.

Before every tick the backend's ``before_tick()`` runs (a lockstep simulator advances its clock
there), and a backend may end an episode (``episode_over()``: a simulated time horizon).

An :class:`Execution` ticks at a configurable rate (sleeping only until the next tick *or* until a
running skill ends, whichever is first, so a fast simulator is not slowed down by the tick
period), stops on a wall-clock timeout or an outside cancel, and records one :class:`Snapshot`
per tick. Nothing in here raises out of ``run()``: a simulator exception becomes status ERROR.
"""

from __future__ import annotations

import itertools
import operator as op
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any, Literal

import py_trees
from py_trees.common import Status
from pydantic import BaseModel, Field

from robot import btcpp
from robot.backends.base import RobotBackend, SkillHandle
from robot.ir import Action, Composite, Condition, Decorator, Node, Param, Tree
from robot.world import SkillOutcome, WorldState

ExecutionStatus = Literal["SUCCESS", "FAILURE", "TIMEOUT", "CANCELLED", "ERROR"]
NodeStatus = Literal["IDLE", "RUNNING", "SUCCESS", "FAILURE"]

_STATUS_NAMES: dict[Status, NodeStatus] = {Status.INVALID: "IDLE", Status.RUNNING: "RUNNING",
                                           Status.SUCCESS: "SUCCESS", Status.FAILURE: "FAILURE"}


class Snapshot(BaseModel):
    """The tree after one tick: every node's status and the blackboard keys that changed."""

    tick: int
    elapsed_ms: float
    statuses: dict[str, NodeStatus]
    blackboard: dict[str, Any] = Field(default_factory=dict)


class ExecutionResult(BaseModel):
    """How an execution ended, with the world before and after and the per-tick trace."""

    tree_id: str | None = None
    status: ExecutionStatus
    message: str = ""
    ticks: int = 0
    runtime_ms: float = 0.0
    world_before: WorldState | None = None
    world_after: WorldState | None = None
    trace: list[Snapshot] = Field(default_factory=list)


# --- blackboard ----------------------------------------------------------------------------


#: py_trees reads a '.' in a key as attribute access (``key.attr``), but the gate's key syntax
#: allows dots, so they are stored as this lookalike (gate-valid keys are ASCII, so it cannot clash).
_DOT = "\u2024"


def _stored(key: str) -> str:
    return key.replace(".", _DOT)


class Blackboard:
    """One execution's keys on the py_trees blackboard, in a namespace of its own.

    py_trees keeps a single process-wide store. Each execution writes under ``/graft/<n>/`` (tree
    keys start with a letter or '_', so none can escape it), so two executions in one process never
    see each other's keys, and ``close()`` removes the keys when the run ends.
    """

    _numbers = itertools.count(1)

    def __init__(self, initial: dict[str, Any]) -> None:
        self.namespace = f"/graft/{next(self._numbers)}"
        self._prefix = self.namespace + "/"
        self._client = py_trees.blackboard.Client(name=f"graft{self.namespace}", namespace=self.namespace)
        for key, value in initial.items():
            self.set(key, value)
        self._seen: dict[str, Any] = dict(self.items())

    def _register(self, key: str) -> str:
        key = _stored(key)
        if not self._client.is_registered(key=key):
            self._client.register_key(key=key, access=py_trees.common.Access.WRITE)
        return key

    def set(self, key: str, value: Any) -> None:
        self._client.set(self._register(key), value)

    def exists(self, key: str) -> bool:
        return self._client.exists(self._register(key))

    def get(self, key: str) -> Any:
        return self._client.get(self._register(key))

    def items(self) -> Iterator[tuple[str, Any]]:
        for key, value in list(py_trees.blackboard.Blackboard.storage.items()):
            if key.startswith(self._prefix):
                yield key[len(self._prefix):].replace(_DOT, "."), value

    def close(self) -> None:
        """Take this execution's keys and client off the process-wide blackboard."""
        for key in [k for k in list(py_trees.blackboard.Blackboard.storage) if k.startswith(self._prefix)]:
            py_trees.blackboard.Blackboard.unset(key)
        self._client.unregister(clear=False)

    def changes(self) -> dict[str, Any]:
        """Keys whose value changed since the last call."""
        changed = {k: v for k, v in self.items() if k not in self._seen or self._seen[k] != v}
        self._seen.update(changed)
        return changed


# --- leaves --------------------------------------------------------------------------------


class SkillBehaviour(py_trees.behaviour.Behaviour):
    """A skill leaf: start the robot action on entry, poll it each tick, cancel it on halt."""

    def __init__(self, node: Action, backend: RobotBackend, blackboard: Blackboard,
                 on_outcome: Callable[[Action, SkillOutcome], None]) -> None:
        super().__init__(name=node.name or node.skill)
        self.node = node
        self.backend = backend
        self.blackboard = blackboard
        self.on_outcome = on_outcome
        self.handle: SkillHandle | None = None
        self.stuck = False
        """True once a cancel gave up on this action (a wedged robot driver)."""

    def _resolve(self, param: Param) -> Any:
        if param.source == "literal":
            return param.value
        assert param.key is not None
        if self.blackboard.exists(param.key):
            return self.blackboard.get(param.key)
        if param.has_default:
            return param.default
        raise KeyError(param.key)

    def initialise(self) -> None:
        self.handle = None
        self.stuck = False
        try:
            params = {name: self._resolve(param) for name, param in self.node.params.items()}
        except KeyError as missing:
            self.feedback_message = f"blackboard key {missing.args[0]!r} is not set"
            return
        self.handle = self.backend.start_skill(self.node.skill, params)
        self.feedback_message = "running"

    def update(self) -> Status:
        if self.handle is None:
            return Status.FAILURE  # a blackboard parameter was missing; feedback says which
        outcome = self.handle.result()
        if outcome is None:
            return Status.RUNNING
        self._write_outputs(outcome)
        self.feedback_message = outcome.message or outcome.status
        self.on_outcome(self.node, outcome)
        return Status.SUCCESS if outcome.success else Status.FAILURE

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID and self.handle is not None and not self.handle.done():
            if self.stuck:
                return  # cancelled once already and the robot did not stop: do not block again
            self.handle.cancel()
            self.stuck = not self.handle.done()
            self.feedback_message = ("halted, but the robot action did not stop (the robot is not responding)"
                                     if self.stuck else "halted: robot action cancelled")

    def wait(self, timeout: float) -> None:
        """Block until this skill ends or ``timeout`` passes (used between ticks)."""
        if self.handle is not None and not self.handle.done():
            self.handle.wait(timeout)

    def _write_outputs(self, outcome: SkillOutcome) -> None:
        values = {"status": outcome.status, "message": outcome.message, **outcome.outputs}
        for output, key in self.node.outputs.items():
            if output in values:
                self.blackboard.set(key, values[output])


_COMPARE: dict[str, Callable[[Any, Any], bool]] = {
    "==": op.eq, "!=": op.ne, ">": op.gt, ">=": op.ge, "<": op.lt, "<=": op.le,
    "in": lambda current, given: current in given,
    "contains": lambda current, given: given in current,
    "truthy": lambda current, _given: bool(current),
}


class ConditionBehaviour(py_trees.behaviour.Behaviour):
    """``key operator value`` on the blackboard; a key that is not set is FAILURE."""

    def __init__(self, node: Condition, blackboard: Blackboard) -> None:
        super().__init__(name=node.name or f"{node.key} {node.comparison}")
        self.node = node
        self.blackboard = blackboard

    def update(self) -> Status:
        if not self.blackboard.exists(self.node.key):
            self.feedback_message = f"{self.node.key!r} is not set"
            return Status.FAILURE
        current = self.blackboard.get(self.node.key)
        try:
            holds = _COMPARE[self.node.comparison](current, self.node.value)
        except TypeError as exc:  # e.g. 'in' on a number: the comparison simply does not hold
            self.feedback_message = f"cannot compare: {exc}"
            return Status.FAILURE
        self.feedback_message = f"{self.node.key}={current!r}"
        return Status.SUCCESS if holds else Status.FAILURE


# --- composites and decorators: one row per contract operator --------------------------------

@dataclass(frozen=True)
class BuildContext:
    """What a builder may need besides the node and its children."""

    clock: Callable[[], float] = time.monotonic
    """The robot's clock in seconds (a simulator's simulated time): Timeout and Delay read it."""


Builder = Callable[[Node, list[py_trees.behaviour.Behaviour], BuildContext], py_trees.behaviour.Behaviour]


def _parallel_policy(fields: dict[str, Any]) -> py_trees.common.ParallelPolicy.Base:
    if fields.get("policy", "success_on_all") == "success_on_one":
        return py_trees.common.ParallelPolicy.SuccessOnOne()
    return py_trees.common.ParallelPolicy.SuccessOnAll(synchronise=fields.get("synchronise", True))


def _label(node: Node) -> str:
    return node.name or node.operator


BUILDERS: dict[str, Builder] = {
    # PyTrees JSON spec (py_trees' own composites and decorators)
    "sequence": lambda n, c, _: py_trees.composites.Sequence(_label(n), memory=n.fields.get("memory", True), children=c),
    "selector": lambda n, c, _: py_trees.composites.Selector(_label(n), memory=n.fields.get("memory", True), children=c),
    "parallel": lambda n, c, _: py_trees.composites.Parallel(_label(n), policy=_parallel_policy(n.fields), children=c),
    "inverter": lambda n, c, _: py_trees.decorators.Inverter(_label(n), child=c[0]),
    "retry": lambda n, c, _: py_trees.decorators.Retry(_label(n), child=c[0], num_failures=n.fields["num_failures"]),
    "repeat": lambda n, c, _: py_trees.decorators.Repeat(_label(n), child=c[0], num_success=n.fields["num_success"]),
    "timeout": lambda n, c, _: py_trees.decorators.Timeout(_label(n), child=c[0], duration=float(n.fields["duration"])),
    "failure_is_success": lambda n, c, _: py_trees.decorators.FailureIsSuccess(_label(n), child=c[0]),
    "success_is_failure": lambda n, c, _: py_trees.decorators.SuccessIsFailure(_label(n), child=c[0]),
    # BehaviorTree.CPP v4 (robot.btcpp: BT.CPP's own tick and halt rules, one row each)
    **btcpp.BUILDERS,
}


class BuiltTree:
    """The py_trees behaviours of one IR tree, with the node id of each."""

    def __init__(self, root: py_trees.behaviour.Behaviour, ids: dict[str, py_trees.behaviour.Behaviour]) -> None:
        self.root = root
        self.ids = ids
        self.skills = [b for b in ids.values() if isinstance(b, SkillBehaviour)]
        self._reached: dict[py_trees.behaviour.Behaviour, Status] = {}

    def tick(self) -> None:
        """One tick, remembering the status each node reached when it was ticked.

        A composite resets a finished child to INVALID in the same tick it moves on (a selector
        leaving a failed branch), so the status after the tick would hide that the branch failed;
        the status a node reached while being ticked is what the operator needs to see.
        """
        self._reached = {}
        for behaviour in self.root.tick():
            self._reached[behaviour] = behaviour.status

    def halt(self) -> None:
        """Stop every running node; running skill leaves cancel their robot actions. Then every
        node is IDLE, as after BT.CPP's ``haltTree()`` (a BT.CPP reset stops one level down, so
        a SequenceWithMemory's remembered children would otherwise keep their SUCCESS)."""
        self._reached = {}
        self.root.stop(Status.INVALID)
        for behaviour in self.root.iterate():
            if behaviour.status != Status.INVALID:
                behaviour.stop(Status.INVALID)

    def statuses(self) -> dict[str, NodeStatus]:
        """Each node's status after the last tick, or the result it reached during it."""
        out: dict[str, NodeStatus] = {}
        for node_id, behaviour in self.ids.items():
            status = behaviour.status
            if status == Status.INVALID:
                status = self._reached.get(behaviour, status)
            out[node_id] = _STATUS_NAMES[status]
        return out


def build(tree: Tree, backend: RobotBackend, blackboard: Blackboard,
          on_outcome: Callable[[Action, SkillOutcome], None]) -> BuiltTree:
    """IR -> py_trees. The tree must have passed the gate (operators canonical, fields filled)."""
    ids: dict[str, py_trees.behaviour.Behaviour] = {}
    context = BuildContext(clock=backend.clock)

    def visit(node: Node) -> py_trees.behaviour.Behaviour:
        behaviour: py_trees.behaviour.Behaviour
        if isinstance(node, Action):
            behaviour = SkillBehaviour(node, backend, blackboard, on_outcome)
        elif isinstance(node, Condition):
            behaviour = ConditionBehaviour(node, blackboard)
        else:
            assert isinstance(node, Composite | Decorator)
            behaviour = BUILDERS[node.operator](node, [visit(child) for child in node.children], context)
        ids[node.id] = behaviour
        return behaviour

    return BuiltTree(visit(tree.root), ids)


# --- execution -----------------------------------------------------------------------------


class Execution:
    """One run of one validated tree on one backend. ``cancel()`` may be called from any thread."""

    _ids = itertools.count(1)

    def __init__(self, tree: Tree, backend: RobotBackend, tree_id: str | None = None, *,
                 tick_hz: float = 20.0, timeout_s: float = 120.0, keep_trace: bool = True) -> None:
        self.id = f"exec-{next(self._ids)}"
        self.tree = tree
        self.tree_id = tree_id
        self.backend = backend
        self.period = 1.0 / tick_hz if tick_hz > 0 else 0.0
        self.timeout_s = timeout_s
        self.keep_trace = keep_trace
        self._cancel = threading.Event()
        self._errors: list[str] = []
        self._last_failure = ""
        self._episode_end = ""
        self.tick = 0
        self.last_snapshot: Snapshot | None = None

    def cancel(self) -> None:
        self._cancel.set()

    @property
    def cancelled(self) -> bool:
        return self._cancel.is_set()

    def _on_outcome(self, node: Action, outcome: SkillOutcome) -> None:
        if outcome.status == "ERROR":
            self._errors.append(f"{node.id} {node.skill}: {outcome.message}")
        elif not outcome.success:
            self._last_failure = f"{node.name or node.skill}: {outcome.message or outcome.status}"

    def run(self, on_tick: Callable[[Snapshot], None] | None = None) -> ExecutionResult:
        """Tick to the end; never raises. ``on_tick`` is called after every tick."""
        started = time.perf_counter()
        trace: list[Snapshot] = []
        result = ExecutionResult(tree_id=self.tree_id, status="ERROR")
        built: BuiltTree | None = None
        blackboard: Blackboard | None = None
        try:
            result.world_before = self.backend.world_state()
            blackboard = Blackboard(self.tree.blackboard)
            built = build(self.tree, self.backend, blackboard, self._on_outcome)
            status = self._loop(built, blackboard, started, trace, on_tick)
            result.status = status
            result.message = self._message(status, built)
        except Exception as exc:  # noqa: BLE001 - the robot must survive its own bugs too
            result.status, result.message = "ERROR", f"{type(exc).__name__}: {exc}"
        finally:
            if built is not None:
                if built.root.status == Status.RUNNING:
                    _halt(built)
                # A tick that raised half-way leaves the nodes above a started skill without a
                # RUNNING status, so halting from the root would not reach it: stop every action.
                for skill in built.skills:
                    skill.terminate(Status.INVALID)
                stuck = [f"{s.node.id} {s.node.skill}" for s in built.skills if s.stuck]
                if stuck:
                    result.message = (f"{result.message}; the robot did not stop: {', '.join(stuck)} is not "
                                      "responding to its cancel (the robot stays busy until it returns)")
            try:
                result.world_after = self.backend.world_state()
            except Exception as exc:  # noqa: BLE001
                result.message = result.message or f"world state unavailable: {exc}"
            if blackboard is not None:
                blackboard.close()
        result.ticks = self.tick
        result.runtime_ms = round((time.perf_counter() - started) * 1000, 3)
        result.trace = trace
        return result

    def _loop(self, built: BuiltTree, blackboard: Blackboard, started: float, trace: list[Snapshot],
              on_tick: Callable[[Snapshot], None] | None) -> ExecutionStatus:
        deadline = started + self.timeout_s
        while True:
            if self._cancel.is_set():
                _halt(built)
                self._record(built, blackboard, started, trace, on_tick)
                return "CANCELLED"
            next_tick = time.perf_counter() + self.period
            self.backend.before_tick()
            built.tick()
            self.tick += 1
            self._record(built, blackboard, started, trace, on_tick)
            if self._errors:
                _halt(built)
                return "ERROR"
            if built.root.status == Status.SUCCESS:
                return "SUCCESS"
            if built.root.status == Status.FAILURE:
                return "FAILURE"
            ended = self.backend.episode_over()
            if ended:
                _halt(built)
                self._record(built, blackboard, started, trace, on_tick)
                self._episode_end = ended
                return "TIMEOUT"
            if time.perf_counter() >= deadline:
                _halt(built)
                self._record(built, blackboard, started, trace, on_tick)
                return "TIMEOUT"
            self._wait(built, min(next_tick, deadline))

    def _wait(self, built: BuiltTree, until: float) -> None:
        """Sleep until the next tick is due, waking early when a running skill ends or on cancel.
        A lockstep simulator only moves when ticked, so there is nothing to wait for."""
        if self.backend.lockstep:
            return
        running = [s for s in built.skills if s.status == Status.RUNNING]
        remaining = until - time.perf_counter()
        if remaining <= 0:
            return
        if running:
            running[0].wait(min(remaining, 0.05))
        else:
            self._cancel.wait(remaining)

    def _record(self, built: BuiltTree, blackboard: Blackboard, started: float, trace: list[Snapshot],
                on_tick: Callable[[Snapshot], None] | None) -> None:
        snapshot = Snapshot(tick=self.tick, elapsed_ms=round((time.perf_counter() - started) * 1000, 3),
                            statuses=built.statuses(), blackboard=blackboard.changes())
        self.last_snapshot = snapshot
        if self.keep_trace:
            trace.append(snapshot)
        if on_tick is not None:
            on_tick(snapshot)

    def _message(self, status: ExecutionStatus, built: BuiltTree) -> str:
        if status == "ERROR":
            return "; ".join(self._errors)
        if status == "TIMEOUT":
            return self._episode_end or f"wall-clock timeout after {self.timeout_s:g} s"
        if status == "CANCELLED":
            return "cancelled; the robot action was stopped"
        if status == "FAILURE":
            return self._last_failure or built.root.feedback_message or "the tree failed"
        return "the tree succeeded"


def _halt(built: BuiltTree) -> None:
    built.halt()
