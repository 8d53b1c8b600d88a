"""Small builders for PyTrees JSON trees, so tests read like the trees they submit."""

from __future__ import annotations

from typing import Any


def tree(root: dict[str, Any], **blackboard: Any) -> dict[str, Any]:
    doc: dict[str, Any] = {"root": root}
    if blackboard:
        doc["blackboard"] = {"initial": blackboard}
    return doc


def act(skill: str, name: str | None = None, outputs: dict[str, str] | None = None, **params: Any) -> dict[str, Any]:
    node: dict[str, Any] = {"type": "action", "name": name or skill, "action": skill, "params": params}
    if outputs:
        node["outputs"] = outputs
    return node


def seq(*children: dict[str, Any], memory: bool = True, **fields: Any) -> dict[str, Any]:
    return {"type": "sequence", "name": fields.pop("name", "sequence"), "memory": memory, "children": list(children), **fields}


def sel(*children: dict[str, Any], memory: bool = True, **fields: Any) -> dict[str, Any]:
    return {"type": "selector", "name": fields.pop("name", "selector"), "memory": memory, "children": list(children), **fields}


def par(*children: dict[str, Any], policy: str = "success_on_all", **fields: Any) -> dict[str, Any]:
    return {"type": "parallel", "name": "parallel", "policy": policy, "children": list(children), **fields}


def deco(decorator: str, child: dict[str, Any], **fields: Any) -> dict[str, Any]:
    return {"type": "decorator", "name": decorator, "decorator": decorator, "child": child, **fields}


def cond(key: str, operator: str, value: Any = None, **extra: Any) -> dict[str, Any]:
    node = {"type": "condition", "name": f"{key} {operator}", "key": key, "operator": operator, **extra}
    if operator != "truthy" or value is not None:
        node["value"] = value
    return node


def pick_from(location: str, obj: str) -> dict[str, Any]:
    """The detect-gated pick: go, detect, pick."""
    return seq(act("navigate", target_location=location), act("detect", object=obj), act("pick", object=obj), name=f"pick {obj} at {location}")
