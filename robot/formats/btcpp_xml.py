"""BehaviorTree.CPP v4 XML: parse into the IR, serialize back.

The format a BT.CPP robot (a Nav2 stack) loads with ``BehaviorTreeFactory::createTreeFromText``::

    <root BTCPP_format="4" main_tree_to_execute="MainTree">
      <BehaviorTree ID="MainTree">
        <ReactiveFallback name="look around">
          <CheckDetection class="person"/>
          <Spin direction="left" speed="0.3"/>
        </ReactiveFallback>
      </BehaviorTree>
      <TreeNodesModel> ... </TreeNodesModel>          <!-- optional, for Groot2; ignored -->
    </root>

Mapping onto the IR (``robot.ir``):

- a built-in control node (``Sequence``, ``ReactiveFallback``, ``Parallel``, ...) is a
  :class:`~robot.ir.Composite` whose ``operator`` is the tag; its attributes other than ``name``
  are its ``fields`` (``success_count``...);
- a built-in decorator (``RetryUntilSuccessful``, ``Timeout``, ...) is a :class:`~robot.ir.Decorator`;
- any other leaf is a skill: ``<Navigate goal="elevator"/>`` (v4's compact form) and
  ``<Action ID="Navigate" goal="elevator"/>`` / ``<Condition ID="CheckDetection" .../>`` (the
  explicit form) are the same :class:`~robot.ir.Action` with ``operator="Action"``; each attribute
  is a port: a literal string, or ``{key}`` (a blackboard entry; ``{=}`` means the key named like
  the port) -> :meth:`~robot.ir.Param.blackboard`;
- ``<ScriptCondition code="battery > 30"/>`` is a :class:`~robot.ir.Condition` (only the
  ``key OP literal`` and ``key`` forms of BT.CPP's script language);
- other built-in leaves (``SubTree``, ``Script``, ``SetBlackboard``, ``AlwaysSuccess``...) become
  actions with that operator, so the gate answers ``operator_not_permitted`` (listed, not allowed)
  or ``unknown_operator``; so does an unknown tag with children. An unknown leaf tag is a skill
  name the gate answers ``unknown_skill`` for: BT.CPP's "unknown node" error.

Which attribute of a skill is an output port, and what type a port string converts to, is the
contract's knowledge, not the document's (as in BT.CPP, where the factory's port declarations
decide). That step, and the Groot2 node model of a contract, are the robot's: robot/btcpp_contract.py;
this module gives them :func:`from_string` (BT.CPP's convertFromString) and :func:`value_text`.

Parsing is hardened: defusedxml's SAX parser with DTDs, entity declarations and external
references forbidden (billion laughs and XXE stop at the ``<!DOCTYPE``), the byte limit checked
before parsing, and the depth and element limits checked while the document streams in, so a
100,000-deep nesting is refused at element 67 without building anything. Every problem carries
``line N``. This module knows the format only, never a contract (the console uses it to read and export trees).
"""

from __future__ import annotations

import json
import math
import re
import xml.sax
from dataclasses import dataclass, field
from typing import Any
from xml.sax.handler import ContentHandler
from xml.sax.saxutils import quoteattr

import defusedxml.sax
from defusedxml.common import DTDForbidden, EntitiesForbidden, ExternalReferenceForbidden

from robot.ir import ROOT_ID, Action, Composite, Condition, Decorator, Node, Param, Tree, child_id
from robot.limits import Limits
from robot.problems import Problem

