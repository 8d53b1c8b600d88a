"""The words the offline synthesizer understands, read from the robot's contract.

Skills are found by what they *do*, not by their names: the skill whose hint verbs include "go"
is the navigation skill, the one with "pick" picks, and so on, so a contract that calls its skills
``drive`` or ``grasp`` works unchanged. Every verb a skill's ``hints.verbs`` lists becomes a verb of
that skill's role. A small core of English (synonyms, fillers, and verbs no robot skill covers) lives
here too, because it is knowledge of the operator's language, not of any robot or world: a synonym
only counts when the verb it stands for is one the contract itself publishes.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from console.contract_view import ContractView, SkillView

Role = str
"""What a skill does, in the synthesizer's own terms: navigate, detect, pick, place, open, close."""

ROLE_SEEDS: dict[Role, tuple[str, ...]] = {
    "navigate": ("go", "navigate", "drive"),
    "detect": ("detect", "look for", "find"),
    "pick": ("pick up", "pick", "grab"),
    "place": ("place", "put"),
    "open": ("open",),
    "close": ("close", "shut"),
}
"""How a role is recognised in a contract: a skill whose name or hint verbs contain one of these."""

THING_CLASSES = ("category", "object")
PLACE_CLASSES = ("location", "spawn", "room")

SYNONYMS: dict[str, str] = {
    # navigation
    "walk": "go", "roll": "go", "run": "go", "hurry": "go", "rush": "go", "wander": "go",
    "make your way": "go", "swing by": "go", "stop by": "go", "drop by": "go", "pass by": "go",
    "come": "go", "get over": "go", "reach": "go", "arrive": "go", "enter": "go", "cruise": "go",
    "relocate": "go", "advance": "go", "continue": "go", "tour": "visit", "circle back": "go back",
    "get back": "go back", "head back": "go back", "make it back": "go back", "wrap up": "end up",
    "finish": "end up", "end": "end up", "conclude": "end up", "stop": "stop at",
    # perception
    "inspect": "check", "examine": "check", "peek": "look", "peer": "look", "glance": "look",
    "seek": "search", "hunt": "search", "rummage": "search", "explore": "search", "browse": "search",
    "search through": "search", "look through": "search", "look in": "search", "look inside": "search",
    "look around": "search", "identify": "detect", "notice": "see", "discover": "find", "verify": "check",
    # manipulation
    "snatch": "grab", "seize": "grab", "nab": "grab", "obtain": "get", "acquire": "get",
    "remove": "take", "pull out": "take", "take out": "take", "lift up": "lift", "hold": "grasp",
    "bring back": "bring", "go get": "get", "go fetch": "fetch", "procure": "get", "hand over": "deliver",
    "throw": "put", "toss": "put", "chuck": "put", "dump": "put", "dispose": "put", "discard": "put",
    "stash": "put", "park": "put", "position": "put", "move": "move", "relocate": "move",
    "transport": "carry", "transfer": "move", "give": "deliver", "hand": "deliver", "unload": "put",
    "drop": "drop", "plop": "put", "return": "return", "throw away": "put", "throw out": "put",
    "get rid of": "put", "dispose of": "put",
    # doors
    "unseal": "open", "seal": "close", "slam": "close",
}
"""Operator verbs that mean a contract verb (right-hand side); used only when the contract has it."""

TRANSFER_VERBS = frozenset({"move", "bring", "take", "carry", "deliver", "return", "fetch", "get",
                            "transport", "transfer", "relocate", "give", "hand", "hand over"})
"""Verbs that, with a thing and a destination ("move the bread to the table"), mean fetch-and-deliver
whatever role their contract verb has."""

BACK_VERBS = frozenset({"return", "come back", "go back", "get back", "head back", "circle back",
                        "make it back"})
"""Navigation verbs that mean coming back: the robot goes there even if the errand before failed."""

