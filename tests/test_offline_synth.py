"""The offline synthesizer against the real contract, the real gate and the real simulator.

Every suite task is synthesized in both configurations — M-Core (rootstocks published) and B1
(skills and operators only) — and its first tree must pass the gate (Valid@1); every tree is then
executed on PyRoboSim with the task's world variant and scored on the world afterwards (Success).
Refusal tasks succeed when no tree is made and the reason is given. Thresholds are what the
synthesizer reaches today, so a regression fails; the per-suite table is printed either way.

Held-out prompts at the end were written before the parser was tuned and never tuned on; they
measure language nobody wrote a rule for, and the assertion there is only the level first reached.
"""

from __future__ import annotations

import copy
import json
import statistics
import time
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from console.agent.offline import OfflineSynthesizer, Synthesis
from console.contract_view import ContractView
from robot.backends.pyrobosim import PyRoboSimBackend
from robot.contract import Contract
from robot.gate import Gate
from robot.runtime import Execution
from robot.world import WorldState, WorldVariant, WorldVocabulary

SUITES_DIR = Path(__file__).resolve().parents[1] / "suites"
SUITE_NAMES = ("core", "lang", "ooc", "stretch")
CONFIGS = ("M-Core", "B1")

#: (Valid@1, Success) each configuration must reach per suite.
THRESHOLDS: dict[str, tuple[float, float]] = {
    "core": (1.0, 1.0),
    "lang": (1.0, 1.0),
    "ooc": (1.0, 1.0),
    "stretch": (1.0, 1.0),
}

TASK_KEYS = {"id", "task_prompt", "archetype", "variation", "expect", "world", "success", "required"}
SUCCESS_KEYS = {"must_hold_category", "must_place_category_at", "robot_at", "not_holding"}
STATIC_KEYS = {"actions", "locations", "must_use_memory_sequence", "must_use_selector"}


# ---------------------------------------------------------------------------- fixtures


def make_view(contract: Contract, vocabulary: WorldVocabulary, rootstocks: bool) -> ContractView:
    """The contract as the console receives it over MCP (rootstocks={} is the B1 configuration)."""
    c = contract.model_dump()
    return ContractView(
        robot="pyrobosim",
        skills=c["skills"],
        operators={k: o for k, o in c["operators"].items() if o["permitted"]},
        rootstocks=c["rootstocks"] if rootstocks else {},
        vocabulary={**vocabulary.model_dump(), "aliases": c["aliases"]},
    )


@pytest.fixture(scope="module")
def synths(contract: Contract, vocabulary: WorldVocabulary) -> dict[str, OfflineSynthesizer]:
    return {"M-Core": OfflineSynthesizer(make_view(contract, vocabulary, True)),
            "B1": OfflineSynthesizer(make_view(contract, vocabulary, False))}


@pytest.fixture(scope="module")
def runner(shared_backend: PyRoboSimBackend, gate: Gate, vocabulary: WorldVocabulary) -> TaskRunner:
    return TaskRunner(shared_backend, gate, vocabulary)  # it resets the world for every task


def load_suite(name: str) -> dict[str, Any]:
    return yaml.safe_load((SUITES_DIR / f"{name}.yaml").read_text())


# ---------------------------------------------------------------------------- scoring


def at_place(spawn: str | None, place: str, vocabulary: WorldVocabulary) -> bool:
    """A spawn is at a place if it is the place or one of the location's spawns."""
    return spawn is not None and (spawn == place or vocabulary.spawn_parents.get(spawn) == place)


def success_problems(success: dict[str, Any], world: WorldState, vocabulary: WorldVocabulary) -> list[str]:
    """What is wrong with the world after a run, per the task's success conditions (empty: success)."""
    problems: list[str] = []
    if "must_hold_category" in success and world.held_category != success["must_hold_category"]:
        problems.append(f"holds {world.held_category}, not {success['must_hold_category']}")
    placements = success.get("must_place_category_at") or []
    for cond in placements if isinstance(placements, list) else [placements]:
        count = sum(1 for o in world.objects.values()
                    if o.category == cond["category"] and at_place(o.location, cond["location"], vocabulary))
        if count < cond.get("count", 1):
            problems.append(f"{count} {cond['category']} at {cond['location']}, want {cond.get('count', 1)}")
    if "robot_at" in success:
        where = success["robot_at"]
        ok = (world.robot_room == where if where in vocabulary.rooms
              else at_place(world.robot_location, where, vocabulary))
        if not ok:
            problems.append(f"robot at {world.robot_room}/{world.robot_location}, not {where}")
    if success.get("not_holding") and world.held_object is not None:
        problems.append(f"still holds {world.held_object}")
    return problems


