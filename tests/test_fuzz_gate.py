"""Property-based fuzzing of the validation gate (hypothesis); the long run is bench/fuzz_gate.py.

Invariants, for every submission: the gate never raises, answers within its CPU bound, gives every
problem a code from ``robot.problems.CODES`` and a message, and produces a verdict the server can
serialize. A tree it accepts re-validates to the same tree_id from its normalized form, and the
runtime builds and runs it on the real simulator without an internal error (FAILURE and TIMEOUT
are fine; ERROR is not).
"""

from __future__ import annotations

import threading

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from robot.backends.pyrobosim import PyRoboSimBackend
from robot.formats import FORMATS, json_spec
from robot.gate import Gate
from robot.runtime import Blackboard, Execution, build
from tests.fuzz_trees import check_gate, mutated_trees, submissions, valid_trees

#: A modest example count for every test run; bench/fuzz_gate.py runs tens of thousands.
FUZZ = settings(max_examples=200, deadline=None, print_blob=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.large_base_example])


@pytest.fixture(scope="module")
def backend():
    backend = PyRoboSimBackend()
    yield backend
    backend.shutdown()


def test_mutated_submissions_never_break_the_gate(gate: Gate, contract, vocabulary) -> None:
    @FUZZ
    @given(submissions(contract, vocabulary))
    def property_(submission) -> None:
        check_gate(gate, submission)

    property_()


def test_a_deep_wide_tree_under_the_limit_round_trips_although_its_indented_form_would_not(gate: Gate) -> None:
    """Found by the fuzzer: indentation multiplies a deep tree's size (here 0.4 MB compact, 9.6 MB
    indented), so the normalized tree is resubmitted compactly and must keep its tree_id."""
    node: dict = {"type": "sequence", "children": [{"type": "action", "action": "detect", "params": {"object": "bread"}}] * 5000}
    for _ in range(55):
        node = {"type": "sequence", "children": [node]}
    checked = check_gate(gate, {"root": node})
    assert checked.verdict.valid, checked.verdict.errors
    assert len(json_spec.dumps(checked.verdict.tree)) > gate.contract.limits.max_bytes


def test_near_valid_trees_are_mostly_accepted_and_keep_the_invariants(gate: Gate, contract, vocabulary) -> None:
    """The generator itself is sound: unmutated trees from the contract are valid most of the time,
    so the mutation fuzzer really starts from the inside of the gate."""
    accepted: list[bool] = []

    @settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(valid_trees(contract, vocabulary))
    def property_(doc) -> None:
        accepted.append(check_gate(gate, doc).verdict.valid)

    property_()
    assert sum(accepted) >= 0.6 * len(accepted), f"only {sum(accepted)} of {len(accepted)} near-valid trees passed"


def _skill_threads() -> list[str]:
    return [t.name for t in threading.enumerate() if t.name.startswith("graft-skill") and t.is_alive()]


def test_accepted_trees_build_and_run_without_an_internal_error(gate: Gate, contract, vocabulary, backend) -> None:
    ran: list[str] = []

    @settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(st.one_of(valid_trees(contract, vocabulary, max_leaves=6), valid_trees(contract, vocabulary, max_leaves=6),
                     mutated_trees(contract, vocabulary)))
    def property_(doc) -> None:
        verdict = check_gate(gate, doc).verdict
        if not verdict.valid:
            return
        assert verdict.tree is not None
        blackboard = Blackboard(verdict.tree.blackboard)
        build(verdict.tree, backend, blackboard, lambda node, outcome: None)
        blackboard.close()
        backend.reset()
        result = Execution(verdict.tree, backend, verdict.tree_id, timeout_s=1.0).run()
        ran.append(result.status)
        assert result.status != "ERROR", f"{result.message}\n{doc}"
        assert result.world_after is not None
        assert not _skill_threads(), "a skill was left running after the execution ended"
        assert not backend.sim_robot.is_busy()

    property_()
    assert ran, "no accepted tree was run"


XML_SKIP = pytest.mark.skipif("xml" not in FORMATS,
                              reason="the BT.CPP XML format (robot/formats/btcpp_xml.py) is not registered yet")


def _no_secret(checked, secret: str) -> None:
    verdict = checked.verdict
    text = " ".join(f"{p.message} {p.hint} {p.pointer}" for p in verdict.errors + verdict.warnings)
    assert secret not in text
    if verdict.tree is not None:
        assert secret not in json_spec.dumps(verdict.tree)


