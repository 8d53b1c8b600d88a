"""Success and structure checks: the world after execution against a task's conditions.

Works on the robot's WorldState as it arrives over MCP (plain JSON), so the harness needs no
robot code. A location matches its spawns (``pantry`` matches an object on ``pantry_storage``);
a room matches the robot being anywhere in it.
"""

from __future__ import annotations

from typing import Any

from console.evaluation.suite import StaticRequirements, SuccessSpec


def place_matches(where: str | None, target: str, spawn_parents: dict[str, str]) -> bool:
    """Is ``where`` (a spawn or location name) the target location, or one of its spawns?"""
    if where is None:
        return False
    return where == target or spawn_parents.get(where) == target


def unmet_conditions(success: SuccessSpec, world: dict[str, Any], spawn_parents: dict[str, str],
                     rooms: set[str]) -> list[str]:
    """Every success condition that does not hold, in words; empty means success."""
    unmet: list[str] = []
    held = world.get("held_category")
    if success.must_hold_category and held != success.must_hold_category:
        unmet.append(f"must hold {success.must_hold_category}, holds {held or 'nothing'}")
    if success.not_holding and world.get("held_object"):
        unmet.append(f"must end empty-handed, holds {world.get('held_object')}")
    objects = world.get("objects") or {}
    for check in success.must_place_category_at:
        placed = sum(1 for obj in objects.values()
                     if obj.get("category") == check.category and place_matches(obj.get("location"), check.location, spawn_parents))
        if placed < check.count:
            unmet.append(f"{check.count} {check.category} must be at {check.location}, {placed} there")
    if success.robot_at:
        target = success.robot_at
        if target in rooms:
            ok = world.get("robot_room") == target
        else:
            ok = place_matches(world.get("robot_location"), target, spawn_parents)
        if not ok:
            unmet.append(f"robot must be at {target}, is at {world.get('robot_location') or world.get('robot_room')}")
    return unmet


def structure_checks(required: StaticRequirements, tree: dict[str, Any] | None) -> dict[str, bool]:
    """Each static requirement -> whether the tree meets it."""
    nodes = list(_walk(tree.get("root"))) if isinstance(tree, dict) else []
    skills = {n.get("action") for n in nodes if n.get("type") == "action"}
    places = {v for n in nodes if n.get("type") == "action" for v in _literals(n.get("params") or {})}
    sequences = [n for n in nodes if n.get("type") == "sequence"]
    checks: dict[str, bool] = {}
    for action in required.actions:
        checks[f"uses {action}"] = action in skills
    for location in required.locations:
        checks[f"visits {location}"] = location in places
    if required.must_use_memory_sequence:
        checks["memory sequences"] = bool(sequences) and all(n.get("memory", True) is True for n in sequences)
    if required.must_use_selector:
        checks["uses a selector"] = any(n.get("type") in ("selector", "fallback") for n in nodes)
    return checks


def _walk(node: Any):
    stack = [node]
    while stack:
        current = stack.pop()
        if not isinstance(current, dict):
            continue
        yield current
        stack.extend(current.get("children") or [])
        if "child" in current:
            stack.append(current["child"])


def _literals(params: dict[str, Any]):
    for value in params.values():
        if isinstance(value, str):
            yield value
        elif isinstance(value, dict) and isinstance(value.get("literal"), str):
            yield value["literal"]
        elif isinstance(value, dict) and isinstance(value.get("default"), str):
            yield value["default"]
