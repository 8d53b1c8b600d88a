"""A tiny Unicode braille canvas: each character cell holds 2×4 dots (U+2800..U+28FF).

Dots carry a layer number; a cell takes the style of the highest layer drawn in it, so the
robot stays visible over walls. Text can be stamped over cells (labels).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

from rich.text import Text

# Bit of each dot in a braille cell, indexed [row][column].
_DOT_BITS = ((0x01, 0x08), (0x02, 0x10), (0x04, 0x20), (0x40, 0x80))


class BrailleCanvas:
    """A ``columns × rows`` character grid addressed in dots (``2·columns × 4·rows``)."""

    #: Dots drawn at this layer or above show through stamped text (the robot over a label).
    TOP_LAYER = 5

    def __init__(self, columns: int, rows: int) -> None:
        self.columns = max(1, columns)
        self.rows = max(1, rows)
        self.width = self.columns * 2
        self.height = self.rows * 4
        self._bits = [[0] * self.columns for _ in range(self.rows)]
        self._layer = [[-1] * self.columns for _ in range(self.rows)]
        self._style = [[""] * self.columns for _ in range(self.rows)]
        self._text: dict[tuple[int, int], tuple[str, str]] = {}

    def dot(self, x: float, y: float, style: str = "", layer: int = 0) -> None:
        """Set the dot at (x, y), dot coordinates with y growing downwards."""
        ix, iy = int(round(x)), int(round(y))
        if not (0 <= ix < self.width and 0 <= iy < self.height):
            return
        column, row = ix // 2, iy // 4
        self._bits[row][column] |= _DOT_BITS[iy % 4][ix % 2]
        if layer >= self._layer[row][column]:
            self._layer[row][column] = layer
            self._style[row][column] = style

    def line(self, x0: float, y0: float, x1: float, y1: float, style: str = "", layer: int = 0,
             skip: Callable[[float, float], bool] | None = None) -> None:
        steps = int(max(abs(x1 - x0), abs(y1 - y0))) + 1
        for i in range(steps + 1):
            t = i / steps
            x, y = x0 + (x1 - x0) * t, y0 + (y1 - y0) * t
            if skip is None or not skip(x, y):
                self.dot(x, y, style, layer)

    def polygon(self, points: Sequence[tuple[float, float]], style: str = "", layer: int = 0,
                skip: Callable[[float, float], bool] | None = None) -> None:
        """The outline of a polygon; ``skip(x, y)`` leaves out dots (e.g. those inside a room)."""
        if len(points) < 2:
            return
        for (x0, y0), (x1, y1) in zip(points, [*points[1:], points[0]]):
            self.line(x0, y0, x1, y1, style, layer, skip)

    def disc(self, cx: float, cy: float, radius: float, style: str = "", layer: int = 0) -> None:
        r = max(radius, 0.5)
        for iy in range(int(math.floor(cy - r)), int(math.ceil(cy + r)) + 1):
            for ix in range(int(math.floor(cx - r)), int(math.ceil(cx + r)) + 1):
                if (ix - cx) ** 2 + (iy - cy) ** 2 <= r * r + 0.25:
                    self.dot(ix, iy, style, layer)

    def text(self, column: int, row: int, text: str, style: str = "") -> None:
        """Stamp characters over cells starting at (column, row), clipped to the canvas."""
        if not 0 <= row < self.rows:
            return
        for offset, char in enumerate(text):
            c = column + offset
            if 0 <= c < self.columns:
                self._text[(c, row)] = (char, style)

    def free(self, column: int, row: int, length: int, gap: int = 1) -> bool:
        """No dots and no stamped text in ``length`` cells from (column, row), nor ``gap`` cells
        either side of them (so two labels never run into each other)."""
        if not (0 <= row < self.rows and 0 <= column and column + length <= self.columns):
            return False
        for c in range(max(0, column - gap), min(self.columns, column + length + gap)):
            if (c, row) in self._text:
                return False
        return all(self._bits[row][c] == 0 for c in range(column, column + length))

    def render(self) -> Text:
        out = Text(no_wrap=True, overflow="crop")
        for row in range(self.rows):
            for column in range(self.columns):
                stamped = self._text.get((column, row))
                if stamped is not None and self._layer[row][column] < self.TOP_LAYER:
                    out.append(stamped[0], style=stamped[1])
                else:
                    out.append(chr(0x2800 + self._bits[row][column]), style=self._style[row][column])
            if row < self.rows - 1:
                out.append("\n")
        return out

    def plain(self) -> str:
        return self.render().plain


def inside(x: float, y: float, polygon: Sequence[tuple[float, float]]) -> bool:
    """Even-odd rule: is (x, y) strictly inside the polygon?"""
    result = False
    n = len(polygon)
    for i in range(n):
        (x0, y0), (x1, y1) = polygon[i], polygon[(i + 1) % n]
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            result = not result
    return result
