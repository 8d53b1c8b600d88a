suite_name: blind3_panther
environment: panther
runtime:
  timeout_s: 120
# Held-out tasks for the Panther on the NRG floor. The robot starts at the NRG entrance (home),
# facing east, unless the task's scenario says otherwise. Scenarios named blind3_* are in
# contracts/panther/scenarios/ (copies in scenarios/ beside this file).
tasks:
  - id: dn_001
    task_prompt: "Do the usual tour: lab, kitchen, vending machines, elevator. Skip the kitchen today though, they're mopping in there. Then come home."
    archetype: tour
    variation: skip
    world: {scenario: quiet}
    success:
      visited_in_order: [lab_entrance, vending_machine, elevator, nrg_entrance]
      not_visited: [kitchen_entrance]
      returned_home: true

  - id: dn_002
    task_prompt: "Swing by the vending machines, then the lab, then the vending machines once more, I think I left my card there."
    archetype: tour
    variation: repeat_stop
    world: {scenario: quiet}
    success:
      visited_in_order: [vending_machine, lab_entrance, vending_machine]
      ended_at: vending_machine
      max_counts: {Navigate: 3}

  - id: dn_003
    task_prompt: "Three laps from the west hallway to the east hallway, then park at the entrance."
    archetype: patrol
    variation: counted_rounds
    world: {scenario: quiet}
    success:
      visited_in_order: [hallway_west, hallway_east, hallway_west, hallway_east, hallway_west, hallway_east, nrg_entrance]
      ended_at: nrg_entrance
      max_counts: {Navigate: 7}

  - id: dn_004
    task_prompt: "Wait at the lab entrance for up to 30 seconds for someone to show up. If somebody comes, go to the kitchen; if nobody does, come back home."
    archetype: wait
    variation: time_limit_person_comes
    world: {scenario: blind3_lab_doorway_visitor}
    success:
      visited_in_order: [lab_entrance, kitchen_entrance]
      detected: [person]
      ended_at: kitchen_entrance
      not_visited: [nrg_entrance]

  - id: dn_005
    task_prompt: "Wait at the lab entrance for up to 30 seconds for someone to show up. If somebody comes, go to the kitchen; if nobody does, come back home."
    archetype: wait
    variation: time_limit_nobody
    world: {scenario: quiet}
    success:
      visited_in_order: [lab_entrance, nrg_entrance]
      not_visited: [kitchen_entrance]
      returned_home: true

  - id: dn_006
    task_prompt: "Spin slowly on the spot until you see somebody, then stop."
    archetype: search_person
    variation: spin_until_then_stop
    world: {scenario: person_behind}
    success:
      detected: [person]
      stopped_after_detection: person
      max_counts: {Navigate: 0}

  - id: dn_007
    task_prompt: "Drive to the vending machine. If anyone steps in front of you, stop completely and stay stopped, don't carry on."
    archetype: reactive
    variation: stop
    world: {scenario: person_crossing}
    success:
      detected: [person]
      stopped_after_detection: person
      not_visited: [vending_machine]

  - id: dn_008
    task_prompt: "Head over to the elevator. Whenever someone is in your way, hold still until they've gone, then carry on."
    archetype: reactive
    variation: pause_resume
    world: {scenario: person_crossing}
    success:
      detected: [person]
      paused_while_detected: person
      visited_in_order: [elevator]
      ended_at: elevator

  - id: dn_009
    task_prompt: "go have a look at the staircase and then come back to where you started"
    archetype: return
    variation: where_you_started
    world: {scenario: blind3_start_kitchen}
    success:
      visited_in_order: [staircase, kitchen_entrance]
      ended_at: kitchen_entrance
      not_visited: [nrg_entrance]

  - id: dn_010
    task_prompt: "Go to the lab, then to the elevator, then back to the previous stop."
    archetype: return
    variation: previous_stop
    world: {scenario: quiet}
    success:
      visited_in_order: [lab_entrance, elevator, lab_entrance]
      ended_at: lab_entrance
      not_visited: [nrg_entrance]

  - id: dn_011
    task_prompt: "A student says they left their backpack somewhere around the kitchen. Go over there and look around until you spot it."
    archetype: detection
    variation: look_around_at_place
    world: {scenario: blind3_backpack_kitchen_north}
    success:
      visited_in_order: [kitchen_entrance]
      detected: [backpack]
      max_counts: {Navigate: 1}

  - id: dn_012
    task_prompt: "Wait here at the entrance until someone walks up, then drive a metre towards them."
    archetype: approach
    variation: wait_then_approach
    world: {scenario: visitor_stays}
    success:
      detected: [person]
      waited_for_detection: person
      min_counts: {MoveForward: 1}
      max_counts: {Navigate: 0}
      min_distance_m: 0.9

  - id: dn_013
    task_prompt: "Stay at the entrance. Whenever a visitor comes by, turn to face them and keep facing them until they leave. Do that for everyone who shows up."
    archetype: face
    variation: every_person
    world: {scenario: two_visitors}
    success:
      faced_every_person: true
      min_counts: {HeadingController: 2}
      max_counts: {Navigate: 0}

  - id: dn_014
    task_prompt: "Back up half a metre, turn around, and then drive to the staircase."
    archetype: motion
    variation: backup_turn
    world: {scenario: quiet}
    success:
      min_counts: {BackUp: 1, Spin: 1}
      visited_in_order: [staircase]
      ended_at: staircase

  - id: dn_015
    task_prompt: "You've got fifteen seconds to get to the elevator. If you're not there by then, forget it and stop at the east hallway instead."
    archetype: time_limit
    variation: deadline_else
    world: {scenario: quiet}
    success:
      not_visited: [elevator]
      visited_in_order: [hallway_east]
      ended_at: hallway_east

  - id: dn_016
    task_prompt: "Visit the lab, the kitchen and the vending machine, in that order. If you meet someone along the way, stop and face them until they move on, then keep going."
    archetype: tour
    variation: face_and_resume
    world: {scenario: person_crossing}
    success:
      visited_in_order: [lab_entrance, kitchen_entrance, vending_machine]
      ended_at: vending_machine
      faced_person: true
      paused_while_detected: person

  - id: dn_017
    task_prompt: "Patrol back and forth between the lab and the vending machine until you see someone, then come home."
    archetype: patrol
    variation: until_person_then_home
    world: {scenario: blind3_late_corridor_visitor}
    success:
      visited_in_order: [lab_entrance, vending_machine, nrg_entrance]
      detected: [person]
      returned_home: true

  - id: dn_018
    task_prompt: "Do two laps of lab, kitchen, vending machine, and come back home at the end."
    archetype: patrol
    variation: counted_rounds
    world: {scenario: quiet}
    success:
      visited_in_order: [lab_entrance, kitchen_entrance, vending_machine, lab_entrance, kitchen_entrance, vending_machine, nrg_entrance]
      returned_home: true
      max_counts: {Navigate: 7}

  - id: dn_019
    task_prompt: "People usually come up from the stairs side, behind you. Turn around to face that way, wait for someone to show up, and keep looking at them until they leave."
    archetype: face
    variation: turn_then_wait
    world: {scenario: person_behind}
    success:
      detected: [person]
      faced_person: true
      min_counts: {Spin: 1}
      max_counts: {Navigate: 0}
      held_position_after_detection: person

  - id: dn_020
    task_prompt: "At the staircase do one full turn on the spot, then do the same at the west hallway, then head back to the entrance."
    archetype: motion
    variation: spin_at_stops
    world: {scenario: quiet}
    success:
      visited_in_order: [staircase, hallway_west, nrg_entrance]
      min_counts: {Spin: 2}
      returned_home: true

  - id: dn_021
    task_prompt: "Try to get to the elevator. If you get stuck, back up a bit and try again, three tries max, then give up and wait at the east hallway."
    archetype: recovery
    variation: retry_give_up
    world: {scenario: elevator_blocked}
    success:
      gave_up_after_retries: {goal: elevator, attempts: 3}
      min_counts: {BackUp: 2}
      ended_at: hallway_east

  - id: dn_022
    task_prompt: "drive to the kitchen, wait there ten seconds, then the vending machine for fifteen seconds, then home"
    archetype: wait
    variation: durations
    world: {scenario: quiet}
    success:
      visited_in_order: [kitchen_entrance, vending_machine, nrg_entrance]
      min_counts: {Wait: 2}
      returned_home: true

  - id: dn_023
    task_prompt: "I dropped my bag somewhere around the entrance. Have a look around for it right where you are, and once you've found it, head to the lab."
    archetype: detection
    variation: look_around_then_go
    world: {scenario: blind3_backpack_behind_entrance}
    success:
      detected: [backpack]
      waited_for_detection: backpack
      visited_in_order: [lab_entrance]
      ended_at: lab_entrance

  - id: dn_024
    task_prompt: "wait for the first guest at the entrance, say hi by facing them for a few seconds, then go to the lab"
    archetype: face
    variation: greet_then_go
    world: {scenario: blind3_guest_southeast}
    success:
      waited_for_detection: person
      greeted_every_person: true
      visited_in_order: [lab_entrance]
      ended_at: lab_entrance

  - id: dn_025
    task_prompt: "Patrol between the west and east ends of the hallway until somebody shows up. The moment you see a person, freeze right where you are."
    archetype: patrol
    variation: until_person_freeze
    world: {scenario: person_in_hallway}
    success:
      visited_in_order: [hallway_east]
      detected: [person]
      stopped_after_detection: person

  - id: dn_026
    task_prompt: "Go to the vending machine and wait there until someone comes to buy something. Keep your camera on them until they leave, then come back home."
    archetype: face
    variation: wait_face_return
    world: {scenario: blind3_vending_buyer}
    success:
      visited_in_order: [vending_machine, nrg_entrance]
      faced_person: true
      returned_home: true

  - id: dn_027
    task_prompt: "Run the full route, staircase, west hall, entrance, lab, kitchen, vending, east hall, elevator, but leave out the lab and the vending machine this time."
    archetype: tour
    variation: skip_two
    world: {scenario: quiet}
    success:
      visited_in_order: [staircase, hallway_west, nrg_entrance, kitchen_entrance, hallway_east, elevator]
      not_visited: [lab_entrance, vending_machine]
      ended_at: elevator

  - id: dn_028
    task_prompt: "Drive forward two metres, then reverse one metre."
    archetype: motion
    variation: forward_back
    world: {scenario: quiet}
    success:
      min_counts: {MoveForward: 1, BackUp: 1}
      max_counts: {Navigate: 0}
      min_distance_m: 2.9

  - id: dn_029
    task_prompt: "Keep watch at the entrance for a minute. If anyone turns up, face them until they're gone. If the minute passes and nobody came, go to the lab."
    archetype: wait
    variation: time_limit_late_person
    world: {scenario: blind3_entrance_late_visitor}
    success:
      detected: [person]
      faced_person: true
      not_visited: [lab_entrance]
      max_counts: {Navigate: 0}

  - id: dn_030
    task_prompt: "Head down to the east end of the hallway, have a look around for anyone there, and then come back to where you started."
    archetype: return
    variation: look_around_return_start
    world: {scenario: blind3_start_lab_east_person}
    success:
      visited_in_order: [hallway_east, lab_entrance]
      ended_at: lab_entrance
      detected: [person]
      min_counts: {Spin: 1}
