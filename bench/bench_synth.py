"""Offline synthesis latency over every suite prompt, in both configurations.

Target: median under 20 ms per command. Each prompt is synthesized ``REPEATS`` times (fresh parse
each time; nothing is cached between calls) and the best of the repeats is kept, so the numbers
describe the synthesizer rather than scheduler noise. Also reports how long building the
synthesizer from a contract takes (once per warm session).

    .venv/bin/python bench/bench_synth.py
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from rich.console import Console  # noqa: E402
from rich.table import Table  # noqa: E402

from console.agent.offline import OfflineSynthesizer  # noqa: E402
from console.contract_view import ContractView  # noqa: E402
from robot.backends.pyrobosim import PyRoboSimBackend  # noqa: E402
from robot.contract import load_contract  # noqa: E402

SUITES = ("core", "lang", "ooc", "stretch")
REPEATS = 5


def views() -> dict[str, ContractView]:
    contract = load_contract().model_dump()
    backend = PyRoboSimBackend()
    vocabulary = backend.vocabulary().model_dump()
    backend.shutdown()
    operators = {k: o for k, o in contract["operators"].items() if o["permitted"]}
    vocab = {**vocabulary, "aliases": contract["aliases"]}
    return {config: ContractView(robot="pyrobosim", skills=contract["skills"], operators=operators,
                                 rootstocks=contract["rootstocks"] if config == "M-Core" else {},
                                 vocabulary=vocab)
            for config in ("M-Core", "B1")}


def prompts() -> dict[str, list[str]]:
    return {name: [t["task_prompt"] for t in yaml.safe_load((ROOT / "suites" / f"{name}.yaml").read_text())["tasks"]]
            for name in SUITES}


def time_ms(synth: OfflineSynthesizer, prompt: str) -> float:
    best = float("inf")
    for _ in range(REPEATS):
        start = time.perf_counter()
        synth.synthesize(prompt)
        best = min(best, (time.perf_counter() - start) * 1000)
    return best


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def main() -> None:
    console = Console()
    table = Table(title=f"Offline synthesis latency (ms, best of {REPEATS})")
    for column in ("config", "suite", "prompts", "median", "p95", "max"):
        table.add_column(column, justify="right" if column not in ("config", "suite") else "left")
    by_suite = prompts()
    overall: list[float] = []
    for config, view in views().items():
        start = time.perf_counter()
        synth = OfflineSynthesizer(view)
        build_ms = (time.perf_counter() - start) * 1000
        every: list[float] = []
        for suite, texts in by_suite.items():
            times = [time_ms(synth, p) for p in texts]
            every += times
            table.add_row(config, suite, str(len(times)), f"{statistics.median(times):.2f}",
                          f"{percentile(times, 0.95):.2f}", f"{max(times):.2f}")
        table.add_row(config, "[b]all[/b]", str(len(every)), f"[b]{statistics.median(every):.2f}[/b]",
                      f"{percentile(every, 0.95):.2f}", f"{max(every):.2f}", end_section=True)
        console.print(f"{config}: building the synthesizer from the contract took {build_ms:.1f} ms")
        overall += every
    console.print(table)
    median = statistics.median(overall)
    verdict = "OK" if median < 20.0 else "TOO SLOW"
    console.print(f"median {median:.2f} ms, p95 {percentile(overall, 0.95):.2f} ms, "
                  f"max {max(overall):.2f} ms over {len(overall)} syntheses — target < 20 ms median: {verdict}")


if __name__ == "__main__":
    main()
