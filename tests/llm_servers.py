"""Scripted model services on 127.0.0.1 that speak the real wire formats.

LLM services cannot be reached from the test machine, so the agent backends are tested with
their real SDK clients against these: an Anthropic Messages API (``POST /v1/messages``) and an
Ollama server (``POST /api/chat``, ``GET /api/tags``). Each is *scripted*: it answers with the
responses it was given, in order, and *records* every request, so a test can assert what the SDK
sent (the tools offered, the tool results fed back). Requests that the real service would reject
(a tool_use without its tool_result, a missing model) are rejected the same way.

A script entry is a response body (dict), a ``(status, body)`` pair, a :class:`Raw` reply (any
bytes, any headers: an HTML page, invalid UTF-8, a ``retry-after``), a misbehaving connection
(:class:`Hang`, :class:`Trickle`, :class:`Reset`), or a callable that receives the request JSON and
returns any of these. ``repeat`` keeps answering with the last entry once the script is spent.
"""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
import socket
import struct
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from itertools import count
from typing import Any

Body = dict[str, Any]


@dataclass(frozen=True)
class Raw:
    """A reply sent byte for byte: ``body`` as it is, with ``headers`` (e.g. ``retry-after``)."""

    status: int = 200
    body: bytes = b""
    content_type: str = "application/json"
    headers: dict[str, str] = field(default_factory=dict)

    @classmethod
    def json(cls, status: int, body: Any, **headers: str) -> Raw:
        return cls(status, json.dumps(body).encode(), headers={k.replace("_", "-"): v for k, v in headers.items()})


@dataclass(frozen=True)
class Hang:
    """Read the request, then say nothing for ``seconds`` (a server that never answers)."""

    seconds: float = 60.0


@dataclass(frozen=True)
class Trickle:
    """Send ``reply`` one byte every ``interval`` seconds (every read succeeds; the whole never ends)."""

    reply: Raw
    interval: float = 1.0


@dataclass(frozen=True)
class Reset:
    """Close the connection with a TCP reset instead of answering (a proxy or a server that died)."""


Reply = Body | tuple[int, Body] | Raw | Hang | Trickle | Reset
ScriptEntry = Reply | Callable[[Body], Reply]


@dataclass
class Recorded:
    """One request the SDK made."""

    method: str
    path: str
    headers: dict[str, str]
    json: Any


