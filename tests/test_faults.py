"""Fault injection at run time: what the robot does when its own parts fail.

The real simulator throughout, with one part broken on purpose: a skill that raises (in its worker
or when it starts), a simulator that stalls or wedges, skills that fail N times under retry
decorators, a cancel in the middle of every kind of action, the MCP client killed with SIGKILL
mid-execution, and the server killed with SIGKILL under a console session. Each case checks the
world afterwards (where the robot is, what it holds, what is open) and what was logged or streamed.
"""

from __future__ import annotations

import asyncio
import json
import logging
import os
import re
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path
from typing import Any

import anyio
import pytest
from mcp import Client

from console.events import SessionEvent, Tick
from console.log import SessionLog, read_events
from console.session import ConnectionLost, Progress, RobotError, RobotSession, RobotTarget
from robot.backends.base import ThreadSkillHandle
from robot.backends.pyrobosim import PyRoboSimBackend
from robot.gate import Gate
from robot.runtime import Execution
from robot.server import create_server
from tests.polling import process_gone, wait_for
from tests.progress_log import ProgressLog, progress_client
from tests.test_server import FAR_AND_BACK, call, robot_at_rest, structured, validated_id
from tests.trees import act, deco, par, pick_from, seq, tree

ROOT = Path(__file__).resolve().parent.parent
PICK_BREAD = tree(pick_from("pantry", "bread"))


def skill_threads() -> list[str]:
    return [t.name for t in threading.enumerate() if t.name.startswith("graft-skill") and t.is_alive()]


# --- broken backends ---------------------------------------------------------------------------


class RaisingGripperBackend(PyRoboSimBackend):
    """The real simulator with a pick whose driver raises in the worker thread."""

    def _pick(self, args, cancel):  # noqa: ANN001 - same signature as the backend's
        raise RuntimeError("gripper driver crashed")


class RaisingStartBackend(PyRoboSimBackend):
    """The real simulator whose detect raises synchronously, inside the tick that starts it."""

    def start_skill(self, skill: str, params: dict[str, Any]):  # noqa: ANN201
        if skill == "detect":
            raise RuntimeError("camera driver refused to start")
        return super().start_skill(skill, params)


class StalledBackend(PyRoboSimBackend):
    """A detect that never finishes (a stalled simulator) but does honour its cancel."""

    def _detect(self, args, cancel):  # noqa: ANN001
        cancel.wait()
        return super()._detect(args, cancel)


class WedgedBackend(PyRoboSimBackend):
    """A detect stuck in a driver call that ignores the cancel until the test releases it."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.release = threading.Event()

    def _detect(self, args, cancel):  # noqa: ANN001
        self.release.wait(60)
        return super()._detect(args, cancel)


class CountingBackend(PyRoboSimBackend):
    """The real simulator, counting how often each skill was started."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.starts: dict[str, int] = {}

    def start_skill(self, skill: str, params: dict[str, Any]):  # noqa: ANN201
        self.starts[skill] = self.starts.get(skill, 0) + 1
        return super().start_skill(skill, params)


