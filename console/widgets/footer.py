"""Textual's footer without its per-recompose leak.

Each time the bindings change (a modal such as the confirmation opens or closes, focus moves)
Textual's ``Footer`` recomposes: it removes its ``FooterKey`` widgets and builds new ones, each
``data_bind``-ing the footer's ``compact`` reactive. That binding is a watcher stored on the
*footer*, and Textual drops a watcher of a removed widget only when the watched value changes
— ``compact`` almost never does — so every removed key stayed reachable from the footer, with its
styles and render caches: ~12 keys and ~0.6 MB per command, for as long as the console ran.
"""

from __future__ import annotations

from typing import Any

from textual.widgets import Footer as TextualFooter


class Footer(TextualFooter):
    """The footer, dropping the watchers of the keys a recompose removed."""

    async def recompose(self) -> None:
        await super().recompose()
        drop_closed_watchers(self)


def drop_closed_watchers(node: Any) -> None:
    """Forget watchers on ``node`` registered by widgets that have been removed (closing or
    closed), as Textual itself does lazily on the next change of the watched value."""
    watchers: dict[str, list[tuple[Any, Any]]] = getattr(node, "__watchers", {})
    for entries in watchers.values():
        entries[:] = [(owner, callback) for owner, callback in entries
                      if not (getattr(owner, "_closing", False) or getattr(owner, "_closed", False))]