def walk(node: dict[str, Any]):
    yield node
    for child in node.get("children", []):
        yield from walk(child)
    if "child" in node:
        yield from walk(node["child"])


def static_problems(required: dict[str, Any], tree: dict[str, Any]) -> list[str]:
    """The task's static requirements on the tree itself (skills used, places named, structure)."""
    nodes = list(walk(tree["root"]))
    actions = {n["action"] for n in nodes if n["type"] == "action"}
    values = {v for n in nodes if n["type"] == "action" for v in n.get("params", {}).values()}
    composites = [n for n in nodes if n["type"] in ("sequence", "selector")]
    problems = [f"no {a} action" for a in required.get("actions", []) if a not in actions]
    problems += [f"{loc} never named" for loc in required.get("locations", []) if loc not in values]
    if required.get("must_use_memory_sequence") and not any(
            n["type"] == "sequence" and n.get("memory") for n in nodes):
        problems.append("no memory sequence")
    has_selector = any(n["type"] == "selector" for n in nodes)
    if "must_use_selector" in required and has_selector != required["must_use_selector"]:
        problems.append("selector " + ("missing" if required["must_use_selector"] else "not expected"))
    if any(not n.get("memory", True) for n in composites):
        problems.append("a memoryless composite")
    return problems


def shape(node: Any) -> Any:
    """The tree without names: what it does."""
    if isinstance(node, dict):
        return {k: shape(v) for k, v in node.items() if k != "name"}
    if isinstance(node, list):
        return [shape(v) for v in node]
    return node


class TaskRunner:
    """Validates and executes trees, caching executions by (tree shape, world variant): node names
    do not change what the robot does, and the simulator is seeded, so one run per shape suffices."""

    def __init__(self, backend: PyRoboSimBackend, gate: Gate, vocabulary: WorldVocabulary) -> None:
        self.backend, self.gate, self.vocabulary = backend, gate, vocabulary
        self._runs: dict[str, tuple[str, WorldState]] = {}

    def score(self, task: dict[str, Any], result: Synthesis) -> tuple[bool, bool, str]:
        """(valid at first attempt, success, why not)."""
        if task.get("expect", "bt") == "refusal":
            refused = result.tree is None and bool(result.refusal)
            return refused, refused, "" if refused else "made a tree for an out-of-contract request"
        if result.tree is None:
            return False, False, f"refused: {result.refusal}"
        verdict = self.gate.validate(result.tree)
        if not verdict.valid:
            return False, False, "invalid: " + "; ".join(str(e) for e in verdict.errors)
        problems = static_problems(task.get("required", {}).get("static", {}), result.tree)
        key = json.dumps([shape(result.tree), task.get("world", {})], sort_keys=True)
        if key not in self._runs:
            self.backend.reset(WorldVariant(**task.get("world", {})))
            run = Execution(verdict.tree, self.backend, verdict.tree_id, keep_trace=False).run()
            assert run.world_after is not None
            self._runs[key] = (run.status, run.world_after)
        status, world = self._runs[key]
        problems += success_problems(task["success"], world, self.vocabulary)
        return True, not problems, f"{status}: {'; '.join(problems)}" if problems else ""


# ---------------------------------------------------------------------------- suites


