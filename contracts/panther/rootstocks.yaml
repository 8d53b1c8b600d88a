# Rootstocks: BT templates for the Panther's recurring reactive patterns. The template is the tree
# in the PyTrees-JSON shape with BT.CPP v4 operator names (the shared tree model); the robot fills
# the slots and returns it both as that JSON and as BT.CPP XML text (instantiate_rootstock's
# `text`), to submit with format "xml". Syntax: "{{slot}}" (a string that is only a placeholder
# keeps the slot's type: an integer stays an integer), {"$when": slot, "node": N},
# {"$unless": slot, "node": N}, {"$for": slot, "as": name, "node": N}.

rootstocks:
  patrol_and_return:
    description: >-
      Drive through the waypoints in order, again and again, until an object of the class is
      seen (or the loops are done), then return home. The detection is checked every tick, so it
      interrupts a drive at once.
    when_to_use: '"Patrol between A and B until you see someone, then come back", "do 3 rounds of A, B, C and return".'
    anti_pattern: >-
      Do not put CheckDetection in a plain Sequence or Fallback with the patrol: it would be
      checked only between drives. It goes first in a ReactiveFallback above the Repeat.
    slots:
      waypoints: {type: string_list, vocabulary: [waypoint], required: true, min_items: 1, description: "Patrol waypoints, in order."}
      home: {type: string, vocabulary: [waypoint], default: nrg_entrance, description: "Where to return."}
      stop_on: {type: string, vocabulary: [detection_class], default: person, description: "What ends the patrol when seen."}
      cycles: {type: integer, default: -1, minimum: -1, maximum: 100, description: "Rounds to drive (-1: until stop_on is seen)."}
    template:
      root:
        type: Sequence
        name: patrol and return
        children:
          - type: ReactiveFallback
            name: "patrol until a {{stop_on}} is seen"
            children:
              - {type: action, name: "{{stop_on}} seen?", action: CheckDetection, params: {class: "{{stop_on}}"}}
              - type: decorator
                decorator: Repeat
                name: patrol rounds
                num_cycles: "{{cycles}}"
                child:
                  type: Sequence
                  name: one round
                  children:
                    - $for: waypoints
                      as: w
                      node: {type: action, name: "go to {{w}}", action: Navigate, params: {goal: "{{w}}"}}
          - {type: action, name: "return to {{home}}", action: Navigate, params: {goal: "{{home}}"}}

  spin_until_detect:
    description: >-
      Turn in place (continuously, one way) until an object of the class is in view, then stop;
      optionally keep facing it until it leaves.
    when_to_use: '"Spin slowly until you see a person", "look around until someone shows up, then face them".'
    anti_pattern: >-
      Do not use Spin with an angle inside a plain Sequence after a WaitForDetection: the robot
      must keep turning while it looks, so CheckDetection goes first in a ReactiveFallback and the
      Spin has a direction (it runs until halted).
    slots:
      target: {type: string, vocabulary: [detection_class], default: person, description: "What to look for."}
      direction: {type: string, enum: [left, right], default: left, description: "Which way to turn."}
      speed: {type: number, default: 0.3, minimum: 0.05, maximum: 1.0, description: "Turn rate, rad/s (0.2 slow)."}
      then_face: {type: bool, default: false, description: "After the detection, face the target until it leaves."}
    template:
      root:
        type: Sequence
        name: "spin until a {{target}} is seen"
        children:
          - type: ReactiveFallback
            name: "look for a {{target}}"
            children:
              - {type: action, name: "{{target}} seen?", action: CheckDetection, params: {class: "{{target}}"}}
              - {type: action, name: "spin {{direction}}", action: Spin, params: {direction: "{{direction}}", speed: "{{speed}}"}}
          - $when: then_face
            node: {type: action, name: "face the {{target}}", action: HeadingController, params: {class: "{{target}}"}}

  retry_with_backup:
    description: >-
      Try to reach a goal; after each failed attempt back up and wait, then try again, up to
      attempts times in all; if every attempt failed, give up and go to a fallback waypoint.
    when_to_use: '"Go to the elevator; if it fails back up, wait and retry, 3 tries, then come back to the lab entrance".'
    anti_pattern: >-
      Do not put BackUp after Navigate in a Sequence under the retry: the recovery must run only
      on failure (Fallback) and must still fail the attempt (ForceFailure), or the retry stops
      after the first backup.
    slots:
      goal: {type: string, vocabulary: [waypoint], required: true, description: "Where to go."}
      attempts: {type: integer, default: 3, minimum: 1, maximum: 20, description: "Navigate attempts in all."}
      backup_m: {type: number, default: 0.5, minimum: 0.05, maximum: 2.0, description: "Metres to back up after a failure."}
      wait_s: {type: number, default: 2.0, minimum: 0, maximum: 60, description: "Seconds to wait after backing up."}
      give_up_at: {type: string, vocabulary: [waypoint], description: "Where to go when all attempts failed (omit: just fail)."}
    template:
      root:
        type: Fallback
        name: "reach {{goal}} or give up"
        children:
          - type: decorator
            decorator: RetryUntilSuccessful
            name: "try {{attempts}} times"
            num_attempts: "{{attempts}}"
            child:
              type: Fallback
              name: "go to {{goal}} or recover"
              children:
                - {type: action, name: "go to {{goal}}", action: Navigate, params: {goal: "{{goal}}"}}
                - type: decorator
                  decorator: ForceFailure
                  name: recovery (still a failed attempt)
                  child:
                    type: Sequence
                    name: recover
                    children:
                      - {type: action, name: "back up {{backup_m}} m", action: BackUp, params: {distance: "{{backup_m}}"}}
                      - {type: action, name: "wait {{wait_s}} s", action: Wait, params: {seconds: "{{wait_s}}"}}
          - $when: give_up_at
            node: {type: action, name: "give up: go to {{give_up_at}}", action: Navigate, params: {goal: "{{give_up_at}}"}}

  wait_then_go:
    description: Stay and watch until an object of the class is seen, then drive to the goal.
    when_to_use: '"Wait until a person is spotted, then go to the staircase".'
    anti_pattern: >-
      Do not use CheckDetection for the waiting: it is instant and fails at once when nobody is
      there; WaitForDetection keeps running until the detection.
    slots:
      target: {type: string, vocabulary: [detection_class], default: person, description: "What to wait for."}
      goal: {type: string, vocabulary: [waypoint], required: true, description: "Where to go after the detection."}
      start_at: {type: string, vocabulary: [waypoint], description: "Optional: drive here first and wait there."}
    template:
      root:
        type: Sequence
        name: "wait for a {{target}}, then go to {{goal}}"
        children:
          - $when: start_at
            node: {type: action, name: "go to {{start_at}}", action: Navigate, params: {goal: "{{start_at}}"}}
          - {type: action, name: "wait for a {{target}}", action: WaitForDetection, params: {class: "{{target}}"}}
          - {type: action, name: "go to {{goal}}", action: Navigate, params: {goal: "{{goal}}"}}

  face_while_present:
    description: >-
      Wait until an object of the class (a person) is seen, face it while it stays, and succeed
      when it has left; with forever, start over and wait for the next one.
    when_to_use: '"When a person appears, turn to face them until they leave", "face everyone who comes by".'
    anti_pattern: >-
      Do not start HeadingController without a detection in front of it: it fails at once when
      nothing is in view. Do not wrap it in Repeat: it succeeds when the person leaves, so a
      Repeat over the pair (detect, then face) is the loop.
    slots:
      target: {type: string, vocabulary: [detection_class], default: person, description: "What to face."}
      forever: {type: bool, default: false, description: "Keep waiting for the next one after each leaves."}
    template:
      root:
        type: Sequence
        name: "face a {{target}} while present"
        children:
          - $unless: forever
            node:
              type: Sequence
              name: "wait and face"
              children:
                - {type: action, name: "wait for a {{target}}", action: WaitForDetection, params: {class: "{{target}}"}}
                - {type: action, name: "face the {{target}}", action: HeadingController, params: {class: "{{target}}"}}
          - $when: forever
            node:
              type: decorator
              decorator: Repeat
              name: every visitor
              num_cycles: -1
              child:
                type: Sequence
                name: "wait and face"
                children:
                  - {type: action, name: "wait for a {{target}}", action: WaitForDetection, params: {class: "{{target}}"}}
                  - {type: action, name: "face the {{target}}", action: HeadingController, params: {class: "{{target}}"}}
