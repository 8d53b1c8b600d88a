"""Small builders for the blind5 trees: PyTrees JSON (PyRoboSim) and BT.CPP v4 XML (Panther)."""

from __future__ import annotations

from xml.sax.saxutils import quoteattr

# --- PyTrees JSON ---------------------------------------------------------------------------


def nav(target: str) -> dict:
    return {"type": "action", "name": f"go to {target}", "action": "navigate", "params": {"target_location": target}}


def det(obj: str) -> dict:
    return {"type": "action", "name": f"look for {obj}", "action": "detect", "params": {"object": obj}}


def pick(obj: str) -> dict:
    return {"type": "action", "name": f"pick {obj}", "action": "pick", "params": {"object": obj}}


def place(where: str | None = None) -> dict:
    params = {"target_location": where} if where else {}
    return {"type": "action", "name": f"place{' at ' + where if where else ''}", "action": "place", "params": params}


def open_(where: str | None = None) -> dict:
    params = {"target_location": where} if where else {}
    return {"type": "action", "name": f"open{' ' + where if where else ''}", "action": "open", "params": params}


def seq(*children: dict, name: str = "steps") -> dict:
    return {"type": "sequence", "name": name, "memory": True, "children": list(children)}


def sel(*children: dict, name: str = "first that works") -> dict:
    return {"type": "selector", "name": name, "memory": True, "children": list(children)}


def retry(n: int, child: dict) -> dict:
    return {"type": "decorator", "decorator": "retry", "name": f"retry x{n}", "num_failures": n, "child": child}


def ok() -> dict:
    """A leaf that always succeeds: the blackboard's ``always`` entry (initialised true) is truthy."""
    return {"type": "condition", "name": "nothing to do", "key": "always", "operator": "truthy"}


def tree(root: dict, uses_ok: bool = False) -> dict:
    out: dict = {"root": root}
    if uses_ok:
        out["blackboard"] = {"initial": {"always": True}}
    return out


def bring(obj: str, src: str, dst: str, opening: bool = False) -> list[dict]:
    """Go to src (open it), pick obj, go to dst, put it down: the steps, to splice into a sequence."""
    steps = [nav(src)]
    if opening:
        steps.append(open_())
    return steps + [pick(obj), nav(dst), place()]


# --- BT.CPP v4 XML --------------------------------------------------------------------------


class X:
    """An XML element: tag, attributes, children."""

    def __init__(self, tag: str, *children: "X", **attrs: object) -> None:
        self.tag, self.children = tag, list(children)
        self.attrs = {k.rstrip("_"): v for k, v in attrs.items()}

    def render(self, indent: int = 2) -> str:
        pad = " " * indent
        attrs = "".join(f" {k}={quoteattr(str(v))}" for k, v in self.attrs.items())
        if not self.children:
            return f"{pad}<{self.tag}{attrs}/>"
        inner = "\n".join(c.render(indent + 2) for c in self.children)
        return f"{pad}<{self.tag}{attrs}>\n{inner}\n{pad}</{self.tag}>"


def xml_doc(root: X) -> str:
    body = root.render(4)
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<root BTCPP_format="4" main_tree_to_execute="MainTree">\n'
            f'  <BehaviorTree ID="MainTree">\n{body}\n  </BehaviorTree>\n</root>\n')


def Seq(*c: X) -> X: return X("Sequence", *c)
def SeqMem(*c: X) -> X: return X("SequenceWithMemory", *c)
def RSeq(*c: X) -> X: return X("ReactiveSequence", *c)
def Fb(*c: X) -> X: return X("Fallback", *c)
def RFb(*c: X) -> X: return X("ReactiveFallback", *c)
def Inv(c: X) -> X: return X("Inverter", c)
def FSucc(c: X) -> X: return X("ForceSuccess", c)
def FFail(c: X) -> X: return X("ForceFailure", c)
def Retry(n: int, c: X) -> X: return X("RetryUntilSuccessful", c, num_attempts=n)
def Rep(n: int, c: X) -> X: return X("Repeat", c, num_cycles=n)
def Tmo(msec: int, c: X) -> X: return X("Timeout", c, msec=msec)
def Go(goal: str) -> X: return X("Navigate", goal=goal)
def Wait(s: float) -> X: return X("Wait", seconds=s)
def SpinA(angle: float) -> X: return X("Spin", angle=angle)
def SpinD(direction: str, speed: float = 0.5) -> X: return X("Spin", direction=direction, speed=speed)
def Back(d: float) -> X: return X("BackUp", distance=d)
def Fwd(d: float) -> X: return X("MoveForward", distance=d)
def WaitFor(cls: str, timeout: float | None = None) -> X:
    return X("WaitForDetection", class_=cls) if timeout is None else X("WaitForDetection", class_=cls, timeout=timeout)
def See(cls: str) -> X: return X("CheckDetection", class_=cls)
def Face(cls: str = "person") -> X: return X("HeadingController", class_=cls)


def guarded(goal: str, on_person: X | None = None, attempts: int = -1) -> X:
    """Go to goal, but while a person is in view stand still (or do on_person), then resume."""
    while_seen = on_person if on_person is not None else Wait(2)
    return Retry(attempts, Fb(RSeq(Inv(See("person")), Go(goal)), FFail(while_seen)))
