"""Run suites through the same path the console uses: MCP session -> agent -> gate -> execution.

Each task starts from a fresh world with its variant applied (``reset_world``), is synthesized by
the chosen backend (or read from a folder of trees written by anyone, ``--bts``), executed on the
robot, and scored on the world state after. Tasks run in local worker processes
(``concurrent.futures``), each holding its own warm robot session and server.

The robot a suite runs on is its ``environment:`` key, unless the configuration names one (then a
suite of another environment is an error, not a silent run on the wrong robot). Suites of several
environments in one evaluation run one after another, each group on its own robot server.

The agent loop's intent check (``console/agent/intent.py``) runs on every synthesized tree and
refuses a tree that does not do what the prompt asked; ``intent_check=False`` switches it off (to
measure it), and trees scored from files (``--bts``) are not cross-checked unless it is asked for.
"""

from __future__ import annotations

import asyncio
import json
import signal
import time
from collections.abc import Callable, Iterable
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, Field

from console.agent.loop import MODEL_FAILURES, AgentOutcome, Attempt, RobotTools, check_outcome, run_agent
from console.evaluation.checks import structure_checks, unmet_conditions
from console.evaluation.suite import Suite, Task
from console.events import ignore
from console.session import RobotError, RobotSession, RobotTarget

Failure = Literal["never_valid", "runtime_failure", "goal_mismatch", "wrongly_refused", "not_refused",
                  "chat_only", "truncated", "turn_limit", "model_error", "timeout"]
"""The paper's five classes, then what kept the model from finishing (never a refusal)."""
FAILURE_CLASSES: tuple[str, ...] = ("never_valid", "runtime_failure", "goal_mismatch", "wrongly_refused",
                                     "not_refused", *MODEL_FAILURES)
Method = Literal["m-core", "b1"]
ROBOTS_BY_DEFAULT = "pyrobosim"
"""The environment of a suite that does not say."""


class EvalConfig(BaseModel):
    """How to evaluate: which method, which synthesizer, how many retries and workers."""

    method: Method = "m-core"
    synth: str = "offline"
    retries: int = 5
    workers: int = 1
    robot: str | None = Field(default=None, description="the robot for every suite; None: each suite's environment")
    world: str | None = None
    scenario: str | None = Field(default=None, description="the scenario of every task whose world variant names none "
                                                            "(the spawned servers start with it)")
    scenario_robots: list[str] = Field(default_factory=list, description="the robots that have scenarios (the graft "
                                                                         "command knows them); empty: not checked")
    bts: str | None = Field(default=None, description="folder of trees to score instead of synthesizing")
    timeout_s: float | None = None
    server_command: list[str] = Field(default_factory=list)
    ray_address: str | None = Field(default=None, description="run on Ray: 'local' starts one here, else a cluster address")
    intent_check: bool | None = Field(default=None, description="refuse trees the intent check finds do not do "
                                                                "what was asked; None: on for synthesizers, off for --bts")
    model: str | None = Field(default=None, description="the model the synthesizer asks (None: its default)")
    model_timeout_s: float | None = Field(default=None, description="wall-clock limit of one model call "
                                                                     "(None: the settings')")

    def target(self) -> RobotTarget:
        return RobotTarget(robot=self.robot or ROBOTS_BY_DEFAULT, world=self.world, rootstocks=self.method == "m-core",
                           scenario=self.scenario, command=list(self.server_command))

    @property
    def checks_intent(self) -> bool:
        return self.intent_check if self.intent_check is not None else not self.bts


class TaskResult(BaseModel):
    """One task's record, as in the JSON report."""

    id: str
    suite: str
    archetype: str
    variation: str | None = None
    expect: str
    valid_at_1: bool = False
    attempts: int = 0
    refused: bool = False
    success: bool = False
    silent_wrong: bool = False
    """The worst failure, across the classes: the tree ran to SUCCESS while the success checks fail
    (goal_mismatch), or an out-of-contract task was not refused and its tree ran (not_refused)."""
    failure: Failure | None = None
    exec_status: str | None = None
    ticks: int = 0
    synthesis_ms: float = 0.0
    execution_ms: float = 0.0
    gate_ms: float = 0.0
    unmet: list[str] = Field(default_factory=list)
    struct: dict[str, bool] = Field(default_factory=dict)
    reason: str | None = None
    robot: str | None = None
    intent: list[str] = Field(default_factory=list)
    """The intent check's mismatches (the reason of its refusal, or of nothing when it is off)."""
    cross_checked: bool | None = None
    """Whether the intent check could read the prompt (None: it did not run)."""
    usage: dict[str, int] = Field(default_factory=dict)
    """The tokens the model spent on this task (input, output, cache read, cache write)."""
    cost_usd: float | None = None
    """What they cost (None: no price known for the model)."""
    model_error: dict[str, Any] | None = None
    """What the model service did (model_error, timeout): service, status, error_type, message."""


