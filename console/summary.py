"""A plain-language summary of a tree: what the operator reads before saying Execute.

Generated from the tree itself (parsed into the shared IR), never from the prompt, so it says what
the robot *will* do, including what the agent got wrong. Each step is phrased from the skill's
``summary`` templates in the contract; control flow becomes numbered steps, "if that fails,
instead: ...", "up to N tries", and so on.
"""

from __future__ import annotations

import string
from typing import Any

from console.contract_view import ContractView
from robot.formats import json_spec
from robot.ir import Action, Composite, Condition, Decorator, Node, Param, Tree

#: BT.CPP v4 controls that read like their PyTrees kin (BT.CPP's Sequence keeps its place while a
#: child runs, as py_trees' memory sequence does). The reactive ones have their own wording.
_KIN = {"Sequence": "sequence", "SequenceWithMemory": "sequence", "Fallback": "selector", "fallback": "selector"}

_COMPARISON_WORDS = {"==": "is", "!=": "is not", ">": "is more than", ">=": "is at least", "<": "is less than",
                     "<=": "is at most", "in": "is one of", "contains": "contains"}


def summarize(tree: dict[str, Any] | Tree, contract: ContractView | None = None) -> list[str]:
    """Numbered lines describing the tree; nested steps are indented by two spaces per level."""
    if not isinstance(tree, Tree):
        parsed, _ = json_spec.parse(tree)
        if parsed is None:
            return ["(the tree could not be read)"]
        tree = parsed
    lines: list[str] = []
    _describe(tree.root, contract, lines, depth=0, number=None)
    return lines


def summary_text(tree: dict[str, Any] | Tree, contract: ContractView | None = None) -> str:
    return "\n".join(summarize(tree, contract))


def step_phrase(node: Action, contract: ContractView | None) -> str:
    """One skill step in words, from the contract's templates (first one fully filled)."""
    values = {name: _value_words(param) for name, param in node.params.items()}
    skill = contract.skills.get(node.skill) if contract else None
    for template in (skill.summary if skill else []):
        fields = {name for _, name, _, _ in string.Formatter().parse(template) if name}
        if fields <= values.keys():
            return template.format(**values)
    args = ", ".join(f"{k}={v}" for k, v in values.items())
    return f"{node.skill}({args})" if args else node.skill


def _value_words(param: Param) -> str:
    if param.source == "blackboard":
        default = f", else {param.default}" if param.has_default else ""
        return f"the place stored as '{param.key}'{default}"
    value = param.value
    if isinstance(value, dict) and {"x", "y"} <= value.keys():
        return f"({value['x']}, {value['y']})"
    if isinstance(value, list):
        return f"{len(value)} poses"
    return str(value)


def _describe(node: Node, contract: ContractView | None, lines: list[str], depth: int, number: str | None) -> None:
    prefix = "  " * depth + (f"{number} " if number else "")
    if isinstance(node, Action):
        lines.append(prefix + step_phrase(node, contract))
    elif isinstance(node, Condition):
        lines.append(prefix + _condition_words(node))
    elif isinstance(node, Decorator):
        _describe_decorator(node, contract, lines, depth, prefix)
    elif isinstance(node, Composite):
        _describe_composite(node, contract, lines, depth, prefix)


def _search_places(node: Composite, contract: ContractView | None) -> tuple[list[str], list[str]] | None:
    """A search selector — branches that go somewhere, then do the same steps — as (places, steps)."""
    places: list[str] = []
    shapes: set[tuple[str, ...]] = set()
    for branch in node.children:
        if not (isinstance(branch, Composite) and _KIN.get(branch.operator, branch.operator) == "sequence" and len(branch.children) > 1):
            return None
        first = branch.children[0]
        literals = [p.value for p in first.params.values() if p.source == "literal"] if isinstance(first, Action) else []
        if len(literals) != 1 or not isinstance(literals[0], str):
            return None
        places.append(literals[0])
        rest = tuple(_flat_phrase(child, contract) for child in branch.children[1:])
        if None in rest:
            return None
        shapes.add((step_phrase(first, contract).replace(literals[0], "{place}"),) + rest)  # type: ignore[operator]
    if len(shapes) != 1 or len(places) < 2:
        return None
    shape = shapes.pop()
    return places, [shape[0].replace("{place}", "it")] + list(shape[1:])


def _flat_phrase(node: Node, contract: ContractView | None) -> str | None:
    if isinstance(node, Action):
        return step_phrase(node, contract)
    if isinstance(node, Condition):
        return _condition_words(node)
    return None


def _condition_words(node: Condition) -> str:
    if node.comparison == "truthy":
        return f"check that '{node.key}' is set and not empty"
    return f"check that '{node.key}' {_COMPARISON_WORDS.get(node.comparison, node.comparison)} {node.value!r}"


