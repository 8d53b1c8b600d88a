"""Rootstocks for the navigation path: a published template is used where it *is* the tree.

The tree is always built from operators first (that is the B1 tree). When the contract publishes
rootstocks (M-Core), every subtree — and every run of children of a sequence — is unified with
each template: placeholders bind to the values found there, ``$for`` to a run of children,
``$when``/``$unless`` to a node that is there or not, and a sequence of the template may stand for
its only child. A binding is used only if its slots fit the contract (vocabulary, enum, required)
and the expanded template is the same tree as the operator-built one, names aside. So M-Core and
B1 trees behave the same, and the rootstock version carries the robot developer's names.
"""

from __future__ import annotations

import copy
from typing import Any

from robot.formats.template import expand

from console.contract_view import ContractView, RootstockView

Node = dict[str, Any]
SEQUENCES = ("Sequence", "SequenceWithMemory")
_PLACEHOLDER_START = "{{"


class RootstockFitter:
    """Finds the contract's rootstocks in an operator-built tree."""

    def __init__(self, contract: ContractView) -> None:
        self.contract = contract
        self.rootstocks: dict[str, RootstockView] = dict(sorted(contract.rootstocks.items()))
        vocab = contract.vocabulary
        self.vocabulary = {"waypoint": set(vocab.waypoints), "detection_class": set(vocab.detection_classes)}
        self.used: list[str] = []
        self._template_actions: dict[str, set[str]] = {}
        self.widest = max((_width(r.template.get("root", {})) for r in self.rootstocks.values()), default=0)

    def fit(self, tree: Node) -> Node:
        self.used = []
        if not self.rootstocks:
            return tree
        return {**tree, "root": self._fit(tree["root"])}

    def _fit(self, node: Node) -> Node:
        found = self._whole(node)
        if found is not None:
            return found
        node = dict(node)
        if "children" in node:
            children = [self._fit(c) for c in node["children"]]
            if node.get("type") in SEQUENCES:
                children = self._runs(node["type"], children)
            node["children"] = children
        if "child" in node:
            node["child"] = self._fit(node["child"])
        return node

    def _runs(self, op: str, children: list[Node]) -> list[Node]:
        """Runs of a sequence's children that a rootstock is (longest first)."""
        out = list(children)
        for length in range(min(len(out), self.widest + 2), 1, -1):
            for start in range(0, len(out) - length + 1):
                run = {"type": op, "children": out[start : start + length]}
                found = self._whole(run)
                if found is not None and length < len(out):
                    return out[:start] + [found] + self._runs(op, out[start + length :])
        return out

    def _whole(self, node: Node) -> Node | None:
        actions = _actions(node)
        for name, rootstock in self.rootstocks.items():
            template = rootstock.template.get("root")
            if not template:
                continue
            if not actions <= self._actions_of(name, template):
                continue  # the node does something the template never does
            for slots in _unify(template, node, {}):
                filled = self._complete(rootstock, slots)
                if filled is None:
                    continue
                expanded = expand(copy.deepcopy(template), filled)
                if _canonical(expanded) == _canonical(node):
                    self.used.append(name)
                    return expanded
        return None

    def _actions_of(self, name: str, template: Node) -> set[str]:
        if name not in self._template_actions:
            self._template_actions[name] = _actions(template)
        return self._template_actions[name]

    def _complete(self, rootstock: RootstockView, slots: dict[str, Any]) -> dict[str, Any] | None:
        filled = dict(slots)
        for name, slot in rootstock.slots.items():
            if name not in filled or filled[name] is None:
                if slot.required:
                    return None
                if slot.default is not None:
                    filled[name] = slot.default
                elif slot.type == "bool":
                    filled[name] = False
                else:
                    filled.pop(name, None)
                continue
            value = filled[name]
            values = value if isinstance(value, list) else [value]
            if slot.type == "string_list" and (not isinstance(value, list) or len(value) < slot.min_items):
                return None
            for v in values:
                if (slot.vocabulary or slot.enum is not None) and not isinstance(v, str):
                    return None  # a blackboard read where the template names a literal
                for vocabulary in slot.vocabulary:
                    if vocabulary in self.vocabulary and v not in self.vocabulary[vocabulary]:
                        return None
                if slot.enum is not None and v not in slot.enum:
                    return None
            if slot.type in ("integer",) and not (isinstance(value, int) and not isinstance(value, bool)):
                return None
            if slot.type == "number" and not isinstance(value, (int, float)):
                return None
            if slot.type == "bool" and not isinstance(value, bool):
                return None
        return filled