#: BT.CPP v4 built-in control nodes (composites).
BUILTIN_CONTROLS = frozenset({
    "Sequence", "SequenceWithMemory", "ReactiveSequence", "AsyncSequence", "Fallback", "ReactiveFallback",
    "AsyncFallback", "Parallel", "ParallelAll", "IfThenElse", "WhileDoElse", "ManualSelector",
    "Switch2", "Switch3", "Switch4", "Switch5", "Switch6",
})
#: BT.CPP v4 built-in decorators (exactly one child).
BUILTIN_DECORATORS = frozenset({
    "Inverter", "ForceSuccess", "ForceFailure", "KeepRunningUntilFailure", "RetryUntilSuccessful", "Repeat",
    "Timeout", "Delay", "RunOnce", "Precondition", "LoopInt", "LoopDouble", "LoopString", "LoopBool",
    "EntryUpdated", "SkipUnlessUpdated", "WaitValueUpdate",
})
#: BT.CPP v4 built-in leaves that are not skills of a robot.
BUILTIN_LEAVES = frozenset({
    "AlwaysSuccess", "AlwaysFailure", "Script", "SetBlackboard", "UnsetBlackboard", "Sleep",
    "WasEntryUpdated", "SubTree", "SubTreePlus",
})
#: Tags that never name a skill when a tree is written back (they mean something to BT.CPP).
RESERVED_TAGS = BUILTIN_CONTROLS | BUILTIN_DECORATORS | BUILTIN_LEAVES | {
    "Action", "Condition", "Control", "Decorator", "ScriptCondition", "BehaviorTree", "TreeNodesModel",
    "root", "include",
}
#: BT.CPP v4 pre/post-condition scripts; this robot runs no scripts.
SCRIPT_ATTRIBUTES = frozenset({"_skipIf", "_failureIf", "_successIf", "_while", "_onSuccess", "_onFailure",
                               "_onHalted", "_post"})
#: Attributes that annotate a node for people and tools (Groot2); ignored.
ANNOTATION_ATTRIBUTES = frozenset({"_description", "_uid", "_fullpath"})

_KEY = re.compile(r"[A-Za-z_][A-Za-z0-9_/.\-]*")
_XML_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_.\-]*")
_SCRIPT = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_/.\-]*)\s*(?:(==|!=|>=|<=|>|<)\s*(.+?))?\s*")
_INTEGER = re.compile(r"[+-]?\d{1,18}")
_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d{1,3})?")

#: Comparisons ScriptCondition can spell, IR comparison -> script operator.
SCRIPT_COMPARISONS = ("==", "!=", ">=", "<=", ">", "<")

MAX_PROBLEMS = 50
"""Long-string problems beyond this many are not listed one by one."""


# --- reading: a streaming, limited SAX pass -------------------------------------------------


@dataclass(slots=True)
class _Element:
    tag: str
    attrs: dict[str, str]
    line: int
    children: list[_Element] = field(default_factory=list)


class _Abort(Exception):
    def __init__(self, problem: Problem) -> None:
        super().__init__(problem.message)
        self.problem = problem


class _Handler(ContentHandler):
    """Builds light elements while enforcing depth, element-count and string limits as it goes."""

    def __init__(self, limits: Limits) -> None:
        super().__init__()
        self.limits = limits
        self.max_elements = 2 * limits.max_nodes + 64  # tree nodes plus a TreeNodesModel
        self.locator: Any = None
        self.stack: list[_Element] = []
        self.root: _Element | None = None
        self.count = 0
        self.problems: list[Problem] = []
        self.long_strings = 0

    def setDocumentLocator(self, locator: Any) -> None:  # noqa: N802 - SAX API
        self.locator = locator

    def line(self) -> int:
        return int(self.locator.getLineNumber()) if self.locator is not None else 0

    def startElement(self, name: str, attrs: Any) -> None:  # noqa: N802 - SAX API
        line = self.line()
        depth = len(self.stack) + 1
        if depth > self.limits.max_depth + 2:  # <root> and <BehaviorTree> sit above the tree's root
            raise _Abort(Problem(code="limit_exceeded", pointer=f"line {line}",
                                 message=f"tree nests deeper than {self.limits.max_depth} nodes (line {line})",
                                 hint="Flatten the tree; a Sequence takes any number of children."))
        self.count += 1
        if self.count > self.max_elements:
            raise _Abort(Problem(code="limit_exceeded", pointer=f"line {line}",
                                 message=f"document has more than {self.max_elements:,} elements (line {line})",
                                 hint=f"Trees may have at most {self.limits.max_nodes:,} nodes."))
        values: dict[str, str] = {}
        for key in attrs.getNames():
            value = attrs.getValue(key)
            if len(value) > self.limits.max_string or len(key) > self.limits.max_string:
                self.long_strings += 1
                if self.long_strings <= MAX_PROBLEMS:
                    self.problems.append(Problem(
                        code="limit_exceeded", pointer=f"line {line}",
                        message=f"attribute {key[:40]!r} of <{name[:40]}> is longer than {self.limits.max_string} characters (line {line})",
                        hint="Names and ports are short vocabulary words."))
                value = value[: self.limits.max_string]
            values[key[: self.limits.max_string]] = value
        element = _Element(tag=name[: self.limits.max_string], attrs=values, line=line)
        if self.stack:
            self.stack[-1].children.append(element)
        else:
            self.root = element
        self.stack.append(element)

    def endElement(self, name: str) -> None:  # noqa: N802 - SAX API
        self.stack.pop()


