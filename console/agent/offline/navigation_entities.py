"""Stage 3 of the navigation path: words -> the waypoints and detection classes they name.

A phrase grounds only to a name the robot published: its waypoints (spelled with spaces for
underscores, in either word order for two-word names, or as the identifier itself), its detection
classes (also in the plural), and the contract's aliases ("home", "the lift", "someone"). Typos
were already read as contract words by the normalize stage. Beyond single names:

* a word several waypoint names share is a *group* ("the hallway" -> both hallway waypoints,
  "the entrances"), and a word only one name has, followed by a head such as "end" or "side", is
  that waypoint ("the west end");
* "every waypoint", "the whole floor" is the whole map; "where you started", "here" the robot's
  start; "there" the place named last; "back" where the trip began (resolved by the plan);
* "nobody", "no one" is the contract's person class, negated.

Nothing else grounds: an unknown word is left for the frame stage to judge (an ordinary word, or
a place or thing the robot does not know, which is refused).
"""

from __future__ import annotations

from dataclasses import dataclass

from console.agent.offline.navigation_lexicon import NavigationLexicon, Phrase
from console.contract_view import ContractView

DETERMINERS = frozenset({"the", "a", "an", "that", "this", "my", "your", "our", "their", "its", "some", "any",
                         "every", "each", "all", "both", "these", "those", "his", "her", "whichever", "either"})
QUANTIFIERS = frozenset({"every", "each", "any", "all", "both"})
NEGATED = {("nobody",): "", ("no", "one"): "", ("noone",): "", ("no-one",): "", ("none",): "",
           ("no", "person"): "", ("no", "people"): "", ("nobody", "else"): ""}
PERSON_ALIASES = ("someone", "somebody", "people", "anyone", "anybody", "a person", "person")


@dataclass(frozen=True)
class Place:
    """A destination as said: a waypoint, several, or a reference the plan resolves."""

    kind: str
    """waypoint | group | all | start | back | there | previous | first (the plan's first stop) | unclear (one
    of ``members``, not said which)"""
    name: str = ""
    members: tuple[str, ...] = ()
    said: str = ""
    count: int | None = None
    """"the two hallway ends": how many the operator said there are."""
    note: str = ""
    """How the words were read, said back when the place is used ("'the entrance' read as ...")."""


@dataclass(frozen=True)
class Thing:
    """What is detected, as said: a detection class, or a pronoun the plan resolves."""

    kind: str
    """class | pronoun"""
    name: str = ""
    negated: bool = False
    quantifier: str = ""
    said: str = ""
    count: int | None = None
    """"two people": how many the operator said (the detector tells whether one is in view, not how many)."""
    unchecked: str = ""
    """"a *lost* backpack": a word of the phrase the detector does not tell apart (said back in a note)."""


@dataclass(frozen=True)
class Mention:
    start: int
    end: int
    entity: Place | Thing


