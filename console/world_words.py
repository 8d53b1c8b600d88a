"""A world state in words: what the world panel, headless replay and ``graft run`` say of it, and
how the console logs the robot's moves (small deltas, nothing when only the clock moved).

Plain functions over the robot's get_world_state dicts, apart from the world panel's widgets, so
the headless commands read a world without importing the UI.
"""

from __future__ import annotations

from typing import Any


def world_lines(state: dict[str, Any] | None) -> list[str]:
    """The world state in plain words (also what headless replay prints)."""
    if not state:
        return ["world: not known yet"]
    pose = state.get("robot_pose") or {}
    base = state.get("mobile_base")  # a navigation base: waypoints, no rooms, no gripper
    room = state.get("robot_room") or (None if base else "a hallway")
    where = " · ".join(str(p) for p in (room, state.get("robot_location")) if p) or "between waypoints"
    lines = [f"robot: {where}  (x {pose.get('x', 0):.2f}, y {pose.get('y', 0):.2f})"]
    held = state.get("held_object")
    if held or not base:
        lines.append(f"holding: {held} ({state.get('held_category')})" if held else "holding: nothing")
    if base:
        lines.extend(_mobile_base_lines(base))
    by_place: dict[str, list[str]] = {}
    for name, obj in sorted((state.get("objects") or {}).items()):
        if obj.get("location"):
            by_place.setdefault(str(obj["location"]), []).append(name)
    for place, names in sorted(by_place.items()):
        lines.append(f"  {place}: {', '.join(names)}")
    if state.get("open_locations"):
        lines.append("open: " + ", ".join(state["open_locations"]))
    if state.get("closed_locations"):
        lines.append("closed: " + ", ".join(state["closed_locations"]))
    if state.get("closed_hallways"):
        lines.append("closed hallways: " + ", ".join(state["closed_hallways"]))
    return lines


def _mobile_base_lines(base: dict[str, Any]) -> list[str]:
    """What a navigation base reports: the detector's sightings, where it has been, how far."""
    out: list[str] = []
    sightings = base.get("sightings") or {}
    for word, gone in (("detected", False), ("left", True)):
        names = [f"{name} ({s.get('detection_class')})" for name, s in sorted(sightings.items())
                 if s.get("first_seen_s") is not None and bool(s.get("left")) is gone]
        if names:
            out.append(f"{word}: " + ", ".join(names))
    if base.get("visited"):
        out.append("visited: " + ", ".join(base["visited"]))
    out.append(f"driven: {float(base.get('distance_m') or 0):.1f} m · sim time {float(base.get('sim_time') or 0):.1f} s")
    return out


#: Fields of a world state that move with the simulator's clock alone (a base's sim_time).
CLOCK_FIELDS = {"mobile_base": ("sim_time",)}


def world_delta(before: dict[str, Any] | None, after: dict[str, Any]) -> dict[str, Any] | None:
    """The top-level fields of ``after`` that differ from ``before`` (None: send the whole state,
    there is nothing to build on or a field went away). A session log stores the robot's moves
    as these small changes, not the whole world five times a second."""
    if not before or set(before) - set(after):
        return None
    return {key: value for key, value in after.items() if before.get(key) != value}


def only_the_clock(before: dict[str, Any] | None, after: dict[str, Any]) -> bool:
    """The two states differ only in the simulator's clock (a base waiting): nothing to log."""
    if not before or set(before) != set(after):
        return False
    for key in set(before) | set(after):
        a, b = before.get(key), after.get(key)
        if a == b:
            continue
        clock = CLOCK_FIELDS.get(key)
        if not clock or not isinstance(a, dict) or not isinstance(b, dict):
            return False
        if {k: v for k, v in a.items() if k not in clock} != {k: v for k, v in b.items() if k not in clock}:
            return False
    return True


def world_change(before: dict[str, Any] | None, after: dict[str, Any] | None) -> list[str]:
    """What an execution changed, in words: robot place, held object, objects moved, doors."""
    if not before or not after:
        return []
    out: list[str] = []

    def place(state: dict[str, Any]) -> str:
        return "/".join(str(p) for p in (state.get("robot_room") or "hallway", state.get("robot_location")) if p)

    if place(before) != place(after):
        out.append(f"robot {place(before)} → {place(after)}")
    if before.get("held_object") != after.get("held_object"):
        out.append(f"holding {before.get('held_object') or 'nothing'} → {after.get('held_object') or 'nothing'}")
    objects_before, objects_after = before.get("objects") or {}, after.get("objects") or {}
    for name in sorted(set(objects_before) | set(objects_after)):
        a, b = objects_before.get(name) or {}, objects_after.get(name) or {}
        if a.get("location") != b.get("location") and name not in (after.get("held_object"), before.get("held_object")):
            out.append(f"{name} {a.get('location') or 'gone'} → {b.get('location') or 'gone'}")
    for key, word in (("open_locations", "opened"), ("closed_locations", "closed")):
        new = sorted(set(after.get(key) or []) - set(before.get(key) or []))
        if new:
            out.append(f"{word} {', '.join(new)}")
    return out
