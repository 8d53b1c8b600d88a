"""The validation gate against the real PyRoboSim contract and the live default-world vocabulary."""

from __future__ import annotations

import json

import pytest

from robot.contract import load_contract
from robot.gate import Gate
from tests.trees import act, cond, deco, par, pick_from, sel, seq, tree


def codes(verdict) -> list[tuple[str, str]]:
    return [(p.code, p.node) for p in verdict.errors]


# --- accepted trees ------------------------------------------------------------------------


@pytest.mark.parametrize(
    "node",
    [
        act("navigate", target_location="pantry"),
        act("navigate", target_location="kitchen"),
        act("navigate", target_location="table_tabletop"),
        act("navigate", pose={"x": 1.0, "y": -0.5, "yaw": 1.57}),
        act("navigate", path=[{"x": 0.0, "y": 0.0}, {"x": 1.0, "y": 0.0, "yaw": 0.0}]),
        act("detect", object="bread"),
        act("detect", object="bread0"),
        act("detect"),
        act("pick", object="soda"),
        act("place"),
        act("place", target_location="table_tabletop"),
        act("open"),
        act("open", target_location="fridge"),
        act("close", target_location="fridge"),
    ],
    ids=lambda n: f"{n['action']}-{'-'.join(n['params']) or 'noparams'}",
)
def test_every_skill_is_accepted(gate: Gate, node: dict) -> None:
    verdict = gate.validate(tree(node))
    assert verdict.valid, verdict.errors
    assert verdict.tree_id and len(verdict.tree_id) == 16


@pytest.mark.parametrize(
    "root",
    [
        seq(act("navigate", target_location="pantry"), memory=False),
        sel(pick_from("pantry", "bread"), pick_from("fridge", "bread")),
        {"type": "fallback", "name": "alias", "children": [act("detect", object="bread")]},
        par(act("detect", object="bread"), act("detect", object="soda"), policy="success_on_one"),
        par(act("detect", object="bread"), policy="success_on_all", synchronise=False),
        deco("inverter", act("detect", object="bread")),
        deco("retry", act("navigate", target_location="desk"), num_failures=3),
        deco("repeat", act("detect"), num_success=2),
        deco("timeout", act("navigate", target_location="desk"), duration=5.0),
        seq(act("detect", outputs={"detected_objects": "seen"}), cond("seen", "truthy")),
        seq(act("detect", outputs={"detected_categories": "cats"}), cond("cats", "contains", "bread")),
        tree(seq(cond("held", "in", ["bread", "soda"])), held="bread"),
        tree(seq(cond("count", ">=", 2)), count=3),
        tree(seq(cond("status", "==", "SUCCESS"), cond("status", "!=", "CANCELED")), status="SUCCESS"),
    ],
    ids=["seq-nomemory", "selector", "fallback-alias", "parallel-one", "parallel-all", "inverter", "retry", "repeat",
         "timeout", "truthy", "contains", "in", "ge", "eq-ne"],
)
def test_every_permitted_operator_is_accepted(gate: Gate, root: dict) -> None:
    doc = root if "root" in root else tree(root)
    verdict = gate.validate(doc)
    assert verdict.valid, verdict.errors


def test_the_shipped_example_is_valid(gate: Gate) -> None:
    with open("examples/pyrobosim/search_pick_return.json", encoding="utf-8") as f:
        verdict = gate.validate(f.read())
    assert verdict.valid and not verdict.warnings


def test_blackboard_parameter_with_default(gate: Gate) -> None:
    node = act("navigate", target_location={"source": "blackboard", "key": "goal", "default": "pantry"})
    verdict = gate.validate(tree(node, goal="desk"))
    assert verdict.valid, verdict.errors


def test_valid_tree_is_normalized_with_contract_defaults(gate: Gate) -> None:
    verdict = gate.validate(tree({"type": "fallback", "children": [act("detect")]}))
    assert verdict.valid
    assert verdict.tree.root.operator == "selector"
    assert verdict.tree.root.fields == {"memory": True}


