"""Small builders for the probe6 reference and wrong trees (written by hand, task by task).

PyTrees JSON for the PyRoboSim robot (plain dicts, written with json.dumps) and BT.CPP v4 XML
for the Panther (strings). Nothing here reads the synthesizers; the shapes follow the skill
library and operators of contracts/<robot>/ only.
"""

from __future__ import annotations

import json
from xml.sax.saxutils import quoteattr

# --------------------------------------------------------------------------- PyTrees JSON


def act(skill: str, name: str | None = None, outputs: dict | None = None, **params) -> dict:
    node = {"type": "action", "name": name or f"{skill} {' '.join(str(v) for v in params.values())}".strip(),
            "action": skill, "params": params}
    if outputs:
        node["outputs"] = outputs
    return node


def nav(where: str) -> dict:
    return act("navigate", f"go to {where}", target_location=where)


def pick(obj: str) -> dict:
    return act("pick", f"pick {obj}", object=obj)


def place(where: str | None = None) -> dict:
    return act("place", f"place at {where}" if where else "place", **({"target_location": where} if where else {}))


def open_(where: str | None = None) -> dict:
    return act("open", f"open {where}" if where else "open", **({"target_location": where} if where else {}))


def detect(obj: str) -> dict:
    return act("detect", f"look for {obj}", object=obj)


def seq(*children, name: str = "steps") -> dict:
    return {"type": "sequence", "name": name, "memory": True, "children": list(children)}


def sel(*children, name: str = "first that works") -> dict:
    return {"type": "selector", "name": name, "memory": True, "children": list(children)}


def retry(n: int, child: dict, name: str = "retry") -> dict:
    return {"type": "decorator", "decorator": "retry", "name": name, "num_failures": n, "child": child}


def fetch(obj: str, src: str, open_first: bool = False, check: bool = True) -> list:
    """Go to src, (open it,) look for obj there, pick it."""
    steps = [nav(src)]
    if open_first:
        steps.append(open_(src))
    if check:
        steps.append(detect(obj))
    steps.append(pick(obj))
    return steps


def deliver(dst: str) -> list:
    return [nav(dst), place(dst)]


def move(obj: str, src: str, dst: str, open_src: bool = False) -> list:
    return fetch(obj, src, open_src) + deliver(dst)


def search(obj: str, candidates: list[str], name: str | None = None) -> dict:
    """Try each candidate in order; pick obj at the first where it is seen."""
    return sel(*[seq(*fetch(obj, c), name=f"try {c}") for c in candidates], name=name or f"find {obj}")


def pytree(root: dict) -> str:
    return json.dumps({"root": root}, indent=1) + "\n"


# --------------------------------------------------------------------------- BT.CPP v4 XML


class X:
    """An XML element: X("Sequence", child, ..., name="x") or X("Navigate", goal="elevator")."""

    def __init__(self, tag: str, *children: "X", **attrs) -> None:
        self.tag, self.children, self.attrs = tag, list(children), attrs

    def render(self, depth: int = 2) -> str:
        pad = "  " * depth
        attrs = "".join(f" {k.rstrip('_')}={quoteattr(_text(v))}" for k, v in self.attrs.items())
        if not self.children:
            return f"{pad}<{self.tag}{attrs}/>"
        inner = "\n".join(c.render(depth + 1) for c in self.children)
        return f"{pad}<{self.tag}{attrs}>\n{inner}\n{pad}</{self.tag}>"


def _text(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    return str(v)


def btcpp(root: X) -> str:
    return ('<root BTCPP_format="4" main_tree_to_execute="MainTree">\n'
            '  <BehaviorTree ID="MainTree">\n' + root.render(2) + "\n  </BehaviorTree>\n</root>\n")


def go(goal: str) -> X:
    return X("Navigate", goal=goal)


def S(*c: X, **a) -> X:
    return X("Sequence", *c, **a)


def SM(*c: X, **a) -> X:
    return X("SequenceWithMemory", *c, **a)


def FB(*c: X, **a) -> X:
    return X("Fallback", *c, **a)


def RF(*c: X, **a) -> X:
    return X("ReactiveFallback", *c, **a)


def RS(*c: X, **a) -> X:
    return X("ReactiveSequence", *c, **a)


def check(cls: str = "person") -> X:
    return X("CheckDetection", class_=cls)


def not_seen(cls: str = "person") -> X:
    return X("Inverter", check(cls))


def face(cls: str = "person") -> X:
    return X("HeadingController", class_=cls)


def wait(seconds: float) -> X:
    return X("Wait", seconds=seconds)


def wait_for(cls: str = "person", timeout: float | None = None) -> X:
    return X("WaitForDetection", class_=cls, **({"timeout": timeout} if timeout is not None else {}))


def guarded_go(goal: str, on_person: X, attempts: int = -1) -> X:
    """Go to goal, halting while a person is in view and doing on_person meanwhile, then resume."""
    return X("RetryUntilSuccessful",
             FB(RS(not_seen(), go(goal)), X("ForceFailure", on_person)),
             num_attempts=attempts)
