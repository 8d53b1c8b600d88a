"""The shapes of the logged events that the screens and replay read.

A session log is a file: it may be old, edited, truncated or crafted. Replay checks each event's
data against the shape of its kind before any view sees it, so a list where an object belongs,
a string for ``world_after`` or numbers for ``notes`` is a line reported and skipped, never a
traceback. The models only say what the readers rely on; every other key is allowed (logs of newer
versions keep replaying), and kinds without a model only need their data to be an object.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, ValidationError

Number = int | float


class _Data(BaseModel):
    model_config = ConfigDict(extra="allow")


class _World(_Data):
    robot_pose: dict[str, Number | None] | None = None
    robot_room: str | None = None
    robot_location: str | None = None
    held_object: str | None = None
    held_category: str | None = None
    objects: dict[str, dict[str, Any]] | None = None
    open_locations: list[str] | None = None
    closed_locations: list[str] | None = None
    closed_hallways: list[str] | None = None
    mobile_base: dict[str, Any] | None = None


class _Problem(_Data):
    code: str | None = None
    node: str | None = None
    message: str | None = None
    hint: str | None = None


class _Numbered(_Data):
    n: int = 0


class AttemptSubmitted(_Numbered):
    tree: dict[str, Any] | str | None = None
    by: str | None = None


class AttemptErrors(_Numbered):
    errors: list[_Problem] = []


class AttemptValid(_Numbered):
    tree_id: str | None = None
    warnings: list[_Problem] = []


class Plan(_Data):
    tree: dict[str, Any] | str | None = None
    tree_id: str | None = None
    summary: list[str] = []
    notes: list[str] = []
    intent: list[str] = []
    warnings: list[_Problem] = []


class Tick(_Data):
    tick: Number | None = None
    statuses: dict[str, str] = {}
    blackboard: dict[str, Any] = {}


class Finished(_Data):
    status: str | None = None
    message: str | None = None
    ticks: int | None = None
    runtime_ms: Number | None = None
    statuses: dict[str, str] = {}
    world_before: _World | None = None
    world_after: _World | None = None


class WorldEvent(_Data):
    state: _World | None = None


class WorldChanged(_Data):
    changes: dict[str, Any] | None = None


class Geometry(_Data):
    geometry: dict[str, Any] | None = None


class Contract(_Data):
    view: dict[str, Any] = {}


class Command(_Data):
    prompt: str = ""
    synth: str | None = None


class Notice(_Data):
    message: str | None = None
    level: str | None = None


SHAPES: dict[str, type[_Data]] = {
    "attempt_submitted": AttemptSubmitted, "attempt_errors": AttemptErrors, "attempt_valid": AttemptValid,
    "plan": Plan, "tick": Tick, "execution_finished": Finished, "result": Finished, "world": WorldEvent,
    "world_reset": WorldEvent, "world_changed": WorldChanged, "geometry": Geometry, "contract": Contract,
    "command": Command, "notice": Notice,
}


def shape_problem(kind: str, data: dict[str, Any]) -> str | None:
    """Why ``data`` is not the shape a ``kind`` event has (None when it is, or the kind has none)."""
    shape = SHAPES.get(kind)
    if shape is None:
        return None
    try:
        shape.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(part) for part in first["loc"]) or "data"
        more = f" (+{exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
        return f"{where}: {first['msg']}{more}"
    return None
