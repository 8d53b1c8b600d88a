"""BT.CPP v4 semantics on py_trees (robot/btcpp.py): one test per row of the mapping table.

Each expected sequence is what BehaviorTree.CPP v4 does (its docs' control-node tables, and the
tick()/halt() of src/controls and src/decorators), written tick by tick with scripted leaves: a
leaf plays one script per run ("RRS": RUNNING, RUNNING, SUCCESS), starting the next script each
time it is started again. The log records every start, tick and halt. docs/btcpp_semantics.md has
the same table in words.
"""

from __future__ import annotations

import py_trees
import pytest
from py_trees.common import Status

from robot import btcpp
from robot.contract import load_contract
from robot.runtime import BUILDERS

LETTER = {"R": Status.RUNNING, "S": Status.SUCCESS, "F": Status.FAILURE}
SHOWN = {Status.RUNNING: "R", Status.SUCCESS: "S", Status.FAILURE: "F", Status.INVALID: "I"}


class Leaf(py_trees.behaviour.Behaviour):
    """A scripted leaf: run k plays scripts[k] (the last script repeats), one letter per tick."""

    def __init__(self, name: str, *scripts: str, log: list[str]) -> None:
        super().__init__(name)
        self.scripts = list(scripts)
        self.log = log
        self.runs = 0
        self.position = 0
        self.script = ""

    def initialise(self) -> None:
        self.script = self.scripts[min(self.runs, len(self.scripts) - 1)]
        self.runs += 1
        self.position = 0
        self.log.append(f"{self.name}:start")

    def update(self) -> Status:
        letter = self.script[min(self.position, len(self.script) - 1)]
        self.position += 1
        self.log.append(f"{self.name}:{letter}")
        return LETTER[letter]

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID and self.status == Status.RUNNING:
            self.log.append(f"{self.name}:halt")


class Clock:
    """The robot clock Timeout and Delay read; advanced by the test."""

    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def ticks(root: py_trees.behaviour.Behaviour, count: int, clock: Clock | None = None, dt: float = 0.1) -> str:
    """Tick ``count`` times; the root's status after each tick as letters."""
    out = []
    for _ in range(count):
        if clock is not None:
            clock.now = round(clock.now + dt, 6)
        root.tick_once()
        out.append(SHOWN[root.status])
    return "".join(out)


def starts(log: list[str], name: str) -> int:
    return log.count(f"{name}:start")


@pytest.fixture
def log() -> list[str]:
    return []


# --- the table is complete -------------------------------------------------------------------


def test_every_permitted_control_of_the_panther_contract_has_a_row_and_a_builder() -> None:
    contract = load_contract("panther")
    controls = {name for name, spec in contract.operators.items()
                if spec.permitted and spec.kind in ("composite", "decorator")}
    assert controls == set(btcpp.SEMANTICS) == set(btcpp.BUILDERS)
    assert set(btcpp.BUILDERS) <= set(BUILDERS)  # rows of the runtime's one table


# --- Sequence --------------------------------------------------------------------------------


def test_sequence_keeps_its_place_while_a_child_runs(log) -> None:
    a, b, c = Leaf("A", "S", log=log), Leaf("B", "RRS", log=log), Leaf("C", "S", log=log)
    root = btcpp.Sequence("seq", [a, b, c])
    assert ticks(root, 3) == "RRS"
    assert starts(log, "A") == 1 and starts(log, "B") == 1  # A is not re-ticked while B runs
    assert [a.status, b.status, c.status] == [Status.INVALID] * 3  # reset when the sequence completes


def test_sequence_restarts_from_the_first_child_after_a_failure(log) -> None:
    a, b, c = Leaf("A", "S", log=log), Leaf("B", "F", "S", log=log), Leaf("C", "S", log=log)
    root = btcpp.Sequence("seq", [a, b, c])
    assert ticks(root, 2) == "FS"
    assert starts(log, "A") == 2  # "Restart": A runs again on the tick after the failure