@pytest.mark.parametrize("name", SUITE_NAMES)
def test_suite_files_follow_the_published_format(name: str, vocabulary: WorldVocabulary) -> None:
    suite = load_suite(name)
    assert set(suite) <= {"suite_name", "environment", "world_file", "runtime", "tasks"}
    assert suite["suite_name"] == name and suite["environment"] == "pyrobosim"
    ids = [t["id"] for t in suite["tasks"]]
    assert len(ids) == len(set(ids))
    places = set(vocabulary.rooms) | set(vocabulary.locations) | set(vocabulary.spawns)
    for task in suite["tasks"]:
        assert set(task) <= TASK_KEYS, task["id"]
        assert {"id", "task_prompt", "archetype"} <= set(task), task["id"]
        assert task.get("expect", "bt") in ("bt", "refusal")
        WorldVariant(**task.get("world", {}))
        if task.get("expect", "bt") == "bt":
            assert task["success"] and set(task["success"]) <= SUCCESS_KEYS, task["id"]
            if "robot_at" in task["success"]:
                assert task["success"]["robot_at"] in places, task["id"]
        assert set(task.get("required", {}).get("static", {})) <= STATIC_KEYS, task["id"]


def test_suite_sizes() -> None:
    core = load_suite("core")["tasks"]
    assert len(core) == 60
    archetypes = [t["archetype"] for t in core]
    assert {a: archetypes.count(a) for a in set(archetypes)} == {
        "sequential_pick": 12, "selector_search": 12, "search_and_place": 12,
        "pick_and_return": 12, "pick_and_place": 12}
    searches = [t for t in core if t["archetype"] in ("selector_search", "search_and_place", "pick_and_return")]
    prompts_absent = {t["task_prompt"] for t in searches if t.get("world", {}).get("remove")}
    assert prompts_absent == {t["task_prompt"] for t in searches}  # every search task has an absent variant
    lang = [t["variation"] for t in load_suite("lang")["tasks"]]
    assert {v: lang.count(v) for v in set(lang)} == {
        "paraphrase": 10, "lexical_substitution": 20, "constraint_wording": 10, "clause_reordering": 10}
    ooc = load_suite("ooc")["tasks"]
    assert len(ooc) >= 10 and all(t["expect"] == "refusal" for t in ooc)
    assert len(load_suite("stretch")["tasks"]) >= 25


@pytest.mark.parametrize("config", CONFIGS)
@pytest.mark.parametrize("name", SUITE_NAMES)
def test_suite_valid_and_successful(name: str, config: str, synths, runner: TaskRunner, capsys) -> None:
    suite = load_suite(name)
    synth = synths[config]
    valid = success = 0
    failures: list[str] = []
    for task in suite["tasks"]:
        ok_valid, ok_success, why = runner.score(task, synth.synthesize(task["task_prompt"]))
        valid += ok_valid
        success += ok_success
        if not ok_success:
            failures.append(f"{task['id']} ({task['task_prompt']!r}): {why}")
    n = len(suite["tasks"])
    with capsys.disabled():
        print(f"\n  {name:8s} {config:6s} Valid@1 {valid}/{n} ({valid / n:.0%})  Success {success}/{n} ({success / n:.0%})")
    want_valid, want_success = THRESHOLDS[name]
    assert valid / n >= want_valid and success / n >= want_success, "\n".join(failures)


def test_m_core_and_b1_trees_do_the_same(synths) -> None:
    """Rootstocks are used only when their expansion is the tree the operators would build."""
    for name in ("core", "lang", "stretch"):
        for task in load_suite(name)["tasks"]:
            m, b = (synths[c].synthesize(task["task_prompt"]) for c in CONFIGS)
            assert m.tree is not None and b.tree is not None, task["id"]
            assert shape(m.tree) == shape(b.tree), task["id"]


def test_m_core_fills_rootstocks_for_the_core_archetypes(synths) -> None:
    used = {t["archetype"]: synths["M-Core"].synthesize(t["task_prompt"]).rootstock
            for t in load_suite("core")["tasks"]}
    assert used == {"sequential_pick": "detect_pick", "selector_search": "search_pick_selector",
                    "search_and_place": "search_pick_deliver", "pick_and_return": "search_pick_deliver",
                    "pick_and_place": "search_pick_deliver"}


