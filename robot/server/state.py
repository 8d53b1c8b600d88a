"""The server's state for one lifespan: contract, backend, gate, issued trees, sessions, execution.

Everything a tool needs hangs off :class:`ServerState`, which the MCP lifespan yields; nothing is a
module global, so several servers (tests, benchmarks) can live in one process.

Executions run in a worker thread (the runtime's ``Execution.run`` blocks); the thread hands each
tick's snapshot to the event loop through an anyio memory stream, and the request handler turns
them into MCP progress notifications. When the handler is cancelled — the client cancelled the
request, disconnected, or the server is shutting down — the execution is cancelled and the handler
waits (shielded) until the robot has stopped before the cancellation goes on.
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import re
import threading
import time
import uuid
import weakref
from collections import OrderedDict
from collections.abc import Awaitable, Callable
from dataclasses import dataclass, field
from typing import Any

import anyio
import anyio.from_thread
import anyio.lowlevel
from mcp.server.mcpserver.exceptions import ToolError

from robot.backends.base import RobotBackend
from robot.contract import Contract
from robot.gate import Gate
from robot.ir import Tree
from robot.runtime import Execution, ExecutionResult, Snapshot
from robot.server.models import ExecutionReport, ExecutionStatusReport
from robot.server.progress import TickWords
from robot.world import WorldVocabulary

log = logging.getLogger("graft.server")

ProgressSink = Callable[[float, str, dict[str, Any]], Awaitable[None]]
"""``await sink(progress, message, snapshot)``: where an execution's ticks go (MCP progress: the
message in plain words, the snapshot as JSON data; robot/server/progress.py)."""

#: Meta key a client may set on every request to name its session on a sessionless transport.
SESSION_META_KEY = "graft/session"
#: Sessions without a transport identity share this one (2026-07-28 single-exchange HTTP).
ANONYMOUS_SESSION = "anonymous"
_SAFE_NAME = re.compile(r"[A-Za-z0-9_.:@-]{1,64}")

HALT_WAIT_S = 10.0
"""How long a cancelled request waits for the robot to stop before giving up on it."""


def strict_json(value: Any) -> str:
    """JSON text every reader accepts: a NaN or infinity a skill wrote to the blackboard becomes
    null instead of the bare ``NaN`` token Python would write (strict parsers refuse it)."""
    try:
        return json.dumps(value, default=str, ensure_ascii=False, allow_nan=False)
    except ValueError:
        return json.dumps(_finite(value), default=str, ensure_ascii=False, allow_nan=False)


def _finite(value: Any) -> Any:
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {key: _finite(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [_finite(item) for item in value]
    return value


@dataclass(frozen=True)
class ServerSettings:
    """How this server was started (``graft serve`` options)."""

    robot: str = "pyrobosim"
    world: str | None = None
    rootstocks: bool = True
    max_attempts: int | None = None
    realtime: bool = False
    scenario: str | None = None
    """The scenario every reset starts (``--scenario``); None: the backend's default episode."""
    tick_hz: float = 20.0
    default_timeout_s: float = 120.0
    max_timeout_s: float = 3600.0
    max_trees: int = 512
    """How many validated trees of one session stay executable; its oldest id expires first."""
    share_trees: bool = False
    """True: a tree_id validated by one session may be executed by another (one registry for the
    server, ``--share-trees``). False (the default): a tree_id is known only to its session, so
    neither another client's validations nor its guesses reach this client's trees."""


class TreeRegistry:
    """Trees the gate validated, by tree_id: the only trees this server will execute.

    Bounded by count and by (estimated) memory: a tree of the contract's largest size (20k nodes)
    costs ~15 MB in memory, so a count bound alone let one client hold gigabytes. Past either
    bound the least recently used trees expire; the newest always stays."""

    NODE_BYTES = 1024
    """Memory of one validated node, an upper estimate: ~710 B measured with short names, plus
    room for names and parameters up to the contract's string limit."""
    MAX_BYTES = 64 * 1024 * 1024
    """Default memory bound of one registry (~64k nodes; the count bound is reached first with
    trees of ordinary size)."""

    def __init__(self, limit: int, max_bytes: int | None = None) -> None:
        self.limit = limit
        self.max_bytes = self.MAX_BYTES if max_bytes is None else max_bytes
        self._trees: OrderedDict[str, Tree] = OrderedDict()
        self._sizes: dict[str, int] = {}
        self.bytes = 0
        """Estimated memory of the trees held."""
        self.issued = 0

    def add(self, tree_id: str, tree: Tree) -> None:
        size = self.NODE_BYTES * sum(1 for _ in tree.walk())
        self.bytes += size - self._sizes.get(tree_id, 0)
        self._sizes[tree_id] = size
        self._trees[tree_id] = tree
        self._trees.move_to_end(tree_id)
        self.issued += 1
        while len(self._trees) > 1 and (len(self._trees) > self.limit or self.bytes > self.max_bytes):
            expired, _ = self._trees.popitem(last=False)
            self.bytes -= self._sizes.pop(expired)

    def get(self, tree_id: str) -> Tree | None:
        tree = self._trees.get(tree_id)
        if tree is not None:
            self._trees.move_to_end(tree_id)
        return tree

    def __len__(self) -> int:
        return len(self._trees)


