"""A separate MCP client process for the HTTP tests: it runs a long tree over streamable HTTP,
prints "ticking" once the robot moves, and waits to be killed (as a crashed client would be).

Usage: python tests/http_tree_client.py URL TOKEN MODE   (MODE: auto | legacy)
"""

from __future__ import annotations

import sys
from pathlib import Path

import anyio
import httpx2
from mcp import Client
from mcp.client.streamable_http import streamable_http_client

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from tests.test_server import FAR_AND_BACK  # noqa: E402 - needs the checkout on the path first

LONG_TREE = {"root": {**FAR_AND_BACK["root"], "num_success": 1000}}


async def main(url: str, token: str, mode: str) -> None:
    http = httpx2.AsyncClient(headers={"Authorization": f"Bearer {token}"}, timeout=httpx2.Timeout(30.0))
    async with Client(streamable_http_client(url, http_client=http), cache=None, mode=mode) as client:
        told = False

        async def on_progress(value: float, total: float | None, message: str | None) -> None:
            nonlocal told
            if value >= 3 and not told:
                told = True
                print("ticking", flush=True)

        await client.call_tool("send_to_robot", {"bt": LONG_TREE}, progress_callback=on_progress)


if __name__ == "__main__":
    anyio.run(main, *sys.argv[1:4])
