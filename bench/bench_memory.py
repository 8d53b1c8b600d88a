"""Console memory over many commands: RSS and live objects every ``--every`` commands.

Each command is the operator's whole round: type the errand, Enter, the confirmation opens,
Esc (nothing moves), back at the command line — against the real embedded robot. Target
(issue 17): flat once the event log holds its 2000 lines (before: ~0.35 MB per command without
end, from footer keys and Textual's widget caches kept alive).

    PYTHONPATH=. .venv/bin/python bench/bench_memory.py [--commands 200] [--every 25]
"""

from __future__ import annotations

import argparse
import asyncio
import gc
import os
import sys
import tempfile
import time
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


async def run(commands: int, every: int) -> list[tuple[int, float, int, int]]:
    app = make_app(settings=Settings(robot=RobotSettings(realtime=False)), remember=False)
    rows = []
    async with app.run_test(size=(120, 40)) as pilot:
        await until(pilot, lambda: app.ready.is_set() and app.main is not None)
        for done in range(commands + 1):
            if done % every == 0:
                gc.collect()
                rows.append((done, rss_mb(), len(gc.get_objects()), len(app.main.event_log.lines)))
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
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--commands", type=int, default=200)
    parser.add_argument("--every", type=int, default=25)
    args = parser.parse_args()
    rows = asyncio.run(run(args.commands, args.every))
    first, last = rows[0], rows[-1]
    tail = rows[-2] if len(rows) > 1 else first
    print(f"growth over {last[0]} commands: {last[1] - first[1]:+.1f} MB RSS; "
          f"over the last {last[0] - tail[0]}: {last[1] - tail[1]:+.1f} MB, {last[2] - tail[2]:+d} objects")


if __name__ == "__main__":
    main()
