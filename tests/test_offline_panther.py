"""The offline synthesizer on the Panther (BT.CPP operators, navigation + perception).

The project's suites: every task of suites/panther.yaml gets a tree the real gate accepts and the
suite runs through the real harness on the simulated base; every out-of-contract prompt is
refused with a reason. Then each stage of the navigation path on sentences of our own that are in
no suite — typos and shorthand, clauses and their connectives, grounding, durations, counts,
attempts, exclusions, conditions, refusals that quote the word they could not read — validated by
the real gate in both configurations (M-Core with rootstocks, B1 without) and run, as a suite of
their own, on the simulated Panther through the real harness.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from console.agent.offline import OfflineSynthesizer
from console.agent.offline.navigation import NavigationSynthesizer
from console.agent.offline.navigation_entities import Place, Thing
from console.agent.offline.navigation_rootstocks import _canonical
from console.agent.offline.parse import Refusal
from console.contract_view import ContractView
from console.evaluation.harness import EvalConfig, evaluate
from console.evaluation.suite import Suite, load_suite
from robot.backends.panther import PantherBackend
from robot.contract import load_contract
from robot.gate import Gate

ROOT = Path(__file__).resolve().parent.parent
SUITE = ROOT / "suites" / "panther.yaml"
OOC = ROOT / "suites" / "panther_ooc.yaml"
HEADLINE = ("panther_react_04", "panther_multi_01", "panther_react_01")
SUCCESS_RATE = 1.0  # what the synthesizer reaches today on suites/panther.yaml


def tasks(path: Path) -> list[dict]:
    return yaml.safe_load(path.read_text())["tasks"]


@pytest.fixture(scope="module")
def contract():
    return load_contract("panther")


@pytest.fixture(scope="module")
def vocabulary():
    return PantherBackend().vocabulary()


def make_view(contract, vocabulary, rootstocks: bool) -> ContractView:
    c = contract.model_dump()
    return ContractView(robot="panther", format=contract.format, skills=c["skills"],
                        operators={k: o for k, o in c["operators"].items() if o["permitted"]},
                        rootstocks=c["rootstocks"] if rootstocks else {},
                        vocabulary={**vocabulary.model_dump(), "aliases": c["aliases"]})


@pytest.fixture(scope="module", params=["M-Core", "B1"])
def synth(request, contract, vocabulary) -> OfflineSynthesizer:
    return OfflineSynthesizer(make_view(contract, vocabulary, request.param == "M-Core"))


@pytest.fixture(scope="module", params=["M-Core", "B1"])
def nav(request, contract, vocabulary) -> NavigationSynthesizer:
    return NavigationSynthesizer(make_view(contract, vocabulary, request.param == "M-Core"))


@pytest.fixture(scope="module")
def gate(contract, vocabulary) -> Gate:
    return Gate(contract, vocabulary)


def tree_of(nav: NavigationSynthesizer, gate: Gate, prompt: str, start: str | None = "nrg_entrance") -> dict:
    """The tree for ``prompt``, which the real gate must accept."""
    tree = nav.synthesize(prompt, start=start)
    verdict = gate.validate(tree, format="json")
    assert verdict.valid, (prompt, verdict.errors)
    return tree


def walk(node):
    yield node
    for child in node.get("children", []):
        yield from walk(child)
    if "child" in node:
        yield from walk(node["child"])


def skills(tree: dict) -> list[tuple[str, dict]]:
    return [(n["action"], n["params"]) for n in walk(tree["root"]) if n.get("type") == "action"]


def goals(tree: dict) -> list[str]:
    return [p["goal"] for skill, p in skills(tree) if skill == "Navigate" and isinstance(p["goal"], str)]


def refusal(nav: NavigationSynthesizer, prompt: str) -> str:
    with pytest.raises(Refusal) as raised:
        nav.synthesize(prompt, start="nrg_entrance")
    return str(raised.value)


# --- the project's suites -------------------------------------------------------------------------


@pytest.mark.parametrize("task", tasks(SUITE), ids=lambda t: t["id"])
def test_every_task_gets_a_tree_the_gate_accepts(synth, gate, task) -> None:
    result = synth.synthesize(task["task_prompt"])
    assert result.tree is not None, result.refusal
    verdict = gate.validate(result.tree, format=result.format)
    assert verdict.valid, verdict.errors
    used = {n.get("action") for n in walk(result.tree["root"])}
    assert set(task["required"]["static"]["actions"]) <= used, used


@pytest.mark.parametrize("task", tasks(OOC), ids=lambda t: t["id"])
def test_out_of_contract_prompts_are_refused_with_a_reason(synth, task) -> None:
    result = synth.synthesize(task["task_prompt"])
    assert result.tree is None and result.refusal


def test_the_reason_names_what_is_missing(synth) -> None:
    assert "cafeteria" in synth.synthesize("Drive to the cafeteria on the third floor.").refusal
    assert "speech" in synth.synthesize("Say hello to the visitor at the entrance.").refusal
    assert "follow" in synth.synthesize("Follow that person wherever they walk.").refusal


def test_headline_shapes(synth) -> None:
    patrol = synth.synthesize(next(t for t in tasks(SUITE) if t["id"] == "panther_react_04")["task_prompt"]).tree
    detect = patrol["root"]["children"][0]
    assert detect["type"] == "ReactiveFallback" and detect["children"][0]["action"] == "CheckDetection"
    retry = synth.synthesize(next(t for t in tasks(SUITE) if t["id"] == "panther_multi_01")["task_prompt"]).tree
    assert retry["root"]["type"] == "Fallback"
    assert retry["root"]["children"][0]["decorator"] == "RetryUntilSuccessful"
    assert retry["root"]["children"][0]["num_attempts"] == 3
    assert retry["root"]["children"][0]["child"]["children"][1]["decorator"] == "ForceFailure"


def test_other_phrasings(synth, gate) -> None:
    for prompt in ("Go to the lift and then return home.",
                   "Spin slowly until you spot a backpack, then go to the kitchen.",
                   "Wait until someone arrives, then face them until they leave.",
                   "Whenever someone comes by, turn to face them.",
                   "Head to the staircase, but stop while anyone is in the way and carry on once they are gone.",
                   "Patrol between the lab and the kitchen until you see a backpack, then come back home.",
                   "Try to reach the staircase up to 5 times, backing up half a metre each time; if that fails go home.",
                   "Turn around, then drive forward 2 metres and wait 5 seconds."):
        result = synth.synthesize(prompt)
        assert result.tree is not None, (prompt, result.refusal)
        assert gate.validate(result.tree, format=result.format).valid, prompt
    assert synth.synthesize("Drive to the moon base.").tree is None


@pytest.fixture(scope="module", params=["m-core", "b1"])
def results(request):
    config = EvalConfig(robot="panther", synth="offline", method=request.param)
    return {r.id: r for r in evaluate([load_suite(SUITE)], config)}


def test_the_suite_through_the_real_harness(results) -> None:
    table = {task_id: (r.success, r.valid_at_1, r.exec_status, r.unmet) for task_id, r in results.items()}
    print("\n".join(f"{k}: {v}" for k, v in table.items()))
    assert all(r.valid_at_1 for r in results.values()), table
    rate = sum(r.success for r in results.values()) / len(results)
    assert rate >= SUCCESS_RATE, table
    for task_id in HEADLINE:
        assert results[task_id].success, (task_id, table[task_id])


def test_ooc_through_the_real_harness() -> None:
    results = evaluate([load_suite(OOC)], EvalConfig(robot="panther", synth="offline"))
    assert len(results) == 10 and all(r.success and r.refused for r in results)


# --- stage 1: normalize (typos, shorthand, a confusable word) -------------------------------------


def test_typos_are_read_as_contract_words_and_said_back(nav, gate) -> None:
    tree = tree_of(nav, gate, "pleese drive to teh kitchn, than to the lab")
    assert goals(tree) == ["kitchen_entrance", "lab_entrance"]
    assert {"read 'kitchn' as 'kitchen'", "read 'than' as 'then'"} <= set(nav.notes)


def test_shorthand_without_apostrophes_is_read(nav, gate) -> None:
    tree = tree_of(nav, gate, "Visit the lab, the kitchen and the elevator but dont stop at the kitchen")
    assert goals(tree) == ["lab_entrance", "elevator"]


def test_a_plural_of_a_contract_word_is_not_a_typo(nav, gate) -> None:
    tree = tree_of(nav, gate, "Patrol the entrances once, then park by the elevator")
    assert goals(tree) == ["kitchen_entrance", "lab_entrance", "nrg_entrance", "elevator"]


# --- stage 2: segment (clauses keep their connective words) ----------------------------------------


def test_clauses_keep_the_words_in_front_of_them(nav) -> None:
    tokens = nav._prepare(nav.normalizer.normalize("Rotate until you spot a chair, then wait for the next one").tokens)
    spans = nav.segment(tokens)
    assert [s.lead for s in spans] == [[], ["until"], ["then"]]
    assert "the+next" in spans[2].body  # "the next" is not the connective "next"
    tokens = nav._prepare(nav.normalizer.normalize("Go to the lab; if that fails, try once more").tokens)
    assert "once+more" in tokens


# --- stage 3: entities -------------------------------------------------------------------------------


@pytest.mark.parametrize(("words", "kind", "name"), [
    ("the west end", "waypoint", "hallway_west"),
    ("the lift", "waypoint", "elevator"),
    ("lab_entrance", "waypoint", "lab_entrance"),
    ("both hallway ends", "group", "hallway"),
    ("all the waypoints", "all", ""),
    ("where you began", "start", ""),
    ("the previous stop", "previous", ""),
])
def test_places_ground_to_the_vocabulary(nav, words, kind, name) -> None:
    mention = nav.entities.mention(words.split(), 0)
    assert mention is not None and isinstance(mention.entity, Place)
    assert (mention.entity.kind, mention.entity.name) == (kind, name)
    assert mention.end == len(words.split())


def test_things_ground_to_detection_classes(nav) -> None:
    nobody = nav.entities.mention(["no", "one", "turns", "up"], 0).entity
    assert isinstance(nobody, Thing) and nobody.name == "person" and nobody.negated
    assert nav.entities.mention(["a", "rucksack"], 0).entity.name == "backpack"
    assert nav.entities.mention(["the", "printer"], 0) is None
    assert nav.entities.mention(["my", "colleague"], 0).entity.name == "person"  # a noun for people


# --- stage 4: frames (quantities, exclusions, conditions) -------------------------------------------


def frames_of(nav: NavigationSynthesizer, prompt: str):
    tokens = nav._prepare(nav.normalizer.normalize(prompt).tokens)
    return [nav.reader.read(span) for span in nav.segment(tokens)]


@pytest.mark.parametrize(("prompt", "seconds"), [
    ("Stay put for half a minute", 30), ("Pause for a minute and a half", 90), ("Linger two minutes", 120),
    ("Hold on for 45 s", 45), ("Wait a couple of seconds", 2),
])
def test_durations(nav, prompt, seconds) -> None:
    assert frames_of(nav, prompt)[0].seconds == pytest.approx(seconds)


@pytest.mark.parametrize(("prompt", "count", "attempts"), [
    ("Go round the lab and the kitchen twice", 2, None), ("Do three laps of the lab and the kitchen", 3, None),
    ("Visit the lab 4 times", 4, None), ("Head to the staircase, 2 goes at most", None, 2),
    ("Try the lift up to five times", 5, None),
])
def test_counts_and_attempts(nav, prompt, count, attempts) -> None:
    frame = frames_of(nav, prompt)[0]
    assert (frame.count, frame.attempts) == (count, attempts)


def test_exclusions_and_conditions(nav) -> None:
    frame = frames_of(nav, "Visit every waypoint apart from the lab and the two hallway ends")[0]
    assert [p.kind for p in frame.destinations] == ["all"]
    assert [(p.name, p.count) for p in frame.excluded] == [("lab_entrance", None), ("hallway", 2)]
    cond = frames_of(nav, "Should anybody block your path, wait")[0].cond
    assert (cond.kind, cond.thing.name) == ("seen", "person")
    cond = frames_of(nav, "If no one comes by in that time, go home")[0].cond
    assert (cond.kind, cond.within) == ("unseen", -1)
    cond = frames_of(nav, "If the staircase is not reachable, go to the lab")[0].cond
    assert (cond.kind, cond.place) == ("failed", "staircase")


@pytest.mark.parametrize(("prompt", "quoted"), [
    ("Go to the lab at 5 pm.", "at 5 pm"),
    ("Drive to the library and wait there.", "library"),
    ("Spin until you see a dog.", "dog"),
    ("My parrot escaped again. Please look for it.", "parrot"),
    ("Go to the lab, then leave.", "leave"),
    ("Go to the kitchen unless someone is there.", "unless someone is there"),
    ("Go to the kitchen or the lab.", "kitchen or the lab"),
    ("Go to the hallway.", "the hallway"),
    ("Wait at the lab; if nobody comes, go home.", "nobody comes"),
    ("Wheel the spare chair into the lab.", "wheel"),
    ("Drive up to the fourth floor.", "fourth floor"),
    ("Announce my arrival at the entrance.", "announce"),
    ("Look for my keys in the kitchen.", "my keys"),
    ("Wait for the elevator to arrive.", "the elevator"),
])
def test_refusals_quote_the_words_they_could_not_honour(nav, prompt, quoted) -> None:
    assert quoted in refusal(nav, prompt)


def test_ordinary_words_are_not_taken_for_a_place(nav, gate) -> None:
    tree = tree_of(nav, gate, "Hey buddy, when you get a chance, swing by the vending machine; the snacks there "
                              "are great.")
    assert goals(tree) == ["vending_machine"]
    tree = tree_of(nav, gate, "It's quiet today, so just pop over to the staircase and come straight back.")
    assert goals(tree) == ["staircase", "nrg_entrance"]


# --- stages 5-6: composition and trees ---------------------------------------------------------------


def test_a_timed_watch_with_an_else_branch(nav, gate) -> None:
    tree = tree_of(nav, gate, "Give a visitor up to 5 seconds to show up; if nobody turns up in that time, "
                              "drive to the kitchen.")
    root = tree["root"]
    assert root["type"] == "Fallback"
    assert root["children"][0]["params"] == {"class": "person", "timeout": 5.0}
    assert root["children"][1]["params"] == {"goal": "kitchen_entrance"}


def test_a_timed_watch_with_then_and_else(nav, gate) -> None:
    tree = tree_of(nav, gate, "Wait up to 2 minutes for a chair to appear, then head home; if none appears, "
                              "go to the lab.")
    then, otherwise = tree["root"]["children"]
    assert [s for s, _ in skills({"root": then})] == ["WaitForDetection", "Navigate"]
    assert then["children"][0]["params"] == {"class": "chair", "timeout": 120.0}
    assert goals({"root": then}) == ["nrg_entrance"] and goals({"root": otherwise}) == ["lab_entrance"]


def test_pause_versus_stop_on_a_person(nav, gate) -> None:
    pause = tree_of(nav, gate, "Drive over to the vending machine; if somebody is in your path, hold still until "
                               "they're gone, then keep driving.")["root"]
    assert pause["decorator"] == "RetryUntilSuccessful"
    guarded = pause["child"]["children"][0]
    assert guarded["type"] == "ReactiveSequence" and guarded["children"][0]["decorator"] == "Inverter"
    stop = tree_of(nav, gate, "Roll on to the elevator and halt as soon as you notice a person.")["root"]
    assert stop["type"] == "ReactiveFallback" and stop["children"][1]["params"] == {"goal": "elevator"}


def test_retries_with_a_recovery_and_a_give_up(nav, gate) -> None:
    root = tree_of(nav, gate, "Head for the elevator. Should it fail, reverse a little and have another try, four "
                              "attempts in all; if it still won't work, drive to the kitchen.")["root"]
    retry, give_up = root["children"]
    assert retry["num_attempts"] == 4
    assert retry["child"]["children"][1]["decorator"] == "ForceFailure"
    assert give_up["params"] == {"goal": "kitchen_entrance"}
    skip = tree_of(nav, gate, "Lab, then staircase, then kitchen; the stairs are often blocked, so give them two goes "
                              "and skip them if they still fail.")["root"]
    assert [n.get("decorator") for n in skip["children"]][1] == "ForceSuccess"


def test_a_lap_left_out_unrolls_the_laps(nav, gate) -> None:
    tree = tree_of(nav, gate, "Go round the lab and the vending machine three times, but on the last round don't "
                              "bother with the vending machine.")
    assert goals(tree) == ["lab_entrance", "vending_machine"] * 2 + ["lab_entrance"]


def test_counts_repeat_what_they_are_said_of(nav, gate) -> None:
    tree = tree_of(nav, gate, "Visit the lab and then the kitchen, and do that three times in total.")
    assert tree["root"]["decorator"] == "Repeat" and tree["root"]["num_cycles"] == 3
    tree = tree_of(nav, gate, "Staircase then west hallway, twice over, and then the lab.")
    assert tree["root"]["children"][0]["num_cycles"] == 2 and goals(tree)[-1] == "lab_entrance"


def test_a_patrol_for_a_time(nav, gate) -> None:
    root = tree_of(nav, gate, "Patrol back and forth between the lab and the kitchen for 40 seconds and then come "
                              "back here.")["root"]
    timed = root["children"][0]
    assert timed["decorator"] == "ForceSuccess" and timed["child"]["msec"] == 40000
    assert timed["child"]["child"]["num_cycles"] == -1


def test_where_you_started_is_read_at_run_time_when_the_start_is_unknown(nav, gate) -> None:
    tree = tree_of(nav, gate, "Pop over to the kitchen and come back to where you began.", start=None)
    first = tree["root"]["children"][0]
    assert first["action"] == "Wait" and first["outputs"] == {"waypoint": "start_waypoint"}
    assert tree["root"]["children"][-1]["params"]["goal"] == {"source": "blackboard", "key": "start_waypoint"}
    known = tree_of(nav, gate, "Pop over to the kitchen and come back to where you began.", start="lab_entrance")
    assert goals(known) == ["kitchen_entrance", "lab_entrance"]


def test_rootstocks_are_used_only_where_they_are_the_same_tree(contract, vocabulary) -> None:
    prompt = "Patrol between the lab and the vending machine until you spot a backpack, then go home."
    m_core = NavigationSynthesizer(make_view(contract, vocabulary, True))
    b1 = NavigationSynthesizer(make_view(contract, vocabulary, False))
    with_rootstock = m_core.synthesize(prompt, start="nrg_entrance")
    assert m_core.rootstock == "patrol_and_return"
    assert _canonical(with_rootstock["root"]) == _canonical(b1.synthesize(prompt, start="nrg_entrance")["root"])
    assert b1.rootstock is None


def test_the_robot_is_learned_from_its_contract_only(contract, vocabulary) -> None:
    """Skills renamed and one missing: the same commands find them by role, and the missing one is said."""
    view = make_view(contract, vocabulary, False).model_dump()
    renamed = dict(view["skills"])
    renamed["DriveTo"] = renamed.pop("Navigate")
    renamed["Linger"] = renamed.pop("Wait")
    del renamed["Spin"]
    other = NavigationSynthesizer(ContractView.model_validate({**view, "skills": renamed}))
    tree = other.synthesize("Go to the lab, wait 5 seconds and come back.", start="nrg_entrance")
    assert [s for s, _ in skills(tree)] == ["DriveTo", "Linger", "DriveTo"]
    assert "turn in place" in refusal(other, "Spin around.")


def test_synthesis_is_fast(nav) -> None:
    import time

    prompt = ("Okay, first of all pop over to the lab, then do three laps between the kitchen and the elevator "
              "but skip the elevator on the second lap; if someone is in your way, pause, then carry on.")
    nav.synthesize(prompt, start="nrg_entrance")
    started = time.perf_counter()
    for _ in range(20):
        nav.synthesize(prompt, start="nrg_entrance")
    assert (time.perf_counter() - started) / 20 < 0.05


# --- our own sentences, run on the simulated Panther ------------------------------------------------

OWN = Suite.model_validate({
    "suite_name": "own_panther", "environment": "panther", "world_file": "world.yaml", "tasks": [
        {"id": "own_skip", "world": {"scenario": "quiet"},
         "task_prompt": "Tour the lab, the kitchen and the vending machine but leave out the kitchen, then head home.",
         "success": {"visited_in_order": ["lab_entrance", "vending_machine", "nrg_entrance"],
                     "not_visited": ["kitchen_entrance"], "returned_home": True}},
        {"id": "own_laps", "world": {"scenario": "quiet"},
         "task_prompt": "Do two laps between the staircase and the west hallway, then park at the lab.",
         "success": {"visited_in_order": ["staircase", "hallway_west", "staircase", "hallway_west", "lab_entrance"],
                     "max_counts": {"Navigate": 5}, "ended_at": "lab_entrance"}},
        {"id": "own_lap_skip", "world": {"scenario": "quiet"},
         "task_prompt": "Go round the lab and the vending machine three times, but on the last round don't bother "
                        "with the vending machine.",
         "success": {"visited_in_order": ["lab_entrance", "vending_machine", "lab_entrance", "vending_machine",
                                          "lab_entrance"], "max_counts": {"Navigate": 5}}},
        {"id": "own_wait_else", "world": {"scenario": "person_ahead_later"},
         "task_prompt": "Give a visitor up to 5 seconds to show up; if nobody turns up in that time, drive to the "
                        "kitchen.",
         "success": {"min_counts": {"WaitForDetection": 1}, "ended_at": "kitchen_entrance"}},
        {"id": "own_wait_then", "world": {"scenario": "person_ahead_later"},
         "task_prompt": "Wait at most half a minute for somebody to appear. If they do, keep your eyes on them until "
                        "they walk off; if not, go to the elevator.",
         "success": {"faced_person": True, "not_visited": ["elevator"]}},
        {"id": "own_retry", "world": {"scenario": "elevator_blocked"},
         "task_prompt": "Head for the elevator. Should it fail, reverse a little and have another try, four attempts "
                        "in all; if it still won't work, drive to the kitchen.",
         "success": {"gave_up_after_retries": {"goal": "elevator", "attempts": 4}, "min_counts": {"BackUp": 3},
                     "ended_at": "kitchen_entrance"}},
        {"id": "own_pause", "world": {"scenario": "person_crossing"},
         "task_prompt": "Drive over to the vending machine; if somebody is in your path, hold still until they're "
                        "gone, then keep driving.",
         "success": {"paused_while_detected": "person", "ended_at": "vending_machine"}},
        {"id": "own_stop", "world": {"scenario": "person_crossing"},
         "task_prompt": "Roll on to the elevator and halt as soon as you notice a person.",
         "success": {"stopped_after_detection": "person", "not_visited": ["elevator"]}},
        {"id": "own_spin", "world": {"scenario": "person_behind"},
         "task_prompt": "Turn slowly in place until a person comes into view, and then keep looking at them.",
         "success": {"detected": ["person"], "faced_person": True, "held_position_after_detection": "person"}},
        {"id": "own_typos", "world": {"scenario": "quiet"},
         "task_prompt": "pleese go to teh kitchn and then the lab",
         "success": {"visited_in_order": ["kitchen_entrance", "lab_entrance"], "ended_at": "lab_entrance"}},
        {"id": "own_repeat", "world": {"scenario": "quiet"},
         "task_prompt": "Visit the lab and then the kitchen, and do that three times in total.",
         "success": {"visited_in_order": ["lab_entrance", "kitchen_entrance"] * 3, "max_counts": {"Navigate": 6}}},
        {"id": "own_timed_patrol", "world": {"scenario": "quiet"},
         "task_prompt": "Patrol back and forth between the lab and the kitchen for 40 seconds and then come back here.",
         "success": {"visited_in_order": ["lab_entrance", "kitchen_entrance", "nrg_entrance"],
                     "min_counts": {"Navigate": 3}, "max_counts": {"Navigate": 8}, "returned_home": True}},
        {"id": "own_delay", "world": {"scenario": "quiet"},
         "task_prompt": "After 8 seconds, turn around; then drive forward 1.5 metres.",
         "success": {"min_counts": {"Wait": 1, "Spin": 1, "MoveForward": 1}, "min_distance_m": 1.4}},
        {"id": "own_each_visitor", "world": {"scenario": "two_visitors"},
         "task_prompt": "Stand guard by the entrance and face every visitor until they go away.",
         "success": {"faced_every_person": True, "held_position_after_detection": "person"}},
    ]})


@pytest.mark.parametrize("method", ["m-core", "b1"])
def test_our_own_sentences_on_the_simulated_panther(method) -> None:
    results = evaluate([OWN], EvalConfig(robot="panther", synth="offline", method=method))
    table = {r.id: (r.success, r.exec_status, r.unmet, r.reason) for r in results}
    assert all(r.success for r in results), table


def test_an_action_at_each_stop_follows_every_stop(nav, gate) -> None:
    tree = tree_of(nav, gate, "Visit the staircase and then the elevator, spin around once at each, then head home.")
    steps = [name for name, _ in skills(tree)]
    assert steps == ["Navigate", "Spin", "Navigate", "Spin", "Navigate"], steps
    assert refusal(nav, "Spin around at each.")  # no tour to do it at: refused, not guessed


def test_a_purpose_to_say_hi_is_the_facing_not_speech(nav, gate) -> None:
    tree = tree_of(nav, gate, "As soon as a person walks up, face them for a few seconds to say hello, then go to the elevator.")
    assert "HeadingController" in [name for name, _ in skills(tree)]
    assert "speech" in refusal(nav, "Announce to everyone that the elevator is broken.")


# --- capabilities of the navigation path, on sentences of our own ------------------------------------
# Routes defined in the command, giving up, directions, verbs of motion, "the entrance", negated
# reactions, resuming, greeting everyone who comes: each family by several sentences, trees through the
# real gate (M-Core and B1) and, below, run on the simulated Panther.


@pytest.mark.parametrize(("prompt", "expected"), [
    ("Our evening loop goes the staircase, then the west hallway. Run it twice, then head back home.",
     ["staircase", "hallway_west", "staircase", "hallway_west", "nrg_entrance"]),
    ("Two circuits please; each circuit is the lab and then the kitchen. After the last one, park by the stairs.",
     ["lab_entrance", "kitchen_entrance", "lab_entrance", "kitchen_entrance", "staircase"]),
    ("A lap means the lab then the elevator. Three laps please, and leave out the elevator on the last one.",
     ["lab_entrance", "elevator", "lab_entrance", "elevator", "lab_entrance"]),
    ("Do the north side round (kitchen, vending machine, elevator) but skip the vending machine, and come "
     "home when finished.", ["kitchen_entrance", "elevator", "nrg_entrance"]),
    ("Do the east wing round (kitchen, vending machine, east hallway) twice, then return home.",
     ["kitchen_entrance", "vending_machine", "hallway_east"] * 2 + ["nrg_entrance"]),
    ("Run the whole corridor twice (each pass = the west hallway, then the east hallway).",
     ["hallway_west", "hallway_east", "hallway_west", "hallway_east"]),
    ("Do three rounds of the west wing: staircase, then west hallway. Then go home.",
     ["staircase", "hallway_west"] * 3 + ["nrg_entrance"]),
    ("Make two rounds of elevator -> kitchen entrance.", ["elevator", "kitchen_entrance"] * 2),
])
def test_routes_defined_in_the_command(nav, gate, prompt, expected) -> None:
    tree = tree_of(nav, gate, prompt)
    unrolled = []

    def visit(node, times=1):
        if node.get("type") == "decorator" and node.get("decorator") == "Repeat":
            for _ in range(node["num_cycles"]):
                visit(node["child"])
            return
        if node.get("type") == "action" and node["action"] == "Navigate":
            unrolled.append(node["params"]["goal"])
        for child in node.get("children", []):
            visit(child)
        if "child" in node:
            visit(node["child"])
    visit(tree["root"])
    assert unrolled == expected, prompt


@pytest.mark.parametrize(("prompt", "quoted"), [
    ("Patrol the east wing.", "the east wing"),  # a route named but never defined
    ("Three rounds please; each round is the lab, then the kitchen. After the second one, go home.",
     "after the second one"),
    ("Patrol the lab and the kitchen, then go home.", "never ends"),
])
def test_routes_that_are_not_defined_are_refused(nav, prompt, quoted) -> None:
    assert quoted in refusal(nav, prompt)


def test_giving_up_ends_a_retry_and_what_follows_is_the_fallback(nav, gate) -> None:
    root = tree_of(nav, gate, "Head for the elevator. If it won't work, have another go, three goes in all, and "
                              "if that still fails give up on it and drive to the lab instead.")["root"]
    retry, give_up = root["children"]
    assert root["type"] == "Fallback" and retry["num_attempts"] == 3
    assert give_up["params"] == {"goal": "lab_entrance"}
    root = tree_of(nav, gate, "Try the stairs; after two failures, quit and come back here.")["root"]
    assert root["children"][0]["num_attempts"] == 2 and goals({"root": root["children"][1]}) == ["nrg_entrance"]
    root = tree_of(nav, gate, "Drive to the kitchen. If you fail to reach the kitchen three times, abort and "
                              "wait by the lab.")["root"]
    assert root["children"][0]["num_attempts"] == 3 and goals({"root": root["children"][1]}) == ["lab_entrance"]
    # no retry: "don't try again" is one attempt, the rest is the fallback
    root = tree_of(nav, gate, "Go to the stairs. If that does not work, do not try again, just come home.")["root"]
    assert root["type"] == "Fallback" and root["children"][0]["params"] == {"goal": "staircase"}


def test_giving_up_a_patrol_is_a_stop(nav, gate) -> None:
    root = tree_of(nav, gate, "Circle the kitchen and the elevator; the second you spot somebody, quit the patrol "
                              "and keep looking at them.")["root"]
    until, face = root["children"]
    assert until["type"] == "ReactiveFallback" and face["action"] == "HeadingController"
    timed = tree_of(nav, gate, "Patrol the lab and the staircase and stop after three minutes.")["root"]
    assert timed["decorator"] == "ForceSuccess" and timed["child"]["msec"] == 180000


@pytest.mark.parametrize(("prompt", "quoted"), [
    ("Go to the kitchen. Actually, forget it, go to the lab instead.", "forget it"),
    ("Go to the elevator; if it is blocked, give up on the kitchen and head home.", "give up on the kitchen"),
    ("Go to the lab. Give up after a minute.", "give up after a minute"),
])
def test_giving_up_on_nothing_is_refused(nav, prompt, quoted) -> None:
    assert quoted in refusal(nav, prompt)


def test_a_direction_before_a_destination_is_the_way_there(nav, gate) -> None:
    tree = tree_of(nav, gate, "Go west to the staircase, then back east to the vending machine.")
    assert goals(tree) == ["staircase", "vending_machine"]
    assert "read 'west' as the way to staircase" in nav.notes
    assert goals(tree_of(nav, gate, "Head on down to the lab and then over to the kitchen.")) == [
        "lab_entrance", "kitchen_entrance"]
    assert "compass direction" in refusal(nav, "Drive north for a bit.")
    assert "compass direction" in refusal(nav, "Spin east.")


@pytest.mark.parametrize(("prompt", "steps"), [
    ("Scoot ahead two metres, then trundle home.", [("MoveForward", {"distance": 2.0}), ("Navigate", {
        "goal": "nrg_entrance"})]),
    ("Roll back a little.", [("BackUp", {"distance": 0.5})]),
    ("Go back one metre and then spin around.", [("BackUp", {"distance": 1.0}), ("Spin", {"angle": 6.28})]),
    ("Creep backwards 40 centimetres.", [("BackUp", {"distance": 0.4})]),
    ("Stand at the lab for 3 seconds.", [("Navigate", {"goal": "lab_entrance"}), ("Wait", {"seconds": 3.0})]),
    ("Make your way up to the stairs.", [("Navigate", {"goal": "staircase"})]),
])
def test_more_verbs_of_motion(nav, gate, prompt, steps) -> None:
    assert skills(tree_of(nav, gate, prompt)) == steps


def test_come_back_in_a_bit_is_a_time_not_a_distance(nav, gate) -> None:
    assert [s for s, _ in skills(tree_of(nav, gate, "Go to the lab, then come back in a bit."))] == [
        "Navigate", "Navigate"]


def without_aliases(contract, vocabulary, *names: str) -> NavigationSynthesizer:
    view = make_view(contract, vocabulary, False).model_dump()
    aliases = {k: v for k, v in view["vocabulary"]["aliases"].items() if k not in names}
    return NavigationSynthesizer(ContractView.model_validate({**view, "vocabulary": {**view["vocabulary"],
                                                                                      "aliases": aliases}}))


def test_the_entrance_is_the_home_when_the_home_is_an_entrance(contract, vocabulary, gate, nav) -> None:
    # without the contract's own alias for it: the robot's home, said back
    other = without_aliases(contract, vocabulary, "the entrance")
    assert goals(tree_of(other, gate, "Stand at the entrance for five seconds.")) == ["nrg_entrance"]
    assert any("the robot's home" in n for n in other.notes)
    # without a home either: which one is asked
    neither = without_aliases(contract, vocabulary, "the entrance", "home")
    assert "say which one" in refusal(neither, "Go to the entrance.")
    # the entrance of a place is that place's entrance; a kind of entrance the map does not name is refused
    assert goals(tree_of(nav, gate, "Go to the entrance of the kitchen, then the entrance to the lab.")) == [
        "kitchen_entrance", "lab_entrance"]
    assert "say which one" in refusal(nav, "Go to the entrance near the kitchen.")
    assert "the side entrance" in refusal(nav, "Drive to the side entrance.")


@pytest.mark.parametrize("prompt", [
    "Go to the elevator and don't stop for anybody on the way.",
    "Drive to the elevator without waiting for people.",
    "Head to the elevator, keep going even if somebody is around.",
    "Go to the elevator even when people are in the way.",
    "Ignore everyone and drive to the elevator.",
])
def test_negated_reactions_are_a_plain_drive(nav, gate, prompt) -> None:
    assert skills(tree_of(nav, gate, prompt)) == [("Navigate", {"goal": "elevator"})]


def test_a_negated_reaction_and_a_reaction_contradict(nav) -> None:
    assert "contradicts" in refusal(nav, "Don't stop for people, but if someone blocks your way, wait.")
    assert "contradicts" in refusal(nav, "Drive to the lab; do not wait for anyone; wait for a person there.")


@pytest.mark.parametrize("prompt", [
    "Tour the kitchen and the elevator twice. Whenever somebody is in your way, wait for them to go, then carry on "
    "from where you stopped.",
    "Do two rounds of the kitchen and the elevator; when you run into someone, face them till they leave and then "
    "pick the tour up where you left off.",
    "Patrol the kitchen and the elevator; if a person blocks you, stop, and get back to patrolling once they're gone.",
])
def test_resuming_is_a_pause_not_a_pick(nav, gate, prompt) -> None:
    tree = tree_of(nav, gate, prompt)
    guarded = [n for n in walk(tree["root"]) if n.get("type") == "ReactiveSequence"]
    assert len(guarded) == 2 and all(g["children"][0]["decorator"] == "Inverter" for g in guarded)
    assert "manipulation" in refusal(nav, "Pick up the backpack by the lab.")


def test_greeting_everyone_who_comes_is_a_repeated_watch_and_face(nav, gate) -> None:
    for prompt in ("Post yourself at the lab and greet everybody who walks up by turning toward them.",
                   "Stand at the kitchen and greet people as they arrive.",
                   "Greet every guest at the vending machine."):
        root = tree_of(nav, gate, prompt)["root"]
        go, loop = root["children"]
        assert go["action"] == "Navigate" and loop["decorator"] == "Repeat" and loop["num_cycles"] == -1
        assert [s for s, _ in skills({"root": loop})] == ["WaitForDetection", "HeadingController"], prompt
    assert "speech" in refusal(nav, "Stand at the lab and greet everyone who comes in by saying good morning.")
    assert "gestures" in refusal(nav, "Greet everyone at the lab with a wave.")


def test_leave_to_turn_while_facing_is_no_step(nav, gate) -> None:
    tree = tree_of(nav, gate, "Wait for someone at the lab, and keep looking at them; turn if you need to.")
    assert "Spin" not in [s for s, _ in skills(tree)]
    assert "say whether" in refusal(nav, "Go to the lab, and back up if necessary.")


OWN_CAPABILITIES = Suite.model_validate({
    "suite_name": "own_panther_capabilities", "environment": "panther", "world_file": "world.yaml", "tasks": [
        {"id": "cap_route_defined", "world": {"scenario": "quiet"},
         "task_prompt": "Our evening loop goes the staircase, then the west hallway. Run it twice, then head back "
                        "home.",
         "success": {"visited_in_order": ["staircase", "hallway_west", "staircase", "hallway_west", "nrg_entrance"],
                     "max_counts": {"Navigate": 5}, "returned_home": True}},
        {"id": "cap_route_named_skip", "world": {"scenario": "quiet"},
         "task_prompt": "Do the north side round (kitchen, vending machine, elevator) but skip the vending machine, "
                        "and come home when finished.",
         "success": {"visited_in_order": ["kitchen_entrance", "elevator", "nrg_entrance"],
                     "not_visited": ["vending_machine"], "returned_home": True}},
        {"id": "cap_route_after_last", "world": {"scenario": "quiet"},
         "task_prompt": "Two circuits please; each circuit is the lab and then the kitchen. After the last one, park "
                        "by the stairs.",
         "success": {"visited_in_order": ["lab_entrance", "kitchen_entrance", "lab_entrance", "kitchen_entrance",
                                          "staircase"], "max_counts": {"Navigate": 5}, "ended_at": "staircase"}},
        {"id": "cap_give_up", "world": {"scenario": "elevator_blocked"},
         "task_prompt": "Head for the elevator. If it won't work, have another go, three goes in all, and if that "
                        "still fails give up on it and drive to the lab instead.",
         "success": {"gave_up_after_retries": {"goal": "elevator", "attempts": 3}, "ended_at": "lab_entrance"}},
        {"id": "cap_quit_patrol", "world": {"scenario": "patrol_visitors"},
         "task_prompt": "Circle the kitchen and the elevator; the second you spot somebody, quit the patrol and keep "
                        "looking at them.",
         "success": {"detected": ["person"], "faced_person": True, "held_position_after_detection": "person"}},
        {"id": "cap_direction", "world": {"scenario": "quiet"},
         "task_prompt": "Go west to the staircase, then back east to the vending machine.",
         "success": {"visited_in_order": ["staircase", "vending_machine"], "ended_at": "vending_machine"}},
        {"id": "cap_verbs", "world": {"scenario": "quiet"},
         "task_prompt": "Scoot ahead two metres, roll back a little, then trundle home.",
         "success": {"min_counts": {"MoveForward": 1, "BackUp": 1}, "returned_home": True}},
        {"id": "cap_entrance", "world": {"scenario": "quiet"},
         "task_prompt": "Stand at the entrance of the kitchen for three seconds, then go to the entrance.",
         "success": {"visited_in_order": ["kitchen_entrance", "nrg_entrance"], "min_counts": {"Wait": 1},
                     "returned_home": True}},
        {"id": "cap_no_pause", "world": {"scenario": "person_crossing"},
         "task_prompt": "Go to the elevator and don't stop for anybody on the way.",
         "success": {"visited_in_order": ["elevator"], "max_counts": {"Navigate": 1, "Wait": 0}}},
        {"id": "cap_resume", "world": {"scenario": "patrol_visitors"},
         "task_prompt": "Tour the kitchen and the elevator twice. Whenever somebody is in your way, wait for them to "
                        "go, then carry on from where you stopped.",
         "success": {"visited_in_order": ["kitchen_entrance", "elevator", "kitchen_entrance", "elevator"],
                     "paused_while_detected": "person"}},
        {"id": "cap_search_gives_up", "world": {"scenario": "quiet"},
         "task_prompt": "Look around for a backpack at the kitchen; if you don't find one in 10 seconds, go home.",
         "success": {"visited_in_order": ["kitchen_entrance", "nrg_entrance"], "min_counts": {"Spin": 1},
                     "returned_home": True}},
        {"id": "cap_greet_everyone", "world": {"scenario": "two_visitors"},
         "task_prompt": "Post yourself at the entrance and greet everybody who walks up by turning toward them.",
         "success": {"greeted_every_person": True, "min_counts": {"HeadingController": 2}}},
    ]})


@pytest.mark.parametrize("method", ["m-core", "b1"])
def test_the_capabilities_on_the_simulated_panther(method) -> None:
    results = evaluate([OWN_CAPABILITIES], EvalConfig(robot="panther", synth="offline", method=method))
    table = {r.id: (r.success, r.exec_status, r.unmet, r.reason) for r in results}
    assert all(r.success for r in results), table


@pytest.mark.parametrize(("prompt", "expected"), [
    # a failure's recovery is kept, in order, before what follows it
    ("Go to the elevator; if it fails, back up and go home.", ["Navigate", "BackUp", "Navigate"]),
    # a description in parentheses is no stop
    ("Go to the lab (the one near the kitchen).", ["Navigate"]),
    # places listed after a patrol are more of its stops, not steps after a patrol that never ends
    ("Patrol the kitchen, then the vending machine.", ["Navigate", "Navigate"]),
    # "once they have left" waits for it
    ("Go to the lab. Once the visitor has left, go home.", ["Navigate", "CheckDetection", "Wait", "Navigate"]),
    # "the next visitor" is a person to wait for
    ("Wait for the next visitor and face them.", ["WaitForDetection", "HeadingController"]),
    # "each entrance" is every entrance, not the one "the entrance" names
    ("Visit each entrance once, then park by the vending machine.", ["Navigate"] * 4),
    # "if you can't get there" is a condition, not "if you can"
    ("Go to the vending machine, and if you can't get there after two tries, give up and come back here.",
     ["Navigate", "Navigate"]),
])
def test_readings_that_used_to_drop_meaning(nav, gate, prompt, expected) -> None:
    assert [s for s, _ in skills(tree_of(nav, gate, prompt))] == expected, prompt


def test_a_round_said_with_its_stops_is_what_a_pause_guards(nav, gate) -> None:
    for prompt in ("Do the usual round (lab, kitchen). If someone blocks you, wait, then carry on.",
                   "Make your way to the kitchen, then over to the lab. If anyone is in the corridor, just wait for "
                   "them to pass."):
        guarded = [n for n in walk(tree_of(nav, gate, prompt)["root"]) if n.get("type") == "ReactiveSequence"]
        assert [g["children"][1]["params"]["goal"] for g in guarded] == ["lab_entrance", "kitchen_entrance"] or [
            g["children"][1]["params"]["goal"] for g in guarded] == ["kitchen_entrance", "lab_entrance"], prompt


def test_a_greeting_for_a_while_then_more(nav, gate) -> None:
    root = tree_of(nav, gate, "Head over to the vending machine and stand there greeting whoever comes by, for a "
                              "minute, then come home.")["root"]
    go, timed, back = root["children"]
    assert go["params"] == {"goal": "vending_machine"} and back["params"] == {"goal": "nrg_entrance"}
    assert timed["child"]["msec"] == 60000 and timed["child"]["child"]["num_cycles"] == -1


@pytest.mark.parametrize(("prompt", "quoted"), [
    ("Go halfway to the lab.", "halfway"),
    ("Drive to the building entrance.", "the building entrance"),
    ("Go to the lab and don't stop; if someone is in your way, wait.", "contradicts"),
])
def test_more_refusals_that_quote_the_words(nav, prompt, quoted) -> None:
    assert quoted in refusal(nav, prompt)


def test_until_told_to_stop_is_forever(nav, gate) -> None:
    root = tree_of(nav, gate, "Patrol the lab and the kitchen until I tell you to stop.")["root"]
    assert root["decorator"] == "Repeat" and root["num_cycles"] == -1


@pytest.mark.parametrize("prompt", [
    "Visit the supply room, the lab and the kitchen.",
    "Patrol the supply room and the lab.",
    "Tour the server room, then the kitchen.",
    "Go to the lab and then visit the copy room.",
])
def test_a_place_the_map_does_not_have_is_never_dropped(nav, prompt) -> None:
    assert "waypoint" in refusal(nav, prompt)


def test_not_giving_up_is_trying_until_it_works(nav, gate) -> None:
    assert tree_of(nav, gate, "Go to the elevator and don't give up.")["root"]["num_attempts"] == -1
    assert tree_of(nav, gate, "Go to the elevator; if it fails, don't give up.")["root"]["num_attempts"] == -1
    # a number of attempts said with it wins
    assert tree_of(nav, gate, "Go to the elevator, and if it fails, don't give up: try again three "
                              "times.")["root"]["num_attempts"] == 3


def test_a_place_after_after_comes_first(nav, gate) -> None:
    assert goals(tree_of(nav, gate, "Don't forget to come back home after the lab.")) == ["lab_entrance",
                                                                                          "nrg_entrance"]
    assert goals(tree_of(nav, gate, "Go to the kitchen. After the lab, go home.")) == [
        "kitchen_entrance", "lab_entrance", "nrg_entrance"]


def test_a_search_with_a_time_limit_and_an_else_branch(nav, gate) -> None:
    root = tree_of(nav, gate, "Spin until you see a chair; if you don't see one within 15 seconds, go to the lab.")["root"]
    limited, otherwise = root["children"]
    assert root["type"] == "Fallback" and limited["decorator"] == "Timeout" and limited["msec"] == 15000
    assert limited["child"]["type"] == "ReactiveFallback" and otherwise["params"] == {"goal": "lab_entrance"}


@pytest.mark.parametrize("prompt, want", [
    ("Go to the lab and then find your way back to where you started.", ["lab_entrance", "nrg_entrance"]),
    ("Make your way back to where you started.", ["nrg_entrance"]),
])
def test_finding_or_making_your_way_back_is_a_return(nav, gate, prompt: str, want: list[str]) -> None:
    tree = tree_of(nav, gate, prompt, start="nrg_entrance")
    assert "Spin" not in [skill for skill, _ in skills(tree)], skills(tree)
    assert goals(tree) == want


def test_do_the_same_at_another_place_is_that_action_there(nav, gate) -> None:
    tree = tree_of(nav, gate, "At the lab do one full turn on the spot, then do the same at the kitchen, then go home.")
    assert goals(tree) == ["lab_entrance", "kitchen_entrance", "nrg_entrance"]
    assert [skill for skill, _ in skills(tree)].count("Spin") == 2, skills(tree)


@pytest.mark.parametrize("prompt", [
    "Get to the lab within twenty seconds. If you're not there by then, go to the elevator instead.",
    "You've got twenty seconds to reach the lab; if you're not there by then, head to the elevator.",
])
def test_a_deadline_on_a_drive_and_what_to_do_when_it_passes(nav, gate, prompt: str) -> None:
    tree = tree_of(nav, gate, prompt)
    root = tree["root"]
    assert root.get("type") == "Fallback" or root.get("control") == "Fallback" or "Fallback" in json.dumps(root)[:40], root
    assert "Timeout" in json.dumps(root) and "ForceSuccess" not in json.dumps(root), root
    assert goals(tree) == ["lab_entrance", "elevator"]


def test_a_failed_drive_after_a_delay_is_not_a_watch_for_someone(nav, gate) -> None:
    tree = tree_of(nav, gate, "Wait five seconds, then try the lab; if you can't get there, go home.")
    assert "WaitForDetection" not in [skill for skill, _ in skills(tree)], skills(tree)


def test_someone_stepping_in_front_is_seen(nav, gate) -> None:
    tree = tree_of(nav, gate, "Drive to the elevator. If anybody steps in front of you, stop and stay stopped.")
    assert "CheckDetection" in [skill for skill, _ in skills(tree)], skills(tree)


def test_both_ends_of_a_corridor(nav, gate) -> None:
    tree = tree_of(nav, gate, "Drive to the east and west ends of the hallway, then come home.")
    assert goals(tree) == ["hallway_east", "hallway_west", "nrg_entrance"]


def test_why_a_visitor_comes_is_not_where_to_go(nav, gate) -> None:
    tree = tree_of(nav, gate, "Wait at the lab until someone comes to collect a parcel, keep your camera on them, then go home.")
    assert goals(tree) == ["lab_entrance", "nrg_entrance"]
    assert "HeadingController" in [skill for skill, _ in skills(tree)], skills(tree)


def test_a_drive_after_the_gated_steps_happens_either_way(nav, gate) -> None:
    tree = tree_of(nav, gate, "Drive to the staircase. If someone is there, face them for a bit, then head to the elevator.")
    top = [c for c in tree["root"].get("children", [])]
    assert top and top[-1].get("action") == "Navigate" and top[-1]["params"]["goal"] == "elevator", tree["root"]


@pytest.mark.parametrize("prompt", ["Go to the lab; if your path is obstructed, go to the kitchen instead.",
                                    "Head to the lab and if you end up stuck, try the kitchen."])
def test_a_blocked_way_is_a_failed_drive(nav, gate, prompt: str) -> None:
    tree = tree_of(nav, gate, prompt)
    assert goals(tree) == ["lab_entrance", "kitchen_entrance"] and "Fallback" in json.dumps(tree["root"]), tree["root"]


def test_base_is_home(nav, gate) -> None:
    assert goals(tree_of(nav, gate, "Visit the vending machine and then return to base.")) == ["vending_machine", "nrg_entrance"]


@pytest.mark.parametrize("prompt, expected", [
    ("Before heading to the elevator, swing by the staircase.", ["staircase", "elevator"]),
    ("Before you visit the lab, drop by the vending machine and then the kitchen.",
     ["vending_machine", "kitchen_entrance", "lab_entrance"]),
])
def test_a_sentence_that_opens_with_before_does_that_last(nav, gate, prompt: str, expected: list[str]) -> None:
    assert goals(tree_of(nav, gate, prompt)) == expected


def test_a_wait_each_time_is_part_of_every_round(nav, gate) -> None:
    tree = tree_of(nav, gate, "Swing past the vending machine twice, pausing 4 seconds each time.")
    body = json.dumps(tree["root"])
    assert "RetryUntilSuccessful" not in body and "ForceFailure" not in body, tree["root"]
    assert ("Wait", {"seconds": 4.0}) in [(s, {k: v for k, v in p.items() if k == "seconds"}) for s, p in skills(tree)]


def test_a_failure_in_the_next_sentence_is_of_the_fallback_drive(nav, gate) -> None:
    tree = tree_of(nav, gate, "Head for the lab. If you can't reach it, try the kitchen. If that doesn't work either, come home.")
    assert goals(tree) == ["lab_entrance", "kitchen_entrance", "nrg_entrance"]


@pytest.mark.parametrize("prompt, timeout", [
    ("Drive to the vending machine and remain there until a person turns up.", None),
    ("Go to the staircase and stay there until someone shows up, but no longer than 45 seconds.", 45.0),
])
def test_staying_until_someone_comes_waits_there(nav, gate, prompt: str, timeout: float | None) -> None:
    tree = tree_of(nav, gate, prompt)
    waits = [p for s, p in skills(tree) if s == "WaitForDetection"]
    assert len(waits) == 1 and waits[0].get("timeout") == timeout, skills(tree)
    assert "ReactiveFallback" not in json.dumps(tree["root"]), tree["root"]


@pytest.mark.parametrize("prompt, expected", [
    ("Drive to the staircase, the lab and the elevator, in the opposite order.", ["elevator", "lab_entrance", "staircase"]),
    ("Tour the vending machine and then the kitchen, the other way round.", ["kitchen_entrance", "vending_machine"]),
])
def test_the_stops_in_reverse_order(nav, gate, prompt: str, expected: list[str]) -> None:
    tree = tree_of(nav, gate, prompt)
    assert goals(tree) == expected and "BackUp" not in [s for s, _ in skills(tree)], skills(tree)


def test_a_sighting_at_a_place_is_checked_there(nav, gate) -> None:
    tree = tree_of(nav, gate, "If there's a backpack at the vending machine, come home; otherwise wait there.")
    names = [s for s, _ in skills(tree)]
    assert goals(tree)[0] == "vending_machine" and names.index("Navigate") < names.index("CheckDetection"), skills(tree)


def test_after_you_get_somewhere_goes_there_first(nav, gate) -> None:
    assert goals(tree_of(nav, gate, "After you reach the elevator, spin once and come back.")) == ["elevator", "nrg_entrance"]


def test_a_condition_after_a_step_gates_that_step(nav, gate) -> None:
    tree = tree_of(nav, gate, "Turn half a circle if there's a chair in front of you, otherwise head to the lab.")
    root = tree["root"]
    assert root.get("type") == "Fallback" or "Fallback" in json.dumps(root)[:60], root
    first = json.dumps(root).index("CheckDetection")
    assert first < json.dumps(root).index("Spin") < json.dumps(root).index("lab_entrance"), root


def test_a_blocked_place_with_no_drive_before_is_tried_first(nav, gate) -> None:
    tree = tree_of(nav, gate, "If the lab is unreachable, go to the kitchen instead.")
    assert goals(tree) == ["lab_entrance", "kitchen_entrance"] and "Fallback" in json.dumps(tree["root"])


def test_until_a_duration_passes_is_a_time_limit(nav, gate) -> None:
    tree = tree_of(nav, gate, "Keep circling between the elevator and the stairs until three minutes have passed.")
    assert "Timeout" in json.dumps(tree["root"]) and "180000" in json.dumps(tree["root"]), tree["root"]


def test_a_stop_on_the_way_comes_before_the_destination(nav, gate) -> None:
    assert goals(tree_of(nav, gate, "Head over to the lab, stopping at the staircase along the way.")) == ["staircase", "lab_entrance"]


def test_a_wait_at_every_stop_visits_each(nav, gate) -> None:
    tree = tree_of(nav, gate, "Linger at each of the entrances for 4 seconds.")
    assert goals(tree) == ["kitchen_entrance", "lab_entrance", "nrg_entrance"]
    assert [s for s, _ in skills(tree)].count("Wait") == 3, skills(tree)


def test_in_a_loop_repeats(nav, gate) -> None:
    tree = tree_of(nav, gate, "Drive between the elevator and the staircase in a loop until you spot a chair.")
    assert "Repeat" in json.dumps(tree["root"]) or "KeepRunningUntilFailure" in json.dumps(tree["root"]), tree["root"]


def test_a_title_before_a_colon_is_the_topic(nav, gate) -> None:
    tree = tree_of(nav, gate, "Morning check please: the vending machine, then the lab, and come back.")
    assert goals(tree) == ["vending_machine", "lab_entrance", "nrg_entrance"]
    assert any("topic" in n for n in nav.notes), nav.notes
    looping = tree_of(nav, gate, "Patrol: the elevator and the stairs until you see a chair.")
    assert "Repeat" in json.dumps(looping["root"]), looping["root"]


@pytest.mark.parametrize("prompt", ["When someone turns up at the lab, track them for 8 seconds.",
                                    "Once a person arrives, follow them with the camera for 8 seconds."])
def test_tracking_someone_for_a_while_faces_them(nav, gate, prompt: str) -> None:
    assert "HeadingController" in [s for s, _ in skills(tree_of(nav, gate, prompt))]


def test_having_a_quick_look_around_is_a_search(nav, gate) -> None:
    tree = tree_of(nav, gate, "Pop over to the staircase and have a quick look around for a backpack.")
    assert goals(tree) == ["staircase"] and "CheckDetection" in [s for s, _ in skills(tree)]


# --- corrections, chatter, looks with their cases, timed searches (sentences of our own) ------------


@pytest.mark.parametrize("prompt, expected", [
    ("Head to the staircase, no sorry, the elevator, then come home.", ["elevator", "nrg_entrance"]),
    ("Go to the kitchen, I mean the lab.", ["lab_entrance"]),
    ("Drive to the lab, no wait, drive to the staircase instead, and then home.", ["staircase", "nrg_entrance"]),
    ("Go to the elevator, wait there four seconds, then the stairs.", ["elevator", "staircase"]),
])
def test_a_correction_set_off_by_commas_replaces_what_it_follows(nav, gate, prompt: str, expected: list[str]) -> None:
    assert goals(tree_of(nav, gate, prompt)) == expected


def test_small_talk_that_names_nothing_is_chatter(nav, gate) -> None:
    tree = tree_of(nav, gate, "Hope your day is going well! Please drive to the vending machine.")
    assert goals(tree) == ["vending_machine"] and any("chatter" in n for n in nav.notes), nav.notes


def test_a_bare_not_before_a_verb_rules_the_place_out(nav, gate) -> None:
    tree = tree_of(nav, gate, "Go to the lab, after go to the stairs. Not go to kitchen.")
    assert goals(tree) == ["lab_entrance", "staircase"]


def test_a_counted_round_before_a_colon_takes_the_list_after_it(nav, gate) -> None:
    tree = tree_of(nav, gate, "Three loops please: the stairs, then the elevator, that's one loop.")
    assert json.dumps(tree["root"]).count('"num_cycles": 3') == 1 and goals(tree) == ["staircase", "elevator"], tree["root"]


def test_a_pause_said_at_a_stop_of_the_trip_is_made_there(nav, gate) -> None:
    tree = tree_of(nav, gate, "Run to the elevator and back twice, waiting 3 seconds at the elevator each time.")
    names = [s for s, _ in skills(tree)]
    assert goals(tree) == ["elevator", "nrg_entrance"] and names.index("Wait") == names.index("Navigate") + 1, skills(tree)


def test_once_more_without_a_place_repeats_the_trip(nav, gate) -> None:
    again = tree_of(nav, gate, "Drive to the lab and come back, and then once more.")
    assert '"num_cycles": 2' in json.dumps(again["root"]), again["root"]
    stop = tree_of(nav, gate, "Visit the kitchen, then the stairs, then the kitchen once more.")
    assert goals(stop) == ["kitchen_entrance", "staircase", "kitchen_entrance"], stop["root"]


def test_the_then_drive_of_a_case_whose_other_case_follows_is_part_of_it(nav, gate) -> None:
    tree = tree_of(nav, gate, "Go to the lab and wait up to 20 seconds for someone. If they come, face them, then go "
                              "home. If nobody comes, drive to the elevator.")
    root = json.dumps(tree["root"])
    assert root.index("nrg_entrance") < root.index("elevator") and goals(tree)[-1] == "elevator", tree["root"]
    assert tree["root"]["children"][-1]["type"] == "Fallback", tree["root"]


def test_a_person_spotted_on_the_way_stops_the_drive_when_nothing_drives_on(nav, gate) -> None:
    tree = tree_of(nav, gate, "Make your way to the staircase. If you see somebody on the way, hold still and watch them. "
                              "No more driving after that.")
    assert tree["root"]["children"][0]["type"] == "ReactiveFallback", tree["root"]
    assert "HeadingController" in [s for s, _ in skills(tree)]


def test_a_look_for_something_takes_its_cases_from_the_conditions_after_it(nav, gate) -> None:
    tree = tree_of(nav, gate, "Drive to the kitchen and check for a chair. If there is one, stay. If not, go to the lab.")
    assert goals(tree) == ["kitchen_entrance", "lab_entrance"]
    fallback = tree["root"]["children"][-1]
    assert fallback["type"] == "Fallback" and fallback["children"][0]["action"] == "CheckDetection", tree["root"]
    arrival = tree_of(nav, gate, "Go to the staircase. If there is a backpack, stay there; if not, come home.")
    assert arrival["root"]["children"][0] == {"type": "action", "action": "Navigate", "params": {"goal": "staircase"},
                                              **{k: v for k, v in arrival["root"]["children"][0].items()
                                                 if k not in ("type", "action", "params")}}, arrival["root"]


@pytest.mark.parametrize("prompt", ["If you can't see anyone at the lab, go home.",
                                    "Go to the lab. If you see nobody there, go home.",
                                    "Go to the lab. If nobody is there, go home."])
def test_nobody_there_is_checked_on_arrival(nav, gate, prompt: str) -> None:
    tree = tree_of(nav, gate, prompt)
    root = json.dumps(tree["root"])
    assert goals(tree) == ["lab_entrance", "nrg_entrance"] and "CheckDetection" in root, tree["root"]
    assert root.index("CheckDetection") < root.index("nrg_entrance"), tree["root"]


def test_a_timed_search_has_a_found_and_a_not_found_case(nav, gate) -> None:
    tree = tree_of(nav, gate, "Turn right and look for a chair, 15 seconds at most. If you find one, go to the lab; "
                              "if you don't, go to the kitchen.")
    root = json.dumps(tree["root"])
    assert '"msec": 15000' in root and root.count("Spin") == 1 and '"direction": "right"' in root, tree["root"]
    assert root.index("lab_entrance") < root.index("kitchen_entrance") and tree["root"]["type"] == "Fallback", tree["root"]


def test_an_adjective_the_detector_cannot_tell_is_said_back(nav, gate) -> None:
    tree_of(nav, gate, "Go to the elevator and look for a blue backpack.")
    assert any("'blue' is not checked" in n for n in nav.notes), nav.notes


def test_a_wait_then_a_sighting_in_that_time_is_a_watch_with_that_limit(nav, gate) -> None:
    tree = tree_of(nav, gate, "Drive to the staircase and wait there 20 s. If a backpack turns up during that time, "
                              "come home; otherwise head to the lab.")
    waits = [p for s, p in skills(tree) if s == "WaitForDetection"]
    assert waits == [{"class": "backpack", "timeout": 20.0}] and "Wait" not in [s for s, _ in skills(tree)], skills(tree)


def test_the_robots_name_degrees_and_no_limit(nav, gate) -> None:
    assert goals(tree_of(nav, gate, "Hey Panther, drive to the lab.")) == ["lab_entrance"]
    assert ("Spin", {"angle": 1.57}) in skills(tree_of(nav, gate, "turn 90 and wait"))
    unlimited = tree_of(nav, gate, "Stay here as long as it takes for a visitor, then go to the kitchen.")
    assert [p for s, p in skills(unlimited) if s == "WaitForDetection"] == [{"class": "person"}], skills(unlimited)


@pytest.mark.parametrize("prompt", ["Try the kitchen twice; if both fail, go home.",
                                    "Within a minute, visit the lab and the stairs; if you run out of time, go home.",
                                    "Head to the elevator, but if it takes longer than 25 seconds, go to the stairs instead."])
def test_the_failure_and_time_out_cases_have_their_alternative(nav, gate, prompt: str) -> None:
    tree = tree_of(nav, gate, prompt)
    assert tree["root"]["type"] == "Fallback" and goals(tree)[-1] in ("nrg_entrance", "staircase"), tree["root"]


def test_checking_whether_someone_is_at_a_place_goes_there_and_looks(nav, gate) -> None:
    tree = tree_of(nav, gate, "Could you go check whether anybody is at the vending machine? If so, face them. If not, come home.")
    assert goals(tree) == ["vending_machine", "nrg_entrance"], tree["root"]
    names = [s for s, _ in skills(tree)]
    assert names.index("CheckDetection") < names.index("HeadingController"), names


def test_a_correction_in_the_next_sentence_and_an_agreeing_echo(nav, gate) -> None:
    assert goals(tree_of(nav, gate, "Go to the elevator. No wait, the staircase. Yes, the staircase.")) == ["staircase"]


def test_the_first_place_is_the_plans_first_stop(nav, gate) -> None:
    assert goals(tree_of(nav, gate, "Visit the kitchen, then the elevator, then go back to the first stop.")) == [
        "kitchen_entrance", "elevator", "kitchen_entrance"]


def test_greeting_for_a_while_is_a_time_limited_loop(nav, gate) -> None:
    tree = tree_of(nav, gate, "For the next two minutes, stay at the entrance and face everyone who walks in.")
    root = json.dumps(tree["root"])
    assert '"msec": 120000' in root and '"num_cycles": -1' in root and '"Wait"' not in root, tree["root"]
    then = tree_of(nav, gate, "Wait 10 seconds, then face anyone who comes.")
    assert ("Wait", {"seconds": 10.0}) in skills(then), skills(then)


def test_before_that_is_before_the_step_said_last(nav, gate) -> None:
    assert goals(tree_of(nav, gate, "Before going to the lab, stop at the kitchen. And before that, the stairs.")) == [
        "staircase", "kitchen_entrance", "lab_entrance"]


def test_keep_doing_that_until_repeats_without_a_count(nav, gate) -> None:
    tree = tree_of(nav, gate, "Turn a full circle, wait 3 seconds, and keep doing that until you spot a chair.")
    assert '"num_cycles": -1' in json.dumps(tree["root"]), tree["root"]


def test_a_stop_after_a_duration_starts_the_next_stop(nav, gate) -> None:
    tree = tree_of(nav, gate, "Lab, wait 5 s, elevator, wait 5 s, home.")
    assert [s for s, _ in skills(tree)] == ["Navigate", "Wait", "Navigate", "Wait", "Navigate"], skills(tree)
