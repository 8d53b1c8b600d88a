# BT operators of BehaviorTree.CPP v4 as this robot's runtime executes them (robot/btcpp.py: the
# BT.CPP tick/halt rules, docs/btcpp_semantics.md). XML attributes of a control node are its
# fields; they arrive as text and are converted by the type declared here.
# `permitted: false`: the node exists in BT.CPP but this robot refuses it (operator_not_permitted).
# A tag that is neither an operator nor a skill is unknown_operator (with children) or
# unknown_skill (a leaf): BT.CPP's "unknown node".

operators:
  Sequence:
    kind: composite
    permitted: true
    description: >-
      Tick children in order; SUCCESS when all succeed. While a child is RUNNING the sequence
      resumes at it next tick (earlier children are not re-ticked). A FAILURE halts everything
      and the next tick starts again from the first child.
    children: {min: 1}

  SequenceWithMemory:
    kind: composite
    permitted: true
    description: >-
      Like Sequence, but after a FAILURE it resumes at the child that failed instead of
      restarting: children that already succeeded are never re-run (e.g. a patrol that keeps
      its progress).
    children: {min: 1}

  ReactiveSequence:
    kind: composite
    permitted: true
    description: >-
      Re-tick from the first child on every tick while a later child runs: a condition in front
      (CheckDetection, Inverter of CheckDetection) is re-checked every tick, and its FAILURE halts
      the running action at once. Only the last child should be a long-running action.
    children: {min: 1}

  Fallback:
    kind: composite
    permitted: true
    description: >-
      Try children in order until one succeeds; FAILURE only if all fail. A RUNNING child is
      resumed next tick (earlier children are not re-tried while it runs).
    children: {min: 1}

  ReactiveFallback:
    kind: composite
    permitted: true
    description: >-
      Re-tick from the first child on every tick: when an earlier child (a condition such as
      CheckDetection) succeeds, the running later child is halted and the fallback succeeds.
      The pattern for "do X until Y is seen".
    children: {min: 1}

  Parallel:
    kind: composite
    permitted: true
    description: >-
      Tick all children every tick (children that finished are not ticked again). SUCCESS once
      success_count children succeeded; FAILURE once failure_count children failed. Negative
      counts count from the number of children (-1 = all). Only one child may drive the base.
    fields:
      success_count: {type: integer, default: -1, minimum: -100, maximum: 100, description: "Children that must succeed (-1: all)."}
      failure_count: {type: integer, default: 1, minimum: -100, maximum: 100, description: "Failures that fail the Parallel (default 1)."}
    children: {min: 1}

  Inverter:
    kind: decorator
    permitted: true
    description: Swap the child's SUCCESS and FAILURE; RUNNING stays RUNNING.

  ForceSuccess:
    kind: decorator
    permitted: true
    description: SUCCESS when the child completes either way (RUNNING while it runs).

  ForceFailure:
    kind: decorator
    permitted: true
    description: FAILURE when the child completes either way; e.g. a recovery step that must still count as a failed attempt.

  KeepRunningUntilFailure:
    kind: decorator
    permitted: true
    description: Restart the child every time it succeeds (RUNNING); FAILURE when it fails.

  RetryUntilSuccessful:
    kind: decorator
    permitted: true
    description: >-
      Run the child again after each FAILURE, up to num_attempts attempts in total; FAILURE after
      the last failed attempt, SUCCESS as soon as the child succeeds. num_attempts -1: forever.
    fields:
      num_attempts: {type: integer, required: true, minimum: -1, maximum: 100, description: "Attempts in total (-1: forever)."}

  Repeat:
    kind: decorator
    permitted: true
    description: >-
      Run the child num_cycles times in a row while it succeeds; a FAILURE fails at once.
      num_cycles -1: forever (a patrol loop; stop it with a ReactiveFallback above it).
    fields:
      num_cycles: {type: integer, required: true, minimum: -1, maximum: 1000, description: "Successful runs needed (-1: forever)."}

  Timeout:
    kind: decorator
    permitted: true
    description: Halt the child and FAIL if it is still running msec milliseconds after it started.
    fields:
      msec: {type: integer, required: true, minimum: 1, maximum: 3600000, description: "Milliseconds the child may run."}

  Delay:
    kind: decorator
    permitted: true
    description: Wait delay_msec milliseconds (RUNNING), then tick the child and pass its status through.
    fields:
      delay_msec: {type: integer, required: true, minimum: 0, maximum: 3600000, description: "Milliseconds to wait first."}

  Action:
    kind: action
    aliases: [action]
    permitted: true
    description: >-
      A skill from the skill library: <Navigate goal="elevator"/> (or <Action ID="Navigate" .../>).
      Each attribute is a port: a literal, or {key} to read (input) or write (output) the
      blackboard entry key. Numbers are written as text ("1.5"); bools as true/false.
    fields: {}

  ScriptCondition:
    kind: condition
    aliases: [condition]
    permitted: true
    description: >-
      <ScriptCondition code="KEY OP VALUE"/>: SUCCESS when the blackboard comparison holds, FAILURE
      otherwise (an entry that is not set is FAILURE). OP is == != > >= < <=; VALUE a number,
      true/false or 'text'; code="KEY" alone tests that the entry is set and non-empty. Only this
      one-comparison form of BT.CPP's script language is supported.
    fields: {}

  # Exist in BT.CPP v4, not permitted on this robot.
  SubTree:
    kind: action
    permitted: false
    description: Run another BehaviorTree of the document. Not permitted; write one self-contained tree.
  Script:
    kind: action
    permitted: false
    description: Run a BT.CPP script (assignments). Not permitted; this robot runs no scripts.
  SetBlackboard:
    kind: action
    permitted: false
    description: Write a blackboard entry. Not permitted; skills write their outputs.
  AlwaysSuccess:
    kind: action
    permitted: false
    description: A leaf that succeeds. Not permitted; use ForceSuccess around a real step.
  AlwaysFailure:
    kind: action
    permitted: false
    description: A leaf that fails. Not permitted; use ForceFailure around a real step.
  Switch2:
    kind: composite
    permitted: false
    description: Pick a child by a blackboard value. Not permitted.
  Switch3:
    kind: composite
    permitted: false
    description: Pick a child by a blackboard value. Not permitted.
  IfThenElse:
    kind: composite
    permitted: false
    description: Two or three children, if/then/else. Not permitted; use a Fallback of ReactiveSequences.
  WhileDoElse:
    kind: composite
    permitted: false
    description: Reactive if/then/else. Not permitted; use a ReactiveFallback.
  RunOnce:
    kind: decorator
    permitted: false
    description: Run the child only once. Not permitted.
