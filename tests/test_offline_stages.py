"""The offline pipeline stage by stage, on sentences of our own that are in no suite.

normalize (noise, contractions, typos) -> segment (clauses) -> the clause parser's triage of what it
cannot read (chatter, remarks, refusals that quote the words) -> planning constructs (terse notes,
lists and ordinals, swaps, retries, corrections, exclusions, the robot's own state). Every tree is
validated by the real gate and run on the real PyRoboSim world.
"""

from __future__ import annotations

from typing import Any

import pytest

from console.agent.offline import OfflineSynthesizer
from console.agent.offline.normalize import Normalizer
from console.agent.offline.segment import split
from robot.backends.pyrobosim import PyRoboSimBackend
from robot.contract import Contract
from robot.gate import Gate
from robot.world import WorldVariant, WorldVocabulary
from tests.test_offline_synth import TaskRunner, make_view, walk


@pytest.fixture(scope="module")
def synth(contract: Contract, vocabulary: WorldVocabulary) -> OfflineSynthesizer:
    return OfflineSynthesizer(make_view(contract, vocabulary, True))


@pytest.fixture(scope="module")
def runner(shared_backend: PyRoboSimBackend, gate: Gate, vocabulary: WorldVocabulary) -> TaskRunner:
    return TaskRunner(shared_backend, gate, vocabulary)


def world_of(backend: PyRoboSimBackend, variant: dict[str, Any]) -> dict[str, Any]:
    """The robot's state for a variant, as get_world_state sends it."""
    backend.reset(WorldVariant(**variant))
    return backend.world_state().model_dump()


def run(synth: OfflineSynthesizer, runner: TaskRunner, prompt: str, success: dict[str, Any],
        variant: dict[str, Any] | None = None) -> Any:
    world = world_of(runner.backend, variant or {})
    result = synth.synthesize(prompt, world=world)
    task = {"id": "own", "task_prompt": prompt, "world": variant or {}, "success": success}
    valid, ok, why = runner.score(task, result)
    assert valid and ok, f"{prompt!r}: {why} (notes: {result.notes})"
    return result


def refused(synth: OfflineSynthesizer, prompt: str, quoting: str = "") -> str:
    result = synth.synthesize(prompt)
    assert result.tree is None and result.refusal, f"{prompt!r} made a tree: {result.tree}"
    assert quoting in result.refusal, result.refusal
    return result.refusal


# ---------------------------------------------------------------------------- 1. normalize


@pytest.fixture(scope="module")
def normalizer() -> Normalizer:
    return Normalizer({"butter", "fridge", "pantry", "dining", "table", "take", "put", "soda", "desk"},
                      {"the", "to", "can", "you", "and", "please"})


@pytest.mark.parametrize("text, tokens", [
    ("Pls take the buttr to the desk!!! 🙏", ["please", "take", "the", "butter", "to", "the", "desk", "!"]),
    ("The soda's still in the fridge; it's cold", ["the", "soda", "is", "still", "in", "the", "fridge", ";", "it", "is", "cold"]),
    ("my brother's desk", ["my", "brother", "desk"]),
    ("they're not here — don't wait", ["they", "are", "not", "here", "-", "do", "not", "wait"]),
    ("butter → dinning table", ["butter", "->", "dining", "table"]),
])
def test_normalize_cleans_noise_and_contractions(normalizer: Normalizer, text: str, tokens: list[str]) -> None:
    assert normalizer.normalize(text).tokens == tokens


def test_typos_are_read_only_as_contract_words_and_said_back(normalizer: Normalizer) -> None:
    result = normalizer.normalize("tkae the sdoa from the frige")
    assert result.tokens == ["take", "the", "soda", "from", "the", "fridge"]
    assert result.notes == ["read 'tkae' as 'take'", "read 'sdoa' as 'soda'", "read 'frige' as 'fridge'"]
    # English words stay themselves even one edit from a contract word
    assert normalizer.normalize("the stale bread tastes fine").tokens == ["the", "stale", "bread", "tastes", "fine"]


# ---------------------------------------------------------------------------- 2. segment


def test_segment_cuts_at_connectives_and_keeps_noun_lists(normalizer: Normalizer) -> None:
    verbs = {"take", "put", "grab", "go"}
    tokens = normalizer.normalize("Grab the soda and the butter first, then go to the desk (thanks); "
                                  "otherwise put it next to the table").tokens
    clauses = split(tokens, lambda t, i: t[i] in verbs)
    assert [(c.text, sorted(c.markers), c.aside) for c in clauses] == [
        ("grab the soda and the butter", ["first"], False),
        ("go to the desk", ["then"], False),
        ("thanks", [], True),
        ("put it next to the table", ["otherwise"], False),
    ]


# ---------------------------------------------------------------------------- 3. triage


def test_chatter_is_dropped_with_a_note_and_the_errand_runs(synth, runner) -> None:
    result = run(synth, runner, "Morning! Lovely weather today. Could you carry the butter over to the desk?",
                 {"must_place_category_at": {"category": "butter", "location": "desk"}})
    assert any("ignored 'morning" in note or "lovely weather" in note for note in result.notes), result.notes


def test_a_remark_about_named_things_is_context(synth, runner) -> None:
    result = run(synth, runner, "My flatmate swears the soda tastes better warm. Put the soda on the desk.",
                 {"must_place_category_at": {"category": "soda", "location": "desk"}})
    assert any("as a remark" in note for note in result.notes), result.notes


def test_a_meaningful_fragment_nobody_can_read_is_refused_with_its_words(synth) -> None:
    refused(synth, "Put the soda on the desk and polish the mirror.", quoting="polish")


# ---------------------------------------------------------------------------- 4. constructs


def test_terse_note_without_a_verb(synth, runner) -> None:
    run(synth, runner, "the waste from the desk -> the dumpster please",
        {"must_place_category_at": {"category": "waste", "location": "dumpster"}})


def test_an_ordinal_picks_from_the_list_just_given(synth, runner) -> None:
    run(synth, runner, "I'll want the butter and the bread later. Leave the second one on the desk.",
        {"must_place_category_at": {"category": "bread", "location": "desk"}})


def test_swap_with_both_places_said(synth, runner) -> None:
    run(synth, runner, "The soda is on the desk. Swap it with the snacks in the pantry.",
        {"must_place_category_at": [{"category": "soda", "location": "pantry"}, {"category": "snacks", "location": "desk"}]},
        variant={"move": {"soda": "desk_desktop"}})


def test_swap_without_places_is_refused_with_the_reason(synth) -> None:
    refused(synth, "Exchange the butter and the bread.", quoting="where")


def test_retry_wraps_the_step_the_operator_named(synth, runner) -> None:
    result = run(synth, runner, "Bring the bread to the desk; if the pick fails, have another go (up to 4 tries).",
                 {"must_place_category_at": {"category": "bread", "location": "desk"}}, variant={"fail": {"pick": 2}})
    retries = [n for n in walk(result.tree["root"]) if n.get("decorator") == "retry"]
    assert retries and all(n["num_failures"] == 4 and n["child"]["action"] == "pick" for n in retries)


def test_a_correction_changes_where_to_put_it(synth, runner) -> None:
    run(synth, runner, "Put the bread in the kitchen - no, not in the pantry, in the fridge.",
        {"must_place_category_at": {"category": "bread", "location": "fridge"}})


