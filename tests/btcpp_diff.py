"""Differential testing of robot/btcpp.py against the real BehaviorTree.CPP v4 engine.

Shared by ``tests/test_btcpp_diff.py`` (a few hundred random trees on every test run) and
``bench/bench_btcpp_diff.py`` (thousands). The reference is ``behaviortreepy``: Python bindings of
BehaviorTree.CPP v4 with the engine compiled in, so the same XML runs on BT.CPP's own controls,
decorators and ScriptCondition.

A random tree is drawn from the Panther contract's permitted operators (their fields in the
contract's ranges) over two kinds of leaf:

- scripted actions ``A0``, ``A1``, ...: each run of a leaf plays a script ("RRS": RUNNING twice,
  then SUCCESS; the k-th start plays the k-th script, cycling) and may write a blackboard entry
  when it ends, so that later ScriptConditions see the blackboard change;
- ``ScriptCondition`` in the contract's one-comparison form, over typed entries (int, double,
  bool, string) set before the run.

Both engines run the same XML with the same leaves registered: on ours the XML goes through the
robot's parser (``robot.formats.btcpp_xml``) and the runtime's own builder (``robot.runtime.build``)
with a backend whose skills are the scripts, so the leaves are the runtime's ``SkillBehaviour``;
on BT.CPP each ``A<i>`` is a stateful action (onStart / onRunning / onHalted) calling the same
scripts. Each tick records, on both sides and in the same way:

- the root's status;
- every leaf event in order (start, each tick's letter, halt);
- for every node, its status after the tick and the last non-IDLE status it took during the tick
  (BT.CPP's from its StdCoutLogger transitions, ours from the same transitions traced on the
  py_trees behaviours), so a child that completed and was reset in the same tick still shows.

Time: BT.CPP's Timeout and Delay run timers in a thread on the wall clock, ours read the robot's
clock at each tick. A tree with a Timeout or Delay is therefore ticked every :data:`PERIOD_S` of
wall time on BT.CPP while our clock reads ``tick * PERIOD_S``, and every ``msec`` / ``delay_msec``
is a whole number of periods plus a half, so each deadline falls half a period away from any tick
and both engines see it pass between the same two ticks. A halt that BT.CPP's timer thread makes
between two ticks is counted in the next tick, the one in which ours makes it.
"""

from __future__ import annotations

import collections
import os
import random
import re
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any
from xml.sax.saxutils import quoteattr

import py_trees
from py_trees.common import Status

from robot.backends.base import CompletedSkillHandle, RobotBackend, SkillHandle
from robot.formats import btcpp_xml
from robot.ir import Action, Tree
from robot.runtime import Blackboard, build
from robot.world import SkillOutcome, WorldGeometry, WorldState, WorldVocabulary

PERIOD_S = 0.02
"""Wall-clock period between the ticks of a tree with a Timeout or Delay (BT.CPP side)."""
MAX_TICKS = 24
"""Ticks per tree at most (untimed); a tree still running then is halted, and the halt compared."""
MAX_TIMED_TICKS = 14
"""Ticks at most for a tree with a Timeout or Delay (each costs PERIOD_S of wall time)."""
MAX_LEAVES = 48
"""Scripted action IDs registered on the BT.CPP factory (A0 ... A47)."""

IDLE, RUNNING, SUCCESS, FAILURE = "IDLE", "RUNNING", "SUCCESS", "FAILURE"
TIMER_MARK = "@timer"
"""Marks a halt BT.CPP's timer thread made between two ticks (a Timeout's deadline)."""
_OURS: dict[Status, str] = {Status.INVALID: IDLE, Status.RUNNING: RUNNING, Status.SUCCESS: SUCCESS,
                            Status.FAILURE: FAILURE}

#: BT.CPP script errors that docs/btcpp_semantics.md explains (ours answers where BT.CPP throws).
EXPLAINED_ERRORS: dict[str, re.Pattern[str]] = {
    "unset entry": re.compile(r"Variable not found"),
    "truthy non-bool": re.compile(r"Implicit casting to bool is not allowed|no known safe conversion between "
                                  r"\[std::string\] and \[bool\]"),
    "string vs number": re.compile(r"failed string to number conversion"),
}


# --- the random trees ----------------------------------------------------------------------


@dataclass
class Run:
    """One run of a scripted leaf: a letter per tick (R, then S or F), and an entry it writes at
    the end (``(key, value)``) or None."""

    steps: str
    write: tuple[str, Any] | None = None


