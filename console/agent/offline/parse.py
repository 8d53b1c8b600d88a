"""Operator command -> clauses: a small parser, not a template matcher.

1. ``tokenize``: lower-case words, contractions expanded, sentences split at . ; ! ? :
2. ``split_clauses``: a sentence is cut at connectives ("then", "if", "otherwise", "either way",
   "only if needed", "after", "before", "while", ...) and at "and"/"," when a new verb follows
   (so "the bread and the butter" stays one noun phrase). Each clause keeps its markers.
3. ``ClauseParser.parse``: per clause, strip politeness ("could you please"), negation and
   adverbs, find the verb in the contract-derived lexicon (or recognise a statement such as "I'm in
   the office" or "the bread is in the pantry"), then read its arguments: a direct object and
   prepositional phrases, each noun phrase grounded against the vocabulary. Pronouns are resolved
   in text order ("it" = the last thing mentioned, "there" = the last place).

What a clause *means* for the robot (search, fetch, deliver, fallback) is decided in ``plan.py``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace

from rapidfuzz.distance import OSA

from console.agent.offline.grounding import DETERMINERS, GENERIC_HEADS as GENERIC_WORDS, Entity, Grounder
from console.agent.offline.english import (
    SYNONYMS,
    BULK_LEADS,
    ENUMERATORS,
    GIVE_UP,
    GOAL_PREDICATES,
    GOING,
    HEDGES,
    INTERJECTIONS,
    KEEP_OUT,
    OBLIGATIONS,
    SELF_CORRECTING,
    STATE_GOALS,
    UNSURE_LEADS,
    ABSENCE,
    ANY_WORDS,
    AUX_PAIRS,
    CLOSED_WORDS,
    COPULA_FILLERS,
    COPULAS,
    EMPTY_HANDED,
    EVERYWHERE,
    FILLERS,
    GOAL_VERBS,
    HOLD_WORDS,
    IN_HAND,
    LEAD_INS,
    MAX_NEG,
    MAX_PREP,
    NEGATIONS,
    NOOPS,
    OPERATOR_WORDS,
    OUT_OF_CONTRACT,
    PARTICIPLES,
    PARTICLES,
    PLACE_PRONOUNS,
    PLURAL_PRONOUNS,
    PREPOSITIONS,
    PRONOUNS,
    QUANTIFIERS,
    SEARCH_PLACE_FIRST,
    STRONG,
    TRAILING,
    lemma_candidates,
    match_marker,
)
from console.agent.offline.lexicon import Lexicon, VerbSense
from console.agent.offline.normalize import is_common_english, language
from console.agent.offline.phrases import PhraseSet
from console.agent.offline.robot_state import RobotState

LANGUAGE = language()
"""The pipeline's English (language.yaml), read once."""


class Refusal(Exception):
    """The command asks for something outside the contract; the message says what is missing."""


# ---------------------------------------------------------------------------- tokens

_CONTRACTIONS = [
    (r"\bcan't\b", "can not"), (r"\bcannot\b", "can not"), (r"\bwon't\b", "will not"),
    (r"\bshan't\b", "shall not"), (r"n't\b", " not"), (r"'m\b", " am"), (r"'re\b", " are"),
    (r"\blet's\b", "let us"), (r"\b(it|there|that|what|where|here|who)'s\b", r"\1 is"),
    (r"'s\b", ""), (r"'ll\b", " will"), (r"'ve\b", " have"), (r"'d\b", " would"),
]
_TOKEN = re.compile(r"[a-z0-9_]+(?:-[a-z0-9_]+)*|[,.;!?:]")
SENTENCE_END = frozenset({".", ";", "!", "?", ":"})


@dataclass
class Sentence:
    tokens: list[str]
    question: bool = False
    heading: bool = False
    """Ended with a colon ("Tidy up: ..."): framing, skipped if it says nothing the robot can do."""


def tokenize(text: str) -> list[Sentence]:
    """Words and commas per sentence; contractions expanded so negation is always "not"."""
    text = text.lower().replace("\u2019", "'").replace("\u2018", "'")
    for pattern, repl in _CONTRACTIONS:
        text = re.sub(pattern, repl, text)
    text = re.sub(r"\b(go ahead and|go ahead|try and|be sure and|come and|go and)\b", " ", text)
    sentences: list[Sentence] = []
    current: list[str] = []
    for token in _TOKEN.findall(text):
        if token in SENTENCE_END:
            if current:
                sentences.append(Sentence(current, question=token == "?", heading=token == ":"))
            current = []
        else:
            current.append(token)
    if current:
        sentences.append(Sentence(current))
    return sentences


# ---------------------------------------------------------------------------- markers

@dataclass
class Chunk:
    """A clause's tokens and the connective tags in front of it."""

    markers: set[str]
    tokens: list[str]


THING = ("category", "object")
PLACE = ("room", "location", "spawn")
SOURCE = ("location", "spawn", "room")


# ---------------------------------------------------------------------------- clauses


@dataclass
class Mention:
    """A grounded noun phrase: one or more vocabulary names, or a reference to the operator or
    to every place."""

    kind: str
    """thing | place | operator | everywhere"""
    names: list[str] = field(default_factory=list)
    entity_kinds: list[str] = field(default_factory=list)
    quantifier: bool = False
    """"all the waste": every instance."""
    alternatives: bool = False
    """Joined by "or": any one of them will do."""
    pronoun: bool = False
    plural: bool = False
    """"them", "both": with several picks waiting for a destination, all of them."""
    text: str = ""
    scope: list[str] = field(default_factory=list)
    """Places named as part of a thing's phrase ("the desk trash"): where to look for it."""
    count: int | None = None
    """An unnamed quantity ("two things": 2, "something": 1); None with kind "any" is all of them."""
    exclude: list[str] = field(default_factory=list)
    """Things an unnamed quantity leaves out ("anything but the bread")."""
    not_at: list[str] = field(default_factory=list)
    """Places a quantity of things is not taken from ("all the waste, but not the one in the bin")."""
    other: bool = False
    """"the other waste": an instance of the category other than the one this command already took."""


@dataclass
class Clause:
    """One clause, grounded: its verb (a contract role) and arguments by preposition."""

    text: str
    sentence: int
    markers: set[str] = field(default_factory=set)
    role: str | None = None
    """A contract role (navigate, detect, pick, place, open, close), or belief / operator_at /
    noop / empty for statements."""
    verb: VerbSense | None = None
    negated: bool = False
    direct: list[Mention] = field(default_factory=list)
    args: dict[str, list[Mention]] = field(default_factory=dict)
    """Preposition tag (to, at, from, for, with, via, except) -> mentions."""
    recipient: bool = False
    """"bring *me*", "for me", "to me": the operator receives the thing."""
    back: bool = False
    down: bool = False
    first: bool = False
    empty_handed: bool = False
    absence: bool = False
    """The clause says something is *not* there ("there is no soda", "if it's missing")."""
    desire: bool = False
    """"I'd like the soda (on the table)": the operator wants the thing."""
    goal: bool = False
    """"Make sure the bread ends up on the table": a state to bring about, not a fact."""
    away: bool = False
    """"put them away": to where they belong."""
    somewhere: bool = False
    """"take it somewhere in the office": any surface of that room will do."""
    with_you: bool = False
    """"bring the bread with you": carried along on the trip the clause before describes."""
    inherited: bool = False
    """The clause had no verb of its own and repeats the previous one ("then the office")."""
    repeats: int | None = None
    """"patrol the kitchen and the office three times": how many times this clause's trip is made."""

    def mentions(self, *preps: str) -> list[Mention]:
        out: list[Mention] = []
        for prep in preps:
            out.extend(self.direct if prep == "" else self.args.get(prep, []))
        return out


@dataclass
class Discourse:
    """What pronouns refer to: the last things and the last place mentioned, in text order."""

    things: list[str] = field(default_factory=list)
    thing_kinds: list[str] = field(default_factory=list)
    places: list[str] = field(default_factory=list)
    operator_at: str | None = None
    unnamed: bool = False
    """The last thing mentioned was an unnamed one ("any one thing"): "it" is what the robot holds."""
    listed: list[str] = field(default_factory=list)
    """The names of the last list the command gave ("the desk, the charger, the table")."""
    stated: list[str] = field(default_factory=list)
    """Things named by the statements since the last order ("The soda is on the desk. The snacks are
    there too."): what a plural "them" gathers."""


