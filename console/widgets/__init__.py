"""The console's widgets: each holds part of the screen state and updates it from events."""

from console.widgets.attempts import AttemptsPanel
from console.widgets.command_input import CommandInput, VocabularySuggester
from console.widgets.event_log import EventLog
from console.widgets.status_line import StatusLine
from console.widgets.tree_view import BTView
from console.widgets.world import WorldMap, WorldPanel

__all__ = ["AttemptsPanel", "BTView", "CommandInput", "EventLog", "StatusLine", "VocabularySuggester",
           "WorldMap", "WorldPanel"]
