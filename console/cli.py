"""Operator-side commands: the console (``graft``, ``graft tui``), ``graft run``, ``graft eval`` and
``graft replay``.

``add_commands`` puts them on the one ``graft`` argument tree (``graft/cli.py``); each sub-command
carries its handler (``args.handler(args)`` returns the exit code). The heavy modules (the MCP
client, the agent, Textual) are imported by the handler that needs them, so building the tree (for
``--help``, for shell completion, for ``graft validate``) loads none of them.

``graft run "PROMPT"`` does what the console does, without the screen: synthesize through the
agent loop, show the tree and what it will do, ask before anything moves (or ``--yes``), execute,
stream node status, print the result and the world state. Exit codes: :data:`RUN_EPILOG`.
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
from typing import TYPE_CHECKING, Any, TextIO

if TYPE_CHECKING:
    from rich.console import Console

    from console.agent.loop import AgentOutcome
    from console.events import EventSink, SessionEvent
    from console.log import SessionLog
    from console.prespawn import EarlyServer
    from console.session import Progress, RobotSession, RobotTarget

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_REFUSED, EXIT_NEVER_VALID, EXIT_DECLINED = 0, 1, 2, 3, 4, 5
EXIT_UNFINISHED, EXIT_MODEL = 6, 7
"""The model ended without a tree or a refusal (chat_only, truncated, turn_limit) / its service
failed or ran out of time (model_error, timeout)."""
EXIT_BY_OUTCOME = {"refused": EXIT_REFUSED, "never_valid": EXIT_NEVER_VALID, "chat_only": EXIT_UNFINISHED,
                   "truncated": EXIT_UNFINISHED, "turn_limit": EXIT_UNFINISHED, "model_error": EXIT_MODEL,
                   "timeout": EXIT_MODEL, "error": EXIT_USAGE}
EXIT_INTERRUPTED = 130
"""Ctrl-C, as shells report SIGINT: the robot was told to stop first."""
SYNTHS = ("offline", "claude", "ollama", "claude-code")
SCORED_TREES = "scored trees"
"""How ``graft eval --bts`` labels its method: the trees were written by someone else, not synthesized."""
RUN_TIMEOUT_S = 120.0
"""The robot server's execution timeout when ``graft run`` gives none (wall-clock seconds)."""

RUN_EPILOG = """\
exit codes:
  0    executed and the tree succeeded
  1    executed and the tree did not succeed (FAILURE, TIMEOUT, ERROR)
  2    usage error, or the robot cannot be reached
  3    refused: by the agent, or by the intent check (the reason says what the tree misses)
  4    no valid tree within the retries
  5    declined (or no terminal and no --yes): nothing moved
  6    the model ended without a tree or a refusal: chat_only, truncated, turn_limit
  7    the model service failed (model_error) or ran out of time (timeout, --model-timeout)
  130  interrupted (Ctrl-C): the robot was stopped first

The spawned robot's simulator runs as fast as it can unless --realtime is given; an execution
stops after --timeout wall-clock seconds (default 120)."""

EVAL_EPILOG = """\
exit codes:
  0  the suites were run (the scores are in the tables and the record; a model error is a task's
     failure, model_error, and the evaluation goes on)
  2  usage error, a suite that cannot be loaded, or the robot cannot be reached (the tasks finished
     before are still scored and written, the record marked "incomplete")
  130 interrupted (Ctrl-C): the queued tasks are dropped; the finished ones are scored and written
      (the record marked "incomplete"), none when nothing had finished"""

TUI_EPILOG = """\
The spawned robot's simulator runs in real time, so a run can be watched and cancelled
(config [robot] realtime = false runs it as fast as it can)."""


