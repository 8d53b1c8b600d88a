"""The main screen, and its reducer: the screen state is a function of the event stream.

``MainScreen.apply(event)`` is the one place events change what the operator sees: each event
type (console/events.py) has its handler, registered on ``show`` by its annotation, so a kind
is dispatched by its model, not by its name. Live, the app feeds it events from the robot session,
the agent loop and the execution (and logs each one); replay feeds it the same events from a
session log. Nothing else writes to these widgets, so a replayed log reproduces the live screens.

Below NARROW_BELOW columns the two columns do not fit: the screen (Textual's responsive
breakpoints give it the class ``-narrow``) shows one panel at a time — tree and attempts, world,
or events — under a row of tabs, and f4 (or a click on a tab) switches; a new command brings the
tree back, an error the events. Below SHORT_BELOW rows (``-short``) the map and panels are
lower. The layout itself is in console/styles/app.tcss.
"""

from __future__ import annotations

from functools import singledispatchmethod
from typing import Any

from textual import events
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.screen import Screen
from textual.widgets import Label, Tab, Tabs

from console.contract_view import ContractView
from console.events import (AttemptErrors, AttemptSubmitted, AttemptValid, CancelRequested, Command, CommandQueued,
                            Connected, ConnectionFailed, ContractPublished, Decision, Disconnected, ExecutionFinished,
                            ExecutionStarted, Geometry, ModelCall, ModelRetry, Notice, Plan, Reconnected, Refused,
                            RootstocksChanged, SessionEvent, SessionStarted, SynthChanged, SynthesisFinished,
                            SynthesisStarted, Tick, WorldChanged, WorldReset, WorldState, duration)
from console.widgets.attempts import AttemptsPanel
from console.widgets.command_input import CommandInput, example_command
from console.widgets.event_log import EventLog
from console.widgets.footer import Footer
from console.widgets.status_line import StatusLine
from console.widgets.tree_view import BTView
from console.widgets.world import WorldPanel
from console.world_words import world_change


#: Narrower than this (columns), or lower than that (rows), the panels are laid out for a small terminal.
NARROW_BELOW = 100
SHORT_BELOW = 32
#: The panels a narrow screen shows one at a time, in the order f4 goes through them.
VIEWS = ("tree", "world", "events")

#: What the tree's border says when a command ends without a plan (synthesis_finished kinds).
ENDED_WITHOUT_A_PLAN = {"refused": "refused", "never_valid": "no valid tree", "not_started": "not started",
                        "error": "error", "chat_only": "no tree: the model only chatted",
                        "truncated": "no tree: the reply was cut off", "turn_limit": "no tree: out of turns",
                        "model_error": "model error", "timeout": "model timed out", "interrupted": "interrupted"}


