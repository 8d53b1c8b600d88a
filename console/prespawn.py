"""Start the spawned robot server before the client's heavy imports, and hand it to the MCP SDK.

The robot server takes over a second to import its simulator and load its world; the client side
(the MCP SDK, the agent, the console) takes most of a second to import. Done one after the other
they add up, so ``graft run`` and the console start the server first (:func:`spawn_early`, which
imports nothing heavy) and import the rest while it boots.

The SDK's stdio transport spawns the process itself; its spawn step
(``mcp.client.stdio._create_platform_compatible_process``) is the one place it can take one that
is already running. :func:`install_adoption` wraps that step, once: when the calling task has an
:class:`EarlyServer` waiting (a context variable, set by :func:`adopting`) that was started with
exactly the command, environment, working directory and stderr the SDK is about to use, the SDK
gets that process; otherwise (a reconnect, another session, a different command) it spawns as it
always does. Everything after the spawn (the pipe tasks, the shutdown sequence: close stdin,
wait, SIGTERM the process group, SIGKILL) stays the SDK's own. Should a later SDK drop that step,
the waiting server is stopped and the SDK spawns a fresh one: slower, never wrong
(``tests/test_prespawn.py`` fails loudly in that case).
"""

from __future__ import annotations

import asyncio
import contextlib
import contextvars
import os
import signal
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any, TextIO

import anyio
import anyio.abc
import anyio.lowlevel

from console.target import RobotTarget, spawn_env

#: The early server the current task may hand to the SDK's next spawn (see :func:`adopting`).
_WAITING: contextvars.ContextVar[EarlyServer | None] = contextvars.ContextVar("graft_early_server", default=None)
#: Seconds a server that was never adopted gets to leave after SIGTERM before SIGKILL.
DISCARD_GRACE_S = 2.0


class EarlyServer:
    """A robot server started before the MCP client exists, waiting to be adopted once."""

    def __init__(self, command: list[str], env: dict[str, str], errlog: TextIO | None) -> None:
        self.command = command
        self.env = env
        self.errlog = errlog
        self.adopted = False
        self.popen = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                      stderr=errlog if errlog is not None else sys.stderr, env=env,
                                      start_new_session=True)  # its own process group, as the SDK spawns

    def fits(self, command: str, args: list[str], env: dict[str, str] | None, errlog: TextIO,
             cwd: str | Path | None) -> bool:
        """Whether the SDK is about to spawn exactly this server (so adopting it changes nothing)."""
        wanted_errlog = self.errlog if self.errlog is not None else sys.stderr
        return (not self.adopted and self.popen.poll() is None and [command, *args] == self.command
                and env == self.env and errlog is wanted_errlog and cwd is None)

    async def adopt(self) -> anyio.abc.Process:
        """This server as the SDK's process: its pipes joined to the running event loop."""
        self.adopted = True
        return await _PopenProcess.connect(self.popen)

    def discard(self) -> None:
        """Stop the server if nobody adopted it (the run ended before connecting, or the SDK
        could not take it): SIGTERM its process group, SIGKILL after a grace period."""
        if self.adopted or self.popen.poll() is not None:
            return
        for stream in (self.popen.stdin, self.popen.stdout):
            if stream is not None:
                with contextlib.suppress(OSError):
                    stream.close()
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(self.popen.pid, signal.SIGTERM)
        try:
            self.popen.wait(timeout=DISCARD_GRACE_S)
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.killpg(self.popen.pid, signal.SIGKILL)
            self.popen.wait()


def spawn_early(target: RobotTarget, errlog: TextIO | None = None) -> EarlyServer | None:
    """Start the target's server now if it is one to spawn (stdio); None for an HTTP robot or
    when it cannot be started here (the session then spawns it, and reports why it cannot)."""
    if target.transport != "stdio":
        return None
    try:
        return EarlyServer(target.server_command(), spawn_env(), errlog)
    except (OSError, ValueError):
        return None


@contextlib.contextmanager
def adopting(early: EarlyServer | None) -> Iterator[None]:
    """Within this block the SDK's next spawn in this task may take ``early`` (see the module);
    after it, an ``early`` that was not taken is stopped."""
    if early is None:
        yield
        return
    token = _WAITING.set(early if install_adoption() else None)
    try:
        yield
    finally:
        _WAITING.reset(token)
        early.discard()  # not taken (a different command, an SDK without the step): not left running


