"""The one tree model (IR) that every behavior-tree format parses into.

The gate, the runtime, the plain-language summary and the exporters work on these nodes, never on
raw JSON or XML, so a second format (BT.CPP v4 XML) only needs a parser and a serializer.

Every node carries a stable ``id``: its path from the root (``root``, ``root/0``, ``root/0/2``).
Validation errors, live status during execution and the console's tree view all refer to nodes by
that id, so the same tree always yields the same ids. ``source`` locates the node in the text it
came from (a JSON pointer, or ``line 12`` for XML) for error messages.

The IR is plain dataclasses rather than pydantic models: the gate builds and walks it on every
submission and must stay well under a millisecond for ordinary trees.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any, Literal

NodeKind = Literal["composite", "decorator", "condition", "action"]


@dataclass(slots=True)
class Param:
    """One action parameter: a literal written in the tree, or a blackboard key read at start."""

    source: Literal["literal", "blackboard"]
    value: Any = None
    key: str | None = None
    default: Any = None
    has_default: bool = False

    @classmethod
    def literal(cls, value: Any) -> Param:
        return cls(source="literal", value=value)

    @classmethod
    def blackboard(cls, key: str, default: Any = None, has_default: bool = False) -> Param:
        return cls(source="blackboard", key=key, default=default, has_default=has_default)


@dataclass(slots=True)
class Node:
    """Fields every node has. ``operator`` is the operator name as the contract spells it."""

    id: str
    operator: str
    name: str
    source: str = ""

    @property
    def kind(self) -> NodeKind:  # pragma: no cover - overridden
        raise NotImplementedError

    @property
    def children(self) -> list[Node]:
        return []


@dataclass(slots=True)
class Composite(Node):
    """sequence / selector / parallel (and the BT.CPP controls that map onto them).

    ``fields`` holds the operator's own settings (memory, policy, synchronise...), already
    type-checked by the gate against the contract's field specs.
    """

    nodes: list[Node] = field(default_factory=list)
    fields: dict[str, Any] = field(default_factory=dict)

    @property
    def kind(self) -> NodeKind:
        return "composite"

    @property
    def children(self) -> list[Node]:
        return self.nodes


@dataclass(slots=True)
class Decorator(Node):
    """A decorator with exactly one child (None only in a malformed tree the gate rejects)."""

    child: Node | None = None
    fields: dict[str, Any] = field(default_factory=dict)

    @property
    def kind(self) -> NodeKind:
        return "decorator"

    @property
    def children(self) -> list[Node]:
        return [self.child] if self.child is not None else []


@dataclass(slots=True)
class Condition(Node):
    """A blackboard comparison leaf: ``key operator value``."""

    key: str = ""
    comparison: str = "truthy"
    value: Any = None

    @property
    def kind(self) -> NodeKind:
        return "condition"


@dataclass(slots=True)
class Action(Node):
    """A skill leaf. ``outputs`` maps a skill output name to the blackboard key it is written to."""

    skill: str = ""
    params: dict[str, Param] = field(default_factory=dict)
    outputs: dict[str, str] = field(default_factory=dict)

    @property
    def kind(self) -> NodeKind:
        return "action"


@dataclass(slots=True)
class Tree:
    """A whole behavior tree: the root node and the blackboard values it starts with."""

    root: Node
    blackboard: dict[str, Any] = field(default_factory=dict)
    format: str = "json"

    def walk(self) -> Iterator[Node]:
        """Every node, parents before children, in child order (iterative: trees may be deep)."""
        stack: list[Node] = [self.root]
        while stack:
            node = stack.pop()
            yield node
            stack.extend(reversed(node.children))

    def actions(self) -> list[Action]:
        return [node for node in self.walk() if isinstance(node, Action)]


def child_id(parent_id: str, index: int) -> str:
    """The stable id of a parent's ``index``-th child."""
    return f"{parent_id}/{index}"


ROOT_ID = "root"
