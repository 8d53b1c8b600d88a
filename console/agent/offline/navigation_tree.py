"""Stage 6 of the navigation path: a plan -> the tree, from the contract's operators.

The tree is a JSON spec with BehaviorTree.CPP operator names (the gate reads it with the robot's
semantics), every leaf one of the contract's skills found by role, every operator one the contract
permits (else the request is refused, naming the operator). The shapes (``docs/panther.md``):

* a detection that ends an activity: ``ReactiveFallback[CheckDetection, activity]`` (re-checked
  every tick, so it interrupts a drive at once);
* a drive that pauses or faces while someone is in the way and then resumes:
  ``RetryUntilSuccessful[Fallback[ReactiveSequence[Inverter[CheckDetection], Navigate],
  ForceFailure[reaction]]]``, one per leg, legs in a ``SequenceWithMemory``;
* a retry with recovery: ``RetryUntilSuccessful[Fallback[Navigate, ForceFailure[recovery]]]``,
  the give-up after it in a ``Fallback`` (or ``ForceSuccess`` to skip the goal);
* a watch with a time limit and an else-branch: ``Fallback[Sequence[WaitForDetection(timeout),
  then], else]``; brief facing ``ForceSuccess[Timeout[HeadingController]]``; a timed activity
  ``ForceSuccess[Timeout[...]]``; counts ``Repeat``.
"""

from __future__ import annotations

from typing import Any

from console.agent.offline.navigation_lexicon import ROLE_WORDS, NavigationLexicon
from console.agent.offline.navigation_plan import (START, Branch, Face, Go, Guard, IfSeen, Loop, Motion, Pattern,
                                                   Retry, Step, Timed, Until, WaitFor, WaitGone)
from console.agent.offline.parse import Refusal
from console.contract_view import ContractView

Node = dict[str, Any]

START_KEY = "start_waypoint"
SEQUENCES = ("Sequence", "SequenceWithMemory")


