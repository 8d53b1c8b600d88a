"""Small builders for the blind4 trees (PyTrees JSON for PyRoboSim, BT.CPP XML for the Panther)."""
import json

# ---------------- PyRoboSim (PyTrees JSON)
def nav(t): return {"type": "action", "name": f"go to {t}", "action": "navigate", "params": {"target_location": t}}
def det(o): return {"type": "action", "name": f"detect {o}", "action": "detect", "params": {"object": o}}
def pick(o): return {"type": "action", "name": f"pick {o}", "action": "pick", "params": {"object": o}}
def place(): return {"type": "action", "name": "place", "action": "place", "params": {}}
def open_(): return {"type": "action", "name": "open", "action": "open", "params": {}}
def close_(): return {"type": "action", "name": "close", "action": "close", "params": {}}
def seq(*c, name="seq"): return {"type": "sequence", "name": name, "memory": True, "children": flat(c)}
def sel(*c, name="sel"): return {"type": "selector", "name": name, "memory": True, "children": flat(c)}
def retry(n, c): return {"type": "decorator", "decorator": "retry", "name": f"retry {n}", "num_failures": n, "child": c}
def timeout(s, c): return {"type": "decorator", "decorator": "timeout", "name": f"within {s}s", "duration": s, "child": c}
def flat(c):
    out = []
    for x in c:
        if isinstance(x, list): out += flat(x)
        elif x is not None: out.append(x)
    return out
def take(o, src, opn=False):
    return [nav(src), open_() if opn else None, det(o), pick(o)]
def put(dst):
    return [nav(dst), place()]
def fetch(o, src, dst, opn=False, opn_dst=False):
    return take(o, src, opn) + put(dst)
def pj(root): return json.dumps({"root": root}, indent=1)

# ---------------- Panther (BT.CPP v4 XML)
def X(body):
    return ('<root BTCPP_format="4" main_tree_to_execute="MainTree">\n'
            '  <BehaviorTree ID="MainTree">\n' + body + '\n  </BehaviorTree>\n</root>\n')
def N(g): return f'<Navigate goal="{g}"/>'
def S(*c): return "<Sequence>" + "".join(c) + "</Sequence>"
def SM(*c): return "<SequenceWithMemory>" + "".join(c) + "</SequenceWithMemory>"
def RS(*c): return "<ReactiveSequence>" + "".join(c) + "</ReactiveSequence>"
def FB(*c): return "<Fallback>" + "".join(c) + "</Fallback>"
def RF(*c): return "<ReactiveFallback>" + "".join(c) + "</ReactiveFallback>"
def INV(c): return f"<Inverter>{c}</Inverter>"
def FS(c): return f"<ForceSuccess>{c}</ForceSuccess>"
def FF(c): return f"<ForceFailure>{c}</ForceFailure>"
def REP(n, c): return f'<Repeat num_cycles="{n}">{c}</Repeat>'
def RETRY(n, c): return f'<RetryUntilSuccessful num_attempts="{n}">{c}</RetryUntilSuccessful>'
def TO(ms, c): return f'<Timeout msec="{ms}">{c}</Timeout>'
def W(s): return f'<Wait seconds="{s}"/>'
def WFD(cls, t=None): return f'<WaitForDetection class="{cls}"' + (f' timeout="{t}"' if t is not None else "") + "/>"
def CD(cls): return f'<CheckDetection class="{cls}"/>'
def HC(cls="person"): return f'<HeadingController class="{cls}"/>'
def SPIN(angle=None, direction=None, speed=None):
    a = f' angle="{angle}"' if angle is not None else f' direction="{direction}"'
    return "<Spin" + a + (f' speed="{speed}"' if speed else "") + "/>"
def FWD(d): return f'<MoveForward distance="{d}"/>'
def BACK(d): return f'<BackUp distance="{d}"/>'
def guarded_nav(g, wait=2):
    """Go to g but stop while a person is in the way, then resume."""
    return RETRY(40, FB(RS(INV(CD("person")), N(g)), FF(W(wait))))
def faced_nav(g):
    return RETRY(-1, FB(RS(INV(CD("person")), N(g)), FF(HC("person"))))
