"""The adapter interface between Graft and a robot: the plug-in point for a real robot.

The runtime ticks behaviour trees; a tick must never block, so a skill is *started* and then
polled through a :class:`SkillHandle`. A backend for PyRoboSim, a ROS 2 / Nav2 robot or anything
else implements :class:`RobotBackend` and returns handles; :class:`ThreadSkillHandle` covers the
common case of wrapping a blocking robot call in a worker thread.
"""

from __future__ import annotations

import logging
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Callable
from types import TracebackType
from typing import Any

from robot.world import (
    ScenarioInfo,
    SkillOutcome,
    WorldGeometry,
    WorldState,
    WorldVariant,
    WorldVocabulary,
)

log = logging.getLogger("graft.robot")


class SkillHandle(ABC):
    """A running (or finished) skill invocation."""

    @abstractmethod
    def done(self) -> bool:
        """True once the skill has ended (in any way); never blocks."""

    @abstractmethod
    def result(self) -> SkillOutcome | None:
        """The outcome once done, else None; never blocks."""

    @abstractmethod
    def cancel(self) -> None:
        """Stop the robot action. When this returns, nothing of it is still running, and an
        invocation that had not ended reports status CANCELED. A no-op once done.

        The one exception is a wedged robot (a driver call that never returns and ignores the
        cancel): a handle may then give up after a bounded wait, stay not ``done()``, and log it,
        so that whoever cancelled is not blocked forever; the backend must keep refusing new
        skills as busy while that action lives."""

    @abstractmethod
    def wait(self, timeout: float | None = None) -> SkillOutcome | None:
        """Block up to ``timeout`` seconds (forever if None) for the outcome; None on timeout."""


class CompletedSkillHandle(SkillHandle):
    """A handle whose outcome was known at start (unknown skill, bad parameters, busy robot)."""

    def __init__(self, outcome: SkillOutcome) -> None:
        self._outcome = outcome

    def done(self) -> bool:
        return True

    def result(self) -> SkillOutcome | None:
        return self._outcome

    def cancel(self) -> None:
        return None

    def wait(self, timeout: float | None = None) -> SkillOutcome | None:
        return self._outcome


SkillTarget = Callable[[threading.Event], SkillOutcome]
"""A blocking skill body; it receives the cancel event and should return soon after it is set."""


class ThreadSkillHandle(SkillHandle):
    """Runs a blocking skill body in a daemon worker thread.

    Daemon, because a stuck simulator call must never keep the server process alive. ``interrupt``
    is the backend's hook to stop the robot (e.g. flag its path executor); cancel calls it
    repeatedly until the worker exits, because a robot may only notice the flag at certain points
    (a flag raised while it is still planning can be cleared when following starts).
    """

    poll_s = 0.005
    """How often cancel re-raises the interrupt while waiting for the worker to exit."""
    cancel_timeout_s = 5.0
    """How long cancel waits for a worker that ignores the cancel (a wedged driver) before it
    gives up; the handle then stays not done, so a backend keeps reporting the robot busy."""

    def __init__(
        self,
        skill: str,
        target: SkillTarget,
        interrupt: Callable[[], None] | None = None,
        on_done: Callable[[], None] | None = None,
    ) -> None:
        self.skill = skill
        self._target = target
        self._interrupt = interrupt
        self._on_done = on_done
        self._cancel_event = threading.Event()
        self._done_event = threading.Event()
        self._outcome: SkillOutcome | None = None
        self._thread = threading.Thread(
            target=self._run, name=f"graft-skill-{skill}", daemon=True
        )
        self._thread.start()

    def _run(self) -> None:
        try:
            outcome = self._target(self._cancel_event)
        except Exception as exc:  # the target should catch; this is the last line of defence
            outcome = SkillOutcome(success=False, status="ERROR", message=str(exc))
        if self._cancel_event.is_set() and outcome.status != "CANCELED":
            outcome = _as_canceled(outcome)
        self._outcome = outcome
        if self._on_done is not None:
            self._on_done()
        self._done_event.set()

    def done(self) -> bool:
        return self._done_event.is_set()

    def result(self) -> SkillOutcome | None:
        return self._outcome if self._done_event.is_set() else None

    def cancel(self) -> None:
        if self._done_event.is_set():
            return
        self._cancel_event.set()
        deadline = time.monotonic() + self.cancel_timeout_s
        while self._thread.is_alive():
            if time.monotonic() > deadline:
                log.error("skill %s did not stop within %g s of its cancel: the robot driver is not responding; "
                          "the robot stays busy until it returns", self.skill, self.cancel_timeout_s)
                return
            if self._interrupt is not None:
                self._interrupt()
            self._thread.join(self.poll_s)
        self._done_event.wait()

    def wait(self, timeout: float | None = None) -> SkillOutcome | None:
        if not self._done_event.wait(timeout):
            return None
        return self._outcome


