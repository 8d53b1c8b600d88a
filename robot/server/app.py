"""The robot-side MCP server: the contract as tools and resources, the gate, and the runtime.

``create_server(...)`` builds an :class:`MCPServer` whose lifespan opens the robot's backend and
yields a :class:`~robot.server.state.ServerState`; ``graft serve`` runs it over stdio or streamable
HTTP, and tests connect the SDK's in-memory client to it. The robot is the authority: a tree runs
only if this server's gate validated it and issued its ``tree_id``.
"""

import importlib.metadata
import inspect
import json
import logging
from collections.abc import AsyncIterator, Callable
from contextlib import asynccontextmanager
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Annotated, Any, TypeVar

import anyio
import yaml
from mcp.server.mcpserver import Context, MCPServer
from mcp.server.mcpserver.exceptions import ResourceError, ToolError
from mcp_types import ToolAnnotations
from pydantic import BaseModel, Field

from robot.backends.base import RobotBackend
from robot.btcpp_contract import tree_nodes_model
from robot.contract import Contract, TreeFormat, load_contract
from robot.formats import FORMATS, btcpp_xml, json_spec
from robot.gate import COMPARISONS, Gate, Verdict
from robot.ir import Action, Composite, Decorator, Node, Tree
from robot.rootstocks import RootstockError, instantiate
from robot.server.models import (
    CancelReport,
    ExecutionReport,
    ExecutionStatusReport,
    OperatorLibrary,
    ResetReport,
    RootstockEntry,
    RootstockLibrary,
    RootstockTree,
    ScenarioLibrary,
    SendResult,
    SkillLibrary,
    TreeNodesModel,
    ValidationResult,
    Vocabulary,
)
from robot.server.progress import progress_sink
from robot.server.state import ServerSettings, ServerState
from robot.world import WorldGeometry, WorldState, WorldVariant

log = logging.getLogger("graft.server")

ROOTSTOCKS_HIDDEN_NOTE = (
    "Rootstocks are hidden: this server runs with --no-rootstocks (the paper's B1 configuration). "
    "Build the tree from the skill library and the BT operators.")

INSTRUCTIONS = """\
This server is a robot: {title}. It publishes a contract, and a behavior tree (BT) runs only if \
the robot's validation gate accepts it.

1. Learn the robot: get_skill_library (skills and their typed parameters), get_bt_operators (the \
permitted operators and the tree format), get_rootstocks (BT templates with slots, if offered) and \
get_world_vocabulary (the names you may use: rooms, locations, spawns, objects and categories, or \
waypoints and detection classes). Use only these names; nothing else about the robot or its world is known.
2. Build a tree in the robot's tree format ("{format}"; see format_guide in get_bt_operators). A \
rootstock can be filled with instantiate_rootstock.
3. Submit it: validate_bt is a dry run that returns every problem at once (code, node id, message, \
hint) or, when valid, a tree_id; send_to_robot validates and, when valid, executes in one call. \
Repair from the structured errors and submit again. Each submission counts as an attempt\
{attempts}.
4. execute_bt(tree_id) runs exactly the validated tree and streams one progress notification per \
tick. get_execution_status, cancel_execution, get_world_state and reset_world are for operators \
and evaluation. One execution runs at a time.
"""

FORMAT_GUIDE = (
    'A tree is {"root": NODE, "blackboard": {"initial": {KEY: VALUE}}} (blackboard optional). '
    'NODE is a composite {"type": "sequence"|"selector"|"parallel", "name": ..., "memory": true, '
    '"children": [NODE, ...]}; a decorator {"type": "decorator", "decorator": "retry", '
    '"num_failures": 3, "child": NODE}; a condition {"type": "condition", "key": K, "operator": "==", '
    '"value": V}; or an action {"type": "action", "name": ..., "action": SKILL, "params": {...}, '
    '"outputs": {OUTPUT: KEY}}. A parameter is a literal, {"source": "blackboard", "key": K, '
    '"default": V}, {"pose": {"x": .., "y": .., "yaw": ..}} or {"path": [pose, ...]}. Node ids are '
    'paths from the root: root, root/0, root/0/2.')

