"""Writes the blind4 suites, scenarios and trees from pyro.py and panther.py."""
import json, shutil, sys
from pathlib import Path
import yaml
import pyro, panther

OUT = Path(__file__).resolve().parent.parent
WT = OUT.parent.parent / "contracts" / "panther" / "scenarios"

def task(d, expect="bt"):
    out = {"id": d["id"], "task_prompt": d["prompt"], "archetype": d["archetype"]}
    if d.get("variation"): out["variation"] = d["variation"]
    out["expect"] = expect
    if d.get("world"): out["world"] = d["world"]
    if expect == "bt": out["success"] = d["success"]
    return out

def suite(name, env, tasks, path, timeout):
    data = {"suite_name": name, "environment": env, "runtime": {"timeout_s": timeout}, "tasks": tasks}
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=120), encoding="utf-8")

for sub in ["reference/pyrobosim", "reference/panther", "wrong/pyrobosim", "wrong/panther", "scenarios"]:
    d = OUT / sub
    if d.exists(): shutil.rmtree(d)
    d.mkdir(parents=True)

suite("blind4_pyrobosim", "pyrobosim", [task(d) for d in pyro.T], OUT / "pyrobosim.yaml", 120)
suite("blind4_pyrobosim_ooc", "pyrobosim", [task(d, "refusal") for d in pyro.OOC], OUT / "ooc.yaml", 120)
suite("blind4_panther", "panther", [task(d) for d in panther.T], OUT / "panther.yaml", 120)
suite("blind4_panther_ooc", "panther", [task(d, "refusal") for d in panther.OOC], OUT / "panther_ooc.yaml", 120)

from lib import pj
for d in pyro.T:
    (OUT / "reference/pyrobosim" / f"{d['id']}.json").write_text(pj(d["ref"]) + "\n")
    (OUT / "wrong/pyrobosim" / f"{d['id']}.json").write_text(pj(d["wrong"]) + "\n")
for d in pyro.OOC:
    (OUT / "wrong/pyrobosim" / f"{d['id']}.json").write_text(pj(d["wrong"]) + "\n")
for d in panther.T:
    (OUT / "reference/panther" / f"{d['id']}.xml").write_text(d["ref"])
    (OUT / "wrong/panther" / f"{d['id']}.xml").write_text(d["wrong"])
for d in panther.OOC:
    (OUT / "wrong/panther" / f"{d['id']}.xml").write_text(d["wrong"])

for old in WT.glob("blind4_*.yaml"): old.unlink()
for name, spec in panther.SCEN.items():
    text = yaml.safe_dump(spec, sort_keys=False, width=120)
    (OUT / "scenarios" / f"{name}.yaml").write_text(text)
    (WT / f"{name}.yaml").write_text(text)
print(len(pyro.T), len(pyro.OOC), len(panther.T), len(panther.OOC), len(panther.SCEN))