def _to_bytes(bt: Any, limits: Limits) -> tuple[bytes | None, list[Problem]]:
    if isinstance(bt, dict):
        return None, [Problem(code="syntax", message="expected BT.CPP XML text, got a JSON object",
                              hint='Submit <root BTCPP_format="4"> ... </root> as text, with format "xml".')]
    if isinstance(bt, str):
        if len(bt) > limits.max_bytes:  # characters are at least one byte each
            return None, [_too_big(len(bt), limits)]
        data = bt.encode("utf-8", errors="surrogatepass")
    elif isinstance(bt, bytes | bytearray):
        data = bytes(bt)
    else:
        return None, [Problem(code="syntax", message=f"expected XML text, got {type(bt).__name__}",
                              hint='Submit <root BTCPP_format="4"> ... </root>.')]
    if len(data) > limits.max_bytes:
        return None, [_too_big(len(data), limits)]
    return data, []


def _too_big(size: int, limits: Limits) -> Problem:
    return Problem(code="limit_exceeded", message=f"tree is {size:,} bytes, more than the {limits.max_bytes:,} allowed",
                   hint="Submit a smaller tree; use loops (Repeat, RetryUntilSuccessful) instead of copies.")


def _read(data: bytes, limits: Limits) -> tuple[_Element | None, list[Problem]]:
    handler = _Handler(limits)
    try:
        defusedxml.sax.parseString(data, handler, forbid_dtd=True, forbid_entities=True, forbid_external=True)
    except _Abort as abort:
        return None, [abort.problem]
    except DTDForbidden:
        line = handler.line()
        return None, [Problem(code="syntax", pointer=f"line {line}",
                              message=f"a document type declaration (<!DOCTYPE ...>) is not allowed (line {line})",
                              hint="Remove the DOCTYPE: this robot refuses DTDs, entity declarations and external "
                                   "references (entity-expansion and external-entity defence).")]
    except EntitiesForbidden:
        line = handler.line()
        return None, [Problem(code="syntax", pointer=f"line {line}",
                              message=f"entity declarations are not allowed (line {line})",
                              hint="Write the text itself; only the five predefined entities (&lt; &gt; &amp; &quot; &apos;) work.")]
    except ExternalReferenceForbidden:
        line = handler.line()
        return None, [Problem(code="syntax", pointer=f"line {line}",
                              message=f"external references are not allowed (line {line})",
                              hint="A tree must be self-contained.")]
    except xml.sax.SAXParseException as exc:
        line, column = exc.getLineNumber(), exc.getColumnNumber()
        return None, [Problem(code="syntax", pointer=f"line {line}",
                              message=f"not well-formed XML: {exc.getMessage()} (line {line}, column {column})",
                              hint="Check that every element is closed and attribute values are quoted.")]
    except (ValueError, RecursionError, UnicodeError, LookupError) as exc:  # LookupError: unknown encoding
        return None, [Problem(code="syntax", message=f"not readable as XML: {exc}",
                              hint="Submit UTF-8 encoded BT.CPP v4 XML.")]
    if handler.problems:
        return None, handler.problems  # an oversized document is refused as a whole
    return handler.root, []


# --- the document ---------------------------------------------------------------------------


