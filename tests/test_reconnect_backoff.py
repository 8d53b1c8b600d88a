"""The console's reconnect to a robot server that went away: capped exponential waits with jitter,
started over once a connection holds again, and ended at once by close()."""

from __future__ import annotations

import asyncio
import random
import time
from types import SimpleNamespace
from typing import Any

import pytest

from console.backoff import Backoff, backoff_s
from console.session import RobotSession


def test_the_waits_double_up_to_the_cap_with_jitter_in_their_upper_half() -> None:
    backoff = Backoff(first_s=0.5, max_s=4.0, rng=random.Random(7))
    waits = [backoff.next_wait() for _ in range(7)]
    ceilings = [0.5, 1.0, 2.0, 4.0, 4.0, 4.0, 4.0]
    assert all(c / 2 <= w <= c for w, c in zip(waits, ceilings, strict=True)), waits
    assert len(set(waits)) == len(waits), "jittered, not a fixed schedule"
    backoff.reset()
    assert 0.25 <= backoff.next_wait() <= 0.5
    assert backoff_s(40, 0.5, 10.0) <= 10.0, "no overflow of the doubling"


class _Server:
    """Connections that succeed or fail in a scripted order (True: one that holds until dropped)."""

    def __init__(self, script: list[bool]) -> None:
        self.script = script
        self.tries = 0

    def client(self) -> Any:
        server = self

        class _Connection:
            async def __aenter__(self) -> Any:
                ok = server.script[server.tries] if server.tries < len(server.script) else False
                server.tries += 1
                if not ok:
                    raise ConnectionRefusedError("the robot server is down")
                return SimpleNamespace(instructions="", list_tools=_tools)

            async def __aexit__(self, *exc: object) -> None:
                return None

        return _Connection()


async def _tools() -> Any:
    return SimpleNamespace(tools=[])


async def test_reconnect_tries_are_spaced_by_the_backoff_and_it_restarts_after_a_connection_holds(
        monkeypatch: pytest.MonkeyPatch) -> None:
    server = _Server([True, False, False, False, True, False, False])
    session = RobotSession(reconnect_backoff=Backoff(first_s=0.5, max_s=1.5, rng=random.Random(3)))
    monkeypatch.setattr(session, "_make_client", server.client)
    waits: list[float] = []

    async def pause(seconds: float) -> None:  # record the wait instead of sleeping it
        waits.append(seconds)
        await asyncio.sleep(0)

    monkeypatch.setattr(session, "_pause", pause)
    owner = asyncio.create_task(session._own_connection())
    await asyncio.wait_for(session._ready.wait(), 5)
    session._mark_dropped()  # the first connection drops: tries 2, 3, 4 fail, try 5 holds
    for _ in range(200):
        await asyncio.sleep(0)
        if server.tries == 5 and session.connected:
            break
    assert session.connected and server.tries == 5
    session._mark_dropped()  # drops again: the waits start over from first_s
    for _ in range(200):
        await asyncio.sleep(0)
        if server.tries >= 8:
            break
    session._stop.set()
    await asyncio.wait_for(owner, 5)
    ceilings = [0.5, 1.0, 1.5, 1.5, 0.5, 1.0, 1.5]
    assert len(waits) >= len(ceilings)
    assert all(c / 2 <= w <= c for w, c in zip(waits, ceilings, strict=False)), waits


async def test_close_ends_a_long_wait_at_once() -> None:
    session = RobotSession()
    started = time.perf_counter()
    pause = asyncio.create_task(session._pause(30.0))
    await asyncio.sleep(0.05)
    session._stop.set()
    await asyncio.wait_for(pause, 2)
    assert time.perf_counter() - started < 2