SEARCH_PLACE_FIRST = frozenset({"search", "check", "scan", "inspect", "examine", "explore", "rummage",
                                "look in", "look inside", "look through", "search through", "look around",
                                "browse", "visit"})
"""Perception verbs whose direct object is the place searched (the others name the thing sought)."""

OUT_OF_CONTRACT: dict[str, str] = {
    "say": "speaking", "tell": "speaking", "ask": "speaking", "speak": "speaking", "talk": "speaking",
    "announce": "speaking", "greet": "speaking", "sing": "speaking", "shout": "speaking", "yell": "speaking",
    "answer": "speaking", "reply": "speaking", "explain": "speaking", "describe": "speaking",
    "chat": "speaking", "introduce": "speaking", "read": "reading aloud", "hello": "speaking",
    "whisper": "speaking", "report": "reporting back", "let": "speaking", "inform": "speaking",
    "turn on": "switching things on or off", "turn off": "switching things on or off",
    "switch on": "switching things on or off", "switch off": "switching things on or off",
    "switch": "switching things on or off", "turn": "switching things on or off",
    "press": "pressing buttons", "push": "pushing things", "call": "calling (e.g. an elevator)",
    "ring": "ringing", "flip": "switching things on or off", "toggle": "switching things on or off",
    "activate": "switching things on or off", "start": "operating appliances", "plug": "plugging things in",
    "unplug": "plugging things in", "dim": "switching lights", "lock": "locking", "unlock": "locking",
    "follow": "following a person continuously", "track": "following a person continuously",
    "accompany": "following a person continuously", "escort": "following a person continuously",
    "chase": "following a person continuously", "shadow": "following a person continuously",
    "count": "counting", "tally": "counting", "measure": "measuring", "weigh": "weighing",
    "fly": "flying", "jump": "jumping", "climb": "climbing", "swim": "swimming", "dance": "dancing",
    "teleport": "teleporting", "charge": "charging the battery", "recharge": "charging the battery",
    "clean": "cleaning", "wipe": "cleaning", "wash": "washing", "vacuum": "vacuuming", "mop": "mopping",
    "sweep": "sweeping", "cook": "cooking", "heat": "heating", "microwave": "heating", "bake": "cooking",
    "cut": "cutting", "slice": "cutting", "pour": "pouring", "fill": "filling", "water": "watering",
    "feed": "feeding", "eat": "eating", "drink": "drinking", "play": "playing", "watch": "watching",
    "photograph": "taking pictures", "film": "recording", "record": "recording", "wait": "waiting",
    "sleep": "sleeping", "fold": "folding", "stack": "stacking", "sort": "sorting", "empty": "emptying",
    "fix": "repairing", "repair": "repairing", "build": "building", "paint": "painting",
    "write": "writing", "draw": "drawing", "print": "printing", "email": "messaging", "text": "messaging",
    "send": "messaging", "order": "ordering", "buy": "buying", "pay": "paying", "kick": "kicking",
"guard": "guarding", "patrol": "patrolling",
    "monitor": "monitoring", "remember": "remembering", "spin": "spinning", "wave": "waving",
    "hug": "hugging", "knock": "knocking", "lead": "leading a person", "guide": "leading a person",
}
"""Verbs no skill covers, with the capability to name in a refusal. Consulted only after the
contract's own verbs, so a robot that publishes a skill for one of these simply gets it."""

FILLERS = frozenset({
    "please", "kindly", "just", "now", "also", "then", "again", "quickly", "carefully", "gently",
    "immediately", "slowly", "too", "robot", "hey", "hi", "hello there", "ok", "okay", "so",
    "alright", "right", "well", "actually", "first", "lastly", "finally",
})
"""Words that carry no task content wherever they appear at the start of a clause."""

