"""One model call, bounded and honest: a wall-clock deadline, one retry policy, errors said plainly.

Both tool-using backends (Claude, Ollama) call their model service through :func:`call_model`.
The SDKs' own retries are switched off so that there is one policy for both: exponential backoff
with jitter, a bounded number of tries, a ``retry-after`` obeyed up to a cap, and every try inside
the call's wall-clock deadline (``asyncio.timeout`` around the SDK call, so a server that never
answers, or trickles a byte a second past every per-read timeout, still ends the call in time).
Each wait is announced as a ``model_retry`` event before it starts, so the operator sees it live.

A call that cannot succeed raises :class:`ModelFailure`, which ends the synthesis with an outcome
(``model_error`` or ``timeout``) instead of a traceback. What a backend's exceptions mean is its
own business: it passes a ``classify`` function that turns one into a :class:`ServiceTrouble`.
"""

from __future__ import annotations

import asyncio
import random
import time
from collections.abc import Awaitable, Callable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, Literal, TypeVar

import yaml
from pydantic import BaseModel

from console.backoff import backoff_s as jittered_backoff_s
from console.events import EventSink, ModelRetry
from console.settings import ModelSettings

T = TypeVar("T")
FailureKind = Literal["model_error", "timeout"]
WORDING_FILE = Path(__file__).with_name("modelcall.yaml")


class ModelError(BaseModel):
    """What went wrong with the model service, as the record and the log keep it."""

    service: str
    """Which service: "Anthropic API", "Ollama server at http://...", "Claude Code"."""
    status: int | None = None
    """The HTTP status the service answered (None: no answer, or not an HTTP error)."""
    error_type: str | None = None
    """The service's own error type (overloaded_error, rate_limit_error, ...), or the exception's
    type name for a reply that could not be read."""
    message: str = ""
    """One line: what happened."""


class ModelFailure(Exception):
    """The model call cannot succeed: the synthesis ends with ``kind`` and this error."""

    def __init__(self, kind: FailureKind, error: ModelError) -> None:
        super().__init__(error.message)
        self.kind = kind
        self.error = error


@dataclass(frozen=True)
class ServiceTrouble:
    """A backend's reading of one failed try."""

    message: str
    retryable: bool = False
    status: int | None = None
    error_type: str | None = None
    retry_after_s: float | None = None
    timeout: bool = False
    """The service (or the SDK's per-read timer) gave up waiting: the outcome is ``timeout``."""


@lru_cache(maxsize=1)
def wording() -> dict[str, Any]:
    with WORDING_FILE.open(encoding="utf-8") as fh:
        return yaml.safe_load(fh)


def trouble_word(status: int | None, error_type: str | None = None) -> str:
    """"overloaded", "rate limited", ...: how a failed try is said in the retry line."""
    words = wording()
    by_type = words.get("error_types") or {}
    if error_type and error_type in by_type:
        return str(by_type[error_type])
    by_status = words.get("statuses") or {}
    if status is not None and status in by_status:
        return str(by_status[status])
    return str(words["connection"] if status is None else words["other_status"]).format(status=status)


def retry_line(service: str, trouble: str, wait_s: float, attempt: int, attempts: int) -> str:
    return str(wording()["retry"]).format(service=service, trouble=trouble, wait=f"{wait_s:.0f}",
                                          attempt=attempt, attempts=attempts)


def backoff_s(retry: int, policy: ModelSettings, rng: random.Random | None = None) -> float:
    """The wait before retry number ``retry`` (1, 2, ...): exponential, capped, with full jitter
    over its upper half so that many clients do not come back at the same moment."""
    return jittered_backoff_s(retry, policy.backoff_s, policy.backoff_max_s, rng)


def wait_before_retry(trouble: ServiceTrouble, retry: int, policy: ModelSettings) -> float:
    """The backoff, or the service's ``retry-after`` when it asks for longer (up to the cap)."""
    wait = backoff_s(retry, policy)
    if trouble.retry_after_s is not None and trouble.retry_after_s > 0:
        wait = max(wait, min(trouble.retry_after_s, policy.retry_after_cap_s))
    return min(wait, max(policy.retry_after_cap_s, policy.backoff_max_s))


