"""The intent check: does the final tree do what the command asked?

A stage of its own, after synthesis and the gate, on the tree of *every* synthesizer (offline,
Claude, Ollama, Claude Code): the gate proves that a tree is grounded in the contract, this checks
it against the command. :func:`read_intent` reads what the prompt grounds to, with the shared
pipeline stages (``offline/normalize.py``: tokens and typo corrections; ``offline/grounding.py``:
vocabulary names and the contract's aliases):

* the places it names, which of them is the last stop ("... and finally the office"), the
  operator's own place ("I am in the office, bring me ...") and the robot's ("come back here");
* the objects it names (things to handle; for a mobile base, the detection classes it watches for);
* what it excludes: a place, an object or a skill in the scope of "not", "do not", "never",
  "without", "except", "skip", "avoid", "anything but", "instead of", "leave X alone";
* counts ("two sodas", "both", "all the waste", "twice", "3 laps"), durations ("30 seconds",
  "half a minute", "wait a moment"), distances and angles ("one metre", "90 degrees"), and
  condition words ("if", "until", "whenever"; an else-branch: "otherwise", "if you can not";
  a loop: "forever", "keep patrolling").

:func:`check_intent` compares that :class:`Intent` with the final tree (PyTrees JSON, BT.CPP XML,
or JSON with BT.CPP names, parsed with ``robot.formats``) and the robot's world state as it arrives
over MCP (``get_world_state``): every named place is visited, the last stop is the last one driven
to, no excluded place, object or skill appears, every named object is handled, every count,
duration, distance and condition appears in the tree, a count the world cannot honour ("two
sodas" with one soda in the world) is said back, a pick while the gripper is full has a put-down
before it, and nothing is taken from closed furniture without opening it.

It is conservative on purpose: a false mismatch turns a correct tree into a refusal. A place
counts as visited by any step whose parameter names it, one of its spawns or its location, or —
for a room — anything in the room; a count by a repeat or retry decorator, an unrolled repetition
or enough picks; a duration by any number of the tree (seconds, or milliseconds) equal to it; a
condition by any check, fallback, decorator or perception step. What the reader could not read is
listed (``Intent.unread``), and a prompt in which nothing grounded is reported as *not
cross-checked* instead of passing silently.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Iterable, Iterator
from functools import lru_cache
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, Field, PrivateAttr

from console.agent.offline.phrases import PhraseSet, load_table
from console.contract_view import ContractView, VocabularyView
from robot.formats import btcpp_xml, json_spec
from robot.ir import Action, Composite, Condition, Decorator, Node, Param, Tree

INTENT_FILE = Path(__file__).with_name("intent.yaml")
PLACE_KINDS = ("room", "location", "spawn", "waypoint", "hallway")
THING_KINDS = ("object", "category", "detection_class")
DETERMINERS = frozenset({"the", "a", "an", "some", "any", "my", "your", "our", "this", "that", "these", "those",
                         "its", "their", "his", "her", "each", "every", "all", "both", "other", "same"})
TWO_PI = 2 * math.pi


@lru_cache(maxsize=1)
def english() -> dict[str, Any]:
    """The tables of ``intent.yaml`` (read once per process)."""
    return load_table(INTENT_FILE)


# --- what the prompt grounds to ----------------------------------------------------------------


class Mention(BaseModel):
    """A vocabulary name the command uses, and how."""

    name: str
    kind: str
    words: str
    role: Literal["place", "destination", "put", "source", "end", "operator", "robot", "back", "object", "grasp",
                  "landmark", "condition"] = "place"
    things: list[str] = Field(default_factory=list)
    """For a place things are put down at: the things the command puts there (empty: anything)."""
    implied: bool = False
    """Put down there because it is brought to a surface ("bring the soda to the desk"), not said."""


class Excluded(BaseModel):
    """Something the command rules out: a place, an object, a skill, or a skill at a place."""

    name: str | None = None
    kind: str | None = None
    skill: str | None = None
    words: str


class Count(BaseModel):
    """How many: of an object (``what``), or of the whole task (``what`` None: 'twice', '3 laps')."""

    n: int | None = Field(description="None: all of them")
    what: str | None = None
    kind: str | None = None
    words: str


class Quantity(BaseModel):
    """A duration (s), a distance (m) or an angle (rad); ``value`` None is a wait of no stated length."""

    dimension: Literal["seconds", "metres", "radians"]
    value: float | None = None
    upper: float | None = None
    words: str


class ConditionWord(BaseModel):
    kind: Literal["condition", "alternative", "loop"]
    words: str


class Intent(BaseModel):
    """What a command grounds to, as far as the reader could read it."""

    prompt: str
    read: bool = True
    reason: str | None = None
    places: list[Mention] = Field(default_factory=list)
    objects: list[Mention] = Field(default_factory=list)
    excluded: list[Excluded] = Field(default_factory=list)
    counts: list[Count] = Field(default_factory=list)
    quantities: list[Quantity] = Field(default_factory=list)
    conditions: list[ConditionWord] = Field(default_factory=list)
    unread: list[str] = Field(default_factory=list)
    """Words that carry meaning (a number, a negation) the reader could not place: not checked."""
    to_operator: bool = False
    """The command brings something to the operator ("bring me", "to me"): it ends in the gripper."""
    corrections: list[tuple[str, str]] = Field(default_factory=list)
    _contract: ContractView | None = PrivateAttr(default=None)

    @property
    def checkable(self) -> bool:
        return bool(self.places or self.objects or self.excluded or self.counts or self.quantities or self.conditions)


class Mismatch(BaseModel):
    """One way the tree does not do what the command asked."""

    rule: Literal["place", "end", "put", "excluded_place", "excluded_object", "excluded_skill", "object", "count",
                  "world_count", "repeat", "duration", "wait", "distance", "angle", "condition", "alternative",
                  "loop", "gripper", "closed"]
    message: str


class IntentReport(BaseModel):
    """The check's verdict on one tree: the loop refuses (graft run, graft eval) or warns (console)."""

    cross_checked: bool
    mismatches: list[Mismatch] = Field(default_factory=list)
    unread: list[str] = Field(default_factory=list)
    reason: str | None = None
    """Why the tree was not cross-checked."""

    @property
    def ok(self) -> bool:
        return not self.mismatches

    def refusal(self) -> str:
        return "the tree does not do what was asked: " + "; ".join(m.message for m in self.mismatches)

    def lines(self) -> list[str]:
        """What the operator reads before Execute: one line per mismatch, and what was not checked."""
        lines = [m.message for m in self.mismatches]
        if not self.cross_checked:
            lines.append(f"the tree was not cross-checked with the command: {self.reason or 'it could not be read'}")
        elif self.unread:
            lines.append("not cross-checked: " + ", ".join(f"'{w}'" for w in self.unread))
        return lines


# --- reading the prompt ----------------------------------------------------------------------------


def _phrases(items: Iterable[str]) -> PhraseSet:
    return PhraseSet(tuple(p.split()) for p in items)


def _match(tokens: list[str], i: int, phrases: PhraseSet | list[tuple[str, ...]]) -> tuple[str, ...] | None:
    if isinstance(phrases, PhraseSet):
        return phrases.match(tokens, i)
    return next((p for p in sorted(phrases, key=len, reverse=True) if tuple(tokens[i : i + len(p)]) == p), None)


def _lemmas(word: str) -> list[str]:
    out = [word]
    for suffix, repl in (("ing", ""), ("ing", "e"), ("ed", ""), ("ed", "e"), ("es", ""), ("s", "")):
        if word.endswith(suffix) and len(word) > len(suffix) + 2:
            stem = word[: -len(suffix)] + repl
            out.append(stem)
            if len(stem) > 3 and stem[-1] == stem[-2]:
                out.append(stem[:-1])
    return out


class _Span:
    __slots__ = ("start", "end", "entities")

    def __init__(self, start: int, end: int, entities: list[Any]) -> None:
        self.start, self.end, self.entities = start, end, entities