LEAD_INS: tuple[tuple[str, ...], ...] = tuple(tuple(p.split()) for p in sorted({
    "could you", "can you", "would you", "will you", "could you please", "can you please",
    "would you please", "would you mind", "do you mind", "i want you to", "i need you to",
    "i would like you to", "i would like", "i want", "i need", "you should", "you need to",
    "you must", "you have to", "you will", "you can", "you", "you have", "you have been",
    "we need to", "we need you to", "i would love for you to", "i would love it if you",
    "make sure to", "make sure you", "make sure that you", "be sure to", "remember to",
    "do not forget to", "go ahead and", "try to", "try and", "attempt to", "proceed to",
    "it would be great if you could", "it would be nice if you could", "i would appreciate it if you",
    "please", "kindly", "just", "also", "then", "now", "first", "next", "lastly", "finally", "and",
    "after that", "afterwards", "when done", "when you are done", "when finished", "once done",
    "let us", "time to", "your task is to", "the task is to", "task", "mission", "robot",
    "hey robot", "ok", "okay", "so", "i will need you to", "you are to", "you may", "you could",
    "could you go ahead and", "please go ahead and", "start by", "begin by", "to start", "to begin",
    "the next step is to", "the last step is to", "your job is to",
}, key=lambda p: (-len(p.split()), p)))
"""Politeness and framing in front of the verb ("Could you please ..."), longest first."""

IRREGULAR: dict[str, str] = {
    "found": "find", "brought": "bring", "took": "take", "taken": "take", "got": "get",
    "gotten": "get", "went": "go", "gone": "go", "came": "come", "held": "hold", "holding": "hold",
    "left": "leave", "kept": "keep", "saw": "see", "seen": "see", "put": "put", "set": "set",
    "shut": "shut", "threw": "throw", "thrown": "throw", "gave": "give", "given": "give",
    "ran": "run", "drove": "drive", "driven": "drive", "laid": "lay", "spotted": "spot",
    "dropped": "drop", "grabbed": "grab", "stopped": "stop", "told": "tell", "said": "say",
    "flew": "fly", "swam": "swim", "began": "begin", "done": "do", "did": "do",
    "carried": "carry", "tried": "try", "emptied": "empty", "retrieved": "retrieve",
}
"""Past forms and participles that suffix rules cannot undo ("found" -> "find")."""


def lemma_candidates(word: str) -> list[str]:
    """The word and the base forms it may be inflected from (picked -> pick, placing -> place).

    Returns candidates rather than one answer because suffix rules overgenerate ("placed" could be
    "plac" or "place"); the caller keeps the first one it knows.
    """
    out = [word]
    if word in IRREGULAR:
        out.append(IRREGULAR[word])
    for suffix, repl in (("ing", ""), ("ing", "e"), ("ed", ""), ("ed", "e"), ("d", ""), ("es", ""),
                         ("s", ""), ("ies", "y"), ("ied", "y")):
        if word.endswith(suffix) and len(word) > len(suffix) + 2:
            stem = word[: -len(suffix)] + repl
            out.append(stem)
            if len(stem) > 3 and stem[-1] == stem[-2] and suffix in ("ing", "ed"):
                out.append(stem[:-1])  # dropped -> dropp -> drop
    return out


@dataclass(frozen=True)
class VerbSense:
    """One verb the operator may use: which role (and skill) it calls, and how it reads."""

    phrase: tuple[str, ...]
    """The verb as tokens: ("pick", "up")."""
    contract_verb: str
    """The contract hint verb it resolved to ("put" for "throw")."""
    role: Role
    skill: str

    @property
    def text(self) -> str:
        return " ".join(self.phrase)

    @property
    def back(self) -> bool:
        """True for "return", "come back": a navigation that should happen whatever came before."""
        return self.text in BACK_VERBS or self.contract_verb in BACK_VERBS

    @property
    def transfer(self) -> bool:
        """True for verbs that move a thing somewhere ("bring", "move", "take")."""
        return self.text in TRANSFER_VERBS or self.contract_verb in TRANSFER_VERBS


