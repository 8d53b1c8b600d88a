"""One warm MCP session to the robot: connect once, fetch the contract once, reconnect on drop.

By default the console spawns ``graft serve`` over stdio (the embedded robot); it can also reach
a robot on the network over streamable HTTP with a bearer token. Either way this module is the
console's only door to the robot.

The MCP client's transports are anyio task groups, which must be entered and left by the same
task. A Textual app calls the robot from many workers, so one *owner task* holds the connection
open and every caller just sends requests through it; closing or reconnecting is the owner's job.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import time
import uuid
from collections.abc import Awaitable, Callable
from dataclasses import dataclass
from typing import Any, TextIO

import anyio
import httpx2
from mcp import Client
from mcp.client.stdio import StdioServerParameters, stdio_client
from mcp.client.streamable_http import streamable_http_client
from mcp.shared.exceptions import MCPError
from mcp_types import ProgressNotification

from console.backoff import Backoff
from console.contract_view import ContractView
from console.events import Connected, ContractFetched, Disconnected, EventSink, Reconnected, Refused, ignore
from console.prespawn import EarlyServer, adopting
from console.target import RobotTarget, server_env_extra

#: Contract tools and what each contributes to the ContractView.
#: The request ``_meta`` key naming the client's session to the robot (the server's protocol):
#: over sessionless HTTP each request stands alone, and without it every graft client would be one
#: "anonymous" session sharing attempt limits, tree ids and resets.
SESSION_META_KEY = "graft/session"

CONTRACT_TOOLS = ("get_skill_library", "get_bt_operators", "get_rootstocks", "get_world_vocabulary")
#: Calls that are safe to repeat after a reconnect (they change nothing on the robot).
IDEMPOTENT_TOOLS = frozenset(CONTRACT_TOOLS) | {"validate_bt", "get_world_state", "get_execution_status",
                                                "instantiate_rootstock"}

#: The progress ``_meta`` key under which the robot puts an execution tick's structured snapshot
#: (the server's protocol): {execution_id, tree_id, tick, elapsed_ms, full, statuses, blackboard}.
SNAPSHOT_META_KEY = "graft/execution"


@dataclass(frozen=True, slots=True)
class Progress:
    """One progress notification of a call: the robot's line in plain words, and the tick's
    structured snapshot when the call runs a tree (None for a notification without one)."""

    value: float
    message: str | None = None
    snapshot: dict[str, Any] | None = None


ProgressCallback = Callable[[Progress], Awaitable[None]]


class RobotError(RuntimeError):
    """The robot answered a tool call with an error (busy, unknown tree id, refused, ...)."""


class ConnectionLost(RobotError):
    """The connection to the robot server dropped and could not be restored."""


class ConnectionRefused(ConnectionLost):
    """The robot server answered, and refused this client (HTTP 401/403/404): trying again with the
    same token and URL cannot help, so the session stops trying. The message says what to check."""

    def __init__(self, message: str, status: int) -> None:
        super().__init__(message)
        self.status = status


#: The one wording of a refused token, shared by the console and ``graft run --url``.
TOKEN_REFUSED = "the robot server refused the token (401): check GRAFT_TOKEN / --token-file"
TOKEN_MISSING = "the robot server wants a token and none was sent (401): check GRAFT_TOKEN / --token-file"


def refusal_message(status: int, url: str | None, token_sent: bool) -> str:
    """What an HTTP refusal means for the operator, in one line."""
    if status == 401:
        return TOKEN_REFUSED if token_sent else TOKEN_MISSING
    if status in (403, 421):
        return (f"the robot server refused the request ({status}): it does not accept the host name in {url}; "
                "use the address it listens on (graft serve --host / --allowed-host)")
    return f"the robot server answered {status} at {url}: is that its MCP endpoint (…/mcp)?"


class RobotSession:
    """A warm session. Use ``async with RobotSession(target) as robot:`` or start()/close()."""

    def __init__(self, target: RobotTarget | None = None, on_event: EventSink | None = None,
                 connect_timeout_s: float = 30.0, errlog: TextIO | None = None,
                 reconnect_backoff: Backoff | None = None, early: EarlyServer | None = None) -> None:
        self.target = target or RobotTarget()
        #: The target's server, already started (``console/prespawn.py``): the first connection
        #: takes it instead of spawning one; stopped at close if it was never taken.
        self._early = early
        #: The waits between reconnect tries while the server is down (restarted by a connection
        #: that holds): from 0.5 s, doubling, at most 10 s, jittered.
        self.reconnect_backoff = reconnect_backoff or Backoff(first_s=0.5, max_s=10.0)
        #: Where a spawned server's stderr goes (a file for the console, so its logging cannot
        #: write over the screen); None: this process's stderr.
        self.errlog = errlog
        self.on_event = on_event or ignore
        self.connect_timeout_s = connect_timeout_s
        #: This client's session id, sent with every call (kept across reconnects: a dropped
        #: connection does not start a new episode or a fresh attempt count).
        self.session_id = f"graft-{uuid.uuid4().hex}"
        self.contract: ContractView | None = None
        self.tools: list[Any] = []
        self.instructions: str | None = None
        self.connected = False
        self._client: Client | None = None
        self._owner: asyncio.Task[None] | None = None
        self._ready: asyncio.Event = asyncio.Event()
        self._stop: asyncio.Event = asyncio.Event()
        self._drop: asyncio.Event = asyncio.Event()
        self._failure: BaseException | None = None
        #: Set when the server refused this client (bad token, wrong host or path): no more retries.
        self.refused: ConnectionRefused | None = None
        self._http_status: int | None = None
        self._reconnect_lock = asyncio.Lock()
        #: Progress token -> the callback of the call that asked for it (see _call_once).
        self._progress: dict[str, ProgressCallback] = {}

    # --- lifecycle -----------------------------------------------------------------------

    async def __aenter__(self) -> RobotSession:
        await self.start()
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.close()

    async def start(self) -> ContractView:
        """Connect and fetch the contract (once; it is cached for the session's life)."""
        self._owner = asyncio.create_task(self._own_connection(), name="graft-robot-session")
        await self._wait_ready()
        if self.contract is None:
            self.contract = await self.fetch_contract()
        return self.contract

    async def close(self) -> None:
        """Leave the session and stop the spawned server (if any)."""
        self._stop.set()
        if self._early is not None:  # never connected: the server started for it must not linger
            self._early.discard()
            self._early = None
        if self._owner is not None:
            try:
                await asyncio.wait_for(self._owner, timeout=10)
            except (asyncio.TimeoutError, Exception):  # noqa: BLE001 - closing must not raise
                self._owner.cancel()
        self.connected = False

    async def _wait_ready(self) -> None:
        ready = asyncio.create_task(self._ready.wait())
        done, _ = await asyncio.wait({ready, self._owner}, timeout=self.connect_timeout_s,
                                     return_when=asyncio.FIRST_COMPLETED)
        if ready not in done:
            ready.cancel()
            if self.refused is not None:
                raise self.refused
            failure = self._failure or (self._owner.exception() if self._owner and self._owner.done() else None)
            raise ConnectionLost(f"could not connect to the robot server ({self.target.describe()}): "
                                 f"{_describe(failure) if failure else 'timed out'}")

    def _make_client(self) -> Client:
        if self.target.transport == "http":
            if not self.target.url:
                raise ValueError("an http robot target needs a url")
            headers = {"Authorization": f"Bearer {self.target.token}"} if self.target.token else {}
            http = httpx2.AsyncClient(headers=headers, timeout=httpx2.Timeout(30.0, read=300.0),
                                      event_hooks={"response": [self._seen_response]})
            return Client(streamable_http_client(self.target.url, http_client=http), cache=None,
                          message_handler=self._on_message)
        command = self.target.server_command()
        params = StdioServerParameters(command=command[0], args=command[1:],
                                       env=server_env_extra())
        if self.errlog is not None:
            return Client(stdio_client(params, errlog=self.errlog), cache=None, message_handler=self._on_message)
        return Client(params, cache=None, message_handler=self._on_message)

    async def _on_message(self, message: Any) -> None:
        """A notification from the robot: a progress notification goes to the call that asked for
        it, with the snapshot from its ``_meta`` (the SDK's progress callback sees only the words)."""
        if not isinstance(message, ProgressNotification):
            return
        params = message.params
        callback = self._progress.get(str(params.progress_token))
        if callback is None:
            return
        snapshot = (params.meta or {}).get(SNAPSHOT_META_KEY)
        await callback(Progress(value=params.progress, message=params.message,
                                snapshot=snapshot if isinstance(snapshot, dict) else None))

    async def _seen_response(self, response: Any) -> None:
        """Every HTTP response: the MCP client turns a refusal into a bare "error response", so
        the status is noted here (401 is a token problem, not a server that is down)."""
        if response.status_code in (401, 403, 404, 421) and self._client is None:
            self._http_status = response.status_code

    async def _own_connection(self) -> None:
        """Hold the connection open; on a drop, connect again until asked to stop."""
        attempt = 0
        while not self._stop.is_set():
            early, self._early = self._early, None  # only the first connection may take it
            try:
                with adopting(early):
                    async with self._make_client() as client:
                        self._client = client
                        self.instructions = client.instructions
                        self.tools = (await client.list_tools()).tools
                        self.connected = True
                        self._drop.clear()
                        connected = Connected if attempt == 0 else Reconnected
                        self.on_event(connected(target=self.target.describe(), attempt=attempt))
                        self._ready.set()
                        self.reconnect_backoff.reset()
                        attempt += 1
                        await _first_of(self._stop.wait(), self._drop.wait())
            except Exception as exc:  # noqa: BLE001 - a failed connection is reported, then retried
                self._failure = exc
                status, self._http_status = self._http_status, None
                if status is not None:  # refused: the same request will be refused again
                    self.refused = ConnectionRefused(
                        refusal_message(status, self.target.url, bool(self.target.token)), status)
                    if attempt:  # a reconnect refused; a first connection is reported by start()
                        self.on_event(Refused(target=self.target.describe(), status=status,
                                              message=str(self.refused)))
                    return
                if not self._ready.is_set() and attempt == 0:
                    return  # the first connection failed: start() reports it
            finally:
                was_connected, self.connected, self._client = self.connected, False, None
                if was_connected and not self._stop.is_set():
                    self.on_event(Disconnected(target=self.target.describe()))
            if not self._stop.is_set():
                self._ready.clear()
                await self._pause(self.reconnect_backoff.next_wait())  # do not hammer a server that is down

    async def _pause(self, seconds: float) -> None:
        """Wait before the next connection try; close() ends the wait at once."""
        with contextlib.suppress(TimeoutError):
            await asyncio.wait_for(self._stop.wait(), timeout=seconds)

    async def reconnect(self) -> None:
        """Drop the current connection and wait for the owner task to make a fresh one."""
        async with self._reconnect_lock:
            if self.connected:
                self._mark_dropped()
            await self._wait_ready()

    def _mark_dropped(self) -> None:
        self._ready.clear()
        self._client = None
        self._drop.set()

    async def start_scenario(self) -> dict[str, Any] | None:
        """Start the target's scenario on an HTTP robot: reset its world with it (a spawned server
        starts with it already). Returns the reset's report, or None when there was nothing to do."""
        if self.target.transport != "http" or not self.target.scenario:
            return None
        return await self.call("reset_world", {"variant": {"scenario": self.target.scenario}})

    # --- calls ---------------------------------------------------------------------------

    async def call(self, tool: str, arguments: dict[str, Any] | None = None,
                   progress: ProgressCallback | None = None, timeout_s: float | None = None) -> dict[str, Any]:
        """Call a robot tool and return its structured result; raise RobotError on a tool error.

        A call that fails because the connection dropped is retried once after reconnecting if
        it is idempotent (contract, validate, state); anything that moves the robot is not.
        """
        try:
            return await self._call_once(tool, arguments, progress, timeout_s)
        except ConnectionLost:
            if tool not in IDEMPOTENT_TOOLS or self._stop.is_set():
                raise
            await self.reconnect()
            return await self._call_once(tool, arguments, progress, timeout_s)

    async def _call_once(self, tool: str, arguments: dict[str, Any] | None, progress: ProgressCallback | None,
                         timeout_s: float | None) -> dict[str, Any]:
        if self._client is None:
            if self._stop.is_set():
                raise ConnectionLost("the robot session is closed")
            await self._wait_ready()
        client = self._client
        assert client is not None
        meta: dict[str, Any] = {SESSION_META_KEY: self.session_id}
        if progress is not None:
            # This call's own progress token, so its notifications (with their _meta) reach it
            # through _on_message; the SDK would mint one only for a callback of words.
            token = meta["progressToken"] = f"graft-progress-{uuid.uuid4().hex}"
            self._progress[token] = progress
        try:
            result = await client.call_tool(tool, arguments or {}, read_timeout_seconds=timeout_s, meta=meta)
        except (anyio.ClosedResourceError, anyio.BrokenResourceError, anyio.EndOfStream, ConnectionError,
                httpx2.TransportError) as exc:
            self._mark_dropped()
            raise ConnectionLost(f"lost the connection to the robot during {tool}: {_describe(exc)}") from exc
        except MCPError as exc:
            if _is_connection_error(exc):
                self._mark_dropped()
                raise ConnectionLost(f"lost the connection to the robot during {tool}: {exc}") from exc
            raise RobotError(f"{tool}: {exc}") from exc
        finally:
            if progress is not None:
                self._progress.pop(meta["progressToken"], None)
        text = " ".join(getattr(block, "text", "") for block in result.content).strip()
        if result.is_error:
            raise RobotError(text or f"{tool} failed")
        if isinstance(result.structured_content, dict):
            return result.structured_content
        try:
            parsed = json.loads(text) if text else {}
        except json.JSONDecodeError:
            parsed = {"text": text}
        return parsed if isinstance(parsed, dict) else {"result": parsed}

    async def fetch_contract(self) -> ContractView:
        """The four contract tools, once; the result is what every synthesizer reads."""
        started = time.perf_counter()
        skills, operators, rootstocks, vocabulary = [await self.call(tool) for tool in CONTRACT_TOOLS]
        view = contract_view_from(skills, operators, rootstocks, vocabulary)
        self.on_event(ContractFetched(robot=view.robot, skills=sorted(view.skills), operators=sorted(view.operators),
                                      rootstocks=sorted(view.rootstocks),
                                      ms=round((time.perf_counter() - started) * 1000, 2)))
        return view


def contract_view_from(skills: dict[str, Any], operators: dict[str, Any], rootstocks: dict[str, Any],
                       vocabulary: dict[str, Any]) -> ContractView:
    """Assemble the four contract tool results into one view (each tool wraps its payload)."""
    return ContractView(
        robot=str(skills.get("robot") or vocabulary.get("robot") or ""),
        format=str(operators.get("format") or skills.get("format") or "json"),
        skills=_payload(skills, "skills"),
        operators=_payload(operators, "operators"),
        rootstocks=_payload(rootstocks, "rootstocks") or {},
        vocabulary={**_payload(vocabulary, "vocabulary"), **({"aliases": vocabulary["aliases"]} if "aliases" in vocabulary else {})},
    )


def _payload(result: dict[str, Any], key: str) -> Any:
    """A tool's payload: under its own key, or the whole result; a list of named items -> dict."""
    value = result.get(key, result)
    if isinstance(value, list):
        return {item["name"]: item for item in value if isinstance(item, dict) and "name" in item}
    return value


async def _first_of(*awaitables: Awaitable[Any]) -> None:
    tasks = [asyncio.ensure_future(a) for a in awaitables]
    try:
        await asyncio.wait(tasks, return_when=asyncio.FIRST_COMPLETED)
    finally:
        for task in tasks:
            task.cancel()


def _is_connection_error(exc: MCPError) -> bool:
    text = str(exc).lower()
    return any(word in text for word in ("connection closed", "closed resource", "broken", "terminated"))


def _describe(exc: BaseException) -> str:
    if isinstance(exc, BaseExceptionGroup):
        return "; ".join(_describe(e) for e in exc.exceptions)
    return f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__
