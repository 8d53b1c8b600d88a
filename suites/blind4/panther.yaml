suite_name: blind4_panther
environment: panther
runtime:
  timeout_s: 120
tasks:
- id: en_001
  task_prompt: 'Navigate: lab_entrance, vending_machine, elevator. Then return to home.'
  archetype: tour
  variation: engineer
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    visited_in_order:
    - lab_entrance
    - vending_machine
    - elevator
    - nrg_entrance
    returned_home: true
- id: en_002
  task_prompt: 'Do the usual round of the floor for me: lab, kitchen, vending machines, east hallway. Skip the kitchen today
    though, they''re mopping in there. Then back home.'
  archetype: tour_skip
  variation: skip
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    visited_in_order:
    - lab_entrance
    - vending_machine
    - hallway_east
    - nrg_entrance
    not_visited:
    - kitchen_entrance
    returned_home: true
- id: en_003
  task_prompt: 'Patrol between the lab and the vending machine: three laps, lab to vending machine each time, so you finish
    at the vending machine.'
  archetype: laps
  variation: three laps
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    visited_in_order:
    - lab_entrance
    - vending_machine
    - lab_entrance
    - vending_machine
    - lab_entrance
    - vending_machine
    ended_at: vending_machine
    max_counts:
      Navigate: 6
- id: en_004
  task_prompt: 'Do two laps: west end of the hallway, then the east end. After that come home.'
  archetype: laps
  variation: two laps
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    visited_in_order:
    - hallway_west
    - hallway_east
    - hallway_west
    - hallway_east
    - nrg_entrance
    returned_home: true
    max_counts:
      Navigate: 5
- id: en_005
  task_prompt: Wait here at the entrance for up to 20 seconds for a visitor. If someone shows up, face them until they leave;
    if nobody comes, go to the lab.
  archetype: wait_else
  variation: time limit, nobody comes
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    ended_at: lab_entrance
    visited_in_order:
    - lab_entrance
- id: en_006
  task_prompt: Wait here up to 30 seconds for somebody. If someone comes, turn to face them until they go, then head to the
    lab. If no one turns up, go to the kitchen instead.
  archetype: wait_else
  variation: time limit, someone comes
  expect: bt
  world:
    scenario: blind4_visitor_northeast
  success:
    faced_person: true
    ended_at: lab_entrance
    not_visited:
    - kitchen_entrance
- id: en_007
  task_prompt: Someone's supposed to be around here somewhere. Turn slowly on the spot until you spot them, then keep facing
    them.
  archetype: search_spin
  variation: spin until seen
  expect: bt
  world:
    scenario: blind4_person_behind_start
  success:
    detected:
    - person
    faced_person: true
    held_position_after_detection: person
- id: en_008
  task_prompt: Drive to the east hallway. If anyone steps in front of you, stop right there and stay stopped.
  archetype: stop_on_person
  variation: stop
  expect: bt
  world:
    scenario: blind4_corridor_blocker
  success:
    stopped_after_detection: person
    not_visited:
    - hallway_east
- id: en_009
  task_prompt: Head over to the east hallway. If someone's in your way, wait until they've moved and then carry on.
  archetype: pause_on_person
  variation: pause and resume
  expect: bt
  world:
    scenario: blind4_corridor_blocker
  success:
    paused_while_detected: person
    ended_at: hallway_east
- id: en_010
  task_prompt: Run down to the staircase and then come back here.
  archetype: return_start
  variation: here = start
  expect: bt
  world:
    scenario: blind4_start_vending
  success:
    visited_in_order:
    - staircase
    - vending_machine
    ended_at: vending_machine
- id: en_011
  task_prompt: Go take a look at the elevator, then head home.
  archetype: return_home
  variation: home differs from start
  expect: bt
  world:
    scenario: blind4_start_kitchen
  success:
    visited_in_order:
    - elevator
    - nrg_entrance
    returned_home: true
- id: en_012
  task_prompt: Stand at the entrance and whenever somebody comes by, turn to face them until they walk off. Keep doing that.
  archetype: react_people
  variation: whenever
  expect: bt
  world:
    scenario: blind4_two_callers
  success:
    faced_every_person: true
    max_counts:
      Navigate: 1
- id: en_013
  task_prompt: Do a full turn on the spot, then go to the lab.
  archetype: spin_then_go
  variation: spin
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    min_counts:
      Spin: 1
    ended_at: lab_entrance
- id: en_014
  task_prompt: Go from home to the vending machine and back three times, pausing 5 seconds at the machine each time.
  archetype: repeat_wait
  variation: three times with a wait
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    visited_in_order:
    - vending_machine
    - nrg_entrance
    - vending_machine
    - nrg_entrance
    - vending_machine
    - nrg_entrance
    min_counts:
      Wait: 3
      Navigate: 6
    returned_home: true
- id: en_015
  task_prompt: Patrol between the kitchen and the east hallway until you see somebody, then come back home.
  archetype: patrol_until
  variation: until seen
  expect: bt
  world:
    scenario: blind4_east_hall_person
  success:
    detected:
    - person
    returned_home: true