XML_FORMAT_GUIDE = (
    'BehaviorTree.CPP v4 XML: <root BTCPP_format="4" main_tree_to_execute="MainTree"><BehaviorTree '
    'ID="MainTree"> ONE_NODE </BehaviorTree></root>. A control node is an element named after the operator '
    'with its children inside (<ReactiveFallback> <CheckDetection class="person"/> <Spin direction="left"/> '
    '</ReactiveFallback>); a decorator wraps exactly one child and takes its settings as attributes '
    '(<RetryUntilSuccessful num_attempts="3">...</RetryUntilSuccessful>, <Timeout msec="5000">). A skill '
    'is a leaf element named after the skill, each parameter an attribute (port): <Navigate goal="elevator"/>; '
    'numbers as text ("1.5"), {key} reads or writes the blackboard entry key (output ports: '
    'bearing="{person_bearing}"). name="..." labels any node. One self-contained BehaviorTree: no SubTree, '
    'no include, no scripts (_skipIf...). Node ids are paths from the root: root, root/0, root/0/2.')
FORMAT_GUIDES = {"json": FORMAT_GUIDE, "xml": XML_FORMAT_GUIDE}

BtInput = Annotated[str | dict[str, Any], Field(description=(
    "The tree: text in the robot's format (PyTrees JSON, or BT.CPP v4 XML for an xml robot), or a JSON object."))]
FormatInput = Annotated[TreeFormat | None, Field(description=(
    f"Tree format, one of {', '.join(sorted(FORMATS))}; default: the robot's own (get_skill_library.format)."))]
SlotsInput = Annotated[dict[str, Any] | None,
                       Field(description='Slot values, e.g. {"object": "bread", "src_loc": "pantry"}.')]


@dataclass
class _Published:
    """What static resources read. Filled when the lifespan opens the backend."""

    vocabulary: Vocabulary | None = None
    rootstocks: RootstockLibrary | None = None


