"""Robot-side commands: ``graft validate`` (the gate on files) and ``graft serve`` (the MCP server)."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from rich.console import Console
from rich.markup import escape

from robot.contract import available_robots, load_contract
from robot.formats import EXTENSIONS
from robot.gate import Gate, Verdict

EXIT_VALID, EXIT_INVALID, EXIT_UNUSABLE = 0, 1, 2


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="graft", description="Graft robot-side commands.")
    commands = parser.add_subparsers(dest="command", required=True)
    validate = commands.add_parser("validate", help="check behavior-tree files against the robot's contract")
    validate.add_argument("files", nargs="+", type=Path, metavar="FILE", help="tree files (.json or .xml)")
    validate.add_argument("--robot", default="pyrobosim", choices=available_robots(), help="whose contract to check against")
    validate.add_argument("--world", default=None, help="world file for the live vocabulary (default: the contract's)")
    validate.add_argument("--json", action="store_true", help="print a JSON list, one object per file")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.command == "validate":
        return validate_files(args.files, robot=args.robot, world=args.world, as_json=args.json)
    return EXIT_UNUSABLE  # pragma: no cover - argparse rejects unknown commands


def validate_files(files: list[Path], robot: str, world: str | None, as_json: bool) -> int:
    """Print the gate's verdict per file; exit 0 all valid, 1 any invalid, 2 unusable input."""
    from robot.robots import open_backend

    console = Console(highlight=False, soft_wrap=True)
    contract = load_contract(robot)
    backend = open_backend(robot, world)
    try:
        gate = Gate(contract, backend.vocabulary())
    finally:
        backend.shutdown()
    records: list[dict] = []
    unusable = invalid = 0
    for path in files:
        try:
            data = path.read_bytes()
        except OSError as exc:
            unusable += 1
            records.append({"file": str(path), "valid": False, "usable": False,
                            "errors": [{"code": "unreadable", "node": "", "message": exc.strerror or str(exc), "hint": ""}]})
            if not as_json:
                console.print(f"[bold red]✗[/] {escape(str(path))}: cannot read ({escape(exc.strerror or str(exc))})")
            continue
        fmt = EXTENSIONS.get(path.suffix.lower(), contract.format)
        verdict = gate.validate(data, format=fmt)
        invalid += not verdict.valid
        records.append(_record(path, verdict))
        if not as_json:
            _print_verdict(console, path, verdict)
    if as_json:
        print(json.dumps(records, indent=2, ensure_ascii=False))
    else:
        valid = len(files) - invalid - unusable
        parts = [f"{valid} valid", f"{invalid} invalid"] + ([f"{unusable} unreadable"] if unusable else [])
        colour = "green" if valid == len(files) else "red"
        console.print(f"[{colour}]{', '.join(parts)}[/] of {len(files)} file(s), robot {robot}")
    if unusable:
        return EXIT_UNUSABLE
    return EXIT_INVALID if invalid else EXIT_VALID


def _record(path: Path, verdict: Verdict) -> dict:
    return {"file": str(path), "valid": verdict.valid, "tree_id": verdict.tree_id,
            "errors": [{"code": p.code, "node": p.node, "message": p.message, "hint": p.hint} for p in verdict.errors],
            "warnings": [{"code": p.code, "node": p.node, "message": p.message, "hint": p.hint} for p in verdict.warnings]}


def _print_verdict(console: Console, path: Path, verdict: Verdict) -> None:
    if verdict.valid:
        console.print(f"[bold green]✓[/] {escape(str(path))}  [dim]tree_id {verdict.tree_id}[/]")
    else:
        console.print(f"[bold red]✗[/] {escape(str(path))}  [red]{len(verdict.errors)} error(s)[/]")
    for problem in verdict.errors + verdict.warnings:
        colour = "red" if problem.severity == "error" else "yellow"
        where = problem.node or problem.pointer or "tree"
        console.print(f"    [{colour}]{problem.code}[/] [cyan]{escape(where)}[/]: {escape(problem.message)}")
        if problem.hint:
            console.print(f"        [dim]{escape(problem.hint)}[/]")


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