@dataclass
class Gen:
    """A node of a generated tree: its XML tag and attributes, children, and (leaf) scripts."""

    tag: str
    attrs: dict[str, str] = field(default_factory=dict)
    children: list[Gen] = field(default_factory=list)
    runs: list[Run] = field(default_factory=list)

    def walk(self) -> Iterator[Gen]:
        yield self
        for child in self.children:
            yield from child.walk()


#: Blackboard entries a tree may read, with their types; each is set before the run (unless a
#: case drops one on purpose) and written by leaves with values of the same type.
ENTRIES: dict[str, type] = {"count": int, "level": float, "flag": bool, "mode": str}
_VALUES: dict[type, list[Any]] = {int: [0, 1, 2, 3], float: [0.25, 0.5, 1.0, 1.5], bool: [True, False],
                                  str: ["dock", "patrol", ""]}
_COMPARE = ("==", "!=", ">", ">=", "<", "<=")


@dataclass
class Case:
    """One random tree with its initial blackboard."""

    seed: int
    root: Gen
    blackboard: dict[str, Any]

    @property
    def timed(self) -> bool:
        return any(node.tag in ("Timeout", "Delay") for node in self.root.walk())

    @property
    def leaves(self) -> list[Gen]:
        return [node for node in self.root.walk() if node.runs]

    def xml(self) -> str:
        """The tree as BT.CPP v4 XML; every node named ``n<preorder index>``."""
        lines = ['<root BTCPP_format="4" main_tree_to_execute="MainTree">', '  <BehaviorTree ID="MainTree">']
        for index, node in enumerate(self.root.walk()):
            node.attrs = {"name": f"n{index}", **{k: v for k, v in node.attrs.items() if k != "name"}}
        _xml(self.root, 2, lines)
        lines += ["  </BehaviorTree>", "</root>", ""]
        return "\n".join(lines)


def _xml(node: Gen, depth: int, lines: list[str]) -> None:
    pad = "  " * depth
    attrs = "".join(f" {key}={quoteattr(value)}" for key, value in node.attrs.items())
    if not node.children:
        lines.append(f"{pad}<{node.tag}{attrs}/>")
        return
    lines.append(f"{pad}<{node.tag}{attrs}>")
    for child in node.children:
        _xml(child, depth + 1, lines)
    lines.append(f"{pad}</{node.tag}>")


