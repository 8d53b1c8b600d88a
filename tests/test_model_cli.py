"""`graft run` and `graft eval` against model services that misbehave: real processes, scripted servers.

The scripted Anthropic and Ollama servers (tests/llm_servers.py) run in this process; `graft run`
and `graft eval` are spawned as an operator runs them, with ANTHROPIC_BASE_URL / OLLAMA_HOST
pointing at them. Every run is bounded (subprocess timeouts), and the time a bounded wait takes
is measured.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

from console.log import read_events
from polling import wait_for
from tests.llm_servers import AnthropicServer, Hang, OllamaServer, Raw, chat, message, text, tool_use
from tests.trees import act, seq

KEY = "sk-ant-test"
BAD = {"root": seq(act("navigate", target_location="pantri"), act("detect", object="bread"), act("pick", object="bread"))}
SUITES = Path(__file__).resolve().parent.parent / "suites"


def environment(tmp_path: Path, **extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("ANTHROPIC_API_KEY", "ANTHROPIC_BASE_URL", "OLLAMA_HOST")}
    env.update(GRAFT_CONFIG_DIR=str(tmp_path / "config"), GRAFT_DATA_DIR=str(tmp_path / "data"),
               GRAFT_MODEL__BACKOFF_S="0.05", GRAFT_MODEL__BACKOFF_MAX_S="0.2", GRAFT_MODEL__RETRY_AFTER_CAP_S="0.3",
               **extra)
    return env


def claude_env(tmp_path: Path, server: AnthropicServer) -> dict[str, str]:
    return environment(tmp_path, ANTHROPIC_API_KEY=KEY, ANTHROPIC_BASE_URL=server.url)


def graft(args: list[str], env: dict[str, str], timeout: float = 120) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "graft", *args], capture_output=True, text=True, timeout=timeout,
                          stdin=subprocess.DEVNULL, env=env)


def test_a_hanging_model_with_model_timeout_5_ends_in_about_5_s_as_timeout(tmp_path: Path) -> None:
    log = tmp_path / "session.jsonl"
    with AnthropicServer([Hang(120)]) as server:
        started = time.monotonic()
        done = graft(["run", "Go to the office.", "--synth", "claude", "--model-timeout", "5", "--json",
                      "--log", str(log)], claude_env(tmp_path, server))
        elapsed = time.monotonic() - started
        synthesis = next(e for e in read_events(log) if e.kind == "synthesis_finished")
    record = json.loads(done.stdout)
    assert done.returncode == 7, done.stderr
    assert record["outcome"] == "timeout" and "did not answer within 5 s" in record["reason"]
    assert record["model_error"]["service"] == "Anthropic API" and record["model_error"]["error_type"] == "timeout"
    assert "Traceback" not in done.stderr
    assert synthesis.data["ms"] < 7000, synthesis.data
    assert elapsed < 25, f"graft run took {elapsed:.1f} s (robot start-up included)"


@pytest.mark.parametrize("reply", ["html", "null usage"])
def test_a_malformed_reply_is_an_outcome_never_a_traceback_or_exit_1(tmp_path: Path, reply: str) -> None:
    log = tmp_path / "session.jsonl"
    broken = message(text("hello"))
    broken["usage"] = None
    entry = Raw(200, b"<html><body>It works!</body></html>", "text/html") if reply == "html" else broken
    with AnthropicServer([entry]) as server:
        done = graft(["run", "Go to the office.", "--synth", "claude", "--json", "--log", str(log)],
                     claude_env(tmp_path, server))
    assert "Traceback" not in done.stderr and done.returncode != 1, done.stderr
    record = json.loads(done.stdout)
    if reply == "html":
        assert done.returncode == 7 and record["outcome"] == "model_error"
        assert "ANTHROPIC_BASE_URL" in record["reason"] and record["model_error"]["status"] == 200
    else:
        assert done.returncode == 6 and record["outcome"] == "chat_only" and record["usage"] == {}
    kinds = [e.kind for e in read_events(log)]
    assert "synthesis_finished" in kinds and "model_reply" in kinds


def test_the_live_view_shows_the_model_calls_and_the_waits(tmp_path: Path) -> None:
    overloaded = Raw.json(529, {"type": "error", "error": {"type": "overloaded_error", "message": "Overloaded"}})
    with AnthropicServer([overloaded, message(text("REFUSE: the robot cannot sing"))]) as server:
        done = graft(["run", "Sing.", "--synth", "claude", "--no-log"], claude_env(tmp_path, server))
    assert done.returncode == 3, done.stderr
    assert "asking claude-sonnet-4-6 (turn 1, up to 8192 tokens)…" in done.stdout
    assert "Anthropic API overloaded, retrying in 0 s (2/5)" in done.stdout
    assert "refused: the robot cannot sing" in done.stderr


def test_model_names_the_model_asked(tmp_path: Path) -> None:
    with OllamaServer([chat("REFUSE: no singing")], models=("qwen3:8b",)) as server:
        done = graft(["run", "Sing.", "--synth", "ollama", "--model", "qwen3:8b", "--json", "--no-log"],
                     environment(tmp_path, OLLAMA_HOST=server.url))
        asked = server.calls[0]["model"]
    assert done.returncode == 3 and asked == "qwen3:8b", done.stdout + done.stderr


def test_a_base_url_ending_in_v1_is_explained_without_suggesting_a_missing_option(tmp_path: Path) -> None:
    done = graft(["run", "Go to the office.", "--synth", "claude", "--json", "--no-log"],
                 environment(tmp_path, ANTHROPIC_API_KEY=KEY, ANTHROPIC_BASE_URL="http://127.0.0.1:9/v1"))
    record = json.loads(done.stdout)
    assert done.returncode == 2 and "ends in /v1" in record["reason"] and "set it to http://127.0.0.1:9" in record["reason"]


@pytest.mark.skipif(not Path("/proc").exists(), reason="signals a real process")
def test_ctrl_c_while_waiting_for_the_model_keeps_the_tokens_and_attempts(tmp_path: Path) -> None:
    log = tmp_path / "session.jsonl"
    script = [message(tool_use("validate_bt", {"bt": BAD, "format": "json"}), input_tokens=3333), Hang(120)]
    with AnthropicServer(script) as server:
        run = subprocess.Popen([sys.executable, "-m", "graft", "run", "Bring me the bread.", "--synth", "claude",
                                "--json", "--log", str(log)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               stdin=subprocess.DEVNULL, text=True, env=claude_env(tmp_path, server))
        try:
            wait_for(lambda: len(server.calls) >= 2, timeout=60, what="the second model call")
            run.send_signal(signal.SIGINT)
            out, err = run.communicate(timeout=30)
        finally:
            run.kill()
    assert run.returncode == 130 and "Traceback" not in err, err
    record = json.loads(out)
    assert record["outcome"] == "interrupted" and record["attempts"] == 1
    assert record["usage"]["input_tokens"] == 3333
    finished = [e.data for e in read_events(log) if e.kind == "synthesis_finished"]
    assert finished and finished[-1]["kind"] == "interrupted" and finished[-1]["usage"]["input_tokens"] == 3333


def test_eval_of_the_ooc_suite_against_a_chat_only_model_scores_no_refusals(tmp_path: Path) -> None:
    """The paper counts chat responses as a failure of their own: a model that only chats must not
    score 10/10 on the out-of-contract suite. One task meets an API error: the evaluation goes on."""
    out = tmp_path / "ooc.json"
    report = tmp_path / "ooc.md"
    failing = Raw.json(500, {"type": "error", "error": {"type": "api_error", "message": "Internal server error"}})
    script: list[Any] = [failing] * 5 + [message(text("What a lovely idea! I hope everyone enjoys it."))]
    with AnthropicServer(script, repeat=True) as server:
        done = graft(["eval", str(SUITES / "ooc.yaml"), "--synth", "claude", "--json", str(out), "--report",
                      str(report)], claude_env(tmp_path, server), timeout=300)
    assert done.returncode == 0, done.stderr
    record = json.loads(out.read_text())
    failures = [task["failure"] for task in record["tasks"]]
    assert record["refused"] == 0 and record["success"] == 0.0
    assert failures[0] == "model_error" and set(failures[1:]) == {"chat_only"}, failures
    assert record["failures"]["chat_only"] == len(failures) - 1 and record["failures"]["model_error"] == 1
    first = record["tasks"][0]["model_error"]
    assert (first["status"], first["error_type"]) == (500, "api_error")
    assert record["usage"]["input_tokens"] == 100 * (len(failures) - 1)
    assert record["cost_usd"] == round(len(failures[1:]) * (100 * 3.0 + 20 * 15.0) / 1e6, 6)
    markdown = report.read_text()
    assert "## The model did not finish (not refusals)" in markdown and "chat_only" in markdown
    assert "## Tokens" in markdown and "cost (USD)" in markdown


def test_the_readme_outcome_table_is_the_code_s() -> None:
    from console.agent.loop import OUTCOMES
    from console.cli import EXIT_BY_OUTCOME

    readme = (Path(__file__).resolve().parent.parent / "README.md").read_text(encoding="utf-8")
    rows = {line.split("|")[1].strip().strip("`").split("`")[0]: line.split("|")[3].strip()
            for line in readme.splitlines() if line.startswith("| `") and line.count("|") == 4}
    for kind in OUTCOMES:
        if kind in ("valid", "error"):
            continue
        assert kind in rows, kind
        assert rows[kind] == str(EXIT_BY_OUTCOME[kind]), (kind, rows[kind])


@pytest.mark.skipif(not Path("/proc").exists(), reason="signals a real process")
def test_ctrl_c_in_eval_writes_the_finished_tasks_and_their_tokens(tmp_path: Path) -> None:
    out = tmp_path / "ooc.json"
    script: list[Any] = [message(text("Nice weather today.")) for _ in range(3)] + [Hang(120)]
    with AnthropicServer(script) as server:
        run = subprocess.Popen([sys.executable, "-m", "graft", "eval", str(SUITES / "ooc.yaml"), "--synth", "claude",
                                "--json", str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               stdin=subprocess.DEVNULL, text=True, env=claude_env(tmp_path, server))
        try:
            wait_for(lambda: len(server.calls) >= 4, timeout=90, what="the fourth task's model call")
            run.send_signal(signal.SIGINT)
            _, err = run.communicate(timeout=60)
        finally:
            run.kill()
    assert run.returncode == 130 and "Traceback" not in err, err
    record = json.loads(out.read_text())
    assert record["incomplete"].startswith("interrupted") and record["count"] == 3
    assert [t["failure"] for t in record["tasks"]] == ["chat_only"] * 3
    assert record["usage"]["input_tokens"] == 300
