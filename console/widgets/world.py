"""The world panel: where the robot is, what it holds, the objects per location, open/closed
places, and a small braille map (rooms, hallways, locations, the robot's pose) that moves as the
robot moves. Everything comes from the robot's get_world_state / get_world_geometry over MCP.
"""

from __future__ import annotations

import math
from typing import Any

from rich.text import Text
from textual.app import ComposeResult
from textual.containers import Vertical
from textual.reactive import reactive
from textual.widget import Widget
from textual.widgets import Static

from console.widgets.braille import BrailleCanvas, inside
from console.world_words import world_lines
from robot.text import printable


class WorldMap(Widget):
    """Rooms, hallways and locations drawn on a braille canvas, with the robot on top."""

    DEFAULT_CSS = "WorldMap { height: 12; }"

    geometry: reactive[dict[str, Any] | None] = reactive(None, layout=False)
    state: reactive[dict[str, Any] | None] = reactive(None, layout=False)

    def render(self) -> Text:
        size = self.content_size
        return self.draw(size.width, size.height)

    def draw(self, columns: int, rows: int) -> Text:
        geometry = self.geometry
        if not geometry or not has_shapes(geometry):
            return Text("(no map: the robot publishes no geometry)" if geometry == {} else "(map: waiting for the robot)",
                        style="dim italic")
        theme = self.app.current_theme
        canvas = BrailleCanvas(columns, rows)
        xmin, ymin, xmax, ymax = _bounds(geometry)
        span_x, span_y = max(xmax - xmin, 1e-6), max(ymax - ymin, 1e-6)
        scale = min((canvas.width - 2) / span_x, (canvas.height - 2) / span_y)
        off_x = (canvas.width - span_x * scale) / 2
        off_y = (canvas.height - span_y * scale) / 2

        def to_dots(x: float, y: float) -> tuple[float, float]:
            return off_x + (x - xmin) * scale, canvas.height - (off_y + (y - ymin) * scale) - 1

        state = self.state or {}
        here = {state.get("robot_location"), _parent_location(state, geometry)}
        rooms = [[to_dots(x, y) for x, y in room["polygon"]] for room in geometry.get("rooms") or []]

        def in_a_room(x: float, y: float) -> bool:
            return any(inside(x, y, room) for room in rooms)

        for hallway in geometry.get("hallways") or []:  # only the stretches between rooms
            canvas.polygon([to_dots(x, y) for x, y in hallway["polygon"]], style=f"{theme.secondary} dim", layer=0,
                           skip=in_a_room)
        for room in geometry.get("rooms") or []:
            canvas.polygon([to_dots(x, y) for x, y in room["polygon"]], style=str(theme.secondary), layer=1)
        for location in geometry.get("locations") or []:
            style = f"bold {theme.accent}" if location["name"] in here else str(theme.primary)
            canvas.polygon([to_dots(x, y) for x, y in location["polygon"]], style=style, layer=2)
        for room in geometry.get("rooms") or []:
            points = room["polygon"]
            if not points:
                continue
            cx = sum(p[0] for p in points) / len(points)
            cy = sum(p[1] for p in points) / len(points)
            dx, dy = to_dots(cx, cy)
            label = str(room["name"])[: max(3, int((max(p[0] for p in points) - min(p[0] for p in points)) * scale / 2) - 1)]
            row, column = int(dy // 4), int(dx // 2) - len(label) // 2
            canvas.text(column, max(0, row - 1), label, style=f"dim {theme.foreground}")
        if not geometry.get("rooms"):  # a navigation base: its waypoints are what the operator names
            label_places(canvas, [(str(location["name"]), *to_dots(*_centre(location["polygon"])))
                                  for location in geometry.get("locations") or [] if location.get("polygon")],
                         style=f"{theme.foreground}", here=here, here_style=f"bold {theme.accent}")
        pose = state.get("robot_pose")
        if pose:
            rx, ry = to_dots(float(pose.get("x", 0)), float(pose.get("y", 0)))
            robot_style = f"bold {theme.accent}"
            canvas.disc(rx, ry, max(2.0, 0.3 * scale), style=robot_style, layer=5)
            yaw = float(pose.get("yaw", 0))
            length = max(3.0, 0.6 * scale)
            canvas.line(rx, ry, rx + math.cos(yaw) * length, ry - math.sin(yaw) * length, style=robot_style, layer=5)
        return canvas.render()


def _centre(points: list[list[float]]) -> tuple[float, float]:
    return sum(p[0] for p in points) / len(points), sum(p[1] for p in points) / len(points)


def label_names(name: str) -> list[str]:
    """A place's name, then shorter spellings of it for a crowded map (vending machine, vending, ven)."""
    words = name.replace("_", " ").split()
    out = [" ".join(words), words[0], words[0][:3]]
    return [label for index, label in enumerate(out) if label and label not in out[:index]]


def label_places(canvas: BrailleCanvas, places: list[tuple[str, float, float]], style: str = "",
                 here: set[Any] | None = None, here_style: str = "") -> list[tuple[str, int, int]]:
    """Stamp each place's name next to its mark, on empty cells only: just above or below it,
    then further away, then a shorter spelling; a name that fits nowhere is left out.
    Returns the labels placed as (text, column, row)."""
    placed: list[tuple[str, int, int]] = []
    for name, x, y in sorted(places, key=lambda p: p[1]):
        column, row = int(x // 2), int(y // 4)
        for label in label_names(name):
            spot = next(((column - len(label) // 2 + shift, row + dy)
                         for dy in (-1, 1, -2, 2, -3, 3) for shift in (0, -2, 2, -4, 4)
                         if canvas.free(column - len(label) // 2 + shift, row + dy, len(label))), None)
            if spot is not None:
                canvas.text(spot[0], spot[1], label, style=here_style if here and name in here else style)
                placed.append((label, *spot))
                break
    return placed


def has_shapes(geometry: dict[str, Any]) -> bool:
    """Anything to draw: rooms (a house), or only a corridor and waypoints (a navigation base)."""
    return any(geometry.get(key) for key in ("rooms", "hallways", "locations"))


def _bounds(geometry: dict[str, Any]) -> tuple[float, float, float, float]:
    bounds = geometry.get("bounds")
    if bounds and (bounds[2] - bounds[0]) > 0 and (bounds[3] - bounds[1]) > 0:
        return tuple(float(b) for b in bounds)  # type: ignore[return-value]
    points = [p for key in ("rooms", "hallways", "locations") for shape in geometry.get(key) or [] for p in shape["polygon"]]
    if not points:
        return 0.0, 0.0, 1.0, 1.0
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    return min(xs), min(ys), max(xs), max(ys)


def _parent_location(state: dict[str, Any], geometry: dict[str, Any]) -> str | None:
    """The location a spawn name (pantry_storage) belongs to, by prefix, for highlighting."""
    spot = state.get("robot_location")
    if not spot:
        return None
    names = sorted((loc["name"] for loc in geometry.get("locations") or []), key=len, reverse=True)
    return next((name for name in names if str(spot).startswith(name)), None)


class WorldPanel(Vertical):
    """The map above, the world in words below, and what the last execution changed."""

    BORDER_TITLE = "world"

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.state: dict[str, Any] | None = None
        self.geometry: dict[str, Any] | None = None
        self.change: list[str] = []

    def compose(self) -> ComposeResult:
        yield WorldMap(id="map")
        yield Static("", id="world-text")

    def on_mount(self) -> None:
        self._render_text()

    def set_geometry(self, geometry: dict[str, Any] | None) -> None:
        self.geometry = geometry
        world_map = self.query_one(WorldMap)
        world_map.geometry = geometry
        world_map.display = bool(geometry and has_shapes(geometry))

    def set_state(self, state: dict[str, Any] | None) -> None:
        if state == self.state:
            return
        self.state = state
        self.query_one(WorldMap).state = state
        self._render_text()

    def set_change(self, change: list[str]) -> None:
        self.change = change
        self._render_text()

    def lines(self) -> list[str]:
        out = world_lines(self.state)
        if self.change:
            out.append("last run: " + "; ".join(self.change))
        return out

    def _render_text(self) -> None:
        if not self.is_mounted:
            return
        theme = self.app.current_theme
        text = Text()
        for index, line in enumerate(map(printable, world_lines(self.state))):
            if index:
                text.append("\n")
            key, sep, rest = line.partition(": ")
            if sep and not line.startswith("  "):
                text.append(key + sep, style=f"bold {theme.primary}")
                text.append(rest, style=f"bold {theme.accent}" if key == "holding" and rest != "nothing" else "")
            else:
                text.append(line)
        if self.change:
            text.append("\nlast run: ", style=f"bold {theme.primary}")
            text.append(printable("; ".join(self.change)), style=str(theme.success))
        self.query_one("#world-text", Static).update(text)