class Generator:
    """Random trees over the contract's permitted controls and decorators.

    ``operators`` is the contract's operator table (name -> spec with ``kind``, ``permitted`` and
    ``fields``); the field values drawn here must stay inside the contract's ranges, and every
    field the contract declares must have a drawer (checked at construction), so a new operator
    or field in the contract fails loudly here instead of going untested.
    """

    def __init__(self, operators: dict[str, Any], rng: random.Random, *, timed: bool = False,
                 explained: float = 0.0) -> None:
        self.rng = rng
        self.timed = timed
        self.explained = explained
        self.controls = sorted(n for n, s in operators.items() if s.permitted and s.kind == "composite")
        self.decorators = sorted(n for n, s in operators.items() if s.permitted and s.kind == "decorator"
                                 and (timed or n not in ("Timeout", "Delay")))
        self.specs = operators
        for name in self.controls + self.decorators:
            missing = set(operators[name].fields) - set(self._drawers(name, 2))
            assert not missing, f"no drawer for {name} fields {sorted(missing)}"

    def _drawers(self, name: str, children: int) -> dict[str, Callable[[], Any]]:
        rng = self.rng
        mid = lambda: round((rng.randint(0, 5) + 0.5) * PERIOD_S * 1000)  # noqa: E731 - between ticks
        table: dict[str, dict[str, Callable[[], Any]]] = {
            "Parallel": {"success_count": lambda: self._threshold(children),
                         "failure_count": lambda: self._threshold(children)},
            "RetryUntilSuccessful": {"num_attempts": lambda: rng.choice([-1, 1, 2, 3])},
            "Repeat": {"num_cycles": lambda: rng.choice([-1, 1, 2, 3])},
            "Timeout": {"msec": mid},
            "Delay": {"delay_msec": mid},  # not 0: BT.CPP's timer thread races the tick then
        }
        return table.get(name, {})

    def _threshold(self, children: int) -> int:
        """A Parallel count BT.CPP accepts for ``children`` children: 1..n, or -1..-n."""
        value = self.rng.randint(1, children)
        return value if self.rng.random() < 0.6 else -value

    def case(self, seed: int) -> Case:
        blackboard = {key: self.rng.choice(_VALUES[kind]) for key, kind in ENTRIES.items()}
        if self.rng.random() < self.explained:
            del blackboard[self.rng.choice(sorted(blackboard))]
        leaves = iter(range(MAX_LEAVES))
        root = self._control(0, leaves, budget=[self.rng.randint(3, 14)])
        return Case(seed=seed, root=root, blackboard=blackboard)

    def _node(self, depth: int, leaves: Iterator[int], budget: list[int]) -> Gen:
        budget[0] -= 1
        roll = self.rng.random()
        if depth >= 4 or budget[0] <= 0 or roll < 0.35:
            return self._leaf(leaves)
        if roll < 0.65:
            return self._decorator(depth, leaves, budget)
        return self._control(depth, leaves, budget)

    def _control(self, depth: int, leaves: Iterator[int], budget: list[int]) -> Gen:
        name = self.rng.choice(self.controls)
        children = [self._node(depth + 1, leaves, budget) for _ in range(self.rng.randint(1, 4))]
        attrs = {key: str(draw()) for key, draw in self._drawers(name, len(children)).items()
                 if self.rng.random() < 0.8}
        return Gen(name, attrs, children)

    def _decorator(self, depth: int, leaves: Iterator[int], budget: list[int]) -> Gen:
        timers = [name for name in self.decorators if name in ("Timeout", "Delay")]
        name = self.rng.choice(timers if timers and self.rng.random() < 0.4 else self.decorators)
        attrs = {key: str(draw()) for key, draw in self._drawers(name, 1).items()}
        return Gen(name, attrs, [self._node(depth + 1, leaves, budget)])

    def _leaf(self, leaves: Iterator[int]) -> Gen:
        if self.rng.random() < 0.3:
            return Gen("ScriptCondition", {"code": self._code()})
        runs = [self._run() for _ in range(self.rng.randint(1, 3))]
        return Gen(f"A{next(leaves)}", runs=runs)

    def _run(self) -> Run:
        rng = self.rng
        waits = rng.choice([0, 0, 1, 1, 2, 3]) if rng.random() > 0.05 else 30
        steps = "R" * waits + ("S" if rng.random() < 0.6 else "F")
        write = None
        if rng.random() < 0.3:
            key = rng.choice(sorted(ENTRIES))
            write = (key, rng.choice(_VALUES[ENTRIES[key]]))
        return Run(steps, write)

    def _code(self) -> str:
        """A ScriptCondition in the contract's form whose meaning BT.CPP shares, or (at the rate
        ``explained``) one of the forms docs/btcpp_semantics.md says it does not."""
        rng = self.rng
        if rng.random() < self.explained:
            return rng.choice(["count", "mode", "mode > 2", "count == 'dock'"])
        key = rng.choice(sorted(ENTRIES))
        if key == "count":
            return f"count {rng.choice(_COMPARE)} {rng.choice(['0', '1', '2', '3', '1.5'])}"
        if key == "level":
            return f"level {rng.choice(_COMPARE)} {rng.choice(['0.25', '0.5', '1', '1.5'])}"
        if key == "flag":
            return rng.choice(["flag", "flag == true", "flag == false", "flag != true", "flag != false"])
        return f"mode {rng.choice(['==', '!='])} '{rng.choice(['dock', 'patrol', ''])}'"


# --- what one engine did ---------------------------------------------------------------------


@dataclass
class Trace:
    """One engine's run of a case: per tick, the root status, the leaf events and node statuses.

    The last entry is the final halt of a tree still running after the last tick (root status
    ``HALT``)."""

    roots: list[str] = field(default_factory=list)
    events: list[list[str]] = field(default_factory=list)
    finals: list[dict[str, str]] = field(default_factory=list)
    reached: list[dict[str, str]] = field(default_factory=list)
    error: str | None = None
    late_s: float = 0.0
    """How long after its due time (start + tick * PERIOD_S) the latest tick ended (BT.CPP)."""


