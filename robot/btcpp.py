"""BehaviorTree.CPP v4 control nodes and decorators, on py_trees.

BT.CPP's controls do not map 1:1 onto py_trees' (py_trees' memory sequence forgets its place
after a halt, its Retry counts failures, its Timeout is in seconds of wall time, and it has no
reactive controls that halt a running later child), so a BT.CPP tree runs on these behaviours
instead. Each class reproduces the ``tick()`` and ``halt()`` of the BT.CPP v4 node of the same name
(``src/controls/*.cpp``, ``src/decorators/*.cpp``) — the rules are in :data:`SEMANTICS`, one row per
operator, and ``docs/btcpp_semantics.md`` has the tick-by-tick sequences the tests check.

Conventions:

- BT.CPP's IDLE is py_trees' ``INVALID``; "halt a child" / "reset a child" is :func:`halt`: a
  running child is stopped (a running skill is cancelled) and becomes IDLE; a completed child only
  has its own status reset, as BT.CPP's ``resetStatus()`` does. As in BT.CPP, a control resets
  its children when it completes, so after a Sequence succeeds its children read IDLE again.
- BT.CPP's loops (Retry, Repeat) re-tick a child that completed within the same tick, but hand
  control back (return RUNNING and wake the tree) after a child that started and ended in one
  tick, so that an instant child cannot spin forever inside one tick; SequenceWithMemory hands
  control back the same way before its next child. Trees created by BT.CPP's factory always have
  that wake-up signal; we always yield there too.
- Timeout and Delay read the robot's clock (``ctx.clock``: simulated time on a simulator), not
  wall time: the deadline is checked at each tick, where BT.CPP's timer thread would have halted
  the child in between; the statuses seen tick by tick are the same.
- ``tests/test_btcpp_diff.py`` runs random trees on this module and on BehaviorTree.CPP itself
  (behaviortreepy) and compares them tick by tick.
- There is no SKIPPED status: this robot runs no ``_skipIf`` scripts (the parser refuses them).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

import py_trees
from py_trees.behaviour import Behaviour
from py_trees.common import Status

from robot.ir import Node

StatusSteps = Iterator[Behaviour]
EPSILON_S = 1e-6
"""Clock comparisons tolerate this much rounding (0.1 + 0.2 is due at 0.3)."""


def halt(child: Behaviour) -> None:
    """BT.CPP's haltChild/resetChild: halt the child if it runs (which halts what runs below it
    and cancels a running skill), then make it IDLE.

    A child that has completed only gets its own status reset, as BT.CPP's ``resetStatus()``
    does not reach further down: the children a SequenceWithMemory remembers as succeeded keep
    their SUCCESS after it failed and was reset, until it is halted or completes."""
    if child.status == Status.RUNNING:
        child.stop(Status.INVALID)
    elif child.status != Status.INVALID:
        child.status = Status.INVALID


def tick_child(child: Behaviour) -> StatusSteps:
    """BT.CPP's executeTick: tick the child (yielding what py_trees visitors see)."""
    yield from child.tick()


# --- controls ------------------------------------------------------------------------------


class BtControl(py_trees.composites.Composite):
    """Base of the BT.CPP controls: ``step()`` is the node's tick, returning its new status."""

    def tick(self) -> Iterator[Behaviour]:
        status = yield from self.step()
        if status != Status.RUNNING:
            self.current_child = None
        self.status = status
        yield self

    def step(self) -> Iterator[Behaviour]:  # pragma: no cover - abstract
        raise NotImplementedError
        yield self

    def reset_children(self) -> None:
        for child in self.children:
            halt(child)

    def stop(self, new_status: Status = Status.INVALID) -> None:
        """BT.CPP's ``ControlNode::halt()``: reset every child (halting the running ones), then
        forget what the node was doing."""
        if new_status == Status.INVALID:
            self.current_child = None
            self.reset_children()
        self.terminate(new_status)
        self.status = new_status

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID:
            self.on_halt()

    def on_halt(self) -> None:
        """BT.CPP's halt(): forget what the node was doing (children are halted by stop())."""


