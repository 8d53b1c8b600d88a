"""robot/btcpp.py against the real BehaviorTree.CPP v4 engine (behaviortreepy), and every XML the
project exports through BT.CPP's own parser.

The random trees, the two runners and the comparison are tests/btcpp_diff.py (which says how
time and the timer thread are handled); bench/bench_btcpp_diff.py runs thousands of trees. The
divergences that remain are the documented ones of docs/btcpp_semantics.md, each with a test here.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

pytest.importorskip("behaviortreepy")

from console.agent.offline import OfflineSynthesizer  # noqa: E402
from console.export import EXPORTERS, NATIVE, export_tree  # noqa: E402
from robot.backends.panther import PantherBackend  # noqa: E402
from robot.contract import load_contract  # noqa: E402
from robot.formats import btcpp_xml, json_spec  # noqa: E402
from tests.btcpp_diff import (  # noqa: E402
    EXPLAINED_ERRORS,
    Case,
    Gen,
    Parser,
    Reference,
    Run,
    Tally,
    cases,
    differential,
    run_ours,
    same_tree,
    without_skill_ports,
)
from tests.test_offline_panther import SUITE, make_view, tasks  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SEED = 14
TREES = 300


@pytest.fixture(scope="module")
def panther():
    return load_contract("panther")


@pytest.fixture(scope="module")
def reference() -> Reference:
    return Reference()


# --- random trees, tick by tick ---------------------------------------------------------------


def test_random_trees_tick_alike_on_both_engines(panther, reference) -> None:
    drawn = list(cases(panther.operators, SEED, TREES))
    tally = Tally()
    for case in drawn:
        tally.add(case, reference)
    assert not tally.unexplained, "\n\n".join(str(d) for d in tally.unexplained[:3])
    assert len(tally.late) <= sum(case.timed for case in drawn) // 2
    assert set(tally.explained) <= set(EXPLAINED_ERRORS)
    # every permitted control and decorator of the contract was exercised, timed ones included
    used = {node.tag for case in drawn for node in case.root.walk()}
    operators = {n for n, s in panther.operators.items() if s.permitted and s.kind in ("composite", "decorator")}
    assert operators | {"ScriptCondition"} <= used


def test_the_comparison_sees_a_wrong_engine(panther, reference, monkeypatch) -> None:
    """A deliberately wrong Fallback (it forgets its place while a child runs) must be caught."""
    from robot import btcpp

    monkeypatch.setattr(btcpp.Fallback, "on_halt", lambda self: None)
    original = btcpp._InOrder.step

    def forgetful(self):
        if isinstance(self, btcpp.Fallback):
            self.index = 0
        return (yield from original(self))

    monkeypatch.setattr(btcpp._InOrder, "step", forgetful)
    case = Case(seed=0, blackboard={}, root=Gen("Fallback", children=[
        Gen("A0", runs=[Run("F"), Run("S")]), Gen("A1", runs=[Run("RRS")])]))
    divergence = differential(case, reference)
    assert divergence is not None and not divergence.explained


# --- the documented divergences (docs/btcpp_semantics.md) ---------------------------------------


def one_condition(code: str, blackboard: dict) -> Case:
    return Case(seed=0, blackboard=blackboard, root=Gen("Sequence", children=[
        Gen("ScriptCondition", {"code": code}), Gen("A0", runs=[Run("S")])]))


@pytest.mark.parametrize(("code", "blackboard", "ours", "label"), [
    ("battery > 30", {}, "FAILURE", "unset entry"),
    ("found", {}, "FAILURE", "unset entry"),
    ("waypoint", {"waypoint": "dock"}, "SUCCESS", "truthy non-bool"),  # set and non-empty
    ("waypoint", {"waypoint": ""}, "FAILURE", "truthy non-bool"),
    ("count", {"count": 3}, "SUCCESS", "truthy non-bool"),
    ("waypoint > 2", {"waypoint": "dock"}, "FAILURE", "string vs number"),
])
def test_bt_cpp_throws_where_ours_answers(reference, code, blackboard, ours, label) -> None:
    case = one_condition(code, blackboard)
    divergence = differential(case, reference)
    assert divergence is not None and divergence.explained == label, divergence
    assert run_ours(case, case.xml()).reached[0]["n1"] == ours  # the condition's own status


@pytest.mark.parametrize("code", ["flag", "flag == true", "count >= 2", "mode != 'dock'", "level < 1.5"])
def test_the_forms_both_engines_share(reference, code) -> None:
    case = one_condition(code, {"flag": True, "count": 2, "mode": "patrol", "level": 0.5})
    assert differential(case, reference) is None


# --- every XML the project exports loads in BT.CPP's parser ---------------------------------------


def loads_alike(xml: str, contract, parser: Parser) -> None:
    """BT.CPP loads ``xml`` (skill ports stripped, each checked against the contract's model) and
    reads every node, field and condition as our parser does."""
    stripped, problems = without_skill_ports(xml, contract)
    assert not problems, problems
    rewritten = parser.rewrite(stripped)
    assert same_tree(stripped, rewritten) == []


@pytest.fixture(scope="module")
def panther_parser(panther) -> Parser:
    return Parser(list(panther.skills))


@pytest.mark.parametrize("path", sorted((ROOT / "examples" / "panther").glob("*.xml")), ids=lambda p: p.name)
def test_every_panther_example_loads_in_bt_cpp(panther, panther_parser, path) -> None:
    loads_alike(path.read_text(), panther, panther_parser)


@pytest.mark.parametrize("path", sorted((ROOT / "examples" / "pyrobosim").glob("*.json")), ids=lambda p: p.name)
def test_every_pyrobosim_example_exported_to_xml_loads_in_bt_cpp(path) -> None:
    contract = load_contract("pyrobosim")
    xml = EXPORTERS["XML"].render(json.loads(path.read_text()))
    loads_alike(xml, contract, Parser(list(contract.skills)))


@pytest.fixture(scope="module", params=["M-Core", "B1"])
def synthesizer(request, panther) -> OfflineSynthesizer:
    return OfflineSynthesizer(make_view(panther, PantherBackend().vocabulary(), request.param == "M-Core"))


@pytest.mark.parametrize("task", tasks(SUITE), ids=lambda t: t["id"])
def test_the_f3_export_of_every_panther_suite_task_loads_in_bt_cpp(synthesizer, panther, panther_parser, task,
                                                                    tmp_path) -> None:
    result = synthesizer.synthesize(task["task_prompt"])
    assert result.tree is not None, result.refusal
    path = export_tree(result.tree, NATIVE[panther.format], tmp_path, task["id"])  # what F3 writes
    xml = path.read_text()
    loads_alike(xml, panther, panther_parser)
    parsed, _ = json_spec.parse(result.tree)
    assert parsed is not None and btcpp_xml.parse(xml)[0] is not None


def test_what_bt_cpp_refuses_is_refused(panther_parser) -> None:
    """The loader is a real check: BT.CPP refuses a port a skill does not have, and a bad script."""
    with pytest.raises(RuntimeError, match="port"):
        panther_parser.rewrite('<root BTCPP_format="4"><BehaviorTree ID="M"><Navigate goal="x"/></BehaviorTree></root>')
    with pytest.raises(RuntimeError):
        panther_parser.rewrite('<root BTCPP_format="4"><BehaviorTree ID="M">'
                               '<ScriptCondition code="found in [1, 2]"/></BehaviorTree></root>')