class IntentReader:
    """Reads commands for one contract: its vocabulary, aliases and skill verbs."""

    def __init__(self, contract: ContractView) -> None:
        from console.agent.offline.grounding import Grounder
        from console.agent.offline.normalize import Normalizer, language

        self.contract = contract
        vocab = contract.vocabulary
        self.vocab = vocab
        self.kind_of: dict[str, str] = {}
        for kind, names in (("object", vocab.objects), ("category", vocab.categories),
                            ("detection_class", vocab.detection_classes), ("hallway", vocab.hallways),
                            ("spawn", vocab.spawns), ("location", vocab.locations), ("waypoint", vocab.waypoints),
                            ("room", vocab.rooms)):
            for name in names:
                self.kind_of[name] = kind
        # The grounder indexes rooms, locations, spawns, objects and categories; a base's
        # waypoints and detection classes are read as locations and categories, and mapped back.
        grounded = VocabularyView(rooms=vocab.rooms, locations=[*vocab.locations, *vocab.waypoints, *vocab.hallways],
                                  spawns=vocab.spawns, objects=vocab.objects,
                                  categories=[*vocab.categories, *vocab.detection_classes],
                                  spawn_parents=vocab.spawn_parents, location_rooms=vocab.location_rooms,
                                  aliases=vocab.aliases)
        table = english()
        self.words = table
        skill_words = {w for skill in contract.skills.values() for verb in skill.hints.verbs for w in verb.split()}
        own = {w for value in table.values() for w in _flatten_words(value)}
        self.grounder = Grounder(grounded, protected=frozenset(skill_words | own))
        names = set(self.kind_of) | set(vocab.aliases)
        contract_words = {w for name in names for w in re.split(r"[_\s]+", name.lower()) if w} | skill_words
        self.normalizer = Normalizer(contract_words, own_words=own | _language_words())
        self._classify_skills(table)
        p = _phrases
        self.negations = p(table["negations"])
        self.absent = p(table["absent"])
        self.end_markers = p(table["end_markers"])
        self.operator_place = p(table["operator_place"])
        self.operator_wants = p(table["operator_wants"])
        self.robot_place = p(table["robot_place"])
        self.relative = p(table["relative_words"])
        self.not_verbs = p(table["not_verbs"])
        self.put_preps = p(table["placement_prepositions"])
        self.bare_back = p(table["bare_back"])
        self.same_place = p(table["same_place"])
        self.weak_negations = p(table["weak_negations"])
        self.ordinals = p(table["ordinal_references"])
        self.placement_preps = set(table["placement_prepositions"])
        self.not_names = p(table["not_names"])
        self.dest_preps = p(table["destination_prepositions"])
        self.source_preps = p(table["source_prepositions"])
        self.landmark_preps = p(table["landmark_prepositions"])
        self.numbers = {tuple(k.split()): float(v) for k, v in table["numbers"].items()}
        self.number_phrases = sorted(self.numbers, key=len, reverse=True)
        self.article_numbers = set(p(table["article_numbers"]))
        self.repeat_words = {tuple(k.split()): int(v) for k, v in table["repeat_words"].items()}
        self.all_words = p(table["all_words"])
        self.both_words = p(table["both_words"])
        self.conditions = p(table["conditions"])
        # the offline pipeline's idle phrases ("whenever you get a sec", "for a moment") say nothing
        # the tree must do either: one table for both readers
        idle = [i for i in language().get("idle_phrases", []) if not i.startswith("for ") and i != "briefly"]
        self.polite = p([*table["polite_conditions"], *idle])  # "pause briefly" is a wait a base can make
        self.alternatives = p(table["alternatives"])
        self.recurring = set(p(table["recurring_conditions"]))
        self.loops = p(table["loops"])
        self.wait_verbs = p(table["wait_verbs"])
        self.vague = p(table["vague_durations"])
        self.clause_words = set(table["clause_words"])
        self.alone = p(table["leave_alone"])
        self.ends = set(table["sentence_ends"])

    # ------------------------------------------------------------------ the contract's skills

    def _classify_skills(self, table: dict[str, Any]) -> None:
        """Which skills drive, grasp, release, open; which parameters name places and things."""
        self.place_params: dict[str, set[str]] = {}
        self.thing_params: dict[str, set[str]] = {}
        self.nav_skills: set[str] = set()
        self.grasp_skills: set[str] = set()
        self.release_skills: set[str] = set()
        self.open_skills: set[str] = set()
        self.verb_skills: dict[tuple[str, ...], set[str]] = {}
        grasp, release, opening = (set(_phrases(table[k])) for k in ("grasp_verbs", "release_verbs", "open_verbs"))
        for name, skill in self.contract.skills.items():
            verbs = set(_phrases(skill.hints.verbs))
            for verb in verbs:
                self.verb_skills.setdefault(verb, set()).add(name)
            for param, spec in skill.params.items():
                vocab = set(spec.vocabulary)
                if vocab & set(PLACE_KINDS):
                    self.place_params.setdefault(name, set()).add(param)
                    if vocab & {"room", "waypoint"}:
                        self.nav_skills.add(name)
                if vocab & set(THING_KINDS):
                    self.thing_params.setdefault(name, set()).add(param)
            required_thing = any(spec.required and set(spec.vocabulary) & set(THING_KINDS)
                                 for spec in skill.params.values())
            if verbs & grasp and required_thing:
                self.grasp_skills.add(name)
            elif verbs & release and not required_thing:
                self.release_skills.add(name)
            if verbs & opening and name not in self.grasp_skills:
                self.open_skills.add(name)
        self.verb_phrases = sorted(self.verb_skills, key=len, reverse=True)
        self.motion_verbs = {v for v, skills in self.verb_skills.items() if skills & self.nav_skills}

    # ------------------------------------------------------------------ entry point

    def read(self, prompt: str) -> Intent:
        normalized = self.normalizer.normalize(prompt)
        tokens = list(normalized.tokens)
        intent = Intent(prompt=prompt, corrections=list(normalized.corrections))
        intent._contract = self.contract
        masked = self._mask(tokens)
        self._masked = masked
        self._which_one = False
        spans = self._spans(tokens, masked)
        segments = self._segments(tokens)
        covered = {i for span in spans for i in range(span.start, span.end)}
        excluded_spans, absent_spans = self._negations(tokens, spans, segments, intent, masked)
        self._mentions(tokens, spans, segments, excluded_spans, absent_spans, intent)
        self._numbers(tokens, spans, covered, segments, intent, masked)
        if self._which_one:  # "all of them but not the one in the bin": how many is not read
            intent.counts = [c for c in intent.counts if c.n is not None]
        self._conditions(tokens, segments, intent, masked)
        ruled_out = {e.name for e in intent.excluded if e.name is not None and e.skill is None}
        ruled_out |= self._not_needed
        intent.places = [p for p in intent.places if p.name not in ruled_out]  # "... skipping the lab": not a stop
        intent.objects = [o for o in intent.objects if o.name not in ruled_out]
        ordinal = next((i for i in range(len(tokens)) if _match(tokens, i, self.ordinals)), None)
        if ordinal is not None:  # "the last of them", "scratch the second one": which names count is not read
            before = {" ".join(tokens[sp.start:sp.end]) for sp in spans
                      if sp.start < ordinal and segments[sp.start] != segments[ordinal]}
            dropped = [m for m in intent.places + intent.objects if m.words in before and m.role != "robot"]
            intent.places = [m for m in intent.places if m not in dropped]
            intent.objects = [m for m in intent.objects if m not in dropped]
            if dropped:
                intent.unread.append(" ".join(_match(tokens, ordinal, self.ordinals) or ()))
            for place in intent.places:  # nor which of them goes where
                place.things = []
        asked = self._asked_skills(tokens, spans)
        if any(p.role in ("destination", "end", "put") for p in intent.places):
            asked |= self.nav_skills  # a drive is asked for elsewhere: "do not drive anywhere" was local
        if any(p.role == "put" and not p.implied for p in intent.places):
            asked |= self.release_skills
        intent.excluded = [e for e in intent.excluded if not (e.name is None and e.skill in asked)]
        if not intent.checkable:
            intent.read = False
            intent.reason = "nothing in the command grounded to the robot's contract"
        return intent

    # ------------------------------------------------------------------ tokens

    def _mask(self, tokens: list[str]) -> set[int]:
        """Positions inside polite phrases ("if you can") and non-names ("to start"): read as nothing."""
        masked: set[int] = set()
        i = 0
        while i < len(tokens):
            name_like = i > 0 and (tokens[i - 1] in DETERMINERS or tokens[i - 1] == "of")  # "a can of pop out of"
            hit = _match(tokens, i, self.polite) or (None if name_like else _match(tokens, i, self.not_names)) or \
                _match(tokens, i, self.not_verbs)
            if hit:
                masked.update(range(i, i + len(hit)))
                i += len(hit)
            else:
                i += 1
        return masked

    def _spans(self, tokens: list[str], masked: set[int]) -> list[_Span]:
        spans: list[_Span] = []
        i = 0
        while i < len(tokens):
            if i in masked or tokens[i] in self.ends:
                i += 1
                continue
            hit = self.grounder.longest(tokens, i)
            if hit is None:
                i += 1
                continue
            length, entities = hit
            if tokens[i] in DETERMINERS and length == 1:
                i += 1
                continue
            spans.append(_Span(i, i + length, entities))
            i += length
        return spans

    def _room_modifier(self, tokens: list[str], span: _Span, later: list[_Span]) -> bool:
        """A room right in front of a place that stands in it ("the office bin")."""
        entity = self._best(tokens, span)
        nxt = later[0] if later else None
        if entity is None or nxt is None or nxt.start != span.end or entity[0] not in self.vocab.rooms:
            return False
        place = self._best(tokens, nxt)
        return place is not None and self.vocab.location_rooms.get(self.vocab.spawn_parents.get(place[0], place[0])) == entity[0]

    def _in_condition(self, tokens: list[str], span: _Span, segments: list[int]) -> bool:
        """Whether the span stands in a condition's clause ("if there is no *bread*", "unless the
        *soda* is gone", "in case the *butter* is missing")."""
        start = span.start
        while start > 0 and segments[start - 1] == segments[span.start]:
            start -= 1
        before = tokens[start : span.start]
        if _has_pair(tokens[max(0, start - 1) : span.start], ("even", "if")):
            return False  # "even if the bread is there": a concession, nothing to check
        return bool(set(before) & {"if", "unless", "whether"}) or _has_pair(before, ("in", "case"))

    def _segments(self, tokens: list[str]) -> list[int]:
        """Segment number of every token: a new one at punctuation and in front of clause words."""
        out: list[int] = []
        number = 0
        for i, token in enumerate(tokens):
            if token in self.ends:
                number += 1
                out.append(number)
                number += 1
                continue
            if token in self.clause_words and i > 0:
                number += 1
            out.append(number)
        return out

    def _entity(self, span: _Span, want: tuple[str, ...]) -> tuple[str, str] | None:
        """The span's vocabulary name of a wanted class: (name, kind)."""
        for wanted in want:
            for entity in span.entities:
                if self.kind_of.get(entity.name) == wanted:
                    return entity.name, wanted
        return None

    def _best(self, tokens: list[str], span: _Span) -> tuple[str, str] | None:
        """Place or thing, by the word in front ("to the trash" is a place, "grab the trash" a thing)."""
        before = self._word_before(tokens, span.start)
        place_words = {"to", "into", "onto", "in", "at", "from", "towards", "toward", "via", "through", "past", "inside",
                       "visit", "reach"}
        prefer_place = before is not None and before in place_words
        if before in (",", "and", "or"):  # "circle through the kitchen, the office, the closet, trash": still places
            j = span.start - 1
            while j >= max(0, span.start - 12) and tokens[j] not in (".", "!", "?", ";"):
                if tokens[j] in place_words:
                    prefer_place = True
                    break
                if tokens[j] in self.words["grasp_verbs_extra"] or tokens[j] in self.words["release_verbs_extra"]:
                    break
                j -= 1
        order = (PLACE_KINDS + THING_KINDS) if prefer_place else (THING_KINDS + PLACE_KINDS)
        return self._entity(span, order)

    @staticmethod
    def _word_before(tokens: list[str], i: int, skip: frozenset[str] = DETERMINERS) -> str | None:
        j = i - 1
        while j >= 0 and tokens[j] in skip:
            j -= 1
        return tokens[j] if j >= 0 else None

    def _preceded_by(self, tokens: list[str], i: int, phrases: list[tuple[str, ...]], reach: int = 3) -> bool:
        """Is one of ``phrases`` among the few words before ``i`` (determiners skipped)?"""
        j = i
        steps = 0
        while j > 0 and steps < reach:
            j -= 1
            if tokens[j] in self.ends:
                return False
            for phrase in phrases:
                if tuple(tokens[j - len(phrase) + 1 : j + 1]) == phrase:
                    return True
            if tokens[j] not in DETERMINERS:
                steps += 1
        return False

    # ------------------------------------------------------------------ negation

    def _negations(self, tokens: list[str], spans: list[_Span], segments: list[int], intent: Intent,
                   masked: set[int]) -> tuple[set[int], set[int]]:
        """Read every negation: what it excludes. Returns the spans (by start) excluded and absent."""
        table = self.words
        statement = set(table["statement_before_not"])
        cancel = set(table["cancel_negation"])
        idle = set(_phrases(table["vague_negation"]))
        harmless = set(table["idle_negation"])
        conditional = {"if", "unless", "whether", "when", "whenever", "until", "till", "once", "otherwise", "case"}
        by_start = {span.start: span for span in spans}
        self._not_needed: set[str] = set()
        excluded: set[int] = set()
        absent: set[int] = set()
        i = 0
        while i < len(tokens):
            if i in masked:
                i += 1
                continue
            gone = _match(tokens, i, self.absent)
            if gone is not None:
                for span in self._scope(tokens, i + len(gone), spans, segments):
                    absent.add(span.start)
                i += len(gone)
                continue
            weak = _match(tokens, i, self.weak_negations)
            if weak is not None:  # "no need to go to the kitchen": not required, not forbidden either
                for span in self._scope(tokens, i + len(weak), spans, segments):
                    entity = self._best(tokens, span)
                    if entity is not None:
                        self._not_needed.add(entity[0])
                    absent.add(span.start)
                i += len(weak)
                continue
            if tokens[i] == "leave":  # "leave the soda alone", "leave the soda where it is"
                j = i + 1
                while j < len(tokens) and j - i <= 6 and tokens[j] not in self.ends and not _match(tokens, j, self.alone):
                    j += 1
                if j < len(tokens) and _match(tokens, j, self.alone):
                    for span in spans:
                        if i < span.start < j:
                            self._exclude(tokens, span, None, intent, f"leave {' '.join(tokens[span.start:span.end])} alone")
                            excluded.add(span.start)
                    i = j + 1
                    continue
            cue = _match(tokens, i, self.negations)
            if cue is None:
                i += 1
                continue
            start = i + len(cue)
            segment = segments[i]
            before = tokens[i - 1] if i > 0 else ""
            in_condition = any(tokens[k] in conditional for k in range(len(tokens[:i])) if segments[k] == segment)
            clause_before = [tokens[k] for k in range(i) if segments[k] == segment]
            if set(clause_before) & _REASONS and "you" not in clause_before:
                i = start  # "... so my brother can't find them": someone else's doing, nothing to exclude
                continue
            if cue == ("not",) and before in statement or in_condition or (cue == ("without",) and before == "or"):
                i = start
                continue
            if start < len(tokens) and tokens[start] in cancel:
                i = start + 1
                continue
            if start < len(tokens) and (tokens[start] in self.clause_words or any(
                    lemma in harmless for lemma in _lemmas(tokens[start]))):
                i = start  # "not before ...", "without dropping it": nothing the tree could show
                continue
            if tokens[start : start + 2] in (["the", "one"], ["the", "ones"], ["that", "one"]):
                self._which_one = True  # "all the waste, but not the one in the bin": which object, not a place
                i = start + 2
                continue
            scope = self._scope(tokens, start, spans, segments)
            verb = self._verb_at(tokens, start)
            words = " ".join(tokens[i : (scope[-1].end if scope else min(len(tokens), start + 3))])
            after_placing = cue == ("not",) and (i == 0 or tokens[i - 1] in (",", ".", ";", "-", "but")) and any(
                (v := self._verb_at(tokens, k)) is not None and self.verb_skills.get(v[0], set()) & self.release_skills
                for k in range(max(0, i - 12), i))  # "Put the soda on the desk. Not the table(, the desk).": a correction
            placing = bool(self.release_skills) and start < len(tokens) and (
                cue in (("rather", "than"), ("instead", "of"))  # "on the desk instead of the table": not put there
                or cue == ("not",) and (tokens[start] in self.placement_preps or after_placing))
            if scope and placing:  # "put it away in the kitchen, not in the fridge": do not put it there
                for span in scope:
                    entity = self._best(tokens, span)
                    if entity is not None and entity[1] in PLACE_KINDS:
                        for skill in sorted(self.release_skills):
                            intent.excluded.append(Excluded(name=entity[0], kind=entity[1], skill=skill, words=words))
                        excluded.add(span.start)
                    else:
                        self._exclude(tokens, span, verb, intent, words)
                        excluded.add(span.start)
            elif scope and _lap_scoped(tokens, scope[-1].end, segments):
                for span in scope:  # "skip the kitchen on the second lap": one lap, not the whole tour
                    excluded.add(span.start)
            elif scope:
                for n, span in enumerate(scope):
                    if self._room_modifier(tokens, span, scope[n + 1 :]):
                        excluded.add(span.start)  # "not to the office bin": the bin, which is in the office
                        continue
                    self._exclude(tokens, span, verb, intent, words)
                    excluded.add(span.start)
            elif verb is not None and self.verb_skills.get(verb[0]):
                for skill in sorted(self.verb_skills[verb[0]]):
                    intent.excluded.append(Excluded(skill=skill, words=words))
            elif verb is not None and verb[0] in idle or start >= len(tokens) or tokens[start] in self.ends:
                pass
            else:
                intent.unread.append(words)
            i = start
        del by_start
        return excluded, absent

    def _asked_skills(self, tokens: list[str], spans: list[_Span]) -> set[str]:
        """Skills the command asks for outside any negation ("turn in place, do not drive anywhere,
        then head to the lab": driving is asked for later, so the negation is local)."""
        negated: set[int] = set()
        for i in range(len(tokens)):
            cue = _match(tokens, i, self.negations) or _match(tokens, i, self.weak_negations)
            if cue is not None:
                negated.update(range(i, min(len(tokens), i + len(cue) + 4)))
        asked: set[str] = set()
        for i in range(len(tokens)):
            if i in negated:
                continue
            verb = self._verb_at(tokens, i)
            if verb is not None and i + verb[1] < len(tokens):
                rest = tokens[i + verb[1] : i + verb[1] + 4]
                if any(sp.start in range(i + verb[1], i + verb[1] + 4) for sp in spans) or set(rest) & {
                        "to", "into", "onto", "over", "back", "down", "up"}:
                    asked |= self.verb_skills.get(verb[0], set())
        return asked

    def _scope(self, tokens: list[str], start: int, spans: list[_Span], segments: list[int]) -> list[_Span]:
        """The spans a negation reaches: up to the end of its clause; across 'and'/'or' only into a list
        of names ("not the kitchen or the office")."""
        if start >= len(tokens):
            return []
        segment = segments[start] if tokens[start] not in self.ends else -1
        out: list[_Span] = []
        j = start
        while j < len(tokens) and segments[j] == segment:
            if out and tokens[j] in ("for", "with", "to", "from", "in", "on", "at", "into", "onto"):
                break  # "except the pantry for snacks": the negation is over
            if tokens[j] in ("and", "or", "nor"):
                k = j + 1
                while k < len(tokens) and tokens[k] in DETERMINERS:
                    k += 1
                if not any(span.start == k for span in spans):
                    break
            span = next((s for s in spans if s.start == j), None)
            if span is not None:
                out.append(span)
                j = span.end
                continue
            j += 1
        return out

    def _verb_at(self, tokens: list[str], i: int) -> tuple[tuple[str, ...], int] | None:
        """The contract verb at ``i`` (inflected or split: "opening", "put it down"): (phrase, length)."""
        if i >= len(tokens) or (i > 0 and tokens[i - 1] in ("the", "a", "an", "every", "each", "all", "these", "those")):
            return None  # "all the places": a noun
        for phrase in self.verb_phrases:
            first = phrase[0]
            if tokens[i] != first and first not in _lemmas(tokens[i]):
                continue
            if len(phrase) == 1:
                return phrase, 1
            rest = list(phrase[1:])
            k = i + 1
            if k < len(tokens) and tokens[k] in ("it", "them", "him", "her", "this", "that", "anything", "something"):
                k += 1
            if tokens[k : k + len(rest)] == rest or tokens[i + 1 : i + 1 + len(rest)] == rest:
                return phrase, k + len(rest) - i
        for lemma in _lemmas(tokens[i]):
            if lemma in self.words["vague_negation"]:
                return (lemma,), 1
        return None

    def _exclude(self, tokens: list[str], span: _Span, verb: tuple[tuple[str, ...], int] | None, intent: Intent,
                 words: str) -> None:
        entity = self._best(tokens, span)
        if entity is None:
            return
        name, kind = entity
        skills = self.verb_skills.get(verb[0], set()) if verb else set()
        if kind in PLACE_KINDS and words.split()[:1] in (["anywhere"], ["everywhere"], ["anyplace"], ["somewhere"]) \
                and self.release_skills and self._puts_before(tokens, span.start):
            skills = set(self.release_skills)  # "put the bread somewhere in the kitchen, anywhere but the pantry":
            # not put down there (it may still be fetched from there)
        if kind in PLACE_KINDS and skills and not (skills & self.nav_skills):
            for skill in sorted(skills):  # "do not open the fridge": that skill there, not the place
                intent.excluded.append(Excluded(name=name, kind=kind, skill=skill, words=words))
            return
        intent.excluded.append(Excluded(name=name, kind=kind, words=words))

    def _puts_before(self, tokens: list[str], i: int) -> bool:
        """Whether a verb that puts things down comes before ``tokens[i]`` in its sentence."""
        verbs = set(self.words["release_verbs_extra"]) | {v for v, sk in self.verb_skills.items() if len(v) == 1
                                                         for v in [v[0]] if sk & self.release_skills}
        j = i - 1
        while j >= 0 and tokens[j] not in (".", "!", "?", ";"):
            if tokens[j] in verbs:
                return True
            j -= 1
        return False

    # ------------------------------------------------------------------ places and things

    def _mentions(self, tokens: list[str], spans: list[_Span], segments: list[int], excluded: set[int],
                  absent: set[int], intent: Intent) -> None:
        text_segments: dict[int, list[int]] = {}
        for i, seg in enumerate(segments):
            text_segments.setdefault(seg, []).append(i)
        operator: Mention | None = None
        self._prev_place = -1
        """Where the last place of the segment so far starts (what is put there comes after it)."""
        things: list[tuple[int, Mention]] = []  # objects by position: what "it" and "them" may be
        places: list[tuple[int, Mention]] = []
        for span in spans:
            if span.start in excluded:
                continue
            entity = self._best(tokens, span)
            if entity is None:
                continue
            name, kind = entity
            words = " ".join(tokens[span.start : span.end])
            if kind in THING_KINDS and self._in_condition(tokens, span, segments) \
                    and not (_told_placing(tokens[span.end : span.end + 1]) and tokens[span.end + 1 : span.end + 2]
                             in (["a"], ["an"], ["the"], ["their"], ["his"], ["her"], ["my"], ["some"])):
                # not "whether *someone* left a bag" (who did it, not what is looked for), but "no butter
                # left" is a condition on butter
                # "if the bread is gone, ...", "if there is no soda, ...": the tree has to look for it
                intent.objects.append(Mention(name=name, kind=kind, words=words, role="condition"))
                if span.start not in absent:
                    things.append((span.start, intent.objects[-1]))
                continue
            if span.start in absent:
                continue
            if kind in THING_KINDS:
                told = [tokens[k] for k in range(max(0, span.start - 5), span.start) if segments[k] == segments[span.start]]
                landmark = (any(w in _TELLERS and set(told[n + 1 :]) & _DONE_ALREADY for n, w in enumerate(told))
                            # "I already took the soda out myself": what was done, not what to do
                            or self._preceded_by(tokens, span.start, self.landmark_preps, reach=1)
                            or self._preceded_by(tokens, span.start, self.relative, reach=1)  # "wherever the bread is"
                            or self._subject(tokens, span))  # "the bread is stale": a statement about it
                role = "landmark" if landmark else "grasp" if self._governed_by(tokens, span, segments, "grasp") else "object"
                mention = Mention(name=name, kind=kind, words=words, role=role)
                intent.objects.append(mention)
                if role != "landmark":
                    things.append((span.start, mention))
                continue
            if self._describes(tokens, span, spans):  # "the chair near the lab", "the bin that is in the trash room"
                continue
            if self._preceded_by(tokens, span.start, self.operator_place, reach=2):
                operator = Mention(name=name, kind=kind, words=words, role="operator")
                continue
            self._prev_place = max((st for st, _ in places if segments[st] == segments[span.start]), default=-1)
            mention = self._place_role(tokens, span.start, name, kind, words, segments, text_segments, things)
            places.append((span.start, mention))
        for n in range(len(places) - 1):  # "put everything in the fridge on the table": from the first, onto the second
            (s1, m1), (s2, m2) = places[n], places[n + 1]
            if m1.role == m2.role == "put" and segments[s1] == segments[s2] and m1.name != m2.name \
                    and m1.kind == m2.kind == "location" and not any(s1 < pos < s2 for pos, _ in things):
                places[n] = (s1, m1.model_copy(update={"role": "source", "things": []}))
                places[n + 1] = (s2, m2.model_copy(update={"things": m2.things or m1.things}))
        taken = -1
        for i in range(len(tokens)):  # "... then bring the snacks to the same place"
            same = _match(tokens, i, self.same_place) if i > taken else None
            earlier = [m for start, m in places if start < i]
            if same is not None:
                taken = i + len(same) - 1
            if same is not None and earlier:
                last = earlier[-1]
                places.append((i, self._place_role(tokens, i, last.name, last.kind, " ".join(same), segments,
                                                   text_segments, things)))
        taken_back = _taken_back_at(tokens)
        if taken_back is not None:  # "put it in the pantry... no, in the fridge": the pantry no longer counts
            later = {m.role for start, m in places if start > taken_back}
            places = [(start, m) for start, m in places
                      if start > taken_back or m.role not in later | {"put", "destination", "end"}]
            before = [m for start, m in things if start < taken_back]
            if before and any(taken_back < start <= taken_back + 4 for start, _ in things):
                intent.objects = [o for o in intent.objects if o is not before[-1]]  # "the soda, I mean the bread"
        intent.places.extend(m for _, m in sorted(places, key=lambda pair: pair[0]))
        wants = any(self._wants_at(tokens, i, segments) for i in range(len(tokens)))
        intent.to_operator = wants
        if operator is not None and wants:
            intent.places.append(operator.model_copy(update={"role": "destination"}))
        for i in range(len(tokens)):
            hit = _match(tokens, i, self.robot_place)
            if hit:
                intent.places.append(Mention(name="", kind="robot", words=" ".join(hit), role="robot"))
                continue
            back = _match(tokens, i, self.bare_back)
            if back is not None:  # "the vending machine and back", "then come back": a round trip
                nxt = tokens[i + len(back)] if i + len(back) < len(tokens) else "."
                sentence = self._sentence(tokens, i)
                if (nxt in self.ends or nxt in self.clause_words or nxt in self.words["back_followers"]) and not (
                        set(sentence) & {"from"}) and self._word_before(tokens, i, frozenset()) not in self.words[
                            "back_not_after"]:
                    intent.places.append(Mention(name="", kind="robot", words=" ".join(back), role="back"))

    def _wants_at(self, tokens: list[str], i: int, segments: list[int]) -> bool:
        """Whether the operator asks for the thing at ``tokens[i]`` ("bring me", "to me"). "For me" counts
        only after a verb that fetches ("get the soda for me"), not as a courtesy ("swap them round for me")."""
        hit = _match(tokens, i, self.operator_wants)
        if not hit:
            return False
        if tuple(hit) != ("for", "me"):
            return True
        verbs = set(self.words["grasp_verbs_extra"]) | set(self.words["release_verbs_extra"]) | set(self.words["fetch_verbs"])
        j = i - 1
        while j >= 0 and segments[j] == segments[i] and tokens[j] not in verbs:
            j -= 1
        return j >= 0 and segments[j] == segments[i] and tokens[j] in self.words["fetch_verbs"]

    def _place_role(self, tokens: list[str], start: int, name: str, kind: str, words: str, segments: list[int],
                    text_segments: dict[int, list[int]], things: list[tuple[int, Mention]]) -> Mention:
        """How a place is used: the last stop, where something is put down (and what), a
        destination, a source, or a place the command names."""
        probe = _Span(start, start + 1, [])
        seg_tokens = [i for i in text_segments.get(segments[start], []) if i < start]
        if self._end_marker_in(tokens, seg_tokens):
            return Mention(name=name, kind=kind, words=words, role="end")
        before = [tokens[i] for i in seg_tokens]
        later = [tokens[i] for i in text_segments.get(segments[start], []) if i > start]
        lead = start - 1
        while lead > 0 and tokens[lead] in ("the", "a", "an", "my", "your", "our", "this", "that"):
            lead -= 1
        if lead >= 0 and tokens[lead] in ("in", "on", "at") and set(later) & {"into", "onto", "to"} \
                and (any(pos < start for pos, _ in things) or before[-3:-1] in (["that", "is"], ["which", "is"])):
            return Mention(name=name, kind=kind, words=words, role="source")  # "the waste in the bin into the dumpster"
        if any(w in _TELLERS and _told_placing(before[k + 1 : k + 4]) for k, w in enumerate(before)):
            return Mention(name=name, kind=kind, words=words, role="source")  # "maybe I put it in the fridge"
        said = bool(self.release_skills) and self._preceded_by(tokens, start, self.put_preps, reach=1) and \
            self._governed_by(tokens, probe, segments, "release")
        carried = any(pos < start and segments[pos] == segments[start] for pos, _ in things) or bool(
            {tokens[i] for i in seg_tokens} & {"it", "them"})  # something is brought along, not "move to the fridge"
        implied = bool(self.release_skills) and not said and carried and kind in ("location", "spawn") and \
            self._preceded_by(tokens, start, self.dest_preps, reach=1) and self._governed_by(tokens, probe, segments, "grasp")
        if said or implied:  # "put it on the desk": something is put down there, and which things
            after = self._prev_place  # "the soda to the table and the butter to the desk"
            mine = [m.name for pos, m in things if after < pos < start and segments[pos] == segments[start]] or [
                m.name for pos, m in things if pos < start and segments[pos] == segments[start]]
            seg_words = [tokens[i] for i in seg_tokens]
            if not mine and set(seg_words) & {"it", "them"}:  # "put it on the desk": the thing said last
                before = [m.name for pos, m in things if pos < start]
                mine = before[-1:]
            return Mention(name=name, kind=kind, words=words, role="put", things=list(dict.fromkeys(mine)),
                           implied=implied)
        if self._preceded_by(tokens, start, self.dest_preps) or self._word_before(tokens, start) in ("back", "visit", "reach"):
            return Mention(name=name, kind=kind, words=words, role="destination")
        if self._preceded_by(tokens, start, self.source_preps, reach=2):
            return Mention(name=name, kind=kind, words=words, role="source")
        return Mention(name=name, kind=kind, words=words, role="place")

    def _sentence(self, tokens: list[str], i: int) -> list[str]:
        start = i
        while start > 0 and tokens[start - 1] not in (".", "!", "?", ";"):
            start -= 1
        end = i
        while end < len(tokens) and tokens[end] not in (".", "!", "?", ";"):
            end += 1
        return tokens[start:end]

    def _governed_by(self, tokens: list[str], span: _Span, segments: list[int], what: str) -> bool:
        """Is the nearest verb before the mention, in its clause, one that grasps ("bring the soda")
        or puts down ("leave it on the desk")? Conditions ("if there is soda") never are."""
        skills = self.grasp_skills if what == "grasp" else self.release_skills
        extra = self.words["grasp_verbs_extra" if what == "grasp" else "release_verbs_extra"]
        if not skills:
            return False
        segment = segments[span.start]
        j = span.start - 1
        while j >= 0 and segments[j] == segment:
            if tokens[j] in ("if", "whether", "unless", "until", "when", "whenever") or j in self._masked:
                return False
            verb = self._verb_at(tokens, j)
            noun = j > 0 and tokens[j - 1] in ("the", "a", "an", "every", "each", "all", "these", "those")
            english = not noun and any(lemma in extra for lemma in _lemmas(tokens[j]))
            if verb is not None and self.verb_skills.get(verb[0]):
                return bool(self.verb_skills[verb[0]] & skills) or english  # "move the snacks": not a drive
            if english:
                return True
            j -= 1
        return False

    def _subject(self, tokens: list[str], span: _Span) -> bool:
        """Is the mention the subject of a statement ("the butter is on the table", "somebody has
        lost a bag")? Then it says how the world is, not what to handle."""
        nxt = tokens[span.end] if span.end < len(tokens) else ""
        before = self._word_before(tokens, span.start)
        starts = before is None or before in self.ends or before in self.clause_words or before in ("and",)
        return starts and nxt in self.words["statement_verbs"]

    def _describes(self, tokens: list[str], span: _Span, spans: list[_Span]) -> bool:
        """A place that only describes something else: after a landmark preposition that follows a
        thing ("the chair near the lab entrance"), or a location said to be in a room it is not in
        ("the bin that is in the trash room": a description, not the name)."""
        if self._preceded_by(tokens, span.start, self.landmark_preps, reach=1):
            j = span.start - 1
            while j >= 0 and tokens[j] in DETERMINERS:
                j -= 1
            j -= max((len(p) for p in self.landmark_preps if tuple(tokens[j - len(p) + 1 : j + 1]) == p), default=1)
            owner = next((sp for sp in spans if sp.end == j + 1), None)
            if owner is not None and self._entity(owner, THING_KINDS) is not None:
                return True
        name = self._best(tokens, span)
        if name is None or name[1] not in ("location", "spawn"):
            return False
        k = span.end
        while k < len(tokens) and k - span.end < 4 and tokens[k] in ("that", "which", "is", "in", "the", "inside", "over"):
            k += 1
        room_span = next((sp for sp in spans if sp.start == k and k > span.end and "in" in tokens[span.end:k]), None)
        room = self._entity(room_span, ("room",)) if room_span is not None else None
        parent = self.vocab.spawn_parents.get(name[0], name[0])
        return room is not None and self.vocab.location_rooms.get(parent) not in (None, room[0])

    def _end_marker_in(self, tokens: list[str], positions: list[int]) -> bool:
        not_before = set(self.words["end_marker_not_before"])
        for i in positions:
            hit = _match(tokens, i, self.end_markers)
            if hit and (i + len(hit) >= len(tokens) or tokens[i + len(hit)] not in not_before):
                return True
        return False

    # ------------------------------------------------------------------ numbers

    def _number_at(self, tokens: list[str], i: int) -> tuple[float, int, bool] | None:
        """(value, length, is an article such as 'a') of the number at ``i``."""
        token = tokens[i]
        if re.fullmatch(r"\d+(?:\.\d+)?", token):
            return float(token), 1, False
        for phrase in self.number_phrases:
            if tuple(tokens[i : i + len(phrase)]) == phrase:
                value, length = self.numbers[phrase], len(phrase)
                if value >= 20 and i + length < len(tokens):  # "twenty five"
                    unit = self.numbers.get((tokens[i + length],))
                    if unit is not None and 1 <= unit < 10:
                        value, length = value + unit, length + 1
                return value, length, phrase in self.article_numbers
        return None

    def _numbers(self, tokens: list[str], spans: list[_Span], covered: set[int], segments: list[int],
                 intent: Intent, masked: set[int]) -> None:
        table = self.words
        seconds, metres = table["seconds"], table["metres"]
        degrees = set(table["degrees"])
        repeat_nouns = set(table["repeat_nouns"])
        fillers = set(table["count_fillers"]) | DETERMINERS
        span_at = {span.start: span for span in spans}
        i = 0
        while i < len(tokens):
            if i in covered or i in masked:
                i += 1
                continue
            vague = _match(tokens, i, self.vague)
            if vague is not None:
                seg = segments[i]
                waits = any(_match(tokens, k, self.wait_verbs) for k in range(i) if segments[k] == seg)
                if waits:
                    intent.quantities.append(Quantity(dimension="seconds", words=" ".join(tokens[i : i + len(vague)])))
                    i += len(vague)
                    continue
            hit = _match(tokens, i, list(self.repeat_words))
            if hit is not None:
                intent.counts.append(Count(n=self.repeat_words[hit], words=" ".join(hit)))
                i += len(hit)
                continue
            quantifier = _match(tokens, i, self.all_words) or _match(tokens, i, self.both_words)
            if quantifier is not None:
                j = i + len(quantifier)
                while j < len(tokens) and tokens[j] in fillers and j not in span_at:
                    j += 1
                span = span_at.get(j)
                thing = self._entity(span, ("object", "category")) if span is not None else None
                is_both = quantifier in self.both_words
                if thing is not None and not (is_both and span.end < len(tokens) and tokens[span.end] == "and"):
                    intent.counts.append(Count(n=2 if is_both else None, what=thing[0], kind=thing[1],
                                               words=" ".join(tokens[i : span.end])))
                i = j if thing is None else span.end
                continue
            number = self._number_at(tokens, i)
            if number is None:
                i += 1
                continue
            value, length, article = number
            j = i + length
            unit = tokens[j] if j < len(tokens) else ""
            words = " ".join(tokens[i : j + 1])
            follows_name = j + 1 < len(tokens) and (j + 1) in span_at and unit in ("second",)
            if unit in seconds and not follows_name:
                total, end = value * seconds[unit], j + 1
                if tokens[end : end + 3] == ["and", "a", "half"]:
                    total, end = total + 0.5 * seconds[unit], end + 3
                while end < len(tokens):  # "1 minute 30 seconds", "a minute and 20 seconds"
                    k = end + 1 if tokens[end] == "and" else end
                    more = self._number_at(tokens, k) if k < len(tokens) else None
                    if more is None or k + more[1] >= len(tokens) or tokens[k + more[1]] not in seconds:
                        break
                    total, end = total + more[0] * seconds[tokens[k + more[1]]], k + more[1] + 1
                upper = None
                if i >= 2 and tokens[i - 1] in ("to", "or", "-"):
                    pass
                low = self._range_low(tokens, i)
                if low is not None:
                    upper, total = total, low * seconds[unit]
                intent.quantities.append(Quantity(dimension="seconds", value=total, upper=upper,
                                                  words=" ".join(tokens[i:end])))
                i = end
                continue
            if unit in metres:
                intent.quantities.append(Quantity(dimension="metres", value=value * metres[unit], words=words))
                i = j + 1
                continue
            if unit in degrees:
                intent.quantities.append(Quantity(dimension="radians", value=math.radians(value), words=words))
                i = j + 1
                continue
            noun = j if unit in repeat_nouns else j + 1 if j + 1 < len(tokens) and tokens[j + 1] in repeat_nouns else None
            if noun is not None and value >= 2 and value == int(value):  # "3 laps", "three failed tries"
                intent.counts.append(Count(n=int(value), words=" ".join(tokens[i : noun + 1])))
                i = noun + 1
                continue
            k = j
            while k < len(tokens) and tokens[k] in fillers and k not in span_at:
                k += 1
            span = span_at.get(k)
            thing = self._entity(span, ("object", "category")) if span is not None else None
            if thing is not None and not article and value >= 2 and value == int(value):
                stated = i >= 2 and tokens[i - 1] in ("are", "were", "is") and tokens[i - 2] in ("there", "here")
                if not stated:  # "there are two bits of trash" says how the world is
                    intent.counts.append(Count(n=int(value), what=thing[0], kind=thing[1],
                                               words=" ".join(tokens[i:span.end])))
                i = span.end
                continue
            if not article and value >= 2 and not self._range_next(tokens, j):
                after = tokens[j] if j < len(tokens) and tokens[j] not in self.ends else ""
                intent.unread.append(" ".join(tokens[i:j] + ([after] if after else [])))
            i = j

    def _range_low(self, tokens: list[str], i: int) -> float | None:
        """In "10 to 20 seconds", at '20': 10."""
        if i >= 2 and tokens[i - 1] in ("to", "or", "-"):
            low = self._number_at(tokens, i - 2)
            if low is not None and not low[2]:
                return low[0]
        return None

    def _range_next(self, tokens: list[str], j: int) -> bool:
        return j + 1 < len(tokens) and tokens[j] in ("to", "or", "-") and self._number_at(tokens, j + 1) is not None

    # ------------------------------------------------------------------ conditions

    def _conditions(self, tokens: list[str], segments: list[int], intent: Intent, masked: set[int]) -> None:
        not_after = set(_phrases(self.words["condition_not_after"]))
        i = 0
        while i < len(tokens):
            if i in masked:
                i += 1
                continue
            alternative = _match(tokens, i, self.alternatives)
            if alternative == ("if", "not") and i + 2 < len(tokens) and tokens[i + 2] not in self.ends and \
                    tokens[i + 2] not in self.words["if_not_else"]:
                alternative = None  # "if not already open, open it" is a condition, not an else-branch
                intent.conditions.append(ConditionWord(kind="condition", words="if not"))
                i += 2
                continue
            if alternative is not None and not (alternative == ("else",) and i > 0 and tokens[i - 1] in _ELSE_NOUNS):
                intent.conditions.append(ConditionWord(kind="alternative", words=" ".join(alternative)))
                i += len(alternative)
                continue
            loop = _match(tokens, i, self.loops)
            if loop is not None:
                intent.conditions.append(ConditionWord(kind="loop", words=" ".join(loop)))
                i += len(loop)
                continue
            condition = _match(tokens, i, self.conditions)
            if condition is not None:
                after = tuple(tokens[i + len(condition) : i + len(condition) + 2])
                concession = i > 0 and tokens[i - 1] == "even"  # "keep driving even if somebody is around"
                if condition == ("whether",) or after in not_after or concession:
                    i += len(condition)
                    continue
                intent.conditions.append(ConditionWord(kind="condition", words=" ".join(condition)))
                if condition in self.recurring:  # "whenever someone comes by": again and again
                    intent.conditions.append(ConditionWord(kind="loop", words=" ".join(condition)))
                i += len(condition)
                continue
            i += 1