class _InOrder(BtControl):
    """Children in order, keeping the place while one runs. A child ending ``decisive`` ends the
    control with that status; when every child ran without it, the control ends ``exhausted``."""

    decisive: Status
    exhausted: Status

    def __init__(self, name: str, children: list[Behaviour]) -> None:
        super().__init__(name, children)
        self.index = 0

    def on_halt(self) -> None:
        self.index = 0

    yields = False
    """True for a control that hands control back (RUNNING) after a child that started and
    completed in one tick when more children remain (BT.CPP's wake-up yield)."""

    def step(self) -> Iterator[Behaviour]:
        while self.index < len(self.children):
            child = self.children[self.index]
            before = child.status
            yield from tick_child(child)
            if child.status == Status.RUNNING:
                self.current_child = child
                return Status.RUNNING
            if child.status == self.decisive:
                self.decided()
                return self.decisive
            self.index += 1
            if self.yields and before == Status.INVALID and self.index < len(self.children):
                return Status.RUNNING
        self.reset_children()
        self.index = 0
        return self.exhausted

    def decided(self) -> None:
        """A decisive child ended the control: start from the first child next time."""
        self.reset_children()
        self.index = 0


class Sequence(_InOrder):
    """BT.CPP ``Sequence``: keeps its place while a child runs; restarts from the first child after a failure."""

    decisive, exhausted = Status.FAILURE, Status.SUCCESS


class SequenceWithMemory(Sequence):
    """BT.CPP ``SequenceWithMemory``: after a failure (or a halt) it resumes at the child that
    failed; children that succeeded are not ticked again until the whole sequence succeeds. Unlike
    ``Sequence`` it yields: a child that starts and succeeds in one tick ends that tick (RUNNING),
    and the next child starts on the next tick (``sequence_with_memory_node.cpp``)."""

    yields = True

    def on_halt(self) -> None:
        pass  # BT.CPP keeps current_child_idx_ across a halt

    def decided(self) -> None:
        for later in self.children[self.index:]:
            halt(later)


class _Reactive(BtControl):
    """Every tick starts at the first child; a child that runs halts every other child. A child
    ending ``decisive`` ends the control with that status; otherwise it ends ``exhausted``."""

    decisive: Status
    exhausted: Status

    def step(self) -> Iterator[Behaviour]:
        for index, child in enumerate(self.children):
            yield from tick_child(child)
            if child.status == Status.RUNNING:
                for other, sibling in enumerate(self.children):
                    if other != index:
                        halt(sibling)
                self.current_child = child
                return Status.RUNNING
            if child.status == self.decisive:
                self.reset_children()
                return self.decisive
        self.reset_children()
        return self.exhausted


class ReactiveSequence(_Reactive):
    """BT.CPP ``ReactiveSequence``: every tick starts at the first child; a child that runs halts
    every other child; any failure halts the running child and fails."""

    decisive, exhausted = Status.FAILURE, Status.SUCCESS


class Fallback(_InOrder):
    """BT.CPP ``Fallback``: tries children in order, keeping its place while one runs; succeeds at
    the first success, fails when all failed."""

    decisive, exhausted = Status.SUCCESS, Status.FAILURE


class ReactiveFallback(_Reactive):
    """BT.CPP ``ReactiveFallback``: every tick starts at the first child; a child that runs halts
    every other child; a success of an earlier child halts the running one and succeeds."""

    decisive, exhausted = Status.SUCCESS, Status.FAILURE


