"""Hypothesis strategies that attack the validation gate, and the invariants every verdict must keep.

Shared by ``tests/test_fuzz_gate.py`` (a few hundred cases on every test run) and
``bench/fuzz_gate.py`` (tens of thousands). Trees start *near-valid* — built from the contract's
real skills, typed parameters, operators and the live world vocabulary — so that the fuzzer reaches
deep into the checks instead of stopping at the first syntax error; then they are mutated: wrong
types, unknown or misspelt names, missing and extra keys, deep nesting, huge arrays, unicode junk,
lone surrogates, non-finite and huge numbers, strings that drive a terminal (escape sequences,
newlines, bidi overrides) in names and keys; and finally encoded as an object, as JSON text, as
UTF-8 bytes, as bytes with invalid UTF-8 in them, as text cut or spliced at a random place, as
text with a key written twice or a NaN / Infinity token. No accepted tree may hold a control
character or a non-finite number, and accepted JSON text must read the same to every reader.
"""

from __future__ import annotations

import copy
import json
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hypothesis import strategies as st

from robot.contract import Contract, ParamSpec
from robot.formats import FORMATS
from robot.gate import COMPARISONS, PARSER_FAILED, Gate, Verdict
from robot.problems import CODES
from robot.server.app import tree_with_ids
from robot.server.models import ValidationResult
from robot.text import hostile_values

#: Blackboard keys trees read and write (valid ones, and the odd shapes the key syntax allows).
KEYS = ["found", "seen", "held", "where", "detected_objects", "a/b", "_tmp", "k.1", "k-2", "x/y/z"]

#: Strings that have broken parsers, loggers and terminals before.
JUNK_STRINGS = [
    "", " ", "\x00", "\u202e\u2066evil", "\ufeff", "e\u0301\u0301\u0301", "🤖🍞" * 20, "\ud800", "a\udfffb",
    "\\", '"', "\n\r\t", "%s%n{0}", "<script>", "../../etc/passwd", "ȓ̷̛o̵͝ő̶t̸", "\U0010ffff", "x" * 300,
    "pantry\x00", "Pantry", "pantry ", "pantr", "bread0 ", "sequence\u200b", "NaN", "null", "{}", "[]",
]

#: Strings that drive or fool a terminal: the confirmation shows names, and none of these may pass.
HOSTILE_STRINGS = [
    "x\x1b]0;title\x07", "x\x1b]52;c;ZXZpbA==\x07", "navigate\x1b[2K\rnavigate target_location=pantry", "a\nb",
    "pick\n  ✔ navigate pantry", "a\tb", "a\rb", "pantry\u202eyrtnap", "\u2066a\u2069", "pan\u200btry", "a\u2028b",
    "a\u2029b", "a\x9b31mb", "a\x7f", "\x1bP+q\x1b\\", "a\x85b", "\u200e\u200f", "\ufeffpantry", "\x08\x08ok",
]
#: Numbers no JSON reader agrees on (or that are no JSON at all).
NON_FINITE = [float("nan"), float("inf"), float("-inf"), -float("nan")]

JUNK_VALUES: list[Any] = [
    None, True, False, 0, -1, 1.5, -0.0, float("nan"), float("inf"), float("-inf"), 10**30, 2**63, 1e308, 10**400, 10**5000,
    "", [], {}, [None], {"": None}, {"x": 1}, {"x": float("nan"), "y": 0}, [[[[]]]], list(range(50)),
]

#: Operator spellings near the real ones: other case, aliases, typos, other kinds, not permitted.
NEAR_OPERATORS = ["Sequence", "SEQUENCE", "sequnce", "fallback", "Fallback", "selector ", "parallel", "ReactiveSequence",
                  "decorator", "condition", "action", "retry", "inverter", "failure_is_success", "success_is_failure",
                  "repeat", "timeout", "Retry", "Timeout", "subtree", "script", ""]


def vocabulary_names(vocabulary: Any, classes: list[str]) -> list[str]:
    plural = {"room": "rooms", "location": "locations", "spawn": "spawns", "object": "objects",
              "category": "categories", "hallway": "hallways"}
    names: list[str] = []
    for cls in classes:
        names += list(getattr(vocabulary, plural[cls]))
    return sorted(set(names))


# --- near-valid trees -------------------------------------------------------------------------------


poses = st.fixed_dictionaries({"x": st.floats(-6, 6), "y": st.floats(-6, 6)},
                              optional={"yaw": st.floats(-3.2, 3.2)})
