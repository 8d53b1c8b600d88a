"""The PyRoboSim contract loads, is complete, and a broken contract fails loudly at load time."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from pydantic import ValidationError

from robot.contract import CONTRACTS_DIR, load_contract


def test_skills_operators_rootstocks(contract) -> None:
    assert set(contract.skills) == {"navigate", "detect", "pick", "place", "open", "close"}
    assert set(contract.permitted_operators()) == {"sequence", "selector", "parallel", "inverter", "retry", "repeat",
                                                    "timeout", "condition", "action"}
    assert contract.operator_names["fallback"] == "selector"
    for name, skill in contract.skills.items():
        assert skill.description and skill.conditions.success and skill.conditions.failure, name
        assert skill.hints.verbs, f"{name} has no natural-language hints"
        assert {"status", "message", "detected_objects", "held_object"} <= set(skill.outputs)
    assert contract.skills["pick"].params["object"].required
    assert contract.skills["navigate"].params["target_location"].vocabulary == ["room", "location", "spawn"]


def test_aliases_point_at_real_vocabulary(contract, vocabulary) -> None:
    names = set(vocabulary.rooms + vocabulary.locations + vocabulary.spawns + vocabulary.categories)
    assert {target for target in contract.aliases.values()} <= names


def test_broken_contract_is_refused_at_load(tmp_path: Path) -> None:
    folder = tmp_path / "broken"
    shutil.copytree(CONTRACTS_DIR / "pyrobosim", folder)
    skills = folder / "skills.yaml"
    skills.write_text(skills.read_text().replace("type: pose", "type: quaternion", 1))
    with pytest.raises(ValidationError, match="quaternion"):
        load_contract("broken", directory=folder)


def test_unknown_robot_is_a_clear_error() -> None:
    with pytest.raises(FileNotFoundError, match="known: .*pyrobosim"):
        load_contract("r2d2")
