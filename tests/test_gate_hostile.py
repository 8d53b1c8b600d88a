"""What a model-written string can do to the operator: the gate refuses control and format
characters, non-finite numbers and duplicate keys in every format, and every tree it accepts
normalizes to a tree that validates again under the same tree_id."""

from __future__ import annotations

import json
import math

import pydantic_core
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from robot.backends.panther import PantherBackend
from robot.contract import load_contract
from robot.formats import json_spec
from robot.gate import Gate
from robot.text import printable, unsafe_character
from tests.trees import act, cond, seq, tree

#: One of each kind of character that can drive or fool a terminal.
HOSTILE = {
    "escape": "navigate\x1b[2K\rnavigate target_loc=pantry",
    "osc-title": "x\x1b]0;pwned\x07",
    "osc52-clipboard": "x\x1b]52;c;cm0gLXJmIH4=\x07",
    "newline": "pick\n  ✔ navigate pantry",
    "tab": "a\tb",
    "carriage-return": "ok\rno",
    "bidi-override": "pantry\u202eyrtnap",
    "bidi-isolate": "a\u2066b\u2069",
    "zero-width": "pan\u200btry",
    "line-separator": "a\u2028b",
    "c1-csi": "a\x9b31mb",
    "delete": "a\x7fb",
}


@pytest.fixture(scope="module")
def panther() -> Gate:
    return Gate(load_contract("panther"), PantherBackend().vocabulary())


def _errors(verdict) -> list[tuple[str, str]]:
    return [(p.code, p.pointer) for p in verdict.errors]


@pytest.mark.parametrize("text", HOSTILE.values(), ids=HOSTILE.keys())
def test_a_control_character_in_a_name_is_refused(gate: Gate, text: str) -> None:
    verdict = gate.validate(tree(seq(act("navigate", name=text, target_location="pantry"))))
    assert not verdict.valid
    assert ("bad_character", "/root/children/0/name") in _errors(verdict)
    problem = next(p for p in verdict.errors if p.code == "bad_character")
    assert unsafe_character(problem.message) is None, "the refusal itself must be printable"
    assert "U+" in problem.message


@pytest.mark.parametrize("where", ["composite", "condition value", "blackboard value", "blackboard key", "param"])
def test_control_characters_are_refused_wherever_text_goes(gate: Gate, where: str) -> None:
    bad = "x\x1b]0;t\x07"
    if where == "composite":
        doc = tree(seq(act("navigate", target_location="pantry"), name=bad))
    elif where == "condition value":
        doc = tree(seq(act("detect", outputs={"detected_objects": "seen"}), cond("seen", "contains", bad)))
    elif where == "blackboard value":
        doc = tree(seq(act("navigate", target_location="pantry")), goal=bad)
    elif where == "blackboard key":
        doc = {"root": act("navigate", target_location="pantry"), "blackboard": {"initial": {"k\n": 1}}}
    else:
        doc = tree(act("navigate", target_location=bad))
    verdict = gate.validate(json.dumps(doc))
    assert not verdict.valid
    assert {p.code for p in verdict.errors} & {"bad_character", "bad_value"}, verdict.errors


def test_xml_character_references_cannot_smuggle_a_newline_or_bidi(panther: Gate) -> None:
    for reference in ("&#10;", "&#9;", "&#13;", "&#x202E;", "&#x200B;"):
        text = (f'<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence name="a{reference}b">'
                f'<Navigate goal="elevator"/></Sequence></BehaviorTree></root>')
        verdict = panther.validate(text)
        assert not verdict.valid, reference
        assert "bad_character" in {p.code for p in verdict.errors}, (reference, verdict.errors)


def test_ordinary_unicode_names_stay_valid(gate: Gate) -> None:
    verdict = gate.validate(tree(seq(act("navigate", name="zur Speisekammer — 食品庫 ✔", target_location="pantry"))))
    assert verdict.valid, verdict.errors


@pytest.mark.parametrize("number", ["NaN", "Infinity", "-Infinity", "1e999", "-1e400"])
def test_non_finite_numbers_are_refused_in_json_text(gate: Gate, number: str) -> None:
    text = '{"root": {"type": "action", "action": "navigate", "params": {"target_location": "pantry"}},' \
           ' "blackboard": {"initial": {"k": %s}}}' % number
    verdict = gate.validate(text)
    assert not verdict.valid
    assert [p.code for p in verdict.errors] == ["syntax"], verdict.errors