def parse(bt: str | bytes | dict[str, Any], limits: Limits | None = None) -> tuple[Tree | None, list[Problem]]:
    """Parse BT.CPP v4 XML into the IR: the main tree (None if unusable) and the shape problems."""
    limits = limits or Limits()
    data, problems = _to_bytes(bt, limits)
    if data is None:
        return None, problems
    root, problems = _read(data, limits)
    if root is None:
        return None, problems or [Problem(code="syntax", message="the document is empty", hint='Submit <root BTCPP_format="4">.')]
    where = f"line {root.line}"
    if root.tag != "root":
        return None, [Problem(code="syntax", pointer=where, message=f"top-level element is <{root.tag[:40]}>, expected <root> ({where})",
                              hint='A BT.CPP v4 document is <root BTCPP_format="4" main_tree_to_execute="MainTree">.')]
    version = root.attrs.get("BTCPP_format")
    if version is None:
        problems.append(Problem(code="syntax", pointer=where, severity="warning",
                                message=f"<root> has no BTCPP_format attribute; read as version 4 ({where})",
                                hint='Write <root BTCPP_format="4">.'))
    elif version.strip() != "4":
        return None, [Problem(code="syntax", pointer=where, message=f"BTCPP_format is {version[:20]!r}; this robot reads version 4 ({where})",
                              hint='Write <root BTCPP_format="4"> and the v4 node names (e.g. SequenceWithMemory, not SequenceStar).')]
    trees: dict[str, _Element] = {}
    for element in root.children:
        at = f"line {element.line}"
        if element.tag == "BehaviorTree":
            tree_id = element.attrs.get("ID", "")
            if tree_id in trees:
                problems.append(Problem(code="syntax", pointer=at, message=f"a second BehaviorTree with ID {tree_id!r} ({at})",
                                        hint="Give every BehaviorTree its own ID."))
                continue
            trees[tree_id] = element
        elif element.tag == "TreeNodesModel":
            continue  # Groot2's node catalogue: the robot's own contract decides
        elif element.tag == "include":
            problems.append(Problem(code="operator_not_permitted", pointer=at,
                                    message=f"<include> is not permitted: a tree must be self-contained ({at})",
                                    hint="Put the BehaviorTree into this document."))
        else:
            problems.append(Problem(code="syntax", pointer=at, message=f"unexpected <{element.tag[:40]}> under <root> ({at})",
                                    hint="<root> holds <BehaviorTree ID=...> elements and at most one <TreeNodesModel>."))
    main = _main_tree(root, trees, problems)
    if main is None:
        return None, problems
    main_id, element = main
    for other in trees:
        if other != main_id:
            problems.append(Problem(code="syntax", pointer=f"line {trees[other].line}", severity="warning",
                                    message=f"BehaviorTree {other!r} is never executed: this robot runs only "
                                            f"{main_id!r} and does not permit SubTree (line {trees[other].line})",
                                    hint="Inline it into the main tree, or remove it."))
    at = f"line {element.line}"
    nodes = [child for child in element.children]
    if not nodes:
        problems.append(Problem(code="bad_structure", pointer=at, message=f"BehaviorTree {main_id!r} is empty ({at})",
                                hint="A BehaviorTree holds exactly one root node, e.g. a <Sequence>."))
        return None, problems
    if len(nodes) > 1:
        problems.append(Problem(code="bad_structure", pointer=at,
                                message=f"BehaviorTree {main_id!r} has {len(nodes)} root nodes, needs exactly one ({at})",
                                hint="Wrap them in a <Sequence>."))
    counted = _count(nodes[0])
    if counted > limits.max_nodes:
        return None, [Problem(code="limit_exceeded", pointer=at, message=f"tree has more than {limits.max_nodes:,} nodes",
                              hint="Submit a smaller tree.")]
    tree_root = _node(nodes[0], ROOT_ID, problems, limits)
    return Tree(root=tree_root, blackboard={}, format="xml"), problems


