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


DEFAULT_ROBOT = "pyrobosim"


def robot_for(files: list[Path]) -> str:
    """The robot whose contract reads these files' format, when exactly one does (BT.CPP XML is the
    Panther base's); otherwise the default robot. An explicit --robot always wins."""
    suffixes = {path.suffix.lower().lstrip(".") for path in files}
    if len(suffixes) != 1:
        return DEFAULT_ROBOT
    (suffix,) = suffixes
    readers = [robot for robot in available_robots() if load_contract(robot).format == suffix]
    return readers[0] if len(readers) == 1 else DEFAULT_ROBOT


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="graft", description="Graft robot-side commands.")
    commands = parser.add_subparsers(dest="command", required=True)
    validate = commands.add_parser("validate", help="check behavior-tree files against the robot's contract")
    validate.add_argument("files", nargs="*", type=Path, metavar="FILE", help="tree files (.json or .xml)")
    validate.add_argument("--robot", default=None, choices=available_robots(),
                          help="whose contract to check against (default: the robot that reads the files' format, "
                               "else pyrobosim)")
    validate.add_argument("--world", default=None, help="world file for the live vocabulary (default: the contract's)")
    validate.add_argument("--json", action="store_true", help="print a JSON list, one object per file")
    validate.add_argument("--tree-nodes-model", action="store_true",
                          help="print the robot's skills as a BT.CPP/Groot2 <TreeNodesModel> (XML) and exit")
    serve = commands.add_parser("serve", help="run the robot's MCP server (stdio or streamable HTTP)",
                                description="Run the robot-side MCP server: contract tools, validation gate, runtime.")
    serve.add_argument("--robot", default="pyrobosim", choices=available_robots(), help="which robot to serve")
    serve.add_argument("--world", default=None, metavar="FILE", help="world file (default: the contract's)")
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
    serve.add_argument("--realtime", action="store_true", help="run the simulator in real time (demos)")
    serve.add_argument("--log-level", default=None, choices=("debug", "info", "warning", "error"),
                       help="stderr log level (default: $GRAFT_LOG_LEVEL or info)")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.command == "validate":
        if args.tree_nodes_model:
            from robot.formats.btcpp_xml import tree_nodes_model

            sys.stdout.write(tree_nodes_model(load_contract(args.robot or DEFAULT_ROBOT)))
            return EXIT_VALID
        if not args.files:
            print("graft validate: give tree files (or --tree-nodes-model)", file=sys.stderr)
            return EXIT_UNUSABLE
        return validate_files(args.files, robot=args.robot or robot_for(args.files), world=args.world, as_json=args.json)
    if args.command == "serve":
        return serve(args)
    return EXIT_UNUSABLE  # pragma: no cover - argparse rejects unknown commands


def serve(args: argparse.Namespace) -> int:
    """``graft serve``: exit 0 after a clean shutdown, 2 when it cannot start as asked."""
    import logging
    import os

    level = (args.log_level or os.environ.get("GRAFT_LOG_LEVEL") or "info").upper()
    logging.basicConfig(level=level if level in ("DEBUG", "INFO", "WARNING", "ERROR") else "INFO", stream=sys.stderr,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s", force=True)
    log = logging.getLogger("graft.server")
    if args.max_attempts is not None and args.max_attempts < 1:
        print("graft serve: --max-attempts must be at least 1", file=sys.stderr)
        return EXIT_UNUSABLE
    if args.world is not None and not Path(args.world).is_file():
        print(f"graft serve: no world file {args.world}", file=sys.stderr)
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
            where = "" if is_loopback(args.host) else f" on {args.host}, which is not a loopback address,"
            print(f"graft serve: refusing to serve HTTP{where} without a bearer token: set {TOKEN_ENV} "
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
                           max_attempts=args.max_attempts, realtime=args.realtime, on_closed=closed.set)
    if args.transport == "http":
        assert token is not None
        log.info("graft serve: streamable HTTP on http://%s:%d/mcp (bearer token required)", args.host, args.port)
        reason = run_http(server, token, args.host, args.port, args.allow_host, log_level=level)
    else:
        log.info("graft serve: stdio, pid %d", os.getpid())
        reason = run_stdio(server, closed)
    log.info("graft serve: exiting (%s)", reason)
    return EXIT_VALID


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
