"""Each tick of an execution as an MCP progress notification, readable two ways.

A client that shows progress text (Claude Code, the MCP Inspector) shows ``message``, so it is a
line in plain words: the node that is running and how far the tree is
(``Navigate goal=elevator: RUNNING, 3/5 nodes done``). A client that draws the tree (the operator
console) reads the structured snapshot from the notification's ``_meta`` under
:data:`SNAPSHOT_META_KEY`: ``{execution_id, tree_id, tick, elapsed_ms, full, statuses, blackboard}``,
where ``statuses`` holds only the nodes whose status changed since the previous notification (all
of them in the first, ``full``).
"""

from __future__ import annotations

from typing import Any

from mcp.server.mcpserver import Context
from mcp_types import ProgressNotification, ProgressNotificationParams

from robot.ir import Action, Composite, Condition, Decorator, Node, Param, Tree

#: The ``_meta`` key of a progress notification that carries the tick's structured snapshot.
SNAPSHOT_META_KEY = "graft/execution"

_DONE = ("SUCCESS", "FAILURE")
_SHOWN_PARAMS = 3
_VALUE_CHARS = 24


class TickWords:
    """Plain-words lines for the ticks of one tree: labels are made once, each tick is a lookup."""

    def __init__(self, tree: Tree) -> None:
        nodes = list(tree.walk())
        self.root = tree.root.id
        self.total = len(nodes)
        self.labels = {node.id: node_label(node) for node in nodes}
        #: Leaves in depth-first order: the running ones are what the robot is doing.
        self.leaves = [node.id for node in nodes if not node.children]

    def line(self, statuses: dict[str, str]) -> str:
        """``statuses``: every node's status so far (not only the changed ones)."""
        done = sum(1 for status in statuses.values() if status in _DONE)
        running = [node for node in self.leaves if statuses.get(node) == "RUNNING"]
        if running:
            head = " + ".join(self.labels[node] for node in running[:2])
            if len(running) > 2:
                head += f" (+{len(running) - 2} more)"
            return f"{head}: RUNNING, {done}/{self.total} nodes done"
        return f"{self.labels[self.root]}: {statuses.get(self.root, 'IDLE')}, {done}/{self.total} nodes done"


def node_label(node: Node) -> str:
    """A node as an operator would name it: a skill with its first parameters, a comparison, or
    the operator (and the node's name, when it has one)."""
    if isinstance(node, Action):
        params = [f"{name}={_value(param)}" for name, param in list(node.params.items())[:_SHOWN_PARAMS]]
        more = " …" if len(node.params) > _SHOWN_PARAMS else ""
        return " ".join([node.skill, *params]) + more
    if isinstance(node, Condition):
        value = "" if node.comparison in ("truthy", "falsy") else f" {_short(node.value)}"
        return f"condition {node.key} {node.comparison}{value}"
    if isinstance(node, Composite | Decorator) and node.name and node.name != node.operator:
        return f"{node.operator} {_short(node.name)!r}"
    return node.operator


def _value(param: Param) -> str:
    if param.source == "blackboard":
        return "{" + str(param.key) + "}"
    return _short(param.value)


def _short(value: Any) -> str:
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif isinstance(value, float):
        text = f"{value:g}"
    elif isinstance(value, dict) and "x" in value and "y" in value:
        text = f"({_short(value['x'])}, {_short(value['y'])})"
    elif isinstance(value, list):
        text = f"[{len(value)} items]"
    else:
        text = str(value)
    return text if len(text) <= _VALUE_CHARS else text[:_VALUE_CHARS - 1] + "…"


def progress_sink(ctx: Context) -> Any:
    """``await sink(progress, message, snapshot)`` for this request: a progress notification with
    the words as ``message`` and the snapshot in ``_meta``. A request without a progress token
    (the SDK's in-process client passes a callback instead) gets the words through that callback."""
    token = _progress_token(ctx)

    async def sink(progress: float, message: str, snapshot: dict[str, Any]) -> None:
        if token is None:
            await ctx.report_progress(progress, None, message)
            return
        params = ProgressNotificationParams(progress_token=token, progress=progress, message=message,
                                            _meta={SNAPSHOT_META_KEY: snapshot})
        await ctx.request_context.session.send_notification(ProgressNotification(params=params),
                                                            related_request_id=ctx.request_context.request_id)

    return sink


def _progress_token(ctx: Context) -> str | int | None:
    meta = ctx.request_context.meta or {}
    token = meta.get("progress_token", meta.get("progressToken")) if isinstance(meta, dict) else None
    return token if isinstance(token, str | int) and not isinstance(token, bool) else None
