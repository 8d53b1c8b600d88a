"""The synthesizer registry: one name per backend, an agent for the loop from each.

======================  ==========================================================
``offline``             the deterministic synthesizer (no model, no network)
``claude``              Claude over the Anthropic Messages API (ANTHROPIC_API_KEY)
``ollama``              a local model on an Ollama server (OLLAMA_HOST)
``claude-code``         the Claude Code CLI in print mode, as the paper ran it
======================  ==========================================================

Every backend module is imported lazily, so a missing SDK or a module still being written
breaks only its own backend.
"""

from __future__ import annotations

import os
from typing import Any

from console.agent.loop import Agent, TreeSynthesizerAgent
from console.agent.tooluse import AgentError
from console.contract_view import ContractView

SYNTHS = ("offline", "claude", "ollama", "claude-code")


def default_synth() -> str:
    """``claude`` if ANTHROPIC_API_KEY is set, else ``ollama`` if OLLAMA_HOST is set, else ``offline``."""
    if os.environ.get("ANTHROPIC_API_KEY"):
        return "claude"
    if os.environ.get("OLLAMA_HOST"):
        return "ollama"
    return "offline"


def make_agent(name: str, contract: ContractView | None = None, **options: Any) -> Agent:
    """An agent for :func:`console.agent.loop.run_agent`.

    ``contract`` is needed by ``offline`` only (tool-using models read the contract through the
    robot's tools themselves). ``options`` go to the backend's constructor, e.g. ``model=``,
    ``max_turns=``, ``base_url=`` (claude), ``host=`` (ollama), ``limits=`` (a
    :class:`console.settings.ModelSettings`; default: the console settings' ``[model]``). Raises :class:`AgentError` when
    a backend cannot run here (no API key, no CLI) and ``ValueError`` for an unknown name.
    """
    options = {key: value for key, value in options.items() if value is not None}
    if name in ("claude", "ollama", "claude-code") and "limits" not in options:
        from console.settings import load_settings

        options["limits"] = load_settings().model  # the config file's [model] section, GRAFT_MODEL__* on top
    if name == "offline":
        options.pop("model", None)  # the offline synthesizer has no model to choose
        if contract is None:
            raise ValueError("the offline synthesizer needs the robot's contract (session.contract)")
        from console.agent.offline import OfflineSynthesizer

        return TreeSynthesizerAgent(OfflineSynthesizer(contract, **options))
    if name == "claude":
        from console.agent.claude import ClaudeAgent

        return ClaudeAgent(**options)
    if name == "ollama":
        from console.agent.ollama import OllamaAgent

        return OllamaAgent(**options)
    if name == "claude-code":
        from console.agent.claude_code import ClaudeCodeAgent

        return ClaudeCodeAgent(**options)
    raise ValueError(f"unknown synthesizer {name!r}; choose one of: {', '.join(SYNTHS)}")


#: The SDK each model backend imports (the anthropic SDK alone takes about 2 s to import).
SDKS = {"claude": "anthropic", "ollama": "ollama"}


def preload_sdk(name: str) -> None:
    """Import the backend's SDK now (in a thread while the robot starts, say), so the import is
    not paid inside the first model call's wall-clock limit. Never raises: a missing SDK is said
    when the backend is built."""
    import importlib

    module = SDKS.get(name)
    if module:
        try:
            importlib.import_module(module)
        except Exception:  # noqa: BLE001 - make_agent reports what is missing
            pass


#: The synthesizers that ask a model one can choose (``--model``, ``[synth] model``, the palette).
MODEL_SYNTHS = ("claude", "ollama")


def default_model(name: str) -> str | None:
    """The model a synthesizer asks when none is chosen (its environment variable, or its default)."""
    if name == "claude":
        from console.agent.claude import DEFAULT_MODEL

        return os.environ.get("GRAFT_CLAUDE_MODEL") or DEFAULT_MODEL
    if name == "ollama":
        from console.agent.ollama import DEFAULT_MODEL as OLLAMA_MODEL

        return os.environ.get("GRAFT_OLLAMA_MODEL") or OLLAMA_MODEL
    return None


async def available_models(name: str, timeout_s: float = 3.0) -> list[str]:
    """The models the synthesizer's service offers (Anthropic ``GET /v1/models``, Ollama
    ``/api/tags``), for the palette; an empty list when it cannot say within ``timeout_s``."""
    import asyncio

    try:
        async with asyncio.timeout(timeout_s):
            if name == "claude":
                import anthropic

                key = os.environ.get("ANTHROPIC_API_KEY")
                if not key:
                    return []
                client = anthropic.AsyncAnthropic(api_key=key, base_url=os.environ.get("ANTHROPIC_BASE_URL") or None,
                                                  max_retries=0, timeout=timeout_s)
                try:
                    page = await client.models.list(limit=50)
                    return [m.id for m in page.data if getattr(m, "id", None)]
                finally:
                    await client.close()
            if name == "ollama":
                import ollama

                from console.agent.ollama import DEFAULT_HOST

                listed = await ollama.AsyncClient(host=os.environ.get("OLLAMA_HOST") or DEFAULT_HOST,
                                                  timeout=timeout_s).list()
                return [m.model for m in getattr(listed, "models", []) if getattr(m, "model", None)]
    except Exception:  # noqa: BLE001 - only a list to choose from: the palette offers the default instead
        return []
    return []


__all__ = ["MODEL_SYNTHS", "SYNTHS", "AgentError", "available_models", "default_model", "default_synth", "make_agent",
           "preload_sdk"]
