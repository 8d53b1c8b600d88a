"""The server's registry of validated trees is bounded by memory as well as by count, so a client
that submits many large distinct trees cannot grow the server without bound."""

from __future__ import annotations

import gc
import json
import tracemalloc
from typing import Any

from robot.gate import Gate
from robot.ir import Tree
from robot.server.state import TreeRegistry


def big_tree(gate: Gate, nodes: int, tag: int) -> tuple[str, Tree]:
    """A valid tree of ``nodes`` actions under one sequence, distinct per ``tag``."""
    children: list[dict[str, Any]] = [
        {"type": "action", "name": f"go {tag} {i}", "action": "navigate", "params": {"target_location": "pantry"}}
        for i in range(nodes - 1)]
    verdict = gate.validate(json.dumps({"root": {"type": "sequence", "name": f"s{tag}", "memory": True,
                                                 "children": children}}))
    assert verdict.valid and verdict.tree is not None and verdict.tree_id is not None
    return verdict.tree_id, verdict.tree


def test_large_trees_expire_by_memory_oldest_first(gate: Gate) -> None:
    registry = TreeRegistry(limit=512, max_bytes=5 * 500 * TreeRegistry.NODE_BYTES)
    ids = []
    for tag in range(8):
        tree_id, tree = big_tree(gate, 500, tag)
        registry.add(tree_id, tree)
        ids.append(tree_id)
        assert registry.bytes <= registry.max_bytes
    assert len(registry) == 5
    assert all(registry.get(i) is None for i in ids[:-5])
    assert all(registry.get(i) is not None for i in ids[-5:])
    registry.add(ids[-1], registry.get(ids[-1]))  # validated again: counted once
    assert registry.bytes == 5 * 500 * TreeRegistry.NODE_BYTES


def test_small_trees_are_bounded_by_count_and_the_newest_always_stays(gate: Gate) -> None:
    registry = TreeRegistry(limit=3)
    for tag in range(5):
        registry.add(*big_tree(gate, 3, tag))
    assert len(registry) == 3
    tiny = TreeRegistry(limit=10, max_bytes=1)
    tree_id, tree = big_tree(gate, 50, 99)
    tiny.add(tree_id, tree)
    assert tiny.get(tree_id) is tree


def test_a_client_pushing_large_distinct_trees_keeps_memory_bounded(gate: Gate) -> None:
    """What the bound is for: 24 distinct 1000-node trees (~17 MB if all were kept) validated
    into a registry allowed 3 MB, as a client would push them: the memory held stays near it."""
    registry = TreeRegistry(limit=512, max_bytes=3 * 1024 * 1024)
    gc.collect()
    tracemalloc.start()
    try:
        for tag in range(24):
            registry.add(*big_tree(gate, 1000, tag))
        gc.collect()
        held = tracemalloc.get_traced_memory()[0]
    finally:
        tracemalloc.stop()
    assert len(registry) == 3
    assert held < 4 * 1024 * 1024, f"{held / 1e6:.1f} MB held"