def test_leave_it_alone_forbids_that_thing_only(synth, runner) -> None:
    result = run(synth, runner, "Leave the bread alone and take the butter to the table.",
                 {"must_place_category_at": {"category": "butter", "location": "table"}})
    assert "bread" not in str(result.tree)


def test_closed_furniture_from_the_robot_state_is_opened_before_the_pick(synth, runner) -> None:
    result = run(synth, runner, "Move the soda from the table into the pantry.",
                 {"must_place_category_at": {"category": "soda", "location": "pantry"}},
                 variant={"close": ["pantry"], "move": {"soda": "table_tabletop"}})
    actions = [n["action"] for n in walk(result.tree["root"]) if n.get("type") == "action"]
    assert actions.index("open") < actions.index("pick")


def test_where_you_started_is_the_robots_own_place(synth, runner) -> None:
    start = world_of(runner.backend, {})["robot_room"]
    run(synth, runner, "Drop the snacks off at the desk, then head back to where you started.",
        {"must_place_category_at": {"category": "snacks", "location": "desk"}, "robot_at": start})


@pytest.mark.parametrize("prompt, quoting", [
    ("Put the bread back next to the butter.", "butter"),
    ("Leave the soda on the desk in the kitchen.", "office"),
])
def test_what_the_tree_could_only_guess_is_refused(synth, prompt: str, quoting: str) -> None:
    refused(synth, prompt, quoting=quoting)


def test_put_it_back_where_it_was_is_the_first_place_it_was_taken_from(synth, runner) -> None:
    result = run(synth, runner, "Fetch the bread from the pantry and put it on the desk for a moment. "
                                "Then put it back where it was.",
                 {"must_place_category_at": {"category": "bread", "location": "pantry"}})
    places = [n["params"].get("target_location") for n in walk(result.tree["root"]) if n.get("action") == "navigate"]
    assert places[-1] == "pantry" and "desk" in places


def test_a_time_limit_bounds_the_whole_task(synth, runner) -> None:
    result = run(synth, runner, "Get the snacks onto the desk in under 3 minutes.",
                 {"must_place_category_at": {"category": "snacks", "location": "desk"}})
    root = result.tree["root"]
    assert root["decorator"] == "timeout" and root["duration"] == 180


def test_a_heading_and_its_body_read_as_one(synth, runner) -> None:
    run(synth, runner, "snacks: pantry -> desk", {"must_place_category_at": {"category": "snacks", "location": "desk"}})
    run(synth, runner, "These go on the desk: the soda and the bread.",
        {"must_place_category_at": [{"category": "soda", "location": "desk"}, {"category": "bread", "location": "desk"}]})


def test_unnamed_objects_are_tried_category_by_category(synth, runner) -> None:
    result = run(synth, runner, "Grab any one thing from the fridge, not the soda, and leave it on the desk.",
                 {"must_place_category_at": {"category": "butter", "location": "desk"}})
    detects = {n["params"].get("object") for n in walk(result.tree["root"]) if n.get("action") == "detect"}
    assert "soda" not in detects and "butter" in detects
    run(synth, runner, "Carry everything in the fridge over to the desk.",
        {"must_place_category_at": [{"category": "butter", "location": "desk"}, {"category": "soda", "location": "desk"}]})
    refused(synth, "Bring me everything.", quoting="everything")


def test_scratch_takes_a_thing_out_of_what_was_said_before(synth, runner) -> None:
    result = run(synth, runner, "Put the bread, the snacks and the butter on the desk. Hmm, scratch the bread.",
                 {"must_place_category_at": [{"category": "snacks", "location": "desk"}, {"category": "butter", "location": "desk"}]})
    assert "bread" not in str(result.tree)


def test_them_after_a_statement_about_two_things_is_both(synth, runner) -> None:
    run(synth, runner, "The snacks and the bread are both in the pantry. Bring them over to the desk.",
        {"must_place_category_at": [{"category": "snacks", "location": "desk"}, {"category": "bread", "location": "desk"}]})


@pytest.mark.parametrize("prompt, success", [
    ("Lay the soda on the desk, then do the same with the butter.",
     {"must_place_category_at": [{"category": "soda", "location": "desk"}, {"category": "butter", "location": "desk"}]}),
    ("The pantry holds bread and snacks. Put the bread on the desk and bring the other one to the table.",
     {"must_place_category_at": [{"category": "bread", "location": "desk"}, {"category": "snacks", "location": "table"}]}),
    ("Clear out the fridge onto the desk.",
     {"must_place_category_at": [{"category": "butter", "location": "desk"}, {"category": "soda", "location": "desk"}]}),
    ("Two jobs: (1) bread onto the desk, (2) soda onto the table.",
     {"must_place_category_at": [{"category": "bread", "location": "desk"}, {"category": "soda", "location": "table"}]}),
])
def test_references_to_what_was_said(synth, runner, prompt: str, success: dict[str, Any]) -> None:
    run(synth, runner, prompt, success)


def test_a_door_someone_shut_is_opened(synth, runner) -> None:
    result = run(synth, runner, "Someone locked the fridge. Get the butter out and onto the desk.",
                 {"must_place_category_at": {"category": "butter", "location": "desk"}}, variant={"close": ["fridge"]})
    assert any(n.get("action") == "open" for n in walk(result.tree["root"]))


def test_forget_it_in_a_fallback_gives_up_and_drops_nothing(synth) -> None:
    result = synth.synthesize("Bring the soda to the table; if you can't, forget it and go to the charger.")
    assert result.tree is not None and "soda" in str(result.tree), result.refusal


def test_the_same_spot_is_the_place_just_named(synth, runner) -> None:
    run(synth, runner, "Set the butter down on the desk, then bring the bread along too, same spot.",
        {"must_place_category_at": [{"category": "butter", "location": "desk"}, {"category": "bread", "location": "desk"}]})


def test_an_alternative_belief_adds_a_place_to_search(synth, runner) -> None:
    run(synth, runner, "Maybe I left the butter on the desk, or it's still in the fridge. Bring it to the table.",
        {"must_place_category_at": {"category": "butter", "location": "table"}})


def test_first_moves_its_whole_group_and_charging_is_going_to_the_dock(synth, runner) -> None:
    result = run(synth, runner, "Go charge, but first stop by the pantry and grab the bread to take along.",
                 {"must_hold_category": "bread", "robot_at": "charger"})
    places = [n["params"].get("target_location") for n in walk(result.tree["root"]) if n.get("action") == "navigate"]
    assert places[-1] == "charger"


# ---------------------------------------------------------------------------- the robot's world state as a hint


def test_a_place_named_through_an_object_is_where_the_robot_last_saw_it(synth, runner) -> None:
    result = run(synth, runner, "Leave the snacks wherever the soda is kept these days.",
                 {"must_place_category_at": {"category": "snacks", "location": "desk"}}, variant={"move": {"soda": "desk_desktop"}})
    assert any("last saw the soda at desk" in n for n in result.notes), result.notes
    run(synth, runner, "Set the bread down next to the butter.",
        {"must_place_category_at": {"category": "bread", "location": "table"}}, variant={"move": {"butter": "table_tabletop"}})


def test_a_swap_without_places_uses_where_each_was_last_seen(synth, runner) -> None:
    run(synth, runner, "Swap the butter and the bread around.",
        {"must_place_category_at": [{"category": "butter", "location": "pantry"}, {"category": "bread", "location": "fridge"}]})


