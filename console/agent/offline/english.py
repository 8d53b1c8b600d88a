"""The operator's language: the closed-class English the offline synthesizer understands.

Connectives ("then", "if not found", "either way"), prepositions, pronouns, negation, politeness,
verb synonyms and the verbs no robot skill covers. This is knowledge of English, not of any robot
or world: a synonym counts only when the contract verb it stands for is published
(``lexicon.py``), and every name the robot acts on comes from the contract's vocabulary
(``grounding.py``).
"""

from __future__ import annotations

SYNONYMS: dict[str, str] = {
    # navigation
    "walk": "go", "roll": "go", "run": "go", "hurry": "go", "rush": "go", "wander": "go",
    "make your way": "go", "swing by": "go", "stop by": "go", "drop by": "go", "pass by": "go",
    "come": "go", "get over": "go", "reach": "go", "arrive": "go", "enter": "go", "cruise": "go",
    "advance": "go", "continue": "go", "tour": "visit", "circle back": "go back",
    "get back": "go back", "head back": "go back", "make it back": "go back", "wrap up": "end up",
    "finish": "end up", "end": "end up", "conclude": "end up", "stop": "stop at",
    # perception
    "inspect": "check", "examine": "check", "peek": "look", "peer": "look", "glance": "look",
    "seek": "search", "hunt": "search", "rummage": "search", "explore": "search", "browse": "search",
    "search through": "search", "look through": "search", "look in": "search", "look inside": "search",
    "look around": "search", "identify": "detect", "notice": "see", "discover": "find", "verify": "check",
    # manipulation
    "snatch": "grab", "seize": "grab", "nab": "grab", "obtain": "get", "acquire": "get",
    "remove": "take", "pull out": "take", "take out": "take", "lift up": "lift", "hold": "grasp",
    "bring back": "bring", "go get": "get", "go fetch": "fetch", "procure": "get", "hand over": "deliver",
    "throw": "put", "toss": "put", "chuck": "put", "touch": "pick", "keep": "grasp", "hold on to": "grasp",
    "hold onto": "grasp", "hang on to": "grasp", "hang onto": "grasp", "try": "search", "dump": "put", "dispose": "put", "discard": "put",
    "stash": "put", "park": "go", "sit": "go", "wait at": "go", "stay at": "go", "wait by": "go",
    "wait next to": "go", "wait near": "go", "stay by": "go", "hang out at": "go", "hang out by": "go",
    "keep holding": "grasp", "keep hold of": "grasp", "position": "put", "move": "move", "relocate": "move",
    "transport": "carry", "transfer": "move", "give": "deliver", "hand": "deliver", "unload": "put",
    "drop": "drop", "plop": "put", "return": "return", "throw away": "put", "throw out": "put",
    "get rid of": "put", "dispose of": "put",
    # doors
    "unseal": "open", "seal": "close", "slam": "close",
}
"""Operator verbs that mean a contract verb (right-hand side); used only when the contract has it."""

TRANSFER_VERBS = frozenset({"move", "bring", "take", "carry", "deliver", "return", "fetch", "get",
                            "transport", "transfer", "relocate", "give", "hand", "hand over"})
"""Verbs that, with a thing and a destination ("move the bread to the table"), mean fetch-and-deliver
whatever role their contract verb has."""

BACK_VERBS = frozenset({"return", "come back", "go back", "get back", "head back", "circle back",
                        "make it back"})
"""Navigation verbs that mean coming back: the robot goes there even if the errand before failed."""

SEARCH_PLACE_FIRST = frozenset({"search", "check", "scan", "inspect", "examine", "explore", "rummage",
                                "look in", "look inside", "look through", "search through", "look around",
                                "browse", "visit"})
"""Perception verbs whose direct object is the place searched (the others name the thing sought)."""