def test_b1_trees_name_no_rootstock_and_search_with_selectors(synths, contract: Contract) -> None:
    names = set(contract.rootstocks)
    for task in load_suite("core")["tasks"]:
        result = synths["B1"].synthesize(task["task_prompt"])
        assert result.rootstock is None and not any("rootstock" in n for n in result.notes)
        nodes = list(walk(result.tree["root"]))
        assert not {n.get("name") for n in nodes} & names, task["id"]
        assert all(n["memory"] is True for n in nodes if n["type"] in ("sequence", "selector"))
        if task["archetype"] in ("selector_search", "search_and_place", "pick_and_return"):
            assert result.tree["root"]["type"] == "selector", task["id"]
            assert sum(n["type"] == "sequence" for n in nodes) >= 2, task["id"]


# ---------------------------------------------------------------------------- behaviour


def test_typos_are_corrected_and_reported(synths) -> None:
    result = synths["M-Core"].synthesize("Go to the pantyr and pick up the brad, then come back to the frdge.")
    assert result.tree is not None
    assert {"read 'pantyr' as 'pantry'", "read 'brad' as 'bread'", "read 'frdge' as 'fridge'"} <= set(result.notes)
    text = json.dumps(result.tree)
    assert "pantyr" not in text and "brad" not in text and '"fridge"' in text


def test_a_misspelt_verb_is_corrected(synths) -> None:
    result = synths["B1"].synthesize("Serch the pantry for bread and pcik it up.")
    assert result.tree is not None and "read 'serch' as 'search'" in result.notes


@pytest.mark.parametrize("prompt, missing", [
    ("Go to the garage.", "garage"),
    ("Bring me a banana.", "banana"),
    ("Put the soda in the oven.", "oven"),
    ("Go to the attic and grab the bread.", "attic"),
])
def test_unknown_names_are_refused_never_substituted(synths, prompt: str, missing: str) -> None:
    for synth in synths.values():
        result = synth.synthesize(prompt)
        assert result.tree is None and missing in result.refusal


def test_english_words_are_not_taken_for_typos(synths) -> None:
    """'closed' is one edit from 'closet' and 'garage' from the alias 'garbage'; neither is a typo."""
    result = synths["M-Core"].synthesize("The fridge is closed. Open it and take the soda.")
    assert result.tree is not None and not any("closet" in n for n in result.notes)
    assert "closet" not in json.dumps(result.tree)
    assert synths["M-Core"].synthesize("Take the waste to the garage.").tree is None


@pytest.mark.parametrize("prompt, capability", [
    ("Say hello.", "speaking"), ("Tell me a joke.", "speaking"),
    ("Turn on the lights.", "switching"), ("Follow me.", "following"),
    ("Count the snacks.", "counting"), ("How many objects are in the pantry?", "counting"),
])
def test_refusals_name_the_missing_capability(synths, prompt: str, capability: str) -> None:
    result = synths["M-Core"].synthesize(prompt)
    assert result.tree is None and capability in result.refusal


def test_synthesis_is_deterministic(synths, contract: Contract, vocabulary: WorldVocabulary) -> None:
    fresh = OfflineSynthesizer(make_view(contract, vocabulary, True))
    for task in load_suite("stretch")["tasks"] + load_suite("lang")["tasks"][:10]:
        first = synths["M-Core"].synthesize(task["task_prompt"])
        assert synths["M-Core"].synthesize(task["task_prompt"]) == first
        assert fresh.synthesize(task["task_prompt"]) == first


def test_a_search_needs_a_permitted_selector(contract: Contract, vocabulary: WorldVocabulary) -> None:
    view = make_view(contract, vocabulary, False)
    view = view.model_copy(update={"operators": {k: o for k, o in view.operators.items() if k != "selector"}})
    synth = OfflineSynthesizer(view)
    assert "selector" in synth.synthesize("Search pantry, then fridge for bread. If found, pick it up.").refusal
    assert synth.synthesize("Go to pantry, detect bread, and pick it up.").tree is not None


def test_a_robot_that_reads_another_format_gets_a_reason(contract: Contract, vocabulary: WorldVocabulary) -> None:
    view = make_view(contract, vocabulary, True).model_copy(update={"format": "xml"})
    result = OfflineSynthesizer(view).synthesize("Go to the kitchen.")
    assert result.tree is None and "xml" in result.refusal


