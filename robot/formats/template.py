"""Rootstock template expansion: placeholders and directives inside an ordinary JSON tree.

Pure data transformation, shared by the robot (which instantiates rootstocks after checking the
slots against the contract, ``robot.rootstocks``) and by any agent that fills a published template
itself. Syntax:

    "{{slot}}"                                  a string with the slot's value substituted; a string
                                                that is exactly one placeholder becomes the value
                                                itself (so integer and number slots stay numbers)
    {"$when": "slot", "node": N}                N only when the slot is true or non-empty
    {"$when": "slot == value", "node": N}       N only when the slot equals value
    {"$unless": "slot", "node": N}              N only when the slot is false or empty
    {"$for": "slot", "as": "x", "node": N}      N once per element of a list slot, "{{x}}" bound
"""

from __future__ import annotations

import re
from typing import Any

_PLACEHOLDER = re.compile(r"\{\{\s*([A-Za-z_][A-Za-z0-9_]*)\s*\}\}")


def expand(template: Any, slots: dict[str, Any]) -> Any:
    """The template with every placeholder substituted and every directive expanded."""
    if isinstance(template, str):
        whole = _PLACEHOLDER.fullmatch(template)
        if whole and whole.group(1) in slots and not isinstance(slots[whole.group(1)], str):
            return slots[whole.group(1)]
        return _PLACEHOLDER.sub(lambda m: str(slots.get(m.group(1), m.group(0))), template)
    if isinstance(template, list):
        out: list[Any] = []
        for item in template:
            out.extend(_expand_item(item, slots))
        return out
    if isinstance(template, dict):
        return {key: expand(value, slots) for key, value in template.items()}
    return template


def _truth(condition: str, slots: dict[str, Any]) -> bool:
    if "==" in condition:
        name, _, expected = (part.strip() for part in condition.partition("=="))
        return str(slots.get(name)) == expected
    return bool(slots.get(condition.strip()))


def _expand_item(item: Any, slots: dict[str, Any]) -> list[Any]:
    """One list item expands to zero (a false $when), one, or many ($for) items."""
    if isinstance(item, dict) and "$when" in item:
        return _expand_item(item["node"], slots) if _truth(item["$when"], slots) else []
    if isinstance(item, dict) and "$unless" in item:
        return [] if _truth(item["$unless"], slots) else _expand_item(item["node"], slots)
    if isinstance(item, dict) and "$for" in item:
        out: list[Any] = []
        for value in slots.get(item["$for"], []):
            out.extend(_expand_item(item["node"], {**slots, item["as"]: value}))
        return out
    return [expand(item, slots)]