# ---------------------------------------------------------------------------- unification


def _placeholder(value: Any) -> str | None:
    if isinstance(value, str) and value.startswith(_PLACEHOLDER_START) and value.endswith("}}") \
            and value.count("{{") == 1:
        return value[2:-2].strip()
    return None


def _bind(slots: dict[str, Any], name: str, value: Any) -> dict[str, Any] | None:
    if name in slots and slots[name] != value:
        return None
    return {**slots, name: value}


def _unify(t: Any, n: Any, slots: dict[str, Any]):
    """Every binding of the template ``t``'s slots under which it is ``n``."""
    name = _placeholder(t)
    if name is not None:
        bound = _bind(slots, name, n)
        if bound is not None:
            yield bound
        return
    if isinstance(t, dict) and isinstance(n, dict):
        if t.get("type") in SEQUENCES and "children" in t and (n.get("type") != t.get("type")):
            yield from _unify_list(t["children"], [n], slots, t["type"])  # a sequence of one child
            return
        keys_t = {k for k in t if k != "name"}
        keys_n = {k for k in n if k != "name"}
        if keys_t != keys_n:
            return
        yield from _unify_keys(sorted(keys_t), t, n, slots)
        return
    if isinstance(t, list) and isinstance(n, list):
        yield from _unify_list(t, n, slots, None)
        return
    if t == n and type(t) is type(n) or (isinstance(t, (int, float)) and isinstance(n, (int, float))
                                         and not isinstance(t, bool) and float(t) == float(n)):
        yield slots


def _unify_keys(keys: list[str], t: Node, n: Node, slots: dict[str, Any]):
    if not keys:
        yield slots
        return
    key = keys[0]
    if key == "children":
        inner = _unify_list(t[key], n[key], slots, t.get("type"))
    else:
        inner = _unify(t[key], n[key], slots)
    for bound in inner:
        yield from _unify_keys(keys[1:], t, n, bound)


def _truthy(condition: str, slots: dict[str, Any], want: bool):
    """Bindings under which the ``$when`` condition is ``want``."""
    if "==" in condition:
        name, _, expected = (part.strip() for part in condition.partition("=="))
        if want:
            bound = _bind(slots, name, expected)
            if bound is not None:
                yield bound
        elif str(slots.get(name)) != expected:
            yield slots
        return
    name = condition.strip()
    if name in slots:
        if bool(slots[name]) == want:
            yield slots
        return
    yield {**slots, name: True if want else None} if want else {**slots, name: None}