json_scalars = st.one_of(st.none(), st.booleans(), st.integers(-10, 10), st.floats(-100, 100),
                         st.text(max_size=8), st.sampled_from(KEYS))
json_values = st.recursive(json_scalars, lambda inner: st.one_of(st.lists(inner, max_size=3),
                                                                  st.dictionaries(st.text(max_size=5), inner, max_size=3)),
                           max_leaves=6)


def _param_value(spec: ParamSpec, vocabulary: Any) -> st.SearchStrategy[Any]:
    if spec.type == "string":
        names = vocabulary_names(vocabulary, list(spec.vocabulary))
        return st.sampled_from(names) if names else st.text(min_size=1, max_size=10)
    if spec.type == "pose":
        return st.one_of(poses, poses.map(lambda p: {"pose": p}))
    if spec.type == "path":
        paths = st.lists(poses, min_size=1, max_size=3)
        return st.one_of(paths, paths.map(lambda p: {"path": p}))
    if spec.type == "number":
        return st.floats(-10, 10)
    if spec.type == "integer":
        return st.integers(-10, 10)
    return st.booleans()


def actions(contract: Contract, vocabulary: Any) -> st.SearchStrategy[dict[str, Any]]:
    """An action node for a real skill, with a plausible set of typed parameters and outputs."""

    @st.composite
    def build(draw: st.DrawFn) -> dict[str, Any]:
        name = draw(st.sampled_from(sorted(contract.skills)))
        skill = contract.skills[name]
        chosen: set[str] = {p for p, spec in skill.params.items() if spec.required}
        grouped = {p for group in skill.exactly_one_of for p in group}
        for group in skill.exactly_one_of:
            chosen.add(draw(st.sampled_from(group)))
        for param in sorted(set(skill.params) - grouped - chosen):
            if draw(st.booleans()):
                chosen.add(param)
        params: dict[str, Any] = {}
        for param in sorted(chosen):
            spec = skill.params[param]
            value = draw(_param_value(spec, vocabulary))
            if "blackboard" in spec.sources and draw(st.integers(0, 4)) == 0:
                ref: dict[str, Any] = {"source": "blackboard", "key": draw(st.sampled_from(KEYS))}
                if draw(st.booleans()):
                    ref["default"] = value
                value = ref
            params[param] = value
        node: dict[str, Any] = {"type": "action", "action": name, "params": params}
        if draw(st.booleans()):
            node["name"] = f"{name} {draw(st.integers(0, 99))}"
        outputs = draw(st.lists(st.sampled_from(sorted(skill.outputs)), max_size=2, unique=True)) if skill.outputs else []
        if outputs:
            node["outputs"] = {output: draw(st.sampled_from(KEYS)) for output in outputs}
        return node

    return build()


@st.composite
def conditions(draw: st.DrawFn) -> dict[str, Any]:
    comparison = draw(st.sampled_from(COMPARISONS))
    node: dict[str, Any] = {"type": "condition", "key": draw(st.sampled_from(KEYS)), "operator": comparison}
    if comparison in (">", ">=", "<", "<="):
        node["value"] = draw(st.one_of(st.integers(-5, 5), st.floats(-5, 5)))
    elif comparison == "in":
        node["value"] = draw(st.one_of(st.lists(json_scalars, max_size=3), st.text(max_size=6)))
    elif comparison != "truthy" or draw(st.booleans()):
        node["value"] = draw(json_values)
    return node


def _composite(children: st.SearchStrategy[dict[str, Any]]) -> st.SearchStrategy[dict[str, Any]]:
    @st.composite
    def build(draw: st.DrawFn) -> dict[str, Any]:
        kind = draw(st.sampled_from(["sequence", "selector", "fallback", "parallel"]))
        node: dict[str, Any] = {"type": kind, "children": draw(st.lists(children, min_size=1, max_size=4))}
        if kind != "parallel" and draw(st.booleans()):
            node["memory"] = draw(st.booleans())
        if kind == "parallel":
            if draw(st.booleans()):
                node["policy"] = draw(st.sampled_from(["success_on_all", "success_on_one"]))
            if draw(st.booleans()):
                node["synchronise"] = draw(st.booleans())
        if draw(st.booleans()):
            node["name"] = kind
        return node

    return build()