OUT_OF_CONTRACT: dict[str, str] = {
    "say": "speaking", "tell": "speaking", "ask": "speaking", "speak": "speaking", "talk": "speaking",
    "announce": "speaking", "greet": "speaking", "sing": "speaking", "shout": "speaking", "yell": "speaking",
    "answer": "speaking", "reply": "speaking", "explain": "speaking", "describe": "speaking",
    "chat": "speaking", "introduce": "speaking", "read": "reading aloud", "hello": "speaking",
    "whisper": "speaking", "report": "reporting back", "let": "speaking", "inform": "speaking",
    "turn on": "switching things on or off", "turn off": "switching things on or off",
    "switch on": "switching things on or off", "switch off": "switching things on or off",
    "switch": "switching things on or off", "turn": "switching things on or off",
    "press": "pressing buttons", "push": "pushing things", "call": "calling (e.g. an elevator)",
    "ring": "ringing", "flip": "switching things on or off", "toggle": "switching things on or off",
    "activate": "switching things on or off", "start": "operating appliances", "plug": "plugging things in",
    "unplug": "plugging things in", "dim": "switching lights", "lock": "locking", "unlock": "locking",
    "follow": "following a person continuously", "track": "following a person continuously",
    "accompany": "following a person continuously", "escort": "following a person continuously",
    "chase": "following a person continuously", "shadow": "following a person continuously",
    "count": "counting", "tally": "counting", "measure": "measuring", "weigh": "weighing",
    "fly": "flying", "jump": "jumping", "climb": "climbing", "swim": "swimming", "dance": "dancing",
    "teleport": "teleporting", "charge": "charging the battery", "recharge": "charging the battery",
    "clean": "cleaning", "wipe": "cleaning", "wash": "washing", "vacuum": "vacuuming", "mop": "mopping",
    "sweep": "sweeping", "cook": "cooking", "heat": "heating", "microwave": "heating", "bake": "cooking",
    "cut": "cutting", "slice": "cutting", "pour": "pouring", "fill": "filling", "water": "watering",
    "feed": "feeding", "eat": "eating", "drink": "drinking", "play": "playing", "watch": "watching",
    "photograph": "taking pictures", "film": "recording", "record": "recording", "wait": "waiting",
    "sleep": "sleeping", "fold": "folding", "stack": "stacking", "sort": "sorting", "empty": "emptying",
    "fix": "repairing", "repair": "repairing", "build": "building", "paint": "painting",
    "write": "writing", "draw": "drawing", "print": "printing", "email": "messaging", "text": "messaging",
    "send": "messaging", "order": "ordering", "buy": "buying", "pay": "paying", "kick": "kicking",
"guard": "guarding", "patrol": "patrolling",
    "monitor": "monitoring", "remember": "remembering", "spin": "spinning", "wave": "waving",
    "hug": "hugging", "knock": "knocking", "lead": "leading a person", "guide": "leading a person",
}
"""Verbs no skill covers, with the capability to name in a refusal. Consulted only after the
contract's own verbs, so a robot that publishes a skill for one of these simply gets it."""

FILLERS = frozenset({
    "please", "kindly", "just", "now", "also", "then", "again", "quickly", "carefully", "gently",
    "immediately", "slowly", "too", "robot", "hey", "hi", "hello there", "ok", "okay", "so",
    "alright", "right", "well", "actually", "first", "lastly", "finally",
})
"""Words that carry no task content wherever they appear at the start of a clause."""

LEAD_INS: tuple[tuple[str, ...], ...] = tuple(tuple(p.split()) for p in sorted({
    "could you", "can you", "would you", "will you", "could you please", "can you please",
    "would you please", "would you mind", "do you mind", "i want you to", "i need you to",
    "i would like you to", "i would like", "i want", "i need", "you should", "you need to",
    "you must", "you have to", "you will", "you can", "you", "you have", "you have been",
    "we need to", "we need you to", "i would love for you to", "i would love it if you",
    "make sure to", "make sure you", "make sure that you", "be sure to", "remember to",
    "do not forget to", "go ahead and", "try to", "try and", "attempt to", "proceed to",
    "it would be great if you could", "it would be nice if you could", "i would appreciate it if you",
    "please", "kindly", "just", "also", "then", "now", "first", "next", "lastly", "finally", "and",
    "after that", "afterwards", "when done", "when you are done", "when finished", "once done",
    "let us", "time to", "your task is to", "the task is to", "task", "mission", "robot",
    "hey robot", "ok", "okay", "so", "i will need you to", "you are to", "you may", "you could",
    "could you go ahead and", "please go ahead and", "start by", "begin by", "to start", "to begin",
    "the next step is to", "the last step is to", "your job is to",
    "would you be so kind as to", "be so kind as to", "would you be kind enough to", "be kind enough to",
    "would you kindly", "be a dear and", "do me a favour and", "do me a favor and", "would you mind",
    "could you possibly", "can you possibly", "i was wondering if you could", "i wonder if you could",
    "any chance you could", "is there any chance you could", "mind", "feel free to",
    "yo", "hey", "hi", "hello", "um", "uh", "erm", "oh", "okay so", "alright so", "right so", "well",
    "so", "hey there", "good morning", "good afternoon", "good evening", "ok so",
}, key=lambda p: (-len(p.split()), p)))
"""Politeness and framing in front of the verb ("Could you please ..."), longest first."""