def _number(value: Any) -> float | None:
    """A field's number, also from XML attribute text (a tree that has not been normalized yet)."""
    try:
        return float(value) if value is not None and not isinstance(value, bool) else None
    except (TypeError, ValueError):
        return None


def _times(count: Any, once: str, forever: str) -> str:
    n = _number(count)
    return forever if n == -1 else once.format(f"{n:g}" if n is not None else "?")


def _seconds(msec: Any) -> str:
    n = _number(msec)
    return f"{n / 1000:g}" if n is not None else "?"


def _describe_decorator(node: Decorator, contract: ContractView | None, lines: list[str], depth: int, prefix: str) -> None:
    fields = node.fields
    header = {
        "retry": f"try up to {fields.get('num_failures', '?')} times:",
        "repeat": f"do {fields.get('num_success', '?')} times:",
        "timeout": f"within {fields.get('duration', '?')} s (otherwise stop and count it as failed):",
        "inverter": "succeed only if this fails:",
        "failure_is_success": "try this, and carry on even if it fails:",
        "success_is_failure": "do this, then count it as failed:",
        "RetryUntilSuccessful": _times(fields.get("num_attempts"), "try up to {} times:", "try until it works:"),
        "Repeat": _times(fields.get("num_cycles"), "do {} times:", "keep repeating:"),
        "Timeout": f"within {_seconds(fields.get('msec'))} s (otherwise stop and count it as failed):",
        "Delay": f"wait {_seconds(fields.get('delay_msec'))} s, then:",
        "Inverter": "succeed only if this fails:",
        "ForceSuccess": "try this, and carry on even if it fails:",
        "ForceFailure": "do this, then count it as failed:",
        "KeepRunningUntilFailure": "keep doing this until it fails:",
    }.get(node.operator, f"{node.operator}:")
    lines.append(prefix + header)
    if node.child is not None:
        _describe(node.child, contract, lines, depth + 1, None)


def _describe_composite(node: Composite, contract: ContractView | None, lines: list[str], depth: int, prefix: str) -> None:
    children = node.children
    operator = _KIN.get(node.operator, node.operator)
    if len(children) == 1 and operator in ("sequence", "selector", "ReactiveSequence", "ReactiveFallback"):
        # one child: the composite changes nothing the operator needs to read
        _describe(children[0], contract, lines, depth, prefix.strip() or None)
        return
    check = _flat_phrase(children[0], contract) if operator == "ReactiveFallback" and len(children) == 2 else None
    if check:
        lines.append(prefix + f"until this holds (checked all the time): {check}")
        _describe(children[1], contract, lines, depth + 1, "meanwhile:")
    elif operator == "ReactiveFallback":
        lines.append(prefix + "try each in turn until one works, going back to the earlier ones all the time:")
        for index, child in enumerate(children):
            _describe(child, contract, lines, depth + 1, "first:" if index == 0 else "if that fails, instead:")
    elif operator == "ReactiveSequence":
        lines.append(prefix + "in order, while each earlier step still holds (checked all the time):")
        for index, child in enumerate(children, 1):
            _describe(child, contract, lines, depth + 1, f"{index}.")
    elif operator == "sequence":
        if depth == 0 and not prefix.strip():
            for index, child in enumerate(children, 1):
                _describe(child, contract, lines, depth, f"{index}.")
            return
        lines.append(prefix + "do in order:")
        for index, child in enumerate(children, 1):
            _describe(child, contract, lines, depth + 1, f"{index}.")
    elif operator == "selector" and _search_places(node, contract):
        places, steps = _search_places(node, contract)  # type: ignore[misc]
        lines.append(prefix + f"search {', then '.join(places)}, stopping at the first where all of this works:")
        for index, step in enumerate(steps, 1):
            lines.append("  " * (depth + 1) + f"{index}. {step}")
    elif operator == "selector":
        lines.append(prefix + "try each in turn until one works:")
        for index, child in enumerate(children):
            label = "first" if index == 0 else "if that fails, instead"
            _describe(child, contract, lines, depth + 1, f"{label}:")
    elif operator in ("parallel", "Parallel"):
        lines.append(prefix + f"at the same time, {_parallel_policy(node)}:")
        for child in children:
            _describe(child, contract, lines, depth + 1, "-")
    else:
        lines.append(prefix + f"{node.operator}:")
        for child in children:
            _describe(child, contract, lines, depth + 1, "-")


def _parallel_policy(node: Composite) -> str:
    if node.operator == "parallel":
        return "all of" if node.fields.get("policy", "success_on_all") == "success_on_all" else "until one of"
    needed = _number(node.fields.get("success_count", -1))
    return "all of" if needed is None or needed < 0 or needed >= len(node.children) else f"until {needed:g} of"