def _main_tree(root: _Element, trees: dict[str, _Element], problems: list[Problem]) -> tuple[str, _Element] | None:
    where = f"line {root.line}"
    main = root.attrs.get("main_tree_to_execute")
    if main is not None:
        if main in trees:
            return main, trees[main]
        problems.append(Problem(code="syntax", pointer=where,
                                message=f"main_tree_to_execute names {main[:60]!r}, but no BehaviorTree has that ID ({where})",
                                hint=f"BehaviorTree IDs: {', '.join(sorted(trees)) or 'none'}"))
        return None
    if len(trees) == 1:
        return next(iter(trees.items()))
    if not trees:
        problems.append(Problem(code="syntax", pointer=where, message=f"the document has no <BehaviorTree> ({where})",
                                hint='Write <BehaviorTree ID="MainTree"> ... </BehaviorTree> inside <root>.'))
    else:
        problems.append(Problem(code="syntax", pointer=where,
                                message=f"{len(trees)} BehaviorTrees and no main_tree_to_execute ({where})",
                                hint=f"Say which one runs: main_tree_to_execute=\"{sorted(trees)[0]}\"."))
    return None


def _count(element: _Element) -> int:
    total, stack = 0, [element]
    while stack:
        current = stack.pop()
        total += 1
        stack.extend(current.children)
    return total


def _node(element: _Element, node_id: str, problems: list[Problem], limits: Limits) -> Node:
    tag = element.tag
    attrs = dict(element.attrs)
    name = attrs.pop("name", "")
    source = f"line {element.line}"
    for key in [k for k in attrs if k.startswith("_")]:
        if key in SCRIPT_ATTRIBUTES:
            problems.append(Problem(code="operator_not_permitted", node=node_id, pointer=source,
                                    message=f"the {key} script on <{tag}> is not permitted: this robot runs no scripts ({source})",
                                    hint="Express the condition with nodes: a CheckDetection in a ReactiveSequence or Fallback."))
            del attrs[key]
        elif key in ANNOTATION_ATTRIBUTES:
            del attrs[key]
    if tag in ("Action", "Condition"):
        skill = attrs.pop("ID", "")
        if not skill:
            problems.append(Problem(code="syntax", node=node_id, pointer=source,
                                    message=f"<{tag}> without an ID naming the skill ({source})",
                                    hint=f'Write <{tag} ID="Navigate" goal="..."/> or the short form <Navigate goal="..."/>.'))
        return _leaf(element, node_id, "Action", skill, name, attrs, problems)
    if tag == "ScriptCondition":
        return _script_condition(element, node_id, name, attrs, problems)
    if tag in BUILTIN_DECORATORS:
        node = Decorator(id=node_id, operator=tag, name=name, source=source, fields=attrs)
        if len(element.children) > 1:
            problems.append(Problem(code="bad_structure", node=node_id, pointer=source,
                                    message=f"decorator {tag} has {len(element.children)} children, needs exactly one ({source})",
                                    hint="Wrap the children in a <Sequence>."))
        if element.children:
            node.child = _node(element.children[0], child_id(node_id, 0), problems, limits)
        return node
    if tag in BUILTIN_CONTROLS or element.children:
        # An unknown tag with children is parsed as a control node so that what is below it is
        # checked too; the gate answers unknown_operator for the tag itself.
        return Composite(id=node_id, operator=tag, name=name, source=source, fields=attrs,
                         nodes=[_node(child, child_id(node_id, index), problems, limits)
                                for index, child in enumerate(element.children)])
    if tag in BUILTIN_LEAVES:
        return _leaf(element, node_id, tag, "", name, attrs, problems)
    return _leaf(element, node_id, "Action", tag, name, attrs, problems)


def _leaf(element: _Element, node_id: str, operator: str, skill: str, name: str, attrs: dict[str, str],
          problems: list[Problem]) -> Action:
    source = f"line {element.line}"
    node = Action(id=node_id, operator=operator, name=name, source=source, skill=skill)
    if element.children:
        problems.append(Problem(code="bad_structure", node=node_id, pointer=source,
                                message=f"<{element.tag}> is a leaf and cannot have children ({source})",
                                hint="Put the children in a control node such as <Sequence>."))
    for port, value in attrs.items():
        param = _port_value(port, value, node_id, source, problems)
        if param is not None:
            node.params[port] = param
    return node