def create_server(robot: str = "pyrobosim", world: str | None = None, rootstocks: bool = True,
                  max_attempts: int | None = None, realtime: bool = False, *, tick_hz: float = 20.0,
                  default_timeout_s: float = 120.0, max_timeout_s: float = 3600.0,
                  backend: RobotBackend | None = None,
                  backend_factory: Callable[[], RobotBackend] | None = None,
                  on_closed: Callable[[], None] | None = None,
                  scenario: str | None = None, share_trees: bool = False) -> MCPServer[ServerState]:
    """The robot's MCP server.

    ``robot``/``world``/``realtime``/``scenario`` choose the backend (``robot.robots.open_backend``);
    ``rootstocks=False`` hides the rootstocks (B1); ``max_attempts`` caps submissions per client
    session; ``share_trees`` lets any session execute a tree_id another validated. ``backend`` serves an already-open backend (the caller keeps it and shuts it down);
    ``backend_factory`` opens one per lifespan instead of the default. ``on_closed`` is called
    when a lifespan has halted the robot and shut the backend down.
    """
    if max_attempts is not None and max_attempts < 1:
        raise ValueError("max_attempts must be at least 1")
    settings = ServerSettings(robot=robot, world=world, rootstocks=rootstocks, max_attempts=max_attempts,
                              realtime=realtime, scenario=scenario, tick_hz=tick_hz, default_timeout_s=default_timeout_s,
                              max_timeout_s=max_timeout_s, share_trees=share_trees)
    contract = load_contract(robot)
    published = _Published()

    @asynccontextmanager
    async def lifespan(_server: MCPServer[ServerState]) -> AsyncIterator[ServerState]:
        owns = backend is None
        if backend is not None:
            opened = backend
        elif backend_factory is not None:
            opened = await anyio.to_thread.run_sync(backend_factory)
        else:
            from robot.robots import open_backend

            opened = await anyio.to_thread.run_sync(open_backend, robot, world, realtime, scenario)
        state: ServerState | None = None
        try:
            vocabulary = opened.vocabulary()
            state = ServerState(settings=settings, contract=contract, backend=opened, vocabulary=vocabulary,
                                gate=Gate(contract, vocabulary), owns_backend=owns)
            _fill_cache(state)
            published.vocabulary = state.cache["vocabulary"]
            published.rootstocks = state.cache["rootstocks"]
            log.info("robot %s ready (world %s, scenario %s, %s, rootstocks %s, attempts %s)", robot,
                     world or "default", scenario or "default",
                     "realtime" if realtime else "fast", "offered" if rootstocks else "hidden",
                     max_attempts or "uncapped")
            yield state
        finally:
            with anyio.CancelScope(shield=True):
                if state is not None:
                    halted = await state.cancel_current("the server is shutting down")
                    if halted is not None:
                        log.warning("execution %s halted: the server is shutting down", halted.id)
                if owns:
                    opened.shutdown()
            log.info("robot %s shut down", robot)
            if on_closed is not None:
                on_closed()

    server: MCPServer[ServerState] = MCPServer(
        "graft",
        version=package_version(),
        title=f"Graft robot: {contract.title}",
        description="Contract-grounded behavior-tree synthesis: the robot's contract, validation gate and runtime.",
        instructions=INSTRUCTIONS.format(
            title=contract.title, format=contract.format,
            attempts=f" (at most {max_attempts} per session)" if max_attempts else ""),
        lifespan=lifespan,
        log_level="WARNING",  # only used by the SDK's basicConfig, a no-op once graft serve configured logging
        # Nothing here changes while a client is connected (the tools, prompts and resources are
        # fixed, the live parts are read on each call), so no subscriptions are offered.
        subscriptions=False,
    )
    _add_contract_tools(server)
    _add_gate_tools(server)
    _add_runtime_tools(server)
    _add_resources(server, contract, settings, published)
    _add_prompts(server)
    return server


def package_version() -> str:
    """The installed graft's version (the one ``graft --version`` prints), for ``serverInfo``."""
    try:
        return importlib.metadata.version("graft")
    except importlib.metadata.PackageNotFoundError:  # run from a checkout that was never installed
        return "0+unknown"


def _state(ctx: Context) -> ServerState:
    state = ctx.request_context.lifespan_context
    assert isinstance(state, ServerState)
    return state


def _session_key(ctx: Context) -> str:
    state = _state(ctx)
    return state.sessions.key_for(ctx.request_context)


#: A tool that changes nothing: the contract, the world as it is, a filled template.
READ_ONLY = ToolAnnotations(read_only_hint=True, open_world_hint=False)
#: Runs a tree on the robot: it moves, picks and places in its world, and the result depends on that world.
RUNS_THE_ROBOT = ToolAnnotations(read_only_hint=False, destructive_hint=True, idempotent_hint=False,
                                 open_world_hint=True)

ToolFn = TypeVar("ToolFn", bound=Callable[..., Any])


def tool_description(fn: Callable[..., Any]) -> str:
    """A tool's docstring as a client shows it: no indentation, each paragraph on one line."""
    paragraphs = inspect.cleandoc(fn.__doc__ or "").split("\n\n")
    return "\n\n".join(" ".join(line.strip() for line in paragraph.splitlines()) for paragraph in paragraphs)


def _tool(server: MCPServer[ServerState], title: str, annotations: ToolAnnotations) -> Callable[[ToolFn], ToolFn]:
    """Register a tool with its title, its hints and its docstring as the description."""
    def register(fn: ToolFn) -> ToolFn:
        return server.tool(title=title, description=tool_description(fn), annotations=annotations)(fn)

    return register


# --- contract ------------------------------------------------------------------------------


