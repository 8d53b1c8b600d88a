"""The intent check, rule by rule, on sentences and trees written for these tests (not from any suite).

Each rule gets a tree that breaks it and a tree that keeps it: a correct tree must pass, since a
false mismatch turns a correct tree into a refusal. The contracts are the real ones, as the
console receives them over MCP; world states are written as ``get_world_state`` returns them.
"""

from __future__ import annotations

from typing import Any

import pytest

from console.agent.intent import check_intent, cross_check, read_intent
from console.contract_view import ContractView
from robot.contract import load_contract
from tests.trees import act, deco, sel, seq, tree

KITCHEN = {"bread0": {"category": "bread", "location": "pantry_storage", "room": "kitchen"},
           "butter0": {"category": "butter", "location": "fridge_storage", "room": "kitchen"},
           "snacks0": {"category": "snacks", "location": "pantry_storage", "room": "kitchen"},
           "soda0": {"category": "soda", "location": "fridge_storage", "room": "kitchen"},
           "waste0": {"category": "waste", "location": "desk_desktop", "room": "office"},
           "waste1": {"category": "waste", "location": "bin_disposal", "room": "office"}}


def world(**overrides: Any) -> dict[str, Any]:
    base = {"robot_room": "dining", "robot_location": None, "held_object": None, "held_category": None,
            "objects": KITCHEN, "open_locations": ["bin", "desk", "dumpster", "fridge", "pantry", "table"],
            "closed_locations": [], "closed_hallways": []}
    return {**base, **overrides}


BASE = {"robot_room": None, "robot_location": "nrg_entrance", "held_object": None, "objects": {},
        "open_locations": [], "closed_locations": [], "mobile_base": {"home": "nrg_entrance",
                                                                       "current_waypoint": "nrg_entrance"}}


@pytest.fixture(scope="module")
def arm(vocabulary) -> ContractView:
    c = load_contract("pyrobosim").model_dump()
    return ContractView(robot="pyrobosim", skills=c["skills"],
                        operators={k: o for k, o in c["operators"].items() if o["permitted"]},
                        vocabulary={**vocabulary.model_dump(), "aliases": c["aliases"]})


@pytest.fixture(scope="module")
def base() -> ContractView:
    from robot.backends.panther import PantherBackend

    contract = load_contract("panther")
    c = contract.model_dump()
    return ContractView(robot="panther", format="xml", skills=c["skills"],
                        operators={k: o for k, o in c["operators"].items() if o["permitted"]},
                        vocabulary={**PantherBackend().vocabulary().model_dump(), "aliases": c["aliases"]})


def fetch(place: str, thing: str) -> dict[str, Any]:
    return seq(act("navigate", target_location=place), act("detect", object=thing), act("pick", object=thing))


def deliver(place: str) -> list[dict[str, Any]]:
    return [act("navigate", target_location=place), act("place")]


def xml(body: str) -> str:
    return f'<root BTCPP_format="4" main_tree_to_execute="MainTree"><BehaviorTree ID="MainTree">{body}</BehaviorTree></root>'


def rules(prompt: str, contract: ContractView, doc: Any, state: dict[str, Any]) -> list[str]:
    report = cross_check(prompt, contract, doc, state)
    assert report.cross_checked, report
    return [m.rule for m in report.mismatches]


# --- places --------------------------------------------------------------------------------------


def test_a_tree_that_skips_a_named_destination_is_a_mismatch(arm: ContractView) -> None:
    prompt = "Carry the butter over to the desk in the office, please."
    skipped = tree(fetch("fridge", "butter"))
    report = cross_check(prompt, arm, skipped, world())
    assert [m.rule for m in report.mismatches] == ["place", "place"]  # neither the desk nor the office
    assert "the command names 'desk', but the tree never goes there" in report.refusal()
    assert rules(prompt, arm, tree(seq(fetch("fridge", "butter"), *deliver("desk"))), world()) == []


def test_a_place_is_reached_through_its_spawn_its_location_or_anything_in_its_room(arm: ContractView) -> None:
    assert rules("Leave the soda on the kitchen table, ta.", arm,
                 tree(seq(fetch("fridge", "soda"), *deliver("table_tabletop"))), world()) == []
    assert rules("Fetch me the bread from somewhere in the kitchen.", arm, tree(fetch("pantry_storage", "bread")),
                 world()) == []