def _as_canceled(outcome: SkillOutcome) -> SkillOutcome:
    """Report CANCELED for an invocation canceled before it ended, keeping its outputs, because
    the caller asked it to stop and must not mistake a late natural ending for a normal result."""
    message = f"Canceled by caller (the action had ended with {outcome.status})."
    return SkillOutcome(
        success=False, status="CANCELED", message=message, outputs=outcome.outputs
    )


class RobotBackend(ABC):
    """A robot (simulated or real) that Graft can inspect, reset and drive skill by skill."""

    name: str = "robot"
    """Short backend name, e.g. ``pyrobosim``."""
    skills: tuple[str, ...] = ()
    """Skill names this backend executes; anything else ends with INVALID_ACTION."""
    lockstep: bool = False
    """True for a simulator whose world moves only in :meth:`before_tick`: the runtime then ticks
    as fast as it can instead of sleeping between ticks (nothing would happen while it slept)."""

    def before_tick(self) -> None:
        """Called by the runtime once before every tree tick. A lockstep simulator advances its
        clock by one step here; a real robot or a free-running simulator does nothing."""

    def clock(self) -> float:
        """The robot's time in seconds (monotonic): what Timeout and Delay nodes measure.
        A simulator returns its simulated time."""
        return time.monotonic()

    def episode_over(self) -> str | None:
        """Why the current episode has ended (e.g. a simulator's time horizon), or None. The
        runtime then halts the tree and reports TIMEOUT with this reason."""
        return None

    def scenarios(self) -> list[ScenarioInfo]:
        """The scripted episodes this backend offers (``reset_world`` variant ``scenario``);
        none by default."""
        return []

    @abstractmethod
    def vocabulary(self) -> WorldVocabulary:
        """The world's names (rooms, locations, spawns, objects, categories, hallways)."""

    @abstractmethod
    def world_state(self) -> WorldState:
        """An exact snapshot of the current world, for scoring and display."""

    @abstractmethod
    def geometry(self) -> WorldGeometry:
        """Outlines of rooms, hallways and locations, for a map."""

    @abstractmethod
    def start_skill(self, skill: str, params: dict[str, Any]) -> SkillHandle:
        """Start a skill and return at once; the action runs in the background."""

    @abstractmethod
    def reset(self, variant: WorldVariant | None = None) -> None:
        """Restore the world to its initial state, then apply ``variant``. Cancels a running
        skill first."""

    @abstractmethod
    def shutdown(self) -> None:
        """Stop everything the backend started; afterwards no thread of it remains."""

    def run_skill(
        self, skill: str, params: dict[str, Any] | None = None, timeout: float | None = None
    ) -> SkillOutcome:
        """Start a skill and wait for it: a convenience for scripts, tests and benchmarks.
        On timeout the skill is canceled, so it never outlives the call."""
        handle = self.start_skill(skill, dict(params or {}))
        outcome = handle.wait(timeout)
        if outcome is None:
            handle.cancel()
            outcome = handle.wait()
        assert outcome is not None
        return outcome

    def __enter__(self) -> RobotBackend:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.shutdown()
