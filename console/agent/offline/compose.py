"""Plan -> PyTrees JSON tree, from the contract's operators or its rootstocks.

The composer always knows how to build each structure from operators (memory sequences and
selectors around skill actions). When the contract publishes rootstocks, it also tries each one:
it fills the slots it can from the plan fragment (a thing, a list of candidate places, a
destination, a delivery kind; every combination of the boolean slots), expands the template, and
uses the rootstock only if the result is *the same tree* as the operator-built one (names aside).
So a rootstock is never used for a job it does not do, and M-Core and B1 trees behave the same;
the rootstock version carries the robot developer's names and is reported in the notes.
"""

from __future__ import annotations

import copy
import itertools
from dataclasses import dataclass
from typing import Any

from robot.formats.template import expand

from console.agent.offline.lexicon import Lexicon
from console.agent.offline.parse import Refusal
from console.agent.offline.plan import Always, Branch, Deliver, Door, Goto, Item, Repeat, Search
from console.agent.offline.robot_state import RobotState
from console.contract_view import ContractView, RootstockView

Node = dict[str, Any]


@dataclass
class Errand:
    """A pick followed by its delivery: the search_pick_deliver shape."""

    search: Search
    deliver: Deliver


Part = Item | Errand


# ---------------------------------------------------------------------------- plan rewriting


def normalize(items: list[Item]) -> list[Part]:
    """Merge plan items into the structures the tree is built from: a navigation straight before
    a search of the same place is part of the search, an "open" straight before it becomes its
    open step, and a pick followed by a delivery (or by a trip somewhere) is one errand."""
    parts: list[Part] = []
    for item in items:
        if isinstance(item, Branch) and not (item.fallback and item.primary):
            # a condition with no "otherwise" just gates what follows it; an "otherwise" with
            # nothing before it is simply what to do
            parts.extend(normalize(item.primary or item.fallback))
        elif isinstance(item, Always) and not item.primary:
            parts.extend(normalize(item.after))
        elif isinstance(item, Branch):
            primary = normalize(item.primary)
            _no_finish(primary)  # a delivery that always succeeds would never let the fallback run
            parts.append(Branch(primary, normalize(item.fallback)))  # type: ignore[arg-type]
        elif isinstance(item, Always):
            parts.append(_always(Always(normalize(item.primary), normalize(item.after))))  # type: ignore[arg-type]
        elif isinstance(item, Repeat):
            parts.append(Repeat(normalize(item.body), item.count))  # type: ignore[arg-type]
        else:
            parts.append(item)
    parts = _absorb_gotos(parts)
    parts = _merge_doors(parts)
    return _errands(parts)


def _no_finish(parts: list[Part]) -> None:
    for part in parts:
        if isinstance(part, Errand):
            part.deliver.finish = False
        elif isinstance(part, Deliver):
            part.finish = False


def _absorb_gotos(parts: list[Part]) -> list[Part]:
    out: list[Part] = []
    for part in parts:
        prev = out[-1] if out else None
        if isinstance(prev, Goto) and not prev.back:
            if isinstance(part, Search) and part.candidates[:1] == [prev.place]:
                out.pop()
            elif isinstance(part, Door) and part.place == prev.place:
                out.pop()
            elif isinstance(part, Goto) and part.place == prev.place:
                out.pop()
        out.append(part)
    return out


def _merge_doors(parts: list[Part]) -> list[Part]:
    out: list[Part] = []
    for part in parts:
        prev = out[-1] if out else None
        if (isinstance(part, Search) and isinstance(prev, Door) and prev.action == "open"
                and prev.place in part.candidates):
            out.pop()
            if prev.place not in part.open_at:
                part.open_at.append(prev.place)
        out.append(part)
    return out


