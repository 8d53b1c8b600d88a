"""The validation gate: the robot's only defence against whatever tree is submitted.

parse (format edge) -> check the IR against the contract and the live vocabulary -> verdict.
The gate returns *all* problems at once, each with a stable code (``robot.problems.CODES``), so an
agent can repair everything in one retry. It never raises on bad input: not-JSON, a 50 MB payload,
100,000-deep nesting or unicode junk each come back as a problem.

A valid tree is also *normalized*: operator aliases become their canonical name and every
operator setting the tree left out gets the contract's default. Its ``tree_id`` is the content
hash of that normalized tree, so the runtime executes exactly what was validated.
"""

from __future__ import annotations

import gc
import hashlib
import json
import logging
import math
from collections.abc import Collection, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

from rapidfuzz import fuzz, process
from rapidfuzz.utils import default_process

from robot.btcpp_contract import BINDERS
from robot.contract import Contract, FieldSpec, ParamSpec, SkillSpec
from robot.formats import FORMATS
from robot.ir import Action, Composite, Condition, Decorator, Node, Param, Tree
from robot.problems import Problem
from robot.text import hostile_values

#: World-vocabulary classes and the attribute of a vocabulary object that lists them.
VOCABULARY_CLASSES = {"room": "rooms", "location": "locations", "spawn": "spawns", "object": "objects",
                      "category": "categories", "hallway": "hallways", "waypoint": "waypoints",
                      "detection_class": "detection_classes"}
COMPARISONS = ("==", "!=", ">", ">=", "<", "<=", "in", "contains", "truthy")
#: Problems of one severity a verdict lists; beyond it, one problem counts the rest.
MAX_LISTED = 200
#: The message of the refusal the gate gives when a parser itself fails (a parser bug, logged).
PARSER_FAILED = "the parser could not read this submission"
log = logging.getLogger("graft.gate")
NUMERIC_COMPARISONS = frozenset({">", ">=", "<", "<="})


@dataclass(slots=True)
class Verdict:
    """The gate's answer for one submission."""

    valid: bool
    errors: list[Problem] = field(default_factory=list)
    warnings: list[Problem] = field(default_factory=list)
    tree: Tree | None = None
    tree_id: str | None = None
    format: str = "json"


def vocabulary_sets(vocabulary: Any) -> dict[str, frozenset[str]]:
    """Accept a WorldVocabulary-like object or a mapping (plural or singular keys) -> class sets."""
    out: dict[str, frozenset[str]] = {}
    for cls, plural in VOCABULARY_CLASSES.items():
        if isinstance(vocabulary, Mapping):
            names = vocabulary.get(plural, vocabulary.get(cls, ()))
        else:
            names = getattr(vocabulary, plural, ())
        out[cls] = frozenset(names or ())
    return out