class TreeBuilder:
    """Plan steps -> JSON-spec nodes with this contract's skills and operators."""

    def __init__(self, contract: ContractView, lexicon: NavigationLexicon) -> None:
        self.contract = contract
        self.lx = lexicon
        self.d = lexicon.defaults

    def build(self, steps: list[Step], uses_start: bool) -> Node:
        children = [self.node(s) for s in steps]
        if uses_start:
            children.insert(0, self._capture())
        return {"root": self.seq(children)}

    # ------------------------------------------------------------------ operators

    def op(self, name: str) -> str:
        if name not in self.contract.operators:
            raise Refusal(f"this robot does not permit the '{name}' operator, which this task needs")
        return name

    def seq(self, children: list[Node], op: str = "Sequence", name: str | None = None) -> Node:
        flat: list[Node] = []
        for child in children:
            if child.get("type") == op and "name" not in child:
                flat.extend(child["children"])
            else:
                flat.append(child)
        if len(flat) == 1 and name is None:
            return flat[0]
        if not flat:
            raise Refusal("I found nothing for this robot to do in part of the request")
        node: Node = {"type": self.op(op), "children": flat}
        if name:
            node["name"] = name
        return node

    def comp(self, op: str, children: list[Node], name: str | None = None) -> Node:
        node: Node = {"type": self.op(op), "children": children}
        if name:
            node["name"] = name
        return node

    def deco(self, op: str, child: Node, **fields: Any) -> Node:
        return {"type": "decorator", "decorator": self.op(op), **fields, "child": child}

    def act(self, role: str, **values: Any) -> Node:
        skill = self.lx.skills.get(role)
        if skill is None:
            raise Refusal(f"this robot has no skill to {ROLE_WORDS[role]}")
        params: dict[str, Any] = {}
        for key, value in values.items():
            if value is None:
                continue
            name = skill.params.get(key)
            if name is None:
                if key == "speed":
                    continue
                raise Refusal(f"the skill {skill.name} takes no {key}")
            params[name] = value
        return {"type": "action", "action": skill.name, "params": params}

    # ------------------------------------------------------------------ steps

    def node(self, step: Step) -> Node:
        if isinstance(step, Go):
            return self.nav(step.place)
        if isinstance(step, Motion):
            return self.act(step.role, **step.params)
        if isinstance(step, Pattern):
            return self.pattern(step)
        if isinstance(step, WaitFor):
            return self.act("watch", **{"class": step.klass, "timeout": step.timeout})
        if isinstance(step, WaitGone):
            gone = self.comp("Fallback", [self.deco("Inverter", self.check(step.klass)),
                                          self.deco("ForceFailure", self.act("wait", seconds=1.0))])
            return self.deco("RetryUntilSuccessful", gone, num_attempts=-1)
        if isinstance(step, Face):
            face = self.act("face", **{"class": step.klass})
            if step.seconds is not None:
                face = self.deco("ForceSuccess", self.deco("Timeout", face, msec=int(step.seconds * 1000)))
            return face
        if isinstance(step, Loop):
            body = self.seq([self.node(s) for s in step.body])
            return body if step.count == 1 else self.deco("Repeat", body, num_cycles=step.count)
        if isinstance(step, Timed):
            body = self.seq([self.node(s) for s in step.body])
            limited = self.deco("Timeout", body, msec=int(step.seconds * 1000))
            if step.then:
                limited = self.seq([limited, *(self.node(s) for s in step.then)])
            if step.otherwise:
                return self.comp("Fallback", [limited, self.seq([self.node(s) for s in step.otherwise])])
            return limited if step.deadline else self.deco("ForceSuccess", limited)
        if isinstance(step, Until):
            body = self.seq([self.node(s) for s in step.body])
            return self.comp("ReactiveFallback", [self.check(step.klass), body], name=f"until a {step.klass} is seen")
        if isinstance(step, IfSeen):
            then = self.seq([self.check(step.klass), *(self.node(s) for s in step.then)])
            if step.otherwise:
                return self.comp("Fallback", [then, self.seq([self.node(s) for s in step.otherwise])])
            return self.deco("ForceSuccess", then) if step.then else self.deco("ForceSuccess", self.check(step.klass))
        if isinstance(step, Guard):
            legs = [self.guard_leg(g.place, step.klass, step.reaction, step.wait_s, step.steps) for g in step.legs]
            return self.seq(legs, "SequenceWithMemory") if len(legs) > 1 else legs[0]
        if isinstance(step, Retry):
            return self.retry(step)
        if isinstance(step, Branch):
            primary = self.seq([self.node(step.test), *(self.node(s) for s in step.then)])
            if step.otherwise:
                return self.comp("Fallback", [primary, self.seq([self.node(s) for s in step.otherwise])])
            return self.deco("ForceSuccess", primary)
        raise Refusal(f"I could not build a tree for part of the request ({type(step).__name__})")

    def nav(self, place: str) -> Node:
        if place == START:
            node = self.act("navigate", goal="x")
            key = self.lx.skills["navigate"].params["goal"]
            node["params"][key] = {"source": "blackboard", "key": START_KEY}
            return node
        return self.act("navigate", goal=place)

    def check(self, klass: str) -> Node:
        return self.act("check", **{"class": klass})

    def _capture(self) -> Node:
        """Where the robot stands at the start: a zero-second wait writes its waypoint output."""
        wait = self.lx.skills.get("wait")
        if wait is None or "position" not in wait.outputs:
            raise Refusal("the request refers to where the robot started, but no skill of this robot reports "
                          "the waypoint it stands at")
        node = self.act("wait", seconds=0)
        node["outputs"] = {wait.outputs["position"]: START_KEY}
        node["name"] = "remember where I started"
        return node

    def pattern(self, step: Pattern) -> Node:
        d = self.d
        if step.kind == "sweep":
            body = self.seq([self.act("spin", angle=d["full_turn"], speed=d["sweep_speed"]),
                             self.act("wait", seconds=d["sweep_pause_s"])])
        else:
            a = d["pan_angle"]
            body = self.seq([self.act("spin", angle=a, speed=d["pan_speed"]),
                             self.act("spin", angle=-2 * a, speed=d["pan_speed"]),
                             self.act("spin", angle=a, speed=d["pan_speed"])])
        return self.deco("Repeat", body, num_cycles=-1) if step.forever else body

    def guard_leg(self, place: str, klass: str, reaction: str, wait_s: float, steps: list[Step] | None = None) -> Node:
        go = self.comp("ReactiveSequence", [self.deco("Inverter", self.check(klass)), self.nav(place)])
        meanwhile = self.act("face", **{"class": klass}) if reaction == "face" else self.act("wait", seconds=wait_s)
        if reaction == "steps" and steps:
            meanwhile = self.seq([self.node(s) for s in steps])  # "back off a bit, then carry on"
        attempts = -1 if reaction == "face" else int(self.d["guard_wait_attempts"])
        return self.deco("RetryUntilSuccessful", self.comp("Fallback", [go, self.deco("ForceFailure", meanwhile)]),
                         num_attempts=attempts)

    def retry(self, step: Retry) -> Node:
        body = self.nav(step.goal.place)
        if step.recovery:
            body = self.comp("Fallback", [body, self.deco("ForceFailure",
                                                          self.seq([self.node(s) for s in step.recovery]))])
        node = self.deco("RetryUntilSuccessful", body, num_attempts=step.attempts) \
            if step.attempts > 1 or step.attempts == -1 else body
        if step.give_up:
            return self.comp("Fallback", [node, self.seq([self.node(s) for s in step.give_up])],
                             name=f"reach {step.goal.place} or give up")
        if step.skip:
            return self.deco("ForceSuccess", node)
        return node