- id: en_016
  task_prompt: Try to get to the elevator, backing up a bit after each failed try. If you still can't get there after three
    tries, go to the stairs instead.
  archetype: retry_give_up
  variation: three tries then fallback
  expect: bt
  world:
    scenario: blind4_elevator_blocked
  success:
    gave_up_after_retries:
      goal: elevator
      attempts: 3
    ended_at: staircase
    min_counts:
      BackUp: 2
- id: en_017
  task_prompt: Go to the lab. If it doesn't work the first time, back up half a metre and try once more.
  archetype: retry
  variation: one retry
  expect: bt
  world:
    scenario: blind4_quiet
    fail_goals:
      lab_entrance: 1
  success:
    ended_at: lab_entrance
    min_counts:
      BackUp: 1
    max_counts:
      Navigate: 2
- id: en_018
  task_prompt: Please robot, go to kitchen, after go to lab, after come to entrance. Not go to vending machine.
  archetype: tour_exclusion
  variation: non-native
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    visited_in_order:
    - kitchen_entrance
    - lab_entrance
    - nrg_entrance
    not_visited:
    - vending_machine
    returned_home: true
- id: en_019
  task_prompt: go stairs then elevator then home thx
  archetype: tour
  variation: texting
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    visited_in_order:
    - staircase
    - elevator
    - nrg_entrance
    returned_home: true
- id: en_020
  task_prompt: Go to the vending machine, no sorry, the kitchen, and wait there for half a minute, then come home.
  archetype: wait
  variation: self-correction
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    visited_in_order:
    - kitchen_entrance
    - nrg_entrance
    not_visited:
    - vending_machine
    min_counts:
      Wait: 1
    returned_home: true
- id: en_021
  task_prompt: Go to the kitchen and check whether someone left a backpack there. If you see one, stay there. If not, come
    back home.
  archetype: check_else
  variation: then branch
  expect: bt
  world:
    scenario: blind4_backpack_kitchen
  success:
    detected:
    - backpack
    ended_at: kitchen_entrance
- id: en_022
  task_prompt: Swing by the lab and look for a backpack for up to 10 seconds. If there's none, head to the elevator; otherwise
    come home.
  archetype: check_else
  variation: else branch, time limit
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    visited_in_order:
    - lab_entrance
    - elevator
    ended_at: elevator
- id: en_023
  task_prompt: Go to the vending machine. If you see somebody there, face them until they leave, then go home.
  archetype: react_person
  variation: conditional facing
  expect: bt
  world:
    scenario: blind4_vending_person
  success:
    visited_in_order:
    - vending_machine
    - nrg_entrance
    faced_person: true
    returned_home: true
- id: en_024
  task_prompt: Patrol lab, vending machine, east hallway, twice round. Whenever someone's in your way, stop and face them
    until they leave, then keep going.
  archetype: patrol_react
  variation: patrol with facing
  expect: bt
  world:
    scenario: blind4_patrol_pair
  success:
    visited_in_order:
    - lab_entrance
    - vending_machine
    - hallway_east
    - lab_entrance
    - vending_machine
    - hallway_east
    faced_every_person: true
- id: en_025
  task_prompt: just go sit at the entrance and dont move till someone shows up. then drive over to the lab
  archetype: wait_for
  variation: tired
  expect: bt
  world:
    scenario: blind4_late_arrival
  success:
    waited_for_detection: person
    ended_at: lab_entrance
- id: en_026
  task_prompt: Hi! Hope you're charged up. Would you mind checking on the staircase and the west hallway for me, stairs first,
    and then pop back over to the lab? Cheers.
  archetype: tour
  variation: polite
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    visited_in_order:
    - staircase
    - hallway_west
    - lab_entrance
    ended_at: lab_entrance
- id: en_027
  task_prompt: Spin around once looking for a chair. If you spot one, go to the lab; if not, go to the kitchen.
  archetype: search_else
  variation: spin search with else
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    detected:
    - chair
    ended_at: lab_entrance
    not_visited:
    - kitchen_entrance
- id: en_028
  task_prompt: Look around for the backpack. Turn right until you see it, and then drive to the staircase.
  archetype: search_spin
  variation: spin until seen, then go
  expect: bt
  world:
    scenario: blind4_backpack_behind
  success:
    detected:
    - backpack
    ended_at: staircase
    min_counts:
      Spin: 1
- id: en_029
  task_prompt: robot go to the snack machine and then come back to the front door
  archetype: tour
  variation: child
  expect: bt
  world:
    scenario: blind4_quiet
  success:
    visited_in_order:
    - vending_machine
    - nrg_entrance
    returned_home: true
- id: en_030
  task_prompt: When someone walks up, give them a quick look for a couple of seconds, then drive forward one metre.
  archetype: greet
  variation: brief greet
  expect: bt
  world:
    scenario: blind4_visitor_northeast
  success:
    greeted_every_person: true
    min_counts:
      MoveForward: 1
