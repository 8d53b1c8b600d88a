"""Stage 1 of the offline pipeline: the operator's text -> clean lower-case tokens.

What an operator types is noisy in ways that say nothing about the task: curly quotes, emoji,
"!!!", contractions ("someone's", "they're", "don't"), shorthand ("pls", "thx"), arrows in terse
notes ("soda -> desk") and typos ("tak the buter"). This stage removes the noise so that the
later stages read one spelling of each word, and it records every change of a word it made as a
note the operator sees ("read 'buter' as 'butter'").

Typos are corrected only towards the words the robot's contract uses (vocabulary names, aliases,
hint verbs) and the pipeline's own English, and only for words that are not English words
themselves (pyspellchecker's frequency list decides): "stale" stays "stale" though it is two
edits from "table", while "fridg" becomes "fridge". A rare English word one edit from a contract
word ("dinning") is read as the contract word, said back in the note.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from rapidfuzz.distance import OSA

from console.agent.offline.phrases import load_table

LANGUAGE_FILE = Path(__file__).with_name("language.yaml")

PUNCTUATION = frozenset({".", ",", ";", ":", "!", "?", "(", ")", "-", "->"})
"""Tokens kept for segmentation; every other token is a word or a number."""

JOINED = {"->": "to", "(": ".", ")": ".", "-": ","}
ARROW_AFTER_CONDITION = frozenset({"yes", "no", "so", "not", "found", "otherwise", "else", "then", "fails",
                                   "failed", "none", "nothing", "empty", "there", "missing", "gone"})
"""Words after which an arrow marks what to do next ("if yes -> ...", "not found -> ..."), not a route."""
"""How the punctuation only this stage keeps reads for stages that split text at '.' and ','."""

RARE_WORD = 2_000
"""Frequency (in pyspellchecker's English list) under which a word one edit from a contract word
is taken for a typo of it: 'dinning' (rare) -> 'dining', but 'bin' stays 'bin'."""

_TOKEN = re.compile(r"->|\d+(?:st|nd|rd|th)\b|\d+(?:\.\d+)?|[a-z][a-z0-9]*(?:[-_][a-z0-9]+)*|[a-z0-9_]+|[.,;:!?()\-]")
_ARROWS = re.compile(r"\s*(?:-+>|=+>|→|⟶|➔|➜)\s*")
_REPEATS = re.compile(r"([!?.,;:])\1+")
_CONTRACTIONS = [
    (re.compile(r"\bcan't\b"), "can not"), (re.compile(r"\bcannot\b"), "can not"),
    (re.compile(r"\bwon't\b"), "will not"), (re.compile(r"\bshan't\b"), "shall not"),
    (re.compile(r"\bain't\b"), "is not"), (re.compile(r"n't\b"), " not"), (re.compile(r"'m\b"), " am"),
    (re.compile(r"'re\b"), " are"), (re.compile(r"\blet's\b"), "let us"), (re.compile(r"'ll\b"), " will"),
    (re.compile(r"'ve\b"), " have"), (re.compile(r"'d\b"), " would"),
]
_S_CONTRACTION = re.compile(r"\b([a-z]+)'s\b(\s+([a-z]+))?")
_PRONOUN_S = frozenset({"it", "there", "that", "what", "where", "here", "who", "he", "she", "someone",
                        "somebody", "anyone", "anybody", "everyone", "everybody", "nobody", "nothing",
                        "everything", "something", "one", "this", "how", "when", "why"})


@lru_cache(maxsize=1)
def language() -> dict[str, Any]:
    """The English tables of ``language.yaml`` (read once per process)."""
    return load_table(LANGUAGE_FILE)


@lru_cache(maxsize=1)
def _english() -> Any:
    """pyspellchecker's English word-frequency list: is a word English, and how common is it."""
    from spellchecker import SpellChecker

    return SpellChecker(language="en", distance=1).word_frequency


def is_common_english(word: str) -> bool:
    """An English word common enough never to be taken for a typo of another."""
    return _english()[word] >= RARE_WORD


@dataclass
class Normalized:
    """The cleaned command: tokens in order, and what was changed on the way."""

    text: str
    tokens: list[str]
    corrections: list[tuple[str, str]] = field(default_factory=list)
    """(typed, read as) for every word read as another."""

    @property
    def notes(self) -> list[str]:
        return [f"read '{typed}' as '{read}'" for typed, read in self.corrections]

    @property
    def joined(self) -> str:
        """The tokens as one line of text, for stages that read text: "->" read as "to" (but as a
        comma after a condition: "if yes -> ..."), a parenthesis as a sentence of its own, a dash as
        a comma."""
        out = []
        for k, t in enumerate(self.tokens):
            after_condition = t == "->" and k > 0 and self.tokens[k - 1] in ARROW_AFTER_CONDITION
            out.append("," if after_condition else JOINED.get(t, t))
        return " ".join(out)


class Normalizer:
    """Cleans commands for one contract: its words are the typo targets."""

    def __init__(self, contract_words: set[str], own_words: set[str] | None = None) -> None:
        table = language()
        self.abbreviations: dict[str, str] = table.get("abbreviations", {})
        self.possessive_is = frozenset(table.get("possessive_is", []))
        self.targets = {w for w in contract_words if w.isalpha() and len(w) >= 3}
        self.known = self.targets | {w for w in (own_words or set()) if w.isalpha()}
        self._by_length: dict[int, list[str]] = {}
        for word in self.targets | self.known:
            self._by_length.setdefault(len(word), []).append(word)

    def normalize(self, text: str) -> Normalized:
        clean = _clean(text)
        clean = _S_CONTRACTION.sub(self._s_contraction, clean)
        for pattern, repl in _CONTRACTIONS:
            clean = pattern.sub(repl, clean)
        clean = clean.replace("'", " ")
        tokens: list[str] = []
        corrections: list[tuple[str, str]] = []
        raws = _TOKEN.findall(clean)
        for i, raw in enumerate(raws):
            if raw == "its" and i + 1 < len(raws) and raws[i + 1] in self.possessive_is:
                tokens.extend(("it", "is"))  # "its on the table": the apostrophe left out
                continue
            expanded = self.abbreviations.get(raw)
            if expanded is not None:
                tokens.extend(expanded.split())
                continue
            fixed = self.correct(raw)
            if fixed != raw:
                corrections.append((raw, fixed))
            tokens.append(fixed)
        return Normalized(text=text, tokens=tokens, corrections=corrections)

    def _s_contraction(self, match: re.Match[str]) -> str:
        word, following, nxt = match.group(1), match.group(2) or "", match.group(3) or ""
        if word in _PRONOUN_S:
            return f"{word} {'has' if nxt == 'been' or nxt == 'got' else 'is'}{following}"
        if nxt in self.possessive_is:
            return f"{word} {'has' if nxt in ('been', 'got') else 'is'}{following}"
        return f"{word}{following}"  # a possessive: "my sister's house" -> "my sister house"

    @lru_cache(maxsize=4096)  # noqa: B019 - one normalizer per contract, bounded cache
    def correct(self, word: str) -> str:
        """The contract word a misspelt ``word`` stands for, or ``word`` itself."""
        if word in PUNCTUATION or not word.isalpha() or word in self.known:
            return word
        if re.search(r"(.)\1\1", word):  # "pleeeease", "sooo": a letter held down
            for run in (2, 1):
                squeezed = re.sub(r"(.)\1{2,}", lambda m: m.group(1) * run, word)
                if squeezed in self.known or _english()[squeezed]:
                    return squeezed
        frequency = _english()[word]
        if frequency and (frequency >= RARE_WORD or len(word) < 5):
            return word
        cutoff = 1 if len(word) <= 5 or frequency else 2
        best: list[tuple[int, str]] = []
        for length in range(len(word) - cutoff, len(word) + cutoff + 1):
            for target in self._by_length.get(length, ()):
                distance = OSA.distance(word, target, score_cutoff=cutoff)
                if distance <= cutoff:
                    best.append((distance, target))
        if not best:
            return word
        best.sort()
        closest = [t for d, t in best if d == best[0][0]]
        if len(closest) > 1:
            # prefer a word of the contract over one of the pipeline's English ("fridg" -> fridge)
            contract = [t for t in closest if t in self.targets]
            closest = contract if len(contract) == 1 else closest
        if len(closest) != 1:
            return word
        if frequency and closest[0] not in self.targets:
            return word  # a rare English word is only ever read as a contract word
        return closest[0]


def _clean(text: str) -> str:
    """Lower case, plain quotes and dashes, no emoji or symbols, arrows as '->', no '!!!'."""
    text = unicodedata.normalize("NFKC", text)
    text = re.sub(r"\s*(?:<-+>|<=+>|↔|⟷)\s*", " and ", text)  # "lab <-> vending machine": both ends
    text = _ARROWS.sub(" -> ", text)
    text = re.sub(r"(?<=\w)\s*[&+]\s*(?=\w)", " and ", text)  # "bread & butter", "soda+snacks"
    text = re.sub(r"\b2 (?=(?:the|teh|my|me|you|us|her|him|them)\b)", "to ", text, flags=re.IGNORECASE)  # "take it 2 the table"
    text = re.sub(r"\b4 (?=(?:me|you|us|her|him|them)\b)", "for ", text, flags=re.IGNORECASE)  # "get it 4 me"
    text = re.sub(r"\btoo (?=(?:the|my|your|our)\b)", "to ", text, flags=re.IGNORECASE)  # "bring it too the table"
    out: list[str] = []
    for ch in text:
        if ch in "\u2018\u2019\u02bc`\u00b4":
            out.append("'")
        elif ch in "\u201c\u201d\"":
            out.append(" ")
        elif ch in "\u2013\u2014\u2015\u2212":
            out.append(" - ")
        elif unicodedata.category(ch).startswith(("S", "C")) and ch not in "\n\t>":
            out.append(" ")  # emoji, symbols, control characters
        else:
            out.append(ch)
    text = "".join(out).lower()
    text = re.sub(r"(?<=\w)/(?=\w)", " or ", text)
    text = re.sub(r"(?:^|(?<=[\s,;:]))(?:\(\d{1,2}\)|\d{1,2}[.)])(?=\s)", " ", text)  # "(1) snacks ..., 2. bread ..." list numbers
    text = re.sub(r"\s-\s|\s-$|^-\s", " - ", text)
    return _REPEATS.sub(r"\1", text)


def contract_words(contract: Any, lexicon: Any = None) -> set[str]:
    """Every word the contract uses for its world and skills: vocabulary names (split at '_'),
    aliases, skill names and hint verbs — the targets of typo correction."""
    vocab = contract.vocabulary
    names: list[str] = []
    for field_name in ("rooms", "locations", "spawns", "objects", "categories", "hallways", "waypoints",
                       "detection_classes"):
        names.extend(getattr(vocab, field_name, []) or [])
    names.extend(vocab.aliases)
    for skill, spec in contract.skills.items():
        names.append(skill)
        names.extend(spec.hints.verbs)
    if lexicon is not None:
        names.extend(" ".join(phrase) for phrase in lexicon.verbs)
    words: set[str] = set()
    for name in names:
        words.update(w for w in re.split(r"[_\s]+", name.lower()) if w and not w[-1].isdigit())
    return words


@lru_cache(maxsize=1)
def english_words() -> frozenset[str]:
    """The pipeline's own English (``language.yaml``): known words, never corrected, and typo
    targets of their own ("cna" -> "can")."""
    table = language()
    words: set[str] = set()
    for key in ("filler", "possessive_is"):
        for phrase in table.get(key, []):
            words.update(phrase.split())
    for spellings in table.get("connectives", {}).values():
        for phrase in spellings:
            words.update(phrase.split())
    words.update(table.get("function_words", []))
    return frozenset(words)
