"""Rootstock instantiation: fill a template's slots and hand back an ordinary tree.

Templates are PyTrees JSON trees with placeholders and directives (``robot/formats/template.py``):
optional steps switched by slots, and a branch repeated per list element — so
search_pick_selector takes any number of candidate locations.

Slots are checked against their types and the live vocabulary first; the filled tree is then an
ordinary submission that still goes through the gate like any other.
"""

from __future__ import annotations

from typing import Any

from robot.contract import Contract, RootstockSpec, SlotSpec
from robot.formats.template import expand
from robot.gate import did_you_mean, vocabulary_sets
from robot.problems import Problem

class RootstockError(ValueError):
    """Slots that do not fit the rootstock; ``problems`` says which and why."""

    def __init__(self, problems: list[Problem]) -> None:
        super().__init__("; ".join(str(p) for p in problems))
        self.problems = problems


def check_slots(spec: RootstockSpec, slots: dict[str, Any], vocabulary: Any) -> tuple[dict[str, Any], list[Problem]]:
    """Slots with defaults filled in, and every problem with them."""
    vocab = vocabulary_sets(vocabulary)
    problems: list[Problem] = []
    filled: dict[str, Any] = {}
    for name in slots:
        if name not in spec.slots:
            problems.append(Problem(code="unknown_param", node=name, message=f"rootstock has no slot {name!r}",
                                    hint=did_you_mean(name, spec.slots)))
    for name, slot in spec.slots.items():
        if name not in slots or slots[name] is None:
            if slot.required:
                problems.append(Problem(code="missing_param", node=name, message=f"slot {name!r} is required",
                                        hint=slot.description))
            else:
                filled[name] = slot.default if slot.default is not None else _empty(slot)
            continue
        value = slots[name]
        problem = _slot_problem(name, value, slot, vocab)
        if problem:
            problems.append(problem)
        filled[name] = value
    return filled, problems


def _empty(slot: SlotSpec) -> Any:
    return {"bool": False, "string_list": [], "string": "", "integer": 0, "number": 0.0}[slot.type]


def _slot_problem(name: str, value: Any, slot: SlotSpec, vocab: dict[str, frozenset[str]]) -> Problem | None:
    if slot.type == "bool":
        return None if isinstance(value, bool) else Problem(code="bad_type", node=name, message=f"slot {name!r} must be a bool")
    if slot.type in ("integer", "number"):
        return _number_slot_problem(name, value, slot)
    values = value if slot.type == "string_list" else [value]
    if slot.type == "string_list" and (not isinstance(value, list) or len(value) < slot.min_items):
        return Problem(code="bad_type", node=name,
                       message=f"slot {name!r} must be a list of at least {slot.min_items} names", hint=slot.description)
    allowed: set[str] = set()
    for cls in slot.vocabulary:
        allowed |= vocab[cls]
    for item in values:
        if not isinstance(item, str) or not item:
            return Problem(code="bad_type", node=name, message=f"slot {name!r} takes names (strings)")
        if slot.enum is not None and item not in slot.enum:
            return Problem(code="bad_value", node=name, message=f"slot {name!r} must be one of {', '.join(slot.enum)}",
                           hint=did_you_mean(item, slot.enum))
        if slot.vocabulary and item not in allowed:
            return Problem(code="unknown_vocabulary", node=name,
                           message=f"{item!r} is not a {' or '.join(slot.vocabulary)} in this world",
                           hint=did_you_mean(item, allowed))
    return None


def _number_slot_problem(name: str, value: Any, slot: SlotSpec) -> Problem | None:
    if isinstance(value, bool) or not isinstance(value, int | float) or (slot.type == "integer" and not isinstance(value, int)):
        return Problem(code="bad_type", node=name, message=f"slot {name!r} must be an {slot.type}" if slot.type == "integer"
                       else f"slot {name!r} must be a number", hint=slot.description)
    if slot.minimum is not None and value < slot.minimum or slot.maximum is not None and value > slot.maximum:
        return Problem(code="bad_value", node=name, message=f"slot {name!r}={value} is outside [{slot.minimum}, {slot.maximum}]",
                       hint=slot.description)
    return None


def instantiate(contract: Contract, rootstock: str, slots: dict[str, Any], vocabulary: Any) -> dict[str, Any]:
    """Fill ``rootstock`` with ``slots``; returns a PyTrees JSON tree. Raises RootstockError."""
    spec = contract.rootstocks.get(rootstock)
    if spec is None:
        raise RootstockError([Problem(code="unknown_operator", node=rootstock, message=f"no rootstock {rootstock!r}",
                                      hint=did_you_mean(rootstock, contract.rootstocks))])
    filled, problems = check_slots(spec, slots, vocabulary)
    if problems:
        raise RootstockError(problems)
    expanded = expand(spec.template, filled)
    assert isinstance(expanded, dict)
    return expanded