class EntityIndex:
    """The surface phrases of one contract's waypoints and detection classes."""

    def __init__(self, contract: ContractView, lexicon: NavigationLexicon) -> None:
        vocab = contract.vocabulary
        self.lexicon = lexicon
        self.waypoints: list[str] = list(vocab.waypoints)
        self.classes: list[str] = list(vocab.detection_classes)
        self.places: dict[Phrase, str] = {}
        self.things: dict[Phrase, str] = {}
        for wp in self.waypoints:
            words = tuple(wp.lower().split("_"))
            self._add(self.places, (wp.lower(),), wp)
            self._add(self.places, words, wp)
            self._add(self.places, words[:-1] + (words[-1] + "s",), wp)
            if len(words) == 2:
                self._add(self.places, words[::-1], wp)
        for dc in self.classes:
            self._add(self.things, (dc.lower(),), dc)
            self._add(self.things, (dc.lower() + "s",), dc)
        for alias, target in vocab.aliases.items():
            words = tuple(alias.lower().split())
            if target in self.waypoints:
                self._add(self.places, words, target)
            elif target in self.classes:
                self._add(self.things, words, target)
                if len(words) == 1:
                    self._add(self.things, (words[0] + "s",), target)
        self.person = next((vocab.aliases[a] for a in vocab.aliases if a.lower() in PERSON_ALIASES
                            and vocab.aliases[a] in self.classes), None)
        if self.person is None and "person" in self.classes:
            self.person = "person"
        if self.person is not None:
            for noun in lexicon.words("person_nouns"):
                self._add(self.things, tuple(noun.split()), self.person)
        self.home = next((t for a, t in vocab.aliases.items() if a.lower() == "home" and t in self.waypoints), None)
        # words shared by several waypoint names (groups), and words of one name only (parts)
        owners: dict[str, list[str]] = {}
        for wp in self.waypoints:
            for word in wp.lower().split("_"):
                owners.setdefault(word, []).append(wp)
        self.groups = {w: tuple(o) for w, o in owners.items() if len(o) > 1}
        self.groups.update({w + "s": o for w, o in list(self.groups.items())})
        for word, same in lexicon.data.get("name_word_synonyms", {}).items():  # "the hall": the hallway
            if same in self.groups:
                self.groups.setdefault(word, self.groups[same])
        self.parts = {w: o[0] for w, o in owners.items() if len(o) == 1}
        # the head noun of a two-word name that no other name has: "the machine" is the vending machine
        compass = frozenset(lexicon.words("compass"))  # "the east" is a direction, not the east hallway
        self.name_heads = {wp.lower().split("_")[-1]: wp for wp in self.waypoints
                           if "_" in wp and wp.lower().split("_")[-1] in self.parts
                           and wp.lower().split("_")[-1] not in compass}
        self.heads = frozenset(lexicon.words("place_heads"))
        self.part_heads = frozenset(lexicon.words("part_heads"))
        self.longest = max((len(p) for p in [*self.places, *self.things]), default=1)
        self.refs: dict[Phrase, Place] = {}
        for key, kind in (("start_refs", "start"), ("previous_refs", "previous"), ("there_refs", "there"),
                          ("first_refs", "first")):
            for phrase in lexicon.words(key):
                self.refs.setdefault(tuple(phrase.split()), Place(kind, said=phrase))
        for phrase in lexicon.words("everywhere"):
            self.refs.setdefault(tuple(phrase.split()), Place("all", members=tuple(self.waypoints), said=phrase))
        self.scope_tails = {tuple(p.split()) for p in lexicon.words("scope_tails")}
        self.everyone = sorted((tuple(p.split()) for p in lexicon.words("everyone")), key=len, reverse=True)
        self.pronouns: dict[Phrase, str] = {}
        for kind, words in lexicon.data["pronouns"].items():
            for word in words:
                self.pronouns.setdefault(tuple(word.split()), kind)

    @staticmethod
    def _add(table: dict[Phrase, str], words: Phrase, target: str) -> None:
        while len(words) > 1 and words[0] in DETERMINERS:
            words = words[1:]
        if words:
            table.setdefault(words, target)

    def is_place_word(self, word: str) -> bool:
        return any(word in p for p in self.places) or word in self.groups or word in self.parts

    def is_thing_word(self, word: str) -> bool:
        return any(word in p for p in self.things)

    def mention(self, tokens: list[str], i: int) -> Mention | None:
        """The longest place or thing named at ``tokens[i]`` (determiners included)."""
        for n in range(min(6, len(tokens) - i), 0, -1):
            ref = self.refs.get(tuple(tokens[i : i + n]))
            if ref is not None and ref.kind == "all" and i + n < len(tokens) and (
                    self.is_place_word(tokens[i + n]) and tokens[i + n] not in ("here",)):
                ref = None  # "the building entrance": a modifier of the place after it, not the whole map
            if ref is not None:
                end = i + n
                for tail in self.scope_tails:
                    if ref.kind == "all" and tuple(tokens[end : end + len(tail)]) == tail:
                        end += len(tail)
                return Mention(i, end, ref)
        for n in (2, 1):
            words = tuple(tokens[i : i + n])
            if len(words) == n and words in self.pronouns:
                return Mention(i, i + n, Thing("pronoun", self.pronouns[words], said=" ".join(words)))
        j = i
        quantifier = ""
        while j < len(tokens) and tokens[j] in DETERMINERS:
            quantifier = tokens[j] if tokens[j] in QUANTIFIERS else quantifier
            j += 1
        for phrase in NEGATED:
            if tuple(tokens[j : j + len(phrase)]) == phrase and self.person:
                return Mention(i, j + len(phrase), Thing("class", self.person, negated=True, said=" ".join(phrase)))
        if j < len(tokens) and tokens[j] == "no" and j + 1 < len(tokens):
            inner = self.mention(tokens, j + 1)  # "no backpack", "no chairs": none of that class
            if inner is not None and isinstance(inner.entity, Thing) and inner.entity.kind == "class":
                return Mention(i, inner.end, Thing("class", inner.entity.name, negated=True,
                                                   said=" ".join(tokens[i : inner.end])))
        for phrase in self.everyone:
            if tuple(tokens[j : j + len(phrase)]) == phrase and self.person:
                # "everyone who comes in": each person, one after another
                return Mention(i, j + len(phrase), Thing("class", self.person, quantifier="every",
                                                         said=" ".join(tokens[i : j + len(phrase)])))
        count, k = self._count(tokens, j)
        for start in dict.fromkeys((j, k)):
            for n in range(min(self.longest, len(tokens) - start), 0, -1):
                words = tuple(tokens[start : start + n])
                if words in self.places:
                    end = self._heads(tokens, start + n)
                    if len(words) == 1 and words[0] in self.groups and quantifier and start == j:
                        # "each entrance", "every hallway": all of them, not the one an alias names
                        return Mention(i, end, Place("group", words[0], self.groups[words[0]],
                                                     said=" ".join(tokens[i:end])))
                    if len(words) == 1 and words[0] in self.groups:
                        qualified = self._qualified(tokens, i, end, words[0])
                        if qualified is not None:
                            return qualified  # "the entrance of the lab"
                    return Mention(i, end, Place("waypoint", self.places[words], said=" ".join(tokens[i:end])))
                if words in self.things:
                    thing = Thing("class", self.things[words], quantifier=quantifier,
                                  said=" ".join(tokens[i : start + n]), count=count if start == k else None)
                    return Mention(i, start + n, thing)
        if j > i and j + 1 < len(tokens) and (tokens[j + 1],) in self.things and not self.is_place_word(tokens[j]) \
                and not self.is_thing_word(tokens[j]) and tokens[j] not in self.lexicon.data["numbers"]:
            # "a lost backpack", "a red chair": a word the detector does not tell apart, before the class
            return Mention(i, j + 2, Thing("class", self.things[(tokens[j + 1],)], quantifier=quantifier,
                                           said=" ".join(tokens[i : j + 2]), unchecked=tokens[j]))
        if k < len(tokens) and tokens[k] in self.groups:
            end = self._heads(tokens, k + 1)
            said = " ".join(tokens[i:end])
            qualified = self._qualified(tokens, i, end, tokens[k]) if count is None else None
            if qualified is not None:
                return qualified
            home = self._home_of(tokens[k], count, tokens[i:k])
            if home is not None and end == k + 1:
                # "the entrance" where the robot's home is one of the entrances: that one
                return Mention(i, end, Place("waypoint", home, said=said,
                                             note=f"'{said}' read as {home}, the robot's home (the other "
                                                  f"{tokens[k]}s are named by what they lead to)"))
            return Mention(i, end, Place("group", tokens[k], self.groups[tokens[k]], said=said, count=count))
        if j > i and tokens[j - 1] in ("the", "that") and j < len(tokens) and tokens[j] in self.name_heads:
            name = self.name_heads[tokens[j]]
            said = " ".join(tokens[i : j + 1])
            return Mention(i, j + 1, Place("waypoint", name, said=said, note=f"'{said}' read as {name}"))
        if j < len(tokens) and tokens[j] in self.parts and j + 1 < len(tokens) and tokens[j + 1] in self.part_heads:
            end = self._heads(tokens, j + 1)
            return Mention(i, end, Place("waypoint", self.parts[tokens[j]], said=" ".join(tokens[i:end])))
        return None

    def _qualified(self, tokens: list[str], i: int, end: int, word: str) -> Mention | None:
        """"the entrance *of the lab*" is the lab's entrance (lab_entrance); "the entrance *near the kitchen*"
        names none of them for sure (which one is asked)."""
        if end + 1 >= len(tokens) or tokens[end] not in ("of", "to", "for", "into", "by", "near", "beside", "next"):
            return None
        after = end + 1 + (tokens[end] == "next" and tokens[end + 1 : end + 2] == ["to"])
        other = self.mention(tokens, after)
        if other is None or not isinstance(other.entity, Place) or other.entity.kind != "waypoint":
            return None
        said = " ".join(tokens[i : other.end])
        name = other.entity.name
        if tokens[end] in ("of", "to", "for", "into") and word in name.lower().split("_"):
            return Mention(i, other.end, Place("waypoint", name, said=said))
        return Mention(i, other.end, Place("unclear", word, self.groups.get(word, ()), said=said))

    def _home_of(self, word: str, count: int | None, before: list[str]) -> str | None:
        """The one of a group a singular "the X" means: the robot's home, when it is an X (else None:
        which one is asked)."""
        if self.home is None or count is not None or word.endswith("s") or before[-1:] != ["the"]:
            return None
        members = self.groups.get(word, ())
        return self.home if self.home in members and word in self.home.lower().split("_") else None

    def _count(self, tokens: list[str], j: int) -> tuple[int | None, int]:
        """"the *two* hallway ends": a number between the determiner and the name."""
        if j >= len(tokens) or tokens[j] in ("a", "an", "one"):
            return None, j
        value = self.lexicon.data["numbers"].get(tokens[j])
        if value is None and tokens[j].isdigit():
            value = int(tokens[j])
        if isinstance(value, int) and value > 1:
            return value, j + 1
        return None, j

    def _heads(self, tokens: list[str], end: int) -> int:
        while end < len(tokens) and tokens[end] in self.heads and tokens[end] not in ("one",):
            end += 1
        return end