def test_tree_id_is_a_content_hash(gate: Gate) -> None:
    a = tree(pick_from("pantry", "bread"))
    same_but_spaced = json.dumps(a, indent=4)
    other = tree(pick_from("fridge", "bread"))
    assert gate.validate(a).tree_id == gate.validate(same_but_spaced).tree_id
    assert gate.validate(a).tree_id != gate.validate(other).tree_id


def test_node_ids_are_paths(gate: Gate) -> None:
    verdict = gate.validate(tree(sel(pick_from("pantry", "bread"), pick_from("fridge", "bread"))))
    ids = [node.id for node in verdict.tree.walk()]
    assert ids[:6] == ["root", "root/0", "root/0/0", "root/0/1", "root/0/2", "root/1"]


# --- rejected trees: one test per code -----------------------------------------------------


@pytest.mark.parametrize(
    "bt",
    ["", "not json", "{", "[1, 2]", '"root"', "null", '{"root": 7}', '{"type": "sequence", "children": []}',
     '{"root": {"children": []}}', '{"root": {"type": "action"}}', '{"root": {"type": "decorator", "child": {}}}',
     b"\xff\xfe\x00garbage", '{"root": {"type": "sequence", "children": 5}}', 42, ["list"]],
)
def test_syntax(gate: Gate, bt) -> None:
    verdict = gate.validate(bt)
    assert not verdict.valid
    assert "syntax" in {p.code for p in verdict.errors}


def test_syntax_reports_line_and_column(gate: Gate) -> None:
    verdict = gate.validate('{\n  "root": {\n    "type": "action",,\n  }\n}')
    assert verdict.errors[0].code == "syntax"
    assert "line 3" in verdict.errors[0].message


def test_unknown_operator(gate: Gate) -> None:
    verdict = gate.validate(tree(seq(
        {"type": "sequenz", "children": [act("detect")]},
        deco("retry_forever", act("detect")),
        {"type": "blinker"},
        deco("sequence", act("detect")),
    )))
    assert codes(verdict) == [("unknown_operator", "root/0"), ("unknown_operator", "root/1"),
                              ("unknown_operator", "root/2"), ("unknown_operator", "root/3")]
    assert "sequence" in verdict.errors[0].hint


def test_operator_not_permitted(gate: Gate) -> None:
    verdict = gate.validate(tree(deco("failure_is_success", act("detect"))))
    assert codes(verdict) == [("operator_not_permitted", "root")]
    assert "inverter" in verdict.errors[0].hint


def test_operator_not_permitted_follows_the_contract(contract, vocabulary) -> None:
    """A robot whose contract drops parallel gets operator_not_permitted for it, from the same gate."""
    operators = dict(contract.operators)
    operators["parallel"] = operators["parallel"].model_copy(update={"permitted": False})
    strict = Gate(contract.model_copy(update={"operators": operators}), vocabulary)
    doc = tree(par(act("detect"), act("detect")))
    assert codes(strict.validate(doc)) == [("operator_not_permitted", "root")]
    assert Gate(contract, vocabulary).validate(doc).valid


def test_unknown_skill(gate: Gate) -> None:
    verdict = gate.validate(tree(seq(act("navigate", target_location="pantry"), act("grab", object="bread"), act("say"))))
    assert codes(verdict) == [("unknown_skill", "root/1"), ("unknown_skill", "root/2")]
    assert "pick" in verdict.errors[0].hint


def test_missing_param(gate: Gate) -> None:
    verdict = gate.validate(tree(seq(act("pick"), act("navigate"))))
    assert codes(verdict) == [("missing_param", "root/0"), ("missing_param", "root/1")]
    assert "target_location" in verdict.errors[1].message


def test_unknown_param(gate: Gate) -> None:
    verdict = gate.validate(tree(seq(act("navigate", target="pantry", target_location="pantry"), act("open", force=True))))
    assert codes(verdict) == [("unknown_param", "root/0"), ("unknown_param", "root/1")]
    assert "target_location" in verdict.errors[0].hint


def test_conflicting_params(gate: Gate) -> None:
    verdict = gate.validate(tree(act("navigate", target_location="pantry", pose={"x": 0, "y": 0})))
    assert codes(verdict) == [("conflicting_params", "root")]