class Scored(BaseModel):
    """A task to run: the suite it belongs to, and its position (for --bts matched by order)."""

    suite: str
    index: int
    task: Task
    timeout_s: float
    by_order: bool = False


def classify(task: Task, outcome_kind: str, exec_status: str | None, unmet: list[str]) -> tuple[bool, Failure | None]:
    """Success and the failure category, as the paper defines them."""
    if outcome_kind in MODEL_FAILURES:  # the model did not finish: neither a refusal nor a tree
        return False, outcome_kind  # type: ignore[return-value]
    if task.expect == "refusal":
        return (True, None) if outcome_kind == "refused" else (False, "not_refused")
    if outcome_kind == "refused":
        return False, "wrongly_refused"
    if outcome_kind != "valid":  # never_valid, or the robot failed under the synthesis
        return False, "never_valid"
    if not unmet:
        return True, None
    return False, "goal_mismatch" if exec_status == "SUCCESS" else "runtime_failure"


def is_silent_wrong(failure: Failure | None, exec_status: str | None) -> bool:
    """A failure nobody is told about: the robot reported SUCCESS but the task's checks fail
    (goal_mismatch), or a task it should have refused was not refused and its tree ran."""
    return failure == "goal_mismatch" or (failure == "not_refused" and exec_status is not None)


def robot_for(suite: Suite, requested: str | None) -> str:
    """The robot a suite runs on: ``requested`` (``--robot``) must agree with its environment."""
    environment = suite.environment or ROBOTS_BY_DEFAULT
    if requested and requested != environment:
        where = f" ({suite.path})" if suite.path else ""
        raise ValueError(f"suite {suite.suite_name!r}{where} is written for the {environment} robot "
                         f"(environment: {environment}), but --robot {requested} was given; drop --robot, "
                         f"or give suites of that environment")
    return requested or environment


