"""The command input: what the operator wants done, with history and vocabulary completion.

Up/down walk the history (newest first); the suggester completes the word being typed from the
robot's world vocabulary (rooms, locations, objects, categories, ...) and accepts it with → or tab.
Tab never leaves the line: pressed again it cycles through the other names with the same start
(pantry → pantry_storage → pantry), and with nothing to complete it does nothing. Focusing the
line (ctrl+l, after a modal) puts the cursor at the end and selects nothing, so the next key adds
to the command instead of replacing it.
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
from textual.widgets.input import Selection


class VocabularySuggester(Suggester):
    """Completes the last word of the input from a list of names (case-insensitive prefix)."""

    def __init__(self, words: Iterable[str] = ()) -> None:
        super().__init__(use_cache=False, case_sensitive=True)
        self.words: list[str] = []
        self.set_words(words)

    def set_words(self, words: Iterable[str]) -> None:
        self.words = sorted({w for w in words if w and len(w) > 1}, key=lambda w: (len(w), w))

    def candidates(self, stem: str) -> list[str]:
        """The names that start with ``stem`` (case-insensitive), shortest first."""
        lowered = stem.lower()
        return [word for word in self.words if word.lower().startswith(lowered)] if stem else []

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


#: What the line says while it is empty (a robot's own example replaces it once its contract is in).
PLACEHOLDER = "what should the robot do?"


def example_command(vocabulary: Any, world: dict[str, Any] | None = None) -> str | None:
    """An errand this robot can do, in its own names: a pick where the world has an object, a
    round trip between waypoints for a navigation base; None when the contract offers neither."""
    waypoints = list(getattr(vocabulary, "waypoints", None) or [])
    if len(waypoints) >= 2:
        there = "vending_machine" if "vending_machine" in waypoints else waypoints[-1]
        back = next(w for w in waypoints if w != there)
        return f"Go to the {there.replace('_', ' ')}, then come back to the {back.replace('_', ' ')}"
    parents = dict(getattr(vocabulary, "spawn_parents", None) or {})
    for name, obj in sorted(((world or {}).get("objects") or {}).items()):
        place, category = obj.get("location"), obj.get("category")
        if place and category:
            return f"Go to {parents.get(place, place)}, detect {category}, and pick it up"
    locations = list(getattr(vocabulary, "locations", None) or [])
    return f"Go to {locations[0]}" if locations else None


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
        kwargs.setdefault("placeholder", PLACEHOLDER)
        super().__init__(suggester=self.vocabulary, select_on_focus=False, **kwargs)
        self.history: list[str] = list(history or [])
        self._cursor: int | None = None
        self._draft = ""
        #: Tab cycling: (the text before the word, the names it cycles through, where it is, the value shown).
        self._cycle: tuple[str, list[str], int, str] | None = None

    def set_vocabulary(self, words: Iterable[str]) -> None:
        self.vocabulary.set_words(words)

    def set_example(self, example: str | None) -> None:
        self.placeholder = f"{PLACEHOLDER}  e.g. {example}" if example else PLACEHOLDER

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
        """Tab: take the suggestion, or the next name with the same start; never leave the line."""
        if not self.cursor_at_end:
            return
        if self._cycle is not None and self._cycle[3] == self.value:
            before, names, index, _ = self._cycle
            index = (index + 1) % len(names)
        else:
            match = re.search(r"([A-Za-z0-9_]+)$", self.value)
            names = self.vocabulary.candidates(match.group(1)) if match else []
            if not names or match is None:
                self._cycle = None
                return  # nothing to complete: stay here, change nothing
            before, stem = self.value[: match.start(1)], match.group(1)
            suggested = self._suggestion[len(before):] if self._suggestion.startswith(before) else ""
            index = next((i for i, name in enumerate(names) if name.lower() == suggested.lower()),
                         next((i for i, name in enumerate(names) if name.lower() != stem.lower()), 0))
        self.value = before + names[index]
        self.cursor_position = len(self.value)
        self._cycle = (before, names, index, self.value)

    def on_focus(self) -> None:
        self.cursor_position = len(self.value)
        self.selection = Selection.cursor(len(self.value))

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
