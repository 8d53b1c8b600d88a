"""The robot's MCP server over stdio: per-tool round trips and execution time per task.

Spawns ``graft serve`` the way the console does and talks to it with the MCP SDK's client.

* Round trip: median and p99 of N calls for each contract tool, validate_bt (a detect-gated pick)
  and get_world_state. Target: contract tools under 10 ms.
* Execution: execute_bt round trip (validate once, then reset + execute per round) for a small
  mixed suite. Targets: median under 0.2 s for the sequential pick, under 0.3 s over the suite.

    .venv/bin/python bench/bench_server.py [--calls 200] [--rounds 10]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import anyio

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from mcp import Client  # noqa: E402
from mcp.client.stdio import StdioServerParameters, stdio_client  # noqa: E402
from rich.console import Console  # noqa: E402
from rich.table import Table  # noqa: E402

CONTRACT_TOOLS = ("get_skill_library", "get_bt_operators", "get_rootstocks", "get_world_vocabulary")
CONTRACT_TARGET_MS = 10.0
PICK_TARGET_S = 0.2
SUITE_TARGET_S = 0.3


def act(skill: str, **params: Any) -> dict[str, Any]:
    return {"type": "action", "name": skill, "action": skill, "params": params}


def seq(*children: dict[str, Any], name: str = "sequence") -> dict[str, Any]:
    return {"type": "sequence", "name": name, "memory": True, "children": list(children)}


def sel(*children: dict[str, Any], name: str = "selector") -> dict[str, Any]:
    return {"type": "selector", "name": name, "memory": True, "children": list(children)}


def pick(location: str, obj: str) -> dict[str, Any]:
    return seq(act("navigate", target_location=location), act("detect", object=obj), act("pick", object=obj),
               name=f"pick {obj} at {location}")


def search(obj: str, *locations: str) -> dict[str, Any]:
    return sel(*(pick(loc, obj) for loc in locations), name=f"search for {obj}")


SUITE: dict[str, dict[str, Any]] = {
    "sequential pick": {"root": pick("pantry", "bread")},
    "two-location search": {"root": search("butter", "pantry", "fridge")},
    "search-and-place": {"root": seq(search("soda", "pantry", "fridge"), act("navigate", target_location="table"),
                                     act("place", target_location="table"))},
    "pick-and-return": {"root": seq(pick("pantry", "snacks"), act("navigate", target_location="dining"))},
    "pick-and-place": {"root": seq(pick("desk", "waste"), act("navigate", target_location="bin"),
                                   act("place", target_location="bin"))},
}


def percentile(samples: list[float], q: float) -> float:
    ordered = sorted(samples)
    return ordered[min(len(ordered) - 1, max(0, round(q * (len(ordered) - 1))))]


async def timed(client: Client, tool: str, arguments: dict[str, Any]) -> tuple[float, Any]:
    started = time.perf_counter()
    result = await client.call_tool(tool, arguments)
    elapsed = time.perf_counter() - started
    if result.is_error:
        raise RuntimeError(f"{tool}: {result.content}")
    return elapsed, result.structured_content


async def run(calls: int, rounds: int, world: str | None) -> int:
    console = Console()
    args = ["-m", "graft", "serve", "--log-level", "warning"] + (["--world", world] if world else [])
    params = StdioServerParameters(command=sys.executable, args=args, cwd=str(Path(__file__).resolve().parent.parent))
    failures = 0
    with open("/dev/null", "w") as errlog:
        started = time.perf_counter()
        async with Client(stdio_client(params, errlog=errlog), cache=None) as client:
            connect_s = time.perf_counter() - started
            tools = (await client.list_tools()).tools
            console.print(f"graft serve over stdio: connected in {connect_s:.2f} s, {len(tools)} tools, "
                          f"protocol {client.protocol_version}")

            latency = Table(title=f"Round trip over stdio ({calls} calls each)")
            for column in ("tool", "median ms", "p99 ms", "target", "ok"):
                latency.add_column(column, justify="right" if column != "tool" else "left")
            probes: list[tuple[str, dict[str, Any]]] = [(tool, {}) for tool in CONTRACT_TOOLS]
            probes += [("validate_bt", {"bt": SUITE["sequential pick"]}), ("get_world_state", {})]
            for tool, arguments in probes:
                for _ in range(5):  # warm up
                    await timed(client, tool, arguments)
                samples = [(await timed(client, tool, arguments))[0] * 1000 for _ in range(calls)]
                median, p99 = statistics.median(samples), percentile(samples, 0.99)
                target = CONTRACT_TARGET_MS if tool in CONTRACT_TOOLS else None
                ok = target is None or median < target
                failures += not ok
                latency.add_row(tool, f"{median:.2f}", f"{p99:.2f}", f"< {target:g} ms" if target else "",
                                "[green]yes[/]" if ok else "[red]no[/]")
            console.print(latency)

            execution = Table(title=f"execute_bt round trip per task ({rounds} rounds, fresh world each)")
            for column in ("task", "median s", "p99 s", "runtime ms", "ticks", "status"):
                execution.add_column(column, justify="right" if column != "task" else "left")
            all_samples: list[float] = []
            medians: dict[str, float] = {}
            for task, bt in SUITE.items():
                _, verdict = await timed(client, "validate_bt", {"bt": bt})
                assert verdict["valid"], verdict["errors"]
                samples, runtimes, statuses, ticks = [], [], set(), []
                for _ in range(rounds):
                    await timed(client, "reset_world", {})
                    elapsed, report = await timed(client, "execute_bt", {"tree_id": verdict["tree_id"]})
                    samples.append(elapsed)
                    runtimes.append(report["runtime_ms"])
                    ticks.append(report["ticks"])
                    statuses.add(report["status"])
                medians[task] = statistics.median(samples)
                all_samples += samples
                status = ", ".join(sorted(statuses))
                execution.add_row(task, f"{medians[task]:.3f}", f"{percentile(samples, 0.99):.3f}",
                                  f"{statistics.median(runtimes):.1f}", f"{statistics.median(ticks):g}",
                                  status if statuses == {"SUCCESS"} else f"[red]{status}[/]")
                failures += statuses != {"SUCCESS"}
            suite_median = statistics.median(all_samples)
            execution.add_section()
            execution.add_row("mixed suite", f"{suite_median:.3f}", f"{percentile(all_samples, 0.99):.3f}", "", "", "")
            console.print(execution)
    pick_ok = medians["sequential pick"] < PICK_TARGET_S
    suite_ok = suite_median < SUITE_TARGET_S
    failures += (not pick_ok) + (not suite_ok)
    console.print(f"sequential pick median {medians['sequential pick']:.3f} s (target < {PICK_TARGET_S} s): "
                  f"{'[green]ok[/]' if pick_ok else '[red]missed[/]'}; mixed suite median {suite_median:.3f} s "
                  f"(target < {SUITE_TARGET_S} s): {'[green]ok[/]' if suite_ok else '[red]missed[/]'}")
    return 1 if failures else 0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--calls", type=int, default=200, help="calls per tool for the round-trip table")
    parser.add_argument("--rounds", type=int, default=10, help="executions per task")
    parser.add_argument("--world", default=None, help="world file (default: the contract's)")
    options = parser.parse_args()
    sys.exit(anyio.run(run, options.calls, options.rounds, options.world))


if __name__ == "__main__":
    main()