class MainScreen(Screen[None]):
    """Command input, tree, attempts, world, event log, status line and footer."""

    BINDINGS = [
        Binding("ctrl+t", "focus_tree", "Tree", id="graft.focus_tree"),
        Binding("ctrl+o", "focus_errors", "Errors", id="graft.focus_errors"),
        Binding("ctrl+l", "focus_command", "Command", id="graft.focus_command", show=False),
        Binding("f4", "next_view", "Panel", id="graft.next_view", show=False),  # said beside the tabs
    ]
    HORIZONTAL_BREAKPOINTS = [(0, "-narrow"), (NARROW_BELOW, "-wide")]
    VERTICAL_BREAKPOINTS = [(0, "-short"), (SHORT_BELOW, "-tall")]

    def __init__(self, history: list[str] | None = None, live: bool = True, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.history = history or []
        self.live = live
        self.contract: ContractView | None = None
        self.plan: dict[str, Any] | None = None
        self.executing = False
        self.synthesizing = False
        self.world_before: dict[str, Any] | None = None

    def compose(self) -> ComposeResult:
        yield StatusLine(id="status")
        with Horizontal(id="views-bar"):
            yield Tabs(*[Tab(view, id=f"view-{view}") for view in VIEWS], id="views")
            yield Label("f4 next panel", id="views-help")
        with Horizontal(id="body"):
            with Vertical(id="left"):
                yield BTView(id="tree")
                yield AttemptsPanel(id="attempts")
            with Vertical(id="right"):
                yield WorldPanel(id="world")
                yield EventLog(id="log")
        yield CommandInput(history=self.history, id="command", disabled=not self.live)
        yield Footer()

    def on_mount(self) -> None:
        self.show_view("tree")
        self.query_one(Tabs).can_focus = False  # f4 and clicks switch; tab stays in the command line
        self.fit(self.app.size.width, self.app.size.height)
        if self.live:
            self.query_one(CommandInput).focus()
        else:
            self.query_one(BTView).focus()

    # --- small terminals -----------------------------------------------------------------

    @property
    def narrow(self) -> bool:
        return self.has_class("-narrow")

    def fit(self, width: int, height: int) -> None:
        """The breakpoint classes for this size (Textual sets them on a resize of the screen on
        top; a screen under a modal catches up here when it comes back)."""
        for breakpoints, dimension in ((self.HORIZONTAL_BREAKPOINTS, width), (self.VERTICAL_BREAKPOINTS, height)):
            chosen = next((name for at, name in sorted(breakpoints or [], reverse=True) if dimension >= at), None)
            for _, name in breakpoints or []:
                self.set_class(name == chosen, name)
        self.query_one(Footer).compact = self.compact_footer()

    def compact_footer(self) -> bool:
        return self.narrow

    def on_screen_resume(self) -> None:
        self.fit(self.app.size.width, self.app.size.height)

    def on_resize(self, event: events.Resize) -> None:
        self.fit(event.size.width, event.size.height)  # (runs before Screen's own breakpoint update)

    @property
    def view(self) -> str:
        return next((view for view in VIEWS if self.has_class(f"-view-{view}")), "tree")

    def show_view(self, view: str) -> None:
        """Which panel a narrow screen shows (a wide one shows them all)."""
        for name in VIEWS:
            self.set_class(name == view, f"-view-{name}")
        tabs = self.query_one(Tabs)
        if tabs.active != f"view-{view}":
            tabs.active = f"view-{view}"

    def action_next_view(self) -> None:
        self.show_view(VIEWS[(VIEWS.index(self.view) + 1) % len(VIEWS)])

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action == "next_view":
            return self.narrow
        return True

    def on_tabs_tab_activated(self, event: Tabs.TabActivated) -> None:
        event.stop()
        if event.tab is not None and event.tab.id:
            self.show_view(event.tab.id.removeprefix("view-"))

    # --- widgets -------------------------------------------------------------------------

    @property
    def bt(self) -> BTView:
        return self.query_one(BTView)

    @property
    def attempts(self) -> AttemptsPanel:
        return self.query_one(AttemptsPanel)

    @property
    def world(self) -> WorldPanel:
        return self.query_one(WorldPanel)

    @property
    def status(self) -> StatusLine:
        return self.query_one(StatusLine)

    @property
    def event_log(self) -> EventLog:
        return self.query_one(EventLog)

    @property
    def command(self) -> CommandInput:
        return self.query_one(CommandInput)

    # --- the reducer ---------------------------------------------------------------------

    def apply(self, event: SessionEvent, t: float | None = None) -> None:
        """Apply one event to the screen (live or replayed)."""
        self.show(event)
        self.event_log.add(event, t)
        if self.narrow:  # one panel at a time: bring the one this event is about
            if isinstance(event, (Command, Plan, ExecutionStarted)):
                self.show_view("tree")
            elif isinstance(event, (ConnectionFailed, Refused, CommandQueued)) or (
                    isinstance(event, Notice) and event.level == "error"):
                self.show_view("events")

    @singledispatchmethod
    def show(self, event: SessionEvent) -> None:
        """What an event changes in the panels, by its type; a kind with no handler here changes
        only the event log."""

    @show.register
    def _on_session_started(self, d: SessionStarted) -> None:
        status = self.status
        status.robot = str(d.robot or status.robot)
        status.transport = str(d.transport or status.transport)
        status.synth = str(d.synth or status.synth)
        status.rootstocks = d.rootstocks
        status.rootstocks_remembered = d.rootstocks_remembered
        status.connection = "connecting" if self.live else "replay"

    @show.register
    def _on_connected(self, d: Connected) -> None:
        self.status.connection = "connected" if self.live else "replay (connected)"

    @show.register
    def _on_reconnected(self, d: Reconnected) -> None:
        self.status.connection = "connected (reconnected)" if self.live else "replay (reconnected)"

    @show.register
    def _on_disconnected(self, d: Disconnected) -> None:
        self.status.connection = "reconnecting" if self.live else "replay (disconnected)"

    @show.register
    def _on_connection_failed(self, d: ConnectionFailed) -> None:
        """The session stopped trying: the header says so (never "connecting" after that)."""
        self._not_connected(d.refused, d.status)

    @show.register
    def _on_refused(self, d: Refused) -> None:
        self._not_connected(True, d.status)

    def _not_connected(self, refused: bool, status: int | None) -> None:
        state = f"refused ({status})" if refused and status else "not connected"
        self.status.connection = state if self.live else f"replay ({state})"
        if self.status.activity.startswith("queued"):
            self.status.activity = ""

    @show.register
    def _on_command_queued(self, d: CommandQueued) -> None:
        self.status.activity = "queued: runs once connected"

    @show.register
    def _on_contract(self, d: ContractPublished) -> None:
        self.contract = ContractView.model_validate(d.view)
        vocabulary = self.contract.vocabulary
        words = [*vocabulary.rooms, *vocabulary.locations, *vocabulary.objects, *vocabulary.categories,
                 *vocabulary.spawns, *vocabulary.hallways, *vocabulary.aliases]
        self.command.set_vocabulary(words)
        self.command.set_example(example_command(vocabulary, self.world.state))
        self.status.robot = self.contract.robot or self.status.robot
        self.status.rootstocks = self.contract.has_rootstocks

    @show.register
    def _on_geometry(self, d: Geometry) -> None:
        self.world.set_geometry(d.geometry or {})

    @show.register
    def _on_world(self, d: WorldState) -> None:
        self._show_world(d.state)

    def _show_world(self, state: dict[str, Any] | None) -> None:
        first = self.world.state is None
        self.world.set_state(state)
        if first and self.contract is not None:  # the example names an object where it is
            self.command.set_example(example_command(self.contract.vocabulary, self.world.state))
        self._show_scenario(state)

    @show.register
    def _on_world_changed(self, d: WorldChanged) -> None:
        """Some fields of the world changed (the robot moved): merged into what is shown."""
        if self.world.state is not None:
            self._show_world({**self.world.state, **(d.changes or {})})

    @show.register
    def _on_world_reset(self, d: WorldReset) -> None:
        self.world.set_change([])
        if d.state:
            self.world.set_state(d.state)
            self._show_scenario(d.state)

    def _show_scenario(self, state: dict[str, Any] | None) -> None:
        """The header names the episode the robot reports (a base's scenario), as it is now."""
        self.status.scenario = str(((state or {}).get("mobile_base") or {}).get("scenario") or "")

    @show.register
    def _on_synth_changed(self, d: SynthChanged) -> None:
        self.status.synth = str(d.synth)

    @show.register
    def _on_rootstocks_changed(self, d: RootstocksChanged) -> None:
        self.status.rootstocks = d.rootstocks
        self.status.rootstocks_remembered = d.remembered and not d.rootstocks

    @show.register
    def _on_command(self, d: Command) -> None:
        self.plan = None
        self.attempts.start(d.prompt, str(d.synth or self.status.synth))
        self.bt.show_tree(None)
        self.bt.border_subtitle = ""  # the last command's tree_id or result is not this one's
        self.world.set_change([])

    @show.register
    def _on_synthesis_started(self, d: SynthesisStarted) -> None:
        self.synthesizing = True
        self.status.activity = f"synthesizing ({d.synth})…"
        if not self.attempts.prompt:
            self.attempts.start(d.prompt, str(d.synth or ""))

    @show.register
    def _on_attempt_submitted(self, d: AttemptSubmitted) -> None:
        self.attempts.submitted(d.n, d.tree, by=str(d.by or "agent"))
        self.bt.show_tree(d.tree, caption=f"attempt {d.n}")
        self.bt.border_subtitle = f"attempt {d.n}"

    @show.register
    def _on_attempt_errors(self, d: AttemptErrors) -> None:
        errors = list(d.errors)
        self.attempts.rejected(d.n, errors)
        self.bt.mark_errors(errors)
        self.bt.border_subtitle = f"attempt {d.n}: rejected"

    @show.register
    def _on_attempt_valid(self, d: AttemptValid) -> None:
        self.attempts.accepted(d.n, d.tree_id, list(d.warnings))
        self.bt.mark_errors([])
        self.bt.border_subtitle = f"attempt {d.n}: valid"

    @show.register
    def _on_model_call(self, d: ModelCall) -> None:
        self.status.activity = f"waiting for {d.model} (turn {d.turn})…"

    @show.register
    def _on_model_retry(self, d: ModelRetry) -> None:
        self.status.activity = str(d.line or "retrying the model call…")

    @show.register
    def _on_synthesis_finished(self, d: SynthesisFinished) -> None:
        self.synthesizing = False
        self.status.activity = ""
        outcome = str(d.outcome)
        self.attempts.finished(outcome, d.reason)
        if outcome in ENDED_WITHOUT_A_PLAN:
            self.bt.border_subtitle = ENDED_WITHOUT_A_PLAN[outcome]

    @show.register
    def _on_plan(self, d: Plan) -> None:
        from console.screens.confirm import ConfirmScreen

        self.plan = d.data()
        if d.tree is not None:
            self.bt.show_tree(d.tree, caption="plan")
            self.bt.border_subtitle = f"tree_id {str(d.tree_id)[:12]}"
        self.status.activity = "confirm: Execute / Edit / Cancel"
        if not any(isinstance(s, ConfirmScreen) for s in self.app.screen_stack):
            self.app.push_screen(ConfirmScreen(self.plan, interactive=self.live), callback=self._decided)

    def _decided(self, choice: str | None) -> None:
        if self.live and choice:
            self.app.decide(choice)  # type: ignore[attr-defined]

    @show.register
    def _on_decision(self, d: Decision) -> None:
        from console.screens.confirm import ConfirmScreen

        self.status.activity = ""
        if isinstance(self.app.screen, ConfirmScreen):
            self.app.screen.dismiss(None)
        if d.choice == "edit":
            self.status.activity = "editing the tree"
        elif d.choice == "cancel":  # the plan is kept on screen, marked as declined
            self.attempts.declined()
            self.bt.border_subtitle = f"tree_id {str(d.tree_id)[:12]} · declined"

    @show.register
    def _on_execution_started(self, d: ExecutionStarted) -> None:
        self.executing = True
        self.bt.reset_statuses()
        self.attempts.set_result("")
        self.world.set_change([])
        self.world_before = self.world.state
        self.status.activity = "executing — esc cancels"
        self.bt.border_subtitle = "executing"

    @show.register
    def _on_tick(self, d: Tick) -> None:
        self.bt.apply_statuses(d.statuses)

    @show.register
    def _on_cancel_requested(self, d: CancelRequested) -> None:
        self.status.activity = "cancelling…"

    @show.register
    def _on_execution_finished(self, d: ExecutionFinished) -> None:
        self.executing = False
        self.status.activity = ""
        if d.statuses:
            self.bt.apply_statuses(d.statuses)
        status = str(d.status)
        message = f" — {d.message}" if d.message else ""
        self.attempts.set_result(f"{status}{message} ({d.ticks} ticks, {duration(d.runtime_ms)})")
        self.bt.border_subtitle = status
        after = d.world_after
        if after:
            self.world.set_state(after)
        self.world.set_change(world_change(d.world_before or self.world_before, after))

    # --- snapshots of the state (tests, replay comparison) ---------------------------------

    def state(self) -> dict[str, Any]:
        """What the screen shows, as plain data: equal for a live session and its replay."""
        return {"tree": self.bt.lines(), "timeline": self.attempts.timeline(), "errors": self.attempts.error_lines(),
                "verdict": self.attempts.verdict, "result": self.attempts.result, "world": self.world.lines()}

    # --- actions -------------------------------------------------------------------------

    def action_focus_tree(self) -> None:
        tree = self.bt
        if tree.has_focus and self.live:
            self.command.focus()
        else:
            tree.focus()

    def action_focus_errors(self) -> None:
        self.attempts.query_one("#errors").focus()

    def action_focus_command(self) -> None:
        if self.live:
            self.command.focus()

    def on_attempts_panel_error_selected(self, message: AttemptsPanel.ErrorSelected) -> None:
        tree = self.bt
        wanted = self.attempts.tree_of(message.attempt)
        if wanted is not None and wanted is not tree.doc:
            errors = self.attempts.attempts[message.attempt].errors
            tree.show_tree(wanted, caption=f"attempt {message.attempt}", errors=errors)
            tree.border_subtitle = f"attempt {message.attempt}"
        tree.select_node_id(message.node_id)
        if message.chosen:
            tree.focus()