def _errands(parts: list[Part]) -> list[Part]:
    out: list[Part] = []
    for part in parts:
        prev = out[-1] if out else None
        if isinstance(prev, Search) and prev.pick:
            if isinstance(part, Deliver) and part.mode in ("place", "return") and part.dest:
                out[-1] = Errand(prev, part)
                continue
            if isinstance(part, Goto) and part.place not in prev.candidates:
                out[-1] = Errand(prev, Deliver("return", part.place, finish=part.back))
                continue
        out.append(part)
    return out


def _deliveries(parts: list[Any]) -> list[Deliver]:
    """Every delivery of a plan, inside branches and errands too."""
    out: list[Deliver] = []
    for part in parts:
        if isinstance(part, Errand):
            out.append(part.deliver)
        elif isinstance(part, Deliver):
            out.append(part)
        elif isinstance(part, Branch):
            out += _deliveries(part.primary) + _deliveries(part.fallback)
        elif isinstance(part, Always):
            out += _deliveries(part.primary) + _deliveries(part.after)
    return out


def _always(a: Always) -> Part:
    """"..., either way end up in X" after a lone fetch is the errand's own finish_at_destination."""
    after = a.after
    if len(after) == 1 and isinstance(after[0], Goto) and a.primary:
        head, last = a.primary[:-1], a.primary[-1]
        if all(isinstance(p, Goto) for p in head):
            dest = after[0].place
            if isinstance(last, Search) and last.pick:
                a.primary = [*head, Errand(last, Deliver("return", dest, finish=True))]
                a.after = []
            elif isinstance(last, Errand) and last.deliver.mode == "return" and last.deliver.dest == dest:
                last.deliver.finish = True
                a.after = []
    return a


# ---------------------------------------------------------------------------- composer


