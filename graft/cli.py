"""The ``graft`` command: one argument tree for every sub-command, each handled by its side.

``tui``, ``run``, ``eval`` and ``replay`` are operator-side (``console/cli.py``) and reach the robot
only over MCP; ``serve`` and ``validate`` are robot-side (``robot/cli.py``: the gate and the
simulator run in this process). This module is the one place allowed to import both sides: it
builds the tree from both (the heavy modules stay unloaded until a handler needs them), passes the
known robots to the operator side, checks what only the robot side can check (a scenario name, a
world file) before anything is spawned, and keeps a closed stdout pipe from ending in a traceback.
"""

from __future__ import annotations

import argparse
import difflib
import os
import sys
from collections.abc import Sequence
from typing import Any

#: Options that belong to ``graft`` itself; any other leading option opens the console with it.
TOP_OPTIONS = ("-h", "--help", "-V", "--version", "--print-completion")
DEFAULT_COMMAND = "tui"

DESCRIPTION = """\
Contract-grounded behavior-tree synthesis: tell a robot what to do in your words; its validation
gate decides whether the tree written for it may run. Without a command, graft opens the
operator console (graft tui) with the options given."""

EPILOG = """\
Run 'graft COMMAND --help' for the options of a command. Shell completion:
  graft --print-completion bash > ~/.local/share/bash-completion/completions/graft"""


def build_parser() -> argparse.ArgumentParser:
    """The whole ``graft`` argument tree (also what shell completion is generated from)."""
    import shtab

    from console import cli as console_cli
    from robot import cli as robot_cli
    from robot.contract import available_robots

    robots = available_robots()
    parser = argparse.ArgumentParser(prog="graft", description=DESCRIPTION, epilog=EPILOG,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-V", "--version", action=_VersionAction, help="print the version and exit")
    shtab.add_argument_to(parser, "--print-completion", help="print a shell completion script and exit",
                          preamble=_completion_preamble())
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", title="commands")
    console_cli.add_commands(commands, robots)
    robot_cli.add_commands(commands, robots)
    _mark_completions(parser, shtab)
    return parser


class _VersionAction(argparse._VersionAction):
    """``--version``: the installed version, looked up only when asked (see ``graft/__init__.py``)."""

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace, values: Any,
                 option_string: str | None = None) -> None:
        from graft import __version__

        self.version = f"graft {__version__}"
        super().__call__(parser, namespace, values, option_string)


def main(argv: Sequence[str] | None = None) -> int:
    sys.stdout = _ClosedPipeGuard(sys.stdout)
    try:
        return _main(list(sys.argv[1:] if argv is None else argv))
    except BrokenPipeError:  # a pipe closed while writing outside the guard
        _silence_stdout()
        return 141  # as a shell reports a process ended by SIGPIPE: quietly
    finally:
        if isinstance(sys.stdout, _ClosedPipeGuard):
            sys.stdout.flush()
            sys.stdout = sys.stdout.stream


def _main(args: list[str]) -> int:
    parser = build_parser()
    names = list(_subcommands(parser))
    if args[:1] == ["help"]:  # "graft help" and "graft help run"
        args = [*args[1:2], "--help"]
    if not args or (args[0].startswith("-") and args[0].split("=")[0] not in TOP_OPTIONS):
        args = [DEFAULT_COMMAND, *args]
    if not args[0].startswith("-") and args[0] not in names:
        close = difflib.get_close_matches(args[0], names, n=1, cutoff=0.6)
        guess = f" (did you mean '{close[0]}'?)" if close else ""
        print(f"graft: unknown command '{args[0]}'{guess}; the commands are: {', '.join(names)}", file=sys.stderr)
        print("Run 'graft --help' for what each does.", file=sys.stderr)
        return 2
    ns = parser.parse_args(args)
    if ns.command is None:
        parser.print_help()
        return 0
    problem = check(ns)
    if problem:
        print(f"graft {ns.command}: {problem}", file=sys.stderr)
        return 2
    return ns.handler(ns)


