"""The Graft operator console (Textual). ``make_app(...)`` builds it for the CLI and for tests.

Live, the app owns one warm :class:`RobotSession` (the embedded PyRoboSim server over stdio by
default), runs the agent loop and executions in workers, and turns everything that happens into
events: ``emit(event)`` (a model of console/events.py) appends the event to the session log and
hands it to the main screen's reducer (``MainScreen.apply``). Replay hands the same reducer the
events of a log.

Nothing moves without Execute: a valid tree becomes a *plan* shown in the confirmation modal, and
only the operator's Execute starts ``execute_bt``.
"""

from __future__ import annotations

import asyncio
import os
import queue
import threading
import time
from collections import deque
from pathlib import Path
from typing import Any, TextIO

from textual import on, work
from textual.app import App
from textual.binding import Binding
from textual.reactive import reactive
from textual.theme import Theme

from console.agent.loop import Agent, TreeSynthesizerAgent, run_agent
from console.commands import PROVIDERS, for_the_console, synth_unavailable
from console.contract_view import ContractView
from console.events import (AttemptErrors, AttemptSubmitted, AttemptValid, CancelRequested, Command, CommandQueued,
                            ConnectionFailed, ContractPublished, Decision, ExecutionFinished, ExecutionStarted, Exported,
                            Geometry, ModelChanged, Notice, Plan, Refused, RootstocksChanged, ScenarioChanged,
                            SessionEnded, SessionEvent, SessionStarted, SynthChanged, SynthesisFinished, Tick,
                            WorldChanged, WorldReset, WorldState)
from console.export import EXPORTERS, NATIVE, export_tree
from console.log import LogEvent, SessionLog
from console.screens.confirm import ConfirmScreen
from console.screens.contract import ContractScreen
from console.screens.edit import EditScreen
from console.screens.main import MainScreen
from console.screens.replay import ReplayScreen
from console.session import ConnectionRefused, Progress, RobotError, RobotSession, RobotTarget
from console.settings import Settings, data_dir, load_history, load_settings, save_history, save_settings
from console.target import target_from_settings
from console.summary import runs_until_stopped, summarize, until_stopped_line
from console.textual_fixes import install as install_textual_fixes
from console.theming import load_themes
from console.widgets.command_input import CommandInput
from console.world_words import only_the_clock, world_delta


STYLES = ["styles/app.tcss"]
#: How many tick latencies the app keeps (the newest).
TICK_LATENCIES = 10_000


