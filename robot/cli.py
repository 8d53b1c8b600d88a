"""Robot-side commands: ``graft validate`` (the gate on files) and ``graft serve`` (the MCP server).

``add_commands`` puts both on the one ``graft`` argument tree (``graft/cli.py``); each sub-command
carries its handler (``args.handler(args)`` returns the exit code).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

EXIT_VALID, EXIT_INVALID, EXIT_UNUSABLE = 0, 1, 2

DEFAULT_ROBOT = "pyrobosim"
STDIN = "-"
"""The file name that reads a tree from standard input."""

VALIDATE_EPILOG = """\
exit codes:
  0  every tree is valid (warnings do not count)
  1  at least one tree is invalid
  2  a file cannot be read, or nothing to check

FILE may be a directory (every .json and .xml tree under it) or - (a tree on standard input:
XML when it starts with '<', else JSON). Without --robot each file goes to the robot whose
contract reads its format (.xml: panther), the rest to pyrobosim."""

SERVE_EPILOG = """\
exit codes:
  0  the server shut down cleanly (stdin closed, SIGINT or SIGTERM)
  2  it cannot start as asked (no token for HTTP, a bad option, an unknown scenario)"""


def add_commands(commands: argparse._SubParsersAction, robots: Sequence[str]) -> None:
    """``serve`` and ``validate`` on the ``graft`` argument tree; ``robots``: the known robots."""
    formatter = argparse.RawDescriptionHelpFormatter
    serve = commands.add_parser("serve", help="run the robot-side MCP server (stdio or streamable HTTP)",
                                description="Run the robot-side MCP server: contract tools, validation gate, runtime.",
                                epilog=SERVE_EPILOG, formatter_class=formatter)
    serve.add_argument("--robot", default="pyrobosim", choices=robots, help="which robot to serve (default: pyrobosim)")
    serve.add_argument("--world", default=None, metavar="FILE", help="world file (default: the contract's)")
    serve.add_argument("--scenario", default=None, metavar="NAME",
                       help="the scripted episode every reset starts (Panther: contracts/panther/scenarios/NAME.yaml; "
                            "default: nobody around, a 300 s horizon)")
    serve.add_argument("--transport", choices=("stdio", "http"), default="stdio",
                       help="stdio (default; what the console spawns) or streamable HTTP")
    serve.add_argument("--host", default="127.0.0.1", help="http: address to listen on (default 127.0.0.1)")
    serve.add_argument("--port", type=int, default=8765, help="http: port (default 8765)")
    serve.add_argument("--token-file", default=None, metavar="FILE",
                       help="http: file holding the bearer token (default: $GRAFT_TOKEN)")
    serve.add_argument("--allow-host", action="append", default=[], metavar="NAME",
                       help="http: another Host name clients use to reach this server (repeatable)")
    serve.add_argument("--no-rootstocks", action="store_true", help="hide the rootstocks (the paper's B1 configuration)")
    serve.add_argument("--max-attempts", type=int, default=None, metavar="N",
                       help="refuse tree submissions after N per client session")
    serve.add_argument("--share-trees", action="store_true",
                       help="let any client session execute a tree_id another session validated "
                            "(default: a tree_id is known only to its session)")
    serve.add_argument("--realtime", action="store_true",
                       help="run the simulator in real time (demos); default: as fast as it can")
    serve.add_argument("--log-level", default=None, choices=("debug", "info", "warning", "error"),
                       help="stderr log level (default: $GRAFT_LOG_LEVEL or info)")
    serve.set_defaults(handler=serve_command)

    validate = commands.add_parser("validate", help="check behavior-tree files against a robot's contract (the gate)",
                                   description="Print the validation gate's verdict for each tree file.",
                                   epilog=VALIDATE_EPILOG, formatter_class=formatter)
    validate.add_argument("files", nargs="*", metavar="FILE",
                          help="tree files (.json: PyTrees JSON, .xml: BT.CPP v4 XML), directories of them, or - for stdin")
    validate.add_argument("--robot", default=None, choices=robots,
                          help="whose contract to check against (default: per file, the robot that reads its format, "
                               "else pyrobosim)")
    validate.add_argument("--world", default=None, metavar="FILE",
                          help="world file for the live vocabulary (default: the contract's)")
    validate.add_argument("--json", action="store_true", help="print a JSON list, one object per file")
    validate.add_argument("--tree-nodes-model", action="store_true",
                          help="print the robot's skills as a BT.CPP/Groot2 <TreeNodesModel> (XML) and exit")
    validate.set_defaults(handler=validate_command)


# --- graft validate ------------------------------------------------------------------------


@dataclass
class Source:
    """One tree to check: a file, or standard input."""

    name: str
    path: Path | None = None

    def read(self) -> bytes:
        if self.path is None:
            return sys.stdin.buffer.read()
        return self.path.read_bytes()


def validate_command(args: argparse.Namespace) -> int:
    from robot.contract import load_contract

    if args.tree_nodes_model:
        from robot.btcpp_contract import tree_nodes_model

        sys.stdout.write(tree_nodes_model(load_contract(args.robot or DEFAULT_ROBOT)))
        return EXIT_VALID
    if not args.files:
        print("graft validate: give tree files, a directory or - (or --tree-nodes-model)", file=sys.stderr)
        return EXIT_UNUSABLE
    sources, problems = expand(args.files)
    for problem in problems:
        print(f"graft validate: {problem}", file=sys.stderr)
    if problems:
        return EXIT_UNUSABLE
    return validate_files(sources, robot=args.robot, world=args.world, as_json=args.json)


def expand(names: Sequence[str]) -> tuple[list[Source], list[str]]:
    """Files as given, directories as every tree file under them (sorted), ``-`` as stdin."""
    from robot.formats import EXTENSIONS

    sources: list[Source] = []
    problems: list[str] = []
    for name in names:
        if name == STDIN:
            sources.append(Source("<stdin>"))
            continue
        path = Path(name)
        if path.is_dir():
            found = sorted(p for p in path.rglob("*") if p.is_file() and p.suffix.lower() in EXTENSIONS)
            if not found:
                problems.append(f"{name}: no tree files (.json, .xml) in this directory")
            sources += [Source(str(p), p) for p in found]
        else:
            sources.append(Source(name, path))
    return sources, problems


def format_of(source: Source, data: bytes | None) -> str | None:
    """A file's format by its extension; standard input's by its first character."""
    from robot.formats import EXTENSIONS

    if source.path is not None:
        return EXTENSIONS.get(source.path.suffix.lower())
    if data is None:
        return None
    return "xml" if data.lstrip()[:1] == b"<" else "json"


def readers() -> dict[str, str]:
    """Format -> the robot whose contract reads it, where exactly one does."""
    from robot.contract import available_robots, load_contract

    by_format: dict[str, list[str]] = {}
    for robot in available_robots():
        by_format.setdefault(load_contract(robot).format, []).append(robot)
    return {fmt: names[0] for fmt, names in by_format.items() if len(names) == 1}


def robot_for(fmt: str | None) -> str:
    """The robot whose contract reads ``fmt`` (BT.CPP XML is the Panther base's), else the default."""
    return readers().get(fmt or "", DEFAULT_ROBOT)


def validate_files(sources: list[Source], robot: str | None, world: str | None, as_json: bool) -> int:
    """Print the gate's verdict per file; exit 0 all valid, 1 any invalid, 2 unusable input.

    Each file goes to ``robot`` when given, else to the robot that reads its format; each robot's
    gate (its contract and live vocabulary) is opened once."""
    from rich.console import Console
    from rich.markup import escape

    out = Console(highlight=False, soft_wrap=True)
    err = Console(stderr=True, highlight=False, soft_wrap=True)
    loaded: list[tuple[Source, bytes | None, str | None]] = []
    for source in sources:
        try:
            data: bytes | None = source.read()
            reason = None
        except OSError as exc:
            data, reason = None, exc.strerror or str(exc)
        loaded.append((source, data, reason))
    routes = [robot or robot_for(format_of(source, data)) for source, data, _ in loaded]
    used = sorted(set(r for (_, data, _), r in zip(loaded, routes, strict=True) if data is not None))
    if world is not None and len(used) > 1:
        err.print(f"graft validate: --world {escape(world)} is one robot's world, but the files go to "
                  f"{', '.join(used)}; give --robot")
        return EXIT_UNUSABLE
    gates = {name: _gate(name, world) for name in used}
    records: list[dict] = []
    unusable = invalid = 0
    for (source, data, reason), target in zip(loaded, routes, strict=True):
        if data is None:
            unusable += 1
            records.append({"file": source.name, "robot": target, "valid": False, "usable": False,
                            "errors": [{"code": "unreadable", "node": "", "pointer": "", "message": reason, "hint": ""}],
                            "warnings": []})
            err.print(f"[bold red]✗[/] {escape(source.name)}: cannot read ({escape(reason or '')})")
            continue
        gate = gates[target]
        verdict = gate.validate(data, format=format_of(source, data) or gate.contract.format)
        invalid += not verdict.valid
        records.append(_record(source.name, target, verdict))
        if not as_json:
            _print_verdict(out, source.name, target if len(used) > 1 else None, verdict)
    if as_json:
        print(json.dumps(records, indent=2, ensure_ascii=False))
    else:
        valid = len(sources) - invalid - unusable
        warned = sum(len(r.get("warnings") or []) for r in records)
        parts = [f"{valid} valid", f"{invalid} invalid"] + ([f"{unusable} unreadable"] if unusable else [])
        colour = "green" if valid == len(sources) else "red"
        warnings = f", {warned} warning(s)" if warned else ""
        who = f"robot {used[0]}" if len(used) == 1 else (f"robots {', '.join(used)}" if used else "no robot")
        out.print(f"[{colour}]{', '.join(parts)}[/] of {len(sources)} file(s){warnings}, {who}")
    if unusable:
        return EXIT_UNUSABLE
    return EXIT_INVALID if invalid else EXIT_VALID


def _gate(robot: str, world: str | None):  # noqa: ANN202 - robot.gate.Gate, imported here
    from robot.contract import load_contract
    from robot.gate import Gate
    from robot.robots import open_backend

    contract = load_contract(robot)
    backend = open_backend(robot, world)
    try:
        return Gate(contract, backend.vocabulary())
    finally:
        backend.shutdown()


def _problem(p) -> dict:  # noqa: ANN001 - robot.problems.Problem
    return {"code": p.code, "node": p.node, "pointer": p.pointer, "message": p.message, "hint": p.hint}


def _record(name: str, robot: str, verdict) -> dict:  # noqa: ANN001 - robot.gate.Verdict
    return {"file": name, "robot": robot, "valid": verdict.valid, "tree_id": verdict.tree_id,
            "errors": [_problem(p) for p in verdict.errors], "warnings": [_problem(p) for p in verdict.warnings]}


def where(problem) -> str:  # noqa: ANN001 - robot.problems.Problem
    """A problem's place: its node id, and the line for XML (``root/1 (line 5)``)."""
    node = problem.node or "tree"
    if problem.pointer.startswith("line "):
        return f"{node} ({problem.pointer})"
    return problem.node or problem.pointer or "tree"


def _print_verdict(console, name: str, robot: str | None, verdict) -> None:  # noqa: ANN001
    from rich.markup import escape

    to = f"  [dim]→ {robot}[/]" if robot else ""
    warned = f"  [yellow]{len(verdict.warnings)} warning(s)[/]" if verdict.warnings else ""
    if verdict.valid:
        console.print(f"[bold green]✓[/] {escape(name)}{to}  [dim]tree_id {verdict.tree_id}[/]{warned}")
    else:
        console.print(f"[bold red]✗[/] {escape(name)}{to}  [red]{len(verdict.errors)} error(s)[/]{warned}")
    for problem in verdict.errors + verdict.warnings:
        label, colour = ("error", "red") if problem.severity == "error" else ("warning", "yellow")
        console.print(f"    [{colour}]{label} {problem.code}[/] [cyan]{escape(where(problem))}[/]: {escape(problem.message)}")
        if problem.hint:
            console.print(f"        [dim]{escape(problem.hint)}[/]")


# --- graft serve ---------------------------------------------------------------------------


def serve_command(args: argparse.Namespace) -> int:
    """``graft serve``: exit 0 after a clean shutdown, 2 when it cannot start as asked."""
    import logging
    import os

    from robot.robots import scenario_problem, world_problem

    level = (args.log_level or os.environ.get("GRAFT_LOG_LEVEL") or "info").upper()
    logging.basicConfig(level=level if level in ("DEBUG", "INFO", "WARNING", "ERROR") else "INFO", stream=sys.stderr,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s", force=True)
    log = logging.getLogger("graft.server")
    if args.max_attempts is not None and args.max_attempts < 1:
        print("graft serve: --max-attempts must be at least 1", file=sys.stderr)
        return EXIT_UNUSABLE
    problem = (world_problem(args.world) if args.world is not None else None) or (
        scenario_problem(args.robot, args.scenario) if args.scenario is not None else None)
    if problem:
        print(f"graft serve: {problem}", file=sys.stderr)
        return EXIT_UNUSABLE
    from robot.server.auth import TOKEN_ENV, TokenError, is_loopback, load_token

    token = None
    if args.transport == "http":
        try:
            token = load_token(args.token_file)
        except TokenError as exc:
            print(f"graft serve: {exc}", file=sys.stderr)
            return EXIT_UNUSABLE
        if token is None:
            where_ = "" if is_loopback(args.host) else f" on {args.host}, which is not a loopback address,"
            print(f"graft serve: refusing to serve HTTP{where_} without a bearer token: set {TOKEN_ENV} "
                  "or pass --token-file FILE", file=sys.stderr)
            return EXIT_UNUSABLE
    elif args.token_file:
        print("graft serve: --token-file applies to --transport http only", file=sys.stderr)
        return EXIT_UNUSABLE
    import threading

    from robot.server import create_server
    from robot.server.transports import run_http, run_stdio

    closed = threading.Event()
    server = create_server(args.robot, args.world, rootstocks=not args.no_rootstocks,
                           max_attempts=args.max_attempts, realtime=args.realtime, on_closed=closed.set,
                           scenario=args.scenario, share_trees=args.share_trees)
    if args.transport == "http":
        assert token is not None
        log.info("graft serve: streamable HTTP on http://%s:%d/mcp (bearer token required)", args.host, args.port)
        reason = run_http(server, token, args.host, args.port, args.allow_host, log_level=level)
    else:
        log.info("graft serve: stdio, pid %d", os.getpid())
        reason = run_stdio(server, closed)
    log.info("graft serve: exiting (%s)", reason)
    return EXIT_VALID