def _port_value(port: str, value: str, node_id: str, source: str, problems: list[Problem]) -> Param | None:
    text = value.strip()
    if text.startswith("{") and text.endswith("}"):
        key = text[1:-1].strip()
        if key == "=":
            key = port  # BT.CPP v4: {=} remaps the port to the entry of the same name
        if key.startswith("@"):
            key = key[1:]  # the root blackboard: this robot has only one
        if not _KEY.fullmatch(key):
            problems.append(Problem(code="bad_value", node=node_id, pointer=source,
                                    message=f"port {port!r}: {key[:40]!r} is not a valid blackboard key ({source})",
                                    hint="Keys are letters, digits, '_' and '/', starting with a letter or '_': {target}."))
            return None
        return Param.blackboard(key)
    return Param.literal(value)


def _script_condition(element: _Element, node_id: str, name: str, attrs: dict[str, str],
                      problems: list[Problem]) -> Condition:
    source = f"line {element.line}"
    node = Condition(id=node_id, operator="ScriptCondition", name=name, source=source)
    code = attrs.pop("code", None)
    for extra in attrs:
        problems.append(Problem(code="unknown_field", node=node_id, pointer=source,
                                message=f"ScriptCondition has no port {extra[:40]!r} ({source})", hint="Its one port is code."))
    match = _SCRIPT.fullmatch(code or "")
    if code is None or match is None:
        problems.append(Problem(code="syntax" if code is not None else "missing_field", node=node_id, pointer=source,
                                message=f"ScriptCondition code {str(code)[:60]!r} is not 'key OP value' or 'key' ({source})",
                                hint="This robot evaluates one comparison of a blackboard entry: code=\"detections > 0\", "
                                     "code=\"state == 'ready'\"; OP is one of == != > >= < <=."))
        node.key, node.comparison = "_", "truthy"
        return node
    key, comparison, literal = match.groups()
    node.key = key
    if comparison is None:
        node.comparison = "truthy"
    else:
        node.comparison = comparison
        node.value = _script_literal(literal)
    return node


def _script_literal(text: str) -> Any:
    text = text.strip()
    if len(text) >= 2 and text[0] == text[-1] and text[0] in "'\"":
        return text[1:-1]
    if text in ("true", "false"):
        return text == "true"
    if _INTEGER.fullmatch(text):
        return int(text)
    if _NUMBER.fullmatch(text):
        return float(text)
    return text


# --- binding ports to the contract ----------------------------------------------------------


def from_string(text: str, type_name: str) -> Any:
    """BT.CPP's convertFromString for a port or field of ``type_name``; the text itself when it
    does not convert (the gate then reports ``bad_type``)."""
    value = text.strip()
    if type_name == "integer":
        return int(value) if _INTEGER.fullmatch(value) else text
    if type_name == "number":
        if _NUMBER.fullmatch(value):
            number = float(value)
            return number if math.isfinite(number) else text
        return text
    if type_name == "bool":
        lowered = value.lower()
        if lowered in ("true", "1"):
            return True
        if lowered in ("false", "0"):
            return False
        return text
    if type_name == "pose":
        parts = value.split(";")
        if len(parts) in (2, 3) and all(_NUMBER.fullmatch(p.strip()) for p in parts):
            numbers = [float(p) for p in parts]
            return dict(zip(("x", "y", "yaw"), numbers, strict=False))
        return text
    if type_name == "any":
        for candidate in ("integer", "number", "bool"):
            converted = from_string(text, candidate)
            if converted is not text:
                return converted
    return text


# --- writing --------------------------------------------------------------------------------

#: py_trees JSON operators -> their BT.CPP counterparts, for exporting PyTrees trees.
#: (BT.CPP's Sequence keeps its place while a child runs and restarts after a failure, as
#: py_trees' memory sequence does; the reactive controls are py_trees' memoryless ones.)
PYTREES_TO_BTCPP: dict[str, str] = {
    "sequence": "Sequence", "selector": "Fallback", "fallback": "Fallback", "parallel": "Parallel",
    "inverter": "Inverter", "retry": "RetryUntilSuccessful", "repeat": "Repeat", "timeout": "Timeout",
    "failure_is_success": "ForceSuccess", "success_is_failure": "ForceFailure",
}


