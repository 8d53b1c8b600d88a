"""Bearer-token protection for the streamable-HTTP transport.

One static token, read from ``GRAFT_TOKEN`` or a file, guards every HTTP request: a request
without ``Authorization: Bearer <token>`` or with a different token gets 401 before it reaches
MCP. Tokens are compared in constant time and never logged or echoed.
"""

from __future__ import annotations

import hmac
import ipaddress
import json
import logging
import os
from collections.abc import Callable
from pathlib import Path

from starlette.types import ASGIApp, Receive, Scope, Send

log = logging.getLogger("graft.server.auth")

TOKEN_ENV = "GRAFT_TOKEN"
MIN_TOKEN_LENGTH = 16


class TokenError(ValueError):
    """No usable token (missing, unreadable, empty or too short)."""


def load_token(token_file: str | Path | None = None, environ: dict[str, str] | None = None) -> str | None:
    """The bearer token: from ``token_file`` if given, else ``$GRAFT_TOKEN``; None if neither is set."""
    env = os.environ if environ is None else environ
    if token_file is not None:
        try:
            token = Path(token_file).read_text(encoding="utf-8").strip()
        except OSError as exc:
            raise TokenError(f"cannot read the token file {token_file}: {exc.strerror or exc}") from None
        source = f"token file {token_file}"
    else:
        token = env.get(TOKEN_ENV, "").strip()
        if not token:
            return None
        source = f"${TOKEN_ENV}"
    if not token:
        raise TokenError(f"the {source} is empty")
    if len(token) < MIN_TOKEN_LENGTH:
        raise TokenError(f"the token in the {source} is shorter than {MIN_TOKEN_LENGTH} characters")
    if any(ch.isspace() for ch in token) or not token.isprintable():
        raise TokenError(f"the token in the {source} contains whitespace or control characters")
    return token


def is_loopback(host: str) -> bool:
    """True for addresses only this machine can reach (127.0.0.0/8, ::1, localhost)."""
    if host.lower() in ("localhost", "localhost.localdomain"):
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


class BearerTokenMiddleware:
    """ASGI middleware: 401 unless the request carries ``Authorization: Bearer <token>``."""

    def __init__(self, app: ASGIApp, token: str, realm: str = "graft",
                 on_authorized: Callable[[Scope], None] | None = None) -> None:
        self.app = app
        self._token = token.encode("utf-8")
        self._realm = realm
        self._on_authorized = on_authorized

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":  # lifespan (and websocket, which MCP does not use) pass through
            await self.app(scope, receive, send)
            return
        if self._authorized(scope):
            if self._on_authorized is not None:
                self._on_authorized(scope)
            await self.app(scope, receive, send)
            return
        log.info("refused %s %s from %s: missing or wrong bearer token", scope.get("method"), scope.get("path"),
                 (scope.get("client") or ("?",))[0])
        await self._refuse(send)

    def _authorized(self, scope: Scope) -> bool:
        supplied = b""
        for name, value in scope.get("headers", ()):
            if name == b"authorization":
                scheme, _, credentials = value.partition(b" ")
                if scheme.lower() == b"bearer":
                    supplied = credentials.strip()
                break
        # compare_digest on the full values: constant time in the supplied token's content
        return bool(supplied) and hmac.compare_digest(supplied, self._token)

    async def _refuse(self, send: Send) -> None:
        body = json.dumps({"error": "invalid_token",
                           "error_description": "this robot requires Authorization: Bearer <token>"}).encode()
        await send({"type": "http.response.start", "status": 401, "headers": [
            (b"content-type", b"application/json"),
            (b"content-length", str(len(body)).encode()),
            (b"www-authenticate", f'Bearer realm="{self._realm}", error="invalid_token"'.encode()),
        ]})
        await send({"type": "http.response.body", "body": body})
