"""The long gate fuzz: tens of thousands of mutated submissions, with counts and latencies.

The same strategies and invariants as tests/test_fuzz_gate.py (tests/fuzz_trees.py), many more
cases: JSON (near-valid trees from the contract, mutated and variously encoded, with hostile strings
— escape sequences, newlines, bidi overrides — in names and keys, NaN and Infinity in values and
in the text, and keys written twice), BT.CPP XML when
that format is registered (exported trees, mutated, plus the classic XML attacks), and a sample of
the accepted trees run on the real simulator (no run may end in ERROR; XML trees on the robot whose
contract reads XML). Prints how many were
accepted, the rejections by problem code, and the latency distribution (CPU time per submission
is the bound: tests/fuzz_trees.py CPU_BOUND_S; wall time is shown too). Exits 1 on the first broken invariant, after
hypothesis has shrunk it to a minimal example.

    .venv/bin/python bench/fuzz_gate.py [--cases 20000] [--xml-cases 5000] [--run 300] [--seed N]
"""

from __future__ import annotations

import argparse
import collections
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from hypothesis import HealthCheck, Phase, given, seed, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from rich.console import Console  # noqa: E402
from rich.table import Table  # noqa: E402

from robot.backends.pyrobosim import PyRoboSimBackend  # noqa: E402
from robot.contract import load_contract  # noqa: E402
from robot.formats import FORMATS  # noqa: E402
from robot.gate import PARSER_FAILED, Gate  # noqa: E402
from robot.runtime import Execution  # noqa: E402
from tests.fuzz_trees import (  # noqa: E402
    KNOWN_PARSER_BUGS,
    SECRET,
    check_gate,
    hostile_xml,
    mutated_trees,
    submissions,
    valid_trees,
    xml_documents,
    xml_encoded,
    xml_gates,
)


class Tally:
    def __init__(self, name: str) -> None:
        self.name = name
        self.cases = 0
        self.accepted = 0
        self.first_codes: collections.Counter[str] = collections.Counter()
        self.all_codes: collections.Counter[str] = collections.Counter()
        self.cpu: list[float] = []
        self.wall: list[float] = []
        self.slowest = ""
        self.parser_failures: collections.Counter[str] = collections.Counter()

    def add(self, checked, submission) -> None:  # noqa: ANN001
        self.cases += 1
        verdict = checked.verdict
        self.cpu.append(checked.cpu_s)
        self.wall.append(checked.wall_s)
        if checked.wall_s >= max(self.wall):
            self.slowest = f"{type(submission).__name__} of {len(submission) if not isinstance(submission, dict) else '?'}"
        if verdict.valid:
            self.accepted += 1
        else:
            self.first_codes[verdict.errors[0].code] += 1
        self.all_codes.update(p.code for p in verdict.errors + verdict.warnings)
        self.parser_failures.update(p.message.rsplit("(", 1)[-1].rstrip(")") for p in verdict.errors
                                    if p.message.startswith(PARSER_FAILED))


def pct(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))] if ordered else 0.0