_ELSE_NOUNS = frozenset({"somewhere", "anywhere", "anything", "something", "nothing", "everything", "someone",
                         "anyone", "nowhere", "everywhere", "what", "who", "where", "everyone", "nobody",
                         "somebody", "anybody", "no", "one"})


_DONE_ALREADY = frozenset(english()["done_already"])
_TELLERS = frozenset(english()["tellers"])
_PUT_PAST = frozenset(english()["put_past"])
"""A subject and a past placing verb ("I left it on the desk") tell where a thing is, not where it goes."""
_TAKE_BACK = _phrases(english()["take_back"])
_INTERJECTED = frozenset(english()["take_back_interjections"])
_REASONS = frozenset(english()["reason_words"])


def _taken_back_at(tokens: list[str]) -> int | None:
    """Where the operator takes back what they just said ("no wait", "..., no, in the fridge",
    "I mean"): the token index, or None."""
    for i in range(len(tokens)):
        if any(tuple(tokens[i : i + len(p)]) == p for p in _TAKE_BACK):
            return i
        if i > 0 and tokens[i - 1] in (".", "!", "?", ";") and any(
                tokens[k : k + 2] == [",", "not"] for k in range(i + 1, min(i + 5, len(tokens)))):
            return i  # "... in the bin. The big bin, not the little one.": which one was meant
        if (i == 0 or tokens[i - 1] in (",", ".", "!", "?", ";")) and tokens[i] in _INTERJECTED \
                and i + 1 < len(tokens) and tokens[i + 1] == "," and i > 0:
            return i
    return None