def test_sequence_halt_forgets_its_place(log) -> None:
    a, b = Leaf("A", "S", log=log), Leaf("B", "R", log=log)
    root = btcpp.Sequence("seq", [a, b])
    assert ticks(root, 1) == "R"
    root.stop(Status.INVALID)
    assert log[-1] == "B:halt"
    ticks(root, 1)
    assert starts(log, "A") == 2


# --- SequenceWithMemory ----------------------------------------------------------------------


def test_sequence_with_memory_resumes_at_the_failed_child(log) -> None:
    a, b, c = Leaf("A", "S", log=log), Leaf("B", "F", "S", log=log), Leaf("C", "S", log=log)
    root = btcpp.SequenceWithMemory("seqm", [a, b, c])
    # A succeeds in the tick it started: the sequence yields (R) and B starts next tick; B fails
    # (F); B is ticked again, not A, succeeds at once: yield (R); C succeeds: S.
    assert ticks(root, 4) == "RFRS"
    assert starts(log, "A") == 1 and starts(log, "B") == 2  # "Tick again": B, not A


def test_sequence_with_memory_yields_after_each_instant_success_but_sequence_does_not(log) -> None:
    memory = btcpp.SequenceWithMemory("seqm", [Leaf("A", "S", log=log), Leaf("B", "S", log=log)])
    assert ticks(memory, 2) == "RS"
    plain = btcpp.Sequence("seq", [Leaf("C", "S", log=log), Leaf("D", "S", log=log)])
    assert ticks(plain, 1) == "S"


def test_a_reset_does_not_reach_below_a_completed_child(log) -> None:
    """BT.CPP's resetStatus() only resets the child itself: after a SequenceWithMemory failed and
    its parent reset it, the child it remembers as succeeded still reads SUCCESS."""
    a, b = Leaf("A", "S", log=log), Leaf("B", "F", log=log)
    memory = btcpp.SequenceWithMemory("seqm", [a, b])
    root = btcpp.Fallback("fb", [memory, Leaf("C", "S", log=log)])
    assert ticks(root, 2) == "RS"
    assert memory.status == Status.INVALID and a.status == Status.SUCCESS


def test_sequence_with_memory_keeps_its_place_across_a_halt(log) -> None:
    a, b = Leaf("A", "S", log=log), Leaf("B", "R", "S", log=log)
    root = btcpp.SequenceWithMemory("seqm", [a, b])
    assert ticks(root, 2) == "RR"  # A succeeds at once (yield), then B runs
    root.stop(Status.INVALID)
    assert log[-1] == "B:halt"
    assert ticks(root, 1) == "S"
    assert starts(log, "A") == 1 and starts(log, "B") == 2


# --- ReactiveSequence ------------------------------------------------------------------------


def test_reactive_sequence_rechecks_its_condition_and_halts_the_running_child(log) -> None:
    cond, act = Leaf("C", "S", "S", "F", log=log), Leaf("A", "RRRR", log=log)
    root = btcpp.ReactiveSequence("rseq", [cond, act])
    assert ticks(root, 3) == "RRF"
    assert starts(log, "C") == 3  # re-ticked from the first child every tick
    assert log[-2:] == ["C:F", "A:halt"]


def test_reactive_sequence_restarts_an_earlier_async_child(log) -> None:
    # BT.CPP's documented caveat: only the last child of a ReactiveSequence should be async.
    a, b = Leaf("A", "RS", log=log), Leaf("B", "RRS", log=log)
    root = btcpp.ReactiveSequence("rseq", [a, b])
    assert ticks(root, 3) == "RRR"
    assert log == ["A:start", "A:R", "A:S", "B:start", "B:R", "A:start", "A:R", "B:halt"]


# --- Fallback --------------------------------------------------------------------------------


def test_fallback_keeps_its_place_while_a_child_runs(log) -> None:
    a, b = Leaf("A", "F", log=log), Leaf("B", "RRS", log=log)
    root = btcpp.Fallback("fb", [a, b])
    assert ticks(root, 3) == "RRS"
    assert starts(log, "A") == 1


