"""The offline synthesizer's path for navigation + perception robots (BehaviorTree.CPP operators).

One clause grammar, stage by stage, each its own module:

1. ``normalize`` (shared): case, contractions, shorthand, emoji, arrows, typos towards the
   contract's words (said back in a note); here also "than" typed for "then", and "the next" /
   "the second" kept from being read as connectives ("the next visitor", "on the second lap");
2. ``segment`` (shared): sentences and clauses at connectives; the clauses are aligned back to the
   tokens so each keeps the exact connective words in front of it ("until" is not "when");
3. ``navigation_entities``: waypoints, detection classes, the contract's aliases, groups,
   references ("there", "back", "where you started");
4. ``navigation_capabilities``: what no skill covers (speech, an arm, doors, elevators, other
   floors, ...) is refused with the reason; ``navigation_frames``: one frame per clause (skill
   from the contract's hint verbs; destinations, exclusions, counts, durations, conditions),
   refusing any left-over word that carries meaning, quoted;
5. ``navigation_plan``: the frames composed (sequence, fallback, reactive fallback, repeat,
   timeout, wait-up-to with an else-branch, retries with give-up, exclusions, returns);
6. ``navigation_tree``: the tree from the contract's skills and permitted operators, and
   ``navigation_rootstocks``: the contract's rootstocks where they are that same tree (M-Core).

The robot is learned only from its :class:`~console.contract_view.ContractView`; the trees are JSON
specs with BT.CPP operator names, which the gate reads with the robot's semantics.

    synth = NavigationSynthesizer(view)
    tree = synth.synthesize("Patrol the lab and the kitchen twice, then come back", start="nrg_entrance")
    synth.notes, synth.rootstock
"""

from __future__ import annotations

import logging
from typing import Any

from console.agent.offline.english import INTERJECTIONS, SELF_CORRECTING
from console.agent.offline.navigation_capabilities import Capabilities
from console.agent.offline.navigation_entities import EntityIndex, Place, Thing
from console.agent.offline.navigation_frames import ClauseReader, Frame, Span
from console.agent.offline.navigation_lexicon import NavigationLexicon
from console.agent.offline.navigation_plan import Planner
from console.agent.offline.navigation_rootstocks import RootstockFitter
from console.agent.offline.navigation_tree import TreeBuilder
from console.agent.offline.normalize import PUNCTUATION, Normalizer, contract_words, english_words, language
from console.agent.offline.parse import Refusal
from console.agent.offline.phrases import PhraseSet
from console.agent.offline.segment import SENTENCE_ENDS, SOFT_CUTS, match_connective, split
from console.contract_view import ContractView

__all__ = ["BTCPP_CONTROLS", "NavigationSynthesizer", "is_btcpp"]

log = logging.getLogger(__name__)

BTCPP_CONTROLS = ("Sequence", "Fallback", "ReactiveSequence", "ReactiveFallback")
"""Names that mark a contract's operators as BehaviorTree.CPP's."""

GLUED_CONNECTIVES = (("the", "moment"), ("the", "minute"), ("the", "second"))


def is_btcpp(contract: ContractView) -> bool:
    """Whether the contract's operators are BehaviorTree.CPP's control nodes."""
    return any(name in contract.operators for name in BTCPP_CONTROLS)


