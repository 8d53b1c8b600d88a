# Skill library of the PyRoboSim robot. Every leaf of a behavior tree names one of these.
#
# Parameter types: string, number, integer, bool, pose {x, y, yaw}, path [pose, ...].
# `vocabulary` lists the world-vocabulary classes a string must come from
# (room, location, spawn, object, category, hallway). `sources` says where a value may come
# from: a literal written in the tree, or a blackboard key read when the action starts.
# Outputs are written to the blackboard only under the keys a tree maps in `outputs`.
# `summary` lists ways to say one step in plain words, most specific first: the first whose
# {placeholders} are all given is used (consoles show it before the operator confirms).

common_outputs: &outputs
  status: {type: string, description: "The simulator's execution status name: SUCCESS, PLANNING_FAILURE, EXECUTION_FAILURE, PRECONDITION_FAILURE, CANCELED, ..."}
  message: {type: string, description: "The simulator's message about the outcome (empty on plain success)."}
  detected_objects: {type: list, description: "Instance names of the objects the last detect found, e.g. [bread0]."}
  detected_categories: {type: list, description: "Categories of those objects, e.g. [bread]."}
  robot_location: {type: string, description: "The location or spawn the robot is at after the action."}
  held_object: {type: string, description: "Instance name of the object in the gripper, or null."}
  held_category: {type: string, description: "Category of the object in the gripper, or null."}

skills:
  navigate:
    summary: ["go to {target_location}", "drive to pose {pose}", "follow a path of {path}"]
    description: >-
      Plan a path to a room, a location or an object spawn (or to a pose, or follow a given path)
      and drive there. Give exactly one of target_location, pose or path.
    params:
      target_location:
        aliases: [target_loc]
        type: string
        vocabulary: [room, location, spawn]
        description: "Where to go: a room (dining), a location (pantry) or a spawn (table_tabletop)."
      pose:
        type: pose
        sources: [literal]
        description: "A goal pose {x, y, yaw} in metres and radians, world frame."
      path:
        type: path
        sources: [literal]
        description: "A list of poses to follow in order."
    exactly_one_of: [[target_location, pose, path]]
    outputs: *outputs
    conditions:
      success: The robot reached the target and stands at it (robot_location names it).
      running: The robot is planning or following its path.
      failure: No path could be planned (PLANNING_FAILURE) or the drive was interrupted.
    hints:
      verbs: [navigate, go, head, drive, move, travel, return, come back, go back, proceed, visit, end up, finish at, stop at, end at, be at]
      phrases: ["go to X", "head over to X", "return to X", "end in X", "come back to X"]

  detect:
    summary: ["look for {object}", "look at what is there"]
    description: >-
      Look at the object spawn the robot stands at and report the objects there. With `object`
      (an instance name or a category), succeed only if a matching object is seen.
    params:
      object:
        type: string
        vocabulary: [object, category]
        description: "What to look for: a category (bread) or an instance name (bread0). Omit to report everything."
    outputs: *outputs
    conditions:
      success: The robot is at an object spawn that is open, and (when `object` is given) a matching object is there.
      running: Never for long; detection is immediate.
      failure: The robot is not at an object spawn, the spawn is closed, or no matching object is there.
    hints:
      verbs: [detect, look for, search, find, check, see, locate, spot, scan, look]
      phrases: ["search X for Y", "check X for Y", "look for Y in X", "if found"]

  pick:
    summary: ["pick up {object}"]
    description: >-
      Grasp an object at the robot's current spawn. The robot must stand where the object is and
      hold nothing. No prior detect is needed.
    params:
      object:
        type: string
        vocabulary: [object, category]
        required: true
        description: "What to pick: a category (bread) or an instance name (bread0)."
    outputs: *outputs
    conditions:
      success: The object is in the gripper (held_object names it).
      running: The arm is moving.
      failure: The gripper is already full, no such object is at the robot's spawn, or the spawn is closed.
    hints:
      verbs: [pick, pick up, grab, take, fetch, get, collect, grasp, lift, retrieve, bring, carry]
      phrases: ["pick Y up", "grab Y", "bring me Y", "fetch Y"]

  place:
    summary: ["put it down on {target_location}", "put down what it holds"]
    description: >-
      Put the held object down at the object spawn the robot stands at. With `target_location`, the
      robot must already be there (navigate first); place never drives.
    params:
      target_location:
        aliases: [target_loc]
        type: string
        vocabulary: [location, spawn]
        description: "Optional check: the spawn (or location) the robot must be at to place."
    outputs: *outputs
    conditions:
      success: The object now rests on the spawn and the gripper is empty.
      running: The arm is moving.
      failure: Nothing is held, the robot is not at an object spawn (or not at target_location), the spawn is closed, or there is no free space.
    hints:
      verbs: [place, put, put down, set, set down, drop, drop off, leave, deposit, deliver, lay, rest, store, stow]
      phrases: ["place it on X", "set it on X", "put it in X", "leave it at X", "drop it off at X"]

  open:
    summary: ["open {target_location}", "open it"]
    description: >-
      Open the furniture the robot stands at (e.g. fridge). Opening an open location succeeds.
      With `target_location`, the robot must already be there.
    params:
      target_location:
        aliases: [target_loc]
        type: string
        vocabulary: [location, spawn]
        description: "Optional check: the location the robot must be at."
    outputs: *outputs
    conditions:
      success: The location is open.
      running: The door is moving.
      failure: The robot is not at an openable location or is holding an object.
    hints:
      verbs: [open, unlock, pull open]
      phrases: ["open X", "open it first", "open the door of X"]

  close:
    summary: ["close {target_location}", "close it"]
    description: >-
      Close the furniture the robot stands at. With `target_location`, the robot must already be there.
      The gripper must be empty.
    params:
      target_location:
        aliases: [target_loc]
        type: string
        vocabulary: [location, spawn]
        description: "Optional check: the location the robot must be at."
    outputs: *outputs
    conditions:
      success: The location is closed.
      running: The door is moving.
      failure: The robot is not at an openable location or is holding an object.
    hints:
      verbs: [close, shut, close up]
      phrases: ["close X", "shut the door of X", "close it afterwards"]