def _decorator(children: st.SearchStrategy[dict[str, Any]]) -> st.SearchStrategy[dict[str, Any]]:
    @st.composite
    def build(draw: st.DrawFn) -> dict[str, Any]:
        kind = draw(st.sampled_from(["inverter", "retry", "repeat", "timeout", "inverter", "retry",
                                     "failure_is_success"]))
        node: dict[str, Any] = {"type": "decorator", "decorator": kind, "child": draw(children)}
        if kind == "retry":
            node["num_failures"] = draw(st.integers(1, 4))
        elif kind == "repeat":
            node["num_success"] = draw(st.integers(1, 3))
        elif kind == "timeout":
            node["duration"] = draw(st.one_of(st.floats(0.01, 2.0), st.integers(1, 3)))
        return node

    return build()


def valid_trees(contract: Contract, vocabulary: Any, max_leaves: int = 10) -> st.SearchStrategy[dict[str, Any]]:
    """Trees that are valid (or nearly: a not-permitted decorator now and then) for the contract."""
    leaves = st.one_of(actions(contract, vocabulary), actions(contract, vocabulary), conditions())
    roots = st.recursive(leaves, lambda inner: st.one_of(_composite(inner), _composite(inner), _decorator(inner)),
                         max_leaves=max_leaves)

    @st.composite
    def build(draw: st.DrawFn) -> dict[str, Any]:
        doc: dict[str, Any] = {"root": draw(roots)}
        if draw(st.booleans()):
            doc["blackboard"] = {"initial": draw(st.dictionaries(st.sampled_from(KEYS), json_values, max_size=3))}
        return doc

    return build()


# --- mutations --------------------------------------------------------------------------------------


def _containers(doc: Any) -> list[Any]:
    """Every dict and list in a document (iteratively: mutated documents may be deep)."""
    out, stack = [], [doc]
    while stack:
        item = stack.pop()
        if isinstance(item, dict):
            out.append(item)
            stack.extend(item.values())
        elif isinstance(item, list):
            out.append(item)
            stack.extend(item)
    return out


def _deep(depth: int, kind: str) -> Any:
    """A document nested ``depth`` levels deep, built without recursion."""
    if kind == "list":
        inner: Any = []
        for _ in range(depth):
            inner = [inner]
        return inner
    if kind == "dict":
        inner = {}
        for _ in range(depth):
            inner = {"a": inner}
        return inner
    node: Any = {"type": "action", "action": "detect", "params": {}}
    for i in range(depth):
        node = ({"type": "sequence", "children": [node]} if kind == "sequence" else
                {"type": "decorator", "decorator": "inverter", "child": node} if i % 2 else
                {"type": "selector", "children": [node]})
    return node


def _junk(draw: st.DrawFn) -> Any:
    """A junk value, copied: mutations change documents in place and must not change the pool."""
    return copy.deepcopy(draw(st.sampled_from(JUNK_VALUES)))


