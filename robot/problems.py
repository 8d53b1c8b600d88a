"""Structured validation problems: what the gate answers instead of raising.

Every problem has a stable ``code`` an agent can branch on, the ``node`` id it concerns (see
``robot.ir``), a ``pointer`` into the submitted text (JSON pointer or XML line), a one-line
``message`` and a ``hint`` that says how to fix it (a close vocabulary name, the allowed values).
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

#: Stable problem codes. Agents and tests match on these strings; never rename one.
CODES: dict[str, str] = {
    "syntax": "The submission does not parse as a tree of this format.",
    "limit_exceeded": "The submission is larger or deeper than the gate accepts.",
    "unknown_operator": "A node type or decorator that does not exist in this format.",
    "operator_not_permitted": "An operator that exists but this robot's contract does not allow.",
    "bad_structure": "Wrong number of children for the operator.",
    "unknown_field": "A setting the operator does not have.",
    "missing_field": "A required operator setting is missing.",
    "bad_value": "A setting or comparison has a value outside its allowed set or range.",
    "unknown_skill": "An action names a skill that is not in the skill library.",
    "missing_param": "A required skill parameter is missing.",
    "unknown_param": "A parameter the skill does not take.",
    "conflicting_params": "More than one of a set of mutually exclusive parameters.",
    "bad_type": "A value of the wrong type.",
    "bad_character": "A name, key or string holds a control or format character (newline, tab, ESC, bidi override).",
    "bad_source": "A parameter read from the blackboard that must be a literal.",
    "unknown_vocabulary": "A name that is not in the live world vocabulary for that parameter.",
    "unknown_output": "An output mapping names an output the skill does not write.",
    "renamed_param": "A parameter given under a former name, accepted and renamed (warning).",
    "unwritten_blackboard_key": "A blackboard key is read but nothing writes or initialises it (warning).",
}

Severity = Literal["error", "warning"]


class Problem(BaseModel):
    """One thing wrong with a submitted tree."""

    code: str = Field(description="Stable problem code, one of robot.problems.CODES.")
    node: str = Field(default="", description="Node id (path from the root), empty for the whole tree.")
    pointer: str = Field(default="", description="Where in the submitted text: JSON pointer or 'line N'.")
    message: str = Field(description="One line saying what is wrong.")
    hint: str = Field(default="", description="How to fix it: a close name, the allowed values.")
    severity: Severity = "error"

    def __str__(self) -> str:
        where = self.node or self.pointer or "tree"
        text = f"[{self.code}] {where}: {self.message}"
        return f"{text} ({self.hint})" if self.hint else text
