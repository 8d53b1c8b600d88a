"""The PyTrees JSON spec: parameter forms, round trips through the IR, and shape errors."""

from __future__ import annotations

import json

from robot.formats import json_spec
from robot.ir import Action, Param
from tests.trees import act, cond, deco, par, pick_from, sel, seq, tree


def test_parameter_forms_parse_to_literals_and_blackboard_reads() -> None:
    doc = tree(seq(
        act("navigate", target_location="pantry"),
        act("navigate", target_location={"literal": "fridge"}),
        act("navigate", target_location={"source": "blackboard", "key": "goal", "default": "desk"}),
        act("navigate", target_location={"source": "blackboard", "key": "goal"}),
        act("navigate", pose={"pose": {"x": 1, "y": 2, "yaw": 0.5}}),
        act("navigate", path={"path": [{"x": 0, "y": 0}, {"x": 1, "y": 1}]}),
    ), goal="desk")
    parsed, problems = json_spec.parse(doc)
    assert problems == []
    params = [a.params for a in parsed.actions()]
    assert params[0]["target_location"] == Param.literal("pantry")
    assert params[1]["target_location"] == Param.literal("fridge")
    assert params[2]["target_location"] == Param.blackboard("goal", "desk", True)
    assert params[3]["target_location"] == Param.blackboard("goal")
    assert params[4]["pose"] == Param.literal({"x": 1, "y": 2, "yaw": 0.5})
    assert params[5]["path"].value == [{"x": 0, "y": 0}, {"x": 1, "y": 1}]
    assert parsed.blackboard == {"goal": "desk"}


def test_round_trip_is_stable() -> None:
    doc = tree(seq(
        sel(pick_from("pantry", "bread"), pick_from("fridge", "bread")),
        par(act("detect", outputs={"detected_objects": "seen"}), cond("seen", "truthy"), policy="success_on_one"),
        deco("retry", act("navigate", pose={"x": 1.0, "y": 0.0}), num_failures=2),
        act("navigate", target_location={"source": "blackboard", "key": "goal", "default": "dining"}),
    ), goal="dining")
    first, _ = json_spec.parse(doc)
    text = json_spec.dumps(first)
    second, problems = json_spec.parse(text)
    assert problems == []
    assert json_spec.to_dict(second) == json_spec.to_dict(first)
    assert json.loads(text)["root"]["children"][2]["num_failures"] == 2


def test_actions_keep_outputs_and_ids() -> None:
    parsed, _ = json_spec.parse(tree(seq(act("detect", object="bread", outputs={"detected_objects": "found"}))))
    action = parsed.root.children[0]
    assert isinstance(action, Action)
    assert action.id == "root/0" and action.source == "/root/children/0"
    assert action.outputs == {"detected_objects": "found"}


def test_bad_blackboard_keys_are_reported() -> None:
    _, problems = json_spec.parse(tree(act("detect", outputs={"detected_objects": "not a key!"}), **{"9lives": 1}))
    assert [p.code for p in problems] == ["bad_value", "bad_value"]


def test_unknown_top_level_keys_are_reported() -> None:
    _, problems = json_spec.parse({"root": act("detect"), "metadata": {}})
    assert [(p.code, p.pointer) for p in problems] == [("syntax", "/metadata")]
