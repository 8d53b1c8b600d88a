"""Stage 5 of the navigation path: frames -> a plan (the steps of the tree, before operators).

The frames of a command are read in order, sentence by sentence. Most add steps (drive, turn,
wait, watch, face, drive straight); some change the steps before them:

* a condition clause ("if", "when", "as soon as", "whenever", "should") takes the rest of its
  sentence as its *reaction*. What the reaction does decides the shape: during a drive, "stop"
  ends the drive when the class is seen, "carry on" pauses (or faces) and resumes; after a timed
  watch it is the then-branch; "whenever" repeats it; otherwise the robot waits for the class;
* "until ..." bounds the activity before it (a patrol, a turn, a hold);
* "if nobody comes (in that time)", "otherwise" are the else-branch of the timed watch before;
  "if you can't get through" is a recovery for the drive before, "try again" and a count of
  attempts make it a retry, and "if it still fails", "after three failed tries" the give-up;
* counts ("twice", "three laps", "do that two times in total"), durations ("for two minutes"),
  exclusions ("skip the kitchen", "except", "on the second lap don't bother with the stairs"),
  tours ("the usual route (A, B, C)", "one round = A, then B"), "finish at X", "kitchen first";
* places by reference: "there", "back" (where the trip began: its "from", else the robot's
  start), "where you started" / "here" (the robot's start), pronouns from the sentences before.

Whatever the plan cannot honour is refused with the words that asked for it.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import Union

from console.agent.offline.navigation_entities import EntityIndex, Place, Thing
from console.agent.offline.navigation_frames import Cond, Frame, Verb
from console.agent.offline.navigation_lexicon import NavigationLexicon
from console.agent.offline.parse import Refusal

START = "{start}"
"""A destination read from the blackboard: where the robot stood when the tree started."""


# ---------------------------------------------------------------------------- steps


@dataclass
class Go:
    place: str


@dataclass
class Motion:
    role: str
    """spin | wait | forward | backup"""
    params: dict[str, float | str] = field(default_factory=dict)
    open: bool = False
    """A turn whose angle was not said: it keeps turning when an "until" follows."""


@dataclass
class Pattern:
    """Looking around while waiting: a periodic sweep or a pan, once or until halted."""

    kind: str
    forever: bool = False


@dataclass
class Stay:
    """Standing by ("hold your position", "keep watch") until a later clause says for what."""

    watch: bool = False
    klass: str | None = None
    timeout: float | None = None


@dataclass
class WaitFor:
    klass: str
    timeout: float | None = None


@dataclass
class WaitGone:
    klass: str


@dataclass
class Face:
    klass: str
    seconds: float | None = None


@dataclass
class Loop:
    body: list[Step]
    count: int
    """-1: forever (until something else ends it)."""


@dataclass
class Timed:
    body: list[Step]
    seconds: float
    otherwise: list[Step] = field(default_factory=list)
    """What to do when the time ran out first ("look for a backpack; if you don't find one in 20 s, go home")."""
    then: list[Step] = field(default_factory=list)
    """What to do when the body ended in time (a timed search found what it looked for)."""
    deadline: bool = False
    """A drive that must be done in time ("get to the elevator within 15 s"): running out fails it."""


@dataclass
class Until:
    klass: str
    body: list[Step]


@dataclass
class IfSeen:
    klass: str
    then: list[Step]
    otherwise: list[Step] = field(default_factory=list)


@dataclass
class Guard:
    klass: str
    legs: list[Go]
    reaction: str
    """face | wait | steps"""
    wait_s: float = 2.0
    steps: list[Step] = field(default_factory=list)
    """What to do meanwhile when it is more than a wait or a facing ("back off, then carry on")."""


@dataclass
class Retry:
    goal: Go
    attempts: int
    recovery: list[Step] = field(default_factory=list)
    give_up: list[Step] | None = None
    skip: bool = False
    defaulted: bool = False
    """The number of attempts was not said."""


@dataclass
class Branch:
    test: WaitFor
    then: list[Step] = field(default_factory=list)
    otherwise: list[Step] = field(default_factory=list)


@dataclass
class PendingTour:
    """"a sweep of the floor", "the usual route": the waypoints may follow in the next clauses."""

    said: str
    count: int | None
    members: list[str] = field(default_factory=list)
    defined: bool = False
    known: bool = False
    """The scope named waypoints ("the hallway", "every waypoint"), used if no list follows."""
    sentence: int = -1
    """The sentence that said its stops last: a list in a later sentence is no more of them."""
    named: bool = False
    """Said by a name the map does not have ("the length of the corridor"): its stops must be said."""
    definition: bool = False
    """Said as a definition ("each round goes A, then B") before any count of it."""


Step = Union[Go, Motion, Pattern, Stay, WaitFor, WaitGone, Face, Loop, Timed, Until, IfSeen, Guard, Retry,
             Branch, PendingTour]

INDEFINITE = (Stay, Pattern)


class Planner:
    """Frames -> steps, for one contract and one robot start."""

    def __init__(self, lexicon: NavigationLexicon, entities: EntityIndex, start: str | None,
                 notes: list[str]) -> None:
        self.lx = lexicon
        self.entities = entities
        self.start = start if start in entities.waypoints else None
        self.notes = notes
        self.d = lexicon.defaults
        self.top: list[Step] = []
        self.places_said: list[str] = []
        self.things_said: list[tuple[str, str]] = []
        """(kind, name): kind person | thing | unknown."""
        self.exclusions: list[tuple[Place, int | None, str]] = []
        self.alternatives: list[Branch | Retry | IfSeen] = []
        self.last_until: Until | None = None
        self.used_values: set[float] = set()
        """Numbers honoured in ways the final plan does not show (laps unrolled)."""
        self.pending: PendingTour | None = None
        self.frame_at = {}
        """Where each frame's steps start (by the frame's place in the command): what "before that" refers to."""
        self.next_cond: Cond | None = None
        self.stays_after = False
        """The next sentence only says not to drive on ("Don't drive any further after that")."""
        """The first condition of the sentence after the one being planned (is it this one's other case?)."""
        self.uses_start = False
        self.open_patrol: tuple[Loop, int] | None = None
        """The patrol just said, and its sentence: places listed after it are more of its stops."""
        self.ignored: dict[str, str] = {}
        self.keep_going = ""
        """The words that said not to stop at all ("don't stop, even if ..."), if any."""
        """Classes that are no reason to react ("don't stop for people") -> the words that said so."""

    # ------------------------------------------------------------------ the command

    def plan(self, frames: list[Frame]) -> list[Step]:
        sentences: list[list[Frame]] = []
        frames = self._after_asides(self._permissions(frames))
        for frame in frames:
            self.notes.extend(frame.notes)
            for thing in frame.ignored:
                klass = thing.name if thing.kind == "class" else self._thing(thing)
                self.ignored.setdefault(klass, frame.text)
            if frame.has("keep_going") and not frame.has("stop"):
                self.keep_going = self.keep_going or frame.text
            if sentences and sentences[-1][0].span.sentence == frame.span.sentence:
                sentences[-1].append(frame)
            else:
                sentences.append([frame])
        for number, sentence in enumerate(sentences):
            following = sentences[number + 1] if number + 1 < len(sentences) else []
            self.next_cond = next((f.cond for f in following if f.cond is not None), None)
            self.stays_after = any((f.has("stay_in_place") or f.has("no_resume")) and not f.verbs
                                   and not f.destinations and f.cond is None for f in following)
            self._sentence(self._before_comes_last(sentence), number)
        self._finish()
        self._honoured(frames)
        return self.top

    def _reverse_last(self, container: list[Step], frame: Frame) -> None:
        """The stops just said, in the opposite order: the drives of the clause before (or the body of
        its round)."""
        last = container[-1]
        if isinstance(last, Loop) and all(isinstance(s, Go) for s in last.body):
            last.body.reverse()
            return
        k = len(container)
        while k > self.sentence_begin and isinstance(container[k - 1], Go):
            k -= 1
        if len(container) - k < 2:
            raise Refusal(f"I did not understand which stops '{frame.text}' turns round: list them before it")
        container[k:] = container[k:][::-1]

    @staticmethod
    def _before_comes_last(frames: list[Frame]) -> list[Frame]:
        """"Before you go to the elevator, stop by the vending machine": a sentence that opens with
        what comes later does it after the rest of the sentence (up to a condition of its own)."""
        first = frames[0] if frames else None
        leads_later = first is not None and ("before" in first.span.tags or (
            first.cond is not None and first.cond.kind == "later"))
        if not leads_later or len(frames) < 2 or any("before" in f.span.tags for f in frames[1:]):
            return frames
        end = next((k for k in range(1, len(frames)) if frames[k].cond is not None), len(frames))
        if end == 1:
            return frames
        return [*frames[1:end], first, *frames[end:]]

    def _honoured(self, frames: list[Frame]) -> None:
        """Every number the operator said is in the plan (a count, a duration, a distance, an angle) —
        else it was read but not honoured, and the command is refused, quoting it."""
        values = set(self.used_values)
        _numbers(self.top, values)
        for frame in frames:
            if frame.remark:
                continue
            said: list[tuple[float, str]] = []
            if frame.seconds is not None and not frame.seconds_vague:
                said.append((frame.seconds, "duration"))
            if frame.count is not None and frame.count > 1:
                said.append((frame.count, "count"))
            if frame.attempts is not None and frame.attempts > 1:
                said.append((frame.attempts, "attempts"))
            if frame.metres is not None and not frame.has("vague"):
                said.append((frame.metres, "distance"))
            if frame.radians is not None:
                said.append((frame.radians, "angle"))
            for value, kind in said:
                alternatives = {value, -value, round(value, 2), round(-value, 2)}
                if kind == "count" and (frame.count_more or frame.has("retry")):
                    alternatives.add(value + 1)  # "retry twice": three attempts in all
                if not any(abs(a - v) < 0.011 for a in alternatives for v in values):
                    raise Refusal(f"I did not understand how to honour the {kind} in '{frame.text}'")

    def _sentence(self, frames: list[Frame], number: int) -> None:
        container = self.top
        if len(container) > self.sentence_begin:
            self.previous_begin = self.sentence_begin  # the last sentence that added steps
        self.sentence_begin = len(container)
        frames = self._one_search(frames)
        i = 0
        while i < len(frames):
            frame = frames[i]
            if frame.remark:
                self._remark(frame)
                i += 1
                continue
            if frame.span.aside and not frame.verbs and frame.cond is None and frame.places and not frame.flags and all(
                    prep in ("near", "by", "next to", "beside", "opposite", "behind") for _, prep, _ in frame.places):
                # "the lab (the one near the kitchen)": a description of a place, not a stop
                self.notes.append(f"read '({frame.text})' as a description, not a stop")
                i += 1
                continue
            if self.pending is not None and self._absorb(frame):
                i += 1
                continue
            self.pending = None if frame.verbs else self.pending
            nxt = frames[i + 1] if i + 1 < len(frames) else None
            if frame.acts == ["check"] and not frame.things and not frame.destinations and nxt is not None \
                    and nxt.cond is not None and nxt.cond.lead in ("whether", "if") and (
                        nxt.things or nxt.cond.thing is not None and nxt.cond.thing.kind == "class"):
                # "check whether someone left a backpack there": what is looked for is in the clause after
                frame.things = [max(nxt.things, key=lambda pair: (pair[1].kind == "class", pair[0]))] if nxt.things \
                    else [(0, nxt.cond.thing)]
                if nxt.cond.place:  # "check whether anyone is at the elevator": go there, then look
                    last_go = self._last_go(container)
                    if last_go is None or last_go.place != nxt.cond.place or container[-1] is not last_go:
                        container.append(Go(nxt.cond.place))
                frames = [*frames[: i + 1], *frames[i + 2 :]]
                nxt = frames[i + 1] if i + 1 < len(frames) else None
            if frame.acts == ["spin"] and not frame.things and frame.radians is None and frame.seconds is None \
                    and frame.count is None and nxt is not None and "and" in nxt.span.tags and "search" in nxt.acts \
                    and nxt.things and nxt.cond is None:
                nxt.direction = nxt.direction or frame.direction  # "spin left and look for a person": one search
                i += 1
                continue
            if frame.cond is not None or frame.relative is not None:
                self._materialize(container)
            if frame.cond is not None and frame.cond.kind in ("earlier", "later"):
                # "return home after visiting the kitchen": this clause comes first
                steps = self._steps(frame, container)
                if frame.cond.kind == "earlier" and self.last_frame is not None and self.last_frame[0] is container \
                        and (i > 0 or frame.verbs):  # "after the lab, go home" leads its sentence: in order
                    container[self.last_frame[1]:self.last_frame[1]] = steps
                else:
                    container.extend(steps)
                i += 1
                continue
            if frame.has("on_the_way") and frame.cond is None and frame.destinations and container \
                    and isinstance(container[-1], Go) and all(v.sense.role == "navigate" for v in frame.verbs):
                # "go to the elevator, stopping at the vending machine on the way": before the elevator
                container[-1:-1] = [Go(p) for p in self._places(frame)]
                i += 1
                continue
            if frame.flags == {"reverse_order"} and not frame.verbs and not frame.places and container:
                self._reverse_last(container, frame)  # "visit A, B and C, in reverse order"
                i += 1
                continue
            if frame.has("stop") and not frame.verbs and not frame.destinations and frame.seconds is None \
                    and nxt is not None and nxt.cond is not None and nxt.cond.lead == "until" and nxt.cond.kind == "seen":
                container.append(Stay())  # "stay there until someone comes": wait there, not stop driving
                i += 1
                continue
            if self._only_quantity(frame) and frame.bounded and frame.seconds and container \
                    and isinstance(container[-1], WaitFor) and container[-1].timeout is None:
                container[-1].timeout = frame.seconds  # "stay until someone comes, but no longer than a minute"
                i += 1
                continue
            if self._only_quantity(frame):
                # "for 30 seconds, spin slowly": a duration said in a clause of its own
                target = nxt if nxt is not None and nxt.cond is None else None
                if target is not None:
                    _merge_quantity(frame, target)
                    i += 1
                    continue
            if nxt is not None and nxt.cond is not None and nxt.cond.kind == "delay" and not self._has_action(nxt) \
                    and self._only_stop(frame) and not (self._finite_step(container) and "then" in frame.span.tags):
                # "patrol ... and stop after two minutes": the time limit of the activity, not a wait
                self._time_limit(nxt.seconds, f"{frame.text} {nxt.cond.lead} {nxt.text}", container)
                i += 2
                continue
            if frame.cond is not None and frame.cond.kind == "delay":
                self._delay(frame, container, trailing=i > 0 and not self._has_action(frame))
                i += 1
                continue
            if nxt is not None and nxt.cond is not None and nxt.cond.kind == "seen" and self._is_reaction(frame) \
                    and self._motion(container[-1] if container else None) and not frame.bounded \
                    and nxt.cond.lead not in ("until",) and (nxt.cond.lead == "while" or not self._has_action(nxt) and (
                        i + 2 >= len(frames) or {"then", "and"} & frames[i + 2].span.tags)):
                # "stop if anyone gets in the way", "pause whenever a person is in front of you"
                end = self._group_end(frames, i + 2)
                container = self._reaction(nxt, [frame, *frames[i + 2 : end]], container)
                i = end
                continue
            if frame.cond is None and frame.relative is None and frame.verbs and not self._is_reaction(frame) \
                    and nxt is not None and nxt.cond is not None and nxt.cond.kind in ("seen", "unseen") \
                    and nxt.cond.lead == "if" and not self._has_action(nxt) and (
                        i + 2 >= len(frames) or (frames[i + 2].cond is not None and frames[i + 2].cond.kind == "otherwise")):
                # "back up a metre if someone is in front of you, otherwise go to the elevator": the
                # condition gates the step said before it
                frames = [*frames[:i], nxt, frame, *frames[i + 2 :]]
                continue
            if frame.relative is not None:
                end = self._group_end(frames, i + 1)
                end = next((k for k in range(i + 1, end) if "then" in frames[k].span.tags), end)
                nav = [v for v in frame.verbs if v.sense.role == "navigate"]
                station = self._station(frame) if frame.verbs and not nav else None
                arrived = False
                if nav and frame.destinations and len(nav) < len(frame.verbs):
                    # "head over to the lab and stand there greeting whoever comes by": the drive comes first
                    container.extend(self._drive(frame, container, verbs=nav, stay_there=False))
                    frame.places = [p for p in frame.places if p[1] == "from"]
                    frame.verbs = [v for v in frame.verbs if v not in nav]
                    arrived = True
                elif station is not None:
                    # "greet every visitor at the lab": go there first, then each one that comes
                    container.append(Go(station))
                    frame.places = [p for p in frame.places if p[1] == "from"]
                    arrived = True
                container = self._seen(frame.relative, [frame, *frames[i + 1 : end]], container, arrived=arrived)
                i = end
                continue
            if frame.excluded and nxt is not None and nxt.cond is not None and nxt.cond.kind in ("seen", "unseen") \
                    and not self._has_action(nxt):
                raise Refusal(f"I did not understand '{frame.text} {nxt.cond.words}': this robot can not tell "
                              f"before it gets there")
            if nxt is not None and nxt.cond is not None and nxt.cond.kind == "failed" and frame.cond is None \
                    and not self._has_action(nxt) and not (frame.has("allow") or frame.has("retry")
                                                           or frame.attempts is not None) \
                    and (frame.excluded or frame.has("resume") or frame.has("give_up")) and (
                        i + 2 >= len(frames) or {"then", "and"} & frames[i + 2].span.tags):
                # "give them two goes and skip them if they still fail"
                container = self._reaction(nxt, [frame, *frames[i + 2 : self._group_end(frames, i + 2)]], container)
                i = self._group_end(frames, i + 2)
                continue
            cond = frame.cond
            if cond is not None and cond.kind in ("seen", "unseen", "failed", "otherwise", "pro") \
                    and cond.lead not in ("until",):
                end = self._group_end(frames, i + 1)
                container = self._reaction(frame, frames[i + 1 : end], container)
                i = end
                continue
            if cond is not None and cond.lead == "until":
                self._until(cond, container, frame)
                if self._has_action(frame):
                    self._action(frame, container)
                i += 1
                continue
            if cond is not None and cond.kind == "gone":
                self._gone(cond, container)
            if cond is not None and cond.kind == "done" and cond.count is not None:
                self._after_the_last(cond, container)
            self._action(frame, container)
            i += 1

    def _one_search(self, frames: list[Frame]) -> list[Frame]:
        """"Have a look around for someone, turning to your left, but don't spend more than twenty seconds
        on it": the clauses after a search that only say how it turns or how long it may take are that
        search's direction and time limit; "turn and face them" is facing them."""
        out: list[Frame] = []
        for frame in frames:
            bare_turn = out[-1] if out and out[-1].acts == ["spin"] and out[-1].radians is None and out[-1].seconds is None \
                and out[-1].count is None and not out[-1].direction and out[-1].cond is None and not out[-1].things else None
            if bare_turn is not None and "and" in frame.span.tags and set(frame.acts) & {"face", "greet"}:
                out.pop()  # "turn and face them": the turn is how it faces them
            search = out[-1] if out and "search" in out[-1].acts and out[-1].things and out[-1].cond is None else None
            if search is not None and frame.cond is None and not frame.destinations \
                    and all(t.kind == "pronoun" for _, t in frame.things):
                if frame.acts == ["spin"] and frame.radians is None and frame.seconds is None and frame.count is None \
                        and all(v.gerund for v in frame.verbs) and not frame.things:
                    search.direction = search.direction or frame.direction  # "..., turning to your left"
                    continue
                if not frame.verbs and not frame.places and not frame.tour and frame.bounded and frame.seconds \
                        and search.seconds is None and not (frame.flags - {"vague"}):
                    search.seconds, search.bounded = frame.seconds, True  # "..., but no more than 20 s on it"
                    continue
            out.append(frame)
        return out

    def _permissions(self, frames: list[Frame]) -> list[Frame]:
        """"Turn if you need to": leave to turn, which facing someone does anyway; leave for anything else
        is no command the plan could honour (refused, quoting it)."""
        facing = any(a in ("face", "greet") for f in frames for a in f.acts)
        for index, frame in enumerate(frames):
            if not frame.has("permission"):
                continue
            same = [k for k in (index - 1, index + 1) if 0 <= k < len(frames)
                    and frames[k].span.sentence == frame.span.sentence and not frames[k].has("permission")]
            if not same:
                raise Refusal(f"I did not understand '{frame.text}': say what to do")
            target = frames[same[0]]
            roles = {v.sense.role for v in target.verbs}
            if not (facing and roles and roles <= {"spin", "face"} and not target.places and target.cond is None):
                said = " ".join(w for w in [*frame.span.lead, *frame.words] if w not in (",", "and", "but"))
                raise Refusal(f"I did not understand '{target.text} {said}': say whether to do it")
            target.flags.add("permission")
            said = " ".join(w for w in [*frame.span.lead, *frame.words] if w not in (",", "and", "but"))
            self.notes.append(f"read '{target.text} {said}' as leave to turn (facing someone turns the robot)")
        return [f for f in frames if not f.has("permission")]

    def _after_the_last(self, cond: Cond, container: list[Step]) -> None:
        """"After the third one, go to X": only after the last of three rounds (what follows comes then)."""
        last = container[-1] if container else None
        count = last.count if isinstance(last, (Loop, PendingTour)) else None
        if cond.count == -1 and count is not None or count is not None and count == cond.count:
            self.used_values.add(float(cond.count))
            return
        raise Refusal(f"I did not understand '{cond.words}': say what to do after all of the rounds, or which "
                      f"stop to add")

    def _after_asides(self, frames: list[Frame]) -> list[Frame]:
        """"Do the round (A, B, C) twice, then ...": a count right after a parenthesis is the clause's before it."""
        out: list[Frame] = []
        for index, frame in enumerate(frames):
            nxt = frames[index + 1] if index + 1 < len(frames) else None
            if frame.exclude_lap is not None and not (frame.verbs or frame.places or frame.excluded or frame.things
                                                      or frame.cond or frame.flags) and nxt is not None \
                    and nxt.excluded and nxt.exclude_lap is None:
                nxt.exclude_lap = frame.exclude_lap  # "on the second, leave out the lab"
                continue
            before = [f for f in frames[:index] if not f.span.aside]
            if index >= 2 and not [w for w in frame.span.lead if w not in (",", "-", "--")] \
                    and self._only_quantity(frame) and frame.seconds is None:
                listed = frames[index - 1]
                bare = not listed.verbs and listed.destinations and not listed.span.lead and listed.cond is None
                if listed.span.aside and before and before[-1].count is None and not before[-1].span.aside:
                    _merge_quantity(frame, before[-1])
                    continue
                tour = frames[index - 2]
                if bare and tour.tour is not None and tour.count is None and not tour.destinations:
                    _merge_quantity(frame, tour)  # "do the standard loop - A, B, C - three times"
                    continue
            out.append(frame)
        return out

    @staticmethod
    def _only_stop(frame: Frame) -> bool:
        """"stop", "give up", "quit patrolling": a stop of what runs, with nothing else to do."""
        return frame.has("stop") and not frame.destinations and frame.cond is None and frame.seconds is None \
            and all(v.gerund for v in frame.verbs)

    @staticmethod
    def _only_quantity(frame: Frame) -> bool:
        return frame.cond is None and not frame.verbs and not frame.places and not frame.things and not frame.tour \
            and (frame.seconds is not None or frame.count is not None) and not (frame.flags - {"vague"})

    def _delay(self, frame: Frame, container: list[Step], trailing: bool) -> None:
        """"after 20 seconds, go ..." (a wait first); "go to the lab after 10 seconds" (a wait before it)."""
        wait = self._wait(float(frame.seconds or 0))
        if trailing and self.last_frame is not None and self.last_frame[0] is container:
            container.insert(self.last_frame[1], wait)
        else:
            container.append(wait)
        frame.seconds = None
        if self._has_action(frame):
            self._action(frame, container)

    def _group_end(self, frames: list[Frame], i: int) -> int:
        """Where the steps a condition gates end: at the next condition, or at a "then" that drives
        somewhere new after the gated steps ("if you see someone there, wait until they leave, *then
        go to the lab*", "... wait until they leave *before going to the lab*": the lab is visited
        either way)."""
        first = i
        while i < len(frames):
            cond = frames[i].cond
            if cond is not None and cond.kind in ("seen", "unseen", "failed", "otherwise", "pro") \
                    and cond.lead not in ("until", "while"):
                break
            if i > first and {"then", "before"} & frames[i].span.tags and self._drives_on(frames[i]) \
                    and not self._else_follows(frames, first - 1, i):
                break
            i += 1
        return i

    def _else_follows(self, frames: list[Frame], gate: int, i: int) -> bool:
        """"If they show up, face them, then come home. If nobody shows, go to the stairs": when the
        next condition is the other case of the same one, the drive after "then" is part of this case
        (the robot goes home only if someone came)."""
        cond = frames[gate].cond if gate >= 0 else None
        nxt = next((f.cond for f in frames[i:] if f.cond is not None and f.cond.lead not in ("until", "while")),
                   self.next_cond)  # (the next sentence's, when this one has no other)
        if cond is None or nxt is None:
            return False
        return nxt.kind == "otherwise" or {cond.kind, nxt.kind} == {"seen", "unseen"}

    def _drives_on(self, frame: Frame) -> bool:
        """A clause that only drives on to a named waypoint ("then go to the lab entrance")."""
        return frame.cond is None and frame.relative is None and bool(frame.destinations) and bool(frame.verbs) \
            and all(v.sense.role == "navigate" for v in frame.verbs) and not frame.flags

    # ------------------------------------------------------------------ references

    def _remark(self, frame: Frame) -> None:
        named = []
        for mention in frame.mentions:
            entity = mention.entity
            if isinstance(entity, Place) and entity.kind == "waypoint":
                self.places_said.append(entity.name)
                named.append(entity.said)
            elif isinstance(entity, Thing) and entity.kind == "class":
                self.things_said.append(("person" if entity.name == self.entities.person else "thing", entity.name))
                named.append(entity.said)
        for noun in frame.unknown_nouns:
            self.things_said.append(("unknown", noun))
        if named:
            self.notes.append(f"read '{frame.text}' as a remark (no step of its own)")

    def _thing(self, thing: Thing | None, frame: Frame | None = None) -> str:
        """The detection class a thing names (a pronoun: the one said before)."""
        if thing is None:
            if frame is not None:
                thing = next((t for _, t in frame.things), None)
            if thing is None:
                return self._person_default()
        if thing.kind == "class":
            if thing.unchecked:
                note = f"the detector reports any {thing.name}; '{thing.unchecked}' is not checked"
                if note not in self.notes:
                    self.notes.append(note)
            if thing.count is not None and thing.count > 1:
                raise Refusal(f"this robot has no skill for counting ('{thing.said}'): it sees whether a "
                              f"{thing.name} is in view, not how many")
            self.things_said.append(("person" if thing.name == self.entities.person else "thing", thing.name))
            return thing.name
        if thing.kind == "unknown":
            raise Refusal(f"'{thing.said}' is not something this robot can detect; it detects "
                          f"{', '.join(self.entities.classes)}")
        wanted = "person" if thing.name == "person" else "thing"
        for kind, name in reversed(self.things_said):
            if kind == "unknown" and (wanted == "person" or thing.said in ("it", "one")):
                raise Refusal(f"'{name}' is not something this robot can detect; it detects "
                              f"{', '.join(self.entities.classes)}")
            if kind == wanted or (wanted == "thing" and kind == "person" and thing.said not in ("it",)):
                return name
        if wanted == "person":
            return self._person_default()
        raise Refusal(f"I did not understand what '{thing.said}' is; say what to look for "
                      f"({', '.join(self.entities.classes)})")

    def _person_default(self) -> str:
        if self.entities.person is None:
            raise Refusal("the request speaks of a person, but this robot's contract names no person class")
        return self.entities.person

    def _places(self, frame: Frame) -> list[str]:
        """The waypoints a frame drives to, in order (references resolved)."""
        places = [p for p in frame.destinations]
        source = frame.source
        if source is not None and source.kind == "waypoint" and source.name != self._end_place(self.top):
            places.insert(0, source)  # "from the west end to the east end": start there
        explicit = [p for p in places if p.kind == "waypoint"]
        out: list[str] = []
        vias = {id(p) for _, prep, p in frame.places if prep in ("via", "through", "by way of")}
        for place in places:
            if place.kind == "group" and explicit and all(p.name in place.members for p in explicit):
                continue  # "walk the hallway from the west end to the east end"
            names = self._resolve(place, frame, len(places))
            if id(place) in vias and out:
                out[-1:-1] = names  # "go to the vending machine via the kitchen": the kitchen on the way
            else:
                out.extend(names)
        stops = _dedupe(out)
        half = len(stops) // 2
        if frame.has("each_time") and half and len(stops) % 2 == 0 and stops[:half] == stops[half:] \
                and any(prep == "between" for _, prep, _ in frame.places):
            out = stops[:half]  # "patrol between A and B: ..., A to B each time": which way each lap goes
        if frame.has("reverse_order"):
            out.reverse()  # "visit A, B and C, in reverse order"
        return out

    def _resolve(self, place: Place, frame: Frame, n: int) -> list[str]:
        if place.kind == "waypoint":
            if place.note and place.note not in self.notes:
                self.notes.append(place.note)
            self.places_said.append(place.name)
            return [place.name]
        if place.kind == "group":
            if place.count is not None and place.count != len(place.members):
                raise Refusal(f"'{place.said}' names {len(place.members)} waypoints "
                              f"({', '.join(place.members)}), not {place.count}")
            plural = place.name.endswith("s") or place.count or frame.tour or "patrol" in frame.acts \
                or frame.has("pan")
            if not plural and not self._tour_like(frame):
                raise Refusal(f"'{place.said}' could be {' or '.join(place.members)}; say which one")
            return list(place.members)
        if place.kind == "all":
            return list(place.members)
        if place.kind == "unclear":
            raise Refusal(f"'{place.said}' could be {' or '.join(place.members)}; say which one")
        if place.kind == "there":
            if not self.places_said:
                raise Refusal(f"I did not understand where '{place.said}' is; name the waypoint")
            return [self.places_said[-1]]
        if place.kind == "first":
            visited = self._visited()  # "then back to the first place": the first stop of the plan
            if not visited:
                raise Refusal(f"there is no '{place.said}' yet in the plan")
            return [visited[0]]
        if place.kind == "previous":
            visited = self._visited()
            if len(visited) < 2:
                raise Refusal(f"there is no '{place.said}' yet in the plan")
            return [visited[-2]]
        if place.kind == "back":
            source = frame.source
            said = [(prep, p) for _, prep, p in frame.places]
            if source is None and len(said) >= 3 and said[0][0] == "" and said[1][0] in ("to", "over to") \
                    and said[0][1].kind == "waypoint":
                source = said[0][1]  # "west hallway to east hallway and back": back to the west hallway
            if source is not None and source.kind == "waypoint":
                return [source.name]
            return [self._start_place(place)]
        if place.kind == "start":
            return [self._start_place(place)]
        raise Refusal(f"I did not understand '{place.said}'")

    def _start_place(self, place: Place) -> str:
        if self.start is not None:
            self.notes.append(f"'{place.said}' read as {self.start}, where the robot stands now")
            return self.start
        self.uses_start = True
        return START

    def _tour_like(self, frame: Frame) -> bool:
        return bool(frame.tour) or any(a in ("patrol", "tour", "visit") for a in frame.acts) or frame.has("pan")

    def _visited(self, steps: list[Step] | None = None) -> list[str]:
        out: list[str] = []
        for step in steps if steps is not None else self.top:
            if isinstance(step, Go):
                out.append(step.place)
            elif isinstance(step, (Loop, Timed, Until)):
                out.extend(self._visited(step.body))
            elif isinstance(step, Guard):
                out.extend(g.place for g in step.legs)
            elif isinstance(step, Retry):
                out.append(step.goal.place)
            elif isinstance(step, PendingTour):
                out.extend(step.members)
        return out

    # ------------------------------------------------------------------ plain actions

    @staticmethod
    def _has_action(frame: Frame) -> bool:
        return bool(frame.verbs or frame.places or frame.tour or frame.flags - {"vague", "first", "attempt"})

    def _is_reaction(self, frame: Frame) -> bool:
        return frame.has("stop") or any(a in ("wait", "face", "greet") for a in frame.acts)

    def _action(self, frame: Frame, container: list[Step]) -> None:
        before = len(container)
        steps = self._steps(frame, container)
        if frame.has("at_each"):
            self._at_each(frame, steps, container)
            self.last_frame = (container, before)
            return
        lead = " ".join(w for w in frame.span.lead if w not in ("and", ","))
        said = [k for k in self.frame_at if k < frame.span.index]  # "that": the step said last, wherever it went
        target = self.frame_at[max(said)] if said else self.last_frame
        if lead in ("but first", "before that", "before you do that", "but before that", "first") \
                and target is not None and target[0] is container:
            index = target[1]
            container[index:index] = steps
            for key, (where, start) in self.frame_at.items():
                if where is container and start >= index:
                    self.frame_at[key] = (where, start + len(steps))
        else:
            container.extend(steps)
        self.last_frame = (container, before if not (lead and target is not None and target[0] is container
                                                    and lead in ("but first", "before that", "before you do that",
                                                                 "but before that", "first")) else target[1])
        self.frame_at[frame.span.index] = self.last_frame

    def _at_each(self, frame: Frame, steps: list[Step], container: list[Step]) -> None:
        """"doing a full turn at each": the steps after every stop of the tour just before them."""
        lead = 0
        while lead < len(steps) and isinstance(steps[lead], Go):
            lead += 1  # "... and then the lab, doing a full turn at each": the lab is a stop too
        gos, actions = steps[:lead], steps[lead:]
        stops = 0
        while stops < len(container) and isinstance(container[len(container) - 1 - stops], Go):
            stops += 1
        tour = container[len(container) - stops:] + gos
        if len(tour) < 2 or not actions or not all(isinstance(s, Motion) for s in actions):
            raise Refusal(f"I did not understand which stops '{frame.text}' means: say where to do it")
        del container[len(container) - stops:]
        for go in tour:
            container.append(go)
            container.extend(copy.deepcopy(actions))

    last_frame: tuple[list[Step], int] | None = None
    frame_at: dict[int, tuple[list[Step], int]]
    _in_reaction = False
    sentence_begin = 0
    previous_begin = 0

    def _steps(self, frame: Frame, container: list[Step]) -> list[Step]:
        """The steps one frame adds (it may also change the steps before it)."""
        if "search" in frame.acts and "spin" in frame.acts and frame.things:
            # "spin left and look for a person": the turn is how it looks, one search
            frame.verbs = [v for v in frame.verbs if v.sense.act != "spin"]
        acts = frame.acts
        out: list[Step] = []
        if frame.has("either"):
            raise Refusal(f"I did not understand '{frame.text}': say which place (or what to do if one of them "
                          f"fails)")
        if frame.count is not None and not frame.count_over and all(p.kind in ("back", "start")
                                                                    for p in frame.destinations) and (
                frame.destinations or "return" in acts):
            frame.count_over = True  # "go to the lab and come back twice": the whole trip
        self._exclusions(frame)
        each = self._wait_at_each(frame)
        if each is not None:
            return each
        if self._during_trip(frame, container):
            return out
        if frame.first_place is not None:
            self._first(frame, container)
        if frame.has("stop") and frame.seconds and not frame.seconds_vague and not frame.destinations and (
                frame.seconds_prep in ("after", "in", "within") or frame.bounded) and all(v.gerund for v in frame.verbs):
            self._time_limit(frame.seconds, frame.text, container)  # "... and stop after two minutes"
            return out
        if frame.has("give_up") and frame.seconds:
            raise Refusal(f"I did not understand '{frame.text}': say what to give up after how long")
        if frame.has("give_up") and frame.attempts is not None and not frame.destinations and not acts \
                and self._last_go(container) is not None:
            self._attempts_on(self._last_go(container), frame, container)  # "stop trying after two goes"
            return out
        if frame.has("no_retry") and not acts and not frame.destinations and container is self.top:
            raise Refusal(f"I did not understand '{frame.text}': say what should fail first")
        if frame.has("give_up") and (frame.destinations or container is self.top and not isinstance(
                container[-1] if container else None, (Retry, Until, Timed, Loop))) and not acts:
            # "forget it, go to the lab instead" (a correction?), "give up on the kitchen" with no drive to it
            # failing: nothing says what is given up
            raise Refusal(f"I did not understand '{frame.text}': say what to give up on, and what to do then")
        if frame.has("stop") and frame.verbs and all(v.gerund for v in frame.verbs) and not frame.seconds:
            return out  # "stop spinning": the gerund says what stops
        if frame.has("no_resume") or frame.has("stop") and not (frame.seconds and not frame.places):
            named = [p for p in frame.destinations if p.kind == "waypoint"]
            if named and frame.has("stop") and not frame.has("no_resume") and not acts:
                if frame.span.lead and self._in_reaction:
                    raise Refusal(f"I did not understand '{frame.text}'")
                return self._drive(frame, container)  # "stop at the vending machine": a visit
            if not acts:
                return out
        if frame.has("stay_in_place"):
            if any(isinstance(s, (Go, Loop)) for s in container[self.sentence_begin:]) and acts and "go" in acts:
                raise Refusal(f"I did not understand '{frame.text}': it says not to drive")
            if not acts:
                return out
        if frame.has("repeat") and "same" in frame.words and frame.destinations and not acts and frame.count is None:
            # "do one full turn at the stairs, then do the same at the west hallway": that action there
            last_go = max((k for k, step in enumerate(container) if isinstance(step, Go)), default=-1)
            actions = container[last_go + 1 :] if last_go >= 0 else []
            if actions and not any(isinstance(step, (Go, Loop)) for step in actions):
                flags = set(frame.flags)
                frame.flags -= {"repeat", "repeat_all", "next_one"}
                container.extend(self._steps(frame, container))
                frame.flags = flags
                container.extend(copy.deepcopy(actions))
                self.notes.append(f"read '{frame.text}' as the same {len(actions) == 1 and 'step' or 'steps'} "
                                  "at that place")
                return out
        if frame.has("repeat") or frame.count_over:
            if acts or frame.destinations:
                # "stairwell then lift, twice over": this clause's own steps, then the repeat
                count, frame.count = frame.count, None
                flags = set(frame.flags)
                frame.flags -= {"repeat", "repeat_all", "next_one"}
                over, frame.count_over = frame.count_over, False
                container.extend(self._steps(frame, container))
                frame.count, frame.flags, frame.count_over = count, flags, over
            self._repeat(frame, container)
            return out
        if frame.has("persist") and not acts and not frame.destinations:
            # "keep trying to reach the elevator, don't give up": attempts until it works
            go = self._last_go(container)
            if go is None:
                raise Refusal(f"I did not understand '{frame.text}': say what to keep trying")
            retry = next((a for a in self.alternatives if isinstance(a, Retry) and a.goal is go), None)
            if retry is None or retry.defaulted:
                retry = self._retry_on(go, container, -1)
                retry.attempts, retry.defaulted = -1, False
            return out
        if frame.has("retry") and not acts:
            # "retry twice if it fails": more attempts at the drive before
            go = self._last_go(container)
            if go is not None and not any(isinstance(a, Retry) and a.goal is go for a in self.alternatives):
                extra = frame.count if frame.count is not None else frame.attempts
                attempts = (extra + 1) if extra is not None else int(self.d["retries_when_unsaid"])
                retry = self._retry_on(go, container, attempts)
                retry.defaulted = extra is None
            return out
        if frame.has("resume") and not acts and not frame.destinations:
            return out
        if frame.tour is not None and not acts or "tour" in acts or "patrol" in acts and frame.tour is not None:
            return self._tour(frame, container)
        if frame.has("attempt") and frame.attempts is None and frame.count is not None and not frame.tour:
            frame.attempts, frame.count = frame.count, None
        nav = [v for v in frame.verbs if v.sense.role == "navigate"]
        other = [v for v in frame.verbs if v.sense.role != "navigate"]
        if not frame.verbs:
            if frame.has("allow"):
                return self._allow(frame, container)
            if frame.destinations and self.open_patrol is not None and container \
                    and container[-1] is self.open_patrol[0] and frame.span.sentence == self.open_patrol[1] \
                    and not frame.flags and frame.count is None and frame.seconds is None:
                # "patrol the kitchen, then the vending machine": more stops of the patrol
                self.open_patrol[0].body.extend(Go(p) for p in self._places(frame))
                return out
            if frame.destinations:
                return self._drive(frame, container)
            if frame.seconds and frame.has("stop"):
                return [self._wait(frame.seconds)]
            if frame.attempts is not None and self._last_go(container) is not None:
                self._attempts_on(self._last_go(container), frame, container)
                return out
            return out
        if frame.has("allow"):
            return self._allow(frame, container)
        if frame.has("each_time") and all(v.sense.role in ("backup", "wait") for v in frame.verbs) \
                and container and isinstance(container[-1], Loop) and container[-1].count > 1 \
                and not any(isinstance(s, Retry) for s in _all_steps(container[-1])):
            # "visit the lab three times, waiting 5 seconds each time": part of every round
            container[-1].body.extend(self._straight("backup", frame) if v.sense.role == "backup"
                                      else self._wait(frame.seconds or self.d["recovery_wait_s"]) for v in frame.verbs)
            return out
        if frame.has("each_time") and all(v.sense.role in ("backup", "wait") for v in frame.verbs):
            # "backing up a bit between attempts": the recovery after each failed try
            go = self._last_go(container)
            if go is not None:
                recovery = [self._straight("backup", frame) if v.sense.role == "backup"
                            else self._wait(frame.seconds or self.d["recovery_wait_s"]) for v in frame.verbs]
                retry = self._retry_on(go, container, 1)
                if retry.attempts == 1:
                    retry.attempts, retry.defaulted = int(self.d["retries_when_unsaid"]), True
                retry.recovery = recovery
                return out
        if nav and frame.forward:
            return [self._straight("forward", frame)]
        if nav and (frame.backward or not frame.destinations and frame.metres is not None and not frame.metres_prep
                    and any("back" in frame.words[v.pos:v.end] for v in nav)):
            return [self._straight("backup", frame)]  # "go back two metres": a distance, not a return
        first = frame.verbs[0]
        if nav and other and first.sense.role == "navigate":
            # "go wait by the snack machine": drive there, then do the rest there
            out.extend(self._drive(frame, container, verbs=nav, stay_there=False))
            frame.places = [p for p in frame.places if p[1] == "from"]
        elif nav and not other:
            return self._drive(frame, container)
        if frame.span.aside and self._restates(frame, container):
            return out
        if any(v.sense.role == "face" for v in other) and frame.things and frame.things[0][0] > 0 \
                and frame.words[frame.things[0][0] - 1] == "for" and self.lx.verbs.get(("watch", "for")):
            # "watch the entrance for visitors": waiting for them, not facing them
            watch = self.lx.verbs[("watch", "for")]
            other = [Verb(watch, v.pos, v.end) if v.sense.role == "face" else v for v in other]
            frame.verbs = [*nav, *other]
        faced = any(w in ("them", "him", "her", "person") for v in other if v.sense.role == "face"
                    for w in frame.words[v.pos : v.end])  # "track them for 10 seconds": someone to face
        if not frame.things and not faced and any(v.sense.role == "face" for v in other) and (
                frame.seconds is not None or any(p.kind == "there" for p in frame.destinations)):
            # "watch another 15 seconds there": keep watch (there is no one to face yet)
            watch = self.lx.verbs.get(("watch", "for"))
            if watch is not None:
                other = [Verb(watch, v.pos, v.end) if v.sense.role == "face" else v for v in other]
                frame.verbs = [*nav, *other]
        primary = [v for v in other if not v.gerund] or other
        secondary = [v for v in other if v.gerund and v not in primary]
        acts = [v.sense.act for v in primary]
        station = self._station(frame) if "check" not in acts else None
        if station is not None and not (out and isinstance(out[-1], Go) and out[-1].place == station):
            out.append(Go(station))
        if any(a in ("spin", "search", "pan", "half_turn") for a in acts) or (
                "wait" in acts and any(v.sense.role == "spin" for v in secondary)):
            spin_verb = next((v for v in [*primary, *secondary] if v.sense.role == "spin"))
            out.extend(self._spin(frame, spin_verb.sense.act, secondary))
            acts = [a for a in acts if a not in ("spin", "search", "pan", "half_turn", "wait")]
        for act in dict.fromkeys(acts):
            out.extend(self._other(act, frame, container, out))
        if secondary and any(v.sense.role == "backup" for v in secondary) and frame.has("each_time"):
            go = self._last_go(container)
            if go is not None:
                recovery = [self._straight("backup", frame)]
                self._attempts_on(go, frame, container, recovery=recovery)
        if frame.count is not None and frame.count > 1 and not frame.count_over and out \
                and not any(isinstance(s, Loop) and s.count == frame.count for s in out):
            # "back up 3 times", "greet them twice": the act that many times (at the place it is done)
            head = [s for s in out[:1] if isinstance(s, Go) and station is not None]
            out = head + [Loop(out[len(head):], frame.count)]
        return out

    def _during_trip(self, frame: Frame, container: list[Step]) -> bool:
        """"Go to the vending machine and back three times, pausing 5 seconds at the machine each time":
        a wait said as a participle (or "each time") at a stop of the trip just planned is made at that
        stop, inside the trip, not by driving there once more."""
        if not frame.verbs or not all(v.sense.role == "wait" for v in frame.verbs) or not frame.seconds \
                or not (all(v.gerund for v in frame.verbs) or frame.has("each_time")):
            return False
        at = [p for _, prep, p in frame.places if prep == "at" and p.kind == "waypoint"]
        last = container[-1] if container else None
        body, begin = (last.body, 0) if isinstance(last, Loop) else (container, self.sentence_begin)
        stops = [k for k in range(begin, len(body)) if isinstance(body[k], Go) and at and body[k].place == at[0].name]
        if len(at) != 1 or len(frame.places) != 1 or len(stops) != 1:
            return False
        body.insert(stops[0] + 1, self._wait(frame.seconds))
        return True

    def _finite_step(self, container: list[Step]) -> bool:
        """Whether the last step ends by itself (a drive, a turn by an angle said), not an open activity."""
        last = container[-1] if container else None
        if isinstance(last, Motion):
            return not (last.role == "spin" and last.open)
        return isinstance(last, (Go, Retry, Branch, IfSeen, Face, WaitGone)) or isinstance(last, Loop) and last.count != -1

    def _time_limit(self, seconds: float | None, said: str, container: list[Step]) -> None:
        """"... and stop after two minutes", "give up after 30 seconds": the activity before ends then."""
        last = container[-1] if container else None
        if last is None or self._finite_step(container) or isinstance(last, PendingTour):
            raise Refusal(f"I did not understand what to stop in '{said}': say how long to keep doing what")
        if isinstance(last, Motion) and last.role == "spin" and last.open:
            params = {k: v for k, v in last.params.items() if k != "angle"}
            params.setdefault("direction", "right" if float(last.params.get("angle", 1)) < 0 else "left")
            last = Motion("spin", params)  # "spin around and stop after 10 seconds": it turns that long
        if isinstance(last, Stay) and last.timeout is None:
            last.timeout = float(seconds or 0)  # "keep watch and give up after 30 seconds"
            return
        container[-1] = Timed([last], float(seconds or 0))

    def _restates(self, frame: Frame, container: list[Step]) -> bool:
        """"look around (just turn in place)": an aside that says the same act again adds nothing."""
        last = container[-1] if container else None
        roles = {v.sense.role for v in frame.verbs}
        if roles == {"spin"} and isinstance(last, (Motion, Pattern)) and (
                not isinstance(last, Motion) or last.role == "spin"):
            if isinstance(last, Motion) and frame.speed == "slow":
                last.params["speed"] = self.d["slow_turn"]
            return True
        return False

    def _other(self, act: str, frame: Frame, container: list[Step], out: list[Step]) -> list[Step]:
        if act in ("wait",):
            return [self._hold(frame)]
        if act == "watch":
            return [self._watch(frame)]
        if act in ("face", "greet"):
            return self._face(act, frame, container, out)
        if act in ("forward", "approach"):
            return [self._straight("forward", frame)]
        if act == "backup":
            return [self._straight("backup", frame)]
        if act == "check":
            if frame.destinations:
                return self._drive(frame, container)
            looked = next((t for _, t in reversed(frame.things) if t.kind == "class"), None)
            if looked is not None and not frame.cond:
                # "go to the kitchen and check for a backpack. If there is one, ...; if not, ...": a look,
                # whose cases the conditions after it give
                check = IfSeen(self._thing(looked), [])
                self.alternatives.append(check)
                return [check]
            raise Refusal(f"I did not understand '{frame.text}'; this robot checks for "
                          f"{', '.join(self.entities.classes)} while it does something else")
        return []

    # -- driving

    def _drive(self, frame: Frame, container: list[Step], verbs=None, stay_there: bool = True) -> list[Step]:
        acts = [v.sense.act for v in (verbs if verbs is not None else frame.verbs)]
        places = self._places(frame)
        if frame.seconds and frame.seconds_prep in ("in", "after"):
            delay = frame.seconds
            frame.seconds = None
            return [self._wait(delay), *self._drive(frame, container, verbs)]
        stay = [self._wait(frame.seconds)] if stay_there and frame.seconds and not frame.bounded and (
            not frame.seconds_vague or "for" in frame.words) and not (
            "patrol" in acts or frame.has("pan") or frame.count or frame.tour) else []
        if "finish" in acts:
            visited = self._visited(container)  # "... and end at the lab" after the lab: no second drive
            end = visited[-1] if visited else None
            return ([] if places and end == places[-1] else [Go(p) for p in places[-1:]]) + stay
        if not places:
            if "return" in acts:
                places = [self._start_place(Place("back", said="back"))]
            elif frame.has("resume") or frame.has("stay_in_place"):
                return []
            elif frame.route_name:
                # "run the length of the corridor three times (each lap = A, then B)": a route defined after
                count = frame.count if frame.count is not None else (-1 if "patrol" in acts or frame.has("forever")
                                                                     else None)
                pending = PendingTour(frame.route_name, count, [], sentence=frame.span.sentence, named=True)
                self.pending = pending
                return [pending]
            else:
                raise Refusal(f"I did not understand where to go in '{frame.text}'; this robot drives to "
                              f"{', '.join(self.entities.waypoints)}")
        if frame.route_name:
            self.notes.append(f"read '{frame.route_name}' as the name of the stops said after it")
        legs: list[Step] = [Go(p) for p in _dedupe(places)]
        if frame.seconds and frame.bounded and not frame.count and not frame.tour and "patrol" not in acts \
                and frame.attempts is None:
            seconds, frame.seconds = frame.seconds, None  # "get to the elevator within 15 seconds": a deadline
            return [Timed(legs, seconds, deadline=True)]
        repeats = frame.count
        forever = any(v.forever for v in frame.verbs) or frame.has("forever")
        patrol = "patrol" in acts or frame.has("pan") or forever and len(legs) > 1
        if frame.count is not None and frame.bounded and frame.attempts is None:
            frame.attempts, frame.count = frame.count, None  # "go to the kitchen 3 times max"
        if frame.has("attempt") and frame.has("forever") and frame.attempts is None:
            frame.attempts = -1  # "keep trying to reach the elevator"
        if frame.attempts is not None or frame.has("attempt") and frame.count is not None:
            attempts = frame.attempts if frame.attempts is not None else frame.count
            steps: list[Step] = list(legs[:-1])
            last = legs[-1]
            assert isinstance(last, Go)
            steps.append(Retry(last, int(attempts if attempts is not None else 1)))
            self.alternatives.append(steps[-1])  # type: ignore[arg-type]
            return steps
        if repeats is not None and repeats != 1:
            return [self._timed(frame, Loop(legs, repeats))]
        if repeats is not None and repeats != 1 and frame.has("listed"):
            loop = Loop(legs, repeats)
            self.open_patrol = (loop, frame.span.sentence)  # "run the north wing three times: A, then B"
            return [loop]
        if patrol and repeats is None:
            loop = Loop(legs, -1)
            self.open_patrol = (loop, frame.span.sentence)
            return [self._timed(frame, loop)]
        if frame.seconds and not frame.seconds_vague and patrol:
            return [Timed([Loop(legs, -1)], frame.seconds)]
        return legs + stay  # "go to the kitchen for 5 minutes": stay there that long

    def _timed(self, frame: Frame, step: Loop) -> Step:
        if frame.seconds and not frame.seconds_vague:
            return Timed([step], frame.seconds)
        return step

    def _end_place(self, steps: list[Step]) -> str | None:
        visited = self._visited(steps)
        return visited[-1] if visited else self.start

    def _last_go(self, container: list[Step]) -> Go | None:
        for step in reversed(container):
            if isinstance(step, Go):
                return step
            if isinstance(step, Retry):
                return step.goal
            if isinstance(step, (Loop, Timed, Until)):
                found = self._last_go(step.body)
                if found is not None:
                    return found
            if isinstance(step, Guard):
                return step.legs[-1]
        return None

    def _station(self, frame: Frame) -> str | None:
        for _, prep, place in frame.places:
            if prep in ("at", "by", "near", "in", "in front of", "next to", "outside", "beside", "to", "over to", ""):
                if place.kind == "start":
                    return None  # "wait here"
                if place.kind == "there":
                    return None  # "watch another 15 seconds there": where it already is
                resolved = self._resolve(place, frame, 1)
                if len(resolved) > 1:
                    raise Refusal(f"I did not understand which one of {', '.join(resolved)} '{place.said}' means "
                                  f"in '{frame.text}'")
                return resolved[0]
        return None

    def _wait_at_each(self, frame: Frame) -> list[Step] | None:
        """"Pause at every waypoint for 3 seconds": a visit to each, with the wait there."""
        roles = {v.sense.role for v in frame.verbs}
        if not frame.seconds or not (roles == {"wait"} or not frame.verbs and frame.has("stop")):
            return None
        at = [p for _, prep, p in frame.places if prep in ("at", "by", "in") or prep in ("of", "") and frame.has("at_each")]
        if len(at) != 1 or len(frame.places) != 1 or at[0].kind not in ("all", "group"):
            return None
        names = self._resolve(at[0], frame, 1)
        if len(names) < 2:
            return None
        frame.flags.discard("at_each")  # "wait at each of the entrances": said by the visits themselves
        return [step for name in names for step in (Go(name), self._wait(frame.seconds))]

    def _straight(self, role: str, frame: Frame) -> Motion:
        if not self.lx.has(role):
            raise Refusal(f"this robot has no skill to drive {'forward' if role == 'forward' else 'backwards'}")
        default = self.d["forward_m"] if role == "forward" else self.d["backup_m"]
        return Motion(role, {"distance": frame.metres if frame.metres is not None else default})

    def _wait(self, seconds: float) -> Motion:
        return Motion("wait", {"seconds": seconds})

    def _hold(self, frame: Frame) -> Step:
        thing = next((t for _, t in frame.things), None)
        if thing is not None:
            # "wait up to 2 minutes for a chair to appear"
            return WaitFor(self._thing(thing, frame), frame.seconds)
        if frame.seconds is not None and not frame.bounded:
            return self._wait(frame.seconds)
        if frame.seconds is not None:
            return Stay(watch=True, klass=None, timeout=frame.seconds)
        return Stay()

    def _watch(self, frame: Frame) -> Step:
        thing = next((t for _, t in frame.things), None)
        if frame.has("until_gone"):
            return WaitGone(self._thing(thing, frame))  # "wait for them to go"
        if thing is None and not frame.has("next_one"):
            if frame.seconds is not None and frame.span.lead != ["another"] and not frame.count_more \
                    and not self._watched():
                return self._wait(frame.seconds)  # "wait for a bit"
            klass = self._watched()
            if klass is None:
                return Stay(watch=True, timeout=frame.seconds)
            return WaitFor(klass, frame.seconds)
        if frame.has("next_one"):
            # "wait for the next visitor": that class (else the one watched before)
            return Stay(watch=True, klass=self._thing(thing, frame) if thing is not None and thing.kind == "class"
                        else self._watched())
        return WaitFor(self._thing(thing, frame), frame.seconds)

    def _watched(self) -> str | None:
        for kind, name in reversed(self.things_said):
            if kind in ("person", "thing"):
                return name
        return None

    def _face(self, act: str, frame: Frame, container: list[Step], out: list[Step]) -> list[Step]:
        klass = self._thing(next((t for _, t in frame.things), None), frame)
        seconds = frame.seconds
        if seconds is None and (act == "greet" or frame.has("vague")):
            seconds = self.d["brief_face_s"]
        face = Face(klass, seconds)
        previous = (out or container)[-1] if (out or container) else None
        if isinstance(previous, Face) and previous.klass == klass:
            if seconds is not None and previous.seconds is None:
                previous.seconds = seconds
            return []  # "turn toward them and keep facing them": one facing
        return [face]

    # -- turning

    def _spin(self, frame: Frame, act: str, secondary) -> list[Step]:
        if not self.lx.has("spin"):
            raise Refusal("this robot has no skill to turn in place")
        if frame.has("periodic"):
            return [Pattern("sweep")]
        if act == "pan" or frame.has("pan"):
            return [Pattern("pan")]
        speed = self.d["slow_turn"] if frame.speed == "slow" else self.d["fast_turn"] if frame.speed == "fast" else None
        params: dict[str, float | str] = {}
        if speed is not None:
            params["speed"] = speed
        sign = -1.0 if frame.direction == "right" else 1.0
        thing = next((t for _, t in frame.things), None)
        if act == "search" and thing is not None:
            klass = self._thing(thing, frame)
            params["direction"] = frame.direction or "left"
            if frame.seconds is not None and not frame.seconds_vague:
                # "look for a backpack for up to 10 seconds": the search has that long (its cases may follow)
                timed = Timed([Until(klass, [Motion("spin", params)])], frame.seconds)
                self.alternatives.append(timed)  # type: ignore[arg-type]
                return [timed]
            return [Until(klass, [Motion("spin", params)])]
        if frame.radians is not None:
            params["angle"] = round(sign * frame.radians, 2)
            return [Motion("spin", params)]
        if frame.seconds is not None and not frame.seconds_vague:
            params["direction"] = frame.direction or "left"
            return [Timed([Motion("spin", params)], frame.seconds)]
        verb_words = {frame.words[v.pos] for v in frame.verbs if v.sense.role == "spin" and v.pos < len(frame.words)}
        if act == "half_turn" or (frame.count is None and "half" in frame.words):
            angle = self.d["half_turn"]
        elif frame.direction and verb_words & set(self.lx.words("quarter_turn_verbs")):
            angle = self.d["quarter_turn"]  # "turn left": a quarter turn
        else:
            angle = self.d["full_turn"]
        params["angle"] = round(sign * angle, 2)
        motion = Motion("spin", params, open=act not in ("half_turn",))
        if frame.count is not None and frame.count > 1:
            return [Loop([motion], frame.count)]
        return [motion]

    # ------------------------------------------------------------------ tours, repeats, exclusions

    def _tour(self, frame: Frame, container: list[Step]) -> list[Step]:
        tour = frame.tour
        if tour is not None and any(prep == "of" for _, prep, _ in frame.places):
            # "two rounds of kitchen entrance -> elevator": the places of the round
            frame.places = [(pos, "" if prep == "of" else prep, p) for pos, prep, p in frame.places]
        places = self._places(frame) if frame.destinations else []
        if not places and tour is not None and tour.scope is not None:
            places = self._resolve(tour.scope, frame, 1)  # "a tour of the hallway"
            frame.places = [(0, "", tour.scope)]
        said = " ".join([*tour.modifiers, tour.noun, *(["of", tour.name] if tour.name else [])]) if tour else frame.text
        if tour is not None and tour.definition and self._defining(container, places):
            return []
        if tour is not None and tour.definition and places and frame.count is None:
            # "each round goes A, then B" before "do three rounds": the round, counted when it is used
            pending = PendingTour(said, None, list(places), defined=True, known=True,
                                  sentence=frame.span.sentence, definition=True)
            self.pending = pending
            return [pending]
        defined = next((s for s in reversed(container) if isinstance(s, PendingTour) and s.definition
                        and s.count is None), None)
        if defined is not None and not places and frame.count is not None and tour is not None and not tour.name:
            defined.count = frame.count  # "... then do three rounds": of the round defined before
            return []
        scope = [p for p in frame.destinations if p.kind in ("group", "all")]
        if places and not (scope and len(places) == len(scope[0].members) and len(frame.destinations) == 1):
            count = frame.count if frame.count is not None else (
                -1 if "patrol" in frame.acts and frame.tour is None else 1)
            if frame.has("forever"):
                count = -1
            step: Step = Loop([Go(p) for p in _dedupe(places)], count) if count != 1 else None  # type: ignore[assignment]
            if step is None:
                return [Go(p) for p in _dedupe(places)]
            if frame.has("listed") and isinstance(step, Loop):
                self.open_patrol = (step, frame.span.sentence)  # "... of the west wing: A, then B": more stops
            if frame.seconds and not frame.seconds_vague and isinstance(step, Loop):
                step = Timed([step], frame.seconds)
            return [step]
        if not places and frame.route_name and not (tour and tour.name):
            said = frame.route_name  # "tour the server room": a route by a name the map does not have
        pending = PendingTour(said, frame.count, list(places), known=bool(places), sentence=frame.span.sentence,
                              named=bool(tour and tour.name) or bool(frame.route_name and not places))
        self.pending = pending
        return [pending]

    def _materialize(self, container: list[Step]) -> None:
        """A round whose stops were said, before a condition on it ("Do the round (A, B). If someone blocks
        you, wait, then carry on."): the drives themselves, so the condition can guard or end them."""
        last = container[-1] if container else None
        if isinstance(last, PendingTour) and last.members and not (last.definition and last.count is None):
            if last.named:
                self.notes.append(f"read '{last.said}' as the route {' -> '.join(_dedupe(last.members))}")
            container[-1] = Loop([Go(p) for p in _dedupe(last.members)], last.count if last.count is not None else 1)
            if self.pending is last:
                self.pending = None

    def _defining(self, container: list[Step], places: list[str]) -> bool:
        """"One round = A, then B": the waypoints of the tour said just before."""
        target = next((s for s in reversed(container) if isinstance(s, PendingTour)), None)
        if target is None:
            return False
        target.members = list(places)
        target.defined = True
        self.pending = target
        return True

    def _absorb(self, frame: Frame) -> bool:
        """A list of places straight after a tour that named none: the tour's waypoints."""
        pending = self.pending
        assert pending is not None
        if frame.verbs or frame.cond is not None or not frame.destinations or frame.excluded:
            if frame.tour is not None and frame.tour.definition and not frame.verbs:
                places = self._places(frame)
                pending.members = list(places)
                pending.defined = True
                pending.sentence = frame.span.sentence
                return True
            return False
        if pending.defined and frame.span.sentence != pending.sentence:
            return False  # "(each lap = A, then B). Back to the entrance ...": the list of stops was said
        if pending.named and not pending.members and "then" in frame.span.tags and not frame.span.aside:
            return False  # "tour the server room, then the kitchen": a stop after it, not its stops
        places = self._places(frame)
        pending.sentence = frame.span.sentence
        if pending.defined or (pending.members and not pending.known):
            pending.members.extend(places)
        else:
            pending.members = list(places)
        pending.defined = True
        if frame.count is not None and pending.count is None:
            pending.count = frame.count
        if frame.first_place is not None:
            self._first(frame, [pending])
        return True

    def _repeat(self, frame: Frame, container: list[Step]) -> None:
        if frame.has("repeat_all") or (frame.has("next_one") and frame.has("repeat") and "all" in frame.words):
            scope_start = 0
        elif frame.has("next_one"):
            scope_start = next((k for k in range(len(container) - 1, -1, -1)
                                if isinstance(container[k], (WaitFor, Until, Stay, Loop))), 0)
            if isinstance(container[scope_start] if container else None, Loop) and container[scope_start].count == -1:
                return  # already repeats for every visitor
        else:
            scope_start = self.sentence_begin if len(container) > self.sentence_begin else self._previous_sentence()
        body = container[scope_start:]
        if not body:
            raise Refusal(f"I did not understand what to repeat in '{frame.text}'")
        if frame.has("next_one") or frame.has("forever") or (frame.count is None and "again" not in frame.words
                                                            and frame.has("repeat") and not frame.count_over
                                                            and ("for" in frame.words or "keep" in frame.words
                                                                 or "continue" in frame.words)):
            # ("keep doing that (until ...)": for as long as nothing ends it)
            count = -1
        elif frame.count is not None:
            count = frame.count + (1 if frame.count_more else 0)
        else:
            count = 2
        if frame.has("next_one") and isinstance(body[0], Face):
            body.insert(0, WaitFor(body[0].klass))  # "face the visitor, then watch for the next one": wait for each
        del container[scope_start:]
        container.append(Loop(body, count))

    def _previous_sentence(self) -> int:
        return self.previous_begin

    def _first(self, frame: Frame, container: list[Step]) -> None:
        """"(kitchen first)": the loop (or list) before starts at that place."""
        place = frame.first_place
        assert place is not None
        names = self._resolve(place, frame, 1)
        for step in reversed(container):
            body = step.body if isinstance(step, Loop) else step.members if isinstance(step, PendingTour) else None
            if body is None:
                continue
            index = next((k for k, s in enumerate(body) if (s.place if isinstance(s, Go) else s) == names[0]), None)
            if index is None:
                raise Refusal(f"'{place.said} first' is not one of the places of the tour before")
            body[:] = body[index:] + body[:index]
            return
        # the places of this frame itself
        places = frame.places
        order = [p for p in places if p[2].kind == "waypoint" and p[2].name == names[0]]
        if not order and not any(isinstance(s, Go) and s.place == names[0] for s in container):
            raise Refusal(f"'{place.said} first' is not one of the places said")

    def _exclusions(self, frame: Frame) -> None:
        lap = frame.exclude_lap
        for place in frame.excluded:
            self.exclusions.append((place, lap, frame.text))
        if frame.has("exclude_nothing") and not frame.excluded:
            raise Refusal(f"I did not understand what to leave out in '{frame.text}'")

    # ------------------------------------------------------------------ conditions

    def _reaction(self, cond_frame: Frame, rest: list[Frame], container: list[Step]) -> list[Step]:
        """A condition and what to do then (the rest of its sentence)."""
        cond = cond_frame.cond
        assert cond is not None
        last = container[-1] if container else None
        that_time = cond_frame.has("in_that_time") or (cond.within is not None and cond.within < 0)
        if cond.kind in ("seen", "unseen") and that_time and isinstance(last, Motion) \
                and last.role == "wait" and cond.thing is not None:
            # "wait there 30 s. If you see a chair in that time, ...": the wait is a watch for one
            container[-1] = WaitFor(self._thing(cond.thing), float(last.params["seconds"]))
        if cond.kind in ("seen", "unseen") and not cond_frame.verbs:
            # "go to the vending machine; if you see somebody there, ...": looked for where the robot is
            cond_frame.places = [(pos, prep, p) for pos, prep, p in cond_frame.places if p.kind != "there"]
        where = [p for _, prep, p in cond_frame.places if prep in ("at", "in") and p.kind == "waypoint"]
        if cond.kind in ("seen", "unseen") and cond.lead == "if" and not cond_frame.verbs and len(where) == 1 \
                and len(cond_frame.places) == 1:
            # "if you see a chair at the lab, ...": look there, so go there first
            go = self._last_go(container)
            if go is None or go.place != where[0].name or container[-1] is not go:
                container.append(Go(where[0].name))
            cond_frame.places = []
        frames = ([cond_frame] if self._has_action(cond_frame) else []) + rest
        if cond.kind == "unseen":
            search = container[-1] if container else None
            if _timed_search(search) and not search.otherwise:  # type: ignore[union-attr]
                return self._fill(search.otherwise, [f for f in frames if not (f.has("give_up") and not f.verbs)])  # type: ignore[union-attr]
            if isinstance(search, Until) and cond.within and cond.within > 0 and (
                    cond.thing is None or cond.thing.kind == "pronoun" or self._thing(cond.thing) == search.klass):
                # "look around for a backpack; if you don't find one in 20 seconds, go home": the search has
                # that long, then the else-branch
                timed = Timed([search], cond.within)
                container[-1] = timed
                return self._fill(timed.otherwise, [f for f in frames if not (f.has("give_up") and not f.verbs)])
            if not (cond.within and cond.within > 0) and self._find_timed(self.top) is None and not any(
                    isinstance(b, Branch) and not b.otherwise for b in self.alternatives) \
                    and isinstance(container[-1] if container else None, Go):
                # "go to the lab; if nobody is there, go home": look once on arrival
                check = IfSeen(self._thing(cond.thing) if cond.thing is not None else self._person_default(), [])
                container.append(check)
                self.alternatives.append(check)
                return self._fill(check.otherwise, frames)
            branch = self._open_wait(container, cond)
            return self._fill(branch.otherwise, frames)
        if cond.kind == "failed" and cond.within and cond.within > 0 and container and isinstance(container[-1], Go):
            container[-1] = Timed([container[-1]], cond.within, deadline=True)  # "if it takes longer than 40 s, ..."
        if cond.kind in ("otherwise", "failed") and container and isinstance(container[-1], Timed) \
                and container[-1].deadline and not container[-1].otherwise:
            return self._fill(container[-1].otherwise, frames)  # "... within 15 s; if you're not there by then, ..."
        if cond.kind == "otherwise":
            target = self._alternative()
            if target is None and container and isinstance(container[-1], Go):
                # "reach the elevator in 15 s; if you can't, ...": the drive just said failed (a wait before
                # it is a delay, not a watch for someone)
                return self._failure(Cond("failed", "otherwise", words=cond.words), frames, container)
            if target is None and self._find_timed(self.top) is not None:
                target = self._open_wait(container, Cond("unseen", "otherwise"))
            if target is None and self._last_go(container) is not None:
                return self._failure(Cond("failed", "otherwise", words=cond.words), frames, container)
            if target is None:
                raise Refusal(f"I did not understand what 'otherwise' is the alternative to in "
                              f"'{cond_frame.text}'")
            if isinstance(target, Retry):
                return self._give_up(target, frames)
            if isinstance(target, (Branch, IfSeen)) and target.otherwise and not target.then:
                return self._fill(target.then, frames)  # "if nobody comes go home, otherwise face them"
            if _timed_search(target):
                return self._fill(target.otherwise if not target.otherwise else target.then, frames)
            return self._fill(target.otherwise, frames)
        if cond.kind == "failed":
            if not frames and any(isinstance(a, Retry) for a in self.alternatives):
                return container  # "retry twice if it fails": said already
            latest = self.alternatives[-1] if self.alternatives else None
            if container is self.top and not cond.place and isinstance(latest, Retry) and latest.give_up \
                    and isinstance(latest.give_up[-1], Go):
                container = latest.give_up  # "If you can't get there, try the stairs. If that fails too, go home."
            return self._failure(cond, frames, container)
        if cond.kind == "pro" and self.last_until is not None:
            return self._fill(container, frames)
        last = container[-1] if container else None
        if cond.kind == "seen" and cond.lead == "if" and isinstance(last, IfSeen) and not last.then \
                and not last.otherwise and self._thing(cond.thing) == last.klass:
            return self._fill(last.then, frames)  # "... check for a backpack. If there is one, stay there"
        if cond.kind == "seen" and cond.lead == "if" and _timed_search(last) and not last.then \
                and self._thing(cond.thing) == last.body[0].klass:
            return self._fill(last.then, frames)  # "look for someone for 20 s. If you find them, face them"
        if cond.kind == "seen" and cond.lead == "while" and not frames and isinstance(last, Face) \
                and last.klass == self._thing(cond.thing):
            return container  # "face them while they stay": facing lasts while they are in view
        return self._seen(cond, frames, container)

    def _fill(self, target: list[Step], frames: list[Frame]) -> list[Step]:
        for i, frame in enumerate(frames):
            if frame.cond is not None and frame.cond.lead == "until":
                self._until(frame.cond, target, frame)
                if self._has_action(frame):
                    self._action(frame, target)
                continue
            if frame.cond is not None and frame.cond.kind == "gone":
                self._gone(frame.cond, target)
            self._action(frame, target)
        return target

    def _open_wait(self, container: list[Step], cond: Cond) -> Branch:
        """The timed watch an "if nobody comes" is the else-branch of (made a branch)."""
        klass = self._thing(cond.thing) if cond.thing is not None and cond.thing.kind != "pronoun" \
            and cond.thing.said not in ("none", "nothing") else None
        for branch in reversed(self.alternatives):
            if isinstance(branch, Branch) and not branch.otherwise:
                if cond.within and cond.within > 0 and branch.test.timeout is None:
                    branch.test.timeout = cond.within
                return branch
        located = self._find_timed(self.top)
        if located is not None:
            holder, index = located
            step = holder[index]
            timeout = step.timeout if isinstance(step, (Stay, WaitFor)) else step.params["seconds"]  # type: ignore[union-attr]
            test = WaitFor(getattr(step, "klass", None) or klass or self._person_default(), timeout)  # type: ignore[arg-type]
            if cond.within and cond.within > 0:
                test.timeout = cond.within
            if test.timeout is None:
                raise Refusal(f"'if {cond.words or 'nobody comes'}' needs a time limit for the watch before it; "
                              f"say how long to wait")
            # "wait up to 2 minutes for a chair, then head home; if none appears, ...": the then-branch
            branch = Branch(test, then=holder[index + 1:])
            del holder[index + 1:]
            holder[index] = branch
            self.alternatives.append(branch)
            return branch
        if cond.within and cond.within > 0:
            branch = Branch(WaitFor(klass or self._person_default(), cond.within))
            container.append(branch)
            self.alternatives.append(branch)
            return branch
        raise Refusal(f"I did not understand '{cond.words}': it needs a watch with a time limit before it "
                      f"(say how long to wait)")

    def _find_timed(self, steps: list[Step]) -> tuple[list[Step], int] | None:
        """The last watch or wait with a time limit (searched into branches)."""
        for index in range(len(steps) - 1, -1, -1):
            step = steps[index]
            if isinstance(step, (Stay, WaitFor)) and step.timeout is not None:
                return steps, index
            if isinstance(step, Motion) and step.role == "wait":
                return steps, index
            if isinstance(step, Branch):
                inner = self._find_timed(step.otherwise) or self._find_timed(step.then)
                if inner is not None:
                    return inner
        return None

    def _alternative(self) -> Branch | Retry | IfSeen | None:
        for target in reversed(self.alternatives):
            if isinstance(target, Retry) and target.give_up is None:
                return target
            if isinstance(target, (Branch, IfSeen)) and not target.otherwise:
                return target
            if isinstance(target, (Branch, IfSeen)) and not target.then:
                return target
            if _timed_search(target) and not (target.then and target.otherwise):  # type: ignore[union-attr]
                return target
        return None

    def _failure(self, cond: Cond, frames: list[Frame], container: list[Step]) -> list[Step]:
        retry = next((a for a in reversed(self.alternatives) if isinstance(a, Retry) and a.give_up is None), None)
        go = self._last_go(container)
        if cond.place:
            go = next((g for g in reversed(_gos(self.top)) if g.place == cond.place), None)
            if go is None and not _gos(self.top) and container is self.top:
                go = Go(cond.place)  # "if the elevator is blocked, take the stairs": try the elevator first
                container.append(go)
                self.notes.append(f"'{cond.words}': the robot tries {cond.place} first")
            if go is None:
                raise Refusal(f"'{cond.words}': there is no drive to {cond.place} before it")
            if retry is not None and retry.goal is not go:
                retry = None
        latest = self.alternatives[-1] if self.alternatives else None
        if retry is not None and (retry.goal is go or go is None or latest is retry):
            said_retry = any(f.has("retry") for f in frames)
            if not said_retry and (cond.count is not None or retry.recovery or retry.attempts > 1 or
                                   "still" in cond.words or "all" in cond.words or "that" in cond.words):
                if cond.count is not None:
                    retry.attempts = cond.count
                    retry.defaulted = False
                return self._give_up(retry, frames)
        if go is None:
            raise Refusal(f"I did not understand what '{cond.words}' refers to: there is no drive before it")
        recovery: list[Step] = []
        retried = False
        attempts: int | None = cond.count
        after: list[Frame] = []
        persist = any(f.has("persist") and not f.verbs for f in frames)
        frames = [f for f in frames if not (f.has("persist") and not f.verbs and not f.destinations)]
        for frame in frames:
            if retried and frame.attempts is not None and not frame.verbs and not frame.destinations:
                attempts = frame.attempts  # "... and retry, up to 4 tries"
                continue
            if retried:
                after.append(frame)
                continue
            if frame.has("give_up") and not frame.verbs or frame.has("no_retry") and not frame.verbs \
                    and not frame.destinations:
                after.append(frame)  # "give up (on it)", "don't try again": the end of the tries
                continue
            if frame.has("attempt") and not frame.verbs and not frame.destinations:
                frame.flags.add("retry")  # "... back up and try once more"
            if frame.has("retry") or frame.attempts is not None:
                retried = retried or frame.has("retry") or frame.attempts is not None
                attempts = frame.attempts if frame.attempts is not None else attempts
                if frame.count is not None and frame.has("retry") and attempts is None:
                    attempts = frame.count + 1 if frame.count_more or "more" in frame.words else frame.count
                elif frame.has("retry") and attempts is None and ("more" in frame.words or "again" in frame.words):
                    attempts = 2
                steps = [s for s in self._steps(frame, recovery) if isinstance(s, Motion)]
                recovery.extend(steps)
                continue
            steps = self._steps(frame, recovery)
            if all(isinstance(s, (Motion, Stay)) for s in steps) and steps:
                recovery.extend(self._pause(s) for s in steps)
            else:
                after.append(frame)
        if persist and not retried:
            retried, attempts = True, attempts if attempts is not None else -1  # "if it fails, don't give up"
        if not retried:
            # "after two failed attempts, give up and ...": that many attempts; "if it fails, back up and go
            # home": what it says, in order, once the drive has failed
            retry = self._retry_on(go, container, cond.count or 1)
            if not recovery:
                return self._give_up(retry, frames)
            self._give_up(retry, after)
            retry.give_up = recovery + (retry.give_up or [])
            return retry.give_up
        defaulted = attempts is None
        if attempts is None:
            attempts = -1 if persist else int(self.d["retries_when_unsaid"])
            defaulted = not persist
        retry = self._retry_on(go, container, attempts)
        retry.recovery = recovery
        retry.defaulted = defaulted
        if after:
            return self._give_up(retry, after)
        return container

    def _pause(self, step: Step) -> Step:
        if isinstance(step, Stay):
            return self._wait(self.d["recovery_wait_s"])
        return step

    def _retry_on(self, go: Go, container: list[Step], attempts: int) -> Retry:
        for target in reversed(self.alternatives):
            if isinstance(target, Retry) and target.goal is go:
                target.attempts = attempts if attempts > 1 or attempts == -1 else target.attempts
                return target
        retry = Retry(go, attempts)
        if not _replace(self.top, go, retry):
            raise Refusal("I did not understand which drive to retry")
        self.alternatives.append(retry)
        return retry

    def _attempts_on(self, go: Go, frame: Frame, container: list[Step], recovery: list[Step] | None = None) -> None:
        retry = self._retry_on(go, container, int(frame.attempts or frame.count or self.d["retries_when_unsaid"]))
        if recovery:
            retry.recovery = recovery

    def _give_up(self, retry: Retry, frames: list[Frame]) -> list[Step]:
        give_up: list[Step] = []
        for frame in frames:
            if frame.excluded and all(p.kind == "there" or p.kind == "waypoint" and p.name == retry.goal.place
                                      for p in frame.excluded) and not frame.verbs:
                retry.skip = True
                continue
            if frame.has("resume") and not frame.verbs:
                retry.skip = True
                continue
            if frame.has("give_up") and not frame.verbs and all(
                    p.kind == "there" or p.kind == "waypoint" and p.name == retry.goal.place for p in frame.destinations):
                continue  # "give up (on the staircase)": the retry ends; what follows is the give-up
            if frame.has("no_retry") and not frame.verbs and not frame.destinations:
                if retry.attempts > 1 and not retry.defaulted:
                    raise Refusal(f"'{frame.text}' contradicts the attempts said before it")
                retry.attempts = 1
                continue
            self._fill(give_up, [frame])
        if give_up:
            retry.give_up = give_up
        elif retry.skip:
            retry.give_up = []
        return give_up

    def _allow(self, frame: Frame, container: list[Step]) -> list[Step]:
        """"give it 5 seconds" (a watch with a time limit), "give it two goes" (attempts)."""
        if frame.attempts is not None or frame.count is not None and frame.seconds is None:
            place = next((p for _, _, p in frame.places), None)
            go = self._go_named(place) if place is not None else self._go_of_it(container)
            if go is None:
                raise Refusal(f"I did not understand what to try in '{frame.text}'")
            self._retry_on(go, container, int(frame.attempts or frame.count or 1))
            return []
        if frame.seconds is not None:
            thing = next((t for _, t in frame.things), None)
            klass = self._thing(thing) if thing is not None and thing.kind != "pronoun" or (
                thing is not None and thing.name == "person") else None
            previous = container[-1] if container else None
            if isinstance(previous, Stay):
                container.pop()
            return [Stay(watch=True, klass=klass, timeout=frame.seconds)]
        raise Refusal(f"I did not understand '{frame.text}'")

    def _go_named(self, place: Place) -> Go | None:
        if place.kind == "there" and self.places_said:
            name = self.places_said[-1]
        elif place.kind == "waypoint":
            name = place.name
        else:
            return None
        return next((g for g in _gos(self.top) if g.place == name), None)

    def _go_of_it(self, container: list[Step]) -> Go | None:
        for name in reversed(self.places_said):
            go = next((g for g in _gos(self.top) if g.place == name), None)
            if go is not None:
                return go
        return self._last_go(container)

    def _until(self, cond: Cond, container: list[Step], frame: Frame) -> None:
        """"X until C": C ends the activity before it."""
        if cond.kind == "gone":
            self._gone(cond, container)
            return
        if cond.kind == "done":
            return
        if cond.kind == "succeed":
            go = self._last_go(container)
            if go is None:
                raise Refusal(f"I did not understand what to try '{_until_words(cond)}'")
            self._retry_on(go, container, -1)
            return
        if cond.kind != "seen":
            raise Refusal(f"I did not understand '{_until_words(cond)}'")
        klass = self._thing(cond.thing)
        if cond.qualifier:
            self.notes.append(f"the detector reports any {klass}; '{cond.qualifier}' is not checked")
        if not container:
            container.append(WaitFor(klass))
            return
        last = container[-1]
        if isinstance(last, Stay):
            container[-1] = WaitFor(klass, last.timeout)
        elif isinstance(last, Motion) and last.role == "spin" and (last.open or "direction" in last.params):
            params = {k: v for k, v in last.params.items() if k != "angle"}
            if "direction" not in params:
                params["direction"] = "right" if float(last.params.get("angle", 1)) < 0 else "left"
            container[-1] = Until(klass, [Motion("spin", params)])
        elif isinstance(last, Motion) and last.role == "wait":
            container[-1] = WaitFor(klass, float(last.params["seconds"]))
        elif isinstance(last, Pattern):
            last.forever = True
            container[-1] = Until(klass, [last])
        elif isinstance(last, (Loop, Timed, Until, Guard)):
            container[-1] = Until(klass, [last])
        elif isinstance(last, Go):
            k = len(container)
            while k > self.sentence_begin and isinstance(container[k - 1], Go):
                k -= 1
            k = min(k, len(container) - 1)
            body = container[k:]
            del container[k:]
            container.append(Until(klass, body))
        else:
            raise Refusal(f"I did not understand what to do '{_until_words(cond)}'")
        if isinstance(container[-1], Until):
            self.last_until = container[-1]  # type: ignore[assignment]

    def _gone(self, cond: Cond, container: list[Step]) -> None:
        """"until they leave" after facing them is how facing ends; after a wait, a wait till gone."""
        last = container[-1] if container else None
        if isinstance(last, Face):
            last.seconds = None if last.seconds is None else last.seconds
            return
        if isinstance(last, (Stay,)) or isinstance(last, Motion) and last.role == "wait":
            klass = self._thing(cond.thing)
            container[-1] = WaitGone(klass)
            return
        if isinstance(last, WaitGone):
            return
        # "once they have left, go home": the robot waits until none is in view, then goes on
        klass = self._thing(cond.thing)
        container.append(WaitGone(klass))
        self.notes.append(f"'{cond.words}' read as: wait until no {klass} is in view")

    def _seen(self, cond: Cond, frames: list[Frame], container: list[Step], arrived: bool = False) -> list[Step]:
        """``arrived``: the drive before is only how the robot got to where it watches (not interrupted)."""
        over = None
        if cond.repeat:
            for f in frames:
                if f.seconds_over and f.seconds is not None and not f.seconds_vague:
                    over, f.seconds = f.seconds, None  # "greet each one who comes, for two minutes"
        before = len(container)
        out = self._seen_steps(cond, frames, container, arrived)
        if over is not None:
            last = out[-1] if len(out) >= before and out else None
            if not (isinstance(last, Loop) and last.count == -1):
                raise Refusal(f"I did not understand what lasts {over:g} seconds in '{cond.words}'")
            out[-1] = Timed([last], over)
        return out

    def _seen_steps(self, cond: Cond, frames: list[Frame], container: list[Step], arrived: bool) -> list[Step]:
        klass = self._thing(cond.thing)
        if cond.qualifier:
            self.notes.append(f"the detector reports any {klass}; '{cond.qualifier}' is not checked")
        repeat_said = False
        for f in frames:
            if f.has("next_one") or f.has("repeat") and f.count is None:
                repeat_said = True
                f.flags -= {"next_one", "repeat", "repeat_all"}
        frames = [f for f in frames if not (f.has("next_one") is False and repeat_said and f.acts == ["watch"]
                                            and not f.things and not f.places)]
        stop = any(f.has("stop") or f.has("no_resume") for f in frames) or self.stays_after
        resume = any(f.has("resume") for f in frames) and not any(f.has("no_resume") for f in frames)
        repeat = cond.repeat or repeat_said
        reaction: list[Step] = []
        self._in_reaction = True
        try:
            self._fill(reaction, [f for f in frames if not (f.has("resume") and not f.verbs and not f.destinations)])
        finally:
            self._in_reaction = False
        reaction = [s for s in reaction if not (isinstance(s, Loop) and s.count == -1 and not s.body)]
        previous = container[-1] if container else None
        if isinstance(previous, Branch) and not previous.then and not previous.otherwise:
            previous = None
        timed = previous if isinstance(previous, (Stay, WaitFor)) and previous.timeout is not None else None
        if timed is not None:
            branch = Branch(WaitFor(timed.klass or klass, timed.timeout), then=_faces_only(reaction))
            container[-1] = branch
            self.alternatives.append(branch)
            return container
        if cond.within is not None and cond.within > 0:
            # "if a person shows up within a minute, face them": a watch with that time limit
            branch = Branch(WaitFor(klass, cond.within), then=_faces_only(reaction))
            container.append(branch)
            self.alternatives.append(branch)
            return container
        said = cond.words.split()
        there_is = cond.lead == "if" and said[1:3] in (["there", "is"], ["there", "are"]) and not cond.in_way
        # ("go to the vending machine; if there is a backpack, stay there": a look on arrival, not a watch
        # during the drive)
        motion = self._motion(previous) and not arrived and not there_is
        pauses = any(isinstance(s, (Motion, Stay)) and (not isinstance(s, Motion) or s.role == "wait")
                     or isinstance(s, WaitGone) for s in reaction)
        if motion and (resume or cond.lead == "while" or (repeat or cond.in_way) and not stop
                       and (isinstance(previous, (Loop, Timed, Guard)) or pauses)):
            face = next((s for s in reaction if isinstance(s, Face)), None)
            wait = next((s for s in reaction if isinstance(s, Motion) and s.role == "wait"), None)
            others = [s for s in reaction if not isinstance(s, (Face, Stay, WaitGone)) and not (
                isinstance(s, Motion) and s.role == "wait")]
            if others and not all(isinstance(s, Motion) for s in others):
                raise Refusal(f"I did not understand what to do when a {klass} is in the way "
                              f"('{cond.words}'): say whether to wait, to face them or to stop")
            if (repeat or resume or cond.in_way) and isinstance(previous, Go):
                # "visit the lab and the stairs; whenever someone is in the way, ...", "... then carry on":
                # every drive of the run
                k = len(container) - 1
                while k > 0 and isinstance(container[k - 1], Go):
                    k -= 1
                previous = Loop(container[k:], 1)
                del container[k:]
                container.append(previous)
            guarded = self._guarded(previous, klass, "steps" if others else "face" if face else "wait",
                                    float(wait.params["seconds"]) if wait else self.d["pause_s"])
            if others:
                for guard in [guarded, *(_all_steps(guarded))]:
                    if isinstance(guard, Guard):
                        guard.steps = [s for s in reaction if not isinstance(s, Stay)]  # ("..., and wait until
                        # they are gone": the drive resumes only then)
            container[-1] = guarded
            return container
        if stop and isinstance(previous, Motion) and previous.role == "spin":
            # "spin around, and if you see a person, stop spinning": the turn ends early
            container[-1] = Until(klass, [previous])
            container.extend(s for s in reaction if not isinstance(s, Stay))
            return container
        if motion and (stop or cond.in_way):
            container[-1] = Until(klass, [previous])
            self.last_until = container[-1]  # type: ignore[assignment]
            rest = [s for s in reaction if not isinstance(s, Stay)]
            if rest and self._finite(previous):
                container.append(IfSeen(klass, rest))
            else:
                container.extend(rest)
            return container
        timed_stay = float(previous.params["seconds"]) if isinstance(previous, Motion) and previous.role == "wait" \
            else previous.timeout if isinstance(previous, Stay) and previous.timeout else None
        if repeat and timed_stay and not any(f.span is not None and "then" in f.span.tags for f in frames):
            # "for the next minute, stay here and face each person who walks in": greeting for that long
            container[-1] = Timed([Loop([WaitFor(klass)] + [s for s in reaction if not isinstance(s, Stay)], -1)],
                                  timed_stay)
            return container
        if isinstance(previous, WaitFor) and previous.timeout is None and previous.klass == klass:
            previous = Stay(watch=True, klass=klass)  # "watch for visitors and face each one"
            container[-1] = previous
        if isinstance(previous, Stay) or isinstance(previous, Pattern) or (
                isinstance(previous, Motion) and previous.role == "spin" and previous.open) or (
                isinstance(previous, (Loop, Timed)) and not self._finite(previous)):
            if isinstance(previous, Stay):
                container.pop()
                body: list[Step] = [WaitFor(klass)] + reaction
            else:
                self._until(Cond("seen", "until", cond.thing), container, Frame(span=None))  # type: ignore[arg-type]
                body = [container.pop()] + reaction
            if repeat:
                container.append(Loop(body, -1))
            else:
                container.extend(body)
            return container
        if cond.lead in ("if", "in case", "should", "provided", "assuming", "if there") and not repeat:
            check = IfSeen(klass, reaction)
            container.append(check)
            self.alternatives.append(check)
            return container
        body = [WaitFor(klass)] + [s for s in reaction if not isinstance(s, Stay)]
        container.append(Loop(body, -1) if repeat else body[0])
        if not repeat:
            container.extend(body[1:])
        return container

    @staticmethod
    def _motion(step: Step | None) -> bool:
        if isinstance(step, Go):
            return True
        if isinstance(step, (Loop, Timed)):
            return bool(step.body) and all(isinstance(s, Go) or isinstance(s, Loop) and all(
                isinstance(g, Go) for g in s.body) for s in step.body)
        return False

    def _finite(self, step: Step | None) -> bool:
        if isinstance(step, Loop):
            return step.count != -1
        if isinstance(step, Timed):
            return True
        if isinstance(step, Pattern):
            return not step.forever
        return not isinstance(step, (Stay,))

    def _guarded(self, step: Step, klass: str, reaction: str, wait_s: float) -> Step:
        if isinstance(step, Go):
            return Guard(klass, [step], reaction, wait_s)
        if isinstance(step, Loop):
            return Loop([Guard(klass, _gos(step.body), reaction, wait_s)], step.count)
        if isinstance(step, Timed):
            return Timed([self._guarded(s, klass, reaction, wait_s) for s in step.body], step.seconds)
        return step

    # ------------------------------------------------------------------ the end

    def _finish(self) -> None:
        self._contradictions(self.top)
        self._tours(self.top)
        self._endless(self.top)
        self._exclude()
        _dedupe_steps(self.top)
        self._stays(self.top, top=True)
        for retry in self.alternatives:
            if isinstance(retry, Retry) and retry.defaulted:
                self.notes.append(f"'try again' read as {retry.attempts} attempts at {retry.goal.place} in all "
                                  f"(say how many for more)")
        if not self.top:
            raise Refusal("I found nothing for this robot to do in the request")

    def _endless(self, steps: list[Step]) -> None:
        """A patrol that never ends, with more to do after it: the rest would never run (refused)."""
        for index, step in enumerate(steps):
            if isinstance(step, Loop) and step.count == -1 and index < len(steps) - 1:
                raise Refusal("the request asks for something after a patrol that never ends; say how long, how many "
                              "rounds, or until what")
            for inner in _children(step):
                self._endless(inner)

    def _contradictions(self, steps: list[Step]) -> None:
        """"Don't stop for people" and a stop or a wait for a person in the same command: refused."""
        for step in steps:
            klass = step.klass if isinstance(step, (Guard, Until, WaitFor, IfSeen, WaitGone)) else \
                step.test.klass if isinstance(step, Branch) else None
            if klass is not None and klass in self.ignored:
                raise Refusal(f"'{self.ignored[klass]}' contradicts what the rest of the request asks for a "
                              f"{klass}; say whether to react to them")
            if self.keep_going and isinstance(step, (Guard, Until)):
                raise Refusal(f"'{self.keep_going}' contradicts the stop or pause the rest of the request asks for")
            for inner in _children(step):
                self._contradictions(inner)
            if isinstance(step, Guard):
                continue

    def _tours(self, steps: list[Step]) -> None:
        for index, step in enumerate(list(steps)):
            for inner in _children(step):
                self._tours(inner)
            if isinstance(step, PendingTour):
                if not step.members and step.named:
                    raise Refusal(f"I do not know the stops of '{step.said}': it is no waypoint of this robot's map "
                                  f"({', '.join(self.entities.waypoints)}); say which of them it means")
                if not step.members:
                    raise Refusal(f"I do not know which waypoints '{step.said}' means; name them "
                                  f"({', '.join(self.entities.waypoints)})")
                if step.named:
                    self.notes.append(f"read '{step.said}' as the route {' -> '.join(_dedupe(step.members))}")
                legs: list[Step] = [Go(p) for p in _dedupe(step.members)]
                count = step.count if step.count is not None else 1
                steps[index] = Loop(legs, count) if count != 1 else Loop(legs, 1)
        steps[:] = [s for step in steps for s in (step.body if isinstance(step, Loop) and step.count == 1
                                                  else [step])]

    def _exclude(self) -> None:
        for place, lap, said in self.exclusions:
            names = self._excluded_names(place)
            if lap is not None:
                self._exclude_lap(names, lap, said)
                continue
            found = _remove(self.top, set(names))
            if not found:
                self.notes.append(f"'{said}': {', '.join(names)} was not on the route anyway")
        if self.exclusions and not _gos(self.top) and not any(not isinstance(s, Go) for s in self.top):
            raise Refusal("the exclusions leave no waypoint to visit")

    def _excluded_names(self, place: Place) -> list[str]:
        if place.kind == "waypoint":
            return [place.name]
        if place.kind in ("group", "all"):
            if place.count is not None and place.count != len(place.members):
                raise Refusal(f"'{place.said}' names {len(place.members)} waypoints ({', '.join(place.members)}), "
                              f"not {place.count}")
            return list(place.members)
        if place.kind == "there" and self.places_said:
            return [self.places_said[-1]]
        raise Refusal(f"I did not understand what to leave out: '{place.said}'")

    def _exclude_lap(self, names: list[str], lap: int, said: str) -> None:
        for index, step in enumerate(self.top):
            if isinstance(step, Loop) and step.count > 1 and any(g.place in names for g in _gos(step.body)):
                number = step.count if lap == -1 else lap
                self.used_values.add(float(step.count))
                if number > step.count:
                    raise Refusal(f"'{said}': there are only {step.count} laps")
                laps: list[Step] = []
                for k in range(1, step.count + 1):
                    body = copy.deepcopy(step.body)
                    if k == number:
                        _remove(body, set(names))
                    laps.extend(body)
                self.top[index:index + 1] = laps
                return
        raise Refusal(f"I did not understand '{said}': no repeated tour before it visits {', '.join(names)}")

    def _stays(self, steps: list[Step], top: bool = False) -> None:
        for index in range(len(steps) - 1, -1, -1):
            step = steps[index]
            if isinstance(step, Stay):
                if step.timeout is not None and step.klass is None and step.watch:
                    steps[index] = self._wait(step.timeout)
                elif step.klass is not None:
                    steps[index] = WaitFor(step.klass, step.timeout)
                elif index == len(steps) - 1:
                    del steps[index]  # standing by at the end: the robot stays where it is
                elif isinstance(steps[index + 1], (WaitFor, WaitGone, Branch)) or isinstance(
                        steps[index + 1], Loop) and steps[index + 1].body and isinstance(steps[index + 1].body[0], WaitFor):
                    del steps[index]  # "stand by the elevator and wait for someone": one wait
                else:
                    self.notes.append(f"'wait' without a duration read as {self.d['pause_s']:g} s")
                    steps[index] = self._wait(self.d["pause_s"])
            elif isinstance(step, (Loop, Timed, Until)):
                self._stays(step.body)
            elif isinstance(step, (Branch,)):
                self._stays(step.then)
                self._stays(step.otherwise)
            elif isinstance(step, IfSeen):
                self._stays(step.then)
                self._stays(step.otherwise)
            elif isinstance(step, Retry):
                self._stays(step.recovery)
                if step.give_up:
                    self._stays(step.give_up)


def _timed_search(step: object) -> bool:
    """A search with a time limit ("look for a backpack for up to 10 seconds")."""
    return isinstance(step, Timed) and len(step.body) == 1 and isinstance(step.body[0], Until)


def _all_steps(step: Step) -> list[Step]:
    out: list[Step] = []
    for inner in _children(step):
        for child in inner:
            out.append(child)
            out.extend(_all_steps(child))
    return out


def _until_words(cond: Cond) -> str:
    return cond.words if cond.words.startswith(("until", "till")) else f"until {cond.words}"


def _numbers(steps: list[Step], out: set[float]) -> None:
    """Every number in a plan."""
    for step in steps:
        for value in vars(step).values():
            if isinstance(value, bool):
                continue
            if isinstance(value, (int, float)):
                out.add(float(value))
            elif isinstance(value, dict):
                out.update(float(v) for v in value.values() if isinstance(v, (int, float)) and not isinstance(v, bool))
            elif isinstance(value, WaitFor):
                if value.timeout is not None:
                    out.add(float(value.timeout))
            elif isinstance(value, Go):
                continue
            elif isinstance(value, list):
                _numbers([v for v in value if not isinstance(v, str)], out)


def _merge_quantity(source: Frame, target: Frame) -> None:
    if source.seconds is not None and target.seconds is None:
        target.seconds, target.seconds_vague, target.seconds_prep = source.seconds, source.seconds_vague, \
            source.seconds_prep
        target.bounded = target.bounded or source.bounded
    if source.count is not None and target.count is None:
        target.count, target.count_over, target.count_total = source.count, source.count_over, source.count_total


def _dedupe_steps(steps: list[Step]) -> None:
    """"go to the lab and see who is there": one drive to the lab, not two in a row."""
    for index in range(len(steps) - 1, 0, -1):
        a, b = steps[index - 1], steps[index]
        if isinstance(a, Go) and isinstance(b, Go) and a.place == b.place:
            del steps[index]
        elif isinstance(a, Loop) and a.count > 0 and a.body and isinstance(a.body[-1], Go) \
                and isinstance(b, Go) and a.body[-1].place == b.place:
            del steps[index]  # "three laps, ... Stop at the vending machine when done": where the last lap ends
    for step in steps:
        for inner in _children(step):
            _dedupe_steps(inner)


def _faces_only(steps: list[Step]) -> list[Step]:
    return [s for s in steps if not isinstance(s, Stay)]


def _dedupe(names: list[str]) -> list[str]:
    out: list[str] = []
    for name in names:
        if not out or out[-1] != name:
            out.append(name)
    return out


def _gos(steps: list[Step]) -> list[Go]:
    out: list[Go] = []
    for step in steps:
        if isinstance(step, Go):
            out.append(step)
        elif isinstance(step, (Loop, Timed, Until)):
            out.extend(_gos(step.body))
        elif isinstance(step, Guard):
            out.extend(step.legs)
        elif isinstance(step, Retry):
            out.append(step.goal)
            out.extend(_gos(step.recovery) + _gos(step.give_up or []))
        elif isinstance(step, (Branch, IfSeen)):
            out.extend(_gos(step.then) + _gos(step.otherwise))
    return out


def _replace(steps: list[Step], old: Step, new: Step) -> bool:
    for index, step in enumerate(steps):
        if step is old:
            steps[index] = new
            return True
        for inner in _children(step):
            if _replace(inner, old, new):
                return True
    return False


def _children(step: Step) -> list[list[Step]]:
    if isinstance(step, Timed):
        return [step.body, step.then, step.otherwise]
    if isinstance(step, (Loop, Until)):
        return [step.body]
    if isinstance(step, (Branch, IfSeen)):
        return [step.then, step.otherwise]
    if isinstance(step, Retry):
        return [step.recovery, step.give_up or []]
    return []


def _remove(steps: list[Step], names: set[str]) -> bool:
    found = False
    for index in range(len(steps) - 1, -1, -1):
        step = steps[index]
        if isinstance(step, Go) and step.place in names:
            del steps[index]
            found = True
        elif isinstance(step, Guard):
            kept = [g for g in step.legs if g.place not in names]
            found = found or len(kept) != len(step.legs)
            step.legs = kept
            if not kept:
                del steps[index]
        elif isinstance(step, Retry) and step.goal.place in names:
            del steps[index]
            found = True
        else:
            for inner in _children(step):
                found = _remove(inner, names) or found
            if isinstance(step, (Loop, Timed, Until)) and not step.body:
                del steps[index]
    return found


__all__ = ["START", "Branch", "Face", "Go", "Guard", "IfSeen", "Loop", "Motion", "Pattern", "Planner", "Retry",
           "Stay", "Step", "Timed", "Until", "WaitFor", "WaitGone"]
