"""`graft serve` over stdio, the way the console and other MCP clients spawn it."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import anyio
from mcp import Client
from mcp.client.stdio import StdioServerParameters, stdio_client

from tests.progress_log import ProgressLog
from tests.test_server import FAR_AND_BACK, PICK_BREAD, TOOLS, error_text, structured

ROOT = Path(__file__).resolve().parent.parent


def serve_params(*args: str) -> StdioServerParameters:
    return StdioServerParameters(command=sys.executable, args=["-m", "graft", "serve", *args],
                                 env={"PYTHONUNBUFFERED": "1", "GRAFT_LOG_LEVEL": "info"}, cwd=str(ROOT))


async def call(client: Client, tool: str, **arguments: Any) -> dict[str, Any]:
    return structured(await client.call_tool(tool, arguments))


async def test_every_tool_over_stdio_and_a_detect_gated_pick(tmp_path: Path) -> None:
    log = ProgressLog()
    with (tmp_path / "stderr.log").open("w") as errlog:
        async with Client(stdio_client(serve_params(), errlog=errlog), cache=None, message_handler=log.handle) as client:
            assert {t.name for t in (await client.list_tools()).tools} == TOOLS
            assert "validate_bt" in (client.instructions or "")
            assert (await call(client, "get_skill_library"))["skills"]["pick"]
            assert "sequence" in (await call(client, "get_bt_operators"))["operators"]
            assert (await call(client, "get_rootstocks"))["rootstocks"]
            assert "pantry" in (await call(client, "get_world_vocabulary"))["locations"]
            assert (await call(client, "get_world_state"))["robot_room"] == "dining"
            assert (await call(client, "cancel_execution"))["cancelled"] is False
            filled = await call(client, "instantiate_rootstock", name="detect_pick",
                                slots={"object": "bread", "src_loc": "pantry"})
            verdict = await call(client, "validate_bt", bt=filled["tree"])
            assert verdict["valid"] and verdict["attempt"] == 1

            result = structured(await client.call_tool("execute_bt", {"tree_id": verdict["tree_id"]},
                                                       progress_callback=log.callback))
            assert result["status"] == "SUCCESS" and result["world_after"]["held_category"] == "bread"
            progress = log.snapshots
            assert progress and progress[0]["full"] and "root/0" in progress[0]["statuses"]
            assert log.words and log.words == [tick.message for tick in log.ticks] and "RUNNING" in log.words[0]
            assert (await call(client, "get_execution_status"))["last_result"]["status"] == "SUCCESS"

            reset = await call(client, "reset_world", variant={"move": {"bread": "table"}})
            assert reset["world"]["objects"]["bread0"]["location"] == "table_tabletop"
            sent = await call(client, "send_to_robot", bt=PICK_BREAD)
            assert sent["executed"] and sent["execution"]["status"] == "FAILURE"  # bread is not in the pantry now
            assert sent["validation"]["attempt"] == 1  # the reset started a new episode
            assert "unknown tree_id" in error_text(await client.call_tool("execute_bt", {"tree_id": "0" * 16}))
            uris = {str(r.uri) for r in (await client.list_resources()).resources}
            assert "graft://contract/skills" in uris
    log = (tmp_path / "stderr.log").read_text()
    assert "execution exec-1 ended SUCCESS" in log and "exiting (stdin closed)" in log


async def test_a_client_that_disconnects_mid_execution_halts_the_tree(tmp_path: Path) -> None:
    """Close the transport while execute_bt is in flight (no cancel request is sent): the server
    must stop the robot and exit by itself. The SDK client waits 2 s for that before it sends
    SIGTERM, so a server that kept driving (or hung) shows up as a slow close and a log without
    the halt."""
    errpath = tmp_path / "stderr.log"
    with errpath.open("w") as errlog:
        client = Client(stdio_client(serve_params("--realtime"), errlog=errlog), cache=None)
        ticking = anyio.Event()
        outcome: list[BaseException | dict[str, Any]] = []

        async def on_progress(value: float, total: float | None, message: str | None) -> None:
            if value >= 3:
                ticking.set()

        async def execute(tree_id: str) -> None:
            try:
                outcome.append(structured(await client.call_tool("execute_bt", {"tree_id": tree_id},
                                                                 progress_callback=on_progress)))
            except Exception as exc:  # noqa: BLE001 - the connection closes under the call
                outcome.append(exc)

        with anyio.fail_after(30):
            async with anyio.create_task_group() as tg:
                await client.__aenter__()
                verdict = await call(client, "validate_bt", bt=FAR_AND_BACK)
                tg.start_soon(execute, verdict["tree_id"])
                await ticking.wait()
                started = time.perf_counter()
                await client.__aexit__(None, None, None)  # the client goes away mid-execution
                closed_in = time.perf_counter() - started
    log = errpath.read_text()
    assert outcome and not isinstance(outcome[0], dict), "the execution should not have finished"
    assert "execution exec-1 halted, ended CANCELLED" in log, log
    assert "exiting (stdin closed)" in log and "SIGTERM" not in log, log
    assert closed_in < 1.9, f"the server took {closed_in:.2f} s to stop after its client left"


def test_sigterm_stops_the_stdio_server_cleanly(tmp_path: Path) -> None:
    """The client still holds stdin open; the server must shut the robot down and exit 0 anyway."""
    signum = signal.SIGTERM
    errpath = tmp_path / "stderr.log"
    with errpath.open("w") as errlog:
        process = subprocess.Popen([sys.executable, "-m", "graft", "serve"], stdin=subprocess.PIPE,
                                   stdout=subprocess.PIPE, stderr=errlog, cwd=ROOT)
        try:
            deadline = time.monotonic() + 30
            while "ready" not in errpath.read_text() and time.monotonic() < deadline:
                time.sleep(0.05)
            process.send_signal(signum)
            assert process.wait(timeout=10) == 0
        finally:
            if process.poll() is None:
                process.kill()
                process.wait()
            assert process.stdin is not None and process.stdout is not None
            process.stdin.close()
            process.stdout.close()
    log = errpath.read_text()
    assert f"exiting (signal {signum.name})" in log and "robot pyrobosim shut down" in log


async def test_serve_scenario_starts_every_episode_and_get_scenarios_lists_them(tmp_path: Path) -> None:
    """`graft serve --robot panther --scenario greeter`: the first episode and every plain reset are
    the greeter's; a reset naming another scenario switches; get_scenarios says which is which."""
    with (tmp_path / "stderr.log").open("w") as errlog:
        async with Client(stdio_client(serve_params("--robot", "panther", "--scenario", "greeter"), errlog=errlog),
                          cache=None) as client:
            listing = await call(client, "get_scenarios")
            assert (listing["robot"], listing["current"], listing["default"], listing["horizon_s"]) == \
                ("panther", "greeter", "greeter", 220.0)
            by_name = {info["name"]: info for info in listing["scenarios"]}
            assert by_name["greeter"]["people"] == 2 and by_name["quiet"]["people"] == 0
            assert (await call(client, "get_world_state"))["mobile_base"]["scenario"] == "greeter"
            await call(client, "reset_world")
            assert (await call(client, "get_world_state"))["mobile_base"]["scenario"] == "greeter"
            await call(client, "reset_world", variant={"scenario": "quiet"})
            assert (await call(client, "get_scenarios"))["current"] == "quiet"
    with (tmp_path / "default.log").open("w") as errlog:
        async with Client(stdio_client(serve_params("--robot", "panther"), errlog=errlog), cache=None) as client:
            listing = await call(client, "get_scenarios")
            assert (listing["current"], listing["default"], listing["horizon_s"]) == ("default", None, 300.0)