class Composer:
    """Builds trees with the contract's skill names; fills rootstocks when they fit."""

    def __init__(self, contract: ContractView, lexicon: Lexicon) -> None:
        self.contract = contract
        self.lex = lexicon
        self.rootstocks: dict[str, RootstockView] = dict(sorted(contract.rootstocks.items()))
        self.used: list[str] = []
        self.state = RobotState()
        """The robot as the command is given: closed furniture is opened before it is searched."""
        self.closed: set[str] = set()
        """Places the operator said are closed."""
        self.retries: dict[str, int] = {}
        """Role -> attempts the operator allowed ("if the grab fails, try again")."""
        self.time_limit: float | None = None
        """Seconds the whole task may take ("within two minutes"), or None."""

    def compose(self, items: list[Item]) -> dict[str, Any]:
        self.used = []
        parts = normalize(items)
        root = self._list("task", parts)
        prelude = self._open_first(parts)
        if root is not None and prelude:
            root = self._seq("task", [*prelude, root])
        if root is not None and self.retries:
            root = self._with_retries(root)
        if root is not None and self.time_limit:
            if len(parts) == 1 and isinstance(parts[0], Branch) and root.get("name") == "otherwise" \
                    and len(root.get("children", [])) == 2:
                # "you have a minute to ...; if you can't manage it, go to the charger": the limit is on
                # the attempt, and running out of time leads to the alternative
                primary, fallback = root["children"]
                root = {**root, "children": [self._timeout(primary), fallback]}
            else:
                root = self._timeout(root)
        if root is None:
            raise Refusal("I found nothing for the robot to do in that command")
        return {"root": root}

    def _timeout(self, node: Node) -> Node:
        return {"type": "decorator", "decorator": "timeout", "name": f"all within {self.time_limit:g} s",
                "duration": self.time_limit, "child": node}

    # ------------------------------------------------------------------ parts

    def _part(self, part: Part) -> Node | None:
        if isinstance(part, Goto):
            return self._nav(part.place)
        if isinstance(part, Search):
            return self._search(part)
        if isinstance(part, Errand):
            return self._errand(part)
        if isinstance(part, Deliver):
            return self._deliver(part)
        if isinstance(part, Door):
            return self._seq(f"{part.action} {part.place}", [self._nav(part.place), self._act(part.action, part.place)])
        if isinstance(part, Branch):
            primary, fallback = self._list("try", part.primary), self._list("otherwise", part.fallback)
            if primary is None or fallback is None:
                return primary or fallback
            return self._sel("otherwise", [primary, fallback])
        if isinstance(part, Repeat):
            body = self._list("round", part.body)
            if body is None:
                return None
            if "repeat" not in self.contract.operators:
                raise Refusal("this robot does not permit the 'repeat' operator, which this task needs")
            return {"type": "decorator", "decorator": "repeat", "name": f"{part.count} times",
                    "num_success": part.count, "child": body}
        if isinstance(part, Always):
            after = self._nodes(part.after)
            primary = self._nodes(part.primary)
            if not after or not primary:
                return self._list("task", part.primary + part.after)
            return self._sel("either way", [self._seq("task, then finish", primary + after),
                                            self._seq("finish anyway", copy.deepcopy(after))])
        raise TypeError(f"unknown plan part {part!r}")

    def _nodes(self, parts: list[Part]) -> list[Node]:
        return [n for n in (self._part(p) for p in parts) if n is not None]

    def _list(self, name: str, parts: list[Part]) -> Node | None:
        """The parts in a memory sequence (or the one node itself); None when there is nothing."""
        nodes = self._nodes(parts)
        return self._seq(name, nodes) if nodes else None

    def _search(self, s: Search) -> Node:
        tries = [self._try(s, place) for place in s.candidates]
        if len(tries) == 1 and s.pick:
            node = tries[0]
            node["name"] = f"pick {s.thing} at {s.candidates[0]}"
            return self._rootstock(node, s, None) or node
        if len(tries) == 1:
            return tries[0]
        node = self._sel(f"search for {s.thing or 'objects'}", tries)
        return (self._rootstock(node, s, None) or node) if s.pick else node

    def _try(self, s: Search, place: str) -> Node:
        steps = [self._nav(place)]
        if place in s.open_at or self.state.is_closed(place, self.contract.vocabulary.spawn_parents):
            steps.append(self._act("open", place))
        if "detect" in self.lex.skills:
            steps.append(self._thing_act("detect", s.thing, f"detect {s.thing or 'objects'} at {place}"))
        if s.pick:
            steps.append(self._thing_act("pick", s.thing, f"pick {s.thing}"))
        return self._seq(f"try {place}", steps)

    def _errand(self, e: Errand) -> Node:
        s, d = e.search, e.deliver
        search = self._sel(f"search for {s.thing}", [self._try(s, p) for p in s.candidates])
        steps = [search, self._nav(d.dest)]  # type: ignore[arg-type]
        if d.mode == "place":
            steps.append(self._act("place", None, f"place {s.thing} at {d.dest}"))
        children = [self._seq(f"fetch and deliver {s.thing}", steps)]
        if d.finish:
            children.append(self._nav(d.dest, f"not found: go to {d.dest}"))  # type: ignore[arg-type]
        node = self._sel(f"deliver {s.thing}", children)
        return self._rootstock(node, s, d) or node

    def _deliver(self, d: Deliver) -> Node | None:
        if d.mode == "here":
            return self._act("place", None, "put it down here")
        if d.mode == "none" or d.dest is None:
            return None
        if d.mode == "return":
            return self._nav(d.dest)
        return self._seq(f"deliver to {d.dest}", [self._nav(d.dest), self._act("place", None, f"place at {d.dest}")])

    def _with_retries(self, node: Node) -> Node:
        """Every action of a role the operator allowed retries for, in a retry decorator."""
        skills = {self.lex.skills[role]: n for role, n in self.retries.items() if role in self.lex.skills}
        if node.get("type") == "action" and node.get("action") in skills:
            n = skills[node["action"]]
            return {"type": "decorator", "decorator": "retry", "name": f"{node.get('name', node['action'])}, up to {n} tries",
                    "num_failures": n, "child": node}
        if "children" in node:
            node["children"] = [self._with_retries(c) for c in node["children"]]
        if "child" in node:
            node["child"] = self._with_retries(node["child"])
        return node

    def _open_first(self, parts: list[Part]) -> list[Node]:
        """Closed furniture that something will be put into is opened before anything is picked
        up: a robot with an object in its gripper cannot open a door."""
        if "open" not in self.lex.skills:
            return []
        parents = self.contract.vocabulary.spawn_parents
        dests = [d.dest for d in _deliveries(parts) if d.mode == "place" and d.dest is not None]
        closed = [p for p in dict.fromkeys(dests)
                  if self.state.is_closed(p, parents) or p in self.closed or parents.get(p) in self.closed]
        return [self._seq(f"open {p} first", [self._nav(p), self._act("open", p)]) for p in closed]

    # ------------------------------------------------------------------ nodes

    def _nav(self, place: str, name: str | None = None) -> Node:
        skill = self.lex.skills["navigate"]
        param = self.lex.target_param.get("navigate", "target_location")
        return {"type": "action", "name": name or f"go to {place}", "action": skill, "params": {param: place}}

    def _thing_act(self, role: str, thing: str | None, name: str) -> Node:
        params = {} if thing is None else {self.lex.target_param[role]: thing}
        return {"type": "action", "name": name, "action": self.lex.skills[role], "params": params}

    def _act(self, role: str, place: str | None, name: str | None = None) -> Node:
        return {"type": "action", "name": name or f"{role} {place}", "action": self.lex.skills[role], "params": {}}

    @staticmethod
    def _seq(name: str, children: list[Node]) -> Node:
        if len(children) == 1:
            return children[0]
        return {"type": "sequence", "name": name, "memory": True, "children": children}

    @staticmethod
    def _sel(name: str, children: list[Node]) -> Node:
        return {"type": "selector", "name": name, "memory": True, "children": children}

    # ------------------------------------------------------------------ rootstocks

    def _rootstock(self, node: Node, s: Search, d: Deliver | None) -> Node | None:
        """The first rootstock whose expansion equals ``node`` (names aside), expanded."""
        if not self.rootstocks or s.thing is None:
            return None
        want = _shape(node)
        facts = {"thing": s.thing, "candidates": list(s.candidates),
                 "single": s.candidates[0] if len(s.candidates) == 1 else None,
                 "destination": d.dest if d is not None else None}
        for name, rootstock in self.rootstocks.items():
            root = rootstock.template.get("root")
            if root is None:
                continue
            for slots in _slot_choices(rootstock, facts):
                expanded = expand(root, slots)
                if _shape(expanded) == want:
                    self.used.append(name)
                    return expanded
        return None


