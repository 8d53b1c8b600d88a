"""Gate latency: a 50-node tree, and how validation time grows up to 10,000 nodes.

Target (issue "Foundation"): under 2 ms for 50 nodes, and linear growth. Trees are realistic
search-and-pick trees (selectors of detect-gated picks), submitted as JSON text, as an agent would.

    .venv/bin/python bench/bench_gate.py
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from rich.console import Console  # noqa: E402
from rich.table import Table  # noqa: E402

from robot.backends.pyrobosim import PyRoboSimBackend  # noqa: E402
from robot.contract import load_contract  # noqa: E402
from robot.gate import Gate  # noqa: E402

PLACES = ["pantry", "fridge", "table", "desk", "bin", "dumpster"]
OBJECTS = ["bread", "snacks", "soda", "butter", "waste"]


def branch(i: int) -> dict:
    place, obj = PLACES[i % len(PLACES)], OBJECTS[i % len(OBJECTS)]
    return {"type": "sequence", "name": f"try {place}", "memory": True, "children": [
        {"type": "action", "name": f"go {i}", "action": "navigate", "params": {"target_location": place}},
        {"type": "action", "name": f"detect {i}", "action": "detect", "params": {"object": obj},
         "outputs": {"detected_objects": f"seen_{i}"}},
        {"type": "condition", "name": f"seen {i}", "key": f"seen_{i}", "operator": "truthy"},
        {"type": "action", "name": f"pick {i}", "action": "pick", "params": {"object": obj}},
    ]}


def tree_of(nodes: int) -> str:
    """A tree of about ``nodes`` nodes: a sequence of selectors of 5-node branches."""
    branches = max(1, (nodes - 1) // 5)
    selectors = [{"type": "selector", "name": f"search {s}", "memory": True, "children": [branch(s * 10 + b) for b in range(min(10, branches - s * 10))]}
                 for s in range((branches + 9) // 10)]
    root = selectors[0] if len(selectors) == 1 else {"type": "sequence", "name": "errands", "memory": True, "children": selectors}
    return json.dumps({"root": root})


def measure(gate: Gate, text: str, repeat: int) -> tuple[float, int]:
    verdict = gate.validate(text)
    assert verdict.valid, verdict.errors[:3]
    count = sum(1 for _ in verdict.tree.walk())
    samples = []
    for _ in range(repeat):
        start = time.perf_counter()
        gate.validate(text)
        samples.append(time.perf_counter() - start)
    return statistics.median(samples) * 1000, count


def main() -> None:
    backend = PyRoboSimBackend()
    try:
        gate = Gate(load_contract("pyrobosim"), backend.vocabulary())
    finally:
        backend.shutdown()
    table = Table(title="Gate latency (median, JSON text in, verdict out)")
    for column in ("nodes", "bytes", "median ms", "µs / node", "target"):
        table.add_column(column, justify="right")
    rows = []
    for size in (50, 100, 500, 1000, 2000, 5000, 10_000):
        text = tree_of(size)
        ms, count = measure(gate, text, repeat=200 if size <= 1000 else 20)
        rows.append((count, ms))
        target = "< 2 ms" if size == 50 else ""
        table.add_row(f"{count:,}", f"{len(text):,}", f"{ms:.3f}", f"{ms * 1000 / count:.1f}", target)
    Console().print(table)
    (n0, t0), (n1, t1) = rows[1], rows[-1]
    print(f"growth 100 -> 10,000 nodes: time x{t1 / t0:.1f} for nodes x{n1 / n0:.1f} "
          f"(linear would be x{n1 / n0:.1f}); 50-node tree: {rows[0][1]:.3f} ms "
          f"({'meets' if rows[0][1] < 2 else 'misses'} the 2 ms target)")


if __name__ == "__main__":
    main()
