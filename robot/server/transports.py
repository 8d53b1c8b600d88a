"""Running the server: stdio (what the console spawns) and streamable HTTP (a robot on the network).

Both exit cleanly: stdio when stdin closes or on SIGINT/SIGTERM, HTTP on SIGINT/SIGTERM. Either
way the lifespan's cleanup runs — the running execution is cancelled and the backend shut down —
before the process ends.
"""

from __future__ import annotations

import logging
import os
import signal
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import anyio
from mcp.server.mcpserver import MCPServer
from mcp.server.transport_security import TransportSecuritySettings

from robot.server.admission import KEEP_ALIVE_S, Admission, admitting_protocol, peer_of
from robot.server.auth import BearerTokenMiddleware, is_loopback
from robot.server.disconnects import CancelOnDisconnect

log = logging.getLogger("graft.server")

LOOPBACK_HOSTS = ["127.0.0.1:*", "localhost:*", "[::1]:*"]
LOOPBACK_ORIGINS = ["http://127.0.0.1:*", "http://localhost:*", "http://[::1]:*"]
WILDCARD_HOSTS = ("0.0.0.0", "::", "")


def run_stdio(server: MCPServer[Any], closed: threading.Event | None = None) -> str:
    """Serve over stdin/stdout until stdin closes or a signal arrives; returns why it stopped.

    ``closed`` is the event the server's ``on_closed`` sets. After a signal the SDK's stdin reader
    (a blocking read in a worker thread) cannot be cancelled while the client keeps the pipe
    open, so once the robot is shut down a watchdog ends the process instead of waiting for EOF.
    """
    reason = "stdin closed"

    async def main() -> None:
        nonlocal reason
        async with anyio.create_task_group() as tg:
            async def watch_signals() -> None:
                nonlocal reason
                with anyio.open_signal_receiver(signal.SIGINT, signal.SIGTERM) as signals:
                    async for signum in signals:
                        reason = f"signal {signal.Signals(signum).name}"
                        log.info("graft serve: %s, shutting down", reason)
                        tg.cancel_scope.cancel()
                        if closed is not None:
                            threading.Thread(target=_exit_when_closed, args=(closed, reason), daemon=True,
                                             name="graft-exit-watchdog").start()
                        return

            tg.start_soon(watch_signals)
            await server.run_stdio_async()
            tg.cancel_scope.cancel()

    try:
        anyio.run(main)
    except BaseException as exc:  # noqa: BLE001 - re-raised unless it is only the client's dead pipe
        if not _only_client_gone(exc):
            raise
        # The client died (e.g. SIGKILL) and a write to its stdout pipe failed; the lifespan has
        # already halted the execution and shut the robot down, so this is an ordinary exit.
        reason = "the client went away: its pipe closed"
    return reason


def _only_client_gone(exc: BaseException) -> bool:
    """True for a broken/reset pipe, or an exception group holding nothing else."""
    if isinstance(exc, BrokenPipeError | ConnectionResetError):
        return True
    if isinstance(exc, BaseExceptionGroup):
        return all(_only_client_gone(inner) for inner in exc.exceptions)
    return False


def _exit_when_closed(closed: threading.Event, reason: str, grace_s: float = 0.5) -> None:
    if not closed.wait(30.0):
        log.error("graft serve: the robot did not shut down within 30 s of %s", reason)
    time.sleep(grace_s)  # a normal exit (stdin closed as well) wins this race
    log.info("graft serve: exiting (%s)", reason)
    logging.shutdown()
    os._exit(0 if closed.is_set() else 1)


def transport_security(host: str, allowed_hosts: list[str] | None = None) -> TransportSecuritySettings:
    """DNS-rebinding protection: Host (and Origin) must name this server, else 421 (403).

    Always on for loopback binds (the SDK's default). A specific non-loopback address is allowed
    as itself; a wildcard bind (0.0.0.0) accepts only the names given with ``--allow-host``, or —
    without any — turns the check off and relies on the bearer token alone (logged).
    """
    hosts = list(LOOPBACK_HOSTS)
    origins = list(LOOPBACK_ORIGINS)
    extra = list(allowed_hosts or [])
    if not is_loopback(host) and host not in WILDCARD_HOSTS:
        extra.append(host)
    for name in extra:
        bracketed = f"[{name}]" if ":" in name and not name.startswith("[") else name
        hosts += [bracketed, f"{bracketed}:*"]
        origins += [f"http://{bracketed}:*", f"https://{bracketed}:*", f"http://{bracketed}", f"https://{bracketed}"]
    if host in WILDCARD_HOSTS and not allowed_hosts:
        log.warning("listening on all interfaces without --allow-host: the Host header is not checked; "
                    "the bearer token is the only protection")
        return TransportSecuritySettings(enable_dns_rebinding_protection=False)
    return TransportSecuritySettings(enable_dns_rebinding_protection=True, allowed_hosts=hosts, allowed_origins=origins)