def _fill_cache(state: ServerState) -> None:
    contract, settings = state.contract, state.settings
    state.cache["skills"] = SkillLibrary(robot=contract.robot, title=contract.title, description=contract.description,
                                         format=contract.format, skills=dict(contract.skills))
    state.cache["operators"] = OperatorLibrary(robot=contract.robot, format=contract.format,
                                               operators=contract.permitted_operators(),
                                               comparisons=list(COMPARISONS), format_guide=FORMAT_GUIDES[contract.format])
    if settings.rootstocks:
        entries = [RootstockEntry(name=name, **spec.model_dump()) for name, spec in contract.rootstocks.items()]
        state.cache["rootstocks"] = RootstockLibrary(robot=contract.robot, hidden=False, rootstocks=entries,
                                                     note="Fill one with instantiate_rootstock(name, slots), then submit the tree.")
    else:
        state.cache["rootstocks"] = RootstockLibrary(robot=contract.robot, hidden=True, rootstocks=[],
                                                     note=ROOTSTOCKS_HIDDEN_NOTE)
    v = state.vocabulary
    state.cache["vocabulary"] = Vocabulary(robot=contract.robot, rooms=v.rooms, locations=v.locations, spawns=v.spawns,
                                           objects=v.objects, categories=v.categories, hallways=v.hallways,
                                           openable=v.openable, spawn_parents=v.spawn_parents, location_rooms=v.location_rooms,
                                           aliases=dict(contract.aliases), waypoints=v.waypoints,
                                           detection_classes=v.detection_classes)
    state.cache["tree_nodes_model"] = TreeNodesModel(robot=contract.robot, xml=tree_nodes_model(contract))


def _add_contract_tools(server: MCPServer[ServerState]) -> None:
    @_tool(server, "Skill library", READ_ONLY)
    def get_skill_library(ctx: Context) -> SkillLibrary:
        """The robot's skill library: every skill an action node may name, with its typed
        parameters (which world-vocabulary class a string must come from, literal or blackboard
        source), the outputs it can write to the blackboard, and when it succeeds or fails.
        Read this first; a tree may use nothing else."""
        return _state(ctx).cache["skills"]

    @_tool(server, "BT operators", READ_ONLY)
    def get_bt_operators(ctx: Context) -> OperatorLibrary:
        """The behavior-tree operators this robot permits (composites such as sequence and
        selector, decorators such as retry and timeout, the condition and action leaves), their
        settings and defaults, the condition comparisons, and a short guide to the tree format.
        Operators not listed are refused by the gate."""
        return _state(ctx).cache["operators"]

    @_tool(server, "Rootstocks (BT templates)", READ_ONLY)
    def get_rootstocks(ctx: Context) -> RootstockLibrary:
        """Rootstocks: BT templates for recurring task structures (detect-gated pick, search over
        candidate locations, ...), each with typed slots, when to use it and the mistake it
        prevents. Fill one with instantiate_rootstock. Empty, with a note, when the server hides
        rootstocks (--no-rootstocks)."""
        return _state(ctx).cache["rootstocks"]

    @_tool(server, "World vocabulary", READ_ONLY)
    def get_world_vocabulary(ctx: Context) -> Vocabulary:
        """The names of the live world a tree may use: rooms, locations (furniture), spawns (the
        surfaces objects rest on), object instances, categories, hallways, which locations open,
        which location each spawn belongs to, and aliases (operator words -> the name to write).
        Names only: where an object is now is never published; navigate and detect to find out."""
        return _state(ctx).cache["vocabulary"]

    @_tool(server, "Groot2 TreeNodesModel", READ_ONLY)
    def get_tree_nodes_model(ctx: Context) -> TreeNodesModel:
        """The skill library as a BehaviorTree.CPP/Groot2 <TreeNodesModel> (each skill an Action or
        Condition with typed input_port/output_port entries), so Groot2 can open and edit trees for
        this robot. The same skills as get_skill_library."""
        return _state(ctx).cache["tree_nodes_model"]


# --- gate ----------------------------------------------------------------------------------


