"""The Claude Code CLI as the agent, the way the paper ran it (``claude -p`` with an MCP config).

Claude Code is a separate program with its own MCP client, so it cannot be handed
:class:`RobotTools` directly. Instead this backend serves the synthesis tools on a private MCP
endpoint (streamable HTTP on 127.0.0.1, a random port and a one-time bearer token) whose every
call is forwarded to :class:`RobotTools`, and points ``--mcp-config`` at it. Attempts are counted
and ``send_to_robot`` is held back exactly as for the other backends, the tree_id belongs to the
console's own robot session, and the CLI sees only the contract: it runs in an empty directory
with its built-in tools disallowed.

The model is whatever Claude Code is configured for (``--model``, or its own defaults); point
Claude Code at a local model the usual way (ANTHROPIC_BASE_URL etc. in the environment), as the
paper did for Gemma.
"""

from __future__ import annotations

import asyncio
import contextlib
import hmac
import json
import os
import secrets
import shutil
import socket
import tempfile
from collections.abc import AsyncIterator
from pathlib import Path
from typing import Any

from console.agent.loop import AgentReply, RobotTools
from console.agent.tooluse import (AgentError, ToolSpec, agent_tools, final_reply, system_prompt, task_prompt,
                                   turn_limit)
from console.agent.modelcall import ModelError, ModelFailure
from console.events import ModelCall
from console.session import RobotError
from console.settings import ModelSettings

#: Name of the MCP server in the generated config; Claude Code calls its tools mcp__robot__<tool>.
SERVER_NAME = "robot"
#: Claude Code's built-in tools: none of them is needed to learn the robot from its contract.
BUILTIN_TOOLS = ("Bash", "BashOutput", "KillShell", "Edit", "MultiEdit", "Write", "NotebookEdit", "Read", "Glob",
                 "Grep", "LS", "WebFetch", "WebSearch", "Task", "TodoWrite", "ExitPlanMode", "SlashCommand")
NOT_INSTALLED = ("the Claude Code CLI ({cli!r}) is not installed or not on PATH: install it with "
                 "`npm install -g @anthropic-ai/claude-code` (then log in, or set ANTHROPIC_API_KEY), "
                 "or choose another synthesizer (--synth claude, ollama or offline)")


class ClaudeCodeAgent:
    """``claude -p`` in print mode, with the robot's synthesis tools as its only MCP server."""

    name = "claude-code"
    service = "Claude Code"

    def __init__(self, model: str | None = None, cli: str | None = None, max_turns: int = 30,
                 timeout_s: float | None = None, extra_args: list[str] | None = None,
                 limits: ModelSettings | None = None) -> None:
        self.cli = cli or os.environ.get("GRAFT_CLAUDE_CODE_CLI") or "claude"
        self.executable = shutil.which(self.cli)
        if self.executable is None:
            raise AgentError(NOT_INSTALLED.format(cli=self.cli))
        self.model = model or os.environ.get("GRAFT_CLAUDE_CODE_MODEL") or None
        self.max_turns = max_turns
        self.limits = limits if limits is not None else ModelSettings()
        # one process runs the whole synthesis: the synthesis' limit is its limit
        self.timeout_s = timeout_s if timeout_s is not None else self.limits.synthesis_timeout_s
        self.extra_args = list(extra_args or [])

    def command(self, prompt: str, tools: RobotTools, specs: list[ToolSpec], config: Path) -> list[str]:
        allowed = ",".join(f"mcp__{SERVER_NAME}__{spec.name}" for spec in specs)
        command = [self.executable or self.cli, "-p", task_prompt(prompt),
                   "--output-format", "json",
                   "--mcp-config", str(config), "--strict-mcp-config",
                   "--append-system-prompt", system_prompt(tools),
                   "--allowedTools", allowed,
                   "--disallowedTools", ",".join(BUILTIN_TOOLS),
                   "--max-turns", str(self.max_turns)]
        if self.model:
            command += ["--model", self.model]
        return command + self.extra_args

    async def run(self, prompt: str, tools: RobotTools) -> AgentReply:
        specs = agent_tools(tools)
        with tempfile.TemporaryDirectory(prefix="graft-claude-code-") as workdir:
            async with serve_tools(tools, specs) as (url, token):
                config = Path(workdir) / "mcp.json"
                config.write_text(json.dumps({"mcpServers": {SERVER_NAME: {
                    "type": "http", "url": url, "headers": {"Authorization": f"Bearer {token}"}}}}))
                os.chmod(config, 0o600)
                sandbox = Path(workdir) / "cwd"
                sandbox.mkdir()
                command = self.command(prompt, tools, specs, config)
                tools.on_event(ModelCall(synth=self.name, model=self.model or "claude code default", turn=1))
                stdout, stderr, code = await self._run(command, sandbox)
        return self._reply(stdout, stderr, code, tools)

    async def _run(self, command: list[str], cwd: Path) -> tuple[str, str, int]:
        try:
            process = await asyncio.create_subprocess_exec(*command, cwd=cwd, stdin=asyncio.subprocess.DEVNULL,
                                                           stdout=asyncio.subprocess.PIPE,
                                                           stderr=asyncio.subprocess.PIPE)
        except OSError as exc:
            raise AgentError(f"could not start the Claude Code CLI {self.executable}: {exc}") from exc
        try:
            out, err = await asyncio.wait_for(process.communicate(), timeout=self.timeout_s)
        except asyncio.TimeoutError:
            await _kill(process)
            raise ModelFailure("timeout", ModelError(
                service=self.service, error_type="timeout",
                message=f"Claude Code did not finish within {self.timeout_s:g} s and was stopped")) from None
        except asyncio.CancelledError:
            await _kill(process)
            raise
        return out.decode("utf-8", "replace"), err.decode("utf-8", "replace"), process.returncode or 0

    def _reply(self, stdout: str, stderr: str, code: int, tools: RobotTools) -> AgentReply:
        result = _last_json(stdout)
        if result is None:
            detail = (stderr or stdout).strip()[-2000:]
            if tools.attempts:  # it got far enough to submit: the outcome stands, note the failure
                return AgentReply(text=f"Claude Code exited with {code}", notes=[detail] if detail else [])
            raise AgentError(f"Claude Code exited with {code} without a result: {detail or 'no output'}")
        usage = result.get("usage") if isinstance(result.get("usage"), dict) else None
        # the whole CLI run is one entry: its tokens kept apart as the Messages API counts them
        tools.model_turn(1, usage, str(result.get("subtype") or "") or None, num_turns=result.get("num_turns"),
                         cost_usd=result.get("total_cost_usd"))
        notes = [f"{key} {result[key]}" for key in ("num_turns", "total_cost_usd", "session_id") if key in result]
        text = str(result.get("result") or "")
        if result.get("is_error") and not tools.attempts and not text.strip():
            raise AgentError(f"Claude Code failed: {result.get('subtype') or 'error'}")
        if tools.valid is not None:
            return AgentReply(text=text.strip() or f"valid tree accepted (tree_id {tools.valid.tree_id})", notes=notes)
        if result.get("subtype") == "error_max_turns":
            reply = turn_limit(text, self.max_turns, tools)
            return reply.model_copy(update={"notes": notes + reply.notes})
        return final_reply(text, tools, notes=notes)