def install_adoption() -> bool:
    """Wrap the SDK's spawn step once; False when this SDK has no such step (see the module)."""
    from mcp.client import stdio

    original = getattr(stdio, "_create_platform_compatible_process", None)
    if original is None:
        return False
    if getattr(original, "graft_adopts", False):
        return True

    async def create(command: str, args: list[str], env: dict[str, str] | None = None,
                     errlog: TextIO = sys.stderr, cwd: str | Path | None = None) -> Any:
        early = _WAITING.get()
        if early is not None and early.fits(command, args, env, errlog, cwd):
            return await early.adopt()
        return await original(command, args, env, errlog, cwd)

    create.graft_adopts = True  # type: ignore[attr-defined]
    stdio._create_platform_compatible_process = create
    return True


# --- a Popen as an anyio process -----------------------------------------------------------------


class _PipeReceive(anyio.abc.ByteReceiveStream):
    """The server's stdout, read through the event loop (as anyio's own process streams do)."""

    def __init__(self, reader: asyncio.StreamReader, transport: asyncio.BaseTransport) -> None:
        self._reader = reader
        self._transport = transport
        self._closed = False

    async def receive(self, max_bytes: int = 65536) -> bytes:
        if self._closed:
            raise anyio.ClosedResourceError
        data = await self._reader.read(max_bytes)
        if not data:
            raise anyio.EndOfStream
        return data

    async def aclose(self) -> None:
        self._closed = True
        self._transport.close()
        await anyio.lowlevel.checkpoint()


class _PipeSend(anyio.abc.ByteSendStream):
    """The server's stdin, written through the event loop."""

    def __init__(self, writer: asyncio.StreamWriter) -> None:
        self._writer = writer

    async def send(self, item: bytes) -> None:
        self._writer.write(item)
        await self._writer.drain()

    async def aclose(self) -> None:
        self._writer.close()
        await anyio.lowlevel.checkpoint()


class _PopenProcess(anyio.abc.Process):
    """What the SDK's stdio transport needs of a process (pipes, pid, returncode, signals), for a
    process started with :class:`subprocess.Popen` before there was an event loop."""

    def __init__(self, popen: subprocess.Popen[bytes], stdin: _PipeSend, stdout: _PipeReceive) -> None:
        self._popen = popen
        self._stdin = stdin
        self._stdout = stdout

    @classmethod
    async def connect(cls, popen: subprocess.Popen[bytes]) -> _PopenProcess:
        assert popen.stdin is not None and popen.stdout is not None
        loop = asyncio.get_running_loop()
        reader = asyncio.StreamReader(loop=loop)
        read_transport, _ = await loop.connect_read_pipe(lambda: asyncio.StreamReaderProtocol(reader, loop=loop),
                                                         popen.stdout)
        write_transport, write_protocol = await loop.connect_write_pipe(
            lambda: asyncio.streams.FlowControlMixin(loop=loop), popen.stdin)
        writer = asyncio.StreamWriter(write_transport, write_protocol, None, loop)
        return cls(popen, _PipeSend(writer), _PipeReceive(reader, read_transport))

    async def aclose(self) -> None:
        await self._stdin.aclose()
        await self._stdout.aclose()
        await self.wait()

    async def wait(self) -> int:
        while (code := self._popen.poll()) is None:
            await anyio.sleep(0.01)
        return code

    def terminate(self) -> None:
        self._popen.terminate()

    def kill(self) -> None:
        self._popen.kill()

    def send_signal(self, sig: signal.Signals) -> None:
        self._popen.send_signal(sig)

    @property
    def pid(self) -> int:
        return self._popen.pid

    @property
    def returncode(self) -> int | None:
        return self._popen.poll()

    @property
    def stdin(self) -> anyio.abc.ByteSendStream:
        return self._stdin

    @property
    def stdout(self) -> anyio.abc.ByteReceiveStream:
        return self._stdout

    @property
    def stderr(self) -> None:
        return None