def _validate(state: ServerState, bt: str | dict[str, Any], fmt: str | None, session_key: str) -> tuple[ValidationResult, Verdict]:
    attempt = state.count_attempt(session_key)
    if fmt is None:
        fmt = "json" if isinstance(bt, dict) else state.contract.format
    verdict = state.gate.validate(_as_submission(bt), format=fmt)
    result = ValidationResult(valid=verdict.valid, errors=verdict.errors, warnings=verdict.warnings,
                              tree_id=verdict.tree_id, format=verdict.format, attempt=attempt,
                              max_attempts=state.settings.max_attempts)
    if verdict.valid and verdict.tree is not None and verdict.tree_id is not None:
        state.registry(session_key).add(verdict.tree_id, verdict.tree)
        result.tree = tree_with_ids(verdict.tree)
        result.summary = summarize(verdict.tree)
    log.debug("attempt %d of session %s: %s", attempt, session_key,
              f"valid {verdict.tree_id}" if verdict.valid else f"{len(verdict.errors)} error(s)")
    return result, verdict


def _as_submission(bt: str | dict[str, Any]) -> str | dict[str, Any]:
    """The SDK decodes a JSON string argument into an object before a tool sees it; re-encode
    objects so the gate applies its byte limit to them as it does to text."""
    if not isinstance(bt, dict):
        return bt
    try:
        return json.dumps(bt, ensure_ascii=False, separators=(",", ":"))
    except (ValueError, TypeError, RecursionError):
        return bt  # the gate reports what is wrong with it


def _add_gate_tools(server: MCPServer[ServerState]) -> None:
    # Read-only (nothing moves), and not idempotent in what it answers: each call is one attempt.
    @_tool(server, "Validate a behavior tree", ToolAnnotations(read_only_hint=True, idempotent_hint=False,
                                                               open_world_hint=False))
    def validate_bt(bt: BtInput, ctx: Context, format: FormatInput = None) -> ValidationResult:
        """Check a behavior tree against the robot's contract and live vocabulary. A dry run:
        nothing moves. Returns every problem at once (stable code, node id, JSON pointer, message,
        hint such as "did you mean 'pantry'?") or, when valid, the tree_id to pass to execute_bt
        and the normalized tree with node ids. Each call counts as one attempt of this session."""
        result, _ = _validate(_state(ctx), bt, format, _session_key(ctx))
        return result

    @_tool(server, "Fill a rootstock", READ_ONLY)
    def instantiate_rootstock(
        name: Annotated[str, Field(description="The rootstock's name, from get_rootstocks.")],
        ctx: Context,
        slots: SlotsInput = None,
    ) -> RootstockTree:
        """Fill a rootstock's slots and return the resulting tree (checked against the slot types
        and the world vocabulary). The tree is not validated or executed: submit it with
        validate_bt or send_to_robot like any other tree. Refused when rootstocks are hidden."""
        state = _state(ctx)
        if not state.settings.rootstocks:
            raise ToolError(ROOTSTOCKS_HIDDEN_NOTE)
        try:
            tree = instantiate(state.contract, name, slots or {}, state.vocabulary)
        except RootstockError as exc:
            return RootstockTree(rootstock=name, ok=False, problems=exc.problems,
                                 note="Fix the slots and call instantiate_rootstock again.")
        if state.contract.format == "xml":
            parsed, _ = json_spec.parse(tree, state.contract.limits)
            text = btcpp_xml.dumps(parsed) if parsed is not None else None
            return RootstockTree(rootstock=name, ok=True, tree=tree, text=text,
                                 note='Submit text with format "xml" (or tree with format "json") to validate_bt or send_to_robot.')
        return RootstockTree(rootstock=name, ok=True, tree=tree, note="Submit this tree with validate_bt or send_to_robot.")


# --- runtime -------------------------------------------------------------------------------


TimeoutInput = Annotated[float | None, Field(gt=0, le=86_400,
                                             description="Wall-clock limit in seconds (default: the server's, 120 s).")]


