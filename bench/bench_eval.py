"""Evaluation speed: synthesis, gate and execution per task, and suite wall time with 1 and 2 workers.

Targets on a 2-core machine with the offline synthesizer: core + lang (110 tasks) under 40 s wall
with 2 workers; median execution under 0.3 s per task (a published harness for this problem took
about 2.8 s per task). Everything goes through the real path: MCP session -> agent -> gate ->
execution, one robot server per worker.

    .venv/bin/python bench/bench_eval.py [--suites suites/core.yaml suites/lang.yaml]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from rich.console import Console  # noqa: E402
from rich.table import Table  # noqa: E402

from console.evaluation.harness import EvalConfig, TaskResult, evaluate  # noqa: E402
from console.evaluation.suite import load_suite  # noqa: E402


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))] if ordered else 0.0


def timed_run(suites, workers: int) -> tuple[float, list[TaskResult]]:
    started = time.perf_counter()
    results = evaluate(suites, EvalConfig(workers=workers))
    return time.perf_counter() - started, results


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--suites", nargs="+", type=Path, default=[ROOT / "suites/core.yaml", ROOT / "suites/lang.yaml"])
    args = parser.parse_args()
    suites = [load_suite(path) for path in args.suites]
    count = sum(len(s.tasks) for s in suites)
    wall_1, results = timed_run(suites, 1)
    wall_2, results_2 = timed_run(suites, 2)
    console = Console()
    per_task = Table(title=f"Per task ({count} tasks, 1 worker; ms)")
    for column in ("stage", "median", "p95", "max"):
        per_task.add_column(column, justify="right")
    for label, values in (("synthesis (agent loop, incl. gate round trips)", [r.synthesis_ms for r in results]),
                          ("gate (validate_bt round trips)", [r.gate_ms for r in results]),
                          ("execution (robot runtime)", [r.execution_ms for r in results if r.exec_status])):
        per_task.add_row(label, f"{statistics.median(values):.1f}", f"{percentile(values, 0.95):.1f}", f"{max(values):.1f}")
    console.print(per_task)
    walls = Table(title="Whole-suite wall time")
    for column in ("workers", "wall s", "tasks/s", "speed-up", "success"):
        walls.add_column(column, justify="right")
    for workers, wall, res in ((1, wall_1, results), (2, wall_2, results_2)):
        walls.add_row(str(workers), f"{wall:.1f}", f"{count / wall:.1f}", f"x{wall_1 / wall:.2f}",
                      f"{sum(r.success for r in res)}/{len(res)}")
    console.print(walls)
    execution = statistics.median([r.execution_ms for r in results if r.exec_status]) / 1000
    print(f"targets: 2-worker wall {wall_2:.1f} s (< 40 s: {'met' if wall_2 < 40 else 'missed'}), "
          f"median execution {execution:.3f} s (< 0.3 s: {'met' if execution < 0.3 else 'missed'}; "
          f"published harness ~2.8 s/task: x{2.8 / max(execution, 1e-9):.0f} faster)")


if __name__ == "__main__":
    main()