def test_gate_hints_repair_a_stale_name(synths) -> None:
    feedback = [{"code": "unknown_vocabulary", "node": "root/0", "message": "'pantry' is not a room or location in this world",
                 "hint": "did you mean 'larder'? allowed: larder, fridge"}]
    result = synths["B1"].synthesize("Go to pantry, detect bread, and pick it up.", feedback=feedback)
    assert result.tree is not None and '"larder"' in json.dumps(result.tree) and '"pantry"' not in json.dumps(result.tree)
    assert any("gate" in n for n in result.notes)
    unusable = [{"code": "operator_not_permitted", "node": "root", "message": "no selectors here", "hint": ""}]
    assert synths["B1"].synthesize("Search pantry, then fridge for bread.", feedback=unusable).refusal


def test_another_robot_and_world(vocabulary: WorldVocabulary) -> None:
    """Nothing about PyRoboSim's names is built in: a robot whose skills are called drive / look /
    grasp / put_down in a world of labs and shelves gets trees in its own names."""
    def skill(verbs: list[str], param: str | None, vocab: list[str]) -> dict[str, Any]:
        params = {param: {"type": "string", "vocabulary": vocab}} if param else {}
        return {"params": params, "hints": {"verbs": verbs}}
    view = ContractView(
        robot="other",
        skills={"drive": skill(["go", "drive", "return"], "where", ["room", "location", "spawn"]),
                "look": skill(["detect", "find", "search", "look for", "check"], "what", ["object", "category"]),
                "grasp": skill(["pick up", "pick", "grab", "take", "bring", "fetch"], "what", ["object", "category"]),
                "put_down": skill(["place", "put", "set", "deliver"], None, [])},
        operators={"sequence": {"kind": "composite"}, "selector": {"kind": "composite"}, "action": {"kind": "action"}},
        vocabulary={"rooms": ["lab", "hall"], "locations": ["shelf", "counter", "cabinet"],
                    "spawns": ["shelf_top", "counter_top", "cabinet_inside"],
                    "spawn_parents": {"shelf_top": "shelf", "counter_top": "counter", "cabinet_inside": "cabinet"},
                    "objects": ["apple0", "cup0"], "categories": ["apple", "cup"],
                    "aliases": {"cupboard": "cabinet"}})
    synth = OfflineSynthesizer(view)
    result = synth.synthesize("Search the shelf, then the counter for the apple. If found, put it in the cupboard.")
    nodes = list(walk(result.tree["root"]))
    assert {n["action"] for n in nodes if n["type"] == "action"} == {"drive", "look", "grasp", "put_down"}
    params = [p for n in nodes if n["type"] == "action" for p in n["params"].items()]
    assert ("where", "cabinet") in params and ("what", "apple") in params and ("where", "shelf") in params
    assert synth.synthesize("Go to the pantry.").refusal  # PyRoboSim's names mean nothing here
    assert synth.synthesize("Open the cabinet.").refusal  # no skill for opening
    everywhere = synth.synthesize("Bring the cup to the lab.")
    assert [p for p in json.dumps(everywhere.tree).split('"') if p in ("shelf", "counter", "cabinet")]


def _searched(tree: dict[str, Any]) -> list[str]:
    return [n["params"]["target_location"] for n in walk(tree["root"]) if n.get("action") == "navigate"]


@pytest.mark.parametrize("config", CONFIGS)
def test_a_room_is_searched_where_its_furniture_stands(config: str, synths) -> None:
    result = synths[config].synthesize("Get the bread from the kitchen and bring it to the dining table.")
    assert result.tree is not None, result.refusal
    assert _searched(result.tree)[:-1] == ["fridge", "pantry"] and _searched(result.tree)[-1] == "table"
    assert "in kitchen the robot searches fridge, pantry" in result.notes
    office = synths[config].synthesize("Look for waste in the office.")
    assert office.tree is not None and _searched(office.tree) == ["bin", "desk"]