class _Transitions:
    """Node statuses through a tick: after it (``final``) and the last non-IDLE one taken in it."""

    def __init__(self, names: list[str]) -> None:
        self.status = dict.fromkeys(names, IDLE)
        self.taken: dict[str, str] = {}

    def change(self, name: str, status: str) -> None:
        self.status[name] = status
        if status != IDLE:
            self.taken[name] = status

    def close_tick(self, trace: Trace, root: str) -> None:
        trace.finals.append({k: v for k, v in self.status.items() if k != root})
        trace.reached.append(dict(self.taken))
        self.taken = {}


class _Leaves:
    """The scripted leaves of one case, shared by both engines' callbacks: ``start`` returns the
    first letter of the leaf's next script, ``step`` the next letter, ``halt`` records a halt."""

    def __init__(self, case: Case) -> None:
        self.runs = {leaf.tag: leaf.runs for leaf in case.leaves}
        self.names = {leaf.tag: leaf.attrs["name"] for leaf in case.leaves}
        self.starts = dict.fromkeys(self.runs, 0)
        self.position = dict.fromkeys(self.runs, 0)
        self.current: dict[str, Run] = {}
        self.events: list[str] = []

    def start(self, tag: str) -> str:
        runs = self.runs[tag]
        self.current[tag] = runs[self.starts[tag] % len(runs)]
        self.starts[tag] += 1
        self.position[tag] = 0
        self.events.append(f"{self.names[tag]}:start")
        return self.step(tag)

    def step(self, tag: str) -> str:
        steps = self.current[tag].steps
        letter = steps[min(self.position[tag], len(steps) - 1)]
        self.position[tag] += 1
        self.events.append(f"{self.names[tag]}:{letter}")
        return letter

    def halt(self, tag: str, between_ticks: bool = False) -> None:
        self.events.append(f"{self.names[tag]}:halt" + (TIMER_MARK if between_ticks else ""))

    def take_events(self) -> list[str]:
        events, self.events = self.events, []
        return events


# --- ours: robot/btcpp.py through the runtime ------------------------------------------------


class _ScriptedHandle(SkillHandle):
    """One run of a scripted leaf as a robot action: each poll plays the next letter; a cancel
    before the end is the leaf's halt."""

    def __init__(self, leaves: _Leaves, tag: str) -> None:
        self.leaves = leaves
        self.tag = tag
        self.first: str | None = leaves.start(tag)
        self.outcome: SkillOutcome | None = None

    def done(self) -> bool:
        return self.outcome is not None

    def result(self) -> SkillOutcome | None:
        if self.outcome is not None:
            return self.outcome
        if self.first is not None:
            letter, self.first = self.first, None  # the letter the start drew, polled in that tick
        else:
            letter = self.leaves.step(self.tag)
        if letter == "R":
            return None
        run = self.leaves.current[self.tag]
        outputs = {f"out_{run.write[0]}": run.write[1]} if run.write else {}
        self.outcome = SkillOutcome(success=letter == "S", status="SUCCESS" if letter == "S" else "FAILURE",
                                    outputs=outputs)
        return self.outcome

    def cancel(self) -> None:
        if self.outcome is None:
            self.leaves.halt(self.tag)
            self.outcome = SkillOutcome(success=False, status="CANCELED")

    def wait(self, timeout: float | None = None) -> SkillOutcome | None:
        return self.outcome


class ScriptedBackend(RobotBackend):
    """A lockstep robot whose skills are the case's scripts and whose clock is the tick count."""

    name = "scripted"
    lockstep = True

    def __init__(self, leaves: _Leaves) -> None:
        self.leaves = leaves
        self.now = 0.0

    def clock(self) -> float:
        return self.now

    def start_skill(self, skill: str, params: dict[str, Any]) -> SkillHandle:
        if skill not in self.leaves.runs:
            return CompletedSkillHandle(SkillOutcome(success=False, status="INVALID_ACTION"))
        return _ScriptedHandle(self.leaves, skill)

    def vocabulary(self) -> WorldVocabulary:
        return WorldVocabulary()

    def world_state(self) -> WorldState:
        return WorldState()

    def geometry(self) -> WorldGeometry:
        return WorldGeometry()

    def reset(self, variant: Any = None) -> None:
        return None

    def shutdown(self) -> None:
        return None


_TRACED: dict[type, type] = {}