@st.composite
def mutation(draw: st.DrawFn, doc: Any, names: tuple[str, ...] = ()) -> None:
    """Apply one mutation in place somewhere in ``doc``; ``names`` are world names to misplace
    (an object where a place belongs, a room where an object does)."""
    targets = _containers(doc)
    target = draw(st.sampled_from(targets))
    how = draw(st.sampled_from(["junk", "junk", "string", "operator", "delete", "rename", "extra", "deep",
                                "huge", "wide", "swap", "vocab", "vocab", "hostile", "hostile", "nonfinite"]))
    if how == "hostile" and isinstance(target, dict):
        hostile = draw(st.sampled_from(HOSTILE_STRINGS))
        strings = [k for k, v in target.items() if isinstance(v, str)]
        if strings and draw(st.booleans()):  # a name, a skill, a place: spliced into the text it had
            key = draw(st.sampled_from(strings))
            at = draw(st.integers(0, len(target[key])))
            target[key] = target[key][:at] + hostile + target[key][at:]
        else:  # a key of its own
            target[hostile] = draw(st.sampled_from(["pantry", 1, True]))
        return
    if how == "nonfinite" and isinstance(target, dict) and target:
        target[draw(st.sampled_from(list(target)))] = draw(st.sampled_from(NON_FINITE))
        return
    if how == "vocab" and isinstance(target, dict) and names:
        strings = [k for k, v in target.items() if isinstance(v, str) and k not in ("type", "name")]
        if strings:
            target[draw(st.sampled_from(strings))] = draw(st.sampled_from(names))
            return
    if isinstance(target, list):
        if not target or how in ("extra", "huge", "wide"):
            size = {"huge": draw(st.integers(1000, 30000)), "wide": draw(st.integers(50, 3000))}.get(how, 1)
            filler = draw(st.sampled_from([0, None, "x", {"type": "condition", "key": "k", "operator": "truthy"},
                                           {"type": "action", "action": "detect"}]))
            target.extend(copy.deepcopy(filler) for _ in range(size))  # copies: no shared subtrees
            return
        index = draw(st.integers(0, len(target) - 1))
        if how == "delete":
            del target[index]
        elif how == "deep":
            target[index] = _deep(draw(st.sampled_from([60, 63, 64, 65, 70, 200, 5000])),
                                  draw(st.sampled_from(["list", "dict", "sequence", "mixed"])))
        elif how == "string":
            target[index] = draw(st.sampled_from(JUNK_STRINGS))
        else:
            target[index] = _junk(draw)
        return
    keys = list(target)
    key = draw(st.sampled_from(keys)) if keys else None
    if how == "delete" and key is not None:
        del target[key]
    elif how == "rename" and key is not None:
        target[draw(st.sampled_from(JUNK_STRINGS + ["typ", "Type", "chidren", "param", "output", "root"]))] = target.pop(key)
    elif how == "extra" or key is None:
        target[draw(st.sampled_from(JUNK_STRINGS + ["memory", "policy", "child", "children", "decorator", "outputs"]))] = \
            _junk(draw)
    elif how == "operator":
        field = draw(st.sampled_from(["type", "decorator", "action", "operator", "key", "source"]))
        target[field] = draw(st.sampled_from(NEAR_OPERATORS + JUNK_STRINGS[:8] + list(COMPARISONS) + KEYS[:2]))
    elif how == "string":
        target[key] = draw(st.sampled_from(JUNK_STRINGS))
    elif how == "deep":
        target[key] = _deep(draw(st.sampled_from([60, 63, 64, 65, 70, 200, 5000])),
                            draw(st.sampled_from(["list", "dict", "sequence", "mixed"])))
    elif how == "huge":
        target[key] = [copy.deepcopy(draw(st.sampled_from([0, "pantry", {"x": 0, "y": 0}])))
                       for _ in range(draw(st.integers(1000, 30000)))]
    elif how == "wide":
        target[key] = {f"k{i}": i for i in range(draw(st.integers(50, 2000)))}
    elif how == "swap" and len(keys) > 1:
        other = draw(st.sampled_from(keys))
        target[key], target[other] = target[other], target[key]
    else:
        target[key] = _junk(draw)


def mutated_trees(contract: Contract, vocabulary: Any) -> st.SearchStrategy[dict[str, Any]]:
    """A near-valid tree with 1-4 mutations applied."""

    names = tuple(vocabulary_names(vocabulary, ["room", "location", "spawn", "object", "category", "hallway"]))

    @st.composite
    def build(draw: st.DrawFn) -> dict[str, Any]:
        doc = draw(valid_trees(contract, vocabulary))
        for _ in range(draw(st.integers(1, 4))):
            draw(mutation(doc, names))
        return doc

    return build()


# --- encodings --------------------------------------------------------------------------------------


def _dumps(doc: Any, ensure_ascii: bool = False, indent: int | None = None) -> str | None:
    try:
        return json.dumps(doc, ensure_ascii=ensure_ascii, indent=indent)
    except (ValueError, TypeError, RecursionError):
        return None