class GraftApp(App[None]):
    """The console. Live by default; ``replay`` (a list of logged events) makes it a viewer."""

    TITLE = "Graft"
    CSS_PATH = STYLES
    COMMANDS = App.COMMANDS | set(PROVIDERS)
    BINDINGS = [
        Binding("ctrl+q", "quit", "Quit", priority=True, id="graft.quit"),
        Binding("escape", "cancel_run", "Cancel run", id="graft.cancel", priority=True),
        Binding("f2", "contract", "Contract", id="graft.contract"),
        Binding("ctrl+r", "reset_world", "Reset world", id="graft.reset_world"),
        Binding("f3", "export", "Export tree", id="graft.export"),
        Binding("space", "replay_pause", "Pause", id="graft.replay.pause", priority=True),
        Binding("n", "replay_step", "Step", id="graft.replay.step", priority=True),
        Binding("plus,equals_sign", "replay_speed(True)", "Faster", id="graft.replay.faster", priority=True),
        Binding("minus", "replay_speed(False)", "Slower", id="graft.replay.slower", priority=True),
        Binding("end", "replay_end", "To end", id="graft.replay.end", priority=True),
    ]

    #: True while a tree runs on the robot; the footer offers "Cancel run" only then.
    executing: reactive[bool] = reactive(False, bindings=True)

    def __init__(self, settings: Settings | None = None, target: RobotTarget | None = None,
                 agent: Any = None, synth: str | None = None, replay: list[LogEvent] | None = None,
                 replay_name: str = "", speed: float = 1.0, log_path: Path | None = None,
                 write_log: bool = True, remember: bool = True, paused: bool = False) -> None:
        super().__init__()
        self.settings = settings or load_settings()
        self.target = target or target_from_settings(self.settings)
        self._agent = _as_agent(agent) if agent is not None else None
        #: The offline synthesizer and the contract it was built for (see _offline_agent).
        self._offline: tuple[Any, Agent] | None = None
        self.synth_name = synth or (self._agent.name if self._agent else self.settings.synth.name) or _default_synth()
        self.replay_events = replay
        self.replay_name = replay_name
        self.speed = speed
        self.paused = paused
        self.remember = remember
        self.live = replay is None
        self.session: RobotSession | None = None
        self.session_log: SessionLog | None = None
        if self.live and write_log:
            self.session_log = SessionLog(log_path, on_failure=self._log_failed)
        self.log_path: Path | None = self.session_log.path if self.session_log else None
        self._log_queue: queue.Queue[SessionEvent | None] | None = None
        self._log_thread: threading.Thread | None = None
        if self.session_log is not None:
            self._log_queue = queue.Queue()
            self._log_thread = threading.Thread(target=self._write_log, name="graft-session-log", daemon=True)
            self._log_thread.start()
        self.main: MainScreen | None = None
        self.ready = asyncio.Event()
        self.plan: dict[str, Any] | None = None
        self.last_world: dict[str, Any] | None = None
        #: The newest ticks' notification-to-screen latencies (bench/bench_console.py), bounded
        #: so that a console running for days does not keep one float per tick.
        self.tick_latencies_ms: deque[float] = deque(maxlen=TICK_LATENCIES)
        self.history = load_history(self.settings.history_size) if self.live else []
        self._errlog: TextIO | None = None
        self._shutting_down = False
        self._pending: list[SessionEvent] = []
        self._screen_ready = False
        #: A command typed while the robot was still connecting: it runs once connected.
        self.queued: str | None = None
        #: Why the last connection attempt failed (None: connected, or still trying).
        self.not_connected: str | None = None
        self.started = time.perf_counter()
        #: The wall clock the event log stamps live events with (tests fix it for snapshots).
        self.clock = time.time
        self.heartbeat_s = 2.0
        #: The scenarios the robot offers (get_scenarios), for the palette's ``scenario: …``.
        self.scenarios: list[dict[str, Any]] = []

    # --- start-up ------------------------------------------------------------------------

    async def on_mount(self) -> None:
        for theme in load_themes():
            self.register_theme(theme)
        self.theme = self.settings.appearance.theme if self.settings.appearance.theme in self.available_themes else "graft-dark"
        self.theme_changed_signal.subscribe(self, self._theme_changed)
        if self.settings.keymap:
            self.set_keymap(self.settings.keymap)
        if self.live:
            self.main = MainScreen(history=self.history)
            self.emit(self._session_info())
            for problem in self.settings.problems:  # a config file that could not be (fully) used
                self.emit(Notice(level="warning", message=f"settings: {problem}"))
            missing = None if self._agent is not None else synth_unavailable(self.synth_name)
            if missing:
                self.emit(Notice(level="warning", message=f"synth {self.synth_name}: {missing}"))
            self.connect()  # spawn the robot while the screen is being built (events wait for it)
            await self.push_screen(self.main)
            for event in self._pending:
                self.main.apply(event)
            self._pending, self._screen_ready = [], True
        else:
            self.main = ReplayScreen(self.replay_events or [], speed=self.speed, name=self.replay_name, paused=self.paused)
            await self.push_screen(self.main)
            self._screen_ready = True

    def _session_info(self) -> SessionStarted:
        return SessionStarted(target=self.target.describe(), robot=self.target.robot, transport=self.target.transport,
                              synth=self.synth_name, rootstocks=self.target.rootstocks, scenario=self.target.scenario,
                              rootstocks_remembered=self._rootstocks_remembered(),
                              log=str(self.session_log.path) if self.session_log else None)

    def _rootstocks_remembered(self) -> bool:
        """The config file holds rootstocks = false: every later `graft` opens in B1 too."""
        try:
            return not load_settings(environ={}).robot.rootstocks
        except (OSError, ValueError):
            return False

    @work(exclusive=True, group="session")
    async def connect(self) -> None:
        """Start the warm session: connect, fetch the contract once, the map and the world."""
        self.ready.clear()
        if self.target.transport == "stdio" and self._errlog is None:
            # the spawned server's stderr: beside the session log (as graft run does), never the screen
            path = self.log_path.with_suffix(".server.log") if self.log_path else data_dir() / "server.log"
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                self._errlog = path.open("a", encoding="utf-8")
            except OSError as exc:  # the robot runs all the same; its own log is what is lost
                self.emit(Notice(level="warning",
                                 message=f"the robot server log {path} cannot be written ({exc.strerror or exc})"))
                self._errlog = open(os.devnull, "w", encoding="utf-8")  # noqa: SIM115 - closed with the app
        session = RobotSession(self.target, on_event=self._session_event, errlog=self._errlog)
        try:
            contract = await session.start()
        except (RobotError, OSError, ValueError) as exc:
            # an event, not a widget write: it reaches the screen after session_started, in order
            self.not_connected = str(exc)
            self.emit(ConnectionFailed(message=str(exc), refused=isinstance(exc, ConnectionRefused),
                                       status=getattr(exc, "status", None)))
            self._give_back_queued()
            return
        self.session = session
        self.not_connected = None
        self.emit(ContractPublished(view=contract.model_dump(mode="json")))
        self.emit(Geometry(geometry=await self._geometry()))
        await self._start_scenario()
        await self.refresh_world()
        self.ready.set()
        self.heartbeat()
        if self.queued is not None:
            prompt, self.queued = self.queued, None
            self.emit(Notice(level="info", message=f"connected: running the queued command « {prompt} »"))
            self._run_command(prompt)

    def _give_back_queued(self) -> None:
        """The connection failed with a command queued: it goes back into the command line."""
        if self.queued is None:
            return
        prompt, self.queued = self.queued, None
        self.emit(Notice(level="error", message=f"not connected: the queued command « {prompt} » did not "
                                                 "run; it is back in the command line"))
        if self.main is not None and self._screen_ready:
            self.main.command.restore(prompt)

    @work(exclusive=True, group="heartbeat")
    async def heartbeat(self) -> None:
        """Ask for the world every few seconds while idle: keeps the panel fresh, and a server
        that dropped is noticed (and reconnected by the session) before the operator needs it."""
        while True:
            await asyncio.sleep(self.heartbeat_s)
            if self.session is None or self.executing or not self.ready.is_set():
                continue
            try:
                self._world(await self.session.call("get_world_state"))
            except RobotError:
                continue

    async def _start_scenario(self) -> None:
        """The scenarios the robot offers (for the palette), and the target's on an HTTP robot."""
        session = self.session
        if session is None or not any(getattr(t, "name", "") == "get_scenarios" for t in session.tools):
            self.scenarios = []
            return
        try:
            self.scenarios = (await session.call("get_scenarios")).get("scenarios") or []
            await session.start_scenario()
        except RobotError as exc:
            self.emit(Notice(level="error", message=f"scenario {self.target.scenario}: {exc}"))

    async def _geometry(self) -> dict[str, Any]:
        session = self.session
        if session is None or not any(getattr(t, "name", "") == "get_world_geometry" for t in session.tools):
            return {}
        try:
            return await session.call("get_world_geometry")
        except RobotError:
            return {}

    async def refresh_world(self) -> dict[str, Any] | None:
        if self.session is None:
            return None
        try:
            state = await self.session.call("get_world_state")
        except RobotError as exc:
            self.emit(Notice(level="warning", message=f"get_world_state: {exc}"))
            return None
        self._world(state)
        return state

    def _world(self, state: dict[str, Any]) -> None:
        """A world state from the robot: the screen gets what changed; the log gets it too, unless
        only the simulator's clock moved (a base waiting), which would fill it five lines a second."""
        state = state.get("world", state) if isinstance(state, dict) else state
        if state == self.last_world:
            return
        previous, self.last_world = self.last_world, state
        changes = world_delta(previous, state) if isinstance(state, dict) else None
        if changes is None:
            self.emit(WorldState(state=state))
        else:
            self.emit(WorldChanged(changes=changes), log=not only_the_clock(previous, state))

    def _session_event(self, event: SessionEvent) -> None:
        if isinstance(event, Refused):  # the server refused a reconnect (its token changed): it stops trying
            self.not_connected = str(event.message)
            self.ready.clear()
        if not self._shutting_down:
            self.emit(event)

    # --- the event stream ----------------------------------------------------------------

    def emit(self, event: SessionEvent, log: bool = True) -> None:
        """Log one event and apply it to the main screen: the only way the screen changes.
        ``log=False``: shown, not written (the simulator's clock alone moving)."""
        if self._screen_ready and self.main is not None:
            self.main.apply(event)  # the screen first: a tick must not wait for the disk
        elif self.live:
            self._pending.append(event)  # the screen is still being built: in order, later
        if self._log_queue is not None and log:
            self._log_queue.put(event)

    def _write_log(self) -> None:
        """The log writer thread: appends (and fsyncs) in order, off the event loop, so a slow
        disk never delays a tick on the screen."""
        assert self._log_queue is not None and self.session_log is not None
        while True:
            item = self._log_queue.get()
            if item is None:
                return
            try:
                self.session_log.append(item)
            except (OSError, ValueError):
                pass

    def _log_failed(self, exc: OSError) -> None:
        """The writer thread's first failed write (a full disk): said once on the screen; the
        session goes on, unlogged from here."""
        path = self.session_log.path if self.session_log else "?"
        message = f"the session log {path} cannot be written ({exc.strerror or exc}); the session goes on without it"
        try:
            self.call_from_thread(self.emit, Notice(level="warning", message=message), False)
        except RuntimeError:  # the app is closing: nothing left to tell
            pass

    @property
    def contract(self) -> ContractView | None:
        if self.session is not None and self.session.contract is not None:
            return self.session.contract
        return self.main.contract if self.main else None

    # --- a command -----------------------------------------------------------------------

    @on(CommandInput.Command)
    def _command(self, message: CommandInput.Command) -> None:
        if not self.live:
            return
        if self.session is None or not self.ready.is_set():
            if self.not_connected is not None:  # the session stopped trying: say why, keep the command
                if self.main is not None:
                    self.main.command.restore(message.prompt)
                self.emit(Notice(level="error", message=f"not connected: {self.not_connected} "
                                                         "(ctrl+p robot: reconnect tries again)"))
                return
            self.queued = message.prompt  # still connecting: it runs once the robot is there
            self.emit(CommandQueued(prompt=message.prompt))
            return
        if self.executing or (self.main is not None and self.main.synthesizing):
            if self.main is not None:
                self.main.command.restore(message.prompt)
            self.notify("the robot is executing a tree; esc cancels it" if self.executing
                        else "still synthesizing the last command…", severity="warning")
            return
        self._run_command(message.prompt)

    def _run_command(self, prompt: str) -> None:
        missing = None if self._agent is not None else synth_unavailable(self.synth_name)
        if missing:  # nothing is tried: the command stays in the line, the reason is said
            if self.main is not None:
                self.main.command.restore(prompt)
            self.emit(Notice(level="error", message=f"not sent: {missing}"))
            return
        if self.remember and self.main is not None:
            save_history(self.main.command.history, self.settings.history_size)
        self.synthesize(prompt)

    def make_agent(self) -> Agent:
        if self._agent is not None:
            return self._agent
        assert self.session is not None and self.session.contract is not None
        from console.agent.backends import make_agent  # the synthesizers (offline, claude, ollama, ...)

        contract = self.session.contract
        if self.synth_name == "offline":
            return self._offline_agent(contract)
        options = {"model": self.settings.synth.model, "limits": self.settings.model}
        return _as_agent(make_agent(self.synth_name, contract, **options))

    def _offline_agent(self, contract: Any) -> Agent:
        """One offline synthesizer per contract, reused by every command: it keeps nothing from
        one command to the next (each synthesis sets the world and the composer's state afresh),
        while a new one per command costs its lexicon and spelling index again — and each stayed
        alive, held by its spelling corrector's class-level ``lru_cache`` (keyed by the instance),
        ~40 kB per command until that cache's 4096 words were filled."""
        if self._offline is not None and self._offline[0] is contract:
            return self._offline[1]
        from console.agent.backends import make_agent

        agent = _as_agent(make_agent("offline", contract))
        self._offline = (contract, agent)
        return agent

    @work(exclusive=True, group="synthesis")
    async def synthesize(self, prompt: str) -> None:
        assert self.session is not None
        self.plan = None
        self.emit(Command(prompt=prompt, synth=self.synth_name))
        try:
            agent = self.make_agent()
        except Exception as exc:  # noqa: BLE001 - a synthesizer that cannot start is reported, not fatal
            reason = for_the_console(str(exc))
            self.emit(Notice(level="error", message=f"synthesizer {self.synth_name}: {reason}"))
            self.emit(SynthesisFinished(outcome="not_started", attempts=0, reason=reason))
            return
        outcome = await run_agent(self.session, agent, prompt, max_retries=self.settings.synth.max_retries,
                                  on_event=self.emit, intent_check="warn" if self.settings.synth.intent_check else "off")
        if outcome.kind != "valid":
            return
        last = outcome.history[-1] if outcome.history else None
        self.show_plan(outcome.normalized or outcome.tree, outcome.tree_id, notes=outcome.notes,
                       warnings=last.warnings if last else [], attempts=outcome.attempts,
                       intent=outcome.intent.lines() if outcome.intent is not None else [])

    def show_plan(self, tree: Any, tree_id: str | None, notes: list[str] | None = None,
                  warnings: list[dict[str, Any]] | None = None, attempts: int | None = None,
                  intent: list[str] | None = None) -> None:
        """The confirmation: ``intent`` holds the intent check's warnings (what does not match the
        command, or that it was not cross-checked), shown before Execute."""
        notes = list(notes or [])
        if runs_until_stopped(tree, self.contract):  # said before Execute, with the episode's horizon
            line = until_stopped_line(((self.last_world or {}).get("mobile_base") or {}).get("horizon_s"))
            notes = [line, *[n for n in notes if not n.startswith("runs until stopped")]]
        self.plan = {"tree": tree, "tree_id": tree_id, "summary": summarize(tree, self.contract),
                     "notes": notes, "warnings": list(warnings or []), "synth": self.synth_name,
                     "attempts": attempts, "intent": list(intent or [])}
        self.emit(Plan(**self.plan))

    def decide(self, choice: str) -> None:
        """The operator's answer to the confirmation modal."""
        if self.plan is None:
            return
        self.emit(Decision(choice=choice, tree_id=self.plan.get("tree_id")))
        if choice == "execute":
            self.execute(self.plan)
        elif choice == "edit":
            self.push_screen(EditScreen(self.plan["tree"], self.validate_edit), callback=self._edited)

    async def validate_edit(self, tree: Any) -> dict[str, Any]:
        """An edited tree goes through the gate like any attempt (it is counted and logged)."""
        assert self.session is not None
        n = len(self.main.attempts.attempts) + 1 if self.main else 1
        fmt = self.contract.format if self.contract else "json"
        self.emit(AttemptSubmitted(n=n, tool="validate_bt", tree=tree, format=fmt, by="operator"))
        try:
            verdict = await self.session.call("validate_bt", {"bt": tree, "format": fmt})
        except RobotError as exc:
            verdict = {"valid": False, "errors": [{"code": "error", "node": "root", "message": str(exc)}]}
        if verdict.get("valid"):
            self.emit(AttemptValid(n=n, tree_id=verdict.get("tree_id"), warnings=verdict.get("warnings", [])))
        else:
            self.emit(AttemptErrors(n=n, errors=verdict.get("errors", [])))
        verdict["n"] = n
        return verdict

    def _edited(self, verdict: dict[str, Any] | None) -> None:
        assert self.plan is not None
        if verdict is None:  # back without a new tree: the old plan stands
            self.show_plan(self.plan["tree"], self.plan["tree_id"], self.plan["notes"], self.plan["warnings"],
                           self.plan.get("attempts"))
            return
        self.show_plan(verdict.get("tree") or self.plan["tree"], verdict.get("tree_id"),
                       notes=["edited by the operator"], warnings=verdict.get("warnings", []), attempts=verdict.get("n"))

    # --- execution -----------------------------------------------------------------------

    @work(exclusive=True, group="execute")
    async def execute(self, plan: dict[str, Any]) -> None:
        assert self.session is not None
        self.executing = True
        self.emit(ExecutionStarted(tree_id=plan.get("tree_id")))
        before = self.last_world
        poller = asyncio.create_task(self._poll_world())
        arguments: dict[str, Any] = {"tree_id": plan.get("tree_id")}
        if self.settings.execution.timeout_s is not None:
            arguments["timeout_s"] = self.settings.execution.timeout_s
        try:
            result = await self.session.call("execute_bt", arguments, progress=self._progress)
        except RobotError as exc:
            result = {"status": "ERROR", "message": str(exc), "ticks": 0, "runtime_ms": 0}
        finally:
            poller.cancel()
            self.executing = False
        after = result.get("world_after")
        if after:
            self._world(after)
        self.emit(ExecutionFinished(
            status=result.get("status"), message=result.get("message", ""), ticks=result.get("ticks"),
            runtime_ms=result.get("runtime_ms"), statuses=result.get("statuses") or {},
            world_before=result.get("world_before") or before, world_after=after,
            execution_id=result.get("execution_id")))
        if not after:
            await self.refresh_world()

    async def _progress(self, progress: Progress) -> None:
        """An MCP progress notification: one tick snapshot, straight into the tree view.

        Only a tick that changed a node's status is an event (shown and logged): a robot driving
        for a minute sends a thousand ticks that change nothing, and those are neither drawn nor
        written (the log keeps what the operator saw; replay caps the quiet stretch between)."""
        snapshot = progress.snapshot
        if not snapshot:
            return
        started = time.perf_counter()
        statuses = snapshot.get("statuses") or {}
        if not statuses:
            return
        self.emit(Tick(tick=snapshot.get("tick"), elapsed_ms=snapshot.get("elapsed_ms"), statuses=statuses,
                       full=snapshot.get("full", False), blackboard=snapshot.get("blackboard") or {}))
        self.tick_latencies_ms.append((time.perf_counter() - started) * 1000)

    async def _poll_world(self) -> None:
        period = 1.0 / self.settings.execution.world_poll_hz
        while True:
            await asyncio.sleep(period)
            if self.session is None:
                continue
            try:
                self._world(await self.session.call("get_world_state"))
            except RobotError:
                continue

    def action_cancel_run(self) -> None:
        if self.executing:
            self.cancel_run()

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action == "cancel_run":  # esc: on the main screen only; over it, esc closes the overlay
            return self.executing and self.screen is self.main
        if action.startswith("replay_"):  # the replay on top (or its recorded modal), not the palette over it
            replay = self._replay_screen()
            return replay is not None and (self.screen is replay or isinstance(self.screen, ConfirmScreen))
        if action in ("reset_world", "export"):
            return self.live and self._replay_screen() is None
        return True

    @work(exclusive=True, group="cancel")
    async def cancel_run(self) -> None:
        if self.session is None:
            return
        self.emit(CancelRequested())
        try:
            report = await self.session.call("cancel_execution")
        except RobotError as exc:
            self.emit(Notice(level="error", message=f"cancel_execution: {exc}"))
            return
        self.emit(Notice(level="warning", message=f"cancel: {report.get('message', '')}"))

    # --- palette commands ------------------------------------------------------------------

    def action_reset_world(self) -> None:
        if self.live:
            self.reset_world()

    @work(exclusive=True, group="robot")
    async def reset_world(self) -> None:
        if self.session is None or self.executing:
            self.notify("cannot reset the world now", severity="warning")
            return
        # a spawned robot starts its episodes with the scenario already; an HTTP one is told each time
        http_scenario = self.target.scenario if self.target.transport == "http" else None
        try:
            report = await self.session.call("reset_world", {"variant": {"scenario": http_scenario}}
                                             if http_scenario else {})
        except RobotError as exc:
            self.emit(Notice(level="error", message=f"reset_world: {exc}"))
            return
        state = report.get("world") or {}
        self.last_world = state
        self.emit(WorldReset(state=state, message=report.get("message", "")))

    def toggle_rootstocks(self) -> None:
        if not self.live:
            return
        self.settings.robot.rootstocks = not self.settings.robot.rootstocks
        self._remember("robot", "rootstocks", self.settings.robot.rootstocks)
        if self.target.transport == "stdio":
            self.target = target_from_settings(self.settings)
        self.emit(RootstocksChanged(rootstocks=self.settings.robot.rootstocks, remembered=self.remember))
        self.restart_session()

    def reconnect(self) -> None:
        if self.live:
            self.restart_session()

    @work(exclusive=True, group="session-restart")
    async def restart_session(self) -> None:
        old, self.session = self.session, None
        self.ready.clear()
        self.not_connected = None
        if old is not None:
            self._shutting_down = True
            await old.close()
            self._shutting_down = False
        self.emit(self._session_info())
        self.connect()

    def set_scenario(self, name: str | None) -> None:
        """The palette's ``scenario: NAME``: start that episode now, for this session (not remembered).
        A spawned robot is restarted with it; an HTTP robot's world is reset with it."""
        if not self.live:
            return
        if self.executing:
            self.notify("the robot is executing a tree; esc cancels it first", severity="warning")
            return
        self.settings.robot.scenario = name
        self.emit(ScenarioChanged(scenario=name))
        if self.target.transport == "stdio":
            self.target = target_from_settings(self.settings)
            self.restart_session()
        else:
            self.target = self.target.model_copy(update={"scenario": name})
            self.reset_world()

    def set_synth(self, name: str) -> None:
        missing = synth_unavailable(name)
        if missing:  # said at once, in the palette's words; the synthesizer in use stays
            self.notify(f"{missing}; still using {self.synth_name}", title=f"synth: {name} is not available",
                        severity="warning", timeout=10)
            self.emit(Notice(level="warning", message=f"synth {name} not available: {missing}"))
            return
        changed = name != self.synth_name
        self.synth_name = name
        self._agent = None
        self.settings.synth.name = name
        self._remember("synth", "name", name)
        self.emit(SynthChanged(synth=name))
        if changed and self.settings.synth.model is not None:  # a model is one synthesizer's: back to the default
            self.set_model(None)

    def set_model(self, model: str | None) -> None:
        """The model the synthesizer asks from the next command (None: its default); remembered."""
        self.settings.synth.model = model
        self._remember("synth", "model", model)
        self.emit(ModelChanged(synth=self.synth_name, model=model))

    def set_theme(self, name: str) -> None:
        self.theme = name

    def _theme_changed(self, theme: Theme) -> None:
        self.settings.appearance.theme = theme.name
        self._remember("appearance", "theme", theme.name)
        for screen in self.screen_stack:
            if isinstance(screen, MainScreen):
                screen.bt.refresh_labels()
                screen.attempts._render_all()
                screen.world._render_text()
                screen.world.query_one("#map").refresh()

    def _remember(self, section: str, field: str, value: Any) -> None:
        """Write one choice to the config file, leaving everything else in it as it was (so a
        command-line option or an env override of this run is not saved by accident)."""
        if not self.remember:
            return
        try:
            stored = load_settings(environ={})
            setattr(getattr(stored, section), field, value)
            save_settings(stored)
        except (OSError, ValueError) as exc:
            self.notify(f"could not save settings: {exc}", severity="warning", markup=False)

    def action_contract(self) -> None:
        if isinstance(self.screen, ContractScreen):
            self.screen.dismiss(None)
            return
        if isinstance(self.screen, (ConfirmScreen, EditScreen)):
            return
        screen = self._replay_screen() or self.main
        self.push_screen(ContractScreen(self.contract if self.live else (screen.contract if screen else None)))

    def action_export(self, format: str | None = None) -> None:
        """F3 writes the tree in the robot's own format; the palette offers every exporter."""
        self.export(format or NATIVE.get(self.contract.format if self.contract else "json", "JSON"))

    def export(self, format: str) -> None:
        main = self.main
        tree = (self.plan or {}).get("tree") or (main.bt.doc if main else None)
        if tree is None:
            self.notify("no tree to export yet", severity="warning")
            return
        tree_id = str((self.plan or {}).get("tree_id") or "draft")[:12]
        try:
            path = export_tree(tree, format, data_dir() / "exports", f"tree-{tree_id}")
        except (OSError, ValueError) as exc:
            self.notify(f"could not export {format}: {exc}", severity="error", markup=False)
            return
        self.emit(Exported(format=format, path=str(path)))
        self.notify(f"exported {EXPORTERS[format].name} to {path}", markup=False)

    def open_replay(self, path: Path) -> None:
        from console.replay import load

        events = load(path)
        if not events:
            self.notify(f"{path.name} holds no events", severity="warning", markup=False)
            return
        self.push_screen(ReplayScreen(events, speed=self.speed or 1.0, name=path.name))

    def _replay_screen(self) -> ReplayScreen | None:
        return next((s for s in reversed(self.screen_stack) if isinstance(s, ReplayScreen)), None)

    def action_replay_pause(self) -> None:
        screen = self._replay_screen()
        if screen:
            screen.toggle_pause()

    def action_replay_step(self) -> None:
        screen = self._replay_screen()
        if screen:
            screen.step()

    def action_replay_speed(self, faster: bool) -> None:
        screen = self._replay_screen()
        if screen:
            screen.change_speed(faster)

    def action_replay_end(self) -> None:
        screen = self._replay_screen()
        if screen:
            screen.jump_to_end()

    # --- shutdown ------------------------------------------------------------------------

    async def action_quit(self) -> None:
        await self.shutdown()
        self.exit()

    async def shutdown(self) -> None:
        if self._shutting_down and self.session is None:
            return
        self._shutting_down = True
        session, self.session = self.session, None
        if session is not None:
            if self.executing:
                try:
                    await asyncio.wait_for(session.call("cancel_execution"), timeout=5)
                except (RobotError, asyncio.TimeoutError):
                    pass
            await session.close()
        if self.session_log is not None and self._log_queue is not None and self._log_thread is not None:
            self._log_queue.put(SessionEnded())
            self._log_queue.put(None)
            await asyncio.to_thread(self._log_thread.join, 10)
            self.session_log.close()
            self.session_log = None
            self._log_queue = None
        if self._errlog is not None:
            self._errlog.close()
            self._errlog = None

    async def on_unmount(self) -> None:
        await self.shutdown()


