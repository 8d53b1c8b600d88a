# BT operators of the PyTrees JSON spec as this robot's runtime (py_trees) can build them.
# An operator listed here with `permitted: false` exists in the format but this robot does not
# allow it: the gate answers `operator_not_permitted`. A node type not listed at all is
# `unknown_operator`. get_bt_operators publishes only the permitted ones.
#
# Field types: bool, integer, number, string, any; `enum` restricts values, `minimum`/`maximum`
# bound numbers. Composites take `children`, decorators exactly one `child`.

operators:
  sequence:
    kind: composite
    permitted: true
    description: >-
      Tick children left to right; succeed when all succeed, fail at the first failure.
      With memory (the default) a child that succeeded is not ticked again while a later child runs;
      without memory every tick restarts from the first child, which re-runs finished actions.
    fields:
      memory: {type: bool, default: true, description: "Resume at the running child instead of restarting each tick."}
    children: {min: 1}

  selector:
    kind: composite
    aliases: [fallback]
    permitted: true
    description: >-
      Tick children left to right until one succeeds (a fallback); fail only if all fail.
      With memory (the default) a running child keeps running; without memory earlier children
      are re-tried on every tick and may pre-empt it.
    fields:
      memory: {type: bool, default: true, description: "Resume at the running child instead of re-trying earlier ones."}
    children: {min: 1}

  parallel:
    kind: composite
    permitted: true
    description: Tick all children every tick; the policy decides success.
    fields:
      policy: {type: string, enum: [success_on_all, success_on_one], default: success_on_all, description: "success_on_all: every child must succeed; success_on_one: one success is enough. Any failure fails the parallel."}
      synchronise: {type: bool, default: true, description: "success_on_all only: children that succeeded are not ticked again."}
    children: {min: 1}

  inverter:
    kind: decorator
    permitted: true
    description: Swap the child's SUCCESS and FAILURE.
    fields: {}

  retry:
    kind: decorator
    permitted: true
    description: Re-run the child after a failure, failing only after num_failures failures.
    fields:
      num_failures: {type: integer, required: true, minimum: 1, maximum: 100, description: "How many failures to tolerate before failing."}

  repeat:
    kind: decorator
    permitted: true
    description: Run the child again after each success until it has succeeded num_success times; a failure fails at once.
    fields:
      num_success: {type: integer, required: true, minimum: 1, maximum: 1000, description: "How many successes are needed."}

  timeout:
    kind: decorator
    permitted: true
    description: Fail the child (and halt it) if it runs longer than duration seconds.
    fields:
      duration: {type: number, required: true, minimum: 0.01, maximum: 3600, description: "Seconds the child may run."}

  failure_is_success:
    kind: decorator
    permitted: false
    description: Report the child's FAILURE as SUCCESS.
    fields: {}

  success_is_failure:
    kind: decorator
    permitted: false
    description: Report the child's SUCCESS as FAILURE.
    fields: {}

  condition:
    kind: condition
    permitted: true
    description: >-
      Compare a blackboard value; SUCCESS when the comparison holds, FAILURE otherwise
      (a key that is not set is FAILURE). `in`: the current value is in the given value;
      `contains`: the given value is in the current value; `truthy`: the value is non-empty/true.
    fields:
      key: {type: string, required: true, description: "Blackboard key to read."}
      operator: {type: string, required: true, enum: ["==", "!=", ">", ">=", "<", "<=", "in", "contains", "truthy"], description: "Comparison."}
      value: {type: any, description: "Value to compare with; not used by truthy."}

  action:
    kind: action
    permitted: true
    description: >-
      Run one skill from the skill library. `action` names the skill, `params` supplies its
      parameters (a literal, {"literal": V}, {"source": "blackboard", "key": K, "default": V},
      {"pose": {...}} or {"path": [...]}), `outputs` maps skill outputs to blackboard keys.
    fields: {}
