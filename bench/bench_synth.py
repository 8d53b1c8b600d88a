"""Offline synthesis latency over every suite prompt, in both configurations.

Targets: median under 20 ms per command, no command over 200 ms, and median under 50 ms on a
generated world ten times the default's size (every room, location, spawn and object copied ten
times under new names), so the cost of grounding is known as the vocabulary grows. The prompts are
the project's suites and the blind suites. Each prompt is synthesized ``REPEATS`` times (fresh
parse each time; nothing is cached between calls) and the best of the repeats is kept, so the
numbers describe the synthesizer rather than scheduler noise. Also reports how long building the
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

SUITES = ("core", "lang", "ooc", "stretch", "blind/pyrobosim", "blind/ooc")
TILES = 10
REPEATS = 5


def tiled(vocabulary: dict, copies: int) -> dict:
    """The vocabulary of a world made of ``copies`` copies of this one (copy k's names end in _k)."""
    out = {key: list(value) if isinstance(value, list) else dict(value) if isinstance(value, dict) else value
           for key, value in vocabulary.items()}
    for k in range(2, copies + 1):
        rename = lambda name: f"{name}_{k}"  # noqa: E731
        for key in ("rooms", "locations", "spawns", "objects", "openable", "hallways"):
            out[key] += [rename(n) for n in vocabulary.get(key, [])]
        out["spawn_parents"].update({rename(a): rename(b) for a, b in vocabulary.get("spawn_parents", {}).items()})
        out["location_rooms"].update({rename(a): rename(b) for a, b in vocabulary.get("location_rooms", {}).items()})
    return out


def views() -> dict[str, ContractView]:
    contract = load_contract().model_dump()
    backend = PyRoboSimBackend()
    vocabulary = backend.vocabulary().model_dump()
    backend.shutdown()
    operators = {k: o for k, o in contract["operators"].items() if o["permitted"]}
    worlds = {"": vocabulary, f" x{TILES}": tiled(vocabulary, TILES)}
    return {config + world: ContractView(robot="pyrobosim", skills=contract["skills"], operators=operators,
                                         rootstocks=contract["rootstocks"] if config == "M-Core" else {},
                                         vocabulary={**vocab, "aliases": contract["aliases"]})
            for config in ("M-Core", "B1") for world, vocab in worlds.items()}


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
    large: list[float] = []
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
        (large if config.endswith(f"x{TILES}") else overall).extend(every)
    console.print(table)
    median = statistics.median(overall)
    verdict = "OK" if median < 20.0 and max(overall) < 200.0 else "TOO SLOW"
    console.print(f"default world: median {median:.2f} ms, p95 {percentile(overall, 0.95):.2f} ms, "
                  f"max {max(overall):.2f} ms over {len(overall)} syntheses — target < 20 ms median, "
                  f"none over 200 ms: {verdict}")
    median = statistics.median(large)
    verdict = "OK" if median < 50.0 else "TOO SLOW"
    console.print(f"world x{TILES}: median {median:.2f} ms, p95 {percentile(large, 0.95):.2f} ms, "
                  f"max {max(large):.2f} ms over {len(large)} syntheses — target < 50 ms median: {verdict}")


if __name__ == "__main__":
    main()