_LAP_ORDINALS = frozenset(english()["lap_ordinals"])
_LAP_NOUNS = frozenset(english()["lap_nouns"])


def _lap_scoped(tokens: list[str], end: int, segments: list[int]) -> bool:
    """Whether what follows an exclusion limits it to one lap ("... the second time", "on the last round")."""
    tail = [t for i, t in enumerate(tokens[end : end + 5], start=end) if segments[i] == segments[end - 1]]
    return any(a in _LAP_ORDINALS and b in _LAP_NOUNS for a, b in zip(tail, tail[1:]))


def _told_placing(words: list[str]) -> bool:
    """After a subject: a past placing verb, with at most auxiliaries and hedges in between."""
    for word in words:
        if word in _PUT_PAST:
            return True
        if word not in {"might", "may", "must", "have", "had", "probably", "maybe", "think", "already", "just",
                        "accidentally", "perhaps", "guess", "believe"}:
            return False
    return False


def _has_pair(tokens: list[str], pair: tuple[str, str]) -> bool:
    return any(tuple(tokens[i : i + 2]) == pair for i in range(len(tokens) - 1))


def _flatten_words(value: Any) -> Iterator[str]:
    if isinstance(value, str):
        yield from (w for w in value.split() if w.isalpha())
    elif isinstance(value, dict):
        for key in value:
            yield from _flatten_words(str(key))
    elif isinstance(value, list):
        for item in value:
            yield from _flatten_words(item)


