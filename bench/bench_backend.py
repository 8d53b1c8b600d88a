"""Benchmark of the PyRoboSim backend: load, reset, per-skill times, stock vs fast executor.

Run: ``.venv/bin/python bench/bench_backend.py [--rounds N]``. Prints one table; times are
medians in milliseconds unless noted. Not a test: numbers depend on the machine.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

NAV_TOUR = ["pantry", "table", "desk", "fridge", "dumpster", "charger", "kitchen", "bin"]


def _ms(seconds: list[float]) -> str:
    return f"{statistics.median(seconds) * 1000:8.1f}"


def _timed(fn: Callable[[], object]) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def bench_skills(backend: object, rounds: int) -> dict[str, list[float]]:
    """Fetch-and-place cycles: navigate, detect, pick, navigate, place."""
    from robot.backends.pyrobosim import PyRoboSimBackend

    assert isinstance(backend, PyRoboSimBackend)
    times: dict[str, list[float]] = {s: [] for s in ("navigate", "detect", "pick", "place")}
    plan = [
        ("navigate", {"target_location": "pantry"}),
        ("detect", {"object": "bread"}),
        ("pick", {"object": "bread"}),
        ("navigate", {"target_location": "table"}),
        ("place", {"target_location": "table"}),
    ]
    for _ in range(rounds):
        backend.reset()
        for skill, params in plan:
            start = time.perf_counter()
            outcome = backend.run_skill(skill, params)
            times[skill].append(time.perf_counter() - start)
            assert outcome.success, (skill, outcome)
    return times


def bench_navigation(backend: object, executor_factory: Callable[[], object], rounds: int) -> list[float]:
    """Navigate a tour of places with the given path executor installed (no real time)."""
    from robot.backends.pyrobosim import PyRoboSimBackend

    assert isinstance(backend, PyRoboSimBackend)
    times = []
    for _ in range(rounds):
        backend.reset()
        backend.sim_robot.set_path_executor(executor_factory())
        for target in NAV_TOUR:
            start = time.perf_counter()
            outcome = backend.run_skill("navigate", {"target_location": target})
            times.append(time.perf_counter() - start)
            assert outcome.success, (target, outcome)
    return times


def bench_cancel(rounds: int) -> list[float]:
    """Real-time navigate to the pantry, canceled 0.3 s in: time from cancel() to return."""
    from robot.backends.pyrobosim import PyRoboSimBackend

    backend = PyRoboSimBackend(realtime=True)
    times = []
    for _ in range(rounds):
        backend.reset()
        handle = backend.start_skill("navigate", {"target_location": "pantry"})
        time.sleep(0.3)
        times.append(_timed(handle.cancel))
        outcome = handle.result()
        assert outcome is not None and outcome.status == "CANCELED", outcome
    backend.shutdown()
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rounds", type=int, default=10)
    args = parser.parse_args()

    t0 = time.perf_counter()
    from pyrobosim.navigation.execution import ConstantVelocityExecutor

    from robot.backends.pyrobosim import FastPathExecutor, PyRoboSimBackend

    import_s = time.perf_counter() - t0
    t1 = time.perf_counter()
    backend = PyRoboSimBackend()
    load_s = time.perf_counter() - t1
    resets = [_timed(backend.reset) for _ in range(20)]
    skills = bench_skills(backend, args.rounds)
    stock = bench_navigation(backend, lambda: ConstantVelocityExecutor(), args.rounds)
    fast = bench_navigation(backend, FastPathExecutor, args.rounds)
    backend.shutdown()
    cancel = bench_cancel(max(3, args.rounds // 2))

    rows = [
        ("import pyrobosim + backend", f"{import_s * 1000:8.1f}", "once"),
        ("world load (constructor)", f"{load_s * 1000:8.1f}", "once"),
        ("reset", _ms(resets), "median of 20"),
        *[(f"skill {s}", _ms(v), f"median of {len(v)}") for s, v in skills.items()],
        ("navigate, stock executor (rtf -1)", _ms(stock), f"median of {len(stock)}"),
        ("navigate, FastPathExecutor", _ms(fast), f"median of {len(fast)}"),
        ("  tour total, stock", f"{sum(stock) / args.rounds * 1000:8.1f}", f"{len(NAV_TOUR)} navigates"),
        ("  tour total, fast", f"{sum(fast) / args.rounds * 1000:8.1f}", f"{len(NAV_TOUR)} navigates"),
        ("cancel latency, realtime navigate", _ms(cancel), f"median of {len(cancel)}"),
    ]
    width = max(len(r[0]) for r in rows)
    print(f"{'measure':<{width}}  {'ms':>8}  note")
    print("-" * (width + 24))
    for name, value, note in rows:
        print(f"{name:<{width}}  {value}  {note}")


if __name__ == "__main__":
    main()