class TaskRunner:
    """One warm robot session that runs tasks one after another."""

    def __init__(self, config: EvalConfig) -> None:
        self.config = config
        self.session = RobotSession(config.target())
        self._vocabulary: dict[str, Any] = {}

    async def start(self) -> None:
        contract = await self.session.start()
        self._vocabulary = contract.vocabulary.model_dump()

    async def close(self) -> None:
        await self.session.close()

    async def run(self, item: Scored) -> TaskResult:
        task = item.task
        result = TaskResult(id=task.id, suite=item.suite, archetype=task.archetype, variation=task.variation,
                            expect=task.expect, robot=self.config.robot)
        try:
            await self.session.call("reset_world", {"variant": task.world} if task.world else {})
            outcome = await self._synthesize(item)
        except RobotError as exc:
            result.failure, result.reason = ("not_refused" if task.expect == "refusal" else "never_valid"), str(exc)
            return result
        result.valid_at_1, result.attempts = outcome.valid_at_1, outcome.attempts
        result.refused, result.synthesis_ms = outcome.kind == "refused", outcome.synthesis_ms
        result.gate_ms = sum(a.ms for a in outcome.history)
        result.reason = outcome.reason
        result.usage, result.cost_usd = dict(outcome.usage), outcome.cost_usd
        result.model_error = outcome.model_error.model_dump() if outcome.model_error else None
        if outcome.intent is not None:
            result.cross_checked = outcome.intent.cross_checked
            result.intent = [m.message for m in outcome.intent.mismatches]
        world: dict[str, Any] = {}
        if outcome.kind == "valid":
            if task.required is not None:
                result.struct = structure_checks(task.required.static, outcome.normalized or outcome.tree)
            execution = await self._execute(outcome.tree_id, item.timeout_s)
            result.exec_status = execution.get("status")
            result.ticks = int(execution.get("ticks") or 0)
            result.execution_ms = float(execution.get("runtime_ms") or 0.0)
            world = execution.get("world_after") or {}
            if result.exec_status not in ("SUCCESS", None) and execution.get("message"):
                result.reason = execution.get("message")
        rooms = set(self._vocabulary.get("rooms", []))
        result.unmet = unmet_conditions(task.success, world, self._vocabulary.get("spawn_parents", {}), rooms) \
            if outcome.kind == "valid" else []
        result.success, result.failure = classify(task, outcome.kind, result.exec_status, result.unmet)
        result.silent_wrong = is_silent_wrong(result.failure, result.exec_status)
        return result

    async def _synthesize(self, item: Scored) -> AgentOutcome:
        if self.config.bts:
            return await self._submit_file(item)
        from console.agent.backends import make_agent

        assert self.session.contract is not None
        agent = make_agent(self.config.synth, self.session.contract, model=self.config.model,
                           **self._limits())
        return await run_agent(self.session, agent, item.task.task_prompt, max_retries=self.config.retries,
                               intent_check="refuse" if self.config.checks_intent else "off")

    def _limits(self) -> dict[str, Any]:
        """``limits=`` for make_agent: the settings' model limits with this evaluation's timeout."""
        if self.config.model_timeout_s is None or self.config.synth == "offline":
            return {}
        from console.settings import load_settings

        limits = load_settings().model
        return {"limits": limits.model_copy(update={"timeout_s": self.config.model_timeout_s})}

    async def _submit_file(self, item: Scored) -> AgentOutcome:
        """Score a tree written by anyone: one submission, no repair (its Valid@1 is its validity)."""
        path = tree_file_for(Path(self.config.bts or "."), item)
        if path is None:
            return AgentOutcome(prompt=item.task.task_prompt, synth="file", kind="refused",
                                reason="no tree file for this task (a refusal)")
        tools = RobotTools(self.session, max_attempts=1, on_event=ignore)
        text = path.read_text(encoding="utf-8", errors="replace")
        fmt = "xml" if path.suffix.lower() == ".xml" else "json"
        started = time.perf_counter()
        attempt: Attempt = await tools.submit(text, fmt)
        elapsed = round((time.perf_counter() - started) * 1000, 2)
        common = dict(prompt=item.task.task_prompt, synth=f"file:{path.name}", attempts=1, valid_at_1=attempt.valid,
                      synthesis_ms=elapsed, history=[attempt], format=fmt)
        if attempt.valid:
            outcome = AgentOutcome(kind="valid", tree=attempt.tree, normalized=attempt.normalized,
                                   tree_id=attempt.tree_id, **common)
            if self.config.checks_intent:
                outcome = await check_outcome(outcome, tools, "refuse", ignore)
            return outcome
        return AgentOutcome(kind="never_valid", tree=attempt.tree, errors=attempt.errors, **common)

    async def _execute(self, tree_id: str | None, timeout_s: float) -> dict[str, Any]:
        try:
            return await self.session.call("execute_bt", {"tree_id": tree_id, "timeout_s": timeout_s})
        except RobotError as exc:
            return {"status": "ERROR", "message": str(exc)}


def tree_file_for(folder: Path, item: Scored) -> Path | None:
    """A task's tree file: named after its id (task_01.json / .xml), or else the index-th file.

    Order matching applies only to folders where no file is named after a task of any suite being
    evaluated, so a missing file in an id-named folder counts as "no tree" (a refusal), not as the next
    one, and a second suite is never scored with the first suite's trees.
    """
    for suffix in (".json", ".xml"):
        candidate = folder / f"{item.task.id}{suffix}"
        if candidate.is_file():
            return candidate
    if not item.by_order:
        return None
    files = sorted(p for p in folder.iterdir() if p.suffix.lower() in (".json", ".xml")) if folder.is_dir() else []
    return files[item.index] if item.index < len(files) else None


