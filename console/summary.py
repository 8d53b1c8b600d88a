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


# --- trees that can only end by being stopped ------------------------------------------------

_SWAPS = frozenset({"Inverter", "inverter"})
_TO_SUCCESS = frozenset({"ForceSuccess", "failure_is_success"})
_TO_FAILURE = frozenset({"ForceFailure", "success_is_failure"})
_SUCCESS, _FAILURE = "SUCCESS", "FAILURE"


def runs_until_stopped(tree: dict[str, Any] | Tree, contract: ContractView | None = None) -> bool:
    """Whether the tree, once going, may never end by itself: a loop that repeats forever (``Repeat``
    with ``num_cycles`` -1, ``KeepRunningUntilFailure``, ``RetryUntilSuccessful`` -1) whose child has
    no way out, or a step that runs until halted (a ``Spin`` with a direction), with no guard that
    ends it — a check re-evaluated in front of it (``ReactiveFallback``/``ReactiveSequence``), a
    ``Timeout`` above it, or a ``Parallel`` sibling that finishes the ``Parallel``.

    A skill's designed results come from its contract: a step whose plain-language summary says it
    runs "until stopped" never ends by itself; a skill that never runs (``conditions.running``
    "Never": CheckDetection, detect) is a check that may succeed or fail; a ``timeout`` parameter
    given may end a wait with FAILURE; any other step is taken to succeed (its failures are faults,
    not a way the operator can count on for the loop to end)."""
    if not isinstance(tree, Tree):
        parsed, _ = json_spec.parse(tree)
        if parsed is None:
            return False
        tree = parsed
    return _ending(tree.root, contract)[1]


def until_stopped_line(horizon_s: float | None = None) -> str:
    """The confirmation's (and ``graft run``'s) line for a tree that can only end by being stopped."""
    if horizon_s:
        return f"runs until stopped (or until the scenario's horizon, {horizon_s:g} s)"
    return "runs until stopped"


def _ending(node: Node | None, contract: ContractView | None) -> tuple[frozenset[str], bool]:
    """(the results the node may end with by itself, whether it may run forever once started)."""
    if node is None:
        return frozenset(), True
    if isinstance(node, Condition):
        return frozenset({_SUCCESS, _FAILURE}), False
    if isinstance(node, Action):
        ends = _action_ending(node, contract)
        return ends, not ends
    if isinstance(node, Decorator):
        return _decorator_ending(node, contract)
    if isinstance(node, Composite):
        return _composite_ending(node, contract)
    return frozenset({_SUCCESS}), False


def _action_ending(node: Action, contract: ContractView | None) -> frozenset[str]:
    if "until stopped" in step_phrase(node, contract):
        return frozenset()
    skill = contract.skills.get(node.skill) if contract else None
    running = (skill.conditions.get("running", "") if skill else "").strip().lower()
    if running.startswith("never"):
        return frozenset({_SUCCESS, _FAILURE})
    if "timeout" in node.params:
        return frozenset({_SUCCESS, _FAILURE})
    return frozenset({_SUCCESS})


def _decorator_ending(node: Decorator, contract: ContractView | None) -> tuple[frozenset[str], bool]:
    ends, stuck = _ending(node.child, contract)
    op, fields = node.operator, node.fields
    if op in ("Timeout", "timeout"):
        return ends | {_FAILURE}, False
    if op in _SWAPS:
        return frozenset({_FAILURE if e == _SUCCESS else _SUCCESS for e in ends}), stuck
    if op in _TO_SUCCESS:
        return (frozenset({_SUCCESS}) if ends else frozenset()), stuck
    if op in _TO_FAILURE:
        return (frozenset({_FAILURE}) if ends else frozenset()), stuck
    if op == "KeepRunningUntilFailure":
        return ends & {_FAILURE}, stuck or _FAILURE not in ends
    if op == "Repeat" and _number(fields.get("num_cycles")) == -1:
        return ends & {_FAILURE}, stuck or _FAILURE not in ends
    if op == "RetryUntilSuccessful" and _number(fields.get("num_attempts")) == -1:
        return ends & {_SUCCESS}, stuck or _SUCCESS not in ends
    return ends, stuck  # finite repeats and retries, Delay: the child decides


def _composite_ending(node: Composite, contract: ContractView | None) -> tuple[frozenset[str], bool]:
    children = [_ending(child, contract) for child in node.children]
    operator = _KIN.get(node.operator, node.operator)
    if operator in ("parallel", "Parallel"):
        return _parallel_ending(node, children)
    reactive = operator in ("ReactiveSequence", "ReactiveFallback")
    # a sequence goes on after a success and ends at a failure; a fallback the other way round
    go_on, stop = ((_SUCCESS, _FAILURE) if operator in ("sequence", "ReactiveSequence") else (_FAILURE, _SUCCESS))
    ends: set[str] = set()
    stuck = False
    guarded = False  # an earlier check, re-evaluated every tick, that can end the composite
    for child_ends, child_stuck in children:
        if child_stuck and not guarded:
            stuck = True
        if stop in child_ends:
            ends.add(stop)
            guarded = guarded or reactive
        if go_on not in child_ends:
            break
    else:
        ends.add(go_on)
    return frozenset(ends), stuck


def _parallel_ending(node: Composite, children: list[tuple[frozenset[str], bool]]) -> tuple[frozenset[str], bool]:
    count = len(children)
    if node.operator == "parallel":
        one = node.fields.get("policy", "success_on_all") != "success_on_all"
        need_success, need_failure = (1 if one else count), 1
    else:
        need_success = _parallel_count(node.fields.get("success_count", -1), count)
        need_failure = _parallel_count(node.fields.get("failure_count", 1), count)
    can_succeed = sum(_SUCCESS in ends for ends, _ in children)
    can_fail = sum(_FAILURE in ends for ends, _ in children)
    ends = frozenset(({_SUCCESS} if can_succeed >= need_success else set())
                     | ({_FAILURE} if can_fail >= need_failure else set()))
    return ends, not ends  # a Parallel that can finish halts a child that would run on


def _parallel_count(value: Any, count: int) -> int:
    n = _number(value)
    if n is None:
        return count
    return max(1, count + 1 + int(n)) if n < 0 else max(1, int(n))