async def call_model(attempt: Callable[[], Awaitable[T]], *, service: str, policy: ModelSettings,
                     classify: Callable[[BaseException], ServiceTrouble], on_event: EventSink,
                     timeout_s: float | None = None) -> T:
    """``attempt()`` until it answers, within ``timeout_s`` (default: the policy's) wall-clock
    seconds for all the tries and waits together. Raises :class:`ModelFailure` otherwise; a
    cancellation (Ctrl-C) passes through untouched."""
    limit = float(timeout_s if timeout_s is not None else policy.timeout_s or 180.0)
    deadline = time.monotonic() + limit
    tries = policy.retries + 1
    last: ServiceTrouble | None = None
    for n in range(1, tries + 1):
        left = deadline - time.monotonic()
        try:
            async with asyncio.timeout(max(left, 0.001)):
                return await attempt()
        except TimeoutError as exc:
            if time.monotonic() < deadline - 0.01:
                trouble = _read(classify, exc, service)  # a TimeoutError of the SDK's own, before our deadline
            else:
                message = str(wording()["deadline"]).format(service=service, seconds=f"{limit:g}",
                                                            tries="" if n == 1 else f"; {n} tries")
                if last is not None:
                    message += str(wording()["after"]).format(trouble=last.message)
                raise ModelFailure("timeout", ModelError(service=service, status=last.status if last else None,
                                                         error_type="timeout", message=message)) from None
        except Exception as exc:  # noqa: BLE001 - every failure is read by the backend's classify
            trouble = _read(classify, exc, service)
        last = trouble
        error = ModelError(service=service, status=trouble.status, error_type=trouble.error_type,
                           message=trouble.message)
        if trouble.timeout:
            raise ModelFailure("timeout", error)
        if not trouble.retryable or n == tries:
            if trouble.retryable and n > 1:
                error.message += str(wording()["gave_up"]).format(tries=n)
            raise ModelFailure("model_error", error)
        wait = wait_before_retry(trouble, n, policy)
        if time.monotonic() + wait >= deadline:
            error.message += str(wording()["no_time"]).format(seconds=f"{limit:g}", tries=n)
            raise ModelFailure("model_error", error)
        on_event(ModelRetry(service=service, status=trouble.status, error_type=trouble.error_type,
                            message=trouble.message, wait_s=round(wait, 2), attempt=n + 1, attempts=tries,
                            line=retry_line(service, trouble_word(trouble.status, trouble.error_type),
                                            wait, n + 1, tries)))
        await asyncio.sleep(wait)
    raise AssertionError("unreachable: the last try returns or raises")


def _read(classify: Callable[[BaseException], ServiceTrouble], exc: BaseException, service: str) -> ServiceTrouble:
    """The backend's reading of ``exc``; if reading it fails too, the exception as it is."""
    try:
        return classify(exc)
    except Exception:  # noqa: BLE001 - a failure report must not fail
        error = unexpected(service, exc)
        return ServiceTrouble(error.message, error_type=error.error_type)


def unexpected(service: str, exc: BaseException) -> ModelError:
    """An exception nobody expected inside a backend, as a one-line model error (never a traceback)."""
    detail = " ".join(str(exc).split())[:300]
    return ModelError(service=service, error_type=type(exc).__name__,
                      message=f"{service}: unexpected {type(exc).__name__}" + (f": {detail}" if detail else ""))


def cap_text(text: str | None, limit: int) -> str | None:
    """``text`` cut to ``limit`` characters, saying how much was left out."""
    if text is None or len(text) <= limit:
        return text
    return text[:limit].rstrip() + f" … (+{len(text) - limit} characters)"


def with_overrides(limits: ModelSettings | None, call_timeout_s: float, **fields: Any) -> ModelSettings:
    """The limits (default: the settings' defaults) with the fields given here set (None: kept),
    and ``call_timeout_s`` (the backend's own) where they set no limit for one call."""
    base = limits if limits is not None else ModelSettings()
    changes = {key: value for key, value in fields.items() if value is not None}
    if changes.get("timeout_s", base.timeout_s) is None:
        changes["timeout_s"] = call_timeout_s
    return base.model_copy(update=changes) if changes else base


def check_request_size(messages: Any, policy: ModelSettings, service: str) -> int:
    """The conversation's size in bytes of JSON; past ``max_request_bytes`` it is not sent again
    (a flood of tool calls or huge texts would otherwise grow every request)."""
    import json

    size = len(json.dumps(messages, ensure_ascii=False, default=str).encode("utf-8", "replace"))
    if size > policy.max_request_bytes:
        raise ModelFailure("model_error", ModelError(
            service=service, error_type="request_too_large",
            message=f"the conversation has grown to {size / 1e6:.1f} MB, past the {policy.max_request_bytes / 1e6:.1f} MB "
                    f"a request may hold; not sent"))
    return size


PRICES_FILE = Path(__file__).with_name("prices.yaml")
_PRICE_KEYS = {"input_tokens": "input", "output_tokens": "output", "cache_read_input_tokens": "cache_read",
               "cache_creation_input_tokens": "cache_write"}


@lru_cache(maxsize=1)
def prices() -> dict[str, dict[str, float]]:
    with PRICES_FILE.open(encoding="utf-8") as fh:
        return {str(k): {str(kk): float(vv) for kk, vv in v.items()} for k, v in (yaml.safe_load(fh) or {}).items()}


def cost_of(model: str | None, usage: dict[str, int]) -> float | None:
    """What ``usage`` cost on ``model`` in USD (prices.yaml), or None when its price is not known."""
    if not model or not usage:
        return None
    matches = [key for key in prices() if model.startswith(key)]
    if not matches:
        return None
    price = prices()[max(matches, key=len)]
    total = sum(usage.get(key, 0) * price.get(name, 0.0) for key, name in _PRICE_KEYS.items()) / 1e6
    return round(total, 6)