IRREGULAR: dict[str, str] = {
    "found": "find", "brought": "bring", "took": "take", "taken": "take", "got": "get",
    "gotten": "get", "went": "go", "gone": "go", "came": "come", "held": "hold", "holding": "hold",
    "left": "leave", "kept": "keep", "saw": "see", "seen": "see", "put": "put", "set": "set",
    "shut": "shut", "threw": "throw", "thrown": "throw", "gave": "give", "given": "give",
    "ran": "run", "drove": "drive", "driven": "drive", "laid": "lay", "spotted": "spot",
    "dropped": "drop", "grabbed": "grab", "stopped": "stop", "told": "tell", "said": "say",
    "flew": "fly", "swam": "swim", "began": "begin", "done": "do", "did": "do",
    "carried": "carry", "tried": "try", "emptied": "empty", "retrieved": "retrieve",
}
"""Past forms and participles that suffix rules cannot undo ("found" -> "find")."""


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


def _phrases(table: dict[str, str]) -> dict[tuple[str, ...], str]:
    return {tuple(k.split()): v for k, v in table.items()}


MARKERS = _phrases({
    "then": "then", "and then": "then", "after that": "then", "afterwards": "then",
    "afterward": "then", "next": "then", "subsequently": "then", "later": "then",
    "finally": "then", "lastly": "then", "at the end": "then", "in the end": "then",
    "when done": "then", "once done": "then", "when finished": "then", "when you are done": "then",
    "once you are done": "then", "from there": "then", "after this": "then", "and finally": "then",
    "and lastly": "then", "to finish": "then", "to end": "then",
    "if so": "if_so", "if yes": "if_so", "and if so": "if_so", "if it does": "if_so",
    "whether": "if", "to see if": "if", "to see whether": "if",
    "if": "if", "in case": "if", "provided": "if", "assuming": "if", "only if": "if", "but only if": "if",
    "and only if": "if", "if and only if": "if",
    "before that": "earlier", "but before that": "earlier", "prior to that": "earlier",
    "before doing that": "earlier", "but before doing that": "earlier", "before you do that": "earlier",
    "but first": "earlier", "first of all": "earlier", "before anything else": "earlier",
    "first thing": "earlier", "to start with": "earlier", "to begin with": "earlier",
    "until": "while", "till": "while",
    "because": "reason", "since": "reason", "so that": "reason", "so we can": "reason", "so i can": "reason",
    "as i": "reason", "cause": "reason",
    "without": "without", "but without": "without", "and without": "without",
    "unless": "unless",
    "otherwise": "otherwise", "else": "otherwise", "or else": "otherwise", "failing that": "otherwise",
    "if not": "otherwise", "if that fails": "otherwise", "if unsuccessful": "otherwise",
    "if that does not work": "otherwise", "if no luck": "otherwise", "no luck there": "otherwise", "no luck": "otherwise",
    "if no luck there": "otherwise", "if it is not": "otherwise", "if it is not there": "otherwise", "if not there": "otherwise",
    "if not found": "otherwise", "when not found": "otherwise", "and if not": "otherwise",
    "either way": "always", "in any case": "always", "in either case": "always", "regardless": "always",
    "no matter what": "always", "whatever happens": "always", "in all cases": "always",
    "whether or not": "always", "even if": "always", "anyway": "always", "anyhow": "always",
    "no matter whether": "always", "regardless of whether": "always", "regardless of the outcome": "always",
    "either way": "always", "whatever the outcome": "always", "in every case": "always",
    "only if needed": "if_needed", "if needed": "if_needed", "only if necessary": "if_needed",
    "if necessary": "if_needed", "if need be": "if_needed", "as needed": "if_needed",
    "when needed": "if_needed", "only when needed": "if_needed", "only if required": "if_needed",
    "if required": "if_needed", "as a fallback": "if_needed", "as a backup": "if_needed",
    "as a last resort": "if_needed", "only if you have to": "if_needed", "if you have to": "if_needed",
    "only then": "if_needed", "and only if needed": "if_needed", "only as a fallback": "if_needed",
    "and only then": "if_needed", "only if it comes to that": "if_needed", "if it comes to that": "if_needed",
    "after": "after", "once": "after", "as soon as": "after", "when": "after", "having": "after",
    "only after": "after", "but only after": "after", "not before": "after", "only once": "after",
    "before": "before", "prior to": "before", "ahead of": "before",
    "while": "while", "whilst": "while",
    "and": "and", "but": "and", "so": "and", "and also": "and", "as well": "and", "plus": "and",
    "or": "or",
})
"""Connectives that begin a clause, with the tag the planner reads."""
MAX_MARKER = max(len(k) for k in MARKERS)
STRONG = frozenset({"reason", "then", "if", "if_so", "unless", "otherwise", "always", "if_needed", "after", "before", "while",
                    "earlier", "without"})
