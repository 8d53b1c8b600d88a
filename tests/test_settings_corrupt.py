"""A config file that cannot be read, or holds invalid values, never crashes the console: one line
names the file and the problem, and the console starts with every valid part of it."""

from __future__ import annotations

from pathlib import Path

import pytest

from app_helpers import ready, wait_until
from console.app import make_app
from console.settings import load_settings

CASES = {
    "not-utf8": (b"[appearance]\ntheme = 'graft-\xff\xfe'\n", "not UTF-8 text"),
    "nested-200k": (b"a = " + b"[" * 200_000, "nested too deeply"),
    "garbage": (b"\x00\x01 this is not toml at all ]]]", "not TOML"),
    "wrong-shape": (b"appearance = 3\n", "appearance: Input should be a valid dictionary"),
}


@pytest.mark.parametrize("content, problem", CASES.values(), ids=CASES.keys())
def test_an_unreadable_config_is_one_line_naming_the_file(tmp_path: Path, content: bytes, problem: str) -> None:
    path = tmp_path / "config.toml"
    path.write_bytes(content)
    settings = load_settings(path, environ={})
    assert len(settings.problems) == 1, settings.problems
    line = settings.problems[0]
    assert line.startswith(f"{path}: ") and problem in line and "\n" not in line, line
    assert settings.appearance.theme == "graft-dark"


def test_the_valid_parts_of_a_config_are_kept(tmp_path: Path) -> None:
    path = tmp_path / "config.toml"
    path.write_text("[appearance]\ntheme = 'graft-light'\n[robot]\nrealtime = 'sometimes'\nrobot = 'panther'\n"
                    "[synth]\nmax_retries = 99\nintent_check = false\nhistory_size = 10\n", encoding="utf-8")
    settings = load_settings(path, environ={})
    assert settings.appearance.theme == "graft-light" and settings.robot.robot == "panther"
    assert settings.synth.intent_check is False
    assert settings.robot.realtime is True and settings.synth.max_retries == 5, "invalid values keep their default"
    assert [line.split(": ", 2)[1] for line in settings.problems] == ["[robot] realtime", "[synth] max_retries"]


def test_a_missing_config_is_no_problem(tmp_path: Path) -> None:
    assert load_settings(tmp_path / "absent.toml", environ={}).problems == []


@pytest.mark.parametrize("case", ["not-utf8", "nested-200k", "mixed"])
async def test_the_console_starts_and_says_what_was_wrong(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                          case: str) -> None:
    config = tmp_path / "config"
    config.mkdir()
    content = CASES[case][0] if case in CASES else (
        b"[appearance]\ntheme = 'graft-light'\n[robot]\nrealtime = 'sometimes'\n")
    (config / "config.toml").write_bytes(content)
    monkeypatch.setenv("GRAFT_CONFIG_DIR", str(config))
    monkeypatch.setenv("GRAFT_DATA_DIR", str(tmp_path / "data"))
    app = make_app(remember=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await ready(pilot)
        entries = await wait_until(pilot, lambda: [e for e in app.main.event_log.entries if e.startswith("settings: ")])
        assert all(str(config / "config.toml") in entry for entry in entries), entries
        if case == "mixed":
            assert app.theme == "graft-light", "the valid part is used"
            assert entries == [f"settings: {config / 'config.toml'}: [robot] realtime: Input should be a valid "
                               "boolean, unable to interpret input; using the default"]
