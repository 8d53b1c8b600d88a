"""Noun phrases -> world-vocabulary names, and nothing else.

A phrase grounds only to a name the robot published: the vocabulary's own names (also spelled with
spaces for underscores, and in plural or singular), the contract's aliases ("the dining table" ->
``table``), and words one edit away from a vocabulary name ("pantyr" -> ``pantry``, reported back to
the operator). Anything else is *unknown*, and the synthesizer refuses rather than substitute a
name: a tree must never go somewhere the operator did not mean.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from rapidfuzz.distance import OSA

from console.agent.offline.english import lemma_candidates
from console.agent.offline.normalize import is_common_english
from console.contract_view import VocabularyView

KINDS = ("room", "location", "spawn", "object", "category")
"""Vocabulary classes a phrase can ground to, in the order a tie is listed."""

DETERMINERS = frozenset({"the", "a", "an", "some", "any", "my", "your", "our", "this", "that",
                         "these", "those", "its", "their", "his", "her", "one", "single"})

GENERIC_HEADS = frozenset({"room", "area", "space", "one", "ones", "thing", "things", "item", "items",
                           "stuff", "object", "objects", "location", "spot", "place", "surface", "top",
                           "shelf", "shelves", "door", "inside", "unit", "furniture", "piece", "pieces",
                           "compartment", "contents", "itself", "please", "there", "here", "first",
                           "again", "too", "now", "instead", "then", "quickly", "carefully", "later",
                           "back", "well", "also", "as", "soon", "possible", "afterwards", "right",
                           "away", "up", "down", "over"})
"""Words that may end a noun phrase without naming anything ("the kitchen *area*", "the fridge
*door*", "the bread *first*"): the name before them is the head."""

ROOM_HEADS = frozenset({"room", "area", "space"})

CONTAINERS = frozenset({"piece", "pieces", "bit", "bits", "bag", "bags", "box", "boxes", "can", "cans",
                        "bottle", "bottles", "packet", "packets", "pack", "packs", "bunch", "loaf",
                        "loaves", "slice", "slices", "item", "items", "door", "contents", "inside",
                        "top", "all", "each", "any", "one", "some", "both", "every", "rest", "stick",
                        "block", "tub", "carton", "jar", "lump", "pile", "bunch"})
"""Words that wrap the real noun in "a piece of waste", "the door of the fridge"."""

MIN_TYPO_LEN = 4
"""Shorter words are never corrected: 'bin' vs 'bun' is a different word, not a typo."""
MIN_ALIAS_TYPO_LEN = 8
"""Aliases are typo targets only when long: 'garage' is one edit from the alias 'garbage' but is
a different place, and refusing it matters more than correcting 'garbge'."""


@dataclass(frozen=True)
class Entity:
    """One vocabulary name and its class."""

    name: str
    kind: str

    @property
    def is_place(self) -> bool:
        return self.kind in ("room", "location", "spawn")


@dataclass
class Grounding:
    """How a noun phrase grounded: an entity, or why not."""

    entity: Entity | None = None
    unknown: str | None = None
    """The phrase, when no vocabulary name matches it."""
    wrong_kind: Entity | None = None
    """A name that matched, but of a class the slot does not take ("pick up the table")."""
    corrections: list[tuple[str, str]] = field(default_factory=list)
    """(typed, read as) for every word corrected on the way."""


class Grounder:
    """The phrase index of one world vocabulary plus the contract's aliases."""

    def __init__(self, vocab: VocabularyView, protected: frozenset[str] = frozenset()) -> None:
        self.vocab = vocab
        self.protected = protected
        self.kinds_of: dict[str, list[str]] = {}
        for kind, names in self._classes().items():
            for name in names:
                self.kinds_of.setdefault(name, []).append(kind)
        self.index: dict[tuple[str, ...], list[Entity]] = {}
        self._typo_targets: dict[str, str] = {}
        self._build()
        self.max_len = max((len(k) for k in self.index), default=1)
        self._words = frozenset(w for key in self.index for w in key)

    # ------------------------------------------------------------------ index

    def _classes(self) -> dict[str, list[str]]:
        v = self.vocab
        return {"room": v.rooms, "location": v.locations, "spawn": v.spawns, "object": v.objects,
                "category": v.categories}

    def _add(self, phrase: tuple[str, ...], entity: Entity) -> None:
        entries = self.index.setdefault(phrase, [])
        if entity not in entries:
            entries.append(entity)

    def _build(self) -> None:
        for kind, names in self._classes().items():
            for name in names:
                entity = Entity(name, kind)
                for form in _surface_forms(name):
                    self._add(form, entity)
                for word in re.split(r"[_\s]+", name.lower()):
                    if len(word) >= MIN_TYPO_LEN and word.isalpha():
                        self._typo_targets.setdefault(word, word)
                if len(name) >= MIN_TYPO_LEN and name.isalpha():
                    for form in _number_forms(name.lower()):
                        self._typo_targets.setdefault(form, form)
        for alias, target in sorted(self.vocab.aliases.items()):
            kinds = self.kinds_of.get(target)
            if not kinds:
                continue  # an alias for a name this world does not have
            words = [w for w in alias.lower().split() if w not in DETERMINERS] or alias.lower().split()
            for kind in kinds:
                for form in _phrase_forms(tuple(words)):
                    self._add(form, Entity(target, kind))
            if len(words) == 1 and len(words[0]) >= MIN_ALIAS_TYPO_LEN:
                self._typo_targets.setdefault(words[0], words[0])

    def known(self, word: str) -> bool:
        """True if the word starts or is part of some indexed phrase."""
        return word in self._words

    def is_name_start(self, tokens: list[str], i: int) -> bool:
        """True if a vocabulary phrase starts at ``tokens[i]``."""
        return self.longest(tokens, i) is not None

    def instances(self, category: str) -> list[str]:
        """Object instances of a category, by PyRoboSim's naming (``waste0``, ``waste1``); the
        vocabulary lists names only, so this is a reading of names, not of the world."""
        pattern = re.compile(re.escape(category) + r"[_-]?\d+$")
        return [o for o in self.vocab.objects if pattern.match(o)]

    # ------------------------------------------------------------------ typos

    def correct(self, word: str, english: bool = False) -> str | None:
        """The one vocabulary word ``word`` is a single edit (or swap) away from, if unique. An
        English word is left alone unless ``english`` (the caller needs a name there and found none:
        "bring the bred")."""
        if len(word) < MIN_TYPO_LEN or not word.isalpha():
            return None
        if any(form in self.protected for form in lemma_candidates(word)):
            return None  # "closed" is the verb "close", not a typo of "closet"
        if is_common_english(word) and not english:
            return None  # "test" is a word of its own, not a typo of "rest"
        hits = {target for target in self._typo_targets
                if abs(len(target) - len(word)) <= 1 and OSA.distance(word, target, score_cutoff=1) <= 1}
        hits.discard(word)
        return hits.pop() if len(hits) == 1 else None

    # ------------------------------------------------------------------ phrases

    def longest(self, tokens: list[str], i: int) -> tuple[int, list[Entity]] | None:
        for length in range(min(self.max_len, len(tokens) - i), 0, -1):
            entities = self.index.get(tuple(tokens[i : i + length]))
            if entities:
                return length, entities
        return None

    def ground(self, tokens: list[str], want: tuple[str, ...]) -> Grounding:
        """Ground a noun phrase (determiners already stripped) to one entity of a wanted class.

        The phrase's head — its last word that is not a generic word like "room" or "door" — must
        be part of a vocabulary phrase; modifiers in front of it may be anything ("the fresh
        bread"). ``want`` lists acceptable classes in order of preference.
        """
        result = Grounding()
        words = list(tokens)
        for i, word in enumerate(words):
            if not self.known(word) and word not in GENERIC_HEADS:
                fixed = self.correct(word)
                if fixed is not None:
                    result.corrections.append((word, fixed))
                    words[i] = fixed
        if not words:
            result.unknown = " ".join(tokens)
            return result
        spans: list[tuple[int, int, list[Entity]]] = []
        i = 0
        while i < len(words):
            hit = self.longest(words, i)
            if hit is None:
                i += 1
                continue
            spans.append((i, i + hit[0], hit[1]))
            i += hit[0]
        head = len(words) - 1
        while head > 0 and words[head] in GENERIC_HEADS:
            head -= 1
        covering = [s for s in spans if s[0] <= head < s[1]]
        if not covering:
            stripped = _strip_container(words)
            if stripped is not None and stripped != words:
                inner = self.ground(stripped, want)
                inner.corrections = result.corrections + inner.corrections
                return inner
            result.unknown = " ".join(tokens)
            return result
        entities = covering[-1][2]
        prefer = want
        if any(w in ROOM_HEADS for w in words[head + 1 :]):
            prefer = tuple(k for k in ("room", *want) if k in want) or want
        for kind in prefer:
            for entity in entities:
                if entity.kind == kind:
                    result.entity = entity
                    return result
        result.wrong_kind = entities[0]
        return result


def _number_forms(word: str) -> list[str]:
    """Singular and plural spellings of one word (snacks <-> snack, boxes, berries)."""
    forms = [word]
    if word.endswith("ies"):
        forms.append(word[:-3] + "y")
    elif word.endswith("es") and len(word) > 4:
        forms += [word[:-2], word[:-1]]
    elif word.endswith("s") and len(word) > 3:
        forms.append(word[:-1])
    if word.endswith("y") and len(word) > 2 and word[-2] not in "aeiou":
        forms.append(word[:-1] + "ies")
    elif word.endswith(("s", "x", "ch", "sh")):
        forms.append(word + "es")
    else:
        forms.append(word + "s")
    return list(dict.fromkeys(forms))


def _phrase_forms(words: tuple[str, ...]) -> list[tuple[str, ...]]:
    """A phrase and its number variants on the last word ("trash can" / "trash cans")."""
    if not words:
        return []
    return [(*words[:-1], last) for last in _number_forms(words[-1])]


def _surface_forms(name: str) -> list[tuple[str, ...]]:
    """How an operator may write a vocabulary name: as is, with spaces for underscores, plurals."""
    lowered = name.lower()
    forms = [(lowered,)]
    forms += _phrase_forms((lowered,))
    parts = tuple(p for p in re.split(r"[_\s]+", lowered) if p)
    if len(parts) > 1:
        forms += _phrase_forms(parts)
    return list(dict.fromkeys(forms))


def _strip_container(words: list[str]) -> list[str] | None:
    """"piece of waste" -> ["waste"]; None when the phrase has no such wrapper."""
    for i, word in enumerate(words[:-1]):
        if word == "of" and i > 0 and words[i - 1] in CONTAINERS:
            rest = [w for w in words[i + 1 :] if w not in DETERMINERS]
            return rest or None
    return None
