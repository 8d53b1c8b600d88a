"""The robot's MCP server through the SDK's in-memory client: every tool, real gate, real simulator.

Each test connects its own client; the PyRoboSim backends (tests/conftest.py) are shared per module
(and reset by each test), so a test that checks whether the robot stopped can look at the backend
after the client has gone.
"""

from __future__ import annotations

import json
import re
import threading
import time
from typing import Any

import anyio
from mcp import Client

from robot.backends.pyrobosim import PyRoboSimBackend
from robot.server import create_server
from tests.progress_log import ProgressLog, progress_client
from tests.trees import act, cond, deco, pick_from, sel, seq, tree

TOOLS = {"get_skill_library", "get_bt_operators", "get_rootstocks", "get_world_vocabulary", "validate_bt",
         "instantiate_rootstock", "execute_bt", "send_to_robot", "get_execution_status", "cancel_execution",
         "get_world_state", "reset_world", "get_tree_nodes_model", "get_world_geometry", "get_scenarios"}

PICK_BREAD = tree(pick_from("pantry", "bread"))
FAR_AND_BACK = tree(deco("repeat", seq(act("navigate", target_location="dumpster"), act("navigate", target_location="desk")),
                         num_success=5))


def structured(result: Any) -> dict[str, Any]:
    assert not result.is_error, result.content
    assert isinstance(result.structured_content, dict)
    return result.structured_content


def error_text(result: Any) -> str:
    assert result.is_error, result.structured_content
    return " ".join(getattr(block, "text", "") for block in result.content)


async def call(client: Client, tool: str, **arguments: Any) -> dict[str, Any]:
    return structured(await client.call_tool(tool, arguments))


async def validated_id(client: Client, bt: dict[str, Any]) -> str:
    verdict = await call(client, "validate_bt", bt=bt)
    assert verdict["valid"], verdict["errors"]
    return verdict["tree_id"]


def robot_at_rest(backend: PyRoboSimBackend, seconds: float = 0.3) -> bool:
    """The robot does not move for ``seconds`` and no skill or execution thread is left."""
    before = backend.world_state().robot_pose
    time.sleep(seconds)
    after = backend.world_state().robot_pose
    threads = [t.name for t in threading.enumerate() if t.name.startswith(("graft-skill", "graft-exec"))]
    return before == after and not backend.sim_robot.is_busy() and not threads


async def wait_running(client: Client, timeout: float = 10.0) -> dict[str, Any]:
    with anyio.fail_after(timeout):
        while True:
            status = await call(client, "get_execution_status")
            if status["running"] and status["tick"] >= 1:
                return status
            await anyio.sleep(0.02)


# --- discovery --------------------------------------------------------------------------------