def test_the_last_stop_must_be_the_place_the_command_ends_at(arm: ContractView) -> None:
    prompt = "Drop the snacks off on the table and wind up in the closet."
    wrong = tree(seq(act("navigate", target_location="closet"), fetch("pantry", "snacks"), *deliver("table")))
    assert rules(prompt, arm, wrong, world()) == ["end"]
    right = tree(seq(fetch("pantry", "snacks"), *deliver("table"), act("navigate", target_location="closet")))
    assert rules(prompt, arm, right, world()) == []


def test_the_operator_s_own_place_is_where_to_bring_it(arm: ContractView) -> None:
    prompt = "I'm sitting in the office - could you bring me some bread?"
    assert rules(prompt, arm, tree(fetch("pantry", "bread")), world()) == ["place"]
    assert rules(prompt, arm, tree(seq(fetch("pantry", "bread"), act("navigate", target_location="office"))),
                 world()) == []
    # where the operator is, without "me", is no destination
    assert rules("I am in the office. Put the soda on the table.", arm,
                 tree(seq(fetch("fridge", "soda"), *deliver("table"))), world()) == []


def test_where_the_robot_started_is_read_from_its_world_state(base: ContractView) -> None:
    prompt = "Head out to the elevator, then return to where you started."
    assert rules(prompt, base, xml('<Navigate goal="elevator"/>'), BASE) == ["place"]
    back = xml('<Sequence><Navigate goal="elevator"/><Navigate goal="nrg_entrance"/></Sequence>')
    assert rules(prompt, base, back, BASE) == []


def test_a_typo_is_read_as_the_contract_word_it_stands_for(arm: ContractView) -> None:
    intent = read_intent("Bring the buttr to the tabel", arm)
    assert [p.name for p in intent.places] == ["table"] and [o.name for o in intent.objects] == ["butter"]
    assert ("tabel", "table") in intent.corrections
    assert [m.rule for m in check_intent(intent, tree(fetch("fridge", "butter")), world())] == ["place"]


# --- exclusions -----------------------------------------------------------------------------------


def test_an_excluded_place_must_not_be_visited(arm: ContractView, base: ContractView) -> None:
    prompt = "Look for waste everywhere except the bin, then throw it in the dumpster."
    visits = tree(seq(sel(fetch("desk", "waste"), fetch("bin", "waste")), *deliver("dumpster")))
    report = cross_check(prompt, arm, visits, world())
    assert [m.rule for m in report.mismatches] == ["excluded_place"] and "'bin'" in report.mismatches[0].message
    keeps = tree(seq(sel(fetch("desk", "waste"), fetch("table", "waste")), *deliver("dumpster")))
    assert rules(prompt, arm, keeps, world()) == []
    tour = "Do a round of the lab entrance, the vending machine and the elevator, skipping the vending machine."
    assert rules(tour, base, xml('<Sequence><Navigate goal="lab_entrance"/><Navigate goal="vending_machine"/>'
                                 '<Navigate goal="elevator"/></Sequence>'), BASE) == ["excluded_place"]
    assert rules(tour, base, xml('<Sequence><Navigate goal="lab_entrance"/><Navigate goal="elevator"/></Sequence>'),
                 BASE) == []


def test_put_it_at_one_place_not_at_another(arm: ContractView) -> None:
    prompt = "Move the bread onto the desk, not the table."
    assert rules(prompt, arm, tree(seq(fetch("pantry", "bread"), *deliver("table"))), world()) == [
        "place", "excluded_place"]
    assert rules(prompt, arm, tree(seq(fetch("pantry", "bread"), *deliver("desk"))), world()) == []


def test_an_excluded_object_and_an_excluded_skill(arm: ContractView) -> None:
    prompt = "Take the butter out of the fridge but leave the soda alone."
    assert rules(prompt, arm, tree(seq(fetch("fridge", "butter"), *deliver("table"), fetch("fridge", "soda"))),
                 world()) == ["excluded_object"]
    assert rules(prompt, arm, tree(fetch("fridge", "butter")), world()) == []
    hold = "Ferry the snacks to the closet and do not put them down."
    assert rules(hold, arm, tree(seq(fetch("pantry", "snacks"), *deliver("closet"))), world()) == ["excluded_skill"]
    assert rules(hold, arm, tree(seq(fetch("pantry", "snacks"), act("navigate", target_location="closet"))),
                 world()) == []