def test_fallback_fails_when_all_fail_and_restarts_next_time(log) -> None:
    a, b = Leaf("A", "F", log=log), Leaf("B", "F", "S", log=log)
    root = btcpp.Fallback("fb", [a, b])
    assert ticks(root, 2) == "FS"
    assert starts(log, "A") == 2


# --- ReactiveFallback ------------------------------------------------------------------------


def test_reactive_fallback_halts_the_running_child_when_an_earlier_one_succeeds(log) -> None:
    cond, act = Leaf("C", "F", "F", "S", log=log), Leaf("A", "RRRRR", log=log)
    root = btcpp.ReactiveFallback("rfb", [cond, act])
    assert ticks(root, 3) == "RRS"
    assert log[-2:] == ["C:S", "A:halt"]
    assert starts(log, "A") == 1  # kept running (not restarted) while the condition failed


# --- Parallel --------------------------------------------------------------------------------


def test_parallel_needs_every_child_by_default_and_does_not_retick_finished_ones(log) -> None:
    a, b = Leaf("A", "RS", log=log), Leaf("B", "RRS", log=log)
    root = btcpp.Parallel("par", [a, b])
    assert ticks(root, 3) == "RRS"
    assert log.count("A:R") + log.count("A:S") == 2  # A finished at tick 2 and was not ticked at 3


def test_parallel_success_count_halts_the_others(log) -> None:
    a, b = Leaf("A", "RRS", log=log), Leaf("B", "RS", log=log)
    root = btcpp.Parallel("par", [a, b], success_count=1)
    assert ticks(root, 2) == "RS"
    assert log[-1] == "A:halt"


def test_parallel_fails_at_failure_count(log) -> None:
    a, b = Leaf("A", "RRS", log=log), Leaf("B", "F", log=log)
    root = btcpp.Parallel("par", [a, b])
    assert ticks(root, 1) == "F"
    assert log[-1] == "A:halt"


def test_parallel_thresholds_in_between(log) -> None:
    a, b, c = Leaf("A", "S", log=log), Leaf("B", "F", log=log), Leaf("C", "RS", log=log)
    root = btcpp.Parallel("par", [a, b, c], success_count=2, failure_count=2)
    assert ticks(root, 2) == "RS"


def test_parallel_fails_as_soon_as_success_is_impossible(log) -> None:
    a, b = Leaf("A", "F", log=log), Leaf("B", "RRR", log=log)
    root = btcpp.Parallel("par", [a, b], success_count=-1, failure_count=2)
    assert ticks(root, 1) == "F"
    assert starts(log, "B") == 0  # checked after each child: B is never ticked


# --- simple decorators -----------------------------------------------------------------------


@pytest.mark.parametrize(("cls", "script", "expected"), [
    (btcpp.Inverter, "S", "F"), (btcpp.Inverter, "F", "S"), (btcpp.Inverter, "RS", "RF"),
    (btcpp.ForceSuccess, "F", "S"), (btcpp.ForceSuccess, "RF", "RS"),
    (btcpp.ForceFailure, "S", "F"), (btcpp.ForceFailure, "RS", "RF"),
])
def test_inverter_and_force_decorators(log, cls, script, expected) -> None:
    child = Leaf("A", script, log=log)
    root = cls("deco", child)
    assert ticks(root, len(expected)) == expected
    assert child.status == Status.INVALID  # reset once it completed


def test_keep_running_until_failure(log) -> None:
    child = Leaf("A", "S", "S", "F", log=log)
    root = btcpp.KeepRunningUntilFailure("keep", child)
    assert ticks(root, 3) == "RRF"
    assert starts(log, "A") == 3


# --- RetryUntilSuccessful ----------------------------------------------------------------------


