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

from console.agent.offline.english import BACK_VERBS, SYNONYMS, TRANSFER_VERBS, lemma_candidates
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
