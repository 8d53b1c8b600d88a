# Blind Panther suite, set 1: prompts written without seeing how the language is parsed.
# Reference trees: reference/panther/<id>.xml; deliberately wrong trees: wrong/panther/<id>.xml.
# Scenarios named blind_* are in contracts/panther/scenarios/. Where a prompt states a duration
# and the world offers no clock check, a scripted "observer" (blind_half_minute,
# blind_vending_linger) is only visible from where the robot should still be waiting at that
# moment, and a short horizon bounds the wait from above.
suite_name: blind_panther
environment: panther
world_file: world.yaml
runtime: {timeout_s: 60}
tasks:
  # --- tours with skips -------------------------------------------------------------------
  - id: bn_001
    task_prompt: "Hi! Could you do a full sweep of the floor for me? Stairwell, west hallway, lab, kitchen, vending machines, east hallway and finally the elevator, in that order. Leave out the kitchen though, they're mopping in there."
    archetype: tour_skip
    variation: chatty
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [staircase, hallway_west, lab_entrance, vending_machine, hallway_east, elevator]
      not_visited: [kitchen_entrance]
      ended_at: elevator

  - id: bn_002
    task_prompt: "usual east route (lab, kitchen, vending machine, east hallway) but skip the vending machine today. back home after"
    archetype: tour_skip
    variation: terse
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [lab_entrance, kitchen_entrance, hallway_east, nrg_entrance]
      not_visited: [vending_machine]
      returned_home: true

  - id: bn_003
    task_prompt: "Please drop by every waypoint on this floor except the staircase and the two hallway ends (any order you like), and finish back at the main entrance. Thanks so much!"
    archetype: tour_skip
    variation: polite
    expect: bt
    world: {scenario: quiet}
    success:
      not_visited: [staircase, hallway_west, hallway_east]
      min_counts: {Navigate: 5}
      ended_at: nrg_entrance

  - id: bn_004
    task_prompt: "Do 2 laps of: stairs, west hallway, entrance, lab. On the secnod lap dont bother with the stairs."
    archetype: tour_skip
    variation: typo
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [staircase, hallway_west, nrg_entrance, lab_entrance, hallway_west, nrg_entrance, lab_entrance]
      max_counts: {Navigate: 7}
      ended_at: lab_entrance

  # --- repeats ----------------------------------------------------------------------------
  - id: bn_005
    task_prompt: "Three laps between the kitchen and the vending machines, please (kitchen first), and then park by the elevator."
    archetype: tour_repeat
    variation: polite
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [kitchen_entrance, vending_machine, kitchen_entrance, vending_machine, kitchen_entrance, vending_machine, elevator]
      max_counts: {Navigate: 7}
      ended_at: elevator

  - id: bn_006
    task_prompt: "Okay so here's the plan: head to the lab first. From there, run out to the east hallway and come back to the lab, and do that out-and-back two times in total. You can just stay at the lab when you're finished."
    archetype: tour_repeat
    variation: chatty
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [lab_entrance, hallway_east, lab_entrance, hallway_east, lab_entrance]
      max_counts: {Navigate: 5}
      ended_at: lab_entrance

  - id: bn_007
    task_prompt: "stairwell then lift, twice over; home after"
    archetype: tour_repeat
    variation: terse
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [staircase, elevator, staircase, elevator, nrg_entrance]
      max_counts: {Navigate: 5}
      returned_home: true

  # --- plain patrols with counts ----------------------------------------------------------
  - id: bn_008
    task_prompt: "Do four patrol rounds of the hallway. One round = west end, then east end. You'll finish at the east end."
    archetype: patrol_count
    variation: plain
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [hallway_west, hallway_east, hallway_west, hallway_east, hallway_west, hallway_east, hallway_west, hallway_east]
      max_counts: {Navigate: 8}
      ended_at: hallway_east

  - id: bn_009
    task_prompt: "patrol the lab, kitchen and vending machine in that order, 2 rounds, then go bakc home"
    archetype: patrol_count
    variation: typo
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [lab_entrance, kitchen_entrance, vending_machine, lab_entrance, kitchen_entrance, vending_machine, nrg_entrance]
      max_counts: {Navigate: 7}
      returned_home: true

  - id: bn_010
    task_prompt: "Can you keep patrolling back and forth between the kitchen and the east end of the hallway until you spot someone? As soon as you do, drop the patrol and come straight back to the entrance."
    archetype: patrol_until_detect
    variation: chatty
    expect: bt
    world: {scenario: blind_late_patrol_visitor}
    success:
      detected: [person]
      visited_in_order: [kitchen_entrance, hallway_east, kitchen_entrance, hallway_east]
      returned_home: true

  # --- waits with a time limit and an else-branch -----------------------------------------
  - id: bn_011
    task_prompt: "Wait here at the entrance for up to 20 seconds to see if anyone shows up. If nobody comes in that time, go to the kitchen."
    archetype: wait_else
    variation: plain
    expect: bt
    world: {scenario: blind_visitor_at_30s}
    success:
      min_counts: {WaitForDetection: 1}
      ended_at: kitchen_entrance

  - id: bn_012
    task_prompt: "I'm expecting a visitor at the lab. Go there and wait, give them up to a minute. If they turn up, turn towards them and keep facing them until they walk off. If nobody turns up, just head back home."
    archetype: wait_else
    variation: chatty
    expect: bt
    world: {scenario: blind_lab_visitor}
    success:
      faced_person: true
      not_visited: [nrg_entrance]
      ended_at: lab_entrance

  - id: bn_013
    task_prompt: "go to the vending machine and watch for people for 15 seconds, if no one comes by go on to the kitchen and watch another 15 seconds there and if theres still nobody come home"
    archetype: wait_else
    variation: run_on
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [vending_machine, kitchen_entrance, nrg_entrance]
      min_counts: {WaitForDetection: 2}
      returned_home: true

  - id: bn_014
    task_prompt: "Give it 5 seconds: if somebody walks up to you, stay put. Otherwise drive to the staircase."
    archetype: wait_else
    variation: terse
    expect: bt
    world: {scenario: person_ahead_later}
    success:
      min_counts: {WaitForDetection: 1}
      ended_at: staircase

  # --- search / spin to find --------------------------------------------------------------
  - id: bn_015
    task_prompt: "Please turn slowly on the spot until you see someone, then keep your eyes on them until they've gone."
    archetype: spin_search
    variation: polite
    expect: bt
    world: {scenario: person_behind}
    success:
      detected: [person]
      faced_person: true
      held_position_after_detection: person

  - id: bn_016
    task_prompt: "Somebody's lost a backpack near the entrance. Could you look around (just turn in place, don't drive anywhere) until you've spotted it, and then head over to the lab?"
    archetype: spin_search
    variation: chatty
    expect: bt
    world: {scenario: blind_backpack_behind}
    success:
      detected: [backpack]
      waited_for_detection: backpack
      ended_at: lab_entrance

  - id: bn_017
    task_prompt: "Rotate clockwise until the chair near lab_entrance comes into view, then hold still."
    archetype: spin_search
    variation: identifier
    expect: bt
    world: {scenario: quiet}
    success:
      detected: [chair]
      stopped_after_detection: chair

  # --- stop vs pause when a person appears ------------------------------------------------
  - id: bn_018
    task_prompt: "Head for the elevator. The moment you see a person, stop where you are and stay stopped."
    archetype: stop_on_person
    variation: plain
    expect: bt
    world: {scenario: person_crossing}
    success:
      stopped_after_detection: person
      not_visited: [elevator]

  - id: bn_019
    task_prompt: "Drive to the east hallway. If theres someone in your way, wait until they've moved on and then carry on."
    archetype: pause_on_person
    variation: typo
    expect: bt
    world: {scenario: person_crossing}
    success:
      paused_while_detected: person
      ended_at: hallway_east

  - id: bn_020
    task_prompt: "Make your way to the kitchen. Should somebody appear, stop driving and just turn to keep an eye on them; no need to carry on to the kitchen after that."
    archetype: stop_on_person
    variation: polite
    expect: bt
    world: {scenario: person_crossing}
    success:
      held_position_after_detection: person
      faced_person: true
      not_visited: [kitchen_entrance]

  # --- facing / tracking a person ---------------------------------------------------------
  - id: bn_021
    task_prompt: "Please keep watch at the entrance: each time someone comes by, turn to face them until they leave, then wait for the next one."
    archetype: face_person
    variation: polite
    expect: bt
    world: {scenario: two_visitors}
    success:
      faced_every_person: true
      min_counts: {HeadingController: 2}
      held_position_after_detection: person

  - id: bn_022
    task_prompt: "wait for someone, follow them with the camera till they're gone, then stairs"
    archetype: face_person
    variation: terse
    expect: bt
    world: {scenario: person_ahead_later}
    success:
      waited_for_detection: person
      faced_person: true
      ended_at: staircase

  - id: bn_023
    task_prompt: "When someone walks up, look at them for ten seconds (no longer) and then go on to the kitchen."
    archetype: face_person
    variation: duration
    expect: bt
    world: {scenario: blind_visitor_lingers}
    success:
      waited_for_detection: person
      greeted_every_person: true
      ended_at: kitchen_entrance

  # --- going home / back / where you started ----------------------------------------------
  - id: bn_024
    task_prompt: "vending machine and back"
    archetype: return_home
    variation: terse
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [vending_machine, nrg_entrance]
      returned_home: true

  - id: bn_025
    task_prompt: "Pop over to the staircase and then come back to where you started."
    archetype: return_start
    variation: plain
    expect: bt
    world: {scenario: blind_start_lab}
    success:
      visited_in_order: [staircase, lab_entrance]
      ended_at: lab_entrance

  - id: bn_026
    task_prompt: "Would you check on the kitchen and then the lab, and afterwards come back here? Cheers."
    archetype: return_home
    variation: polite
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [kitchen_entrance, lab_entrance, nrg_entrance]
      returned_home: true

  # --- durations --------------------------------------------------------------------------
  - id: bn_027
    task_prompt: "Stay put for half a minute, then go to the lab."
    archetype: duration
    variation: plain
    expect: bt
    world: {scenario: blind_half_minute}
    success:
      waited_for_detection: person
      ended_at: lab_entrance

  - id: bn_028
    task_prompt: "For the next two minutes I'd like you to patrol back and forth between the lab and the kitchen. When the time's up, head home."
    archetype: duration
    variation: chatty
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [lab_entrance, kitchen_entrance, lab_entrance, kitchen_entrance]
      min_counts: {Navigate: 8}
      max_counts: {Navigate: 14}
      returned_home: true

  - id: bn_029
    task_prompt: "go wait by the snack machine for a minute, than head to the stairs"
    archetype: duration
    variation: typo
    expect: bt
    world: {scenario: blind_vending_linger}
    success:
      visited_in_order: [vending_machine, staircase]
      detected: [person]
      ended_at: staircase

  # --- recovery: retry a blocked goal, then give up ---------------------------------------
  - id: bn_030
    task_prompt: "Try to get to the elevator. If you can't make it, back up a little and have another go, three attempts in total. If it still won't work, go to the vending machine instead."
    archetype: retry_give_up
    variation: chatty
    expect: bt
    world: {scenario: elevator_blocked}
    success:
      gave_up_after_retries: {goal: elevator, attempts: 3}
      min_counts: {BackUp: 2}
      ended_at: vending_machine

  - id: bn_031
    task_prompt: "Go to the lift. It's been flaky, so if the trip fails, reverse half a metre, pause a couple of seconds and retry, up to 4 tries; if they all fail, come home."
    archetype: retry_give_up
    variation: plain
    expect: bt
    world: {scenario: quiet, fail_goals: {elevator: 2}}
    success:
      min_counts: {BackUp: 2}
      not_visited: [nrg_entrance]
      ended_at: elevator

  - id: bn_032
    task_prompt: "staircase: 2 tries max, else hallway_west"
    archetype: retry_give_up
    variation: terse
    expect: bt
    world: {scenario: quiet, fail_goals: {staircase: 5}}
    success:
      gave_up_after_retries: {goal: staircase, attempts: 2}
      ended_at: hallway_west

  - id: bn_033
    task_prompt: "Lab, then elevator, then kitchen. The elevator's been blocked lately - give it two goes and if it's still no good, skip it and carry on."
    archetype: retry_give_up
    variation: plain
    expect: bt
    world: {scenario: elevator_blocked}
    success:
      gave_up_after_retries: {goal: elevator, attempts: 2}
      visited_in_order: [lab_entrance, kitchen_entrance]
      ended_at: kitchen_entrance

  # --- a counted patrol that faces people on the way --------------------------------------
  - id: bn_034
    task_prompt: "Please do two rounds between the kitchen and the elevator, kitchen first; whenever somebody is in view, stop and face them until they leave, then keep going."
    archetype: patrol_face
    variation: polite
    expect: bt
    world: {scenario: patrol_visitors}
    success:
      faced_every_person: true
      paused_while_detected: person
      visited_in_order: [kitchen_entrance, elevator, kitchen_entrance, elevator]
      ended_at: elevator