def _language_words() -> set[str]:
    """The pipeline's own English (language.yaml), known to the normalizer as words, not typos."""
    try:
        from console.agent.offline.normalize import language

        return set(_flatten_words(language()))
    except Exception:  # noqa: BLE001 - the shared table is being rewritten; our own words suffice
        return set()


_READERS: dict[int, tuple[ContractView, IntentReader]] = {}


def reader_for(contract: ContractView) -> IntentReader:
    """One reader per contract (building the grounder's index is the costly part)."""
    cached = _READERS.get(id(contract))
    if cached is not None and cached[0] is contract:
        return cached[1]
    reader = IntentReader(contract)
    if len(_READERS) > 8:
        _READERS.clear()
    _READERS[id(contract)] = (contract, reader)
    return reader


def read_intent(prompt: str, contract: ContractView) -> Intent:
    """What ``prompt`` grounds to in ``contract``. Never raises: an unreadable prompt is ``read=False``."""
    try:
        return reader_for(contract).read(prompt)
    except Exception as exc:  # noqa: BLE001 - a reader bug must not refuse a tree; it is reported
        return Intent(prompt=prompt, read=False, reason=f"the command could not be read ({type(exc).__name__}: {exc})")


# --- checking a tree ---------------------------------------------------------------------------------


def parse_tree(tree: Any) -> Tree | None:
    """A tree as the robot or a synthesizer gives it: IR, a JSON dict or text, or BT.CPP XML text."""
    if isinstance(tree, Tree):
        return tree
    if isinstance(tree, str):
        text = tree.strip()
        if text.startswith("<"):
            parsed, _ = btcpp_xml.parse(text)
            return parsed
        try:
            tree = json.loads(text)
        except json.JSONDecodeError:
            return None
    if isinstance(tree, dict):
        parsed, _ = json_spec.parse(tree)
        return parsed
    return None