def add_robot_options(parser: argparse.ArgumentParser, robots: Sequence[str] | None) -> None:
    """Options that say which robot to talk to, shared by the console and ``graft run``."""
    parser.add_argument("--robot", default=None, choices=robots,
                        help="robot to spawn over stdio (default: pyrobosim)")
    parser.add_argument("--world", default=None, metavar="FILE", help="world file for the spawned robot")
    parser.add_argument("--scenario", default=None, metavar="NAME",
                        help="the scripted episode to start (Panther: who appears where and when, "
                             "the simulated-time horizon; see contracts/panther/scenarios/)")
    parser.add_argument("--no-rootstocks", action="store_true", help="hide rootstocks (the paper's B1 configuration)")
    parser.add_argument("--url", default=None, help="reach a robot server over streamable HTTP instead of spawning one")
    parser.add_argument("--token-file", type=Path, default=None, metavar="FILE",
                        help="bearer token file for --url (or set GRAFT_TOKEN)")


def add_model_options(parser: argparse.ArgumentParser) -> None:
    """Which model a synthesizer asks, and how long one call may take (claude, ollama)."""
    parser.add_argument("--model", default=None, metavar="NAME",
                        help="the model the synthesizer asks (claude: claude-sonnet-4-6; ollama: gemma4:31b)")
    parser.add_argument("--model-timeout", type=float, default=None, metavar="S",
                        help="wall-clock limit of one model call, retries included "
                             "(default: the settings'; else 180 for claude, 600 for ollama)")


def _warn_settings(err: Console) -> None:
    """Each problem of the config file or the GRAFT_… variables, one warning line on stderr (the
    run goes on with every valid setting)."""
    from console.settings import load_settings

    for problem in load_settings().problems:
        err.print(f"[yellow]warning:[/] settings: {_plain(problem)}")


def model_options(args: argparse.Namespace, synth: str) -> dict[str, Any]:
    """make_agent options from --model and --model-timeout, on top of the settings' [model]."""
    if synth == "offline":
        return {}
    from console.settings import load_settings

    settings = load_settings()
    limits = settings.model
    if getattr(args, "model_timeout", None) is not None:
        limits = limits.model_copy(update={"timeout_s": args.model_timeout})
    return {"model": getattr(args, "model", None) or settings.synth.model, "limits": limits}