async def _kill(process: asyncio.subprocess.Process) -> None:
    with contextlib.suppress(ProcessLookupError):
        process.kill()
    await process.wait()


def _last_json(stdout: str) -> dict[str, Any] | None:
    """The result object: the whole output, or the last JSON line that is one."""
    with contextlib.suppress(json.JSONDecodeError):
        data = json.loads(stdout)
        if isinstance(data, dict):
            return data
        if isinstance(data, list):  # some versions print every message; the result comes last
            return next((m for m in reversed(data) if isinstance(m, dict) and m.get("type") == "result"), None)
    for line in reversed(stdout.splitlines()):
        with contextlib.suppress(json.JSONDecodeError):
            data = json.loads(line)
            if isinstance(data, dict):
                return data
    return None


@contextlib.asynccontextmanager
async def serve_tools(tools: RobotTools, specs: list[ToolSpec]) -> AsyncIterator[tuple[str, str]]:
    """Serve ``specs`` over streamable HTTP on 127.0.0.1, forwarding every call to ``tools``.

    Yields ``(url, token)``; requests without ``Authorization: Bearer <token>`` get 401.
    """
    import mcp_types as types
    import uvicorn
    from mcp.server.lowlevel import Server

    offered = [types.Tool(name=s.name, description=s.description, input_schema=s.input_schema) for s in specs]

    async def list_tools(_ctx: Any, _params: Any) -> types.ListToolsResult:
        return types.ListToolsResult(tools=offered)

    async def call_tool(_ctx: Any, params: types.CallToolRequestParams) -> types.CallToolResult:
        try:
            result = await tools.call(params.name, dict(params.arguments or {}))
        except RobotError as exc:
            return types.CallToolResult(content=[types.TextContent(text=str(exc))], is_error=True)
        return types.CallToolResult(content=[types.TextContent(text=json.dumps(result, ensure_ascii=False, default=str))],
                                    structured_content=result)

    server = Server("graft-robot", instructions=tools.session.instructions, on_list_tools=list_tools,
                    on_call_tool=call_tool)
    token = secrets.token_urlsafe(24)
    app = _require_bearer(server.streamable_http_app(host="127.0.0.1"), token)
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    config = uvicorn.Config(app, log_level="warning", lifespan="on", access_log=False)
    web = uvicorn.Server(config)
    web.install_signal_handlers = lambda: None  # type: ignore[method-assign]  # the console owns signals
    task = asyncio.create_task(web.serve(sockets=[sock]), name="graft-claude-code-mcp")
    try:
        while not web.started:
            if task.done():
                task.result()
                raise AgentError("the MCP endpoint for Claude Code stopped while starting")
            await asyncio.sleep(0.02)
        yield f"http://127.0.0.1:{port}/mcp", token
    finally:
        web.should_exit = True
        with contextlib.suppress(Exception):
            await asyncio.wait_for(task, timeout=5)
        if not task.done():
            task.cancel()
        sock.close()


def _require_bearer(app: Any, token: str) -> Any:
    expected = f"Bearer {token}".encode()

    async def guarded(scope: dict[str, Any], receive: Any, send: Any) -> None:
        supplied = dict(scope.get("headers") or []).get(b"authorization", b"")
        if scope["type"] == "http" and not hmac.compare_digest(supplied, expected):
            await send({"type": "http.response.start", "status": 401,
                        "headers": [(b"content-type", b"application/json")]})
            await send({"type": "http.response.body", "body": b'{"error": "unauthorized"}'})
            return
        await app(scope, receive, send)

    return guarded