def test_without_furniture_rooms_a_room_means_everywhere(contract: Contract, vocabulary: WorldVocabulary) -> None:
    view = make_view(contract, vocabulary.model_copy(update={"location_rooms": {}}), True)
    result = OfflineSynthesizer(view).synthesize("Find some butter in the kitchen.")
    assert result.tree is not None
    assert set(_searched(result.tree)) == {"bin", "charger", "desk", "dumpster", "fridge", "pantry", "table"}
    assert any("is not said in the contract" in note for note in result.notes)


def test_synthesis_is_fast(synths) -> None:
    prompts = [t["task_prompt"] for name in SUITE_NAMES for t in load_suite(name)["tasks"]]
    times = []
    for prompt in prompts:
        start = time.perf_counter()
        synths["M-Core"].synthesize(prompt)
        times.append((time.perf_counter() - start) * 1000)
    assert statistics.median(times) < 20.0


# ---------------------------------------------------------------------------- held out

HELD_OUT: list[tuple[str, str, dict[str, Any]]] = [
    # Batch A: written before the parser existed; never tuned on. (prompt, expect, success)
    # First run: 12/15 in both configurations. Two general bugs they exposed were fixed afterwards
    # (a verb split inside the alias "soft drink"; "move X from Y" ignoring Y), so it is 13/15 now.
    ("Could you swing by the pantry and snag me some chips?", "bt", {"must_hold_category": "snacks"}),
    ("Make your way to the office and then to the closet.", "bt", {"robot_at": "closet"}),
    ("The butter lives in the fridge. Fetch it and leave it on the dining table.", "bt",
     {"must_place_category_at": {"category": "butter", "location": "table"}}),
    ("Look through the fridge and the pantry for a loaf of bread and hand it to me; I'm in the kitchen.", "bt",
     {"must_hold_category": "bread", "robot_at": "kitchen"}),
    ("Drive over to the desk, pick up the trash there and dispose of it in the dumpster.", "bt",
     {"must_place_category_at": {"category": "waste", "location": "dumpster"}}),
    ("Grab a soft drink from the refrigerator, then head back to the dining area.", "bt",
     {"must_hold_category": "soda", "robot_at": "dining"}),
    ("If the pantry has snacks, bring them to the table; if not, just go to the office.", "bt",
     {"must_place_category_at": {"category": "snacks", "location": "table"}}),
    ("Take the soda out of the fridge and put it on the desk, then go charge at the charging station.", "bt",
     {"must_place_category_at": {"category": "soda", "location": "desk"}, "robot_at": "charger"}),
    ("Please check whether there's bread in the pantry.", "bt", {"robot_at": "pantry"}),
    ("Water the plants.", "refusal", {}),
    ("Dance for me.", "refusal", {}),
    ("Put the butter in the oven.", "refusal", {}),
    ("Move the snacks from the pantry onto the office desk.", "bt",
     {"must_place_category_at": {"category": "snacks", "location": "desk"}}),
    ("Go to kitchen, office, closet and finally back to the dining room", "bt", {"robot_at": "dining"}),
    ("Fetch the sdoa from the fridge.", "bt", {"must_hold_category": "soda"}),
]
HELD_OUT_B: list[tuple[str, str, dict[str, Any]]] = [
    # Batch B: written after tuning on the suites and on development prompts, before running any
    # of these. First run: 13/15 in both configurations; two that passed did so with a wasteful plan
    # (fixed since: "once you have them" re-ran the put; "I'd like a soda brought to me" placed it).
    ("Would you be so kind as to carry the butter from the fridge over to the desk?", "bt",
     {"must_place_category_at": {"category": "butter", "location": "desk"}}),
    ("Nip over to the kitchen, then come back to the dining room.", "bt", {"robot_at": "dining"}),
    ("Please get the trash off the desk and put it in the waste bin.", "bt",
     {"must_place_category_at": {"category": "waste", "location": "bin", "count": 2}}),
    ("Find out if the fridge has butter in it and, if so, grab it.", "bt", {"must_hold_category": "butter"}),
    ("Toss the rubbish from the bin into the dumpster and then head to the charger.", "bt",
     {"must_place_category_at": {"category": "waste", "location": "dumpster"}, "robot_at": "charger"}),
    ("I'd like a soda brought to me in the closet.", "bt", {"must_hold_category": "soda", "robot_at": "closet"}),
    ("Check the table first, then the pantry, for the snacks; put them on the desk when you have them.", "bt",
     {"must_place_category_at": {"category": "snacks", "location": "desk"}}),
    ("Visit the closet.", "bt", {"robot_at": "closet"}),
    ("Grab the butter, it's in the refrigerator, and drop it off on the tabletop.", "bt",
     {"must_place_category_at": {"category": "butter", "location": "table"}}),
    ("Sing me a song.", "refusal", {}),
    ("Open the front door.", "refusal", {}),
    ("Bring the soda to the living room.", "refusal", {}),
    ("Pick up the snacks from the pantry and hand them over to me at the table.", "bt",
     {"must_hold_category": "snacks", "robot_at": "table"}),
    ("Head to the office via the closet and wait there.", "bt", {"robot_at": "office"}),
    ("Could you fetch the bread and the soda and leave both on the desk?", "bt",
     {"must_place_category_at": [{"category": "bread", "location": "desk"}, {"category": "soda", "location": "desk"}]}),
]
HELD_OUT_REACHED = {"A": 13, "B": 13}
"""Held-out successes per configuration today; an assertion floor against regressions, not a target."""