class ClauseParser:
    """Turns one command into grounded clauses, using a lexicon and a grounder built from the
    contract. Collects notes (typo corrections) to say back to the operator."""

    def __init__(self, lexicon: Lexicon, grounder: Grounder, start: str | None = None,
                 robot: RobotState | None = None) -> None:
        self.lex = lexicon
        self.grounder = grounder
        self.start = start
        """Where the robot stands as the command is given, if the robot said."""
        self.robot = robot or RobotState()
        """The robot's state: where objects were last seen gives "next to the soda" a place."""
        self.sentence_tokens: list[str] = []
        """The sentence being read (what else it names)."""
        self.command_tokens: list[str] = []
        """The whole command (what "the other thing" leaves out)."""
        self.moved: dict[str, str] = {}
        """Thing -> where the command puts it (read before the robot's state for "beside the soda")."""
        self.notes: list[str] = []
        self.discourse = Discourse()

    # ------------------------------------------------------------------ entry point

    def parse(self, text: str) -> list[Clause]:
        """Every clause of the command, grounded. A clause the grammar cannot read is set aside
        and judged at the end (``_judge_unread``): chatter is dropped with a note, a clause that
        only restates what the rest of the command already names is read as context, and anything
        else that carries meaning refuses the whole command with the words quoted."""
        sentences = self._merge_headings(tokenize(text))
        self.command_tokens = [t for sentence in sentences for t in sentence.tokens]
        if not sentences:
            raise Refusal("the command is empty: say what the robot should do")
        clauses: list[Clause] = []
        self.unread: list[tuple[list[str], Refusal, set[str]]] = []
        self.last_verbal: Clause | None = None
        self.retries: dict[str, int] = {}
        self.time_limit: float | None = None
        self.pending_repeats: int | None = None
        self.pending_markers: set[str] = set()
        self.retry_role: str | None = None
        self.next_aside: list[str] = []
        self.consumed_aside: list[str] | None = None
        self.places_before_clause: list[str] = []
        for number, sentence in enumerate(sentences):
            if number > 0 and self._describes_place(sentence.tokens, clauses):
                continue  # "Put the snacks on the desk (the one in the office)."
            if sentence.question and number > 0 and _absence_question(sentence.tokens):
                self.pending_markers = {"otherwise"}  # "Get the bread to the desk. No bread? Then snacks."
                continue
            last = number == len(sentences) - 1
            condition = _existence_question(sentence) if not last else None
            if condition is None:
                _refuse_questions(sentence)
            following = sentences[number + 1].tokens if number + 1 < len(sentences) else []
            self.next_aside = following if _counts_attempts(following) else []
            if sentence.tokens is self.consumed_aside:
                continue
            if self.next_aside and _has_phrase(sentence.tokens, RETRY_PHRASES):
                self.consumed_aside = following
            clauses += self._sentence(condition or sentence.tokens, number, condition is not None)
        self._judge_unread(clauses)
        _corrected(clauses, self.notes)
        _scratched(clauses, self.notes)
        _put_away(clauses, self.notes)
        _had_already(clauses, self.notes)
        _kept_holding(clauses, self.notes)
        clauses[:] = _distributed(clauses, self.notes)
        _check_whether(clauses)
        _announcements(clauses)
        _carried_along(clauses)
        if not any(c.role not in (None, "noop") for c in clauses):
            raise Refusal("I found nothing for the robot to do in that command")
        return clauses

    def _merge_headings(self, sentences: list[Sentence]) -> list[Sentence]:
        """A sentence ending in a colon and the one after it read as one:
        "butter: fridge to pantry" (a thing, then where from and to) is moving it; "everything
        edible goes on the table: the bread, the snacks and the butter" (a vague phrase, then a
        list) is those things."""
        out: list[Sentence] = []
        i = 0
        while i < len(sentences):
            sentence = sentences[i]
            following = sentences[i + 1] if i + 1 < len(sentences) else None
            merged = self._merged(sentence, following) if sentence.heading and following is not None else None
            if merged is not None:
                out.append(merged)
                i += 2
                continue
            if sentence.heading and following is not None and self._topic(sentence.tokens, following.tokens):
                self.notes.append(f"read '{' '.join(t for t in sentence.tokens if t != ',')}' as the topic of what follows")
                i += 1
                continue
            out.append(sentence)
            i += 1
        return out

    def _topic(self, heading: list[str], body: list[str]) -> bool:
        """"Bread check, please: ..." — a short heading with no verb, naming nothing the body does not
        name itself, only announces what follows."""
        words = [t for t in heading if t not in DETERMINERS and t not in FILLERS and t != ","]
        if not words or len(words) > 4 or self.lex.match_verb(heading, 0) is not None:
            return False
        named = self.names_in(heading)
        if named <= self.names_in(body):
            return not named & set(self.grounder.vocab.rooms)
        things = [w for w in words if w not in GENERIC_WORDS]
        found = self.grounder.ground(things[:1], THING) if len(named) == 1 and things else None
        if found is None or found.entity is None or found.entity.is_place or found.entity.name not in named:
            return False
        self._remember(Mention("thing", [found.entity.name], [found.entity.kind], text=" ".join(words)))
        return True  # "Soda check: should the fridge have one, ...": "one" is a soda

    def _merged(self, heading: Sentence, body: Sentence) -> Sentence | None:
        if heading.tokens and _lemma_in(heading.tokens[0], SWAP_VERBS) and (
                set(body.tokens) & GOAL_VERBS or _goal_as_goes(body.tokens) != body.tokens):
            self.notes.append(f"read '{' '.join(heading.tokens)}' as the heading of what follows it")
            return body  # "Swap the bread and the butter: bread goes in the fridge, butter in the pantry"
        if heading.tokens[:1] in (["empty"], ["clear"], ["tidy"], ["clean"]) and not {"to", "into", "onto"} & set(heading.tokens):
            moved = _bulk_goal_as_move(body.tokens)  # "clear out the kitchen: everything in the fridge goes ..."
            if moved != body.tokens or _goal_as_goes(body.tokens) != body.tokens or set(body.tokens) & GOAL_VERBS:
                self.notes.append(f"read '{' '.join(heading.tokens)}' as the heading of what follows it")
                return Sentence(moved, question=body.question)
        place = self._heading_place(heading.tokens)
        if place is not None and not self.names_in(body.tokens) & set(self.grounder.vocab.locations):
            body_things = [t for t in body.tokens if t not in ("+", "&")]
            listed = self._list_names(body_things) or ([n for n in self.names_in(body_things)]
                                                       if self._whole(_strip_det(body_things), place=False) else [])
            if listed and self.lex.match_verb(body.tokens, 0) is None:
                self.notes.append(f"read '{' '.join(heading.tokens)}:' as where the things after it go")
                return Sentence(["put", *body_things, "on", *place], question=body.question)  # "desk: snacks + butter"
            if set(body.tokens) & GOAL_VERBS and self.names_in(body.tokens):
                words = list(body.tokens)
                while words and words[-1] in ("in", "inside", "there", "on", "too", "both", "please", "."):
                    words.pop()  # "the bread and the snacks both go in"
                self.notes.append(f"read '{' '.join(heading.tokens)}:' as where the things after it go")
                return Sentence([*words, "in", *place], question=body.question)  # "Load the fridge: ... go in"
        head = [t for t in heading.tokens if t not in DETERMINERS]
        thing = self.grounder.longest(head, 0) if head else None
        if thing is not None and thing[0] == len(head) and any(e.kind in THING for e in thing[1]) \
                and "to" in body.tokens and self.lex.match_verb(body.tokens, 0) is None:
            rest = body.tokens if body.tokens[0] == "from" else ["from", *body.tokens]
            return Sentence(["move", *heading.tokens, *rest], question=body.question)  # "butter: fridge to pantry"
        vague = next((k for k, t in enumerate(heading.tokens) if t in VAGUE_WORDS), None)
        names = self._list_names(body.tokens)
        if vague is None or not names:
            return None
        end = vague + 1
        while end < len(heading.tokens) and heading.tokens[end] not in ("from", "in", "on", "at", "to", "into", "onto", "goes", "go", "should", "must", "need", "needs", "belong", "belongs"):
            end += 1  # "everything edible", "these things"
        listed = [w for k, n in enumerate(names) for w in ([",", n] if k and k < len(names) - 1 else (["and", n] if k else [n]))]
        return Sentence([*heading.tokens[:vague], *listed, *heading.tokens[end:]], question=body.question)

    def _heading_place(self, tokens: list[str]) -> list[str] | None:
        """The place words of a heading that names one piece of furniture and nothing else of the world
        ("desk:", "load the fridge:"), or None. A verb before it may be one no skill has ("load")."""
        words = [t for t in tokens if t not in FILLER_WORDS and t not in DETERMINERS and t != ","]
        for start in range(min(2, len(words))):
            hit = self.grounder.longest(words[start:], 0)
            if hit is not None and hit[0] == len(words) - start and any(
                    e.is_place and e.name in self.grounder.vocab.locations for e in hit[1]) \
                    and (start == 0 or self.lex.match_verb(words, 0) is None and not self.names_in(words[:start])):
                return words[start:]
        return None

    def _list_names(self, tokens: list[str]) -> list[str]:
        """The thing names of a clause that is only a list of things, else []."""
        return self._listed(tokens, THING)

    def _listed(self, tokens: list[str], kinds: tuple[str, ...]) -> list[str]:
        """The names of words that are nothing but a list of two or more vocabulary phrases of
        the wanted kinds ("the desk, the charger and the table"), else []."""
        groups: list[list[str]] = [[]]
        for token in tokens:
            if token in (",", "and", "or"):
                groups.append([])
            elif token not in DETERMINERS:
                groups[-1].append(token)
        groups = [g for g in groups if g]
        names: list[str] = []
        for group in groups:
            hit = self.grounder.longest(group, 0)
            entity = next((e for e in hit[1] if e.kind in kinds), None) if hit is not None and hit[0] == len(group) else None
            if entity is None:
                return []
            names.append(entity.name)
        return names if len(names) > 1 else []

    def _judge_unread(self, clauses: list[Clause]) -> None:
        named = {name for c in clauses for m in c.mentions("", *c.args) for name in m.names}
        named |= {m for c in clauses for m in ([self.discourse.operator_at] if c.role == "operator_at" else [])}
        for tokens, refusal, markers in self.unread:
            text = " ".join(tokens)
            if tokens[:1] == ["hope"] or tokens[:2] == ["i", "hope"] or tokens[:2] == ["hope", "you"]:
                self.notes.append(f"ignored '{text}': a wish, nothing for the robot to do")  # "hope you're charged"
                continue
            if tokens[:1] in (["the"], ["my"], ["your"], ["its"]) and tokens[1:2] and tokens[1] in ROBOT_PARTS \
                    and not self.names_in(tokens) and not markers & CONDITION_MARKERS:
                self.notes.append(f"read '{text}' as a remark about the robot")  # "the arm sometimes fails to let go"
                continue
            if markers & CONDITION_MARKERS and self.carries_meaning(tokens):
                raise Refusal(f"I can not check '{text}' with this robot's skills ({self._capabilities()}), "
                              "and the command depends on it")
            if not self.carries_meaning(tokens):
                self.notes.append(f"ignored '{text}': nothing in it for the robot to do")
                continue
            names = self.names_in(tokens)
            if names and not self.has_command(tokens) and clauses and self._opinion(tokens):
                self.notes.append(f"read '{text}' as a remark")  # "ugh, the kitchen is a disaster"
                continue
            if names and names <= named and not self.has_command(tokens) and clauses \
                    and set(tokens) & {"all", "both", "everything", "each"} and not set(tokens) & NEGATING:
                self.notes.append(f"read '{text}' as a summary of the steps before")  # "All three on the table, please."
                continue
            if names and names <= named and not self.has_command(tokens) and clauses and self._statement_like(tokens):
                self.notes.append(f"read '{text}' as a remark: the rest of the command says what to do "
                                  f"with {', '.join(sorted(names))}")
                continue
            if str(refusal).startswith("no skill for") and self.has_command(tokens, contract_only=False):
                lead = _skip_lead_ins(tokens, 0)
                if not self.has_command(tokens[lead:lead + 1], contract_only=False) and not self.names_in(tokens) \
                        and clauses and not any(t in NEGATING or t.isdigit() for t in tokens):
                    self.notes.append(f"ignored '{text}': no order in it")  # "Long shift, I can't get up."
                    continue
                raise refusal
            raise Refusal(f"I did not understand '{text}' ({refusal})")

    def _empty_handed_already(self, tokens: list[str]) -> list[str]:
        """"Put down whatever you're holding, then ...", said to a robot that holds nothing: that
        step is done already (said back); the rest of the sentence is the command."""
        if self.robot.holding is not None:
            return tokens
        for i in range(len(tokens)):
            held = HELD_PHRASES.match(tokens, i)
            if held is None:
                continue
            k = i + len(held)
            while k < len(tokens) and tokens[k] not in (",", ".", ";", "and", "then"):
                k += 1
            while k < len(tokens) and tokens[k] in (",", "and", "then"):
                k += 1
            start = max((j + 1 for j in range(i) if tokens[j] in (",", ".", ";")), default=0)
            self.notes.append(f"the robot holds nothing, so '{' '.join(tokens[start : i + len(held)])}' is done already")
            return tokens[:start] + tokens[k:]
        return tokens

    def _salient_thing(self, tokens: list[str]) -> None:
        """A fragment the grammar could not read that names one object still makes it what a later
        "it"/"them" means ("I spilled my snacks on the desk, could you put them back in the pantry?");
        the fragment itself is judged at the end like any other."""
        things = [n for n in self.names_in(tokens) if n in self.grounder.vocab.categories or n in self.grounder.vocab.objects]
        if len(things) == 1 and not self.has_command(tokens):
            self.discourse.things = things
            self.discourse.thing_kinds = self.grounder.kinds_of.get(things[0], ["category"])[:1]
            self.discourse.unnamed = False

    def _opinion(self, tokens: list[str]) -> bool:
        """"The kitchen is a disaster", "the table is a mess": a verdict on a place, with nothing
        after the copula that names, places, counts or negates."""
        k = next((i for i, t in enumerate(tokens) if t in ("is", "are", "was", "looks", "seems")), None)
        if k is None or k == 0:
            return False
        subject, verdict = tokens[:k], tokens[k + 1 :]
        places = self.names_in(subject)
        return bool(verdict) and bool(places) and all(n in self.grounder.vocab.rooms or n in self.grounder.vocab.locations
                                                      for n in places) \
            and not self.names_in(verdict) and not any(_match_prep(verdict, i) for i in range(len(verdict))) \
            and not set(verdict) & {"not", "no", "never", "closed", "open", "shut", "empty", "locked"} \
            and not any(_number(t) for t in verdict)

    def _statement_like(self, tokens: list[str]) -> bool:
        """Whether words open like a statement (a subject first: "my sister swears ...", "the soda
        tastes ...") rather than like an order with a verb nobody wrote a rule for ("scratch the
        bread"), which must never be read as a mere remark."""
        words = [t for t in tokens if t not in FILLER_WORDS and t != ","]
        if not words:
            return True
        first = words[0]
        return (first in DETERMINERS or first in PRONOUNS or first in SUBJECTS or first in ("there", "he", "she")
                or self.grounder.is_name_start(words, 0))

    def names_in(self, tokens: list[str]) -> set[str]:
        """The vocabulary names a stretch of words mentions."""
        names: set[str] = set()
        i = 0
        while i < len(tokens):
            hit = self.grounder.longest(tokens, i) if tokens[i] not in GENERIC_WORDS else None
            if hit is None:
                i += 1
                continue
            names.update(e.name for e in hit[1])
            i += hit[0]
        return names

    def has_command(self, tokens: list[str], contract_only: bool = True) -> bool:
        """Whether a verb of the contract (or, with ``contract_only`` off, one no skill covers)
        stands somewhere in the words, outside a name."""
        for i in range(len(tokens)):
            if self.grounder.is_name_start(tokens, i) or _after_auxiliary(tokens, i):
                continue  # "the bread is gone", "you have only got one hand": states, not orders
            if self.lex.match_verb(tokens, i) is not None:
                return True
            if not contract_only and _ooc_verb(tokens, i) is not None:
                return True
        return False

    def carries_meaning(self, tokens: list[str]) -> bool:
        """Whether words say anything the robot could act on or must not ignore: a name of the
        world, a verb of the contract or one no skill covers, a negation or a number. Words
        without any ("Good morning", "hope your battery is full") are chatter."""
        if any(_ordinal(tokens[i : i + 3]) is not None for i in range(len(tokens))):
            return True  # "scratch the second one": a reference into a list is never chatter
        for i, token in enumerate(tokens):
            if token in NEGATING or token.isdigit():
                return True
            if token in OPERATOR_WORDS or token in PRONOUNS:
                continue
            if self.grounder.is_name_start(tokens, i) and token not in GENERIC_WORDS:
                return True
            if (self.lex.match_verb(tokens, i) is not None or _ooc_verb(tokens, i) is not None) \
                    and not _after_auxiliary(tokens, i):
                return True
        return False

    def _sentence(self, tokens: list[str], number: int, condition: bool) -> list[Clause]:
        self.sentence_tokens = tokens
        out: list[Clause] = []
        previous: Clause | None = None
        if tokens[:1] in (["need"], ["needs"]) or tokens[:2] == ["just", "need"]:
            tokens = ["i", *tokens[tokens.index("need") if "need" in tokens[:2] else 0 :]]  # "just need a soda on the table"
        tokens = self._comma_after_existence(_unsure(self._arrow_chain(self._place_not_place(self._place_as_verb(self._left_over(tokens))))))
        tokens = _on_the_way(_trailing_else(_first_then_tail(_drop_idle_clauses(_interjected_corrections(
            _enumerator(self._empty_handed_already(tokens)))))))
        for chunk in self.split_clauses(_bulk_goals_as_moves(_inverted_condition(_goal_as_goes(tokens)))):
            if condition and not out:
                chunk.markers.add("if")  # "Is there waste there? If so, pick it up."
            if self._retry(chunk):
                continue
            self._scan_list(chunk.tokens)
            chunk.tokens = self._repeat_count(self._time_limit(chunk.tokens))
            if not chunk.tokens:
                continue
            if self.pending_markers:
                chunk.markers |= self.pending_markers
                self.pending_markers = set()
            ran_out = _has_phrase(chunk.tokens, [("out", "of"), ("run", "out"), ("ran", "out"), ("none", "left")]) \
                and not self.has_command(chunk.tokens)  # "if we're out of butter"
            if "if" in chunk.markers and chunk.tokens and (ran_out or set(chunk.tokens) <= ABSENCE_FRAME
                                                           and set(chunk.tokens) & (ABSENCE | {"neither", "not", "none", "no"})):
                self.pending_markers = {"otherwise"}  # "if it's in neither, go to the charger"
                continue
            chunk = _absence_condition(chunk)
            chunk.tokens = _same_place(_leave_alone(_drop_idle(_drop_acceptance(chunk.tokens))))
            if not chunk.tokens:
                self.pending_markers |= chunk.markers & {"otherwise", "if_needed"}  # "if you can't, forget it and ..."
                continue
            if self._bare_list(chunk.tokens):
                continue  # "I'll name three spots: the desk, the charger, the table.
            if previous is None and (chunk.markers & {"otherwise", "if_needed"} or _do_the_same(chunk.tokens) is not None
                                     or chunk.tokens[:1] == ["not"] and not self.has_command(chunk.tokens) or (
                    chunk.markers & {"then", "and"} and not self.has_command(chunk.tokens)) or (
                    {"too", "also"} & set(chunk.tokens) and not self.has_command(chunk.tokens))):  # "Snacks too."
                previous = self.last_verbal  # "Get me a soda. If there's none, butter's fine." / "Then the bread."
            try:
                parsed = self.parse_chunk(chunk, number, previous)
            except Refusal as refusal:
                if chunk.markers & {"otherwise", "if_needed"} and not self.carries_meaning(chunk.tokens):
                    self.pending_markers |= chunk.markers & {"otherwise", "if_needed"}  # "if you can't, forget it and go back"
                    self.notes.append(f"read '{' '.join(chunk.tokens)}' as giving up, then what follows")
                    continue
                third_party = "you" not in chunk.tokens and not self.names_in(chunk.tokens)  # "so my brother can't find them"
                if "reason" in chunk.markers and (third_party or not {"not", "never", "no"} & set(chunk.tokens)):
                    self.notes.append(f"read '{' '.join(chunk.tokens)}' as a reason, not a step")
                    continue
                tail = chunk.tokens[len(chunk.tokens) - chunk.tokens[::-1].index(",") :] if "," in chunk.tokens else []
                if tail and not self.has_command(chunk.tokens) and self._bare_list(tail):
                    continue  # "the kitchen has two cupboards, the fridge and the pantry"
                self.unread.append((chunk.tokens, refusal, set(chunk.markers)))
                self._salient_thing(chunk.tokens)
                continue
            if self.pending_repeats:  # "..., then the closet, three times": the sentence's trip so far
                for clause in [*out, *parsed]:
                    clause.repeats = self.pending_repeats
                self.pending_repeats = None
            for clause in parsed:
                out.append(clause)
                self._note_moves(clause)
                if clause.role == "belief":
                    self.discourse.stated += [n for m in clause.direct if m.kind == "thing" for n in m.names
                                              if n not in self.discourse.stated]
                elif clause.verb is not None:
                    self.discourse.stated = []
                if clause.verb is not None:
                    previous = self.last_verbal = clause
        return out

    # ------------------------------------------------------------------ splitting

    def split_clauses(self, tokens: list[str]) -> list[Chunk]:
        """Cut a sentence at connectives; "and" and "," only cut when a clause follows them. A
        trailing "if so" belongs to the clause before it ("bring it to the desk if so, ...")."""
        chunks = self._split(tokens)
        out: list[Chunk] = []
        for chunk in chunks:
            if not chunk.tokens and chunk.markers == {"if_so"} and out:
                out[-1].markers.add("if_so")
                continue
            if {"if_so", "otherwise"} <= chunk.markers and out:  # "... if so, otherwise ..."
                out[-1].markers.add("if_so")
                chunk.markers.discard("if_so")
            out.append(chunk)
        return out

    def _split(self, tokens: list[str]) -> list[Chunk]:
        chunks: list[Chunk] = []
        current = Chunk(set(), [])
        i = 0
        while i < len(tokens):
            token = tokens[i]
            hit = match_marker(tokens, i)
            if token == "," or (hit and hit[0] in ("and", "or")):
                j, tags = self._skip_markers(tokens, i)
                if (tags & STRONG) or self.begins_clause(tokens, j) or self._gapped(current.tokens, tokens, j) \
                        or self._second_statement(current.tokens, tokens, j) \
                        or (token == "," and self._verbless_transfer(tokens[j:]) is not None
                            and not self._list_goes_on(current.tokens)) \
                        or self._ellipsis(current.tokens, tokens, j, comma=token == "," or "," in tokens[i:j]):
                    if current.tokens or current.markers:
                        chunks.append(current)
                    current = Chunk(tags, [])
                    i = j
                    continue
                current.tokens.append(token)
                i += 1
                continue
            if current.tokens[:1] in (["i"], ["we"]) and len(current.tokens) > 2 and (
                    tokens[i : i + 2] in (["can", "you"], ["could", "you"], ["would", "you"], ["will", "you"])
                    or token == "please" and self.lex.match_verb(tokens, i + 1) is not None):
                chunks.append(current)  # "i am starving can you get me the chips": the request after the remark
                current = Chunk({"and"}, [])
            if token == "i" and i + 1 < len(tokens) and tokens[i + 1] in RUN_ON_AFTER_I and len(current.tokens) > 2 \
                    and self.has_command(current.tokens):
                chunks.append(current)  # "dont put it down i want to hold it": a new clause, the comma left out
                current = Chunk({"and"}, [])
            opening_so = token == "so" and _skip_lead_ins(current.tokens, 0) >= len(current.tokens)  # "ok so I'm ..."
            if token == "else" and current.tokens and current.tokens[-1] in ELSE_NOUNS:
                hit = None  # "somewhere else in the kitchen": other than it, not "otherwise"
            if hit and hit[0] in STRONG and tokens[i : i + 2] != ["next", "to"] and not (hit[0] == "reason" and opening_so):
                j, tags = self._skip_markers(tokens, i)
                if current.tokens or current.markers:
                    chunks.append(current)
                current = Chunk(tags, [])
                i = j
                continue
            current.tokens.append(token)
            i += 1
        if current.tokens:
            chunks.append(current)
        elif current.markers and chunks:
            chunks[-1].markers |= current.markers  # "..., go to the office anyway"
        return chunks

    def _skip_markers(self, tokens: list[str], i: int) -> tuple[int, set[str]]:
        tags: set[str] = set()
        while i < len(tokens):
            if tokens[i] == ",":
                i += 1
                continue
            hit = match_marker(tokens, i)
            if hit is None:
                break
            tags.add(hit[0])
            i += hit[1]
        return i, tags

    def _gapped(self, current: list[str], tokens: list[str], j: int) -> bool:
        """"Put the bread in the fridge *and the butter in the pantry*": the verb is left out of the
        second clause. Recognised when the first clause has a verb and a prepositional phrase, and
        what follows is a thing with its own prepositional phrase (or just a prepositional phrase)."""
        start = _skip_lead_ins(current, 0)
        statement = any(t in GOAL_VERBS or t == "goes" for t in current[start:]) \
            or _is_desire(current)  # "the bread goes in the fridge", "I want the soda on the table"
        if start >= len(current) or (self.lex.match_verb(current, start) is None and not statement):
            return False
        if not any(_match_prep(current, k) for k in range(start + 1, len(current))):
            return False
        k = j
        if k < len(tokens) and _match_prep(tokens, k) and tokens[k] in ("in", "on", "at", "to", "into", "from", "inside"):
            return True
        while k < len(tokens) and tokens[k] in DETERMINERS:
            k += 1
        hit = self.grounder.longest(tokens, k) if k < len(tokens) else None
        if hit is None or not any(e.kind in THING for e in hit[1]):
            return False
        k += hit[0]
        return k < len(tokens) and _match_prep(tokens, k) is not None

    def _list_goes_on(self, current: list[str]) -> bool:
        """"take the bread, the butter and the soda to the table": after a verb and a thing with no
        place yet, a comma continues the list of things (not a new verbless order)."""
        start = _skip_lead_ins(current, 0)
        if start >= len(current) or self.lex.match_verb(current, start) is None:
            return False
        if any(_match_prep(current, k) for k in range(start + 1, len(current))):
            return False
        return bool(self.names_in(current[start:]))

    def _second_statement(self, current: list[str], tokens: list[str], j: int) -> bool:
        """"The bread is on the table and the snacks are on my desk": a statement after a complete one
        (not "the bread and the snacks are on the desk", whose first half has no verb)."""
        if not set(current) & (COPULAS | {"lying", "sitting", "standing"}) or j >= len(tokens):
            return False
        k = j + (tokens[j] in DETERMINERS)
        name = self.grounder.longest(tokens, k)
        after = k + (name[0] if name else 0)
        return name is not None and any(e.kind in THING for e in name[1]) and after < len(tokens) \
            and tokens[after] in COPULAS

    def _ellipsis(self, current: list[str], tokens: list[str], j: int, comma: bool) -> bool:
        """"Take the bread to the table, and the butter too": a thing alone after a clause that has
        a verb and a destination repeats that clause for it (the verb and the place left out)."""
        rest = [t for t in tokens[j:] if t not in DETERMINERS]
        marked = False
        while rest and rest[-1] in ("too", "also", "well", "as", "please"):
            marked |= rest[-1] in ("too", "also", "well")
            rest = rest[:-1]
        if not rest or not (marked or comma):
            return False
        start = _skip_lead_ins(current, 0)
        if start >= len(current):
            return False
        if self.lex.match_verb(current, start) is None:
            head = self.grounder.longest(_strip_det(current[start:]), 0)  # "..., then the bread also on the table,
            if head is None or not any(e.kind in THING for e in head[1]):  # and the soda also": gapped twice
                return False
        if not any(_match_prep(current, k) and _match_prep(current, k)[0] in ("to", "at") for k in range(start + 1, len(current))):
            return False
        hit = self.grounder.longest(rest, 0)
        return hit is not None and hit[0] == len(rest) and any(e.kind in THING for e in hit[1])

    def begins_clause(self, tokens: list[str], i: int) -> bool:
        """Whether a new clause (a verb, a statement, an out-of-contract request) starts at i."""
        while i + 1 < len(tokens) and tokens[i] in HEDGES:
            i += 1  # "..., or *maybe* I put it in the fridge"
        if i < len(tokens) and tokens[i] in ("i", "we") and i + 1 < len(tokens) and tokens[i + 1] not in ("mean",):
            return True  # "..., I want to nibble on those": the operator speaks of themself
        if _state_goal(tokens[i:]) != tokens[i:]:
            return True  # "... and make sure the fridge is closed"
        i = _skip_lead_ins(tokens, i)
        if i < len(tokens) and (tokens[i] in ("not", "never", "without", "avoid")
                                or tokens[i : i + 2] == ["do", "not"]):
            return True
        if i >= len(tokens):
            return False
        name = self.grounder.longest(tokens, i + (tokens[i] in DETERMINERS))
        after = i + (tokens[i] in DETERMINERS) + (name[0] if name else 0)
        if name is not None and after < len(tokens) and tokens[after] in GOAL_VERBS | {"should", "must", "needs", "need"} \
                and (tokens[i] in DETERMINERS or i > 0 and tokens[i - 1] == ","):
            return True  # "... and the bread goes into the fridge", "..., butter goes in the pantry" (not "the soda and the bread go")
        if tokens[i] in ("it", "they") and i + 1 < len(tokens) and tokens[i + 1] in (
                "needs", "need", "has", "have", "must", "should", "goes", "go", "belongs", "belong"):
            return True  # "put the butter on the table, it needs to soften"
        if self.grounder.is_name_start(tokens, i):
            return False
        if self.lex.match_verb(tokens, i) is not None or _ooc_verb(tokens, i) is not None:
            return True
        if self._typo_head(tokens[i]) is not None and not self.grounder.correct(tokens[i]):
            return True
        if tokens[i] == "i" or tokens[i : i + 2] in (["there", "is"], ["there", "are"],
                                                      ["it", "is"], ["they", "are"]):
            return True
        return tokens[i] in ("try", "check", "finish", "end", "stay", "wait", "stop")

    # ------------------------------------------------------------------ one clause

    def parse_chunk(self, chunk: Chunk, sentence: int, previous: Clause | None) -> list[Clause]:
        """One chunk -> one clause, or more when a second verb starts mid-way
        ("if there is soda in the pantry bring it")."""
        tokens = _trim_commas(chunk.tokens)
        self.places_before_clause = list(self.discourse.places)
        clause = Clause(text=" ".join(chunk.tokens), sentence=sentence, markers=set(chunk.markers))
        clause.first = "first" in tokens or "earlier" in chunk.markers
        special = self._operator_forms(clause, tokens)
        if special is not None:
            return special
        tokens = _keep_out(self._route_note(_state_goal(_bulk_goal_as_move(_empty_as_move(
            self._other_at_place(self._something_to(tokens)))))))
        if "without" in chunk.markers and tokens and tokens[0] in GOING:
            tokens = ["go", *tokens[1:]]  # "... without going through the kitchen": not going there
        same = _do_the_same(tokens)
        if same is not None and previous is not None and previous.verb is not None:
            clause.verb, clause.role, clause.inherited = previous.verb, previous.role, True
            more = self._arguments(clause, same)  # "put the bread on the table, then do the same with the snacks"
            for key in ("to", "at"):
                if key in previous.args and key not in clause.args:
                    clause.args[key] = [m for m in previous.args[key] if m.kind != "thing"]
            return [clause] + (self.parse_chunk(Chunk({"and"}, more), sentence, clause) if more else [])
        if tokens[:3] in (["not", "the", "one"], ["not", "the", "ones"], ["not", "that", "one"]) and previous is not None \
                and len(tokens) > 4 and _match_prep(tokens, 3) is not None:  # "all the waste, but not the one in the bin"
            place = self._ground_np(_strip_det(tokens[3 + _match_prep(tokens, 3)[1] :]), SOURCE, "place")
            quantities = [m for m in previous.direct if m.kind == "thing" and m.quantifier]
            if place is not None and place.kind == "place" and quantities:
                quantities[0].not_at += place.names
                self.notes.append(f"leaves the {quantities[0].names[0]} at {', '.join(place.names)} where it is")
                clause.role = "noop"
                return [clause]
        if (previous or self.last_verbal) is not None and self._narrowed(clause, tokens, previous or self.last_verbal):
            return [clause]
        if tokens[:1] == ["not"] and len(tokens) > 2 and tokens[1] in ("in", "on", "at", "into", "onto", "to", "from", "out") \
                and previous is not None:
            tokens = ["except", *tokens[2:]]  # "..., not in the fridge, in the other cupboard"
        elif tokens[:1] == ["not"] and previous is not None and self.lex.match_verb(tokens, 1) is None \
                and self.grounder.ground(_strip_det(tokens[1:]), PLACE).entity is not None:
            comma = tokens.index(",") if "," in tokens else None
            if comma is not None and comma + 1 < len(tokens) and self.grounder.ground(
                    _strip_det(tokens[comma + 1 :]), PLACE).entity is not None:
                tokens = ["except", *tokens[1:comma], "on", *tokens[comma + 1 :]]  # "not the table, the desk"
            else:
                tokens = ["except", *tokens[1:]]  # "take it to the office, but not the bin"
        tokens = self._strip_framing(clause, tokens, negated_by_marker="without" in chunk.markers)
        if not tokens or tuple(tokens) in NOOPS:
            clause.role = "empty" if clause.empty_handed else "noop"
            return [clause]
        if self._circumstance(clause, tokens):
            return [clause]
        if clause.markers & {"if", "unless", "otherwise", "if_needed"} and (
                clause.negated or _is_absence(tokens)):
            clause.absence = True
        if tokens[0] in HOLD_WORDS or (tokens[0] in ("hold", "holding") and "while" in clause.markers):
            return self._hold(clause, tokens[1:])
        if tokens[0] == "i" or self.lex.match_verb(tokens, 0) is None:
            statement = self._statement(clause, tokens)
            if statement is not None:
                return statement
        if "correction" in chunk.markers and previous is not None and (previous.args.get("to") or previous.args.get("at")) \
                and _match_prep(tokens, 0) is None and self.lex.match_verb(tokens, 0) is None \
                and self._whole(_strip_det(tokens), place=True):
            tokens = ["to", *tokens]  # "take it to the office, I mean the closet": a new destination
        tokens, order = _order_tail(tokens)
        rest = self._verb(clause, tokens, previous)
        antecedent = (list(self.discourse.things), list(self.discourse.thing_kinds), self.discourse.unnamed)
        more = self._arguments(clause, rest)
        self._source_of_put(clause)
        if order:
            self._reorder(clause, order)
        where_not = clause.role == "place" and bool(clause.args.get("at") or clause.args.get("to"))
        if clause.negated and not where_not:  # "grab any one thing, not the soda, and leave *it* on the desk"
            self.discourse.things, self.discourse.thing_kinds, self.discourse.unnamed = antecedent
        # (a put ruled out at one place keeps its thing: "don't put the soda on the table, put *it* on the desk")
        substitute = "instead" in tokens and "otherwise" in clause.markers | set(chunk.markers)
        if (clause.inherited or substitute) and previous is not None and not clause.args.get("to") \
                and not clause.args.get("at") and any(m.kind == "thing" and not m.pronoun for m in clause.direct):
            # "take the bread to the table, and the butter too"; "if there is none, the snacks will do"
            key = "to" if previous.args.get("to") else "at" if previous.role == "place" and previous.args.get("at") else None
            if key is not None:
                clause.args[key] = [m for m in previous.args[key] if m.kind != "thing"]
            elif previous.recipient:
                clause.recipient = True  # "bring me the soda, and if there's none, the snacks"
        if clause.role == "detect" and clause.recipient and any(m.kind == "thing" for m in clause.direct) \
                and not clause.negated and (sense := self._bring_sense() or self._transfer_sense()) is not None:
            clause.verb, clause.role = sense, sense.role  # "find the bread for me": get it for me
        if clause.role == "detect" and clause.recipient and not clause.direct and (sense := self._go_sense()):
            clause.verb, clause.role = sense, "navigate"  # "come find me in the closet": go to the operator
            clause.args.setdefault("to", []).append(Mention("operator", text="me"))
        new_place = clause.args.get("at") or clause.args.get("to")
        if clause.inherited and previous is not None and "except" in clause.args and not clause.direct \
                and not new_place and all(m.kind == "place" for m in clause.args["except"]):
            previous.args.setdefault("except", []).extend(clause.args["except"])  # "..., but not the bin"
            clause.role = "noop"
            return [clause]
        if clause.inherited and previous is not None and "except" in clause.args and not clause.direct and new_place:
            key = "to" if "to" in previous.args else "at"  # "put it in the kitchen - not in the fridge, in the pantry"
            previous.args[key] = list(new_place)
            previous.args.setdefault("except", []).extend(clause.args["except"])
            self.notes.append(f"read '{clause.text}' as a correction of where to put it")
            clause.role = "noop"
            return [clause]
        onward = tokens[:2] in (["on", "to"], ["onward", "to"], ["onwards", "to"], ["from", "there"]) or "on" in tokens[:4] \
            and "to" in tokens[:5]
        if clause.inherited and not clause.direct and previous is not None and previous.verb is not None \
                and previous.verb.transfer and previous.args.get("to") and clause.args.get("to") and onward:
            clause.direct = [m for m in previous.direct if m.kind == "thing"]  # "move the soda to the desk, then
            clause.args["from"] = list(previous.args["to"])  # (from there) on to the table": the soda, on from the desk
        if clause.inherited and _only_pronouns(clause):
            clause.role = "noop"  # "... when you have them": nothing new to do
        return [clause] + (self.parse_chunk(Chunk({"and"}, more), sentence, clause if clause.verb else previous)
                           if more else [])

    def _narrowed(self, clause: Clause, tokens: list[str], previous: Clause) -> bool:
        """"Move the food from the pantry to the table. Not the snacks though, just the bread": a
        verbless clause after an unnamed quantity that leaves things out of it ("not X") or keeps
        only some ("just X", "only X") narrows that quantity; nothing new to do."""
        vague = next((m for m in previous.direct if m.kind == "any"), None)
        words = [t for t in tokens if t in ("just", "only") or t not in FILLER_WORDS and t not in ("though", "tho", "but")]
        if vague is None or not words or words[0] not in ("not", "just", "only"):
            return False
        keep_at = next((k for k, t in enumerate(words) if t in ("just", "only")), None)
        left_out = words[1 : keep_at] if words[0] == "not" else []
        kept = words[keep_at + 1 :] if keep_at is not None else []
        found: dict[str, list[Mention]] = {}
        antecedent = (list(self.discourse.things), list(self.discourse.thing_kinds), self.discourse.unnamed)
        for key, part in (("left out", left_out), ("kept", kept)):
            part = [t for t in part if t != ","]
            if not part:
                continue
            if self.lex.match_verb(part, 0) is not None:
                return False
            try:
                mentions = self._coordinated(part, THING, "thing")
            except Refusal:
                return False
            if not mentions or any(m.kind != "thing" or m.pronoun for m in mentions):
                return False
            found[key] = mentions
        if not found:
            return False
        if "kept" in found:
            for m in found["kept"]:
                m.quantifier = m.quantifier or vague.count is None
            previous.direct = found["kept"]
        else:
            vague.exclude += [n for m in found["left out"] for n in m.names]
            # what is left out is not what "it" means next ("..., not the soda, and leave *it* on the desk")
            self.discourse.things, self.discourse.thing_kinds, self.discourse.unnamed = antecedent
        clause.role = "noop"
        self.notes.append(f"read '{clause.text}' as which of them you meant")
        return True

    def _source_of_put(self, clause: Clause) -> None:
        """"Put everything in the fridge on the table": of two furniture places after a put, the first
        says where the things are and the last where they go."""
        at = clause.args.get("at", [])
        locations = self.grounder.vocab.locations
        if clause.role == "place" and len(at) == 2 and not clause.args.get("from") and not clause.args.get("to") \
                and all(m.kind == "place" and len(m.names) == 1 and m.names[0] in locations for m in at) \
                and at[0].names != at[1].names:
            clause.args["from"] = [at.pop(0)]

    def _circumstance(self, clause: Clause, tokens: list[str]) -> bool:
        """"... before it goes off", "before anyone notices": a "before" clause whose subject is
        someone or something other than the robot (a command has none) and that names nothing says
        when the operator wants it done, not a step to do first. Said back in a note."""
        if "before" not in clause.markers or tokens[0] not in _OTHERS or len(tokens) < 2 or self.names_in(tokens):
            return False
        clause.role = "noop"
        self.notes.append(f"read 'before {' '.join(tokens)}' as when it should be done, not as a step")
        return True

    def _operator_forms(self, clause: Clause, tokens: list[str]) -> list[Clause] | None:
        """Ways operators talk about themselves or the robot that read differently from an order:
        "I want the soda on the table", "... once you have them", "you will find it in the fridge"."""
        have = next((p for p in (["i", "have", "got"], ["i", "already", "have"], ["i", "have", "already", "got"],
                                 ["i", "have"], ["we", "have", "got"], ["we", "have"]) if tokens[: len(p)] == p), None)
        if have is not None and len(tokens) > len(have):
            owned = self.grounder.ground(_strip_det([t for t in tokens[len(have):] if t not in ("already", "now")]), THING)
            if owned.entity is not None and not owned.entity.is_place:  # "I've got the soda already": not to fetch
                self._remember(Mention("thing", [owned.entity.name], [owned.entity.kind], text=" ".join(tokens)))
                self.notes.append(f"read '{' '.join(tokens)}' as what you have already")
                clause.role = "noop"
                return [clause]
        arrived = tokens[1:] if tokens[:1] == ["just"] else tokens
        if arrived[:2] in (["got", "to"], ["arrived", "at"], ["arrived", "in"]) and self.names_in(arrived) and not (
                self.names_in(arrived) - set(self.grounder.vocab.rooms) - set(self.grounder.vocab.locations)):
            return self._operator_at(clause, ["i", "am", "at", *arrived[2:]])  # "Just got to the office": I am there
        if _is_desire(tokens) and (sense := self._place_sense()) is not None:
            clause.verb, clause.role, clause.desire = sense, sense.role, True
            more = self._arguments(clause, _desire_object(tokens))
            return [clause] + (self.parse_chunk(Chunk({"and"}, more), clause.sentence, clause) if more else [])
        held = _possession(tokens)
        if held is not None:
            return self._hold(clause, held)
        if tokens[:1] == ["you"] and len(tokens) > 2 and tokens[1] in COPULAS and _lemma_in(tokens[2], {"find", "see", "spot"}):
            return self._belief(clause, tokens[3:], subject=None)
        return None

    def _strip_framing(self, clause: Clause, tokens: list[str], negated_by_marker: bool) -> list[str]:
        """Remove what frames the task rather than states it — "make sure", politeness, "in hand",
        "should you", "empty-handed" (kept as a flag) and negation (kept as a flag)."""
        goal = _strip_goal(tokens)
        if goal is not None:
            tokens, clause.goal = goal, True
        tokens = _drop_phrases(_skip_lead_ins_list(tokens), IN_HAND + AUX_PAIRS)
        tokens, clause.empty_handed = _extract_empty_handed(tokens)
        clause.negated, tokens = _strip_negation(tokens)
        clause.negated |= negated_by_marker
        return _trim_commas(_skip_lead_ins_list(tokens))

    def _hold(self, clause: Clause, tokens: list[str]) -> list[Clause]:
        """"with the bread (in hand)", "holding the bread": the thing must be in the gripper."""
        clause.role = "hold"
        more = self._arguments(clause, tokens, default_want=THING)
        out = [clause]
        if more:
            out += self.parse_chunk(Chunk({"and"}, more), clause.sentence, None)
        return out

    def _verb(self, clause: Clause, tokens: list[str], previous: Clause | None) -> list[str]:
        """Find the clause's verb; returns the tokens after it."""
        if tokens and _lemma_in(tokens[0], {"throw", "toss", "chuck", "fling", "hurl"}) and any(
                tokens[k] == "at" and tokens[k + 1] in OPERATOR_WORDS | {"you", "him", "her", "them", "someone"}
                for k in range(1, len(tokens) - 1)):
            raise Refusal(f"no skill for throwing things at someone ('{' '.join(tokens)}'): this robot can only "
                          f"{self._capabilities()}")
        give_up = next((p for p in GIVE_UP if tuple(tokens[: len(p)]) == p), None)
        if give_up is not None:
            clause.role = "scratch"  # "..., give up and go to the charger": the trying ends there
            return [t for t in tokens[len(give_up):] if t not in ("on", "it", "that", "them", "trying")]
        hit = self.lex.match_verb(tokens, 0)
        if hit is None:
            fixed = self._verb_typo(tokens)
            if fixed is not None:
                tokens, hit = fixed
        if hit is not None:
            sense, length = hit
            rest = tokens[length:]
            if sense.role == "navigate" and rest and not self.grounder.is_name_start(rest, 0) and (
                    self.lex.match_verb(rest, 0) is not None or _ooc_verb(rest, 0) is not None):
                return self._verb(clause, rest, previous)  # "go check the fridge", "come take it"
            clause.verb, clause.role = sense, sense.role
            return rest[1:] if rest[:1] in (["yourself"], ["itself"]) else rest  # "park yourself at the dock"
        if tokens[0] in ("try", "attempt", "also") or _lemma_in(tokens[0], {"try"}):
            tokens = tokens[1:]
            if tokens and (hit := self.lex.match_verb(tokens, 0)) is not None:
                clause.verb, clause.role = hit[0], hit[0].role
                return tokens[hit[1]:]
        lead = 0
        while lead < len(tokens) and (tokens[lead] in FILLER_WORDS or tokens[lead] == ","):
            lead += 1  # "actually, scratch ..."
        scratch = next((p for p in SCRATCH_VERBS if tuple(tokens[lead : lead + len(p)]) == p), None)
        if scratch is not None and len(tokens) > lead + len(scratch):
            clause.role = "scratch"  # "scratch the second one", "forget the butter"
            return tokens[lead + len(scratch):]
        if _lemma_in(tokens[0], SWAP_VERBS) and len(tokens) > 1:
            clause.role = "swap"  # "swap the bread and the butter", "switch it with the snacks"
            return [t for t in tokens[1:] if t not in ("around", "round", "over", "places")]
        ooc = _ooc_verb(tokens, 0)
        plug_in = _lemma_in(tokens[0], {"plug"}) and set(tokens[1:4]) & {"yourself", "itself"} and "in" in tokens[1:4]
        dock = self._charging_place() if ooc is not None and (_lemma_in(tokens[0], {"charge", "recharge"}) or plug_in) else None
        if dock is not None and (sense := self._go_sense()) is not None:
            clause.verb, clause.role = sense, "navigate"  # "go charge": a robot charges by going to its dock
            clause.args["to"] = [Mention("place", [dock], text=tokens[0])]
            return [t for t in tokens[1:] if t not in ("up", "yourself", "itself", "in")]
        if ooc is not None and not (ooc[1] == 1 and self.grounder.is_name_start(tokens, 0)):
            word, _, capability = ooc
            raise Refusal(f"no skill for {capability} ('{word}'): this robot can only "
                          f"{self._capabilities()}")
        if previous is None and (sense := self._verbless_transfer(tokens)) is not None:
            clause.verb, clause.role = sense, sense.role  # "soda from the fridge to the desk"
            return tokens
        hit = _match_prep(tokens, 0)
        k = len(tokens) - 1 - tokens[::-1].index("with") if "with" in tokens[1:] else 0
        bare_place = k > 0 and hit is None and self.grounder.ground(_strip_det(tokens[:k]), PLACE).entity is not None
        if k >= 1 and (hit is not None and hit[0] == "to" and k > 1 or bare_place):  # "onto the desk with it", "(->) desk with it"
            reordered = [*tokens[k + 1 :], *(["to"] if bare_place else []), *tokens[:k]]
            if tokens[k + 1 :] and (sense := self._verbless_transfer(reordered) or (
                    self._transfer_sense() if tokens[k + 1] in PRONOUNS | PLURAL_PRONOUNS else None)) is not None:
                clause.verb, clause.role = sense, sense.role
                return reordered
        bare = _strip_det([t for t in tokens if t not in FILLER_WORDS and t not in (",", "the")])
        if previous is not None and self._delivered(previous, clause, transfers=True) \
                and bare and self._whole(bare, place=True) and (sense := self._go_sense()) is not None:
            clause.verb, clause.role = sense, "navigate"  # "take the soda to the desk. then the charger": go there
            return ["to", *bare]
        if previous is not None and previous.verb is not None:
            clause.verb, clause.role, clause.inherited = previous.verb, previous.role, True
            return tokens
        named = self.grounder.ground(bare, THING + PLACE) if bare and len(bare) <= 4 else None
        if named is not None and named.entity is not None and not named.corrections:
            if not named.entity.is_place and clause.markers & CONDITION_MARKERS | {"otherwise"}:
                clause.role = "belief"  # "if no soda, ...": a condition on that thing
                clause.direct.append(self._remember(Mention("thing", [named.entity.name], [named.entity.kind],
                                                            text=" ".join(bare))))
                return []
            if not named.entity.is_place:  # "So, um, the butter... it's in the fridge": what the command is about
                self._remember(Mention("thing", [named.entity.name], [named.entity.kind], text=" ".join(bare)))
                self.notes.append(f"read '{' '.join(bare)}' as what the command is about")
                clause.role = "noop"
                return []
            if self._delivered(self.last_verbal, clause, transfers=False) and (sense := self._go_sense()) is not None:
                clause.verb, clause.role = sense, "navigate"  # "... desk -> place. then dock": go there
                return ["to", *bare]
            if self.discourse.things and (sense := self._transfer_sense()) is not None:
                thing = self.discourse.things[0]  # "... Table, please.": where that thing goes
                self.notes.append(f"read '{' '.join(tokens)}' as where to take the {thing}")
                clause.verb, clause.role = sense, sense.role
                return ["it", "to", *bare]
        raise Refusal(f"no skill for '{' '.join(tokens[:3])}': this robot can only {self._capabilities()}")

    @staticmethod
    def _delivered(done: Clause | None, clause: Clause, transfers: bool) -> bool:
        """Whether ``done`` put its thing down (or, with ``transfers``, carried it to a place), so that a bare
        place said next is the next stop, not where to take the thing (a correction still corrects)."""
        if done is None or done.verb is None or done.negated or "correction" in clause.markers:
            return False
        return done.role == "place" or transfers and done.role == "pick" and bool(done.args.get("to"))

    def _verbless_transfer(self, tokens: list[str]) -> VerbSense | None:
        """Terse notes without a verb — "soda -> desk", "bread to the dining table", "the butter from
        the fridge into the pantry" — mean moving the thing there: a thing first, then a
        destination."""
        for k in range(1, len(tokens) - 1):
            hit = _match_prep(tokens, k)
            if hit is not None and hit[0] == "at" and tokens[k] in ("on", "in", "into", "onto") and (
                    "," not in tokens or self._list_names([t for t in tokens[:k] if t not in FILLER_WORDS])):
                head = [t for t in tokens[:k] if t not in DETERMINERS and t not in FILLER_WORDS]
                things = self._list_names(head) or ([head] if self._whole(head, place=False) else [])
                tail = _strip_det([t for t in tokens[k + hit[1] :] if t not in FILLER_WORDS])
                if things and self._whole(tail, place=True):
                    return self._place_sense()  # "bread and butter on the table": put them there
            if hit is None or hit[0] != "to":
                continue
            head = [t for t in tokens[:k] if t not in DETERMINERS and t not in FILLER_WORDS and t != ","]
            cut = head.index("from") if "from" in head else len(head)
            if not head[:cut] or self.grounder.ground(head[:cut], THING).entity is None:
                return None
            tail = tokens[k + hit[1] :]
            tail = tail[: tail.index(",")] if "," in tail and tail.index(",") > 0 else tail
            target = [t for t in _strip_det(tail) if t not in FILLER_WORDS and t != ","]
            if not target or self.grounder.ground(target[:3], PLACE).entity is None and target[0] not in OPERATOR_WORDS:
                return None
            return self._transfer_sense()
        return None

    def _bring_sense(self) -> VerbSense | None:
        """The verb that carries a thing to whoever asked ("find me some bread": bring it)."""
        return next((v for v in self.lex.verbs.values() if v.transfer and v.text == "bring"), None)

    def _transfer_sense(self) -> VerbSense | None:
        return next((v for v in self.lex.verbs.values() if v.transfer and v.text in ("move", "bring", "take")), None)

    def _verb_typo(self, tokens: list[str]) -> tuple[list[str], tuple[VerbSense, int]] | None:
        """A misspelt verb one edit from a contract verb ("pcik up" -> "pick up"), reported."""
        head = self._typo_head(tokens[0])
        if head is None:
            return None
        fixed = [head, *tokens[1:]]
        hit = self.lex.match_verb(fixed, 0)
        if hit is None:
            return None
        self.notes.append(f"read '{tokens[0]}' as '{head}'")
        return fixed, hit

    def _typo_head(self, word: str) -> str | None:
        """The one verb (first word of a verb phrase) that ``word`` is an edit or a swap away from."""
        if len(word) < 4 or not word.isalpha() or self.grounder.known(word) or _ooc_verb([word], 0) \
                or is_common_english(word):
            return None  # "show" is a word of its own, not a typo of "stow"
        hits = [h for h in self.lex.verb_heads if abs(len(h) - len(word)) <= 1 and OSA.distance(word, h) <= 1]
        return hits[0] if len(hits) == 1 else None

    def _charging_place(self) -> str | None:
        """The one place of the world named for charging (by its name or an alias), if any."""
        vocab = self.grounder.vocab
        places = set(vocab.locations) | set(vocab.spawns) | set(vocab.rooms)
        named = {p for p in places if "charg" in p} | {t for a, t in vocab.aliases.items() if "charg" in a and t in places}
        named = {vocab.spawn_parents.get(p, p) for p in named}  # a location and its spawn are one place
        return next(iter(named)) if len(named) == 1 else None

    def _go_sense(self) -> VerbSense | None:
        """The contract verb for going somewhere."""
        return next((v for v in self.lex.verbs.values() if v.role == "navigate" and not v.transfer and not v.back), None)

    def _place_sense(self) -> VerbSense | None:
        """The contract verb for putting things down, for statements that mean it."""
        skill = self.lex.skills.get("place")
        return next((v for v in self.lex.verbs.values() if v.skill == skill and v.role == "place"), None)

    def _capabilities(self) -> str:
        return ", ".join(sorted(self.lex.skills.values()))

    # ------------------------------------------------------------------ statements

    def _statement(self, clause: Clause, tokens: list[str]) -> list[Clause] | None:
        """Clauses that state facts rather than give orders: where the operator is, where a thing
        is ("the bread is in the pantry", "there is soda in the fridge", "somebody left the
        butter on the table")."""
        while len(tokens) > 2 and tokens[0] in ("maybe", "perhaps", "probably", "possibly"):
            tokens = tokens[1:]  # "maybe I left the butter on the desk"
        k = 1
        while k < len(tokens) and tokens[k] in MODALS:
            k += 1  # "I might have left ..."
        if len(tokens) > k + 1 and tokens[0] in SUBJECTS and tokens[k] in CLOSED_PAST:
            place = self._ground_np(_strip_det(tokens[k + 1 :]), SOURCE, "place")
            clause.role, clause.args["at"] = "closed", [place] if place is not None else []
            return [clause]  # "somebody shut the pantry": it is closed now
        if len(tokens) > k + 2 and tokens[0] in SUBJECTS and tokens[k] in PUT_PAST:
            return self._belief(clause, tokens[k + 1 :], subject=None)
        teller = next((j for j in range(1, 4) if j < len(tokens) - 2 and tokens[j] in PUT_PAST), None)
        if teller is not None and tokens[0] in ("my", "our", "your", "the", "someone", "somebody") \
                and not self.names_in(tokens[:teller]):
            return self._belief(clause, tokens[teller + 1 :], subject=None)  # "my kid left the snacks on the desk"
        if _match_prep(tokens, 0) is not None and "there" in tokens[1:6]:
            k = tokens.index("there", 1)
            if tokens[k + 1 : k + 2] in (["is"], ["are"]) and self.names_in(tokens[k + 2 :]) and all(
                    n in self.grounder.vocab.locations or n in self.grounder.vocab.rooms for n in self.names_in(tokens)):
                place = self._ground_np(_strip_det(tokens[k + 2 :]), PLACE, "place")  # "In the kitchen there's a pantry."
                clause.role = "noop"
                self.notes.append(f"read '{' '.join(tokens)}' as saying where {place.names[0] if place else 'it'} is")
                return [clause]
        if tokens[0] in ("i", "we") and (start := self._thing_said_of(tokens)) is not None:
            return self._belief(clause, tokens[start:], subject=None)  # "I spilled my snacks on the desk"
        if tokens[0] == "i" or tokens[:2] == ["we", "are"]:
            return self._operator_at(clause, tokens)
        if tokens[0] == "there" and len(tokens) > 1 and tokens[1] in COPULAS:
            return self._belief(clause, tokens[2:], subject=None)
        tokens = _goal_as_goes(tokens)  # "the butter needs to be in the fridge": it goes there
        verbs = COPULAS | GOAL_VERBS  # "the bread goes in the fridge", "it ends up on the table"
        for p in range(1, min(len(tokens), 14)):
            if tokens[p] in verbs and self._looks_like_subject(tokens[:p]):
                clause.goal |= tokens[p] in GOAL_VERBS and tokens[p] not in COPULAS  # "the bread goes in ..."
                return self._belief(clause, tokens[p + 1 :], subject=tokens[:p])
        return None

    def _looks_like_subject(self, tokens: list[str]) -> bool:
        words = [t for t in tokens if t not in DETERMINERS and t not in QUANTIFIERS]
        if not words:
            return bool(tokens) and tokens[-1] in PRONOUNS
        if words in (["it"], ["they"], ["that"], ["this"]):
            return True
        if self.lex.match_verb(tokens, 0) is not None:
            return False
        if "from" in words:
            words = words[: words.index("from")]  # "the bread from the kitchen goes ..."
        if len(self._list_names(words)) > 1:
            return True  # "the bread, the snacks and the butter go on the table"
        return bool(words) and self.grounder.ground(words, THING + PLACE).entity is not None

    def _thing_said_of(self, tokens: list[str]) -> int | None:
        """Where an object named before the first place of an "I ..." statement begins ("I spilled *my
        snacks* on the desk"): the statement says where that object is, not where the operator is."""
        prep = next((k for k in range(1, len(tokens)) if (hit := _match_prep(tokens, k)) and hit[0] in ("at", "to")), None)
        if prep is None or tokens[1:2] in (["am"], ["will"], ["was"], ["have"], ["would"]):
            return None
        for k in range(1, prep):
            hit = self.grounder.longest(tokens, k) if tokens[k] not in GENERIC_WORDS else None
            if hit is not None and any(e.kind in THING for e in hit[1]):
                while k > 1 and tokens[k - 1] in DETERMINERS:
                    k -= 1
                return k
        return None

    def _operator_at(self, clause: Clause, tokens: list[str]) -> list[Clause]:
        clause.role = "operator_at"
        rest = tokens[1:]
        for i, token in enumerate(rest):
            hit = _match_prep(rest, i)
            if hit and hit[0] == "at":
                np, more = self._np_until_verb(rest[i + hit[1] :])
                cut = next((k for k in range(1, len(np)) if np[k] in ("and", ",", "but", "so", "with")), None)
                if cut is not None and self.grounder.ground(_strip_det(np[:cut]), PLACE).entity is not None:
                    np = np[:cut]  # "I'm stuck in the office and starving"
                inner = next((k for k in range(1, len(np)) if np[k] in ("in", "on", "at")), None)
                if inner is not None:  # "at the desk in the office": the desk, which is in the office
                    first = self.grounder.ground(_strip_det(np[:inner]), PLACE)
                    second = self.grounder.ground(_strip_det(np[inner + 1 :]), PLACE)
                    vocab = self.grounder.vocab
                    if first.entity is not None and second.entity is not None and first.entity.name in vocab.rooms \
                            and vocab.location_rooms.get(second.entity.name) == first.entity.name:
                        np = np[inner + 1 :]  # "in the office at my desk": the desk
                    elif first.entity is not None:
                        np = np[:inner]
                mention = self._ground_np(np, PLACE, "place")
                if mention is not None and mention.kind == "place":
                    self.discourse.operator_at = mention.names[0]
                    clause.args["at"] = [mention]
                out = [clause]
                if more:
                    out += self.parse_chunk(Chunk({"and"}, more), clause.sentence, None)
                return out
        clause.role = "noop"  # "I want ...", "I think ..." without a place: nothing to record
        return [clause]

    def _belief(self, clause: Clause, rest: list[str], subject: list[str] | None) -> list[Clause]:
        """"X is in Y", "Y has X", "there is X in Y": where a thing is believed to be."""
        clause.role = "belief"
        if any(t in ("no", "not", "nothing", "none") for t in rest[:3]):
            clause.absence = True
            rest = [t for t in rest if t not in ("none", "nothing")]  # "if there are none"
        while rest and (rest[0] in COPULA_FILLERS or rest[0] in ("no", "some", "any")) \
                and not (clause.goal and rest[0] == "to"):  # "the soda goes *to* the desk"
            rest = rest[1:]
        if rest[:1] == ["gone"] and len(rest) > 1 and _match_prep(rest, 1) is None and rest[1] not in ("and", ","):
            rest = rest[2:]  # "the bread has gone stale": how it is, not that it is missing
        if rest[:1] and rest[0] in ABSENCE:
            clause.absence = True  # "if they are gone": not there, not "goes"
            if subject is not None and _strip_det(subject):  # "if the bread is missing": which thing
                clause.direct += [m for m in self._coordinated(_strip_det(subject), THING, "thing") if m.kind == "thing"]
            more = [t for t in rest[1:] if t not in ("and", ",")]
            places = self._coordinated(_strip_det(more[1:]), SOURCE, "place") if more[:1] and _match_prep(more, 0) else []
            if places:  # "if the bread is missing from the pantry"
                clause.args["at"] = [m for m in places if m.kind == "place"]
            return [clause]
        goes = rest and (_lemma_in(rest[0], {"go", "belong", "end", "get", "land"}) or clause.goal)
        while goes and rest and rest[0] in ("up", "ends", "end", "gets", "get", "goes", "go", "lands", "land", "winds"):
            rest = rest[1:]
        if goes and subject is not None and (sense := self._place_sense()) is not None:
            clause.verb, clause.role = sense, sense.role  # "the soda should go on the table"
            more = self._arguments(clause, [*subject, *rest])
            return [clause] + (self.parse_chunk(Chunk({"and"}, more), clause.sentence, clause) if more else [])
        if rest and rest[0] in CLOSED_WORDS and subject is not None:
            place = self._ground_np(_strip_det(subject), SOURCE, "place")
            clause.role = "closed"
            clause.args["at"] = [place] if place is not None else []
            more = [t for t in rest[1:] if t not in ("and", ",")]
            return [clause] + (self.parse_chunk(Chunk({"and"}, more), clause.sentence, None) if more else [])
        subjects: list[Mention] = []
        if subject is not None:  # "the butter and the soda are both in the fridge": both of them
            subjects = self._coordinated(_strip_det(subject), THING + SOURCE, "thing")
        subject_mention = subjects[0] if len(subjects) == 1 else None
        more = self._arguments(clause, rest, default_want=THING if not subjects
                               or subjects[0].kind == "place" else SOURCE)
        for mention in reversed(subjects):
            if mention.kind == "place":
                clause.args.setdefault("at", []).insert(0, mention)
            else:
                clause.direct.insert(0, mention)
        if subject_mention is None and len(subjects) > 1 and all(m.kind == "thing" for m in subjects):
            self.discourse.things = [n for m in subjects for n in m.names]
        out = [clause]
        if more:
            out += self.parse_chunk(Chunk({"and"}, more), clause.sentence, None)
        return out

    # ------------------------------------------------------------------ arguments

    def _want(self, clause: Clause, prep: str) -> tuple[tuple[str, ...], str]:
        """Which vocabulary classes a slot takes, by the verb's role and the preposition."""
        role = clause.role
        verb = clause.verb
        if prep in ("for", "with"):
            return THING, "thing"
        if prep == "via":
            return PLACE, "place"
        if prep == "except":
            return SOURCE + THING, "place"
        if role == "navigate":
            if prep == "":
                return (THING + PLACE, "thing") if verb is not None and verb.transfer else (PLACE, "place")
            return PLACE, "place"
        if role == "detect":
            if prep == "":
                if verb is not None and (verb.text in SEARCH_PLACE_FIRST or verb.contract_verb in SEARCH_PLACE_FIRST):
                    return SOURCE + THING, "place"
                return THING + SOURCE, "thing"
            return SOURCE, "place"
        if role in ("pick", "place"):
            if prep == "":
                return THING, "thing"
            return (PLACE, "place") if prep == "to" else (SOURCE, "place")
        if role == "scratch":
            return (THING + PLACE, "thing")
        if role == "swap":
            return (THING, "thing") if prep in ("", "with") else (SOURCE, "place")
        if role in ("open", "close"):
            return SOURCE, "place"
        return THING + SOURCE, "thing"

    def _arguments(self, clause: Clause, tokens: list[str],
                   default_want: tuple[str, ...] | None = None) -> list[str]:
        """Read the direct object and prepositional phrases; returns the tokens of a second clause
        if another verb starts mid-way."""
        tokens = _drop_relative(tokens)
        if clause.role == "place" and tokens and _match_prep(tokens, 0) is None and not clause.direct:
            if self._whole(_strip_det([t for t in tokens if t not in FILLER_WORDS]), place=True):
                tokens = ["it", "on", *tokens]  # "get bread. put desk.": put it on the desk
        segments: list[tuple[str, list[str]]] = []
        prep, current = "", []
        i = 0
        while i < len(tokens):
            token = tokens[i]
            if token == "," and not current:
                i += 1
                continue
            if self._particle(tokens, i):
                clause.back |= token == "back"
                clause.down |= token == "down"
                clause.away |= token == "away"
                i += 1
                continue
            if token == "but" and current and current[-1] in ("anywhere", "everywhere", "anyplace"):
                current = current[:-1]  # "somewhere in the office, anywhere but the trash can"
                if current or segments or prep:
                    segments.append((prep, current))
                prep, current = "except", []
                i += 1
                continue
            if token == "to" and (current or segments) and i + 1 < len(tokens) and self._verb_starts(tokens, i + 1) \
                    and (prep != "" or segments):  # "go to the desk *to pick up* the waste": then that
                segments.append((prep, current))
                return self._finish(clause, segments, default_want) or tokens[i + 1 :]
            hit = _match_prep(tokens, i)
            if hit is not None and not (hit[0] == "at" and tokens[i] == "by" and i + 1 < len(tokens)
                                        and tokens[i + 1] == "way"):
                if current[-2:] in (["somewhere", "else"], ["anywhere", "else"]):
                    current = current[:-1]  # "somewhere else in the kitchen": other than where it is
                somewhere = bool(current) and current[-1] in ("somewhere", "anywhere") and hit[0] == "at"
                if somewhere:  # "take the bread somewhere in the office": a destination
                    current, clause.somewhere = current[:-1], True
                if current or segments or prep:
                    segments.append((prep, current))
                prep, current = ("to" if somewhere else hit[0]), []
                clause.back |= tokens[i] == "back"
                i += hit[1]
                continue
            if token in ("where", "wherever") and current and prep == "":
                segments.append((prep, current))  # "put it back *where you found it*": a place
                prep, current = "to", [token]
                i += 1
                continue
            if token in OPERATOR_WORDS and not current and prep in ("", "to", "for"):
                clause.recipient = True
                i += 1
                hit = _match_prep(tokens, i)
                if hit is not None and hit[0] == "at":  # "to me in the office": where the operator is
                    if prep or segments:
                        segments.append((prep, current))
                    prep, current = "operator_at", []
                    i += hit[1]
                continue
            if current and self._verb_starts(tokens, i):
                segments.append((prep, current))
                return self._finish(clause, segments, default_want) or tokens[i:]
            current.append(token)
            i += 1
        segments.append((prep, current))
        self._finish(clause, segments, default_want)
        return []

    def _inside_name(self, tokens: list[str], i: int) -> bool:
        for k in range(max(0, i - self.grounder.max_len + 1), i):
            hit = self.grounder.longest(tokens, k)
            if hit is not None and k + hit[0] > i:
                return True
        return False

    def _particle(self, tokens: list[str], i: int) -> bool:
        """"pick it *up*", "put it *down*" — but "*off* the table" and "*back to* dining" are
        prepositional phrases."""
        if tokens[i] not in PARTICLES:
            return False
        hit = _match_prep(tokens, i)
        if hit is None:
            return True
        if hit[1] >= 2:
            return False
        nxt = i + 1
        return not (nxt < len(tokens) and (tokens[nxt] in DETERMINERS or self.grounder.is_name_start(tokens, nxt)))

    def _verb_starts(self, tokens: list[str], i: int) -> bool:
        if tokens[i - 1] in DETERMINERS or self.grounder.is_name_start(tokens, i):
            return False
        if i >= 2 and tokens[i - 2] in ("where", "wherever", "whichever", "whatever") and tokens[i - 1] in ("you", "i", "we", "it", "they"):
            return False  # "to where you started": a place described by a clause, not a new order
        if self._inside_name(tokens, i):
            return False  # "a soft *drink*": part of a vocabulary phrase that began earlier
        participle = tokens[i] in AFTER_A_NOUN
        if participle and (self._inside_name(tokens, i - 1) or self.grounder.is_name_start(tokens, i - 1)
                           or tokens[i - 1] == "being"):
            return False  # "I'd like the snacks *brought* to the table": what should happen to them
        if _after_auxiliary(tokens, i) and len(lemma_candidates(tokens[i])) > 1:
            return False  # "where the bread is *kept*": a passive participle, not an order
        return self.lex.match_verb(tokens, i) is not None or _ooc_verb(tokens, i) is not None

    def _finish(self, clause: Clause, segments: list[tuple[str, list[str]]],
                default_want: tuple[str, ...] | None) -> list[str]:
        split: list[tuple[str, list[str]]] = []
        last_place: str | None = None
        landmark_only = ""
        toward = "to" if clause.verb is not None and clause.verb.transfer else "at"
        for prep, words in segments:
            while len(words) > 1 and words[-1] in TRAILING:
                words = words[:-1]
            if len(words) > 1 and words[-1] in PLACE_PRONOUNS and words[-2] not in ("from", "of"):
                split += [(prep, words[:-1]), (toward if words[-1] == "there" else "", words[-1:])]
            else:
                split.append((prep, words))  # "pick up the trash *there*", "bring it *here*"
        previous_was_place = False
        for prep, words in split:
            was_place, previous_was_place = previous_was_place, False
            keep_first = _ordinal(words) is not None  # "the first one" is a pick from a list
            words = [w for w in words if w not in FILLERS or w in ("first",)]
            words = [w for w in words if w != "first" or keep_first]
            if not words:
                continue
            if prep == "for" and clause.verb is not None and clause.verb.transfer:
                if self._whole(_strip_det(words), place=True):
                    prep = "to"  # "get the bread for the table": to the table
            if prep == "with" and words in (["you"], ["yourself"], ["you", "back"]):
                clause.with_you = True
                continue  # "bring the bread with you": the robot carries it
            if prep == "near" and last_place is not None and was_place:
                self.notes.append(f"read '{' '.join(words)}' as describing {last_place}")
                continue  # "the small bin right next to it": which bin, not a second place
            if prep == "near":  # "next to the bread on the table": a landmark, not a destination
                landmark = self.grounder.ground(_strip_det(words), THING + SOURCE)
                seen = self._seen_at(landmark.entity.name) if landmark.entity is not None \
                    and not landmark.entity.is_place else None
                if seen is not None:  # "next to the soda": where the soda is now
                    words, prep = [seen], "at"
                elif landmark.entity is not None and not landmark.entity.is_place:
                    self.notes.append(f"ignored '{' '.join(words)}' as a landmark: the robot places "
                                      "at a spawn, not next to an object")
                    landmark_only = landmark_only or " ".join(words)
                    continue
                prep = "at"
            want, what = self._want(clause, prep)
            if default_want is not None and prep == "":
                want, what = default_want, "thing" if default_want[0] in THING else "place"
            if prep == "at" and clause.role == "belief":
                want, what = SOURCE, "place"
            saved = (list(self.discourse.things), list(self.discourse.thing_kinds), self.discourse.unnamed)
            try:
                mentions = self._coordinated(words, want, what)
            except Refusal:
                if prep != "for" or self._leftover_matters(words):
                    raise
                self.notes.append(f"ignored 'for {' '.join(words)}': nothing the robot does")  # "for breakfast"
                continue
            if prep == "except":  # "everything except the butter, and put *it* on the desk": not the butter
                self.discourse.things, self.discourse.thing_kinds, self.discourse.unnamed = saved
            if prep == "" and clause.verb is not None and clause.verb.transfer and clause.role == "navigate" \
                    and not any(m.kind == "thing" for m in mentions):
                mentions = self._coordinated(words, PLACE, "place")
            if prep == "at" and last_place is not None and self._room_of_place(mentions, last_place):
                self.notes.append(f"read '{' '.join(words)}' as where {last_place} is")
                self.discourse.places = [last_place]  # "... and set it down there": at that place
                continue
            other_room = self._other_room(mentions, last_place) if prep == "at" and last_place else None
            alike = self._alike_in_room(last_place, mentions[0].names[0]) if other_room is not None else None
            if alike is not None and last_place is not None:  # "the bin in the trash room": the dumpster
                for bucket in [clause.direct, *clause.args.values()]:
                    for m in bucket:
                        if m.kind == "place" and m.names == [last_place]:
                            m.names = [alike]
                self.notes.append(f"read '{last_place} in the {mentions[0].names[0]}' as {alike}: {last_place} "
                                  f"is in the {other_room}, and {alike} is the place of its kind in the "
                                  f"{mentions[0].names[0]}")
                self.discourse.places = [alike]
                last_place = alike
                continue
            if other_room is not None:
                raise Refusal(f"{last_place} is in the {other_room}, not in the {mentions[0].names[0]}: "
                              "say which place you mean")
            if prep == "":
                scopes = [place for m in mentions if m.kind == "thing" for place in m.scope]
                if scopes:  # "the desk trash": the trash on the desk
                    clause.args.setdefault("from", []).append(Mention("place", scopes, text=" ".join(words)))
            bucket = clause.direct if prep == "" else clause.args.setdefault(prep, [])
            bucket.extend(mentions)
            places = [m for m in mentions if m.kind == "place" and len(m.names) == 1]
            last_place = places[-1].names[0] if places else last_place
            previous_was_place = bool(places)
        if landmark_only and not clause.args.get("to") and not clause.args.get("at") and clause.role == "place":
            raise Refusal(f"I do not know where '{landmark_only}' is, so I can not put it next to it: name the place")
        return []

    def _where_thing_is(self, words: list[str], text: str) -> Mention | None:
        """"wherever the bread is kept", "where the soda lives": the place the robot last saw it;
        None when no object is named there ("where it was" is the origin, read elsewhere)."""
        thing = _strip_det([w for w in words if w not in COPULAS and w not in COPULA_FILLERS
                            and w not in ("lives", "live", "belongs", "belong", "goes", "go")])
        if not thing or thing[0] in PRONOUNS | PLURAL_PRONOUNS | OPERATOR_WORDS | {"i", "we", "you"}:
            return None
        hit = self.grounder.longest(thing, 0)  # "wherever the soda is kept *these days*"
        entity = next((e for e in hit[1] if not e.is_place), None) if hit is not None else None
        if entity is None:
            return None
        place = self._seen_at(entity.name)
        if place is None:
            raise Refusal(f"I do not know where the {entity.name} is now ('{text}'): name the place")
        return self._remember(Mention("place", [place], text=text))

    def _describes_place(self, tokens: list[str], clauses: list[Clause]) -> bool:
        """"(the one in the office)" after a place: which one is meant; said back when it fits the
        place named just before, refused when it does not."""
        if tokens[:2] not in (["the", "one"], ["that", "one"], ["which", "is"]) or len(tokens) < 4:
            return False
        hit = _match_prep(tokens, 2)
        if hit is None or not clauses:
            return False
        room = self.grounder.ground(_strip_det(tokens[2 + hit[1] :]), PLACE).entity
        last = next((m.names[0] for c in reversed(clauses) for ms in [c.args.get("to", []), c.args.get("at", [])]
                     for m in ms if m.kind == "place" and len(m.names) == 1), None)
        if room is None or last is None:
            return False
        vocab = self.grounder.vocab
        where = vocab.location_rooms.get(vocab.spawn_parents.get(last, last))
        if where is not None and where != room.name and room.name in vocab.rooms:
            raise Refusal(f"{last} is in the {where}, not in the {room.name}: say which place you mean")
        self.notes.append(f"read '{' '.join(tokens)}' as describing {last}")
        return True

    def _other_at_place(self, tokens: list[str]) -> list[str]:
        """"the other thing that's in the fridge": what the robot last saw there, less what the command
        has named (when that leaves exactly one)."""
        for k in range(len(tokens) - 3):
            if tokens[k] != "other" or tokens[k + 1] not in ("thing", "one", "item", "object"):
                continue
            j = k + 2
            if tokens[j : j + 2] in (["that", "is"], ["which", "is"]):
                j += 2
            hit = _match_prep(tokens, j) if j < len(tokens) else None
            if hit is None or hit[0] != "at":
                continue
            end = j + hit[1]
            while end < len(tokens) and tokens[end] in DETERMINERS:
                end += 1
            place = self.grounder.longest(tokens, end)
            if place is None or not any(e.is_place for e in place[1]):
                continue
            name = next(e.name for e in place[1] if e.is_place)
            named = set(self.discourse.things) | set(self.moved) | self.names_in(self.command_tokens)
            there = [c for c in dict.fromkeys(self.robot.things_at([name], self.grounder.vocab.spawn_parents))
                     if c not in named]
            if len(there) == 1:
                start = k - 1 if k > 0 and tokens[k - 1] == "the" else k
                self.notes.append(f"read '{' '.join(tokens[start : end + place[0]])}' as the {there[0]} "
                                  f"(what the robot last saw at {name}, besides what you named)")
                return [*tokens[:start], "the", there[0], "from", *tokens[end : end + place[0]], *tokens[end + place[0] :]]
        return tokens

    def _something_to(self, tokens: list[str]) -> list[str]:
        """"something to drink" is a drink when the world has one by that name; "something to eat"
        is something (which of the world's objects are food is not said in the contract)."""
        for k in range(len(tokens) - 2):
            if tokens[k] in ("something", "anything") and tokens[k + 1] == "to" and tokens[k + 2] in (
                    "eat", "drink", "munch", "nibble", "snack"):
                named = self.grounder.ground([tokens[k + 2]], THING).entity
                head = ["a", tokens[k + 2]] if named is not None and not named.is_place else [tokens[k]]
                return [*tokens[:k], *head, *tokens[k + 3 :]]
        return tokens

    def _route_note(self, tokens: list[str]) -> list[str]:
        """"pantry -> bread -> table": a place, a thing, a place — moving the thing from one to the
        other; "move soda fridge -> desk": a thing, then where from and where to."""
        if len(tokens) >= 5 and tokens.count("to") == 1 and "," not in tokens and "from" not in tokens:
            hit = self.lex.match_verb(tokens, 0)
            k = tokens.index("to")
            if hit is not None and hit[0].transfer:
                body = tokens[hit[1] : k]
                for cut in range(1, len(body)):
                    if self._whole(_strip_det(body[:cut]), place=False) and self._whole(_strip_det(body[cut:]), place=True):
                        return [*tokens[: hit[1]], *body[:cut], "from", *body[cut:], *tokens[k:]]
        if len(tokens) < 5 or tokens.count("to") != 2 or "," in tokens:
            return tokens
        first, second = tokens.index("to"), len(tokens) - 1 - tokens[::-1].index("to")
        if self._whole(_strip_det(tokens[:first]), place=True) and self._whole(
                _strip_det(tokens[first + 1 : second]), place=False) and self._whole(_strip_det(tokens[second + 1 :]), place=True):
            return ["move", *tokens[first + 1 : second], "from", *tokens[:first], "to", *tokens[second + 1 :]]
        return tokens

    def _whole(self, words: list[str], place: bool) -> bool:
        """Whether ``words`` are exactly one vocabulary phrase whose every reading is a place (or,
        with ``place`` False, none of them is)."""
        hit = self.grounder.longest(words, 0) if words else None
        return hit is not None and hit[0] == len(words) and all(e.is_place == place for e in hit[1])

    def _reorder(self, clause: Clause, order: list[list[str]]) -> None:
        """"..., the bread first": the things the clause names, in the order the operator gave."""
        wanted: list[str] = []
        for words in order:
            hit = self.grounder.ground(_strip_det(words), THING)
            if hit.entity is None or hit.entity.is_place:
                raise Refusal(f"I do not know which thing '{' '.join(words)}' is, to do it first")
            wanted.append(hit.entity.name)
        named = [n for m in clause.direct if m.kind == "thing" for n in m.names]
        if not set(wanted) <= set(named):
            raise Refusal(f"'{' '.join(order[0])} first' names something the clause does not")
        rank = {name: k for k, name in enumerate(wanted)}
        clause.direct.sort(key=lambda m: min((rank.get(n, len(rank)) for n in m.names), default=len(rank)))
        self.notes.append(f"the robot takes the {wanted[0]} first, as you said")

    def _note_moves(self, clause: Clause) -> None:
        """Where the command has put each thing so far ("put the soda on the desk, then the butter
        beside it": the desk)."""
        if clause.verb is None or clause.negated or not (clause.role == "place" or clause.verb.transfer):
            return
        dests = [m for m in clause.args.get("to", []) + (clause.args.get("at", []) if clause.role == "place" else [])
                 if m.kind == "place" and len(m.names) == 1]
        things = [n for m in clause.direct if m.kind == "thing" for n in m.names] or list(self.discourse.things)
        if dests:
            for thing in things:
                self.moved[thing] = dests[-1].names[0]

    def _seen_at(self, category: str) -> str | None:
        """The place the command has put ``category`` at, or else the one place the robot last saw
        objects of it, said back in a note."""
        if category in self.moved:
            self.notes.append(f"the {category} will be at {self.moved[category]} by then")
            return self.moved[category]
        places = self.robot.places_of(category, self.grounder.vocab.spawn_parents)
        if len(places) != 1:
            return None
        self.notes.append(f"the robot last saw the {category} at {places[0]}")
        return places[0]

    def _other_room(self, mentions: list[Mention], place: str) -> str | None:
        """The room a place really stands in, when the command puts it in another one ("the bin in
        the trash room" while the bin is in the office)."""
        if len(mentions) != 1 or mentions[0].kind != "place" or mentions[0].entity_kinds != ["room"]:
            return None
        vocab = self.grounder.vocab
        actual = vocab.location_rooms.get(vocab.spawn_parents.get(place, place))
        return actual if actual is not None and actual != mentions[0].names[0] else None

    def _alike_in_room(self, place: str, room: str) -> str | None:
        """The one location in ``room`` of the same kind as ``place``, the kind read from the world's
        spawn names ("bin_disposal", "dumpster_disposal": both disposals)."""
        vocab = self.grounder.vocab
        location = vocab.spawn_parents.get(place, place)

        def kinds(loc: str) -> set[str]:
            return {spawn.rsplit("_", 1)[-1] for spawn, parent in vocab.spawn_parents.items()
                    if parent == loc and "_" in spawn}

        mine = kinds(location)
        alike = [loc for loc, r in vocab.location_rooms.items() if r == room and loc != location and kinds(loc) & mine]
        return alike[0] if len(alike) == 1 else None

    def _room_of_place(self, mentions: list[Mention], place: str) -> bool:
        """"the charger *in the storage closet*": a room named right after a place that stands in it
        says where that place is; it is not a second destination."""
        if len(mentions) != 1 or mentions[0].kind != "place" or mentions[0].entity_kinds != ["room"]:
            return False
        vocab = self.grounder.vocab
        location = vocab.spawn_parents.get(place, place)
        return vocab.location_rooms.get(location) == mentions[0].names[0]

    def _coordinated(self, words: list[str], want: tuple[str, ...], what: str) -> list[Mention]:
        """"the bread and the butter", "pantry, fridge or desk" -> one mention each."""
        parts: list[list[str]] = [[]]
        alternatives = False
        i = 0
        while i < len(words):
            w = words[i]
            if w in (",", "and", "or", "plus", "then", "nor") or words[i : i + 3] == ["as", "well", "as"]:
                alternatives |= w == "or"
                i += 3 if w == "as" else 1
                if parts[-1]:
                    parts.append([])
                continue
            parts[-1].append(w)
            i += 1
        parts = [p for p in parts if p]
        if len(parts) > 1 and parts[0][0] in ("both", "either", "neither"):
            parts[0] = parts[0][1:]  # "both the bread and the snacks" names two things, not instances
        out: list[Mention] = []
        said = len(self.notes)
        for k, part in enumerate(parts):
            if not part:
                continue
            try:
                mention = self._ground_np(part, want, what)
            except Refusal:
                head = self._grounded_head(_strip_det(words), want) if k > 0 else None
                if head is None:
                    raise
                del self.notes[said:-1]  # what was said of the first part no longer holds
                return [self._ground_np(head, want, what)]  # "on the desk nice and neat": one place

            if mention is not None:
                mention.alternatives = alternatives
                out.append(mention)
        named = [m.names[0] for m in out if len(m.names) == 1 and not m.pronoun]
        if len(named) > 1:
            self.discourse.listed = named  # "I need the snacks and the soda. Put the first one ..."
            if all(m.kind == "thing" for m in out):
                self.discourse.things = named  # "... and the soda. Take them to the table"
        return out

    def _np_until_verb(self, tokens: list[str]) -> tuple[list[str], list[str]]:
        for i in range(1, len(tokens)):
            if self._verb_starts(tokens, i):
                return tokens[:i], tokens[i:]
        return tokens, []

    def _ground_np(self, words: list[str], want: tuple[str, ...], what: str) -> Mention | None:
        """One noun phrase -> a mention; refuses when it names nothing in this world."""
        text = " ".join(words)
        if tuple(words) in EVERYWHERE or tuple(_strip_det(words)) in EVERYWHERE:
            return Mention("everywhere", text=text)
        if _strip_det(words) in (["room"], ["rooms"]) and set(words) & {"every", "each", "all", "the"} - (
                {"the"} if _strip_det(words) == ["room"] else set()):
            rooms = list(self.grounder.vocab.rooms)  # "visit every room", "through all the rooms"
            self.notes.append(f"read '{text}' as {', '.join(rooms)}")
            return Mention("place", rooms, ["room"] * len(rooms), text=text)
        if set(words) & QUANTITY_WORDS or any(_number(w) for w in words[:2]):
            vague = self._vague(words, text)  # "any one thing", "two things": before "the thing" as a pronoun
            if vague is not None:
                return vague
        if words and words[-1] in PRONOUNS | PLURAL_PRONOUNS and all(w in DETERMINERS | PRONOUNS | PLURAL_PRONOUNS for w in words):
            mention = self._pronoun(what, text, False)  # "pick that up", "the one"
            mention.plural = bool(set(words) & PLURAL_PRONOUNS)
            return mention
        vague = self._vague(words, text)
        if vague is not None:
            return vague
        if all(w in ANY_WORDS or w in DETERMINERS or w in COPULAS or w == "else" for w in words):
            return Mention("any", text=text)
        if len(words) > 1 and words[-1] in ANY_WORDS - {"any", "all"}:
            words = words[:-1]
        quantifier = any(w in QUANTIFIERS for w in words[:3]) or words[:3] == ["the", "rest", "of"]
        core = _strip_det(words)
        if not core:
            core = [words[-1]] if words and words[-1] in PRONOUNS | PLURAL_PRONOUNS else []
        if not core:
            return None
        if tuple(core) in EVERYWHERE or tuple(words) in EVERYWHERE:
            return Mention("everywhere", text=text)

        if what == "thing" and _names_held(core) and self.robot.holding is not None:
            held = self.robot.holding  # "put down whatever you're holding"
            self.notes.append(f"read '{text}' as the {held} the robot holds")
            return self._remember(Mention("thing", [held], self.grounder.kinds_of.get(held, ["category"])[:1], text=text))
        if core[0] in OPERATOR_WORDS or core in (["where", "i", "am"], ["my", "location"]):
            return Mention("operator", text=text)
        ordinal = _ordinal(core)
        if ordinal is not None:
            return self._from_list(ordinal, text)
        if "other" in words and set(words) <= {"the", "other", "one", "thing", "item"}:
            others = [n for n in self.discourse.listed if n not in self.discourse.things]
            if len(others) == 1:  # "leave the soda on the table, then bring the other one"
                return self._remember(Mention("thing", others, self.grounder.kinds_of.get(others[0], [])[:1], text=text))
            raise Refusal(f"I do not know which one '{text}' means: name it")
        if core[0] in ("whichever", "whatever") and len(core) > 1 and core[1] not in ("you", "one", "of", "it"):
            core = [w for w in core[1:] if w not in COPULAS]  # "whatever table is in the dining room"
        while len(core) > 1 and core[-1] in TRAILING_PARTICIPLES:
            core = core[:-1]  # "the rubbish sitting (on the desk)"
        if core[0] in ("whichever", "whatever") and len(core) > 1 and core[1] in ("you", "one", "of", "it"):
            return self._pronoun(what, text, False)  # "bring whichever you get to me"
        if what == "place" and core[0] in ("where", "wherever") and len(core) > 1:
            seen = self._where_thing_is(core[1:], text)  # "wherever the bread is kept"
            if seen is not None:
                return seen
        if _names_origin(core):
            return Mention("origin", text=text)  # "put it back where it was"
        if _names_start(core):
            if self.start is None:
                raise Refusal(f"I do not know where '{text}' is: the robot did not say where it stands")
            return Mention("place", [self.start], text=text)
        if core[0] in PLACE_PRONOUNS and len(core) == 1:
            return self._place_pronoun(core[0], text)
        if what == "place" and core[-1] in ("door", "doors", "lid") and len(core) > 1:
            core = core[:-1]  # "the fridge door": the fridge
        elif what == "place" and core in (["door"], ["doors"], ["lid"]) and self.discourse.places:
            place = self.discourse.places[-1]  # "put the soda in the fridge and close the door"
            self.notes.append(f"read '{text}' as the {place}'s")
            return Mention("place", [place], pronoun=True, text=text)
        while len(core) > 1 and core[-1] in TRAILING:
            core = core[:-1]  # "there either", "it too"
        if len(core) > 1 and core[-1] in PLACE_PRONOUNS:
            core = core[:-1]  # "them there", "the trash there"
        if core[0] in PRONOUNS | PLURAL_PRONOUNS and all(w in PRONOUNS | PLURAL_PRONOUNS for w in core):
            mention = self._pronoun(what, text, quantifier and not set(core) & PLURAL_PRONOUNS)
            mention.plural = bool(set(core) & PLURAL_PRONOUNS)
            return mention
        result = self.grounder.ground(core, want)
        for typed, fixed in result.corrections:
            note = f"read '{typed}' as '{fixed}'"
            if note not in self.notes:
                self.notes.append(note)
        if result.entity is not None:
            mention = Mention("place" if result.entity.is_place else "thing", [result.entity.name],
                              [result.entity.kind], quantifier=quantifier, text=text)
            if mention.kind == "thing":
                mention.scope = self._modifier_places(core)
                mention.other = bool({"other", "another"} & set(words)) and result.entity.kind == "category"
                number = next((n for n in (_number(w) for w in words[:2]) if n), None)
                if number is not None and result.entity.kind == "category":  # "two pieces of trash"
                    mention.count, mention.quantifier = number, True
            return self._remember(mention)
        if result.wrong_kind is not None:
            return self._wrong_kind(result.wrong_kind, text, what)
        fixed = [self.grounder.correct(w, english=True) or w for w in core]
        if fixed != core and self.grounder.ground(fixed, want).entity is not None:
            for typed, read in zip(core, fixed):  # "bring the bred": an English word, but no name of this world
                if typed != read:
                    self.notes.append(f"read '{typed}' as '{read}'")
            return self._ground_np(fixed, want, what)
        head = self._grounded_head(core, want)
        if head is not None:
            return self._ground_np(head, want, what)
        kind = "place" if what == "place" else "object"
        raise Refusal(f"'{' '.join(core)}' is not {'a' if kind == 'place' else 'an'} {kind} in this world "
                      f"({self._known_names(what)})")

    def _grounded_head(self, core: list[str], want: tuple[str, ...]) -> list[str] | None:
        """The longest front of a noun phrase that names something of the world, when the words after
        it say nothing the robot must honour ("the fridge *so it stays cold*", "my desk *getting
        warm*", "the pantry *where they were*"). Those words are said back as ignored; words that do
        matter (a name, a number, a negation, a condition, an order) keep the phrase unread."""
        for k in range(len(core) - 1, 0, -1):
            head, rest = core[:k], core[k:]
            if self._leftover_matters(rest):
                continue
            if self.grounder.ground(head, want).entity is not None:
                self.notes.append(f"ignored '{' '.join(rest)}' after '{' '.join(head)}'")
                return head
        return None

    def _leftover_matters(self, words: list[str]) -> bool:
        """Whether words left after a name carry meaning the tree would have to show: a name of the
        world, a number, a duration, a negation, a condition word, or a verb in command position."""
        if self.names_in(words) or any(_number(w) is not None or w in TIME_UNITS for w in words):
            return True
        if set(words) & (NEGATING | {"unless", "if", "until", "while"}):
            return True
        joins = ("and", "or", "then", "but", ",", ";", "plus")
        if words[0] in joins or any(w in joins and k + 2 < len(words) and words[k + 2] in DETERMINERS
                                    for k, w in enumerate(words)):
            return True  # "... and polish the mirror": another order, maybe one nobody wrote a rule for
        first = words[0]
        return self.lex.match_verb(words, 0) is not None and not first.endswith(("ing", "ed"))

    def _wrong_kind(self, entity: Entity, text: str, what: str) -> Mention:
        if what == "thing" and entity.is_place:
            raise Refusal(f"'{text}' is a place ({entity.name}), not an object the robot can handle")
        if what == "place" and not entity.is_place:
            raise Refusal(f"'{text}' is an object ({entity.name}), not a place the robot can go to")
        raise Refusal(f"'{text}' ({entity.name}) does not fit here")

    def _known_names(self, what: str) -> str:
        v = self.grounder.vocab
        if what == "place":
            return "places: " + ", ".join([*v.rooms, *v.locations])
        return "objects: " + ", ".join(v.categories)

    def _retry(self, chunk: Chunk) -> bool:
        """Clauses about trying a step again: "if the grab fails" (which step) and "just try again
        (two or three goes is fine)" (how often). They become ``self.retries``: role -> attempts."""
        tokens = chunk.tokens
        if self._inline_attempts(chunk):
            return False
        gerund = self._gerund_retry(tokens)
        if gerund is not None:  # "so try placing again if it does"
            self.retries[gerund] = max(self.retries.get(gerund, 0), 2)
            self.notes.append(f"the robot tries each {gerund} up to {self.retries[gerund]} times")
            return True
        if chunk.markers & {"if", "if_so", "otherwise"} and _has_phrase(self.sentence_tokens, RETRY_PHRASES) \
                and _has_phrase(self.sentence_tokens, FAILURE_WORDS) and not self.has_command(tokens) \
                and not self.names_in(tokens):
            return True  # "keep trying *if it does not work the first time*": when to retry, said with the retry
        if "if" in chunk.markers and _has_phrase(tokens, DRIVE_FAILURES) and not self.names_in(tokens) \
                and (_has_phrase(self.sentence_tokens, RETRY_PHRASES) or self._gerund_retry(self.sentence_tokens)):
            self.retry_role = "navigate"  # "if you get stuck on the way (somewhere)"
            if not _has_phrase(tokens, RETRY_PHRASES):
                return True
        elif "if" in chunk.markers and _has_phrase(tokens, FAILURE_WORDS):
            role = self._role_named(_drop_phrases(tokens, FAILURE_WORDS + RETRY_PHRASES))  # ("keep trying": not "keep")
            if role is None and _has_phrase(self.sentence_tokens, RETRY_PHRASES) and self.last_verbal is not None:
                role = self.last_verbal.role  # "keep trying if it does not work the first time"
            if role is not None:
                self.retry_role = role
                if not _has_phrase(tokens, RETRY_PHRASES):
                    return True
        granted = _counts_attempts(tokens) and not self.names_in(tokens) and all(
            _number(t) or t in ATTEMPT_WORDS or t in ATTEMPT_GRANTS for t in tokens)
        if not granted and not _has_phrase(tokens, RETRY_PHRASES):
            return False
        role = self.retry_role or (self.last_verbal.role if self.last_verbal is not None else None)
        if role is None:
            return False
        counts = [n for n in (_number(t) for t in [*tokens, *self.next_aside]) if n]  # "(two or three goes)"
        attempts = max(counts) if counts else KEEP_TRYING if _has_phrase(tokens, [("keep", "trying")]) else 2
        self.retries[role] = max(attempts, 2)
        self.notes.append(f"the robot tries each {role} up to {self.retries[role]} times")
        return True

    def _left_over(self, tokens: list[str]) -> list[str]:
        """"if there's any butter left in the fridge": "left" after the thing a "there is" asks about is
        what remains, not the verb "leave"."""
        for i in range(2, len(tokens)):
            if tokens[i] != "left" or "there" not in tokens[max(0, i - 6) : i]:
                continue
            hit = self.grounder.ground([tokens[i - 1]], THING)
            if hit.entity is not None and not hit.entity.is_place:
                return [*tokens[:i], *tokens[i + 1 :]]
        return tokens

    def _place_as_verb(self, tokens: list[str]) -> list[str]:
        """"take the soda off the table and bin it": a piece of furniture used as a verb, before "it" or
        "them", is putting it there."""
        for i in range(len(tokens) - 1):
            if tokens[i + 1] in ("it", "them", "that", "those", "this") and (i == 0 or tokens[i - 1] in ("and", ",", "then", "just", "please")) \
                    and tokens[i] in self.grounder.vocab.locations and self.lex.match_verb(tokens, i) is None:
                self.notes.append(f"read '{tokens[i]} {tokens[i + 1]}' as putting {tokens[i + 1]} in the {tokens[i]}")
                return [*tokens[:i], "put", tokens[i + 1], "in", "the", tokens[i], *tokens[i + 2 :]]
        return tokens

    def _place_not_place(self, tokens: list[str]) -> list[str]:
        """"... put it in the bin. The big bin, not the little one in the office.": a sentence of a place
        and what it is not, after an order with a destination, says which place was meant (a correction)."""
        if "," not in tokens or self.last_verbal is None or not (self.last_verbal.args.get("to") or self.last_verbal.args.get("at")):
            return tokens
        comma = tokens.index(",")
        head = [t for t in tokens[:comma] if t not in FILLER_WORDS]
        if tokens[comma + 1 : comma + 2] != ["not"] or not head or not self._whole(_strip_det(head), place=True) \
                or self.has_command(tokens):
            return tokens
        self.notes.append(f"read '{' '.join(tokens)}' as which place you meant")
        return ["no", "wait", *head]

    def _arrow_chain(self, tokens: list[str]) -> list[str]:
        """"fridge -> open -> detect soda -> pick soda -> table -> place": three or more short steps
        joined by arrows (read as "to" by the normalizer) are steps in order; a place alone is going there."""
        items: list[list[str]] = [[]]
        for token in tokens:
            if token == "to":
                items.append([])
            else:
                items[-1].append(token)
        items = [[t for t in item if t not in DETERMINERS] for item in items]
        if len(items) < 4 or any(not item or len(item) > 3 for item in items):
            return tokens
        steps: list[list[str]] = []
        for item in items:
            if self.lex.match_verb(item, 0) is not None:
                steps.append(item)
            elif self._whole(item, place=True):
                steps.append(["go", "to", *item])
            else:
                return tokens
        self.notes.append("read the arrows as steps in order")
        return [w for k, step in enumerate(steps) for w in ([",", "then", *step] if k else step)]

    def _comma_after_existence(self, tokens: list[str]) -> list[str]:
        """"if there is one put it on the table": the condition ends where a command verb starts (the
        comma left out)."""
        for i in range(len(tokens) - 3):
            if tokens[i] != "if" or tokens[i + 1 : i + 3] not in (["there", "is"], ["there", "are"]):
                continue
            for j in range(i + 3, min(len(tokens), i + 9)):  # ("if there is bring it here": one, left out)
                if tokens[j] in (",", ".", ";"):
                    break
                if self.lex.match_verb(tokens, j) is not None and (j == i + 3 or not _after_auxiliary(tokens, j)):
                    return [*tokens[:j], ",", *tokens[j:]]
        return tokens

    def _gerund_retry(self, tokens: list[str]) -> str | None:
        """"try placing again", "retry picking it once more": the skill role to try again, named by its gerund."""
        for k in range(len(tokens) - 2):
            word = tokens[k + 1]
            if tokens[k] not in ("try", "retry") or not word.endswith("ing") or not ({"again", "once"} & set(tokens[k + 2 : k + 5])):
                continue
            stem = word[:-3]
            for base in (stem, stem + "e", stem[:-1]):
                hit = self.lex.match_verb([base], 0)
                if hit is not None:
                    return hit[0].role
        return None

    def _inline_attempts(self, chunk: Chunk) -> bool:
        """"Try to pick up the soda up to three times": the count of attempts is on the step itself.
        Sets the retries for that step's role and takes the count out of the clause."""
        tokens = chunk.tokens
        start = _skip_lead_ins(tokens, 0)
        if not {"try", "attempt"} & set(tokens[: start + 1]):
            return False
        start = max(k for k in range(start + 1) if tokens[k] in ("try", "attempt"))
        for k in range(start + 1, len(tokens) - 1):
            number = _number(tokens[k])
            if number and tokens[k + 1] in ATTEMPT_WORDS | {"time", "try", "attempt", "go"}:
                cut = k - 2 if tokens[k - 2 : k] == ["up", "to"] else k - 1 if tokens[k - 1] in ("max", "maximum") else k
                rest = [*tokens[:cut], *tokens[k + 2 :]]
                body = rest[start + 1 :]
                body = body[1:] if body[:1] in (["to"], ["and"]) else body
                role = self.lex.match_verb(body, 0)
                if role is None:
                    return False
                self.retries[role[0].role] = max(number, 1)
                self.notes.append(f"the robot tries each {role[0].role} up to {number} times")
                chunk.tokens = rest
                return True
        return False

    def _role_named(self, tokens: list[str]) -> str | None:
        """The skill role a clause names by a verb or its noun ("the grab", "the pick-up")."""
        for i in range(len(tokens)):
            hit = self.lex.match_verb(tokens, i)
            if hit is not None:
                return hit[0].role
        return None

    def _time_limit(self, tokens: list[str]) -> list[str]:
        """Take "within two minutes", "give up after 90 seconds" out of a clause as the task's time
        limit (``self.time_limit``, seconds); the rest of the clause is read as usual."""
        for i in range(len(tokens)):
            lead = next((p for p in TIME_LEADS if tuple(tokens[i : i + len(p)]) == p), None)
            if lead is None:
                continue
            k = i + len(lead)
            if k < len(tokens) and tokens[k] in ("a", "an", "one") and k + 1 < len(tokens) and tokens[k + 1] in TIME_UNITS:
                amount, unit_at = 1.0, k + 1
            elif k + 1 < len(tokens) and (_number(tokens[k]) or _is_decimal(tokens[k])) and tokens[k + 1] in TIME_UNITS:
                amount, unit_at = float(_number(tokens[k]) or tokens[k]), k + 1
            else:
                continue
            seconds = amount * TIME_UNITS[tokens[unit_at]]
            self.time_limit = min(seconds, self.time_limit or seconds)
            self.notes.append(f"the whole task stops after {seconds:g} s, as you asked")
            rest = tokens[unit_at + 1 :]
            while rest[:1] in (["total"], ["tops"], ["max"], ["maximum"], ["in", "total"][:1]) and rest[:2] != ["in", "the"]:
                rest = rest[2:] if rest[:2] == ["in", "total"] else rest[1:]  # "three minutes total", "two minutes tops"
            if rest[:1] == ["to"] and self.lex.match_verb(rest, 1) is not None and not tokens[:i]:
                rest = rest[1:]  # "you have one minute to get the bread onto the table": that is the order
            return _trim_commas(tokens[:i] + rest)
        return tokens

    def _repeat_count(self, tokens: list[str]) -> list[str]:
        """Take "three times", "twice", "5 rounds" at the end of a clause out as the number of times the
        whole command is done (``self.repeats``); a count of attempts ("try three times") is not one."""
        for i in range(len(tokens) - 1, -1, -1):
            if tokens[i] in (",", ".", "please", "in", "total", "all", "a", "row"):
                continue
            if tokens[i] in ("twice", "thrice"):
                start, n = i, NUMBERS[tokens[i]]
            elif tokens[i] in REPEAT_NOUNS and i > 0 and (_number(tokens[i - 1]) or 0) > 1:
                start, n = i - 1, _number(tokens[i - 1]) or 1
            else:
                return tokens
            if {"try", "attempt", "tries", "attempts"} & set(tokens[:start]) or self.retries:
                return tokens
            self.pending_repeats = n
            self.notes.append(f"the robot makes that trip {n} times, as you said")
            return _trim_commas([*tokens[:start], *tokens[i + 1 :]])
        return tokens

    def _scan_list(self, tokens: list[str]) -> None:
        """Remember the names of any "A and B" / "A, B or C" in the words, whatever the clause turns
        out to be ("I'll want the butter and the bread later. Leave the second one ...")."""
        names: list[str] = []
        i, expect_name = 0, True
        while i < len(tokens):
            token = tokens[i]
            if token in DETERMINERS:
                i += 1
                continue
            hit = self.grounder.longest(tokens, i) if expect_name else None
            if hit is not None and token not in GENERIC_WORDS:
                names.append(hit[1][0].name)
                i, expect_name = i + hit[0], False
                continue
            if not expect_name and token in (",", "and", "or"):
                i, expect_name = i + 1, True
                continue
            if len(names) > 1:
                break
            names, expect_name = [], True
            i += 1
        if len(names) > 1:
            self.discourse.listed = names

    def _bare_list(self, tokens: list[str]) -> bool:
        """A clause that only lists names ("the desk, the charger, the dining table", "the fridge
        and the pantry") gives the list that "the first one", "the latter" pick from."""
        names = self._listed(tokens, THING + PLACE)
        if not names:
            return False
        self.discourse.listed = names
        self.notes.append(f"read '{' '.join(tokens)}' as a list: {', '.join(names)}")
        return True

    def _from_list(self, index: int, text: str) -> Mention:
        listed = self.discourse.listed
        if not listed:
            raise Refusal(f"I do not know which one '{text}' means: name it")
        if index >= len(listed):
            raise Refusal(f"'{text}' asks for more than the {len(listed)} names given ({', '.join(listed)})")
        name = listed[index]
        kinds = self.grounder.kinds_of.get(name, [])
        kind = "place" if kinds and kinds[0] in PLACE else "thing"
        return self._remember(Mention(kind, [name], kinds[:1], text=text))

    def _vague(self, words: list[str], text: str) -> Mention | None:
        """"two things", "something", "everything edible", "anything but the bread", "both of the
        things in there": an unnamed quantity of objects, with what it leaves out."""
        exclude: list[str] = []
        for cut in ("but", "except", "besides"):
            if cut in words and words.index(cut) > 0:
                k = words.index(cut)
                left = self.grounder.ground(_strip_det([w for w in words[k + 1 :] if w != "not"]), THING)
                if left.entity is None:
                    return None
                exclude, words = [left.entity.name], words[:k]
        core = [w for w in words if w not in DETERMINERS or w in ("one", "all", "both", "every", "each", "any")]
        if core[:1] in (["whatever"], ["whichever"]) and core[1:2] in (["you"], ["i"], ["we"]):
            return None  # "bring whatever you find to the desk": the thing found, not an unnamed quantity
        if set(core) & {"them", "they", "those", "these", "it"}:
            return None  # "put them both on the table": the things just named
        if not core or not set(core) & VAGUE_HEADS or _ordinal(words) is not None or "other" in core:
            return None
        if set(core) <= {"both", "all", "each", "one", "every", "any"} and not exclude:
            return None  # "leave both on the desk": a plural pronoun, not an unnamed quantity
        if any(self.grounder.is_name_start(core, i) and core[i] not in GENERIC_WORDS for i in range(len(core))):
            return None  # names a thing after all ("all the waste")
        numbers = [n for n in (_number(w) for w in core) if n]
        if numbers:
            count: int | None = numbers[0]
        elif set(core) & {"everything", "all", "every", "each", "whatever"} or (
                set(words) & {"the", "those", "these"} and set(core) & MASS_HEADS):
            count = None  # "all the things", "move the food": every one of them
        elif "both" in core:
            count = 2
        else:
            count = 1  # "something", "anything", "a thing", "one item"
        self.discourse.unnamed = True  # "it" / "them" after it is what the robot picked
        return Mention("any", text=text, count=count, exclude=exclude)

    def _modifier_places(self, core: list[str]) -> list[str]:
        """Places named in front of a thing's head word ("the *desk* trash", "the *fridge* soda"):
        where that thing is. A place name may not be dropped as a mere adjective."""
        head = len(core) - 1
        while head > 0 and core[head] in GENERIC_WORDS:
            head -= 1
        places: list[str] = []
        i = 0
        while i < head:
            hit = self.grounder.longest(core, i)
            if hit is None or i + hit[0] > head:
                i += 1
                continue
            places += [e.name for e in hit[1] if e.is_place][:1]
            i += hit[0]
        return places

    def _remember(self, mention: Mention) -> Mention:
        if mention.kind == "thing":
            self.discourse.unnamed = False
            self.discourse.things = list(mention.names)
            self.discourse.thing_kinds = list(mention.entity_kinds)
        elif mention.kind == "place":
            self.discourse.places = list(mention.names)
        return mention

    def _pronoun(self, what: str, text: str, quantifier: bool) -> Mention:
        if what == "place":
            if not self.discourse.places:
                raise Refusal(f"I do not know which place '{text}' means")
            return Mention("place", list(self.discourse.places), pronoun=True, text=text)
        if self.discourse.unnamed:
            return Mention("held", pronoun=True, text=text)  # whatever "any one thing" turned out to be
        if not self.discourse.things:
            raise Refusal(f"I do not know what '{text}' refers to: name the object")
        stated = self.discourse.stated
        if set(text.split()) & {"them", "both", "they", "those"} and len(self.discourse.things) == 1 \
                and len(stated) > 1 and self.discourse.things[0] in stated:
            return Mention("thing", list(stated), [self.grounder.kinds_of.get(n, ["category"])[0] for n in stated],
                           pronoun=True, quantifier=quantifier, text=text)  # "... The snacks are there too. Bring them"
        return Mention("thing", list(self.discourse.things), list(self.discourse.thing_kinds),
                       pronoun=True, quantifier=quantifier, text=text)

    def _place_pronoun(self, word: str, text: str) -> Mention:
        if word == "here" and self.discourse.operator_at is not None:
            return Mention("operator", text=text)
        if word == "here":
            return Mention("here", text=text)
        if not self.discourse.places:
            raise Refusal("I do not know which place 'there' means")
        before = self.places_before_clause
        # "bring the butter from the fridge to the same place": a place of an earlier clause, not the
        # one this clause just named
        names = list((before or self.discourse.places)[-1:])
        kinds = ["room" if n in self.grounder.vocab.rooms else "location" for n in names]
        return Mention("place", names, kinds, pronoun=True, text=text)


