"""The words of a navigation + perception robot, read from its contract and ``navigation.yaml``.

Skills are found by what they take and how the contract says they are used, never by name: the
skill with a ``waypoint`` parameter drives to waypoints, the skills with a ``detection_class``
parameter detect (an instant check, a wait until seen, a heading controller, told apart by their
hint verbs), the turning skill by "spin"/"rotate", the timed wait by "wait", the straight drives by
"forward" / "back up" (``navigation.yaml``'s ``roles``). Every hint verb a skill lists becomes a
verb of that skill's role; ``navigation.yaml``'s ``verbs`` add the operator's own phrases, each
standing for one contract verb and counted only when the contract publishes that verb.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any


from console.agent.offline.normalize import language
from console.agent.offline.phrases import load_table
from console.contract_view import ContractView, SkillView

NAVIGATION_FILE = Path(__file__).with_name("navigation.yaml")

Phrase = tuple[str, ...]

ROLES: dict[str, dict[str, Any]] = {
    "navigate": {"vocabulary": "waypoint"},
    "face": {"vocabulary": "detection_class", "verbs": ("face", "turn to face", "keep facing")},
    "watch": {"vocabulary": "detection_class", "verbs": ("wait for", "wait until", "watch for")},
    "check": {"vocabulary": "detection_class", "verbs": ("check", "detect", "see", "spot")},
    "spin": {"verbs": ("spin", "rotate")},
    "backup": {"verbs": ("back up", "reverse")},
    "forward": {"verbs": ("move forward", "drive forward", "forward")},
    "wait": {"verbs": ("wait",)},
}
"""How a skill's role is recognised: the vocabulary class of its parameter, or one of its hint
verbs (the first skill found for a role keeps it)."""

ROLE_WORDS = {"navigate": "drive to a waypoint", "spin": "turn in place", "wait": "wait", "forward": "drive forward",
              "backup": "back up", "watch": "wait until something is seen", "check": "check what is in view",
              "face": "face a detected target"}
"""What a role does, in the words of a refusal ("this robot has no skill to turn in place")."""

DEFAULT_ACT = {"navigate": "go", "spin": "spin", "wait": "wait", "forward": "forward", "backup": "backup",
               "watch": "watch", "check": "check", "face": "face"}

IRREGULAR = {"go": ("went", "gone", "goes", "going"), "come": ("came", "comes", "coming"),
             "drive": ("drove", "driven"), "see": ("saw", "seen", "sees", "seeing"), "spin": ("spun", "spinning"),
             "run": ("ran", "running"), "hold": ("held",), "stand": ("stood",), "meet": ("met",),
             "find": ("found",), "leave": ("left",), "take": ("took", "taken"), "get": ("got", "gotten", "getting"),
             "make": ("made",), "keep": ("kept",), "stop": ("stopped", "stopping"), "pan": ("panning", "panned"),
             "patrol": ("patrolling", "patrolled"), "quit": ("quitting",), "give": ("gave", "given"), "sit": ("sitting",), "swing": ("swung",)}


@lru_cache(maxsize=1)
def table() -> dict[str, Any]:
    """``navigation.yaml``, read once per process."""
    return load_table(NAVIGATION_FILE)


def forms(word: str) -> set[str]:
    """The inflections of an English verb: spin -> spins, spinning, spun; look -> looking, looked."""
    out = {word, word + "s", word + "es", word + "ed", word + "d", word + "ing"}
    if word.endswith("e"):
        out |= {word[:-1] + "ing", word[:-1] + "ed"}
    if word.endswith("y"):
        out |= {word[:-1] + "ies", word[:-1] + "ied"}
    if len(word) >= 3 and word[-1] not in "aeiouwyx" and word[-2] in "aeiou" and word[-3] not in "aeiou":
        out |= {word + word[-1] + "ing", word + word[-1] + "ed"}
    out.update(IRREGULAR.get(word, ()))
    return out


@dataclass(frozen=True)
class Sense:
    """What a verb phrase asks for: an act of the plan and the skill role it uses."""

    act: str
    """go, visit, patrol, tour, return, finish, spin, search, pan, half_turn, wait, watch, check,
    face, greet, forward, backup, approach."""
    role: str
    contract_verb: str


@dataclass
class Skill:
    """One skill of the contract in a role, with the parameters the plan fills."""

    name: str
    params: dict[str, str] = field(default_factory=dict)
    """The plan's name for a parameter -> the contract's: goal, class, seconds, distance, angle,
    direction, speed, timeout."""
    outputs: dict[str, str] = field(default_factory=dict)
    """The plan's name for an output -> the contract's: position (the waypoint it stands at)."""


class NavigationLexicon:
    """Skills by role, verb phrases, and the phrase tables of ``navigation.yaml``."""

    def __init__(self, contract: ContractView) -> None:
        self.contract = contract
        self.data = table()
        self.skills: dict[str, Skill] = {}
        self.verbs: dict[Phrase, Sense] = {}
        self._find_skills(contract)
        self._read_verbs(contract)
        self.first_verb_words = frozenset({"leave", "take", "get", "make", "go", "come", "do", "have", "give", "put",
                                           "keep", "let", "set", "move", "turn", "look", "run", "drop", "stop"})
        """Common words that are verbs when they begin a command (so an unknown use is refused)."""
        self._by_form: dict[str, list[tuple[Phrase, Sense]]] = {}
        for phrase, sense in self.verbs.items():
            for form in forms(phrase[0]):
                self._by_form.setdefault(form, []).append((phrase, sense))

    # -- skills

    def _find_skills(self, contract: ContractView) -> None:
        for name, spec in contract.skills.items():
            role = _role_of(spec)
            if role is None or role in self.skills:
                continue
            self.skills[role] = Skill(name, _params_of(role, spec), _outputs_of(spec))

    def has(self, role: str) -> bool:
        return role in self.skills

    # -- verbs

    def _read_verbs(self, contract: ContractView) -> None:
        banned = _connective_words()
        classes = {c.lower() for c in contract.vocabulary.detection_classes}
        aliases = {a.lower() for a in contract.vocabulary.aliases}
        senses: dict[str, str] = self.data.get("senses", {})
        published: dict[str, Sense] = {}
        for role, skill in self.skills.items():
            spec = contract.skills[skill.name]
            for verb in spec.hints.verbs:
                words = tuple(verb.lower().split())
                if not words or any(w in banned or w in classes or w in aliases for w in words):
                    continue  # an example sentence ("when a person appears"), not a verb
                if words == ("is", "there"):
                    continue
                sense = Sense(senses.get(" ".join(words), DEFAULT_ACT[role]), role, " ".join(words))
                published.setdefault(" ".join(words), sense)
                self.verbs.setdefault(words, sense)
        for phrase, stands_for in self.data.get("verbs", {}).items():
            target = published.get(str(stands_for))
            if target is not None:
                act = senses.get(phrase, target.act)
                self.verbs.setdefault(tuple(phrase.split()), Sense(act, target.role, target.contract_verb))

    def verb_at(self, tokens: list[str], i: int) -> tuple[Sense, int, bool] | None:
        """The longest verb phrase at ``tokens[i]``: (sense, tokens used, said as a gerund). A
        pronoun may stand after the verb's first word ("follow *them* with the camera") and a
        particle ("drive *over* to", "finish *back* at") between its words."""
        if i >= len(tokens):
            return None
        best: tuple[Sense, int, bool] | None = None
        for phrase, sense in self._by_form.get(tokens[i], ()):
            used = self._match_verb(phrase, tokens, i)
            if used and (best is None or used > best[1]):
                best = (sense, used, tokens[i].endswith("ing") and not phrase[0].endswith("ing"))
        return best

    def verbs_at(self, tokens: list[str], i: int) -> list[tuple[Sense, int, bool]]:
        """Every verb phrase at ``tokens[i]``, longest first."""
        if i >= len(tokens):
            return []
        found = []
        for phrase, sense in self._by_form.get(tokens[i], ()):
            used = self._match_verb(phrase, tokens, i)
            if used:
                found.append((sense, used, tokens[i].endswith("ing") and not phrase[0].endswith("ing")))
        return sorted(found, key=lambda f: -f[1])

    def _match_verb(self, phrase: Phrase, tokens: list[str], i: int) -> int:
        j = i + 1
        skipped = 0
        for k, word in enumerate(phrase[1:]):
            if k == 0 or k == len(phrase) - 2 and tokens[j - 1] != "to":
                # "drive *over* to", "make your way *up* to": particles inside the phrase (two at most)
                while j < len(tokens) and tokens[j] != word and tokens[j] in self._gap and skipped < 2:
                    j += 1
                    skipped += 1
            if j >= len(tokens) or tokens[j] != word:
                return 0
            j += 1
        return j - i

    @property
    def _gap(self) -> frozenset[str]:
        return _gap_words(tuple(self.data["particles"]))

    # -- resuming

    def resume_at(self, tokens: list[str], i: int) -> int:
        """The length of a way of saying "resume" with what is resumed and from where ("pick the round up
        where you left off", "carry on from where you stopped", "resume the tour"); 0 if none.

        A head ("pick up", "carry on", "get back to") is a resume only with what it resumes (a tour noun,
        "it", "patrolling") or from where ("where you left off"): "pick up the backpack", "go back to
        the lab" are not."""
        table = self.data["resuming"]
        best = 0
        for head in self._resume_heads:
            j = self._match_words(head, tokens, i, inflect=True)
            if not j:
                continue
            j += i
            up = "up" in head
            picked = False
            k = j
            while k < len(tokens) and tokens[k] in ("the", "your", "my", "that", "this", "our", "with", "on"):
                k += 1
            obj = next((n for n in self._resume_objects if tuple(tokens[k : k + len(n)]) == n), None)
            if obj is not None:
                k += len(obj)
                picked = True
            else:
                k = j
            if tokens[k : k + 2] == ["back", "up"] and not up:
                k += 1  # "pick it back up"
            if k < len(tokens) and tokens[k] == "up" and not up:
                up = True
                k += 1
            tail = next((t for t in self._resume_tails if tuple(tokens[k : k + len(t)]) == t), None)
            if tail is not None:
                k += len(tail)
            if not (picked or tail):
                continue
            if head[0] in table["needs_up"] and not up:
                continue
            best = max(best, k - i)
        return best

    def _match_words(self, phrase: Phrase, tokens: list[str], i: int, inflect: bool) -> int:
        if i >= len(tokens) or (tokens[i] != phrase[0] and not (inflect and tokens[i] in forms(phrase[0]))):
            return 0
        if tuple(tokens[i + 1 : i + len(phrase)]) != phrase[1:]:
            return 0
        return len(phrase)

    @property
    def _resume_heads(self) -> list[Phrase]:
        return _phrases(tuple(self.data["resuming"]["heads"]))

    @property
    def _resume_objects(self) -> list[Phrase]:
        return _phrases(tuple(self.data["resuming"]["objects"]) + tuple(self.data["tour_nouns"]))

    @property
    def _resume_tails(self) -> list[Phrase]:
        return _phrases(tuple(self.data["resuming"]["tails"]))

    # -- tables

    def words(self, key: str) -> list[str]:
        return list(self.data.get(key, []))

    def phrases(self, key: str) -> dict[Phrase, str]:
        """A list table as {tokens: phrase}."""
        return {tuple(p.split()): p for p in self.data.get(key, [])}

    @property
    def defaults(self) -> dict[str, float]:
        return self.data["defaults"]


def _connective_words() -> set[str]:
    words: set[str] = set()
    for spellings in language()["connectives"].values():
        for phrase in spellings:
            if len(phrase.split()) == 1 and phrase not in ("and", "or", "so", "but", "plus", "also", "next", "later"):
                words.add(phrase)
    return words - {"check", "wait"}


@lru_cache(maxsize=32)
def _phrases(items: tuple[str, ...]) -> list[Phrase]:
    """A list of phrases as token tuples, longest first."""
    return sorted({tuple(p.split()) for p in items}, key=len, reverse=True)


@lru_cache(maxsize=8)
def _gap_words(particles: tuple[str, ...]) -> frozenset[str]:
    """Words that may stand inside a verb phrase: "follow *them* with the camera", "finish *back* at"."""
    return frozenset(particles) | {"back", "them", "him", "her", "it", "yourself", "one", "that", "this", "person"}


def _role_of(spec: SkillView) -> str | None:
    vocab = {v for p in spec.params.values() for v in p.vocabulary}
    verbs = {v.lower() for v in spec.hints.verbs}
    numbers = [p for p, param in spec.params.items() if param.type in ("number", "integer") and param.required]
    for role, rule in ROLES.items():
        wanted = rule.get("vocabulary")
        if wanted and wanted not in vocab:
            continue
        if not wanted and vocab:
            continue
        seeds = rule.get("verbs")
        if seeds and not any(v in verbs or any(v in w.split() and len(v.split()) == 1 and len(w.split()) > 1
                                                 and role == "forward" for w in verbs) for v in seeds):
            continue
        if role in ("backup", "forward", "wait") and not numbers:
            continue
        return role
    return None


def _params_of(role: str, spec: SkillView) -> dict[str, str]:
    out: dict[str, str] = {}
    for name, param in spec.params.items():
        text = f"{name} {param.description}".lower()
        if "waypoint" in param.vocabulary:
            out.setdefault("goal", name)
        elif "detection_class" in param.vocabulary:
            out.setdefault("class", name)
        elif param.type in ("number", "integer"):
            if role == "spin" and ("rate" in text or "speed" in text or "rad/s" in text):
                out.setdefault("speed", name)
            elif role == "spin" and ("radian" in text or "angle" in text):
                out.setdefault("angle", name)
            elif role == "watch" and not param.required:
                out.setdefault("timeout", name)
            elif role == "wait" and param.required:
                out.setdefault("seconds", name)
            elif role in ("forward", "backup") and param.required:
                out.setdefault("distance", name)
            elif "speed" in text or "m/s" in text:
                out.setdefault("speed", name)
        elif param.type == "string" and role == "spin" and not param.vocabulary:
            out.setdefault("direction", name)
    return out


def _outputs_of(spec: SkillView) -> dict[str, str]:
    out: dict[str, str] = {}
    for name, output in spec.outputs.items():
        description = str(output.get("description", "") if isinstance(output, dict) else "").lower()
        if "waypoint" in name.lower() or "waypoint the robot stands at" in description:
            out.setdefault("position", name)
    return out