@dataclass
class Session:
    """Per-client bookkeeping: how many trees this client has submitted in its episode, and the
    trees it may execute."""

    key: str
    trees: TreeRegistry
    attempts: int = 0


class Sessions:
    """Client sessions, identified from the MCP request.

    MCP has two eras. A 2025 (handshake) connection — stdio, the in-memory transport, a stateful
    streamable-HTTP session — is one client for its whole life. A 2026-07-28 client sends
    self-contained requests; over stdio they still share one stream, but over HTTP each request
    stands alone. The identity is, in order: the HTTP ``Mcp-Session-Id``; the stream the request
    arrived on; a ``graft/session`` string in the request's ``_meta``; else one shared anonymous
    session (with the in-memory client that is still one per client: each enters its own lifespan).
    """

    def __init__(self, limit: int = 4096, trees_per_session: int = 512) -> None:
        self.limit = limit
        self.trees_per_session = trees_per_session
        self._sessions: OrderedDict[str, Session] = OrderedDict()
        self._stream_ids: weakref.WeakKeyDictionary[Any, str] = weakref.WeakKeyDictionary()

    def key_for(self, request_context: Any) -> str:
        # ServerSession has no public accessor for its Connection in mcp 2.3; read it defensively.
        connection = getattr(getattr(request_context, "session", None), "_connection", None)
        session_id = getattr(connection, "session_id", None)
        if session_id:
            return f"http:{session_id}"
        meta = getattr(request_context, "meta", None) or {}
        named = meta.get(SESSION_META_KEY) if isinstance(meta, dict) else None
        if isinstance(named, str) and named:
            if not _SAFE_NAME.fullmatch(named):  # keep client text out of logs: use a digest
                named = hashlib.sha256(named.encode("utf-8", errors="replace")).hexdigest()[:16]
            return f"meta:{named}"
        if connection is not None and getattr(connection, "has_standalone_channel", False):
            return self._stream_key(connection.outbound)
        return ANONYMOUS_SESSION

    def _stream_key(self, stream: Any) -> str:
        try:
            key = self._stream_ids.get(stream)
            if key is None:
                key = self._stream_ids[stream] = f"stream:{uuid.uuid4().hex[:12]}"
            return key
        except TypeError:  # not weak-referenceable
            return f"stream:{id(stream):x}"

    def get(self, key: str) -> Session:
        session = self._sessions.get(key)
        if session is None:
            session = self._sessions[key] = Session(key, TreeRegistry(self.trees_per_session))
            while len(self._sessions) > self.limit:
                self._sessions.popitem(last=False)
        else:
            self._sessions.move_to_end(key)
        return session


@dataclass
class RunningExecution:
    """One execution and the thread that runs it."""

    execution: Execution
    tree_id: str
    session: str
    started: float = field(default_factory=time.perf_counter)
    done: threading.Event = field(default_factory=threading.Event)
    result: ExecutionResult | None = None
    blackboard: dict[str, Any] = field(default_factory=dict)
    cancel_reason: str = ""

    @property
    def id(self) -> str:
        return self.execution.id

    def cancel(self, reason: str) -> None:
        if not self.done.is_set():
            self.cancel_reason = self.cancel_reason or reason
            self.execution.cancel()

    async def wait(self, timeout: float | None = None) -> bool:
        """Wait (in a worker thread, so the event loop stays free) until the execution has ended."""
        if self.done.is_set():
            return True
        return await anyio.to_thread.run_sync(self.done.wait, timeout, abandon_on_cancel=True)

    def report(self) -> ExecutionReport:
        result = self.result
        assert result is not None
        last = self.execution.last_snapshot
        message = result.message
        if result.status == "CANCELLED" and self.cancel_reason:
            message = f"{message} ({self.cancel_reason})"
        return ExecutionReport(
            execution_id=self.id, tree_id=result.tree_id, status=result.status, message=message,
            ticks=result.ticks, runtime_ms=result.runtime_ms,
            statuses=dict(last.statuses) if last is not None else {},
            blackboard=dict(self.blackboard), world_before=result.world_before, world_after=result.world_after)


