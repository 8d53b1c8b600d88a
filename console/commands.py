"""Command-palette providers (ctrl+p), with namespaced command names.

``theme: graft-light``, ``robot: reset world``, ``robot: rootstocks off (B1)``, ``synth: offline``, ``model: NAME``,
``scenario: person_in_hallway``, ``replay: session-….jsonl``, ``export: JSON``, ``view: contract``. Each
provider lists its commands once (``discover`` shows them all when the palette opens) and
fuzzy-matches them. The providers read and call the app through :class:`ConsoleControls`, so this
module does not import the app that lists them.
"""

from __future__ import annotations

import os
import re
import shutil
from collections.abc import AsyncIterator, Callable
from functools import partial
from pathlib import Path
from typing import Any, Protocol, cast

from textual.command import DiscoveryHit, Hit, Hits, Provider

from console.export import EXPORTERS
from console.log import sessions_dir
from console.session import RobotTarget
from console.settings import Settings

SYNTHS = ("offline", "claude", "ollama", "claude-code")


class ConsoleControls(Protocol):
    """What the palette reads and calls on the console (GraftApp is one)."""

    settings: Settings
    remember: bool
    synth_name: str
    target: RobotTarget
    scenarios: list[dict[str, Any]]
    log_path: Path | None

    def set_theme(self, name: str) -> None: ...
    def action_reset_world(self) -> None: ...
    def toggle_rootstocks(self) -> None: ...
    def reconnect(self) -> None: ...
    def action_cancel_run(self) -> None: ...
    def action_contract(self) -> None: ...
    def set_synth(self, name: str) -> None: ...
    def set_model(self, model: str | None) -> None: ...
    def set_scenario(self, name: str | None) -> None: ...
    def export(self, format: str) -> None: ...
    def open_replay(self, path: Path) -> None: ...


class _Commands(Provider):
    """A fixed list of (name, callback, help) triples."""

    def items(self) -> list[tuple[str, Callable[[], object], str]]:
        raise NotImplementedError

    @property
    def graft(self) -> ConsoleControls:
        return cast(ConsoleControls, self.app)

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
             "restart the robot session " + ("with --no-rootstocks" if rootstocks else "with rootstocks")
             + (" (remembered)" if app.remember else "")),
            ("robot: reconnect", app.reconnect, "drop the connection to the robot server and connect again"),
            ("robot: cancel execution", app.action_cancel_run, "stop the robot now"),
            ("view: contract", app.action_contract, "browse skills, operators, rootstocks, vocabulary"),
        ]


#: What the palette says next to a synthesizer that cannot run here.
SHORT_REASONS = {"claude": "ANTHROPIC_API_KEY is not set", "claude-code": "the Claude Code CLI is not on PATH"}


def synth_unavailable(name: str) -> str | None:
    """Why a synthesizer cannot run here, in the console's words (None: nothing known against it).

    Checked before a command is sent to it, and when it is chosen in the palette, so the operator
    hears at once what is missing and how to pick another one from here."""
    other = "or pick another synthesizer (ctrl+p, synth: offline)"
    if name == "claude" and not os.environ.get("ANTHROPIC_API_KEY"):
        return ("the claude synthesizer needs an Anthropic API key: set ANTHROPIC_API_KEY in the shell graft "
                f"starts from (keys: https://console.anthropic.com/settings/keys), {other}")
    if name == "claude-code" and shutil.which(os.environ.get("GRAFT_CLAUDE_CODE_CLI") or "claude") is None:
        return ("the claude-code synthesizer needs the Claude Code CLI on PATH "
                f"(npm install -g @anthropic-ai/claude-code), {other}")
    return None


def for_the_console(message: str) -> str:
    """A synthesizer's own error, with its command-line advice ("--synth offline") said the console's way."""
    message = re.sub(r"\(--synth [^)]*\)", "(ctrl+p, synth: …)", message)
    return re.sub(r"--synth ([\w-]+)", r"synth: \1 (ctrl+p)", message)


class SynthCommands(_Commands):
    """synth: NAME — which synthesizer writes the next tree (remembered)."""

    def items(self) -> list[tuple[str, Callable[[], object], str]]:
        current = self.graft.synth_name
        items = []
        for name in SYNTHS:
            missing = synth_unavailable(name)
            help_text = ("the synthesizer in use" if name == current else "use this synthesizer for the next command"
                         + (" (remembered)" if self.graft.remember else ""))
            if missing:
                help_text = "not available here: " + SHORT_REASONS.get(name, missing)
            items.append((f"synth: {name}", partial(self.graft.set_synth, name), help_text))
        return items


class ModelCommands(_Commands):
    """model: NAME — which model the synthesizer asks (claude, ollama; remembered). The names are
    the service's own list, asked for when the palette opens (none: only the default is offered)."""

    models: list[str] = []

    async def startup(self) -> None:
        from console.agent.backends import MODEL_SYNTHS, available_models

        name = self.graft.synth_name
        self.models = await available_models(name) if name in MODEL_SYNTHS else []

    def items(self) -> list[tuple[str, Callable[[], object], str]]:
        from console.agent.backends import MODEL_SYNTHS, default_model

        app = self.graft
        if app.synth_name not in MODEL_SYNTHS:
            return []
        current = app.settings.synth.model
        default = default_model(app.synth_name)
        items: list[tuple[str, Callable[[], object], str]] = [
            (f"model: default ({default})", partial(app.set_model, None),
             "the model in use" if current is None else f"ask {app.synth_name}'s default model")]
        for model in dict.fromkeys([*([current] if current else []), *self.models]):
            items.append((f"model: {model}", partial(app.set_model, model),
                          "the model in use" if model == current else f"ask {model} from the next command"
                          + (" (remembered)" if app.remember else "")))
        return items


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


class ScenarioCommands(_Commands):
    """scenario: NAME — start one of the robot's scripted episodes (this session only, not remembered)."""

    def items(self) -> list[tuple[str, Callable[[], object], str]]:
        app = self.graft
        current = app.target.scenario
        items: list[tuple[str, Callable[[], object], str]] = []
        for info in app.scenarios:
            name = str(info.get("name"))
            people = int(info.get("people") or 0)
            horizon = info.get("horizon_s")
            facts = ", ".join(([f"{people} {'person' if people == 1 else 'people'}"] if people else ["nobody"])
                              + ([f"{horizon:g} s"] if horizon else []))
            what = "the scenario in use" if name == current else str(info.get("description") or "")
            items.append((f"scenario: {name}", partial(app.set_scenario, name), f"({facts}) {what} (this session)"))
        if app.scenarios:
            items.append(("scenario: none", partial(app.set_scenario, None),
                          "the robot's default episode (this session)" if current else "the episode in use"))
        return items


PROVIDERS = (ThemeCommands, RobotCommands, SynthCommands, ModelCommands, ScenarioCommands, ExportCommands,
             ReplayCommands)
