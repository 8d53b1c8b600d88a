"""A stand-in for the Claude Code CLI in print mode (``claude -p ... --mcp-config FILE``).

It does what the real CLI does with an MCP config, without a model: reads the config, connects
to the MCP server in it (streamable HTTP with the configured headers), lists the tools and calls
the ones the script in FAKE_CLAUDE_SCRIPT names, then prints a ``--output-format json`` result.
Everything it saw goes to the JSON file FAKE_CLAUDE_LOG, for the test to check.

FAKE_CLAUDE_SCRIPT: {"calls": [[tool, arguments], ...], "result": "final text", "sleep": 0, "exit": 0}
"""

from __future__ import annotations

import asyncio
import json
import os
import sys
from typing import Any

import httpx2
from mcp import Client
from mcp.client.streamable_http import streamable_http_client


def parse(argv: list[str]) -> dict[str, Any]:
    args: dict[str, Any] = {"flags": []}
    i = 0
    while i < len(argv):
        arg = argv[i]
        if arg in ("-p", "--print"):
            args["prompt"] = argv[i + 1]
            i += 2
        elif arg in ("--strict-mcp-config",):
            args["flags"].append(arg)
            i += 1
        elif arg.startswith("--"):
            args[arg[2:]] = argv[i + 1]
            i += 2
        else:
            args.setdefault("positional", []).append(arg)
            i += 1
    return args


async def main() -> int:
    args = parse(sys.argv[1:])
    script = json.loads(os.environ.get("FAKE_CLAUDE_SCRIPT", "{}"))
    log: dict[str, Any] = {"argv": sys.argv[1:], "args": args, "cwd": os.getcwd(), "cwd_entries": os.listdir("."),
                           "calls": []}
    with open(args["mcp-config"]) as fh:
        config = json.load(fh)
    log["config"] = config
    (name, server), = config["mcpServers"].items()
    http = httpx2.AsyncClient(headers=server.get("headers") or {}, timeout=60)
    async with Client(streamable_http_client(server["url"], http_client=http)) as client:
        log["instructions"] = client.instructions
        log["tools"] = [tool.name for tool in (await client.list_tools()).tools]
        allowed = set(args.get("allowedTools", "").split(","))
        for tool, arguments in script.get("calls", []):
            if f"mcp__{name}__{tool}" not in allowed:
                log["calls"].append({"tool": tool, "denied": True})
                continue
            result = await client.call_tool(tool, arguments)
            text = " ".join(getattr(block, "text", "") for block in result.content)
            log["calls"].append({"tool": tool, "is_error": result.is_error, "structured": result.structured_content,
                                 "text": text})
    await asyncio.sleep(float(script.get("sleep", 0)))
    with open(os.environ["FAKE_CLAUDE_LOG"], "w") as fh:
        json.dump(log, fh)
    print(json.dumps({"type": "result", "subtype": script.get("subtype", "success"), "is_error": False,
                      "duration_ms": 1234, "num_turns": len(script.get("calls", [])) + 1,
                      "result": script.get("result", "done"), "session_id": "fake-session",
                      "total_cost_usd": 0.0123,
                      "usage": {"input_tokens": 40, "cache_read_input_tokens": 1000,
                                "cache_creation_input_tokens": 500, "output_tokens": 300}}))
    return int(script.get("exit", 0))


if __name__ == "__main__":
    sys.exit(asyncio.run(main()))
