"""README keeps exactly two set-up commands, and CI runs the test one verbatim."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def setup_commands() -> list[str]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## Set up on a fresh machine", 1)[1].split("\n## ", 1)[0]
    return [block.strip() for block in re.findall(r"```bash\n(.*?)```", section, flags=re.S)]


def test_readme_has_exactly_two_setup_commands() -> None:
    commands = setup_commands()
    assert len(commands) == 2
    assert all("\n" not in c and c.startswith("python3 -m venv .venv") for c in commands)


def test_ci_runs_the_readme_test_command_verbatim() -> None:
    test_command = setup_commands()[1]
    ci_lines = (ROOT / ".ci" / "run").read_text(encoding="utf-8").splitlines()
    assert test_command in ci_lines
    assert "pytest" in test_command and "lint-imports" in test_command


def readme() -> str:
    return " ".join((ROOT / "README.md").read_text(encoding="utf-8").split())


def test_readme_states_both_simulator_speeds_and_the_run_timeout_as_the_code_has_them() -> None:
    from console.cli import RUN_TIMEOUT_S, target_from
    from console.settings import RobotSettings
    from graft.cli import build_parser
    from robot.server.state import ServerSettings

    text = readme()
    assert RobotSettings().realtime is True and "simulator runs in **real time** here" in text
    spawned = target_from(build_parser().parse_args(["run", "go"])).server_command()
    assert "--realtime" not in spawned, "graft run spawns a robot that runs as fast as it can unless asked"
    assert "--realtime" in target_from(build_parser().parse_args(["run", "go", "--realtime"])).server_command()
    assert "runs **as fast as it can**" in text
    assert ServerSettings().default_timeout_s == RUN_TIMEOUT_S == 120 and "by default the server's **120 s**" in text


def test_readme_says_what_claude_mcp_add_does_with_the_token_and_that_the_inspector_sends_headers() -> None:
    text = readme()
    assert "writes the token itself into Claude Code's configuration file" in text
    assert '"Authorization": "Bearer ${GRAFT_TOKEN}"' in text
    assert "cannot send headers" not in text
    assert '--cli http://127.0.0.1:8765/mcp --header "Authorization: Bearer $GRAFT_TOKEN"' in text


def test_readme_shows_xml_problems_with_node_and_line() -> None:
    assert "error unknown_skill root/1 (line 5)" in readme()


def test_readme_gives_a_claude_desktop_configuration_that_spawns_graft_serve() -> None:
    import json

    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("**Claude Desktop**", 1)[1]
    config = json.loads(re.findall(r"```json\n(.*?)```", section, flags=re.S)[0])
    server = config["mcpServers"]["graft"]
    assert server["command"].endswith("/.venv/bin/graft") and server["args"][0] == "serve"
    assert "claude_desktop_config.json" in section.split("```", 1)[0]
