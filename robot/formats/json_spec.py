"""The PyTrees JSON behavior-tree spec: parse into the IR, and serialize back.

The shape is the one published work on contract-grounded synthesis used, so trees written for it
run here unchanged::

    {"root": NODE, "blackboard": {"initial": {...}}}            # blackboard optional
    NODE = {"type": "sequence" | "selector" | "parallel", "name": ..., "memory": bool,
            "children": [NODE, ...]}                               # parallel also has "policy"
         | {"type": "decorator", "decorator": "retry", "num_failures": 3, "child": NODE}
         | {"type": "condition", "name": ..., "key": K, "operator": "==", "value": V}
         | {"type": "action", "name": ..., "action": SKILL, "params": {...}, "outputs": {...}}

A parameter is a plain literal, ``{"literal": V}``, ``{"source": "blackboard", "key": K,
"default": V}``, ``{"pose": {...}}`` or ``{"path": [...]}``.

This module checks only the *shape* of the document (what the format itself requires). Whether
operators exist, are permitted, and whether skills and parameters fit the contract is the gate's
job, so the two kinds of mistake are reported with their own codes. Parsing never raises: every
problem, including absurd sizes and depths, comes back as a :class:`~robot.problems.Problem`.
"""

from __future__ import annotations

import json
import math
import re
from typing import Any

from robot.limits import Limits
from robot.ir import ROOT_ID, Action, Composite, Condition, Decorator, Node, Param, Tree, child_id
from robot.problems import Problem

#: Keys that annotate a node for people; accepted on every node and ignored.
ANNOTATION_KEYS = frozenset({"name", "description", "comment", "id"})
STRUCTURAL_KEYS = {
    "composite": frozenset({"type", "children"}),
    "decorator": frozenset({"type", "decorator", "child", "children"}),
    "condition": frozenset({"type", "key", "operator", "value"}),
    "action": frozenset({"type", "action", "params", "outputs"}),
}
COMPOSITE_TYPES = frozenset({"sequence", "selector", "fallback", "parallel"})
#: How deep values (parameters, condition values, blackboard entries) may nest inside a tree of
#: the deepest allowed shape; with it a whole document stays well inside what answers can carry.
VALUE_DEPTH = 32
#: A JSON escape of a UTF-16 surrogate: the only way JSON text can smuggle in a lone one.
_SURROGATE_ESCAPE = re.compile(r"\\u[dD][89a-fA-F]")


class _Budget:
    """Counts nodes while parsing so a huge tree stops early instead of being built in full."""

    def __init__(self, limits: Limits) -> None:
        self.limits = limits
        self.nodes = 0
        self.exhausted = False


