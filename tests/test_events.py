"""The typed events: every kind goes through the session log and comes back out of replay as the
same model with the same data; logs written before the kinds were typed still replay."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest
from pydantic import ValidationError

from console.events import (EVENT_ADAPTER, KINDS, SCHEMA_VERSION, Decision, ExecutionFinished, SessionEvent,
                            SynthesisFinished, Tick, UnknownEvent, event_from)
from console.log import SessionLog, read_events
from console.replay import describe_event, headless, load

OLD_LOG = Path(__file__).parent / "data" / "console-session.jsonl"


def sample(model: type[SessionEvent]) -> SessionEvent:
    """An event of this kind with a key its model does not name (a newer writer's), and a tick
    that changed something (replay drops the idle ones)."""
    if model is Tick:
        return Tick(tick=3, statuses={"root": "RUNNING"}, elapsed_ms=1.5)
    return model(note_from_a_newer_writer="kept")


@pytest.mark.parametrize("kind", sorted(KINDS))
def test_every_kind_round_trips_through_the_log_and_replay(tmp_path: Path, kind: str) -> None:
    event = sample(KINDS[kind])
    path = tmp_path / "session.jsonl"
    with SessionLog(path, sync=False) as log:
        log.append(event)
    line = json.loads(path.read_text(encoding="utf-8"))
    assert line["v"] == SCHEMA_VERSION and line["kind"] == kind
    [replayed] = load(path)
    typed = replayed.typed()
    assert type(typed) is KINDS[kind] and typed.data() == event.data() and typed == event
    assert describe_event(typed) == describe_event(event)
    assert headless(path, out=io.StringIO()) == 0


def test_the_union_discriminates_on_kind() -> None:
    schema = EVENT_ADAPTER.json_schema()
    assert set(schema["discriminator"]["mapping"]) == set(KINDS)
    assert isinstance(EVENT_ADAPTER.validate_python({"kind": "tick", "tick": 1}), Tick)


def test_a_synthesis_outcome_is_logged_as_the_data_kind() -> None:
    finished = SynthesisFinished(outcome="never_valid", attempts=6, reason="gave up")
    assert finished.data() == {"kind": "never_valid", "attempts": 6, "reason": "gave up"}
    assert event_from("synthesis_finished", finished.data()) == finished


def test_the_old_names_of_graft_run_are_read_as_todays() -> None:
    result = event_from("result", {"status": "SUCCESS", "ticks": 4, "runtime_ms": 12.0, "interrupted": False})
    assert isinstance(result, ExecutionFinished) and result.status == "SUCCESS"
    assert describe_event(result) == "result: SUCCESS:  (4 ticks, 12 ms)"
    decision = event_from("decision", {"decision": "execute", "tree_id": "abc", "confirmed_by": "--yes"})
    assert isinstance(decision, Decision) and decision.choice == "execute" and decision.confirmed_by == "--yes"
    assert describe_event(decision) == "operator: Execute"


def test_an_old_console_log_replays_without_a_skipped_line() -> None:
    events = load(OLD_LOG)
    assert events and all(e.kind in KINDS for e in events)
    assert not [e for e in events if "skipped_line" in e.data]
    assert any(isinstance(e.typed(), ExecutionFinished) for e in events)


def test_a_kind_of_a_newer_version_is_kept_and_shown_nowhere(tmp_path: Path) -> None:
    path = tmp_path / "newer.jsonl"
    path.write_text(json.dumps({"v": 9, "seq": 1, "t": 1.0, "kind": "hologram", "data": {"x": 1}}) + "\n")
    [event] = read_events(path)
    typed = event.typed()
    assert isinstance(typed, UnknownEvent) and typed.kind == "hologram" and describe_event(typed) is None


def test_data_of_the_wrong_shape_is_a_validation_error() -> None:
    with pytest.raises(ValidationError):
        event_from("execution_finished", {"world_after": "dining"})
    with pytest.raises(ValidationError):
        event_from("attempt_errors", {"n": 1, "errors": "boom"})
