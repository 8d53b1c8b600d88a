"""What the robot's MCP tools return: pydantic models, so every client gets ``structured_content``.

The field names are the wire format. Clients that do not import robot code read them as plain
JSON (the console does); the JSON Schema of each model is published as the tool's output schema.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field

from robot.contract import OperatorSpec, RootstockSpec, SkillSpec, TreeFormat
from robot.problems import Problem
from robot.world import ScenarioInfo, WorldState, WorldVariant

ExecutionStatus = Literal["SUCCESS", "FAILURE", "TIMEOUT", "CANCELLED", "ERROR"]
NodeStatus = Literal["IDLE", "RUNNING", "SUCCESS", "FAILURE"]


class SkillLibrary(BaseModel):
    """The robot's skills: every action leaf of a tree names one of them."""

    robot: str
    title: str
    description: str
    format: TreeFormat = Field(description="The tree format this robot reads (json: the PyTrees JSON spec; xml: "
                                           "BehaviorTree.CPP v4 XML).")
    skills: dict[str, SkillSpec]


class OperatorLibrary(BaseModel):
    """The BT operators this robot permits (composites, decorators, condition, action)."""

    robot: str
    format: TreeFormat
    operators: dict[str, OperatorSpec]
    comparisons: list[str] = Field(description="Comparisons a condition node may use.")
    format_guide: str = Field(description="How a tree is written in this format.")


class RootstockEntry(RootstockSpec):
    """A rootstock (BT template) with its name."""

    name: str


class RootstockLibrary(BaseModel):
    """The robot's rootstocks, or none when the server hides them (the paper's B1 configuration)."""

    robot: str
    hidden: bool = Field(description="True when the server runs with --no-rootstocks.")
    rootstocks: list[RootstockEntry]
    note: str = ""


class Vocabulary(BaseModel):
    """Names of the live world an agent may use in a tree (never where objects currently are)."""

    robot: str
    rooms: list[str]
    locations: list[str]
    spawns: list[str]
    objects: list[str]
    categories: list[str]
    hallways: list[str]
    openable: list[str]
    spawn_parents: dict[str, str] = Field(description="Spawn -> the location it belongs to.")
    location_rooms: dict[str, str] = Field(default_factory=dict, description="Location -> the room it stands in.")
    aliases: dict[str, str] = Field(description="Words operators use -> the vocabulary name to write.")
    waypoints: list[str] = Field(default_factory=list, description="Named navigation goals (mobile bases).")
    detection_classes: list[str] = Field(default_factory=list, description="Classes the robot's detector reports.")


class ValidationResult(BaseModel):
    """The gate's verdict on one submitted tree. A dry run: nothing moved."""

    valid: bool
    errors: list[Problem] = Field(default_factory=list)
    warnings: list[Problem] = Field(default_factory=list)
    tree_id: str | None = Field(default=None, description="Content hash of the normalized tree; pass it to execute_bt.")
    format: TreeFormat = "json"
    attempt: int = Field(description="This submission's number in the client's session (1 = first).")
    max_attempts: int | None = Field(default=None, description="Submissions allowed per session (None: no cap).")
    tree: dict[str, Any] | None = Field(default=None, description="The normalized tree (JSON spec) with an 'id' on every node.")
    summary: str | None = None


class ExecutionReport(BaseModel):
    """How an execution ended. The per-tick trace is streamed as progress, not repeated here."""

    execution_id: str
    tree_id: str | None
    status: ExecutionStatus
    message: str = ""
    ticks: int = 0
    runtime_ms: float = 0.0
    statuses: dict[str, NodeStatus] = Field(default_factory=dict, description="Every node's status after the last tick.")
    blackboard: dict[str, Any] = Field(default_factory=dict, description="Blackboard values written during the run.")
    world_before: WorldState | None = None
    world_after: WorldState | None = None


class SendResult(BaseModel):
    """send_to_robot: the gate's verdict, and the execution when the tree was valid and execute was true."""

    validation: ValidationResult
    executed: bool
    execution: ExecutionReport | None = None


class ExecutionStatusReport(BaseModel):
    """What the robot is doing now, or how the last execution ended."""

    running: bool
    execution_id: str | None = None
    tree_id: str | None = None
    tick: int = 0
    elapsed_ms: float = 0.0
    statuses: dict[str, NodeStatus] = Field(default_factory=dict)
    last_result: ExecutionReport | None = None
    message: str = ""


class CancelReport(BaseModel):
    """cancel_execution: whether something was stopped, and how it ended."""

    cancelled: bool
    message: str
    execution_id: str | None = None
    result: ExecutionReport | None = None


class ScenarioLibrary(BaseModel):
    """get_scenarios: the scripted episodes this robot offers, and the current one."""

    robot: str
    current: str | None = Field(default=None, description="the scenario of the episode now (None: the robot has none)")
    default: str | None = Field(default=None, description="the scenario every reset starts unless it names another")
    horizon_s: float | None = Field(default=None, description="simulated seconds until the current episode is over")
    scenarios: list[ScenarioInfo] = Field(default_factory=list)


class ResetReport(BaseModel):
    """reset_world: the fresh world (with the variant applied, if any)."""

    variant: WorldVariant | None = None
    world: WorldState
    message: str = ""


class RootstockTree(BaseModel):
    """instantiate_rootstock: the filled template, an ordinary tree to submit, or the slot problems."""

    rootstock: str
    ok: bool
    tree: dict[str, Any] | None = None
    text: str | None = Field(default=None, description="The same tree in the robot's own format (BT.CPP XML for an "
                                                        "xml robot): submit it with that format.")
    problems: list[Problem] = Field(default_factory=list)
    note: str = ""


class TreeNodesModel(BaseModel):
    """The skill library as a BT.CPP/Groot2 <TreeNodesModel>, so Groot2 can open this robot's trees."""

    robot: str
    format: Literal["xml"] = "xml"
    xml: str = Field(description="<root BTCPP_format=\"4\"><TreeNodesModel>...</TreeNodesModel></root>")
