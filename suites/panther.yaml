# Panther: the physical-robot study's four categories (navigation, reactive detection, track and
# engage, multi-phase missions with recovery), in our own words, on the simulated Panther
# (robot/backends/panther.py). Each task names a scenario of contracts/panther/scenarios/ (who
# appears where and when, which goals are blocked) and is scored on the robot's mobile_base record
# (success keys: docs/panther.md). Indefinite tasks ("keep patrolling", "do it again for the next
# visitor") end at the scenario's simulated-time horizon with TIMEOUT and are scored on what
# happened until then. Hand-written BT.CPP trees for every task: examples/panther/<id>.xml.
suite_name: panther
environment: panther
world_file: world.yaml
runtime: {timeout_s: 60}
tasks:

# --- navigation ---------------------------------------------------------------------------

- id: panther_nav_01
  task_prompt: Drive over to the kitchen entrance.
  archetype: navigation
  world: {scenario: quiet}
  success: {visited_in_order: [kitchen_entrance], ended_at: kitchen_entrance}
  required:
    static: {actions: [Navigate], locations: [kitchen_entrance]}

- id: panther_nav_02
  task_prompt: Stop by the vending machine first, then head back to the NRG entrance.
  archetype: navigation
  world: {scenario: quiet}
  success: {visited_in_order: [vending_machine, nrg_entrance], ended_at: nrg_entrance}
  required:
    static: {actions: [Navigate], locations: [vending_machine, nrg_entrance]}

- id: panther_nav_03
  task_prompt: Take a trip to the elevator and come back home afterwards.
  archetype: navigation
  world: {scenario: quiet}
  success: {visited_in_order: [elevator, nrg_entrance], returned_home: true}
  required:
    static: {actions: [Navigate], locations: [elevator, nrg_entrance]}

- id: panther_nav_04
  task_prompt: Visit the lab entrance, the kitchen entrance and the east end of the hallway, in that order.
  archetype: navigation
  world: {scenario: quiet}
  success: {visited_in_order: [lab_entrance, kitchen_entrance, hallway_east], ended_at: hallway_east}
  required:
    static: {actions: [Navigate], locations: [lab_entrance, kitchen_entrance, hallway_east]}

# --- reactive detection -------------------------------------------------------------------

- id: panther_react_01
  task_prompt: Look around every so often; as soon as somebody shows up, turn toward them and keep facing them until they walk away.
  archetype: reactive_detection
  world: {scenario: person_behind}
  success: {detected: [person], faced_person: true}
  required:
    static: {actions: [Spin, CheckDetection, HeadingController]}

- id: panther_react_02
  task_prompt: Hold your position until you see someone, then make your way to the staircase.
  archetype: reactive_detection
  world: {scenario: person_ahead_later}
  success: {waited_for_detection: person, visited_in_order: [staircase], ended_at: staircase}
  required:
    static: {actions: [WaitForDetection, Navigate], locations: [staircase]}

- id: panther_react_03
  task_prompt: Rotate slowly in place until you catch sight of a person, then hold still.
  archetype: reactive_detection
  world: {scenario: person_behind}
  success: {detected: [person], stopped_after_detection: person, ended_at: nrg_entrance}
  required:
    static: {actions: [Spin, CheckDetection]}

- id: panther_react_04
  task_prompt: Go back and forth between the lab entrance and the east hallway until somebody turns up; then stop and keep facing that person.
  archetype: reactive_detection
  world: {scenario: person_in_hallway}
  success: {visited_in_order: [lab_entrance, hallway_east], held_position_after_detection: person, faced_person: true}
  required:
    static: {actions: [Navigate, CheckDetection, HeadingController], locations: [lab_entrance, hallway_east]}

# --- track and engage ---------------------------------------------------------------------

- id: panther_track_01
  task_prompt: Keep an eye out at the entrance; whenever someone comes by, turn to face them, and once they have gone go back to watching for the next person.
  archetype: track_and_engage
  world: {scenario: two_visitors}
  success: {faced_every_person: true, held_position_after_detection: person}
  required:
    static: {actions: [WaitForDetection, HeadingController]}

- id: panther_track_02
  task_prompt: Once somebody shows up, turn toward them for a moment and then roll one metre forward.
  archetype: track_and_engage
  world: {scenario: visitor_stays}
  success: {faced_person: true, min_counts: {MoveForward: 1}, min_distance_m: 0.95, waited_for_detection: person}
  required:
    static: {actions: [WaitForDetection, HeadingController, MoveForward]}

- id: panther_track_03
  task_prompt: Drive to the vending machine, but if you see somebody in the way, stop, wait a moment, and carry on once they are gone.
  archetype: track_and_engage
  world: {scenario: person_crossing}
  success: {visited_in_order: [vending_machine], ended_at: vending_machine, paused_while_detected: person, min_counts: {Navigate: 2}}
  required:
    static: {actions: [Navigate, CheckDetection], locations: [vending_machine]}

# --- multi-phase missions -----------------------------------------------------------------

- id: panther_multi_01
  task_prompt: Try to get to the elevator. If you can't get through, back up a little, wait a bit and try again; after three failed tries, come back to the lab entrance.
  archetype: multi_phase
  variation: elevator blocked
  world: {scenario: elevator_blocked}
  success: {gave_up_after_retries: {goal: elevator, attempts: 3}, min_counts: {BackUp: 2}, ended_at: lab_entrance, not_visited: [elevator]}
  required:
    static: {actions: [Navigate, BackUp, Wait], locations: [elevator, lab_entrance]}

- id: panther_multi_02
  task_prompt: Walk the hallway from the west end to the east end and back, twice; if you meet anyone, stop and face them until they leave, then continue the patrol.
  archetype: multi_phase
  world: {scenario: hallway_visitor}
  success: {visited_in_order: [hallway_west, hallway_east, hallway_west, hallway_east], faced_person: true, paused_while_detected: person}
  required:
    static: {actions: [Navigate, CheckDetection, HeadingController], locations: [hallway_west, hallway_east]}

- id: panther_multi_03
  task_prompt: Keep patrolling between the kitchen entrance and the elevator, and turn to face every person you come across before moving on.
  archetype: multi_phase
  world: {scenario: patrol_visitors}
  success: {visited_in_order: [kitchen_entrance, elevator, kitchen_entrance], faced_every_person: true, paused_while_detected: person}
  required:
    static: {actions: [Navigate, CheckDetection, HeadingController], locations: [kitchen_entrance, elevator]}

- id: panther_multi_04
  task_prompt: Stand by at the NRG entrance panning left and right until a visitor arrives; face them to greet them, then show them the lab entrance, the kitchen entrance and the vending machine, come back to the entrance, and do it all again for the next visitor.
  archetype: multi_phase
  world: {scenario: greeter}
  success:
    visited_in_order: [lab_entrance, kitchen_entrance, vending_machine, nrg_entrance, lab_entrance, kitchen_entrance, vending_machine, nrg_entrance]
    greeted_every_person: true
  required:
    static: {actions: [Navigate, Spin, CheckDetection, HeadingController], locations: [nrg_entrance, lab_entrance, kitchen_entrance, vending_machine]}

- id: panther_multi_05
  task_prompt: Try to get to the elevator. If you can't get through, back up a little, wait a bit and try again; after three failed tries, come back to the lab entrance.
  archetype: multi_phase
  variation: elevator reachable
  world: {scenario: quiet}
  success: {visited_in_order: [elevator], ended_at: elevator, max_counts: {BackUp: 0}, not_visited: [lab_entrance]}
  required:
    static: {actions: [Navigate, BackUp, Wait], locations: [elevator, lab_entrance]}