def _as_agent(agent: Any) -> Agent:
    """An Agent as is; a tree synthesizer (synthesize(prompt, feedback)) wrapped for the loop."""
    if hasattr(agent, "run"):
        return agent
    if hasattr(agent, "synthesize"):
        return TreeSynthesizerAgent(agent)
    raise TypeError(f"not an agent or a tree synthesizer: {agent!r}")


def _default_synth() -> str:
    try:
        from console.agent.backends import default_synth
    except ImportError:
        return "offline"
    return default_synth()


def make_app(*, settings: Settings | None = None, target: RobotTarget | None = None, agent: Any = None,
             synth: str | None = None, replay: Path | list[LogEvent] | None = None, speed: float = 1.0,
             log_path: Path | None = None, write_log: bool = True, remember: bool = True,
             paused: bool = False) -> GraftApp:
    """The console, as the CLI and the tests build it.

    ``agent``: an Agent or a TreeSynthesizer to use instead of the configured synthesizer (tests).
    ``replay``: a session log (path or events) to replay instead of talking to a robot.
    ``remember``: False keeps the settings and history files untouched.
    ``paused``: start a replay paused (space plays, n steps).
    """
    install_textual_fixes()
    events: list[LogEvent] | None = None
    name = ""
    if isinstance(replay, Path):
        from console.replay import load

        events, name = load(replay), replay.name
    elif replay is not None:
        events, name = list(replay), "events"
    return GraftApp(settings=settings, target=target, agent=agent, synth=synth, replay=events, replay_name=name,
                    speed=speed, log_path=log_path, write_log=write_log, remember=remember, paused=paused)