def loads(bt: str | bytes | dict[str, Any], limits: Limits) -> tuple[Any, list[Problem]]:
    """Text (or an already-decoded object) -> Python object, within the size limits."""
    if isinstance(bt, dict):
        # An object is examined exactly as its JSON text would be (byte limit included), and
        # whatever JSON cannot carry (integers beyond its digit limit, cycles, sets) is refused here.
        if _nests_deeper(bt, _max_nesting(limits)):
            return None, [_nests_too_deep(limits)]
        if _least_size(bt, limits.max_bytes) > limits.max_bytes:
            return None, [Problem(code="limit_exceeded", message=f"tree is more than the {limits.max_bytes:,} bytes allowed",
                                  hint="Submit a smaller tree; use rootstocks or loops (repeat/retry) instead of copies.")]
        try:
            bt = json.dumps(bt, ensure_ascii=False, separators=(",", ":"))
        except RecursionError:
            return None, [_too_deep(limits)]
        except (ValueError, TypeError) as exc:
            too_large = isinstance(exc, ValueError) and "Circular" not in str(exc)
            return None, [Problem(code="limit_exceeded" if too_large else "syntax",
                                  message=f"not a JSON document: {str(exc)[:120]}",
                                  hint="Submit JSON text or an object of JSON values of ordinary size.")]
    if isinstance(bt, bytes):
        if len(bt) > limits.max_bytes:
            return None, [_too_big(len(bt), limits)]
        try:
            bt = bt.decode("utf-8")
        except UnicodeDecodeError as exc:
            return None, [Problem(code="syntax", message=f"not UTF-8 text: {exc.reason} at byte {exc.start}",
                                  hint="Submit the tree as UTF-8 encoded JSON.")]
    if not isinstance(bt, str):
        return None, [Problem(code="syntax", message=f"expected JSON text or an object, got {type(bt).__name__}",
                              hint='Submit {"root": {...}}.')]
    if len(bt) > limits.max_bytes:  # every character is at least one byte: no need to encode it
        return None, [_too_big(len(bt), limits)]
    size = len(bt.encode("utf-8", errors="surrogatepass")) if len(bt) * 4 > limits.max_bytes else len(bt)
    if size > limits.max_bytes:
        return None, [_too_big(size, limits)]
    if not bt.isascii():
        try:
            bt.encode("utf-8")
        except UnicodeEncodeError as exc:
            return None, [_not_unicode(f"character {exc.start}")]
    try:
        doc = json.loads(bt, object_pairs_hook=_object, parse_constant=_constant, parse_float=_float)
        if isinstance(doc, dict | list) and _nests_deeper(doc, _max_nesting(limits)):
            return None, [_nests_too_deep(limits)]
        if _SURROGATE_ESCAPE.search(bt):
            where = _lone_surrogate(doc)
            if where is not None:
                return None, [_not_unicode(where)]
        return doc, []
    except RecursionError:
        return None, [_too_deep(limits)]
    except _Ambiguous as exc:
        return None, [Problem(code="syntax", message=f"not strict JSON: {exc}", hint=exc.hint)]
    except json.JSONDecodeError as exc:
        return None, [Problem(code="syntax", pointer=f"line {exc.lineno} column {exc.colno}",
                              message=f"not valid JSON: {exc.msg} (line {exc.lineno}, column {exc.colno})",
                              hint="Check commas, quotes and brackets; the tree must be one JSON object.")]
    except ValueError as exc:  # e.g. integer strings longer than Python's digit limit
        return None, [Problem(code="limit_exceeded", message=f"JSON value too large: {exc}",
                              hint="Numbers and strings must be of ordinary size.")]


class _Ambiguous(Exception):
    """JSON text that parsers read differently: a key twice in one object (Python keeps the last
    value, other readers the first, so a reviewer's tool and the robot would see two trees), or a
    NaN / Infinity (not JSON at all; Python accepts it, strict readers refuse it)."""

    def __init__(self, message: str, hint: str) -> None:
        super().__init__(message)
        self.hint = hint