def _check_timeout(state: ServerState, timeout_s: float | None) -> None:
    if timeout_s is not None and timeout_s > state.settings.max_timeout_s:
        raise ToolError(f"timeout_s {timeout_s:g} is above this robot's limit of {state.settings.max_timeout_s:g} s")


def _add_runtime_tools(server: MCPServer[ServerState]) -> None:
    @_tool(server, "Execute a validated tree", RUNS_THE_ROBOT)
    async def execute_bt(
        tree_id: Annotated[str, Field(max_length=256, description="A tree_id returned by validate_bt or send_to_robot.")],
        ctx: Context,
        timeout_s: TimeoutInput = None,
    ) -> ExecutionReport:
        """Run the tree that validated under tree_id on the robot, to its end (SUCCESS, FAILURE,
        TIMEOUT, CANCELLED or ERROR). Streams one progress notification per tick: its message says
        in words what runs and how far the tree is ("Navigate goal=elevator: RUNNING, 3/5 nodes
        done"); its _meta["graft/execution"] holds the snapshot {execution_id, tree_id, tick,
        elapsed_ms, full, statuses, blackboard} (statuses: node id -> IDLE/RUNNING/SUCCESS/FAILURE,
        only those that changed since the previous notification; the first one has all nodes).
        Only ids this server issued run; one execution at a time (a second gets a busy error).
        Cancelling the request stops the robot."""
        state = _state(ctx)
        _check_timeout(state, timeout_s)
        return await state.execute(tree_id, timeout_s, _session_key(ctx), progress_sink(ctx))

    @_tool(server, "Validate and execute a tree", RUNS_THE_ROBOT)
    async def send_to_robot(
        bt: BtInput,
        ctx: Context,
        format: FormatInput = None,
        execute: Annotated[bool, Field(description="Execute when valid (false: validate only).")] = True,
        timeout_s: TimeoutInput = None,
    ) -> SendResult:
        """The single-tool path: validate the tree (one attempt) and, when it is valid and execute
        is true, run it at once (with the same progress notifications as execute_bt). Returns the
        gate's verdict under 'validation' and the execution under 'execution'."""
        state = _state(ctx)
        _check_timeout(state, timeout_s)
        session = _session_key(ctx)
        validation, verdict = _validate(state, bt, format, session)
        if not (verdict.valid and execute and verdict.tree_id):
            return SendResult(validation=validation, executed=False)
        report = await state.execute(verdict.tree_id, timeout_s, session, progress_sink(ctx))
        return SendResult(validation=validation, executed=True, execution=report)

    @_tool(server, "Execution status", READ_ONLY)
    def get_execution_status(ctx: Context) -> ExecutionStatusReport:
        """Whether the robot is executing a tree now (execution id, tree_id, tick, every node's
        status) or, if not, how the last execution ended."""
        return _state(ctx).status()

    @_tool(server, "Cancel the execution", ToolAnnotations(read_only_hint=False, destructive_hint=False,
                                                           idempotent_hint=True, open_world_hint=True))
    async def cancel_execution(ctx: Context) -> CancelReport:
        """Stop the running execution: running skills are cancelled and the robot stops. Returns
        when the robot has stopped, with the execution's result (status CANCELLED). With nothing
        running it says so and changes nothing."""
        state = _state(ctx)
        run = await state.cancel_current("cancel_execution was called", by=_session_key(ctx))
        if run is None:
            return CancelReport(cancelled=False, message="nothing running: there is no execution to cancel")
        if not run.done.is_set() or run.result is None:
            return CancelReport(cancelled=False, execution_id=run.id,
                                message=f"execution {run.id} was asked to stop but has not stopped yet")
        return CancelReport(cancelled=True, execution_id=run.id, result=run.report(),
                            message=f"execution {run.id} stopped: {run.result.status}")

    @_tool(server, "World state", READ_ONLY)
    def get_world_state(ctx: Context) -> WorldState:
        """The world as it is now: the robot's room, location and pose, what it holds, where every
        object is, which locations are open or closed. For operators and evaluation; an agent
        synthesizing a tree should rely on the vocabulary and on detect, not on this."""
        return _state(ctx).backend.world_state()

    @_tool(server, "World geometry", READ_ONLY)
    def get_world_geometry(ctx: Context) -> WorldGeometry:
        """Outlines of the rooms, hallways and locations (metres, world frame) and the map's
        bounds: enough for an operator's console to draw a small map. Static for a loaded world."""
        return _state(ctx).backend.geometry()

    @_tool(server, "Scenarios", READ_ONLY)
    def get_scenarios(ctx: Context) -> ScenarioLibrary:
        """The scripted episodes this robot offers (who appears where and when, which goals are
        blocked, the simulated-time horizon), for an operator choosing one with reset_world's
        variant {"scenario": name}; and the current episode's scenario and horizon."""
        state = _state(ctx)
        world = state.backend.world_state()
        base = world.mobile_base
        return ScenarioLibrary(robot=state.settings.robot, current=base.scenario if base else None,
                               default=state.settings.scenario, horizon_s=base.horizon_s if base else None,
                               scenarios=state.backend.scenarios())

    @_tool(server, "Reset the world", ToolAnnotations(read_only_hint=False, destructive_hint=True,
                                                      idempotent_hint=True, open_world_hint=True))
    async def reset_world(
        ctx: Context,
        variant: Annotated[WorldVariant | None, Field(description=(
            "Optional perturbation applied after the reset: remove (categories or objects to delete), "
            "move ({category or object: location or spawn}), close (locations or hallways), fail "
            "({skill: how many of its next invocations fail}), scenario (a scripted episode, named by "
            "get_scenarios), fail_goals ({waypoint: how many Navigate attempts to it abort})."))] = None,
    ) -> ResetReport:
        """Restore the world to its initial state, optionally perturbed by a variant (an object
        removed or moved, a door closed, a skill that fails), for evaluation. Refused while a
        tree executes. Also starts a new episode for this session: its attempt count restarts."""
        state = _state(ctx)
        state.claim_robot()
        try:
            try:
                await anyio.to_thread.run_sync(state.backend.reset, variant)
            except ValueError as exc:
                raise ToolError(str(exc)) from exc
            world = state.backend.world_state()
        finally:
            state.robot_lock.release()
        state.sessions.get(_session_key(ctx)).attempts = 0
        applied = variant if variant is not None and not variant.is_empty() else None
        return ResetReport(variant=applied, world=world,
                           message="world reset" + (" with the variant applied" if applied else ""))


