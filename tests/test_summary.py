"""The plain-language summary the operator reads before confirming."""

from __future__ import annotations

import pytest

from console.contract_view import ContractView
from console.summary import summarize
from tests.trees import act, cond, deco, pick_from, sel, seq, tree


@pytest.fixture(scope="module")
def view(contract) -> ContractView:
    data = contract.model_dump()
    return ContractView(skills=data["skills"], operators=data["operators"])


def test_sequence_reads_as_numbered_steps(view) -> None:
    doc = tree(seq(act("navigate", target_loc="fridge"), act("open"), act("detect", object="butter"), act("pick", object="butter")))
    assert summarize(doc, view) == ["1. go to fridge", "2. open it", "3. look for butter", "4. pick up butter"]


def test_search_selector_names_the_places_in_order(view) -> None:
    doc = tree(seq(sel(pick_from("pantry", "bread"), pick_from("fridge", "bread"), pick_from("desk", "bread")),
                   act("navigate", target_loc="dining")))
    assert summarize(doc, view) == [
        "1. search pantry, then fridge, then desk, stopping at the first where all of this works:",
        "  1. go to it", "  2. look for bread", "  3. pick up bread",
        "2. go to dining",
    ]


def test_fallbacks_decorators_and_conditions(view) -> None:
    doc = tree(sel(deco("retry", act("navigate", target_loc="desk"), num_failures=3),
                   seq(cond("held", "==", "bread"), act("place", target_loc="table_tabletop"))))
    lines = summarize(doc, view)
    assert lines[0] == "try each in turn until one works:"
    assert lines[1] == "  first: try up to 3 times:"
    assert lines[2] == "    go to desk"
    assert lines[3].startswith("  if that fails, instead: do in order:")
    assert "check that 'held' is 'bread'" in lines[4]
    assert lines[5].endswith("put it down on table_tabletop")


def test_without_a_contract_steps_fall_back_to_skill_calls() -> None:
    assert summarize(tree(act("navigate", target_loc="fridge"))) == ["navigate(target_loc=fridge)"]


def test_a_composite_with_one_child_reads_as_that_child(view) -> None:
    doc = tree(sel(seq(act("navigate", target_loc="pantry"), act("detect", object="bread"))))
    assert summarize(doc, view) == ["1. go to pantry", "2. look for bread"]