def _object(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise _Ambiguous(f"the key {key[:40]!r} appears twice in one object",
                             "Write each key once per object; readers disagree on which value counts.")
        out[key] = value
    return out


def _constant(token: str) -> Any:
    raise _Ambiguous(f"{token} is not a number JSON allows", "Numbers must be finite (no NaN or Infinity).")


def _float(text: str) -> float:
    number = float(text)
    if not math.isfinite(number):  # 1e999 overflows to infinity
        raise _Ambiguous(f"{text[:40]} is too large to be a finite number", "Numbers must be finite and of ordinary size.")
    return number


def _max_nesting(limits: Limits) -> int:
    """JSON levels a tree may use: two per node (a node and its children list) plus a value."""
    return 2 * limits.max_depth + VALUE_DEPTH


def _nests_too_deep(limits: Limits) -> Problem:
    return Problem(code="limit_exceeded",
                   message=f"tree nests deeper than {limits.max_depth} nodes, or a value deeper than {VALUE_DEPTH} "
                           f"levels (JSON nesting over {_max_nesting(limits)})",
                   hint="Flatten the tree (sequences take any number of children) and keep values simple.")


def _nests_deeper(doc: dict[str, Any] | list[Any], cap: int) -> bool:
    """True if objects and arrays nest more than ``cap`` levels (iterative; containers only)."""
    stack: list[tuple[Any, int]] = [(doc, 1)]
    while stack:
        item, depth = stack.pop()
        if depth > cap:
            return True
        for child in item.values() if isinstance(item, dict) else item:
            if isinstance(child, dict | list):
                stack.append((child, depth + 1))
    return False


def _least_size(doc: Any, cap: int) -> int:
    """A lower bound of the object's JSON size in bytes, counted only until it passes ``cap``, so
    that an enormous object is refused without serializing it."""
    total, stack = 0, [doc]
    while stack and total <= cap:
        item = stack.pop()
        if isinstance(item, str):
            total += len(item) + 2
        elif isinstance(item, dict):
            total += 2 + len(item)
            stack.extend(item.keys())
            stack.extend(item.values())
        elif isinstance(item, list):
            total += 2 + len(item)
            stack.extend(item)
        else:
            total += 1
    return total


def _too_deep(limits: Limits) -> Problem:
    return Problem(code="limit_exceeded", message="JSON nesting is far deeper than any tree allowed",
                   hint=f"Trees may nest at most {limits.max_depth} nodes deep.")


def _not_unicode(where: str) -> Problem:
    # A lone surrogate is not text: it cannot be encoded, so no answer quoting it could be sent.
    return Problem(code="syntax", pointer=where if where.startswith("/") else "",
                   message=f"not valid Unicode text: a lone UTF-16 surrogate at {where or 'the top level'}",
                   hint="Submit UTF-8 text; \\uD800-\\uDFFF escapes must come in high-low pairs.")


def _lone_surrogate(doc: Any) -> str | None:
    """JSON pointer of the first key or string holding a lone surrogate (None: all text is valid).

    Iterative, since a decoded document may be nested far deeper than any tree allowed.
    """
    stack: list[tuple[Any, str]] = [(doc, "")]
    while stack:
        item, pointer = stack.pop()
        if isinstance(item, str):
            if not _encodable(item):
                return pointer or "/"
        elif isinstance(item, dict):
            for key in item:
                if isinstance(key, str) and not _encodable(key):
                    return f"a key in {pointer or '/'}"
            stack.extend((value, f"{pointer}/{_escape(str(key))}") for key, value in item.items())
        elif isinstance(item, list):
            stack.extend((value, f"{pointer}/{index}") for index, value in enumerate(item))
    return None


def _encodable(text: str) -> bool:
    if text.isascii():
        return True
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return False
    return True


def _too_big(size: int, limits: Limits) -> Problem:
    return Problem(code="limit_exceeded", message=f"tree is {size:,} bytes, more than the {limits.max_bytes:,} allowed",
                   hint="Submit a smaller tree; use rootstocks or loops (repeat/retry) instead of copies.")


def parse(bt: str | bytes | dict[str, Any], limits: Limits | None = None) -> tuple[Tree | None, list[Problem]]:
    """Parse a JSON tree into the IR. Returns the tree (None if unusable) and the shape problems."""
    limits = limits or Limits()
    doc, problems = loads(bt, limits)
    if problems:
        return None, problems
    if not isinstance(doc, dict):
        return None, [Problem(code="syntax", pointer="", message=f"top level is a JSON {_json_type(doc)}, not an object",
                              hint='A tree is {"root": {...}, "blackboard": {"initial": {...}}}.')]
    if "root" not in doc:
        hint = 'Wrap the root node as {"root": {...}}.' if "type" in doc else 'A tree is {"root": {...}}.'
        return None, [Problem(code="syntax", pointer="/root", message="missing 'root'", hint=hint)]
    for key in doc:
        if key not in ("root", "blackboard"):
            problems.append(Problem(code="syntax", pointer=f"/{_escape(str(key))}", message=f"unknown top-level key {key!r}",
                                    hint="Only 'root' and 'blackboard' are allowed at the top level."))
    blackboard = _parse_blackboard(doc.get("blackboard"), problems, limits)
    budget = _Budget(limits)
    root = _parse_node(doc["root"], ROOT_ID, "/root", 1, budget, problems)
    limit_problems = [p for p in problems if p.code == "limit_exceeded"]
    if limit_problems:
        return None, limit_problems  # an oversized tree is refused as a whole, not examined
    if root is None:
        return None, problems
    return Tree(root=root, blackboard=blackboard, format="json"), problems


def _parse_blackboard(value: Any, problems: list[Problem], limits: Limits) -> dict[str, Any]:
    if value is None:
        return {}
    initial = value.get("initial") if isinstance(value, dict) else None
    if not isinstance(value, dict) or not isinstance(initial, dict | None) or set(value) - {"initial"}:
        problems.append(Problem(code="syntax", pointer="/blackboard", message="blackboard must be {\"initial\": {key: value}}",
                                hint="Put start values under blackboard.initial."))
        return {}
    initial = initial or {}
    for key in initial:
        if not _valid_key(key, limits):
            problems.append(Problem(code="bad_value", pointer=f"/blackboard/initial/{_escape(key)}",
                                    message=f"blackboard key {key[:40]!r} is not a valid key",
                                    hint="Keys are letters, digits, '_' and '/', starting with a letter or '_'."))
    return dict(initial)


def _parse_node(raw: Any, node_id: str, pointer: str, depth: int, budget: _Budget,
                problems: list[Problem]) -> Node | None:
    limits = budget.limits
    if budget.exhausted:
        return None
    budget.nodes += 1
    if budget.nodes > limits.max_nodes:
        budget.exhausted = True
        problems.append(Problem(code="limit_exceeded", node=node_id, pointer=pointer,
                                message=f"tree has more than {limits.max_nodes:,} nodes",
                                hint="Submit a smaller tree."))
        return None
    if depth > limits.max_depth:
        budget.exhausted = True
        problems.append(Problem(code="limit_exceeded", node=node_id, pointer=pointer,
                                message=f"tree nests deeper than {limits.max_depth} nodes",
                                hint="Flatten the tree; sequences take any number of children."))
        return None
    if not isinstance(raw, dict):
        problems.append(Problem(code="syntax", node=node_id, pointer=pointer,
                                message=f"a node must be a JSON object, got a {_json_type(raw)}",
                                hint='Write nodes as {"type": ..., ...}.'))
        return None
    node_type = raw.get("type")
    if not isinstance(node_type, str) or not node_type:
        problems.append(Problem(code="syntax", node=node_id, pointer=f"{pointer}/type",
                                message="node has no 'type'",
                                hint="type is one of sequence, selector, parallel, decorator, condition, action."))
        return None
    name = raw.get("name", "")
    if not isinstance(name, str):
        problems.append(Problem(code="bad_type", node=node_id, pointer=f"{pointer}/name", message="name must be a string"))
        name = ""
    elif len(name) > limits.max_string:
        problems.append(_long_string(node_id, f"{pointer}/name", "name", limits))
        name = name[: limits.max_string]
    if node_type == "action":
        return _parse_action(raw, node_id, pointer, name, problems, limits)
    if node_type == "condition":
        return _parse_condition(raw, node_id, pointer, name, problems, limits)
    if node_type == "decorator":
        return _parse_decorator(raw, node_id, pointer, name, depth, budget, problems)
    if node_type in COMPOSITE_TYPES or "children" in raw:
        # An unknown type with children is parsed as a composite so that mistakes below it are
        # reported too; the gate then answers unknown_operator for the type itself.
        return _parse_composite(raw, node_type, node_id, pointer, name, depth, budget, problems)
    return Composite(id=node_id, operator=node_type[: limits.max_string], name=name, source=pointer)


def _fields(raw: dict[str, Any], kind: str) -> dict[str, Any]:
    skip = STRUCTURAL_KEYS[kind] | ANNOTATION_KEYS
    return {k: v for k, v in raw.items() if k not in skip}


def _parse_composite(raw: dict[str, Any], node_type: str, node_id: str, pointer: str, name: str, depth: int,
                     budget: _Budget, problems: list[Problem]) -> Composite:
    node = Composite(id=node_id, operator=node_type[: budget.limits.max_string], name=name, source=pointer,
                     fields=_fields(raw, "composite"))
    children = raw.get("children", [])
    if not isinstance(children, list):
        problems.append(Problem(code="syntax", node=node_id, pointer=f"{pointer}/children",
                                message="children must be a list of nodes", hint='Write "children": [{...}, ...].'))
        return node
    for index, raw_child in enumerate(children):
        child = _parse_node(raw_child, child_id(node_id, index), f"{pointer}/children/{index}", depth + 1, budget, problems)
        if child is not None:
            node.nodes.append(child)
        if budget.exhausted:
            break
    return node


def _parse_decorator(raw: dict[str, Any], node_id: str, pointer: str, name: str, depth: int, budget: _Budget,
                     problems: list[Problem]) -> Decorator:
    operator = raw.get("decorator")
    if not isinstance(operator, str) or not operator:
        problems.append(Problem(code="syntax", node=node_id, pointer=f"{pointer}/decorator",
                                message="decorator node has no 'decorator' name",
                                hint='Write "decorator": "retry" (or inverter, repeat, timeout).'))
        operator = ""
    node = Decorator(id=node_id, operator=operator[: budget.limits.max_string], name=name, source=pointer,
                     fields=_fields(raw, "decorator"))
    if "child" not in raw:
        return node  # the gate reports the missing child
    node.child = _parse_node(raw["child"], child_id(node_id, 0), f"{pointer}/child", depth + 1, budget, problems)
    return node


def _parse_condition(raw: dict[str, Any], node_id: str, pointer: str, name: str, problems: list[Problem],
                     limits: Limits) -> Condition:
    node = Condition(id=node_id, operator="condition", name=name, source=pointer)
    key = raw.get("key")
    if not isinstance(key, str) or not key:
        problems.append(Problem(code="missing_field", node=node_id, pointer=f"{pointer}/key",
                                message="condition has no blackboard 'key'", hint='Write "key": "detected_objects".'))
    elif not _valid_key(key, limits):
        problems.append(Problem(code="bad_value", node=node_id, pointer=f"{pointer}/key",
                                message=f"{key[:40]!r} is not a valid blackboard key",
                                hint="Keys are letters, digits, '_' and '/', starting with a letter or '_'."))
    else:
        node.key = key
    comparison = raw.get("operator")
    if not isinstance(comparison, str) or not comparison:
        problems.append(Problem(code="missing_field", node=node_id, pointer=f"{pointer}/operator",
                                message="condition has no 'operator'",
                                hint="operator is one of == != > >= < <= in contains truthy."))
    else:
        node.comparison = comparison[: limits.max_string]
    node.value = raw.get("value")
    if "value" not in raw and node.comparison != "truthy":
        problems.append(Problem(code="missing_field", node=node_id, pointer=f"{pointer}/value",
                                message=f"condition '{node.comparison}' needs a 'value' to compare with",
                                hint="Only the truthy operator works without a value."))
    for key_name in raw.keys() - STRUCTURAL_KEYS["condition"] - ANNOTATION_KEYS:
        problems.append(Problem(code="unknown_field", node=node_id, pointer=f"{pointer}/{_escape(str(key_name))}",
                                message=f"condition has no field {str(key_name)[:40]!r}", hint="Fields: key, operator, value."))
    return node


def _parse_action(raw: dict[str, Any], node_id: str, pointer: str, name: str, problems: list[Problem],
                  limits: Limits) -> Action:
    skill = raw.get("action")
    if not isinstance(skill, str) or not skill:
        problems.append(Problem(code="syntax", node=node_id, pointer=f"{pointer}/action",
                                message="action node has no 'action' (skill name)",
                                hint='Write "action": "navigate" (a skill from get_skill_library).'))
        skill = ""
    node = Action(id=node_id, operator="action", name=name, source=pointer, skill=skill[: limits.max_string])
    for key_name in raw.keys() - STRUCTURAL_KEYS["action"] - ANNOTATION_KEYS:
        problems.append(Problem(code="unknown_field", node=node_id, pointer=f"{pointer}/{_escape(str(key_name))}",
                                message=f"action node has no field {str(key_name)[:40]!r}",
                                hint="Action fields: name, action, params, outputs. Skill parameters go inside params."))
    params = raw.get("params", {})
    if params is None:
        params = {}
    if not isinstance(params, dict):
        problems.append(Problem(code="syntax", node=node_id, pointer=f"{pointer}/params",
                                message="params must be an object", hint='Write "params": {"target_location": "pantry"}.'))
        params = {}
    for param_name, raw_value in params.items():
        param = _parse_param(raw_value, node_id, f"{pointer}/params/{_escape(param_name)}", problems, limits)
        if param is not None:
            node.params[param_name[: limits.max_string]] = param
    outputs = raw.get("outputs", {})
    if outputs is None:
        outputs = {}
    if not isinstance(outputs, dict):
        problems.append(Problem(code="syntax", node=node_id, pointer=f"{pointer}/outputs",
                                message="outputs must map skill outputs to blackboard keys",
                                hint='Write "outputs": {"detected_objects": "found"}.'))
        outputs = {}
    for output, key in outputs.items():
        if not isinstance(key, str) or not _valid_key(key, limits):
            problems.append(Problem(code="bad_value", node=node_id, pointer=f"{pointer}/outputs/{_escape(output)}",
                                    message=f"output {output[:40]!r} must map to a blackboard key name",
                                    hint="Keys are letters, digits, '_' and '/', starting with a letter or '_'."))
            continue
        node.outputs[output[: limits.max_string]] = key
    return node


def _parse_param(raw: Any, node_id: str, pointer: str, problems: list[Problem], limits: Limits) -> Param | None:
    if isinstance(raw, str) and len(raw) > limits.max_string:
        problems.append(_long_string(node_id, pointer, "parameter", limits))
        return None
    if not isinstance(raw, dict):
        return Param.literal(raw)
    if "source" in raw:
        if raw.get("source") != "blackboard" or not isinstance(raw.get("key"), str) or set(raw) - {"source", "key", "default"}:
            problems.append(Problem(code="syntax", node=node_id, pointer=pointer,
                                    message="a blackboard parameter is {\"source\": \"blackboard\", \"key\": K, \"default\": V}",
                                    hint="source must be 'blackboard' and key a string; default is optional."))
            return None
        if not _valid_key(raw["key"], limits):
            problems.append(Problem(code="bad_value", node=node_id, pointer=f"{pointer}/key",
                                    message=f"{raw['key'][:40]!r} is not a valid blackboard key",
                                    hint="Keys are letters, digits, '_' and '/', starting with a letter or '_'."))
            return None
        return Param.blackboard(raw["key"], raw.get("default"), "default" in raw)
    if len(raw) == 1:
        (tag, value), = raw.items()
        if tag in ("literal", "pose", "path"):
            return Param.literal(value)
    return Param.literal(raw)


def _long_string(node_id: str, pointer: str, what: str, limits: Limits) -> Problem:
    return Problem(code="limit_exceeded", node=node_id, pointer=pointer,
                   message=f"{what} is longer than {limits.max_string} characters",
                   hint="Names and parameters are short vocabulary words.")


def _valid_key(key: Any, limits: Limits) -> bool:
    if not isinstance(key, str) or not key or len(key) > limits.max_string:
        return False
    if not (key[0].isascii() and (key[0].isalpha() or key[0] == "_")):
        return False
    return all(c.isascii() and (c.isalnum() or c in "_/.-") for c in key)


def _json_type(value: Any) -> str:
    return {dict: "object", list: "array", str: "string", bool: "boolean", int: "number",
            float: "number", type(None): "null"}.get(type(value), type(value).__name__)


def _escape(token: str) -> str:
    """Escape a JSON-pointer token (RFC 6901)."""
    return token.replace("~", "~0").replace("/", "~1")


# --- serialization -------------------------------------------------------------------------


def to_dict(tree: Tree) -> dict[str, Any]:
    """IR -> the JSON spec as a Python object (canonical: the same tree gives the same object)."""
    doc: dict[str, Any] = {"root": _node_to_dict(tree.root)}
    if tree.blackboard:
        doc["blackboard"] = {"initial": dict(tree.blackboard)}
    return doc


def dumps(tree: Tree, indent: int | None = 2) -> str:
    return json.dumps(to_dict(tree), indent=indent, ensure_ascii=False)


def _node_to_dict(node: Node) -> dict[str, Any]:
    # Iterative would be needed only beyond Python's recursion limit; the gate caps depth at 64.
    out: dict[str, Any]
    if isinstance(node, Action):
        out = {"type": "action", "name": node.name, "action": node.skill,
               "params": {name: _param_to_json(p) for name, p in node.params.items()}}
        if node.outputs:
            out["outputs"] = dict(node.outputs)
        return out
    if isinstance(node, Condition):
        out = {"type": "condition", "name": node.name, "key": node.key, "operator": node.comparison}
        if node.comparison != "truthy" or node.value is not None:
            out["value"] = node.value
        return out
    if isinstance(node, Decorator):
        out = {"type": "decorator", "name": node.name, "decorator": node.operator, **node.fields}
        if node.child is not None:
            out["child"] = _node_to_dict(node.child)
        return out
    assert isinstance(node, Composite)
    return {"type": node.operator, "name": node.name, **node.fields,
            "children": [_node_to_dict(child) for child in node.nodes]}


def _param_to_json(param: Param) -> Any:
    if param.source == "blackboard":
        out: dict[str, Any] = {"source": "blackboard", "key": param.key}
        if param.has_default:
            out["default"] = param.default
        return out
    value = param.value
    if isinstance(value, dict):
        return {"pose": value} if {"x", "y"} <= value.keys() else {"literal": value}
    if isinstance(value, list):
        return {"path": value} if value and all(isinstance(v, dict) for v in value) else {"literal": value}
    return value