# --- resources -----------------------------------------------------------------------------


def _add_resources(server: MCPServer[ServerState], contract: Contract, settings: ServerSettings,
                   published: _Published) -> None:
    def dump(model: Any) -> str:
        return model.model_dump_json(indent=2)

    def _dump_when_ready(model: Any) -> str:
        """The live parts (vocabulary, rootstocks) exist once the lifespan has opened the robot."""
        if model is None:
            raise ResourceError("the robot is not ready yet")
        return dump(model)

    @server.resource("graft://contract/skills", name="skills", mime_type="application/json",
                     description="The skill library (same as get_skill_library).")
    def skills_resource() -> str:
        return dump(SkillLibrary(robot=contract.robot, title=contract.title, description=contract.description,
                                 format=contract.format, skills=dict(contract.skills)))

    @server.resource("graft://contract/operators", name="operators", mime_type="application/json",
                     description="The permitted BT operators (same as get_bt_operators).")
    def operators_resource() -> str:
        return dump(OperatorLibrary(robot=contract.robot, format=contract.format,
                                    operators=contract.permitted_operators(), comparisons=list(COMPARISONS),
                                    format_guide=FORMAT_GUIDES[contract.format]))

    @server.resource("graft://contract/tree_nodes_model", name="tree_nodes_model", mime_type="application/xml",
                     description="The skills as a BT.CPP/Groot2 TreeNodesModel (same as get_tree_nodes_model).")
    def tree_nodes_model_resource() -> str:
        return tree_nodes_model(contract)

    @server.resource("graft://contract/rootstocks", name="rootstocks", mime_type="application/json",
                     description="The rootstocks, or none with a note when hidden (same as get_rootstocks).")
    def rootstocks_resource() -> str:
        return _dump_when_ready(published.rootstocks)

    @server.resource("graft://contract/vocabulary", name="vocabulary", mime_type="application/json",
                     description="The live world vocabulary and aliases (same as get_world_vocabulary).")
    def vocabulary_resource() -> str:
        return _dump_when_ready(published.vocabulary)