def test_retry_counts_attempts_and_yields_after_an_instant_failure(log) -> None:
    child = Leaf("A", "F", log=log)
    root = btcpp.RetryUntilSuccessful("retry", child, 3)
    assert ticks(root, 3) == "RRF"
    assert starts(log, "A") == 3
    assert ticks(root, 1) == "R"  # a fresh round of attempts after the FAILURE


def test_retry_restarts_a_running_child_in_the_same_tick(log) -> None:
    child = Leaf("A", "RF", "RF", "RS", log=log)
    root = btcpp.RetryUntilSuccessful("retry", child, 3)
    assert ticks(root, 4) == "RRRS"
    # attempt 2 starts in the tick attempt 1 failed (the child had been running)
    assert log[:6] == ["A:start", "A:R", "A:F", "A:start", "A:R", "A:F"]


def test_retry_succeeds_at_once_and_minus_one_is_forever(log) -> None:
    assert ticks(btcpp.RetryUntilSuccessful("retry", Leaf("A", "S", log=log), 3), 1) == "S"
    forever = btcpp.RetryUntilSuccessful("forever", Leaf("B", "F", "F", "F", "F", "F", "S", log=log), -1)
    assert ticks(forever, 6) == "RRRRRS"


# --- Repeat ----------------------------------------------------------------------------------


def test_repeat_counts_cycles_one_instant_success_per_tick(log) -> None:
    child = Leaf("A", "S", log=log)
    root = btcpp.Repeat("repeat", child, 3)
    assert ticks(root, 3) == "RRS"
    assert starts(log, "A") == 3


def test_repeat_fails_at_the_first_failure(log) -> None:
    root = btcpp.Repeat("repeat", Leaf("A", "S", "F", log=log), 5)
    assert ticks(root, 2) == "RF"


def test_repeat_restarts_a_running_child_in_the_same_tick(log) -> None:
    root = btcpp.Repeat("repeat", Leaf("A", "RS", log=log), 3)
    assert ticks(root, 4) == "RRRS"


def test_repeat_minus_one_never_ends(log) -> None:
    root = btcpp.Repeat("repeat", Leaf("A", "S", log=log), -1)
    assert ticks(root, 50) == "R" * 50


# --- Timeout and Delay (robot clock, milliseconds) ---------------------------------------------------


def test_timeout_halts_the_child_at_the_deadline(log) -> None:
    clock = Clock()
    child = Leaf("A", "RRRRRRRR", log=log)
    root = btcpp.Timeout("timeout", child, 250, clock)
    assert ticks(root, 4, clock) == "RRRF"  # started at 0.1 s; at 0.4 s the 250 ms are over
    assert log[-1] == "A:halt"


def test_timeout_passes_a_child_that_finishes_in_time(log) -> None:
    clock = Clock()
    root = btcpp.Timeout("timeout", Leaf("A", "RS", log=log), 250, clock)
    assert ticks(root, 2, clock) == "RS"
    assert ticks(root, 2, clock) == "RS"  # the deadline starts over with each run


def test_delay_waits_before_ticking_the_child(log) -> None:
    clock = Clock()
    child = Leaf("A", "S", log=log)
    root = btcpp.Delay("delay", child, 200, clock)
    assert ticks(root, 3, clock) == "RRS"  # due at 0.1 + 0.2 s
    assert log == ["A:start", "A:S"]  # the child is ticked only once the delay passed


def test_delay_halt_starts_the_delay_over(log) -> None:
    clock = Clock()
    root = btcpp.Delay("delay", Leaf("A", "S", log=log), 200, clock)
    ticks(root, 2, clock)
    root.stop(Status.INVALID)
    assert ticks(root, 2, clock) == "RR"


def test_delay_zero_still_returns_running_once(log) -> None:
    """BT.CPP's Delay completes in its timer thread, after the tick that started it returned:
    even delay_msec=0 is RUNNING for that tick."""
    clock = Clock()
    root = btcpp.Delay("delay", Leaf("A", "S", log=log), 0, clock)
    assert ticks(root, 2, clock) == "RS"
    assert log == ["A:start", "A:S"]
