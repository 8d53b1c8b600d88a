"""The console's memory stays flat over many commands: opening and closing the confirmation
(which recomposes the footer and builds new widgets each time) must keep nothing of it alive, and
200 real commands against the embedded robot (typed, synthesized, confirmed, cancelled) hold only
what the event log's bounded history and Textual's bounded caches hold.
``bench/bench_memory.py`` measures the same with RSS and prints where memory grew."""

from __future__ import annotations

import gc
import tracemalloc
from typing import Any

from textual.widgets._footer import FooterKey

from app_helpers import console_settings, isolated_dirs, ready, wait_until  # noqa: F401
from console.app import make_app
from console.screens.confirm import ConfirmScreen
from console.widgets.event_log import MAX_LINES, EventLog, StoredLine
from console.widgets.footer import Footer

SIZE = (120, 40)
PROMPT = "Go to pantry, detect bread, and pick it up"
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
        # Measured between two snapshots, both traced: what bounded caches evict and refill in
        # the first traced rounds counts as new memory (~0.8 MB) although nothing grew.
        tracemalloc.start()
        try:
            for _ in range(20):
                await confirm_round_trip(pilot)
            gc.collect()
            settled = tracemalloc.get_traced_memory()[0]
            for _ in range(20):
                await confirm_round_trip(pilot)
            gc.collect()
            grown = tracemalloc.get_traced_memory()[0] - settled
        finally:
            tracemalloc.stop()
        assert footer_keys() <= keys  # textual's footer kept ~12 removed keys per round trip
        footer = app.main.query_one(Footer)
        assert all(len(entries) <= 20 for entries in getattr(footer, "__watchers", {}).values())
        # before the fixes: ~0.26 MB more per confirmation, without end (removed footer keys, and
        # Textual's instance-keyed StylesCache cache holding the confirmation's widgets' lines);
        # now ~0.02 MB over 20
        assert grown < 250_000, f"{grown / 1e6:.2f} MB more after 20 confirmations"


async def command_round_trip(pilot: Any) -> None:
    """One real command: typed, Enter, synthesized and validated, the confirmation, Esc."""
    app = pilot.app
    app.main.command.focus()
    app.main.command.value = PROMPT
    await pilot.press("enter")
    await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen), timeout=60, step=0.01)
    await pilot.press("escape")
    await wait_until(pilot, lambda: not isinstance(app.screen, ConfirmScreen) and not app.executing, step=0.01)


def live_normalizers() -> int:
    """Spelling normalizers alive (one per offline synthesizer, one for the intent reader)."""
    from console.agent.offline.normalize import Normalizer

    gc.collect()
    return sum(isinstance(o, Normalizer) for o in gc.get_objects())


async def test_real_commands_reuse_one_synthesizer_and_keep_no_normalizer() -> None:
    """Before: a new offline synthesizer per command, each kept alive (with its ~40 kB of word
    tables) by its spelling corrector's class-level lru_cache keyed by the instance.
    ``bench/bench_memory.py`` runs 200 commands: +3.7 MB RSS from the 25th to the 200th, flat
    once the event log holds its 2000 lines."""
    app = make_app(settings=console_settings(), remember=False)
    async with app.run_test(size=SIZE) as pilot:
        await ready(pilot)
        await command_round_trip(pilot)
        agent, normalizers = app.make_agent(), live_normalizers()
        for _ in range(6):
            await command_round_trip(pilot)
        assert app.make_agent() is agent
        assert live_normalizers() <= normalizers
        log = app.main.event_log
        assert len(log.entries) <= MAX_LINES and all(isinstance(line, StoredLine) for line in log.lines)


def test_a_stored_event_line_keeps_no_derived_strips() -> None:
    """Drawing a stored line (pad, crop, style, as RichLog does) leaves nothing cached on it."""
    from rich.segment import Segment
    from rich.style import Style
    from textual.strip import Strip

    line = StoredLine(Strip([Segment("12:00:00 ", Style(dim=True)), Segment("attempt 1 valid", Style(color="red"))]))
    drawn = line.adjust_cell_length(80).crop_extend(0, 100, None).apply_style(Style(bgcolor="black"))
    assert drawn.text.startswith("12:00:00 attempt 1 valid") and line.text == "12:00:00 attempt 1 valid"
    from textual.cache import FIFOCache

    assert not [name for name in Strip.__slots__ if isinstance(getattr(line, name, None), FIFOCache)]
    assert EventLog().entries == []
