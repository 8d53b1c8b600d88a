"""The console's settings: nested pydantic models, one TOML file in the user config dir, env overrides.

Where: ``$GRAFT_CONFIG_DIR/config.toml`` if that variable is set (tests), else
``<user config dir>/graft/config.toml`` (platformdirs). A missing file means the defaults. Any field
can be overridden from the environment as ``GRAFT_<SECTION>__<FIELD>``, e.g.
``GRAFT_APPEARANCE__THEME=graft-light`` or ``GRAFT_ROBOT__ROOTSTOCKS=false`` (``none``, ``null`` or
an empty value: None); overrides are not written back. The console saves the file when the operator
changes something it remembers (the theme, the synthesizer, rootstocks on/off).

Reading is pydantic-settings' (the TOML file and the environment are its sources, with the prefix
and the nested delimiter of :class:`Settings`' config), validated one field at a time: a file that
cannot be read (not UTF-8, not TOML, nested beyond reason), a value that does not fit its field or
an environment variable that does not is never a crash and never costs the other settings. Each is
one line naming the file or the variable and the field (``Settings.problems``, shown by the console
at start and by ``graft`` on stderr); that field keeps its default (or the file's value, when only
the variable was wrong) and everything else applies.
"""

from __future__ import annotations

import os
import tomllib
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import tomli_w
from platformdirs import user_config_dir, user_data_dir
from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, ValidationError
from pydantic.fields import FieldInfo
from pydantic_settings import (
    BaseSettings,
    EnvSettingsSource,
    PydanticBaseSettingsSource,
    SettingsConfigDict,
    TomlConfigSettingsSource,
)
from pydantic_settings.sources.utils import parse_env_vars

ENV_PREFIX = "GRAFT_"
ENV_NESTED_DELIMITER = "__"
#: Environment values that mean None (compared lower-cased, after stripping blanks).
_ENV_NONE = ("", "none", "null")
_NONE_MARK = "null"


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


class Settings(BaseSettings):
    """Everything the console remembers between sessions.

    ``Settings(...)`` is a value: constructing one reads neither the file nor the environment (a
    test or a command-line option builds exactly what it says); :func:`load_settings` reads both.
    """

    model_config = SettingsConfigDict(env_prefix=ENV_PREFIX, env_nested_delimiter=ENV_NESTED_DELIMITER,
                                      env_parse_none_str=_NONE_MARK, case_sensitive=False, extra="ignore",
                                      validate_assignment=True, use_attribute_docstrings=True)

    appearance: AppearanceSettings = Field(default_factory=AppearanceSettings)
    """How the console looks: the theme and the tree view's node ids ([appearance])."""
    robot: RobotSettings = Field(default_factory=RobotSettings)
    """Which robot the console reaches, spawned over stdio or over HTTP ([robot])."""
    synth: SynthSettings = Field(default_factory=SynthSettings)
    """Which synthesizer writes the trees, and how often it may repair one ([synth])."""
    model: ModelSettings = Field(default_factory=ModelSettings)
    """Time limits and retries of the model services (Claude, Ollama) ([model])."""
    execution: ExecutionSettings = Field(default_factory=ExecutionSettings)
    """How a running tree is watched and how long it may run ([execution])."""
    keymap: dict[str, str] = Field(default_factory=dict)
    """Binding id -> keys, e.g. {"graft.cancel" = "ctrl+k"}; see the footer for the ids."""
    history_size: int = Field(default=200, ge=0)
    """Commands kept in the input's history (saved in the user data dir)."""
    _problems: list[str] = PrivateAttr(default_factory=list)

    @property
    def problems(self) -> list[str]:
        """What was wrong with the config file or the environment these settings were read from,
        one line each."""
        return self._problems

    @classmethod
    def settings_customise_sources(cls, settings_cls: type[BaseSettings], init_settings: PydanticBaseSettingsSource,
                                   env_settings: PydanticBaseSettingsSource, dotenv_settings: PydanticBaseSettingsSource,
                                   file_secret_settings: PydanticBaseSettingsSource) -> tuple[PydanticBaseSettingsSource, ...]:
        """Construction reads only its arguments; the file and the environment are read by
        :func:`load_settings`, which can then keep every valid field when one is wrong."""
        return (init_settings,)


def config_dir() -> Path:
    return Path(os.environ.get("GRAFT_CONFIG_DIR") or user_config_dir("graft", appauthor=False))


def config_path() -> Path:
    return config_dir() / "config.toml"


def data_dir() -> Path:
    return Path(os.environ.get("GRAFT_DATA_DIR") or user_data_dir("graft", appauthor=False))


def history_path() -> Path:
    return data_dir() / "history.txt"


def load_settings(path: Path | None = None, environ: Mapping[str, str] | None = None) -> Settings:
    """The file's valid settings (defaults for the rest), then the valid environment overrides on top."""
    path = path or config_path()
    problems: list[str] = []
    from_file = _read_toml(path, problems)
    from_env = _read_env(os.environ if environ is None else environ, problems)
    settings = _validated(from_file, from_env, path, problems)
    settings._problems = problems
    return settings


