"""Load on the robot server: 50 concurrent MCP clients over HTTP while one realtime execution streams.

Starts ``graft serve --transport http --realtime`` on a free 127.0.0.1 port with a fresh
GRAFT_TOKEN. 50 clients — each its own MCP session over streamable HTTP with the bearer token,
spread over ``--procs`` load-generator processes — loop over the four contract tools, validate_bt
and get_execution_status (``--think`` seconds between calls) for as long as a 6-step realtime
errand (about 25 s) executes on one more client. Prints p50/p99/max per tool and the server's CPU
per call. Passes when no call failed, the errand still ends SUCCESS with the expected world, and
the contract tools stay under p99 100 ms.

The SDK client re-validates every structured result against the tool's output schema with
jsonschema (about 12 ms for the skill library, on the client's CPU). Fifty clients in a few
processes on the same machine as the server make that the bottleneck, and the latencies the load
generators' own; so by default the load generators skip it, to measure the server.
``--client-validation`` keeps the SDK's check (every real client pays it on its own CPU).

    .venv/bin/python bench/load_server.py [--clients 50] [--procs 5] [--think 0.25] [--client-validation]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import anyio

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from rich.console import Console  # noqa: E402
from rich.table import Table  # noqa: E402

from tests.load_clients import ERRAND, ERRAND_WORLD, HttpRobot, LoadReport, run_load  # noqa: E402

CONTRACT_P99_TARGET_MS = 100.0


def skip_client_validation() -> None:
    from mcp.client.session import ClientSession

    async def skip(self, name, result) -> None:  # noqa: ANN001
        return None

    ClientSession.validate_tool_result = skip  # type: ignore[method-assign]


def worker(args: argparse.Namespace) -> int:
    """A load-generator process: its clients only, for a fixed time; latencies as JSON on stdout."""
    if not args.client_validation:
        skip_client_validation()
    report = anyio.run(run_load, args.url, args.token, args.clients, None, None, args.think, args.duration)
    print(json.dumps({"latencies": report.latencies, "errors": report.errors,
                      "during": report.calls_during_execution}))
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clients", type=int, default=50)
    parser.add_argument("--procs", type=int, default=5, help="load-generator processes the clients are spread over")
    parser.add_argument("--think", type=float, default=0.25, help="seconds each client pauses between calls (0: flat out)")
    parser.add_argument("--client-validation", action="store_true",
                        help="keep the SDK client's jsonschema check of each result in the load generators")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--url", help=argparse.SUPPRESS)
    parser.add_argument("--token", help=argparse.SUPPRESS)
    parser.add_argument("--duration", type=float, default=25.0, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        return worker(args)
    if not args.client_validation:
        skip_client_validation()
    out = Console()
    procs = max(1, args.procs)
    shares = [args.clients // procs + (1 if i < args.clients % procs else 0) for i in range(procs)]
    with tempfile.TemporaryDirectory() as tmp, HttpRobot(Path(tmp)) as robot:
        workers = [subprocess.Popen([sys.executable, __file__, "--worker", "--url", robot.url, "--token", robot.token,
                                     "--clients", str(n), "--think", str(args.think), "--duration", "24",
                                     *(["--client-validation"] if args.client_validation else [])],
                                    stdout=subprocess.PIPE, text=True) for n in shares[1:]]
        cpu_before = robot.cpu_s()
        report: LoadReport = anyio.run(run_load, robot.url, robot.token, shares[0], None, ERRAND, args.think)
        for process in workers:
            stdout, _ = process.communicate(timeout=120)
            part = json.loads(stdout.strip().splitlines()[-1])
            for tool, values in part["latencies"].items():
                report.latencies[tool].extend(values)
            report.errors.extend(part["errors"])
            report.calls_during_execution += part["during"]
        server_cpu = robot.cpu_s() - cpu_before
        server_log = robot.log.read_text()
    mode = "SDK client validation on" if args.client_validation else "client validation off"
    table = Table(title=f"{args.clients} clients in {procs} process(es), think {args.think:g} s, {mode}: "
                        f"{report.calls:,} calls in {report.wall_s:.1f} s ({report.calls / max(report.wall_s, 1e-9):.0f}/s)")
    for column in ("tool", "calls", "p50 ms", "p99 ms", "max ms"):
        table.add_column(column, justify="left" if column == "tool" else "right")
    for tool, count, p50, p99, worst in report.table():
        table.add_row(tool, f"{count:,}", f"{p50:.1f}", f"{p99:.1f}", f"{worst:.1f}")
    out.print(table)
    execution = report.execution or {}
    world = execution.get("world_after") or {}
    out.print(f"execution: {execution.get('status')} after {execution.get('ticks')} ticks, {execution.get('runtime_ms')} ms, "
              f"{report.progress} progress notifications; robot at {world.get('robot_location')}, "
              f"holding {world.get('held_object')}; {report.calls_during_execution:,} calls while it ran")
    out.print(f"server CPU: {server_cpu:.1f} s, {server_cpu / max(report.calls, 1) * 1000:.2f} ms per call")
    contract_p99 = report.contract_p99_ms()
    problems = []
    if report.errors:
        problems.append(f"{len(report.errors)} failed calls, e.g. {report.errors[:3]}")
    if execution.get("status") != "SUCCESS" or not report.world_matches(ERRAND_WORLD):
        problems.append(f"the errand was disturbed: {execution.get('status')} {execution.get('message')}")
    if contract_p99 > CONTRACT_P99_TARGET_MS:
        problems.append(f"contract tools p99 {contract_p99:.1f} ms is above the {CONTRACT_P99_TARGET_MS:g} ms target")
    if " ERROR " in server_log or "Traceback" in server_log:
        problems.append("the server logged errors:\n" + server_log[-2000:])
    out.print(f"contract tools p99 {contract_p99:.1f} ms (target < {CONTRACT_P99_TARGET_MS:g} ms); "
              f"all calls p50 {report.percentile(None, .5) * 1000:.1f} ms, p99 {report.percentile(None, .99) * 1000:.1f} ms")
    for problem in problems:
        out.print(f"[red]✗ {problem}[/]")
    if not problems:
        out.print("[green]✓ no errors, the errand ended SUCCESS with the expected world, contract p99 on target[/]")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
