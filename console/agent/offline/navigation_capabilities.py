"""What a navigation robot cannot do: requests outside its contract are refused with the reason.

``navigation.yaml``'s ``capabilities`` lists what a mobile base with a detector may lack — speech,
an arm, doors, elevators, other floors, following people around, counting, pictures and messages,
switches — as verbs (counted where a command's verb stands) and words (counted anywhere but in a
remark). A capability is out of contract unless one of the robot's skills lists the verb among
its hint verbs. Phrases that look like one but are not ("carry on", "follow them with the camera",
"turn on the spot") are masked first, and so are the robot's own verb phrases, places and things,
except where the capability phrase names one ("call the elevator", "take the stairs").
"""

from __future__ import annotations

from console.agent.offline.navigation_entities import EntityIndex
from console.agent.offline.navigation_frames import Span
from console.agent.offline.navigation_lexicon import NavigationLexicon, Phrase, forms
from console.agent.offline.parse import Refusal
from console.contract_view import ContractView


class Capabilities:
    """The out-of-contract check for one robot."""

    def __init__(self, lexicon: NavigationLexicon, entities: EntityIndex, contract: ContractView) -> None:
        self.lx = lexicon
        self.entities = entities
        covered = {v.lower() for spec in contract.skills.values() for v in spec.hints.verbs}
        self.verbs: dict[Phrase, str] = {}
        self.words: dict[Phrase, str] = {}
        for capability, lists in lexicon.data["capabilities"].items():
            for verb in lists.get("verbs", []):
                if verb not in covered:
                    self.verbs.setdefault(tuple(verb.split()), capability)
            for word in lists.get("words", []):
                self.words.setdefault(tuple(word.split()), capability)
        own = [p for key in ("idioms", "in_place", "stay_in_place", "start_refs", "everywhere", "previous_refs",
                             "there_refs", "no_resume", "resume", "stop", "give_up", "no_retry", "ignore", "retry", "repeat", "persist",
                             "forever") for p in lexicon.data[key]]
        self.idioms = sorted((tuple(p.split()) for p in own), key=len, reverse=True)
        self.idioms_by_first: dict[str, list[Phrase]] = {}
        for idiom in self.idioms:
            self.idioms_by_first.setdefault(idiom[0], []).append(idiom)
        self.skills = ", ".join(contract.skills)
        self.by_first: dict[str, list[tuple[Phrase, str, bool]]] = {}
        for table, is_verb in ((self.verbs, True), (self.words, False)):
            for phrase, capability in table.items():
                heads = forms(phrase[0]) if is_verb else {phrase[0], phrase[0] + "s"} if len(phrase) == 1 \
                    else {phrase[0]}
                for head in heads:
                    self.by_first.setdefault(head, []).append((phrase, capability, is_verb))
        self.capability_words = {h for h, entries in self.by_first.items()
                                 if any(is_verb and len(p) == 1 for p, _, is_verb in entries)}

    def check(self, spans: list[Span], is_remark) -> None:
        for span in spans:
            tokens = [w for t in span.body for w in t.split("+")]
            remark = is_remark(tokens)
            masked = [False] * len(tokens)
            self._mask_idioms(tokens, masked)
            # phrases of two words or more first: they may hold a place ("call the elevator")
            for i in range(len(tokens)):
                if masked[i]:
                    continue
                for phrase, capability, is_verb in self.by_first.get(tokens[i], ()):
                    if is_verb and remark:
                        continue
                    if len(phrase) > 1 and tuple(tokens[i + 1 : i + len(phrase)]) == phrase[1:] and not any(
                            masked[i : i + len(phrase)]):
                        self._refuse(capability, " ".join(tokens[i : i + len(phrase)]))
            self._mask_known(tokens, masked)
            for i, word in enumerate(tokens):
                if masked[i]:
                    continue
                for phrase, capability, is_verb in self.by_first.get(word, ()):
                    if is_verb and remark:
                        continue
                    if len(phrase) == 1:
                        self._refuse(capability, word)

    def _refuse(self, capability: str, said: str) -> None:
        raise Refusal(f"this robot has no skill for {capability} ('{said}'); its skills are {self.skills}")

    def _mask_idioms(self, tokens: list[str], masked: list[bool]) -> None:
        for i in range(len(tokens)):
            k = self.lx.resume_at(tokens, i)  # "pick the round up where you left off" is no manipulation
            if k:
                for j in range(i, i + k):
                    masked[j] = True
            for idiom in self.idioms_by_first.get(tokens[i], ()):
                if tuple(tokens[i : i + len(idiom)]) == idiom:
                    for k in range(i, i + len(idiom)):
                        masked[k] = True
                    break

    def _mask_known(self, tokens: list[str], masked: list[bool]) -> None:
        i = 0
        while i < len(tokens):
            verb = self.lx.verb_at(tokens, i)
            mention = self.entities.mention(tokens, i)
            length = max(verb[1] if verb else 0, (mention.end - i) if mention else 0)
            if verb and verb[1] < 2 and not mention:
                length = 0 if self._is_capability_word(tokens[i]) else length
            for k in range(i, i + length):
                masked[k] = True
            i += max(length, 1)

    def _is_capability_word(self, word: str) -> bool:
        return word in self.capability_words
