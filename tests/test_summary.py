"""The plain-language summary the operator reads before confirming."""

from __future__ import annotations

from pathlib import Path

import pytest

from console.contract_view import ContractView
from console.summary import summarize
from robot.contract import load_contract
from robot.formats import btcpp_xml
from tests.trees import act, cond, deco, pick_from, sel, seq, tree


@pytest.fixture(scope="module")
def view(contract) -> ContractView:
    data = contract.model_dump()
    return ContractView(skills=data["skills"], operators=data["operators"])


def test_sequence_reads_as_numbered_steps(view) -> None:
    doc = tree(seq(act("navigate", target_location="fridge"), act("open"), act("detect", object="butter"), act("pick", object="butter")))
    assert summarize(doc, view) == ["1. go to fridge", "2. open it", "3. look for butter", "4. pick up butter"]


def test_search_selector_names_the_places_in_order(view) -> None:
    doc = tree(seq(sel(pick_from("pantry", "bread"), pick_from("fridge", "bread"), pick_from("desk", "bread")),
                   act("navigate", target_location="dining")))
    assert summarize(doc, view) == [
        "1. search pantry, then fridge, then desk, stopping at the first where all of this works:",
        "  1. go to it", "  2. look for bread", "  3. pick up bread",
        "2. go to dining",
    ]


def test_fallbacks_decorators_and_conditions(view) -> None:
    doc = tree(sel(deco("retry", act("navigate", target_location="desk"), num_failures=3),
                   seq(cond("held", "==", "bread"), act("place", target_location="table_tabletop"))))
    lines = summarize(doc, view)
    assert lines[0] == "try each in turn until one works:"
    assert lines[1] == "  first: try up to 3 times:"
    assert lines[2] == "    go to desk"
    assert lines[3].startswith("  if that fails, instead: do in order:")
    assert "check that 'held' is 'bread'" in lines[4]
    assert lines[5].endswith("put it down on table_tabletop")


def test_without_a_contract_steps_fall_back_to_skill_calls() -> None:
    assert summarize(tree(act("navigate", target_location="fridge"))) == ["navigate(target_location=fridge)"]


def test_a_composite_with_one_child_reads_as_that_child(view) -> None:
    doc = tree(sel(seq(act("navigate", target_location="pantry"), act("detect", object="bread"))))
    assert summarize(doc, view) == ["1. go to pantry", "2. look for bread"]


# --- BT.CPP trees (the Panther base): the same plain words for its controls and decorators -------

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "panther"


@pytest.fixture(scope="module")
def panther_view() -> ContractView:
    data = load_contract("panther").model_dump()
    return ContractView(skills=data["skills"], operators=data["operators"])


def xml_summary(name: str, view: ContractView) -> list[str]:
    parsed, problems = btcpp_xml.parse((EXAMPLES / f"{name}.xml").read_text())
    assert parsed is not None, problems
    return summarize(parsed, view)


def test_a_reactive_fallback_reads_as_do_this_until_that(panther_view) -> None:
    assert xml_summary("panther_react_03", panther_view) == [
        "until this holds (checked all the time): is a person in view?",
        "  meanwhile: spin left until stopped",
    ]


def test_bt_cpp_decorators_say_their_counts_and_times(panther_view) -> None:
    assert xml_summary("panther_track_02", panther_view) == [
        "1. wait until a person is seen",
        "2. try this, and carry on even if it fails:",
        "  within 3 s (otherwise stop and count it as failed):",
        "    face the person while they stay",
        "3. drive forward 1.0 m",
    ]
    patrol = xml_summary("panther_multi_02", panther_view)
    assert patrol[:3] == ["do 2 times:", "  do in order:", "    1. try until it works:"]
    assert "first: in order, while each earlier step still holds (checked all the time):" in patrol[4]
    assert not [line for line in patrol if any(name in line for name in ("Fallback", "Sequence", "Retry", "Inverter"))]


def test_a_bt_cpp_parallel_says_how_many_must_succeed(panther_view) -> None:
    xml = """<root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Parallel success_count="1" failure_count="2"><Spin direction="left" speed="0.3"/><WaitForDetection class="person"/></Parallel>
    </BehaviorTree></root>"""
    parsed, problems = btcpp_xml.parse(xml)
    assert parsed is not None, problems
    assert summarize(parsed, panther_view) == ["at the same time, until 1 of:", "  - spin left until stopped",
                                               "  - wait until a person is seen"]