# ---------------------------------------------------------------------------- helpers


NUMBERS: dict[str, int] = LANGUAGE["numbers"]
RETRY_PHRASES = [tuple(p.split()) for p in LANGUAGE["retry_phrases"]]
KEEP_TRYING = 5
"""Attempts for "keep trying" with no count: bounded, and said in a note."""
FAILURE_WORDS = [tuple(p.split()) for p in LANGUAGE["failure_words"]]
ATTEMPT_WORDS = frozenset(LANGUAGE["attempt_words"])
ATTEMPT_GRANTS = frozenset(LANGUAGE["attempt_grants"])
REPEAT_NOUNS = frozenset(LANGUAGE["repeat_nouns"])
DRIVE_FAILURES = [tuple(p.split()) for p in LANGUAGE["drive_failures"]]
ROBOT_PARTS = frozenset(LANGUAGE["robot_parts"])


ADVERBS = frozenset({"only", "just", "already", "still", "also", "never", "ever", "really", "since", "now"})


def _after_auxiliary(tokens: list[str], i: int) -> bool:
    """Whether the word at i follows an auxiliary ("is gone", "have only got"): a state, not an order."""
    k = i - 1
    while k >= 0 and tokens[k] in ADVERBS:
        k -= 1
    return k >= 0 and tokens[k] in AUXILIARIES


