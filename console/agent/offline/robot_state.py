"""What the robot's own state tells the offline synthesizer before it plans.

Read from the robot's get_world_state answer (over MCP, like everything else the console knows):
where the robot stands — so "come back here" and "return to where you started" have a place —,
what it holds, and which furniture is closed, so a search of a closed cupboard opens it first.

Where objects rest is read too, but only as a *hint*: the tree still searches and detects before
every pick, so it works when the world has changed since. The hint orders a search the operator left
open (the place the object was last seen first), and gives a place to phrases that name one only
through an object: "wherever the bread is", "next to the soda", "swap the soda and the snacks",
"everything on the desk".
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
    objects: tuple[tuple[str, str, str], ...] = ()
    """(instance name, category, spawn) of every object resting somewhere (held ones are not listed)."""

    @classmethod
    def from_world(cls, world: dict[str, Any] | None) -> RobotState:
        if not world:
            return cls()
        return cls(place=world.get("robot_location") or world.get("robot_room"), room=world.get("robot_room"),
                   holding=world.get("held_category"), closed=frozenset(world.get("closed_locations") or ()),
                   objects=tuple(sorted((str(name), str(o.get("category")), str(o["location"]))
                                        for name, o in (world.get("objects") or {}).items()
                                        if isinstance(o, dict) and o.get("location"))))

    def places_of(self, thing: str, spawn_parents: dict[str, str]) -> list[str]:
        """The locations where ``thing`` (an instance or a category) rests now, in a stable order."""
        return list(dict.fromkeys(spawn_parents.get(spawn, spawn) for name, kind, spawn in self.objects
                                  if thing in (name, kind)))

    def things_at(self, places: list[str], spawn_parents: dict[str, str]) -> list[str]:
        """The category of each object resting at one of ``places`` (locations or spawns), one entry
        per object, in the order of ``places``."""
        out: list[str] = []
        for place in places:
            out += [kind for _, kind, spawn in self.objects if place in (spawn, spawn_parents.get(spawn))]
        return out

    def is_closed(self, place: str, spawn_parents: dict[str, str]) -> bool:
        """A location, or the spawn of one, that is closed."""
        return place in self.closed or spawn_parents.get(place) in self.closed