def fuzz(tally: Tally, strategy: st.SearchStrategy, check, cases: int, seed_value: int | None) -> None:  # noqa: ANN001
    @settings(max_examples=cases, deadline=None, database=None, phases=[Phase.generate, Phase.shrink],
              suppress_health_check=list(HealthCheck))
    @given(strategy)
    def property_(item) -> None:  # noqa: ANN001
        tally.add(*check(item))

    if seed_value is not None:
        property_ = seed(seed_value)(property_)
    property_()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=20_000, help="JSON submissions (default 20,000)")
    parser.add_argument("--xml-cases", type=int, default=5_000, help="XML submissions, when the format exists (default 5,000)")
    parser.add_argument("--run", type=int, default=300, help="accepted trees to run on the simulator")
    parser.add_argument("--seed", type=int, default=None)
    args = parser.parse_args()
    out = Console()
    contract = load_contract("pyrobosim")
    backend = PyRoboSimBackend()
    vocabulary = backend.vocabulary()
    gate = Gate(contract, vocabulary)
    tallies: list[Tally] = []
    started = time.perf_counter()
    try:
        json_tally = Tally("json")
        tallies.append(json_tally)
        fuzz(json_tally, submissions(contract, vocabulary), lambda s: (check_gate(gate, s), s), args.cases, args.seed)

        if "xml" in FORMATS and args.xml_cases:
            gates = xml_gates(contract, vocabulary)
            xml_tally = Tally("xml (" + ", ".join(sorted(gates)) + ")")
            tallies.append(xml_tally)
            with tempfile.TemporaryDirectory() as tmp:
                secret = Path(tmp) / "secret.txt"
                secret.write_text(SECRET)
                for robot_gate in gates.values():
                    for document in hostile_xml(str(secret)):
                        checked = check_gate(robot_gate, document, fmt="xml")
                        leaked = " ".join(p.message + p.hint for p in checked.verdict.errors)
                        assert SECRET not in leaked, "an external entity was resolved"
                        xml_tally.add(checked, document)
            fuzz(xml_tally, st.tuples(st.sampled_from(sorted(gates)), xml_encoded(xml_documents(gate, contract, vocabulary))),
                 lambda item: (check_gate(gates[item[0]], item[1], fmt="xml"), item[1]), args.xml_cases, args.seed)
        elif "xml" not in FORMATS:
            out.print("[yellow]XML: skipped, the BT.CPP XML format is not registered[/]")

        runs: collections.Counter[str] = collections.Counter()
        xml_runs: collections.Counter[str] = collections.Counter()
        xml_robots = {robot: g for robot, g in (xml_gates(contract, vocabulary) if "xml" in FORMATS else {}).items()
                      if g.contract.format == "xml"}
        if args.run and xml_robots:
            from robot.robots import open_backend

            robots = {robot: open_backend(robot) for robot in xml_robots}
            try:
                @settings(max_examples=args.run, deadline=None, database=None, suppress_health_check=list(HealthCheck))
                @given(st.sampled_from(sorted(xml_robots)), xml_documents(gate, contract, vocabulary))
                def run_xml(robot: str, document: str) -> None:
                    checked = check_gate(xml_robots[robot], document, fmt="xml")
                    if checked.verdict.valid:
                        robots[robot].reset()
                        result = Execution(checked.verdict.tree, robots[robot], checked.verdict.tree_id, timeout_s=0.5).run()
                        xml_runs[f"{robot} {result.status}"] += 1
                        assert result.status != "ERROR", f"{result.message}: {document}"

                run_xml()
            finally:
                for backend_ in robots.values():
                    backend_.shutdown()
        if args.run:
            def run_one(doc) -> tuple:  # noqa: ANN001
                checked = check_gate(gate, doc)
                if checked.verdict.valid:
                    backend.reset()
                    result = Execution(checked.verdict.tree, backend, checked.verdict.tree_id, timeout_s=1.0).run()
                    runs[result.status] += 1
                    assert result.status != "ERROR", f"{result.message}: {doc}"
                return ()

            @settings(max_examples=args.run, deadline=None, database=None, suppress_health_check=list(HealthCheck))
            @given(st.one_of(valid_trees(contract, vocabulary, max_leaves=6), mutated_trees(contract, vocabulary)))
            def run_property(doc) -> None:  # noqa: ANN001
                run_one(doc)

            run_property()
    except Exception as exc:  # noqa: BLE001 - hypothesis has printed the minimal failing example
        out.print(f"[bold red]invariant broken:[/] {type(exc).__name__}: {exc}")
        return 1
    finally:
        backend.shutdown()

    elapsed = time.perf_counter() - started
    for tally in tallies:
        table = Table(title=f"{tally.name}: {tally.cases:,} submissions, {tally.accepted:,} accepted, "
                            f"{tally.cases - tally.accepted:,} rejected")
        table.add_column("first error code")
        table.add_column("rejected", justify="right")
        table.add_column("problems (all)", justify="right")
        for code, count in tally.first_codes.most_common():
            table.add_row(code, f"{count:,}", f"{tally.all_codes[code]:,}")
        for code, count in tally.all_codes.most_common():
            if code not in tally.first_codes:
                table.add_row(code, "0", f"{count:,}")
        out.print(table)
        out.print(f"  latency: CPU p50 {statistics.median(tally.cpu) * 1000:.2f} ms, p99 {pct(tally.cpu, .99) * 1000:.1f} ms, "
                  f"max {max(tally.cpu) * 1000:.1f} ms (bound 500 ms); wall p50 {statistics.median(tally.wall) * 1000:.2f} ms, "
                  f"p99 {pct(tally.wall, .99) * 1000:.1f} ms, max {max(tally.wall) * 1000:.1f} ms ({tally.slowest})")
        for kind, count in tally.parser_failures.most_common():
            out.print(f"  [yellow]parser raised {kind} on {count} submission(s), refused by the gate's safety net "
                      f"(known: {KNOWN_PARSER_BUGS.get(kind, 'NEW')})[/]")
    if runs:
        out.print("accepted trees run on PyRoboSim (1 s timeout): " +
                  ", ".join(f"{status} {count}" for status, count in runs.most_common()) + "; ERROR 0")
    if xml_runs:
        out.print("accepted XML trees run on their robot (0.5 s timeout): " +
                  ", ".join(f"{status} {count}" for status, count in xml_runs.most_common()) + "; ERROR 0")
    out.print(f"[green]all invariants held[/] ({elapsed:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
