# Skill library of the Panther. Every leaf of a behavior tree names one of these; in BT.CPP XML a
# skill is an element <Navigate goal="elevator"/>, each parameter a port (attribute).
#
# Port types: string, number, integer, bool. `vocabulary` lists the world-vocabulary classes a
# string must come from (waypoint, detection_class). `sources`: a literal written in the tree, or
# a blackboard entry {key} read when the skill starts. `minimum`/`maximum`/`enum` bound values
# (bad_value otherwise). Outputs are written only to the {key} a tree maps an output port to.
# `summary` lists ways to say one step in plain words, most specific first.
#
# Real robot: Navigate/Spin/Wait/MoveForward/BackUp are Nav2 actions (NavigateToPose, Spin, Wait,
# DriveOnHeading, BackUp); the perception skills read the detector's topic (docs/ros2.md).

common_outputs: &outputs
  status: {type: string, description: "How the skill ended: SUCCESS, FAILURE, EXECUTION_FAILURE (Nav2 ABORTED), CANCELED, INVALID_ACTION."}
  message: {type: string, description: "Why, in words."}
  waypoint: {type: string, description: "The waypoint the robot stands at after the skill, or empty."}

detection_outputs: &detection_outputs
  status: {type: string, description: "SUCCESS or FAILURE."}
  message: {type: string, description: "Why, in words."}
  waypoint: {type: string, description: "The waypoint the robot stands at, or empty."}
  bearing: {type: number, description: "Direction of the nearest detection relative to the robot's heading, radians (left positive)."}
  distance: {type: number, description: "Distance to the nearest detection, metres."}