def add_commands(commands: argparse._SubParsersAction, robots: Sequence[str] | None = None) -> None:
    """``tui``, ``run``, ``eval`` and ``replay`` on the ``graft`` argument tree. ``robots``: the
    known robots (the ``graft`` command knows them; the console itself reaches robots only over MCP)."""
    formatter = argparse.RawDescriptionHelpFormatter
    tui = commands.add_parser("tui", help="open the operator console (the default when graft is run without a command)",
                              description="The Graft operator console (Textual) on a warm MCP session.",
                              epilog=TUI_EPILOG, formatter_class=formatter)
    tui.add_argument("--synth", default=None, choices=SYNTHS,
                     help="synthesizer (default: the config file's, else offline unless a Claude key or Ollama host is set)")
    add_model_options(tui)
    add_robot_options(tui, robots)
    tui.set_defaults(handler=tui_command)

    run = commands.add_parser("run", help="synthesize a tree for a command, confirm, execute, print the result",
                              description="One command, headless: synthesize, validate, confirm, execute.",
                              epilog=RUN_EPILOG, formatter_class=formatter)
    run.add_argument("prompt", help="what the robot should do, in your words")
    run.add_argument("--synth", default=None, choices=SYNTHS, help="synthesizer (default: offline unless a Claude key or Ollama host is set)")
    run.add_argument("--retries", type=int, default=5, help="repairs after a rejected tree (default 5)")
    run.add_argument("--yes", action="store_true", help="execute without asking")
    run.add_argument("--json", action="store_true", help="print one JSON object instead of the live view")
    run.add_argument("--timeout", type=float, default=None, metavar="S",
                     help=f"execution wall-clock timeout, seconds (default: the server's, {RUN_TIMEOUT_S:g})")
    run.add_argument("--log", type=Path, default=None, metavar="FILE",
                     help="session log file (default: a new file in the user data dir)")
    run.add_argument("--no-log", action="store_true", help="do not write a session log")
    run.add_argument("--realtime", action="store_true",
                     help="run the spawned robot's simulator in real time (demos); default: as fast as it can")
    run.add_argument("--no-intent-check", action="store_true",
                     help="do not cross-check the tree with the command (a mismatch is otherwise a refusal)")
    add_model_options(run)
    add_robot_options(run, robots)
    run.set_defaults(handler=run_handler)

    evaluate = commands.add_parser("eval", help="measure Valid@1, Success and failures on task suites",
                                   description="Run task suites through the agent, gate and runtime, and score them.",
                                   epilog=EVAL_EPILOG, formatter_class=formatter)
    evaluate.add_argument("suites", nargs="+", type=Path, metavar="SUITE.yaml", help="task suites (suites/*.yaml)")
    evaluate.add_argument("--method", default=None, choices=("m-core", "b1", "both"),
                          help="m-core: rootstocks offered (the default); b1: hidden; both: run both and compare")
    evaluate.add_argument("--synth", default="offline", choices=SYNTHS, help="synthesizer (default: offline)")
    evaluate.add_argument("--retries", type=int, default=5, help="repairs after a rejected tree (default 5)")
    evaluate.add_argument("--workers", type=int, default=1, metavar="N",
                          help="local worker processes, each with its own robot server (default 1)")
    evaluate.add_argument("--bts", type=Path, default=None, metavar="DIR",
                          help="score the trees in this folder instead of synthesizing (one per task id, or in order)")
    evaluate.add_argument("--json", type=Path, default=None, dest="json_out", metavar="OUT", help="write the JSON record")
    evaluate.add_argument("--report", type=Path, default=None, metavar="OUT.md", help="write a Markdown report (+ SVG chart)")
    evaluate.add_argument("--timeout", type=float, default=None, metavar="S",
                          help="per-task execution timeout, seconds (default: each suite's)")
    evaluate.add_argument("--ray", nargs="?", const="local", default=None, metavar="ADDRESS",
                          help="run on Ray (optional extra graft[ray]): a cluster ADDRESS, or a local instance")
    evaluate.add_argument("--robot", default=None, choices=robots,
                          help="robot for every suite (default: each suite's environment; a mismatch is an error)")
    evaluate.add_argument("--world", default=None, metavar="FILE",
                          help="world file for the spawned robots (one robot's: refused for suites of several)")
    evaluate.add_argument("--scenario", default=None, metavar="NAME",
                          help="the Panther scenario of every task that names none in its world variant")
    evaluate.add_argument("--intent-check", choices=("on", "off"), default=None,
                          help="refuse trees that do not do what the prompt asked (default: on, off for --bts)")
    add_model_options(evaluate)
    evaluate.set_defaults(handler=eval_handler)

    replay = commands.add_parser("replay", help="re-play a logged session (--headless prints it as text)",
                                 description="Play a session log back in the console, or print it as text.")
    replay.add_argument("file", type=Path, nargs="?", default=None, metavar="FILE",
                        help="session log (default: the latest in the user data dir)")
    replay.add_argument("--headless", action="store_true", help="print the session as text instead of showing it")
    replay.add_argument("--speed", type=float, default=None, metavar="S",
                        help="replay speed (1 = as recorded; 0 = at once)")
    replay.set_defaults(handler=replay_command)


def target_from(args: argparse.Namespace) -> RobotTarget:
    from console.target import RobotTarget

    robot = args.robot or "pyrobosim"
    if args.url:
        token = args.token_file.read_text(encoding="utf-8").strip() if args.token_file else os.environ.get("GRAFT_TOKEN")
        return RobotTarget(transport="http", url=args.url, token=token, robot=robot, scenario=args.scenario)
    target = RobotTarget(robot=robot, world=args.world, rootstocks=not args.no_rootstocks, scenario=args.scenario)
    if getattr(args, "realtime", False):  # the spawned robot runs its simulator in real time
        target = target.model_copy(update={"command": [*target.server_command(), "--realtime"]})
    return target


# --- the console and its replay ----------------------------------------------------------------


