"""The ``graft`` command: one entry point that hands each sub-command to its side.

``serve`` and ``validate`` are robot-side tools (they run the gate and the simulator in this
process); the console, ``run``, ``eval`` and ``replay`` are operator-side and reach the robot only
over MCP. This module is the one place allowed to import both sides, and it imports each lazily so
that ``graft validate`` never loads the UI and the console never loads the simulator.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

ROBOT_COMMANDS = {"serve", "validate"}
OPERATOR_COMMANDS = {"run", "eval", "replay", "tui"}


def main(argv: Sequence[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    command = args[0] if args else ""
    if not args or (command.startswith("--") and command not in ("--help", "--version")):
        from console import cli as console_cli  # no command: open the console

        return console_cli.main(["tui", *args])
    if command in ROBOT_COMMANDS:
        from robot import cli as robot_cli

        return robot_cli.main(args)
    if command in OPERATOR_COMMANDS:
        from console import cli as console_cli

        return console_cli.main(args)
    if command in ("-h", "--help", "help"):
        print(USAGE)
        return 0
    if command in ("-V", "--version"):
        from graft import __version__

        print(f"graft {__version__}")
        return 0
    print(USAGE, file=sys.stderr)
    return 2


USAGE = """usage: graft <command> [options]

commands:
  (none)             open the operator console (Textual) on the embedded robot
  replay FILE        re-play a logged console session (--headless prints it as text)
  run "PROMPT"       synthesize a tree for a command, confirm, execute, print the result
  eval SUITE...      measure Valid@1, Success and failures on task suites
  serve              run the robot-side MCP server (stdio or streamable HTTP)
  validate FILE...   check behavior-tree files against a robot's contract (the validation gate)

Run 'graft <command> --help' for the options of a command."""
