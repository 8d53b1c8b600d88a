"""The offline synthesizer on the Panther (BT.CPP operators, navigation + perception): every task
of suites/panther.yaml gets a tree the real gate accepts, the whole suite runs through the real
harness on the simulated base, and every out-of-contract prompt is refused with a reason."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from console.agent.offline import OfflineSynthesizer
from console.contract_view import ContractView
from console.evaluation.harness import EvalConfig, evaluate
from console.evaluation.suite import load_suite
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


@pytest.fixture(scope="module")
def gate(contract, vocabulary) -> Gate:
    return Gate(contract, vocabulary)


@pytest.mark.parametrize("task", tasks(SUITE), ids=lambda t: t["id"])
def test_every_task_gets_a_tree_the_gate_accepts(synth, gate, task) -> None:
    result = synth.synthesize(task["task_prompt"])
    assert result.tree is not None, result.refusal
    verdict = gate.validate(result.tree, format=result.format)
    assert verdict.valid, verdict.errors
    used = {n.get("action") for n in _walk(result.tree["root"])}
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


def _walk(node):
    yield node
    for child in node.get("children", []):
        yield from _walk(child)
    if "child" in node:
        yield from _walk(node["child"])