def _literal(param: Param) -> Any:
    if param.source == "literal":
        return param.value
    return param.default if param.has_default else None


def _number(value: Any) -> float | None:
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            return None
    return None


def _op(node: Node) -> str:
    return node.operator.lower()


def _is_fallback(node: Node) -> bool:
    op = _op(node)
    return isinstance(node, Composite) and ("fallback" in op or "selector" in op or op.startswith("ifthen")
                                            or op.startswith("whiledo") or op.startswith("switch"))


_REPEAT_FIELDS = ("num_success", "num_cycles")
_RETRY_FIELDS = ("num_failures", "num_attempts")


class _Facts:
    """What a tree does, read once: its steps, places, things, numbers and constructs."""

    def __init__(self, tree: Tree, reader: IntentReader, world: dict[str, Any] | None) -> None:
        self.tree, self.reader, self.world = tree, reader, world or {}
        self.actions = tree.actions()
        self.nav_targets: list[str] = []
        self.place_literals: list[str] = []
        self.thing_literals: list[str] = []
        self.numbers: list[float] = []
        self.time_numbers: list[float] = []
        self.sums: dict[str, float] = {}
        self.nav_from_blackboard = any(
            node.skill in reader.nav_skills and any(p.source == "blackboard" for k, p in node.params.items()
                                                    if k in reader.place_params.get(node.skill, set()))
            for node in tree.walk() if isinstance(node, Action))
        for node in tree.walk():
            fields = getattr(node, "fields", {}) or {}
            for key, value in fields.items():
                number = _number(value)
                if number is not None:
                    self.numbers.append(number)
                    if _timey(key):
                        self.time_numbers.append(number)
            if not isinstance(node, Action):
                if isinstance(node, Condition):
                    number = _number(node.value)
                    if number is not None:
                        self.numbers.append(number)
                continue
            for key, param in node.params.items():
                value = _literal(param)
                number = _number(value) if not isinstance(value, str) or re.fullmatch(r"-?\d+(\.\d+)?", value) else None
                if number is not None:
                    self.numbers.append(number)
                    self.sums[f"{node.skill}.{key}"] = self.sums.get(f"{node.skill}.{key}", 0.0) + abs(number)
                    if _timey(key):
                        self.time_numbers.append(number)
                if not isinstance(value, str):
                    continue
                if key in reader.place_params.get(node.skill, set()):
                    self.place_literals.append(value)
                    if node.skill in reader.nav_skills:
                        self.nav_targets.append(value)
                if key in reader.thing_params.get(node.skill, set()):
                    self.thing_literals.append(value)
        self.objects: dict[str, dict[str, Any]] = {k: v for k, v in (self.world.get("objects") or {}).items()
                                                    if isinstance(v, dict)}

    # -- relations of names

    def parent(self, name: str) -> str:
        return self.reader.vocab.spawn_parents.get(name, name)

    def room_of(self, name: str) -> str | None:
        return self.reader.vocab.location_rooms.get(self.parent(name))

    def same_place(self, a: str, b: str) -> bool:
        return a == b or self.parent(a) == b or self.parent(b) == a or (self.parent(a) == self.parent(b) != a)

    def covers(self, literal: str, named: str, kind: str, rooms: bool = True) -> bool:
        """Does a step's place ``literal`` reach the named place?"""
        if self.same_place(literal, named):
            return True
        return rooms and kind == "room" and self.room_of(literal) == named

    def category(self, name: str) -> str | None:
        obj = self.objects.get(name)
        if obj is not None:
            return obj.get("category")
        match = re.fullmatch(r"(.+?)[_-]?\d+", name)
        return match.group(1) if match else None

    def same_thing(self, literal: str, named: str) -> bool:
        return literal == named or self.category(literal) == named or self.category(named) == literal

    def here(self) -> str | None:
        return self.world.get("robot_location") or self.world.get("robot_room")


