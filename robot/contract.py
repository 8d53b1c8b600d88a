"""The robot's contract: skill library, BT operators, rootstocks, limits — loaded from YAML.

A robot developer authors ``contracts/<robot>/*.yaml``; these pydantic models check that data at
load time, so a typo in a contract fails when the server starts, not when an agent first trips
over it. The live world vocabulary is not part of these files: the backend computes it from the
loaded world and the server publishes both together.
"""

from __future__ import annotations

from functools import cached_property
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, model_validator

from robot.limits import Limits


def _contracts_dir() -> Path:
    """All robots' contracts: ``contracts/`` at the top of the checkout, ``robot/contracts/`` installed.

    Robot developers author the contracts in a top-level data folder, beside the code rather than
    inside it. A wheel carries that folder inside this package (pyproject.toml maps it there), so an
    installed ``graft`` finds it next to this module; a checkout or an editable install runs from
    the source tree, where it is one level up.
    """
    here = Path(__file__).resolve().parent
    installed = here / "contracts"
    return installed if installed.is_dir() else here.parent / "contracts"


CONTRACTS_DIR = _contracts_dir()

#: The tree formats a robot may read (robot.formats.FORMATS has a parser for each).
TreeFormat = Literal["json", "xml"]
ParamType = Literal["string", "number", "integer", "bool", "pose", "path"]
FieldType = Literal["bool", "integer", "number", "string", "any"]
SlotType = Literal["string", "bool", "string_list", "integer", "number"]
VocabClass = Literal["room", "location", "spawn", "object", "category", "hallway", "waypoint", "detection_class"]
ValueSource = Literal["literal", "blackboard"]
OperatorKind = Literal["composite", "decorator", "condition", "action"]
#: A literal a contract names as an allowed value: a JSON scalar (typed, so a client's schema says
#: which JSON types may appear instead of leaving the value open).
ContractScalar = str | bool | int | float
#: A default a contract documents: a scalar, or a list of names (a string_list slot).
ContractDefault = ContractScalar | list[str]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class ParamSpec(_Model):
    """One typed skill parameter."""

    type: ParamType
    required: bool = False
    description: str = ""
    vocabulary: list[VocabClass] = Field(default_factory=list)
    sources: list[ValueSource] = Field(default_factory=lambda: ["literal", "blackboard"])
    enum: list[ContractScalar] | None = Field(default=None, description="The only values allowed (bad_value otherwise).")
    minimum: float | None = Field(default=None, description="Smallest number allowed (safety bounds: speeds, distances).")
    maximum: float | None = Field(default=None, description="Largest number allowed.")
    default: ContractDefault | None = Field(default=None, description=(
        "What the skill uses when the parameter is omitted (documentation)."))
    aliases: list[str] = Field(default_factory=list, description=(
        "Former or other names of this parameter: accepted in a tree, renamed to this one with a "
        "renamed_param warning, so trees written against an older contract keep working."))


class OutputSpec(_Model):
    """A value a skill writes when it ends; a tree maps it to a blackboard key to keep it."""

    type: str
    description: str = ""


class SkillConditions(_Model):
    """When the skill reports each status, in words, for agents and operators."""

    success: str
    running: str
    failure: str


class SkillHints(_Model):
    """Natural-language hints for synthesizers: the verbs operators use for this skill."""

    verbs: list[str] = Field(default_factory=list)
    phrases: list[str] = Field(default_factory=list)


class SkillSpec(_Model):
    """A skill of the library: what it does, its parameters, outputs and outcome conditions."""

    description: str
    params: dict[str, ParamSpec] = Field(default_factory=dict)
    exactly_one_of: list[list[str]] = Field(default_factory=list)
    outputs: dict[str, OutputSpec] = Field(default_factory=dict)
    conditions: SkillConditions
    hints: SkillHints = Field(default_factory=SkillHints)
    summary: list[str] = Field(default_factory=list, description="Plain-words phrasings of one step, most specific first.")
    node_type: Literal["action", "condition"] = Field(
        default="action", description="BT.CPP node category (an XML TreeNodesModel lists conditions apart).")

    @model_validator(mode="after")
    def _groups_name_params(self) -> SkillSpec:
        for group in self.exactly_one_of:
            unknown = set(group) - set(self.params)
            if unknown:
                raise ValueError(f"exactly_one_of names unknown parameters {sorted(unknown)}")
        return self


class FieldSpec(_Model):
    """A setting of an operator node (memory, policy, num_failures, ...)."""

    type: FieldType
    required: bool = False
    default: ContractDefault | None = None
    enum: list[ContractScalar] | None = None
    minimum: float | None = None
    maximum: float | None = None
    description: str = ""


class ChildCount(_Model):
    min: int = 0
    max: int | None = None


class OperatorSpec(_Model):
    """A BT operator of the tree format; ``permitted`` says whether this robot allows it."""

    kind: OperatorKind
    permitted: bool
    description: str
    aliases: list[str] = Field(default_factory=list)
    fields: dict[str, FieldSpec] = Field(default_factory=dict)
    children: ChildCount | None = None


class SlotSpec(_Model):
    """A typed hole in a rootstock template."""

    type: SlotType
    required: bool = False
    default: ContractDefault | None = None
    vocabulary: list[VocabClass] = Field(default_factory=list)
    enum: list[str] | None = None
    min_items: int = 0
    minimum: float | None = None
    maximum: float | None = None
    description: str = ""


class RootstockSpec(_Model):
    """A BT template for a recurring task structure (the paper's rootstock)."""

    description: str
    when_to_use: str
    anti_pattern: str
    slots: dict[str, SlotSpec]
    template: dict[str, Any]


class Contract(_Model):
    """Everything the robot publishes about itself, except the live world vocabulary."""

    robot: str
    title: str
    description: str
    format: TreeFormat
    world: str | None = None
    limits: Limits = Field(default_factory=Limits)
    aliases: dict[str, str] = Field(default_factory=dict)
    skills: dict[str, SkillSpec]
    operators: dict[str, OperatorSpec]
    rootstocks: dict[str, RootstockSpec] = Field(default_factory=dict)

    model_config = ConfigDict(extra="forbid", frozen=True, ignored_types=(cached_property,))

    @cached_property
    def operator_names(self) -> dict[str, str]:
        """Every spelling of an operator (name or alias) -> its canonical name."""
        names: dict[str, str] = {}
        for name, spec in self.operators.items():
            names[name] = name
            for alias in spec.aliases:
                names[alias] = name
        return names

    def permitted_operators(self) -> dict[str, OperatorSpec]:
        return {name: spec for name, spec in self.operators.items() if spec.permitted}


def available_robots() -> list[str]:
    """Robots with a contract folder in ``CONTRACTS_DIR``."""
    return sorted(p.name for p in CONTRACTS_DIR.iterdir() if (p / "contract.yaml").is_file())


def _read_yaml(path: Path) -> dict[str, Any]:
    data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping at the top level")
    return data


def load_contract(robot: str = "pyrobosim", directory: Path | None = None) -> Contract:
    """Load and check ``contracts/<robot>/``: contract.yaml plus skills, operators, rootstocks."""
    folder = directory or CONTRACTS_DIR / robot
    if not (folder / "contract.yaml").is_file():
        raise FileNotFoundError(
            f"no contract for robot {robot!r} in {folder} (known: {', '.join(available_robots())})"
        )
    data = _read_yaml(folder / "contract.yaml")
    for part in ("skills", "operators", "rootstocks"):
        path = folder / f"{part}.yaml"
        if path.is_file():
            data[part] = _read_yaml(path).get(part, {})
    return Contract.model_validate(data)