TIME_LEADS = sorted((tuple(p.split()) for p in LANGUAGE["time_limit_leads"]), key=len, reverse=True)
TIME_UNITS: dict[str, int] = LANGUAGE["time_units"]


def _is_decimal(token: str) -> bool:
    return token.replace(".", "", 1).isdigit()


def _has_phrase(tokens: list[str], phrases: list[tuple[str, ...]]) -> bool:
    return any(tuple(tokens[i : i + len(p)]) == p for p in phrases for i in range(len(tokens) - len(p) + 1))


def _number(token: str) -> int | None:
    if token.isdigit():
        return int(token)
    return NUMBERS.get(token)


def _counts_attempts(tokens: list[str]) -> bool:
    """"two or three goes is fine": a remark that only says how many attempts are allowed."""
    return any(_number(t) for t in tokens) and bool(set(tokens) & ATTEMPT_WORDS)


QUANTITY_WORDS = frozenset({"any", "some", "every", "all", "both", "each", "whatever", "anything", "something",
                            "everything", "couple", "few", "several"})
VAGUE_HEADS = frozenset({"thing", "things", "item", "items", "stuff", "object", "objects", "everything", "anything",
                         "something", "whatever", "one", "all", "both", "edible", "food"})
MASS_HEADS = frozenset({"food", "stuff", "things", "items", "objects", "groceries"})
"""Heads that, after "the", mean all of them ("move the food from the pantry")."""
VAGUE_WORDS = frozenset({"everything", "these", "those", "all", "them", "the following", "things", "stuff", "items"})
FILLER_WORDS = FILLERS | frozenset(w for w in LANGUAGE["filler"] if " " not in w)
SCRATCH_VERBS = [tuple(p.split()) for p in ("scratch", "forget", "forget about", "cancel", "never mind",
                                          "leave out", "cross out", "cross off", "strike", "scrap")]