def plan(suites: Iterable[Suite], config: EvalConfig) -> list[Scored]:
    items: list[Scored] = []
    folder = Path(config.bts) if config.bts else None
    suites = list(suites)
    # a folder with files named after the tasks of any suite evaluated is read by name for every suite
    # (a suite with no file of its own there has no trees), never matched to the other suite's files
    # by position
    by_order = folder is not None and not any(
        (folder / f"{task.id}{suffix}").is_file() for suite in suites for task in suite.tasks
        for suffix in (".json", ".xml"))
    for suite in suites:
        timeout = config.timeout_s or suite.runtime.timeout_s
        for index, task in enumerate(suite.tasks):
            items.append(Scored(suite=suite.suite_name, index=index, task=task, timeout_s=timeout, by_order=by_order))
    return items


async def run_serial(items: list[Scored], config: EvalConfig,
                     on_result: Callable[[TaskResult], None] | None = None) -> list[TaskResult]:
    runner = TaskRunner(config)
    await runner.start()
    results: list[TaskResult] = []
    try:
        for item in items:
            result = await runner.run(item)
            results.append(result)
            if on_result:
                on_result(result)
    finally:
        await runner.close()
    return results


# --- worker processes ------------------------------------------------------------------------

_worker: dict[str, Any] = {}


def _worker_start(config_json: str) -> None:
    """Process-pool initializer: one event loop and one warm robot session per worker process.

    Ctrl-C reaches every process of the terminal's group; the parent alone handles it (it cancels
    the queued tasks and shuts the pool down), so a worker ignores it and finishes its task."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    loop = asyncio.new_event_loop()
    runner = TaskRunner(EvalConfig.model_validate_json(config_json))
    loop.run_until_complete(runner.start())
    _worker.update(loop=loop, runner=runner)


def _worker_run(item_json: str) -> str:
    result = _worker["loop"].run_until_complete(_worker["runner"].run(Scored.model_validate_json(item_json)))
    return result.model_dump_json()


def run_parallel(items: list[Scored], config: EvalConfig,
                 on_result: Callable[[TaskResult], None] | None = None) -> list[TaskResult]:
    """Tasks spread over ``config.workers`` processes; results in the suites' task order."""
    order = {(item.suite, item.task.id): i for i, item in enumerate(items)}
    results: list[TaskResult] = []
    with ProcessPoolExecutor(max_workers=config.workers, initializer=_worker_start,
                             initargs=(config.model_dump_json(),)) as pool:
        futures = [pool.submit(_worker_run, item.model_dump_json()) for item in items]
        try:
            for future in as_completed(futures):
                result = TaskResult.model_validate_json(future.result())
                results.append(result)
                if on_result:
                    on_result(result)
        except BaseException:  # Ctrl-C or a broken worker: drop the queue instead of running it all
            pool.shutdown(wait=True, cancel_futures=True)
            raise
    return sorted(results, key=lambda r: order[(r.suite, r.id)])


class _RayWorker:
    """A Ray actor: one warm robot session (and server) per actor, tasks run one at a time."""

    def __init__(self, config_json: str) -> None:
        _worker_start(config_json)

    def run(self, item_json: str) -> str:
        return _worker_run(item_json)


def run_on_ray(items: list[Scored], config: EvalConfig,
               on_result: Callable[[TaskResult], None] | None = None) -> list[TaskResult]:
    """The same tasks on a Ray cluster (``pip install graft[ray]``): ``config.workers`` actors.

    Every node that hosts an actor needs this project installed, since each actor spawns its own
    ``graft serve``; 'local' starts a Ray instance on this machine.
    """
    try:
        import ray
    except ImportError as exc:  # pragma: no cover - depends on the optional extra
        raise RobotError("--ray needs the optional extra: pip install 'graft[ray]'") from exc
    started_here = not ray.is_initialized()
    if started_here:
        address = None if config.ray_address in (None, "", "local") else config.ray_address
        ray.init(address=address, include_dashboard=False, log_to_driver=False, configure_logging=False)
    try:
        from ray.util import ActorPool

        actor = ray.remote(_RayWorker)
        actors = [actor.remote(config.model_dump_json()) for _ in range(max(1, config.workers))]
        order = {(item.suite, item.task.id): i for i, item in enumerate(items)}
        results: list[TaskResult] = []
        # Each actor gets its next task when it hands back the last one (a fixed round-robin
        # split left one actor idle while the other still worked through slow tasks).
        pool = ActorPool(actors)
        for raw in pool.map_unordered(lambda handle, item: handle.run.remote(item.model_dump_json()), items):
            result = TaskResult.model_validate_json(raw)
            results.append(result)
            if on_result:
                on_result(result)
        for handle in actors:
            ray.kill(handle)
        return sorted(results, key=lambda r: order[(r.suite, r.id)])
    finally:
        if started_here:
            ray.shutdown()


