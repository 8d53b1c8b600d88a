"""The console's settings: nested pydantic models, one TOML file in the user config dir, env overrides.

Where: ``$GRAFT_CONFIG_DIR/config.toml`` if that variable is set (tests), else
``<user config dir>/graft/config.toml`` (platformdirs). A missing file means the defaults. A file
that cannot be read (not UTF-8, not TOML, nested beyond reason) or holds invalid values is never a
crash: each problem is one line naming the file (``Settings.problems``, shown by the console at
start) and the console starts with every valid part of it, defaults for the rest. Any field can be overridden from the environment as ``GRAFT_<SECTION>__<FIELD>``, e.g.
``GRAFT_APPEARANCE__THEME=graft-light`` or ``GRAFT_ROBOT__ROOTSTOCKS=false``; overrides are not
written back. The console saves the file when the operator changes something it remembers (the
theme, the synthesizer, rootstocks on/off).
"""

from __future__ import annotations

import json
import os
import tomllib
from pathlib import Path
from typing import Any

import tomli_w
from platformdirs import user_config_dir, user_data_dir
from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, ValidationError

ENV_PREFIX = "GRAFT_"


class _Section(BaseModel):
    model_config = ConfigDict(extra="ignore", validate_assignment=True, use_attribute_docstrings=True)


class AppearanceSettings(_Section):
    theme: str = "graft-dark"
    """Theme name: graft-dark, graft-light (themes/*.toml), or any built-in Textual theme."""
    show_node_ids: bool = True
    """Show each node's id (its path, e.g. root/0/2) after its label in the tree view."""


class RobotSettings(_Section):
    robot: str = "pyrobosim"
    """Robot to spawn over stdio (the embedded default)."""
    world: str | None = None
    """World file for the spawned robot (None: the robot's default world)."""
    scenario: str | None = None
    """The scripted episode the robot starts (a Panther scenario, e.g. person_in_hallway; None: its
    default episode). The palette's ``scenario: …`` changes it for this session only."""
    rootstocks: bool = True
    """Publish rootstocks (M-Core); False starts the server with --no-rootstocks (B1)."""
    realtime: bool = True
    """Run the spawned simulator in real time, so a run can be watched (and cancelled); False
    runs it as fast as it can (tests, benchmarks)."""
    url: str | None = None
    """Reach a robot over streamable HTTP at this MCP endpoint instead of spawning one."""
    token_file: str | None = None
    """Bearer token file for `url` (or set GRAFT_TOKEN)."""


class SynthSettings(_Section):
    name: str | None = None
    """Synthesizer: offline, claude, ollama, claude-code; None picks the default (offline unless a
    Claude key or an Ollama host is configured)."""
    max_retries: int = Field(default=5, ge=0, le=20)
    """Repairs allowed after a rejected tree."""
    model: str | None = None
    """The model the synthesizer asks (claude: e.g. claude-sonnet-4-6; ollama: e.g. gemma4:31b);
    None: the backend's default (or GRAFT_CLAUDE_MODEL / GRAFT_OLLAMA_MODEL)."""
    intent_check: bool = True
    """Cross-check every tree with the command (console/agent/intent.py) and show what does not
    match as a warning on the confirmation; False skips the check."""


class ModelSettings(_Section):
    """How long a model service may take, and how its trouble is retried (Claude and Ollama alike).

    The limits are wall-clock limits enforced around the SDK call, not per read, so a server that
    never answers or trickles one byte a second ends the call in time.
    """

    timeout_s: float | None = Field(default=None, gt=0)
    """Wall-clock limit of one model call, retries and their waits included (``--model-timeout``);
    None: the backend's own (Claude 180 s; Ollama 600 s, since a large local model is slow)."""
    synthesis_timeout_s: float = Field(default=900.0, gt=0)
    """Wall-clock limit of one whole synthesis (every model call and tool call of one command)."""
    retries: int = Field(default=4, ge=0, le=20)
    """Retries of a model call that failed in a way worth retrying (429, 5xx, 529, Ollama's 503,
    a reset connection)."""
    backoff_s: float = Field(default=1.0, ge=0)
    """The first wait before a retry; it doubles with each retry, with random jitter."""
    backoff_max_s: float = Field(default=20.0, ge=0)
    """The longest wait between two tries that the backoff itself chooses."""
    retry_after_cap_s: float = Field(default=30.0, ge=0)
    """The longest ``retry-after`` obeyed: a service asking for more is retried after this."""
    max_tool_calls: int = Field(default=8, ge=1)
    """Tool calls run per model turn; the rest are answered with an error that says so."""
    text_cap: int = Field(default=2000, ge=80)
    """Characters of model text (a reason, a reply) kept on screen, in ``--json`` and in the log."""
    max_request_bytes: int = Field(default=8_000_000, ge=10_000)
    """A conversation that grows past this many bytes of JSON is not sent again."""


class ExecutionSettings(_Section):
    world_poll_hz: float = Field(default=5.0, gt=0, le=30)
    """How often the world panel asks for the world state while a tree runs."""
    timeout_s: float | None = None
    """Wall-clock limit for one execution (None: the robot's default)."""


