"""Console memory over many commands: RSS and live objects every ``--every`` commands.

Each command is the operator's whole round: type the errand, Enter, the confirmation opens,
Esc (nothing moves), back at the command line — against the real embedded robot. Target
(issue 17): flat once the event log holds its 2000 lines (before: ~0.35 MB per command without
end, from footer keys and Textual's widget caches kept alive).

    PYTHONPATH=. .venv/bin/python bench/bench_memory.py [--commands 200] [--every 25] [--trace 15 [--frames 6]]

``--trace N`` diffs tracemalloc snapshots taken at the first and the last report and prints the N
allocation sites (grouped by their innermost frames) that grew the most.
"""

from __future__ import annotations

import argparse
import asyncio
import gc
import os
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.append(str(ROOT))

os.environ.setdefault("GRAFT_CONFIG_DIR", tempfile.mkdtemp())
os.environ.setdefault("GRAFT_DATA_DIR", tempfile.mkdtemp())

from console.app import make_app  # noqa: E402
from console.screens.confirm import ConfirmScreen  # noqa: E402
from console.settings import RobotSettings, Settings  # noqa: E402

PROMPT = "Go to pantry, detect bread, and pick it up"


def rss_mb() -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS"):
            return int(line.split()[1]) / 1024
    return 0.0


async def until(pilot, predicate, timeout: float = 60.0) -> None:  # noqa: ANN001
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise TimeoutError(str(predicate))
        await pilot.pause(0.01)


def print_growth(first: tracemalloc.Snapshot, last: tracemalloc.Snapshot, top: int) -> None:
    """The allocation sites that grew the most between two snapshots (where memory is still held)."""
    ignore = [tracemalloc.Filter(False, tracemalloc.__file__), tracemalloc.Filter(False, "<frozen importlib._bootstrap>")]
    first, last = first.filter_traces(ignore), last.filter_traces(ignore)
    total = sum(stat.size for stat in last.statistics("filename")) - sum(stat.size for stat in first.statistics("filename"))
    print(f"traced memory grew {total / 1e6:+.2f} MB; by file:")
    for stat in last.compare_to(first, "filename")[:top]:
        print(f"{stat.size_diff / 1024:+9.1f} KiB {stat.count_diff:+7d} blocks  {stat.traceback[0].filename}")
    print("by allocation site (innermost frames first):")
    for stat in last.compare_to(first, "traceback")[:top]:
        print(f"{stat.size_diff / 1024:+9.1f} KiB {stat.count_diff:+7d} blocks")
        for line in stat.traceback.format(limit=6, most_recent_first=True):
            print("      " + line.strip())


async def run(commands: int, every: int, trace: int = 0, frames: int = 6) -> list[tuple[int, float, int, int]]:
    app = make_app(settings=Settings(robot=RobotSettings(realtime=False)), remember=False)
    rows = []
    snapshots: list[tracemalloc.Snapshot] = []
    if trace:
        tracemalloc.start(frames)
    async with app.run_test(size=(120, 40)) as pilot:
        await until(pilot, lambda: app.ready.is_set() and app.main is not None)
        for done in range(commands + 1):
            if done % every == 0:
                gc.collect()
                rows.append((done, rss_mb(), len(gc.get_objects()), len(app.main.event_log.lines)))
                if trace and done in (every, commands):  # after the first round: its caches are warm
                    snapshots.append(tracemalloc.take_snapshot())
                print(f"after {done:4d} commands: RSS {rows[-1][1]:6.1f} MB, {rows[-1][2]} objects, "
                      f"{rows[-1][3]} event-log lines", flush=True)
            if done == commands:
                break
            app.main.command.focus()
            app.main.command.value = PROMPT
            await pilot.press("enter")
            await until(pilot, lambda: isinstance(app.screen, ConfirmScreen))
            await pilot.press("escape")
            await until(pilot, lambda: not isinstance(app.screen, ConfirmScreen) and not app.executing)
            await pilot.pause(0.02)
    if len(snapshots) == 2:
        print_growth(*snapshots, trace)
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--commands", type=int, default=200)
    parser.add_argument("--every", type=int, default=25)
    parser.add_argument("--trace", type=int, default=0, metavar="N", help="print the N sites that grew the most")
    parser.add_argument("--frames", type=int, default=6, help="frames kept per allocation with --trace")
    args = parser.parse_args()
    rows = asyncio.run(run(args.commands, args.every, args.trace, args.frames))
    first, last = rows[0], rows[-1]
    tail = rows[-2] if len(rows) > 1 else first
    print(f"growth over {last[0]} commands: {last[1] - first[1]:+.1f} MB RSS; "
          f"over the last {last[0] - tail[0]}: {last[1] - tail[1]:+.1f} MB, {last[2] - tail[2]:+d} objects")


if __name__ == "__main__":
    main()