def tui_command(args: argparse.Namespace) -> int:
    """``graft`` / ``graft tui``: the console on the configured robot, with this run's options on top."""
    from console.log import LogUnwritable
    from console.app import make_app
    from console.settings import load_settings
    from console.target import target_from_settings

    settings = load_settings()
    for problem in settings.problems:  # also on the console's screen; here it outlasts it
        print(f"graft: warning: {problem}", file=sys.stderr)
    for field, value in (("robot", args.robot), ("world", args.world), ("scenario", args.scenario), ("url", args.url),
                         ("token_file", str(args.token_file) if args.token_file else None)):
        if value is not None:
            setattr(settings.robot, field, value)
    if args.no_rootstocks:
        settings.robot.rootstocks = False
    if args.model:
        settings.synth.model = args.model
    if args.model_timeout is not None:
        settings.model.timeout_s = args.model_timeout
    try:
        target = target_from_settings(settings)
    except OSError as exc:
        print(f"graft: {exc}", file=sys.stderr)
        return EXIT_USAGE
    try:
        app = make_app(settings=settings, target=target, synth=args.synth)
    except LogUnwritable as exc:
        print(f"graft: {exc}; choose another place with $GRAFT_DATA_DIR", file=sys.stderr)
        return EXIT_USAGE
    app.run()
    return app.return_code or 0


def replay_command(args: argparse.Namespace) -> int:
    """``graft replay [FILE] [--headless] [--speed X]``."""
    from console.log import latest_log

    path = args.file or latest_log()
    if path is None or not Path(path).exists():
        print(f"graft replay: no session log {'at ' + str(path) if path else 'found'}", file=sys.stderr)
        return EXIT_USAGE
    if args.headless:
        from console.replay import headless

        return headless(Path(path), speed=args.speed)
    from console.app import make_app

    app = make_app(replay=Path(path), speed=1.0 if args.speed is None else args.speed, write_log=False)
    app.run()
    return app.return_code or 0


# --- graft run / graft eval --------------------------------------------------------------------


def run_handler(args: argparse.Namespace) -> int:
    try:
        return asyncio.run(run_command(args))
    except KeyboardInterrupt:  # run_command has already stopped the robot and said so
        return EXIT_INTERRUPTED


def eval_handler(args: argparse.Namespace) -> int:
    from rich.console import Console

    try:
        return eval_command(args)
    except KeyboardInterrupt:
        Console(stderr=True).print("[yellow]interrupted: the evaluation stopped; no record was written[/]")
        return EXIT_INTERRUPTED