"""Tags that always start a new clause; "and"/"or" only do when a verb follows."""


def match_marker(tokens: list[str], i: int) -> tuple[str, int] | None:
    for length in range(min(MAX_MARKER, len(tokens) - i), 0, -1):
        tag = MARKERS.get(tuple(tokens[i : i + length]))
        if tag is not None:
            return tag, length
    return None


PREPOSITIONS = _phrases({
    "to": "to", "into": "to", "onto": "to", "toward": "to", "towards": "to", "over to": "to",
    "up to": "to", "back to": "to", "down to": "to", "back into": "to", "back onto": "to",
    "on": "at", "in": "at", "inside": "at", "at": "at", "within": "at", "on top of": "at",
    "inside of": "at", "in front of": "near", "near": "near", "next to": "near", "by": "at",
    "beside": "near", "behind": "near", "close to": "near", "alongside": "near",
    "over at": "at", "back in": "at", "back at": "at", "back on": "at", "out at": "at", "upon": "at",
    "from": "from", "out of": "from", "off of": "from", "off": "from", "from inside": "from",
    "from within": "from", "from on top of": "from", "away from": "from", "out from": "from",
    "for": "for", "with": "with", "via": "via", "through": "via", "by way of": "via",
    "passing through": "via", "past": "via",
    "except": "except", "but not": "except", "other than": "except", "apart from": "except",
    "excluding": "except", "except for": "except", "besides": "except", "instead of": "except",
    "not": "except",
})
"""Prepositions and what they mark; "at" covers on/in/at, whose meaning depends on the verb."""
MAX_PREP = max(len(k) for k in PREPOSITIONS)
PARTICLES = frozenset({"up", "down", "off", "out", "away", "back", "over", "around", "along", "aside"})
OPERATOR_WORDS = frozenset({"me", "us", "myself", "ourselves"})
PRONOUNS = frozenset({"it", "them", "they", "that", "this", "these", "those", "one", "ones", "itself",
                      "same", "object", "item", "thing", "things"})
TRAILING = frozenset({"thanks", "thx", "cheers", "ty", "either", "neither", "too", "instead", "again", "also", "first", "then", "now",
                      "later", "afterwards", "please", "quickly", "anyway"})
PLURAL_PRONOUNS = frozenset({"them", "they", "those", "these", "both", "all", "each"})
PLACE_PRONOUNS = frozenset({"there", "here"})
EVERYWHERE = frozenset({("everywhere",), ("anywhere",), ("all", "over"), ("around",),
                        ("every", "location"), ("all", "locations"), ("each", "location"),
                        ("all", "places"), ("every", "place"), ("whole", "house"), ("house",),
                        ("apartment",), ("whole", "apartment"), ("all", "spots"), ("wherever",),
                        ("every", "spot"), ("all", "the", "places"), ("all", "the", "locations"),
                        ("any", "location"), ("possible", "locations"), ("all", "possible", "locations"),
                        ("every", "possible", "location"), ("each", "place"), ("home",)})