SWAP_VERBS = {"swap", "switch", "exchange", "trade", "interchange"}
NEGATING = frozenset({"not", "never", "no", "except", "without", "neither", "nor", "none", "nobody", "nowhere"})
"""Words that deny or rule out: never chatter, never a leftover to ignore."""
CONDITION_MARKERS = frozenset({"if", "unless", "if_so", "while", "if_needed"})
"""Connective tags of a clause the rest of the command depends on: never set aside as a remark."""
ELSE_NOUNS = frozenset({"somewhere", "anywhere", "everywhere", "nowhere", "something", "anything", "everything",
                        "nothing", "someone", "anyone", "everyone", "somebody", "anybody", "what", "who"})
"""Words after which "else" means "other" ("somewhere else"), not "otherwise"."""
RUN_ON_AFTER_I = frozenset({"want", "need", "would", "am", "will", "wanna", "have", "just", "think", "mean"})
"""Words after "I" that start a clause of their own in a run-on sentence ("... put it down i want to hold it")."""
HESITATIONS = frozenset({"um", "uh", "uhm", "er", "erm", "hmm", "hm", "ah", "eh"})
_OTHERS = frozenset({"it", "they", "he", "she", "someone", "somebody", "anyone", "anybody", "everyone",
                     "everybody", "nobody", "people"})