def _unify_list(ts: list[Any], ns: list[Any], slots: dict[str, Any], parent: str | None):
    if not ts:
        if not ns:
            yield slots
        return
    t, rest = ts[0], ts[1:]
    if isinstance(t, dict) and ("$when" in t or "$unless" in t):
        condition = t.get("$when", t.get("$unless"))
        present = "$when" in t
        # the node is there
        for bound in _truthy(condition, slots, present):
            marked = _unmark(bound, condition, present)
            if ns:
                for inner in _unify_list([t["node"]], ns[:1], marked, parent):
                    inner = _settle(inner, condition, present)
                    if inner is not None:
                        yield from _unify_list(rest, ns[1:], inner, parent)
            # a nested sequence may stand for several of the parent's children
            yield from _inline(t["node"], rest, ns, marked, parent, lambda s: _settle(s, condition, present))
        # the node is not there
        for bound in _truthy(condition, slots, not present):
            yield from _unify_list(rest, ns, bound, parent)
        return
    if isinstance(t, dict) and "$for" in t:
        for k in range(0, len(ns) + 1):
            values: list[Any] = []
            ok = True
            current = slots
            for item in ns[:k]:
                free = {k2: v for k2, v in current.items() if k2 != t["as"]}
                inner = next(iter(_unify(t["node"], item, free)), None)
                if inner is None or t["as"] not in inner:
                    ok = False
                    break
                values.append(inner.pop(t["as"]))
                current = inner
            if not ok:
                continue
            bound = _bind(current, t["$for"], values)
            if bound is not None:
                yield from _unify_list(rest, ns[k:], bound, parent)
        return
    if ns:
        for bound in _unify(t, ns[0], slots):
            yield from _unify_list(rest, ns[1:], bound, parent)
    yield from _inline(t, rest, ns, slots, parent, lambda s: s)


def _inline(t: Any, rest: list[Any], ns: list[Any], slots: dict[str, Any], parent: str | None, settle):
    """A template sequence inside a sequence may match a run of the parent's children."""
    if not (isinstance(t, dict) and parent in SEQUENCES and t.get("type") == parent and "children" in t):
        return
    for k in range(2, len(ns) + 1):
        for bound in _unify_list(t["children"], ns[:k], slots, parent):
            bound = settle(bound)
            if bound is not None:
                yield from _unify_list(rest, ns[k:], bound, parent)



def _unmark(slots: dict[str, Any], condition: str, present: bool) -> dict[str, Any]:
    """A ``$when slot`` whose node binds the slot itself (a waypoint): let the node bind it."""
    name = condition.strip()
    if "==" not in name and slots.get(name) is True and present:
        return {k: v for k, v in slots.items() if k != name} | {"__pending__" + name: True}
    return slots


def _settle(slots: dict[str, Any], condition: str, present: bool) -> dict[str, Any] | None:
    name = condition.strip()
    key = "__pending__" + name
    if key in slots:
        slots = {k: v for k, v in slots.items() if k != key}
        if name not in slots:
            slots[name] = True
        elif not slots[name]:
            return None
    return slots


def _canonical(node: Any) -> Any:
    """A tree without names, with one-child sequences and nested sequences flattened."""
    if isinstance(node, list):
        return [_canonical(n) for n in node]
    if not isinstance(node, dict):
        return float(node) if isinstance(node, (int, float)) and not isinstance(node, bool) else node
    out = {k: _canonical(v) for k, v in node.items() if k != "name"}
    if out.get("type") in SEQUENCES and "children" in out:
        flat: list[Any] = []
        for child in out["children"]:
            if isinstance(child, dict) and child.get("type") == out["type"] and "children" in child:
                flat.extend(child["children"])
            else:
                flat.append(child)
        if len(flat) == 1:
            return flat[0]
        out["children"] = flat
    return out


def _actions(node: Any) -> set[str]:
    """The skills a (template) tree names anywhere."""
    found: set[str] = set()
    if isinstance(node, dict):
        if node.get("type") == "action" and isinstance(node.get("action"), str):
            found.add(node["action"])
        for value in node.values():
            found |= _actions(value)
    elif isinstance(node, list):
        for value in node:
            found |= _actions(value)
    return found


def _width(template: Any) -> int:
    """The most children any composite of a template has (each $for counted as several)."""
    if isinstance(template, dict):
        own = len(template.get("children", [])) + (4 if any(isinstance(c, dict) and "$for" in c
                                                            for c in template.get("children", [])) else 0)
        return max([own, *(_width(v) for v in template.values())])
    if isinstance(template, list):
        return max((_width(v) for v in template), default=0)
    return 0