def _trace_status(behaviour: py_trees.behaviour.Behaviour, sink: _Transitions) -> None:
    """Make every status change of ``behaviour`` reach ``sink`` (py_trees sets ``status`` as a
    plain attribute, so the behaviour's class is swapped for a subclass with a property)."""
    cls = type(behaviour)
    traced = _TRACED.get(cls)
    if traced is None:
        def get(self: Any) -> Status:
            return self.__dict__["_diff_status"]

        def put(self: Any, value: Status) -> None:
            old = self.__dict__.get("_diff_status")
            self.__dict__["_diff_status"] = value
            if old is not None and old != value:
                self.__dict__["_diff_sink"].change(self.name, _OURS[value])

        traced = type(cls.__name__, (cls,), {"status": property(get, put)})
        _TRACED[cls] = traced
    value = behaviour.__dict__.pop("status")
    behaviour.__class__ = traced
    behaviour.__dict__["_diff_status"] = value
    behaviour.__dict__["_diff_sink"] = sink


def run_ours(case: Case, xml: str) -> Trace:
    """Tick the case on robot/btcpp.py: the robot's XML parser and the runtime's builder."""
    tree, problems = btcpp_xml.parse(xml)
    assert tree is not None, problems
    keys = {leaf.tag: sorted({run.write[0] for run in leaf.runs if run.write}) for leaf in case.leaves}
    for node in tree.walk():
        if isinstance(node, Action) and keys.get(node.skill):
            node.outputs = {f"out_{key}": key for key in keys[node.skill]}
    tree = Tree(root=tree.root, blackboard=dict(case.blackboard), format="xml")
    leaves = _Leaves(case)
    backend = ScriptedBackend(leaves)
    blackboard = Blackboard(tree.blackboard)
    try:
        built = build(tree, backend, blackboard, lambda node, outcome: None)
        names = [b.name for b in built.ids.values()]
        transitions = _Transitions(names)
        for behaviour in built.ids.values():
            _trace_status(behaviour, transitions)
        trace = Trace()
        limit = MAX_TIMED_TICKS if case.timed else MAX_TICKS
        for tick in range(limit):
            backend.now = round(tick * PERIOD_S, 9)
            built.tick()
            root = _OURS[built.root.status]
            trace.roots.append(root)
            trace.events.append(leaves.take_events())
            transitions.close_tick(trace, built.root.name)
            if root != RUNNING:
                break
        else:
            built.halt()
            trace.roots.append("HALT")
            trace.events.append(leaves.take_events())
            transitions.close_tick(trace, built.root.name)
        return trace
    finally:
        blackboard.close()


# --- BT.CPP: behaviortreepy ------------------------------------------------------------------

_STATUS_LINE = re.compile(r"\]: (\S+)\s+\x1b\[\d+m(\w+)\x1b\[0m -> \x1b\[\d+m(\w+)\x1b\[0m")


class Reference:
    """The BT.CPP factory with the scripted action IDs registered once; a case plugs its leaves in."""

    def __init__(self) -> None:
        import behaviortreepy as bt

        self.bt = bt
        self.factory = bt.BehaviorTreeFactory()
        self.leaves: _Leaves | None = None
        self.blackboard: Any = None
        self.ticking = False
        self.letters = {"R": bt.NodeStatus.RUNNING, "S": bt.NodeStatus.SUCCESS, "F": bt.NodeStatus.FAILURE}
        for index in range(MAX_LEAVES):
            tag = f"A{index}"
            self.factory.register_simple_stateful_action(
                tag, self._on(tag, start=True), self._on(tag, start=False), self._on_halted(tag))

    def _on(self, tag: str, start: bool) -> Callable[[Any], Any]:
        def callback(node: Any) -> Any:
            assert self.leaves is not None
            letter = self.leaves.start(tag) if start else self.leaves.step(tag)
            if letter != "R":
                run = self.leaves.current[tag]
                if run.write:
                    set_entry(self.blackboard, *run.write)
            return self.letters[letter]
        return callback

    def _on_halted(self, tag: str) -> Callable[[Any], None]:
        def callback(node: Any) -> None:
            assert self.leaves is not None
            self.leaves.halt(tag, between_ticks=not self.ticking)
        return callback

    def load(self, xml: str, blackboard: Any = None) -> Any:
        """createTreeFromText: BT.CPP's parser and factory (raises RuntimeError on what it refuses)."""
        return self.factory.create_tree_from_text(xml, blackboard) if blackboard is not None \
            else self.factory.create_tree_from_text(xml)

    def run(self, case: Case, xml: str) -> Trace:
        bt = self.bt
        self.leaves = _Leaves(case)
        self.blackboard = bt.Blackboard.create()
        for key, value in case.blackboard.items():
            set_entry(self.blackboard, key, value)
        names = [node.attrs["name"] for node in case.root.walk()]
        transitions = _Transitions(names)
        trace = Trace()
        tree = self.load(xml, self.blackboard)
        limit = MAX_TIMED_TICKS if case.timed else MAX_TICKS
        with _stdout_lines() as read:
            logger = bt.StdCoutLogger(tree)
            try:
                started = time.monotonic()
                for tick in range(limit):
                    due = started + tick * PERIOD_S
                    if case.timed:
                        _sleep_until(due)
                    self.ticking = True
                    try:
                        root = tree.tick_exactly_once().name
                    except RuntimeError as exc:
                        trace.error = str(exc)
                        logger.flush()
                        _apply(read(), transitions)
                        break
                    finally:
                        self.ticking = False
                        trace.late_s = max(trace.late_s, time.monotonic() - due)
                    logger.flush()
                    _apply(read(), transitions)
                    trace.roots.append(root)
                    trace.events.append(self.leaves.take_events())
                    transitions.close_tick(trace, names[0])
                    if root != RUNNING:
                        break
                else:
                    self.ticking = True
                    tree.halt_tree()
                    self.ticking = False
                    logger.flush()
                    _apply(read(), transitions)
                    trace.roots.append("HALT")
                    trace.events.append(self.leaves.take_events())
                    transitions.close_tick(trace, names[0])
            finally:
                del logger
                del tree
                self.leaves = None
        return trace