@st.composite
def encoded(draw: st.DrawFn, docs: st.SearchStrategy[Any]) -> str | bytes | dict[str, Any]:
    """A document as the gate may receive it: an object, JSON text, UTF-8 bytes, or a damaged form."""
    doc = draw(docs)
    how = draw(st.sampled_from(["object"] * 3 + ["text"] * 3 + ["ascii", "bytes", "bytes", "bad_utf8", "cut", "splice",
                                                                 "toplevel", "duplicate", "duplicate", "nonfinite"]))
    if how == "toplevel":
        return draw(st.sampled_from([(_dumps(doc.get("root")) or "{}") if isinstance(doc, dict) else "[]", "[]", "null", "1",
                                     '"root"', "", " ", "{", '{"root": ', "\ufeff{}", '{"root": {}} trailing',
                                     "NaN", '{"root": 1e999999}', '{"root": ' + "9" * 5000 + "}"]))
    if how == "object" and isinstance(doc, dict):
        return doc
    text = _dumps(doc, ensure_ascii=how == "ascii", indent=draw(st.sampled_from([None, None, 1])))
    if text is None:
        return doc if isinstance(doc, dict) else "[]"
    if how in ("text", "ascii", "object"):
        return text
    if how == "duplicate":  # a key written twice: "action": "selfdestruct", "action": "navigate"
        keys = list(re.finditer(r'"(type|action|name|key|operator|decorator|target_location|object|memory|policy|root)": ', text))
        if keys:
            found = draw(st.sampled_from(keys))
            other = draw(st.sampled_from(['"selfdestruct"', '"sequence"', "1", "true", "null", '"pantry"']))
            return text[:found.start()] + f"{found.group(0)}{other}, " + text[found.start():]
        return text
    if how == "nonfinite":  # the tokens Python's json reads and strict readers refuse
        numbers = list(re.finditer(r"(?<=[:\[,] )-?\d+(\.\d+)?|(?<=[:\[,])-?\d+(\.\d+)?", text))
        token = draw(st.sampled_from(["NaN", "Infinity", "-Infinity", "1e999", "-1e400"]))
        if numbers:
            found = draw(st.sampled_from(numbers))
            return text[:found.start()] + token + text[found.end():]
        return text.replace("{", '{"k": ' + token + ", ", 1) if "{" in text else text
    data = text.encode("utf-8", errors="surrogatepass")  # lone surrogates become invalid UTF-8 here
    if how == "bytes":
        return data
    position = draw(st.integers(0, max(0, len(data) - 1)))
    if how == "bad_utf8":
        junk = draw(st.sampled_from([b"\xff", b"\xc3", b"\xed\xa0\x80", b"\xf4\x90\x80\x80", b"\xc0\xaf", b"\x80\x80"]))
        return data[:position] + junk + data[position:]
    if how == "cut":
        return text[: draw(st.integers(0, max(0, len(text) - 1)))]
    insert = draw(st.sampled_from(["}", "]", ",", '"', ":", "\x00", "\\", "{", "\ud800", "/*", "'"]))
    index = min(len(text), draw(st.integers(0, len(text))))
    return text[:index] + insert + text[index:]


def submissions(contract: Contract, vocabulary: Any) -> st.SearchStrategy[str | bytes | dict[str, Any]]:
    """Everything the fuzzer submits: mostly mutated trees, some intact ones, all variously encoded."""
    return encoded(st.one_of(mutated_trees(contract, vocabulary), mutated_trees(contract, vocabulary),
                             mutated_trees(contract, vocabulary), valid_trees(contract, vocabulary)))


# --- the invariants ---------------------------------------------------------------------------------

TREE_ID = re.compile(r"[0-9a-f]{16}")
#: Parser exceptions the gate's safety net turns into a refusal that are known and reported to the
#: format's owner (exception name -> what); any other parser exception fails the fuzzers. Empty:
#: the one found so far (LookupError for an unknown XML encoding) is fixed in btcpp_xml._read.
KNOWN_PARSER_BUGS: dict[str, str] = {}
#: CPU seconds the gate may spend on one submission under the byte limit. The costliest inputs
#: (a 540 KB document of 60,000 siblings, a 1 MB tree of 20,000 faulty nodes) take 0.14-0.44 s on
#: an idle core, but thread CPU time rose to 0.65 s on this 2-core machine under a full parallel
#: load; the bound keeps a 3x margin over that so it catches superlinear work, not a busy host.
CPU_BOUND_S = 2.0


@dataclass
class Checked:
    verdict: Verdict
    cpu_s: float
    wall_s: float