class Parallel(BtControl):
    """BT.CPP ``Parallel``: ticks every child that has not completed; succeeds once success_count
    children succeeded, fails once failure_count failed (or success became impossible). Negative
    counts count from the number of children: -1 means all."""

    def __init__(self, name: str, children: list[Behaviour], success_count: int = -1, failure_count: int = 1) -> None:
        super().__init__(name, children)
        self.success_count = success_count
        self.failure_count = failure_count
        self.completed: set[int] = set()
        self.successes = 0
        self.failures = 0

    def _threshold(self, value: int) -> int:
        return max(len(self.children) + value + 1, 0) if value < 0 else value

    def on_halt(self) -> None:
        self.completed.clear()
        self.successes = self.failures = 0

    def step(self) -> Iterator[Behaviour]:
        count = len(self.children)
        need_success, need_failure = self._threshold(self.success_count), self._threshold(self.failure_count)
        for index, child in enumerate(self.children):
            if index not in self.completed:
                yield from tick_child(child)
                if child.status == Status.SUCCESS:
                    self.completed.add(index)
                    self.successes += 1
                elif child.status == Status.FAILURE:
                    self.completed.add(index)
                    self.failures += 1
            if self.successes >= need_success:
                self.on_halt()
                self.reset_children()
                return Status.SUCCESS
            if count - self.failures < need_success or self.failures == need_failure:
                self.on_halt()
                self.reset_children()
                return Status.FAILURE
        self.current_child = next((c for c in self.children if c.status == Status.RUNNING), None)
        return Status.RUNNING


# --- decorators ----------------------------------------------------------------------------


class BtDecorator(py_trees.decorators.Decorator):
    """Base of the BT.CPP decorators: ``step()`` is the node's tick, returning its new status."""

    def tick(self) -> Iterator[Behaviour]:
        status = yield from self.step()
        self.status = status
        yield self

    def step(self) -> Iterator[Behaviour]:  # pragma: no cover - abstract
        raise NotImplementedError
        yield self

    def update(self) -> Status:  # unused: step() decides (py_trees requires the method)
        return self.status

    def reset_child(self) -> None:
        halt(self.decorated)

    def stop(self, new_status: Status = Status.INVALID) -> None:
        """BT.CPP's ``DecoratorNode::halt()``: reset the child (halting it if it runs), then
        forget what the node was doing."""
        if new_status == Status.INVALID:
            self.reset_child()
        self.terminate(new_status)
        self.status = new_status

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID:
            self.on_halt()

    def on_halt(self) -> None:
        """BT.CPP's halt(): forget what the node was doing."""


class Inverter(BtDecorator):
    """BT.CPP ``Inverter``: SUCCESS <-> FAILURE; RUNNING stays RUNNING."""

    def step(self) -> Iterator[Behaviour]:
        yield from tick_child(self.decorated)
        status = self.decorated.status
        if status == Status.RUNNING:
            return Status.RUNNING
        self.reset_child()
        return Status.FAILURE if status == Status.SUCCESS else Status.SUCCESS


class _Force(BtDecorator):
    result = Status.SUCCESS

    def step(self) -> Iterator[Behaviour]:
        yield from tick_child(self.decorated)
        if self.decorated.status == Status.RUNNING:
            return Status.RUNNING
        self.reset_child()
        return self.result


class ForceSuccess(_Force):
    """BT.CPP ``ForceSuccess``: SUCCESS whenever the child completes; RUNNING while it runs."""

    result = Status.SUCCESS


class ForceFailure(_Force):
    """BT.CPP ``ForceFailure``: FAILURE whenever the child completes; RUNNING while it runs."""

    result = Status.FAILURE


class KeepRunningUntilFailure(BtDecorator):
    """BT.CPP ``KeepRunningUntilFailure``: a child's SUCCESS becomes RUNNING (it is restarted next
    tick); its FAILURE is FAILURE."""

    def step(self) -> Iterator[Behaviour]:
        yield from tick_child(self.decorated)
        status = self.decorated.status
        if status == Status.RUNNING:
            return Status.RUNNING
        self.reset_child()
        return Status.FAILURE if status == Status.FAILURE else Status.RUNNING