def test_a_search_left_open_looks_first_where_the_object_was_seen(synth, runner) -> None:
    result = run(synth, runner, "Fetch me the butter and put it on the desk.",
                 {"must_place_category_at": {"category": "butter", "location": "desk"}},
                 variant={"move": {"butter": "table_tabletop"}})
    assert any("searches table," in n and "table first" in n for n in result.notes), result.notes


@pytest.mark.parametrize("prompt", [
    "Everything on the dining table belongs in the pantry.",
    "Whatever is sitting on the dining table needs to go in the pantry.",
])
def test_where_a_bulk_of_things_should_end_up_is_an_order_to_move_each(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_place_category_at": [{"category": "soda", "location": "pantry"},
                                                           {"category": "butter", "location": "pantry"}]},
        variant={"move": {"soda": "table_tabletop", "butter": "table_tabletop"}})


def test_an_apposition_says_where_the_things_are(synth, runner) -> None:
    run(synth, runner, "Both bits of rubbish, the one on the desk and the one in the bin, have to go in the dumpster.",
        {"must_place_category_at": {"category": "waste", "location": "dumpster", "count": 2}})


def test_a_place_in_the_wrong_room_is_the_one_of_its_kind_there(synth, runner) -> None:
    result = run(synth, runner, "The soda has gone flat. Toss it in the bin in the trash room.",
                 {"must_place_category_at": {"category": "soda", "location": "dumpster"}})
    assert any("as dumpster" in n for n in result.notes), result.notes


# ---------------------------------------------------------------------------- conditions


@pytest.mark.parametrize("variant, success", [
    ({"remove": ["snacks"]}, {"must_place_category_at": {"category": "bread", "location": "desk"}}),
    ({}, {"must_place_category_at": {"category": "snacks", "location": "pantry"}, "not_holding": True}),
])
def test_a_condition_on_a_missing_thing_gates_what_follows(synth, runner, variant, success) -> None:
    result = run(synth, runner, "If the snacks are missing, bring the bread to the desk.", success, variant=variant)
    picks = [n["params"].get("object") for n in walk(result.tree["root"]) if n.get("action") == "detect"]
    assert "snacks" in picks, result.tree


@pytest.mark.parametrize("prompt", [
    "Any soda in the fridge? If yes -> table with it. If no -> over to the charger.",
    "Should the fridge have a soda, bring it to the table. Should it be empty, wait at the charger.",
    "Soda check: should the fridge have one, bring it to the table; should it be empty, park yourself at the charger.",
])
def test_conditions_written_with_arrows_or_inversion(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_place_category_at": {"category": "soda", "location": "table"}})
    run(synth, runner, prompt, {"robot_at": "charger", "not_holding": True}, variant={"remove": ["soda"]})


@pytest.mark.parametrize("prompt", [
    "Drop the bread off in the office. No wait, take it to the dining table.",
    "Take the bread to the office desk - sorry, I mean to the dining table.",
    "Put the bread on the desk, or rather on the table.",
])
def test_a_correction_replaces_the_order_before_it(synth, runner, prompt: str) -> None:
    result = run(synth, runner, prompt, {"must_place_category_at": {"category": "bread", "location": "table"}})
    assert any("as a correction of" in n for n in result.notes), result.notes


def test_a_failed_search_the_command_opens_with_is_the_condition_not_a_prohibition(synth, runner) -> None:
    prompt = "If you can't find the butter in the fridge, bring the snacks to the desk instead."
    result = run(synth, runner, prompt, {"must_place_category_at": {"category": "snacks", "location": "desk"}},
                 variant={"remove": ["butter"]})
    assert not any("will not go to fridge" in n for n in result.notes), result.notes
    run(synth, runner, prompt, {"must_place_category_at": {"category": "snacks", "location": "pantry"}})


def test_giving_up_ends_the_trying(synth, runner) -> None:
    run(synth, runner, "Look for the soda in the pantry; if it's not there, give up and head to the charger.",
        {"robot_at": "charger"})


def test_a_condition_the_robot_cannot_check_is_refused_not_dropped(synth) -> None:
    refused(synth, "Bring the butter to the desk, but only if the desk is tidy.", quoting="the desk is tidy")


def test_attempts_counted_on_the_step_itself(synth, runner) -> None:
    result = run(synth, runner, "Try to grab the bread from the pantry up to four times, then leave it on the desk.",
                 {"must_place_category_at": {"category": "bread", "location": "desk"}}, variant={"fail": {"pick": 3}})
    assert "the robot tries each pick up to 4 times" in result.notes
    result = run(synth, runner, "Pick up the snacks. Keep trying if it doesn't work at first. Then put them on the table.",
                 {"must_place_category_at": {"category": "snacks", "location": "table"}}, variant={"fail": {"pick": 2}})
    assert any("up to 5 times" in n for n in result.notes), result.notes


def test_do_the_same_in_the_next_sentence(synth, runner) -> None:
    run(synth, runner, "Leave the bread on the desk. Then do the same with the snacks.",
        {"must_place_category_at": [{"category": "bread", "location": "desk"}, {"category": "snacks", "location": "desk"}]})


def test_a_bare_thing_then_a_bare_place_is_where_it_goes(synth, runner) -> None:
    result = run(synth, runner, "Um, so, the snacks. Desk, please.",
                 {"must_place_category_at": {"category": "snacks", "location": "desk"}})
    assert any("where to take the snacks" in n for n in result.notes), result.notes


def test_an_obligation_says_where_a_thing_should_end_up(synth, runner) -> None:
    run(synth, runner, "The snacks have to be on the dining table before lunch.",
        {"must_place_category_at": {"category": "snacks", "location": "table"}})


def test_bring_whichever_you_get_delivers_the_alternative_in_hand(synth, runner) -> None:
    prompt = "Fetch the bread from the pantry; if there's none, the snacks will do. Take whichever you get to the desk."
    run(synth, runner, prompt, {"must_place_category_at": {"category": "bread", "location": "desk"}})
    run(synth, runner, prompt, {"must_place_category_at": {"category": "snacks", "location": "desk"}}, variant={"remove": ["bread"]})


def test_two_things_for_the_operator_at_a_surface_are_put_down_there_one_by_one(synth, runner) -> None:
    run(synth, runner, "I'm sitting at the desk: bring me the bread and a soda.",
        {"must_place_category_at": {"category": "bread", "location": "desk"}, "must_hold_category": "soda"})


def test_a_room_ruled_out_takes_its_furniture_out_of_every_search(synth, runner) -> None:
    result = run(synth, runner, "Bring the butter to the desk without going through the kitchen.",
                 {"must_place_category_at": {"category": "butter", "location": "desk"}}, variant={"move": {"butter": "table_tabletop"}})
    searched = [n["params"].get("target_location") for n in walk(result.tree["root"]) if n.get("action") == "navigate"]
    assert not {"fridge", "pantry", "kitchen"} & set(searched), searched
    refused(synth, "Get the bread from the pantry to the table, but stay away from the pantry.", quoting="pantry")


def test_not_from_one_place_then_another_narrows_the_search(synth, runner) -> None:
    result = run(synth, runner, "Fetch the soda, but not from the fridge; try the desk.",
                 {"must_hold_category": "soda"}, variant={"move": {"soda": "desk_desktop"}})
    searched = [n["params"].get("target_location") for n in walk(result.tree["root"]) if n.get("action") == "navigate"]
    assert "fridge" not in searched, searched


def test_a_state_to_make_sure_of_is_the_order_that_makes_it(synth, runner) -> None:
    result = run(synth, runner, "Take the snacks to the table and make sure the pantry is shut at the end.",
                 {"must_place_category_at": {"category": "snacks", "location": "table"}})
    assert [n for n in walk(result.tree["root"]) if n.get("action") == "close"], result.tree


@pytest.mark.parametrize("prompt", [
    "move the waste on the desk over to the dumpster",
    "can robot take trash from desk to dumpster? thank youuuu",
    "get the waste off the desk. put dumpster.",
])
def test_terse_and_plain_errands_keep_their_source(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_place_category_at": [{"category": "waste", "location": "dumpster"},
                                                           {"category": "waste", "location": "bin"}]})