def set_entry(blackboard: Any, key: str, value: Any) -> None:
    """Write a Python value into a BT.CPP blackboard with the setter of its type."""
    if isinstance(value, bool):
        blackboard.set_bool(key, value)
    elif isinstance(value, int):
        blackboard.set_int(key, value)
    elif isinstance(value, float):
        blackboard.set_double(key, value)
    else:
        blackboard.set_string(key, str(value))


def _sleep_until(deadline: float) -> None:
    remaining = deadline - time.monotonic()
    if remaining > 0:
        time.sleep(remaining)


def _apply(lines: list[str], transitions: _Transitions) -> None:
    for line in lines:
        match = _STATUS_LINE.search(line)
        if match is not None and match.group(1) in transitions.status:
            transitions.change(match.group(1), match.group(3))


@contextmanager
def _stdout_lines() -> Iterator[Callable[[], list[str]]]:
    """Send file descriptor 1 (where BT.CPP's StdCoutLogger prints) to a file while the block runs;
    the callable returns the lines printed since its last call."""
    sys.stdout.flush()  # what Python buffered belongs to the real stdout
    with tempfile.TemporaryFile() as sink:
        saved = os.dup(1)
        os.dup2(sink.fileno(), 1)
        position = 0

        def read() -> list[str]:
            nonlocal position
            sink.seek(position)
            data = sink.read()
            position += len(data)
            return data.decode("utf-8", errors="replace").splitlines()

        try:
            yield read
        finally:
            os.dup2(saved, 1)
            os.close(saved)


# --- comparing -------------------------------------------------------------------------------


@dataclass
class Divergence:
    """The first tick at which the engines disagree, and on what."""

    seed: int
    tick: int
    what: str
    ours: Any
    theirs: Any
    xml: str
    explained: str | None = None

    def __str__(self) -> str:
        verdict = f"explained ({self.explained})" if self.explained else "UNEXPLAINED"
        return (f"seed {self.seed} tick {self.tick}: {self.what} differs [{verdict}]\n"
                f"  ours:   {self.ours}\n  BT.CPP: {self.theirs}\n{self.xml}")


def compare(case: Case, xml: str, ours: Trace, theirs: Trace) -> Divergence | None:
    """The first difference between the two traces, classified (explained or not), or None."""
    ticks = max(len(ours.roots), len(theirs.roots))
    for tick in range(ticks):
        if tick >= len(theirs.roots) and theirs.error is not None:
            return Divergence(case.seed, tick + 1, "BT.CPP raised", ours.roots[tick:tick + 1], theirs.error,
                              xml, _explain_error(case, theirs.error, ours, tick))
        events = _timer_halts_in_place(ours.events, theirs.events)
        for what, left, right in (("root status", ours.roots, theirs.roots), ("leaf events", ours.events, events),
                                  ("node statuses after the tick", ours.finals, theirs.finals),
                                  ("node statuses reached in the tick", ours.reached, theirs.reached)):
            a = left[tick] if tick < len(left) else None
            b = right[tick] if tick < len(right) else None
            if a != b:
                if isinstance(a, dict) and isinstance(b, dict):
                    a, b = ({k: v for k, v in a.items() if b.get(k) != v},
                            {k: v for k, v in b.items() if a.get(k) != v})
                return Divergence(case.seed, tick + 1, what, a, b, xml)
    return None


