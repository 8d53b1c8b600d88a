"""Graft: contract-grounded behavior-tree synthesis (robot side in ``robot``, operator side in ``console``)."""

import importlib.metadata

try:  # the one place the version is written is pyproject.toml; the MCP server's serverInfo reads it too
    __version__ = importlib.metadata.version("graft")
except importlib.metadata.PackageNotFoundError:  # a checkout that was never installed
    __version__ = "0+unknown"