def check(ns: argparse.Namespace) -> str | None:
    """What only the robot side knows, checked before a robot is spawned: a scenario name (the
    known ones are listed), a world file that is missing or is a scenario. ``serve`` checks its
    own; an HTTP robot (``--url``) answers for itself."""
    from robot.robots import SCENARIO_ROBOTS, scenario_problem, world_problem

    if ns.command == "eval":
        ns.scenario_robots = list(SCENARIO_ROBOTS)
        if ns.world and (problem := world_problem(ns.world)):
            return problem
        if ns.scenario:
            return scenario_problem(ns.robot or SCENARIO_ROBOTS[0], ns.scenario)
        return None
    if ns.command not in ("tui", "run") or ns.url:
        return None
    robot = ns.robot or _configured_robot(ns.command)
    if ns.world and (problem := world_problem(ns.world)):
        return problem
    if ns.scenario:
        return scenario_problem(robot, ns.scenario)
    return None


def _configured_robot(command: str) -> str:
    """The robot the console spawns without --robot (its config file, else pyrobosim); ``graft run``
    always defaults to pyrobosim."""
    if command != "tui":
        return "pyrobosim"
    from console.settings import load_settings

    try:
        return load_settings().robot.robot
    except (OSError, ValueError):
        return "pyrobosim"


def _subcommands(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices)
    return {}


# --- shell completion ------------------------------------------------------------------------

_FILE_METAVARS = {"FILE", "SUITE.yaml", "OUT", "OUT.md"}


def _completion_preamble() -> dict[str, str]:
    """A bash function completing Panther scenario names (zsh gets the list inline)."""
    return {"bash": f'_shtab_graft_scenarios() {{ compgen -W "{" ".join(_scenarios())}" -- "$1"; }}\n'}


def _scenarios() -> list[str]:
    from robot.backends.panther import scenario_names

    return scenario_names()


def _mark_completions(parser: argparse.ArgumentParser, shtab: Any) -> None:
    """File arguments complete file names, --bts a directory, --scenario the scenario names."""
    scenarios = {"bash": "_shtab_graft_scenarios", "zsh": f"({' '.join(_scenarios())})"}
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                _mark_completions(sub, shtab)
        elif action.metavar == "DIR":
            action.complete = shtab.DIRECTORY  # type: ignore[attr-defined]
        elif action.metavar in _FILE_METAVARS or action.dest in ("files", "file"):
            action.complete = shtab.FILE  # type: ignore[attr-defined]
        elif action.dest == "scenario":
            action.complete = scenarios  # type: ignore[attr-defined]


# --- a closed stdout pipe --------------------------------------------------------------------


def _silence_stdout() -> None:
    """Point file descriptor 1 at /dev/null, so whatever is still buffered (and the interpreter's
    last flush) goes nowhere instead of raising BrokenPipeError again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.close(devnull)
    except OSError:
        pass


class _ClosedPipeGuard:
    """sys.stdout, except that once the reader has gone (``graft run ... | head -1``) writes are
    dropped quietly: the command carries on to its end (a robot that was told to run a tree
    finishes it and exits with its code) instead of dying in a BrokenPipeError traceback."""

    def __init__(self, stream: Any) -> None:
        self.stream = stream
        self.closed_pipe = False

    def write(self, text: str) -> int:
        if not self.closed_pipe:
            try:
                return self.stream.write(text)
            except BrokenPipeError:
                self._closed()
        return len(text)

    def flush(self) -> None:
        if not self.closed_pipe:
            try:
                self.stream.flush()
            except BrokenPipeError:
                self._closed()

    def _closed(self) -> None:
        self.closed_pipe = True
        _silence_stdout()

    def __getattr__(self, name: str) -> Any:
        return getattr(self.stream, name)