class Settings(_Section):
    """Everything the console remembers between sessions."""

    appearance: AppearanceSettings = Field(default_factory=AppearanceSettings)
    robot: RobotSettings = Field(default_factory=RobotSettings)
    synth: SynthSettings = Field(default_factory=SynthSettings)
    model: ModelSettings = Field(default_factory=ModelSettings)
    execution: ExecutionSettings = Field(default_factory=ExecutionSettings)
    keymap: dict[str, str] = Field(default_factory=dict)
    """Binding id -> keys, e.g. {"graft.cancel" = "ctrl+k"}; see the footer for the ids."""
    history_size: int = Field(default=200, ge=0)
    """Commands kept in the input's history (saved in the user data dir)."""
    _problems: list[str] = PrivateAttr(default_factory=list)

    @property
    def problems(self) -> list[str]:
        """What was wrong with the config file these settings were read from, one line each."""
        return self._problems


def config_dir() -> Path:
    return Path(os.environ.get("GRAFT_CONFIG_DIR") or user_config_dir("graft", appauthor=False))


def config_path() -> Path:
    return config_dir() / "config.toml"


def data_dir() -> Path:
    return Path(os.environ.get("GRAFT_DATA_DIR") or user_data_dir("graft", appauthor=False))


def history_path() -> Path:
    return data_dir() / "history.txt"


def load_settings(path: Path | None = None, environ: dict[str, str] | None = None) -> Settings:
    """The file's valid settings (defaults for the rest), then environment overrides on top."""
    path = path or config_path()
    problems: list[str] = []
    raw = _read_toml(path, problems)
    settings = _valid_parts(raw, path, problems)
    settings = apply_env(settings, os.environ if environ is None else environ)
    settings._problems = problems
    return settings


def _read_toml(path: Path, problems: list[str]) -> dict[str, Any]:
    """The file's TOML table; {} (and the reason, in ``problems``) when it cannot be read."""
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        return {}
    except OSError as exc:
        problems.append(f"{path}: cannot be read ({exc.strerror or exc}); using the defaults")
        return {}
    try:
        return tomllib.loads(data.decode("utf-8"))
    except UnicodeDecodeError as exc:
        problems.append(f"{path}: not UTF-8 text (byte {exc.start}); using the defaults")
    except tomllib.TOMLDecodeError as exc:
        problems.append(f"{path}: not TOML: {exc}; using the defaults")
    except RecursionError:
        problems.append(f"{path}: nested too deeply to read; using the defaults")
    return {}


def _valid_parts(raw: dict[str, Any], path: Path, problems: list[str]) -> Settings:
    """Settings from every valid value of ``raw``; each invalid one is a problem and keeps its default."""
    data: dict[str, Any] = {}
    for name, field in Settings.model_fields.items():
        if name not in raw:
            continue
        annotation = field.annotation
        section = annotation if isinstance(annotation, type) and issubclass(annotation, _Section) else None
        value = raw[name]
        if section is None or not isinstance(value, dict):
            if _valid(Settings, {name: value}, f"{path}: {name}", problems):
                data[name] = value
            continue
        data[name] = {key: item for key, item in value.items()
                      if key in section.model_fields and _valid(section, {key: item}, f"{path}: [{name}] {key}", problems)}
    return Settings.model_validate(data)


def _valid(model: type[BaseModel], data: dict[str, Any], where: str, problems: list[str]) -> bool:
    """True if ``data`` validates as ``model``; else the first reason is added to ``problems``."""
    try:
        model.model_validate(data)
    except ValidationError as exc:
        problems.append(f"{where}: {exc.errors()[0]['msg']}; using the default")
        return False
    return True


def apply_env(settings: Settings, environ: dict[str, str] | Any) -> Settings:
    """Apply GRAFT_<SECTION>__<FIELD> variables; a value that does not fit is ignored."""
    data = settings.model_dump()
    changed = False
    for key, value in environ.items():
        if not key.startswith(ENV_PREFIX) or "__" not in key:
            continue
        section, _, field = key[len(ENV_PREFIX):].lower().partition("__")
        if section in data and isinstance(data[section], dict) and field in data[section]:
            data[section][field] = _env_value(value)
            changed = True
    if not changed:
        return settings
    try:
        return Settings.model_validate(data)
    except ValidationError:
        return settings


def _env_value(value: str) -> Any:
    lowered = value.strip().lower()
    if lowered in ("", "none", "null"):
        return None
    try:
        return json.loads(lowered if lowered in ("true", "false") else value)
    except json.JSONDecodeError:
        return value


def save_settings(settings: Settings, path: Path | None = None) -> Path:
    """Write the settings as TOML (None values are left out, so they stay defaults)."""
    path = path or config_path()
    path.parent.mkdir(parents=True, exist_ok=True)
    data = _drop_none(settings.model_dump())
    path.write_text(tomli_w.dumps(data), encoding="utf-8")
    return path


def _drop_none(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _drop_none(v) for k, v in value.items() if v is not None}
    return value


def load_history(limit: int) -> list[str]:
    try:
        lines = history_path().read_text(encoding="utf-8").splitlines()
    except OSError:
        return []
    return [line for line in lines if line.strip()][-limit:] if limit else []


def save_history(history: list[str], limit: int) -> None:
    if not limit:
        return
    path = history_path()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("\n".join(history[-limit:]) + "\n", encoding="utf-8")
    except OSError:
        pass