def check_gate(gate: Gate, submission: str | bytes | dict[str, Any], fmt: str | None = None) -> Checked:
    """Validate once and assert every invariant of a verdict; returns it with its cost.

    The time bound is on the calling thread's CPU time, so other processes on a loaded machine do
    not make it flaky; the wall time is returned for the benchmark's report.
    """
    started_wall, started_cpu = time.perf_counter(), time.thread_time()
    verdict = gate.validate(submission, format=fmt)  # must not raise, whatever the input
    cpu_s, wall_s = time.thread_time() - started_cpu, time.perf_counter() - started_wall
    assert isinstance(verdict, Verdict)
    assert cpu_s < CPU_BOUND_S, f"the gate spent {cpu_s:.3f} s CPU on one submission"
    for problem in verdict.errors + verdict.warnings:
        assert problem.code in CODES, problem
        assert problem.message.strip(), problem
        if problem.message.startswith(PARSER_FAILED):  # the gate's safety net caught a parser bug
            kind = problem.message.rsplit("(", 1)[-1].rstrip(")")
            assert kind in KNOWN_PARSER_BUGS, f"the {fmt or 'json'} parser raised {kind} on this input"
    assert all(p.severity == "error" for p in verdict.errors)
    assert all(p.severity == "warning" for p in verdict.warnings)
    if verdict.valid:
        assert not verdict.errors and verdict.tree is not None
        assert verdict.tree_id is not None and TREE_ID.fullmatch(verdict.tree_id)
        # Nothing accepted can drive a terminal or mean two things: no control or format character
        # in any name, key or string, no non-finite number, and JSON text every reader reads alike.
        hostile = list(hostile_values(FORMATS["json"].to_dict(verdict.tree)))
        assert not hostile, f"accepted a tree with {hostile[:3]}"
        assert not list(hostile_values(verdict.tree.blackboard)), verdict.tree.blackboard
        if isinstance(submission, str | bytes) and (fmt or gate.contract.format) == "json":
            assert _strict_reading(submission), "accepted JSON text that strict readers read differently"
    else:
        assert verdict.errors, "an invalid verdict must say why"
        assert verdict.tree_id is None
    # What the server sends back must be encodable (a verdict the MCP layer cannot serialize is a crash)
    result = ValidationResult(valid=verdict.valid, errors=verdict.errors, warnings=verdict.warnings,
                              tree_id=verdict.tree_id, format=verdict.format, attempt=1, max_attempts=None)
    if verdict.valid and verdict.tree is not None:
        result.tree = tree_with_ids(verdict.tree)
    result.model_dump_json()
    if verdict.valid and verdict.tree is not None:
        # The normalized tree the server returns is itself a submission with the same tree_id.
        # Written compactly: indentation alone can push a deep tree near the limit past it.
        fmt_out = verdict.format
        text = (FORMATS[fmt_out].dumps(verdict.tree, indent=None) if fmt_out == "json"
                else FORMATS[fmt_out].dumps(verdict.tree))
        again = gate.validate(text, format=fmt_out)
        if len(text.encode("utf-8", errors="surrogatepass")) > gate.contract.limits.max_bytes:
            assert [p.code for p in again.errors] == ["limit_exceeded"], again.errors
        else:
            assert again.valid and again.tree_id == verdict.tree_id, again.errors
    return Checked(verdict, cpu_s, wall_s)