class _Loop(BtDecorator):
    """Shared body of RetryUntilSuccessful and Repeat (``src/decorators/retry_node.cpp``,
    ``repeat_node.cpp``): count completions of one kind, stop at the other."""

    again = Status.FAILURE  # the child status that makes the loop run the child again

    def __init__(self, name: str, child: Behaviour, limit: int) -> None:
        super().__init__(name, child)
        self.limit = limit
        self.count = 0

    def on_halt(self) -> None:
        self.count = 0

    def step(self) -> Iterator[Behaviour]:
        looping = self.count < self.limit or self.limit == -1
        while looping:
            before = self.decorated.status
            yield from tick_child(self.decorated)
            status = self.decorated.status
            if status == Status.RUNNING:
                return Status.RUNNING
            if status != self.again:
                self.count = 0
                self.reset_child()
                return status
            self.count += 1
            looping = self.count < self.limit or self.limit == -1
            self.reset_child()
            if before == Status.INVALID and looping:
                return Status.RUNNING  # the wake-up yield: one instant completion per tick
        self.count = 0
        return Status.FAILURE if self.again == Status.FAILURE else Status.SUCCESS


class RetryUntilSuccessful(_Loop):
    """BT.CPP ``RetryUntilSuccessful``: run the child up to num_attempts times (-1: forever) until
    it succeeds; FAILURE after the last failed attempt."""

    again = Status.FAILURE


class Repeat(_Loop):
    """BT.CPP ``Repeat``: run the child num_cycles times (-1: forever) while it succeeds; a failure
    fails at once."""

    again = Status.SUCCESS


class Timeout(BtDecorator):
    """BT.CPP ``Timeout``: halt the child and fail when it is still running msec milliseconds
    after the decorator started it."""

    def __init__(self, name: str, child: Behaviour, msec: int, clock: Callable[[], float]) -> None:
        super().__init__(name, child)
        self.msec = msec
        self.clock = clock
        self.deadline: float | None = None

    def on_halt(self) -> None:
        self.deadline = None

    def step(self) -> Iterator[Behaviour]:
        now = self.clock()
        if self.deadline is None:
            self.deadline = now + self.msec / 1000.0
        elif self.msec > 0 and now >= self.deadline - EPSILON_S and self.decorated.status == Status.RUNNING:
            self.reset_child()
            self.deadline = None
            return Status.FAILURE
        yield from tick_child(self.decorated)
        status = self.decorated.status
        if status != Status.RUNNING:
            self.deadline = None
            self.reset_child()
        return status


class Delay(BtDecorator):
    """BT.CPP ``Delay``: RUNNING for delay_msec milliseconds, then tick the child (and pass its
    status through). The tick that starts the delay is always RUNNING, even for delay_msec=0:
    BT.CPP's timer completes in its own thread, after that tick has returned."""

    def __init__(self, name: str, child: Behaviour, delay_msec: int, clock: Callable[[], float]) -> None:
        super().__init__(name, child)
        self.delay_msec = delay_msec
        self.clock = clock
        self.due: float | None = None

    def on_halt(self) -> None:
        self.due = None

    def step(self) -> Iterator[Behaviour]:
        now = self.clock()
        if self.due is None:
            self.due = now + self.delay_msec / 1000.0
            return Status.RUNNING
        if now < self.due - EPSILON_S:
            return Status.RUNNING
        yield from tick_child(self.decorated)
        status = self.decorated.status
        if status != Status.RUNNING:
            self.due = None
            self.reset_child()
        return status


# --- the table ------------------------------------------------------------------------------

