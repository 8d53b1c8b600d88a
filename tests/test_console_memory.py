"""The console's memory stays flat over many commands: opening and closing the confirmation
(which recomposes the footer and builds new widgets each time) must keep nothing of it alive.
``bench/bench_memory.py`` measures the same over real commands."""

from __future__ import annotations

import gc
import tracemalloc
from typing import Any

from textual.widgets._footer import FooterKey

from app_helpers import console_settings, isolated_dirs, ready, wait_until  # noqa: F401
from console.app import make_app
from console.screens.confirm import ConfirmScreen
from console.widgets.footer import Footer

SIZE = (120, 40)
PLAN = {"summary": ["go to the pantry", "pick up the bread"], "tree_id": "t" * 16, "synth": "test", "attempts": 1}


def footer_keys() -> int:
    gc.collect()
    return sum(isinstance(o, FooterKey) for o in gc.get_objects())


async def confirm_round_trip(pilot: Any) -> None:
    app = pilot.app
    app.push_screen(ConfirmScreen(dict(PLAN)))
    await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen))
    await pilot.pause(0.05)
    await pilot.press("escape")
    await wait_until(pilot, lambda: not isinstance(app.screen, ConfirmScreen))
    await pilot.pause(0.05)


async def test_opening_and_closing_the_confirmation_leaks_no_footer_keys() -> None:
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        for _ in range(8):  # warm up: the first renders fill caches that stay bounded
            await confirm_round_trip(pilot)
        keys = footer_keys()
        gc.collect()
        tracemalloc.start()
        try:
            for _ in range(20):
                await confirm_round_trip(pilot)
            gc.collect()
            grown = tracemalloc.get_traced_memory()[0]
        finally:
            tracemalloc.stop()
        assert footer_keys() <= keys  # textual's footer kept ~12 removed keys per round trip
        footer = app.main.query_one(Footer)
        assert all(len(entries) <= 20 for entries in getattr(footer, "__watchers", {}).values())
        # before the fixes: ~0.26 MB more per confirmation, without end (removed footer keys, and
        # Textual's instance-keyed StylesCache cache holding the confirmation's widgets' lines)
        assert grown < 1_500_000, f"{grown / 1e6:.1f} MB more after 20 confirmations"