def test_a_negation_inside_a_condition_excludes_nothing(arm: ContractView) -> None:
    prompt = "Check the pantry for bread; if it isn't there, try the fridge."
    assert rules(prompt, arm, tree(sel(fetch("pantry", "bread"), fetch("fridge", "bread"))), world()) == []
    assert read_intent(prompt, arm).excluded == []


# --- counts, durations, conditions ------------------------------------------------------------


def test_where_the_operator_says_they_put_a_thing_is_where_it_is_not_where_it_goes(arm: ContractView) -> None:
    prompt = "I might have left the bread in the fridge; fetch it and put it on the desk."
    assert rules(prompt, arm, tree(seq(fetch("fridge", "bread"), *deliver("desk"))), world()) == []
    assert rules("Put the bread in the fridge, then come to the desk.", arm,
                 tree(seq(fetch("pantry", "bread"), act("navigate", target_location="desk"))), world()) != []


@pytest.mark.parametrize("prompt", [
    "In case the butter has run out, leave the snacks on the table instead.",
    "If there's no butter left, put the snacks on the table.",
    "Unless the butter is still in the fridge, put the snacks on the table.",
])
def test_a_thing_a_condition_is_about_must_be_looked_for(arm: ContractView, prompt: str) -> None:
    dropped = tree(seq(fetch("pantry", "snacks"), *deliver("table")))
    assert "condition" in rules(prompt, arm, dropped, world())
    kept = tree(sel(seq(act("navigate", target_location="fridge"), act("detect", object="butter")),
                    seq(fetch("pantry", "snacks"), *deliver("table"))))
    assert "condition" not in rules(prompt, arm, kept, world())


def test_a_dropped_count_is_a_mismatch(arm: ContractView) -> None:
    prompt = "Grab two pieces of waste and dump them in the dumpster."
    once = tree(seq(fetch("desk", "waste"), *deliver("dumpster")))
    assert rules(prompt, arm, once, world()) == ["count"]
    twice = tree(deco("repeat", seq(sel(fetch("desk", "waste"), fetch("bin", "waste")), *deliver("dumpster")),
                      num_success=2))
    assert rules(prompt, arm, twice, world()) == []
    unrolled = tree(seq(fetch("desk", "waste0"), *deliver("dumpster"), fetch("bin", "waste1"), *deliver("dumpster")))
    assert rules(prompt, arm, unrolled, world()) == []


def test_a_count_the_world_cannot_honour_is_said_back(arm: ContractView) -> None:
    report = cross_check("Bring three cans of soda to the desk.", arm,
                         tree(seq(fetch("fridge", "soda"), *deliver("desk"))), world())
    assert [m.rule for m in report.mismatches] == ["world_count"]
    assert "3 soda" in report.mismatches[0].message and "only 1" in report.mismatches[0].message


def test_all_of_a_kind_counts_what_the_world_holds(arm: ContractView) -> None:
    prompt = "Collect every bit of litter and dump it on the table."
    one = tree(seq(fetch("desk", "waste0"), *deliver("table")))
    assert rules(prompt, arm, one, world()) == ["count"]
    both = tree(seq(fetch("desk", "waste0"), *deliver("table"), fetch("bin", "waste1"), *deliver("table")))
    assert rules(prompt, arm, both, world()) == []


def test_a_repetition_appears_as_a_repeat_or_unrolled(base: ContractView) -> None:
    prompt = "Patrol between the staircase and the elevator three times."
    lap = '<Sequence><Navigate goal="staircase"/><Navigate goal="elevator"/></Sequence>'
    assert rules(prompt, base, xml(lap), BASE) == ["repeat"]
    assert rules(prompt, base, xml(f'<Repeat num_cycles="3">{lap}</Repeat>'), BASE) == []
    assert rules(prompt, base, xml(f"<Sequence>{lap}{lap}{lap}</Sequence>"), BASE) == []


def test_a_dropped_wait_is_a_mismatch(base: ContractView) -> None:
    prompt = "Roll over to the vending machine and linger there for 45 seconds before heading home."
    rushed = '<Sequence><Navigate goal="vending_machine"/><Navigate goal="nrg_entrance"/></Sequence>'
    assert rules(prompt, base, xml(rushed), BASE) == ["duration"]
    waits = '<Sequence><Navigate goal="vending_machine"/><Wait seconds="45"/><Navigate goal="nrg_entrance"/></Sequence>'
    assert rules(prompt, base, xml(waits), BASE) == []
    brief = "Pause briefly at the lab entrance, then carry on to the elevator."
    assert rules(brief, base, xml('<Sequence><Navigate goal="lab_entrance"/><Navigate goal="elevator"/></Sequence>'),
                 BASE) == ["wait"]
    assert rules(brief, base, xml('<Sequence><Navigate goal="lab_entrance"/><Wait seconds="3"/>'
                                  '<Navigate goal="elevator"/></Sequence>'), BASE) == []