#: Operator -> how BT.CPP v4 ticks it (what the class above does), for docs and tests.
SEMANTICS: dict[str, str] = {
    "Sequence": "Ticks children in order within one tick. RUNNING child: return RUNNING and resume at it next tick. "
                "FAILURE: halt all, restart from the first child next time. All SUCCESS: reset, SUCCESS.",
    "SequenceWithMemory": "As Sequence, but after a FAILURE (or a halt) it resumes at the child that failed; "
                          "succeeded children are not re-ticked until the whole sequence succeeds. A child that "
                          "succeeds in the tick it started ends the tick (RUNNING); the next child starts next tick.",
    "ReactiveSequence": "Every tick restarts from the first child. A RUNNING child halts all other children "
                        "(earlier ones restart next tick). A FAILURE halts the running child and fails.",
    "Fallback": "Ticks children in order within one tick. RUNNING: resume at it next tick. SUCCESS: reset, SUCCESS. "
                "All FAILURE: reset, FAILURE.",
    "ReactiveFallback": "Every tick restarts from the first child. A RUNNING child halts all other children. "
                        "A SUCCESS (of an earlier child) halts the running child and succeeds.",
    "Parallel": "Ticks every not-yet-completed child each tick. SUCCESS once success_count children succeeded, "
                "FAILURE once failure_count failed or success is impossible; then halts the rest. "
                "Negative counts: children + count + 1 (-1 = all). Defaults success_count=-1, failure_count=1.",
    "Inverter": "Child SUCCESS -> FAILURE, FAILURE -> SUCCESS, RUNNING -> RUNNING.",
    "ForceSuccess": "Child SUCCESS or FAILURE -> SUCCESS, RUNNING -> RUNNING.",
    "ForceFailure": "Child SUCCESS or FAILURE -> FAILURE, RUNNING -> RUNNING.",
    "KeepRunningUntilFailure": "Child SUCCESS -> RUNNING (child restarted next tick), FAILURE -> FAILURE.",
    "RetryUntilSuccessful": "Child FAILURE: count an attempt and re-tick it (in the same tick if it had been running, "
                            "next tick if it failed at once); FAILURE after num_attempts failures (-1: never). "
                            "Child SUCCESS: SUCCESS, count reset.",
    "Repeat": "Child SUCCESS: count a cycle and re-tick it (same tick if it had been running, next tick if it "
              "succeeded at once); SUCCESS after num_cycles (-1: never). Child FAILURE: FAILURE, count reset.",
    "Timeout": "Starts a deadline of msec milliseconds (robot clock) at its first tick; a child still RUNNING at "
               "the deadline is halted and the Timeout returns FAILURE. Otherwise passes the child's status.",
    "Delay": "RUNNING for delay_msec milliseconds (robot clock) without ticking the child, then ticks the child "
             "and passes its status through. The tick that starts the delay is RUNNING even for delay_msec=0.",
}


def _label(node: Node) -> str:
    return node.name or node.operator


def _control(cls: type[BtControl]) -> Callable[[Node, list[Behaviour], Any], Behaviour]:
    return lambda node, children, ctx: cls(_label(node), children)


def _decorator(cls: type[BtDecorator]) -> Callable[[Node, list[Behaviour], Any], Behaviour]:
    return lambda node, children, ctx: cls(_label(node), children[0])


#: Operator -> builder(node, children, ctx): the runtime's rows for BT.CPP trees. ``ctx.clock``
#: is the robot's clock in seconds.
BUILDERS: dict[str, Callable[[Node, list[Behaviour], Any], Behaviour]] = {
    "Sequence": _control(Sequence),
    "SequenceWithMemory": _control(SequenceWithMemory),
    "ReactiveSequence": _control(ReactiveSequence),
    "Fallback": _control(Fallback),
    "ReactiveFallback": _control(ReactiveFallback),
    "Parallel": lambda n, c, ctx: Parallel(_label(n), c, success_count=int(n.fields.get("success_count", -1)),
                                           failure_count=int(n.fields.get("failure_count", 1))),
    "Inverter": _decorator(Inverter),
    "ForceSuccess": _decorator(ForceSuccess),
    "ForceFailure": _decorator(ForceFailure),
    "KeepRunningUntilFailure": _decorator(KeepRunningUntilFailure),
    "RetryUntilSuccessful": lambda n, c, ctx: RetryUntilSuccessful(_label(n), c[0], int(n.fields["num_attempts"])),
    "Repeat": lambda n, c, ctx: Repeat(_label(n), c[0], int(n.fields["num_cycles"])),
    "Timeout": lambda n, c, ctx: Timeout(_label(n), c[0], int(n.fields["msec"]), ctx.clock),
    "Delay": lambda n, c, ctx: Delay(_label(n), c[0], int(n.fields["delay_msec"]), ctx.clock),
}
assert set(BUILDERS) == set(SEMANTICS)
