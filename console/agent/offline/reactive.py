"""Reactive composition for robots whose operators are BehaviorTree.CPP's (navigation + perception).

The robot is learned only from its :class:`~console.contract_view.ContractView`:

* skills are found by what they take and how the contract says they are used — the skill with a
  ``waypoint`` parameter drives, the skills with a ``detection_class`` parameter detect (hint verbs
  ``check``/``detect``: an instant condition; ``wait for``/``wait until``: wait until seen;
  ``face``: a heading controller), the turning skill by ``spin``/``rotate``, the timed wait by
  ``wait``, the straight drives by ``forward`` / ``back up``;
* operators are looked up by their BT.CPP names (the format's vocabulary) among the permitted ones;
* places and detection classes are the vocabulary's waypoints and detection classes, spelled with
  spaces, and the contract's aliases ("home", "someone"). A place that grounds to nothing is refused,
  never replaced.

The archetypes, as the trees they become (``docs/panther.md``): navigation chains; do X (patrol,
spin slowly, sweep periodically, pan) until a class is seen, then face / go / stop; wait until seen,
then Y; face until they leave, repeated "whenever someone comes"; brief facing (greeting), then Y;
go to A pausing (or facing) while someone is in the way; retry with recovery N times, then give up
and go elsewhere; a patrol that faces each person; and the greeter mission. Trees are JSON specs
with BT.CPP operator names, which the gate reads with the robot's semantics (format ``json``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

from console.agent.offline.parse import Refusal
from console.contract_view import ContractView, SkillView

__all__ = ["BTCPP_CONTROLS", "ReactiveSynthesizer", "is_btcpp"]

BTCPP_CONTROLS = ("Sequence", "Fallback", "ReactiveSequence", "ReactiveFallback")
"""Names that mark a contract's operators as BehaviorTree.CPP's."""

DETERMINERS = ("the", "a", "an", "that", "this", "every", "each", "any", "some", "my", "your")

NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
                "nine": 9, "ten": 10, "a": 1, "an": 1, "half": 0.5, "once": 1, "twice": 2, "thrice": 3}
NUM = r"(\d+(?:\.\d+)?|one|two|three|four|five|six|seven|eight|nine|ten|half an?|an?)"

#: Capabilities a request may ask for that no skill provides unless a skill's hint verbs say so.
CAPABILITIES: dict[str, str] = {
    "say": "speech", "ask": "speech", "tell": "speech", "speak": "speech", "talk": "speech",
    "hello": "speech", "announce": "speech", "sing": "speech",
    "pick up": "picking things up (an arm)", "pick": "picking things up (an arm)", "grab": "picking things up (an arm)",
    "bring": "carrying things", "carry": "carrying things", "fetch": "carrying things", "deliver": "carrying things",
    "open": "opening doors", "close": "closing doors", "unlock": "opening doors",
    "call": "calling or operating the elevator", "ride": "riding the elevator", "press": "pressing buttons",
    "push": "pushing things", "turn on": "switching things on or off", "turn off": "switching things on or off",
    "switch on": "switching things on or off", "switch off": "switching things on or off",
    "lights": "switching lights",
    "follow": "following a person around", "chase": "following a person around", "escort": "following a person around",
    "accompany": "following a person around",
    "count": "counting", "how many": "counting",
    "picture": "taking pictures", "photo": "taking pictures", "photograph": "taking pictures",
    "email": "sending messages", "text me": "sending messages", "record": "recording",
    "climb": "climbing stairs", "upstairs": "reaching other floors", "downstairs": "reaching other floors",
    "second floor": "reaching other floors", "third floor": "reaching other floors",
    "floor above": "reaching other floors", "floor below": "reaching other floors",
}

STOPWORDS = frozenset({"on", "in", "at", "of", "and", "then", "by", "near", "for", "with", "to"})

IDIOMS = (("carry", "on"), ("carry", "on", "with"), ("call", "it", "a", "day"), ("follow", "up"))
"""Phrases that look like a missing capability but are not ("carry on once they are gone")."""

TRIGGERS = ("as soon as", "until", "once", "whenever", "when", "the moment")
INTERRUPT = re.compile(r"in the way|carry on|\bcontinue|\bresume|moving on|come across|comes? across|"
                       r"\bif you (?:meet|see|spot|run into|notice)|\bif (?:someone|somebody|anyone|anybody)\b")
RETRY = re.compile(r"try again|\bretry|failed (?:tries|attempts)|\b(?:tries|attempts)\b|\btry\b[^.;]*\btimes\b")
FOREVER = re.compile(r"\bkeep\b|\bforever\b|continuously|indefinitely|over and over|\bnon-?stop\b")
REPEAT_EACH = re.compile(r"\bwhenever\b|\b(?:every|each|next) (?:person|visitor|guest|one|someone|time)\b|"
                         r"\bagain for\b|\bdo it (?:all )?again\b|\bevery (?:new )?(?:arrival|visitor)\b")
PERIODIC = re.compile(r"every so often|periodically|from time to time|now and then|every few|occasionally|"
                      r"every (?:\w+ )?(?:seconds?|minutes?)")
PAN = re.compile(r"left and right|right and left|back and forth|side to side|to and fro")
BRIEF = re.compile(r"\bmoment\b|\bbriefly\b|\bgreet|\bquick|\bfor a (?:second|sec|bit)\b|\bglance")
TOWARD = re.compile(r"\btoward?s? (?:them|him|her|it|the person|that person|the visitor)")
RETURN = re.compile(r"\b(?:come|head|go|drive|get|walk) back\b(?! to)|\breturn\b(?! to)|\bback home\b|"
                    r"\band back\b(?! to)")
STOP = re.compile(r"\bstop\b|\bhold still\b|\bstay (?:put|still)\b|\bfreeze\b")
PLACE_AFTER = re.compile(r"\b(?:go|drive|head|travel|navigate|get|way|trip|return|back|walk|move|over|proceed|"
                         r"run) to the ((?:[a-z]+ )?[a-z]+)")


def is_btcpp(contract: ContractView) -> bool:
    """Whether the contract's operators are BehaviorTree.CPP's control nodes."""
    return any(name in contract.operators for name in BTCPP_CONTROLS)


def _tokens(text: str) -> list[str]:
    text = text.lower().replace("'", "'")
    text = re.sub(r"(\d),(\d)", r"\1.\2", text)
    return re.findall(r"[a-z0-9]+(?:[.\-'][a-z0-9]+)*|[;,.!?:]", text)


def _forms(word: str) -> set[str]:
    forms = {word, word + "s", word + "es", word + "ed", word + "d", word + "ing"}
    if word.endswith("e"):
        forms.add(word[:-1] + "ing")
    if len(word) >= 3 and word[-1] not in "aeiouwy" and word[-2] in "aeiou" and word[-3] not in "aeiou":
        forms.add(word + word[-1] + "ing")
        forms.add(word + word[-1] + "ed")
    return forms


def _number(word: str) -> float | None:
    word = word.strip()
    if word.startswith("half"):
        return 0.5
    if word in NUMBER_WORDS:
        return float(NUMBER_WORDS[word])
    try:
        return float(word)
    except ValueError:
        return None


# ---------------------------------------------------------------------------- the contract's skills


@dataclass
class SkillSet:
    """The skills this composition needs, found in the contract by parameters and hint verbs."""

    nav: tuple[str, str] | None = None          # (skill, waypoint param)
    check: tuple[str, str] | None = None        # (skill, class param): instant condition
    wait_detect: tuple[str, str] | None = None  # wait until a class is seen
    face: tuple[str, str] | None = None         # keep facing while seen
    spin: str | None = None
    spin_angle: str | None = None
    spin_direction: str | None = None
    spin_speed: str | None = None
    wait: tuple[str, str] | None = None         # (skill, seconds param)
    forward: tuple[str, str] | None = None      # (skill, distance param)
    backup: tuple[str, str] | None = None
    verbs: dict[str, list[tuple[str, ...]]] = field(default_factory=dict)

    @classmethod
    def from_contract(cls, contract: ContractView) -> SkillSet:
        found = cls()
        for name, spec in contract.skills.items():
            verbs = [v.lower() for v in spec.hints.verbs]
            found.verbs[name] = [tuple(v.split()) for v in verbs]
            vocab = {p: set(param.vocabulary) for p, param in spec.params.items()}
            waypoint = next((p for p, v in vocab.items() if "waypoint" in v), None)
            klass = next((p for p, v in vocab.items() if "detection_class" in v), None)
            numbers = [p for p, param in spec.params.items() if param.type in ("number", "integer")]
            required_numbers = [p for p in numbers if spec.params[p].required]
            if waypoint and found.nav is None:
                found.nav = (name, waypoint)
            elif klass:
                if any(v.startswith("face") or v == "turn to face" for v in verbs) and found.face is None:
                    found.face = (name, klass)
                elif any(v in ("wait for", "wait until") for v in verbs) and found.wait_detect is None:
                    found.wait_detect = (name, klass)
                elif any(v in ("check", "detect", "see", "spot") for v in verbs) and found.check is None:
                    found.check = (name, klass)
            elif any(v in ("spin", "rotate") for v in verbs) and found.spin is None:
                found.spin = name
                found.spin_angle, found.spin_direction, found.spin_speed = _spin_params(spec)
            elif any(v in ("back up", "reverse") for v in verbs) and required_numbers and found.backup is None:
                found.backup = (name, required_numbers[0])
            elif any("forward" in v for v in verbs) and required_numbers and found.forward is None:
                found.forward = (name, required_numbers[0])
            elif "wait" in verbs and required_numbers and found.wait is None:
                found.wait = (name, required_numbers[0])
        return found


def _spin_params(spec: SkillView) -> tuple[str | None, str | None, str | None]:
    angle = direction = speed = None
    for p, param in spec.params.items():
        text = f"{p} {param.description}".lower()
        if param.type == "string" and not param.vocabulary:
            direction = direction or p
        elif param.type in ("number", "integer") and ("rate" in text or "speed" in text or "rad/s" in text):
            speed = speed or p
        elif param.type in ("number", "integer") and ("radian" in text or "angle" in text):
            angle = angle or p
    return angle, direction, speed


# ---------------------------------------------------------------------------- mentions


@dataclass(frozen=True)
class Mention:
    start: int
    end: int
    kind: str  # "waypoint" | "class"
    name: str


class Index:
    """Surface phrases of the waypoints and detection classes (plus the contract's aliases)."""

    def __init__(self, contract: ContractView) -> None:
        vocab = contract.vocabulary
        self.waypoints = list(vocab.waypoints)
        self.classes = list(vocab.detection_classes)
        self.home = next((t for a, t in vocab.aliases.items() if a.lower() == "home" and t in self.waypoints), None)
        self.phrases: dict[tuple[str, ...], tuple[str, str]] = {}
        for wp in self.waypoints:
            words = tuple(wp.lower().split("_"))
            self._add(words, ("waypoint", wp))
            if len(words) == 2:
                self._add(words[::-1], ("waypoint", wp))
        for dc in self.classes:
            self._add((dc.lower(),), ("class", dc))
            self._add((dc.lower() + "s",), ("class", dc))
        for alias, target in vocab.aliases.items():
            kind = "waypoint" if target in self.waypoints else "class" if target in self.classes else None
            if kind:
                self._add(tuple(_tokens(alias)), (kind, target))
        self.longest = max((len(p) for p in self.phrases), default=1)

    def _add(self, words: tuple[str, ...], target: tuple[str, str]) -> None:
        while len(words) > 1 and words[0] in DETERMINERS:
            words = words[1:]
        if words:
            self.phrases.setdefault(words, target)

    def mentions(self, tokens: list[str]) -> list[Mention]:
        found: list[Mention] = []
        text = set(tokens)
        i = 0
        while i < len(tokens):
            hit = None
            for n in range(min(self.longest, len(tokens) - i), 0, -1):
                target = self.phrases.get(tuple(tokens[i:i + n]))
                if target:
                    hit = Mention(i, i + n, *target)
                    break
            if hit is None and i + 1 < len(tokens) and tokens[i + 1] == "end":
                # "the west end" of a waypoint named hallway_west, when the hallway is mentioned
                for wp in self.waypoints:
                    words = wp.lower().split("_")
                    if tokens[i] in words and len(words) > 1 and all(w in text for w in words if w != tokens[i]):
                        hit = Mention(i, i + 2, "waypoint", wp)
                        break
            if hit:
                found.append(hit)
                i = hit.end
            else:
                i += 1
        return found


# ---------------------------------------------------------------------------- the synthesizer


class ReactiveSynthesizer:
    """Prompt -> JSON-spec tree with BT.CPP operators, or a :class:`Refusal` naming what is missing."""

    def __init__(self, contract: ContractView) -> None:
        self.contract = contract
        self.skills = SkillSet.from_contract(contract)
        self.index = Index(contract)
        self.notes: list[str] = []

    # -- nodes

    def _op(self, name: str) -> str:
        if name not in self.contract.operators:
            raise Refusal(f"this robot does not permit the '{name}' operator, which this task needs")
        return name

    def comp(self, op: str, children: list[dict[str, Any]], name: str | None = None) -> dict[str, Any]:
        if op in ("Sequence", "SequenceWithMemory"):
            children = [g for c in children for g in (c["children"] if c.get("type") == op and "name" not in c
                                                      else [c])]
        if len(children) == 1 and op in ("Sequence", "SequenceWithMemory") and name is None:
            return children[0]
        node: dict[str, Any] = {"type": self._op(op), "children": children}
        if name:
            node["name"] = name
        return node

    def deco(self, op: str, child: dict[str, Any], **fields: Any) -> dict[str, Any]:
        return {"type": "decorator", "decorator": self._op(op), **fields, "child": child}

    def act(self, skill: str, **params: Any) -> dict[str, Any]:
        return {"type": "action", "action": skill, "params": params}

    def _need(self, found: Any, what: str) -> Any:
        if found is None:
            raise Refusal(f"this robot has no skill to {what}")
        return found

    def nav(self, wp: str) -> dict[str, Any]:
        skill, param = self._need(self.skills.nav, "drive to a waypoint")
        return self.act(skill, **{param: wp})

    def check(self, klass: str) -> dict[str, Any]:
        skill, param = self._need(self.skills.check, "check whether something is in view")
        return self.act(skill, **{param: klass})

    def wait_detect(self, klass: str) -> dict[str, Any]:
        skill, param = self._need(self.skills.wait_detect, f"wait until a {klass} is seen")
        return self.act(skill, **{param: klass})

    def face(self, klass: str, brief_ms: int | None = None) -> dict[str, Any]:
        skill, param = self._need(self.skills.face, f"face a {klass}")
        node = self.act(skill, **{param: klass})
        if brief_ms:
            node = self.deco("ForceSuccess", self.deco("Timeout", node, msec=brief_ms))
        return node

    def wait(self, seconds: float) -> dict[str, Any]:
        skill, param = self._need(self.skills.wait, "wait")
        return self.act(skill, **{param: seconds})

    def spin(self, **how: Any) -> dict[str, Any]:
        skill = self._need(self.skills.spin, "turn in place")
        params: dict[str, Any] = {}
        for key, value in how.items():
            name = {"angle": self.skills.spin_angle, "direction": self.skills.spin_direction,
                    "speed": self.skills.spin_speed}[key]
            if name is None:
                if key == "speed":
                    continue
                raise Refusal(f"the turning skill {skill} takes no {key}")
            params[name] = value
        return self.act(skill, **params)

    # -- reading the request

    def synthesize(self, prompt: str) -> dict[str, Any]:
        self.notes = []
        text = " ".join(_tokens(prompt))
        tokens = text.split()
        mentions = self.index.mentions(tokens)
        self._refuse_out_of_contract(tokens, mentions)
        waypoints = [m for m in mentions if m.kind == "waypoint"]
        classes = [m for m in mentions if m.kind == "class"]
        if RETRY.search(text) and waypoints:
            root = self._retry(text, tokens, waypoints)
        elif waypoints and classes and INTERRUPT.search(text):
            root = self._guarded_patrol(text, waypoints, classes[0].name)
        elif (trigger := self._trigger(tokens, mentions)) is not None:
            root = self._until(tokens, mentions, *trigger)
        elif waypoints:
            root = self._chain(text, tokens, waypoints)
        elif (steps := self._motions(text, tokens)):
            root = self.comp("Sequence", steps)
        else:
            raise Refusal("I found no waypoint, detection or motion of this robot's contract in the request "
                          f"(waypoints: {', '.join(self.index.waypoints)}; it detects: "
                          f"{', '.join(self.index.classes)})")
        return {"root": root}

    def _refuse_out_of_contract(self, tokens: list[str], mentions: list[Mention]) -> None:
        text = " ".join(tokens)
        covered = {j for m in mentions for j in range(m.start, m.end)}
        for match in PLACE_AFTER.finditer(text):
            start = len(text[:match.start(1)].split())
            if start not in covered and start + 1 not in covered:
                place = " ".join(w for w in match.group(1).split() if w not in STOPWORDS)
                raise Refusal(f"'{place}' is not a waypoint of this robot's map; it knows "
                              f"{', '.join(self.index.waypoints)}")
        masked = [False] * len(tokens)
        for verbs in [*self.skills.verbs.values(), IDIOMS]:
            for verb in verbs:
                if len(verb) < 2:
                    continue
                for i in range(len(tokens) - len(verb) + 1):
                    if tuple(tokens[i:i + len(verb)]) == verb:
                        for j in range(i, i + len(verb)):
                            masked[j] = True
        for m in mentions:
            for j in range(m.start, m.end):
                masked[j] = True
        for i in range(len(tokens)):
            if masked[i]:
                continue
            for n in (2, 1):
                phrase = " ".join(tokens[i:i + n])
                words = phrase.split()
                if len(words) == n and (phrase in CAPABILITIES or (n == 1 and any(
                        tokens[i] in _forms(c) for c in CAPABILITIES if " " not in c))):
                    key = phrase if phrase in CAPABILITIES else next(
                        c for c in CAPABILITIES if " " not in c and tokens[i] in _forms(c))
                    raise Refusal(f"this robot has no skill for {CAPABILITIES[key]} ('{phrase}'); "
                                  f"its skills are {', '.join(self.contract.skills)}")

    def _trigger(self, tokens: list[str], mentions: list[Mention]) -> tuple[int, Mention] | None:
        """(where the 'until/as soon as/once ... CLASS' clause starts, the class mention)."""
        classes = [m for m in mentions if m.kind == "class"]
        for i in range(len(tokens)):
            for marker in TRIGGERS:
                words = marker.split()
                if tuple(tokens[i:i + len(words)]) != tuple(words):
                    continue
                after = i + len(words)
                for m in classes:
                    if after <= m.start <= after + 6 and not any(
                            t in ("they", "them", "he", "she") or t in ",;." for t in tokens[after:m.start]):
                        return i, m
        return None

    # -- archetypes

    def _chain(self, text: str, tokens: list[str], waypoints: list[Mention]) -> dict[str, Any]:
        names = _dedupe([m.name for m in waypoints])
        if self._returns_after(text, tokens, waypoints[-1].end) and names[-1] != self._home():
            names.append(self._home())
        return self.comp("Sequence", [self.nav(n) for n in names])

    def _motions(self, text: str, tokens: list[str]) -> list[dict[str, Any]]:
        """Plain motions in the order said: turn around / spin N, drive forward, back up, wait."""
        found: list[tuple[int, dict[str, Any]]] = []
        clauses = re.split(r"\s*(?:[,;.]|\bthen\b|\band\b)\s*", text)
        pos = 0
        for clause in clauses:
            words = clause.split()
            if not words:
                continue
            if self.skills.spin and self._says(words, self.skills.spin):
                if re.search(r"\bhalf\b|turn around|\bu-?turn\b", clause):
                    angle = 3.14
                elif re.search(r"(\d+(?:\.\d+)?) (?:rad|radians)\b", clause):
                    angle = float(re.search(r"(\d+(?:\.\d+)?) (?:rad|radians)\b", clause).group(1))
                elif re.search(r"(\d+(?:\.\d+)?) degrees?\b", clause):
                    angle = round(float(re.search(r"(\d+(?:\.\d+)?) degrees?\b", clause).group(1)) * 3.14159 / 180, 2)
                else:
                    angle = 6.28
                if re.search(r"\bright\b|\bclockwise\b", clause) and "counter" not in clause:
                    angle = -angle
                found.append((pos, self.spin(angle=angle)))
            elif self.skills.backup and self._says(words, self.skills.backup[0]):
                skill, param = self.skills.backup
                found.append((pos, self.act(skill, **{param: _distance(clause, 0.5)})))
            elif self.skills.forward and (self._says(words, self.skills.forward[0]) or "forward" in words):
                skill, param = self.skills.forward
                found.append((pos, self.act(skill, **{param: _distance(clause, 1.0)})))
            elif self.skills.wait and self._says(words, self.skills.wait[0]):
                found.append((pos, self.wait(_seconds(clause, 2.0))))
            pos += 1
        return [node for _, node in found]

    def _home(self) -> str:
        if self.index.home is None:
            raise Refusal("the request asks to come back, but the contract names no home waypoint")
        self.notes.append(f"'back' read as the home waypoint {self.index.home}")
        return self.index.home

    @staticmethod
    def _returns_after(text: str, tokens: list[str], end: int) -> bool:
        rest = " ".join(tokens[end:])
        return bool(RETURN.search(rest))

    def _retry(self, text: str, tokens: list[str], waypoints: list[Mention]) -> dict[str, Any]:
        goal = waypoints[0].name
        count = re.search(NUM + r" (?:failed |unsuccessful )?(?:tries|attempts|times)", text)
        attempts = int(_number(count.group(1)) or 3) if count else 3
        recovery: list[dict[str, Any]] = []
        steps = []
        if self.skills.backup and self._says(tokens, self.skills.backup[0]):
            steps.append((self._first(tokens, self.skills.backup[0]), "backup"))
        if self.skills.wait and self._says(tokens, self.skills.wait[0]):
            steps.append((self._first(tokens, self.skills.wait[0]), "wait"))
        for _, kind in sorted(steps):
            if kind == "backup":
                skill, param = self.skills.backup
                recovery.append(self.act(skill, **{param: _distance(text, 0.5, after="back")}))
            else:
                recovery.append(self.wait(_seconds(text, 2.0)))
        body = self.nav(goal)
        if recovery:
            body = self.comp("Fallback", [body, self.deco("ForceFailure", self.comp("Sequence", recovery))])
        root = self.deco("RetryUntilSuccessful", body, num_attempts=attempts)
        later = [m.name for m in waypoints[1:] if m.name != goal]
        fallback = later[-1] if later else (self._home() if self._returns_after(text, tokens, waypoints[0].end)
                                            else None)
        if fallback:
            root = self.comp("Fallback", [root, self.nav(fallback)], name=f"reach {goal} or give up")
        return root

    def _guarded_leg(self, wp: str, klass: str, faces: bool, seconds: float) -> dict[str, Any]:
        go = self.comp("ReactiveSequence", [self.deco("Inverter", self.check(klass)), self.nav(wp)])
        meanwhile = self.face(klass) if faces else self.wait(seconds)
        return self.deco("RetryUntilSuccessful", self.comp("Fallback", [go, self.deco("ForceFailure", meanwhile)]),
                         num_attempts=-1 if faces else 20)

    def _guarded_patrol(self, text: str, waypoints: list[Mention], klass: str) -> dict[str, Any]:
        faces = self._says_face(text)
        names = _dedupe([m.name for m in waypoints])
        rounds = _rounds(text)
        if rounds is None and FOREVER.search(text):
            rounds = -1
        if rounds is None and len(names) == 1 and RETURN.search(text) and names[-1] != self.index.home:
            names.append(self._home())
        legs = [self._guarded_leg(n, klass, faces, _seconds(text, 2.0)) for n in names]
        body = self.comp("SequenceWithMemory", legs) if len(legs) > 1 else legs[0]
        if rounds is not None and rounds != 1:
            body = self.deco("Repeat", body, num_cycles=rounds)
        return body

    def _says_face(self, text: str) -> bool:
        if TOWARD.search(text):
            return True
        if self.skills.face is None:
            return False
        tokens = text.split()
        return self._says(tokens, self.skills.face[0])

    def _says(self, tokens: list[str], skill: str) -> bool:
        return self._first(tokens, skill) is not None

    def _first(self, tokens: list[str], skill: str, start: int = 0) -> int | None:
        best = None
        for verb in self.skills.verbs.get(skill, []):
            for i in range(start, len(tokens) - len(verb) + 1):
                if tokens[i] in _forms(verb[0]) and tuple(tokens[i + 1:i + len(verb)]) == verb[1:]:
                    best = i if best is None else min(best, i)
                    break
        return best

    def _until(self, tokens: list[str], mentions: list[Mention], at: int, seen: Mention) -> dict[str, Any]:
        klass = seen.name
        pre, post = tokens[:at], tokens[seen.end:]
        pre_text, post_text = " ".join(pre), " ".join(post)
        full = " ".join(tokens)
        pre_wps = [m.name for m in mentions if m.kind == "waypoint" and m.end <= at]
        post_wps = [m for m in mentions if m.kind == "waypoint" and m.start >= seen.end]
        steps: list[dict[str, Any]] = []
        # what runs until the class is seen
        spins = self.skills.spin is not None and self._says(pre, self.skills.spin)
        patrol = len(set(pre_wps)) >= 2 or (pre_wps and re.search(r"patrol|back and forth|between", pre_text))
        station: str | None = None
        if spins:
            if PERIODIC.search(pre_text):
                motion = self.deco("Repeat", self.comp("Sequence", [self.spin(angle=6.28, speed=0.6),
                                                                    self.wait(2.0)]), num_cycles=-1)
            elif PAN.search(pre_text) or re.search(r"\bpan", pre_text):
                motion = self.deco("Repeat", self.comp("Sequence", [self.spin(angle=1.0, speed=0.4),
                                                                    self.spin(angle=-2.0, speed=0.4),
                                                                    self.spin(angle=1.0, speed=0.4)]), num_cycles=-1)
            else:
                direction = "right" if re.search(r"\bright\b|clockwise", pre_text) and "counter" not in pre_text \
                    else "left"
                speed = 0.3 if re.search(r"\bslow", pre_text) else 0.5
                motion = self.spin(direction=direction, speed=speed)
            station = pre_wps[0] if pre_wps else None
            detect = self.comp("ReactiveFallback", [self.check(klass), motion], name=f"until a {klass} is seen")
        elif patrol:
            motion = self.deco("Repeat", self.comp("Sequence", [self.nav(n) for n in _dedupe(pre_wps)]),
                               num_cycles=-1)
            detect = self.comp("ReactiveFallback", [self.check(klass), motion], name=f"patrol until a {klass} is seen")
        else:
            station = pre_wps[0] if pre_wps else None
            detect = self.wait_detect(klass)
        steps.append(detect)
        # what follows the detection, in the order it was said
        follow: list[tuple[int, dict[str, Any]]] = []
        face_at = self._first(post, self.skills.face[0]) if self.skills.face else None
        toward = TOWARD.search(post_text)
        if toward is not None:
            t_at = len(post_text[:toward.start()].split())
            face_at = t_at if face_at is None else min(face_at, t_at)
        if face_at is not None:
            brief = BRIEF.search(post_text)
            ms = None
            if brief:
                secs = re.search(NUM + r" (?:seconds?|secs?)", post_text)
                ms = int((_number(secs.group(1)) or 3) * 1000) if secs else 3000
            follow.append((face_at, self.face(klass, ms)))
        for m in post_wps:
            follow.append((m.start - seen.end, self.nav(m.name)))
        if self.skills.forward:
            fwd = re.search(r"\bforward|\bahead\b", post_text)
            if fwd is not None or self._says(post, self.skills.forward[0]):
                pos = len(post_text[:fwd.start()].split()) if fwd else self._first(post, self.skills.forward[0]) or 0
                skill, param = self.skills.forward
                follow.append((pos, self.act(skill, **{param: _distance(post_text, 1.0)})))
        last = max((m.end for m in post_wps), default=0) + seen.end
        if (not post_wps or last < len(tokens)) and self._returns_after(full, tokens, last):
            if not post_wps or post_wps[-1].name != self.index.home:
                follow.append((len(post), self.nav(self._home())))
        steps += [node for _, node in sorted(follow, key=lambda f: f[0])]
        if not follow and not STOP.search(post_text) and not spins and not patrol:
            raise Refusal(f"I understood waiting until a {klass} is seen, but not what to do then")
        body = self.comp("Sequence", steps)
        if REPEAT_EACH.search(full):
            body = self.deco("Repeat", body, num_cycles=-1)
        if station:
            body = self.comp("Sequence", [self.nav(station), body])
        return body


def _dedupe(names: list[str]) -> list[str]:
    out: list[str] = []
    for n in names:
        if not out or out[-1] != n:
            out.append(n)
    return out


def _rounds(text: str) -> int | None:
    if re.search(r"\btwice\b", text):
        return 2
    if re.search(r"\bthrice\b", text):
        return 3
    m = re.search(NUM + r" (?:times|rounds|laps|loops)", text)
    return int(_number(m.group(1)) or 1) if m else None


def _distance(text: str, default: float, after: str | None = None) -> float:
    scope = text[text.find(after):] if after and after in text else text
    m = re.search(NUM + r" (?:metres?|meters?|m)\b", scope)
    return float(_number(m.group(1)) or default) if m else default


def _seconds(text: str, default: float) -> float:
    m = re.search(NUM + r" (?:seconds?|secs?)\b", text)
    return float(_number(m.group(1)) or default) if m else default
