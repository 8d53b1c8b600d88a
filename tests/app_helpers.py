"""Shared by the console tests: a synthesizer that makes one typo first, settings, waiting."""

from __future__ import annotations

import asyncio
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest

from console.settings import RobotSettings, Settings

PROMPT = "Go to pantry, detect bread, and pick it up"


@pytest.fixture(autouse=True)
def isolated_dirs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """Each test its own config and data dirs, and no LLM keys from the caller's environment
    (imported by a test module, it applies to every test there)."""
    monkeypatch.setenv("GRAFT_CONFIG_DIR", str(tmp_path / "config"))
    monkeypatch.setenv("GRAFT_DATA_DIR", str(tmp_path / "data"))
    for key in ("ANTHROPIC_API_KEY", "OLLAMA_HOST"):
        monkeypatch.delenv(key, raising=False)
    return tmp_path


def fetch_tree(location: str) -> dict[str, Any]:
    return {"root": {"type": "sequence", "name": "fetch bread", "memory": True, "children": [
        {"type": "action", "name": "go to pantry", "action": "navigate", "params": {"target_location": location}},
        {"type": "action", "name": "detect bread", "action": "detect", "params": {"object": "bread"},
         "outputs": {"detected_objects": "found"}},
        {"type": "action", "name": "pick bread", "action": "pick", "params": {"object": "bread"}},
    ]}}


@dataclass
class Synthesis:
    tree: Any
    refusal: str | None = None
    notes: list[str] = field(default_factory=list)


class TypoSynthesizer:
    """The agent loop's TreeSynthesizer protocol: "pantri" first, "pantry" once it has feedback."""

    name = "typo-then-fix"

    def __init__(self) -> None:
        self.feedback: list[Any] = []

    def synthesize(self, prompt: str, feedback: list[dict[str, Any]] | None = None,
                   world: dict[str, Any] | None = None) -> Synthesis:
        self.feedback.append(feedback)
        if not feedback:
            return Synthesis(fetch_tree("pantri"))
        return Synthesis(fetch_tree("pantry"), notes=["corrected 'pantri' to 'pantry' after the gate's hint"])


def console_settings(theme: str = "graft-dark", realtime: bool = False, rootstocks: bool = True) -> Settings:
    settings = Settings(robot=RobotSettings(realtime=realtime, rootstocks=rootstocks))
    settings.appearance.theme = theme
    return settings


async def wait_until(pilot: Any, predicate: Callable[[], Any], timeout: float = 30.0, step: float = 0.05) -> Any:
    """Let the app run until ``predicate()`` is truthy; fail after ``timeout`` seconds."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        await pilot.pause(step)
    raise AssertionError(f"timed out after {timeout} s waiting for {predicate}")


async def ready(pilot: Any, timeout: float = 30.0) -> None:
    await asyncio.wait_for(pilot.app.ready.wait(), timeout)
    await pilot.pause()
