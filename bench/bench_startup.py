"""Start-up: ``graft run`` to its confirmation prompt, and the console to ready, as real processes.

Targets (issue "Performance at scale", item 6): ``graft run "PROMPT"`` from launch to the question
"Execute on the robot?" ≤ 1.5 s. Both figures include the interpreter's start, every import, the
spawned robot server (PyRoboSim over stdio) and the contract fetch:

- ``graft run``: a real ``python -m graft run PROMPT`` with a pseudo-terminal as its stdin (so it
  asks), timed until the question appears on its stdout; then it is answered "n".
- console: a real process that imports the console, opens the app headless under Textual's pilot
  and reports when the contract is fetched and the command input has focus; timed from launch.

Runs alternate between the two (and, with ``--against DIR``, with another checkout's, so load
from other work hits both builds alike); medians are printed.

    PYTHONPATH=. .venv/bin/python bench/bench_startup.py [--runs 5] [--against OTHER_CHECKOUT]
"""

from __future__ import annotations

import argparse
import os
import pty
import select
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PROMPT = "Go to the office."
QUESTION = b"Execute on the robot?"

#: The console probe: launched as its own process so its imports are timed too.
CONSOLE_PROBE = """
import asyncio, sys, time
started = float(sys.argv[1])
from console.app import make_app
from console.settings import RobotSettings, Settings

async def main():
    app = make_app(settings=Settings(robot=RobotSettings(realtime=False)), remember=False)
    async with app.run_test(size=(120, 40)) as pilot:
        while not (app.ready.is_set() and app.main is not None and app.main.command.has_focus):
            await pilot.pause(0.005)
        print(f"READY {time.time() - started:.4f}", flush=True)

asyncio.run(main())
"""


def _env(tmp: str, root: Path) -> dict[str, str]:
    """A checkout first on the path, settings and logs in a scratch folder, the offline synth."""
    env = dict(os.environ, GRAFT_CONFIG_DIR=tmp, GRAFT_DATA_DIR=tmp, PYTHONPATH=str(root))
    for key in ("ANTHROPIC_API_KEY", "OLLAMA_HOST", "GRAFT_SYNTH"):
        env.pop(key, None)
    return env


def time_graft_run(env: dict[str, str], root: Path, timeout: float = 60.0) -> float:
    """Seconds from launching ``graft run`` to its question on stdout (then it is told no)."""
    leader, follower = pty.openpty()
    started = time.perf_counter()
    process = subprocess.Popen([sys.executable, "-m", "graft", "run", PROMPT, "--no-log"], stdin=follower,
                               stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=env, cwd=root)
    os.close(follower)
    seen = b""
    try:
        assert process.stdout is not None
        while QUESTION not in seen:
            if time.perf_counter() - started > timeout:
                raise TimeoutError(f"no confirmation prompt within {timeout} s: {seen[-400:]!r}")
            ready, _, _ = select.select([process.stdout], [], [], 0.5)
            if ready:
                chunk = os.read(process.stdout.fileno(), 65536)
                if not chunk:
                    raise RuntimeError(f"graft run ended before asking: {seen[-400:]!r}")
                seen += chunk
        elapsed = time.perf_counter() - started
        os.write(leader, b"n\n")
        process.wait(timeout=30)
        return elapsed
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
        os.close(leader)


def time_console(env: dict[str, str], root: Path, timeout: float = 60.0) -> float:
    """Seconds from launching a console process to contract fetched and input focused."""
    started = time.time()
    done = subprocess.run([sys.executable, "-c", CONSOLE_PROBE, repr(started)], capture_output=True, text=True,
                          env=env, cwd=root, timeout=timeout, stdin=subprocess.DEVNULL)
    for line in done.stdout.splitlines():
        if line.startswith("READY "):
            return float(line.split()[1])
    raise RuntimeError(f"the console never got ready: {done.stderr[-800:]}")


def _report(label: str, runs: list[float], consoles: list[float]) -> None:
    run_median = statistics.median(runs)
    print(f"{label}graft run to the confirmation prompt: median {run_median:.2f} s, min {min(runs):.2f} s, "
          f"max {max(runs):.2f} s over {len(runs)} runs  (target ≤ 1.5 s)  {'OK' if run_median <= 1.5 else 'SLOW'}")
    print(f"{label}console to ready (contract fetched, input focused), from launch: median "
          f"{statistics.median(consoles):.2f} s, min {min(consoles):.2f} s, max {max(consoles):.2f} s "
          f"over {len(consoles)} runs")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--against", type=Path, default=None, metavar="DIR",
                        help="another checkout, measured interleaved with this one")
    args = parser.parse_args()
    roots = [ROOT] + ([args.against.resolve()] if args.against else [])
    runs: dict[Path, list[float]] = {root: [] for root in roots}
    consoles: dict[Path, list[float]] = {root: [] for root in roots}
    with tempfile.TemporaryDirectory() as tmp:
        for root in roots:
            time_graft_run(_env(tmp, root), root)  # warm the file cache and the bytecode
        for _ in range(args.runs):
            for root in roots:
                runs[root].append(time_graft_run(_env(tmp, root), root))
                consoles[root].append(time_console(_env(tmp, root), root))
    for root in roots:
        _report(f"[{root}] " if args.against else "", runs[root], consoles[root])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
