"""The operator side's view of a robot contract, as the MCP contract tools return it.

The console never imports the robot's contract loader: everything it knows arrives over MCP
(get_skill_library, get_bt_operators, get_rootstocks, get_world_vocabulary). These models give
that JSON a shape synthesizers can rely on, and ignore fields they do not need, so a robot can
publish more than this side reads.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field, model_validator

from robot.text import plain_strings


class _View(BaseModel):
    model_config = ConfigDict(extra="ignore", frozen=True)

    @model_validator(mode="before")
    @classmethod
    def _printable(cls, data: Any) -> Any:
        """Every name and description is the robot's (or a log's) text and ends up on the screen:
        one printable line each, whatever the robot sent."""
        return plain_strings(data) if isinstance(data, dict) else data


class ParamView(_View):
    type: str
    required: bool = False
    description: str = ""
    vocabulary: list[str] = Field(default_factory=list)
    sources: list[str] = Field(default_factory=lambda: ["literal", "blackboard"])


class HintsView(_View):
    verbs: list[str] = Field(default_factory=list)
    phrases: list[str] = Field(default_factory=list)


class SkillView(_View):
    description: str = ""
    params: dict[str, ParamView] = Field(default_factory=dict)
    exactly_one_of: list[list[str]] = Field(default_factory=list)
    outputs: dict[str, Any] = Field(default_factory=dict)
    conditions: dict[str, str] = Field(default_factory=dict)
    hints: HintsView = Field(default_factory=HintsView)
    summary: list[str] = Field(default_factory=list)


class OperatorView(_View):
    kind: str
    description: str = ""
    aliases: list[str] = Field(default_factory=list)
    fields: dict[str, Any] = Field(default_factory=dict)


class SlotView(_View):
    type: str
    required: bool = False
    default: Any = None
    vocabulary: list[str] = Field(default_factory=list)
    enum: list[str] | None = None
    min_items: int = 0
    description: str = ""


class RootstockView(_View):
    description: str = ""
    when_to_use: str = ""
    anti_pattern: str = ""
    slots: dict[str, SlotView] = Field(default_factory=dict)
    template: dict[str, Any] = Field(default_factory=dict)


class VocabularyView(_View):
    rooms: list[str] = Field(default_factory=list)
    locations: list[str] = Field(default_factory=list)
    spawns: list[str] = Field(default_factory=list)
    objects: list[str] = Field(default_factory=list)
    categories: list[str] = Field(default_factory=list)
    hallways: list[str] = Field(default_factory=list)
    openable: list[str] = Field(default_factory=list)
    spawn_parents: dict[str, str] = Field(default_factory=dict)
    location_rooms: dict[str, str] = Field(default_factory=dict)
    aliases: dict[str, str] = Field(default_factory=dict)
    waypoints: list[str] = Field(default_factory=list)
    detection_classes: list[str] = Field(default_factory=list)


class ContractView(_View):
    """Everything an agent learned about the robot, fetched once per warm session."""

    robot: str = ""
    format: str = "json"
    skills: dict[str, SkillView]
    operators: dict[str, OperatorView]
    rootstocks: dict[str, RootstockView] = Field(default_factory=dict)
    vocabulary: VocabularyView = Field(default_factory=VocabularyView)

    @property
    def has_rootstocks(self) -> bool:
        return bool(self.rootstocks)