def dumps(tree: Tree, main_tree: str = "MainTree") -> str:
    """IR -> BT.CPP v4 XML text (canonical: the same tree gives the same text).

    Initial blackboard values have no place in BT.CPP XML and are written as a comment."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<root BTCPP_format="4" main_tree_to_execute={quoteattr(main_tree)}>',
             f"  <BehaviorTree ID={quoteattr(main_tree)}>"]
    if tree.blackboard:
        text = json.dumps(tree.blackboard, ensure_ascii=False, sort_keys=True).replace("--", "- -")
        lines.append(f"    <!-- initial blackboard (not part of BT.CPP XML): {text} -->")
    _write(tree.root, 2, lines)
    lines += ["  </BehaviorTree>", "</root>", ""]
    return "\n".join(lines)


def _write(root: Node, level: int, lines: list[str]) -> None:
    stack: list[tuple[Node | str, int]] = [(root, level)]
    while stack:
        item, depth = stack.pop()
        pad = "  " * depth
        if isinstance(item, str):
            lines.append(f"{pad}</{item}>")
            continue
        tag, attrs = _element_for(item)
        text = " ".join([tag] + [f"{key}={quoteattr(value)}" for key, value in attrs])
        children = item.children
        if not children:
            lines.append(f"{pad}<{text}/>")
            continue
        lines.append(f"{pad}<{text}>")
        stack.append((tag, depth))
        stack.extend((child, depth + 1) for child in reversed(children))


def _element_for(node: Node) -> tuple[str, list[tuple[str, str]]]:
    attrs: list[tuple[str, str]] = [("name", node.name)] if node.name else []
    if isinstance(node, Action):
        ports = [(port, _port_text(param)) for port, param in node.params.items()]
        ports += [(output, f"{{{key}}}") for output, key in node.outputs.items()]
        if node.operator not in ("Action", "action"):
            return node.operator, attrs + ports
        if _XML_NAME.fullmatch(node.skill) and node.skill not in RESERVED_TAGS:
            return node.skill, attrs + ports
        return "Action", [("ID", node.skill)] + attrs + ports
    if isinstance(node, Condition):
        return "ScriptCondition", attrs + [("code", _script_code(node))]
    assert isinstance(node, Composite | Decorator)
    tag = PYTREES_TO_BTCPP.get(node.operator, node.operator)
    fields = dict(node.fields)
    if tag != node.operator:
        fields = _pytrees_fields(node.operator, node, fields)
    return tag, attrs + [(key, value_text(value)) for key, value in fields.items()]


def _pytrees_fields(operator: str, node: Node, fields: dict[str, Any]) -> dict[str, Any]:
    """py_trees settings -> BT.CPP ports, for exported PyTrees trees."""
    if operator == "retry":
        return {"num_attempts": fields.get("num_failures", 1)}
    if operator == "repeat":
        return {"num_cycles": fields.get("num_success", 1)}
    if operator == "timeout":
        return {"msec": int(round(float(fields.get("duration", 1.0)) * 1000))}
    if operator == "parallel":
        one = fields.get("policy") == "success_on_one"
        return {"success_count": 1 if one else -1, "failure_count": 1}
    return {}


def _port_text(param: Param) -> str:
    if param.source == "blackboard":
        return f"{{{param.key}}}"
    return value_text(param.value)


def value_text(value: Any) -> str:
    """A value as BT.CPP port text: bools in lower case, a pose as x;y;yaw, the rest as JSON."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float | str):
        return str(value)
    if isinstance(value, dict) and {"x", "y"} <= value.keys():
        return ";".join(str(value[k]) for k in ("x", "y", "yaw") if k in value)
    return json.dumps(value, ensure_ascii=False)


def _script_code(node: Condition) -> str:
    if node.comparison == "truthy":
        return node.key
    value = node.value
    if isinstance(value, str):
        literal = f"'{value}'"
    elif isinstance(value, bool):
        literal = "true" if value else "false"
    else:
        literal = json.dumps(value, ensure_ascii=False)
    return f"{node.key} {node.comparison} {literal}"