def test_a_hedged_second_belief_is_one_more_place_to_look(synth, runner) -> None:
    run(synth, runner, "The snacks are in the pantry, or maybe I put them on the desk. Bring them to the table.",
        {"must_place_category_at": {"category": "snacks", "location": "table"}}, variant={"move": {"snacks": "desk_desktop"}})


def test_a_place_ruled_out_for_putting_down_is_not_visited_at_all(synth) -> None:
    result = synth.synthesize("Leave the bread somewhere in the office, anywhere but the bin.")
    places = [n["params"].get("target_location") for n in walk(result.tree["root"]) if n.get("action") == "navigate"]
    assert "bin" not in places and "desk" in places, places


def test_a_purpose_after_a_trip_is_the_next_step(synth, runner) -> None:
    run(synth, runner, "Head over to the desk to pick up the waste, then drop it in the dumpster.",
        {"must_place_category_at": {"category": "waste", "location": "dumpster"}})


@pytest.mark.parametrize("prompt", [
    "Take the soda to the desk, but keep out of the dining room.",
    "take the soda to the desk and avoid the dining room pls",
])
def test_keeping_out_of_a_place_rules_it_out(synth, runner, prompt: str) -> None:
    result = run(synth, runner, prompt, {"must_place_category_at": {"category": "soda", "location": "desk"}})
    searched = [n["params"].get("target_location") for n in walk(result.tree["root"]) if n.get("action") == "navigate"]
    assert "table" not in searched and "dining" not in searched, searched


def test_a_route_note_and_texting_shorthand(synth, runner) -> None:
    run(synth, runner, "fridge -> butter -> desk", {"must_place_category_at": {"category": "butter", "location": "desk"}})
    run(synth, runner, "pls grab whatever's in the fridge n take it 2 the table",
        {"must_place_category_at": [{"category": "butter", "location": "table"}, {"category": "soda", "location": "table"}]})


@pytest.mark.parametrize("prompt, place", [
    ("Grab the bread. Wait, no, grab the snacks instead. Take them to the desk.", "desk"),
    ("Put the snacks on the table... no, on the desk.", "desk"),
])
def test_an_interjected_no_takes_back_what_was_just_said(synth, runner, prompt: str, place: str) -> None:
    result = run(synth, runner, prompt, {"must_place_category_at": {"category": "snacks", "location": place}})
    assert not any("will not go" in n for n in result.notes), result.notes
    assert "bread" not in [n["params"].get("object") for n in walk(result.tree["root"]) if n.get("action") == "pick"]


def test_the_order_to_take_things_in(synth, runner) -> None:
    result = run(synth, runner, "Put the bread and the butter on the desk, the butter first.",
                 {"must_place_category_at": [{"category": "bread", "location": "desk"}, {"category": "butter", "location": "desk"}]})
    picks = [n["params"].get("object") for n in walk(result.tree["root"]) if n.get("action") == "pick"]
    assert list(dict.fromkeys(picks)) == ["butter", "bread"], picks


def test_terse_alternatives_then_a_delivery(synth, runner) -> None:
    prompt = "get butter. if no butter, get bread. deliver to table."
    run(synth, runner, prompt, {"must_place_category_at": {"category": "butter", "location": "table"}})
    run(synth, runner, prompt, {"must_place_category_at": {"category": "bread", "location": "table"}}, variant={"remove": ["butter"]})


@pytest.mark.parametrize("variant, success", [
    ({}, {"must_place_category_at": {"category": "bread", "location": "desk"}}),
    ({"move": {"bread": "table_tabletop"}}, {"must_place_category_at": {"category": "bread", "location": "table"}}),
])
def test_a_condition_after_its_clause_gates_it(synth, runner, variant, success) -> None:
    run(synth, runner, "Put the bread on the desk, but only if you find it in the pantry.", success, variant=variant)


def test_a_thing_in_one_place_put_into_another(synth, runner) -> None:
    result = run(synth, runner, "Put the waste that's in the bin into the dumpster.",
                 {"must_place_category_at": [{"category": "waste", "location": "dumpster"}, {"category": "waste", "location": "desk"}]})
    assert result.tree is not None


def test_the_substitute_goes_where_the_first_choice_would_have(synth, runner) -> None:
    run(synth, runner, "I'm at the desk. Bring me the butter, and if there's none, the snacks.",
        {"must_hold_category": "snacks", "robot_at": "desk"}, variant={"remove": ["butter"]})


def test_a_condition_on_an_unnamed_something_is_refused(synth) -> None:
    refused(synth, "Bring the soda to the desk unless there's something on it already.", quoting="something")


def test_a_number_of_a_category_is_that_many_objects(synth, runner) -> None:
    run(synth, runner, "Take two bits of rubbish out to the dumpster.",
        {"must_place_category_at": {"category": "waste", "location": "dumpster", "count": 2}})
    refused(synth, "Bring four sodas to the desk.", quoting="4 soda")


def test_all_of_a_kind_but_the_one_somewhere(synth, runner) -> None:
    run(synth, runner, "Put all the rubbish in the dumpster, but not the one in the bin.",
        {"must_place_category_at": [{"category": "waste", "location": "dumpster"}, {"category": "waste", "location": "bin"}]})


def test_a_place_not_to_put_it_leaves_putting_it_elsewhere(synth, runner) -> None:
    run(synth, runner, "Take the snacks to the desk, and don't put them on the table.",
        {"must_place_category_at": {"category": "snacks", "location": "desk"}, "not_holding": True})


def test_nothing_from_a_place_means_searching_elsewhere(synth, runner) -> None:
    run(synth, runner, "Don't take anything out of the fridge. Bring the soda to the desk.",
        {"must_place_category_at": {"category": "soda", "location": "desk"}}, variant={"move": {"soda": "table_tabletop"}})


def test_every_room_and_every_spot_in_a_room(synth, runner) -> None:
    result = run(synth, runner, "Go through all the rooms, then park at the charger.", {"robot_at": "charger"})
    places = [n["params"].get("target_location") for n in walk(result.tree["root"]) if n.get("action") == "navigate"]
    assert set(places) >= {"closet", "dining", "kitchen", "office", "trash"}, places
    result = run(synth, runner, "Look at every spot in the kitchen.", {"robot_at": "pantry"})
    places = [n["params"].get("target_location") for n in walk(result.tree["root"]) if n.get("action") == "navigate"]
    assert places == ["fridge", "pantry"], places


def test_numbered_steps(synth, runner) -> None:
    run(synth, runner, "First, put the soda on the table. Second, take the bread to the desk. Third, go charge.",
        {"must_place_category_at": [{"category": "soda", "location": "table"}, {"category": "bread", "location": "desk"}],
         "robot_at": "charger"})


