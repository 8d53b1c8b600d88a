"""Grounded clauses -> a plan: what the robot does, in order, with its fallbacks.

The planner reads clauses in the order things should happen (``order_clauses`` moves "..., but only
after you have found it" in front and "Before returning, ..." behind) and keeps a little state — what
the robot holds, where it is, where things are believed to be, where the operator is — so that
"pick it up" after "search the pantry for bread" becomes one detect-gated search, "return to dining"
after a pick becomes a delivery, and "if not found, ..." becomes the fallback of the errand before it.

Plan items are plain data; ``compose.py`` turns them into a behavior tree.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from console.agent.offline.english import TOWARD_SPEAKER
from console.agent.offline.grounding import Grounder
from console.agent.offline.lexicon import Lexicon
from console.agent.offline.parse import Clause, Mention, Refusal
from console.agent.offline.robot_state import RobotState


@dataclass
class Goto:
    place: str
    back: bool = False
    """Coming back ("return to dining"): go there even if the errand before failed."""


@dataclass
class Search:
    """Find a thing at the first of the candidate places where it is; pick it there if ``pick``."""

    thing: str | None
    candidates: list[str]
    open_at: list[str] = field(default_factory=list)
    pick: bool = False
    guessed: bool = False
    """The operator did not say where: every place that can hold objects is searched."""


@dataclass
class Deliver:
    """After a pick: put the thing down at ``dest`` (place), carry it there (return), put it
    down where the robot stands (here), or nothing (none: a delivery the operator then forbade)."""

    mode: str
    dest: str | None = None
    finish: bool = False
    """Go to ``dest`` even if the thing was not found."""


@dataclass
class Door:
    place: str
    action: str
    """The role: open or close."""


@dataclass
class Branch:
    """Try ``primary``; if it fails, run ``fallback`` (a selector)."""

    primary: list[Item]
    fallback: list[Item] = field(default_factory=list)


@dataclass
class Always:
    """Run ``primary``, then ``after`` — and ``after`` also when ``primary`` failed."""

    primary: list[Item]
    after: list[Item] = field(default_factory=list)


@dataclass
class Unnamed:
    """Objects the command did not name ("two things from the pantry", "everything in the fridge
    but the butter"): each category of the world is tried at the places in turn; ``count`` of them
    (None: every category) are delivered. Expanded into searches when the plan is finished, so
    that "leave the soda where it is" said later still counts."""

    count: int | None
    sources: list[str]
    deliver: Deliver | None
    """None: picked and held for a later clause ("grab any one thing, and leave it on the desk")."""
    exclude: set[str] = field(default_factory=set)
    text: str = ""


@dataclass
class Repeat:
    """The trip of ``body`` made ``count`` times ("patrol the kitchen and the office three times")."""

    body: list[Item]
    count: int


Item = Goto | Search | Deliver | Door | Branch | Always | Unnamed | Repeat

GROUP_TAGS = frozenset({"then", "if", "unless", "otherwise", "always", "if_needed", "after", "before"})


# ---------------------------------------------------------------------------- ordering


def order_clauses(clauses: list[Clause]) -> list[Clause]:
    """Clauses in the order their actions happen.

    - an "after ..." group that ends its sentence goes to the front of the sentence
      ("return to dining, but only after you have picked it up");
    - a "before ..." group that opens its sentence goes behind the rest of it;
    - a clause saying "first" that is not first goes to the front of its sentence (or of the
      sentence before, when it stands alone: "Grab the soda. Open the fridge first.").
    """
    sentences: list[list[Clause]] = []
    for clause in clauses:
        if not sentences or sentences[-1][0].sentence != clause.sentence:
            sentences.append([])
        sentences[-1].append(clause)
    for s in sentences:
        _move_after_group(s)
        _move_if_group(s)
        _move_if_before_else(s)
        _move_before_group(s)
    out: list[list[Clause]] = []
    for s in sentences:
        firsts: list[Clause] = []
        for k in range(1, len(s)):
            if s[k].first and s[k] not in firsts:
                firsts += s[k:_group_end(s, k)]  # "but first swing by the kitchen and grab a snack": both
        if firsts:
            rest = [c for c in s if c not in firsts]
            s[:] = firsts + rest
        lead = next((k for k, c in enumerate(s) if c.role != "noop"), 0)  # (after an "Oh," said first)
        if s[lead].first and out and all(c.role == "noop" for c in s[_group_end(s, lead):]):
            out.insert(len(out) - 1, s)  # ("But before that, take the soda out and leave it in the pantry": both)
        else:
            out.append(s)
    return [c for s in out for c in s]


def _group_end(s: list[Clause], start: int) -> int:
    """End (exclusive) of the group starting at ``start``: it runs over clauses joined by plain
    "and" and stops at a comma-joined clause or another connective."""
    end = start + 1
    while end < len(s) and s[end].markers and s[end].markers <= {"and"}:
        end += 1
    return end


def _move_after_group(s: list[Clause]) -> None:
    for i in range(1, len(s)):
        if "after" in s[i].markers and _group_end(s, i) == len(s):
            s[:] = s[i:] + s[:i]
            return


def _move_if_group(s: list[Clause]) -> None:
    """"Put the snacks on the table only if you find them in the pantry": a condition that ends
    its sentence gates the clause before it, so it goes in front (an else-condition — "if there
    is none" — stays where it is: it is the fallback of what precedes it)."""
    if len(s) < 2 or s[0].markers & {"if", "unless", "otherwise", "if_needed", "if_so"}:
        return
    for i in range(1, len(s)):
        c = s[i]
        if c.markers & {"if"} and not c.absence and not c.negated and not c.markers & {"otherwise", "if_needed"} \
                and c.role in ("detect", "belief") and _group_end(s, i) == len(s):
            s[:] = s[i:] + s[:i]
            return


def _move_if_before_else(s: list[Clause]) -> None:
    """"Take the soda to the table if there is one in the fridge, or else the butter": the
    condition goes in front of what it gates; the else-clause stays behind."""
    if len(s) < 3 or s[0].markers & {"if", "unless", "otherwise", "if_needed", "if_so"}:
        return
    for i in range(1, len(s) - 1):
        c = s[i]
        if c.markers & {"if"} and not c.absence and not c.negated and c.role in ("detect", "belief") \
                and not c.markers & {"otherwise", "if_needed"} \
                and all("otherwise" in later.markers or later.inherited for later in s[i + 1 :]):
            s[:] = [c, *s[:i], *s[i + 1 :]]
            return


def _move_before_group(s: list[Clause]) -> None:
    if s and "before" in s[0].markers:
        end = _group_end(s, 0)
        if end < len(s):
            s[:] = s[end:] + s[:end]


# ---------------------------------------------------------------------------- planner


ANYWHERE = "*"
"""An untouchable thing's place when the command forbids touching it anywhere."""
UNKNOWN = "?"
"""What the robot holds after a branch whose two sides end differently: something, or nothing."""


@dataclass
class _State:
    """What the planner knows of the robot at the current point of the plan."""

    holding: str | None = None
    """The thing in the gripper, None for nothing, UNKNOWN after a branch."""
    here: str | None = None
    """Where the robot stands, None when it depends on which candidate had the thing."""


class Planner:
    """Builds plan items from ordered clauses; raises Refusal for what the robot cannot do."""

    def __init__(self, lexicon: Lexicon, grounder: Grounder, notes: list[str], start: str | None = None,
                 robot: RobotState | None = None) -> None:
        self.lex = lexicon
        self.start = start
        """Where the robot stands as the command is given ("where you started", "back here")."""
        self.robot = robot or RobotState()
        """The robot's state as the command is given: where objects were last seen is a hint."""
        self.g = grounder
        self.vocab = grounder.vocab
        self.notes = notes
        self.items: list[Item] = []
        self.target: list[Item] = self.items
        self.state = _State(self.robot.holding)  # what the robot holds when the command is given
        self.beliefs: dict[str, list[str]] = {}
        self.operator_at: str | None = None
        self.forbidden: set[str] = set()
        self.end_empty = False
        self.branch: Branch | None = None
        self.branch_parent: list[Item] | None = None
        self.branch_mode = ""
        self.branch_state = _State()
        self.primary_state = _State()
        self.last_search: Search | None = None
        self.search_before_clause: Search | None = None
        """The last search when the clause being planned began: a search after it is that clause's."""
        self.clauses: list[Clause] = []
        self.last_pick_source: str | None = None
        self.last_thing: str | None = None
        self.sentence = -1
        self.pending_negative = False
        self.pending: list[Search] = []
        self.closed: set[str] = set()
        self.swaps: list[tuple[list[str], str]] = []
        """Swaps whose places the command did not give: later clauses must deliver both things."""
        self.avoid: set[str] = set()
        self.holding_unnamed = False
        self.pending_unnamed: Unnamed | None = None
        """The gripper holds whatever an unnamed pick ("any one thing") found."""
        self.origins: dict[str, str | None] = {}
        self.taken_from: dict[str, set[str]] = {}
        """Category -> the places the command named to take it from ("the waste from the desk")."""
        """Thing -> where it was first picked (None: one of several places searched)."""
        self.delivered: dict[str, str] = {}
        """Thing -> the place this plan puts it down at."""
        self.untouchable: dict[str, set[str]] = {}
        """Thing -> places it must not be taken from (ANYWHERE: not at all)."""
        self.spawn_locations = _spawn_locations(self.vocab.spawn_parents, self.vocab.locations)

    # ------------------------------------------------------------------ driver

    def plan(self, clauses: list[Clause]) -> list[Item]:
        self.clauses = clauses
        for clause in clauses:  # where the operator is holds for the whole command
            if clause.role == "operator_at":
                self._role_operator_at(clause)
            self._operator_in(clause)
        repeat_from: tuple[int, int] | None = None  # (where the repeated clauses' items start, how many times)
        for clause in clauses:
            if clause.sentence != self.sentence:
                self._new_sentence(clause)
            if repeat_from is not None and clause.repeats != repeat_from[1]:
                self._repeat(*repeat_from)
                repeat_from = None
            if clause.repeats and repeat_from is None and self.branch is None:
                repeat_from = (len(self.items), clause.repeats)
            self._clause(clause)
        if repeat_from is not None:
            self._repeat(*repeat_from)
        self._close_branch()
        self._finish()
        if not self.items:
            raise Refusal("I found nothing for the robot to do in that command")
        return self.items

    def _repeat(self, start: int, count: int) -> None:
        """The items planned since ``start`` made ``count`` times: only trips (a thing put down is not
        where the next round would look for it)."""
        body = self.items[start:]
        if not body:
            return
        if not all(isinstance(i, Goto) for i in body):
            raise Refusal(f"I can make a trip several times, not an errand that moves things ({count} times)")
        self.items[start:] = [Repeat(body, count)]

    def _new_sentence(self, clause: Clause) -> None:
        self.sentence = clause.sentence
        if self.branch is None:
            return
        negative = bool(clause.markers & {"otherwise", "if_needed", "unless"}) or (
            "if" in clause.markers and clause.absence)
        if self.branch_mode == "fallback" and self.branch.fallback:
            self._close_branch()
        elif self.branch_mode == "primary" and not negative and not _confirms(clause):
            self._close_branch()

    def _clause(self, c: Clause) -> None:
        self.search_before_clause = self.last_search
        self._operator_in(c)
        vague = [m for m in c.direct if m.kind == "any"]
        if vague and c.role == "belief" and c.markers & {"if", "unless", "while"}:
            raise Refusal(f"I can not make the command depend on whether there is '{vague[0].text}' somewhere "
                          f"('{c.text}'): name the object to look for")
        if vague and not c.negated and (c.role in ("pick", "place") or c.verb is not None and c.verb.transfer):
            self._unnamed(c, vague[0])
            return
        if "always" in c.markers:
            self._open_always()
        negative = bool(c.markers & {"otherwise", "if_needed"}) or (
            bool(c.markers & {"if", "unless"}) and (c.absence != ("unless" in c.markers)))
        if self.pending_negative and not negative and c.role not in ("noop", "empty"):
            negative, self.pending_negative = True, False
        if c.empty_handed and not negative:
            self.end_empty = True  # (in a fallback after a failed search the gripper is empty anyway)
        if negative:
            if self._negative(c):
                return
        elif "if" in c.markers and c.role in ("belief", "detect"):
            self._condition(c)
            return
        handler = getattr(self, f"_role_{c.role}", None)
        if handler is None:
            raise Refusal(f"I do not know how to do '{c.text}'")
        handler(c)

    # ------------------------------------------------------------------ control flow

    def _negative(self, c: Clause) -> bool:
        """"if not found", "otherwise", "only if needed": a clause that only names more places
        extends the last search (a selector over more candidates); anything else is the fallback
        of the errand before it. A marker with no content of its own ("if it is not there,")
        leaves the decision to the next clause. True if the clause was consumed."""
        named = [m for m in c.mentions("", "at", "from", "to") if m.kind in ("place", "everywhere") and not m.pronoun]
        places = self._places(named, c) if c.role == "navigate" else self._sources(named, c)
        things = self._things([m for m in c.mentions("", "for") if not m.pronoun])
        s = self.last_search
        believed = self.last_thing if self.last_thing in self.beliefs else None
        if s is None and believed is not None and places and not things and c.role in ("detect", "navigate") \
                and not (c.verb is not None and c.verb.back):
            self.beliefs[believed] = [*self.beliefs[believed], *(p for p in places if p not in self.beliefs[believed])]
            self.notes.append(f"if the {believed} is not at the first place, the robot looks at {', '.join(places)}")
            return True  # "The soda should be in the fridge, but if it isn't, check the pantry."
        if s is not None and places and not things and c.role in ("belief", "detect") and s.guessed:
            self._narrow(s, places)  # "Look for the bread. If it is not in the pantry, ..."
            self.pending_negative = True
            return True
        if not places and not things and c.role in ("noop", "belief", "detect", "empty"):
            self.pending_negative = True
            return True
        if s is not None and not places and c.role == "belief" and things == [s.thing]:
            self.pending_negative = True  # "fetch soda. If no soda, ...": if that search fails
            return True
        if s is not None and places and self._extends_search(c, s, places, things):
            self._extend(s, places, things[0] if things else None)
            if c.role == "pick" and not s.pick:
                self._role_pick(c)
            return True
        if c.role == "belief" and things and (places or s is None):  # "if there is no soda in X", "if the soda is gone"
            self._start_branch(Search(things[0], places or self._default_places(things[0])), mode="fallback")
            return True
        if s is None and c.role in ("detect", "pick") and things and "if" in c.markers:
            # "if you can't find the soda in the fridge, ...": that search, and what follows if it fails
            self._start_branch(Search(things[0], places or self._default_places(things[0]), pick=c.role == "pick"),
                               mode="fallback")
            return True
        self._open_fallback()
        return False

    def _extends_search(self, c: Clause, s: Search, places: list[str], things: list[str]) -> bool:
        """Whether a fallback clause just names more places to search for the same thing: "try the
        fridge", "then in the fridge", "go to the desk" (a searchable place, not "go back to X")."""
        if c.role == "belief" or (things and s.thing not in (None, things[0])):
            return False
        if c.role in ("detect", "pick") or (c.inherited and c.role != "navigate"):
            return True
        spots = set(self.vocab.spawns) | set(self.spawn_locations)
        return (c.role == "navigate" and not s.pick and not things and not c.back
                and c.verb is not None and not c.verb.back and set(places) <= spots)

    def _narrow(self, s: Search, places: list[str]) -> None:
        """A guessed search-everywhere becomes a search of the places the operator names."""
        s.candidates[:] = places
        s.guessed = False
        self._forget_guess(s.thing)

    def _forget_guess(self, thing: str | None) -> None:
        prefix = f"you did not say where to find the {thing},"
        self.notes[:] = [n for n in self.notes if not n.startswith(prefix)]

    def _extend(self, s: Search, places: list[str], thing: str | None) -> None:
        for p in places:
            if p not in s.candidates:
                s.candidates.append(p)
        if thing is not None and s.thing is None:
            s.thing = thing
        s.guessed = False
        self.state.here = None

    def _condition(self, c: Clause) -> None:
        """"if there is soda in the pantry": a search that gates what follows; "if found" alone
        adds nothing (the search before already gates the rest of the sequence)."""
        things = [m for m in c.mentions("", "for") if m.kind == "thing" and not m.pronoun]
        places = [m for m in c.mentions("at", "from", "to", "") if m.kind in ("place", "everywhere")
                  and not m.pronoun]
        if not things and not places:
            return
        thing = self._things(things)[0] if things else self.last_thing
        where = self._places(places, c) or self._default_places(thing)
        self._start_branch(Search(thing, where), mode="primary")

    def _start_branch(self, cond: Search, mode: str) -> None:
        self._close_branch()
        branch = Branch([cond])
        self.target.append(branch)
        self.branch, self.branch_parent = branch, self.target
        self.branch_state = _State(self.state.holding, self.state.here)
        self.last_search = cond
        self.last_thing = cond.thing
        if mode == "fallback":
            self.primary_state = _State(self.state.holding, None)
            self.target, self.branch_mode = branch.fallback, "fallback"
        else:
            self.target, self.branch_mode = branch.primary, "primary"
        self.state.here = cond.candidates[0] if len(cond.candidates) == 1 else None

    def _open_fallback(self) -> None:
        if self.branch is not None and self.branch_mode == "primary":
            self.primary_state = self.state
            self.state = _State(self.branch_state.holding, self.branch_state.here)
            self.target, self.branch_mode = self.branch.fallback, "fallback"
            return
        if self.branch is not None:
            return  # already collecting the fallback
        start = _last_errand_start(self.target)
        primary = self.target[start:]
        del self.target[start:]
        branch = Branch(primary)
        self.target.append(branch)
        self.branch, self.branch_parent, self.branch_mode = branch, self.target, "fallback"
        self.primary_state = self.state
        self.state = _State(None if _picks(primary) else self.state.holding, None)
        self.target = branch.fallback

    def _close_branch(self) -> None:
        if self.branch is None:
            return
        assert self.branch_parent is not None
        if self.branch_mode == "primary":
            fallback_state = self.branch_state
            primary_state = self.state
        else:
            fallback_state, primary_state = self.state, self.primary_state
        same = primary_state.holding == fallback_state.holding
        self.state = _State(primary_state.holding if same else UNKNOWN, None)
        self.target = self.branch_parent
        self.branch = self.branch_parent = None
        self.branch_mode = ""

    def _open_always(self) -> None:
        self._close_branch()
        primary = list(self.items)
        always = Always(primary)
        self.items[:] = [always]
        self.target = always.after
        self.state.here = None

    # ------------------------------------------------------------------ roles

    def _role_noop(self, c: Clause) -> None:
        return None

    def _role_hold(self, c: Clause) -> None:
        """"With the snacks from the pantry in hand, ...": get it first if not held yet."""
        things = self._things([m for m in c.direct if m.kind == "thing"])
        if things and self.state.holding != things[0]:
            self._acquire(things[0], self._sources(c.mentions("from", "at"), c))

    def _role_closed(self, c: Clause) -> None:
        """"The fridge is closed": open it before looking there (unless told not to open)."""
        for place in self._places(c.mentions("at"), c):
            self.closed.add(place)

    def _role_empty(self, c: Clause) -> None:
        self.end_empty = True

    def _role_operator_at(self, c: Clause) -> None:
        where = self._places(c.mentions("at"), c)
        if where:
            self.operator_at = where[0]

    def _role_belief(self, c: Clause) -> None:
        things = self._things([m for m in c.mentions("", "for") if m.kind == "thing"])
        places = self._sources([m for m in c.mentions("at", "from", "") if m.kind == "place"], c)  # a room: its furniture
        if not things or not places:
            return
        if c.absence:
            self.notes.append(f"noted that there is no {things[0]} at {', '.join(places)}")
            return
        for thing in things:
            if "or" in c.markers and thing in self.beliefs:  # "... in the pantry, or it's still in the fridge"
                places = [*self.beliefs[thing], *(p for p in places if p not in self.beliefs[thing])]
            self.beliefs[thing] = places
            self.last_thing = thing
            for item in _walk(self.items):  # "..., you will find it in the fridge"
                if isinstance(item, Search) and item.thing == thing and item.guessed:
                    self._narrow(item, places)

    def _operator_in(self, c: Clause) -> None:
        where = self._places(c.mentions("operator_at"), c)
        if where:
            self.operator_at = where[0]

    def _role_navigate(self, c: Clause) -> None:
        verb = c.verb
        assert verb is not None
        back = verb.back or c.back
        things = self._things([m for m in c.direct if m.kind == "thing"])
        dests = [m for m in c.mentions("", "to", "at") if m.kind != "thing"]
        if c.negated:  # "don't go into the dining room", "without going through the kitchen"
            self._forbid_places(self._places(dests + [m for m in c.mentions("via") if m.kind == "place"], c))
            return
        if things and verb.transfer and c.back and not dests and not c.recipient and things[0] in self.origins:
            dests = self._back_where_it_was(c, [m for m in c.direct if m.kind == "thing"], dests)
        if things and verb.transfer and (dests or c.recipient):
            sources = [m for m in c.mentions("from") if m.kind != "thing"]
            if not sources and c.mentions("to") and c.mentions("at"):  # "move the waste on the desk to the bin"
                sources = [m for m in c.mentions("at") if m.kind == "place"]
                dests = [m for m in dests if m not in sources]
            self._transfer(c, [m for m in c.direct if m.kind == "thing"], dests, sources)
            return
        for m in c.mentions("with"):  # "come back with the bread (from the pantry)"
            self._require_hold(self._things([m]), self._sources(c.mentions("from"), c), before_last=False)
        seek = [m for m in c.mentions("for") if m.kind == "thing"]
        via = self._places(c.mentions("via"), c)
        for place in via:
            self._goto(place, back=False)
        if seek:
            self._acquire(self._things(seek)[0], self._sources(dests, c))
            return
        if c.recipient or any(m.kind == "operator" for m in dests):
            self._operator_where_asked("comes back to")  # "come back to me"
            if self.operator_at is None:
                self.notes.append("you did not say where you are, so the robot stays where it is")
                return
            self._goto(self.operator_at, back=True)
            return
        places = self._places(dests, c)
        rooms = [n for m in dests if m.kind == "place" for n in m.names if n in self.vocab.rooms]
        if any(m.kind == "everywhere" for m in dests) and rooms:  # "go to all the places in the kitchen"
            places = self._spots_in(set(rooms))
        if not places:
            if c.mentions("with") or via:
                return
            if any(m.kind == "here" for m in dests) and self.start is None and not back:
                raise Refusal(f"I do not know where 'here' is in '{c.text}': the robot has not said where it "
                              "stands; name the place")
            if back and self.operator_at is not None:
                self._goto(self.operator_at, back=True)
            elif (back or any(m.kind == "here" for m in dests)) and self.start is not None:
                self._goto(self.start, back=True)
            elif back or any(m.kind == "here" for m in dests):
                raise Refusal(f"I do not know where to come back to in '{c.text}': the robot has not said where "
                              "it started, so name the place")
            return
        for place in places:
            self._goto(place, back=back)

    def _role_detect(self, c: Clause) -> None:
        things_m = [m for m in c.mentions("", "for") if m.kind == "thing"]
        place_m = [m for m in c.mentions("", "at", "from", "to") if m.kind in ("place", "everywhere", "here")]
        if c.negated:
            self._forbid_places(self._places(place_m, c))
            return
        things = self._things(things_m)
        thing = things[0] if things else None
        places = self._sources(place_m, c)
        self._exclude(c)
        s = self.last_search
        if s is not None and s.guessed and places and thing in (None, s.thing) and s in _walk(self.target):
            self._narrow(s, places)  # "fetch the butter, not from the fridge; try the table"
            return
        if (s is not None and self.target and self.target[-1] is s and not s.pick
                and (thing is None or s.thing is None or thing == s.thing)):
            if places:
                self._extend(s, places, thing)
                return
            if s.thing is None and thing is not None:  # "search the pantry ... for bread"
                s.thing = thing
                self.last_thing = thing
                return
        if thing is None and not places:
            return  # "... after you have found it": the pick that follows is detect-gated anyway
        if thing is None and len(places) > 1:  # "check every spot in the office": look at each in turn
            for place in places:
                self._emit_search(Search(None, [place]))
            return
        if thing is not None and len(things) > 1:
            raise Refusal("the robot looks for one object at a time: name one, or say what to do with each")
        if not places:
            places = self._default_places(thing)
        search = Search(thing, places, guessed=not place_m and thing not in self.beliefs
                        and not self._here_searchable())
        if search.guessed and thing is not None:
            self._note_guess(thing, places)
        self._emit_search(search)

    def _role_pick(self, c: Clause) -> None:
        if "while" in c.markers:
            self._require_hold(self._things([m for m in c.direct if m.kind == "thing"]))
            return
        if c.negated:
            self._forbid("pick", c)
            return
        thing_m = [m for m in c.direct if m.kind == "thing"]
        back_at = c.back and not c.mentions("to")  # "keep it with you back in the dining room"
        sources = [m for m in c.mentions("from", *(() if back_at else ("at",))) if m.kind != "thing"]
        sources += [m for m in c.direct if m.kind in ("place", "everywhere")]
        dests = [m for m in c.mentions("to", *(("at",) if back_at else ())) if m.kind != "thing"]
        dests += [m for m in c.direct if m.kind in ("here", "operator")]  # "bring it here"
        if c.recipient:
            dests.append(Mention("operator"))
        if c.back and not dests and thing_m and not sources and c.verb is not None and c.verb.transfer:
            dests = self._back_where_it_was(c, thing_m, dests)  # "move the butter to the desk, then move it back"
        if not dests and c.verb is not None and c.verb.transfer and thing_m:
            dests = self._primary_destination()  # "..., otherwise bring the snacks": to the same place
        self._exclude(c)
        if not dests and not sources and thing_m and all(m.pronoun for m in thing_m) and self.state.holding is None \
                and self._things(thing_m)[0] in self.delivered and (self.branch is None or self.branch_mode != "fallback"):
            thing = self._things(thing_m)[0]  # "..., if not, check the fridge and bring it from there"
            self.notes.append(f"read '{c.text}' as the errand already planned: the {thing} goes to "
                              f"{self.delivered[thing]}")
            return
        if not dests and thing_m and c.verb is not None and c.verb.text in TOWARD_SPEAKER and not self._put_later(c) \
                and not any(t in self.delivered for t in self._things(thing_m)):
            dests = [Mention("operator")]  # "bring the snacks": to the one who asked
        if not thing_m and self.state.holding == UNKNOWN and self._deliver_unnamed(dests):
            return  # "grab whatever is in the pantry, bring it to the table"
        if not thing_m:
            thing = self._implicit_thing(c)
            thing_m = [Mention("thing", [thing])]
        self._each_place(thing_m, sources)
        if dests or len(thing_m) > 1 or any(m.quantifier or m.plural for m in thing_m):
            self._transfer(c, thing_m, dests, sources)
            return
        thing = self._things(thing_m)[0]
        if self.state.holding != thing:
            self._acquire(thing, self._sources(sources, c))

    def _each_place(self, thing_m: list[Mention], sources: list[Mention]) -> None:
        """"Collect the waste from the desk and the bin": a kind of thing taken from two places joined by
        "and" (not "or") is the one at each of them."""
        places = [m for m in sources if m.kind == "place"]
        if len(places) < 2 or any(m.alternatives for m in places):
            return
        for m in thing_m:
            if m.kind == "thing" and not m.pronoun and not m.quantifier and len(m.names) == 1 \
                    and len(self.g.instances(m.names[0])) > 1:
                m.quantifier = True
                self.notes.append(f"'{m.text}' from {' and '.join(n for p in places for n in p.names)}: "
                                  f"the {m.names[0]} at each")

    def _put_later(self, c: Clause) -> bool:
        """Whether a later clause of the command says where things go ("bring the soda from the fridge,
        then put it on the desk")."""
        later = self.clauses[self.clauses.index(c) + 1 :] if c in self.clauses else []
        return any(k.role == "place" or k.mentions("to") or k.recipient or k.desire for k in later)

    def _back_where_it_was(self, c: Clause, thing_m: list[Mention], dests: list[Mention]) -> list[Mention]:
        """Destinations with "back" and "where it was" read: a thing this command already moved goes
        back to where it was before ("take the bread to the table, then put/move/take it back")."""
        moved = (self._things(thing_m) or [self.state.holding or self.last_thing])[0]
        if c.back and not dests and moved is not None and moved in self.origins and self.state.holding != moved:
            dests = [Mention("origin", text="back")]
        if any(m.kind == "origin" for m in dests) and any(m.kind == "place" for m in dests):
            dests = [m for m in dests if m.kind == "place"]  # "put it back where it belongs, in the fridge"
        if not any(m.kind == "origin" for m in dests):
            return dests
        thing = moved  # "put it back where you found it", "put it back"
        origin = self.origins.get(thing) if thing else None
        seen = self.robot.places_of(thing, self.vocab.spawn_parents) if thing and origin is None else []
        if origin is None and len(seen) == 1:
            origin = seen[0]  # searched for in several places: where the robot saw it before the command
            self.notes.append(f"'{c.text}': back to {origin}, where the robot last saw the {thing}")
        if origin is None:
            raise Refusal(f"I do not know where the {thing or 'thing'} was before ('{c.text}'): name the place")
        return [Mention("place", [origin], text="where it was")]

    def _role_place(self, c: Clause) -> None:
        if c.negated:
            where = self._places([m for m in c.mentions("to", "at") if m.kind == "place" and not m.pronoun], c)
            if where:  # "don't put it on the table": not there; putting it down elsewhere is still asked
                self._forbid_places(where)
                return
            self._forbid("place", c)
            return
        thing_m = [m for m in c.direct if m.kind == "thing"]
        dests = [m for m in c.mentions("to", "at") if m.kind != "thing"]
        dests += [m for m in c.direct if m.kind in ("here", "operator")]
        dests = self._back_where_it_was(c, thing_m, dests)
        sources = [m for m in c.mentions("from") if m.kind != "thing"]
        if not sources and any(m.kind == "place" for m in c.mentions("to")) and c.mentions("at") and thing_m:
            # "put the waste in the bin into the dumpster"
            sources = [m for m in c.mentions("at") if m.kind == "place"]
            dests = [m for m in dests if m not in sources]
        if (c.recipient or c.desire) and not dests:
            dests.append(Mention("operator"))  # "give me the soda", "I'd like a soda"
        if len(thing_m) > 1 or sum(len(m.names) for m in thing_m) > 1 or any(m.quantifier for m in thing_m) or (
                self.pending and any(m.pronoun for m in thing_m)):
            self._transfer(c, thing_m, dests, sources)  # (one mention may name two: "put them both on the desk")
            return
        thing = self._things(thing_m)[0] if thing_m else self.state.holding or self.last_thing
        if c.verb is not None and c.verb.text == "leave" and thing not in (self.state.holding, None) and (
                not dests or all(m.pronoun or m.kind == "here" for m in dests)):
            self.notes.append(f"leaving the {thing} alone")  # "but leave the snacks there"
            return
        if thing == UNKNOWN and self._deliver_unnamed(dests):
            return
        last = self.target[-1] if self.target else None
        if thing == UNKNOWN and dests and isinstance(last, Branch) and _picks([last]):
            self.notes.append("the robot puts down whichever of the alternatives it got")
            self._deliver("one it got", dests[0], c, placing=True)  # "fetch soda; if none, snacks. Deliver to desk."
            self.state.holding = None
            return
        if thing is None or thing == UNKNOWN:
            raise Refusal(f"I do not know what to put down in '{c.text}': name the object")
        if self.state.holding != thing and thing in self.delivered and dests \
                and self.delivered[thing] in self._places(dests[:1], c):
            self.notes.append(f"'{c.text}': the {thing} is at {self.delivered[thing]} already")
            return  # "carry the loaf over to the charger and set it down there"
        if self.state.holding != thing:
            self._acquire(thing, self._sources(sources, c), dest=dests[0] if dests else None)
        if dests:
            self._deliver(thing, dests[0], c, placing=True)
        elif c.back and self.last_pick_source is not None:
            self._deliver(thing, Mention("place", [self.last_pick_source]), c, placing=True)
        else:
            self._place_here(thing)

    def _role_swap(self, c: Clause) -> None:
        """"Swap the butter and the snacks": each goes where the other is. Where each one is comes
        from the command (its own phrase, what was said of it, or the one place the clause names);
        when that is not said, the swap must be spelled out by later clauses ("the bread goes in the
        fridge and the butter in the pantry"), else it is refused at the end."""
        mentions = [m for m in c.mentions("", "with") if m.kind == "thing"]
        things = list(dict.fromkeys(n for m in mentions for n in m.names))
        if not things:  # "Could you swap two things round for me? The bread should live in the fridge and ..."
            self.notes.append(f"read '{c.text}' as what the rest of the command spells out")
            return
        if len(things) != 2:
            raise Refusal(f"a swap needs two things, '{c.text}' names {len(things)}")
        named = self._sources([m for m in c.mentions("at", "from") if m.kind == "place"], c)
        where: dict[str, str] = {}
        for m in mentions:
            for name in m.names:
                known = m.scope or self.beliefs.get(name, [])
                if not known:
                    known = self.robot.places_of(name, self.vocab.spawn_parents)
                    if len(known) == 1:
                        self.notes.append(f"the robot last saw the {name} at {known[0]}")
                if len(known) == 1:
                    where[name] = known[0]
        missing = [t for t in things if t not in where]
        if len(missing) == 1 and len(named) == 1 and named[0] not in where.values():
            where[missing[0]] = named[0]  # "swap it with the snacks in the pantry"
        if len(where) < 2:
            self.swaps.append((things, c.text))
            return
        a, b = things
        if self._inside({where[a]}) & self._inside({where[b]}):
            raise Refusal(f"the {a} and the {b} are both at {where[a]}: swapping them would change nothing "
                          f"('{c.text}'); say where each should go")
        for thing, home, there in ((a, where[a], where[b]), (b, where[b], where[a])):
            self._acquire(thing, [home])
            self._deliver(thing, Mention("place", [there]), c, placing=True)

    def _role_open(self, c: Clause) -> None:
        self._door(c, "open")

    def _role_close(self, c: Clause) -> None:
        self._door(c, "close")

    def _door(self, c: Clause, action: str) -> None:
        if c.negated:
            self._forbid(action, c)
            return
        places = self._places([m for m in c.mentions("", "at") if m.kind in ("place", "here")], c)
        if not places:
            place = self.state.here or (self.last_search.candidates[0] if self.last_search else None)
            if place is None:
                raise Refusal(f"I do not know what to {action} in '{c.text}': name the place")
            places = [place]
        openable = set(self.vocab.openable)
        for place in places:
            if openable and place not in openable and self.vocab.spawn_parents.get(place) not in openable:
                raise Refusal(f"{place} can not be {'opened' if action == 'open' else 'closed'}: this robot can "
                              f"{action} only {', '.join(sorted(openable))}")
            if self.state.holding is not None and action in self.lex.needs_empty_gripper:
                raise Refusal(f"the robot cannot {action} {place} while holding {self.state.holding}: "
                              f"{self.lex.skills[action]} needs an empty gripper")
            self.target.append(Door(place, action))
            self.state.here = place

    # ------------------------------------------------------------------ errands

    def _transfer(self, c: Clause, thing_m: list[Mention], dests: list[Mention],
                  sources: list[Mention] | None = None) -> None:
        """Fetch each named thing and deliver it; several things go one after another (the
        gripper holds one), alternatives ("the bread or the butter") become a fallback."""
        things: list[str] = []
        for m in thing_m:
            names = self._things([m])
            if m.quantifier:
                for name in names:
                    things.extend(self._instances(name, m))
            else:
                things.extend(names)
        things = list(dict.fromkeys(things))
        source_places = self._sources(sources or [], c)
        if any(m.pronoun for m in thing_m) and self._deliver_pending(c, dests):
            return  # "collect all the trash and put it in the bin"
        if not dests and len(things) > 1:
            if self.state.holding is not None:
                raise Refusal(f"the robot holds one object at a time: say where to put "
                              f"{self.state.holding} before it picks {things[0]}")
            self.pending += [self._search_for(t, source_places) for t in things]
            return
        if any(m.alternatives for m in thing_m) and len(things) > 1:
            branches = [self._errand_items(t, source_places, dests, c) for t in things[:2]]
            self.target.append(Branch(*branches))
            self.state = _State(UNKNOWN if any(_picks(b) and not _delivers(b) for b in branches) else None)
            return
        for thing in things:
            if self.state.holding == thing:
                if dests:
                    self._deliver(thing, dests[0], c, placing=c.role == "place")
                continue
            self._acquire(thing, source_places, dest=dests[0] if dests else None)
            if dests:
                self._deliver(thing, dests[0], c, placing=c.role == "place")

    def _instances(self, category: str, m: Mention) -> list[str]:
        """The objects "all the waste" / "two pieces of trash" means: the category's instances, less
        those the robot last saw where the command leaves them ("but not the one in the bin"),
        ``m.count`` of them when a number is given."""
        if category not in self.vocab.categories:
            return [category]
        instances = self.g.instances(category) or [category]
        if m.not_at:
            ruled = self._inside(set(m.not_at))
            instances = [i for i in instances if not set(self.robot.places_of(i, self.vocab.spawn_parents)) & ruled]
            if not instances:
                raise Refusal(f"'{m.text}' leaves no {category} to take")
        if m.count is not None:
            if m.count > len(instances):
                raise Refusal(f"the command asks for {m.count} {category} ('{m.text}'), but the world has "
                              f"{len(instances)}")
            instances = instances[: m.count]
        return instances

    def _errand_items(self, thing: str, sources: list[str], dests: list[Mention], c: Clause) -> list[Item]:
        """The items of one errand, built aside (for one branch of an alternative)."""
        saved_target, saved_state = self.target, _State(self.state.holding, self.state.here)
        self.target = []
        self._acquire(thing, sources, dest=dests[0] if dests else None)
        if dests:
            self._deliver(thing, dests[0], c, placing=c.role == "place")
        items, self.target, self.state = self.target, saved_target, saved_state
        return items

    def _acquire(self, thing: str, sources: list[str], dest: Mention | None = None) -> None:
        """Get ``thing`` into the gripper: reuse the search just made for it, search the places the
        operator named (or believes it is at, or where the robot just went), else search every
        place that can hold objects."""
        if "pick" not in self.lex.skills:
            raise Refusal("no skill for picking up objects")
        if self.state.holding not in (None, thing) and "pick" in self.lex.needs_empty_gripper:
            if self._defer(thing, sources):
                return
            if self._hand_over_at_a_spot():
                return self._acquire(thing, sources, dest)
            last = self.target[-1] if self.target else None
            if self.state.holding == UNKNOWN and isinstance(last, Branch) and any(
                    isinstance(i, Search) and i.pick and i.thing == thing for i in _walk([last])):
                self.notes.append(f"read '{thing}' as whichever of the alternatives the robot got")
                return  # "get a soda; if there is none, butter is fine. Bring whichever you get to me"
            holding = "something" if self.state.holding == UNKNOWN else self.state.holding
            raise Refusal(f"the robot holds one object at a time and would still hold {holding} "
                          f"when picking {thing}: say where to put the {holding} first")
        if sources:
            self.taken_from.setdefault(thing, set()).update(sources)
        s = self.last_search
        if (s is not None and self.target and self.target[-1] is s and not s.pick
                and s.thing in (None, thing) and (not sources or set(sources) <= set(s.candidates))):
            s.thing, s.pick = thing, True
            self._picked(s)
            return
        search = self._search_for(thing, sources, dest)
        self._emit_search(search)
        self._picked(search)

    def _search_for(self, thing: str, sources: list[str], dest: Mention | None = None) -> Search:
        """A search that picks ``thing``: where the operator said, else where it was said to be or
        where the robot just went, else every place that can hold objects (the destination last)."""
        if sources:
            return Search(thing, sources, pick=True)
        seen = self.robot.places_of(thing, self.vocab.spawn_parents)
        if self._here_searchable() and self.target and isinstance(self.target[-1], (Goto, Door)) \
                and (not seen or self.state.here in seen):
            # ("stop by the charger, then take the snacks": not there when the robot saw them elsewhere)
            return Search(thing, [self.state.here], pick=True)  # type: ignore[list-item]
        if thing in self.beliefs:
            return Search(thing, list(self.beliefs[thing]), pick=True)
        dest_place = dest.names[0] if dest is not None and dest.kind == "place" else None
        places = self._all_places(last=dest_place, thing=thing)
        self._note_guess(thing, places)
        return Search(thing, places, pick=True, guessed=True)

    def _defer(self, thing: str, sources: list[str]) -> bool:
        """"Pick up the bread and the butter (and bring them to the table)": the gripper holds one,
        so picks with no delivery yet wait until a later clause says where they go."""
        held = self.target[-1] if self.target else None
        if not (isinstance(held, Search) and held.pick and held.thing == self.state.holding):
            return False
        self.target.pop()
        self.pending += [held, self._search_for(thing, sources)]
        self.state.holding = None
        self.state.here = None
        return True

    def _hand_over_at_a_spot(self) -> bool:
        """"Bring me the snacks and a soda, I'm at the table": the held thing was carried to the
        operator's place; when that place has a surface, it is put down there, which frees the
        gripper for the next pick."""
        last = self.target[-1] if self.target else None
        spots = set(self.vocab.spawns) | set(self.spawn_locations)
        if not (isinstance(last, Deliver) and last.mode == "return" and last.dest in spots
                and last.dest == self.operator_at and "place" in self.lex.skills and "place" not in self.forbidden):
            return False
        self.notes.append(f"the robot puts the {self.state.holding} down at {last.dest}, where you are, "
                          "to have its gripper free for the next thing")
        last.mode = "place"
        self.state.holding = None
        return True

    def _deliver_pending(self, c: Clause, dests: list[Mention]) -> bool:
        """Deliver every deferred pick to ``dests`` ("bring *them* to the table"), one by one."""
        if not self.pending or not dests:
            return False
        pending, self.pending = self.pending, []
        for search in pending:
            self._emit_search(search)
            self._picked(search)
            self._deliver(search.thing or "it", dests[0], c, placing=c.role == "place")
        return True

    def _picked(self, s: Search) -> None:
        self.state.holding = s.thing
        self.last_thing = s.thing
        self.state.here = s.candidates[0] if len(s.candidates) == 1 else None
        self.last_pick_source = self.state.here
        if s.thing is not None:
            self.origins.setdefault(s.thing, self.state.here)  # where it was before the command moved it

    def _emit_search(self, search: Search) -> None:
        self.target.append(search)
        self.last_search = search
        if search.thing is not None:
            self.last_thing = search.thing
        self.state.here = search.candidates[0] if len(search.candidates) == 1 else None

    def _deliver(self, thing: str, dest: Mention, c: Clause, placing: bool) -> None:
        if dest.kind == "operator":
            self._operator_where_asked(f"brings the {thing} to")  # "come back to me with it"
            if self.operator_at is None:
                self.notes.append(f"you did not say where you are, so the robot keeps the {thing} "
                                  "where it finds it")
                return
            if self.state.here != self.operator_at:  # already brought there by an earlier clause
                self.target.append(Deliver("return", self.operator_at, finish=True))
            self.state.here = self.operator_at
            return
        if dest.kind == "here":
            if not placing and self.operator_at is None and self.start is not None:
                dest = Mention("place", [self.start], text="here")  # "bring it here": where the command was given
                return self._deliver(thing, dest, c, placing)
            if placing or self.operator_at is None:
                if placing:
                    self._place_here(thing)
                else:
                    self.notes.append(f"you did not say where 'here' is, so the robot keeps the {thing}")
                return
            dest = Mention("operator")
            return self._deliver(thing, dest, c, placing)
        names = self._places([dest], c)
        if not names:
            return
        where = names[0]
        spots = set(self.vocab.spawns) | set(self.spawn_locations)
        if where not in spots and c.somewhere and where in self.vocab.rooms:
            ruled_out = set(self._places([m for m in c.mentions("except") if m.kind == "place"], c))
            where_now = set(self.beliefs.get(thing, [])) | set(self.robot.places_of(thing, self.vocab.spawn_parents))
            self.avoid |= ruled_out - where_now  # "somewhere in the office, anywhere but the bin": not there at all
            # (but "somewhere else in the kitchen, anywhere but the pantry" still fetches it from the pantry)
            excluded = ruled_out | self.avoid
            inside = [p for p in self.vocab.locations if self.vocab.location_rooms.get(p) == where
                      and p not in excluded and p in self.spawn_locations]
            if not inside:
                raise Refusal(f"there is no place in the {where} left to put the {thing} on")
            self.notes.append(f"'somewhere in the {where}': the robot puts the {thing} on the {inside[0]}")
            where, placing = inside[0], True
        inside = [p for p in self._spots_in({where}) if p not in self.avoid] \
            if where in self.vocab.rooms and where not in spots and placing else []
        if len(inside) == 1:  # "hide the chips in the garbage room": on the one place there is there
            self.notes.append(f"the {where} has one place to put things, {inside[0]}: the {thing} goes there")
            where = inside[0]
        if self._just_picked_at(thing, [where]) and self.beliefs.get(thing) == [where]:
            raise Refusal(f"the robot would put the {thing} down at {where}, right where it picks it up "
                          f"('{c.text}'): say where it should go")
        if where not in spots:
            if placing:
                self.notes.append(f"{where} has no surface to put the {thing} on, so the robot "
                                  f"carries it there")
            self.target.append(Deliver("return", where, finish=c.back or (c.verb is not None and c.verb.back)))
        elif "place" in self.forbidden:
            self.target.append(Deliver("return", where))
        else:
            if "place" not in self.lex.skills:
                raise Refusal("no skill for putting objects down")
            self.target.append(Deliver("place", where))
            self.delivered[thing] = where
            self.state.holding = None
            self.beliefs[thing] = [where]  # it is there now, if anything asks for it again
        self.state.here = where

    def _primary_destination(self) -> list[Mention]:
        """In the else-branch of an errand: where the errand it replaces delivers (empty if none)."""
        if self.branch is None or self.branch_mode != "fallback" or self.target is not self.branch.fallback:
            return []
        delivers = [i for i in _walk(self.branch.primary) if isinstance(i, Deliver) and i.dest is not None]
        if not delivers:
            return []
        last = delivers[-1]
        if last.mode == "return" and last.dest == self.operator_at:
            return [Mention("operator")]
        self.notes.append(f"the other choice goes to {last.dest} too")
        return [Mention("place", [last.dest], text=last.dest)]

    def _deliver_unnamed(self, dests: list[Mention]) -> bool:
        """The destination of an unnamed pick still in hand ("grab any one thing ..., and leave it
        on X"); False when there is none to deliver."""
        if not (self.holding_unnamed and self.pending_unnamed and dests and dests[0].kind == "place"):
            return False
        if self.pending_unnamed.count == 1:
            self.target.append(Deliver("place", dests[0].names[0]))  # what "any one thing" turned out to be
        else:
            self.pending_unnamed.deliver = Deliver("place", dests[0].names[0])  # each one found, there
        self.state, self.holding_unnamed, self.pending_unnamed = _State(None, dests[0].names[0]), False, None
        return True

    def _just_picked_at(self, thing: str, places: list[str] | None) -> bool:
        """Whether the put itself made the robot pick ``thing`` (at ``places``, or wherever it was
        found) and nothing has moved since: putting it down now would leave it where it was. A pick
        the operator ordered on its own ("pick up the snacks, then put them back") is what was asked."""
        last = self.target[-1] if self.target else None
        return isinstance(last, Search) and last.pick and last.thing == thing and last is not self.search_before_clause and (
            places is None or list(last.candidates) == places)

    def _place_here(self, thing: str) -> None:
        if self._just_picked_at(thing, None):
            raise Refusal(f"the robot would put the {thing} down right where it picks it up: say where it "
                          "should go")
        here = self.state.here
        spots = set(self.vocab.spawns) | set(self.spawn_locations)
        if here is not None and here not in spots:
            raise Refusal(f"the robot would be in {here}, not at a surface, when putting the {thing} "
                          "down: say where to put it")
        self.target.append(Deliver("here"))
        self.state.holding = None

    def _require_hold(self, things: list[str], sources: list[str] | None = None,
                      before_last: bool = True) -> None:
        """"while holding the bread", "with the bread": the thing must be in the gripper before
        the navigation this clause qualifies."""
        if not things or self.state.holding == things[0]:
            return
        last = self.target.pop() if before_last and self.target and isinstance(self.target[-1], Goto) else None
        self._acquire(things[0], sources or [])
        if last is not None:
            self.target.append(last)
            self.state.here = last.place

    def _implicit_thing(self, c: Clause) -> str:
        if self.last_search is not None and self.last_search.thing is not None:
            return self.last_search.thing
        if self.last_thing is not None:
            return self.last_thing
        raise Refusal(f"I do not know what to pick up in '{c.text}': name the object")

    def _goto(self, place: str, back: bool) -> None:
        if "navigate" not in self.lex.skills:
            raise Refusal("no skill for moving around")
        self.target.append(Goto(place, back=back))
        self.state.here = place

    # ------------------------------------------------------------------ constraints

    def _forbid(self, role: str, c: Clause) -> None:
        things = self._things([m for m in c.direct if m.kind == "thing"])
        vague = [m for m in c.direct if m.kind == "any"]
        places = self._places([m for m in c.mentions("at", "from") if m.kind == "place"], c)
        if role == "pick" and not things and vague and places:  # "don't touch anything in the fridge"
            spots = self._inside(set(places))
            for kind in self.vocab.categories:
                if kind not in vague[0].exclude:
                    self.untouchable.setdefault(kind, set()).update(spots)
            self.notes.append(f"will not take anything from {', '.join(places)}, as you asked")
            return
        if role == "pick" and things:
            # "leave the one on the desk alone", "no need to touch the bread": those, not every pick
            places = self._places([m for m in c.mentions("at", "from") if m.kind == "place"], c)
            places += [p for m in c.direct for p in m.scope]
            for thing in things:
                self.untouchable.setdefault(thing, set()).update(places or {ANYWHERE})
            self.notes.append(f"will not touch the {', '.join(things)}"
                              + (f" at {', '.join(places)}" if places else "") + ", as you asked")
            return
        self.forbidden.add(role)
        if role == "place":
            _carry_instead(self.items)
            self.notes.append("will not put anything down, as you asked")
        elif role == "open":
            _drop_opens(self.items)
            self.notes.append("will not open anything, as you asked")
        elif role == "close":
            self.notes.append("will not close anything, as you asked")
        elif role == "pick":
            if _picks(self.items):
                raise Refusal("the command both asks for and forbids picking something up")
            self.notes.append("will not pick anything up, as you asked")

    def _forbid_places(self, places: list[str]) -> None:
        self.avoid |= set(places)
        for place in places:
            self.notes.append(f"will not go to {place}, as you asked")

    def _unnamed(self, c: Clause, m: Mention) -> None:
        """An errand for objects the command did not name: from the places it names, to its
        destination; refused when either is missing (the robot would have to guess)."""
        at_is_source = c.role == "place" and not c.mentions("from") and any(x.kind == "place" for x in c.mentions("to"))
        sources = self._sources([x for x in c.mentions("from", "at") if x.kind == "place"], c) \
            if c.role != "place" or at_is_source else self._sources([x for x in c.mentions("from") if x.kind == "place"], c)
        # ("put everything in the bin into the dumpster": the bin is where they are, the dumpster where they go)
        dest_m = [x for x in c.mentions("to", *(("at",) if c.role == "place" and not at_is_source else ()))
                  if x.kind in ("place", "operator")]
        if c.recipient and not dest_m:
            dest_m = [Mention("operator")]
        if not sources and dest_m and self._deliver_unnamed(dest_m):
            return  # "clear the table and put everything in the pantry": what the clause before took
        if not sources:
            raise Refusal(f"I can not tell which objects '{m.text}' means without a place to take them from: "
                          "name the objects or the place")
        if not dest_m and (c.role == "pick" or c.verb is not None and c.verb.transfer and self._put_later(c)):
            # "grab any one thing ..., and leave it on X"; "take everything out ..."; "clear the table and put ..."
            self.pending_unnamed = Unnamed(m.count, sources, None, self._unnamed_exclusions(c), m.text)
            self.target.append(self.pending_unnamed)
            self.state, self.holding_unnamed = _State(UNKNOWN, None), True
            return
        if not dest_m:
            raise Refusal(f"say where '{m.text}' should go")
        dest = dest_m[0]
        if dest.kind == "operator":
            if self.operator_at is None:
                raise Refusal(f"say where you are, so the robot can bring you '{m.text}'")
            deliver = Deliver("return", self.operator_at)
        else:
            deliver = Deliver("place", dest.names[0])
        self.target.append(Unnamed(m.count, sources, deliver, self._unnamed_exclusions(c), m.text))
        self.state = _State(UNKNOWN if deliver.mode == "return" else None, deliver.dest)

    def _unnamed_exclusions(self, c: Clause) -> set[str]:
        exclude = set(self._things([x for x in c.mentions("except") if x.kind == "thing"]))
        return exclude | {e for x in c.mentions("", *c.args) if x.kind == "any" for e in x.exclude}  # "something, anything but X"

    def _expand_unnamed(self, items: list[Item]) -> list[Item]:
        out: list[Item] = []
        for item in items:
            if isinstance(item, Branch):
                item.primary, item.fallback = self._expand_unnamed(item.primary), self._expand_unnamed(item.fallback)
            elif isinstance(item, Always):
                item.primary, item.after = self._expand_unnamed(item.primary), self._expand_unnamed(item.after)
            if not isinstance(item, Unnamed):
                out.append(item)
                continue
            banned = {t for t, places in self.untouchable.items() if ANYWHERE in places or set(item.sources) <= places}
            kinds = [k for k in self.vocab.categories if k not in item.exclude | banned]
            if not kinds:
                raise Refusal(f"'{item.text}' leaves nothing to take")

            def errand(kind: str) -> list[Item]:
                deliver = [Deliver(item.deliver.mode, item.deliver.dest)] if item.deliver is not None else []
                return [Search(kind, list(item.sources), pick=True), *deliver]

            if item.count is None and item.deliver is None:
                raise Refusal(f"say where '{item.text}' should go: the robot carries one object at a time")
            present = [k for k in self.robot.things_at(item.sources, self.vocab.spawn_parents) if k in kinds]
            if item.count is None and present:  # what the robot last saw there: each one, if it is still there
                out += [Branch(errand(k), [Goto(item.sources[-1])]) for k in present]
                self.notes.append(f"for '{item.text}' the robot takes what it last saw at "
                                  f"{', '.join(item.sources)}: {', '.join(present)}")
                continue
            if item.count is None:  # every kind there: each one if it is found, else carry on
                out += [Branch(errand(k), [Goto(item.sources[-1])]) for k in kinds]
                self.notes.append(f"for '{item.text}' the robot tries each of {', '.join(kinds)} at "
                                  f"{', '.join(item.sources)} (one of each)")
                continue
            if present:  # what the robot last saw there is tried first
                kinds = list(dict.fromkeys([k for k in present if k in kinds] + kinds))
            for _ in range(item.count):  # the first kind found each time
                chain: list[Item] = errand(kinds[-1])
                for k in reversed(kinds[:-1]):
                    chain = [Branch(errand(k), chain)]
                out += chain
            self.notes.append(f"for '{item.text}' the robot takes the first of {', '.join(kinds)} it finds at "
                              f"{', '.join(item.sources)}" + (f", {item.count} times" if item.count > 1 else ""))
        return out

    def _exclude(self, c: Clause) -> None:
        excluded = self._places([m for m in c.mentions("except") if m.kind == "place"], c)
        if excluded:
            self.avoid |= set(excluded)

    def _finish(self) -> None:
        self.items[:] = self._expand_unnamed(self.items)
        delivered = {i.thing for i in _walk(self.items) if isinstance(i, Search) and i.pick}
        for things, text in self.swaps:
            if not set(things) <= delivered:
                raise Refusal(f"to swap the {things[0]} and the {things[1]} ('{text}') I need to know where "
                              "each one is now: say where they are")
        if self.pending:
            names = [p.thing for p in self.pending]
            raise Refusal(f"the robot holds one object at a time: say where to put "
                          f"{', '.join(n for n in names[:-1] if n)} before it picks {names[-1]}")
        if self.avoid:
            _drop_candidates(self.items, self._inside(self.avoid))
            for item in _walk(self.items):
                if isinstance(item, Search) and item.guessed and item.thing is not None:
                    self._forget_guess(item.thing)  # say the places the search kept
                    self._note_guess(item.thing, item.candidates)
                    seen = [p for p in self.robot.places_of(item.thing, self.vocab.spawn_parents) if p not in item.candidates]
                    if seen:
                        self.notes.append(f"the robot last saw the {item.thing} at {', '.join(seen)}, which you "
                                          "ruled out: it may not find it")
        for item in _walk(self.items):
            if isinstance(item, Search) and item.pick and item.thing in self.untouchable:
                banned = self.untouchable[item.thing]
                item.candidates = [p for p in item.candidates if p not in banned and ANYWHERE not in banned]
                if not item.candidates:
                    raise Refusal(f"the command both asks for the {item.thing} and says not to touch it there")
        if self.closed and "open" not in self.forbidden:
            for item in _walk(self.items):
                if isinstance(item, Search):
                    item.open_at.extend(p for p in item.candidates if p in self.closed and p not in item.open_at)
        if self.end_empty and self.state.holding is not None:
            self._place_here(self.state.holding)
        if "pick" in self.forbidden and _picks(self.items):
            raise Refusal("the command both asks for and forbids picking something up")

    # ------------------------------------------------------------------ names

    def _things(self, mentions: list[Mention]) -> list[str]:
        out: list[str] = []
        for m in mentions:
            if m.kind == "thing":
                out.extend(self._other_instance(n, m) if m.other else n for n in m.names)
        return out

    def _other_instance(self, category: str, m: Mention) -> str:
        """"Then take the other waste there too": the one instance the robot last saw somewhere else
        than where this command took that category from; refused when that is not one object."""
        instances = self.g.instances(category)
        taken = self._inside(self.taken_from.get(category, set()))
        if len(instances) < 2 or not taken:
            raise Refusal(f"I do not know which {category} '{m.text}' means: say where it is")
        others = [i for i in instances if not set(self.robot.places_of(i, self.vocab.spawn_parents)) & taken]
        if len(others) != 1:
            raise Refusal(f"I do not know which {category} '{m.text}' means: say where it is")
        seen = self.robot.places_of(others[0], self.vocab.spawn_parents)
        self.notes.append(f"read '{m.text}' as the {category} the robot last saw at {', '.join(seen)}")
        return others[0]

    def _places(self, mentions: list[Mention], c: Clause) -> list[str]:
        """Place names of mentions; "everywhere" is every place that can hold objects."""
        out: list[str] = []
        for m in mentions:
            if m.kind == "place":
                out.extend(m.names)
            elif m.kind == "everywhere":
                out.extend(self._all_places())
            elif m.kind == "operator" and self.operator_at is not None:
                out.append(self.operator_at)
            elif m.kind == "here" and self.start is not None and _comes_back(c):
                out.append(self.start)  # "come back here": where the robot (and the operator) was
            elif m.kind == "here" and self.state.here is not None and not _comes_back(c):
                out.append(self.state.here)  # (not "come back here": where it started, which may be unknown)
        return list(dict.fromkeys(out))

    def _sources(self, mentions: list[Mention], c: Clause) -> list[str]:
        """Places where a thing is to be looked for. A room qualifying a location is dropped ("the
        pantry in the kitchen"); a room alone means the places in it that hold objects, or every
        such place when the vocabulary does not say which furniture stands in which room."""
        out = self._places(mentions, c)
        rooms = [p for p in out if p in self.vocab.rooms]
        if rooms and len(rooms) < len(out):
            return [p for p in out if p not in rooms]
        if not rooms:
            return out
        inside = self._spots_in(set(rooms))
        where = ", ".join(rooms)
        if inside:
            self.notes.append(f"in {where} the robot searches {', '.join(inside)}")
            return inside
        known = "has no place that holds objects" if self.vocab.location_rooms else "is not said in the contract"
        self.notes.append(f"what stands in {where} {known}, so the robot searches every place that can hold objects")
        return self._all_places()

    def _inside(self, places: set[str]) -> set[str]:
        """The places and everything in them: a room's locations, a location's spawns."""
        out = set(places)
        out |= {loc for loc, room in self.vocab.location_rooms.items() if room in places}
        out |= {spawn for spawn, loc in self.vocab.spawn_parents.items() if loc in out}
        return out

    def _spots_in(self, rooms: set[str]) -> list[str]:
        """The places that can hold objects in these rooms, in vocabulary order."""
        return [p for p in self.spawn_locations if self._room_of(p) in rooms]

    def _operator_where_asked(self, doing: str) -> None:
        """With no place said for the operator, "me" is where the command was given (said back)."""
        if self.operator_at is None and self.start is not None:
            self.operator_at = self.start
            self.notes.append(f"you did not say where you are: the robot {doing} {self.start}, "
                              "where it was when you asked")

    def _room_of(self, place: str) -> str | None:
        """The room a location or spawn stands in, if the vocabulary says."""
        return self.vocab.location_rooms.get(self.vocab.spawn_parents.get(place, place))

    def _all_places(self, last: str | None = None, thing: str | None = None) -> list[str]:
        """Every place that can hold objects; where the robot last saw ``thing`` first, ``last``
        (the destination) last."""
        places = list(self.spawn_locations)
        seen = [p for p in self.robot.places_of(thing, self.vocab.spawn_parents) if p in places] if thing else []
        places = seen + [p for p in places if p not in seen]
        if last is not None:
            loc = self.vocab.spawn_parents.get(last, last)
            for p in [p for p in places if p in (last, loc)]:
                places.remove(p)
                places.append(p)
        return places

    def _default_places(self, thing: str | None) -> list[str]:
        if thing is not None and thing in self.beliefs:
            return list(self.beliefs[thing])
        if self._here_searchable():
            return [self.state.here]  # type: ignore[list-item]
        if self.state.here in self.vocab.rooms:  # "swing by the kitchen and grab a snack": what stands there
            inside = self._spots_in({self.state.here})
            if inside:
                return inside
        return self._all_places(thing=thing)

    def _here_searchable(self) -> bool:
        here = self.state.here
        return here is not None and (here in self.vocab.spawns or here in self.spawn_locations)

    def _note_guess(self, thing: str, places: list[str]) -> None:
        seen = self.robot.places_of(thing, self.vocab.spawn_parents)
        first = f" ({places[0]} first: the robot last saw one there)" if seen and places and places[0] in seen else ""
        self.notes.append(f"you did not say where to find the {thing}, so the robot searches "
                          f"{', '.join(places)} in turn{first}")


# ---------------------------------------------------------------------------- helpers


def _comes_back(c: Clause) -> bool:
    """"come back here", "bring it here", "return here": towards where the command was given."""
    verb = c.verb.text if c.verb is not None else ""
    return c.back or verb.split()[:1] in (["come"], ["bring"], ["return"]) or (c.verb is not None and c.verb.back)


def _confirms(c: Clause) -> bool:
    """"If so, ...", "If it is, ...", "If found, ...": continues the condition before it."""
    if "if_so" in c.markers:
        return True
    named = [m for m in c.mentions("", "at", "for", "from") if not m.pronoun]
    return "if" in c.markers and not c.absence and not named


def _spawn_locations(spawn_parents: dict[str, str], locations: list[str]) -> list[str]:
    """Places that can hold objects, in vocabulary order: each location with a spawn (its spawns by
    name when it has several, since navigating to the location reaches only one of them)."""
    by_location: dict[str, list[str]] = {}
    for spawn, loc in sorted(spawn_parents.items()):
        by_location.setdefault(loc, []).append(spawn)
    out: list[str] = []
    for loc in locations:
        spawns = by_location.get(loc, [])
        out.extend([loc] if len(spawns) == 1 else spawns)
    for loc, spawns in by_location.items():
        if loc not in locations:
            out.extend(spawns)
    return out


def _last_errand_start(items: list[Item]) -> int:
    """Index where the most recent errand (its search and what follows it) begins."""
    for i in range(len(items) - 1, -1, -1):
        if isinstance(items[i], (Search, Branch)):
            return i
    return 0


def _walk(items: list[Item]):
    for item in items:
        yield item
        if isinstance(item, Branch):
            yield from _walk(item.primary)
            yield from _walk(item.fallback)
        elif isinstance(item, Always):
            yield from _walk(item.primary)
            yield from _walk(item.after)


def _picks(items: list[Item]) -> bool:
    return any(isinstance(i, Search) and i.pick for i in _walk(items))


def _delivers(items: list[Item]) -> bool:
    return any(isinstance(i, Deliver) and i.mode in ("place", "here") for i in _walk(items))


def _carry_instead(items: list[Item]) -> None:
    for item in _walk(items):
        if isinstance(item, Deliver) and item.mode in ("place", "here"):
            item.mode = "return" if item.dest else "none"


def _drop_opens(items: list[Item]) -> None:
    for item in _walk(items):
        if isinstance(item, Search):
            item.open_at.clear()
    for container in [items, *[i.primary for i in _walk(items) if isinstance(i, (Branch, Always))],
                      *[i.fallback for i in _walk(items) if isinstance(i, Branch)],
                      *[i.after for i in _walk(items) if isinstance(i, Always)]]:
        container[:] = [i for i in container if not (isinstance(i, Door) and i.action == "open")]


def _drop_candidates(items: list[Item], avoid: set[str]) -> None:
    """Take the places the command rules out out of every search; a search left with nothing, or a
    trip into one of them, is refused (the command contradicts itself)."""
    for item in _walk(items):
        if isinstance(item, Search):
            kept = [p for p in item.candidates if p not in avoid]
            if not kept:
                raise Refusal(f"the command rules out {', '.join(sorted(set(item.candidates) & avoid))}, "
                              f"but the {item.thing or 'search'} can only be looked for there")
            item.candidates[:] = kept
        elif isinstance(item, Goto) and item.place in avoid or isinstance(item, Deliver) and item.dest in avoid:
            where = item.place if isinstance(item, Goto) else item.dest
            raise Refusal(f"the command both sends the robot to {where} and rules it out")