QUANTIFIERS = frozenset({"all", "every", "each", "both", "entire"})
NEGATIONS = _phrases({"do not": "not", "does not": "not", "not": "not", "never": "not",
                      "without": "not", "avoid": "not", "no": "not", "refrain from": "not",
                      "make sure not to": "not", "be careful not to": "not", "do not ever": "not",
                      "try not to": "not", "please do not": "not", "you must not": "not",
                      "you should not": "not", "you can not": "not", "can not": "not", "will not": "not",
                      "do not bother to": "not", "no need to": "not", "there is no need to": "not"})
MAX_NEG = max(len(k) for k in NEGATIONS)
EMPTY_HANDED = [tuple(p.split()) for p in sorted({
    "empty-handed", "empty handed", "with empty hands", "hands free", "with your hands free",
    "with an empty gripper", "with the gripper empty", "with nothing in your hand",
    "with nothing in hand", "with nothing in the gripper", "not holding anything", "holding nothing",
    "carrying nothing", "not carrying anything", "with nothing", "without holding anything",
    "without anything in your hand", "without anything in the gripper", "with an empty hand",
    "with free hands", "free-handed", "unburdened", "with nothing in your gripper",
    "your gripper empty", "your hands empty", "the gripper empty", "nothing in your hands",
}, key=lambda p: -len(p.split()))]
NOOPS = frozenset({("thanks",), ("thank", "you"), ("cheers",), ("that", "is", "all"),
                   ("that", "is", "it"), ("stay", "there"), ("wait", "there"), ("stay",),
                   ("remain", "there"), ("stop", "there"), ("stop",), ("be", "done"), ("done",),
                   ("you", "are", "done"), ("good", "luck"), ("please",), ("stay", "put"),
                   ("and", "stop"), ("stop", "then"), ("that", "will", "be", "all"),
                   ("remain", "there", "afterwards"), ("stay", "there", "afterwards"),
                   ("leave", "it", "at", "that"), ("hurry",), ("quickly",), ("wait", "for", "me"),
                   ("wait", "for", "me", "there"), ("wait", "here"), ("stay", "here"), ("wait",),
                   ("wait", "there", "for", "me"), ("stay", "there", "until", "i", "come"),
                   ("and", "wait"), ("remain", "here"), ("remain",)})
PARTICIPLES = frozenset({"found", "taken", "got", "gotten", "brought", "put", "set", "left",
                                   "seen", "picked", "placed", "grabbed", "done", "finished", "gone"})
GOAL_VERBS = frozenset({"ends", "end", "gets", "get", "goes", "go", "lands", "land", "stays", "winds", "belongs", "belong"})
HOLD_WORDS = frozenset({"with", "holding", "carrying"})
IN_HAND = [tuple(p.split()) for p in ("in hand", "in your hand", "in your hands", "in the gripper",
                                      "in your gripper", "in its gripper", "in the hand")]
AUX_PAIRS = [tuple(p.split()) for p in ("should you", "must you", "will you", "can you", "could you",
                                         "would you", "do you", "you should", "you must", "you will",
                                         "you can", "you need to", "you have to")]
"""Auxiliaries inside a clause ("only after grabbing it *should you* head back")."""
CLOSED_WORDS = frozenset({"closed", "shut", "locked"})
ANY_WORDS = frozenset({"anything", "anywhere", "everything", "something", "nothing", "somewhere",
                       "any", "all", "whatever", "whichever"})
COPULAS = frozenset({"is", "are", "was", "were", "be", "lives", "live", "sits", "sit", "stays",
                     "rests", "lies", "lie", "has", "have", "contains", "contain", "holds",
                     "should", "might", "may", "could", "must", "will", "can"})
COPULA_FILLERS = frozenset({"both", "all", "each", "already", "out", "be", "been", "usually", "normally", "probably", "maybe", "always",
                            "often", "also", "still", "currently", "kept", "stored", "located",
                            "found", "sitting", "lying", "placed", "put", "left", "waiting",
                            "supposed", "to", "likely", "typically", "generally", "perhaps",
                            "possibly", "sometimes", "now", "somewhere", "either", "not"})
ABSENCE = frozenset({"none", "nothing", "missing", "absent", "unavailable", "fails", "fail",
                     "failed", "unsuccessful", "empty", "gone", "nowhere", "lacking"})
