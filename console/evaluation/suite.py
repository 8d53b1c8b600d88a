"""Task suites: YAML files of prompts with the world variant and the success condition of each.

The keys are those of the published harness for this problem, so its suites run unchanged:
suite_name, environment, world_file, runtime {timeout_s}, tasks [{id, task_prompt, archetype,
variation, expect, world, success, required}]. Unknown keys are kept, not rejected.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, field_validator


class PlaceCheck(BaseModel):
    """At least ``count`` objects of ``category`` rest at ``location`` (a location matches its spawns)."""

    model_config = ConfigDict(extra="forbid")
    category: str
    location: str
    count: int = 1


class GiveUpCheck(BaseModel):
    """Exactly ``attempts`` navigation attempts to ``goal``, every one failed (then the tree gave up)."""

    model_config = ConfigDict(extra="forbid")
    goal: str
    attempts: int


class SuccessSpec(BaseModel):
    """What must hold in the world after execution; every given condition must hold.

    The first four keys read a manipulator's world (objects, the held object, the robot's place).
    The others read a mobile base's record (``mobile_base`` of the world state: the Panther) —
    waypoints reached, detections, facing, recoveries; a class name such as ``person`` is a
    detection class.
    """

    model_config = ConfigDict(extra="allow")
    must_hold_category: str | None = None
    must_place_category_at: list[PlaceCheck] = Field(default_factory=list)
    robot_at: str | None = None
    not_holding: bool = False
    visited_in_order: list[str] = Field(default_factory=list, description="Waypoints reached in this order (others may come between).")
    not_visited: list[str] = Field(default_factory=list, description="Waypoints never reached.")
    ended_at: str | None = Field(default=None, description="The waypoint the robot stands at in the end.")
    returned_home: bool = Field(default=False, description="The robot ends at its home waypoint.")
    detected: list[str] = Field(default_factory=list, description="Classes detected at least once.")
    faced_person: bool = Field(default=False, description="Some person was faced for most of the time after being seen.")
    faced_every_person: bool = Field(default=False, description="Every person who appeared was faced so.")
    greeted_every_person: bool = Field(default=False, description="Every person who appeared was faced for a moment (1 s).")
    stopped_after_detection: str | None = Field(default=None, description="No motion at all after the class was first seen.")
    held_position_after_detection: str | None = Field(default=None, description="No driving after the class was first seen (turning allowed).")
    paused_while_detected: str | None = Field(default=None, description="Hardly any driving while the class was in view.")
    waited_for_detection: str | None = Field(default=None, description="No driving before the class was first seen.")
    gave_up_after_retries: GiveUpCheck | None = None
    min_counts: dict[str, int] = Field(default_factory=dict, description="Skill -> at least this many invocations.")
    max_counts: dict[str, int] = Field(default_factory=dict, description="Skill -> at most this many invocations.")
    min_distance_m: float | None = Field(default=None, description="Driven at least this far in all.")

    @field_validator("must_place_category_at", mode="before")
    @classmethod
    def _one_or_many(cls, value: Any) -> Any:
        if value is None:
            return []
        return [value] if isinstance(value, dict) else value


class StaticRequirements(BaseModel):
    """Structural checks on the tree, reported separately from success."""

    model_config = ConfigDict(extra="allow")
    actions: list[str] = Field(default_factory=list)
    locations: list[str] = Field(default_factory=list)
    must_use_memory_sequence: bool = False
    must_use_selector: bool = False


class Requirements(BaseModel):
    model_config = ConfigDict(extra="allow")
    static: StaticRequirements = Field(default_factory=StaticRequirements)


class Task(BaseModel):
    model_config = ConfigDict(extra="allow")
    id: str
    task_prompt: str
    archetype: str = "unspecified"
    variation: str | None = None
    expect: Literal["bt", "refusal"] = "bt"
    world: dict[str, Any] = Field(default_factory=dict)
    success: SuccessSpec = Field(default_factory=SuccessSpec)
    required: Requirements | None = None


class RuntimeSpec(BaseModel):
    model_config = ConfigDict(extra="allow")
    timeout_s: float = 60.0


class Suite(BaseModel):
    model_config = ConfigDict(extra="allow")
    suite_name: str
    environment: str = "pyrobosim"
    world_file: str | None = None
    runtime: RuntimeSpec = Field(default_factory=RuntimeSpec)
    tasks: list[Task]
    path: str | None = None


def load_suite(path: Path) -> Suite:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    if not isinstance(data, dict):
        raise ValueError(f"{path}: a suite is a mapping with suite_name and tasks")
    suite = Suite.model_validate({**data, "path": str(path)})
    ids = [task.id for task in suite.tasks]
    duplicates = sorted({i for i in ids if ids.count(i) > 1})
    if duplicates:
        raise ValueError(f"{path}: duplicate task ids {duplicates}")
    return suite