def _timey(key: str) -> bool:
    key = key.lower()
    return any(w in key for w in ("sec", "msec", "duration", "timeout", "delay", "time", "wait"))


def check_intent(intent: Intent, tree: Any, world_state: dict[str, Any] | None,
                 contract: ContractView | None = None) -> list[Mismatch]:
    """Every way ``tree`` does not do what ``intent`` asked, given the world now; empty when it does.

    ``contract`` defaults to the one the intent was read with (its skills say which steps drive,
    grasp, release and open, and which parameters name places and things)."""
    parsed = parse_tree(tree)
    contract = contract or intent._contract
    if parsed is None or contract is None or not intent.read:
        return []
    reader = reader_for(contract)
    world = world_state.get("world", world_state) if isinstance(world_state, dict) else None
    facts = _Facts(parsed, reader, world)
    out: list[Mismatch] = []
    _check_places(intent, facts, out)
    _check_exclusions(intent, facts, out)
    _check_objects(intent, facts, out)
    _check_counts(intent, facts, out)
    _check_quantities(intent, facts, out)
    _check_conditions(intent, facts, out)
    _check_flow(intent, facts, out)
    seen: set[str] = set()
    return [m for m in out if not (m.message in seen or seen.add(m.message))]


def _label(name: str) -> str:
    return f"'{name}'"


def _named(name: str, words: str) -> str:
    """'pantry', or 'table' ('the dining table') when the operator said it otherwise."""
    return _label(name) if words.replace(" ", "_") == name else f"{_label(name)} ('{words}')"


def _check_places(intent: Intent, facts: _Facts, out: list[Mismatch]) -> None:
    here = facts.here()
    moves = bool(facts.nav_targets)
    for place in intent.places:
        if place.role == "back":
            targets = facts.nav_targets
            if not moves or facts.nav_from_blackboard or len(set(targets)) < len(targets) or (
                    here is not None and any(facts.covers(t, here, facts.reader.kind_of.get(here, "")) for t in targets)):
                continue
            out.append(Mismatch(rule="place", message=f"the command says '{place.words}', but the tree never comes "
                                                      f"back from {_label(targets[-1])}"))
            continue
        if place.role == "robot":
            if here is None or facts.nav_from_blackboard:
                continue  # a drive to a remembered place ({start}) may well be the way back
            if moves and not any(facts.covers(t, here, facts.reader.kind_of.get(here, "")) for t in facts.nav_targets):
                out.append(Mismatch(rule="place", message=f"the command says '{place.words}' ({here}), but the tree "
                                                          f"drives away and never comes back"))
            continue
        reached = any(facts.covers(lit, place.name, place.kind) for lit in facts.place_literals)
        if not reached:
            at_start = here is not None and facts.covers(here, place.name, place.kind)
            if at_start and (place.role in ("source", "place") or not moves):
                continue  # the robot is there already
            out.append(Mismatch(rule="place", message=f"the command names {_named(place.name, place.words)}, "
                                                      f"but the tree never goes there"))
    ends = [p for p in intent.places if p.role == "end"]
    if ends and facts.nav_targets:
        last, final = ends[-1], facts.nav_targets[-1]
        if not facts.covers(final, last.name, last.kind):
            out.append(Mismatch(rule="end", message=f"the command ends at {_named(last.name, last.words)}, but "
                                                    f"the tree's last stop is {_label(final)}"))


def _check_exclusions(intent: Intent, facts: _Facts, out: list[Mismatch]) -> None:
    reader = facts.reader
    for item in intent.excluded:
        if item.name is None and item.skill is not None:
            steps = [a for a in facts.actions if a.skill == item.skill]
            if steps:
                out.append(Mismatch(rule="excluded_skill", message=f"the command says '{item.words}', but the tree "
                                                                   f"has a {item.skill} step"))
        elif item.skill is not None:
            continue  # a skill at a place: read by the flow
        elif item.kind in PLACE_KINDS:
            if any(facts.covers(lit, item.name, item.kind) for lit in facts.place_literals):
                out.append(Mismatch(rule="excluded_place", message=f"the command excludes {_label(item.name)} "
                                                                   f"('{item.words}'), but the tree goes there"))
        elif item.kind in ("object", "category"):
            for action in facts.actions:
                if action.skill not in reader.grasp_skills:
                    continue
                if any(facts.same_thing(str(_literal(p)), item.name) for k, p in action.params.items()
                       if k in reader.thing_params.get(action.skill, set()) and isinstance(_literal(p), str)):
                    out.append(Mismatch(rule="excluded_object", message=f"the command excludes {_label(item.name)} "
                                                                        f"('{item.words}'), but the tree picks it up"))
                    break


def _check_objects(intent: Intent, facts: _Facts, out: list[Mismatch]) -> None:
    reader = facts.reader
    grasped = [str(_literal(p)) for a in facts.actions if a.skill in reader.grasp_skills
               for k, p in a.params.items() if k in reader.thing_params.get(a.skill, set()) and isinstance(_literal(p), str)]
    for thing in intent.objects:
        if thing.role == "landmark":
            continue
        if thing.role == "condition":
            if not any(facts.same_thing(lit, thing.name) for lit in facts.thing_literals):
                out.append(Mismatch(rule="condition", message=f"the command's condition is about "
                                                              f"{_named(thing.name, thing.words)}, but the tree "
                                                              f"never looks for it"))
            continue
        if thing.role == "grasp" and any(facts.same_thing(lit, thing.name) for lit in facts.thing_literals) and not any(
                facts.same_thing(lit, thing.name) for lit in grasped):
            out.append(Mismatch(rule="object", message=f"the command asks to take {_named(thing.name, thing.words)}, "
                                                       f"but the tree never picks it up"))
            continue
        if not any(facts.same_thing(lit, thing.name) for lit in facts.thing_literals):
            out.append(Mismatch(rule="object", message=f"the command names {_named(thing.name, thing.words)}, "
                                                       f"but no step of the tree handles it"))


def _multiplicity(node: Node, counted: Any) -> float:
    """How many times the steps ``counted`` accepts run at most: sequences add, fallbacks take the
    largest branch, repeats multiply (a repeat forever is infinite)."""
    if isinstance(node, Action):
        return 1.0 if counted(node) else 0.0
    if isinstance(node, Condition):
        return 0.0
    if isinstance(node, Decorator):
        inner = _multiplicity(node.child, counted) if node.child is not None else 0.0
        times = _repeat_times(node)
        return inner * times if inner else 0.0
    if _is_fallback(node):
        return max((_multiplicity(c, counted) for c in node.children), default=0.0)
    return sum(_multiplicity(c, counted) for c in node.children)


def _repeat_times(node: Decorator) -> float:
    op = _op(node)
    if "keeprunning" in op:
        return math.inf
    if "repeat" in op or "loop" in op:
        for key in _REPEAT_FIELDS:
            value = _number(node.fields.get(key))
            if value is not None:
                return math.inf if value < 0 else value
        return math.inf if "loop" in op else 1.0
    if "retry" in op:
        for key in _RETRY_FIELDS:
            value = _number(node.fields.get(key))
            if value is not None and value < 0:
                return 1.0
    return 1.0


def _check_counts(intent: Intent, facts: _Facts, out: list[Mismatch]) -> None:
    reader = facts.reader
    for count in intent.counts:
        if count.what is None:
            laps = any(w.rstrip("s") in _LAP_NOUNS - {"time", "go", "run"} for w in count.words.split())
            if not _repeats(count.n or 0, facts, laps):
                out.append(Mismatch(rule="repeat", message=f"the command asks for '{count.words}' ({count.n} times), "
                                                           f"but nothing in the tree runs {count.n} times"))
            continue
        if not reader.grasp_skills:
            continue
        in_world = [name for name, obj in facts.objects.items()
                    if name == count.what or obj.get("category") == count.what]
        ends = [p for p in intent.places if p.role in ("destination", "end")]
        if count.n is None:
            needed = [n for n in in_world if not any(
                facts.covers(str(facts.objects[n].get("location") or ""), p.name, p.kind) for p in ends)]
            if facts.world and not in_world:
                out.append(Mismatch(rule="world_count", message=f"the command asks for all the {count.what} "
                                                                f"('{count.words}'), but the world has none"))
                continue
            wanted = len(needed)
        else:
            wanted = count.n
            if facts.world and len(in_world) < count.n:
                have = len(in_world)
                out.append(Mismatch(rule="world_count", message=f"the command asks for {count.n} {count.what} "
                                                                f"('{count.words}'), but the world has only {have}"))
                continue
        handled = _multiplicity(facts.tree.root, lambda a, what=count.what: a.skill in reader.grasp_skills and any(
            isinstance(_literal(p), str) and facts.same_thing(_literal(p), what) for k, p in a.params.items()
            if k in reader.thing_params.get(a.skill, set())))
        if handled < wanted:
            times = "never" if handled == 0 else f"only {int(handled)}" + (" time" if handled == 1 else " times")
            out.append(Mismatch(rule="count", message=f"the command asks for {wanted} {count.what} ('{count.words}'), "
                                                      f"but the tree picks {count.what} {times}"))


def _repeats(n: int, facts: _Facts, laps: bool = False) -> bool:
    """Whether something in the tree runs ``n`` times. A retry decorator counts for "three times"
    (it may be attempts), never for "three laps": a retry until success is not a lap."""
    for node in facts.tree.walk():
        if isinstance(node, Decorator):
            op = _op(node)
            for key, value in node.fields.items():
                number = _number(value)
                if number is None:
                    continue
                if key in _REPEAT_FIELDS or "repeat" in op or "loop" in op:
                    if number == n or number < 0:
                        return True
                if (key in _RETRY_FIELDS or "retry" in op) and not laps:
                    if abs(number - n) <= 1 or number < 0:
                        return True
    signatures: dict[str, int] = {}
    for action in facts.actions:
        if laps and action.skill not in facts.reader.nav_skills:
            continue  # a lap is a drive repeated: a check or a turn made at every stop is not
        key = action.skill + json.dumps({k: _literal(p) for k, p in sorted(action.params.items())}, default=str)
        signatures[key] = signatures.get(key, 0) + 1
    if any(c >= n for c in signatures.values()):
        return True
    return any(abs(abs(v) - n * TWO_PI) < 0.1 for v in facts.numbers)


