"""Command-palette providers (ctrl+p), with namespaced command names.

``theme: graft-light``, ``robot: reset world``, ``robot: rootstocks off (B1)``, ``synth: offline``,
``replay: session-….jsonl``, ``export: JSON``, ``view: contract``. Each provider lists its
commands once (``discover`` shows them all when the palette opens) and fuzzy-matches them.
"""

from __future__ import annotations

from collections.abc import AsyncIterator, Callable
from functools import partial
from typing import TYPE_CHECKING, cast

from textual.command import DiscoveryHit, Hit, Hits, Provider

from console.export import EXPORTERS
from console.log import sessions_dir

if TYPE_CHECKING:
    from console.app import GraftApp

SYNTHS = ("offline", "claude", "ollama", "claude-code")


class _Commands(Provider):
    """A fixed list of (name, callback, help) triples."""

    def items(self) -> list[tuple[str, Callable[[], object], str]]:
        raise NotImplementedError

    @property
    def graft(self) -> GraftApp:
        return cast("GraftApp", self.app)

    async def discover(self) -> Hits:
        for name, callback, help_text in self.items():
            yield DiscoveryHit(name, callback, help=help_text)

    async def search(self, query: str) -> AsyncIterator[Hit]:
        matcher = self.matcher(query)
        for name, callback, help_text in self.items():
            score = matcher.match(name)
            if score > 0:
                yield Hit(score, matcher.highlight(name), callback, text=name, help=help_text)


class ThemeCommands(_Commands):
    """theme: NAME for every registered theme; the choice is remembered in the config file."""

    def items(self) -> list[tuple[str, Callable[[], object], str]]:
        names = sorted(self.app.available_themes, key=lambda n: (not n.startswith("graft"), n))
        return [(f"theme: {name}", partial(self.graft.set_theme, name), "switch the theme (remembered)")
                for name in names]


class RobotCommands(_Commands):
    """robot: reset world / rootstocks on-off / reconnect / cancel; view: contract."""

    def items(self) -> list[tuple[str, Callable[[], object], str]]:
        app = self.graft
        rootstocks = app.settings.robot.rootstocks
        return [
            ("robot: reset world", app.action_reset_world, "put every object back and the robot home"),
            (f"robot: rootstocks {'off (B1)' if rootstocks else 'on (M-Core)'}", app.toggle_rootstocks,
             "restart the robot session " + ("with --no-rootstocks" if rootstocks else "with rootstocks")),
            ("robot: reconnect", app.reconnect, "drop the connection to the robot server and connect again"),
            ("robot: cancel execution", app.action_cancel_run, "stop the robot now"),
            ("view: contract", app.action_contract, "browse skills, operators, rootstocks, vocabulary"),
        ]


class SynthCommands(_Commands):
    """synth: NAME — which synthesizer writes the next tree (remembered)."""

    def items(self) -> list[tuple[str, Callable[[], object], str]]:
        current = self.graft.synth_name
        return [(f"synth: {name}", partial(self.graft.set_synth, name),
                 "the synthesizer in use" if name == current else "use this synthesizer for the next command")
                for name in SYNTHS]


class ExportCommands(_Commands):
    """export: FORMAT — the current tree, one command per registered exporter."""

    def items(self) -> list[tuple[str, Callable[[], object], str]]:
        return [(f"export: {name}", partial(self.graft.export, name), exporter.description)
                for name, exporter in EXPORTERS.items()]


class ReplayCommands(_Commands):
    """replay: FILE — open one of the recent session logs in the replay screen."""

    def items(self) -> list[tuple[str, Callable[[], object], str]]:
        logs = sorted(sessions_dir().glob("session-*.jsonl"), reverse=True)[:15]
        current = self.graft.log_path
        return [(f"replay: {path.name}", partial(self.graft.open_replay, path),
                 "this session" if path == current else f"replay {path}") for path in logs]


PROVIDERS = (ThemeCommands, RobotCommands, SynthCommands, ExportCommands, ReplayCommands)