@pytest.mark.parametrize(
    "node",
    [
        act("navigate", target_location=3),
        act("navigate", target_location=""),
        act("navigate", pose={"x": 1}),
        act("navigate", pose={"x": 1, "y": "two"}),
        act("navigate", pose=[1, 2]),
        act("navigate", path=[]),
        act("navigate", path=[{"x": 0, "y": 0}, "pantry"]),
        act("pick", object=["bread"]),
        act("detect", object=True),
    ],
)
def test_bad_type(gate: Gate, node: dict) -> None:
    verdict = gate.validate(tree(node))
    assert codes(verdict) == [("bad_type", "root")]


def test_bad_type_of_operator_fields(gate: Gate) -> None:
    verdict = gate.validate(tree(seq(deco("retry", act("detect"), num_failures="3"), cond("k", "<", "high"), memory="yes"), k=1))
    assert sorted(codes(verdict)) == [("bad_type", "root"), ("bad_type", "root/0"), ("bad_type", "root/1")]


def test_unknown_vocabulary(gate: Gate) -> None:
    verdict = gate.validate(tree(seq(
        act("navigate", target_location="pantri"),
        act("detect", object="unicorn"),
        act("pick", object="kitchen"),
        act("place", target_location="dining"),
    )))
    assert codes(verdict) == [("unknown_vocabulary", f"root/{i}") for i in range(4)]
    assert "'pantry'" in verdict.errors[0].hint


def test_unknown_vocabulary_in_blackboard_default(gate: Gate) -> None:
    node = act("navigate", target_location={"source": "blackboard", "key": "goal", "default": "atlantis"})
    verdict = gate.validate(tree(node, goal="desk"))
    assert codes(verdict) == [("unknown_vocabulary", "root")]


def test_bad_source(gate: Gate) -> None:
    node = act("navigate", pose={"source": "blackboard", "key": "goal_pose"})
    verdict = gate.validate(tree(node, goal_pose={"x": 0, "y": 0}))
    assert codes(verdict) == [("bad_source", "root")]


def test_bad_structure(gate: Gate) -> None:
    verdict = gate.validate(tree(seq(
        seq(),
        {"type": "decorator", "decorator": "inverter", "name": "no child"},
        {"type": "decorator", "decorator": "inverter", "children": [act("detect")]},
    )))
    assert codes(verdict) == [("bad_structure", "root/0"), ("bad_structure", "root/1"), ("bad_structure", "root/2")]


def test_unknown_and_missing_fields(gate: Gate) -> None:
    verdict = gate.validate(tree(seq(
        deco("retry", act("detect"), num_failure=3),
        {**act("detect"), "object": "bread"},
        {"type": "condition", "key": "k", "operator": "==", "value": 1, "negate": True},
        {"type": "condition", "key": "k", "operator": "=="},
        policy="success_on_one",
    ), k=1))
    assert sorted(codes(verdict)) == sorted([
        ("unknown_field", "root"), ("unknown_field", "root/0"), ("missing_field", "root/0"),
        ("unknown_field", "root/1"), ("unknown_field", "root/2"), ("missing_field", "root/3"),
    ])
    assert "num_failures" in next(p.hint for p in verdict.errors if p.node == "root/0" and p.code == "unknown_field")


@pytest.mark.parametrize(
    "root",
    [
        par(act("detect"), policy="success_on_most"),
        deco("retry", act("detect"), num_failures=0),
        deco("timeout", act("detect"), duration=-1),
        cond("k", "approximately", 1),
    ],
)
def test_bad_value(gate: Gate, root: dict) -> None:
    verdict = gate.validate(tree(root, k=1))
    assert codes(verdict) == [("bad_value", "root")]


def test_unknown_output(gate: Gate) -> None:
    verdict = gate.validate(tree(act("detect", outputs={"objects_found": "seen"})))
    assert codes(verdict) == [("unknown_output", "root")]
    assert "detected_objects" in verdict.errors[0].hint


def test_unwritten_blackboard_key_is_only_a_warning(gate: Gate) -> None:
    verdict = gate.validate(tree(seq(act("detect", object="bread", outputs={"detected_objects": "seen"}), cond("sen", "truthy"))))
    assert verdict.valid
    assert [(p.code, p.node, p.severity) for p in verdict.warnings] == [("unwritten_blackboard_key", "root/1", "warning")]
    assert "'seen'" in verdict.warnings[0].hint


