"""Success and structure checks: the world after execution against a task's conditions.

Works on the robot's WorldState as it arrives over MCP (plain JSON), so the harness needs no
robot code. A location matches its spawns (``pantry`` matches an object on ``pantry_storage``);
a room matches the robot being anywhere in it. A mobile base (the Panther) adds a ``mobile_base``
record — waypoints reached, detections, how long each person was faced, skill counts — which the
navigation and reactive keys read.
"""

from __future__ import annotations

from typing import Any

from console.evaluation.suite import StaticRequirements, SuccessSpec

FACED_RATIO = 0.5
"""A person counts as faced when the robot faced them for at least this share of the time they
were there after it first saw them ..."""
FACED_MIN_S = 1.0
"""... and for at least this many seconds."""
STILL_GRACE_S = 0.5
"""stopped_after_detection: motion this long after the first detection is the halt taking effect."""
HELD_POSITION_M = 0.3
"""held_position_after_detection: driving up to this far after the detection is still holding."""
PAUSED_M = 0.5
"""paused_while_detected: driving up to this far while the class is in view is still pausing."""
WAITED_M = 0.1
"""waited_for_detection: driving up to this far before the first detection is still waiting."""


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
    unmet.extend(mobile_base_unmet(success, world))
    return unmet


def _is_subsequence(wanted: list[str], seen: list[str]) -> bool:
    it = iter(seen)
    return all(any(item == s for s in it) for item in wanted)


def _faced(record: dict[str, Any]) -> bool:
    seen, faced = float(record.get("seen_s") or 0.0), float(record.get("faced_s") or 0.0)
    return record.get("first_seen_s") is not None and faced >= FACED_MIN_S and faced >= FACED_RATIO * seen


def mobile_base_unmet(success: SuccessSpec, world: dict[str, Any]) -> list[str]:
    """The unmet navigation / detection / facing conditions (empty when none is asked)."""
    asks = [success.visited_in_order, success.not_visited, success.ended_at, success.returned_home, success.detected,
            success.faced_person, success.faced_every_person, success.greeted_every_person, success.stopped_after_detection,
            success.held_position_after_detection, success.paused_while_detected, success.waited_for_detection,
            success.gave_up_after_retries, success.min_counts, success.max_counts, success.min_distance_m is not None]
    if not any(asks):
        return []
    base = world.get("mobile_base")
    if not isinstance(base, dict):
        return ["the world state has no mobile_base record (not a mobile-base robot, or nothing ran)"]
    unmet: list[str] = []
    visited = list(base.get("visited") or [])
    here = base.get("current_waypoint")
    first_seen = base.get("first_seen") or {}
    if success.visited_in_order and not _is_subsequence(success.visited_in_order, visited):
        unmet.append(f"must reach {' -> '.join(success.visited_in_order)} in order, reached {' -> '.join(visited) or 'nothing'}")
    for waypoint in success.not_visited:
        if waypoint in visited:
            unmet.append(f"must not reach {waypoint}, did")
    if success.ended_at and here != success.ended_at:
        unmet.append(f"must end at {success.ended_at}, ended at {here or 'no waypoint'}")
    if success.returned_home and (not base.get("home") or here != base.get("home")):
        unmet.append(f"must return home ({base.get('home')}), ended at {here or 'no waypoint'}")
    for cls in success.detected:
        if cls not in first_seen:
            unmet.append(f"must detect a {cls}, never did")
    people = {k: v for k, v in (base.get("sightings") or {}).items()
              if isinstance(v, dict) and v.get("detection_class") == "person" and float(v.get("present_s") or 0) > 0}
    if success.faced_person and not any(_faced(r) for r in people.values()):
        detail = ", ".join(f"{k} faced {r.get('faced_s', 0):.1f} of {r.get('seen_s', 0):.1f} s" for k, r in people.items())
        unmet.append(f"must face a person while they are there ({detail or 'nobody appeared'})")
    if success.faced_every_person:
        missed = [k for k, r in people.items() if not _faced(r)]
        if not people or missed:
            unmet.append(f"must face every person who came by; not faced: {', '.join(missed) or 'nobody appeared'}")
    if success.greeted_every_person:
        missed = [k for k, r in people.items() if float(r.get("faced_s") or 0.0) < FACED_MIN_S]
        if not people or missed:
            unmet.append(f"must greet (face) every person who came by; not greeted: {', '.join(missed) or 'nobody appeared'}")
    distance = float(base.get("distance_m") or 0.0)
    at_seen = base.get("distance_at_first_seen") or {}
    if success.stopped_after_detection:
        cls = success.stopped_after_detection
        last = base.get("last_motion_s")
        if cls not in first_seen:
            unmet.append(f"must stop after detecting a {cls}, never detected one")
        elif last is not None and last > first_seen[cls] + STILL_GRACE_S:
            unmet.append(f"must stop once a {cls} is seen (at {first_seen[cls]:.1f} s), still moved at {last:.1f} s")
    if success.held_position_after_detection:
        cls = success.held_position_after_detection
        if cls not in first_seen:
            unmet.append(f"must hold position after detecting a {cls}, never detected one")
        elif distance - float(at_seen.get(cls, 0.0)) > HELD_POSITION_M:
            unmet.append(f"must hold position once a {cls} is seen, drove {distance - float(at_seen.get(cls, 0.0)):.2f} m after")
    if success.paused_while_detected:
        cls = success.paused_while_detected
        moved = float((base.get("motion_while_seen_m") or {}).get(cls, 0.0))
        if cls not in first_seen:
            unmet.append(f"must pause while a {cls} is in view, never saw one")
        elif moved > PAUSED_M:
            unmet.append(f"must pause while a {cls} is in view, drove {moved:.2f} m with one in view")
    if success.waited_for_detection:
        cls = success.waited_for_detection
        if cls not in first_seen:
            unmet.append(f"must wait for a {cls}, never saw one")
        elif float(at_seen.get(cls, 0.0)) > WAITED_M:
            unmet.append(f"must wait for a {cls} before driving, drove {float(at_seen.get(cls, 0.0)):.2f} m first")
    give_up = success.gave_up_after_retries
    if give_up is not None:
        tries = int((base.get("nav_attempts") or {}).get(give_up.goal, 0))
        failed = int((base.get("nav_failures") or {}).get(give_up.goal, 0))
        if tries != give_up.attempts or failed != give_up.attempts:
            unmet.append(f"must try {give_up.goal} {give_up.attempts} times and give up, tried {tries} ({failed} failed)")
    counts = base.get("skill_counts") or {}
    for skill, least in success.min_counts.items():
        if int(counts.get(skill, 0)) < least:
            unmet.append(f"must run {skill} at least {least} time(s), ran it {counts.get(skill, 0)}")
    for skill, most in success.max_counts.items():
        if int(counts.get(skill, 0)) > most:
            unmet.append(f"must run {skill} at most {most} time(s), ran it {counts.get(skill, 0)}")
    if success.min_distance_m is not None and distance < success.min_distance_m:
        unmet.append(f"must drive at least {success.min_distance_m:g} m, drove {distance:.2f} m")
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
