"""Graft: contract-grounded behavior-tree synthesis (robot side in ``robot``, operator side in ``console``)."""

from __future__ import annotations


def __getattr__(name: str) -> str:
    """``graft.__version__``, read when asked: the package metadata lookup costs tens of
    milliseconds, and every ``graft`` process (a spawned robot server too) imports this package."""
    if name != "__version__":
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    import importlib.metadata

    try:  # the one place the version is written is pyproject.toml; the MCP server's serverInfo reads it too
        return importlib.metadata.version("graft")
    except importlib.metadata.PackageNotFoundError:  # a checkout that was never installed
        return "0+unknown"