def test_a_wait_with_a_time_limit_and_an_else_branch(base: ContractView) -> None:
    prompt = "Watch for a backpack for up to 20 seconds; if none turns up, drive to the kitchen."
    bare = cross_check(prompt, base, xml('<Navigate goal="kitchen_entrance"/>'), BASE)
    assert sorted(m.rule for m in bare.mismatches) == ["alternative", "duration", "object"]
    right = xml('<Fallback><WaitForDetection class="backpack" timeout="20"/><Navigate goal="kitchen_entrance"/></Fallback>')
    assert rules(prompt, base, right, BASE) == []
    # milliseconds of a BT.CPP Timeout count as the same duration
    timed = xml('<Fallback><Timeout msec="20000"><WaitForDetection class="backpack"/></Timeout>'
                '<Navigate goal="kitchen_entrance"/></Fallback>')
    assert rules(prompt, base, timed, BASE) == []


def test_a_condition_and_a_loop_must_appear(base: ContractView) -> None:
    until = "Sit tight until somebody walks by, then head to the staircase."
    assert rules(until, base, xml('<Navigate goal="staircase"/>'), BASE) == ["object", "condition"]
    assert rules(until, base, xml('<Sequence><WaitForDetection class="person"/><Navigate goal="staircase"/></Sequence>'),
                 BASE) == []
    loop = "Shuttle between the lab entrance and the elevator forever."
    shuttle = '<Sequence><Navigate goal="lab_entrance"/><Navigate goal="elevator"/></Sequence>'
    assert rules(loop, base, xml(shuttle), BASE) == ["loop"]
    assert rules(loop, base, xml(f'<Repeat num_cycles="-1">{shuttle}</Repeat>'), BASE) == []


def test_politeness_is_not_a_condition(base: ContractView) -> None:
    assert rules("Head to the elevator if you can, thanks!", base, xml('<Navigate goal="elevator"/>'), BASE) == []


def test_distances_and_angles(base: ContractView) -> None:
    prompt = "Creep forward two metres, then turn 90 degrees."
    assert rules(prompt, base, xml('<Sequence><MoveForward distance="1"/><Spin angle="1.57"/></Sequence>'), BASE) == [
        "distance"]
    assert rules(prompt, base, xml('<Sequence><MoveForward distance="2"/><Spin angle="1.57"/></Sequence>'), BASE) == []


# --- the robot's state --------------------------------------------------------------------------


def test_a_pick_with_a_full_gripper_needs_a_put_down_first(arm: ContractView) -> None:
    holding = world(held_object="bread0", held_category="bread")
    prompt = "Get hold of the soda in the fridge."
    report = cross_check(prompt, arm, tree(fetch("fridge", "soda")), holding)
    assert [m.rule for m in report.mismatches] == ["gripper"] and "bread0" in report.mismatches[0].message
    assert rules(prompt, arm, tree(seq(*deliver("table"), fetch("fridge", "soda"))), holding) == []
    assert rules(prompt, arm, tree(fetch("fridge", "soda")), world()) == []
    twice = tree(seq(fetch("fridge", "soda"), fetch("pantry", "bread")))
    assert "gripper" in rules("Get the soda from the fridge and the bread from the pantry.", arm, twice, world())


def test_closed_furniture_is_opened_before_the_tree_reaches_into_it(arm: ContractView) -> None:
    shut = world(closed_locations=["fridge"], open_locations=["bin", "desk", "dumpster", "pantry", "table"])
    prompt = "Get hold of the soda in the fridge."
    assert rules(prompt, arm, tree(fetch("fridge", "soda")), shut) == ["closed"]
    opened = tree(seq(act("navigate", target_location="fridge"), act("open"), act("detect", object="soda"),
                      act("pick", object="soda")))
    assert rules(prompt, arm, opened, shut) == []


# --- what could not be read ----------------------------------------------------------------------


def test_a_prompt_nothing_grounds_in_is_not_cross_checked(arm: ContractView) -> None:
    report = cross_check("Do the usual, you know what I mean.", arm, tree(fetch("pantry", "bread")), world())
    assert not report.cross_checked and report.ok
    assert any("not cross-checked" in line for line in report.lines())


