"""BT.CPP v4 XML: parsing into the IR, the gate's BT.CPP-style errors, hostile input, round trips,
the Groot2 TreeNodesModel, and `graft validate` on .xml files."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import defusedxml.ElementTree as SafeET
import pytest

from robot import btcpp_contract
from robot.backends.panther import PantherBackend
from robot.contract import load_contract
from robot.formats import EXTENSIONS, FORMATS, btcpp_xml, json_spec
from robot.gate import Gate, tree_hash
from robot.ir import Action, Composite, Condition, Decorator
from robot.rootstocks import instantiate

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((ROOT / "examples" / "panther").glob("*.xml"))


def doc(body: str, main: str = "MainTree", extra: str = "") -> str:
    return (f'<root BTCPP_format="4" main_tree_to_execute="{main}">\n'
            f'  <BehaviorTree ID="MainTree">\n{body}\n  </BehaviorTree>{extra}\n</root>\n')


@pytest.fixture(scope="module")
def contract():
    return load_contract("panther")


@pytest.fixture(scope="module")
def gate(contract):
    return Gate(contract, PantherBackend().vocabulary())


def problems(verdict) -> list[tuple[str, str, str]]:
    return [(p.code, p.node, p.pointer) for p in verdict.errors]


# --- the mapping onto the IR --------------------------------------------------------------------


def test_xml_is_a_registered_format() -> None:
    assert FORMATS["xml"] is btcpp_xml and EXTENSIONS[".xml"] == "xml"


def test_controls_decorators_skills_and_ports_map_onto_the_ir() -> None:
    tree, found = btcpp_xml.parse(doc("""
    <Sequence name="mission">
      <Navigate goal="elevator"/>
      <Action ID="Spin" angle="3.14"/>
      <Condition ID="CheckDetection" class="person"/>
      <RetryUntilSuccessful num_attempts="3">
        <WaitForDetection class="{what}" bearing="{=}"/>
      </RetryUntilSuccessful>
      <ScriptCondition code="bearing &lt;= 0.5"/>
    </Sequence>"""))
    assert found == [] and tree is not None and tree.format == "xml"
    root = tree.root
    assert isinstance(root, Composite) and root.operator == "Sequence" and root.name == "mission"
    assert root.id == "root" and root.source == "line 4"
    nav, spin, check, retry, script = root.nodes
    assert isinstance(nav, Action) and (nav.operator, nav.skill, nav.id) == ("Action", "Navigate", "root/0")
    assert nav.params["goal"].value == "elevator" and nav.source == "line 5"
    assert spin.skill == "Spin" and spin.params["angle"].value == "3.14"  # text until bind()
    assert check.skill == "CheckDetection"
    assert isinstance(retry, Decorator) and retry.fields == {"num_attempts": "3"}
    wait = retry.child
    assert wait.id == "root/3/0"
    assert (wait.params["class"].source, wait.params["class"].key) == ("blackboard", "what")
    assert wait.params["bearing"].key == "bearing"  # {=}: the entry named like the port
    assert isinstance(script, Condition) and (script.key, script.comparison, script.value) == ("bearing", "<=", 0.5)


def test_bind_converts_port_text_by_declared_type_and_splits_output_ports(contract) -> None:
    tree, _ = btcpp_xml.parse(doc("""
    <Sequence>
      <Spin angle="-1.5" speed="0.3"/>
      <RetryUntilSuccessful num_attempts="3"><Wait seconds="2"/></RetryUntilSuccessful>
      <WaitForDetection class="person" timeout="10" bearing="{b}" distance="{d}"/>
      <Parallel success_count="1"><Wait seconds="1"/><Wait seconds="2"/></Parallel>
    </Sequence>"""))
    assert btcpp_contract.bind(tree, contract) == []
    spin, retry, wait, parallel = tree.root.nodes
    assert spin.params["angle"].value == -1.5 and spin.params["speed"].value == 0.3
    assert retry.fields == {"num_attempts": 3}
    assert wait.params["timeout"].value == 10.0 and set(wait.params) == {"class", "timeout"}
    assert wait.outputs == {"bearing": "b", "distance": "d"}
    assert parallel.fields == {"success_count": 1}


def test_a_valid_tree_is_normalized_and_gets_a_tree_id(gate) -> None:
    verdict = gate.validate(doc('<Parallel><Wait seconds="1"/><Spin angle="1"/></Parallel>'))
    assert verdict.valid, verdict.errors
    assert verdict.tree.root.fields == {"success_count": -1, "failure_count": 1}  # contract defaults
    assert verdict.format == "xml" and len(verdict.tree_id) == 16


def test_main_tree_selection_and_other_trees(gate) -> None:
    two = ('<root BTCPP_format="4" main_tree_to_execute="B">'
           '<BehaviorTree ID="A"><Wait seconds="1"/></BehaviorTree>'
           '<BehaviorTree ID="B"><Spin angle="1"/></BehaviorTree>'
           '<TreeNodesModel><Action ID="Spin"/></TreeNodesModel></root>')
    verdict = gate.validate(two)
    assert verdict.valid and verdict.tree.root.skill == "Spin"
    assert [w.code for w in verdict.warnings] == ["syntax"] and "never executed" in verdict.warnings[0].message
    single = '<root BTCPP_format="4"><BehaviorTree ID="X"><Wait seconds="1"/></BehaviorTree></root>'
    assert gate.validate(single).valid  # one tree: main_tree_to_execute may be left out
    ambiguous = two.replace(' main_tree_to_execute="B"', "")
    assert problems(gate.validate(ambiguous)) == [("syntax", "", "line 1")]
    missing = two.replace('main_tree_to_execute="B"', 'main_tree_to_execute="C"')
    assert "no BehaviorTree has that ID" in gate.validate(missing).errors[0].message


# --- BT.CPP-style errors from the gate, each with its line -----------------------------------------


def test_unknown_nodes_ports_and_bad_values_are_reported_with_lines(gate) -> None:
    verdict = gate.validate(doc("""    <Sequence>
      <Navigat goal="elevator"/>
      <Navigate gaol="elevator"/>
      <Spin angle="fast"/>
      <BackUp distance="9"/>
      <Frobnicate><Wait seconds="1"/></Frobnicate>
      <Switch2 variable="x"><Wait seconds="1"/></Switch2>
      <RetryUntilSuccessful><Wait seconds="1"/></RetryUntilSuccessful>
      <Spin direction="up"/>
      <CheckDetection class="dog"/>
      <Navigate goal="cafeteria"/>
      <Spin angle="1" direction="left"/>
      <Wait seconds="1" shout="{x}"/>
    </Sequence>"""))
    found = problems(verdict)
    assert found == [
        ("unknown_skill", "root/0", "line 4"),
        ("unknown_param", "root/1", "line 5"), ("missing_param", "root/1", "line 5"),
        ("bad_type", "root/2", "line 6"),
        ("bad_value", "root/3", "line 7"),
        ("unknown_operator", "root/4", "line 8"),
        ("operator_not_permitted", "root/5", "line 9"),
        ("missing_field", "root/6", "line 10"),
        ("bad_value", "root/7", "line 11"),
        ("unknown_vocabulary", "root/8", "line 12"),
        ("unknown_vocabulary", "root/9", "line 13"),
        ("conflicting_params", "root/10", "line 14"),
        ("unknown_param", "root/11", "line 15"),
    ]
    messages = {}
    for problem in verdict.errors:
        messages.setdefault(problem.node, problem)
    assert "did you mean 'Navigate'" in messages["root/0"].hint
    assert messages["root/1"].message == "Navigate has no port 'gaol'" and "did you mean 'goal'" in messages["root/1"].hint
    assert "must be a number" in messages["root/2"].message and "'fast'" in messages["root/2"].message
    assert "outside [0.05, 2.0]" in messages["root/3"].message
    assert "did you mean 'kitchen_entrance'" not in messages["root/9"].hint  # no close name, but the list
    assert all(p.pointer.startswith("line ") for p in verdict.errors)


def test_format_level_refusals(gate) -> None:
    cases = {
        '<SubTree ID="Other"/>': "operator_not_permitted",
        '<Script code="x := 1"/>': "operator_not_permitted",
        '<Wait seconds="1" _skipIf="x"/>': "operator_not_permitted",
        '<Inverter><Wait seconds="1"/><Wait seconds="2"/></Inverter>': "bad_structure",
        "<Inverter/>": "bad_structure",
        '<Wait seconds="1"><Wait seconds="2"/></Wait>': "bad_structure",  # a skill is a leaf
        "<Action/>": "syntax",
        '<ScriptCondition code="a + b"/>': "syntax",
        '<Parallel success_count="3"><Wait seconds="1"/><Wait seconds="1"/></Parallel>': "bad_value",
        '<Repeat num_cycles="0"><Wait seconds="1"/></Repeat>': "bad_value",
        '<Repeat num_cycles="many"><Wait seconds="1"/></Repeat>': "bad_type",
        '<WaitForDetection class="person" bearing="0.5"/>': "bad_value",  # an output port must be {key}
        '<Navigate goal="{not a key}"/>': "bad_value",
    }
    for body, code in cases.items():
        verdict = gate.validate(doc(body))
        assert code in {p.code for p in verdict.errors}, (body, verdict.errors)
        assert all(p.pointer.startswith("line ") for p in verdict.errors), body
    include = doc('<Wait seconds="1"/>', extra='\n  <include path="other.xml"/>')
    assert problems(gate.validate(include)) == [("operator_not_permitted", "", "line 5")]


@pytest.mark.parametrize(("text", "code", "fragment"), [
    ("", "syntax", "not well-formed"),
    ("not xml at all", "syntax", "not well-formed"),
    ('<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence></BehaviorTree></root>', "syntax", "mismatched tag"),
    ('<root BTCPP_format="3"><BehaviorTree ID="M"><Wait seconds="1"/></BehaviorTree></root>', "syntax", "version 4"),
    ('<BehaviorTree ID="M"><Wait seconds="1"/></BehaviorTree>', "syntax", "expected <root>"),
    ('<root BTCPP_format="4"></root>', "syntax", "no <BehaviorTree>"),
    ('<root BTCPP_format="4"><BehaviorTree ID="M"/></root>', "bad_structure", "empty"),
    ('<root BTCPP_format="4"><BehaviorTree ID="M"><Wait seconds="1"/><Wait seconds="2"/></BehaviorTree></root>',
     "bad_structure", "exactly one"),
    ('<root BTCPP_format="4"><Sequence/></root>', "syntax", "unexpected <Sequence>"),
])
def test_malformed_documents(gate, text, code, fragment) -> None:
    verdict = gate.validate(text)
    assert not verdict.valid
    assert verdict.errors[0].code == code and fragment in verdict.errors[0].message, verdict.errors


def test_a_json_object_or_a_missing_format_attribute(gate) -> None:
    assert problems(gate.validate({"root": {}}, format="xml")) == [("syntax", "", "")]
    verdict = gate.validate('<root><BehaviorTree ID="M"><Wait seconds="1"/></BehaviorTree></root>')
    assert verdict.valid and [w.message for w in verdict.warnings][0].startswith("<root> has no BTCPP_format")


# --- hostile input ---------------------------------------------------------------------------------

BILLION_LAUGHS = """<?xml version="1.0"?>
<!DOCTYPE lolz [
 <!ENTITY lol "lol">
 <!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
 <!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">
 <!ENTITY lol9 "&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;">
]>
<root BTCPP_format="4"><BehaviorTree ID="M"><Navigate goal="&lol9;"/></BehaviorTree></root>"""

EXTERNAL_ENTITY = """<?xml version="1.0"?>
<!DOCTYPE root [<!ENTITY xxe SYSTEM "file:///etc/passwd">]>
<root BTCPP_format="4"><BehaviorTree ID="M"><Navigate goal="&xxe;"/></BehaviorTree></root>"""

EXTERNAL_DTD = """<?xml version="1.0"?>
<!DOCTYPE root SYSTEM "http://example.invalid/evil.dtd">
<root BTCPP_format="4"><BehaviorTree ID="M"><Wait seconds="1"/></BehaviorTree></root>"""


@pytest.mark.parametrize("text", [BILLION_LAUGHS, EXTERNAL_ENTITY, EXTERNAL_DTD])
def test_dtds_entities_and_external_references_are_refused(gate, text) -> None:
    started = time.perf_counter()
    verdict = gate.validate(text)
    assert time.perf_counter() - started < 0.5
    assert problems(verdict) == [("syntax", "", "line 2")]
    assert "not allowed" in verdict.errors[0].message


def test_undeclared_entities_are_a_syntax_error(gate) -> None:
    verdict = gate.validate(doc('<Navigate goal="&xxe;"/>'))
    assert verdict.errors[0].code == "syntax" and "undefined entity" in verdict.errors[0].message


def test_100000_deep_nesting_is_refused_fast(gate) -> None:
    deep = '<root BTCPP_format="4"><BehaviorTree ID="M">' + "<Inverter>" * 100_000
    deep += '<Wait seconds="1"/>' + "</Inverter>" * 100_000 + "</BehaviorTree></root>"
    assert len(deep) > gate.contract.limits.max_bytes
    limited = Gate(gate.contract.model_copy(update={"limits": gate.contract.limits.model_copy(update={"max_bytes": 3_000_000})}),
                   PantherBackend().vocabulary())
    for g, code in ((gate, "limit_exceeded"), (limited, "limit_exceeded")):
        started = time.perf_counter()
        verdict = g.validate(deep)
        assert time.perf_counter() - started < 0.5
        assert [p.code for p in verdict.errors] == [code]
    assert "deeper than 64" in limited.validate(deep).errors[0].message  # the depth, not the size
    compact = '<root BTCPP_format="4"><BehaviorTree ID="M">' + "<A>" * 100_000 + "</A>" * 100_000 + "</BehaviorTree></root>"
    verdict = gate.validate(compact)
    assert problems(verdict) == [("limit_exceeded", "", "line 1")] and "deeper than 64" in verdict.errors[0].message


def test_too_many_nodes_too_many_bytes_and_long_strings(gate) -> None:
    many = doc("<Sequence>" + '<Wait seconds="1"/>' * 45_000 + "</Sequence>")
    started = time.perf_counter()
    verdict = gate.validate(many)
    assert time.perf_counter() - started < 2.0
    assert [p.code for p in verdict.errors] == ["limit_exceeded"]
    assert [p.code for p in gate.validate(doc('<Wait seconds="1"/>') + " " * 1_100_000).errors] == ["limit_exceeded"]
    long_name = gate.validate(doc(f'<Navigate goal="{"x" * 300}"/>'))
    assert problems(long_name) == [("limit_exceeded", "", "line 3")]


def test_just_under_the_depth_limit_is_fine(gate) -> None:
    body = "<Inverter>" * 63 + '<Wait seconds="1"/>' + "</Inverter>" * 63
    assert gate.validate(doc(body)).valid
    assert [p.code for p in gate.validate(doc("<Inverter>" + body + "</Inverter>")).errors] == ["limit_exceeded"]


# --- round trips ---------------------------------------------------------------------------------


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_every_example_round_trips_through_the_ir(gate, path) -> None:
    first = gate.validate(path.read_text(encoding="utf-8"))
    assert first.valid, first.errors
    text = btcpp_xml.dumps(first.tree)
    second = gate.validate(text)
    assert second.valid, second.errors
    assert json_spec.to_dict(second.tree) == json_spec.to_dict(first.tree)
    assert second.tree_id == first.tree_id == tree_hash(second.tree)
    assert btcpp_xml.dumps(second.tree) == text  # canonical


def test_the_serializer_writes_every_node_kind(gate) -> None:
    source = doc("""
    <Sequence name="all kinds">
      <Timeout msec="5000"><HeadingController class="person"/></Timeout>
      <WaitForDetection class="{what}" timeout="2.5" bearing="{b}"/>
      <ScriptCondition code="b &gt; 0.1"/>
      <ScriptCondition code="b"/>
      <ScriptCondition code="status == 'SUCCESS'"/>
    </Sequence>""")
    verdict = gate.validate(source)
    text = btcpp_xml.dumps(verdict.tree)
    assert '<Timeout msec="5000">' in text and '<WaitForDetection class="{what}" timeout="2.5" bearing="{b}"/>' in text
    assert "<ScriptCondition code=\"status == 'SUCCESS'\"/>" in text
    assert gate.validate(text).tree_id == verdict.tree_id


def test_a_pytrees_tree_exports_to_its_btcpp_counterparts() -> None:
    tree, _ = json_spec.parse({"root": {"type": "sequence", "memory": True, "children": [
        {"type": "decorator", "decorator": "retry", "num_failures": 3,
         "child": {"type": "action", "action": "navigate", "params": {"target_location": "pantry"}}},
        {"type": "decorator", "decorator": "timeout", "duration": 2.5,
         "child": {"type": "selector", "children": [{"type": "action", "action": "detect", "params": {}}]}},
        {"type": "condition", "key": "found", "operator": "==", "value": True}]}})
    text = btcpp_xml.dumps(tree)
    element = SafeET.fromstring(text.encode())
    sequence = element.find("BehaviorTree/Sequence")
    assert [child.tag for child in sequence] == ["RetryUntilSuccessful", "Timeout", "ScriptCondition"]
    assert sequence[0].attrib == {"num_attempts": "3"} and sequence[1].attrib == {"msec": "2500"}
    assert sequence[0][0].tag == "navigate" and sequence[1][0].tag == "Fallback"
    assert sequence[2].attrib["code"] == "found == true"


# --- Groot2 model, rootstocks in XML, the CLI ---------------------------------------------------------


def test_tree_nodes_model_lists_every_skill_with_typed_ports(contract) -> None:
    text = btcpp_contract.tree_nodes_model(contract)
    root = SafeET.fromstring(text.encode())
    assert root.tag == "root" and root.attrib["BTCPP_format"] == "4"
    model = root.find("TreeNodesModel")
    nodes = {n.attrib["ID"]: n for n in model}
    assert set(nodes) == set(contract.skills)
    assert nodes["CheckDetection"].tag == "Condition" and nodes["Navigate"].tag == "Action"
    ports = {p.attrib["name"]: (p.tag, p.attrib["type"]) for p in nodes["Spin"]}
    assert ports["angle"] == ("input_port", "double") and ports["direction"] == ("input_port", "std::string")
    assert {p.attrib["name"]: p.tag for p in nodes["WaitForDetection"]}["bearing"] == "output_port"
    assert nodes["Spin"].find("input_port[@name='speed']").attrib["default"] == "0.5"
    assert "(required)" in nodes["Navigate"].find("input_port").text
    # A tree document with the model attached is still one the gate accepts.
    gate = Gate(contract, PantherBackend().vocabulary())
    with_model = doc('<Wait seconds="1"/>', extra="\n" + text.split("\n", 2)[2].rsplit("</root>", 1)[0])
    assert gate.validate(with_model).valid


def test_rootstocks_fill_into_trees_that_validate_as_json_and_as_xml(contract, gate) -> None:
    vocabulary = PantherBackend().vocabulary()
    cases = {
        "patrol_and_return": {"waypoints": ["lab_entrance", "hallway_east"]},
        "spin_until_detect": {"then_face": True, "speed": 0.2},
        "retry_with_backup": {"goal": "elevator", "attempts": 3, "give_up_at": "lab_entrance"},
        "wait_then_go": {"goal": "staircase"},
        "face_while_present": {"forever": True},
    }
    assert set(cases) == set(contract.rootstocks)
    for name, slots in cases.items():
        tree = instantiate(contract, name, slots, vocabulary)
        as_json = gate.validate(json.dumps(tree), format="json")
        assert as_json.valid, (name, as_json.errors)
        as_xml = gate.validate(btcpp_xml.dumps(as_json.tree))
        assert as_xml.valid, (name, as_xml.errors)
        assert as_xml.tree_id == as_json.tree_id
    retry = instantiate(contract, "retry_with_backup", cases["retry_with_backup"], vocabulary)
    assert retry["root"]["children"][0]["num_attempts"] == 3  # an integer slot stays an integer


def test_graft_validate_reads_xml_files_and_exports_the_model(tmp_path) -> None:
    bad = tmp_path / "bad.xml"
    bad.write_text(doc('<Navigate gaol="elevator"/>'))
    good = ROOT / "examples" / "panther" / "panther_multi_01.xml"
    command = [sys.executable, "-m", "graft", "validate", "--robot", "panther", "--json"]
    result = subprocess.run(command + [str(good), str(bad)], capture_output=True, text=True, timeout=60)
    assert result.returncode == 1, result.stderr
    records = json.loads(result.stdout)
    assert [r["valid"] for r in records] == [True, False]
    assert {e["code"] for e in records[1]["errors"]} == {"unknown_param", "missing_param"}
    ok = subprocess.run(command[:-1] + [str(good)], capture_output=True, text=True, timeout=60)
    assert ok.returncode == 0 and "1 valid" in ok.stdout
    model = subprocess.run([sys.executable, "-m", "graft", "validate", "--robot", "panther", "--tree-nodes-model"],
                           capture_output=True, text=True, timeout=60)
    assert model.returncode == 0 and "<TreeNodesModel>" in model.stdout