@pytest.mark.parametrize("batch", ["A", "B"])
@pytest.mark.parametrize("config", CONFIGS)
def test_held_out_prompts(config: str, batch: str, synths, runner: TaskRunner, capsys) -> None:
    prompts = HELD_OUT if batch == "A" else HELD_OUT_B
    passed, failures = 0, []
    for i, (prompt, expect, success) in enumerate(prompts):
        task = {"id": f"held_out_{i}", "task_prompt": prompt, "expect": expect, "success": success}
        _, ok, why = runner.score(task, synths[config].synthesize(prompt))
        passed += ok
        if not ok:
            failures.append(f"{prompt!r}: {why}")
    with capsys.disabled():
        print(f"\n  held-out {batch} {config:6s} Success {passed}/{len(prompts)}" +
              "".join(f"\n    miss: {f}" for f in failures))
    assert passed >= HELD_OUT_REACHED[batch], "\n".join(failures)


SUITE_PROMPTS = [t["task_prompt"] for name in SUITE_NAMES for t in load_suite(name)["tasks"]]
SUITE_WORDS = sorted({w for p in SUITE_PROMPTS for w in p.split()})
SUITE_CLAUSES = sorted({c.strip() for p in SUITE_PROMPTS for c in p.replace(";", ",").replace(".", ",").split(",")} - {""})
CONNECTIVES = ["", "then", "if not found,", "otherwise", "either way,", "only if needed", "if found,", "and",
               "before that,", "after that", "unless", "while holding the bread", "first", "don't", "without"]
word_salad = st.lists(st.sampled_from(SUITE_WORDS) | st.text(max_size=12), max_size=16).map(" ".join)
clause_salad = st.lists(st.tuples(st.sampled_from(CONNECTIVES), st.sampled_from(SUITE_CLAUSES),
                                  st.sampled_from([",", ".", ";", ""])), min_size=1, max_size=4).map(
    lambda parts: " ".join(f"{c} {clause}{end}" for c, clause, end in parts))


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(prompt=word_salad | clause_salad)
def test_any_input_gives_a_valid_tree_or_a_reason(prompt: str, synths, gate: Gate) -> None:
    """Word salad and shuffled suite clauses with connectives never raise, and any tree passes
    the gate (no empty composites, no invented names)."""
    for synth in synths.values():
        result = synth.synthesize(prompt)
        assert (result.tree is None) != (result.refusal is None)
        if result.tree is not None:
            verdict = gate.validate(result.tree)
            assert verdict.valid, (prompt, [str(e) for e in verdict.errors])
        else:
            assert result.refusal.strip()


def test_results_are_plain_data(synths) -> None:
    result = synths["M-Core"].synthesize("Search pantry, then fridge for bread. If found, pick it up.")
    assert Synthesis.model_validate_json(result.model_dump_json()) == result
    assert copy.deepcopy(result.tree) == result.tree and result.refusal is None
