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


class SuccessSpec(BaseModel):
    """What must hold in the world after execution; every given condition must hold."""

    model_config = ConfigDict(extra="allow")
    must_hold_category: str | None = None
    must_place_category_at: list[PlaceCheck] = Field(default_factory=list)
    robot_at: str | None = None
    not_holding: bool = False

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