async def test_every_tool_is_listed_with_a_description_and_an_output_schema(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        tools = {tool.name: tool for tool in (await client.list_tools()).tools}
        assert set(tools) == TOOLS
        for tool in tools.values():
            assert tool.description and len(tool.description) > 40, tool.name
            assert tool.output_schema is not None, tool.name
        assert "validate_bt" in client.instructions and "get_world_vocabulary" in client.instructions


async def test_contract_tools_publish_skills_permitted_operators_rootstocks_and_names(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        skills = await call(client, "get_skill_library")
        assert skills["robot"] == "pyrobosim" and skills["format"] == "json"
        assert {"navigate", "detect", "pick", "place", "open", "close"} <= set(skills["skills"])
        assert skills["skills"]["navigate"]["params"]["target_location"]["vocabulary"] == ["room", "location", "spawn"]

        operators = await call(client, "get_bt_operators")
        assert {"sequence", "selector", "retry", "condition", "action"} <= set(operators["operators"])
        assert "failure_is_success" not in operators["operators"]  # exists in the format, not permitted
        assert all(spec["permitted"] for spec in operators["operators"].values())
        assert "truthy" in operators["comparisons"] and '"root"' in operators["format_guide"]

        rootstocks = await call(client, "get_rootstocks")
        assert rootstocks["hidden"] is False
        assert {"detect_pick", "search_pick_selector"} <= {r["name"] for r in rootstocks["rootstocks"]}

        vocabulary = await call(client, "get_world_vocabulary")
        assert "pantry" in vocabulary["locations"] and "bread" in vocabulary["categories"]
        assert "fridge" in vocabulary["openable"] and vocabulary["spawn_parents"]["pantry_storage"] == "pantry"
        assert vocabulary["aliases"]["refrigerator"] == "fridge"
        assert "robot_pose" not in vocabulary and "objects" in vocabulary  # names only, no placements
        assert all(isinstance(name, str) for name in vocabulary["objects"])


async def test_the_contract_is_also_published_as_resources(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        uris = {str(r.uri) for r in (await client.list_resources()).resources}
        assert {"graft://contract/skills", "graft://contract/operators", "graft://contract/rootstocks",
                "graft://contract/vocabulary"} <= uris
        contents = (await client.read_resource("graft://contract/vocabulary")).contents
        assert "pantry" in json.loads(contents[0].text)["locations"]
        skills = json.loads((await client.read_resource("graft://contract/skills")).contents[0].text)
        assert "pick" in skills["skills"]


# --- the gate ---------------------------------------------------------------------------------


async def test_a_valid_tree_gets_an_id_and_comes_back_normalized_with_node_ids(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        verdict = await call(client, "validate_bt", bt=PICK_BREAD)
        assert verdict["valid"] and verdict["errors"] == [] and verdict["attempt"] == 1
        assert len(verdict["tree_id"]) == 16
        root = verdict["tree"]["root"]
        assert root["id"] == "root" and [c["id"] for c in root["children"]] == ["root/0", "root/1", "root/2"]
        assert root["memory"] is True  # normalized: defaults filled in
        assert "navigate" in verdict["summary"]
        # the normalized tree (ids are annotations) is the same tree, as JSON text too
        again = await call(client, "validate_bt", bt=json.dumps(verdict["tree"]))
        assert again["tree_id"] == verdict["tree_id"] and again["attempt"] == 2


async def test_an_invalid_tree_gets_every_problem_with_codes_node_ids_and_hints(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        bad = tree(seq(act("navigate", target_location="pantri"), act("grasp", object="bread"),
                       {"type": "decorator", "decorator": "failure_is_success", "child": act("detect")}))
        verdict = await call(client, "validate_bt", bt=bad)
        assert not verdict["valid"] and verdict["tree_id"] is None and verdict["tree"] is None
        codes = {(p["code"], p["node"]) for p in verdict["errors"]}
        assert ("unknown_vocabulary", "root/0") in codes and ("unknown_skill", "root/1") in codes
        assert ("operator_not_permitted", "root/2") in codes
        hint = next(p["hint"] for p in verdict["errors"] if p["code"] == "unknown_vocabulary")
        assert "pantry" in hint

        not_json = await call(client, "validate_bt", bt='{"root": {"type": "sequence",')
        assert [p["code"] for p in not_json["errors"]] == ["syntax"]
        assert not_json["attempt"] == 2


async def test_hostile_trees_are_refused_by_the_gate_without_hurting_the_server(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        deep = '{"root": ' + '{"type": "inverter", "child": ' * 50_000 + "{}" + "}" * 50_001
        huge = json.dumps(tree(seq(*[act("detect", name="x" * 200) for _ in range(6000)])))
        many = tree(seq(*[act("detect") for _ in range(20_001)]))
        for bt in (deep, huge, many):
            started = time.perf_counter()
            verdict = await call(client, "validate_bt", bt=bt)
            assert not verdict["valid"] and verdict["errors"][0]["code"] == "limit_exceeded", verdict["errors"][:1]
            assert time.perf_counter() - started < 2.0
        assert (await call(client, "get_world_vocabulary"))["rooms"]  # still serving


async def test_malformed_arguments_are_clear_tool_errors(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        assert "bt" in error_text(await client.call_tool("validate_bt", {}))
        assert "timeout_s" in error_text(await client.call_tool("execute_bt", {"tree_id": "x", "timeout_s": -1}))
        assert error_text(await client.call_tool("execute_bt", {"tree_id": ["not", "a", "string"]}))
        assert "variant" in error_text(await client.call_tool("reset_world", {"variant": {"vanish": ["bread"]}}))
        unknown = error_text(await client.call_tool("reset_world", {"variant": {"remove": ["unicorn"]}}))
        assert "unicorn" in unknown
        assert (await call(client, "get_world_state"))["robot_room"]  # the server survived all of it


async def test_attempts_are_counted_per_session_and_capped(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend, max_attempts=2)) as client:
        assert (await call(client, "validate_bt", bt=PICK_BREAD))["attempt"] == 1
        second = await call(client, "send_to_robot", bt={"root": {}}, execute=False)
        assert second["validation"]["attempt"] == 2 and second["validation"]["max_attempts"] == 2
        refused = error_text(await client.call_tool("validate_bt", {"bt": PICK_BREAD}))
        assert "attempt limit reached" in refused and "2" in refused
        assert "attempt limit" in error_text(await client.call_tool("send_to_robot", {"bt": PICK_BREAD}))
        # a client that names its session (sessionless HTTP) gets its own count
        other = await client.call_tool("validate_bt", {"bt": PICK_BREAD}, meta={"graft/session": "operator-2"})
        assert structured(other)["attempt"] == 1
        # a reset starts a new episode for this session
        await call(client, "reset_world")
        assert (await call(client, "validate_bt", bt=PICK_BREAD))["attempt"] == 1
    async with Client(create_server(backend=backend, max_attempts=2)) as fresh:
        assert (await call(fresh, "validate_bt", bt=PICK_BREAD))["attempt"] == 1


async def test_a_legacy_handshake_client_is_one_session(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend), mode="legacy") as client:
        assert client.protocol_version != "2026-07-28"
        assert (await call(client, "validate_bt", bt=PICK_BREAD))["attempt"] == 1
        assert (await call(client, "validate_bt", bt=PICK_BREAD))["attempt"] == 2
        tree_id = await validated_id(client, PICK_BREAD)
        messages: list[str] = []

        async def progress(value: float, total: float | None, message: str | None) -> None:
            messages.append(message or "")

        result = structured(await client.call_tool("execute_bt", {"tree_id": tree_id}, progress_callback=progress))
        assert result["status"] == "SUCCESS" and messages


# --- execution --------------------------------------------------------------------------------


async def test_execute_refuses_an_id_this_server_never_issued(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        text = error_text(await client.call_tool("execute_bt", {"tree_id": "70b722eeaca0468a"}))
        assert "unknown tree_id" in text and "validate_bt" in text
    async with Client(create_server(backend=backend)) as first:
        issued = await validated_id(first, PICK_BREAD)
    async with Client(create_server(backend=backend)) as second:  # another server lifetime: stale
        assert "unknown tree_id" in error_text(await second.call_tool("execute_bt", {"tree_id": issued}))


async def test_a_detect_gated_pick_runs_and_streams_one_progress_per_tick(backend: PyRoboSimBackend) -> None:
    log = ProgressLog()
    async with progress_client(create_server(backend=backend), log) as client:
        tree_id = await validated_id(client, PICK_BREAD)
        result = structured(await client.call_tool("execute_bt", {"tree_id": tree_id}, progress_callback=log.callback))
        assert result["status"] == "SUCCESS", result["message"]
        assert result["tree_id"] == tree_id and result["ticks"] >= 1
        assert result["world_before"]["held_category"] is None
        assert result["world_after"]["held_category"] == "bread"
        assert result["statuses"] == {"root": "SUCCESS", "root/0": "SUCCESS", "root/1": "SUCCESS", "root/2": "SUCCESS"}

        assert log.ticks, "no progress notifications"
        values = [tick.value for tick in log.ticks]
        assert values == sorted(values) and len(set(values)) == len(values)
        assert log.words == [tick.message for tick in log.ticks], "the SDK's callback gets the same words"
        assert all(re.fullmatch(r".+: (RUNNING|SUCCESS), \d/4 nodes done", words) for words in log.words), log.words
        assert log.words[-1] == "sequence 'pick bread at pantry': SUCCESS, 4/4 nodes done", log.words
        first, last = log.snapshots[0], log.snapshots[-1]
        assert first["full"] is True and set(first["statuses"]) == {"root", "root/0", "root/1", "root/2"}
        assert first["execution_id"] == result["execution_id"] and first["tree_id"] == tree_id
        assert last["tick"] == result["ticks"] and last["statuses"].get("root") == "SUCCESS"

        status = await call(client, "get_execution_status")
        assert status["running"] is False and status["last_result"]["status"] == "SUCCESS"


async def test_blackboard_outputs_are_streamed_and_reported(backend: PyRoboSimBackend) -> None:
    log = ProgressLog()
    async with progress_client(create_server(backend=backend), log) as client:
        bt = tree(seq(act("navigate", target_location="pantry"),
                      act("detect", object="bread", outputs={"detected_categories": "seen"}),
                      cond("seen", "contains", "bread"), act("pick", object="bread")))
        verdict = await call(client, "send_to_robot", bt=bt)
        assert verdict["executed"] and verdict["execution"]["status"] == "SUCCESS"
        assert verdict["execution"]["blackboard"]["seen"] == ["bread"]
        tree_id = verdict["validation"]["tree_id"]
        await call(client, "reset_world")
        await client.call_tool("execute_bt", {"tree_id": tree_id}, progress_callback=log.callback)
        seen: dict[str, Any] = {}
        for snapshot in log.snapshots:
            seen.update(snapshot["blackboard"])
        assert seen["seen"] == ["bread"]


async def test_send_to_robot_validates_then_executes_only_a_valid_tree(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        dry = await call(client, "send_to_robot", bt=PICK_BREAD, execute=False)
        assert dry["validation"]["valid"] and dry["executed"] is False and dry["execution"] is None
        assert (await call(client, "get_world_state"))["held_category"] is None

        bad = await call(client, "send_to_robot", bt=tree(act("navigate", target_location="moon")))
        assert not bad["validation"]["valid"] and bad["executed"] is False
        assert bad["validation"]["errors"][0]["code"] == "unknown_vocabulary"

        sent = await call(client, "send_to_robot", bt=json.dumps(PICK_BREAD))
        assert sent["executed"] and sent["execution"]["status"] == "SUCCESS"
        assert sent["execution"]["world_after"]["held_category"] == "bread"
        assert sent["validation"]["attempt"] == 3


async def test_a_variant_changes_the_world_and_a_fallback_still_ends_in_dining(backend: PyRoboSimBackend) -> None:
    search = sel(seq(act("navigate", target_location="pantry"), act("detect", object="bread"), act("pick", object="bread")),
                 seq(act("navigate", target_location="fridge"), act("detect", object="bread"), act("pick", object="bread")),
                 name="search for bread")
    async with Client(create_server(backend=backend)) as client:
        reset = await call(client, "reset_world", variant={"remove": ["bread"]})
        assert reset["variant"]["remove"] == ["bread"]
        assert not any(o["category"] == "bread" for o in reset["world"]["objects"].values())

        plain = await call(client, "send_to_robot", bt=tree(seq(search, act("navigate", target_location="dining"))))
        assert plain["execution"]["status"] == "FAILURE"
        assert plain["execution"]["world_after"]["held_category"] is None

        await call(client, "reset_world", variant={"remove": ["bread"]})
        fallback = tree(sel(seq(search, act("navigate", target_location="dining")), act("navigate", target_location="dining")))
        ran = await call(client, "send_to_robot", bt=fallback)
        assert ran["execution"]["status"] == "SUCCESS"
        assert ran["execution"]["world_after"]["robot_room"] == "dining"
        assert ran["execution"]["world_after"]["held_category"] is None
        assert ran["execution"]["statuses"]["root/1"] == "SUCCESS"  # the search failed, the fallback ran
        assert ran["execution"]["world_after"]["robot_location"] != "fridge"

        world = await call(client, "reset_world")
        assert any(o["category"] == "bread" for o in world["world"]["objects"].values())


async def test_one_execution_at_a_time_and_cancel_stops_the_robot(slow_backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=slow_backend)) as client:
        tree_id = await validated_id(client, FAR_AND_BACK)
        results: list[dict[str, Any]] = []
        async with anyio.create_task_group() as tg:
            async def run() -> None:
                results.append(structured(await client.call_tool("execute_bt", {"tree_id": tree_id})))

            tg.start_soon(run)
            status = await wait_running(client)
            assert status["tree_id"] == tree_id and status["statuses"]["root"] == "RUNNING"
            busy = error_text(await client.call_tool("execute_bt", {"tree_id": tree_id}))
            assert "busy" in busy and status["execution_id"] in busy
            assert "busy" in error_text(await client.call_tool("send_to_robot", {"bt": PICK_BREAD}))
            assert "busy" in error_text(await client.call_tool("reset_world", {}))
            moved = (await call(client, "get_world_state"))["robot_pose"]

            cancelled = await call(client, "cancel_execution")
            assert cancelled["cancelled"] is True and cancelled["result"]["status"] == "CANCELLED"
        assert results[0]["status"] == "CANCELLED" and results[0]["execution_id"] == status["execution_id"]
        assert results[0]["world_after"]["robot_pose"] != results[0]["world_before"]["robot_pose"] or moved
        assert robot_at_rest(slow_backend)
        after = await call(client, "get_execution_status")
        assert after["running"] is False and after["last_result"]["status"] == "CANCELLED"


async def test_cancel_with_nothing_running_says_so(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        answer = await call(client, "cancel_execution")
        assert answer["cancelled"] is False and "nothing running" in answer["message"]
        status = await call(client, "get_execution_status")
        assert status["running"] is False and status["last_result"] is None


async def test_cancelling_the_request_halts_the_tree(slow_backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=slow_backend)) as client:
        tree_id = await validated_id(client, FAR_AND_BACK)
        ticks = anyio.Event()

        async def on_progress(value: float, total: float | None, message: str | None) -> None:
            if value >= 3:
                ticks.set()

        with anyio.move_on_after(20):
            async with anyio.create_task_group() as tg:
                tg.start_soon(lambda: client.call_tool("execute_bt", {"tree_id": tree_id}, progress_callback=on_progress))
                await ticks.wait()
                tg.cancel_scope.cancel()  # the client gives up on the request
        status = await call(client, "get_execution_status")
        assert status["running"] is False and status["last_result"]["status"] == "CANCELLED"
        assert "cancelled or disconnected" in status["last_result"]["message"]
        assert robot_at_rest(slow_backend)


async def test_a_client_that_disconnects_mid_execution_leaves_the_robot_stopped(slow_backend: PyRoboSimBackend) -> None:
    server = create_server(backend=slow_backend)  # the backend outlives the client: nothing shuts it down
    started = anyio.Event()

    async def on_progress(value: float, total: float | None, message: str | None) -> None:
        started.set()

    with anyio.fail_after(20):
        async with Client(server) as client:
            tree_id = await validated_id(client, FAR_AND_BACK)
            async with anyio.create_task_group() as tg:
                tg.start_soon(lambda: client.call_tool("execute_bt", {"tree_id": tree_id}, progress_callback=on_progress))
                await started.wait()
                await anyio.sleep(0.2)
                tg.cancel_scope.cancel()
    assert robot_at_rest(slow_backend), "the robot kept driving after its client left"


# --- rootstocks ---------------------------------------------------------------------------------


async def test_instantiate_rootstock_fills_the_slots_and_the_tree_validates(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        filled = await call(client, "instantiate_rootstock", name="search_pick_selector",
                            slots={"object": "bread", "candidates": ["pantry", "fridge"], "open_first": True})
        assert filled["ok"] and filled["tree"]["root"]["type"] == "selector"
        assert (await call(client, "validate_bt", bt=filled["tree"]))["valid"]

        wrong = await call(client, "instantiate_rootstock", name="detect_pick", slots={"object": "bread", "src_loc": "moon"})
        assert wrong["ok"] is False and wrong["problems"][0]["code"] == "unknown_vocabulary"
        missing = await call(client, "instantiate_rootstock", name="no_such_rootstock", slots={})
        assert missing["ok"] is False


async def test_hidden_rootstocks_b1(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend, rootstocks=False)) as client:
        answer = await call(client, "get_rootstocks")
        assert answer["rootstocks"] == [] and answer["hidden"] is True
        assert "--no-rootstocks" in answer["note"] and "B1" in answer["note"]
        refused = error_text(await client.call_tool("instantiate_rootstock", {"name": "detect_pick", "slots": {}}))
        assert "hidden" in refused
        resource = json.loads((await client.read_resource("graft://contract/rootstocks")).contents[0].text)
        assert resource["rootstocks"] == []
        assert (await call(client, "validate_bt", bt=PICK_BREAD))["valid"]  # trees still work


async def test_get_world_state_reports_the_robot_and_objects(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        world = await call(client, "get_world_state")
        assert world["robot_room"] == "dining" and world["held_object"] is None
        assert world["objects"]["bread0"]["location"] == "pantry_storage"


async def test_get_world_geometry_outlines_rooms_and_locations(backend: PyRoboSimBackend) -> None:
    async with Client(create_server(backend=backend)) as client:
        geometry = await call(client, "get_world_geometry")
    assert {room["name"] for room in geometry["rooms"]} == {"dining", "kitchen", "office", "trash", "closet"}
    assert "pantry" in {location["name"] for location in geometry["locations"]}
    xmin, ymin, xmax, ymax = geometry["bounds"]
    assert xmin < -3.5 and xmax > 3.5 and ymin < -2.5 and ymax > 2.5


async def test_the_server_opens_and_shuts_down_its_own_backend() -> None:
    before = {t.ident for t in threading.enumerate()}
    async with Client(create_server()) as client:
        assert (await call(client, "get_world_state"))["robot_room"] == "dining"
        assert (await call(client, "send_to_robot", bt=PICK_BREAD))["execution"]["status"] == "SUCCESS"
    # AnyIO's idle worker threads belong to the event loop (they stop when it closes)
    left = [t for t in threading.enumerate() if t.ident not in before and not t.daemon
            and not t.name.startswith("AnyIO worker")]
    assert not left, left