def test_beside_a_thing_the_command_has_moved_is_where_it_now_is(synth, runner) -> None:
    result = run(synth, runner, "Put the butter on the desk, then bring the bread and set it down beside the butter.",
                 {"must_place_category_at": [{"category": "butter", "location": "desk"}, {"category": "bread", "location": "desk"}]})
    assert any("will be at desk" in n for n in result.notes), result.notes


def test_put_it_back_after_moving_it_is_where_it_came_from(synth, runner) -> None:
    run(synth, runner, "Take the snacks over to the table, then put them back.",
        {"must_place_category_at": {"category": "snacks", "location": "pantry"}})


@pytest.mark.parametrize("prompt", [
    "I'd like the snacks brought over to the table, please and thank you.",
    "Head back to the pantry and get the snacks for the table.",
])
def test_what_should_happen_to_a_thing_said_after_it(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_place_category_at": {"category": "snacks", "location": "table"}})


def test_the_operator_at_a_desk_in_a_room_is_at_the_desk(synth, runner) -> None:
    run(synth, runner, "Bring me a drink from the kitchen; I'm sitting in the office at my desk.",
        {"must_hold_category": "soda", "robot_at": "desk"})


@pytest.mark.parametrize("prompt", [
    "If there's soda in the fridge, take it to the desk; otherwise take the snacks.",
    "Take the soda to the desk. If you can't find it, take the snacks instead.",
    "Soda to the desk, please. No soda? Then the snacks.",
    "Take the soda to the desk if there is one in the fridge, or else the snacks.",
])
def test_the_other_choice_goes_where_the_first_would_have(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_place_category_at": {"category": "soda", "location": "desk"}})
    run(synth, runner, prompt, {"must_place_category_at": {"category": "snacks", "location": "desk"}}, variant={"remove": ["soda"]})


@pytest.mark.parametrize("prompt", [
    "Check whether the pantry has snacks. If it does, put them on the table. If it doesn't, go to the charger.",
    "Are the snacks in the pantry? Put them on the table if so, otherwise head to the charger.",
])
def test_a_question_or_check_then_both_answers(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_place_category_at": {"category": "snacks", "location": "table"}})
    run(synth, runner, prompt, {"robot_at": "charger", "not_holding": True}, variant={"remove": ["snacks"]})


@pytest.mark.parametrize("prompt, quoting", [
    ("Toss the snacks at me, I'm at the table.", "throwing"),
    ("Take the soda to the desk and open it for me.", "can not be opened"),
])
def test_what_the_skills_cannot_do_to_a_thing_is_refused(synth, prompt: str, quoting: str) -> None:
    refused(synth, prompt, quoting=quoting)


@pytest.mark.parametrize("prompt, success", [
    ("ugh, the dining room is a mess. Put the butter back in the fridge please.",
     {"must_place_category_at": {"category": "butter", "location": "fridge"}}),
    ("my flatmate left the bread on the desk again, could you put it away in the pantry",
     {"must_place_category_at": {"category": "bread", "location": "pantry"}}),
    ("When you have a minute, fetch me something to drink, I'm at the desk. No rush.",
     {"must_hold_category": "soda", "robot_at": "desk"}),
    ("I'd appreciate the snacks being moved over to the desk, if you don't mind.",
     {"must_place_category_at": {"category": "snacks", "location": "desk"}}),
])
def test_chatty_operators(synth, runner, prompt: str, success: dict[str, Any]) -> None:
    variant = {"move": {"butter": "table_tabletop", "bread": "desk_desktop"}}
    run(synth, runner, prompt, success, variant=variant)


@pytest.mark.parametrize("prompt", [
    "move snacks pantry->desk pls",
    "Put the snacks on the desk (the one in the office), k thx",
    "bring the snaks too the desk thnx",
])
def test_shorthand_and_asides(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_place_category_at": {"category": "snacks", "location": "desk"}, "not_holding": True})


def test_an_aside_that_contradicts_the_place_is_refused(synth) -> None:
    refused(synth, "Put the snacks on the desk (the one in the kitchen).", quoting="not in the kitchen")


def test_find_it_for_me_and_come_back_brings_it_to_where_the_command_was_given(synth, runner) -> None:
    result = run(synth, runner, "Find the snacks for me. Try the desk first, and the pantry if they aren't there, then come back to me with them.",
                 {"must_hold_category": "snacks", "robot_at": "dining"})
    assert any("where it was when you asked" in n for n in result.notes), result.notes


def test_bring_it_from_there_restating_the_errand_is_not_a_second_one(synth, runner) -> None:
    run(synth, runner, "Look on the table for the soda. If it's there, take it to the desk; if not, check the fridge and bring it from there.",
        {"must_place_category_at": {"category": "soda", "location": "desk"}, "not_holding": True})


@pytest.mark.parametrize("prompt, success, variant", [
    ("Put the snacks on the kitchen table, they need to be out for the party.",
     {"must_place_category_at": {"category": "snacks", "location": "table"}}, {}),
    ("Sort these out: soda goes in the fridge, snacks go in the pantry.",
     {"must_place_category_at": [{"category": "soda", "location": "fridge"}, {"category": "snacks", "location": "pantry"}]},
     {"move": {"soda": "table_tabletop", "snacks": "table_tabletop"}}),
    ("brign the snaks from the pnatry to the dining tabel",
     {"must_place_category_at": {"category": "snacks", "location": "table"}}, {}),
    ("not sure if the butter is in the fridge or on the desk. find it and bring it to the table pls",
     {"must_place_category_at": {"category": "butter", "location": "table"}}, {"move": {"butter": "desk_desktop"}}),
    ("stash the snacks in the trash room so my sister can't find them lol",
     {"must_place_category_at": {"category": "snacks", "location": "dumpster"}}, {}),
    ("There's bread on the desk going stale. Put it back where it belongs, in the pantry.",
     {"must_place_category_at": {"category": "bread", "location": "pantry"}}, {"move": {"bread": "desk_desktop"}}),
    ("Put the soda on the desk instead of the table this time.",
     {"must_place_category_at": {"category": "soda", "location": "desk"}}, {}),
    ("Nothing to carry right now, just go wait in the closet until I need you.", {"robot_at": "closet"}, {}),
])
def test_operators_the_way_they_talk(synth, runner, prompt: str, success: dict[str, Any], variant: dict[str, Any]) -> None:
    run(synth, runner, prompt, success, variant=variant)


@pytest.mark.parametrize("prompt, success", [
    ("Evening routine: snacks and soda on the desk, then go dock.",
     {"must_place_category_at": [{"category": "snacks", "location": "desk"}, {"category": "soda", "location": "desk"}],
      "robot_at": "charger"}),
    ("Both bits of trash need to go out to the dumpster.",
     {"must_place_category_at": {"category": "waste", "location": "dumpster", "count": 2}}),
    ("Just got to the closet. Could you bring me the bread? Cheers.", {"must_hold_category": "bread", "robot_at": "closet"}),
    ("In the office there's a desk. Take the snacks to it.", {"must_place_category_at": {"category": "snacks", "location": "desk"}}),
    ("Hope your battery's full! Put the soda on the dining table when you can.",
     {"must_place_category_at": {"category": "soda", "location": "table"}}),
])
def test_more_operators_the_way_they_talk(synth, runner, prompt: str, success: dict[str, Any]) -> None:
    run(synth, runner, prompt, success)


def test_not_this_place_that_one_after_a_put(synth, runner) -> None:
    run(synth, runner, "Put the snacks on the desk. Not the table, the desk in the office.",
        {"must_place_category_at": {"category": "snacks", "location": "desk"}})


def test_the_other_thing_in_a_place_is_what_the_robot_saw_there_besides_what_was_named(synth, runner) -> None:
    result = run(synth, runner, "I took the soda out myself earlier. Now bring the other thing in the fridge to the desk.",
                 {"must_place_category_at": {"category": "butter", "location": "desk"}})
    assert any("as the butter" in n for n in result.notes), result.notes


# ---------------------------------------------------------------------------- 5. idioms by shape


def test_a_phrase_pattern_stands_for_every_variant() -> None:
    from console.agent.offline.phrases import expand, expand_tables

    assert sorted(expand("(when|if) you (have|get) (a|) sec")) == sorted([
        "when you have a sec", "when you have sec", "when you get a sec", "when you get sec",
        "if you have a sec", "if you have sec", "if you get a sec", "if you get sec"])
    assert expand("plain words") == ["plain words"]
    assert expand_tables({"k": ["x (a|b)", "y"], "n": 3}) == {"k": ["x a", "x b", "y"], "n": 3}
    assert expand_tables({"(take|have) a look": "look"}) == {"take a look": "look", "have a look": "look"}


@pytest.mark.parametrize("prompt", [
    "When you've got a minute, the snacks should go on the desk.",
    "if you find a spare moment could you put the snacks on the desk",
])
def test_having_a_moment_is_politeness_not_a_time_limit(synth, runner, prompt: str) -> None:
    result = run(synth, runner, prompt, {"must_place_category_at": {"category": "snacks", "location": "desk"}})
    assert not any(n.get("decorator") == "timeout" for n in walk(result.tree["root"])), result.tree


def test_a_purpose_after_the_destination_is_a_reason_not_a_place(synth, runner) -> None:
    result = run(synth, runner, "Stick the butter in the fridge so it keeps longer.",
                 {"must_place_category_at": {"category": "butter", "location": "fridge"}})
    assert any("reason" in n or "ignored" in n for n in result.notes), result.notes


def test_words_after_a_place_that_say_nothing_are_said_back_as_ignored(synth, runner) -> None:
    for prompt, ignored in (("Leave the snacks on the desk real neat.", "real neat"),
                            ("Plonk the snacks on the desk nice and neat.", "nice and neat")):
        result = run(synth, runner, prompt, {"must_place_category_at": {"category": "snacks", "location": "desk"}})
        assert any(n.startswith(f"ignored '{ignored}'") for n in result.notes), result.notes


def test_words_after_a_place_that_count_keep_the_phrase_unread(synth) -> None:
    refused(synth, "Carry the waste to the bin three times over.", quoting="bin three")


def test_asking_whether_it_is_possible_is_a_request(synth, runner) -> None:
    run(synth, runner, "Would it be possible for you to carry the waste to the dumpster?",
        {"must_place_category_at": {"category": "waste", "location": "dumpster"}})


def test_checking_whether_is_a_step_in_its_place(synth) -> None:
    result = synth.synthesize("Head to the office and check whether the waste is on the desk.")
    gone = [n["params"]["target_location"] for n in walk(result.tree["root"]) if n.get("action") == "navigate"]
    assert gone[:2] == ["office", "desk"], result.tree
    assert any(n.get("action") == "detect" and n["params"].get("object") == "waste" for n in walk(result.tree["root"]))


def test_moving_a_thing_back_returns_it_to_where_it_was(synth, runner) -> None:
    result = run(synth, runner, "Relocate the snacks to the table and afterwards move them back.",
                 {"must_place_category_at": {"category": "snacks", "location": "pantry"}})
    placed_at = [n["params"]["target_location"] for n in walk(result.tree["root"]) if n.get("action") == "navigate"]
    assert "table" in placed_at and placed_at[-1] == "pantry", placed_at


def test_the_same_place_is_where_the_errand_before_went_not_this_clauses_source(synth, runner) -> None:
    result = run(synth, runner, "Carry the snacks from the pantry to the desk, and then the soda from the fridge to the same place.",
                 {"must_place_category_at": [{"category": "snacks", "location": "desk"},
                                             {"category": "soda", "location": "desk"}]})
    gone = [n["params"]["target_location"] for n in walk(result.tree["root"]) if n.get("action") == "navigate"]
    assert gone[-1] == "desk", gone


def test_the_other_one_of_a_kind_is_the_instance_not_yet_taken(synth, runner) -> None:
    result = run(synth, runner, "Bring the waste from the bin over to the dumpster, then haul the other waste there as well.",
                 {"must_place_category_at": {"category": "waste", "location": "dumpster", "count": 2}})
    assert any("the other waste" in n for n in result.notes), result.notes


def test_the_other_one_with_nothing_to_tell_them_apart_is_refused(synth) -> None:
    refused(synth, "Throw the waste in the dumpster, then the other waste too.", quoting="other waste")


def test_bring_with_no_destination_is_to_the_one_who_asked(synth, runner) -> None:
    result = run(synth, runner, "Could you bring the butter?", {"must_hold_category": "butter", "robot_at": "dining"})
    assert any("where it was when you asked" in n for n in result.notes), result.notes
    run(synth, runner, "Bring the snacks over from the pantry, then set them on the desk.",
        {"must_place_category_at": {"category": "snacks", "location": "desk"}})


@pytest.mark.parametrize("prompt", ["Chuck out the waste.", "The bread is on the table. Put it back, please."])
def test_putting_a_thing_down_where_it_was_just_picked_is_refused(synth, prompt: str) -> None:
    refused(synth, prompt, quoting="where it picks it up")


def test_an_order_passed_on_from_someone_else_is_the_order(synth, runner) -> None:
    run(synth, runner, "My boss says take the waste to the dumpster.",
        {"must_place_category_at": {"category": "waste", "location": "dumpster"}})


def test_only_in_front_of_the_verb_keeps_the_order(synth, runner) -> None:
    run(synth, runner, "Only take the snacks to the desk if they're in the pantry.",
        {"must_place_category_at": {"category": "snacks", "location": "desk"}})


def test_a_put_ruled_out_at_one_place_keeps_its_thing_for_the_next(synth, runner) -> None:
    run(synth, runner, "Don't leave the bread on the desk, leave it on the table.",
        {"must_place_category_at": {"category": "bread", "location": "table"}})


def test_the_door_is_the_door_of_the_place_just_named(synth, runner) -> None:
    result = run(synth, runner, "Stow the butter in the fridge and shut the door.",
                 {"must_place_category_at": {"category": "butter", "location": "fridge"}})
    assert any(n.get("action") == "close" for n in walk(result.tree["root"])), result.tree


def test_a_wish_for_two_things_in_two_places_is_two_errands(synth, runner) -> None:
    run(synth, runner, "I'd love the butter on the desk and the bread on the table.",
        {"must_place_category_at": [{"category": "butter", "location": "desk"}, {"category": "bread", "location": "table"}]})


def test_emptying_the_place_just_described(synth, runner) -> None:
    result = run(synth, runner, "The bin in the office is overflowing, empty it into the dumpster.",
                 {"must_place_category_at": {"category": "waste", "location": "dumpster"}})
    assert any("remark" in n for n in result.notes), result.notes


def test_a_bare_thing_with_too_in_the_next_sentence_repeats_the_order(synth, runner) -> None:
    run(synth, runner, "Leave the butter on the desk. The bread as well, and the snacks too.",
        {"must_place_category_at": [{"category": "butter", "location": "desk"}, {"category": "snacks", "location": "desk"}]})


def test_them_after_statements_about_two_things_gathers_both(synth, runner) -> None:
    run(synth, runner, "The bread is in the pantry. The butter is in the fridge too. Put them both on the desk.",
        {"must_place_category_at": [{"category": "bread", "location": "desk"}, {"category": "butter", "location": "desk"}]})


@pytest.mark.parametrize("prompt", ["Leave the snacks on the table on your way to the closet.",
                                    "On the way to the closet, leave the snacks on the table."])
def test_an_errand_on_the_way_comes_before_the_trip(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_place_category_at": {"category": "snacks", "location": "table"}, "robot_at": "closet"})


def test_a_thing_from_two_places_joined_by_and_is_the_one_at_each(synth, runner) -> None:
    run(synth, runner, "Gather the waste from the desk and the bin, and dump it all in the dumpster.",
        {"must_place_category_at": {"category": "waste", "location": "dumpster", "count": 2}})


def test_what_the_operator_did_to_a_thing_says_where_it_is_not_where_they_are(synth, runner) -> None:
    result = run(synth, runner, "I knocked the soda onto the table, could you put it back in the fridge?",
                 {"must_place_category_at": {"category": "soda", "location": "fridge"}}, variant={"move": {"soda": "table_tabletop"}})
    assert not any("where you are" in n for n in result.notes), result.notes


@pytest.mark.parametrize("prompt", ["Need snacks at the desk asap", "Would you be an angel and take the bread to the table?"])
def test_short_and_sweet_requests(synth, runner, prompt: str) -> None:
    location = "desk" if "desk" in prompt else "table"
    category = "snacks" if "snacks" in prompt else "bread"
    run(synth, runner, prompt, {"must_place_category_at": {"category": category, "location": location}})


def test_everything_in_one_place_into_another(synth, runner) -> None:
    run(synth, runner, "Put whatever's on the desk into the bin.",
        {"must_place_category_at": {"category": "waste", "location": "bin", "count": 2}})


@pytest.mark.parametrize("prompt", ["Leave the butter on the table for lunch later, thanks.",
                                    "Take the butter and the snacks to the table, one after the other."])
def test_what_a_thing_is_for_and_how_to_pace_it_are_not_steps(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_place_category_at": {"category": "butter", "location": "table"}})


def test_what_the_robot_holds_when_asked(synth, runner) -> None:
    world = world_of(runner.backend, {})
    holding = {**world, "held_category": "snacks"}
    put = synth.synthesize("Put down whatever you're carrying on the table.", world=holding)
    actions = [n["action"] for n in walk(put.tree["root"]) if n.get("type") == "action"]
    assert actions == ["navigate", "place"], put.tree  # no search: it is in the gripper already
    assert "one object at a time" in (synth.synthesize("Fetch the bread for me.", world=holding).refusal or "")
    free = run(synth, runner, "Drop what you have first, then put the soda on the desk.",
               {"must_place_category_at": {"category": "soda", "location": "desk"}})
    assert any("holds nothing" in n for n in free.notes), free.notes


@pytest.mark.parametrize("prompt", ["Carry the soda to the desk and be quick about it.",
                                    "Take the soda straight to the desk, and make it snappy."])
def test_manner_words_are_not_places(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_place_category_at": {"category": "soda", "location": "desk"}})


def test_clearing_a_place_and_putting_everything_elsewhere_is_one_move(synth, runner) -> None:
    run(synth, runner, "Clear off the desk and put everything in the bin.",
        {"must_place_category_at": {"category": "waste", "location": "bin", "count": 2}})


def test_a_swap_of_two_things_in_one_place_is_refused(synth, runner) -> None:
    result = synth.synthesize("Swap the soda with the butter.", world=world_of(runner.backend, {}))
    assert result.tree is None and "would change nothing" in (result.refusal or ""), result


# ---------------------------------------------------------------------------- shorthand, corrections, narrowing


def test_texting_shorthand_and_a_skill_abbreviation(synth, runner) -> None:
    run(synth, runner, "nav desk, grab the waste frm there, nav dumpster, drop it",
        {"must_place_category_at": {"category": "waste", "location": "dumpster"}})


@pytest.mark.parametrize("prompt", ["Put the butter in the fridge before it melts.",
                                    "Take the snacks to the pantry before anybody eats them."])
def test_a_before_clause_about_someone_else_is_when_not_a_step(synth, runner, prompt: str) -> None:
    thing, place = ("butter", "fridge") if "butter" in prompt else ("snacks", "pantry")
    result = run(synth, runner, prompt, {"must_place_category_at": {"category": thing, "location": place}})
    assert any("when it should be done" in n for n in result.notes), result.notes


def test_places_given_one_by_one_after_a_pick_of_several_make_one_errand_each(synth, runner) -> None:
    run(synth, runner, "Fetch the bread and the butter; the butter goes on the desk and the bread on the table.",
        {"must_place_category_at": [{"category": "butter", "location": "desk"}, {"category": "bread", "location": "table"}]})


@pytest.mark.parametrize("prompt", ["Drop the soda on the desk, um, I mean the table.",
                                    "Drop the soda on the desk, er, sorry, on the table."])
def test_a_hesitation_and_a_correction_change_the_destination(synth, runner, prompt: str) -> None:
    result = run(synth, runner, prompt, {"must_place_category_at": {"category": "soda", "location": "table"}})
    steps = [n.get("action") for n in walk(result.tree["root"]) if n.get("type") == "action"]
    places = [n["params"]["target_location"] for n in walk(result.tree["root"]) if n.get("action") == "navigate"]
    assert steps.count("place") == 1 and places[-1] == "table", (steps, places)


def test_a_remark_granting_attempts_sets_the_retries(synth, runner) -> None:
    result = run(synth, runner, "Grab the soda from the fridge, you get two tries, and leave it on the table.",
                 {"must_place_category_at": {"category": "soda", "location": "table"}}, variant={"fail": {"pick": 1}})
    assert any("up to 2 times" in n for n in result.notes), result.notes


def test_getting_stuck_on_the_way_retries_the_drives(synth, runner) -> None:
    run(synth, runner, "Carry the bread to the desk; should you get stuck along the way, have another go.",
        {"must_place_category_at": {"category": "bread", "location": "desk"}}, variant={"fail": {"navigate": 1}})


def test_the_first_of_two_furniture_places_after_a_put_is_the_source(synth, runner) -> None:
    run(synth, runner, "Put everything in the pantry on the desk, except the snacks.",
        {"must_place_category_at": [{"category": "bread", "location": "desk"}, {"category": "snacks", "location": "pantry"}]})


@pytest.mark.parametrize("prompt", ["Shift the food from the pantry to the table. Only the snacks.",
                                    "Shift the food from the pantry to the table. Not the bread, just the snacks."])
def test_just_or_not_after_an_unnamed_quantity_narrows_it(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_place_category_at": [{"category": "snacks", "location": "table"},
                                                           {"category": "bread", "location": "pantry"}]})


def test_a_remark_on_the_robots_arm_and_a_retry_named_by_its_gerund(synth, runner) -> None:
    result = run(synth, runner, "Leave the bread on the table. The gripper can be sticky, so try placing again if it fails.",
                 {"must_place_category_at": {"category": "bread", "location": "table"}}, variant={"fail": {"place": 1}})
    assert any("remark about the robot" in n for n in result.notes) or any("place up to" in n for n in result.notes), result.notes


def test_a_before_that_sentence_of_joined_steps_comes_first(synth, runner) -> None:
    result = run(synth, runner, "Bring me the snacks. Oh, but before that, take the butter out of the fridge and put it on the desk.",
                 {"must_place_category_at": {"category": "butter", "location": "desk"}, "must_hold_category": "snacks"})
    picks = [n["params"]["object"] for n in walk(result.tree["root"]) if n.get("action") == "pick"]
    assert picks.index("butter") < picks.index("snacks"), picks


@pytest.mark.parametrize("prompt", ["The soda should live in the pantry.", "The soda belongs in the pantry, and the bread on the desk."])
def test_where_a_thing_should_live_is_where_it_goes(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_place_category_at": {"category": "soda", "location": "pantry"}})


def test_if_there_is_one_without_a_comma_ends_where_the_order_starts(synth, runner) -> None:
    run(synth, runner, "Look in the fridge for a coke. If there's one bring it to the desk.",
        {"must_place_category_at": {"category": "soda", "location": "desk"}})


def test_for_me_is_a_courtesy_after_a_verb_that_does_not_fetch() -> None:
    from console.agent.intent import read_intent
    from tests.test_offline_synth import make_view as view
    from robot.contract import load_contract
    from robot.backends.pyrobosim import PyRoboSimBackend
    contract = view(load_contract("pyrobosim"), PyRoboSimBackend().vocabulary(), True)
    assert not read_intent("Could you tidy the butter into the fridge for me?", contract).to_operator
    assert read_intent("Could you grab the butter for me?", contract).to_operator


# ---------------------------------------------------------------------------- headings, repeats, statements


@pytest.mark.parametrize("prompt", ["table: bread + snacks.", "Stock the pantry: the soda and the butter both go in."])
def test_a_heading_naming_one_piece_of_furniture_is_where_the_things_go(synth, runner, prompt: str) -> None:
    if prompt.startswith("table"):
        run(synth, runner, prompt, {"must_place_category_at": [{"category": "bread", "location": "table"},
                                                               {"category": "snacks", "location": "table"}]})
    else:
        run(synth, runner, prompt, {"must_place_category_at": [{"category": "soda", "location": "pantry"},
                                                               {"category": "butter", "location": "pantry"}]})


def test_steps_joined_by_arrows_are_done_in_order(synth, runner) -> None:
    run(synth, runner, "pantry -> pick snacks -> desk -> place. then dock",
        {"must_place_category_at": {"category": "snacks", "location": "desk"}, "robot_at": "charger"})


def test_a_time_limit_with_an_alternative_limits_the_attempt_only(synth) -> None:
    tree = synth.synthesize("You've got two minutes to put the snacks on the desk. If you can't manage it in "
                            "that time, just go to the closet.").tree
    root = tree["root"]
    assert root["type"] == "selector" and root["children"][0].get("decorator") == "timeout", root
    assert root["children"][1]["params"]["target_location"] == "closet", root


@pytest.mark.parametrize("prompt, times", [("Patrol the office and the kitchen twice.", 2),
                                           ("Shuttle between the desk and the charger four times, then go to the closet.", 4)])
def test_a_trip_made_several_times_is_repeated(synth, runner, prompt: str, times: int) -> None:
    result = synth.synthesize(prompt)
    repeats = [n for n in walk(result.tree["root"]) if n.get("decorator") == "repeat"]
    assert len(repeats) == 1 and repeats[0]["num_success"] == times, result.tree
    trips = [n["params"]["target_location"] for n in walk(repeats[0]) if n.get("action") == "navigate"]
    assert "closet" not in trips, trips
    assert "moves things" in (synth.synthesize("Put the butter on the desk three times.").refusal or "")


def test_two_statements_joined_by_and_are_two_beliefs(synth, runner) -> None:
    variant = {"move": {"butter": "desk_desktop", "soda": "table_tabletop"}}
    run(synth, runner, "The butter is sitting on the desk and the soda is on the table; both belong in the fridge.",
        {"must_place_category_at": [{"category": "butter", "location": "fridge"}, {"category": "soda", "location": "fridge"}]},
        variant=variant)


def test_a_place_as_a_verb_and_which_place_was_meant(synth, runner) -> None:
    run(synth, runner, "Grab the waste from the desk and bin it.", {"must_place_category_at": {"category": "waste", "location": "bin", "count": 2}})
    run(synth, runner, "Take the bread and put it in the bin. The big bin, not the little one.",
        {"must_place_category_at": {"category": "bread", "location": "dumpster"}})


def test_a_list_of_three_things_to_one_place(synth, runner) -> None:
    run(synth, runner, "Carry the snacks, the bread and the butter to the desk.",
        {"must_place_category_at": [{"category": c, "location": "desk"} for c in ("snacks", "bread", "butter")]})


def test_holding_on_and_wanting_to_hold_keep_what_was_picked(synth, runner) -> None:
    run(synth, runner, "Fetch me the snacks. don't set them down i want to hold them", {"must_hold_category": "snacks"})


def test_a_thing_that_remains_is_not_a_put(synth) -> None:
    tree = synth.synthesize("Check whether there is any soda left in the fridge.").tree
    actions = [n["action"] for n in walk(tree["root"]) if n.get("type") == "action"]
    assert "place" not in actions and "detect" in actions, actions


def test_a_failed_drive_without_a_retry_is_the_fallback(synth) -> None:
    root = synth.synthesize("Head to the closet. If you can't get there, go to the office instead.").tree["root"]
    assert root["type"] == "selector" and len(root["children"]) == 2, root


def test_somewhere_else_in_a_room_keeps_fetching_from_where_it_is(synth, runner) -> None:
    run(synth, runner, "Put the soda somewhere else in the kitchen, anywhere but the fridge.",
        {"must_place_category_at": {"category": "soda", "location": "pantry"}})


@pytest.mark.parametrize("prompt", ["find me the butter", "Could you find the butter for me?"])
def test_finding_a_thing_for_the_operator_brings_it(synth, runner, prompt: str) -> None:
    run(synth, runner, prompt, {"must_hold_category": "butter", "robot_at": "dining"})


def test_moving_a_thing_on_from_where_it_was_put(synth, runner) -> None:
    run(synth, runner, "Carry the butter to the desk, and then from there on to the table.",
        {"must_place_category_at": {"category": "butter", "location": "table"}})


def test_a_remark_then_a_request_in_one_run_on_sentence(synth, runner) -> None:
    run(synth, runner, "im so tired can you bring me a soda", {"must_hold_category": "soda", "robot_at": "dining"})


def test_giving_up_then_the_alternative_after_a_time_limit(synth, runner) -> None:
    world = world_of(runner.backend, {})
    root = synth.synthesize("Get to the closet within 20 seconds. If you can't, forget it and come back here.",
                            world=world).tree["root"]
    assert root["type"] == "selector" and root["children"][0].get("decorator") == "timeout", root


def test_coming_back_with_no_known_start_is_refused_not_dropped(synth) -> None:
    """Without the robot's world state the start is unknown: "come back" can not be honoured, so it is said."""
    assert "come back to" in (synth.synthesize("Go to the closet and come back here.").refusal or "")
