"""robot/btcpp.py against the real BehaviorTree.CPP v4 engine on thousands of random trees.

The same generator, runners and comparison as tests/test_btcpp_diff.py (tests/btcpp_diff.py),
many more trees: each random tree over the Panther contract's permitted operators is ticked on
both engines and compared tick by tick (root status, every leaf's start / tick / halt in order,
every node's status). A divergence is *explained* when it is one docs/btcpp_semantics.md documents
(a ScriptCondition BT.CPP's script engine throws on, where ours answers); anything else is
printed with its seed, tick and XML, and the script exits 1.

    .venv/bin/python bench/bench_btcpp_diff.py [--trees 5000] [--seed 1] [--timed 0.15] [--show 3]

A share (``--timed``) of the trees uses Timeout and Delay; those tick every 20 ms of wall time on
BT.CPP (its timers are threads on the wall clock), so they set the run time.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from robot.contract import load_contract  # noqa: E402
from tests.btcpp_diff import Reference, Tally, cases  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trees", type=int, default=5000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--timed", type=float, default=0.15, help="share of trees with Timeout/Delay")
    parser.add_argument("--explained", type=float, default=0.02,
                        help="rate of the documented ScriptCondition forms BT.CPP throws on")
    parser.add_argument("--show", type=int, default=3, help="unexplained divergences printed in full")
    args = parser.parse_args()

    operators = load_contract("panther").operators
    reference = Reference()
    tally = Tally()
    nodes = timed = 0
    started = time.perf_counter()
    for case in cases(operators, args.seed, args.trees, timed_share=args.timed, explained=args.explained):
        nodes += sum(1 for _ in case.root.walk())
        timed += case.timed
        divergence = tally.add(case, reference)
        if divergence is not None and len(tally.unexplained) <= args.show:
            print(divergence, file=sys.stderr)
    explained, unexplained, late = tally.explained, tally.unexplained, tally.late
    elapsed = time.perf_counter() - started
    print(f"{args.trees} random trees ({timed} with Timeout/Delay, {nodes / max(args.trees, 1):.1f} nodes on average, "
          f"seed {args.seed}), {elapsed:.1f} s")
    for label, count in sorted(explained.items()):
        print(f"  explained ({label}, docs/btcpp_semantics.md): {count}")
    if late:
        print(f"  not compared: {len(late)} timed trees whose BT.CPP ticks kept running late (a loaded machine)")
    print(f"{args.trees} random trees, {len(unexplained)} unexplained divergences")
    return 1 if unexplained else 0


if __name__ == "__main__":
    sys.exit(main())