def test_a_number_the_reader_cannot_place_is_said_back(arm: ContractView) -> None:
    report = cross_check("Take the bread to the table 7.", arm, tree(seq(fetch("pantry", "bread"), *deliver("table"))),
                         world())
    assert report.cross_checked and report.ok and report.unread == ["7"]
    assert report.lines() == ["not cross-checked: '7'"]


def test_json_with_bt_cpp_names_reads_as_the_xml_does(base: ContractView) -> None:
    prompt = "Drive to the lab entrance and wait 5 seconds."
    as_json = {"root": {"type": "Sequence", "children": [
        {"type": "action", "action": "Navigate", "params": {"goal": "lab_entrance"}},
        {"type": "action", "action": "Wait", "params": {"seconds": 5}}]}}
    assert rules(prompt, base, as_json, BASE) == []
    assert rules(prompt, base, {"root": as_json["root"]["children"][0]}, BASE) == ["duration"]


def test_every_word_of_the_english_table_is_a_string() -> None:
    """YAML reads a bare on/off/yes/no as a bool: every phrase of intent.yaml must stay a string."""
    from console.agent.intent import english

    for key, value in english().items():
        for item in value if isinstance(value, list) else list(value):
            assert isinstance(item, str), (key, item)


# --- what the command does with the things it names -----------------------------------------


def test_a_thing_put_somewhere_is_put_down_there(arm: ContractView) -> None:
    prompt = "Fetch the snacks and stick them on the desk."
    carried = tree(seq(fetch("pantry", "snacks"), act("navigate", target_location="desk")))
    report = cross_check(prompt, arm, carried, world())
    assert [m.rule for m in report.mismatches] == ["put"] and "never puts anything down" in report.mismatches[0].message
    assert rules(prompt, arm, tree(seq(fetch("pantry", "snacks"), *deliver("desk"))), world()) == []
    # the thing put there must be the one named: here the bread lands on the desk and the snacks elsewhere
    swapped = tree(seq(fetch("pantry", "bread"), *deliver("desk"), fetch("pantry", "snacks"), *deliver("table")))
    assert "put" in rules("Move the snacks to the desk and the bread to the table.", arm, swapped, world())


def test_carrying_to_a_room_keeps_it_in_the_gripper(arm: ContractView) -> None:
    assert rules("Carry the butter into the closet.", arm,
                 tree(seq(fetch("fridge", "butter"), act("navigate", target_location="closet"))), world()) == []


def test_brought_to_the_operator_means_handed_over_not_put_down(arm: ContractView) -> None:
    prompt = "I'm over in the closet, could you bring me the butter?"
    dropped = tree(seq(fetch("fridge", "butter"), act("navigate", target_location="closet"), act("place")))
    assert rules(prompt, arm, dropped, world()) == ["put"]
    assert rules(prompt, arm, tree(seq(fetch("fridge", "butter"), act("navigate", target_location="closet"))),
                 world()) == []


def test_a_thing_to_fetch_is_picked_up_not_only_looked_at(arm: ContractView) -> None:
    prompt = "Grab me the snacks from the pantry."
    looked = tree(seq(act("navigate", target_location="pantry"), act("detect", object="snacks")))
    assert rules(prompt, arm, looked, world()) == ["object"]
    assert rules("Have a look in the pantry for the snacks.", arm, looked, world()) == []


def test_the_same_place_is_the_place_named_before(arm: ContractView) -> None:
    prompt = "Leave the soda on the desk, then put the butter in the same spot."
    elsewhere = tree(seq(fetch("fridge", "soda"), *deliver("desk"), fetch("fridge", "butter"), *deliver("table")))
    assert rules(prompt, arm, elsewhere, world()) == ["put"]
    same = tree(seq(fetch("fridge", "soda"), *deliver("desk"), fetch("fridge", "butter"), *deliver("desk")))
    assert rules(prompt, arm, same, world()) == []


def test_there_and_back_comes_back(base: ContractView) -> None:
    assert rules("Run out to the staircase and back.", base, xml('<Navigate goal="staircase"/>'), BASE) == ["place"]
    assert rules("Run out to the staircase and back.", base,
                 xml('<Sequence><Navigate goal="staircase"/><Navigate goal="nrg_entrance"/></Sequence>'), BASE) == []