@dataclass
class ServerState:
    """What the lifespan yields: one robot, its contract and gate, and what has been issued."""

    settings: ServerSettings
    contract: Contract
    backend: RobotBackend
    vocabulary: WorldVocabulary
    gate: Gate
    owns_backend: bool = True
    shared_trees: TreeRegistry = field(init=False)
    """The one registry of a server started with ``share_trees``."""
    sessions: Sessions = field(init=False)
    current: RunningExecution | None = None
    last: RunningExecution | None = None
    robot_lock: anyio.Lock = field(default_factory=anyio.Lock)
    cache: dict[str, Any] = field(default_factory=dict)
    """Contract tool results, built once (the contract does not change while serving)."""

    def __post_init__(self) -> None:
        self.shared_trees = TreeRegistry(self.settings.max_trees)
        self.sessions = Sessions(trees_per_session=self.settings.max_trees)

    def registry(self, session_key: str) -> TreeRegistry:
        """Where this session's validated trees are kept (and looked up)."""
        return self.shared_trees if self.settings.share_trees else self.sessions.get(session_key).trees

    # --- attempts ------------------------------------------------------------------------

    def count_attempt(self, session_key: str) -> int:
        """Count one submission for this session; refuse it when the cap is reached."""
        session = self.sessions.get(session_key)
        cap = self.settings.max_attempts
        if cap is not None and session.attempts >= cap:
            raise ToolError(
                f"attempt limit reached: this session already submitted {session.attempts} of the "
                f"{cap} trees it may; the robot refuses further submissions (reset_world starts a "
                "new episode with a fresh count)")
        session.attempts += 1
        return session.attempts

    # --- execution -----------------------------------------------------------------------

    def busy_message(self) -> str | None:
        running = self.current
        if running is not None and not running.done.is_set():
            return (f"busy: execution {running.id} (tree {running.tree_id}) is running at tick "
                    f"{running.execution.tick}; wait for it or call cancel_execution first")
        if self.robot_lock.locked():
            return "busy: the robot is in use (a world reset or an execution is finishing); try again in a moment"
        return None

    async def execute(self, tree_id: str, timeout_s: float | None, session_key: str,
                      progress: ProgressSink | None) -> ExecutionReport:
        """Run the validated tree ``tree_id`` to its end, streaming one progress message per tick."""
        tree = self.registry(session_key).get(tree_id)
        if tree is None:
            whose = "this server" if self.settings.share_trees else "this session"
            raise ToolError(
                f"unknown tree_id {tree_id[:64]!r}: {whose} never validated it (or it expired "
                f"after {self.settings.max_trees} newer trees); submit the tree with validate_bt first "
                "and execute the tree_id it returns")
        timeout = self.settings.default_timeout_s if timeout_s is None else timeout_s
        self.claim_robot()  # no await between the busy check and the claim: one execution at a time
        try:
            execution = Execution(tree, self.backend, tree_id, tick_hz=self.settings.tick_hz,
                                  timeout_s=timeout, keep_trace=False)
            run = RunningExecution(execution, tree_id, session_key)
            self.current = run
            log.info("execution %s started: tree %s, session %s, timeout %g s", run.id, tree_id, session_key, timeout)
            try:
                await self._drive(run, progress)
            finally:
                self.last = run
            assert run.result is not None
            report = run.report()
            log.info("execution %s ended %s after %d ticks in %.0f ms: %s", run.id, report.status,
                     report.ticks, report.runtime_ms, report.message)
            return report
        finally:
            self.robot_lock.release()

    def claim_robot(self) -> None:
        """Take the robot for an execution or a reset, or refuse at once with a busy error."""
        busy = self.busy_message()
        if busy:
            raise ToolError(busy)
        try:
            self.robot_lock.acquire_nowait()
        except anyio.WouldBlock:
            raise ToolError("busy: the robot is in use; try again in a moment") from None

    async def _drive(self, run: RunningExecution, progress: ProgressSink | None) -> None:
        send, receive = anyio.create_memory_object_stream[Snapshot](math.inf)
        token = anyio.lowlevel.current_token()

        def to_loop(fn: Callable[..., Any], *args: Any) -> None:
            try:
                anyio.from_thread.run_sync(fn, *args, token=token)
            except Exception:  # noqa: BLE001 - the loop or the stream is gone; the run goes on to its end
                pass

        def on_tick(snapshot: Snapshot) -> None:
            run.blackboard.update(snapshot.blackboard)
            to_loop(send.send_nowait, snapshot)

        def body() -> None:
            result: ExecutionResult | None = None
            try:
                result = run.execution.run(on_tick)
            finally:
                run.result = result or ExecutionResult(tree_id=run.tree_id, status="ERROR",
                                                       message="the execution thread failed")
                run.done.set()
                to_loop(send.close)

        thread = threading.Thread(target=body, name=f"graft-{run.id}", daemon=True)
        try:
            thread.start()
            await self._stream(run, receive, progress)
            await run.wait()
        except BaseException:
            # Cancelled (client cancel, disconnect, shutdown) or the client's stream broke: stop
            # the robot before letting the cancellation through, so nothing keeps driving.
            run.cancel("the request ended before the tree did: client cancelled or disconnected, "
                       "or the server is stopping")
            with anyio.CancelScope(shield=True):
                stopped = await run.wait(HALT_WAIT_S)
            if stopped and run.result is not None:
                log.warning("execution %s halted, ended %s after %d ticks: %s", run.id, run.result.status,
                            run.result.ticks, run.cancel_reason)
            else:
                log.error("execution %s did not stop within %g s of its cancel", run.id, HALT_WAIT_S)
            raise
        finally:
            receive.close()

    async def _stream(self, run: RunningExecution, receive: Any, progress: ProgressSink | None) -> None:
        """Forward snapshots as progress; snapshots that queued up while sending are merged."""
        sent: dict[str, str] = {}
        last_progress = 0.0
        words = TickWords(run.execution.tree) if progress is not None else None
        async with receive:
            async for snapshot in receive:
                blackboard = dict(snapshot.blackboard)
                while True:  # coalesce a backlog into one notification
                    try:
                        newer = receive.receive_nowait()
                    except (anyio.WouldBlock, anyio.EndOfStream, anyio.ClosedResourceError):
                        break
                    blackboard.update(newer.blackboard)
                    snapshot = newer
                if progress is None or words is None:
                    continue
                changed = {k: v for k, v in snapshot.statuses.items() if sent.get(k) != v}
                payload = {"execution_id": run.id, "tree_id": run.tree_id, "tick": snapshot.tick,
                           "elapsed_ms": snapshot.elapsed_ms, "full": not sent,
                           "statuses": changed, "blackboard": blackboard}
                sent.update(changed)
                value = float(snapshot.tick)
                if value <= last_progress:  # the halt snapshot after a cancel/timeout repeats the tick
                    value = last_progress + 0.5
                last_progress = value
                await progress(value, words.line(sent), json.loads(strict_json(payload)))

    async def cancel_current(self, reason: str, by: str | None = None) -> RunningExecution | None:
        """Cancel the running execution (if any) and wait until the robot has stopped.

        Any session may cancel any run: stopping the robot is an emergency stop, and the operator
        who sees it go wrong may be on another client. A cancel by another session than the one
        that started the run is logged with both, so it is never anonymous."""
        run = self.current
        if run is None or run.done.is_set():
            return None
        if by is not None and by != run.session:
            log.warning("execution %s of session %s is cancelled by session %s", run.id, run.session, by)
        run.cancel(reason)
        with anyio.CancelScope(shield=True):
            await run.wait(HALT_WAIT_S)
        return run

    def status(self) -> ExecutionStatusReport:
        run = self.current
        if run is not None and not run.done.is_set():
            snapshot = run.execution.last_snapshot
            return ExecutionStatusReport(
                running=True, execution_id=run.id, tree_id=run.tree_id, tick=run.execution.tick,
                elapsed_ms=round((time.perf_counter() - run.started) * 1000, 3),
                statuses=dict(snapshot.statuses) if snapshot is not None else {},
                message=f"execution {run.id} is running")
        last = self.last if self.last is not None and self.last.result is not None else None
        if last is None and run is not None and run.result is not None:
            last = run
        if last is None:
            return ExecutionStatusReport(running=False, message="nothing has been executed yet")
        report = last.report()
        return ExecutionStatusReport(running=False, execution_id=last.id, tree_id=last.tree_id, tick=report.ticks,
                                     elapsed_ms=report.runtime_ms, statuses=report.statuses, last_result=report,
                                     message=f"nothing running; the last execution ({last.id}) ended {report.status}")