def tree_hash(tree: Tree) -> str:
    """Content hash of a normalized tree: the id under which it may be executed."""
    serializer = FORMATS["json"]
    canonical = json.dumps(serializer.to_dict(tree), sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(canonical.encode("utf-8", errors="surrogatepass")).hexdigest()[:16]


#: How alike (rapidfuzz's normalized Indel similarity, 0-100) a name must be to an allowed one to be
#: offered as "did you mean": a typo or two ("pantri", "kichen", "gaol") is; a different word that
#: merely shares letters ("garage" and "fridge_storage") is not.
CLOSE_MATCH = 70


def closest(word: str, choices: Collection[str]) -> str | None:
    """The allowed name ``word`` is most likely a misspelling of, or None when none is close:
    the most similar one at :data:`CLOSE_MATCH` or above (case-insensitive), else the only one
    it begins ("fridge" for "fridge_storage")."""
    options = sorted(choices)
    if not word or not options:
        return None
    best = process.extractOne(word, options, scorer=fuzz.ratio, processor=default_process, score_cutoff=CLOSE_MATCH)
    if best:
        return best[0]
    key = word.casefold()
    prefixed = [option for option in options if len(key) >= 3 and option.casefold().startswith(key)]
    return prefixed[0] if len(prefixed) == 1 else None


def did_you_mean(word: str, choices: Collection[str], listed: int = 12) -> str:
    """A hint naming the closest choice (only a close one), and the allowed values when there are few of them."""
    options = sorted(choices)
    best = closest(word, options)
    shown = ", ".join(options[:listed]) + (", ..." if len(options) > listed else "")
    if best:
        return f"did you mean {best!r}? allowed: {shown}"
    return f"allowed: {shown}" if options else ""


@contextmanager
def _collector_paused() -> Iterator[None]:
    """Pause the cyclic garbage collector while one bounded submission is examined.

    Parsing allocates a few objects per node that all survive until the verdict. In a process that
    also holds a simulator's heap, those allocations trigger full collections that walk the whole
    heap, which made validation superlinear (measured: 9 µs/node at 1,000 nodes, 18 at 10,000).
    The limits bound the work, and the IR has no reference cycles, so nothing is lost by waiting.
    """
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


class Gate:
    """Checks trees against one contract and one world vocabulary."""

    def __init__(self, contract: Contract, vocabulary: Any) -> None:
        self.contract = contract
        self.vocabulary = vocabulary_sets(vocabulary)
        self._operator_names = contract.operator_names
        self._permitted = {name for name, spec in contract.operators.items() if spec.permitted}
        self._permitted_by_kind = {kind: [n for n, s in contract.operators.items() if s.kind == kind and s.permitted]
                                   for kind in ("composite", "decorator", "condition", "action")}

    def validate(self, bt: str | bytes | dict[str, Any], format: str | None = None) -> Verdict:
        """Parse and check a submission; never raises on any input."""
        fmt = format or self.contract.format
        parser = FORMATS.get(fmt)
        if parser is None:
            problem = Problem(code="syntax", message=f"unknown tree format {fmt!r}",
                              hint=f"formats: {', '.join(sorted(FORMATS))}; this robot reads {self.contract.format}")
            return Verdict(valid=False, errors=[problem], format=fmt)
        try:
            with _collector_paused():
                tree, problems = parser.parse(bt, self.contract.limits)
                binder = BINDERS.get(fmt)
                if tree is not None and binder is not None:
                    # Contract-dependent normalization a format needs before the checks (BT.CPP
                    # XML: port strings converted by the declared type, output ports split off).
                    problems.extend(binder(tree, self.contract))
                if tree is not None:
                    problems.extend(self._check_tree(tree))
        except RecursionError:
            tree, problems = None, [Problem(code="limit_exceeded", message="tree nests too deeply to examine",
                                            hint=f"Trees may nest at most {self.contract.limits.max_depth} nodes deep.")]
        except Exception as exc:  # noqa: BLE001 - a bug in a parser must not become a crash of the robot
            log.error("the %s parser failed on a submission (a bug to fix): %s: %r", fmt, type(exc).__name__,
                      str(exc)[:200], exc_info=True)
            tree, problems = None, [Problem(code="syntax", message=f"{PARSER_FAILED} ({type(exc).__name__})",
                                            hint="Check the document against the format guide; this robot could not read it.")]
        errors = _listed([p for p in problems if p.severity == "error"])
        warnings = _listed([p for p in problems if p.severity == "warning"])
        if errors or tree is None:
            return Verdict(valid=False, errors=errors, warnings=warnings, format=fmt)
        return Verdict(valid=True, warnings=warnings, tree=tree, tree_id=tree_hash(tree), format=fmt)

    # --- the checks ----------------------------------------------------------------------

    def _check_tree(self, tree: Tree) -> list[Problem]:
        problems: list[Problem] = []
        written: set[str] = set(tree.blackboard)
        reads: list[tuple[Node, str]] = []
        word = "port" if tree.format == "xml" else "parameter"
        problems.extend(_hostile_text(tree))
        for node in tree.walk():
            if isinstance(node, Action):
                self._check_action(node, problems, word)
                written.update(node.outputs.values())
                reads.extend((node, p.key) for p in node.params.values() if p.source == "blackboard" and p.key)
            elif isinstance(node, Condition):
                self._check_condition(node, problems)
                if node.key:
                    reads.append((node, node.key))
            else:
                self._check_control(node, problems)
        for node, key in reads:
            if key not in written:
                problems.append(Problem(
                    code="unwritten_blackboard_key", node=node.id, pointer=node.source, severity="warning",
                    message=f"reads blackboard key {key!r}, which nothing writes or initialises",
                    hint=did_you_mean(key, written) or "map a skill output to it with 'outputs', or set it in blackboard.initial"))
        return problems

    def _operator(self, node: Node, kind: str, problems: list[Problem]) -> str | None:
        """Resolve the node's operator; report unknown, wrong-kind and not-permitted operators."""
        canonical = self._operator_names.get(node.operator)
        if canonical is None and kind in ("composite", "decorator") and node.operator in self.contract.skills:
            problems.append(Problem(code="bad_structure", node=node.id, pointer=node.source,
                                    message=f"{node.operator!r} is a skill, a leaf: it cannot have children",
                                    hint="Put the children in a control node (a sequence) next to it."))
            return None
        if canonical is None:
            same_kind = self._permitted_by_kind[kind]
            what = "node type" if kind == "composite" else kind
            choices = same_kind + ["decorator", "condition", "action"] if kind == "composite" else same_kind
            problems.append(Problem(code="unknown_operator", node=node.id, pointer=node.source,
                                    message=f"{node.operator[:60]!r} is not {_a(what)} of this tree format",
                                    hint=did_you_mean(node.operator, choices)))
            return None
        spec = self.contract.operators[canonical]
        same_kind = self._permitted_by_kind[kind]
        if spec.kind != kind:
            problems.append(Problem(code="unknown_operator", node=node.id, pointer=node.source,
                                    message=f"{node.operator!r} is a {spec.kind}, not a {kind}",
                                    hint=did_you_mean(node.operator, same_kind)))
            return None
        if canonical not in self._permitted:
            problems.append(Problem(code="operator_not_permitted", node=node.id, pointer=node.source,
                                    message=f"this robot does not permit the {canonical!r} {kind}",
                                    hint=f"permitted {kind}s: {', '.join(same_kind)}"))
            return None
        node.operator = canonical
        return canonical

    def _check_control(self, node: Node, problems: list[Problem]) -> None:
        kind = node.kind
        canonical = self._operator(node, kind, problems)
        if canonical is None:
            return
        spec = self.contract.operators[canonical]
        assert isinstance(node, Composite | Decorator)
        node.fields = self._check_fields(node, node.fields, spec.fields, problems)
        count = len(node.children)
        if isinstance(node, Decorator):
            if node.child is None:
                problems.append(Problem(code="bad_structure", node=node.id, pointer=node.source,
                                        message=f"decorator {canonical!r} has no child",
                                        hint='Give it exactly one "child": {...} (not "children"); wrap several nodes in a sequence.'))
            return
        limits = spec.children
        if limits and count < limits.min:
            problems.append(Problem(code="bad_structure", node=node.id, pointer=node.source,
                                    message=f"{canonical} has {count} children, needs at least {limits.min}",
                                    hint="Add the children it should run, or remove the node."))
        if limits and limits.max is not None and count > limits.max:
            problems.append(Problem(code="bad_structure", node=node.id, pointer=node.source,
                                    message=f"{canonical} has {count} children, at most {limits.max} allowed"))

    def _check_fields(self, node: Node, given: dict[str, Any], specs: Mapping[str, FieldSpec],
                      problems: list[Problem]) -> dict[str, Any]:
        """Check operator settings against their specs; return them with defaults filled in."""
        out: dict[str, Any] = {}
        for name, value in given.items():
            spec = specs.get(name)
            if spec is None:
                hint = did_you_mean(name, specs) if specs else f"{node.operator} takes no settings"
                problems.append(Problem(code="unknown_field", node=node.id, pointer=_at(node, f"/{name}"),
                                        message=f"{node.operator} has no setting {name[:40]!r}", hint=hint))
                continue
            problem = _field_problem(name, value, spec)
            if problem:
                code, message, hint = problem
                problems.append(Problem(code=code, node=node.id, pointer=_at(node, f"/{name}"), message=message, hint=hint))
                continue
            out[name] = value
        for name, spec in specs.items():
            if name in given:
                continue
            if spec.required:
                problems.append(Problem(code="missing_field", node=node.id, pointer=node.source,
                                        message=f"{node.operator} needs {name!r}", hint=spec.description))
            elif spec.default is not None:
                out[name] = spec.default
        return out

    def _check_condition(self, node: Condition, problems: list[Problem]) -> None:
        if self._operator(node, "condition", problems) is None:
            return
        if not node.comparison:
            return  # reported by the parser
        if node.comparison not in COMPARISONS:
            problems.append(Problem(code="bad_value", node=node.id, pointer=_at(node, "/operator"),
                                    message=f"{node.comparison[:40]!r} is not a comparison",
                                    hint=did_you_mean(node.comparison, COMPARISONS)))
        elif node.comparison in NUMERIC_COMPARISONS and not _is_number(node.value):
            problems.append(Problem(code="bad_type", node=node.id, pointer=_at(node, "/value"),
                                    message=f"'{node.comparison}' compares numbers, value is {_type_name(node.value)}",
                                    hint="Give a number, or use == / in / contains."))
        elif node.comparison == "in" and not isinstance(node.value, list | str):
            problems.append(Problem(code="bad_type", node=node.id, pointer=_at(node, "/value"),
                                    message=f"'in' needs a list or string value, got {_type_name(node.value)}",
                                    hint='e.g. "operator": "in", "value": ["bread", "butter"]'))

    def _check_action(self, node: Action, problems: list[Problem], word: str = "parameter") -> None:
        if self._operator(node, "action", problems) is None:
            return
        skill = self.contract.skills.get(node.skill)
        if skill is None:
            if node.skill:
                problems.append(Problem(code="unknown_skill", node=node.id, pointer=_at(node, "/action"),
                                        message=f"{node.skill[:60]!r} is not a skill of this robot",
                                        hint=did_you_mean(node.skill, self.contract.skills)))
            return
        self._rename_aliased_params(node, skill, problems, word)
        for name, param in node.params.items():
            spec = skill.params.get(name)
            if spec is None:
                hint = did_you_mean(name, skill.params) if skill.params else f"{node.skill} takes no {word}s"
                problems.append(Problem(code="unknown_param", node=node.id, pointer=_at(node, f"/params/{name}"),
                                        message=f"{node.skill} has no {word} {name[:40]!r}", hint=hint))
                continue
            self._check_param(node, name, param, spec, problems, word)
        for name, spec in skill.params.items():
            if spec.required and name not in node.params:
                problems.append(Problem(code="missing_param", node=node.id, pointer=_at(node, "/params"),
                                        message=f"{node.skill} needs {word} {name!r}",
                                        hint=spec.description or f"type {spec.type}"))
        for group in skill.exactly_one_of:
            present = [name for name in group if name in node.params]
            if not present:
                problems.append(Problem(code="missing_param", node=node.id, pointer=_at(node, "/params"),
                                        message=f"{node.skill} needs one of {', '.join(group)}",
                                        hint=skill.params[group[0]].description))
            elif len(present) > 1:
                problems.append(Problem(code="conflicting_params", node=node.id, pointer=_at(node, "/params"),
                                        message=f"{node.skill} takes only one of {', '.join(group)}, got {', '.join(present)}",
                                        hint=f"keep one of {', '.join(present)}"))
        for output in node.outputs:
            if output not in skill.outputs:
                problems.append(Problem(code="unknown_output", node=node.id, pointer=_at(node, f"/outputs/{output}"),
                                        message=f"{node.skill} writes no output {output[:40]!r}",
                                        hint=did_you_mean(output, skill.outputs)))

    def _rename_aliased_params(self, node: Action, skill: SkillSpec, problems: list[Problem], word: str) -> None:
        """Give parameters named by a former name (``target_loc``) their contract name.

        The renamed tree is the one validated and hashed, so the runtime only ever sees contract
        names; the warning tells the author which name to write from now on.
        """
        renames = {alias: name for name, spec in skill.params.items() for alias in spec.aliases}
        for old in [name for name in node.params if name in renames]:
            new = renames[old]
            if new in node.params:
                problems.append(Problem(code="conflicting_params", node=node.id, pointer=_at(node, f"/params/{old}"),
                                        message=f"{node.skill} got both {new!r} and its former name {old!r}",
                                        hint=f"keep only {new!r}"))
                del node.params[old]
                continue
            node.params = {new if name == old else name: value for name, value in node.params.items()}
            problems.append(Problem(code="renamed_param", node=node.id, pointer=_at(node, f"/params/{old}"),
                                    severity="warning", message=f"{node.skill} {word} {old!r} is now called {new!r}",
                                    hint=f"write {new!r}; {old!r} is still accepted"))

    def _check_param(self, node: Action, name: str, param: Param, spec: ParamSpec, problems: list[Problem],
                     word: str = "parameter") -> None:
        pointer = _at(node, f"/params/{name}")
        if param.source == "blackboard":
            if "blackboard" not in spec.sources:
                problems.append(Problem(code="bad_source", node=node.id, pointer=pointer,
                                        message=f"{node.skill}.{name} must be a literal, not a blackboard key",
                                        hint=spec.description))
                return
            if not param.has_default or param.default is None:
                return
            value = param.default
        else:
            value = param.value
        type_problem = _type_problem(value, spec.type)
        if type_problem:
            problems.append(Problem(code="bad_type", node=node.id, pointer=pointer,
                                    message=f"{node.skill}.{name} must be a {spec.type}: {type_problem}",
                                    hint=spec.description))
            return
        bound = _bound_problem(value, spec)
        if bound:
            problems.append(Problem(code="bad_value", node=node.id, pointer=pointer,
                                    message=f"{node.skill}.{name} {bound}", hint=spec.description))
            return
        if spec.vocabulary and isinstance(value, str):
            allowed: set[str] = set()
            for cls in spec.vocabulary:
                allowed |= self.vocabulary[cls]
            if value not in allowed:
                classes = " or ".join(spec.vocabulary)
                problems.append(Problem(code="unknown_vocabulary", node=node.id, pointer=pointer,
                                        message=f"{value[:60]!r} is not {_a(classes)} in this world",
                                        hint=did_you_mean(value, allowed)))


def _listed(problems: list[Problem]) -> list[Problem]:
    """At most MAX_LISTED problems of a kind, then one saying how many more there are.

    A 1 MB tree of 20,000 faulty nodes would otherwise be answered with 40,000 problems (a 20 MB
    validate_bt result, seconds of serialization on the server's event loop); the first few hundred
    say everything an agent can act on."""
    if len(problems) <= MAX_LISTED:
        return problems
    more = len(problems) - MAX_LISTED
    codes = ", ".join(sorted({p.code for p in problems[MAX_LISTED:]}))
    last = problems[0].severity
    return problems[:MAX_LISTED] + [Problem(code="limit_exceeded", severity=last,
                                            message=f"{more:,} more {last}s not listed ({codes})",
                                            hint=f"Fix the {MAX_LISTED} listed above and submit again.")]


# --- value checks ------------------------------------------------------------------------


def _shown_values(node: Node) -> dict[str, Any]:
    """Everything of a node that is text or a value, keyed as in the JSON spec: what a reviewer
    reads on the confirmation and what the runtime is given."""
    out: dict[str, Any] = {"name": node.name, "type": node.operator}
    if isinstance(node, Action):
        out["action"] = node.skill
        out["params"] = {name: {"key": p.key, "default": p.default} if p.source == "blackboard" else p.value
                         for name, p in node.params.items()}
        out["outputs"] = dict(node.outputs)
    elif isinstance(node, Condition):
        out.update(key=node.key, operator=node.comparison, value=node.value)
    elif isinstance(node, Composite | Decorator):
        out.update(node.fields)
    return out


def _hostile_text(tree: Tree) -> list[Problem]:
    """Control and format characters in any name, key or string, and numbers that are not finite.

    A model writes the names the operator's confirmation shows; an escape sequence or a newline
    there could make the screen say something the tree does not do. A NaN compares false with
    everything and serializes as a bare token strict JSON readers refuse (or as null, which then
    hashes to another tree). Both are refused in every format, before anything else is believed.
    """
    problems: list[Problem] = []
    found = [(node, where, kind, message) for node in tree.walk()
             for where, kind, message in hostile_values(_shown_values(node), "")]
    found += [(None, where, kind, message)
              for where, kind, message in hostile_values(tree.blackboard, "/blackboard/initial")]
    for node, where, kind, message in found:
        pointer = _at(node, where) if node is not None else where
        if kind == "character":
            problems.append(Problem(code="bad_character", node=node.id if node else "", pointer=pointer,
                                    message=f"{where.lstrip('/') or 'a value'} {message}",
                                    hint="Names, keys and strings are plain printable text: no control, "
                                         "format or line-break characters."))
        else:
            problems.append(Problem(code="bad_value", node=node.id if node else "", pointer=pointer,
                                    message=f"{where.lstrip('/') or 'a value'} {message}",
                                    hint="Numbers must be finite (no NaN or Infinity)."))
    return problems


def _at(node: Node, suffix: str) -> str:
    """Where a problem is: a JSON pointer below the node, or the node's line in XML."""
    return node.source if node.source.startswith("line ") else f"{node.source}{suffix}"


def _bound_problem(value: Any, spec: ParamSpec) -> str:
    """Why a well-typed value is outside the parameter's enum or range ('' when it is not)."""
    if spec.enum is not None and value not in spec.enum:
        return f"must be one of {', '.join(map(str, spec.enum))}, got {str(value)[:40]!r}"
    if _is_number(value) and (spec.minimum is not None and value < spec.minimum
                              or spec.maximum is not None and value > spec.maximum):
        return f"is {value}, outside [{spec.minimum}, {spec.maximum}]"
    return ""


def _is_number(value: Any) -> bool:
    if not isinstance(value, int | float) or isinstance(value, bool):
        return False
    try:
        return math.isfinite(value)
    except OverflowError:  # an integer beyond any float (JSON allows 4,300 digits)
        return False


def _type_name(value: Any) -> str:
    if isinstance(value, str):
        return f"str {value[:30]!r}"
    return "null" if value is None else type(value).__name__


def _pose_problem(value: Any) -> str:
    if not isinstance(value, dict):
        return f"got {_type_name(value)}, expected {{x, y, yaw}}"
    missing = [k for k in ("x", "y") if k not in value]
    if missing:
        return f"missing {', '.join(missing)}"
    extra = set(value) - {"x", "y", "yaw", "z"}
    if extra:
        return f"unexpected keys {', '.join(sorted(map(str, extra)))}"
    bad = [k for k, v in value.items() if not _is_number(v)]
    return f"{', '.join(bad)} must be finite numbers" if bad else ""


def _type_problem(value: Any, expected: str) -> str:
    """Why ``value`` is not of the parameter type ``expected`` ('' when it is)."""
    if expected == "string":
        return "" if isinstance(value, str) and value else f"got {_type_name(value)}"
    if expected == "number":
        return "" if _is_number(value) else f"got {_type_name(value)}"
    if expected == "integer":
        return "" if isinstance(value, int) and not isinstance(value, bool) else f"got {_type_name(value)}"
    if expected == "bool":
        return "" if isinstance(value, bool) else f"got {_type_name(value)}"
    if expected == "pose":
        return _pose_problem(value)
    if expected == "path":
        if not isinstance(value, list) or not value:
            return "expected a non-empty list of poses"
        for index, pose in enumerate(value):
            problem = _pose_problem(pose)
            if problem:
                return f"pose {index}: {problem}"
        return ""
    return ""


def _field_problem(name: str, value: Any, spec: FieldSpec) -> tuple[str, str, str] | None:
    checks = {"bool": lambda v: isinstance(v, bool), "integer": lambda v: isinstance(v, int) and not isinstance(v, bool),
              "number": _is_number, "string": lambda v: isinstance(v, str), "any": lambda v: True}
    if not checks[spec.type](value):
        return "bad_type", f"{name} must be {spec.type}, got {_type_name(value)}", spec.description
    if spec.enum is not None and value not in spec.enum:
        return "bad_value", f"{name} must be one of {', '.join(map(str, spec.enum))}", did_you_mean(str(value), list(map(str, spec.enum)))
    if spec.minimum is not None and value < spec.minimum or spec.maximum is not None and value > spec.maximum:
        return "bad_value", f"{name}={value} is outside [{spec.minimum}, {spec.maximum}]", spec.description
    return None


def _a(noun: str) -> str:
    """The noun with its indefinite article ("an action", "a room or location")."""
    return f"{'an' if noun[:1] in 'aeiou' else 'a'} {noun}"
