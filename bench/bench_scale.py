"""Performance at scale, in process: world reset and the execution floor of the Core/Lang tasks.

* Reset: median of ``--resets`` calls of ``PyRoboSimBackend.reset`` with no variant and with each
  kind of variant the suites use (remove, move, close, fail). Target (issue 17): <= 3 ms.
* Execution: every core + lang prompt is synthesized once by the offline synthesizer (M-Core),
  validated by the gate, then run ``--rounds`` times: reset(variant) + the robot runtime, exactly
  what ``execute_bt`` does behind MCP. Reports the median runtime per task, where it goes (path
  planning, path following, the rest: ticks and the other skills) and the world states reached,
  so a faster build can be checked to end every task where the old one did. Target: median <= 15 ms.

Run it against another checkout to compare (the script only uses APIs both have), interleaving
the two so machine load hits both alike::

    PYTHONPATH=/work/main .venv/bin/python bench/bench_scale.py --json /tmp/before.json
    PYTHONPATH=.          .venv/bin/python bench/bench_scale.py --json /tmp/after.json

Not a test: the figures depend on the machine.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import statistics
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.append(str(ROOT))  # after PYTHONPATH, so another checkout can be measured

from console.agent.offline import OfflineSynthesizer  # noqa: E402
from console.contract_view import ContractView  # noqa: E402
from pyrobosim.core.robot import Robot  # noqa: E402
from robot.backends.pyrobosim import PyRoboSimBackend  # noqa: E402
from robot.contract import load_contract  # noqa: E402
from robot.gate import Gate  # noqa: E402
from robot.ir import Tree  # noqa: E402
from robot.runtime import Execution  # noqa: E402
from robot.world import WorldVariant  # noqa: E402

SUITES = ("core", "lang")
RESET_VARIANTS: dict[str, dict[str, Any]] = {
    "none": {},
    "remove": {"remove": ["bread"]},
    "move": {"move": {"soda": "table_tabletop"}},
    "close": {"close": ["fridge"]},
    "fail": {"fail": {"pick": 1}},
}


class Timers:
    """Wall time spent inside a few PyRoboSim methods, by wrapping them at class level."""

    def __init__(self) -> None:
        self.totals: dict[str, float] = {}

    @contextmanager
    def wrapped(self, owner: type, name: str, label: str) -> Iterator[None]:
        original = getattr(owner, name)

        def timed(*args: Any, **kwargs: Any) -> Any:
            start = time.perf_counter()
            try:
                return original(*args, **kwargs)
            finally:
                self.totals[label] = self.totals.get(label, 0.0) + time.perf_counter() - start

        setattr(owner, name, timed)
        try:
            yield
        finally:
            setattr(owner, name, original)

    def take(self) -> dict[str, float]:
        out, self.totals = self.totals, {}
        return out


def median_ms(values: list[float]) -> float:
    return statistics.median(values) * 1000 if values else 0.0


def bench_resets(backend: PyRoboSimBackend, count: int) -> dict[str, float]:
    """Median reset time (ms) per kind of variant."""
    out: dict[str, float] = {}
    for label, spec in RESET_VARIANTS.items():
        variant = WorldVariant(**spec) if spec else None
        times = []
        for _ in range(count):
            start = time.perf_counter()
            backend.reset(variant)
            times.append(time.perf_counter() - start)
        out[label] = median_ms(times)
    return out


def trees(backend: PyRoboSimBackend) -> list[tuple[str, Tree, WorldVariant | None]]:
    """(task id, validated tree, variant) for every core + lang task the synthesizer answers."""
    contract = load_contract()
    data = contract.model_dump()
    vocabulary = backend.vocabulary()
    view = ContractView(robot="pyrobosim", skills=data["skills"],
                        operators={k: o for k, o in data["operators"].items() if o["permitted"]},
                        rootstocks=data["rootstocks"],
                        vocabulary={**vocabulary.model_dump(), "aliases": data["aliases"]})
    synth = OfflineSynthesizer(view)
    gate = Gate(contract, vocabulary)
    out = []
    for suite in SUITES:
        for task in yaml.safe_load((ROOT / "suites" / f"{suite}.yaml").read_text())["tasks"]:
            variant = WorldVariant(**task["world"]) if task.get("world") else None
            backend.reset(variant)
            made = synth.synthesize(task["task_prompt"], world=backend.world_state().model_dump())
            if made.tree is None:
                continue
            verdict = gate.validate(made.tree)
            if verdict.valid and verdict.tree is not None:
                out.append((task["id"], verdict.tree, variant))
    return out


def run_tasks(backend: PyRoboSimBackend, tasks: list[tuple[str, Tree, WorldVariant | None]], rounds: int,
              timers: Timers) -> dict[str, Any]:
    """Reset + execute every task ``rounds`` times; per-task medians and a fingerprint of outcomes."""
    runtime: dict[str, list[float]] = {}
    resets: list[float] = []
    parts: dict[str, list[float]] = {}
    outcomes: dict[str, str] = {}
    first_round: list[float] = []
    for round_index in range(rounds):
        for task_id, tree, variant in tasks:
            start = time.perf_counter()
            backend.reset(variant)
            resets.append(time.perf_counter() - start)
            timers.take()
            result = Execution(tree, backend, keep_trace=False).run()
            runtime.setdefault(task_id, []).append(result.runtime_ms / 1000)
            if round_index == 0:
                first_round.append(result.runtime_ms / 1000)
            for label, seconds in timers.take().items():
                parts.setdefault(label, []).append(seconds)
            after = result.world_after.model_dump_json() if result.world_after else ""
            outcomes[task_id] = f"{result.status} {after}"
    per_task = [statistics.median(v) for v in runtime.values()]
    fingerprint = hashlib.sha256(json.dumps(outcomes, sort_keys=True).encode()).hexdigest()[:16]
    return {
        "tasks": len(tasks),
        "execution_median_ms": median_ms(per_task),
        "execution_first_round_median_ms": median_ms(first_round),
        "execution_p95_ms": sorted(per_task)[int(0.95 * (len(per_task) - 1))] * 1000 if per_task else 0.0,
        "execution_total_ms": sum(per_task) * 1000,
        "reset_in_loop_median_ms": median_ms(resets),
        "per_task_part_mean_ms": {k: sum(v) / len(runtime) / rounds * 1000 for k, v in parts.items()},
        "succeeded": sum(o.startswith("SUCCESS") for o in outcomes.values()),
        "outcome_fingerprint": fingerprint,
        "outcomes": outcomes,
    }


def planner_counts(backend: PyRoboSimBackend) -> str:
    """Remembered-plan hits and misses of this build's planner (absent before it)."""
    planner = backend.sim_robot.path_planner
    hits, misses = getattr(planner, "hits", None), getattr(planner, "misses", None)
    return "n/a (stock planner)" if hits is None else f"{hits} hits, {misses} plans made"