def _read_toml(path: Path, problems: list[str]) -> dict[str, Any]:
    """The file's table (pydantic-settings' TOML source); {} and the reason when it cannot be read."""
    try:
        return TomlConfigSettingsSource(Settings, toml_file=path)()
    except OSError as exc:
        problems.append(f"{path}: cannot be read ({exc.strerror or exc}); using the defaults")
    except UnicodeDecodeError as exc:
        problems.append(f"{path}: not UTF-8 text (byte {exc.start}); using the defaults")
    except tomllib.TOMLDecodeError as exc:
        problems.append(f"{path}: not TOML: {exc}; using the defaults")
    except RecursionError:
        problems.append(f"{path}: nested too deeply to read; using the defaults")
    return {}


class _Environment(EnvSettingsSource):
    """pydantic-settings' environment source over a given mapping, where a variable it cannot
    parse (a section given as something other than JSON) is a problem instead of an exception
    that would drop every other override."""

    def __init__(self, environ: Mapping[str, str], problems: list[str]) -> None:
        self._environ = {key: _NONE_MARK if value.strip().lower() in _ENV_NONE else value
                         for key, value in environ.items() if key.upper().startswith(ENV_PREFIX)}
        self._problems = problems
        super().__init__(Settings)

    def _load_env_vars(self) -> Mapping[str, str | None]:
        return parse_env_vars(self._environ, self.case_sensitive, self.env_ignore_empty, self.env_parse_none_str)

    def prepare_field_value(self, field_name: str, field: FieldInfo, value: Any, value_is_complex: bool) -> Any:
        try:
            return super().prepare_field_value(field_name, field, value, value_is_complex)
        except ValueError as exc:
            cause = exc.__cause__ or exc
            name = _env_name((field_name,))
            self._problems.append(f"{name}: not JSON for [{field_name}] ({cause}); ignored (or set one field: "
                                  f"{name}{ENV_NESTED_DELIMITER}<FIELD>)")
            return self.explode_env_vars(field_name, field, self.env_vars) or None


def _read_env(environ: Mapping[str, str], problems: list[str]) -> dict[str, Any]:
    """The GRAFT_… overrides as nested data, not yet validated."""
    return _Environment(environ, problems)()


def _validated(from_file: dict[str, Any], from_env: dict[str, Any], path: Path, problems: list[str]) -> Settings:
    """Settings from the file, then the environment on top. Each value that does not validate is
    taken out of its layer (said in ``problems``) and the rest is validated again, so one wrong
    value costs only its own field; the file is checked on its own first, so a wrong value in it is
    said even when a variable overrides it."""
    _pruned({}, from_file, lambda loc: f"{path}: {_field_name(loc)}: {{msg}}; using the default", problems)
    return _pruned(from_file, from_env, lambda loc: f"{_env_name(loc)}: {{msg}}; ignored", problems)


def _pruned(base: dict[str, Any], layer: dict[str, Any], describe: Callable[[tuple[str, ...]], str],
            problems: list[str]) -> Settings:
    """``layer`` over ``base`` (which validates on its own), less every value of ``layer`` that does not."""
    while True:
        try:
            return Settings.model_validate(_merged(base, layer))
        except ValidationError as exc:
            errors = exc.errors()
        taken = [(loc, error["msg"]) for error in errors
                 if (loc := _take_out(layer, tuple(str(part) for part in error["loc"]))) is not None]
        if not taken:  # nothing left to take out: cannot happen with these models, but never loop
            problems.append(f"the settings do not validate ({errors[0]['msg']}); using the defaults")
            return Settings()
        problems.extend(describe(loc).format(msg=msg) for loc, msg in taken)


def _merged(base: dict[str, Any], top: dict[str, Any]) -> dict[str, Any]:
    """``base`` with ``top`` laid over it, table by table."""
    merged = dict(base)
    for key, value in top.items():
        merged[key] = _merged(merged[key], value) if isinstance(value, dict) and isinstance(merged.get(key), dict) else value
    return merged


def _take_out(data: dict[str, Any], loc: tuple[str, ...]) -> tuple[str, ...] | None:
    """Remove the value at the longest prefix of ``loc`` that ``data`` holds; its path, or None
    when ``data`` holds none of it (the value came from the other layer)."""
    node: Any = data
    for depth, key in enumerate(loc):
        if not isinstance(node, dict) or key not in node:
            return None
        if depth == len(loc) - 1 or not isinstance(node[key], dict):  # the value, or a table of the wrong shape
            del node[key]
            return loc[:depth + 1]
        node = node[key]
    return None


def _field_name(loc: tuple[str, ...]) -> str:
    """How a field is named in the file: ``[synth] max_retries``, or ``history_size`` at the top."""
    return f"[{loc[0]}] {'.'.join(loc[1:])}" if len(loc) > 1 else loc[0]


def _env_name(loc: tuple[str, ...]) -> str:
    """The variable that sets a field: ``GRAFT_SYNTH__MAX_RETRIES``."""
    return ENV_PREFIX + ENV_NESTED_DELIMITER.join(loc).upper()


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