@dataclass
class ScriptedServer:
    """A tiny HTTP server in a thread. Use as a context manager; ``url`` is its base URL."""

    script: list[ScriptEntry] = field(default_factory=list)
    requests: list[Recorded] = field(default_factory=list)
    repeat: bool = False

    def __post_init__(self) -> None:
        self._lock = threading.Lock()
        self.stopping = threading.Event()
        self._httpd: ThreadingHTTPServer | None = None
        self._thread: threading.Thread | None = None

    # --- lifecycle ----------------------------------------------------------------------

    def __enter__(self) -> ScriptedServer:
        server = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, *args: Any) -> None:  # quiet
                pass

            def _handle(self) -> None:
                length = int(self.headers.get("Content-Length") or 0)
                raw = self.rfile.read(length) if length else b""
                try:
                    body = json.loads(raw) if raw else None
                except json.JSONDecodeError:
                    body = raw.decode("utf-8", "replace")
                recorded = Recorded(self.command, self.path.split("?")[0],
                                    {k.lower(): v for k, v in self.headers.items()}, body)
                with server._lock:
                    server.requests.append(recorded)
                self._answer(server.route(recorded))

            def _answer(self, reply: Any) -> None:
                if isinstance(reply, Hang):
                    server.stopping.wait(reply.seconds)
                    self.close_connection = True
                    return
                if isinstance(reply, Reset):
                    self.connection.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))
                    self.close_connection = True
                    return
                trickle = reply.interval if isinstance(reply, Trickle) else None
                raw = reply.reply if isinstance(reply, Trickle) else reply
                if not isinstance(raw, Raw):
                    status, body = raw
                    raw = Raw(status, json.dumps(body).encode())
                self.send_response(raw.status)
                self.send_header("Content-Type", raw.content_type)
                self.send_header("Content-Length", str(len(raw.body)))
                for key, value in {**server.extra_headers(), **raw.headers}.items():
                    self.send_header(key, value)
                self.end_headers()
                if trickle is None:
                    self.wfile.write(raw.body)
                    return
                for i in range(len(raw.body)):
                    if server.stopping.wait(trickle):
                        self.close_connection = True
                        return
                    try:
                        self.wfile.write(raw.body[i:i + 1])
                        self.wfile.flush()
                    except OSError:  # the client gave up waiting, as it should
                        self.close_connection = True
                        return

            do_GET = do_POST = do_DELETE = do_HEAD = _handle

        self._httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self._httpd.daemon_threads = True
        self._thread = threading.Thread(target=self._httpd.serve_forever, name=type(self).__name__, daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stopping.set()  # a hanging or trickling answer gives up, so shutdown does not wait for it
        if self._httpd is not None:
            self._httpd.shutdown()
            self._httpd.server_close()
        if self._thread is not None:
            self._thread.join(timeout=5)

    @property
    def url(self) -> str:
        assert self._httpd is not None, "start the server first (with ...)"
        host, port = self._httpd.server_address[:2]
        return f"http://{host}:{port}"

    # --- scripting ----------------------------------------------------------------------

    def route(self, request: Recorded) -> Any:
        raise NotImplementedError

    def extra_headers(self) -> dict[str, str]:
        return {}

    def next_reply(self, request: Body) -> Any:
        with self._lock:
            if not self.script:
                return None
            entry = self.script[0] if self.repeat and len(self.script) == 1 else self.script.pop(0)
        reply = entry(request) if callable(entry) else entry
        return (200, reply) if isinstance(reply, dict) else reply

    def bodies(self, path: str) -> list[Body]:
        """The JSON bodies of the requests to ``path``, in order."""
        return [r.json for r in self.requests if r.path == path]


# --- Anthropic Messages API ------------------------------------------------------------------


_ids = count(1)


def text(value: str) -> Body:
    return {"type": "text", "text": value}


def tool_use(name: str, input: Body | None = None, id: str | None = None) -> Body:
    return {"type": "tool_use", "id": id or f"toolu_{next(_ids):024d}", "name": name, "input": input or {}}


def message(*content: Body, stop_reason: str | None = None, input_tokens: int = 100, output_tokens: int = 20,
            model: str = "claude-sonnet-4-6") -> Body:
    """A complete Messages API response (the non-streaming ``Message`` object)."""
    if stop_reason is None:
        stop_reason = "tool_use" if any(block["type"] == "tool_use" for block in content) else "end_turn"
    return {"id": f"msg_{next(_ids):024d}", "type": "message", "role": "assistant", "model": model,
            "content": list(content), "stop_reason": stop_reason, "stop_sequence": None,
            "usage": {"input_tokens": input_tokens, "output_tokens": output_tokens,
                      "cache_creation_input_tokens": 0, "cache_read_input_tokens": 0, "service_tier": "standard"}}


def api_error(status: int, kind: str, msg: str) -> tuple[int, Body]:
    return status, {"type": "error", "error": {"type": kind, "message": msg}}


class AnthropicServer(ScriptedServer):
    """``POST /v1/messages``: checks the request as the API would, answers from the script.

    ``api_key``: the key the server accepts, as x-api-key or a bearer token (401 otherwise).
    """

    def __init__(self, script: list[ScriptEntry], api_key: str = "sk-ant-test", repeat: bool = False) -> None:
        super().__init__(script=list(script), repeat=repeat)
        self.api_key = api_key

    def extra_headers(self) -> dict[str, str]:
        return {"request-id": f"req_{next(_ids):024d}", "anthropic-organization-id": "test"}

    def route(self, request: Recorded) -> Any:
        if request.method != "POST" or request.path != "/v1/messages":
            return api_error(404, "not_found_error", f"{request.method} {request.path} not found")
        if self.key_of(request) != self.api_key:
            return api_error(401, "authentication_error", "invalid x-api-key")
        if "anthropic-version" not in request.headers:
            return api_error(400, "invalid_request_error", "anthropic-version header is required")
        problem = check_messages_request(request.json)
        if problem:
            return api_error(400, "invalid_request_error", problem)
        reply = self.next_reply(request.json)
        if reply is None:
            return api_error(400, "invalid_request_error", "scripted server: the script is exhausted")
        return reply

    @property
    def calls(self) -> list[Body]:
        return self.bodies("/v1/messages")

    @staticmethod
    def key_of(request: Recorded) -> str | None:
        """The API key sent: ``x-api-key``, or ``Authorization: Bearer`` (what newer SDKs send)."""
        auth = request.headers.get("authorization", "")
        return request.headers.get("x-api-key") or (auth[7:] if auth.lower().startswith("bearer ") else None)


def check_messages_request(body: Any) -> str | None:
    """The structural rules the Messages API enforces, or None when the request is well formed."""
    if not isinstance(body, dict):
        return "body must be a JSON object"
    for key in ("model", "max_tokens", "messages"):
        if key not in body:
            return f"{key}: Field required"
    for tool in body.get("tools") or []:
        name = tool.get("name", "")
        if not name or len(name) > 64 or not all(c.isalnum() or c in "_-" for c in name):
            return f"tools: bad name {name!r}"
        schema = tool.get("input_schema")
        if not isinstance(schema, dict) or schema.get("type") != "object":
            return f"tools.{name}.input_schema: type must be 'object'"
    messages = body["messages"]
    if not messages or messages[0].get("role") != "user":
        return "messages: the first message must use the user role"
    pending: set[str] = set()
    for i, msg in enumerate(messages):
        role = msg.get("role")
        if i and role == messages[i - 1].get("role"):
            return f"messages.{i}: roles must alternate between user and assistant"
        blocks = msg["content"] if isinstance(msg.get("content"), list) else [{"type": "text", "text": msg.get("content")}]
        if role == "user":
            answered = {b.get("tool_use_id") for b in blocks if b.get("type") == "tool_result"}
            if pending - answered:
                return (f"messages.{i}: tool_use ids were found without tool_result blocks immediately after: "
                        f"{', '.join(sorted(pending - answered))}")
            if answered - pending:
                return f"messages.{i}: unexpected tool_use_id in tool_result blocks: {', '.join(sorted(answered - pending))}"
            pending = set()
        else:
            for j, block in enumerate(blocks):
                if block.get("type") == "tool_use" and not isinstance(block.get("input"), dict):
                    return f"messages.{i}.content.{j}.tool_use.input: Input should be a valid dictionary"
            pending = {b["id"] for b in blocks if b.get("type") == "tool_use"}
    return None


# --- Ollama --------------------------------------------------------------------------------


def chat(content: str = "", *calls: tuple[str, Body], model: str = "gemma4:31b", done_reason: str = "stop",
         prompt_eval_count: int = 200, eval_count: int = 30) -> Body:
    """A complete non-streaming ``/api/chat`` response."""
    message: Body = {"role": "assistant", "content": content}
    if calls:
        message["tool_calls"] = [{"function": {"name": name, "arguments": arguments}} for name, arguments in calls]
    return {"model": model, "created_at": time.strftime("%Y-%m-%dT%H:%M:%S.000000000Z", time.gmtime()),
            "message": message, "done": True, "done_reason": done_reason, "total_duration": 1_500_000_000,
            "load_duration": 1_000_000, "prompt_eval_count": prompt_eval_count, "prompt_eval_duration": 200_000_000,
            "eval_count": eval_count, "eval_duration": 900_000_000}


class OllamaServer(ScriptedServer):
    """``POST /api/chat`` and ``GET /api/tags`` for the models it has (404 for any other model)."""

    def __init__(self, script: list[ScriptEntry], models: tuple[str, ...] = ("gemma4:31b",),
                 repeat: bool = False) -> None:
        super().__init__(script=list(script), repeat=repeat)
        self.models = models

    def route(self, request: Recorded) -> Any:
        if request.method == "GET" and request.path == "/api/tags":
            return 200, {"models": [{"name": m, "model": m, "modified_at": "2026-01-01T00:00:00Z", "size": 1,
                                     "digest": "0" * 64, "details": {"format": "gguf", "family": "gemma"}}
                                    for m in self.models]}
        if request.method != "POST" or request.path != "/api/chat":
            return 404, {"error": "404 page not found"}
        body = request.json if isinstance(request.json, dict) else {}
        model = body.get("model", "")
        if model not in self.models:
            return 404, {"error": f"model '{model}' not found"}
        if body.get("stream", True):
            return 400, {"error": "scripted server: only stream=false is implemented"}
        for msg in body.get("messages") or []:
            if msg.get("role") == "tool" and not msg.get("tool_name"):
                return 400, {"error": "a tool message needs tool_name"}
        reply = self.next_reply(body)
        if reply is None:
            return 500, {"error": "scripted server: the script is exhausted"}
        return reply

    @property
    def calls(self) -> list[Body]:
        return self.bodies("/api/chat")