def test_each_time_means_again_and_again(base: ContractView) -> None:
    prompt = "Stand at the lab entrance; each time somebody passes, face them."
    once = '<Sequence><Navigate goal="lab_entrance"/><WaitForDetection class="person"/><HeadingController class="person"/></Sequence>'
    assert rules(prompt, base, xml(once), BASE) == ["loop"]
    again = ('<Sequence><Navigate goal="lab_entrance"/><Repeat num_cycles="-1"><Sequence><WaitForDetection class="person"/>'
             '<HeadingController class="person"/></Sequence></Repeat></Sequence>')
    assert rules(prompt, base, xml(again), BASE) == []


def test_no_need_to_go_is_neither_required_nor_forbidden(base: ContractView) -> None:
    prompt = "Drive to the elevator; no need to stop at the vending machine."
    assert rules(prompt, base, xml('<Navigate goal="elevator"/>'), BASE) == []
    assert rules(prompt, base, xml('<Sequence><Navigate goal="vending_machine"/><Navigate goal="elevator"/></Sequence>'),
                 BASE) == []


def test_leave_out_and_a_local_do_not(base: ContractView) -> None:
    tour = "Visit the staircase, the lab and the elevator, but leave out the lab."
    assert rules(tour, base, xml('<Sequence><Navigate goal="staircase"/><Navigate goal="lab_entrance"/>'
                                 '<Navigate goal="elevator"/></Sequence>'), BASE) == ["excluded_place"]
    scan = "Turn on the spot (do not drive anywhere) until a chair shows up, then roll over to the elevator."
    right = xml('<Sequence><ReactiveFallback><CheckDetection class="chair"/><Spin direction="left"/></ReactiveFallback>'
                '<Navigate goal="elevator"/></Sequence>')
    assert rules(scan, base, right, BASE) == []


def test_names_said_before_a_reference_by_position_are_not_required(arm: ContractView) -> None:
    prompt = "Three places: the desk, the charger and the table. Put the bread on the second of them."
    report = cross_check(prompt, arm, tree(seq(fetch("pantry", "bread"), *deliver("charger"))), world())
    assert report.ok and report.cross_checked and "the second of them" in report.unread


def test_a_correction_voids_the_place_it_takes_back(arm: ContractView) -> None:
    prompt = "Put the soda in the pantry... no, in the fridge."
    assert rules(prompt, arm, tree(seq(fetch("table", "soda"), *deliver("fridge"))), world()) == []
    assert rules(prompt, arm, tree(seq(fetch("table", "soda"), *deliver("pantry"))), world()) != []


def test_each_thing_goes_where_its_own_phrase_says(arm: ContractView) -> None:
    prompt = "Bring the soda to the table and the butter to the desk."
    right = tree(seq(fetch("fridge", "soda"), *deliver("table"), fetch("fridge", "butter"), *deliver("desk")))
    assert rules(prompt, arm, right, world()) == []
    swapped = tree(seq(fetch("fridge", "soda"), *deliver("desk"), fetch("fridge", "butter"), *deliver("table")))
    assert rules(prompt, arm, swapped, world()) != []


def test_even_if_is_a_concession_not_a_condition(base: ContractView) -> None:
    prompt = "Drive to the elevator and keep going even if somebody is around."
    assert "condition" not in rules(prompt, base, xml('<Navigate goal="elevator"/>'), {"robot_location": "nrg_entrance"})
    assert "condition" in rules("Drive to the elevator if somebody is around.", base,
                                xml('<Navigate goal="elevator"/>'), {"robot_location": "nrg_entrance"})


def test_a_room_in_front_of_a_place_is_which_place_not_a_second_exclusion(arm: ContractView) -> None:
    prompt = "Take the rubbish from my desk, but not to the office bin; use the dumpster."
    fine = tree(seq(fetch("desk", "waste"), *deliver("dumpster")))
    assert rules(prompt, arm, fine, world()) == []
    assert "excluded_place" in rules(prompt, arm, tree(seq(fetch("desk", "waste"), *deliver("bin"))), world())


def test_not_a_place_right_after_a_put_is_where_not_to_put_it(arm: ContractView) -> None:
    prompt = "Put the soda on the desk. Not the table."
    searched_on_the_table = tree(seq(sel(fetch("fridge", "soda"), fetch("table", "soda")), *deliver("desk")))
    assert rules(prompt, arm, searched_on_the_table, world()) == []
    assert rules(prompt, arm, tree(seq(fetch("fridge", "soda"), *deliver("table"))), world()) != []