SUBJECTS = frozenset({"i", "we", "someone", "somebody", "they", "he", "she", "you", "my", "our", "your"})
PUT_PAST = frozenset({"left", "put", "dropped", "placed", "stored", "kept", "forgot", "set", "stashed", "stuck"})
MODALS = frozenset({"might", "may", "must", "could", "probably", "have", "has", "had", "maybe", "think", "i", "already"})
CLOSED_PAST = frozenset({"shut", "closed", "locked"})
AUXILIARIES = frozenset({"is", "are", "was", "were", "been", "has", "have", "had", "be", "being", "got", "get"})
IDLE_PHRASES = PhraseSet(tuple(p.split()) for p in LANGUAGE["idle_phrases"])
HELD_PHRASES = PhraseSet(tuple(p.split()) for p in LANGUAGE["held_phrases"])
"""Ways to name whatever the robot holds now ("whatever you're holding", "what's in your gripper")."""
TRAILING_PARTICIPLES = frozenset(LANGUAGE["trailing_participles"])
AFTER_A_NOUN = (PARTICIPLES | TRAILING_PARTICIPLES | {"getting", "going", "turning"}) - {"put", "set"}
"""Participles that, right after a thing's name, say what happens or happened to it ("the snacks
*brought* to the table", "a soda *getting* warm"), not a new order ("put" and "set" are both)."""
ORDINALS: dict[str, int] = LANGUAGE["ordinals"]
LIST_WORDS = frozenset({"one", "ones", "of", "them", "those", "these", "two", "three", "four", "spots",
                        "places", "things", "items", "mentioned", "named", "listed", "i", "said"})