class SlowArmBackend(PyRoboSimBackend):
    """Manipulation and doors take ``delay_s`` (interruptible) before PyRoboSim performs them, as a
    real arm would; in PyRoboSim itself they are instantaneous, so there is nothing to cancel."""

    slow = frozenset({"detect", "pick", "place", "open", "close"})

    def __init__(self, delay_s: float = 30.0, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.delay_s = delay_s

    def _execute(self, skill, args, cancel):  # noqa: ANN001
        if skill in self.slow and cancel.wait(self.delay_s):
            return self._outcome("CANCELED", f"{skill} canceled while the arm was moving")
        return super()._execute(skill, args, cancel)


@pytest.fixture(scope="module")
def gate_of():
    gates: dict[int, Gate] = {}

    def make(backend: PyRoboSimBackend) -> Gate:
        from robot.contract import load_contract

        return gates.setdefault(id(backend), Gate(load_contract("pyrobosim"), backend.vocabulary()))

    return make


def run_tree(gate: Gate, backend: PyRoboSimBackend, doc: dict, **kwargs: Any):  # noqa: ANN201
    verdict = gate.validate(doc)
    assert verdict.valid, verdict.errors
    return Execution(verdict.tree, backend, verdict.tree_id, **kwargs).run()


# --- a skill that raises ----------------------------------------------------------------------


async def test_a_skill_that_raises_ends_the_execution_with_error_and_the_server_carries_on(caplog) -> None:
    backend = RaisingGripperBackend()
    caplog.set_level(logging.INFO, logger="graft.server")
    try:
        log = ProgressLog()
        async with progress_client(create_server(backend=backend), log) as client:
            sent = structured(await client.call_tool("send_to_robot", {"bt": PICK_BREAD}, progress_callback=log.callback))
            ticks = log.snapshots
            run = sent["execution"]
            assert run["status"] == "ERROR" and "gripper driver crashed" in run["message"]
            assert run["statuses"]["root/0"] == "SUCCESS" and run["statuses"]["root/1"] == "SUCCESS"
            assert run["world_after"]["robot_location"] == "pantry_storage"  # it got there, then the gripper failed
            assert run["world_after"]["held_object"] is None
            assert run["world_after"]["objects"]["bread0"]["location"] == "pantry_storage"
            assert ticks and ticks[-1]["statuses"].get("root/2") in ("FAILURE", "IDLE", None)
            status = await call(client, "get_execution_status")
            assert status["running"] is False and status["last_result"]["status"] == "ERROR"
            assert not skill_threads() and robot_at_rest(backend)
            # the robot still works: reset and drive
            await call(client, "reset_world")
            home = await call(client, "send_to_robot", bt=tree(act("navigate", target_location="desk")))
            assert home["execution"]["status"] == "SUCCESS" and home["execution"]["world_after"]["robot_room"] == "office"
    finally:
        backend.shutdown()
    logged = caplog.text
    assert re.search(r"execution exec-\d+ ended ERROR .*gripper driver crashed", logged), logged
    assert re.search(r"execution exec-\d+ ended SUCCESS", logged)


def test_a_skill_that_raises_as_it_starts_stops_the_actions_already_running(gate_of) -> None:
    """The exception comes out of the middle of a tick, so the composites above the navigate that
    had just started never became RUNNING: the runtime must still stop that navigate."""
    backend = RaisingStartBackend(realtime=True)
    try:
        result = run_tree(gate_of(backend), backend, tree(seq(par(act("navigate", target_location="desk"), act("detect")))))
        assert result.status == "ERROR" and "camera driver refused to start" in result.message
        assert not skill_threads(), "the navigate kept driving after the execution ended"
        assert robot_at_rest(backend)
        assert result.world_after is not None and result.world_after.robot_room == "dining"
    finally:
        backend.shutdown()


# --- a simulator that hangs -------------------------------------------------------------------


def test_a_stalled_skill_is_ended_by_the_timeout_and_nothing_keeps_running(gate_of) -> None:
    backend = StalledBackend()
    try:
        started = time.perf_counter()
        result = run_tree(gate_of(backend), backend, tree(seq(act("navigate", target_location="pantry"), act("detect"))),
                          timeout_s=0.5)
        assert result.status == "TIMEOUT" and "timeout after 0.5 s" in result.message
        assert time.perf_counter() - started < 5
        assert result.trace[-1].statuses["root/1"] == "IDLE"  # halted, not left RUNNING
        assert result.world_after is not None and result.world_after.robot_location == "pantry_storage"
        assert not skill_threads() and robot_at_rest(backend)
        assert backend.run_skill("navigate", {"target_location": "desk"}, timeout=10).status == "SUCCESS"  # not busy
    finally:
        backend.shutdown()


async def test_a_stalled_skill_through_the_server_times_out_and_the_robot_is_free_again() -> None:
    backend = StalledBackend()
    try:
        async with Client(create_server(backend=backend)) as client:
            tree_id = await validated_id(client, tree(seq(act("navigate", target_location="pantry"), act("detect"))))
            with anyio.fail_after(15):
                report = structured(await client.call_tool("execute_bt", {"tree_id": tree_id, "timeout_s": 0.5}))
            assert report["status"] == "TIMEOUT" and report["statuses"]["root/1"] == "IDLE"
            assert (await call(client, "get_execution_status"))["running"] is False
            assert not skill_threads()
            again = await call(client, "send_to_robot", bt=tree(act("navigate", target_location="desk")))
            assert again["execution"]["status"] == "SUCCESS"
    finally:
        backend.shutdown()


def test_a_wedged_driver_cannot_hang_the_execution(gate_of, monkeypatch: pytest.MonkeyPatch, caplog) -> None:
    """A skill that ignores its cancel: the timeout still ends the execution (TIMEOUT, saying the
    robot did not stop), and the robot refuses new skills as busy until the driver returns."""
    monkeypatch.setattr(ThreadSkillHandle, "cancel_timeout_s", 0.5)
    backend = WedgedBackend()
    try:
        started = time.perf_counter()
        result = run_tree(gate_of(backend), backend, tree(seq(act("navigate", target_location="pantry"), act("detect"))),
                          timeout_s=0.5)
        assert result.status == "TIMEOUT", result.message
        assert "did not stop" in result.message and "root/1 detect" in result.message
        assert time.perf_counter() - started < 5, "cancel blocked on the wedged driver"
        assert "did not stop within 0.5 s" in caplog.text
        busy = backend.run_skill("navigate", {"target_location": "desk"}, timeout=5)
        assert busy.status == "PRECONDITION_FAILURE" and "busy" in busy.message  # nothing new starts
        assert backend.world_state().robot_location == "pantry_storage"
        backend.release.set()
        wait_for(lambda: not skill_threads(), 10, "the wedged driver to return")
        assert backend.run_skill("navigate", {"target_location": "desk"}, timeout=10).status == "SUCCESS"
    finally:
        backend.release.set()
        backend.shutdown()


# --- skills that fail N times, under retry decorators --------------------------------------------


RETRIED_PICK = tree(seq(act("navigate", target_location="pantry"),
                        deco("retry", act("detect", object="bread"), num_failures=2),
                        deco("retry", act("pick", object="bread"), num_failures=3)))


@pytest.mark.parametrize("fail,expected", [({"detect": 1, "pick": 2}, "SUCCESS"), ({"pick": 3}, "FAILURE")],
                         ids=["within-retries", "one-too-many"])
async def test_skills_that_fail_n_times_are_retried_up_to_the_decorator_count(
        fail: dict[str, int], expected: str) -> None:
    backend = CountingBackend()
    try:
        log = ProgressLog()
        async with progress_client(create_server(backend=backend), log) as client:
            await call(client, "reset_world", variant={"fail": fail})
            backend.starts.clear()
            sent = structured(await client.call_tool("send_to_robot", {"bt": RETRIED_PICK}, progress_callback=log.callback))
            pick_states = [state for snapshot in log.snapshots if (state := snapshot["statuses"].get("root/2/0"))]
            run = sent["execution"]
            assert run["status"] == expected, run["message"]
            world = run["world_after"]
            assert world["robot_location"] == "pantry_storage"
            assert "FAILURE" in pick_states  # the failures were streamed as they happened
            if expected == "SUCCESS":
                assert world["held_category"] == "bread" and pick_states[-1] == "SUCCESS"
                assert backend.starts == {"navigate": 1, "detect": fail["detect"] + 1, "pick": fail["pick"] + 1}
            else:
                assert world["held_object"] is None and "Simulated pick failure" in run["message"]
                assert backend.starts == {"navigate": 1, "detect": 1, "pick": 3}  # num_failures=3 attempts
                assert pick_states[-1] == "FAILURE" and run["statuses"]["root"] == "FAILURE"
    finally:
        backend.shutdown()


# --- cancel during every kind of action ----------------------------------------------------------

#: skill -> (tree, the node that is that skill, variant, what must still hold after the cancel)
CANCEL_CASES: dict[str, tuple[dict[str, Any], str, dict[str, Any]]] = {
    "navigate": (tree(seq(act("navigate", target_location="desk"))), "root/0", {}),
    "detect": (tree(seq(act("navigate", target_location="pantry"),
                        act("detect", object="bread", outputs={"detected_objects": "seen"}))), "root/1", {}),
    "pick": (tree(seq(act("navigate", target_location="pantry"), act("pick", object="bread"))), "root/1", {}),
    "place": (tree(seq(act("navigate", target_location="pantry"), act("pick", object="bread"),
                       act("navigate", target_location="table"), act("place"))), "root/3", {}),
    "open": (tree(seq(act("navigate", target_location="fridge"), act("open"))), "root/1", {"close": ["fridge"]}),
    "close": (tree(seq(act("navigate", target_location="fridge"), act("close"))), "root/1", {}),
}


@pytest.fixture(scope="module")
def slow_arm():
    backend = SlowArmBackend()
    yield backend
    backend.shutdown()


@pytest.mark.parametrize("skill", list(CANCEL_CASES))
async def test_cancel_during_each_kind_of_action_stops_it_and_leaves_the_world_as_it_was(
        skill: str, slow_arm: SlowArmBackend, shared_realtime_backend: PyRoboSimBackend) -> None:
    doc, node, variant = CANCEL_CASES[skill]  # the test resets the world itself, with the variant
    backend = shared_realtime_backend if skill == "navigate" else slow_arm
    slow_arm.slow = frozenset({skill})  # only the action under test takes time
    async with Client(create_server(backend=backend)) as client:
        await call(client, "reset_world", variant=variant)
        before = await call(client, "get_world_state")
        tree_id = await validated_id(client, doc)
        results: list[dict[str, Any]] = []
        async with anyio.create_task_group() as tg:
            async def execute() -> None:
                results.append(structured(await client.call_tool("execute_bt", {"tree_id": tree_id})))

            tg.start_soon(execute)
            with anyio.fail_after(20):
                while True:  # until the skill under test is the one running
                    status = await call(client, "get_execution_status")
                    if status["running"] and status["statuses"].get(node) == "RUNNING" and \
                            (skill != "navigate" or status["tick"] >= 5):
                        break
                    await anyio.sleep(0.02)
            cancelled = await call(client, "cancel_execution")
        assert cancelled["cancelled"] is True and cancelled["result"]["status"] == "CANCELLED"
        report = results[0]
        assert report["status"] == "CANCELLED" and report["statuses"][node] == "IDLE"
        assert not skill_threads() and robot_at_rest(backend)
        after = await call(client, "get_world_state")
    assert after == report["world_after"]
    if skill == "navigate":
        assert after["robot_room"] != "office" and after["robot_pose"] != before["robot_pose"]
    elif skill == "detect":
        assert "seen" not in report["blackboard"] and after["robot_location"] == "pantry_storage"
    elif skill == "pick":
        assert after["held_object"] is None and after["objects"]["bread0"]["location"] == "pantry_storage"
    elif skill == "place":
        assert after["held_category"] == "bread" and after["robot_location"] == "table_tabletop"
    elif skill == "open":
        assert "fridge" in after["closed_locations"]
    else:
        assert "fridge" in after["open_locations"]


# --- the MCP client killed mid-execution ----------------------------------------------------------

CLIENT = textwrap.dedent('''
    """A throwaway MCP client: spawn graft serve --realtime, run a long tree, report ticks."""
    import json, sys
    import anyio
    from mcp import Client
    from mcp.client.stdio import StdioServerParameters, stdio_client

    TREE = json.loads(sys.argv[2])

    async def main():
        params = StdioServerParameters(command=sys.executable, args=["-m", "graft", "serve", "--realtime"],
                                       env={"PYTHONUNBUFFERED": "1", "GRAFT_LOG_LEVEL": "info"}, cwd=sys.argv[3])
        with open(sys.argv[1], "w") as errlog:
            async with Client(stdio_client(params, errlog=errlog), cache=None) as client:
                verdict = (await client.call_tool("validate_bt", {"bt": TREE})).structured_content

                async def on_progress(value, total, message):
                    print("TICK", int(value), flush=True)

                await client.call_tool("execute_bt", {"tree_id": verdict["tree_id"]}, progress_callback=on_progress)
                print("FINISHED", flush=True)

    anyio.run(main)
''')


def _server_pid(log: Path) -> int | None:
    match = re.search(r"graft serve: stdio, pid (\d+)", log.read_text() if log.exists() else "")
    return int(match.group(1)) if match else None


def test_a_client_killed_mid_execution_makes_the_server_halt_the_tree_and_exit(tmp_path: Path) -> None:
    """SIGKILL the client while execute_bt streams: no cancel request, no clean close, just a dead
    pipe. The server (now an orphan) must notice, halt the tree, stop the robot and exit on its own."""
    script = tmp_path / "client.py"
    script.write_text(CLIENT)
    errlog = tmp_path / "server.log"
    long_tree = {"root": {**FAR_AND_BACK["root"], "num_success": 1000}}
    client = subprocess.Popen([sys.executable, str(script), str(errlog), json.dumps(long_tree), str(ROOT)],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    server_pid = None
    try:
        assert client.stdout is not None
        ticks = 0
        deadline = time.monotonic() + 60
        while ticks < 5:
            line = client.stdout.readline()
            assert line, f"the client ended early: {client.stderr.read() if client.stderr else ''}"
            ticks += line.startswith("TICK")
            assert time.monotonic() < deadline, "no ticks from the execution"
        server_pid = _server_pid(errlog)
        assert server_pid is not None, errlog.read_text()
        client.send_signal(signal.SIGKILL)
        client.wait(timeout=10)
        wait_for(lambda: process_gone(server_pid), 20, "the orphaned server to exit")
    finally:
        if client.poll() is None:
            client.kill()
        if server_pid is not None and not process_gone(server_pid):
            os.kill(server_pid, signal.SIGKILL)
    log = errlog.read_text()
    halted = re.search(r"execution exec-1 halted, ended CANCELLED", log) or \
        re.search(r"execution exec-1 halted: the server is shutting down", log)
    assert halted, log
    exited = re.search(r"graft serve: exiting \((stdin closed|the client went away: its pipe closed)\)", log)
    assert exited and exited.start() > halted.start(), log  # halted first, then a clean exit
    assert "did not stop" not in log and "Traceback" not in log, log


# --- the server killed mid-execution, under a console session -------------------------------------


async def test_a_server_killed_mid_execution_is_reported_and_the_session_reconnects(tmp_path: Path) -> None:
    """SIGKILL the spawned robot server while execute_bt streams. The call must fail with
    ConnectionLost (not hang), the session must say 'disconnected', spawn a fresh server and carry
    on; the fresh robot does not know the old tree_id; and the session log kept every event."""
    log = SessionLog(tmp_path / "session.jsonl")
    events: list[tuple[str, dict[str, Any]]] = []

    def on_event(event: SessionEvent) -> None:
        events.append((event.kind, event.data()))
        log.append(event)

    errpath = tmp_path / "server.log"
    target = RobotTarget(command=[sys.executable, "-m", "graft", "serve", "--realtime", "--log-level", "info"])
    with errpath.open("a") as errlog:
        session = RobotSession(target, on_event=on_event, errlog=errlog)
        try:
            await session.start()
            verdict = await session.call("validate_bt", {"bt": {"root": {**FAR_AND_BACK["root"], "num_success": 1000}}})
            assert verdict["valid"]
            ticked = asyncio.Event()

            async def on_progress(progress: Progress) -> None:
                on_event(Tick(**(progress.snapshot or {})))
                if progress.value >= 5:
                    ticked.set()

            execute = asyncio.create_task(session.call("execute_bt", {"tree_id": verdict["tree_id"]}, progress=on_progress))
            await asyncio.wait_for(ticked.wait(), 60)
            pid = _server_pid(errpath)
            assert pid is not None
            ticks_before = sum(kind == "tick" for kind, _ in events)
            os.kill(pid, signal.SIGKILL)
            with pytest.raises(ConnectionLost):
                await asyncio.wait_for(execute, 20)
            await asyncio.wait_for(_until(lambda: any(k == "disconnected" for k, _ in events)), 20)
            await asyncio.wait_for(_until(lambda: any(k == "reconnected" for k, _ in events)), 60)
            new_pid = _server_pid_after(errpath, pid)
            assert new_pid is not None and new_pid != pid and process_gone(pid)
            world = await session.call("get_world_state")
            assert world["robot_room"] == "dining" and world["held_object"] is None  # a fresh robot
            with pytest.raises(RobotError, match="unknown tree_id"):
                await session.call("execute_bt", {"tree_id": verdict["tree_id"]})
            again = await session.call("validate_bt", {"bt": tree(act("navigate", target_location="table"))})
            done = await session.call("execute_bt", {"tree_id": again["tree_id"]}, timeout_s=60)
            assert done["status"] == "SUCCESS" and done["world_after"]["robot_location"] == "table_tabletop"
        finally:
            await session.close()
            log.close()
    logged = list(read_events(tmp_path / "session.jsonl"))
    assert [e.seq for e in logged] == list(range(1, len(logged) + 1)) and len(logged) == len(events)
    kinds = [e.kind for e in logged]
    assert kinds[0] == "connected" and "contract_fetched" in kinds
    dropped = kinds.index("disconnected")
    assert kinds.index("reconnected") > dropped
    assert sum(k == "tick" for k in kinds[:dropped]) >= ticks_before  # every tick streamed before the kill
    assert "tick" not in kinds[dropped:]  # and none of the dead execution after it


async def _until(predicate) -> None:  # noqa: ANN001
    while not predicate():
        await asyncio.sleep(0.02)


def _server_pid_after(log: Path, old: int) -> int | None:
    pids = [int(p) for p in re.findall(r"graft serve: stdio, pid (\d+)", log.read_text())]
    later = [p for p in pids if p != old]
    return later[-1] if later else None