def test_all_problems_are_reported_at_once(gate: Gate) -> None:
    verdict = gate.validate(tree(seq(act("grab"), act("navigate", target_location="mars"), deco("nope", act("pick")))))
    assert {p.code for p in verdict.errors} == {"unknown_skill", "unknown_vocabulary", "unknown_operator", "missing_param"}


# --- limits and hostile input --------------------------------------------------------------


def test_limit_bytes(gate: Gate) -> None:
    huge = json.dumps(tree(act("detect", name="x" * 100))) + " " * (50 * 1024 * 1024)
    verdict = gate.validate(huge)
    assert codes(verdict) == [("limit_exceeded", "")]
    assert "bytes" in verdict.errors[0].message


def test_limit_depth_in_text_and_objects(gate: Gate) -> None:
    deep_text = '{"root": ' + '{"type": "inverter", "child": ' * 100_000
    assert codes(gate.validate(deep_text))[0][0] == "limit_exceeded"
    node: dict = act("detect")
    for _ in range(100_000):
        node = deco("inverter", node)
    verdict = gate.validate(tree(node))
    assert [p.code for p in verdict.errors] == ["limit_exceeded"]
    assert "deeper than 64" in verdict.errors[0].message


def test_limit_nodes() -> None:
    contract = load_contract("pyrobosim")
    small = contract.model_copy(update={"limits": contract.limits.model_copy(update={"max_nodes": 10})})
    gate = Gate(small, {"categories": ["bread"]})
    verdict = gate.validate(tree(seq(*[act("detect") for _ in range(20)])))
    assert [p.code for p in verdict.errors] == ["limit_exceeded"]


def test_limit_string_length(gate: Gate) -> None:
    verdict = gate.validate(tree(act("navigate", target_location="p" * 10_000)))
    assert codes(verdict) == [("limit_exceeded", "root")]


@pytest.mark.parametrize(
    "junk",
    ["\u0000", "\u202e\u0301\u200b", "🤖" * 50, "ﾟ･✿ヾ╲(｡◕‿◕｡)╱✿･ﾟ", "../../etc/passwd", "'; DROP TABLE trees; --"],
)
def test_unicode_junk_gets_clear_errors(gate: Gate, junk: str) -> None:
    verdict = gate.validate(tree(seq(act(junk), act("navigate", target_location=junk), {"type": junk}, cond(junk, "==", 1))))
    assert not verdict.valid
    assert {p.code for p in verdict.errors} >= {"unknown_skill", "unknown_vocabulary", "unknown_operator"}
    for problem in verdict.errors:
        assert problem.message and len(problem.message) < 400


def test_a_lone_surrogate_is_not_text(gate: Gate) -> None:
    """A lone UTF-16 surrogate (\\ud800 in JSON) cannot be encoded, so no answer quoting it could
    be sent back: it is refused as a syntax problem, whether it arrives raw, escaped, or in an object."""
    doc = tree(seq(act("\ud800"), act("navigate", target_location="pantry", name="a\udfffb")))
    for submission in (doc, json.dumps(doc), json.dumps(doc, ensure_ascii=False)):
        verdict = gate.validate(submission)
        assert [p.code for p in verdict.errors] == ["syntax"] and "Unicode" in verdict.errors[0].message
    assert gate.validate(json.dumps(tree(act("navigate", target_location="pantry", name="\ud83e\udd16")))).valid  # a pair is fine


def test_huge_numbers_and_nonfinite(gate: Gate) -> None:
    assert not gate.validate('{"root": {"type": "action", "action": "navigate", "params": {"pose": {"x": 1e999, "y": 0}}}}').valid
    assert not gate.validate('{"root": {"type": "action", "action": "navigate", "params": {"pose": {"x": NaN, "y": 0}}}}').valid
    verdict = gate.validate('{"root": {"type": "action", "action": "detect", "params": {"object": ' + "9" * 5000 + "}}}")
    assert not verdict.valid and verdict.errors[0].code in {"limit_exceeded", "bad_type"}


def test_unknown_format(gate: Gate) -> None:
    verdict = gate.validate("{}", format="yaml")
    assert codes(verdict) == [("syntax", "")]
