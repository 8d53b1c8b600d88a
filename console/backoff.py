"""Capped exponential backoff with jitter, for anything that tries again: a model call, a reconnect.

The n-th wait is drawn from the upper half of ``min(first_s * 2**(n-1), max_s)``: it doubles so
that a service that is down is not hammered, stops growing at the cap so that one that comes back is
found soon, and is random so that many clients that lost it together do not return together.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field


def backoff_s(retry: int, first_s: float, max_s: float, rng: random.Random | None = None) -> float:
    """The wait before try number ``retry`` + 1 (``retry`` = 1, 2, ...)."""
    ceiling = min(first_s * (2 ** (max(retry, 1) - 1)), max_s)
    return ceiling * (0.5 + 0.5 * (rng or random).random())


@dataclass
class Backoff:
    """The waits of one run of failures: :meth:`next_wait` grows them, :meth:`reset` (after a
    success) starts again from ``first_s``."""

    first_s: float = 0.5
    max_s: float = 10.0
    rng: random.Random = field(default_factory=random.Random, repr=False)
    failures: int = 0

    def next_wait(self) -> float:
        self.failures += 1
        return backoff_s(self.failures, self.first_s, self.max_s, self.rng)

    def reset(self) -> None:
        self.failures = 0
