"""What MCP clients show of the robot server: its version, the tools' titles, descriptions, hints and
schemas, the synthesis prompt, the capabilities, and progress in plain words with the tick's
snapshot beside it. Over the SDK's client, in-process in both protocol eras, and over stdio the way
the console and Claude Code spawn it."""

from __future__ import annotations

import importlib.metadata
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from mcp import Client

import graft
from console.session import SNAPSHOT_META_KEY as CONSOLE_SNAPSHOT_KEY
from console.session import Progress, RobotSession
from robot.backends.pyrobosim import PyRoboSimBackend
from robot.formats import btcpp_xml, json_spec
from robot.limits import Limits
from robot.server import create_server
from robot.server.app import load_prompts
from robot.server.progress import SNAPSHOT_META_KEY, TickWords
from tests.robot_sessions import fresh, robot  # noqa: F401 - fixtures
from tests.test_server import PICK_BREAD, TOOLS, structured

ROOT = Path(__file__).resolve().parent.parent
MODES = ["auto", "legacy"]
#: What every progress message looks like: the running node(s) or the root, its status, how far.
WORDS = re.compile(r"[^{].*: (IDLE|RUNNING|SUCCESS|FAILURE), \d+/\d+ nodes done")

#: Tools that change nothing (readOnlyHint), and the hints of those that do.
READ_ONLY = {"get_skill_library", "get_bt_operators", "get_rootstocks", "get_world_vocabulary", "get_tree_nodes_model",
             "validate_bt", "instantiate_rootstock", "get_execution_status", "get_world_state", "get_world_geometry",
             "get_scenarios"}
WRITING = {"execute_bt": (True, False), "send_to_robot": (True, False), "cancel_execution": (False, True),
           "reset_world": (True, True)}  # name -> (destructiveHint, idempotentHint)


def untyped_properties(schema: Any, path: str = "") -> list[str]:
    """Every (sub)schema that says nothing about its value: no type, no anyOf/oneOf/allOf, no $ref,
    enum or const (what the MCP Inspector's ``--strict`` listing warns about)."""
    if not isinstance(schema, dict):
        return []
    found = [] if {"type", "anyOf", "oneOf", "allOf", "$ref", "enum", "const"} & set(schema) else [path or "/"]
    for name, sub in (schema.get("properties") or {}).items():
        found += untyped_properties(sub, f"{path}.{name}")
    for name, sub in (schema.get("$defs") or {}).items():
        found += untyped_properties(sub, f"#{name}")
    for key in ("anyOf", "oneOf", "allOf", "prefixItems"):
        for index, sub in enumerate(schema.get(key) or []):
            found += untyped_properties(sub, f"{path}/{key}[{index}]")
    for key in ("items", "additionalProperties"):
        if isinstance(schema.get(key), dict):
            found += untyped_properties(schema[key], f"{path}/{key}")
    return found


@pytest.mark.parametrize("mode", MODES)
async def test_server_info_and_capabilities(backend: PyRoboSimBackend, mode: str) -> None:
    async with Client(create_server(backend=backend), mode=mode) as client:
        info = client.server_info
        assert info.name == "graft" and info.version == importlib.metadata.version("graft") == graft.__version__
        assert info.title and "PyRoboSim" in info.title
        capabilities = client.server_capabilities
        assert capabilities.tools is not None and capabilities.prompts is not None
        assert capabilities.resources is not None and capabilities.resources.subscribe is False
        assert not capabilities.resources.list_changed and not capabilities.tools.list_changed
        assert not capabilities.prompts.list_changed
        assert capabilities.logging is None and capabilities.completions is None


