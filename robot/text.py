"""Text that is safe to put in front of a person: no control or format characters.

A tree's names and values are written by a model and end up on the operator's terminal, in the
confirmation that is the operator's one safety check. A control character there (ESC starting a
terminal sequence, a newline faking a tree line, a bidi override reversing what a line reads) can
forge what the screen shows. The gate refuses such characters (:func:`unsafe_character`); every
renderer passes text through :func:`printable` as a second line of defence (logs written before
the gate refused them, strings from a robot that is not this one).

Shared data, like ``robot.problems``: the robot side checks with it and the console renders with it.
"""

from __future__ import annotations

import math
import unicodedata
from collections.abc import Iterator
from typing import Any

#: Unicode categories never accepted in a tree and never shown raw: controls (C0, DEL, C1:
#: ESC, newline, tab, carriage return), format characters (bidi overrides and isolates, zero-width
#: joiners, the BOM), line and paragraph separators, and lone surrogates.
UNSAFE_CATEGORIES = frozenset({"Cc", "Cf", "Zl", "Zp", "Cs"})


def unsafe_character(text: str) -> str | None:
    """The first control or format character of ``text`` (None when there is none)."""
    if text.isprintable():  # fast path: printable text has none of the categories above
        return None
    for char in text:
        if unicodedata.category(char) in UNSAFE_CATEGORIES:
            return char
    return None


def describe_character(char: str) -> str:
    """'U+001B (ESCAPE)': a character as a reviewer can read it, whatever it is."""
    name = unicodedata.name(char, "") or {"\n": "LINE FEED", "\t": "TAB", "\r": "CARRIAGE RETURN",
                                         "\x1b": "ESCAPE", "\x07": "BELL"}.get(char, "control")
    return f"U+{ord(char):04X} ({name})"


def printable(text: Any) -> str:
    """``text`` with every control or format character written as its escape (``\\x1b``, ``\\n``,
    ``\\u202e``), so that it shows as plain characters and can never drive the terminal."""
    text = text if isinstance(text, str) else str(text)
    if text.isprintable():
        return text
    return "".join(char.encode("unicode_escape", errors="backslashreplace").decode("ascii")
                   if unicodedata.category(char) in UNSAFE_CATEGORIES else char for char in text)


def one_line(text: Any) -> str:
    """``text`` as one printable line: line breaks and tabs (a folded YAML description ends in one)
    become spaces, every other control or format character its escape."""
    text = text if isinstance(text, str) else str(text)
    if text.isprintable():
        return text
    return printable(" ".join(text.replace("\t", " ").replace("\r", " ").splitlines()).strip())


def plain_strings(value: Any) -> Any:
    """``value`` with every string in it (keys too) made :func:`one_line`: for text that arrived
    from another process and will be shown."""
    if isinstance(value, str):
        return one_line(value)
    if isinstance(value, dict):
        return {plain_strings(key): plain_strings(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [plain_strings(item) for item in value]
    return value


def hostile_values(value: Any, pointer: str = "") -> Iterator[tuple[str, str, str]]:
    """(pointer, kind, what is wrong) for every string or key holding a control or format character
    (kind ``character``) and every number that is not finite (kind ``number``), anywhere inside
    ``value`` (iterative: values may nest)."""
    stack: list[tuple[Any, str]] = [(value, pointer)]
    while stack:
        item, where = stack.pop()
        if isinstance(item, str):
            char = unsafe_character(item)
            if char is not None:
                yield where, "character", f"holds the control character {describe_character(char)}"
        elif isinstance(item, float):
            if not math.isfinite(item):
                yield where, "number", f"is {item}, not a finite number"
        elif isinstance(item, dict):
            for key, child in item.items():
                child_where = f"{where}/{_token(key)}"
                char = unsafe_character(key) if isinstance(key, str) else None
                if char is not None:
                    yield child_where, "character", f"is a key holding the control character {describe_character(char)}"
                stack.append((child, child_where))
        elif isinstance(item, list | tuple):
            stack.extend((child, f"{where}/{index}") for index, child in enumerate(item))


def _token(key: Any) -> str:
    """A JSON-pointer token (RFC 6901), itself printable."""
    return printable(str(key).replace("~", "~0").replace("/", "~1"))
