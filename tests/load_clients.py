"""Load on the robot server: many MCP clients over HTTP while one execution streams.

Shared by tests/test_load.py (10 clients, and a slow-marked 50) and bench/load_server.py. Each
client is a real MCP client with its own HTTP session (``mcp.Client`` over
``streamable_http_client`` with the bearer token); it calls the contract tools and validate_bt in a
loop, timing every call, while a separate client executes a long realtime tree and counts its
progress notifications.
"""

from __future__ import annotations

import os
import random
import secrets
import signal
import socket
import statistics
import subprocess
import sys
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import anyio
import httpx2
from mcp import Client
from mcp.client.streamable_http import streamable_http_client

ROOT = Path(__file__).resolve().parent.parent
CONTRACT_TOOLS = ("get_skill_library", "get_bt_operators", "get_rootstocks", "get_world_vocabulary")


def act(skill: str, **params: Any) -> dict[str, Any]:
    return {"type": "action", "name": skill, "action": skill, "params": params}


def seq(*children: dict[str, Any]) -> dict[str, Any]:
    return {"type": "sequence", "name": "errand", "memory": True, "children": list(children)}


#: What the load clients submit to the gate (a detect-gated pick: valid, a dry run).
PROBE_TREE = {"root": seq(act("navigate", target_location="pantry"), act("detect", object="bread"), act("pick", object="bread"))}
#: The long realtime errand (about 25 s) and the world it must leave behind.
ERRAND = {"root": seq(act("navigate", target_location="pantry"), act("detect", object="bread"), act("pick", object="bread"),
                      act("navigate", target_location="table"), act("place"), act("navigate", target_location="desk"))}
ERRAND_WORLD = {"robot_location": "desk_desktop", "held_object": None, "bread0": "table_tabletop"}
#: A shorter one (about 5 s), for the fast test.
SHORT_ERRAND = {"root": seq(act("navigate", target_location="trash"))}
SHORT_ERRAND_WORLD = {"robot_location": None, "held_object": None, "bread0": "pantry_storage", "robot_room": "trash"}


#: One round of a load client: every contract tool, a dry-run validation, a status poll.
ROUND: tuple[tuple[str, dict[str, Any]], ...] = (*((tool, {}) for tool in CONTRACT_TOOLS), ("validate_bt", {"bt": PROBE_TREE}),
                                                 ("get_execution_status", {}))


@dataclass
class LoadReport:
    clients: int
    latencies: dict[str, list[float]] = field(default_factory=lambda: defaultdict(list))
    errors: list[str] = field(default_factory=list)
    execution: dict[str, Any] | None = None
    progress: int = 0
    calls_during_execution: int = 0
    wall_s: float = 0.0

    @property
    def calls(self) -> int:
        return sum(len(v) for v in self.latencies.values())

    def percentile(self, tool: str | None, q: float) -> float:
        values = sorted(v for k, vs in self.latencies.items() if tool in (None, k) for v in vs)
        if not values:
            return 0.0
        return values[min(len(values) - 1, int(q * len(values)))]

    def contract_p99_ms(self) -> float:
        values = sorted(v for tool in CONTRACT_TOOLS for v in self.latencies.get(tool, []))
        return values[min(len(values) - 1, int(0.99 * len(values)))] * 1000 if values else 0.0

    def world_matches(self, expected: dict[str, Any]) -> bool:
        world = (self.execution or {}).get("world_after") or {}
        return (world.get("robot_room", "?") == expected.get("robot_room", world.get("robot_room", "?"))
                and world.get("robot_location") == expected["robot_location"]
                and world.get("held_object") == expected["held_object"]
                and (world.get("objects") or {}).get("bread0", {}).get("location") == expected["bread0"])

    def table(self) -> list[tuple[str, int, float, float, float]]:
        rows = []
        for tool in (*CONTRACT_TOOLS, "validate_bt", "get_execution_status"):
            values = self.latencies.get(tool)
            if values:
                rows.append((tool, len(values), statistics.median(values) * 1000, self.percentile(tool, .99) * 1000,
                             max(values) * 1000))
        return rows


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


