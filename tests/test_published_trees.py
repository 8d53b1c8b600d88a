"""Trees in the published shape validate and run here unchanged; old parameter names still work."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from robot.gate import Gate
from robot.runtime import Execution

PUBLISHED = Path(__file__).parent / "data" / "published"
EXPECTED: dict[str, dict] = yaml.safe_load((PUBLISHED / "expected.yaml").read_text(encoding="utf-8"))


def test_every_fixture_tree_has_an_expectation() -> None:
    assert sorted(EXPECTED) == sorted(p.name for p in PUBLISHED.glob("*.json"))


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_published_tree_validates_and_runs_unchanged(name: str, gate: Gate, backend) -> None:
    verdict = gate.validate((PUBLISHED / name).read_text(encoding="utf-8"))
    assert verdict.valid, verdict.errors
    assert [w.code for w in verdict.warnings] == []
    backend.reset(None)
    result = Execution(verdict.tree, backend, verdict.tree_id).run()
    assert result.status == "SUCCESS", result.message
    after = result.world_after
    expected = EXPECTED[name]
    if "held_category" in expected:
        assert after.held_category == expected["held_category"]
    for field in ("robot_location", "robot_room"):
        if field in expected:
            assert getattr(after, field) == expected[field]
    for category, location in (expected.get("placed") or {}).items():
        placed = [o for o in after.objects.values() if o.category == category]
        assert any(location in (o.location or "") for o in placed), placed


def _with_old_name(doc: object) -> object:
    """The same tree with every target_location written under its former name target_loc."""
    if isinstance(doc, dict):
        return {("target_loc" if k == "target_location" else k): _with_old_name(v) for k, v in doc.items()}
    if isinstance(doc, list):
        return [_with_old_name(v) for v in doc]
    return doc


def test_the_former_name_target_loc_is_renamed_with_a_warning(gate: Gate) -> None:
    doc = json.loads((PUBLISHED / "search_and_place.json").read_text(encoding="utf-8"))
    new = gate.validate(doc)
    old = gate.validate(_with_old_name(doc))
    assert old.valid, old.errors
    assert {w.code for w in old.warnings} == {"renamed_param"}
    assert len(old.warnings) == 4  # three navigates and the place
    assert "target_location" in old.warnings[0].message and old.warnings[0].severity == "warning"
    assert old.tree_id == new.tree_id  # the runtime sees only the contract's name


def test_both_names_at_once_is_one_conflict(gate: Gate) -> None:
    doc = {"root": {"type": "action", "action": "navigate", "params": {"target_loc": "pantry", "target_location": "fridge"}}}
    verdict = gate.validate(doc)
    assert not verdict.valid
    assert [e.code for e in verdict.errors] == ["conflicting_params"]