@dataclass
class Lexicon:
    """Roles, their skills and parameters, and the verb table, all derived from one contract."""

    skills: dict[Role, str] = field(default_factory=dict)
    """Role -> skill name in this contract."""
    target_param: dict[Role, str] = field(default_factory=dict)
    """Role -> the parameter naming a place (navigate) or a thing (detect, pick)."""
    needs_empty_gripper: set[Role] = field(default_factory=set)
    """Roles whose skill fails while the robot holds something (from the contract's conditions)."""
    verbs: dict[tuple[str, ...], VerbSense] = field(default_factory=dict)
    max_verb_len: int = 1
    verb_heads: list[str] = field(default_factory=list)
    """First words of verb phrases long enough to be typo targets."""

    @classmethod
    def from_contract(cls, contract: ContractView) -> Lexicon:
        lex = cls()
        for role, seeds in ROLE_SEEDS.items():
            skill = _skill_for(contract, seeds)
            if skill is None:
                continue
            lex.skills[role] = skill
            spec = contract.skills[skill]
            param = _target_param(spec, role)
            if param is not None:
                lex.target_param[role] = param
            if _needs_empty_gripper(spec):
                lex.needs_empty_gripper.add(role)
        role_of_skill = {skill: role for role, skill in lex.skills.items()}
        contract_verbs: dict[str, VerbSense] = {}
        for skill, spec in contract.skills.items():
            role = role_of_skill.get(skill)
            if role is None:
                continue
            for verb in [skill, *spec.hints.verbs]:
                phrase = tuple(verb.lower().split())
                sense = VerbSense(phrase, verb.lower(), role, skill)
                contract_verbs.setdefault(sense.text, sense)
        for text, sense in contract_verbs.items():
            lex.verbs[sense.phrase] = sense
        for word, meaning in SYNONYMS.items():
            target = contract_verbs.get(meaning)
            phrase = tuple(word.split())
            if target is not None and phrase not in lex.verbs:
                lex.verbs[phrase] = VerbSense(phrase, target.contract_verb, target.role, target.skill)
        lex.max_verb_len = max((len(p) for p in lex.verbs), default=1)
        lex.verb_heads = sorted({p[0] for p in lex.verbs if len(p[0]) >= 4})
        return lex

    def has(self, role: Role) -> bool:
        return role in self.skills

    def match_verb(self, tokens: list[str], start: int) -> tuple[VerbSense, int] | None:
        """The longest verb starting at ``tokens[start]`` (inflections allowed on its first word),
        with the number of tokens it spans."""
        for length in range(min(self.max_verb_len, len(tokens) - start), 0, -1):
            head, rest = tokens[start], tuple(tokens[start + 1 : start + length])
            for base in lemma_candidates(head):
                sense = self.verbs.get((base, *rest))
                if sense is not None:
                    return sense, length
        return None


def _skill_for(contract: ContractView, seeds: tuple[str, ...]) -> str | None:
    """The skill whose name or hint verbs contain the most seeds (first in contract order on ties)."""
    best, best_score = None, 0
    for name, spec in contract.skills.items():
        words = {name.lower(), *(v.lower() for v in spec.hints.verbs)}
        score = sum(seed in words for seed in seeds)
        if score > best_score:
            best, best_score = name, score
    return best


def _target_param(spec: SkillView, role: Role) -> str | None:
    """The string parameter that names what the skill acts on: a place for navigation, a thing
    for perception and grasping. Found by its vocabulary classes, not its name."""
    wanted = PLACE_CLASSES if role == "navigate" else THING_CLASSES
    for name, param in spec.params.items():
        if param.type == "string" and any(v in wanted for v in param.vocabulary):
            return name
    return None


def _needs_empty_gripper(spec: SkillView) -> bool:
    """Whether the contract says this skill fails while something is held."""
    text = " ".join([spec.description, *spec.conditions.values()]).lower()
    return any(p in text for p in ("is holding", "gripper must be empty", "gripper is already full",
                                   "hold nothing", "holds nothing"))