skills:
  Navigate:
    summary: ["go to {goal}"]
    description: >-
      Drive to a named waypoint with Nav2 (plan, follow, settle to the waypoint's heading).
      Long-running: RUNNING while driving. Halting it stops the robot where it is.
    params:
      goal:
        type: string
        required: true
        vocabulary: [waypoint]
        description: "Where to go: a waypoint name, e.g. kitchen_entrance (home is nrg_entrance)."
    outputs: *outputs
    conditions:
      success: The robot reached the waypoint (within 0.25 m and facing its heading).
      running: The robot is driving there.
      failure: Nav2 aborted (the path is blocked or the goal unreachable); the robot stops part-way.
    hints:
      verbs: [navigate, go, head, drive, move, travel, return, come back, go back, proceed, visit, patrol, tour, end at, finish at]
      phrases: ["go to X", "head to X", "return to X", "come back to X", "then to Y", "patrol between X and Y", "return home"]

  Spin:
    summary: ["spin {angle} rad", "spin {direction} until stopped"]
    description: >-
      Turn in place (Nav2 Spin). With angle: turn by that many radians (positive
      counter-clockwise/left, negative right; 6.28 is a full turn) and succeed. With direction
      instead: keep turning that way until the tree halts the skill (never succeeds by itself;
      put it under a ReactiveFallback with a CheckDetection in front). Give exactly one of angle
      or direction.
    params:
      angle:
        type: number
        minimum: -12.57
        maximum: 12.57
        description: "Radians to turn; positive left (counter-clockwise), negative right. 3.14 half a turn, 6.28 a full turn."
      direction:
        type: string
        enum: [left, right]
        description: "Turn continuously this way until halted."
      speed:
        type: number
        minimum: 0.05
        maximum: 1.0
        default: 0.5
        description: "Turn rate in rad/s (default 0.5; 0.2 is slow)."
    exactly_one_of: [[angle, direction]]
    outputs: *outputs
    conditions:
      success: The robot turned by angle.
      running: The robot is turning (always, with direction).
      failure: Never by itself; halted spins end CANCELED.
    hints:
      verbs: [spin, turn, rotate, pan, sweep, look around, scan, turn around]
      phrases: ["spin around", "turn around", "look around", "pan back and forth", "spin slowly until X", "sweep the area"]

  Wait:
    summary: ["wait {seconds} s"]
    description: Stay still for a number of seconds (Nav2 Wait), then succeed.
    params:
      seconds:
        type: number
        required: true
        minimum: 0
        maximum: 3600
        description: "How long to wait, seconds."
    outputs: *outputs
    conditions:
      success: The time has passed.
      running: Waiting.
      failure: Never.
    hints:
      verbs: [wait, pause, hold, stay, stand by, linger]
      phrases: ["wait for a bit", "wait N seconds", "pause for a moment"]

  MoveForward:
    summary: ["drive forward {distance} m"]
    description: Drive straight ahead by a distance (Nav2 DriveOnHeading), then succeed.
    params:
      distance:
        type: number
        required: true
        minimum: 0.05
        maximum: 5.0
        description: "Metres to drive forward (at most 5)."
      speed:
        type: number
        minimum: 0.05
        maximum: 0.5
        default: 0.3
        description: "m/s (default 0.3)."
    outputs: *outputs
    conditions:
      success: The robot drove the distance.
      running: Driving.
      failure: Never in this map (a real Nav2 aborts on a collision ahead).
    hints:
      verbs: [move forward, drive forward, go forward, advance, approach, step forward, move ahead, drive ahead]
      phrases: ["drive forward 1 meter", "move ahead a bit", "approach them"]

  BackUp:
    summary: ["back up {distance} m"]
    description: Drive straight backwards by a distance (Nav2 BackUp), then succeed. The usual recovery after a failed Navigate.
    params:
      distance:
        type: number
        required: true
        minimum: 0.05
        maximum: 2.0
        description: "Metres to back up (at most 2)."
      speed:
        type: number
        minimum: 0.05
        maximum: 0.3
        default: 0.15
        description: "m/s (default 0.15)."
    outputs: *outputs
    conditions:
      success: The robot backed up the distance.
      running: Backing up.
      failure: Never in this map (a real Nav2 aborts on a collision behind).
    hints:
      verbs: [back up, reverse, back off, retreat, move back, drive backwards]
      phrases: ["back up safely", "back up a bit", "reverse half a meter"]

  WaitForDetection:
    summary: ["wait until a {class} is seen (up to {timeout} s)", "wait until a {class} is seen"]
    description: >-
      Stay still and watch (the camera's field of view only) until an object of the class is
      detected: SUCCESS then, with its bearing and distance; FAILURE after timeout seconds. Without
      timeout it waits forever. Does not turn the robot: combine with Spin to look around.
    params:
      class:
        type: string
        required: true
        vocabulary: [detection_class]
        description: "What to wait for: person, chair or backpack."
      timeout:
        type: number
        minimum: 0
        maximum: 3600
        description: "Give up (FAILURE) after this many seconds; omit to wait forever."
    outputs: *detection_outputs
    conditions:
      success: An object of the class is in view.
      running: Nothing of the class is in view yet.
      failure: The timeout passed with nothing seen.
    hints:
      verbs: [wait for, watch for, wait until, look out for, await, wait until someone, when a person appears, until a person arrives]
      phrases: ["wait until a person is spotted", "wait for someone to arrive", "when someone shows up"]

  CheckDetection:
    node_type: condition
    summary: ["is a {class} in view?"]
    description: >-
      A condition: SUCCESS if an object of the class is detected right now, FAILURE otherwise
      (instant, never RUNNING). Put it first in a ReactiveSequence/ReactiveFallback so it is
      re-checked every tick while a long action runs.
    params:
      class:
        type: string
        required: true
        vocabulary: [detection_class]
        description: "What to look for: person, chair or backpack."
    outputs: *detection_outputs
    conditions:
      success: An object of the class is in view now.
      running: Never.
      failure: Nothing of the class is in view now.
    hints:
      verbs: [check, see, detect, spot, is there, if a person, until a person, when a person is detected, notice]
      phrases: ["until a person is spotted", "if someone is there", "abort if a person is detected", "while no one is around"]

  HeadingController:
    summary: ["face the {class} while they stay"]
    description: >-
      Turn in place to keep facing the nearest detected object of the class while it stays in
      view: RUNNING while it is seen, SUCCESS once it has left the view (half a second without a
      detection). FAILURE at once if none is in view when it starts: detect first (WaitForDetection
      or CheckDetection), then face.
    params:
      class:
        type: string
        required: true
        vocabulary: [detection_class]
        description: "What to face: usually person."
    outputs: *outputs
    conditions:
      success: The target left (was out of view for 0.5 s) after being faced.
      running: The target is in view and the robot keeps turning to face it.
      failure: No target of the class was in view at the start.
    hints:
      verbs: [face, turn to face, look at, track, follow with the camera, keep facing, watch, engage, greet]
      phrases: ["face them until they leave", "turn to face the person", "keep looking at them", "greet them"]
