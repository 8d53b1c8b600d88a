"""A Textual memory leak worked around from our side (Textual itself is not edited).

``StylesCache.get_inner_outer`` is written as a class method (its first parameter is ``cls``) but
lacks ``@classmethod``, so its ``lru_cache(1024)`` is keyed by every widget's ``StylesCache``
*instance*: up to 1024 of them — each with the rendered lines of its widget — stay alive after
their widgets are gone. Every confirmation builds ~24 new widgets, so the console grew ~0.3 MB
per command until the cache filled. :func:`install` gives the method the cache it meant to
have: keyed by the two colours only (the result never depended on the instance).
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

from textual._styles_cache import StylesCache
from textual.color import Color
from textual.style import Style


@lru_cache(1024)
def _inner_outer(base_background: Color, background: Color) -> tuple[Style, Style]:
    """What ``StylesCache.get_inner_outer`` computes, cached by colours alone."""
    return (Style(background=base_background + background), Style(background=base_background))


def _get_inner_outer(self: Any, base_background: Color, background: Color) -> tuple[Style, Style]:
    return _inner_outer(base_background, background)


def install() -> None:
    """Replace the instance-keyed cache, once, if this Textual still has it."""
    current = StylesCache.__dict__.get("get_inner_outer")
    if current is not None and hasattr(current, "cache_info"):
        current.cache_clear()
        StylesCache.get_inner_outer = _get_inner_outer  # type: ignore[method-assign]
