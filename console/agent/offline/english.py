"""The operator's language: the closed-class English the manipulator frames understand.

The tables are data (``english.yaml``): connectives ("then", "if not found", "either way"),
prepositions, pronouns, negation, politeness, verb synonyms and the verbs no robot skill covers.
This module only shapes them for the parser — phrases as token tuples, tables keyed by phrase — and
holds the two small routines that read them (lemma candidates, the longest connective at a
position). Knowledge of English, not of any robot or world: a synonym counts only when the contract
verb it stands for is published (``lexicon.py``), and every name the robot acts on comes from the
contract's vocabulary (``grounding.py``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any


from console.agent.offline.phrases import load_table

ENGLISH_FILE = Path(__file__).with_name("english.yaml")
_TABLE: dict[str, Any] = load_table(ENGLISH_FILE)


def _words(key: str) -> frozenset[str]:
    return frozenset(_TABLE[key])


def _tuples(key: str) -> list[tuple[str, ...]]:
    """A phrase list as token tuples, longest first (so the longest match wins)."""
    return sorted((tuple(p.split()) for p in _TABLE[key]), key=lambda p: (-len(p), p))


def _by_phrase(key: str) -> dict[str, str]:
    """``{meaning: [phrases]}`` in the file, read as ``{phrase: meaning}``."""
    return {phrase: meaning for meaning, phrases in _TABLE[key].items() for phrase in phrases}


def _phrases(table: dict[str, str]) -> dict[tuple[str, ...], str]:
    return {tuple(k.split()): v for k, v in table.items()}


SYNONYMS: dict[str, str] = _by_phrase("synonyms")
"""Operator verbs that mean a contract verb (right-hand side); used only when the contract has it."""
TRANSFER_VERBS = _words("transfer_verbs")
"""Verbs that, with a thing and a destination ("move the bread to the table"), mean fetch-and-deliver
whatever role their contract verb has."""
TOWARD_SPEAKER = _words("toward_speaker")
"""Transfer verbs whose destination, when none is said, is the one who asked ("bring the snacks")."""
BACK_VERBS = _words("back_verbs")
"""Navigation verbs that mean coming back: the robot goes there even if the errand before failed."""
SEARCH_PLACE_FIRST = _words("search_place_first")
"""Perception verbs whose direct object is the place searched (the others name the thing sought)."""
OUT_OF_CONTRACT: dict[str, str] = _by_phrase("out_of_contract")
"""Verbs no skill covers, with the capability to name in a refusal. Consulted only after the
contract's own verbs, so a robot that publishes a skill for one of these simply gets it."""
FILLERS = _words("fillers")
"""Words that carry no task content wherever they appear at the start of a clause."""
LEAD_INS: tuple[tuple[str, ...], ...] = tuple(_tuples("lead_ins"))
"""Politeness and framing in front of the verb ("Could you please ..."), longest first."""
IRREGULAR: dict[str, str] = dict(_TABLE["irregular"])
"""Past forms and participles that suffix rules cannot undo ("found" -> "find")."""
MARKERS = _phrases(_by_phrase("markers"))
"""Connectives that begin a clause, with the tag the planner reads."""
MAX_MARKER = max(len(k) for k in MARKERS)
STRONG = _words("strong_markers")
"""Tags that always start a new clause; "and"/"or" only do when a verb follows."""
PREPOSITIONS = _phrases(_by_phrase("prepositions"))
"""Prepositions and what they mark; "at" covers on/in/at, whose meaning depends on the verb."""
MAX_PREP = max(len(k) for k in PREPOSITIONS)
PARTICLES = _words("particles")
OPERATOR_WORDS = _words("operator_words")
PRONOUNS = _words("pronouns")
TRAILING = _words("trailing")
PLURAL_PRONOUNS = _words("plural_pronouns")
PLACE_PRONOUNS = _words("place_pronouns")
EVERYWHERE = frozenset(_tuples("everywhere"))
QUANTIFIERS = _words("quantifiers")
NEGATIONS = {phrase: "not" for phrase in _tuples("negations")}
MAX_NEG = max(len(k) for k in NEGATIONS)
EMPTY_HANDED = _tuples("empty_handed")
NOOPS = frozenset(_tuples("noops"))
PARTICIPLES = _words("participles")
GOAL_VERBS = _words("goal_verbs")
HOLD_WORDS = _words("hold_words")
IN_HAND = _tuples("in_hand")
AUX_PAIRS = _tuples("aux_pairs")
"""Auxiliaries inside a clause ("only after grabbing it *should you* head back")."""
CLOSED_WORDS = _words("closed_words")
ANY_WORDS = _words("any_words")
COPULAS = _words("copulas")
COPULA_FILLERS = _words("copula_fillers")
ABSENCE = _words("absence")


def _in_order(key: str) -> list[tuple[str, ...]]:
    """A phrase list as token tuples, in the file's order (the first that fits is taken)."""
    return [tuple(p.split()) for p in _TABLE[key]]


GIVE_UP = _in_order("give_up")
INTERJECTIONS = _words("interjections")
SELF_CORRECTING = _words("self_correcting")
ENUMERATORS = _words("enumerators")
GOAL_PREDICATES = _in_order("goal_predicates")
BULK_LEADS = _words("bulk_leads")
OBLIGATIONS = _in_order("obligations")
HEDGES = _words("hedges")
GOING = _words("going")
STATE_GOALS = _in_order("state_goals")
KEEP_OUT = _in_order("keep_out")
UNSURE_LEADS = _in_order("unsure_leads")


def lemma_candidates(word: str) -> list[str]:
    """The word and the base forms it may be inflected from (picked -> pick, placing -> place).

    Returns candidates rather than one answer because suffix rules overgenerate ("placed" could be
    "plac" or "place"); the caller keeps the first one it knows.
    """
    out = [word]
    if word in IRREGULAR:
        out.append(IRREGULAR[word])
    for suffix, repl in (("ing", ""), ("ing", "e"), ("ed", ""), ("ed", "e"), ("d", ""), ("es", ""),
                         ("s", ""), ("ies", "y"), ("ied", "y")):
        if word.endswith(suffix) and len(word) > len(suffix) + 2:
            stem = word[: -len(suffix)] + repl
            out.append(stem)
            if len(stem) > 3 and stem[-1] == stem[-2] and suffix in ("ing", "ed"):
                out.append(stem[:-1])  # dropped -> dropp -> drop
    return out


def match_marker(tokens: list[str], i: int) -> tuple[str, int] | None:
    """The longest connective starting at ``tokens[i]``: its tag and its length in tokens."""
    for length in range(min(MAX_MARKER, len(tokens) - i), 0, -1):
        tag = MARKERS.get(tuple(tokens[i : i + length]))
        if tag is not None:
            return tag, length
    return None
