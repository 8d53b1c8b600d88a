"""The command input: what the operator wants done, with history and vocabulary completion.

Up/down walk the history (newest first); the suggester completes the word being typed from the
robot's world vocabulary (rooms, locations, objects, categories, ...) and accepts it with → or tab.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from typing import Any

from textual import on
from textual.binding import Binding
from textual.message import Message
from textual.suggester import Suggester
from textual.widgets import Input


class VocabularySuggester(Suggester):
    """Completes the last word of the input from a list of names (case-insensitive prefix)."""

    def __init__(self, words: Iterable[str] = ()) -> None:
        super().__init__(use_cache=False, case_sensitive=True)
        self.words: list[str] = []
        self.set_words(words)

    def set_words(self, words: Iterable[str]) -> None:
        self.words = sorted({w for w in words if w and len(w) > 1}, key=lambda w: (len(w), w))

    async def get_suggestion(self, value: str) -> str | None:
        match = re.search(r"([A-Za-z0-9_]+)$", value)
        if not match or len(match.group(1)) < 2:
            return None
        stem = match.group(1)
        lowered = stem.lower()
        for word in self.words:
            if word.lower().startswith(lowered) and word.lower() != lowered:
                return value[: match.start(1)] + stem + word[len(stem):]
        return None


class CommandInput(Input):
    """One line: type a command, Enter to synthesize."""

    BINDINGS = [
        Binding("up", "history(-1)", "older", show=False, id="graft.input.history_back"),
        Binding("down", "history(1)", "newer", show=False, id="graft.input.history_forward"),
        Binding("tab", "complete", "complete", show=False, id="graft.input.complete"),
    ]

    class Command(Message):
        """The operator entered a command."""

        def __init__(self, prompt: str) -> None:
            self.prompt = prompt
            super().__init__()

    def __init__(self, history: list[str] | None = None, **kwargs: Any) -> None:
        self.vocabulary = VocabularySuggester()
        super().__init__(placeholder="what should the robot do?  e.g. Go to pantry, detect bread, and pick it up",
                         suggester=self.vocabulary, **kwargs)
        self.history: list[str] = list(history or [])
        self._cursor: int | None = None
        self._draft = ""

    def set_vocabulary(self, words: Iterable[str]) -> None:
        self.vocabulary.set_words(words)

    def action_history(self, step: int) -> None:
        if not self.history:
            return
        if self._cursor is None:
            if step > 0:
                return
            self._draft = self.value
            self._cursor = len(self.history)
        self._cursor = max(0, min(len(self.history), self._cursor + step))
        if self._cursor == len(self.history):
            self.value, self._cursor = self._draft, None
        else:
            self.value = self.history[self._cursor]
        self.cursor_position = len(self.value)

    def action_complete(self) -> None:
        if self._suggestion and self.cursor_at_end:
            self.value = self._suggestion
            self.cursor_position = len(self.value)
        else:
            self.screen.focus_next()

    def restore(self, prompt: str) -> None:
        """Put a command that could not run back in the line (unless something new was typed)."""
        if not self.value.strip():
            self.value = prompt
            self.cursor_position = len(self.value)

    def remember(self, prompt: str) -> None:
        if prompt and (not self.history or self.history[-1] != prompt):
            self.history.append(prompt)
        self._cursor = None

    @on(Input.Submitted)
    def _submitted(self, event: Input.Submitted) -> None:
        event.stop()
        prompt = event.value.strip()
        if not prompt:
            return
        self.remember(prompt)
        self.value = ""
        self.post_message(self.Command(prompt))
