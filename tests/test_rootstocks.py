"""Every rootstock instantiates into a tree the gate accepts, for every plausible slot filling."""

from __future__ import annotations

import itertools

import pytest

from robot.gate import Gate
from robot.rootstocks import RootstockError, instantiate

# Plausible fillings in the default world: where objects can be searched for, where things go.
SEARCH_PLACES = ["pantry", "fridge", "table", "desk", "bin", "dumpster", "pantry_storage", "fridge_storage", "table_tabletop"]
PLACE_SPAWNS = ["table_tabletop", "desk_desktop", "pantry_storage", "fridge_storage", "bin_disposal", "dumpster_disposal"]
RETURN_PLACES = ["dining", "kitchen", "office", "trash", "closet", "table", "charger"]


def test_detect_pick_for_every_object_and_place(contract, vocabulary, gate: Gate) -> None:
    objects = vocabulary.categories + vocabulary.objects
    for obj, place, open_first in itertools.product(objects, SEARCH_PLACES, (False, True)):
        doc = instantiate(contract, "detect_pick", {"object": obj, "src_loc": place, "open_first": open_first}, vocabulary)
        verdict = gate.validate(doc)
        assert verdict.valid, (obj, place, verdict.errors)
        skills = [a.skill for a in verdict.tree.actions()]
        assert skills == (["navigate", "open", "detect", "pick"] if open_first else ["navigate", "detect", "pick"])


@pytest.mark.parametrize("count", [1, 2, 3, 5])
def test_search_pick_selector_takes_any_number_of_candidates(contract, vocabulary, gate: Gate, count: int) -> None:
    for obj in vocabulary.categories:
        for candidates in itertools.permutations(SEARCH_PLACES[:5], count):
            doc = instantiate(contract, "search_pick_selector", {"object": obj, "candidates": list(candidates)}, vocabulary)
            verdict = gate.validate(doc)
            assert verdict.valid, verdict.errors
            assert verdict.tree.root.operator == "selector"
            assert len(verdict.tree.root.children) == count
            if count == 5:
                break  # permutations of 5 are many; one per object is enough here


@pytest.mark.parametrize("delivery,destinations", [("place", PLACE_SPAWNS), ("return", RETURN_PLACES)])
def test_search_pick_deliver_by_place_or_return(contract, vocabulary, gate: Gate, delivery: str, destinations: list[str]) -> None:
    for obj, destination, finish, open_first in itertools.product(vocabulary.categories, destinations, (False, True), (False, True)):
        slots = {"object": obj, "candidates": ["pantry", "fridge"], "delivery": delivery, "destination": destination,
                 "finish_at_destination": finish, "open_first": open_first}
        verdict = gate.validate(instantiate(contract, "search_pick_deliver", slots, vocabulary))
        assert verdict.valid, (slots, verdict.errors)
        skills = [a.skill for a in verdict.tree.actions()]
        assert skills.count("place") == (delivery == "place")
        assert skills.count("open") == (2 if open_first else 0)
        assert skills[-1] == ("navigate" if finish else ("place" if delivery == "place" else "navigate"))


@pytest.mark.parametrize(
    "name,slots,code",
    [
        ("detect_pick", {"object": "bread"}, "missing_param"),
        ("detect_pick", {"object": "unicorn", "src_loc": "pantry"}, "unknown_vocabulary"),
        ("detect_pick", {"object": "bread", "src_loc": "pantry", "speed": 2}, "unknown_param"),
        ("detect_pick", {"object": "bread", "src_loc": "pantry", "open_first": "yes"}, "bad_type"),
        ("search_pick_selector", {"object": "bread", "candidates": []}, "bad_type"),
        ("search_pick_selector", {"object": "bread", "candidates": "pantry"}, "bad_type"),
        ("search_pick_selector", {"object": "bread", "candidates": ["pantry", "attic"]}, "unknown_vocabulary"),
        ("search_pick_deliver", {"object": "bread", "candidates": ["pantry"], "delivery": "throw", "destination": "dining"}, "bad_value"),
        ("no_such_rootstock", {}, "unknown_operator"),
    ],
)
def test_bad_slots_are_refused_with_a_code(contract, vocabulary, name: str, slots: dict, code: str) -> None:
    with pytest.raises(RootstockError) as caught:
        instantiate(contract, name, slots, vocabulary)
    assert code in {p.code for p in caught.value.problems}


def test_unknown_vocabulary_slot_hint_names_the_close_word(contract, vocabulary) -> None:
    with pytest.raises(RootstockError) as caught:
        instantiate(contract, "detect_pick", {"object": "bred", "src_loc": "pantry"}, vocabulary)
    assert "'bread'" in caught.value.problems[0].hint


def test_every_rootstock_documents_itself(contract) -> None:
    assert set(contract.rootstocks) == {"detect_pick", "search_pick_selector", "search_pick_deliver"}
    for spec in contract.rootstocks.values():
        assert spec.description and spec.when_to_use and spec.anti_pattern
        assert all(slot.description for slot in spec.slots.values())
