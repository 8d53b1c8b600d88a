"""Stage 4 of the navigation path: one clause -> a frame (what to do, with which roles filled).

A clause is read in passes, each claiming the tokens it understands, longest phrase first:

1. a *condition* at its front, when a conditional connective leads it ("if", "until", "as soon as",
   "whenever", "should", "each time"): who or what is seen, has left, failed, or is done;
2. prefixes that do not change a command ("could you", "I'd like you to", "please");
3. a *remark* instead of a command ("it's been flaky", "someone left a bag by the lab"): kept only
   for what its pronouns refer to;
4. phrases: verbs (the contract's hint verbs and the operator's phrases for them), stop, resume,
   retry, repeat, exclusions, "in place", "every so often", "left and right", ...;
5. quantities: durations ("half a minute"), distances, angles, counts ("twice", "three laps"),
   attempts ("2 tries max"), "on the second lap";
6. places and things (``navigation_entities``), with the preposition in front of each;
7. tour nouns ("the usual route", "one round = ..."), directions, speeds, "X first";
8. filler (``language.yaml``'s and ``navigation.yaml``'s).

Whatever is left is *coverage*: a left-over word that carries meaning — a negation, a number or
unit, a place or thing, a condition word, an unknown word where a command or a destination should
be — makes the frame stage refuse, quoting it. Other unknown words are ordinary English.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from console.agent.offline.navigation_entities import DETERMINERS, EntityIndex, Mention, Place, Thing
from console.agent.offline.navigation_lexicon import ROLE_WORDS, ROLES, NavigationLexicon, Phrase, Sense, forms
from console.agent.offline.normalize import language
from console.agent.offline.parse import Refusal

NEGATIONS = frozenset({"not", "no", "never", "nobody", "none", "nothing", "without", "neither", "nor", "noone"})
CONDITION_WORDS = frozenset({"if", "unless", "until", "till", "while", "whenever", "whilst"})
CONDITIONAL_TAGS = frozenset({"if", "after", "while", "unless", "otherwise"})
OPENERS: dict[Phrase, str] = {("should",): "if", ("each", "time"): "whenever", ("every", "time"): "whenever",
                              ("any", "time"): "whenever", ("whenever",): "whenever", ("anytime",): "whenever"}
PUNCTUATION_MARKS = frozenset({",", ";", ":", ".", "!", "?", "-", "--", "(", ")"})
REPEATING_LEADS = frozenset({"whenever", "each time", "every time", "any time", "anytime"})


@dataclass
class Span:
    """A clause as segmented, with the connective words in front of it."""

    index: int
    lead: list[str]
    body: list[str]
    tags: set[str]
    sentence: int
    aside: bool = False
    tail: list[str] = field(default_factory=list)


@dataclass
class Cond:
    """A condition: seen | unseen | gone | failed | done | pro (the one before) | otherwise."""

    kind: str
    lead: str
    thing: Thing | None = None
    in_way: bool = False
    repeat: bool = False
    count: int | None = None
    within: float | None = None
    """Seconds; -1 for "in that time" (the time limit said before)."""
    qualifier: str = ""
    words: str = ""
    place: str = ""
    """The waypoint a failure is said of ("if the elevator is blocked")."""


@dataclass
class Verb:
    sense: Sense
    pos: int
    end: int
    gerund: bool = False
    forever: bool = False
    attempt: bool = False


@dataclass
class Tour:
    """A tour noun: "three laps", "the usual east route", "one round = A, B"."""

    noun: str
    modifiers: list[str] = field(default_factory=list)
    scope: Place | None = None
    definition: bool = False
    name: str = ""
    """What the operator calls the route when it is no waypoint ("the round of *the east wing*")."""


@dataclass
class Frame:
    """What one clause asks for."""

    span: Span
    cond: Cond | None = None
    verbs: list[Verb] = field(default_factory=list)
    places: list[tuple[int, str, Place]] = field(default_factory=list)
    """(position, preposition in front, place), in the order said."""
    excluded: list[Place] = field(default_factory=list)
    exclude_lap: int | None = None
    things: list[tuple[int, Thing]] = field(default_factory=list)
    count: int | None = None
    count_over: bool = False
    count_total: bool = False
    count_more: bool = False
    attempts: int | None = None
    seconds: float | None = None
    seconds_vague: bool = False
    seconds_over: bool = False
    """Said after a comma or as "for the next ..." : the duration of the whole clause."""
    seconds_prep: str = ""
    """The word in front of the duration: "for", "after", "in", "within", "up to"."""
    bounded: bool = False
    metres: float | None = None
    metres_prep: str = ""
    """The word in front of a distance (or of a vague amount, "in a bit"): "for", "in", "after", ..."""
    radians: float | None = None
    direction: str | None = None
    speed: str | None = None
    forward: bool = False
    backward: bool = False
    flags: set[str] = field(default_factory=set)
    """periodic, pan, in_place, stay_in_place, no_resume, next_one, each_time, in_way, in_that_time,
    stop, resume, retry, repeat, repeat_all, forever, attempt, allow, first, at_each."""
    tour: Tour | None = None
    first_place: Place | None = None
    relative: Cond | None = None
    remark: bool = False
    mentions: list[Mention] = field(default_factory=list)
    """Everything named, remarks included (what pronouns may refer to)."""
    route_name: str = ""
    """Words after a verb of driving that name no waypoint ("run *the length of the corridor*"): a route
    only if the command defines its stops ("each lap = A, then B"), else refused."""
    ignored: list[Thing] = field(default_factory=list)
    """What is no reason to stop, pause or wait ("don't stop for people", "even if somebody is around")."""
    unknown_nouns: list[str] = field(default_factory=list)
    """Nouns no table knows that stand where a thing is named (a remark's subject: "my cat")."""
    words: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    """How a word was read, said back to the operator ("read 'east' as the way to elevator")."""

    @property
    def text(self) -> str:
        return " ".join(self.words)

    @property
    def acts(self) -> list[str]:
        return [v.sense.act for v in self.verbs]

    def has(self, flag: str) -> bool:
        return flag in self.flags

    @property
    def destinations(self) -> list[Place]:
        return [p for _, prep, p in self.places if prep not in ("from", "of")]

    @property
    def source(self) -> Place | None:
        return next((p for _, prep, p in self.places if prep == "from"), None)


class ClauseReader:
    """Reads clauses for one contract."""

    def __init__(self, lexicon: NavigationLexicon, entities: EntityIndex, extra_filler: list[str]) -> None:
        self.lx = lexicon
        self.entities = entities
        data = lexicon.data
        table = language()
        self.filler = {tuple(p.split()) for p in [*table.get("filler", []), *data.get("filler", []), *extra_filler]}
        self.function_words = frozenset(table.get("function_words", [])) | frozenset(
            w for p in table["connectives"].values() for s in p for w in s.split())
        self.sorted_filler = sorted(self.filler, key=len, reverse=True)
        self.modal = sorted((tuple(p.split()) for p in data["modal_prefixes"]), key=len, reverse=True)
        self.phrase_kinds: list[tuple[str, dict[Phrase, str]]] = [
            (kind, lexicon.phrases(key)) for kind, key in (
                ("no_resume", "no_resume"), ("stay_in_place", "stay_in_place"), ("next_one", "next_one"),
                ("resume", "resume"), ("stop", "stop"), ("give_up", "give_up"), ("no_retry", "no_retry"),
                ("keep_going", "keep_going"), ("persist", "persist"),
                ("retry", "retry"),
                ("repeat", "repeat"),
                ("exclude", "exclude"), ("in_place", "in_place"), ("periodic", "periodic"), ("pan", "pan"),
                ("each_time", "each_time"), ("in_that_time", "in_that_time"), ("in_way", "in_the_way"),
                ("forever", "forever"), ("attempt", "attempt"), ("allow", "allow"), ("bound", "bound"),
                ("at_each", "at_each"), ("reverse_order", "reverse_order"),
                ("on_the_way", "on_the_way"))]
        self.phrase_kinds = [(kind, {p: " ".join(p) for p in _inflected([" ".join(k) for k in table])}
                              if kind in ("stop", "resume", "give_up") else table) for kind, table in self.phrase_kinds]
        self.sorted_kinds = [(kind, sorted(table, key=len, reverse=True)) for kind, table in self.phrase_kinds]
        self.numbers: dict[str, float] = {k: float(v) for k, v in data["numbers"].items()}
        self.number_phrases = sorted((tuple(k.split()) for k in data["numbers"]), key=len, reverse=True)
        self.units: dict[str, str] = {w: unit for unit, words in data["units"].items() for w in words}
        self.vague = {tuple(k.split()): v for k, v in data["vague"].items()}
        self.sorted_vague = sorted(self.vague.items(), key=lambda kv: -len(kv[0]))
        self.bound = sorted((tuple(p.split()) for p in data["bound"]), key=len, reverse=True)
        self.total = sorted((tuple(p.split()) for p in data["total"]), key=len, reverse=True)
        self.more = frozenset(data["more"])
        self.multiples = data["multiples"]
        self.ordinals: dict[str, int] = data["ordinals"]
        self.lap_nouns = frozenset(data["lap_nouns"])
        self.tour_nouns = frozenset(data["tour_nouns"])
        self.tour_modifiers = frozenset(data["tour_modifiers"])
        self.directions = {tuple(w.split()): d for d, words in data["directions"].items() for w in words}
        self.compass = frozenset(data["compass"])
        self.partial = frozenset(data["partial"])
        self.particles = frozenset(data["particles"])
        self.speeds = {tuple(w.split()): s for s, words in data["speeds"].items() for w in words}
        self.prepositions = sorted((tuple(p.split()) for p in data["place_prepositions"]), key=len, reverse=True)
        self.see = sorted((tuple(p.split()) for p in data["see_verbs"]), key=len, reverse=True)
        self.appear = _inflected(data["appear"])
        self.leave = _inflected(data["leave"])
        self.fail = sorted((tuple(p.split()) for p in data["fail"]), key=len, reverse=True)
        self.fail_subjects = sorted((tuple(p.split()) for p in data["fail_subjects"]), key=len, reverse=True)
        self.done = sorted((tuple(p.split()) for p in data["done"]), key=len, reverse=True)
        self.succeed = sorted((tuple(p.split()) for p in data["succeed"]), key=len, reverse=True)
        self.there_is = sorted((tuple(p.split()) for p in data["there_is"]), key=len, reverse=True)
        self.in_the_way = sorted((tuple(p.split()) for p in data["in_the_way"]), key=len, reverse=True)
        self.in_that_time = sorted((tuple(p.split()) for p in data["in_that_time"]), key=len, reverse=True)
        self.statement_verbs = frozenset(data["statement_verbs"])
        self.remark_subjects = frozenset(data["remark_subjects"])
        self.definition_words = frozenset(data["definition_words"])
        self.place_modifiers = frozenset(data["place_modifiers"])
        self.permission = frozenset(tuple(p.split()) for p in data["permission"])
        self.definition_verbs = sorted((tuple(p.split()) for p in data["definition_verbs"]), key=len, reverse=True)
        self.ignore = sorted((tuple(p.split()) for p in data["ignore"]), key=len, reverse=True)
        self.concessive = sorted((tuple(p.split()) for p in data["concessive"]), key=len, reverse=True)
        self.known = self._known_words()
        self.missing_roles = {form: role for role, rule in ROLES.items() if role not in lexicon.skills
                              for verb in rule.get("verbs", ()) for form in forms(verb.split()[0])}
        self._indexes: dict[int, dict[str, list[Phrase]]] = {}
        self._kept: list[object] = []

    def _known_words(self) -> frozenset[str]:
        words: set[str] = set(self.function_words)
        for value in self.lx.data.values():
            if isinstance(value, list):
                for item in value:
                    if isinstance(item, str):
                        words.update(item.split())
            elif isinstance(value, dict):
                for key, item in value.items():
                    words.update(str(key).split())
                    if isinstance(item, list):
                        for entry in item:
                            words.update(str(entry).split())
        for phrase in self.lx.verbs:
            words.update(phrase)
        for phrase in self.filler:
            words.update(phrase)
        return frozenset(words)

    # ------------------------------------------------------------------ the clause

    def read(self, span: Span) -> Frame:
        tokens = [w for t in span.body for w in t.split("+")]
        frame = Frame(span, words=tokens)
        self.used = [False] * len(tokens)
        self.colon_after_name = False
        self.tokens = tokens
        lead = [w for t in span.lead for w in t.split("+")]
        start = 0
        opener = self._opener(tokens)
        core = [w for w in lead if w not in ("and", "but", "so", ",")]
        said = [w for w in [*core, *tokens] if w not in PUNCTUATION_MARKS]
        concession = self._at(core, 0, self.concessive) if core else 0
        if concession and concession == len(core):
            # "(keep driving) even if somebody is around": no reason to stop, not a condition
            cond, used = self._condition_words(["if", *tokens], "if", False)
            if cond is not None and cond.kind == "seen" and cond.thing is not None and not cond.thing.negated \
                    and all(t in PUNCTUATION_MARKS for t in tokens[used - 1:]):
                frame.flags.add("ignore")
                frame.ignored.append(cond.thing)
                self._claim(0, len(tokens))
                return frame
            raise Refusal(f"I did not understand '{' '.join([*core, *tokens])}'")
        if said and tuple(said) in self.permission:
            # "turn *if you need to*": leave to do what the clause next to it says, not a condition
            frame.flags.add("permission")
            self._claim(0, len(tokens))
            return frame
        k = self._at([*core, *tokens], 0, self.sorted_filler) if core else 0
        if k >= len(core) > 0 and [*core, *tokens][k : k + 1] in (["not"], ["no"], ["never"]):
            k = 0  # "if you can *not* get there": a condition, not politeness
        if k >= len(core) > 0:
            # "when you get a chance", "if you can": politeness, not a condition
            start = k - len(core)
            self._claim(0, start)
            lead, opener = [], None
            span = Span(span.index, [], span.body, set(), span.sentence, span.aside, span.tail)
            frame.span = span
        counted_failure = bool(lead) and lead[-1] in ("after", "once") and self._failed_count(tokens, 0) is not None
        if opener or (CONDITIONAL_TAGS & span.tags and self._conditional_lead(lead)) or counted_failure:
            # ("and after" is read as "then" by the segmenter; "and after three failed attempts" is a condition)
            frame.cond, start = self._condition(lead, tokens, opener)
            self._claim(0, start)
        start = self._prefixes(tokens, start)
        if start >= len(tokens) and frame.cond is None:
            return frame  # only politeness
        if frame.cond is None and self._is_remark(tokens, start) and not any(
                self._definition_verb(tokens, k, start) for k in range(start, min(len(tokens), start + 8))):
            frame.remark = True
            self._remark(frame, start)
            return frame
        self.lead_start = start
        self._relative(frame, start)
        self._each_one(frame, start)
        self._phrases(frame, start)
        self._quantities(frame, start)
        self._entities(frame, start)
        self._objects(frame)
        self._either(frame)
        self._rest(frame, start)
        self._route_object(frame)
        if self.colon_after_name:
            frame.flags.add("listed")
        self._light_verb(frame, start)
        self._fillers(start)
        for tail_word in span.tail:
            if tail_word == "first" and frame.places and frame.first_place is None and frame.places[-1][0] >= len(tokens) - 1:
                frame.first_place = frame.places[-1][2]
                frame.places.pop()
        if frame.cond is not None and frame.cond.kind == "seen" and frame.cond.thing is not None \
                and frame.cond.thing.negated:
            frame.cond.kind = "unseen"  # "if you see nobody there": nobody is seen
        if frame.cond is not None and frame.cond.kind in ("seen", "unseen") and frame.has("on_the_way"):
            frame.cond.in_way = True  # "if you spot a person on the way": while driving, not once there
        self._coverage(frame, start)
        return frame

    # ------------------------------------------------------------------ helpers

    def _claim(self, a: int, b: int) -> None:
        for k in range(a, min(b, len(self.used))):
            self.used[k] = True

    def _free(self, a: int, b: int) -> bool:
        return b <= len(self.used) and not any(self.used[a:b])

    def _starting(self, phrases, word: str) -> list[Phrase]:
        """The phrases (longest first) that begin with ``word``."""
        self._at([word], 0, phrases)  # builds the index
        return self._indexes[id(phrases)].get(word, [])

    def _at(self, tokens: list[str], i: int, phrases) -> int:
        """The length of the longest of ``phrases`` (longest first) at ``tokens[i]`` (0 if none)."""
        if i >= len(tokens):
            return 0
        index = self._indexes.get(id(phrases))
        if index is None:
            index = {}
            for phrase in phrases:
                index.setdefault(phrase[0], []).append(phrase)
            self._indexes[id(phrases)] = index
            self._kept.append(phrases)
        for phrase in index.get(tokens[i], ()):
            if tuple(tokens[i : i + len(phrase)]) == phrase:
                return len(phrase)
        return 0

    # ------------------------------------------------------------------ conditions

    def _opener(self, tokens: list[str]) -> str | None:
        for phrase, kind in OPENERS.items():
            if tuple(tokens[: len(phrase)]) == phrase:
                return " ".join(phrase)
        return None

    @staticmethod
    def _conditional_lead(lead: list[str]) -> bool:
        return bool(lead) and not (set(lead) <= {"and", "but", "so", "then", ",", "or"})

    def _condition(self, lead: list[str], tokens: list[str], opener: str | None) -> tuple[Cond, int]:
        """The condition at the front of a clause, and where its action part starts."""
        lead_text = " ".join(w for w in lead if w not in (",", "and", "but", "so"))
        i = 0
        if opener:
            lead_text = opener
            i = len(opener.split())
        words = lead_text.split()
        repeat = lead_text in REPEATING_LEADS or "whenever" in words
        kind_of_lead = ("until" if words and words[-1] in ("until", "till") else
                        "while" if words and words[-1] in ("while", "whilst") or lead_text.endswith("as long as") else
                        "otherwise" if _otherwise(lead_text) else lead_text or "if")
        # the lead may hold the condition's own words ("if you can not" + "get through")
        joined = [*(w for w in lead if w not in (",",)), *tokens[i:]]
        offset = len(joined) - len(tokens[i:])
        if words and words[-1] in ("after", "in", "within") and self._quantity(tokens, i) is not None \
                and self._quantity(tokens, i)[0] == "seconds":
            return Cond("delay", words[-1]), i  # "after 20 seconds, go to the kitchen"
        verb = self.lx.verb_at(tokens, i) if i < len(tokens) else None
        if verb is None and words and words[-1] in ("after", "before") and tokens[i : i + 1] == ["you"] \
                and self.lx.verb_at(tokens, i + 1) is not None:
            # "after you get to the staircase, ...": that is done first
            return Cond("earlier" if words[-1] == "after" else "later", words[-1]), i + 1
        aux = i + 1
        while aux < len(tokens) and tokens[aux] in ("have", "had", "are", "were"):
            aux += 1
        done = self.lx.verb_at(tokens, aux) if verb is None and tokens[i : i + 1] == ["you"] else None
        if done is not None and aux > i + 1 and words and words[-1] in ("after", "once") \
                and done[0].role == "navigate":
            # "once you've been to the elevator, ...": that visit comes first
            return Cond("earlier", "after"), aux
        if words and words[-1] in ("after", "before") and verb is not None and verb[2]:
            # "return home after visiting the kitchen": that is done first
            return Cond("earlier" if words[-1] == "after" else "later", words[-1]), i
        place = self.entities.mention(tokens, i) if words and words[-1] in ("after", "before") else None
        if place is not None and isinstance(place.entity, Place) and place.entity.kind == "waypoint" and all(
                t in PUNCTUATION_MARKS for t in tokens[place.end:]):
            # "come back home after the lab": the lab first
            return Cond("earlier" if words[-1] == "after" else "later", words[-1]), i
        if "unless" in words or lead_text in ("except if", "except when"):
            raise Refusal(f"I did not understand '{' '.join([*words, *tokens[i : i + 6]])}': say it with "
                          f"'if' and what to do otherwise")
        cond, used = self._condition_words(joined, kind_of_lead, repeat)
        if cond is None:
            if kind_of_lead == "otherwise":
                return Cond("otherwise", kind_of_lead), i
            ordinal = self._ordinal_one(tokens, i)
            if ordinal is not None and lead_text in ("after", "once", "when"):
                # "after the third one": after the third round (the plan checks there are three)
                return Cond("done", kind_of_lead, count=ordinal[0], words=" ".join([lead_text, *tokens[i:ordinal[1]]])), \
                    ordinal[1]
            if lead_text in ("before", "after", "once", "when") and not tokens[i:i + 1] == ["you"]:
                return Cond("done", kind_of_lead), i  # "after that", "once that is done" (read as then)
            said = " ".join(tokens[i : i + 6])
            raise Refusal(f"I did not understand the condition '{lead_text} {said}'".replace("  ", " "))
        end = max(i, i + used - offset)
        cond.words = " ".join(joined[:used])
        return cond, end

    def _condition_words(self, w: list[str], lead: str, repeat: bool) -> tuple[Cond | None, int]:
        # skip the conditional words themselves
        j = 0
        while j < len(w) and (w[j] in ("if", "when", "once", "until", "till", "while", "whilst", "whenever", "unless",
                                       "and", "but", "as", "soon", "long", "moment", "minute", "second", "after",
                                       "should", "in", "case", "to", "see", "whether", "provided", "that",
                                       "each", "every", "any", "time", "otherwise", "else", "or", "so")
                              or w[j] == "the" and w[j + 1 : j + 2] in (["moment"], ["minute"], ["second"])) \
                and not self._subject_here(w, j):
            j += 1
        if w[j : j + 2] in (["it", "takes"], ["that", "takes"]) and w[j + 2 : j + 3] in (["longer"], ["more"]) \
                and w[j + 3 : j + 4] == ["than"]:
            quantity = self._quantity(w, j + 4)  # "if it takes longer than 40 seconds": the drive had that long
            if quantity is not None and quantity[0] == "seconds":
                return Cond("failed", lead, within=quantity[1]), quantity[2]
        k = self._at(w, j, self.succeed)
        if k and lead == "until":
            return Cond("succeed", lead), j + k
        k = self._at(w, j, self.done)
        if k:
            return Cond("done", lead), j + k
        mention = self.entities.mention(w, j)
        if mention is not None and isinstance(mention.entity, Place) and mention.entity.kind == "waypoint":
            k = self._at(w, mention.end, self.fail)
            if k:  # "if the elevator is not reachable"
                return Cond("failed", lead, place=mention.entity.name), mention.end + k
        if w[j : j + 3] in (["you", "fail", "to"], ["you", "failed", "to"]) or w[j : j + 4] in (
                ["you", "do", "not", "manage"], ["you", "can", "not", "manage"]):
            # "if you fail to reach the lab (twice)": a failed drive to that place
            k = j + 3 if w[j + 1] in ("fail", "failed") else j + 4
            k += w[k : k + 1] == ["to"]
            verb = self.lx.verb_at(w, k)
            mention = self.entities.mention(w, k + verb[1]) if verb is not None and verb[0].role == "navigate" else None
            if mention is not None and isinstance(mention.entity, Place) and mention.entity.kind == "waypoint":
                count, end = self._times(w, mention.end)
                return Cond("failed", lead, count=count, place=mention.entity.name), end
        if w[j : j + 1] == ["you"]:
            j2 = j + 1
            neg = False
            while j2 < len(w) and w[j2] in ("have", "still", "do", "did", "can", "could", "not", "ever", "just",
                                            "fail", "to", "will", "would"):
                neg = neg or w[j2] == "not"
                if w[j2] in ("do", "did") and (j2 + 1 >= len(w) or w[j2 + 1] in (",", "so")):
                    return Cond("pro", lead, repeat=repeat), j2 + 1
                j2 += 1
            if w[j + 1 : j + 2] in (["do"], ["did"]) and not neg and self._at(w, j + 2, self.see) == 0:
                return Cond("pro", lead, repeat=repeat), j + 2
            k = self._at(w, j2, self.fail)
            if k and (neg or w[j2] in ("fail", "fails", "failed") or "not" in w[j:j2 + k]
                      or {"stuck", "blocked", "time"} & set(w[j2 : j2 + k])):  # "if you get stuck", "run out of time"
                return Cond("failed", lead), j2 + k
            k = self._at(w, j2, self.see)
            if k:
                thing, end = self._thing(w, j2 + k)
                if thing is not None:
                    cond = Cond("unseen" if neg else "seen", lead, thing, repeat=repeat)
                    return cond, self._cond_tail(w, end, cond)
            if "not" in w[j:j2]:
                k = self._at(w, j2, self.fail)
                if k:
                    return Cond("failed", lead), j2 + k
            return None, j
        k = self._at(w, j, self.there_is)
        if k:
            thing, end = self._thing(w, j + k)
            if thing is not None:
                cond = Cond("unseen" if thing.negated else "seen", lead, thing, repeat=repeat)
                return cond, self._cond_tail(w, end, cond)
        counted = self._failed_count(w, j)
        if counted is not None:
            return Cond("failed", lead, count=counted[0]), counted[1]
        k = self._at(w, j, self.fail_subjects)
        if k:
            j2 = j + k
            while j2 < len(w) and w[j2] in ("still", "all", "also", "then", "again"):
                j2 += 1
            k2 = self._at(w, j2, self.fail)
            if k2:
                count, end = self._times(w, j2 + k2)  # "if that fails three times"
                return Cond("failed", lead, count=count), end
        thing, end = self._thing(w, j)
        if thing is not None:
            while end < len(w) and w[end] in ("still", "also", "finally", "again", "actually", "then"):
                end += 1
            qualifier = ""
            if end < len(w) and w[end] in ("near", "by", "at", "next"):
                mention = self.entities.mention(w, end + 1 + (w[end] == "next"))
                if mention is not None and isinstance(mention.entity, Place):
                    qualifier = " ".join(w[end : mention.end])
                    end = mention.end
            k = self._at(w, end, self.appear)
            if k:
                cond = Cond("unseen" if thing.negated else "seen", lead, thing, repeat=repeat, qualifier=qualifier)
                # "someone is in your way", "blocks your path": in the way of the drive (a pause, not a check after)
                cond.in_way = bool({"way", "path", "blocking", "blocks", "block", "road", "corridor", "front"}
                                   & set(w[end : end + k]))
                return cond, self._cond_tail(w, end + k, cond)
            k = self._at(w, end, self.leave)
            if k:
                return Cond("gone", lead, thing), end + k
            if end + 2 < len(w) and w[end] in ("is", "are") and w[end + 1] in ("at", "by", "near", "in"):
                mention = self.entities.mention(w, end + 2)  # "whether anyone is at the elevator": seen there
                if mention is not None and isinstance(mention.entity, Place) and mention.entity.kind == "waypoint":
                    cond = Cond("unseen" if thing.negated else "seen", lead, thing, repeat=repeat,
                                place=mention.entity.name)
                    return cond, mention.end
        return None, j

    def _ordinal_one(self, tokens: list[str], i: int) -> tuple[int, int] | None:
        """"the third one", "the last round", "the final lap (is done)": (the ordinal, -1 for the last; end)."""
        j = i + (tokens[i : i + 1] == ["the"])
        if j >= len(tokens) or tokens[j] not in self.ordinals:
            return None
        k = j + 1
        if k < len(tokens) and (tokens[k] in ("one", "time") or tokens[k] in self.tour_nouns or tokens[k] in
                                self.lap_nouns):
            k += 1
        else:
            return None
        while k < len(tokens) and tokens[k] in ("is", "done", "finished", "over", "complete", "completed"):
            k += 1
        return self.ordinals[tokens[j]], k

    def _times(self, w: list[str], end: int) -> tuple[int | None, int]:
        """"... twice", "... three times": how often a failure is said to happen (attempts in all)."""
        if end < len(w) and w[end] in self.multiples:
            return int(self.multiples[w[end]]), end + 1
        quantity = self._quantity(w, end)
        if quantity is not None and quantity[0] == "times":
            return int(quantity[1]), quantity[2]
        return None, end

    def _subject_here(self, w: list[str], j: int) -> bool:
        """"the moment *you* see", "when *the time* is up": a condition word that begins the subject."""
        if w[j] == "the" and j + 1 < len(w) and w[j + 1] in ("time",):
            return True
        if w[j] in ("any", "every", "each") and j + 1 < len(w) and w[j + 1] != "time":
            return True
        if w[j] == "that" and j + 1 < len(w) and (w[j + 1] in ("fails", "failed", "fail", "does", "did", "is", "will")
                                                  or w[j + 1] in ("still", "also", "again") and self._at(w, j + 2, self.fail)):
            return True
        return False

    def _cond_tail(self, w: list[str], end: int, cond: Cond) -> int:
        """"... in your way", "... in that time", "... within 30 seconds", "... again"."""
        while end < len(w):
            k = self._at(w, end, self.in_the_way)
            if k:
                cond.in_way = True
                end += k
                continue
            k = self._at(w, end, self.sorted_filler)
            if k and w[end] not in ("in", "for", "within"):
                end += k  # "if somebody is blocking you *at any point*"
                continue
            k = self._at(w, end, self.in_that_time)
            if k:
                cond.within = -1
                end += k
                continue
            if w[end] in ("within", "in", "for") and end + 1 < len(w):
                quantity = self._quantity(w, end + 1)
                if quantity and quantity[0] == "seconds":
                    cond.within = quantity[1]
                    end = quantity[2]
                    continue
            if w[end] in ("again", "still", "at", "all", "by", "to", "you", "too", "either", "around", "nearby", "about"):
                if w[end] == "to" and w[end + 1 : end + 2] != ["you"]:
                    break
                end += 1
                continue
            break
        return end

    def _failed_count(self, w: list[str], j: int) -> tuple[int, int] | None:
        """"three failed tries", "3 unsuccessful attempts", "two tries"."""
        number = self._number(w, j)
        if number is None:
            return None
        value, k = number
        while k < len(w) and w[k] in ("failed", "unsuccessful", "bad", "more"):
            k += 1
        if k < len(w) and self.units.get(w[k]) == "tries":
            return int(value), k + 1
        return None

    def _thing(self, w: list[str], j: int) -> tuple[Thing | None, int]:
        while j < len(w) and w[j] in ("still", "really", "actually"):
            j += 1
        mention = self.entities.mention(w, j)
        if mention is not None and isinstance(mention.entity, Thing):
            return mention.entity, mention.end
        if mention is not None and isinstance(mention.entity, Place) and mention.entity.kind == "there":
            return None, j
        # an unknown noun said as the subject: "the printer", "a cat" (the plan refuses it)
        k = j
        while k < len(w) and w[k] in DETERMINERS:
            k += 1
        if k > j and k < len(w) and w[k] not in self.known and w[k].isalpha():
            return Thing("unknown", w[k], said=" ".join(w[j : k + 1])), k + 1
        return None, j

    # ------------------------------------------------------------------ prefixes and remarks

    def _prefixes(self, tokens: list[str], i: int) -> int:
        changed = True
        while changed and i < len(tokens):
            changed = False
            for phrase in self.modal:
                if tuple(tokens[i : i + len(phrase)]) == phrase:
                    self._claim(i, i + len(phrase))
                    i += len(phrase)
                    changed = True
                    break
            else:
                k = self._at(tokens, i, self.sorted_filler)
                if k and not self.lx.verb_at(tokens, i):
                    self._claim(i, i + k)
                    i += k
                    changed = True
        return i

    def _is_remark(self, tokens: list[str], i: int) -> bool:
        """A statement about the world ("it's been flaky"), not a command to the robot."""
        if i >= len(tokens):
            return False
        if tokens[i] in ("you",):
            return False
        if tokens[i] in ("i", "we", "they", "he", "she", "it", "there") and i + 1 < len(tokens):
            if tokens[i] == "there" and tokens[i + 1] not in ("is", "are", "was", "were"):
                return False
            return tokens[i + 1] in self.statement_verbs or tokens[i + 1].endswith(("s", "ed"))
        j = i
        if tokens[j] not in self.remark_subjects:
            return False
        mention = self.entities.mention(tokens, j)
        if mention is not None:
            j = mention.end
        else:
            while j < len(tokens) and tokens[j] in DETERMINERS:
                j += 1
            j += 1  # the head noun
        # a few more words of the subject: "the snacks *there* are great", "my old bag is ..."
        k = j
        while k < len(tokens) and k - j < 3 and tokens[k] not in self.statement_verbs and tokens[k].isalpha() \
                and not self.lx.verb_at(tokens, k) and tokens[k] not in ("and", "then", "or"):
            k += 1
        return k < len(tokens) and tokens[k] in self.statement_verbs and not self.lx.verb_at(tokens, i)

    def _remark(self, frame: Frame, start: int) -> None:
        tokens = self.tokens
        i = start
        subject_done = False
        while i < len(tokens):
            mention = self.entities.mention(tokens, i)
            if mention is not None:
                frame.mentions.append(mention)
                subject_done = True
                i = mention.end
                continue
            word = tokens[i]
            if not subject_done and word not in DETERMINERS and word not in self.known and word.isalpha():
                frame.unknown_nouns.append(word)
                subject_done = True
            elif word in self.statement_verbs:
                subject_done = True
            i += 1

    # ------------------------------------------------------------------ phrases and verbs

    def _phrases(self, frame: Frame, start: int) -> None:
        tokens = self.tokens
        # resuming, with what and from where ("pick the round up where you left off"): before "where you
        # were" is read as a place
        for i in range(start, len(tokens)):
            k = self.lx.resume_at(tokens, i)
            if k and self._free(i, i + k):
                self._claim(i, i + k)
                frame.flags.add("resume")
        # "wait for them to go", "wait for the visitor to leave": until they have left, not until seen
        for i in range(start + 1, len(tokens)):
            if tokens[i] != "to" or not self._free(i, i + 1):
                continue
            k = self._at(tokens, i + 1, self.leave)
            mention = next((self.entities.mention(tokens, m) for m in range(max(start, i - 4), i)
                            if (found := self.entities.mention(tokens, m)) is not None and found.end == i
                            and isinstance(found.entity, Thing)), None)
            if not k or mention is None:
                continue
            verb = next((v for m in range(start, mention.start) if (v := self.lx.verb_at(tokens, m)) is not None
                         and v[0].role == "watch" and m + v[1] == mention.start), None)
            if verb is not None:
                self._claim(i, i + 1 + k)
                frame.flags.add("until_gone")
        # references of several words ("the previous stop", "where you started"): places, not verbs
        for i in range(start, len(tokens)):
            if self._inside_phrase(tokens, i, start):
                continue
            for n in range(min(6, len(tokens) - i), 1, -1):
                ref = self.entities.refs.get(tuple(tokens[i : i + n]))
                if ref is not None and self._free(i, i + n):
                    mention = self.entities.mention(tokens, i)
                    if mention is not None:
                        self._claim(mention.start, mention.end)
                        frame.mentions.append(mention)
                        frame.places.append((i, self._preposition(tokens, i), mention.entity))  # type: ignore[arg-type]
                    break
        # phrases of several words that no verb reading may break up ("go *back and forth*")
        for kind, table in self.sorted_kinds:
            if kind not in ("pan", "periodic", "in_place", "each_time", "in_that_time", "in_way", "stay_in_place",
                            "no_resume"):
                continue
            for i in range(start, len(tokens)):
                k = self._at(tokens, i, table)
                if k > 1 and self._free(i, i + k):
                    self._claim(i, i + k)
                    frame.flags.add(kind)
        i = start
        pending_forever = False
        pending_attempt = False
        while i < len(tokens):
            if self.used[i]:
                i += 1
                continue
            if tokens[i] in ("give", "allow") and i + 1 < len(tokens):
                mention = self.entities.mention(tokens, i + 1)
                if mention is not None and isinstance(mention.entity, Thing) and mention.entity.kind == "class" \
                        and self._quantity(tokens, mention.end + (tokens[mention.end : mention.end + 2] == ["up", "to"]) * 2):
                    self._claim(i, i + 1)  # "give a visitor up to 5 seconds"
                    frame.flags.add("allow")
                    i += 1
                    continue
            k = self._definition_verb(tokens, i, start, claim=True)
            if k:
                self._claim(i, i + k)  # "each round *goes* A, then B": the stops of a round, not a drive
                i += k
                continue
            k = self._at(tokens, i, self.ignore)
            if k and self._free(i, i + k):
                mention = self.entities.mention(tokens, i + k)
                if mention is not None and isinstance(mention.entity, Place) and self._free(mention.start, mention.end):
                    self._claim(i, i + k)  # "ignore the kitchen": leave it out
                    self._exclusion(frame, i + k)
                    i = i + k
                    continue
                if mention is not None and isinstance(mention.entity, Thing) and not mention.entity.negated \
                        and mention.entity.kind in ("class", "pronoun") and self._free(mention.start, mention.end):
                    # "don't stop for people", "do not wait for anyone", "ignoring passers-by"
                    self._claim(i, mention.end)
                    frame.flags.add("ignore")
                    frame.ignored.append(mention.entity)
                    frame.mentions.append(mention)
                    i = mention.end
                    continue
            if tokens[i] in ("keep", "keeps") and tokens[i + 1 : i + 2] in (["trying"], ["attempting"]):
                self._claim(i, i + 2)
                frame.flags |= {"attempt", "forever"}
                pending_attempt = True
                i += 2
                if i < len(tokens) and tokens[i] == "to":
                    self._claim(i, i + 1)
                    i += 1
                continue
            if tokens[i] in ("keep", "keeps") and i + 1 < len(tokens) and not any(
                    self._at(tokens, i, table) for _, table in self.sorted_kinds):
                nxt = i + 2 if tokens[i + 1] == "on" else i + 1
                verb = self.lx.verb_at(tokens, nxt)
                if verb is not None and tokens[nxt].endswith("ing"):
                    self._claim(i, nxt)
                    pending_forever = True
                    i = nxt
                    continue
            best: tuple[int, str, Sense | None] = (0, "", None)
            verb = None
            if not self._noun_use(tokens, i):
                verb = next((v for v in self.lx.verbs_at(tokens, i)
                             if self._free(i, i + v[1]) and self._verb_fits(v[0], tokens, i + v[1])), None)
            if verb is not None:
                best = (verb[1], "verb", verb[0])
            for kind, table in self.sorted_kinds:
                for phrase in self._starting(table, tokens[i]):
                    k = len(phrase)
                    if tuple(tokens[i : i + k]) != phrase or not self._free(i, i + k):
                        continue
                    after = i + k + (1 if i + k < len(tokens) and self._number(tokens, i + k) else 0)
                    if kind == "next_one" and self.units.get(tokens[after] if after < len(tokens) else "") in (
                            "seconds", "minutes", "hours"):
                        continue  # "for the next minute", "for the next two minutes": a duration
                    if k > best[0] or (k == best[0] and kind in ("no_resume", "stay_in_place")):
                        best = (k, kind, None)
                    break
            length, kind, sense = best
            if not length:
                i += 1
                continue
            self._claim(i, i + length)
            if kind == "verb":
                assert sense is not None
                gerund = verb[2] if verb else False
                frame.verbs.append(Verb(sense, i, i + length, gerund=gerund, forever=pending_forever,
                                        attempt=pending_attempt))
                pending_forever = pending_attempt = False
            elif kind == "exclude":
                if tokens[i] in ("everywhere", "anywhere", "all"):
                    everything = Place("all", members=tuple(self.entities.waypoints), said=tokens[i])
                    frame.places.append((i, "", everything))
                self._exclusion(frame, i + length)
            elif kind == "forever":
                frame.flags.add("forever")
            elif kind == "bound":
                frame.bounded = True
            elif kind == "give_up":
                frame.flags |= {"give_up", "stop"}  # the end of a retry or of a patrol
            elif kind == "attempt":
                pending_attempt = True
                frame.flags.add("attempt")
            elif kind == "repeat" and (i > 0 and tokens[i - 1] in ("try", "attempt", "retry") or tokens[i] in (
                    "one", "once", "once+more") and any(isinstance(getattr(self.entities.mention(tokens, k), "entity", None),
                                                                   Place) for k in range(len(tokens)))):
                continue  # "try one more time": another attempt; "then the lab once more": a stop, not the trip again
            elif kind == "repeat":
                frame.flags.add("repeat")
                if "all" in tokens[i : i + length] or "whole" in tokens[i : i + length]:
                    frame.flags.add("repeat_all")
            else:
                frame.flags.add(kind)
                if kind == "next_one":
                    named = self.entities.mention(tokens, i + length - 1)
                    if named is not None and isinstance(named.entity, Thing) and named.entity.kind == "class":
                        frame.things.append((i + length - 1, named.entity))  # "the next visitor": a person
            i += length

    def _definition_verb(self, tokens: list[str], i: int, start: int, claim: bool = False) -> int:
        """"each round *goes* A, then B", "one lap *is* ...", "the route *covers* ...": the verb of a definition."""
        k = self._at(tokens, i, self.definition_verbs)
        if k and not any(isinstance(getattr(self.entities.mention(tokens, m), "entity", None), Place)
                         for m in range(i + k, len(tokens))):
            return 0  # "the route has been flaky lately": about the route, not what it is
        n = i - 1
        while n > start and n > i - 4 and tokens[n] in ("for", "today", "tonight", "this", "morning", "afternoon",
                                                         "evening", "now", "usually", "normally"):
            n -= 1  # "the route for today is ..."
        if not k or n < start or tokens[n] not in self.tour_nouns:
            return 0
        j = n - 1
        while j >= start and tokens[j] in self.tour_modifiers:
            j -= 1
        if not (j == start and tokens[j] in self.definition_words):
            return 0
        if claim:
            self._claim(n + 1, i)
        return k

    def _inside_phrase(self, tokens: list[str], i: int, start: int) -> bool:
        """"stop *where you are*", "turn *in place*": words of a longer phrase, not a place."""
        for kind, table in self.sorted_kinds:
            if kind not in ("stop", "give_up", "in_place", "stay_in_place", "no_resume"):
                continue
            for back in (1, 2, 3):
                k = i - back
                if k >= start and self._at(tokens, k, table) > back:
                    return True
        return False

    def _noun_use(self, tokens: list[str], i: int) -> bool:
        """"a full *sweep*", "the *patrol*", "four patrol *rounds*": a tour noun, not a verb."""
        word = tokens[i]
        before = tokens[i - 1] if i > 0 else ""
        if word in self.units:
            k = i - 1
            while k >= 0 and k >= i - 2 and tokens[k] in ("full", "more", "complete", "whole", "extra"):
                k -= 1
            if k >= 0 and (tokens[k] in self.numbers and tokens[k] not in ("a", "an") or _is_number(tokens[k])):
                return True  # "two goes", "3 rounds", "three full turns"
        if word not in self.tour_nouns:
            return False
        if before and self.entities.is_place_word(before) and word not in ("patrol",):
            return True  # "the lab and kitchen loop"
        after = tokens[i + 1] if i + 1 < len(tokens) else ""
        return (before in DETERMINERS or before in self.tour_modifiers or before in self.numbers
                or before.isdigit() or after in self.tour_nouns or after == "of" and word != "patrol"
                or before in ("do", "does", "doing", "did", "the"))

    def _verb_fits(self, sense: Sense, tokens: list[str], after: int) -> bool:
        """A facing phrase that ends in a preposition ("turn to", "look towards") needs someone after it."""
        phrase_end = tokens[after - 1] if after > 0 else ""
        if sense.role == "face" and phrase_end in ("to", "toward", "towards", "at", "on"):
            if after >= len(tokens):
                return False
            mention = self.entities.mention(tokens, after)
            if mention is not None and isinstance(mention.entity, Thing):
                return True
            return self.lx.verb_at(tokens, after) is not None and self.lx.verb_at(tokens, after)[0].role == "face"
        return True

    def _exclusion(self, frame: Frame, i: int) -> None:
        tokens = self.tokens
        while i < len(tokens):
            if tokens[i] in ("and", "or", ",", "the", "also", "either", "nor", "both"):
                i += 1
                continue
            lap = self._lap_ordinal(tokens, i)
            if lap is not None:
                frame.exclude_lap = lap[0]
                self._claim(i, lap[1])
                i = lap[1]
                continue
            mention = self.entities.mention(tokens, i)
            if mention is not None and isinstance(mention.entity, Thing) and mention.entity.kind == "pronoun":
                mention = None
            if mention is None or not self._free(mention.start, mention.end):
                if i + 1 < len(tokens) and tokens[i] in ("this", "that") and tokens[i + 1] in self.lap_nouns:
                    self._claim(i, i + 2)  # "leave out the lab *this time*": which run, not a place
                    i += 2
                    continue
                if i < len(tokens) and tokens[i] in ("it", "that", "this", "them"):
                    frame.excluded.append(Place("there", said=tokens[i]))
                    self._claim(i, i + 1)
                    i += 1
                    continue
                break
            entity = mention.entity
            if isinstance(entity, Thing):
                break
            frame.excluded.append(entity)
            frame.mentions.append(mention)
            self._claim(mention.start, mention.end)
            i = mention.end
        if not frame.excluded:
            frame.flags.add("exclude_nothing")

    def _lap_ordinal(self, tokens: list[str], i: int) -> tuple[int, int] | None:
        """"on the second lap", "the last time round": (lap number, -1 for the last; end)."""
        j = i
        if j < len(tokens) and tokens[j] in ("on", "in", "during", "for"):
            j += 1
        if j < len(tokens) and tokens[j] == "the":
            j += 1
        scoped = j - 2 >= i and tokens[j - 2] in ("on", "in", "during", "for")
        if j < len(tokens) and tokens[j] in self.ordinals and (j + 1 < len(tokens) and (
                tokens[j + 1] in self.lap_nouns or tokens[j + 1] == "one" and scoped)
                or scoped and (j + 1 == len(tokens) or tokens[j + 1] in ",;.")):
            # "on the last one", "skipping the kitchen on the second": that lap
            if j + 1 == len(tokens) or tokens[j + 1] in ",;.":
                return self.ordinals[tokens[j]], j + 1
            end = j + 2
            if end < len(tokens) and tokens[end] in ("round", "around"):
                end += 1
            return self.ordinals[tokens[j]], end
        return None

    # ------------------------------------------------------------------ quantities

    def _number(self, tokens: list[str], i: int) -> tuple[float, int] | None:
        if i >= len(tokens):
            return None
        word = tokens[i]
        try:
            return float(word), i + 1
        except ValueError:
            pass
        for phrase in self.number_phrases:
            if tuple(tokens[i : i + len(phrase)]) == phrase:
                value = self.numbers[" ".join(phrase)]
                return value, i + len(phrase)
        return None

    def _quantity(self, tokens: list[str], i: int) -> tuple[str, float, int] | None:
        """(unit kind, value, end) of a quantity at ``tokens[i]``: "half a minute" -> (seconds, 30)."""
        for phrase, value in self.sorted_vague:
            if tuple(tokens[i : i + len(phrase)]) == phrase:
                kind, amount = next(iter(value.items()))
                return f"vague:{','.join(f'{k}={v}' for k, v in value.items())}", float(amount), i + len(phrase)
        number = self._number(tokens, i)
        if number is None:
            return None
        value, j = number
        if tokens[i] in ("a", "an", "single") and j < len(tokens) and self.units.get(tokens[j]) in (
                "times", "laps", "tries") and tokens[j] not in ("lap", "round", "loop", "try", "go", "attempt", "time"):
            return None
        if j < len(tokens) and tokens[j] in ("and", "a") and tokens[j : j + 3] in (["and", "a", "half"],):
            value += 0.5
            j += 3
        if value == 0.5 and j < len(tokens) and tokens[j] in ("a", "an"):
            j += 1
        k = j
        while k < len(tokens) and k - j < 2 and tokens[k] in ("more", "full", "patrol", "extra", "whole", "complete",
                                                               "failed", "unsuccessful", "further", "additional"):
            k += 1
        if k < len(tokens) and tokens[k] in self.units:
            unit = self.units[tokens[k]]
            end = k + 1
            if end < len(tokens) and tokens[end : end + 2] == ["and", "a"] and tokens[end + 2 : end + 3] == ["half"]:
                value += 0.5
                end += 3
            scale = {"minutes": 60.0, "hours": 3600.0, "centimetres": 0.01, "degrees": 3.14159265 / 180}
            kind = {"seconds": "seconds", "minutes": "seconds", "hours": "seconds", "metres": "metres",
                    "centimetres": "metres", "degrees": "radians", "radians": "radians"}.get(unit, unit)
            return kind, value * scale.get(unit, 1.0), end
        return None

    def _quantities(self, frame: Frame, start: int) -> None:
        tokens = self.tokens
        i = start
        while i < len(tokens):
            if self.used[i]:
                i += 1
                continue
            lap = self._lap_ordinal(tokens, i)
            if lap is not None and self._free(i, lap[1]):
                frame.exclude_lap = lap[0]
                self._claim(i, lap[1])
                i = lap[1]
                continue
            if tokens[i] in self.multiples and self._free(i, i + 1):
                frame.count = int(self.multiples[tokens[i]])
                frame.count_over = i > start and tokens[i - 1] == ","
                end = i + 1
                if end < len(tokens) and tokens[end] == "over":
                    frame.count_over = True
                    end += 1
                self._claim(i, end)
                i = end
                continue
            j = i
            bounded = False
            more = False
            k = self._at(tokens, j, self.bound)
            if k:
                bounded = True
                j += k
            elif tokens[j] in ("for", "within", "after", "in") or tokens[j : j + 3] in (["for", "the", "next"],
                                                                                ["over", "the", "next"],
                                                                                ["for", "the", "following"]):
                j += 3 if tokens[j + 1 : j + 2] == ["the"] else 1
                if tokens[i] == "within":
                    bounded = True
            if j < len(tokens) and tokens[j] in self.more:
                more = True
                j += 1
            quantity = self._quantity(tokens, j)
            if quantity is None and j - i == 3 and tokens[j - 1] in ("next", "following") and j < len(tokens) \
                    and self.units.get(tokens[j]) in ("seconds", "minutes", "hours"):
                scale = {"seconds": 1.0, "minutes": 60.0, "hours": 3600.0}[self.units[tokens[j]]]
                quantity = ("seconds", scale, j + 1)  # "for the next minute"
            if quantity is None or not self._free(i, quantity[2]):
                i += 1
                continue
            kind, value, end = quantity
            if kind == "laps" and value == 1 and self._definition_verb(tokens, end, start):
                i += 1  # "a lap means A, then B", "one round is ...": a definition, not a count
                continue
            if i > start and tokens[i - 1] in ("every", "each") and kind == "seconds":
                raise Refusal(f"I did not understand 'every {' '.join(tokens[i:end])}': this robot keeps no "
                              f"schedule (say how many times, or for how long)")
            if end < len(tokens) and tokens[end] in self.more:
                more = True
                end += 1
            k = self._at(tokens, end, self.bound)
            if k and tokens[end] in ("max", "maximum", "tops", "at", "or"):
                bounded = True
                end += k
            total = self._at(tokens, end, self.total)
            if total:
                end += total
            if kind.startswith("vague:"):
                parts = dict(p.split("=") for p in kind[6:].split(","))
                if "seconds" in parts:
                    frame.seconds = float(parts["seconds"])
                    frame.seconds_vague = True
                if "metres" in parts:
                    frame.metres = float(parts["metres"])
                    frame.metres_prep = " ".join(tokens[i:j]) if j > i else ""
                frame.flags.add("vague")
            elif kind == "seconds":
                frame.seconds = value
                frame.seconds_prep = " ".join(tokens[i:j]) if j > i else ""
                # "greet each person who arrives, for two minutes": the whole of it, not each greeting
                frame.seconds_over = i > start and tokens[i - 1] == "," or j - i == 3
            elif kind == "metres":
                frame.metres = value
                frame.metres_prep = " ".join(tokens[i:j]) if j > i else ""
            elif kind == "radians":
                frame.radians = value
            elif kind in ("times", "laps"):
                frame.count = int(value)
                if i > start and tokens[i - 1] == "," and kind == "times":
                    frame.count_over = True  # "go to the lab and then the kitchen, twice"
                frame.count_total = bool(total)
                frame.count_more = more
                if kind == "laps":
                    frame.tour = frame.tour or Tour(tokens[end - 1 - total] if end - 1 - total >= 0 else "lap")
                    if tokens[end : end + 1] == ["of"] and not any(pos > end for pos, _, _ in frame.places) \
                            and self._free(end, end + 1):
                        self._claim(end, end + 1)  # "three rounds of the west wing: A, then B"
                        frame.tour.name = self._name_at(end + 1)
            elif kind == "tries":
                frame.attempts = int(value)
                frame.count_more = more
            frame.bounded = frame.bounded or bounded
            self._claim(i, end)
            i = end

    # ------------------------------------------------------------------ places and things

    def _entities(self, frame: Frame, start: int) -> None:
        tokens = self.tokens
        i = start
        while i < len(tokens):
            if self.used[i]:
                i += 1
                continue
            mention = self.entities.mention(tokens, i)
            if mention is None or not self._free(mention.start, mention.end):
                i += 1
                continue
            self._claim(mention.start, mention.end)
            frame.mentions.append(mention)
            if isinstance(mention.entity, Place):
                frame.places.append((mention.start, self._preposition(tokens, mention.start), mention.entity))
            else:
                frame.things.append((mention.start, mention.entity))
            i = mention.end

    def _relative(self, frame: Frame, start: int) -> None:
        """"face every person *you come across*", "anyone *who shows up*": a whenever-condition."""
        tokens = self.tokens
        for i in range(start, len(tokens)):
            mention = self.entities.mention(tokens, i)
            if mention is None:
                continue
            thing = mention.entity
            if not isinstance(thing, Thing) or not (thing.kind == "class" or thing.said in ("whoever", "whomever")):
                continue
            as_they = tokens[mention.end : mention.end + 1] == ["as"]
            faced_plural = self._plural(thing) and not thing.quantifier and thing.said.split()[0] not in (
                "the", "those", "these", "my", "our", "your", "their", "both", "two") and any(
                (v := self.lx.verb_at(tokens, k)) is not None and v[0].role == "face" and k + v[1] == i
                for k in range(start, i))  # "greet visitors at the lab": each one that comes
            if not (thing.quantifier in ("every", "each", "any") or thing.said.split()[0] in (
                    "anyone", "anybody", "everyone", "everybody", "whoever", "whomever") or as_they or faced_plural):
                continue
            if any(self._at(tokens, k, self.ignore) == i - k for k in range(max(start, i - 6), i)):
                continue  # "ignore everyone": no one to react to
            j = mention.end
            if j < len(tokens) and tokens[j] in ("who", "that", "which"):
                j += 1
            elif tokens[j : j + 2] in (["as", "they"], ["as", "he"], ["as", "she"]) and self._at(tokens, j + 2, self.appear):
                j += 2  # "greet people as they arrive": each one, as they come
            k = 0
            if tokens[j : j + 1] == ["you"]:
                k = self._at(tokens, j + 1, self.see)
                if k:
                    k += 1
                    if tokens[j + k : j + k + 1] in (["across"], ["into"]):
                        k += 1
            else:
                k = self._at(tokens, j, self.appear)
            if k and self._free(j, j + k):
                self._claim(mention.end, j + k)
                frame.relative = Cond("seen", "whenever", thing, repeat=True, words=" ".join(tokens[mention.start:j + k]))
                return
            if thing.quantifier in ("every", "each") or thing.said.split()[0] in ("everyone", "everybody") \
                    or faced_plural:
                # "greet every visitor", "face each one": each one that comes
                frame.relative = Cond("seen", "whenever", thing, repeat=True, words=thing.said)
                return

    @staticmethod
    def _plural(thing: Thing) -> bool:
        """"visitors", "people", "folks": a class said in the plural (several, one after another)."""
        head = thing.said.split()[-1] if thing.said else ""
        return thing.kind == "class" and (head in ("people", "folks", "men", "women", "children", "kids", "staff")
                                          or head.endswith("s") and not head.endswith("ss") and len(head) > 3)

    def _objects(self, frame: Frame) -> None:
        """What a watching, facing or searching verb is done to: a thing of the contract, else refused
        ("wait for the delivery guy", "look for my keys"; "wait for the elevator" is no thing at all)."""
        tokens = self.tokens
        for verb in frame.verbs:
            if verb.sense.role not in ("watch", "face") and verb.sense.act != "search":
                continue
            j = verb.end
            while j < len(tokens) and (tokens[j] in DETERMINERS or tokens[j] in ("for", "at", "out")):
                j += 1
            if j >= len(tokens) or any(pos == j or pos < j < pos + 3 for pos, _ in frame.things):
                continue
            covering = next((m for m in frame.mentions if m.start <= j < m.end and isinstance(m.entity, Place)
                             and m.entity.kind == "waypoint"), None)
            if covering is not None and tokens[verb.end - 1] == "for":
                place = covering.entity
                raise Refusal(f"I can not wait for '{place.said}': this robot detects "
                              f"{', '.join(self.entities.classes)}")
            if not self.used[j] and tokens[j].isalpha() and tokens[j] not in self.known:
                frame.things.append((j, Thing("unknown", tokens[j], said=" ".join(tokens[verb.end : j + 1]))))
                self._claim(j, j + 1)

    def _either(self, frame: Frame) -> None:
        """"the kitchen or the lab": a choice the operator did not make."""
        tokens = self.tokens
        places = [m for m in frame.mentions if isinstance(m.entity, Place)]
        for a, b in zip(places, places[1:]):
            between = [t for t in tokens[a.end : b.start] if t not in ("the", ",")]
            if between in (["or"], ["or", "maybe"], ["or", "perhaps"], ["either"]):
                frame.flags.add("either")

    def _each_one(self, frame: Frame, start: int) -> None:
        """"face each one": each of the ones said before."""
        tokens = self.tokens
        for i in range(start, len(tokens) - 1):
            if tokens[i] in ("each", "every") and tokens[i + 1] == "one" and self._free(i, i + 2) \
                    and frame.relative is None:
                self._claim(i, i + 2)
                thing = Thing("pronoun", "person", quantifier=tokens[i], said=f"{tokens[i]} one")
                frame.things.append((i, thing))
                frame.relative = Cond("seen", "whenever", thing, repeat=True, words=thing.said)

    def _preposition(self, tokens: list[str], i: int) -> str:
        for phrase in self.prepositions:
            n = len(phrase)
            if i - n >= 0 and tuple(tokens[i - n : i]) == phrase:
                self._claim(i - n, i)
                return " ".join(phrase)
        if i >= 2 and tokens[i - 2] in ("from", "between") and tokens[i - 1] in ("here", "there"):
            return ""
        return ""

    # ------------------------------------------------------------------ tours, directions, the rest

    def _rest(self, frame: Frame, start: int) -> None:
        tokens = self.tokens
        for i in range(start, len(tokens)):
            if self.used[i]:
                continue
            word = tokens[i]
            if word in self.tour_nouns:
                mods: list[str] = []
                j = i - 1
                while j >= start and not self.used[j] and (tokens[j] in self.tour_modifiers or tokens[j] not in self.known
                                                           or tokens[j] not in self.function_words and tokens[j] not in
                                                           self.numbers and tokens[j] not in DETERMINERS) \
                        and tokens[j].isalpha():
                    mods.insert(0, tokens[j])
                    j -= 1
                self._claim(j + 1, i + 1)
                definition = j >= start and tokens[j] in self.definition_words and j == start
                if j >= start and tokens[j] in self.definition_words and not self.used[j]:
                    self._claim(j, j + 1)
                    definition = j == start or all(self.used[start:j])
                # "do 2 laps", "do a full sweep", "run four patrol rounds": the light verb in front
                k = j
                while k >= start and (self.used[k] or tokens[k] in DETERMINERS) and tokens[k] not in (
                        "do", "does", "doing", "make", "complete", "run"):
                    k -= 1
                if k >= start and tokens[k] in ("do", "does", "doing", "make", "complete", "run") \
                        and not self.used[k]:
                    self._claim(k, k + 1)
                    definition = False
                tour = frame.tour or Tour(word)
                tour.noun, tour.modifiers, tour.definition = word, mods, definition
                if i + 1 < len(tokens) and tokens[i + 1] == "of":
                    self._claim(i + 1, i + 2)
                    scope = next((p for pos, _, p in frame.places if pos >= i + 2), None)
                    if scope is not None:
                        tour.scope = scope
                    else:
                        tour.name = self._name_at(i + 2)  # "the usual round of the east wing"
                frame.tour = tour
                continue
            way = self._way_there(frame, i)
            if way:
                # "head east to the elevator", "go left to the kitchen": the way there, the place is the goal
                said = " ".join(tokens[i : i + way[0]])
                frame.notes.append(f"read '{said}' as the way to {way[1]}")
                self._claim(i, i + way[0])
                continue
            for phrase, direction in self.directions.items():
                if tuple(tokens[i : i + len(phrase)]) == phrase and self._free(i, i + len(phrase)):
                    frame.direction = direction
                    self._claim(i, i + len(phrase))
            for phrase, speed in self.speeds.items():
                if tuple(tokens[i : i + len(phrase)]) == phrase and self._free(i, i + len(phrase)):
                    frame.speed = speed
                    self._claim(i, i + len(phrase))
            if self.used[i]:
                continue
            if word in self.lx.words("forward_words"):
                frame.forward = True
                self._claim(i, i + 1)
            elif word in self.lx.words("backward_words"):
                frame.backward = True
                self._claim(i, i + 1)
            elif word == "first":
                if frame.places and frame.places[-1][0] < i and all(self.used[frame.places[-1][0]:i]):
                    frame.first_place = frame.places.pop()[2]
                frame.flags.add("first")
                self._claim(i, i + 1)
            elif word in self.lx.words("back_words"):
                nxt = next((k for k in range(i + 1, len(tokens)) if tokens[k] not in ("to", "at", "in", "over")
                            and tokens[k] not in self.compass and tokens[k] not in ("towards", "toward")), None)
                follows_place = nxt is not None and any(pos == nxt for pos, _, _ in frame.places)
                if not follows_place and self._reversing(frame):
                    frame.backward = True  # "roll back a bit", "drive back a metre": a distance, not a return
                elif not follows_place:
                    frame.places.append((i, "", Place("back", said="back")))
                    frame.places.sort(key=lambda p: p[0])
                self._claim(i, i + 1)
            elif word in ("again", "anyway", "instead", "there") and (frame.verbs or frame.places):
                self._claim(i, i + 1)

    def _name_at(self, i: int) -> str:
        """Unknown words that name something the map does not have ("the east wing"), claimed as a name."""
        tokens = self.tokens
        j = i
        while j < len(tokens) and tokens[j] in DETERMINERS and not self.used[j]:
            j += 1
        if self.entities.mention(tokens, i) is not None:
            return ""  # "three rounds of the lab and the kitchen": places, not a name
        k = j
        while k < len(tokens) and not self.used[k] and tokens[k].isalpha() and self.entities.mention(tokens, k) is None \
                and (tokens[k] in ("room", "rooms", "place", "area") and k > j or
                tokens[k] not in self.function_words or tokens[k] == "of" and k > j
                or tokens[k] in DETERMINERS and tokens[k - 1] == "of") \
                and not self._at(tokens, k, self.sorted_filler) and tokens[k] not in self.numbers \
                and tokens[k] not in self.units and not (tokens[k] not in self.function_words
                                                         and self.entities.is_thing_word(tokens[k])):
            k += 1
        while k > j and (tokens[k - 1] == "of" or tokens[k - 1] in DETERMINERS):
            k -= 1
        if k == j:
            return ""
        self._claim(i, k)
        if k < len(tokens) and tokens[k] in (":", "-", "--"):
            self.colon_after_name = True  # "... of the west wing: A, then B": the stops follow
        return " ".join(tokens[i:k])

    def _way_there(self, frame: Frame, i: int) -> tuple[int, str] | None:
        """A direction between a verb of driving and the place it drives to: (its length, the place)."""
        tokens = self.tokens
        length = 1 if tokens[i] in self.compass else 0
        if not length:
            length = next((len(p) for p in self.directions if tuple(tokens[i : i + len(p)]) == p
                           and self._free(i, i + len(p))), 0)
        lead = self.lead_start
        if not length or not (any(v.sense.role == "navigate" and v.end <= i and all(
                t in self.particles or t == "back" for t in tokens[v.end : i]) for v in frame.verbs) or not frame.verbs
                and all(t in self.particles or t == "back" for t in tokens[lead:i])):
            return None  # right after the verb ("head *east* to ...", "then back east to ..."), not "the *north* entrance"
        j = i + length
        while j < len(tokens) and (tokens[j] in self.particles or tokens[j] in DETERMINERS or tokens[j] in (
                "to", "towards", "toward", "for", "into")):
            j += 1
        for pos, _, place in frame.places:
            if pos == j or pos < j and any(m.start == pos and m.end > j for m in frame.mentions):
                if place.kind == "waypoint":
                    return length, place.name
        return None

    @staticmethod
    def _reversing(frame: Frame) -> bool:
        """A verb of motion, "back" and a distance with no place: driving backwards that far."""
        return frame.metres is not None and not frame.metres_prep and not frame.places and any(
            v.sense.role == "navigate" for v in frame.verbs) and frame.seconds_prep == ""

    def _route_object(self, frame: Frame) -> None:
        """"run *the length of the corridor* three times (each lap = ...)": a route named by the words after
        a verb of driving, when nothing there names a waypoint."""
        if frame.tour is not None or len(frame.verbs) != 1:
            return
        verb = frame.verbs[0]
        if verb.sense.role != "navigate" or verb.sense.act in ("return", "finish") or verb.end >= len(self.tokens):
            return
        tokens = self.tokens
        if tokens[verb.end] not in DETERMINERS or self.used[verb.end]:
            return
        colon = next((k for k in range(verb.end, len(tokens)) if tokens[k] in (":", "-", "--")), None)
        if frame.places and (colon is None or any(pos < colon for pos, _, _ in frame.places)):
            return  # the words after the verb are a place's own
        name = self._name_at(verb.end)
        if name and (colon is None or verb.end + len(name.split()) == colon):
            frame.route_name = name  # "patrol the north wing: A, then B": the name of the stops that follow

    def _light_verb(self, frame: Frame, start: int) -> None:
        """"do 2 laps", "do a full sweep", "make three rounds": the verb of a tour noun."""
        if frame.tour is None:
            return
        for i in range(start, len(self.tokens)):
            if not self.used[i] and self.tokens[i] in ("do", "does", "doing", "make", "complete", "run", "go"):
                self._claim(i, i + 1)
                return
            if not self.used[i] and self.tokens[i] not in DETERMINERS:
                return

    def _fillers(self, start: int) -> None:
        tokens = self.tokens
        fillers = self.sorted_filler
        i = start
        while i < len(tokens):
            if not self.used[i]:
                k = self._at(tokens, i, fillers)
                if k and self._free(i, i + k):
                    self._claim(i, i + k)
                    i += k
                    continue
            i += 1

    # ------------------------------------------------------------------ coverage

    def _coverage(self, frame: Frame, start: int) -> None:
        """Refuse a left-over word that carries meaning, quoting it."""
        tokens = self.tokens
        left = [i for i in range(start, len(tokens)) if not self.used[i] and tokens[i] not in ",:-->()"]
        for i in left:
            word = tokens[i]
            if word in NEGATIONS:
                raise Refusal(f"I did not understand '{_quote(tokens, i, 4)}'")
            if word in self.numbers and word not in ("a", "an", "one", "single") or _is_number(word):
                raise Refusal(f"I did not understand '{_quote(tokens, max(start, i - 1), 4)}'")
            if word in self.units and word not in ("s", "m", "go", "time", "run", "pass", "trip", "patrol",
                                                   "sweep", "round", "loop", "lap", "try", "shot", "cycle"):
                raise Refusal(f"I did not understand '{_quote(tokens, max(start, i - 2), 4)}'")
            if word in CONDITION_WORDS:
                raise Refusal(f"I did not understand '{_quote(tokens, i, 5)}'")
            if word in self.partial:
                raise Refusal(f"I did not understand '{_quote(tokens, max(start, i - 1), 4)}': this robot drives to "
                              f"waypoints, not part of the way")
            if word in self.compass:  # "spin north", "drive east for a bit": no skill takes a heading
                raise Refusal(f"I did not understand '{_quote(tokens, max(start, i - 1), 4)}': this robot drives "
                              f"to waypoints, not in a compass direction")
            if word.isalpha() and word not in self.function_words and (
                    self.entities.is_place_word(word) or self.entities.is_thing_word(word)):
                raise Refusal(f"I did not understand '{_quote(tokens, max(start, i - 1), 4)}'")  # "the east side"
        # a word between a determiner and a place that the place's name does not have: "the *side* entrance"
        # is not the entrance the map names
        for i in left:
            if i > start and tokens[i - 1] in DETERMINERS and tokens[i].isalpha() and tokens[i] not in self.function_words \
                    and tokens[i] not in self.place_modifiers and any(
                        m.start == i + 1 and isinstance(m.entity, Place) for m in frame.mentions):
                mention = next(m for m in frame.mentions if m.start == i + 1)
                raise Refusal(f"I did not understand '{' '.join(tokens[i - 1 : mention.end])}': this robot's map has "
                              f"{', '.join(self.entities.waypoints)}")
        # an unknown word where a destination should be: "drive to the cafeteria"
        for i in left:
            if i > start and (self._after_place_preposition(tokens, i) or self._in_place_position(frame, i)) \
                    and tokens[i] not in self.known \
                    and tokens[i].isalpha() and not self.entities.is_place_word(tokens[i]):
                words = [tokens[i]]
                k = i + 1
                while k < len(tokens) and not self.used[k] and tokens[k] not in self.known and tokens[k].isalpha():
                    words.append(tokens[k])
                    k += 1
                raise Refusal(f"'{' '.join(words)}' is not a waypoint of this robot's map; it knows "
                              f"{', '.join(self.entities.waypoints)}")
        # an unknown word in command position: "wheel the chair into the kitchen", "then leave"
        head = next((i for i in range(start, len(tokens)) if tokens[i] not in ",:-" and (
            self.used[i] or tokens[i] not in self.function_words or tokens[i] in self.lx.first_verb_words)), None)
        if head is not None and not self.used[head] and tokens[head].isalpha():
            role = self.missing_roles.get(tokens[head])
            if role is not None:  # "spin around" to a robot that cannot turn in place
                raise Refusal(f"this robot has no skill to {ROLE_WORDS[role]} ('{tokens[head]}')")
            raise Refusal(f"I did not understand '{_quote(tokens, head, 4)}'")

    def _in_place_position(self, frame: Frame, i: int) -> bool:
        """Where a waypoint is named: right after a verb of driving ("visit *the supply room*") or in a list of
        places ("the lab, *the server room* and the kitchen")."""
        tokens = self.tokens
        j = i - 1
        while j >= 0 and tokens[j] in DETERMINERS and not self.used[j]:
            j -= 1
        if j < 0:
            return False
        if any(v.sense.role == "navigate" and v.end - 1 == j for v in frame.verbs):
            return True
        return tokens[j] in (",", "and", "then", "or") and bool(frame.destinations) and j >= 1 and any(
            m.end == j and isinstance(m.entity, Place) for m in frame.mentions)

    def _after_place_preposition(self, tokens: list[str], i: int) -> bool:
        j = i - 1
        while j >= 0 and tokens[j] in DETERMINERS and not self.used[j]:
            j -= 1
        if j < 0:
            return False
        return tokens[j] in ("to", "at", "by", "near", "into", "toward", "towards", "past", "via", "beside",
                             "outside", "inside", "onto") and (j == 0 or tokens[j - 1] not in ("up", "how", "want",
                                                                                                "like", "need", "have",
                                                                                                "going", "used"))


def _inflected(phrases: list[str]) -> list[Phrase]:
    """Predicates in every person and tense of their verb: "shows up" -> "show up", "showed up"."""
    out: set[Phrase] = set()
    for phrase in phrases:
        words = tuple(phrase.split())
        out.add(words)
        head = words[0]
        bases = {head}
        if head in ("is", "are"):
            bases = {"is", "are", "be", "was", "were"}
        elif head.endswith("es") and len(head) > 3:
            bases |= {head[:-2], head[:-1]}
        elif head.endswith("s") and len(head) > 2:
            bases.add(head[:-1])
        for base in bases:
            for form in forms(base) | {base}:
                out.add((form, *words[1:]))
    return sorted(out, key=len, reverse=True)


def _otherwise(lead: str) -> bool:
    spellings = language()["connectives"]["otherwise"]
    return lead in spellings or any(lead.endswith(s) for s in ("otherwise", "else"))


def _quote(tokens: list[str], i: int, n: int) -> str:
    return " ".join(t for t in tokens[i : i + n] if t not in ",:;")


def _is_number(word: str) -> bool:
    try:
        float(word)
        return True
    except ValueError:
        return False


__all__ = ["ClauseReader", "Cond", "Frame", "Span", "Tour", "Verb", "forms"]