def _slot_choices(rootstock: RootstockView, facts: dict[str, Any]):
    """Every way to fill the rootstock's slots from the fragment's facts: names by their
    vocabulary classes, enums and booleans by trying each value."""
    options: dict[str, list[Any]] = {}
    for name, slot in rootstock.slots.items():
        vocab = set(slot.vocabulary)
        values: list[Any]
        if slot.type == "bool":
            default = bool(slot.default)
            values = [default, not default]
        elif slot.type == "string_list":
            values = [facts["candidates"]]
        elif slot.enum:
            values = list(slot.enum)
        elif vocab & {"category", "object"}:
            values = [facts["thing"]]
        elif "room" in vocab:
            values = [facts["destination"]] if facts["destination"] else []
        elif vocab & {"location", "spawn"}:
            values = [facts["single"]] if facts["single"] else []
        else:
            values = []
        if not values and slot.default is not None:
            values = [slot.default]  # unfilled optional slots take the contract's default
        if not values:
            if slot.required:
                return
            continue
        options[name] = values
    names = list(options)
    for combo in itertools.product(*(options[n] for n in names)):
        yield dict(zip(names, combo, strict=True))


def _shape(node: Any) -> Any:
    """A tree without its names: what it does, for comparing two trees."""
    if isinstance(node, dict):
        return {k: _shape(v) for k, v in node.items() if k != "name"}
    if isinstance(node, list):
        return [_shape(v) for v in node]
    return node

