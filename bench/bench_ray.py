"""Ray against the local process pool: wall time of the same suites with N workers either way.

Runs are interleaved (pool, Ray, pool, Ray, ...) so machine load hits both alike, and medians are
reported. "Ray" starts and stops a local Ray instance inside each run, as ``graft eval --ray``
does; "Ray, warm" uses one instance started before (an existing cluster: ``--ray ADDRESS``), so
its figure is the scheduling alone. Target (issue 17): Ray with 2 actors at least the pool's
throughput.

    PYTHONPATH=. .venv/bin/python bench/bench_ray.py [--rounds 3] [--workers 2]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.append(str(ROOT))

from console.evaluation.harness import EvalConfig, evaluate  # noqa: E402
from console.evaluation.suite import load_suite  # noqa: E402


def timed(suites: list, config: EvalConfig) -> tuple[float, int]:
    start = time.perf_counter()
    results = evaluate(suites, config)
    return time.perf_counter() - start, sum(r.success for r in results)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--suites", nargs="+", type=Path, default=[ROOT / "suites/core.yaml", ROOT / "suites/lang.yaml"])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    import ray

    suites = [load_suite(path) for path in args.suites]
    count = sum(len(s.tasks) for s in suites)
    walls: dict[str, list[float]] = {"pool": [], "Ray": [], "Ray, warm": []}
    successes: dict[str, set[int]] = {k: set() for k in walls}
    for _ in range(args.rounds):
        for label in walls:
            if label == "Ray, warm":
                ray.init(include_dashboard=False, log_to_driver=False, configure_logging=False)
            try:
                config = EvalConfig(workers=args.workers, ray_address=None if label == "pool" else "local")
                wall, ok = timed(suites, config)
            finally:
                if label == "Ray, warm":
                    ray.shutdown()
            walls[label].append(wall)
            successes[label].add(ok)
    pool = statistics.median(walls["pool"])
    print(f"{count} tasks, {args.workers} workers, median of {args.rounds} interleaved rounds")
    for label, values in walls.items():
        median = statistics.median(values)
        print(f"{label:<10} {median:6.1f} s wall  {count / median:5.1f} tasks/s  x{pool / median:.2f} of the pool  "
              f"(runs {', '.join(f'{v:.1f}' for v in values)}; successes {sorted(successes[label])})")


if __name__ == "__main__":
    main()
