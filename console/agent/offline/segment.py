"""Stage 2 of the offline pipeline: normalized tokens -> sentences -> clauses.

A sentence ends at '.', '!', '?' and ';' (and around a parenthesis, which is a remark of its own).
A sentence is cut into clauses in front of every connective ("then", "after that", "if",
"otherwise", "either way", "first", "until", ...; ``language.yaml`` lists them with their tags),
at a dash, and at "and", "or" and "," where a new clause starts — which only the caller knows
(a verb, a statement), so it passes ``starts_clause``; "the bread and the butter" stays one clause.
Each clause keeps the tags of the connectives in front of it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache

from console.agent.offline.normalize import language

SENTENCE_ENDS = frozenset({".", "!", "?", ";"})
SOFT_CUTS = frozenset({",", ":"})
ONCE_ADVERB = frozenset({"at", "in", "on", "each", "every", "more", "again", "around", "round", "then", "and"})
"""Words after "once" that make it "one time" rather than the connective "as soon as"."""


@dataclass
class Clause:
    """One clause: its words, the connective tags in front of it, and where it stands."""

    tokens: list[str]
    markers: set[str] = field(default_factory=set)
    sentence: int = 0
    question: bool = False
    """The sentence it belongs to ended with '?'."""
    aside: bool = False
    """It stood in parentheses."""

    @property
    def text(self) -> str:
        return " ".join(self.tokens)


@lru_cache(maxsize=1)
def connectives() -> tuple[dict[tuple[str, ...], str], int, frozenset[str]]:
    """Phrase -> tag, the longest phrase length, and the strong tags."""
    table = language()
    phrases: dict[tuple[str, ...], str] = {}
    for tag, spellings in table["connectives"].items():
        for spelling in spellings:
            phrases.setdefault(tuple(spelling.split()), tag)
    return phrases, max(len(p) for p in phrases), frozenset(table["strong_connectives"])


def match_connective(tokens: list[str], i: int) -> tuple[str, int] | None:
    """The longest connective at ``tokens[i]``: (tag, length)."""
    phrases, longest, _ = connectives()
    for length in range(min(longest, len(tokens) - i), 0, -1):
        tag = phrases.get(tuple(tokens[i : i + length]))
        if tag is not None:
            return tag, length
    return None


def sentences(tokens: list[str]) -> list[tuple[list[str], bool, bool]]:
    """(tokens, is a question, is an aside) per sentence."""
    out: list[tuple[list[str], bool, bool]] = []
    current: list[str] = []
    aside = False

    def flush(question: bool = False) -> None:
        nonlocal current
        words = [t for t in current if t not in SOFT_CUTS or current.index(t) > 0]
        if any(t not in SOFT_CUTS and t != "-" for t in words):
            out.append((words, question, aside))
        current = []

    for token in tokens:
        if token in SENTENCE_ENDS:
            flush(question=token == "?")
        elif token == "(":
            flush()
            aside = True
        elif token == ")":
            flush()
            aside = False
        else:
            current.append(token)
    flush()
    return out


def split(tokens: list[str], starts_clause: Callable[[list[str], int], bool]) -> list[Clause]:
    """All clauses of a command, in text order."""
    _, _, strong = connectives()
    clauses: list[Clause] = []
    for number, (words, question, aside) in enumerate(sentences(tokens)):
        current = Clause([], set(), number, question, aside)
        mine: list[Clause] = []

        def cut(markers: set[str]) -> None:
            nonlocal current
            if current.tokens:
                mine.append(current)
            elif current.markers and mine and not markers:
                mine[-1].markers |= current.markers
            current = Clause([], set(markers) | (current.markers if not current.tokens else set()),
                             number, question, aside)

        i = 0
        while i < len(words):
            token = words[i]
            if token == "-" or token == "->" and not current.tokens:
                cut(set())
                i += 1
                continue
            hit = match_connective(words, i) if words[i : i + 2] != ["next", "to"] else None
            soft = token in SOFT_CUTS or (hit is not None and hit[0] in ("and", "or"))
            if hit is not None and hit[0] in strong and current.tokens:
                after = i + hit[1]
                if words[i] == "once" and hit[1] == 1 and after < len(words) and words[after] in ONCE_ADVERB:
                    current.tokens.append("once")  # "spin around once at each": one time, not "as soon as"
                    i = after
                    continue
                if after >= len(words) or words[after] in SOFT_CUTS:
                    current.markers.add(hit[0])  # "bring the bread first, then ..."
                    i = after
                    continue
            if soft or (hit is not None and hit[0] in strong):
                j, tags = _skip_connectives(words, i)
                if tags & strong or (j < len(words) and starts_clause(words, j)):
                    cut(tags)
                    i = j
                    continue
                if token in SOFT_CUTS:
                    i += 1
                    continue
            current.tokens.append(token)
            i += 1
        cut(set())
        if current.markers and mine:
            mine[-1].markers |= current.markers
        clauses.extend(mine)
    return clauses


def _skip_connectives(tokens: list[str], i: int) -> tuple[int, set[str]]:
    tags: set[str] = set()
    while i < len(tokens):
        if tokens[i] in SOFT_CUTS:
            i += 1
            continue
        hit = match_connective(tokens, i)
        if hit is None:
            break
        tags.add(hit[0])
        i += hit[1]
    return i, tags