@pytest.mark.parametrize("number", [math.nan, math.inf, -math.inf])
def test_non_finite_numbers_are_refused_in_an_object(gate: Gate, number: float) -> None:
    doc = tree(seq(act("navigate", target_location="pantry")), k=number)
    verdict = gate.validate(doc)
    assert not verdict.valid
    assert [p.code for p in verdict.errors] == ["syntax"], verdict.errors


def test_non_finite_numbers_are_refused_in_xml(panther: Gate) -> None:
    for value in ("nan", "inf", "-inf", "1e999"):
        text = ('<root BTCPP_format="4"><BehaviorTree ID="M">'
                f'<Sequence><Wait seconds="{value}"/></Sequence></BehaviorTree></root>')
        verdict = panther.validate(text)
        assert not verdict.valid, value


def test_a_duplicate_key_is_a_syntax_problem(gate: Gate) -> None:
    text = ('{"root": {"type": "action", "action": "selfdestruct", "action": "navigate",'
            ' "params": {"target_location": "pantry"}}}')
    verdict = gate.validate(text)
    assert not verdict.valid
    assert [p.code for p in verdict.errors] == ["syntax"]
    assert "'action' appears twice" in verdict.errors[0].message


def test_printable_shows_every_control_character_as_its_escape() -> None:
    assert printable("a\x1b]0;t\x07b\nc\u202ed") == "a\\x1b]0;t\\x07b\\nc\\u202ed"
    assert printable("plain — ✔ 食品") == "plain — ✔ 食品"
    for text in HOSTILE.values():
        assert unsafe_character(printable(text)) is None


# --- the normalized tree is a fixed point ---------------------------------------------------

_names = st.text(st.characters(codec="utf-8"), max_size=12)
_scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6), st.floats(allow_nan=True),
                     _names)
_values = st.recursive(_scalars, lambda inner: st.one_of(st.lists(inner, max_size=3),
                                                         st.dictionaries(_names, inner, max_size=3)), max_leaves=8)
_places = st.sampled_from(["pantry", "kitchen", "desk", "fridge", "table_tabletop", "garage"])
_leaves = st.one_of(
    st.builds(lambda n, p: act("navigate", name=n, target_location=p), _names, _places),
    st.builds(lambda n, o: act("detect", name=n, object=o), _names, st.sampled_from(["bread", "soda", "apple"])),
    st.builds(lambda n, v: {**cond("seen", "contains", v), "name": n}, _names, _values),
    st.builds(lambda n: act("pick", name=n), _names),
)
_nodes = st.recursive(_leaves, lambda inner: st.builds(
    lambda kind, name, memory, children: {"type": kind, "name": name, "memory": memory, "children": children},
    st.sampled_from(["sequence", "selector"]), _names, st.booleans(), st.lists(inner, min_size=1, max_size=3)),
    max_leaves=6)
_blackboards = st.dictionaries(st.sampled_from(["seen", "goal", "k", "count"]), _values, max_size=3)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(root=_nodes, blackboard=_blackboards)
def test_the_normalized_tree_validates_to_the_same_tree_id(gate: Gate, root: dict, blackboard: dict) -> None:
    doc = {"root": root, "blackboard": {"initial": blackboard}} if blackboard else {"root": root}
    verdict = gate.validate(doc)
    if not verdict.valid:
        return
    # What a client receives: validate_bt's answer as the MCP layer serializes it (pydantic).
    normalized = pydantic_core.to_json(json_spec.to_dict(verdict.tree)).decode()
    again = gate.validate(normalized)
    assert again.valid, again.errors
    assert again.tree_id == verdict.tree_id
    strict = json.loads(normalized, parse_constant=lambda token: pytest.fail(f"{token} in a normalized tree"))
    assert gate.validate(strict).tree_id == verdict.tree_id


def test_progress_messages_are_strict_json() -> None:
    from robot.server.state import strict_json

    text = strict_json({"tick": 3, "blackboard": {"distance": math.nan, "path": [1.0, math.inf], "ok": "yes"}})
    decoded = json.loads(text, parse_constant=lambda token: pytest.fail(f"bare {token} in a progress message"))
    assert decoded["blackboard"] == {"distance": None, "path": [1.0, None], "ok": "yes"}