def _timer_halts_in_place(ours: list[list[str]], theirs: list[list[str]]) -> list[list[str]]:
    """BT.CPP's events with the halts its Timeout timers made before a tick moved to where ours
    made the same halts in that tick (when the Timeout was ticked past its deadline). A tick is
    rewritten only when ours made exactly those halts and otherwise the same events in the same
    order; else it stays as it was, marks included, and so differs."""
    out: list[list[str]] = []
    for tick, events in enumerate(theirs):
        timer = [event[: -len(TIMER_MARK)] for event in events if event.endswith(TIMER_MARK)]
        rest = [event for event in events if not event.endswith(TIMER_MARK)]
        mine = ours[tick] if tick < len(ours) else []
        remaining = list(mine)
        matched = True
        for halt in timer:
            if halt in remaining:
                remaining.remove(halt)
            else:
                matched = False
        out.append(list(mine) if timer and matched and remaining == rest else events)
    return out


def _explain_error(case: Case, error: str, ours: Trace, tick: int) -> str | None:
    """The documented category of a BT.CPP script error, when ours evaluated that same condition
    in that tick (docs/btcpp_semantics.md says what ours returns where BT.CPP throws)."""
    code = re.search(r"Error in script \[(.*?)\]", error)
    if tick >= len(ours.reached):
        return None
    names = [node.attrs["name"] for node in case.root.walk() if node.tag == "ScriptCondition"
             and (code is None or node.attrs.get("code") == code.group(1))]
    if not any(name in ours.reached[tick] for name in names):
        return None
    return next((label for label, pattern in EXPLAINED_ERRORS.items() if pattern.search(error)), None)


SLACK_S = 0.006
"""A timed tree's BT.CPP ticks must all end within this long of their due time: then every timer
started in a tick fires half a period, give or take less than the slack, away from any tick, so
BT.CPP and ours see each deadline pass between the same two ticks."""
ATTEMPTS = 6
"""Runs of a timed tree on BT.CPP until one keeps to the slack (a loaded machine delays ticks)."""


class TimingLost(Exception):
    """A timed tree could not be ticked on time on BT.CPP in ATTEMPTS runs: no verdict."""


def differential(case: Case, reference: Reference) -> Divergence | None:
    """Run ``case`` on both engines and compare (raises :class:`TimingLost` when a timed tree's
    BT.CPP ticks kept missing their slot, so that no verdict is drawn from a late tick)."""
    xml = case.xml()
    ours = run_ours(case, xml)
    for _ in range(ATTEMPTS if case.timed else 1):
        theirs = reference.run(case, xml)
        if not case.timed or theirs.late_s <= SLACK_S:
            return compare(case, xml, ours, theirs)
    raise TimingLost(f"seed {case.seed}: BT.CPP's ticks ended up to {theirs.late_s * 1000:.1f} ms late")


@dataclass
class Tally:
    """The verdicts over many trees (the test and bench/bench_btcpp_diff.py count them alike)."""

    unexplained: list[Divergence] = field(default_factory=list)
    explained: collections.Counter[str] = field(default_factory=collections.Counter)
    """Documented divergences (docs/btcpp_semantics.md), by what explains them."""
    late: list[str] = field(default_factory=list)
    """Timed trees not compared: a loaded machine kept BT.CPP's ticks from their slots."""

    def add(self, case: Case, reference: Reference) -> Divergence | None:
        """Compare one tree; the divergence when it is a new unexplained one."""
        try:
            divergence = differential(case, reference)
        except TimingLost as lost:
            self.late.append(str(lost))
            return None
        if divergence is None:
            return None
        if divergence.explained:
            self.explained[divergence.explained] += 1
            return None
        self.unexplained.append(divergence)
        return divergence


