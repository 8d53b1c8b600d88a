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
import math
import os
import stat
from collections import Counter
from collections.abc import Callable
from pathlib import Path

from starlette.types import ASGIApp, Receive, Scope, Send

log = logging.getLogger("graft.server.auth")

TOKEN_ENV = "GRAFT_TOKEN"
MIN_TOKEN_LENGTH = 16
#: Bits a token must carry by its own character statistics (length × Shannon entropy per
#: character): ``secrets.token_urlsafe(32)`` carries about 210, 16 random hex digits about 54
#: (under 36 for 1 in 18,000 of them); sixteen identical characters carry 0, ``abab…`` 16 and
#: a token that repeats a short unit no more than the unit, whatever their length.
MIN_TOKEN_BITS = 36.0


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
    if token_bits(token) < MIN_TOKEN_BITS:
        raise TokenError(f"the token in the {source} is too predictable (repeated or few distinct characters); "
                         "make one with: python3 -c 'import secrets; print(secrets.token_urlsafe(32))'")
    if token_file is not None:
        _warn_if_readable_by_others(Path(token_file))
    return token


def token_bits(token: str) -> float:
    """An estimate of a token's entropy from its own characters: length × Shannon entropy of
    their frequencies, over one period of a token that repeats itself (``abcd`` for
    ``abcdabcd…``: repeating adds no secret). It cannot prove a token random, only catch the
    plainly guessable."""
    unit = token[:_period(token)]
    counts = Counter(unit)
    return -sum(n * math.log2(n / len(unit)) for n in counts.values())


def _period(text: str) -> int:
    """The shortest p with text[i] == text[i + p] throughout (len(text) when it does not repeat)."""
    return next((p for p in range(1, len(text) // 2 + 1) if text[p:] == text[:-p]), len(text))


def _warn_if_readable_by_others(path: Path) -> None:
    try:
        mode = path.stat().st_mode
    except OSError:
        return
    if mode & (stat.S_IRWXG | stat.S_IRWXO):
        log.warning("the token file %s can be read by other users (mode %03o); restrict it with: chmod 600 %s",
                    path, stat.S_IMODE(mode), path)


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