def matches(value: str, patterns: list[str]) -> bool:
    """``value`` is one of ``patterns`` exactly, where ``name:*`` stands for the name followed by a
    numeric port and nothing else. (The SDK matches ``name:*`` by prefix, so
    ``localhost:8765.evil.com`` passed its check.)"""
    for pattern in patterns:
        if value == pattern:
            return True
        if pattern.endswith(":*") and value.startswith(pattern[:-1]):
            port = value[len(pattern) - 1:]
            if 0 < len(port) <= 5 and port.isascii() and port.isdigit():
                return True
    return False


class ExactHostCheck:
    """ASGI middleware: DNS-rebinding protection with exact matching: 421 for a Host, 403 for an
    Origin that does not name this server (the SDK's own, looser check still runs after it)."""

    def __init__(self, app: Any, security: TransportSecuritySettings) -> None:
        self.app = app
        self.security = security

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        if scope["type"] == "http" and self.security.enable_dns_rebinding_protection:
            headers = {name: value.decode("latin-1") for name, value in scope.get("headers", ())}
            refusal = None
            if not matches(headers.get(b"host", ""), self.security.allowed_hosts):
                refusal = (421, b"Invalid Host header")
            elif b"origin" in headers and not matches(headers[b"origin"], self.security.allowed_origins):
                refusal = (403, b"Invalid Origin header")
            if refusal is not None:
                log.info("refused %s %s: %s", scope.get("method"), scope.get("path"), refusal[1].decode())
                await send({"type": "http.response.start", "status": refusal[0],
                            "headers": [(b"content-type", b"text/plain"), (b"content-length", str(len(refusal[1])).encode())]})
                await send({"type": "http.response.body", "body": refusal[1]})
                return
        await self.app(scope, receive, send)


def http_app(server: MCPServer[Any], token: str, host: str = "127.0.0.1",
             allowed_hosts: list[str] | None = None, path: str = "/mcp", admission: Admission | None = None) -> Any:
    """The streamable-HTTP ASGI app behind the bearer-token check (its lifespan opens the robot);
    a request that passes the check proves its connection to ``admission``."""
    security = transport_security(host, allowed_hosts)
    app = server.streamable_http_app(streamable_http_path=path, host=host, transport_security=security)
    proven = (lambda scope: admission.proven(peer_of(scope))) if admission is not None else None
    return BearerTokenMiddleware(ExactHostCheck(CancelOnDisconnect(app), security), token, on_authorized=proven)


def run_http(server: MCPServer[Any], token: str, host: str = "127.0.0.1", port: int = 8765,
             allowed_hosts: list[str] | None = None, log_level: str = "info") -> str:
    """Serve streamable HTTP at http://host:port/mcp until SIGINT/SIGTERM; returns why it stopped."""
    import uvicorn

    admission = Admission()
    app = http_app(server, token, host, allowed_hosts, admission=admission)
    config = uvicorn.Config(app, host=host, port=port, log_level=log_level.lower(), lifespan="on",
                            timeout_graceful_shutdown=3, log_config=None, server_header=False,
                            http=admitting_protocol(admission), timeout_keep_alive=KEEP_ALIVE_S)
    uv = uvicorn.Server(config)
    with _signals_absorbed() as received:
        uv.run()
    if uv.started is False and not received:
        raise OSError(f"could not listen on {host}:{port} (see the log above)")
    return f"signal {received[-1]}" if received else "stopped"


@contextmanager
def _signals_absorbed() -> Iterator[list[str]]:
    """uvicorn re-raises the signal that stopped it once it has shut down (so the default
    handler would kill the process with it); record it instead, so the process exits with 0."""
    received: list[str] = []
    if threading.current_thread() is not threading.main_thread():
        yield received
        return

    def note(signum: int, _frame: Any) -> None:
        received.append(signal.Signals(signum).name)

    previous = {sig: signal.signal(sig, note) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield received
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