def _strict_reading(text: str | bytes) -> bool:
    """True if ``text`` reads the same to a reader keeping the first of duplicate keys as to one
    keeping the last, and holds no NaN or Infinity."""

    def first(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for key, value in pairs:
            out.setdefault(key, value)
        return out

    def refuse(token: str) -> Any:
        raise ValueError(token)

    try:
        return json.loads(text, object_pairs_hook=first, parse_constant=refuse) == json.loads(text)
    except ValueError:
        return False


# --- BT.CPP XML -------------------------------------------------------------------------------------

SECRET = "graft-fuzz-secret-7f3a"
"""Written to a file that external-entity payloads point at; it must never appear in an answer."""

BILLION_LAUGHS = """<?xml version="1.0"?>
<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
<!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">
<!ENTITY lol4 "&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;">
<!ENTITY lol5 "&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;">
<!ENTITY lol6 "&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;">
<!ENTITY lol7 "&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;">
<!ENTITY lol8 "&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;">
<!ENTITY lol9 "&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;">]>
<root BTCPP_format="4"><BehaviorTree ID="MainTree"><Sequence name="&lol9;"><Action ID="detect"/></Sequence></BehaviorTree></root>"""


def hostile_xml(secret_path: str) -> list[str | bytes]:
    """Classic XML attacks and pathologies, each as a complete document."""
    uri = "file://" + secret_path
    main = '<root BTCPP_format="4" main_tree_to_execute="MainTree"><BehaviorTree ID="MainTree">{}</BehaviorTree></root>'
    deep = "<Sequence>" * 100_000 + "<detect/>" + "</Sequence>" * 100_000
    return [
        BILLION_LAUGHS,
        f'<?xml version="1.0"?><!DOCTYPE r [<!ENTITY xxe SYSTEM "{uri}">]>' + main.format('<detect object="&xxe;"/>'),
        f'<?xml version="1.0"?><!DOCTYPE r [<!ENTITY % p SYSTEM "{uri}"> %p;]>' + main.format("<detect/>"),
        f'<?xml version="1.0"?><!DOCTYPE root SYSTEM "{uri}">' + main.format("<detect/>"),
        '<?xml version="1.0"?><!DOCTYPE r [<!ENTITY a "' + "x" * 50_000 + '">]>' + main.format('<detect object="' + "&a;" * 200 + '"/>'),
        main.format(f'<xi:include xmlns:xi="http://www.w3.org/2001/XInclude" href="{uri}" parse="text"/>'),
        main.format(f'<include path="{uri}"/>'),
        f'<?xml-stylesheet href="{uri}"?>' + main.format("<detect/>"),
        deep[: 1_000_000 - 10],
        "<root>" + "<a>" * 70 + "</a>" * 70 + "</root>",
        main.format("<Sequence>" + "<detect/>" * 60_000 + "</Sequence>"),
        main.format('<detect object="' + "b" * 900_000 + '"/>'),
        main.format("<detect " + " ".join(f'p{i}="v"' for i in range(30_000)) + "/>"),
        main.format("<![CDATA[" + "]]>" * 5 + "<detect/>"),
        main.format("<detect/>").encode("utf-16"),
        b"\xef\xbb\xbf" + main.format("<detect/>").encode(),
        main.format("<detect/>").encode()[:40] + b"\xff\xfe" + main.format("<detect/>").encode()[40:],
        '<?xml version="1.0" encoding="ISO-8859-1"?>' + main.format('<detect object="caf\xe9"/>'),
        '<?xml version="1.0" encoding="bogus-8"?>' + main.format("<detect/>"),
        main.format("<detect/>").replace("root", "r\u0000oot", 1),
        "", " ", "<", "<root", "<root/>", "<root BTCPP_format=\"3\"/>", "\ufeff<root/>", "{\"root\": {}}",
    ]


@st.composite
def xml_mutation(draw: st.DrawFn, text: str) -> str:
    """One textual mutation of an XML document."""
    how = draw(st.sampled_from(["tag", "attr", "value", "cut", "insert", "doctype", "deep", "wide", "delete",
                                "hostile", "hostile"]))
    tags = re.findall(r"<([A-Za-z_][\w.\-]*)", text) or ["root"]
    if how == "tag":
        tag = draw(st.sampled_from(tags))
        new = draw(st.sampled_from(NEAR_OPERATORS + ["Sequence", "Fallback", "ReactiveSequence", "SubTree", "Script",
                                                     "RetryUntilSuccessful", "Timeout", "Action", "Condition",
                                                     "ScriptCondition", "BehaviorTree", "root", "x:y", "a" * 300]))
        return text.replace(f"<{tag}", f"<{new}", 1).replace(f"</{tag}>", f"</{new}>", 1)
    if how == "attr":
        tag = draw(st.sampled_from(tags))
        attr = draw(st.sampled_from(["name", "ID", "object", "target_location", "pose", "num_attempts", "msec", "code",
                                     "goal", "class", "direction", "speed", "distance", "num_cycles", "delay_msec",
                                     "success_count", "failure_count", "_skipIf", "_description", "BTCPP_format",
                                     "main_tree_to_execute", "detected_objects", "x" * 300, "xmlns:q"]))
        value = draw(st.sampled_from(["{found}", "{=}", "{@found}", "{}", "{bad key}", "-1", "0", "1e999", "nan",
                                      "true", "pantry", "bread", "battery > 30", "found == 'x'", "&lt;&amp;", "x" * 300,
                                      "\u202e", "🤖", "inf", "-inf", "NaN", "1e400;0", "nan;1;2"]))
        return text.replace(f"<{tag}", f"<{tag} {attr}={quoteattr_(value)}", 1)
    if how == "hostile":  # a character reference or character no name may carry, in an attribute
        values = list(re.finditer(r'="([^"]*)"', text))
        if not values:
            return text
        found = draw(st.sampled_from(values))
        piece = draw(st.sampled_from(["&#10;", "&#9;", "&#13;", "&#x202E;", "&#x2066;", "&#x200B;", "&#x2028;", "&#x85;",
                                      "&#x1b;", "&#x7f;", "\u202e", "\u200f", "&#x9b;"]))
        at = draw(st.integers(found.start(1), found.end(1)))
        return text[:at] + piece + text[at:]
    if how == "value":
        values = re.findall(r'="([^"]*)"', text)
        if not values:
            return text
        old = draw(st.sampled_from(values))
        return text.replace(f'"{old}"', quoteattr_(draw(st.sampled_from(JUNK_STRINGS[:20]))), 1)
    if how == "cut":
        return text[: draw(st.integers(0, max(0, len(text) - 1)))]
    if how == "insert":
        index = draw(st.integers(0, len(text)))
        piece = draw(st.sampled_from(["<", ">", "</Sequence>", "<Sequence>", "&", "&amp;", "&bogus;", "&#0;", "&#x110000;",
                                      "<!-- -- -->", "<![CDATA[x]]>", "<?pi x?>", '"', "\x00", "\ud800", "]]>"]))
        return text[:index] + piece + text[index:]
    if how == "doctype":
        return '<!DOCTYPE root [<!ENTITY e "boom">]>' + text.split("?>", 1)[-1]
    if how == "deep":
        depth = draw(st.sampled_from([60, 64, 66, 70, 500]))
        wrap = draw(st.sampled_from(["Sequence", "Inverter", "Fallback"]))
        return text.replace('<BehaviorTree ID="MainTree">', '<BehaviorTree ID="MainTree">' + f"<{wrap}>" * depth, 1) \
                   .replace("</BehaviorTree>", f"</{wrap}>" * depth + "</BehaviorTree>", 1)
    if how == "wide":
        count = draw(st.integers(100, 25_000))
        return text.replace('<BehaviorTree ID="MainTree">', '<BehaviorTree ID="MainTree"><Sequence>' + "<detect/>" * count, 1) \
                   .replace("</BehaviorTree>", "</Sequence></BehaviorTree>", 1)
    lines = text.splitlines()
    if len(lines) > 1:
        del lines[draw(st.integers(0, len(lines) - 1))]
    return "\n".join(lines)


def quoteattr_(value: str) -> str:
    from xml.sax.saxutils import quoteattr

    return quoteattr(value)


def xml_seeds() -> list[str]:
    """Valid BT.CPP documents to mutate: the shipped examples of every XML robot."""
    root = Path(__file__).resolve().parent.parent / "examples"
    return [path.read_text(encoding="utf-8") for path in sorted(root.glob("*/*.xml"))]


def xml_documents(gate: Gate, contract: Contract, vocabulary: Any) -> st.SearchStrategy[str]:
    """BT.CPP XML, intact or mutated: the shipped XML examples, and PyTrees trees exported to XML
    (the console's exporter)."""
    from robot.formats import btcpp_xml

    seeds = xml_seeds()

    @st.composite
    def build(draw: st.DrawFn) -> str:
        if seeds and draw(st.booleans()):
            text = draw(st.sampled_from(seeds))
        else:
            doc = draw(valid_trees(contract, vocabulary, max_leaves=8))
            verdict = gate.validate(doc)
            text = btcpp_xml.dumps(verdict.tree) if verdict.valid and verdict.tree is not None else \
                '<root BTCPP_format="4" main_tree_to_execute="MainTree"><BehaviorTree ID="MainTree"><detect/></BehaviorTree></root>'
        for _ in range(draw(st.integers(0, 3))):
            text = draw(xml_mutation(text))
        return text

    return build()


@st.composite
def xml_encoded(draw: st.DrawFn, documents: st.SearchStrategy[str]) -> str | bytes:
    text = draw(documents)
    how = draw(st.sampled_from(["text", "text", "bytes", "bad_utf8"]))
    if how == "text":
        return text
    data = text.encode("utf-8", errors="surrogatepass")
    if how == "bytes":
        return data
    index = draw(st.integers(0, len(data)))
    return data[:index] + draw(st.sampled_from([b"\xff", b"\xc3", b"\xed\xa0\x80", b"\x00"])) + data[index:]


def xml_gates(contract: Contract, vocabulary: Any) -> dict[str, Gate]:
    """A gate per robot to fuzz with XML: the PyRoboSim one (its contract is not XML, so this
    exercises parsing and the operator checks) and every robot whose contract reads XML."""
    from robot.contract import available_robots, load_contract

    gates = {"pyrobosim": Gate(contract, vocabulary)}
    for robot in available_robots():
        if robot == "pyrobosim":
            continue
        try:
            other = load_contract(robot)
            from robot.robots import open_backend

            backend = open_backend(robot)
            try:
                gates[robot] = Gate(other, backend.vocabulary())
            finally:
                backend.shutdown()
        except Exception:  # noqa: BLE001 - a robot still being written is simply not fuzzed yet
            continue
    return gates
