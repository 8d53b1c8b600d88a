"""What the robot's own state tells the offline synthesizer before it plans.

Read from the robot's get_world_state answer (over MCP, like everything else the console knows):
where the robot stands — so "come back here" and "return to where you started" have a place —,
what it holds, and which furniture is closed, so a search of a closed cupboard opens it first.
Where objects are is *not* read from it: like the paper's agents, the synthesizer learns that only
by searching, so a tree still works when the world has changed since.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class RobotState:
    """The robot as it is when the command is given; every field may be unknown."""

    place: str | None = None
    """The location (or spawn) it stands at, else its room."""
    room: str | None = None
    holding: str | None = None
    """Category of the held object."""
    closed: frozenset[str] = field(default_factory=frozenset)
    """Locations that are closed now (opening them is part of reaching into them)."""

    @classmethod
    def from_world(cls, world: dict[str, Any] | None) -> RobotState:
        if not world:
            return cls()
        return cls(place=world.get("robot_location") or world.get("robot_room"), room=world.get("robot_room"),
                   holding=world.get("held_category"), closed=frozenset(world.get("closed_locations") or ()))

    def is_closed(self, place: str, spawn_parents: dict[str, str]) -> bool:
        """A location, or the spawn of one, that is closed."""
        return place in self.closed or spawn_parents.get(place) in self.closed