def no_path_cache() -> None:
    """Turn remembered plans off in a build that has them, to see what the rest is worth."""
    try:
        from robot.backends import pyrobosim_planning
    except ImportError:
        return
    pyrobosim_planning.PATH_CACHE_SIZE = 0


def measure(args: argparse.Namespace) -> dict[str, Any]:
    timers = Timers()
    if args.no_path_cache:
        no_path_cache()
    start = time.perf_counter()
    backend = PyRoboSimBackend()
    load_ms = (time.perf_counter() - start) * 1000
    try:
        resets = bench_resets(backend, args.resets)
        tasks = trees(backend)
        with timers.wrapped(Robot, "plan_path", "planning"), timers.wrapped(Robot, "follow_path", "following"):
            execution = run_tasks(backend, tasks, args.rounds, timers)
        execution["planner"] = planner_counts(backend)
    finally:
        backend.shutdown()
    return {"code": str(Path(sys.modules["robot"].__file__).resolve().parent.parent), "load_ms": load_ms,
            "reset_ms": resets, **execution}


def report(figures: dict[str, Any]) -> None:
    print(f"code under test: {figures['code']}")
    print(f"world load (constructor)        {figures['load_ms']:8.1f} ms")
    for label, value in figures["reset_ms"].items():
        print(f"reset, variant {label:<16} {value:8.2f} ms   (target <= 3 ms)")
    print(f"reset inside the task loop      {figures['reset_in_loop_median_ms']:8.2f} ms")
    print(f"tasks run                       {figures['tasks']:8d}   ({figures['succeeded']} ended SUCCESS)")
    print(f"execution median per task       {figures['execution_median_ms']:8.2f} ms   (target <= 15 ms)")
    print(f"  first round only              {figures['execution_first_round_median_ms']:8.2f} ms")
    print(f"execution p95 per task          {figures['execution_p95_ms']:8.2f} ms")
    print(f"execution sum over tasks        {figures['execution_total_ms']:8.1f} ms")
    for label, value in sorted(figures["per_task_part_mean_ms"].items()):
        print(f"  of which {label:<21} {value:8.2f} ms per task (mean)")
    print(f"planner                         {figures['planner']}")
    print(f"outcome fingerprint             {figures['outcome_fingerprint']}   (equal = same end states)")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--resets", type=int, default=50)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--no-path-cache", action="store_true", help="plan every drive (no remembered plans)")
    parser.add_argument("--json", type=Path, help="also write the figures (and every end state) here")
    args = parser.parse_args(argv)
    figures = measure(args)
    report(figures)
    if args.json is not None:
        args.json.write_text(json.dumps(figures, indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