async def test_every_tool_has_a_title_a_flat_description_and_its_hints(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        tools = {tool.name: tool for tool in (await client.list_tools()).tools}
    assert set(tools) == TOOLS == READ_ONLY | set(WRITING)
    for name, tool in tools.items():
        assert tool.title and tool.title[0].isupper() and "_" not in tool.title, name
        assert not any(line.startswith(" ") for line in tool.description.splitlines()), (name, tool.description)
        assert "\n" not in tool.description.replace("\n\n", ""), f"{name}: a paragraph broken over lines"
        hints = tool.annotations
        assert hints is not None and hints.open_world_hint is not None, name
        if name in READ_ONLY:
            assert hints.read_only_hint is True, name
        else:
            destructive, idempotent = WRITING[name]
            assert hints.read_only_hint is False, name
            assert (hints.destructive_hint, hints.idempotent_hint) == (destructive, idempotent), name
    assert tools["instantiate_rootstock"].annotations.read_only_hint is True
    assert tools["validate_bt"].title == "Validate a behavior tree"


async def test_closed_sets_are_enums_and_no_schema_is_untyped(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        tools = {tool.name: tool for tool in (await client.list_tools()).tools}
    for name in ("validate_bt", "send_to_robot"):
        [enum] = [branch for branch in tools[name].input_schema["properties"]["format"]["anyOf"] if "enum" in branch]
        assert enum == {"enum": ["json", "xml"], "type": "string"}, name
    assert tools["get_skill_library"].output_schema["properties"]["format"]["enum"] == ["json", "xml"]
    assert tools["get_tree_nodes_model"].output_schema["properties"]["format"]["const"] == "xml"
    untyped = {name: problems for name, tool in tools.items()
               if (problems := untyped_properties(tool.input_schema, "in") + untyped_properties(tool.output_schema, "out"))}
    assert untyped == {}, untyped


async def test_a_wrong_format_is_refused_by_the_schema(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        result = await client.call_tool("validate_bt", {"bt": PICK_BREAD, "format": "yaml"})
        assert result.is_error and "format" in " ".join(getattr(block, "text", "") for block in result.content)


@pytest.mark.parametrize("mode", MODES)
async def test_the_synthesis_prompt_carries_the_papers_instruction(backend: PyRoboSimBackend, mode: str) -> None:
    async with Client(create_server(backend=backend), mode=mode) as client:
        [prompt] = (await client.list_prompts()).prompts
        assert prompt.name == "synthesize_bt" and prompt.title == "Synthesize a behavior tree"
        assert [(a.name, a.required) for a in prompt.arguments or []] == [("task", True)]
        got = await client.get_prompt("synthesize_bt", {"task": "bring the bread to the kitchen table"})
    [message] = got.messages
    assert message.role == "user"
    assert message.content.text == (
        "Query the robot MCP server for the skill library, BT schema, and rootstocks, (if available), then "
        "construct a valid BT and send it to the robot. The robot task is to bring the bread to the kitchen table")
    assert load_prompts()["synthesize_bt"].text.endswith("{task}"), "the text is data in robot/server/prompts.yaml"


def test_console_and_robot_name_the_snapshot_key_alike() -> None:
    assert CONSOLE_SNAPSHOT_KEY == SNAPSHOT_META_KEY == "graft/execution"


@pytest.mark.asyncio(loop_scope="module")
async def test_over_stdio_progress_is_words_and_the_snapshot_rides_in_meta(fresh: RobotSession) -> None:  # noqa: F811
    robot_session = fresh
    assert robot_session.instructions
    verdict = await robot_session.call("validate_bt", {"bt": PICK_BREAD})
    ticks: list[Progress] = []

    async def on_progress(progress: Progress) -> None:
        ticks.append(progress)

    result = await robot_session.call("execute_bt", {"tree_id": verdict["tree_id"]}, progress=on_progress)
    assert result["status"] == "SUCCESS" and ticks
    first, last = ticks[0], ticks[-1]
    assert all(WORDS.fullmatch(tick.message or "") for tick in ticks), [tick.message for tick in ticks]
    assert last.message == "sequence 'pick bread at pantry': SUCCESS, 4/4 nodes done", last.message
    assert first.snapshot is not None and first.snapshot["full"] is True
    assert first.snapshot["execution_id"] == result["execution_id"] and first.snapshot["tree_id"] == verdict["tree_id"]
    assert set(first.snapshot["statuses"]) == {"root", "root/0", "root/1", "root/2"}
    assert last.snapshot is not None and last.snapshot["statuses"].get("root") == "SUCCESS"
    assert [tick.value for tick in ticks] == sorted({tick.value for tick in ticks})


def test_a_tick_in_plain_words() -> None:
    parsed, problems = json_spec.parse(PICK_BREAD, Limits())
    assert parsed is not None and not problems
    words = TickWords(parsed)
    assert words.line({"root": "RUNNING", "root/0": "RUNNING", "root/1": "IDLE", "root/2": "IDLE"}) == (
        "navigate target_location=pantry: RUNNING, 0/4 nodes done")
    assert words.line({"root": "RUNNING", "root/0": "SUCCESS", "root/1": "RUNNING", "root/2": "IDLE"}) == (
        "detect object=bread: RUNNING, 1/4 nodes done")
    assert words.line({"root": "FAILURE", "root/0": "SUCCESS", "root/1": "FAILURE", "root/2": "IDLE"}) == (
        "sequence 'pick bread at pantry': FAILURE, 3/4 nodes done")
    xml = ('<root BTCPP_format="4"><BehaviorTree ID="MainTree"><Sequence><Navigate goal="lab"/>'
           '<Navigate goal="hall"/><Navigate goal="lobby"/><Navigate goal="elevator"/></Sequence></BehaviorTree></root>')
    panther, problems = btcpp_xml.parse(xml, Limits())
    assert panther is not None and not problems
    statuses = {"root": "RUNNING", "root/0": "SUCCESS", "root/1": "SUCCESS", "root/2": "SUCCESS", "root/3": "RUNNING"}
    assert TickWords(panther).line(statuses) == "Navigate goal=elevator: RUNNING, 3/5 nodes done"


def _inspector() -> str | None:
    return os.environ.get("MCP_INSPECTOR") or shutil.which("mcp-inspector")


@pytest.mark.skipif(_inspector() is None, reason="the MCP Inspector CLI is not installed (set MCP_INSPECTOR, "
                                                 "or put mcp-inspector on PATH)")
def test_the_inspector_strict_listing_is_clean() -> None:
    done = subprocess.run([_inspector(), "--cli", "--strict", "-e", f"PYTHONPATH={ROOT}", sys.executable, "-m",
                           "graft", "serve", "--method", "tools/list"], capture_output=True, text=True, timeout=240)
    problems = [line for line in done.stderr.splitlines() if "graft.server" not in line]
    assert done.returncode == 0 and problems == [], done.stderr[-3000:]