def eval_command(args: argparse.Namespace) -> int:
    """Run the suites (per method), print the tables, write the JSON record and the report."""
    from rich.console import Console
    from rich.markup import escape
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from console.agent.tooluse import AgentError
    from console.evaluation.harness import EvalConfig, by_robot, dump_json, evaluate, plan
    from console.evaluation.report import print_report, write_markdown
    from console.evaluation.suite import load_suite
    from console.session import RobotError

    out = Console(highlight=False, soft_wrap=True)
    err = Console(stderr=True, highlight=False, soft_wrap=True)
    if args.bts is not None and args.method is not None:
        err.print(f"graft eval: --method applies to synthesized trees; --bts scores the trees in {escape(str(args.bts))} "
                  "as they are")
        return EXIT_USAGE
    try:
        suites = [load_suite(path) for path in args.suites]
    except (OSError, ValueError) as exc:
        err.print(f"[red]cannot load suite:[/] {escape(str(exc))}")
        return EXIT_USAGE
    # --bts: one run, labelled as what it is (the rootstocks a server offers change nothing for trees on disk)
    methods = [SCORED_TREES] if args.bts else ["m-core", "b1"] if args.method == "both" else [args.method or "m-core"]
    runs: dict[str, list] = {}
    records = []
    failed: str | None = None
    interrupted = False
    intent = None if args.intent_check is None else args.intent_check == "on"
    for method in methods:
        config = EvalConfig(method="m-core" if method == SCORED_TREES else method, synth=args.synth,
                            retries=args.retries, workers=max(1, args.workers), robot=args.robot, world=args.world,
                            scenario=args.scenario, scenario_robots=list(getattr(args, "scenario_robots", None) or []),
                            bts=str(args.bts) if args.bts else None, timeout_s=args.timeout, ray_address=args.ray,
                            intent_check=intent, model=args.model, model_timeout_s=args.model_timeout)
        try:
            by_robot(suites, config)
        except ValueError as exc:
            err.print(f"[red]cannot evaluate:[/] {escape(str(exc))}")
            return EXIT_USAGE
        total = len(plan(suites, config))
        columns = (TextColumn(f"[bold]{method}[/]"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                   TextColumn("{task.description}"))
        finished: list = []
        with Progress(*columns, console=out, transient=False) as progress:
            bar = progress.add_task("", total=total)

            def advance(result, bar=bar, progress=progress, finished=finished) -> None:
                finished.append(result)
                mark = "[green]✓[/]" if result.success else (
                    f"[bold red]✗ silent_wrong ({result.failure})[/]" if result.silent_wrong else f"[red]✗ {result.failure}[/]")
                progress.update(bar, advance=1, description=f"{result.id} {mark}")

            try:
                runs[method] = evaluate(suites, config, on_result=advance)
            except (RobotError, AgentError, OSError, ValueError) as exc:
                err.print(f"[red]evaluation failed:[/] {escape(str(exc))}")
                if not finished:
                    return EXIT_USAGE
                failed, runs[method] = str(exc), finished  # the finished tasks are kept and written
            except KeyboardInterrupt:  # the queued tasks are dropped; the finished ones (and their tokens) kept
                if not finished:
                    raise
                interrupted, failed, runs[method] = True, "interrupted by the operator (Ctrl-C)", finished
        records.append(dump_json(runs[method], suites, config) | ({"incomplete": failed} if failed else {}))
        if failed:
            break
    print_report(runs, out)
    if args.json_out:
        payload = records[0] if len(records) == 1 else {"runs": records}
        args.json_out.write_text(json.dumps(payload, indent=2), encoding="utf-8")
        out.print(f"JSON record: {args.json_out}")
    if args.report:
        write_markdown(runs, args.report)
        out.print(f"report: {args.report} (chart {args.report.with_suffix('.svg')})")
    if interrupted:
        err.print("[yellow]interrupted: the evaluation stopped; the finished tasks are in the record[/]")
        return EXIT_INTERRUPTED
    return EXIT_USAGE if failed else EXIT_OK


#: Seconds to wait for the robot to confirm a stop after Ctrl-C.
CANCEL_WAIT_S = 10.0


async def run_command(args: argparse.Namespace) -> int:
    from rich.console import Console

    from console.events import (AttemptSubmitted, Command, Decision, Error, ExecutionFinished, ModelReply,
                                SessionStarted)
    from console.log import LogUnwritable, SessionLog, sessions_dir

    out = Console(stderr=args.json, highlight=False, soft_wrap=True)
    err = Console(stderr=True, highlight=False, soft_wrap=True)
    quiet = args.json
    record: dict[str, Any] = {"prompt": args.prompt, "synth": None, "outcome": None, "reason": None, "attempts": 0,
                              "tree": None, "intent": None, "result": None, "world_after": None, "usage": {},
                              "cost_usd": None, "model_error": None}

    def log_failed(exc: OSError) -> None:
        words = f"the session log {args.log or sessions_dir()} cannot be written ({exc.strerror or exc}); the run goes on"
        err.print(f"[yellow]warning:[/] {_plain(words)}")

    try:
        log = None if args.no_log else SessionLog(args.log, on_failure=log_failed)
    except LogUnwritable as exc:
        err.print(f"graft run: {_plain(exc)}; choose another place with --log FILE (or $GRAFT_DATA_DIR), "
                  "or run with --no-log")
        return EXIT_USAGE
    errlog = _server_errlog(log, err)
    early = _spawn_early(args, errlog)
    # the client side's heavy imports, while the robot server boots
    from console.agent.loop import run_agent
    from console.agent.tooluse import AgentError
    from console.session import RobotError, RobotSession

    show = _event_printer(out, quiet)

    def emit(event: SessionEvent) -> None:
        if log is not None:
            log.append(event)
        if isinstance(event, ModelReply):  # kept as it comes, so an error or Ctrl-C still reports what was spent
            record["usage"] = dict(event.total)
        elif isinstance(event, AttemptSubmitted):
            record["attempts"] = max(record["attempts"], event.n)
        show(event)

    try:
        target = target_from(args)
        emit(SessionStarted(target=target.describe(), robot=target.robot, rootstocks=target.rootstocks,
                            scenario=target.scenario, mode="run"))
        from console.agent.backends import default_synth, make_agent, preload_sdk

        synth = args.synth or default_synth()
        if synth != "offline":  # a model synthesizer reads the settings' [synth] and [model]
            _warn_settings(err)
        preload = asyncio.ensure_future(asyncio.to_thread(preload_sdk, synth))  # while the robot starts
        async with RobotSession(target, on_event=emit, errlog=errlog, early=early) as session:
            await session.start_scenario()
            await preload
            record["synth"] = synth
            emit(Command(prompt=args.prompt, synth=synth))
            agent = make_agent(synth, session.contract, **model_options(args, synth))
            outcome = await run_agent(session, agent, args.prompt, max_retries=args.retries, on_event=emit,
                                      intent_check="off" if args.no_intent_check else "refuse")
            record.update(outcome=outcome.kind, reason=outcome.reason, attempts=outcome.attempts, tree=outcome.tree,
                          usage=outcome.usage, cost_usd=outcome.cost_usd,
                          model_error=outcome.model_error.model_dump() if outcome.model_error else None)
            if outcome.intent is not None:
                record["intent"] = {"cross_checked": outcome.intent.cross_checked,
                                    "mismatches": [m.message for m in outcome.intent.mismatches],
                                    "unread": outcome.intent.unread, "reason": outcome.intent.reason}
            if outcome.kind != "valid":
                return _finish_without_tree(err, args, record, outcome)
            if not quiet:
                _show_plan(out, outcome, session, await _horizon(session))
            if not args.yes and not _confirm(out, err):
                record["outcome"] = "declined"
                emit(Decision(choice="cancel", tree_id=outcome.tree_id))
                return _emit(args, record, EXIT_DECLINED, err, "declined: nothing moved")
            emit(Decision(choice="execute", tree_id=outcome.tree_id, confirmed_by="--yes" if args.yes else "operator"))
            result = await _execute(session, outcome, args, emit)
            emit(ExecutionFinished(**{k: v for k, v in result.items() if k not in ("blackboard", "kind")}))
            record["outcome"] = "interrupted" if result.get("interrupted") else "executed"
            record["result"] = {k: result.get(k) for k in ("status", "message", "ticks", "runtime_ms")}
            world = result.get("world_after") or {}
            record["world_after"] = {"robot_room": world.get("robot_room"), "robot_location": world.get("robot_location"),
                                     "holding": world.get("held_category")}
            if result.get("interrupted"):
                return _emit(args, record, EXIT_INTERRUPTED, err, "interrupted: the robot was stopped")
            code = EXIT_OK if result.get("status") == "SUCCESS" else EXIT_FAILED
            return _emit(args, record, code, out, None)
    except asyncio.CancelledError:  # Ctrl-C: asyncio cancels this task, then raises KeyboardInterrupt
        record["outcome"] = "interrupted"
        return _emit(args, record, EXIT_INTERRUPTED, err, "interrupted before anything moved")
    except (RobotError, AgentError, OSError, ValueError) as exc:
        record["outcome"] = "error"
        record["reason"] = str(exc)
        emit(Error(message=str(exc)))
        return _emit(args, record, EXIT_USAGE, err, f"error: {exc}")
    finally:
        if early is not None:
            early.discard()  # never connected (an error before the session): not left running
        errlog.close()
        if log is not None:
            log.close()


def _spawn_early(args: argparse.Namespace, errlog: TextIO) -> EarlyServer | None:
    """The robot server ``graft run`` will talk to, started before the client's imports so both
    boot at once; None for an HTTP robot or a target that cannot be built yet (the run then
    reports that as it always has)."""
    from console.prespawn import spawn_early

    try:
        return spawn_early(target_from(args), errlog)
    except OSError:
        return None


async def _horizon(session: RobotSession) -> float | None:
    """The current episode's simulated-time horizon (a robot with scenarios reports it), or None."""
    from console.session import RobotError

    try:
        state = await session.call("get_world_state")
    except RobotError:
        return None
    return ((state or {}).get("mobile_base") or {}).get("horizon_s")


def _finish_without_tree(err: Console, args: argparse.Namespace, record: dict[str, Any], outcome: AgentOutcome) -> int:
    if outcome.kind != "never_valid":
        from console.agent.loop import OUTCOMES

        said = "" if outcome.kind == "refused" else f" ({OUTCOMES.get(outcome.kind, outcome.kind)})"
        return _emit(args, record, EXIT_BY_OUTCOME.get(outcome.kind, EXIT_USAGE), err,
                     f"{outcome.kind}{said}: {outcome.reason}")
    record["errors"] = outcome.errors
    lines = "; ".join(f"{e.get('code')} {e.get('node')}: {e.get('message')}" for e in outcome.errors[:5])
    return _emit(args, record, EXIT_NEVER_VALID, err, f"no valid tree after {outcome.attempts} attempts: {lines}")


def _show_plan(out: Console, outcome: AgentOutcome, session: RobotSession, horizon_s: float | None = None) -> None:
    from console.render import parse_tree, rich_tree
    from console.summary import runs_until_stopped, summarize, until_stopped_line

    tree_doc = outcome.normalized or outcome.tree
    tree = parse_tree(tree_doc)
    if tree is not None:
        out.print(rich_tree(tree))
    out.print("[bold]The robot will:[/]")
    for line in summarize(tree_doc, session.contract):
        out.print("  " + _plain(line))
    if runs_until_stopped(tree_doc, session.contract):
        out.print(f"  [bold yellow]note:[/] {_plain(until_stopped_line(horizon_s))}")
    for note in outcome.notes:
        out.print(f"  [yellow]note:[/] {_plain(note)}")
    for line in outcome.intent.lines() if outcome.intent is not None else []:
        out.print(f"  [bold yellow]warning:[/] {_plain(line)}")


def _plain(text: Any) -> str:
    """Robot or model text inside a rich markup string: printable, brackets as brackets."""
    from rich.markup import escape

    from robot.text import printable

    return escape(printable(text))


def _confirm(out: Console, err: Console) -> bool:
    if not sys.stdin.isatty():
        err.print("[yellow]not a terminal and no --yes: not executing[/]")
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


async def _execute(session: RobotSession, outcome: AgentOutcome, args: argparse.Namespace,
                   emit: EventSink) -> dict[str, Any]:
    """Execute the validated tree; every progress snapshot becomes a ``tick`` event."""
    from console.events import Tick

    async def progress(update: Progress) -> None:
        if update.snapshot:
            emit(Tick(**update.snapshot))

    arguments: dict[str, Any] = {"tree_id": outcome.tree_id}
    if args.timeout is not None:
        arguments["timeout_s"] = args.timeout
    try:
        return await session.call("execute_bt", arguments, progress=progress)
    except asyncio.CancelledError:  # Ctrl-C while the robot moves
        return {**await _stop_robot(session, emit), "interrupted": True}


async def _stop_robot(session: RobotSession, emit: EventSink) -> dict[str, Any]:
    """Tell the robot to stop and return how the run ended. Cancelling the request already makes
    the server halt the tree; cancel_execution makes sure of it over any transport."""
    from console.session import RobotError

    from console.events import CancelRequested

    emit(CancelRequested(reason="interrupted by the operator (Ctrl-C)"))
    try:
        report = await asyncio.wait_for(session.call("cancel_execution"), CANCEL_WAIT_S)
        result = report.get("result")
        if result is None:
            status = await asyncio.wait_for(session.call("get_execution_status"), CANCEL_WAIT_S)
            result = status.get("last_result")
    except (RobotError, TimeoutError) as exc:
        return {"status": "CANCELLED", "message": f"the robot did not confirm the stop: {exc}"}
    return result or {"status": "CANCELLED", "message": "stopped"}


def _server_errlog(log: SessionLog | None, err: Console):
    """The spawned server's stderr: a file beside the session log, so its logging stays off the
    output; where none can be written beside it (a log on /dev/full), it is dropped, said once."""
    if log is not None:
        path = log.path.with_suffix(".server.log")
        try:
            return path.open("a", encoding="utf-8")
        except OSError as exc:
            words = f"the robot server log {path} cannot be written ({exc.strerror or exc})"
            err.print(f"[yellow]warning:[/] {_plain(words)}")
    return open(os.devnull, "w", encoding="utf-8")  # noqa: SIM115 - the caller closes it


def _emit(args: argparse.Namespace, record: dict[str, Any], code: int, out: Console, message: str | None) -> int:
    if args.json:
        print(json.dumps(record, ensure_ascii=False, default=str))
    elif message:
        out.print(_plain(message))
    return code


def _event_printer(out: Console, quiet: bool) -> EventSink:
    """The live output of ``graft run``: the words of ``describe_event``, coloured, with the hints of a
    rejected attempt, only the nodes that changed on a tick, and the world after the result. The
    events it prints, and their colour, are :data:`SHOWN` (the session log holds them all)."""
    from console.events import AttemptErrors, ExecutionFinished, Tick
    from console.replay import describe_event, error_lines, hint_markup

    shown = _shown()
    last: dict[str, str] = {}

    def show(event: SessionEvent) -> None:
        if quiet or type(event) not in shown:
            return
        if isinstance(event, Tick):  # only the nodes whose status changed since the last snapshot
            statuses = event.statuses
            event = event.model_copy(update={"statuses": {node: s for node, s in statuses.items()
                                                          if last.get(node) != s}})
            last.update(statuses)
        line = describe_event(event)
        if line is None:
            return
        colour = event.tone() if isinstance(event, ExecutionFinished) else shown[type(event)]
        colour = {"success": "green", "error": "red"}.get(colour or "", colour)
        text = f"[{colour}]{_plain(line)}[/]" if colour else _plain(line)
        if isinstance(event, AttemptErrors):
            errors = error_lines(event)
            out.print(text + hint_markup(errors[0][1] if errors else ""))
            for words, hint in errors[1:]:
                out.print(f"    [red]{_plain(words)}[/]{hint_markup(hint)}")
        elif isinstance(event, Tick):
            out.print("  " + text)
        else:
            out.print(text)
        if isinstance(event, ExecutionFinished):
            out.print(_plain(robot_whereabouts(event.world_after or {})))
    return show


def _shown() -> dict[type, str]:
    """The events ``graft run`` prints as they happen, and their colour (a result's is its status')."""
    from console.events import (AttemptErrors, AttemptValid, Disconnected, ExecutionFinished, ModelCall, ModelRetry,
                                ModelTruncated, Reconnected, Tick)

    return {AttemptErrors: "red", AttemptValid: "green", Disconnected: "yellow", Reconnected: "green", Tick: "",
            ExecutionFinished: "", ModelCall: "dim", ModelRetry: "yellow", ModelTruncated: "yellow"}


def robot_whereabouts(world: dict[str, Any]) -> str:
    """Where the robot ended up, in words: its room and location; for a base between waypoints the
    nearest one and the pose; "somewhere unknown" only when nothing is known. A manipulator says
    what it holds."""
    place = "".join(f" {word} {world[key]}" for word, key in (("in", "robot_room"), ("at", "robot_location"))
                    if world.get(key))
    base = world.get("mobile_base")
    pose = world.get("robot_pose") or {}
    if not place and {"x", "y"} <= pose.keys():
        nearest = (base or {}).get("nearest_waypoint")
        near = f" near {nearest} ({(base or {}).get('nearest_waypoint_m', 0):.1f} m away)" if nearest else ""
        yaw = f", heading {pose['yaw']:.2f} rad" if pose.get("yaw") is not None else ""
        place = f"{near} at ({pose['x']:.2f}, {pose['y']:.2f}){yaw}"
    line = f"robot{place or ' somewhere unknown'}"
    if base is None:
        line += f", holding {world.get('held_object') or 'nothing'}"
    return line
