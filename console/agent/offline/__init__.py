"""The offline synthesizer: operator command -> behavior tree, with no network and no model.

It learns the robot only from a :class:`~console.contract_view.ContractView` — skills and their
hint verbs, permitted operators, rootstocks, the world vocabulary and the contract's aliases — and,
once per command, the robot's own state (``robot_state.py``). It never invents a name: a phrase
that grounds to nothing in the vocabulary is refused, with the reason. The pipeline (stages in
docs/agents.md):

``normalize`` (noise, contractions, typos) -> ``segment`` (clauses) -> ``grounding`` (names) ->
frames (``parse`` for a manipulator; ``navigation`` for a BT.CPP mobile base) -> ``plan`` (searches,
errands, fallbacks) -> ``compose`` (memory sequences and selectors from operators, or filled rootstocks).

    synth = OfflineSynthesizer(view)
    result = synth.synthesize("Search pantry, then fridge for bread. If found, pick it up.")
    result.tree, result.refusal, result.notes, result.rootstock
"""

from __future__ import annotations

import re
from typing import Any

from pydantic import BaseModel, Field

from console.agent.offline.compose import Composer
from console.agent.offline.grounding import Grounder
from console.agent.offline.english import FILLERS, OUT_OF_CONTRACT
from console.agent.offline.lexicon import Lexicon
from console.agent.offline.normalize import Normalizer, contract_words, english_words
from console.agent.offline.parse import ClauseParser, Refusal
from console.agent.offline.plan import Planner, order_clauses
from console.agent.offline.navigation import NavigationSynthesizer, is_btcpp
from console.agent.offline.robot_state import RobotState
from console.contract_view import ContractView

__all__ = ["OfflineSynthesizer", "Refusal", "Synthesis"]


class Synthesis(BaseModel):
    """One synthesis attempt: a tree, or a refusal that says what is missing."""

    tree: dict[str, Any] | None = None
    """PyTrees JSON spec ``{"root": ...}``, or None when refused."""
    refusal: str | None = None
    """Why no tree was made, naming what is missing; None when a tree is given."""
    notes: list[str] = Field(default_factory=list)
    """Said back to the operator: typo readings, guesses, rootstocks used."""
    rootstock: str | None = None
    """The (first) rootstock that was filled, if any."""
    format: str = "json"
    """The format of ``tree``: a JSON spec (for BT.CPP robots, with BT.CPP operator names)."""


class OfflineSynthesizer:
    """The embedded default agent backend: deterministic, fast, contract-grounded."""

    name = "offline"

    def __init__(self, contract: ContractView) -> None:
        self.contract = contract
        self.lexicon = Lexicon.from_contract(contract)
        protected = frozenset(w for phrase in self.lexicon.verbs for w in phrase) | FILLERS | frozenset(
            w for phrase in OUT_OF_CONTRACT for w in phrase.split())
        self.grounder = Grounder(contract.vocabulary, protected=protected)
        self.normalizer = Normalizer(contract_words(contract, self.lexicon), own_words=english_words())
        self.composer = Composer(contract, self.lexicon)
        self.world = RobotState()
        self.navigation = NavigationSynthesizer(contract) if is_btcpp(contract) else None

    def synthesize(self, prompt: str, feedback: list[dict[str, Any]] | None = None,
                   world: dict[str, Any] | None = None) -> Synthesis:
        """A tree for ``prompt``; with ``feedback`` (the gate's errors on the previous attempt),
        the same tree repaired where the gate's hints allow it. ``world`` is the robot's current
        world state (its get_world_state answer): where it stands and what is closed."""
        self.world = RobotState.from_world(world)
        result = self._synthesize(prompt)
        if feedback and result.tree is not None:
            return self._repair(result, feedback)
        return result

    def _synthesize(self, prompt: str) -> Synthesis:
        if self.navigation is not None:
            try:
                tree = self.navigation.synthesize(prompt, start=self.world.place)
            except Refusal as refusal:
                return Synthesis(refusal=str(refusal), notes=_unique(self.navigation.notes))
            return Synthesis(tree=tree, notes=_unique(self.navigation.notes), rootstock=self.navigation.rootstock)
        if self.contract.format != "json":
            return Synthesis(refusal=f"the offline synthesizer writes PyTrees JSON trees; this robot "
                                     f"reads {self.contract.format}")
        normalized = self.normalizer.normalize(prompt)
        parser = ClauseParser(self.lexicon, self.grounder, start=self.world.place, robot=self.world)
        parser.notes.extend(normalized.notes)
        try:
            clauses = parser.parse(normalized.joined)
            planner = Planner(self.lexicon, self.grounder, parser.notes, start=self.world.place, robot=self.world)
            self.composer.state = self.world
            items = planner.plan(order_clauses(clauses))
            self.composer.closed = set(planner.closed) if "open" not in planner.forbidden else set()
            self.composer.retries = dict(parser.retries)
            self.composer.time_limit = parser.time_limit
            tree = self.composer.compose(items)
            self._check_operators(tree)
        except Refusal as refusal:
            return Synthesis(refusal=str(refusal), notes=_unique(parser.notes))
        notes = list(parser.notes)
        used = list(dict.fromkeys(self.composer.used))
        notes += [f"used rootstock {name}" for name in used]
        return Synthesis(tree=tree, notes=_unique(notes), rootstock=used[0] if used else None)

    def _check_operators(self, tree: dict[str, Any]) -> None:
        """Refuse rather than submit a tree with an operator this robot does not permit."""
        permitted = set(self.contract.operators)
        for op in self.contract.operators.values():
            permitted.update(op.aliases)
        for node in _walk(tree["root"]):
            kind = node.get("decorator") if node.get("type") == "decorator" else node.get("type")
            if kind not in permitted:
                raise Refusal(f"this robot does not permit the '{kind}' operator, which this task needs")

    def _repair(self, result: Synthesis, feedback: list[dict[str, Any]]) -> Synthesis:
        """Apply the gate's "did you mean 'x'" hints to the names in the tree; refuse when the
        feedback holds nothing this synthesizer can act on."""
        swaps: dict[str, str] = {}
        for problem in feedback:
            if problem.get("code") != "unknown_vocabulary":
                continue
            bad = re.search(r"'([^']+)'", str(problem.get("message", "")))
            good = re.search(r"did you mean '([^']+)'", str(problem.get("hint", "")))
            if bad and good:
                swaps[bad.group(1)] = good.group(1)
        if not swaps:
            reasons = "; ".join(str(p.get("message", p.get("code", ""))) for p in feedback) or "no reason given"
            return Synthesis(refusal=f"the robot's gate rejected the tree and I cannot repair it: {reasons}",
                             notes=result.notes)
        tree = _substitute(result.tree, swaps)
        notes = result.notes + [f"replaced '{a}' with '{b}' as the gate suggested" for a, b in sorted(swaps.items())]
        return Synthesis(tree=tree, notes=notes, rootstock=result.rootstock, format=result.format)


def _walk(node: dict[str, Any]):
    yield node
    for child in node.get("children", []):
        yield from _walk(child)
    if "child" in node:
        yield from _walk(node["child"])


def _substitute(value: Any, swaps: dict[str, str]) -> Any:
    if isinstance(value, str):
        return swaps.get(value, value)
    if isinstance(value, list):
        return [_substitute(v, swaps) for v in value]
    if isinstance(value, dict):
        return {k: (_substitute(v, swaps) if k != "type" else v) for k, v in value.items()}
    return value


def _unique(notes: list[str]) -> list[str]:
    return list(dict.fromkeys(notes))
