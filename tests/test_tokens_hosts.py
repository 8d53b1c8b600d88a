"""Tokens and Host names: a predictable token is refused however long it is, a token file others
can read is warned about, every bearer comparison is constant-time, and the rebinding check
matches a Host exactly (``localhost:PORT.evil.com`` is not ``localhost:PORT``)."""

from __future__ import annotations

import logging
import secrets
from collections.abc import Iterator
from pathlib import Path

import pytest

from robot.server.auth import TokenError, load_token
from tests.test_server_http import INITIALIZE, MCP_HEADERS, HttpServer, authorized, start_server


@pytest.mark.parametrize("token", ["a" * 16, "a" * 64, "ab" * 16, "abcd" * 8, "0000000000000000x"])
def test_a_predictable_token_is_refused_whatever_its_length(tmp_path: Path, token: str) -> None:
    path = tmp_path / "token"
    path.write_text(token)
    path.chmod(0o600)
    with pytest.raises(TokenError, match="too predictable") as raised:
        load_token(path, environ={})
    assert token not in str(raised.value), "the token is never echoed"
    with pytest.raises(TokenError, match="too predictable"):
        load_token(None, environ={"GRAFT_TOKEN": token})


def test_random_tokens_pass(tmp_path: Path) -> None:
    for _ in range(200):
        token = secrets.token_urlsafe(32)
        assert load_token(None, environ={"GRAFT_TOKEN": token}) == token


def test_a_token_file_others_can_read_is_warned_about(tmp_path: Path, caplog: pytest.LogCaptureFixture) -> None:
    path = tmp_path / "token"
    path.write_text(secrets.token_urlsafe(32))
    path.chmod(0o600)
    with caplog.at_level(logging.WARNING, logger="graft.server.auth"):
        load_token(path, environ={})
    assert not caplog.records
    path.chmod(0o644)
    with caplog.at_level(logging.WARNING, logger="graft.server.auth"):
        token = load_token(path, environ={})
    assert [r.getMessage() for r in caplog.records] == [
        f"the token file {path} can be read by other users (mode 644); restrict it with: chmod 600 {path}"]
    assert token not in caplog.text


def test_the_claude_code_bridge_compares_its_token_in_constant_time() -> None:
    import inspect

    from console.agent import claude_code

    source = inspect.getsource(claude_code._require_bearer)
    assert "compare_digest" in source and "!= expected" not in source


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[HttpServer]:
    running = start_server(tmp_path_factory.mktemp("hosts"))
    yield running
    running.stop()


def _port(server: HttpServer) -> int:
    return int(server.url.rsplit(":", 1)[1].split("/")[0])


@pytest.mark.parametrize("host", ["localhost:{port}.evil.com", "127.0.0.1:{port}.evil.com", "localhost:{port}@evil.com",
                                  "localhost:", b"localhost:\xef\xbc\x91\xef\xbc\x92", "[::1]:{port}.evil", "localhost:{port}:1"])
async def test_a_host_that_only_begins_like_ours_gets_421(server: HttpServer, host: str | bytes) -> None:
    value = host.format(port=_port(server)) if isinstance(host, str) else host  # bytes: non-ASCII digits
    headers = {**MCP_HEADERS, "Host": value}
    async with authorized(server.token) as http:
        response = await http.post(server.url, json=INITIALIZE, headers=headers)
    assert response.status_code == 421, (host, response.status_code, response.text)


async def test_an_origin_that_only_begins_like_ours_gets_403(server: HttpServer) -> None:
    port = _port(server)
    headers = {**MCP_HEADERS, "Host": f"127.0.0.1:{port}", "Origin": f"http://localhost:{port}.evil.com"}
    async with authorized(server.token) as http:
        response = await http.post(server.url, json=INITIALIZE, headers=headers)
    assert response.status_code == 403, response.text


@pytest.mark.parametrize("host", ["127.0.0.1:{port}", "localhost:{port}", "localhost:80"])
async def test_our_own_names_still_pass(server: HttpServer, host: str) -> None:
    headers = {**MCP_HEADERS, "Host": host.format(port=_port(server)), "Origin": f"http://{host.format(port=_port(server))}"}
    async with authorized(server.token) as http:
        response = await http.post(server.url, json=INITIALIZE, headers=headers)
    assert response.status_code == 200, response.text