class HttpRobot:
    """``graft serve --transport http --realtime`` on a free loopback port, with a fresh token."""

    def __init__(self, log_dir: Path, *extra: str) -> None:
        self.port = free_port()
        self.token = secrets.token_urlsafe(32)
        self.url = f"http://127.0.0.1:{self.port}/mcp"
        self.log = log_dir / f"load-serve-{self.port}.log"
        env = {**os.environ, "GRAFT_TOKEN": self.token, "PYTHONUNBUFFERED": "1"}
        with self.log.open("w") as errlog:
            self.process = subprocess.Popen(
                [sys.executable, "-m", "graft", "serve", "--transport", "http", "--port", str(self.port),
                 "--realtime", "--log-level", "warning", *extra],
                stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=errlog, env=env, cwd=ROOT)
        deadline = time.monotonic() + 60
        while not self._listening():
            if self.process.poll() is not None or time.monotonic() > deadline:
                self.stop()
                raise RuntimeError(f"graft serve did not start:\n{self.log.read_text()}")
            time.sleep(0.05)

    def cpu_s(self) -> float:
        """CPU seconds the server process has used so far (user + system)."""
        try:
            fields = Path(f"/proc/{self.process.pid}/stat").read_text().rsplit(") ", 1)[1].split()
        except (OSError, IndexError):
            return 0.0
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    def _listening(self) -> bool:
        try:
            with socket.create_connection(("127.0.0.1", self.port), timeout=0.2):
                return True
        except OSError:
            return False

    def stop(self) -> int:
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        return self.process.returncode

    def __enter__(self) -> HttpRobot:
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


def client_for(url: str, token: str) -> Client:
    http = httpx2.AsyncClient(headers={"Authorization": f"Bearer {token}"}, timeout=httpx2.Timeout(60.0, read=300.0))
    return Client(streamable_http_client(url, http_client=http), cache=None)


async def run_load(url: str, token: str, clients: int = 50, rounds: int | None = None,
                   errand: dict[str, Any] | None = ERRAND, think_s: float = 0.0,
                   duration_s: float | None = None) -> LoadReport:
    """``clients`` clients call the contract tools and validate_bt (``rounds`` times each, or until
    the execution ends; about ``think_s`` between calls, jittered) while one more client executes ``errand`` on the
    realtime robot. With ``errand=None`` nothing executes here and the clients run for
    ``duration_s`` (a load worker process beside the one that executes)."""
    report = LoadReport(clients=clients)
    jitter = random.Random(clients)
    executing = anyio.Event()
    finished = anyio.Event()
    started = time.perf_counter()

    async def timed(client: Client, tool: str, arguments: dict[str, Any]) -> None:
        began = time.perf_counter()
        try:
            result = await client.call_tool(tool, arguments)
        except Exception as exc:  # noqa: BLE001 - every failure is counted and shown
            report.errors.append(f"{tool}: {type(exc).__name__}: {exc}")
            return
        report.latencies[tool].append(time.perf_counter() - began)
        if executing.is_set() and not finished.is_set():
            report.calls_during_execution += 1
        if result.is_error:
            report.errors.append(f"{tool}: {' '.join(getattr(b, 'text', '') for b in result.content)[:200]}")
        elif tool == "validate_bt" and not (result.structured_content or {}).get("valid"):
            report.errors.append(f"validate_bt: not valid: {result.structured_content}")

    async def load_client(index: int) -> None:
        try:
            async with client_for(url, token) as client:
                await executing.wait()
                if think_s:
                    await anyio.sleep(jitter.uniform(0, think_s))  # clients do not arrive in lockstep
                done = 0
                while (rounds is None and not finished.is_set()) or (rounds is not None and done < rounds):
                    for tool, arguments in ROUND:
                        await timed(client, tool, arguments)
                        if think_s:
                            await anyio.sleep(jitter.uniform(0.5, 1.5) * think_s)
                    done += 1
        except Exception as exc:  # noqa: BLE001
            report.errors.append(f"client {index}: {type(exc).__name__}: {exc}")

    async def executor() -> None:
        try:
            async with client_for(url, token) as client:
                await client.call_tool("reset_world", {})
                verdict = (await client.call_tool("validate_bt", {"bt": errand})).structured_content or {}

                async def on_progress(value: float, total: float | None, message: str | None) -> None:
                    report.progress += 1
                    executing.set()
                    if not message:  # every tick says in words what runs
                        raise ValueError(f"progress notification {value} without a message")

                result = await client.call_tool("execute_bt", {"tree_id": verdict["tree_id"]}, progress_callback=on_progress)
                report.execution = result.structured_content if not result.is_error else {"status": "tool error",
                                                                                          "content": str(result.content)}
        except Exception as exc:  # noqa: BLE001
            report.errors.append(f"executor: {type(exc).__name__}: {exc}")
        finally:
            executing.set()
            finished.set()

    async def stopwatch() -> None:
        executing.set()
        await anyio.sleep(duration_s or 0.0)
        finished.set()

    async with anyio.create_task_group() as tg:
        tg.start_soon(executor if errand is not None else stopwatch)
        for index in range(clients):
            tg.start_soon(load_client, index)
    report.wall_s = time.perf_counter() - started
    return report
