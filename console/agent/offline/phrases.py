"""Phrase patterns: how the English tables write many phrases as one.

A table entry such as "(when|if) you (have|get) (a|) (sec|minute)" stands for every phrase made by
choosing one alternative per group; an empty alternative makes its group optional. People vary the
small words of an idiom freely ("when you've got a sec", "if you get a minute"), so the tables name
the idiom's shape once instead of listing the variants one sentence at a time.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any

import yaml

_GROUP = re.compile(r"\([^)]*\)|\S+")


def expand(phrase: str) -> list[str]:
    """Every phrase a pattern stands for: ``(a|b|)`` is one of the alternatives (an empty one makes
    the group optional), so "(when|if) you (have|get) (a|) (sec|minute)" is written once instead of
    as the sixteen phrases a person may say."""
    slots = [part[1:-1].split("|") if part.startswith("(") else [part] for part in _GROUP.findall(phrase)]
    return [" ".join(w for w in choice if w) for choice in itertools.product(*slots)]


def expand_all(phrases: list[str]) -> list[str]:
    return [p for phrase in phrases for p in expand(phrase)]


def expand_tables(data: Any) -> Any:
    """A table with every pattern written out: in its lists, and in the keys of its mappings (a
    pattern key gives each of its phrases the same value)."""
    if isinstance(data, dict):
        return {phrase: expand_tables(value) for key, value in data.items()
                for phrase in (expand(key) if isinstance(key, str) and "(" in key else [key])}
    if isinstance(data, list):
        return [out for item in data for out in (expand(item) if isinstance(item, str) and "(" in item
                                                 else [expand_tables(item)])]
    return data


def load_table(path: Path) -> Any:
    """A YAML table of English, its phrase patterns written out."""
    return expand_tables(yaml.safe_load(path.read_text(encoding="utf-8")))


class PhraseSet:
    """Phrases as token tuples, found by their first word: a pattern may stand for thousands of
    phrases, so a lookup tries only those that begin with the word at hand, longest first."""

    def __init__(self, phrases: Iterable[tuple[str, ...]]) -> None:
        self._all = sorted({p for p in phrases if p}, key=len, reverse=True)
        self._by_first: dict[str, list[tuple[str, ...]]] = {}
        for phrase in self._all:
            self._by_first.setdefault(phrase[0], []).append(phrase)

    def match(self, tokens: Sequence[str], i: int) -> tuple[str, ...] | None:
        """The longest phrase that starts at ``tokens[i]``, or None."""
        if i >= len(tokens):
            return None
        for phrase in self._by_first.get(tokens[i], ()):
            if tuple(tokens[i : i + len(phrase)]) == phrase:
                return phrase
        return None

    def __iter__(self) -> Iterator[tuple[str, ...]]:
        return iter(self._all)

    def __len__(self) -> int:
        return len(self._all)

    def __contains__(self, phrase: object) -> bool:
        return isinstance(phrase, tuple) and bool(phrase) and phrase in self._by_first.get(phrase[0], ())
