"""BT.CPP v4 XML against the robot's contract: port binding for the gate, the Groot2 node model.

Which attribute of a skill is an output port, and what type a port string converts to, is the
contract's knowledge, not the document's (as in BT.CPP, where the factory's port declarations
decide). :func:`bind` does that step for the gate: strings become numbers, integers and bools by
the declared type (a string that does not convert is left for the gate's ``bad_type``), and
``{key}`` attributes naming a skill output move to ``Action.outputs``. :func:`tree_nodes_model`
writes the contract's skills as Groot2's ``<TreeNodesModel>``.

Both read the :class:`~robot.contract.Contract`, so they live on the robot side, out of the
format module the console shares (robot/formats/btcpp_xml.py knows the format only).
"""

from __future__ import annotations

from collections.abc import Callable
from xml.sax.saxutils import escape, quoteattr

from robot.contract import Contract, ParamSpec
from robot.formats.btcpp_xml import from_string, value_text
from robot.ir import Action, Composite, Decorator, Tree
from robot.problems import Problem


def bind(tree: Tree, contract: Contract) -> list[Problem]:
    """Contract-dependent normalization before the gate's checks (see the module docstring).

    Changes the tree in place; returns the problems only this step can see.
    """
    if tree.format != "xml":
        return []
    problems: list[Problem] = []
    names = contract.operator_names
    for node in tree.walk():
        if isinstance(node, Action):
            _bind_action(node, contract, problems)
        elif isinstance(node, Composite | Decorator):
            canonical = names.get(node.operator)
            spec = contract.operators.get(canonical) if canonical else None
            if spec is None:
                continue
            for key, value in list(node.fields.items()):
                field_spec = spec.fields.get(key)
                if field_spec is not None and isinstance(value, str):
                    node.fields[key] = from_string(value, field_spec.type)
            _check_counts(node, canonical, problems)
    return problems


def _bind_action(node: Action, contract: Contract, problems: list[Problem]) -> None:
    skill = contract.skills.get(node.skill)
    if skill is None:
        return
    for port in list(node.params):
        param = node.params[port]
        if port not in skill.params and port in skill.outputs:
            del node.params[port]
            if param.source != "blackboard" or not param.key:
                problems.append(Problem(code="bad_value", node=node.id, pointer=node.source,
                                        message=f"{node.skill} output port {port!r} must name a blackboard entry ({node.source})",
                                        hint=f'Write {port}="{{{port}}}" to keep the value under the key {port}.'))
                continue
            node.outputs[port] = param.key
            continue
        spec = skill.params.get(port)
        if spec is not None and param.source == "literal" and isinstance(param.value, str):
            param.value = from_string(param.value, spec.type)


def _check_counts(node: Composite | Decorator, canonical: str, problems: list[Problem]) -> None:
    """Values BT.CPP itself would throw on when the tree is created."""
    for key in ("num_attempts", "num_cycles"):
        value = node.fields.get(key)
        if isinstance(value, int) and not isinstance(value, bool) and value == 0:
            problems.append(Problem(code="bad_value", node=node.id, pointer=node.source,
                                    message=f"{canonical} {key}=0 would never run its child ({node.source})",
                                    hint=f"{key} is a positive count, or -1 for forever."))
    if canonical != "Parallel" or not isinstance(node, Composite):
        return
    count = len(node.nodes)
    for key, default, what in (("success_count", -1, "succeed"), ("failure_count", 1, "fail")):
        value = node.fields.get(key, default)
        if not isinstance(value, int) or isinstance(value, bool):
            continue  # the gate reports the type
        threshold = max(count + value + 1, 0) if value < 0 else value
        if threshold > count or threshold == 0:
            problems.append(Problem(code="bad_value", node=node.id, pointer=node.source,
                                    message=f"Parallel {key}={value} with {count} children: it can never {what} ({node.source})",
                                    hint=f"{key} is at most the number of children; negative counts from the end (-1: all)."))


# --- Groot2 node model -------------------------------------------------------------------------

#: Contract parameter types -> the C++ type names Groot2 shows for a port.
PORT_TYPES = {"string": "std::string", "number": "double", "integer": "int", "bool": "bool",
              "pose": "geometry_msgs::msg::PoseStamped", "path": "nav_msgs::msg::Path", "list": "std::vector<std::string>"}


def tree_nodes_model(contract: Contract) -> str:
    """A ``<TreeNodesModel>`` of the contract's skills, so Groot2 can open and edit the robot's trees.

    One ``<Action>`` (or ``<Condition>``) per skill, its parameters as ``input_port`` and its
    outputs as ``output_port`` elements, with the C++ type and the description."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', '<root BTCPP_format="4">', "  <TreeNodesModel>"]
    for name, skill in contract.skills.items():
        kind = "Condition" if skill.node_type == "condition" else "Action"
        lines.append(f"    <{kind} ID={quoteattr(name)}>")
        for port, spec in skill.params.items():
            attrs = f"name={quoteattr(port)} type={quoteattr(PORT_TYPES.get(spec.type, 'std::string'))}"
            if spec.default is not None:
                attrs += f" default={quoteattr(value_text(spec.default))}"
            lines.append(f"      <input_port {attrs}>{escape(_port_doc(spec))}</input_port>")
        for port, spec in skill.outputs.items():
            if port in skill.params:
                continue
            attrs = f"name={quoteattr(port)} type={quoteattr(PORT_TYPES.get(spec.type, 'std::string'))}"
            lines.append(f"      <output_port {attrs}>{escape(spec.description)}</output_port>")
        lines.append(f"    </{kind}>")
    lines += ["  </TreeNodesModel>", "</root>", ""]
    return "\n".join(lines)


def _port_doc(spec: ParamSpec) -> str:
    text = spec.description or ""
    if spec.required:
        text = f"(required) {text}"
    return " ".join(text.split())


#: Format name -> its contract-dependent normalization, run by the gate between parse and check.
BINDERS: dict[str, Callable[[Tree, Contract], list[Problem]]] = {"xml": bind}