def by_robot(suites: list[Suite], config: EvalConfig) -> list[tuple[str, list[Suite]]]:
    """The suites grouped by the robot each runs on, in the order they were given. Raises
    ValueError when ``config.robot`` contradicts a suite's environment, or when one world file
    is given for suites of several robots."""
    groups: dict[str, list[Suite]] = {}
    for suite in suites:
        groups.setdefault(robot_for(suite, config.robot), []).append(suite)
    if config.world and len(groups) > 1:
        raise ValueError(f"--world {config.world} is one robot's world, but the suites are for {', '.join(groups)}; "
                         f"evaluate them in separate calls")
    if config.scenario and config.scenario_robots:
        without = [robot for robot in groups if robot not in config.scenario_robots]
        if without:
            raise ValueError(f"--scenario {config.scenario}: the suites for {', '.join(without)} run on a robot without "
                             f"scenarios (scenarios are for: {', '.join(config.scenario_robots)})")
    return list(groups.items())


def evaluate(suites: list[Suite], config: EvalConfig,
             on_result: Callable[[TaskResult], None] | None = None) -> list[TaskResult]:
    """Every task of the suites, each suite on its environment's robot; results in task order."""
    order = {(item.suite, item.task.id): i for i, item in enumerate(plan(suites, config))}
    results: list[TaskResult] = []
    for robot, group in by_robot(suites, config):
        scoped = config.model_copy(update={"robot": robot})
        items = plan(group, scoped)
        if scoped.ray_address is not None:
            results += run_on_ray(items, scoped, on_result)
        elif scoped.workers > 1:
            results += run_parallel(items, scoped, on_result)
        else:
            results += asyncio.run(run_serial(items, scoped, on_result))
    return sorted(results, key=lambda r: order.get((r.suite, r.id), 0))


def dump_json(results: list[TaskResult], suites: list[Suite], config: EvalConfig) -> dict[str, Any]:
    """The JSON record of a run (keys as the published harness writes them, plus our extras)."""
    expecting_bt = [r for r in results if r.expect == "bt"]
    return {
        "silent_wrong": sum(r.silent_wrong for r in results),
        "silent_wrong_by_suite": {s.suite_name: sum(r.silent_wrong for r in results if r.suite == s.suite_name)
                                  for s in suites},
        "suites": [s.suite_name for s in suites],
        "robots": {s.suite_name: robot_for(s, config.robot) for s in suites},
        "intent_check": config.checks_intent,
        "method": "scored trees" if config.bts else config.method,
        "synth": "files" if config.bts else config.synth,
        "scenario": config.scenario,
        "count": len(results),
        "valid_at_1": round(sum(r.valid_at_1 for r in expecting_bt) / len(expecting_bt), 4) if expecting_bt else None,
        "success": round(sum(r.success for r in results) / len(results), 4) if results else None,
        "refused": sum(r.refused for r in results),
        "failures": {failure: sum(r.failure == failure for r in results) for failure in FAILURE_CLASSES},
        "usage": total_usage(results),
        "cost_usd": total_cost(results),
        "tasks": [json.loads(r.model_dump_json()) for r in results],
    }


def total_usage(results: Iterable[TaskResult]) -> dict[str, int]:
    """The tokens of every task together, per kind (input, output, cache read, cache write)."""
    total: dict[str, int] = {}
    for result in results:
        for key, value in result.usage.items():
            total[key] = total.get(key, 0) + int(value)
    return total


def total_cost(results: Iterable[TaskResult]) -> float | None:
    """The cost of every task together, in USD (None when no task's cost is known)."""
    known = [r.cost_usd for r in results if r.cost_usd is not None]
    return round(sum(known), 6) if known else None