def _enumerator(tokens: list[str]) -> list[str]:
    """"Second, grab the bread ...", "Third, ...": the steps of a numbered list, in the order said."""
    if len(tokens) > 2 and tokens[0] in ENUMERATORS and tokens[1] in (",", ":"):
        return ["then", *tokens[2:]]
    return tokens


def _interjected_corrections(tokens: list[str]) -> list[str]:
    """"Wait, no, pick up the snacks instead", "... no, in the fridge": interjections set off by
    commas that take back what was just said, read as the connective "no wait" (a correction)."""
    out: list[str] = []
    i = 0
    while i < len(tokens):
        if i > 0 and tokens[i - 1] == "," and tokens[i : i + 2] == ["i", "mean"] and i + 2 < len(tokens):
            out += ["no", "wait"]  # "the office, I mean(,) the closet"
            i += 3 if tokens[i + 2] == "," else 2
            continue
        if (i == 0 or tokens[i - 1] == ",") and tokens[i] in INTERJECTIONS:
            j = i
            while j < len(tokens) and (tokens[j] in INTERJECTIONS or tokens[j] == ","):
                j += 1
            run = tokens[i:j]
            if "," in run and set(run) & SELF_CORRECTING and j < len(tokens) and tokens[j] not in ("need", "problem"):
                out += ["no", "wait"]
                i = j
                continue
            if i > 0 and set(run) - {","} <= HESITATIONS:
                i = j  # "to the office, um, ...": a pause, not a word of the command
                continue
        out.append(tokens[i])
        i += 1
    return out


def _on_the_way(tokens: list[str]) -> list[str]:
    """"Drop the soda off at the desk on your way to the charger": the errand, then the trip."""
    for i in range(len(tokens) - 3):
        if tokens[i] in ("on", "along") and tokens[i + 1] in ("your", "the") and tokens[i + 2] == "way":
            k = i + 3 + (tokens[i + 3] == "back")
            if k < len(tokens) and tokens[k] in ("to", "into"):
                rest = tokens[k:]
                cut = next((j for j, t in enumerate(rest) if t in (",", ".", ";", "!", "?", "and", "then")), len(rest))
                trip, after = rest[:cut], _trim_commas(rest[cut:])
                if not _trim_commas(tokens[:i]):  # "on your way to the office, put the bread on the table"
                    return [*after, ",", "then", "go", *trip]
                return [*_trim_commas(tokens[:i]), *([",", *after] if after else []), ",", "then", "go", *trip]
    return tokens


def _drop_idle_clauses(tokens: list[str]) -> list[str]:
    """Idle phrases that begin with a connective ("until further notice", "if you get a chance",
    "when you can"), removed before the sentence is cut at that connective."""
    out: list[str] = []
    i = 0
    while i < len(tokens):
        hit = IDLE_PHRASES.match(tokens, i)
        if hit is not None and (len(hit) < 2 or not any(match_marker(list(hit), k) for k in range(len(hit)))):
            hit = None  # (only phrases the cut at a connective would break: "if you get a chance", "one after the other")
        after = tokens[i + len(hit)] if hit is not None and i + len(hit) < len(tokens) else None
        if hit is not None and (after is None or after in (",", ".", ";", "!", "?")
                                or match_marker(tokens, i + len(hit)) is not None
                                or _skip_lead_ins(tokens, i + len(hit)) > i + len(hit)):  # not "if you can *not* ..."
            i += len(hit)
            continue
        out.append(tokens[i])
        i += 1
    return out


def _drop_idle(tokens: list[str]) -> list[str]:
    """Remove idle phrases ("all day", "heads up", "not sure which") wherever they stand, and a
    self-correction's interjection at the end ("put it in the kitchen, no, ...")."""
    while len(tokens) > 2 and tokens[-2] == "," and tokens[-1] in ("no", "sorry", "wait", "actually", "oops", "hmm",
                                                                     "thanks", "thx", "cheers", "ty", "please", "pls"):
        tokens = tokens[:-2]  # "..., no, ..." and "go charge, thanks"
    out: list[str] = []
    i = 0
    while i < len(tokens):
        hit = IDLE_PHRASES.match(tokens, i)
        if hit is not None:
            i += len(hit)
            continue
        out.append(tokens[i])
        i += 1
    return _trim_commas(out)


def _leave_alone(tokens: list[str]) -> list[str]:
    """"leave the bread alone", "leave the soda where it is", "let the butter be": do not take it."""
    if not tokens or not _lemma_in(tokens[0], {"leave", "let"}):
        return tokens
    for tail in (["alone"], ["where", "it", "is"], ["where", "they", "are"], ["be"], ["untouched"],
                 ["as", "it", "is"], ["as", "they", "are"], ["in", "place"]):
        if len(tokens) > len(tail) + 1 and tokens[-len(tail):] == tail:
            return ["do", "not", "touch", *tokens[1 : -len(tail)]]
    return tokens


def _ordinal(core: list[str]) -> int | None:
    """The list index "the first one", "the second", "the last of them", "the latter" asks for."""
    words = [w for w in core if w not in DETERMINERS]
    if not words or words[0] not in ORDINALS or not set(words[1:]) <= LIST_WORDS:
        return None
    return ORDINALS[words[0]]


ACCEPTANCE = [tuple(p.split()) for p in ("will do", "would do", "will be fine", "is fine", "is okay",
                                         "is ok", "is good", "works", "will work", "would work",
                                         "is fine too", "works too", "will do too", "would be fine")]
"""What ends a fallback that only names another thing ("the snacks will do", "butter is fine")."""


def _drop_acceptance(tokens: list[str]) -> list[str]:
    for phrase in sorted(ACCEPTANCE, key=len, reverse=True):
        n = len(phrase)
        for i in range(len(tokens) - n, -1, -1):
            if tuple(tokens[i : i + n]) == phrase and all(t in (",", "i", "guess", "think", "suppose", "then", "instead")
                                                          for t in tokens[i + n :]):
                return tokens[:i]
    return tokens


ABSENCE_FRAME = frozenset({"there", "is", "are", "was", "were", "not", "any", "none", "no", "it", "they", "that",
                           "those", "these", "them", "left", "gone", "missing", "nothing", "neither", "either",
                           "in", "found", "one", "ones", "more", "anymore", "available", "empty", "out", "all"})


def _absence_condition(chunk: Chunk) -> Chunk:
    """"if there isn't any, the snacks will do", "if they're gone, come back": a condition that the
    thing sought is absent, with what to do then after the comma, is that errand's fallback."""
    if "if" not in chunk.markers:
        return chunk
    if "," in chunk.tokens:
        cut = chunk.tokens.index(",")
        condition, rest = chunk.tokens[:cut], chunk.tokens[cut + 1 :]
    else:  # "if it's in neither just come back to the dining room"
        cut = next((k for k in range(2, len(chunk.tokens)) if chunk.tokens[k - 1] in ABSENCE | {"neither", "either"}), 0)
        condition, rest = chunk.tokens[:cut], chunk.tokens[cut:]
        if rest and rest[0] in ("just", "then", "simply"):
            rest = rest[1:]
        if rest and _match_prep(rest, 0) is not None:
            return chunk  # "if there's nothing on the desk": the place belongs to the condition
    if not rest or not _is_absence(condition) and not ({"not", "no", "neither"} & set(condition)):
        return chunk
    if not condition or condition[0] not in ("there", "it", "they", "that", "those", "these", "none", "nothing"):
        return chunk
    if not set(condition) <= ABSENCE_FRAME:
        return chunk  # "if there's nothing on the desk": a condition with a place, read by the planner
    return Chunk((chunk.markers - {"if"}) | {"otherwise"}, rest)


START_WORDS = frozenset({"start", "started", "starting", "began", "begin", "beginning", "origin", "original"})


def _names_held(core: list[str]) -> bool:
    """"whatever you're holding", "what's in your gripper": the object the robot holds now."""
    return tuple(core) in HELD_PHRASES


def _names_origin(core: list[str]) -> bool:
    """"where it was", "where you found it", "where it came from", "its old spot": the place the
    thing was taken from."""
    if core[:1] in (["where"], ["wherever"]) and len(core) <= 5:
        rest = set(core[1:])
        return bool(rest & {"was", "were", "found", "came", "got", "belongs", "belong", "lives", "live"}) and not rest & {"i", "we"}
    return core[:1] in (["its"], ["their"]) and bool(set(core[1:]) & {"place", "spot", "home", "old", "original", "usual"})


def _names_start(core: list[str]) -> bool:
    """"where you started", "your starting spot", "where you are now", "the start": the robot's own
    place when the command was given."""
    if core[:2] == ["where", "you"] and (set(core[2:]) & START_WORDS or core[2:3] in (["are"], ["were"], ["stand"])):
        return True
    return bool(set(core) & START_WORDS) and len(core) <= 4


def _possession(tokens: list[str]) -> list[str] | None:
    """"you have them", "you've got the bread", "you are holding it" -> the thing's tokens."""
    if len(tokens) < 3 or tokens[0] not in ("you", "i"):
        return None
    rest = tokens[1:]
    for lead in (["have", "got"], ["are", "holding"], ["are", "carrying"], ["have"], ["got"], ["hold"]):
        if rest[: len(lead)] == lead:
            rest = rest[len(lead) :]
            break
    else:
        return None
    if not rest or rest[0] in ("to", "been", "not") or rest[0] in PARTICIPLES or rest[0].endswith("ed"):
        return None  # "you have to ...", "you have found it": not possession
    return rest


def _only_pronouns(c: Clause) -> bool:
    mentions = [m for ms in [c.direct, *c.args.values()] for m in ms]
    return bool(mentions) and all(m.pronoun or m.kind == "any" for m in mentions) and not c.recipient


def _strip_goal(tokens: list[str]) -> list[str] | None:
    """"make sure (that) the bread ...", "ensure the bread ..." -> the statement after it."""
    for lead in (("make", "sure", "that"), ("make", "sure"), ("ensure", "that"), ("ensure",),
                 ("see", "to", "it", "that")):
        n = len(lead)
        if tuple(tokens[:n]) == lead and len(tokens) > n and tokens[n] not in ("to", "you", "not"):
            return tokens[n:]
    return None


def _carried_along(clauses: list[Clause]) -> None:
    """"Come find me in the closet, and bring the bread with you": the thing is fetched first and
    carried on that trip — the bringing clause becomes the trip's "with"."""
    for before, clause in zip(clauses, clauses[1:]):
        if clause.with_you and before.role == "navigate" and clause.direct and not clause.args.get("to"):
            before.args.setdefault("with", []).extend(m for m in clause.direct if m.kind == "thing")
            if clause.args.get("from"):
                before.args.setdefault("from", []).extend(clause.args["from"])
            clause.role = "noop"


SAME_PLACE_NOUNS = frozenset({"spot", "place", "location", "destination", "surface", "table", "one"})


def _same_place(tokens: list[str]) -> list[str]:
    """"bring the soda along too, same spot": the place just named ("there"), not a thing."""
    out: list[str] = []
    i = 0
    while i < len(tokens):
        k = i + (tokens[i] == "the")
        if k + 1 < len(tokens) and tokens[k] == "same" and tokens[k + 1] in SAME_PLACE_NOUNS - {"one"}:
            prep = out[-1] if out and out[-1] in ("to", "at", "on", "in", "into", "onto") else None
            out += ["there"] if prep else ["to", "there"]
            i = k + 2
            continue
        out.append(tokens[i])
        i += 1
    return out


def _empty_as_move(tokens: list[str]) -> list[str]:
    """"empty the pantry onto the table", "clear out the fridge into the bin": move everything
    from there to there."""
    if not tokens or tokens[0] not in ("empty", "clear", "unload", "clean"):
        return tokens
    rest = tokens[1:]
    if rest[:1] == ["out"]:
        rest = rest[1:]
    if not rest:
        return tokens
    cut = next((k for k in range(len(rest)) if rest[k] in ("onto", "into", "to", "on", "in") and k > 0), len(rest))
    if rest[0] in ("it", "them") and cut == 1:
        return ["move", "everything", "from", "there", *rest[cut:]]  # "the bin is full, empty it into the dumpster"
    if rest[0] in ("it", "them"):
        return tokens
    return ["move", "everything", "from", *rest[:cut], *rest[cut:]]




def _bulk_goal_as_move(tokens: list[str]) -> list[str]:
    """"Every item in the fridge goes onto the table", "whatever is on the desk belongs in the
    bin", "both pieces of trash need to go in the dumpster", "whatever's in the fridge I'd like on
    my desk": a statement of where an unnamed quantity of things should end up is an order to move
    them. An apposition that says where they are ("..., the one on the desk and the one in the
    bin, ...") becomes where to take them from."""
    if not tokens or tokens[0] not in BULK_LEADS:
        return tokens
    for p in range(1, len(tokens)):
        predicate = next((g for g in GOAL_PREDICATES if tuple(tokens[p : p + len(g)]) == g), None)
        if predicate is None:
            continue
        rest = tokens[p + len(predicate):]
        if rest[:1] in (["placed"], ["put"], ["moved"], ["taken"], ["brought"]):
            rest = rest[1:]
        if rest[:1] in (["out"], ["back"], ["over"], ["down"]) and len(rest) > 1:
            rest = rest[1:]  # "... need to go *out* to the dumpster"
        if not rest or rest[0] not in ("in", "on", "into", "onto", "to", "at", "inside", "over", "back"):
            return tokens
        subject = tokens[:p]
        if subject and subject[-1] == ",":
            subject = subject[:-1]
        if "," in subject:  # "both pieces of trash, the one on the desk and the one in the bin"
            k = subject.index(",")
            apposition = [w for w in subject[k + 1 :] if w not in ("one", "ones", "on", "in", "at", "inside")]
            while apposition and apposition[0] in ("the", ",", "and"):
                apposition = apposition[1:]
            subject = subject[:k] + (["from", *apposition] if apposition else [])
        return ["move", *subject, "to", *rest[1:]]
    return tokens


def _inverted_condition(tokens: list[str]) -> list[str]:
    """"Should the pantry have a loaf, bring it here": a condition by inversion, read as "if the
    pantry has a loaf, ..."; also after a lead-in ("ok, should it be empty, ...")."""
    k = 0
    while k < len(tokens) and (tokens[k] in FILLERS or tokens[k] == ","):
        k += 1
    if tokens[k : k + 1] not in (["should"], ["were"], ["had"]) or "," not in tokens[k + 2 :]:
        return tokens
    comma = tokens.index(",", k + 2)
    if "?" in tokens or comma - k < 3:
        return tokens
    subject_end = k + 2 if tokens[k + 1] in PRONOUNS | {"there"} else k + 1
    while subject_end < comma and tokens[subject_end] not in COPULAS and tokens[subject_end] not in (
            "be", "have", "has", "contain", "hold", "turn", "come"):
        subject_end += 1
    if subject_end >= comma:
        return tokens
    return [*tokens[:k], "if", *tokens[k + 1 : comma], *tokens[comma:]]




