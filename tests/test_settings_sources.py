"""The settings' two sources, the config file and the GRAFT_… variables: one wrong value is said with
its field and costs only that field; everything else in the file and the environment applies."""

from __future__ import annotations

import io
import os
from pathlib import Path

import pytest
from pydantic import BaseModel

from console.settings import Settings, config_path, load_settings


@pytest.fixture
def isolated_dirs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """This test's own config dir, and none of the caller's GRAFT_… settings variables."""
    monkeypatch.setenv("GRAFT_CONFIG_DIR", str(tmp_path / "config"))
    for key in [key for key in os.environ if key.upper().startswith("GRAFT_") and "__" in key]:
        monkeypatch.delenv(key)
    return tmp_path


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "config.toml"
    path.write_text(text, encoding="utf-8")
    return path


def test_one_out_of_range_value_keeps_the_rest_of_the_file(tmp_path: Path) -> None:
    path = write(tmp_path, "[appearance]\ntheme = 'graft-light'\nshow_node_ids = false\n"
                           "[synth]\nmax_retries = 99\nname = 'claude'\n[model]\ntimeout_s = 30\n")
    settings = load_settings(path, environ={})
    assert settings.appearance.theme == "graft-light" and settings.appearance.show_node_ids is False
    assert settings.synth.name == "claude" and settings.model.timeout_s == 30
    assert settings.synth.max_retries == 5, "the wrong field falls back to its default"
    assert settings.problems == [f"{path}: [synth] max_retries: Input should be less than or equal to 20; "
                                 "using the default"]


def test_a_wrong_variable_is_said_and_the_other_variables_still_apply(tmp_path: Path) -> None:
    path = write(tmp_path, "[synth]\nmax_retries = 3\n")
    env = {"GRAFT_SYNTH__MAX_RETRIES": "many", "GRAFT_APPEARANCE__THEME": "graft-light",
           "GRAFT_ROBOT__REALTIME": "false", "GRAFT_EXECUTION__TIMEOUT_S": "none", "GRAFT_TOKEN": "not a setting"}
    settings = load_settings(path, environ=env)
    assert settings.appearance.theme == "graft-light" and settings.robot.realtime is False
    assert settings.execution.timeout_s is None
    assert settings.synth.max_retries == 3, "the file's value stays when only the variable is wrong"
    assert settings.problems == ["GRAFT_SYNTH__MAX_RETRIES: Input should be a valid integer, unable to parse string "
                                 "as an integer; ignored"]


def test_a_variable_overrides_the_file_and_a_wrong_file_value_is_still_said(tmp_path: Path) -> None:
    path = write(tmp_path, "[synth]\nmax_retries = 99\n[model]\nretries = 2\n")
    settings = load_settings(path, environ={"GRAFT_SYNTH__MAX_RETRIES": "7", "graft_model__retries": "6"})
    assert settings.synth.max_retries == 7 and settings.model.retries == 6, "names are not case-sensitive"
    assert [line.split(": ", 2)[1] for line in settings.problems] == ["[synth] max_retries"]


def test_a_section_variable_that_is_not_json_is_said_and_its_fields_still_apply(tmp_path: Path) -> None:
    settings = load_settings(tmp_path / "absent.toml", environ={"GRAFT_MODEL": "claude-sonnet-4-6",
                                                                "GRAFT_MODEL__RETRIES": "1"})
    assert settings.model.retries == 1
    assert len(settings.problems) == 1 and settings.problems[0].startswith("GRAFT_MODEL: not JSON for [model]")


def test_whole_sections_and_top_level_fields_come_from_the_environment_too(tmp_path: Path) -> None:
    env = {"GRAFT_KEYMAP": '{"graft.cancel": "ctrl+k"}', "GRAFT_HISTORY_SIZE": "12",
           "GRAFT_APPEARANCE": '{"theme": "graft-light"}'}
    settings = load_settings(tmp_path / "absent.toml", environ=env)
    assert settings.keymap == {"graft.cancel": "ctrl+k"} and settings.history_size == 12
    assert settings.appearance.theme == "graft-light" and settings.problems == []


def test_building_settings_reads_neither_the_file_nor_the_environment(isolated_dirs: Path,
                                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    config_path().parent.mkdir(parents=True, exist_ok=True)
    config_path().write_text("[appearance]\ntheme = 'graft-light'\n", encoding="utf-8")
    monkeypatch.setenv("GRAFT_SYNTH__MAX_RETRIES", "2")
    assert Settings().appearance.theme == "graft-dark" and Settings().synth.max_retries == 5
    loaded = load_settings()
    assert loaded.appearance.theme == "graft-light" and loaded.synth.max_retries == 2, "GRAFT_CONFIG_DIR is honoured"


def test_every_setting_is_documented() -> None:
    def undocumented(model: type[BaseModel], prefix: str) -> list[str]:
        missing = []
        for name, field in model.model_fields.items():
            if not (field.description or "").strip():
                missing.append(prefix + name)
            if isinstance(field.annotation, type) and issubclass(field.annotation, BaseModel):
                missing += undocumented(field.annotation, f"{prefix}{name}.")
        return missing

    assert undocumented(Settings, "") == []


def test_graft_run_says_what_was_wrong_on_stderr(isolated_dirs: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from rich.console import Console

    from console.cli import _warn_settings

    config_path().parent.mkdir(parents=True, exist_ok=True)
    config_path().write_text("[synth]\nmax_retries = 99\n", encoding="utf-8")
    monkeypatch.setenv("GRAFT_MODEL__RETRIES", "-1")
    buffer = io.StringIO()
    _warn_settings(Console(file=buffer, width=400))
    lines = buffer.getvalue().splitlines()
    assert len(lines) == 2 and all(line.startswith("warning: settings: ") for line in lines), lines
    assert "[synth] max_retries" in lines[0] and lines[1].startswith("warning: settings: GRAFT_MODEL__RETRIES: ")


async def test_the_console_says_a_wrong_variable_at_start_and_uses_the_rest(isolated_dirs: Path,
                                                                           monkeypatch: pytest.MonkeyPatch) -> None:
    from app_helpers import ready, wait_until
    from console.app import make_app

    monkeypatch.setenv("GRAFT_DATA_DIR", str(isolated_dirs / "data"))
    monkeypatch.setenv("GRAFT_APPEARANCE__THEME", "graft-light")
    monkeypatch.setenv("GRAFT_SYNTH__MAX_RETRIES", "99")
    app = make_app(remember=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await ready(pilot)
        entries = await wait_until(pilot, lambda: [e for e in app.main.event_log.entries if e.startswith("settings: ")])
        assert entries == ["settings: GRAFT_SYNTH__MAX_RETRIES: Input should be less than or equal to 20; ignored"]
        assert app.theme == "graft-light" and app.settings.synth.max_retries == 5