def cases(operators: dict[str, Any], seed: int, count: int, *, timed_share: float = 0.15,
          explained: float = 0.02) -> Iterator[Case]:
    """``count`` reproducible cases from ``seed``: a share of them may use Timeout and Delay."""
    rng = random.Random(seed)
    untimed = Generator(operators, rng, timed=False, explained=explained)
    timed = Generator(operators, rng, timed=True, explained=explained)
    for index in range(count):
        generator = timed if rng.random() < timed_share else untimed
        yield generator.case(seed * 1_000_003 + index)


# --- the real parser: loading what the project exports ----------------------------------------


class Parser:
    """BT.CPP's XML parser and factory with a robot's skills registered (as port-less actions:
    this binding registers Python nodes without port declarations)."""

    def __init__(self, skills: list[str]) -> None:
        import behaviortreepy as bt

        self.bt = bt
        self.factory = bt.BehaviorTreeFactory()
        for skill in skills:
            self.factory.register_simple_action(skill, lambda node: bt.NodeStatus.SUCCESS)

    def rewrite(self, xml: str) -> str:
        """Load ``xml`` with createTreeFromText (raises RuntimeError on what BT.CPP refuses) and
        return the tree as BT.CPP writes it back (``WriteTreeToXML``, the header of its FileLogger2
        file): BT.CPP's own reading of every node, port and default."""
        tree = self.factory.create_tree_from_text(xml)
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "tree.btlog")
            logger = self.bt.FileLogger(tree, path)
            del logger
            with open(path, "rb") as handle:
                data = handle.read()
        del tree
        start = len(b"BTCPP4-FileLogger2") + 1
        size = int.from_bytes(data[start:start + 4], "little", signed=True)
        return data[start + 4:start + 4 + size].decode("utf-8")


def without_skill_ports(xml: str, contract: Any) -> tuple[str, list[str]]:
    """``xml`` with the ports of every skill node removed, so BT.CPP can load it with port-less
    skills, and the problems BT.CPP would have raised with the real port declarations: a removed
    attribute that is neither a parameter nor an output of that skill in the contract (what the
    Groot2 model, ``btcpp_contract.tree_nodes_model``, declares)."""
    import xml.etree.ElementTree as writer  # defusedxml reads; the standard library writes

    from defusedxml import ElementTree

    root = ElementTree.fromstring(xml)
    problems: list[str] = []
    for element in root.iter():
        skill = element.get("ID") if element.tag in ("Action", "Condition") else element.tag
        spec = contract.skills.get(skill)
        if spec is None:
            continue
        for port in [key for key in element.attrib if key not in ("ID", "name")]:
            if port not in spec.params and port not in spec.outputs:
                problems.append(f"{skill} has no port {port!r}")
            del element.attrib[port]
    return writer.tostring(root, encoding="unicode"), problems


def same_tree(ours_xml: str, theirs_xml: str) -> list[str]:
    """How BT.CPP's reading of a tree differs from ours: node by node, the operator, the skill,
    the ScriptCondition, every control field ours read (BT.CPP adds its defaults), the children."""
    ours, problems = btcpp_xml.parse(ours_xml)
    theirs, their_problems = btcpp_xml.parse(theirs_xml)
    if ours is None or theirs is None:
        return [f"unreadable: {problems or their_problems}"]
    out: list[str] = []
    pairs = [(ours.root, theirs.root)]
    while pairs:
        a, b = pairs.pop()
        where = a.id
        if a.operator != b.operator or type(a) is not type(b):
            out.append(f"{where}: {a.operator} read as {b.operator}")
            continue
        if isinstance(a, Action) and isinstance(b, Action) and a.skill != b.skill:
            out.append(f"{where}: skill {a.skill} read as {b.skill}")
        fields_a, fields_b = getattr(a, "fields", {}), getattr(b, "fields", {})
        for key, value in fields_a.items():
            if str(fields_b.get(key)) != str(value):
                out.append(f"{where}: {a.operator} {key}={value!r} read as {fields_b.get(key)!r}")
        if a.name and a.name != b.name:
            out.append(f"{where}: name {a.name!r} read as {b.name!r}")
        for attribute in ("key", "comparison", "value"):
            if getattr(a, attribute, None) != getattr(b, attribute, None):
                out.append(f"{where}: condition {attribute} {getattr(a, attribute)!r} read as {getattr(b, attribute)!r}")
        if len(a.children) != len(b.children):
            out.append(f"{where}: {len(a.children)} children read as {len(b.children)}")
            continue
        pairs.extend(zip(a.children, b.children, strict=True))
    return out