@XML_SKIP
def test_hostile_xml_is_refused_without_expanding_or_fetching_anything(contract, vocabulary, tmp_path) -> None:
    """Billion laughs, external entities (general, parameter, DTD), XInclude, 100,000-deep nesting,
    60,000 siblings, huge attributes, wrong encodings: each is answered within the bound, and the
    secret file an external entity points at never shows up in the answer."""
    from tests.fuzz_trees import SECRET, hostile_xml, xml_gates

    secret = tmp_path / "secret.txt"
    secret.write_text(SECRET)
    for robot, gate in xml_gates(contract, vocabulary).items():
        for document in hostile_xml(str(secret)):
            checked = check_gate(gate, document, fmt="xml")
            _no_secret(checked, SECRET)
            if "ENTITY" in str(document[:600]) or "DOCTYPE" in str(document[:200]):
                assert not checked.verdict.valid and checked.verdict.errors[0].code == "syntax", (robot, checked.verdict.errors)


@XML_SKIP
def test_an_unknown_encoding_in_the_xml_declaration_is_a_syntax_problem_of_the_parser() -> None:
    from robot.formats import btcpp_xml

    tree, problems = btcpp_xml.parse('<?xml version="1.0" encoding="bogus"?><root BTCPP_format="4"/>')
    assert tree is None and problems[0].code == "syntax"


def test_the_gate_refuses_what_a_parser_fails_on_instead_of_raising(gate: Gate, monkeypatch: pytest.MonkeyPatch,
                                                                    caplog: pytest.LogCaptureFixture) -> None:
    """The safety net under every format: a parser bug becomes a logged refusal, never a crash."""
    from robot.gate import PARSER_FAILED

    def broken(bt, limits=None):  # noqa: ANN001, ANN202
        raise LookupError("a parser bug")

    monkeypatch.setattr(json_spec, "parse", broken)
    verdict = gate.validate('{"root": {"type": "action", "action": "detect"}}')
    assert not verdict.valid and [p.code for p in verdict.errors] == ["syntax"]
    assert verdict.errors[0].message == f"{PARSER_FAILED} (LookupError)"
    assert "the json parser failed" in caplog.text and "a parser bug" in caplog.text


@XML_SKIP
def test_xml_documents_never_break_the_gate(gate: Gate, contract, vocabulary) -> None:
    from tests.fuzz_trees import xml_documents, xml_encoded, xml_gates

    gates = xml_gates(contract, vocabulary)

    @settings(FUZZ, max_examples=100)
    @given(st.sampled_from(sorted(gates)), xml_encoded(xml_documents(gate, contract, vocabulary)))
    def property_(robot: str, document: str | bytes) -> None:
        check_gate(gates[robot], document, fmt="xml")

    property_()


@XML_SKIP
def test_accepted_xml_trees_run_on_their_robot_without_an_internal_error(gate: Gate, contract, vocabulary) -> None:
    """For every robot whose contract reads XML: mutated examples that the gate still accepts build
    and run on that robot's simulator (BT.CPP semantics) without ERROR."""
    from robot.robots import open_backend
    from tests.fuzz_trees import xml_documents, xml_gates

    gates = {robot: g for robot, g in xml_gates(contract, vocabulary).items() if g.contract.format == "xml"}
    if not gates:
        pytest.skip("no robot reads BT.CPP XML yet")
    backends = {robot: open_backend(robot) for robot in gates}
    ran: list[str] = []
    try:
        @settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
        @given(st.sampled_from(sorted(gates)), xml_documents(gate, contract, vocabulary))
        def property_(robot: str, document: str) -> None:
            verdict = check_gate(gates[robot], document, fmt="xml").verdict
            if not verdict.valid:
                return
            backend = backends[robot]
            backend.reset()
            result = Execution(verdict.tree, backend, verdict.tree_id, timeout_s=0.5).run()
            ran.append(result.status)
            assert result.status != "ERROR", f"{result.message}\n{document}"
            assert not _skill_threads()

        property_()
    finally:
        for backend in backends.values():
            backend.shutdown()
    assert ran, "no accepted XML tree was run"


def test_a_flood_of_faulty_nodes_gets_a_bounded_answer(gate: Gate) -> None:
    """20,000 faulty nodes under the byte limit: the gate stays within its bound, and lists 200
    problems of each kind plus one counting the rest, so validate_bt does not answer 1 MB with 20 MB."""
    import json

    doc = {"root": {"type": "sequence", "children": [{"type": "condition", "key": "k", "operator": "=="}] * 19_990}}
    checked = check_gate(gate, json.dumps(doc, separators=(",", ":")))
    errors, warnings = checked.verdict.errors, checked.verdict.warnings
    assert len(errors) == 201 and len(warnings) == 201
    assert errors[-1].code == "limit_exceeded" and "19,790 more errors not listed (missing_field)" in errors[-1].message
    assert warnings[-1].severity == "warning" and "unwritten_blackboard_key" in warnings[-1].message
