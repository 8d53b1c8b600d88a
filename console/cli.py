"""Operator-side commands: ``graft run`` (headless one-shot) — and the console itself.

``graft run "PROMPT"`` does what the console does, without the screen: synthesize through the
agent loop, show the tree and what it will do, ask before anything moves (or ``--yes``), execute,
stream node status, print the result and the world state. Exit codes:

    0  executed and the tree succeeded      3  refused: by the agent, or by the intent check
    1  executed and the tree did not succeed 4  no valid tree within the retries
    2  usage error / cannot reach the robot  5  the operator declined
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import signal
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.markup import escape

from console.agent.loop import AgentOutcome, run_agent
from console.agent.tooluse import AgentError
from console.log import SessionLog
from console.replay import describe_event, error_lines, hint_markup
from console.render import parse_tree, rich_tree
from console.session import RobotError, RobotSession, RobotTarget
from console.summary import summarize

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_REFUSED, EXIT_NEVER_VALID, EXIT_DECLINED = 0, 1, 2, 3, 4, 5
EXIT_INTERRUPTED = 130
"""Ctrl-C, as shells report SIGINT: the robot was told to stop first."""
SYNTHS = ("offline", "claude", "ollama", "claude-code")


def add_robot_options(parser: argparse.ArgumentParser) -> None:
    """Options that say which robot to talk to, shared by every operator-side command."""
    parser.add_argument("--robot", default="pyrobosim", help="robot to spawn over stdio (default: pyrobosim)")
    parser.add_argument("--world", default=None, help="world file for the spawned robot")
    parser.add_argument("--no-rootstocks", action="store_true", help="hide rootstocks (the paper's B1 configuration)")
    parser.add_argument("--url", default=None, help="reach a robot server over streamable HTTP instead of spawning one")
    parser.add_argument("--token-file", type=Path, default=None, help="bearer token file for --url (or set GRAFT_TOKEN)")


def target_from(args: argparse.Namespace) -> RobotTarget:
    if args.url:
        token = args.token_file.read_text(encoding="utf-8").strip() if args.token_file else os.environ.get("GRAFT_TOKEN")
        return RobotTarget(transport="http", url=args.url, token=token, robot=args.robot)
    target = RobotTarget(robot=args.robot, world=args.world, rootstocks=not args.no_rootstocks)
    if getattr(args, "realtime", False):  # the spawned robot runs its simulator in real time
        target = target.model_copy(update={"command": [*target.server_command(), "--realtime"]})
    return target


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="graft", description="Graft operator commands.")
    commands = parser.add_subparsers(dest="command", required=True)
    run = commands.add_parser("run", help="synthesize a tree for a command, confirm, execute")
    run.add_argument("prompt", help="what the robot should do, in your words")
    run.add_argument("--synth", default=None, choices=SYNTHS, help="synthesizer (default: offline unless a Claude key or Ollama host is set)")
    run.add_argument("--retries", type=int, default=5, help="repairs after a rejected tree (default 5)")
    run.add_argument("--yes", action="store_true", help="execute without asking")
    run.add_argument("--json", action="store_true", help="print one JSON object instead of the live view")
    run.add_argument("--timeout", type=float, default=None, help="execution wall-clock timeout, seconds")
    run.add_argument("--log", type=Path, default=None, help="session log file (default: a new file in the user data dir)")
    run.add_argument("--no-log", action="store_true", help="do not write a session log")
    run.add_argument("--realtime", action="store_true", help="run the spawned robot's simulator in real time (demos)")
    run.add_argument("--no-intent-check", action="store_true",
                     help="do not cross-check the tree with the command (a mismatch is otherwise a refusal)")
    add_robot_options(run)
    evaluate = commands.add_parser("eval", help="measure Valid@1 and Success on task suites")
    evaluate.add_argument("suites", nargs="+", type=Path, metavar="SUITE.yaml")
    evaluate.add_argument("--method", default="m-core", choices=("m-core", "b1", "both"),
                          help="m-core: rootstocks offered; b1: hidden; both: run both and compare")
    evaluate.add_argument("--synth", default="offline", choices=SYNTHS)
    evaluate.add_argument("--retries", type=int, default=5)
    evaluate.add_argument("--workers", type=int, default=1, help="local worker processes, each with its own robot server")
    evaluate.add_argument("--bts", type=Path, default=None, help="score the trees in this folder instead of synthesizing")
    evaluate.add_argument("--json", type=Path, default=None, dest="json_out", metavar="OUT", help="write the JSON record")
    evaluate.add_argument("--report", type=Path, default=None, metavar="OUT.md", help="write a Markdown report (+ SVG chart)")
    evaluate.add_argument("--timeout", type=float, default=None, help="per-task execution timeout, seconds")
    evaluate.add_argument("--ray", nargs="?", const="local", default=None, metavar="ADDRESS",
                          help="run on Ray (optional extra graft[ray]): a cluster ADDRESS, or a local instance")
    evaluate.add_argument("--robot", default=None,
                          help="robot for every suite (default: each suite's environment; a mismatch is an error)")
    evaluate.add_argument("--world", default=None)
    evaluate.add_argument("--intent-check", choices=("on", "off"), default=None,
                          help="refuse trees that do not do what the prompt asked (default: on, off for --bts)")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    if argv and argv[0] in ("tui", "replay"):  # the console and its replay: console/app.py
        from console.app import cli_main

        return cli_main(list(argv))
    args = build_parser().parse_args(argv)
    try:
        if args.command == "run":
            return asyncio.run(run_command(args))
        if args.command == "eval":
            return eval_command(args)
    except KeyboardInterrupt:  # run_command has already stopped the robot and said so
        if args.command == "eval":
            Console(stderr=True).print("[yellow]interrupted: the evaluation stopped; no record was written[/]")
        return EXIT_INTERRUPTED
    return EXIT_USAGE  # pragma: no cover


def eval_command(args: argparse.Namespace) -> int:
    """Run the suites (per method), print the tables, write the JSON record and the report."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from console.evaluation.harness import EvalConfig, by_robot, dump_json, evaluate, plan
    from console.evaluation.report import print_report, write_markdown
    from console.evaluation.suite import load_suite

    out = Console(highlight=False, soft_wrap=True)
    try:
        suites = [load_suite(path) for path in args.suites]
    except (OSError, ValueError) as exc:
        out.print(f"[red]cannot load suite:[/] {escape(str(exc))}")
        return EXIT_USAGE
    methods = ["m-core", "b1"] if args.method == "both" else [args.method]
    runs: dict[str, list] = {}
    records = []
    intent = None if args.intent_check is None else args.intent_check == "on"
    for method in methods:
        config = EvalConfig(method=method, synth=args.synth, retries=args.retries, workers=max(1, args.workers),
                            robot=args.robot, world=args.world, bts=str(args.bts) if args.bts else None,
                            timeout_s=args.timeout, ray_address=args.ray, intent_check=intent)
        try:
            by_robot(suites, config)
        except ValueError as exc:
            out.print(f"[red]cannot evaluate:[/] {escape(str(exc))}")
            return EXIT_USAGE
        total = len(plan(suites, config))
        columns = (TextColumn(f"[bold]{method}[/]"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                   TextColumn("{task.description}"))
        with Progress(*columns, console=out, transient=False) as progress:
            bar = progress.add_task("", total=total)

            def advance(result, bar=bar, progress=progress) -> None:
                mark = "[green]✓[/]" if result.success else (
                    f"[bold red]✗ silent_wrong ({result.failure})[/]" if result.silent_wrong else f"[red]✗ {result.failure}[/]")
                progress.update(bar, advance=1, description=f"{result.id} {mark}")

            try:
                runs[method] = evaluate(suites, config, on_result=advance)
            except (RobotError, AgentError, OSError, ValueError) as exc:
                out.print(f"[red]evaluation failed:[/] {escape(str(exc))}")
                return EXIT_USAGE
        records.append(dump_json(runs[method], suites, config))
    print_report(runs, out)
    if args.json_out:
        payload = records[0] if len(records) == 1 else {"runs": records}
        args.json_out.write_text(json.dumps(payload, indent=2), encoding="utf-8")
        out.print(f"JSON record: {args.json_out}")
    if args.report:
        write_markdown(runs, args.report)
        out.print(f"report: {args.report} (chart {args.report.with_suffix('.svg')})")
    return EXIT_OK


#: Seconds to wait for the robot to confirm a stop after Ctrl-C.
CANCEL_WAIT_S = 10.0


async def run_command(args: argparse.Namespace) -> int:
    out = Console(stderr=args.json, highlight=False, soft_wrap=True)
    quiet = args.json
    record: dict[str, Any] = {"prompt": args.prompt, "synth": None, "outcome": None, "reason": None, "attempts": 0,
                              "tree": None, "intent": None, "result": None, "world_after": None}
    log = None if args.no_log else SessionLog(args.log)
    errlog = _server_errlog(log)
    show = _event_printer(out, quiet)

    def emit(kind: str, data: dict[str, Any]) -> None:
        if log is not None:
            log.append(kind, data)
        show(kind, data)

    try:
        target = target_from(args)
        emit("session_started", {"target": target.describe(), "robot": target.robot, "rootstocks": target.rootstocks,
                                 "mode": "run"})
        async with RobotSession(target, on_event=emit, errlog=errlog) as session:
            from console.agent.backends import default_synth, make_agent

            record["synth"] = synth = args.synth or default_synth()
            emit("command", {"prompt": args.prompt, "synth": synth})
            agent = make_agent(synth, session.contract)
            outcome = await run_agent(session, agent, args.prompt, max_retries=args.retries, on_event=emit,
                                      intent_check="off" if args.no_intent_check else "refuse")
            record.update(outcome=outcome.kind, reason=outcome.reason, attempts=outcome.attempts, tree=outcome.tree)
            if outcome.intent is not None:
                record["intent"] = {"cross_checked": outcome.intent.cross_checked,
                                    "mismatches": [m.message for m in outcome.intent.mismatches],
                                    "unread": outcome.intent.unread, "reason": outcome.intent.reason}
            if outcome.kind != "valid":
                return _finish_without_tree(out, args, record, outcome)
            if not quiet:
                _show_plan(out, outcome, session)
            if not args.yes and not _confirm(out):
                record["outcome"] = "declined"
                emit("decision", {"decision": "cancel", "tree_id": outcome.tree_id})
                return _emit(args, record, EXIT_DECLINED, out, "declined: nothing moved")
            emit("decision", {"decision": "execute", "tree_id": outcome.tree_id, "confirmed_by": "--yes" if args.yes else "operator"})
            result = await _execute(session, outcome, args, emit)
            emit("result", {k: v for k, v in result.items() if k != "blackboard"})
            record["outcome"] = "interrupted" if result.get("interrupted") else "executed"
            record["result"] = {k: result.get(k) for k in ("status", "message", "ticks", "runtime_ms")}
            world = result.get("world_after") or {}
            record["world_after"] = {"robot_room": world.get("robot_room"), "robot_location": world.get("robot_location"),
                                     "holding": world.get("held_category")}
            if result.get("interrupted"):
                return _emit(args, record, EXIT_INTERRUPTED, out, "interrupted: the robot was stopped")
            code = EXIT_OK if result.get("status") == "SUCCESS" else EXIT_FAILED
            return _emit(args, record, code, out, None)
    except asyncio.CancelledError:  # Ctrl-C: asyncio cancels this task, then raises KeyboardInterrupt
        record["outcome"] = "interrupted"
        return _emit(args, record, EXIT_INTERRUPTED, out, "interrupted before anything moved")
    except (RobotError, AgentError, OSError, ValueError) as exc:
        record["outcome"] = "error"
        record["reason"] = str(exc)
        emit("error", {"message": str(exc)})
        return _emit(args, record, EXIT_USAGE, out, f"error: {exc}")
    finally:
        errlog.close()
        if log is not None:
            log.close()


def _finish_without_tree(out: Console, args: argparse.Namespace, record: dict[str, Any], outcome: AgentOutcome) -> int:
    if outcome.kind == "refused":
        return _emit(args, record, EXIT_REFUSED, out, f"refused: {outcome.reason}")
    record["errors"] = outcome.errors
    lines = "; ".join(f"{e.get('code')} {e.get('node')}: {e.get('message')}" for e in outcome.errors[:5])
    return _emit(args, record, EXIT_NEVER_VALID, out, f"no valid tree after {outcome.attempts} attempts: {lines}")


def _show_plan(out: Console, outcome: AgentOutcome, session: RobotSession) -> None:
    tree = parse_tree(outcome.normalized or outcome.tree)
    if tree is not None:
        out.print(rich_tree(tree))
    out.print("[bold]The robot will:[/]")
    for line in summarize(outcome.normalized or outcome.tree, session.contract):
        out.print("  " + escape(line))
    for note in outcome.notes:
        out.print(f"  [yellow]note:[/] {escape(note)}")
    for line in outcome.intent.lines() if outcome.intent is not None else []:
        out.print(f"  [bold yellow]warning:[/] {escape(line)}")


def _confirm(out: Console) -> bool:
    if not sys.stdin.isatty():
        out.print("[yellow]not a terminal and no --yes: not executing[/]")
        return False
    # asyncio's Ctrl-C handler only cancels the task, which a blocking input() never notices:
    # while the question is open, Ctrl-C raises here instead, and means no (as Ctrl-D does).
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        answer = out.input("[bold]Execute on the robot?[/] \\[y/N] ").strip().lower()
    except (EOFError, KeyboardInterrupt):
        out.print()
        return False
    finally:
        signal.signal(signal.SIGINT, previous)
    return answer in ("y", "yes")


async def _execute(session: RobotSession, outcome: AgentOutcome, args: argparse.Namespace, emit: Any) -> dict[str, Any]:
    """Execute the validated tree; every progress snapshot becomes a ``tick`` event."""

    async def progress(value: float, total: float | None, message: str | None) -> None:
        if not message:
            return
        try:
            snapshot = json.loads(message)
        except json.JSONDecodeError:
            return
        emit("tick", snapshot)

    arguments: dict[str, Any] = {"tree_id": outcome.tree_id}
    if args.timeout is not None:
        arguments["timeout_s"] = args.timeout
    try:
        return await session.call("execute_bt", arguments, progress=progress)
    except asyncio.CancelledError:  # Ctrl-C while the robot moves
        return {**await _stop_robot(session, emit), "interrupted": True}


async def _stop_robot(session: RobotSession, emit: Any) -> dict[str, Any]:
    """Tell the robot to stop and return how the run ended. Cancelling the request already makes
    the server halt the tree; cancel_execution makes sure of it over any transport."""
    emit("cancel_requested", {"reason": "interrupted by the operator (Ctrl-C)"})
    try:
        report = await asyncio.wait_for(session.call("cancel_execution"), CANCEL_WAIT_S)
        result = report.get("result")
        if result is None:
            status = await asyncio.wait_for(session.call("get_execution_status"), CANCEL_WAIT_S)
            result = status.get("last_result")
    except (RobotError, TimeoutError) as exc:
        return {"status": "CANCELLED", "message": f"the robot did not confirm the stop: {exc}"}
    return result or {"status": "CANCELLED", "message": "stopped"}


def _server_errlog(log: SessionLog | None):
    """The spawned server's stderr: a file beside the session log, so its logging stays off the output."""
    if log is None:
        return open(os.devnull, "w", encoding="utf-8")  # noqa: SIM115 - the caller closes it
    return log.path.with_suffix(".server.log").open("a", encoding="utf-8")


def _emit(args: argparse.Namespace, record: dict[str, Any], code: int, out: Console, message: str | None) -> int:
    if args.json:
        print(json.dumps(record, ensure_ascii=False, default=str))
    elif message:
        out.print(escape(message))
    return code


#: The events ``graft run`` prints as they happen, and their colour (the session log holds them all).
_SHOWN = {"attempt_errors": "red", "attempt_valid": "green", "disconnected": "yellow", "reconnected": "green",
          "tick": "", "result": ""}


def _event_printer(out: Console, quiet: bool):
    """The live output of ``graft run``: the words of ``describe_event``, coloured, with the hints of a
    rejected attempt, only the nodes that changed on a tick, and the world after the result."""
    last: dict[str, str] = {}

    def show(kind: str, data: dict[str, Any]) -> None:
        if quiet or kind not in _SHOWN:
            return
        if kind == "tick":  # only the nodes whose status changed since the last snapshot
            statuses = data.get("statuses") or {}
            data = {**data, "statuses": {node: s for node, s in statuses.items() if last.get(node) != s}}
            last.update(statuses)
        line = describe_event(kind, data)
        if line is None:
            return
        colour = ("green" if data.get("status") == "SUCCESS" else "red") if kind == "result" else _SHOWN[kind]
        text = f"[{colour}]{escape(line)}[/]" if colour else escape(line)
        if kind == "attempt_errors":
            errors = error_lines(data)
            out.print(text + hint_markup(errors[0][1] if errors else ""))
            for words, hint in errors[1:]:
                out.print(f"    [red]{escape(words)}[/]{hint_markup(hint)}")
        elif kind == "tick":
            out.print("  " + text)
        else:
            out.print(text)
        if kind == "result":
            world = data.get("world_after") or {}
            place = "".join(f" {word} {world[key]}" for word, key in (("in", "robot_room"), ("at", "robot_location"))
                            if world.get(key))
            out.print(f"robot{place or ' somewhere unknown'}, holding {world.get('held_object') or 'nothing'}")
    return show