def _goal_as_goes(tokens: list[str]) -> list[str]:
    """"X needs to be / has to go / must end up in Y" is where X should go (not a belief about where
    it is, which "should be" may be)."""
    for k in range(1, len(tokens)):
        hit = next((p for p in OBLIGATIONS if tuple(tokens[k : k + len(p)]) == p), None)
        if hit is not None and k + len(hit) < len(tokens) and _match_prep(tokens, k + len(hit)) is not None:
            return [*tokens[:k], "goes", *tokens[k + len(hit) :]]
    return tokens






def _keep_out(tokens: list[str]) -> list[str]:
    """"..., but stay out of the kitchen", "avoid the dining room": a place ruled out."""
    lead = next((p for p in KEEP_OUT if tuple(tokens[: len(p)]) == p), None)
    return ["except", *tokens[len(lead):]] if lead is not None and len(tokens) > len(lead) else tokens




def _unsure(tokens: list[str]) -> list[str]:
    """"Can't remember if the chips are in the fridge or the cupboard": what follows "if" is what
    the operator believes (a place to search), not a condition."""
    for lead in UNSURE_LEADS:
        k = len(lead)
        if tuple(tokens[:k]) == lead and tokens[k : k + 1] in (["if"], ["whether"]) and len(tokens) > k + 2:
            return tokens[k + 1 :]
    return tokens


def _trailing_else(tokens: list[str]) -> list[str]:
    """"Check the pantry first, and the fridge if it isn't there, then come back": the condition
    trails the place it qualifies (the list's order already says "if not, there"), so it is not the
    lead of the clause after "then"."""
    for i in range(1, len(tokens)):
        hit = match_marker(tokens, i)
        if hit is None or hit[0] != "otherwise" or tokens[i - 1] in (",", ";") or match_marker(tokens, i - 1):
            continue
        end = i + hit[1]
        after = match_marker(tokens, end + 1) if end < len(tokens) and tokens[end] == "," else None
        if after is not None and after[0] == "then":
            return [*tokens[:i], *tokens[end:]]
    return tokens


def _first_then_tail(tokens: list[str]) -> list[str]:
    """"..., soda first then snacks" at the end of a sentence: only the first one says the order
    (the rest follow), so the "then ..." is not cut off as a clause of its own."""
    if "," not in tokens:
        return tokens
    k = len(tokens) - 1 - tokens[::-1].index(",")
    tail = tokens[k + 1 :]
    if "first" in tail and "then" in tail and tail.index("first") + 1 == tail.index("then") and len(tail) <= 8 \
            and not any(t in ("go", "come", "put", "bring", "take") for t in tail):
        return tokens[: k + 1 + tail.index("first") + 1]
    return tokens


def _order_tail(tokens: list[str]) -> tuple[list[str], list[list[str]]]:
    """"Take the bread and the butter to the table, the butter first" / "..., soda first then
    snacks": the order to handle the things in, cut off the clause."""
    if "first" not in tokens or "," not in tokens:
        return tokens, []
    k = len(tokens) - 1 - tokens[::-1].index(",")
    tail = [t for t in tokens[k + 1 :] if t not in ("and", "please")]
    if "first" not in tail or tail.index("first") == 0:
        return tokens, []
    f = tail.index("first")
    order = [tail[:f]]
    after = tail[f + 1 :]
    if after[:1] == ["then"] and len(after) > 1:
        order.append(after[1:])
    elif after:
        return tokens, []
    return tokens[:k], order


def _state_goal(tokens: list[str]) -> list[str]:
    """"Make sure the fridge is closed (at the end)": the state to bring about, as the order that
    brings it about ("close the fridge"); "... stays open" likewise."""
    lead = next((p for p in sorted(STATE_GOALS, key=len, reverse=True) if tuple(tokens[: len(p)]) == p), None)
    if lead is None:
        return tokens
    rest = tokens[len(lead):]
    for k in range(1, len(rest) - 1):
        if rest[k] in ("is", "are", "stays", "remains", "gets", "ends") and rest[k + 1] in ("closed", "shut", "open"):
            return ["close" if rest[k + 1] in ("closed", "shut") else "open", *rest[:k], *rest[k + 2 :]]
    return tokens


def _bulk_goals_as_moves(tokens: list[str]) -> list[str]:
    """:func:`_bulk_goal_as_move` on every part of a sentence that begins after ';' (before the
    sentence is cut into clauses, whose "and" would split the subject)."""
    out: list[str] = []
    start = 0
    for k in range(len(tokens) + 1):
        if k == len(tokens) or tokens[k] == ";":
            part = tokens[start:k]
            lead = _skip_lead_ins(part, 0)
            out += part[:lead] + _bulk_goal_as_move(part[lead:]) + tokens[k : k + 1]
            start = k + 1
    return out


def _do_the_same(tokens: list[str]) -> list[str] | None:
    """The object of "do the same with the snacks", "same for the bread", "and the same with X"."""
    for lead in (["do", "the", "same", "with"], ["do", "the", "same", "for"], ["do", "the", "same", "to"],
                 ["the", "same", "with"], ["the", "same", "for"], ["same", "with"], ["same", "for"],
                 ["do", "the", "same", "thing", "with"], ["repeat", "that", "with"], ["repeat", "it", "with"]):
        if tokens[: len(lead)] == lead and len(tokens) > len(lead):
            return tokens[len(lead):]
    return None


def _put_away(clauses: list[Clause], notes: list[str]) -> None:
    """"The snacks belong in the pantry; please put them away": putting away what an earlier clause
    already sends to its place is that same step, not a second one."""
    for i, clause in enumerate(clauses):
        if clause.role != "place" or not clause.away or clause.args.get("to") or clause.args.get("at"):
            continue
        things = {n for m in clause.direct for n in m.names}
        placed = {n for c in clauses[:i] if c.role == "place" and (c.args.get("at") or c.args.get("to"))
                  for m in c.direct for n in m.names}
        if things and things <= placed:
            clause.role = "noop"
            notes.append(f"read '{clause.text}' as the step before")


def _had_already(clauses: list[Clause], notes: list[str]) -> None:
    """"Find the snacks. ... put them on the desk once you've got them": having what an earlier
    clause already finds or picks is the point the command has reached, not a step to do first."""
    for i, clause in enumerate(clauses):
        if clause.role != "hold" or "after" not in clause.markers:
            continue
        things = {n for m in clause.direct if m.kind == "thing" for n in m.names}
        got = {n for c in clauses[:i] if c.role in ("detect", "pick") and not c.negated
               for m in c.direct if m.kind == "thing" for n in m.names}
        if things and things <= got:
            clause.role = "noop"
            notes.append(f"read '{clause.text}' as once the {', '.join(sorted(things))} is found")


def _kept_holding(clauses: list[Clause], notes: list[str]) -> None:
    """"Bring the soda to the desk. Don't put it down, just hold on to it there": holding on to what an
    earlier clause picked and nothing put down since is keeping it, not a second pick."""
    for i, clause in enumerate(clauses):
        if clause.role != "pick" or clause.negated or clause.verb is None or SYNONYMS.get(clause.verb.text) != "grasp":
            continue
        things = {n for m in clause.direct if m.kind == "thing" for n in m.names}
        held: set[str] = set()
        for c in clauses[:i]:
            names = {n for m in c.direct if m.kind == "thing" for n in m.names}
            if c.role == "pick" and not c.negated:
                held = names
            elif c.role == "place" and not c.negated:
                held -= names or held
        if things and things <= held:
            clause.role = "noop"
            notes.append(f"keeps holding the {', '.join(sorted(things))}, as you said")


def _distributed(clauses: list[Clause], notes: list[str]) -> list[Clause]:
    """"Get the soda and the bread. The soda goes on the desk and the bread on the table": a pick
    of several things whose places the clauses right after it give one by one is that many errands,
    each thing picked just before it is put down (the robot holds one thing at a time)."""
    out: list[Clause] = []
    i = 0
    while i < len(clauses):
        pick = clauses[i]
        things = [m for m in pick.direct if m.kind == "thing" and not m.pronoun and not m.quantifier]
        puts: list[Clause] = []
        if pick.role == "pick" and len(things) > 1 and not pick.negated and not pick.args.get("to"):
            for later in clauses[i + 1 : i + 1 + len(things)]:
                named = [m for m in later.direct if m.kind == "thing" and not m.pronoun]
                if later.role != "place" or later.negated or len(named) != 1 \
                        or not (later.args.get("at") or later.args.get("to")):
                    break
                puts.append(later)
        order = [next((m for m in things if m.names == p.direct[0].names), None) for p in puts]
        if not puts or len(puts) != len(things) or None in order or len({id(m) for m in order}) != len(things):
            out.append(pick)
            i += 1
            continue
        for n, (thing, put) in enumerate(zip(order, puts)):
            markers = set(pick.markers) if n == 0 else {"then"}
            out += [replace(pick, direct=[thing], markers=markers), put]
        notes.append(f"picks each of {', '.join(m.names[0] for m in order)} just before putting it where you said")
        i += 1 + len(puts)
    return out


def _corrected(clauses: list[Clause], notes: list[str]) -> None:
    """"Take the snacks to the office. No wait, take them to the table": a clause after a
    correction replaces the order before it; one with no verb of its own ("..., I mean to the
    table") changes only what it names (where to, where from)."""
    for i, clause in enumerate(clauses):
        if "correction" not in clause.markers or clause.role in (None, "noop", "scratch"):
            continue
        earlier = next((c for c in reversed(clauses[:i]) if c.verb is not None and c.role not in ("noop", "belief")), None)
        if earlier is None:
            continue
        if clause.inherited:
            if (clause.args.get("to") or clause.args.get("at")) and earlier.role in ("place", "navigate"):
                earlier.args.pop("to", None)  # a new destination replaces the old one, whichever
                earlier.args.pop("at", None)  # preposition either was said with
            for key in ("to", "at", "from"):
                if clause.args.get(key):
                    earlier.args[key] = list(clause.args[key])
            earlier.direct = [m for m in clause.direct if not m.pronoun] or earlier.direct
            clause.role = "noop"
        else:
            earlier.role = "noop"
        notes.append(f"read '{clause.text}' as a correction of '{earlier.text}'")


def _scratched(clauses: list[Clause], notes: list[str]) -> None:
    """"Bring the butter, the snacks and the soda. Actually, scratch the second one": a thing
    scratched is taken out of the clauses before; a place scratched is excluded from them."""
    for i, clause in enumerate(clauses):
        if clause.role != "scratch":
            continue
        clause.role = "noop"
        things = {n for m in clause.direct if m.kind == "thing" and not m.pronoun for n in m.names}
        places = [m for m in clause.direct if m.kind == "place" and not m.pronoun]
        if not things and not places:
            later = clauses[i + 1] if i + 1 < len(clauses) else None
            if later is not None and later.sentence == clause.sentence and clause.markers & {"otherwise", "if_needed"}:
                later.markers |= clause.markers & {"otherwise", "if_needed"}  # "... forget it and go back": that is the else
            continue  # "if you can't, forget it": giving up, which the fallback already is
        for earlier in clauses[:i]:
            if things:
                kept = [m for m in earlier.direct if not (m.kind == "thing" and set(m.names) <= things)]
                if len(kept) != len(earlier.direct):
                    earlier.direct = kept
                    if not any(m.kind == "thing" for m in kept) and earlier.role not in ("belief", "noop"):
                        earlier.role = "noop"
            if places:
                earlier.args.setdefault("except", []).extend(places)
        notes.append(f"left out {', '.join(sorted(things) + [n for m in places for n in m.names])}, as you said")


def _check_whether(clauses: list[Clause]) -> None:
    """"Check if the butter is in the fridge", "see whether there is soda in the fridge": the clause
    after the perception verb is what to check, a step in its place, not a condition on the steps
    before it. The verb's clause takes the belief's thing and place (a later "if so" still reads
    the check)."""
    k = 0
    while k + 1 < len(clauses):
        check, what = clauses[k], clauses[k + 1]
        if check.role == "detect" and not check.direct and not check.args and not check.negated \
                and "if" in what.markers and what.role == "belief" and what.direct:
            check.direct, check.args = list(what.direct), {key: list(v) for key, v in what.args.items()}
            check.text = f"{check.text} {what.text}"
            del clauses[k + 1]
        k += 1


def _announcements(clauses: list[Clause]) -> None:
    """"I need the snacks and the soda. Put the first one on my desk and bring the second one to
    me": a wish without a destination whose things later clauses each dispose of only announces
    them; it is not an errand of its own."""
    for i, clause in enumerate(clauses):
        if not clause.desire or clause.args.get("to") or clause.args.get("at") or clause.recipient:
            continue
        wanted = {n for m in clause.direct for n in m.names}
        later = {n for c in clauses[i + 1 :] if c.role not in (None, "noop", "belief") for m in c.direct for n in m.names}
        if wanted and wanted <= later:
            clause.role = "noop"


def _desire_object(tokens: list[str]) -> list[str]:
    """What "I want ...", "I'd like ...", "I'd love to have ..." asks for."""
    rest = tokens[1:] if tokens[0] in ("need", "want") else tokens[3:] if tokens[1] == "would" else tokens[2:]
    rest = [t for t in rest if t != "being"]  # "I'd appreciate the soda being moved to the desk"
    return rest[2:] if rest[:2] == ["to", "have"] else rest


def _is_desire(tokens: list[str]) -> bool:
    """"I want the soda on the table", "need soda at desk" (but not "I want you to ...")."""
    if tokens[:2] in (["i", "want"], ["i", "need"], ["we", "want"], ["we", "need"]):
        rest = tokens[2:]
    elif tokens[:1] in (["need"], ["want"]):
        rest = tokens[1:]
    elif tokens[:3] in (["i", "would", "like"], ["we", "would", "like"], ["i", "would", "love"], ["we", "would", "love"],
                        ["i", "would", "appreciate"], ["we", "would", "appreciate"], ["i", "would", "prefer"]):
        rest = [t for t in tokens[3:] if t != "being"]
        if rest[:2] == ["to", "have"]:
            return len(rest) > 2  # "I'd love to have it here"
    else:
        return False
    return bool(rest) and rest[0] not in ("you", "to", "it", "that")


def _absence_question(tokens: list[str]) -> bool:
    """"No bread?", "None left?", "Not there?": a terse "if there is none" for what follows."""
    return 0 < len(tokens) <= 4 and tokens[0] in ("no", "none", "nothing", "not") and not {"go", "come"} & set(tokens)


def _existence_question(sentence: Sentence) -> list[str] | None:
    """"Is there waste there?" followed by more instructions is a condition on what follows;
    the tokens as a statement ("there is waste there"), or None for any other sentence."""
    t = sentence.tokens
    if not sentence.question or len(t) < 3:
        return None
    if t[0] in ("is", "are") and t[1] == "there":
        return ["there", t[0], *t[2:]]
    if t[0] in ("does", "do") and "have" in t[2:5]:
        k = t.index("have", 2)
        return [*t[1:k], "has", *t[k + 1 :]]
    if t[0] in ("any", "some") and any(w in ("in", "on", "at", "inside") for w in t[2:5]):
        return ["there", "is", *t]  # "Any soda in the fridge?"
    if t[0] in ("is", "are") and t[1] in ("the", "a", "any", "some", "my", "our") and any(
            w in ("in", "on", "at", "inside") for w in t[3:6]):
        k = next(i for i in range(3, 6) if t[i] in ("in", "on", "at", "inside"))
        return [*t[1:k], t[0], *t[k:]]  # "Is the soda in the fridge?": "the soda is in the fridge"
    return None


def _refuse_questions(sentence: Sentence) -> None:
    tokens = sentence.tokens
    joined = " ".join(tokens)
    if "how many" in joined or "number of" in joined:
        raise Refusal("no skill for counting: the robot can detect and pick objects but not count "
                      "or report them")
    if sentence.question and tokens[0] in ("what", "where", "which", "who", "whom", "whose", "why",
                                           "how", "is", "are", "does", "do", "did", "was", "were",
                                           "has", "have"):
        raise Refusal("no skill for answering questions: the robot acts, it does not speak or report")


def _ooc_verb(tokens: list[str], i: int) -> tuple[str, int, str] | None:
    """An out-of-contract verb at i: (the word(s), length, capability)."""
    for length in (2, 1):
        if i + length > len(tokens):
            continue
        words = tokens[i : i + length]
        for base in lemma_candidates(words[0]):
            key = " ".join([base, *words[1:]])
            if key in OUT_OF_CONTRACT:
                return " ".join(words), length, OUT_OF_CONTRACT[key]
    return None


def _lemma_in(word: str, bases: set[str]) -> bool:
    return any(b in bases for b in lemma_candidates(word))


def _skip_lead_ins(tokens: list[str], i: int) -> int:
    """Past politeness and framing in front of the verb, and the commas between them ("so, um, ...")."""
    changed = True
    start = i
    while changed and i < len(tokens):
        changed = False
        if i > start and tokens[i] == ",":
            i += 1
            changed = True
            continue
        for phrase in LEAD_INS:
            if tuple(tokens[i : i + len(phrase)]) == phrase:
                i += len(phrase)
                changed = True
                break
    return i


def _skip_lead_ins_list(tokens: list[str]) -> list[str]:
    return tokens[_skip_lead_ins(tokens, 0):]


def _strip_negation(tokens: list[str]) -> tuple[bool, list[str]]:
    """Negation in front of the verb ("do not", "never", "without")."""
    negated = False
    for length in range(min(MAX_NEG, len(tokens)), 0, -1):
        if tuple(tokens[:length]) in NEGATIONS:
            negated = True
            tokens = tokens[length:]
            break
    return negated, tokens


def _is_absence(tokens: list[str]) -> bool:
    return any(t in ABSENCE or t in ("not", "no", "never") for t in tokens)


def _extract_empty_handed(tokens: list[str]) -> tuple[list[str], bool]:
    for phrase in EMPTY_HANDED:
        n = len(phrase)
        for i in range(len(tokens) - n + 1):
            if tuple(tokens[i : i + n]) == phrase:
                rest = tokens[:i] + tokens[i + n :]
                while rest and rest[-1] in ("and", "with", "be", "are", "you", "while"):
                    rest = rest[:-1]
                return rest, True
    return tokens, False


def _strip_det(words: list[str]) -> list[str]:
    i = 0
    while i < len(words) and (words[i] in DETERMINERS or words[i] in QUANTIFIERS
                              or words[i] in ("of", "rest", "other", "remaining")):
        if words[i] in PRONOUNS and i == len(words) - 1:
            break
        i += 1
    return words[i:]


def _match_prep(tokens: list[str], i: int) -> tuple[str, int] | None:
    for length in range(min(MAX_PREP, len(tokens) - i), 0, -1):
        tag = PREPOSITIONS.get(tuple(tokens[i : i + length]))
        if tag is not None:
            return tag, length
    return None


def _drop_phrases(tokens: list[str], phrases: list[tuple[str, ...]]) -> list[str]:
    out = list(tokens)
    for phrase in phrases:
        n = len(phrase)
        for i in range(len(out) - n, -1, -1):
            if tuple(out[i : i + n]) == phrase:
                del out[i : i + n]
    return out


def _trim_commas(tokens: list[str]) -> list[str]:
    start, end = 0, len(tokens)
    while start < end and tokens[start] == ",":
        start += 1
    while end > start and tokens[end - 1] == ",":
        end -= 1
    return tokens[start:end]


def _drop_relative(tokens: list[str]) -> list[str]:
    """"the soda *that is* in the fridge" -> "the soda in the fridge"."""
    out: list[str] = []
    i = 0
    while i < len(tokens):
        if tokens[i] in ("that", "which", "who") and i + 1 < len(tokens) and tokens[i + 1] in COPULAS and out:
            i += 2
            while i < len(tokens) and tokens[i] in COPULA_FILLERS and tokens[i] not in ("to",):
                i += 1
            continue
        out.append(tokens[i])
        i += 1
    return out