# --- prompts -------------------------------------------------------------------------------

PROMPTS_FILE = Path(__file__).with_name("prompts.yaml")


class PromptSpec(BaseModel):
    """One prompt of prompts.yaml: what a client lists, and the text it fills in."""

    title: str
    description: str
    arguments: dict[str, str] = Field(description="Argument name -> what to give for it.")
    text: str = Field(description="The message; {name} stands for the argument of that name.")

    def fill(self, values: dict[str, str]) -> str:
        text = self.text
        for name, value in values.items():
            text = text.replace("{" + name + "}", value.strip())
        return text


@cache
def load_prompts() -> dict[str, PromptSpec]:
    data = yaml.safe_load(PROMPTS_FILE.read_text(encoding="utf-8")) or {}
    return {name: PromptSpec.model_validate(spec) for name, spec in data.items()}


def _add_prompts(server: MCPServer[ServerState]) -> None:
    spec = load_prompts()["synthesize_bt"]
    if set(spec.arguments) != {"task"}:
        raise ValueError(f"{PROMPTS_FILE}: synthesize_bt takes exactly one argument, task")

    def synthesize_bt(task: Annotated[str, Field(min_length=1, description=spec.arguments["task"])]) -> str:
        return spec.fill({"task": task})

    server.prompt(name="synthesize_bt", title=spec.title, description=spec.description)(synthesize_bt)


# --- trees as clients see them ---------------------------------------------------------------


def tree_with_ids(tree: Tree) -> dict[str, Any]:
    """The normalized tree in the JSON spec with each node's ``id`` (an annotation the parser
    ignores, so the document is still a valid submission with the same tree_id)."""
    doc = json_spec.to_dict(tree)
    stack: list[tuple[Node, dict[str, Any]]] = [(tree.root, doc["root"])]
    while stack:
        node, out = stack.pop()
        out["id"] = node.id
        if isinstance(node, Composite):
            stack.extend(zip(node.nodes, out["children"], strict=True))
        elif isinstance(node, Decorator) and node.child is not None:
            stack.append((node.child, out["child"]))
    return doc


def summarize(tree: Tree) -> str:
    """One line about a tree's size and what it uses, e.g. '4 nodes, depth 2: sequence; navigate, detect, pick'."""
    skills: dict[str, int] = {}
    controls: dict[str, int] = {}
    nodes = depth = 0
    stack: list[tuple[Node, int]] = [(tree.root, 1)]
    while stack:
        node, level = stack.pop()
        nodes += 1
        depth = max(depth, level)
        if isinstance(node, Action):
            skills[node.skill] = skills.get(node.skill, 0) + 1
        elif isinstance(node, Composite | Decorator):
            controls[node.operator] = controls.get(node.operator, 0) + 1
        stack.extend((child, level + 1) for child in reversed(node.children))

    def counted(counts: dict[str, int]) -> str:
        return ", ".join(f"{name} x{n}" if n > 1 else name for name, n in counts.items())

    parts = [part for part in (counted(controls), counted(skills)) if part]
    return f"{nodes} node{'s' if nodes != 1 else ''}, depth {depth}: " + "; ".join(parts or ["a single condition"])