def _close(a: float, b: float, tolerance: float) -> bool:
    return abs(a - b) <= tolerance


def _check_quantities(intent: Intent, facts: _Facts, out: list[Mismatch]) -> None:
    for q in intent.quantities:
        if q.dimension == "seconds":
            if q.value is None:
                if not facts.time_numbers:
                    out.append(Mismatch(rule="wait", message=f"the command asks to wait ('{q.words}'), but the tree "
                                                             f"never waits"))
                continue
            low, high = q.value, q.upper if q.upper is not None else q.value
            hits = [v for v in facts.numbers if low - 0.05 * low - 0.01 <= v <= high + 0.05 * high + 0.01
                    or low * 1000 - 1 <= v <= high * 1000 + 1]
            if not hits:
                out.append(Mismatch(rule="duration", message=f"the command asks for {_seconds(low, high)} "
                                                             f"('{q.words}'), but no step of the tree lasts or times "
                                                             f"out after that long"))
        elif q.dimension == "metres":
            value = q.value or 0.0
            ok = any(_close(abs(v), value, 0.02 + 0.02 * value) for v in facts.numbers) or any(
                _close(total, value, 0.02 + 0.02 * value) for total in facts.sums.values())
            if not ok:
                out.append(Mismatch(rule="distance", message=f"the command asks for {value:g} m ('{q.words}'), but "
                                                             f"no step of the tree goes that far"))
        else:
            value = q.value or 0.0
            degrees = math.degrees(value)
            ok = any(_close(abs(v), value, 0.06) or _close(abs(v), degrees, 0.5) for v in facts.numbers)
            if not ok:
                out.append(Mismatch(rule="angle", message=f"the command asks for {degrees:g} degrees ('{q.words}'), "
                                                          f"but no step of the tree turns that far"))


def _seconds(low: float, high: float) -> str:
    return f"{low:g} s" if low == high else f"{low:g}-{high:g} s"


def _check_conditions(intent: Intent, facts: _Facts, out: list[Mismatch]) -> None:
    reader = facts.reader
    nodes = list(facts.tree.walk())
    checks = any(isinstance(n, (Condition, Decorator)) or (isinstance(n, Composite) and (
        _is_fallback(n) or "reactive" in _op(n) or "parallel" in _op(n))) for n in nodes) or any(
        a.skill in reader.thing_params for a in facts.actions)
    alternative = any(_is_fallback(n) or (isinstance(n, Decorator) and any(
        w in _op(n) for w in ("inverter", "force", "retry", "failure_is", "success_is"))) for n in nodes)
    loop = any(isinstance(n, Decorator) and _repeat_times(n) > 1 or (isinstance(n, Decorator) and any(
        w in _op(n) for w in ("retry", "keeprunning", "loop"))) for n in nodes) or any(
        "direction" in a.params for a in facts.actions)
    for word in intent.conditions:
        if word.kind == "condition" and not checks:
            out.append(Mismatch(rule="condition", message=f"the command has a condition ('{word.words}'), but the "
                                                          f"tree checks nothing"))
        elif word.kind == "alternative" and not alternative:
            out.append(Mismatch(rule="alternative", message=f"the command says what to do otherwise "
                                                            f"('{word.words}'), but the tree has no fallback"))
        elif word.kind == "loop" and not loop:
            out.append(Mismatch(rule="loop", message=f"the command asks to repeat ('{word.words}'), but nothing in "
                                                     f"the tree repeats"))


class _State:
    """The robot as the tree leaves it on one path: where it is, what it holds, what is open."""

    __slots__ = ("at", "holding", "opened", "thing")

    def __init__(self, at: str | None, holding: frozenset[bool], opened: frozenset[str], thing: str | None = None) -> None:
        self.at, self.holding, self.opened, self.thing = at, holding, opened, thing

    @staticmethod
    def merge(states: list[_State], fallback: _State) -> _State:
        if not states:
            return fallback
        at = states[0].at if all(s.at == states[0].at for s in states) else None
        thing = states[0].thing if all(s.thing == states[0].thing for s in states) else None
        holding = frozenset().union(*(s.holding for s in states))
        opened = frozenset.intersection(*(s.opened for s in states))
        return _State(at, holding, opened, thing)


def _check_flow(intent: Intent, facts: _Facts, out: list[Mismatch]) -> None:
    """Walk the tree with the robot's state: a pick with a full gripper, closed furniture, a skill
    the command ruled out at a place."""
    reader = facts.reader
    world = facts.world
    held = world.get("held_object") if world else None
    if not world or "held_object" not in world:
        holding: frozenset[bool] = frozenset({True, False})
    else:
        holding = frozenset({bool(held)})
    closed = set(world.get("closed_locations") or []) if world else set()
    banned = [(e.skill, e.name, e.kind or "", e.words) for e in intent.excluded if e.skill and e.name]
    start = _State(world.get("robot_location") if world else None, holding, frozenset())

    def place_of(action: Action, state: _State) -> str | None:
        for key in sorted(reader.place_params.get(action.skill, set())):
            param = action.params.get(key)
            if param is not None and isinstance(_literal(param), str):
                return _literal(param)
        return state.at

    def thing_of(action: Action) -> str:
        for key in sorted(reader.thing_params.get(action.skill, set())):
            param = action.params.get(key)
            if param is not None and isinstance(_literal(param), str):
                return str(_literal(param))
        return "something"

    def step(action: Action, state: _State) -> _State:
        at, holding, opened = state.at, state.holding, state.opened
        if action.skill in reader.nav_skills:
            target = place_of(action, state)
            return _State(target, holding, opened, state.thing)
        where = place_of(action, state)
        for skill, name, kind, words in banned:
            if action.skill == skill and where is not None and facts.covers(where, name, kind):
                out.append(Mismatch(rule="excluded_skill", message=f"the command says '{words}', but the tree has a "
                                                                   f"{skill} step at {_label(where)}"))
        if action.skill in reader.open_skills:
            return _State(at, holding, opened | ({facts.parent(where)} if where else frozenset()), state.thing)
        touches = action.skill in reader.grasp_skills or action.skill in reader.release_skills or (
            action.skill in reader.thing_params and action.skill not in reader.nav_skills)
        if touches and where is not None and facts.parent(where) in closed and facts.parent(where) not in opened:
            out.append(Mismatch(rule="closed", message=f"{_label(facts.parent(where))} is closed, and the tree "
                                                       f"reaches into it without opening it first"))
        if action.skill in reader.grasp_skills:
            if holding == frozenset({True}):
                what = held if held and state is not None else "an object"
                out.append(Mismatch(rule="gripper", message=f"the robot's gripper is full ({what}) when the tree picks "
                                                            f"{thing_of(action)}; it must put it down first"))
            literal = thing_of(action)
            return _State(at, frozenset({True}), opened, None if literal == "something" else literal)
        if action.skill in reader.release_skills:
            placed.append((where, state.thing))
            return _State(at, frozenset({False}), opened)
        return state

    def run(node: Node, state: _State) -> _State:
        if isinstance(node, Action):
            return step(action=node, state=state)
        if isinstance(node, Condition):
            return state
        if isinstance(node, Decorator):
            if node.child is None:
                return state
            after = run(node.child, state)
            if _repeat_times(node) > 1:
                after = _State.merge([after, run(node.child, after)], after)
            return after
        if _is_fallback(node):
            return _State.merge([run(child, state) for child in node.children], state)
        for child in node.children:
            state = run(child, state)
        return state

    placed: list[tuple[str | None, str | None]] = []
    end = run(facts.tree.root, start)
    if not reader.release_skills or any(e.skill in reader.release_skills and e.name is None for e in intent.excluded):
        return  # "bring it to the table but do not put it down"
    puts = [p for p in intent.places if p.role == "put"]
    for put in puts:
        if not any(facts.covers(lit, put.name, put.kind) for lit in facts.place_literals):
            continue  # never reached at all: said once, by the place rule
        there = [thing for where, thing in placed if where is None or facts.covers(where, put.name, put.kind)]
        if not there:
            out.append(Mismatch(rule="put", message=f"the command puts it down at {_named(put.name, put.words)}, "
                                                    f"but the tree never puts anything down there"))
            continue
        for wanted in put.things:
            if not any(thing is None or facts.same_thing(thing, wanted) for thing in there):
                out.append(Mismatch(rule="put", message=f"the command puts {_label(wanted)} down at "
                                                        f"{_named(put.name, put.words)}, but the tree never puts it there"))
    grasps = any(a.skill in reader.grasp_skills for a in facts.actions)
    if intent.to_operator and not puts and grasps and end.holding == frozenset({False}):
        out.append(Mismatch(rule="put", message="the command brings it to you, but the tree puts it down before "
                                                "the end"))


# --- the stage ----------------------------------------------------------------------------------------


def cross_check(prompt: str, contract: ContractView, tree: Any, world_state: dict[str, Any] | None) -> IntentReport:
    """Read the prompt and check the tree: the verdict the agent loop acts on. Never raises."""
    intent = read_intent(prompt, contract)
    if not intent.read:
        return IntentReport(cross_checked=False, reason=intent.reason, unread=intent.unread)
    try:
        mismatches = check_intent(intent, tree, world_state, contract)
    except Exception as exc:  # noqa: BLE001 - a checker bug must not refuse a tree; it is reported
        return IntentReport(cross_checked=False, reason=f"the check failed ({type(exc).__name__}: {exc})")
    if parse_tree(tree) is None:
        return IntentReport(cross_checked=False, reason="the tree could not be read")
    return IntentReport(cross_checked=True, mismatches=mismatches, unread=intent.unread)


__all__ = ["Count", "ConditionWord", "Excluded", "Intent", "IntentReport", "Mention", "Mismatch", "Quantity",
           "check_intent", "cross_check", "read_intent"]