class NavigationSynthesizer:
    """Operator command -> JSON-spec tree with BT.CPP operators, or a Refusal naming what is missing."""

    def __init__(self, contract: ContractView) -> None:
        self.contract = contract
        self.lexicon = NavigationLexicon(contract)
        self.entities = EntityIndex(contract, self.lexicon)
        self.reader = ClauseReader(self.lexicon, self.entities, extra_filler=[])
        own = {w for w in self.reader.known if w.isalpha()}
        own |= {w + "s" for w in contract_words(contract) if w.isalpha()}  # "the entrances" is not a typo
        self.normalizer = Normalizer(contract_words(contract), own_words=set(english_words()) | own)
        self.normalizer.abbreviations = {**self.normalizer.abbreviations, **self.lexicon.data["abbreviations"]}
        self.capabilities = Capabilities(self.lexicon, self.entities, contract)
        self.builder = TreeBuilder(contract, self.lexicon)
        self.fitter = RootstockFitter(contract)
        self.subjects = frozenset(self.lexicon.data["subjects"]) | {
            w for p in self.entities.things for w in p}
        self.units = frozenset(w for words in self.lexicon.data["units"].values() for w in words)
        self.duration_passes = PhraseSet(tuple(p.split()) for p in self.lexicon.data["duration_passes"])
        self.search_verbs = frozenset(self.lexicon.data["search_place_verbs"])
        self.robot_name = contract.robot.lower()
        self.turn_words = frozenset(("spin", "turn", "rotate", "pivot"))
        self.angle_units = frozenset(("degrees", "degree", "deg", "radians", "rad", "°"))
        self.social = PhraseSet(tuple(p.split()) for p in language()["social_leads"])
        self.notes: list[str] = []
        self.rootstock: str | None = None
        self.frames: list[Frame] = []

    def synthesize(self, prompt: str, start: str | None = None) -> dict[str, Any]:
        """The tree for ``prompt``; ``start`` is the waypoint the robot stands at, if known. Raises
        :class:`Refusal` with the reason when the request cannot be honoured."""
        try:
            return self._synthesize(prompt, start)
        except Refusal:
            raise
        except Exception as error:  # a reading this grammar has not foreseen: refuse, never run a guess
            log.exception("navigation synthesis failed on %r", prompt)
            raise Refusal(f"I could not read this request ({type(error).__name__}); please rephrase it") from error

    def _synthesize(self, prompt: str, start: str | None) -> dict[str, Any]:
        self.notes = []
        self.rootstock = None
        normalized = self.normalizer.normalize(prompt)
        self.notes.extend(normalized.notes)
        tokens = self._prepare(normalized.tokens)
        spans = self._without_chatter(self.segment(tokens))
        try:
            self.capabilities.check(spans, self._remark)
        except Refusal as missing:
            place = self._unknown_place(spans)
            raise Refusal(f"{place}; and {missing}" if place else str(missing)) from None
        self.frames = [self.reader.read(span) for span in spans]
        planner = Planner(self.lexicon, self.entities, start, self.notes)
        steps = planner.plan(self.frames)
        tree = self.builder.build(steps, planner.uses_start)
        fitted = self.fitter.fit(tree)
        used = list(dict.fromkeys(self.fitter.used))
        self.notes.extend(f"used rootstock {name}" for name in used)
        self.rootstock = used[0] if used else None
        return fitted

    def _without_chatter(self, spans: list[Span]) -> list[Span]:
        """Sentences that only make conversation ("Hope you're charged up!"): they start as small
        talk does and name no place, class or number; dropped, with a note."""
        sentences: dict[int, list[Span]] = {}
        for span in spans:
            sentences.setdefault(span.sentence, []).append(span)
        if len(sentences) < 2:
            return spans
        kept: list[Span] = []
        said: set[str] = set()
        for group in sentences.values():
            words = [t for span in group for t in [*span.lead, *span.body]]
            named = {m.entity.name for i in range(len(words)) if (m := self.entities.mention(words, i)) is not None
                     and isinstance(m.entity, Place) and m.entity.kind == "waypoint"}
            if words[:1] and words[0] in ("yeah", "yes", "yep", "yup", "right", "exactly", "correct") and named \
                    and named <= said and len(words) <= 5:
                self.notes.append(f"read '{' '.join(words)}' as agreeing with what was said")  # "... the kitchen. Yeah, kitchen."
                continue
            said |= named
            if self.social.match(words, 0) is not None and not any(
                    self.entities.mention(words, i) is not None or self.lexicon.data["numbers"].get(w) is not None
                    or w.isdigit() for i, w in enumerate(words)):
                self.notes.append(f"read '{' '.join(words)}' as chatter")
                continue
            kept.extend(group)
        return kept or spans

    def _unknown_place(self, spans: list[Span]) -> str | None:
        """A place the map does not have, said in a request that is refused anyway (both are told)."""
        for span in spans:
            try:
                self.reader.read(span)
            except Refusal as refusal:
                if "is not a waypoint" in str(refusal):
                    return str(refusal)
        return None

    # ------------------------------------------------------------------ before segmenting

    def _purpose_of_visitor(self, tokens: list[str]) -> list[str]:
        """"until someone comes to buy something": why the visitor comes is not where the robot goes."""
        for i in range(len(tokens) - 2):
            if tokens[i] in ("comes", "come", "arrives", "arrive", "shows", "walks", "stops", "drops") \
                    and tokens[i + 1] == "to" and tokens[i + 2] not in ("the", "a", "an", "my", "your", "our", "you") \
                    and self.entities.mention(tokens, i + 2) is None:
                j = i + 2
                while j < len(tokens) and tokens[j] not in PUNCTUATION and tokens[j] not in ("and", "then", "or"):
                    j += 1
                self.notes.append(f"read '{' '.join(tokens[i + 1 : j])}' as why they come, not where to go")
                return [*tokens[: i + 1], *tokens[j:]]
        return tokens

    def _can_see(self, tokens: list[str]) -> list[str]:
        """"if you can see a chair": can (or could) before a verb of seeing says no more than the verb."""
        see = {p.split()[0] for p in self.lexicon.data["see_verbs"]}
        out: list[str] = []
        i = 0
        while i < len(tokens):
            token = tokens[i]
            if token in ("can", "could", "do", "did") and out[-1:] == ["you"] and i + 1 < len(tokens):
                if tokens[i + 1] in see and token in ("can", "could"):
                    i += 1
                    continue  # "if you can see a chair": if you see one
                if tokens[i + 1] == "not" and i + 3 < len(tokens) and tokens[i + 2] in see:
                    # "if you can not / do not see anyone (a backpack)": if you see nobody (no backpack)
                    what = tokens[i + 3]
                    if what in ("anyone", "anybody", "someone", "somebody"):
                        out += [tokens[i + 2], "nobody"]
                        i += 4
                        continue
                    if what in ("a", "an", "any", "the"):
                        out += [tokens[i + 2], "no"]
                        i += 4
                        continue
            out.append(token)
            i += 1
        return out

    def _place_for_thing(self, tokens: list[str]) -> list[str]:
        """"check the vending machine for a backpack": go there and look for one."""
        for i, token in enumerate(tokens):
            if token not in self.search_verbs:
                continue
            place = self.entities.mention(tokens, i + 1)
            if place is None or not isinstance(place.entity, Place) or place.entity.kind != "waypoint" \
                    or tokens[place.end : place.end + 1] != ["for"]:
                continue
            thing = self.entities.mention(tokens, place.end + 1)
            if thing is not None and isinstance(thing.entity, Thing):
                return [*tokens[:i], "go", "to", *tokens[i + 1 : place.end], "and", "check", "for",
                        *self._place_for_thing(tokens[place.end + 1 :])]
        return tokens

    def _idioms(self, tokens: list[str]) -> list[str]:
        """Word groups read as one before segmenting, so that a connective inside them does not cut the
        clause: "if so" / "if there is" (the one looked for), "go check" (the check says where),
        "the first place" (a stop, not "first"), "as long as it takes" (no limit, not "as long as"),
        "Hey Panther" (the robot's name), "spin 180" (degrees), "during that time" (in that time),
        "after each failed try" (each time), "if it doesn't work the first time" (on the first try)."""
        out: list[str] = []
        i = 0
        while i < len(tokens):
            if tokens[i] == "if" and (tokens[i + 1 : i + 2] in (["so"], ["yes"]) and tokens[i + 2 : i + 3] in ([","], [])
                                      or tokens[i + 1 : i + 3] in (["there", "is"], ["there", "are"])
                                      and tokens[i + 3 : i + 4] in ([","], [], ["."])):
                out += ["if", "you", "see", "one"]  # "If there is, face them" / "if so, ...": the one looked for
                i += 2 if tokens[i + 1] in ("so", "yes") else 3
                continue
            if tokens[i] == "go" and i + 1 < len(tokens):
                k = i + 1 + (tokens[i + 1] == "and")
                verb = self.lexicon.verb_at(tokens, k)
                if verb is not None and verb[0].role in ("check", "watch", "search", "face", "spin") and not (
                        tokens[k] in ("check",) and tokens[k + 1 : k + 2] in (["on"], ["out"])):
                    i = k  # "could you go check whether anyone is at the elevator": the check says where
                    continue
            if tokens[i : i + 2] in (["the", "first"], ["that", "first"]) and tokens[i + 2 : i + 3] in (
                    ["place"], ["stop"], ["waypoint"], ["spot"], ["one"], ["location"]) and out[-1:] in (["to"], ["at"]):
                out.append("+".join(tokens[i : i + 3]))  # "back to the first place": the first stop, not "first"
                i += 3
                continue
            if tokens[i : i + 5] == ["as", "long", "as", "it", "takes"]:
                i += 5  # "wait as long as it takes for someone": no time limit (not the connective "as long as")
                if out[-1:] == ["for"]:
                    out.pop()
                continue
            if tokens[i] in ("hey", "hi", "hello", "ok", "okay", "yo") and tokens[i + 1 : i + 2] == [self.robot_name]:
                out.append(tokens[i])  # "Hey Panther, ...": the robot's own name
                i += 2
                continue
            if tokens[i] in self.turn_words and i + 1 < len(tokens) and tokens[i + 1] in ("45", "90", "135", "180", "270", "360", "720") \
                    and (i + 2 >= len(tokens) or tokens[i + 2] not in self.angle_units):
                out += [tokens[i], tokens[i + 1], "degrees"]  # "spin 180": degrees
                i += 2
                continue
            if tokens[i] == "during" and tokens[i + 1 : i + 3] in (["that", "time"], ["the", "wait"], ["that", "wait"]):
                out += ["in", "that", "time"]  # "if you see a chair during that time": within the wait
                i += 3
                continue
            if out[-1:] and out[-1] in ("work", "succeed", "fails", "failed", "fail") and tokens[i : i + 3] in (
                    ["the", "first", "time"], ["on", "the", "first"]):
                k = i + 3 + (tokens[i + 3 : i + 4] in (["try"], ["go"], ["attempt"]))
                out.append("the+first+time")
                i = k
                continue
            if tokens[i] == "after" and tokens[i + 1 : i + 2] in (["each"], ["every"]):
                k = i + 2 + (tokens[i + 2 : i + 3] in (["failed"], ["unsuccessful"], ["bad"]))
                if tokens[k : k + 1] in (["try"], ["attempt"], ["go"], ["failure"], ["fail"]):
                    out += ["each", "time"]
                    i = k + 1
                    continue
            out.append(tokens[i])
            i += 1
        return out

    def _bare_not(self, tokens: list[str]) -> list[str]:
        """"Not go to vending machine": a clause that starts with "not" and a verb is "do not" that verb;
        one that starts with "forward" and a distance ("then forward 3 m") drives forward."""
        out: list[str] = []
        for i, token in enumerate(tokens):
            starts = i == 0 or tokens[i - 1] in PUNCTUATION or tokens[i - 1] in ("then", "and")
            if token == "not" and starts and self.lexicon.verb_at(tokens, i + 1) is not None:
                out.append("do")
            if token in self.lexicon.data["forward_words"] and starts and i + 1 < len(tokens) and (
                    tokens[i + 1].replace(".", "", 1).isdigit() or tokens[i + 1] in self.lexicon.data["numbers"]):
                out.append("drive")  # "then forward 3 m": a drive forward
            out.append(token)
        return out

    def _taken_back(self, tokens: list[str]) -> list[str]:
        """"Go to the vending machine, no sorry, the kitchen, ...": a correction set off by commas
        after a place replaces that place with the one after it; followed by a new order ("..., no
        wait, go to the kitchen") it replaces the order before it. Said back in a note."""
        for i in range(1, len(tokens)):
            if tokens[i - 1] not in (",", ".", "!", ";") or not (tokens[i] in INTERJECTIONS or tokens[i : i + 2] == ["i", "mean"]):
                continue  # (", no sorry, the kitchen", ". No wait, the kitchen.")
            j = i
            while j < len(tokens) and (tokens[j] in INTERJECTIONS or tokens[j] == "," or tokens[j : j + 2] == ["i", "mean"]
                                       or tokens[j] == "mean" and tokens[j - 1] == "i"):
                j += 1
            run = tokens[i:j]
            if not (("," in run or tokens[i - 1] != ",") and set(run) & SELF_CORRECTING or "mean" in run) or j >= len(tokens) \
                    or tokens[i - 1] != "," and "," not in run and not (set(run) & {"no", "nope", "sorry", "oops"}):
                continue
            before = next((m for k in range(max(0, i - 8), i - 1) if (m := self.entities.mention(tokens, k))
                           is not None and m.end == i - 1), None)
            after = self.entities.mention(tokens, j)
            if before is not None and after is not None and type(before.entity) is type(after.entity):
                said = " ".join(tokens[before.start : after.end])
                self.notes.append(f"read '{said}' as a correction: '{' '.join(tokens[j : after.end])}'")
                return self._taken_back([*tokens[: before.start], *tokens[j:]])
            if self.lexicon.verb_at(tokens, j) is not None:
                start = max((k + 1 for k in range(i - 1) if tokens[k] in PUNCTUATION), default=0)
                self.notes.append(f"read '{' '.join(tokens[start:j])}' as taken back")
                return self._taken_back([*tokens[:start], *tokens[j:]])
        return tokens

    def _prepare(self, tokens: list[str]) -> list[str]:
        """"than" typed for "then"; "the next visitor", "the second lap" kept in one piece; "the west
        and east ends of the hallway" said as both ends."""
        tokens = self._duration_passes(self._purpose_of_visitor(_both_ends(self._heading(self._taken_back(self._bare_not(self._can_see(self._place_for_thing(self._idioms(tokens)))))))))
        out: list[str] = []
        confusables = self.lexicon.data.get("confusables", {})
        for i, token in enumerate(tokens):
            rule = confusables.get(token)
            if rule is not None:
                before = out[-1] if out else ""
                if not (before in rule.get("unless_after", []) or before.endswith("er")):
                    self.notes.append(f"read '{token}' as '{rule['read']}'")
                    token = rule["read"]
            out.append(token)
        forever = sorted((tuple(p.split()) for p in self.lexicon.data["forever"] if p.startswith("until ")),
                         key=len, reverse=True)
        unglued: list[str] = []
        k = 0
        while k < len(out):
            phrase = next((p for p in forever if tuple(out[k : k + len(p)]) == p), None)
            if phrase is not None:
                unglued.append("+".join(phrase))  # "until I say stop": forever, not a condition
                k += len(phrase)
                continue
            unglued.append(out[k])
            k += 1
        out = unglued
        concessive = {tuple(p.split()) for p in self.lexicon.data["concessive"]}
        merged: list[str] = []
        for token in out:
            if merged and merged[-1] == "even" and ("even", token) in concessive and token != "if":
                merged.append("if")  # "even when", "even though": said as "even if", which the segmenter cuts at
                continue
            merged.append(token)
        out = merged
        glued: list[str] = []
        i = 0
        while i < len(out):
            pair = tuple(out[i : i + 2])
            after = out[i + 2] if i + 2 < len(out) else ""
            before = glued[-1] if glued else ""
            if pair in (("the", "next"), ("once", "more"), ("once", "again"), ("by", "then")) or (pair in GLUED_CONNECTIVES and after and after not in self.subjects
                                           and after not in PUNCTUATION) or (
                    pair == ("the", "second") and before in ("on", "in", "during", "for")):  # "on the second": a lap
                glued.append("+".join(pair))
                i += 2
                continue
            if out[i] == "once" and glued and glued[-1] not in PUNCTUATION and (
                    i + 1 == len(out) or out[i + 1] in PUNCTUATION or out[i + 1] in ("then", "and", "only", "over")):
                glued.append("one+time")  # "patrol the entrances once, then ...": one time, not the connective
                i += 1
                continue
            glued.append(out[i])
            i += 1
        return glued

    def _heading(self, tokens: list[str]) -> list[str]:
        """"Security sweep please: every waypoint once, ...": a few words before a colon that name no
        place, number or thing are the topic of what follows, said back in a note."""
        if ":" not in tokens:
            return tokens
        k = tokens.index(":")
        head, body = tokens[:k], tokens[k + 1 :]
        rounds = self._counted_rounds(head, body)
        if rounds is not None:
            return rounds
        if not head or len(head) > 4 or not body or any(ch.isdigit() for t in head for ch in t) or any(
                self.entities.mention(tokens, i) is not None for i in range(k)) or not any(
                self.lexicon.verb_at(body, i) is not None for i in range(len(body))) \
                or self.lexicon.verb_at(head, 0) is not None:
            return tokens  # (a heading that is the order itself stays: "Patrol: the lab and the kitchen")
        self.notes.append(f"read '{' '.join(head)}' as the topic of what follows")
        return body

    def _counted_rounds(self, head: list[str], body: list[str]) -> list[str] | None:
        """"Do two laps: the west end, then the east end." - a count of rounds before a colon and a
        sentence after it that only lists places: those places are each round's stops, read as
        "do two laps of the west end, the east end"."""
        numbers = self.lexicon.data["numbers"]
        tours = self.lexicon.data["tour_nouns"]
        if not (set(head) & set(tours) and any(t in numbers or t.isdigit() for t in head)):
            return None
        end = next((i for i, t in enumerate(body) if t in (".", "!", "?", ";")), len(body))
        listed = body[:end]
        last = max((i for i, t in enumerate(listed) if t == ","), default=-1)
        if last >= 0 and set(listed[last:]) & set(tours) and not any(
                isinstance(getattr(self.entities.mention(listed, i), "entity", None), Place)
                for i in range(last, len(listed))):
            listed = listed[:last]  # "..., that's one round": the list was the round
        listed = [t for t in listed if t not in ("then", "and", "after", "that", "next", "finally")]
        head = [t for t in head if t not in ("please", "pls")]
        if not any(self.entities.mention(listed, i) is not None for i in range(len(listed))) or any(
                self.lexicon.verb_at(listed, i) is not None for i in range(len(listed))):
            return None
        return [*head, "of", *listed, *body[end:]]

    def _duration_passes(self, tokens: list[str]) -> list[str]:
        """"until two minutes pass", "till 30 seconds are up": for that long (a time limit, not a
        condition on something seen)."""
        out = list(tokens)
        for i in range(len(out)):
            if out[i] not in ("until", "till"):
                continue
            unit = next((k for k in range(i + 2, min(i + 6, len(out))) if out[k] in self.units), None)
            if unit is None:
                continue
            tail = self.duration_passes.match(out, unit + 1)
            if tail is not None:
                return [*out[:i], "for", *out[i + 1 : unit + 1], *out[unit + 1 + len(tail) :]]
        return out

    # ------------------------------------------------------------------ segmenting

    def segment(self, tokens: list[str]) -> list[Span]:
        """Clauses with the exact words in front of each (aligned back onto the tokens)."""
        clauses = split(tokens, self._starts_clause)
        spans: list[Span] = []
        cursor = 0
        previous: Span | None = None
        for index, clause in enumerate(clauses):
            first = clause.tokens[0]
            begin = next((k for k in range(cursor, len(tokens)) if tokens[k] == first), cursor)
            k = begin
            for word in clause.tokens:
                while k < len(tokens) and tokens[k] != word:
                    k += 1
                k += 1
            end = min(k, len(tokens))
            gap = tokens[cursor:begin]
            tail: list[str] = []
            if previous is not None and gap:
                cut = next((g for g, t in enumerate(gap) if t in SOFT_CUTS or t in SENTENCE_ENDS or t in "()"),
                           None)
                head = gap[:cut] if cut is not None else []
                if head and match_connective(head, 0) and match_connective(head, 0)[0] in ("first",):
                    tail = head
                    gap = gap[len(head):]
                previous.tail = tail
            lead = [t for t in gap if t not in PUNCTUATION]
            span = Span(index, lead, tokens[begin:end], set(clause.markers), clause.sentence, clause.aside)
            spans.append(span)
            previous = span
            cursor = end
        if previous is not None:
            rest = [t for t in tokens[cursor:] if t not in PUNCTUATION]
            previous.tail = rest
        return spans

    def _starts_clause(self, tokens: list[str], j: int) -> bool:
        """Whether a new clause (a command, a condition, a remark) begins at ``tokens[j]``."""
        k = j
        while k < len(tokens) and tokens[k] in ("please", "just", "also", "then", "now", "kindly", "so"):
            k += 1
        for phrase in self.reader.modal:
            if tuple(tokens[k : k + len(phrase)]) == phrase:
                k += len(phrase)
                break
        if k >= len(tokens):
            return False
        word = tokens[k]
        nxt = tokens[k + 1] if k + 1 < len(tokens) else ""
        if word == "back":
            return nxt in ("up", "off", "away")
        place = self.entities.mention(tokens, k)
        if place is not None and isinstance(place.entity, Place) and j >= 2 and tokens[j - 1] == "," \
                and tokens[j - 2] in self.units:
            return True  # "kitchen entrance, wait 15 s, vending machine, ...": the next stop
        if word in ("each", "every", "any") and nxt == "time" or word in ("should", "whenever"):
            return True
        if word in ("i", "we", "they", "he", "she", "it") and (nxt in self.reader.statement_verbs or nxt.endswith(
                ("s", "ed"))):
            return True
        if word in ("do", "repeat", "try", "give", "keep", "retry", "skip", "avoid", "leave", "no", "stay",
                    "have", "make", "take", "let", "tell", "say", "ask", "open", "pick", "grab", "bring",
                    "follow", "count", "call", "snap", "send", "email", "wheel", "push", "climb", "turn"):
            return True
        for kind, table in self.reader.phrase_kinds:
            if kind in ("in_place", "periodic", "pan", "each_time", "in_that_time", "in_way", "forever", "next_one",
                        "bound"):
                continue
            if any(tuple(tokens[k : k + len(p)]) == p for p in table) and not (kind == "exclude" and word in (
                    "not", "without", "except", "besides", "but")):
                return True
        verb = self.lexicon.verb_at(tokens, k)
        if verb is not None and not self.reader._noun_use(tokens, k):
            return True
        return False

    def _remark(self, tokens: list[str]) -> bool:
        i = 0
        for phrase in self.reader.modal:
            if tuple(tokens[: len(phrase)]) == phrase:
                i = len(phrase)
                break
        return self.reader._is_remark(tokens, i)


def _both_ends(tokens: list[str]) -> list[str]:
    """"the west and east ends of the hallway" -> "the west end of the hallway and the east end of the
    hallway": each modifier with the noun it shares, so each names a place of its own."""
    for i in range(len(tokens) - 5):
        a, conj, b, noun, of = tokens[i : i + 5]
        if conj == "and" and noun in ("ends", "sides", "parts", "halves") and of == "of":
            j = i + 5
            k = j + 1 if j < len(tokens) and tokens[j] == "the" else j
            if k < len(tokens):
                rest = tokens[k : k + 1]
                single = noun[:-1] if noun != "halves" else "half"
                return [*tokens[:i], a, single, "of", "the", *rest, "and", "the", b, single, "of", "the", *rest,
                        *tokens[k + 1 :]]
    return tokens
