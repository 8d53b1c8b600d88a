"""Console latency: start-up to ready, and tick-to-screen.

Targets (issue "Operator console"): from launching the app to "contract fetched and the command
input focused" under 3 s; from an MCP progress notification (one tick snapshot) arriving to the
tree widget updated under 100 ms. Both run the real console headless against the real embedded
robot (PyRoboSim over stdio), the second with the simulator in real time so there are many ticks.

    .venv/bin/python bench/bench_console.py [--runs 3]
"""

from __future__ import annotations

import argparse
import asyncio
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from console.app import make_app  # noqa: E402
from console.screens.confirm import ConfirmScreen  # noqa: E402
from console.settings import RobotSettings, Settings  # noqa: E402

PROMPT = "Go to pantry, detect bread, and pick it up"


async def wait_for(pilot, predicate, timeout: float = 60.0) -> None:  # noqa: ANN001
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise TimeoutError(str(predicate))
        await pilot.pause(0.005)


async def startup_once() -> float:
    """Seconds from App.run (headless) to contract fetched + input focused."""
    started = time.perf_counter()
    app = make_app(settings=Settings(robot=RobotSettings(realtime=False)), remember=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await wait_for(pilot, lambda: app.ready.is_set() and app.main is not None and app.main.command.has_focus)
        return time.perf_counter() - started


async def ticks_once() -> list[float]:
    """Per-notification latency (ms): progress callback entered -> tree labels updated."""
    app = make_app(settings=Settings(robot=RobotSettings(realtime=True)), remember=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await wait_for(pilot, lambda: app.ready.is_set())
        app.main.command.focus()
        await pilot.press(*PROMPT, "enter")
        await wait_for(pilot, lambda: isinstance(app.screen, ConfirmScreen))
        await pilot.press("x")
        await wait_for(pilot, lambda: bool(app.main.attempts.result), timeout=120)
        return list(app.tick_latencies_ms)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["GRAFT_CONFIG_DIR"] = os.environ["GRAFT_DATA_DIR"] = tmp
        startups = [asyncio.run(startup_once()) for _ in range(args.runs)]
        latencies = asyncio.run(ticks_once())
    median = statistics.median(startups)
    print(f"start-up to ready (contract fetched, input focused): median {median:.2f} s, "
          f"max {max(startups):.2f} s over {len(startups)} runs  (target < 3 s)  {'OK' if median < 3 else 'SLOW'}")
    if latencies:
        ordered = sorted(latencies)
        p99 = ordered[min(len(ordered) - 1, int(len(ordered) * 0.99))]
        print(f"tick-to-screen (progress notification -> tree widget updated): median {statistics.median(ordered):.2f} ms, "
              f"p99 {p99:.2f} ms, max {ordered[-1]:.2f} ms over {len(ordered)} ticks  (target < 100 ms)  "
              f"{'OK' if p99 < 100 else 'SLOW'}")
    else:
        print("tick-to-screen: no ticks were streamed")
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
