suite_name: blind2_panther
environment: panther
world_file: world.yaml
runtime: {timeout_s: 90}
tasks:
  - id: cn_001
    task_prompt: "Do the usual round of the east wing (lab, kitchen, vending machines, east hallway) but leave out the kitchen today, and come home afterwards."
    archetype: tour_skip
    variation: parenthetical
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [lab_entrance, vending_machine, hallway_east, nrg_entrance]
      not_visited: [kitchen_entrance]
      returned_home: true

  - id: cn_002
    task_prompt: "Three patrol rounds, please; each round goes lab entrance, then vending machine. After the third one, head to the elevator."
    archetype: tour_count
    variation: plain
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [lab_entrance, vending_machine, lab_entrance, vending_machine, lab_entrance, vending_machine, elevator]
      max_counts: {Navigate: 7}
      ended_at: elevator

  - id: cn_003
    task_prompt: "Wait here at the entrance for up to 20 seconds for someone to show up. If somebody comes, go to the lab; if nobody turns up in that time, go to the kitchen instead."
    archetype: wait_timeout_else
    variation: nobody_comes
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [kitchen_entrance]
      not_visited: [lab_entrance]

  - id: cn_004
    task_prompt: "Give it half a minute at the main entrance: if a person turns up, drive over to the lab; otherwise forget it and go to the stairs."
    archetype: wait_timeout_else
    variation: someone_comes
    expect: bt
    world: {scenario: person_ahead_later}
    success:
      waited_for_detection: person
      visited_in_order: [lab_entrance]
      not_visited: [staircase]

  - id: cn_005
    task_prompt: "Turn slowly on the spot until you spot a person, then keep facing them until they walk off."
    archetype: spin_search
    variation: face_after
    expect: bt
    world: {scenario: person_behind}
    success:
      detected: [person]
      faced_person: true
      held_position_after_detection: person

  - id: cn_006
    task_prompt: "Head east to the elevator, but if you see anybody, stop dead right there and don't move again."
    archetype: stop_for_person
    variation: plain
    expect: bt
    world: {scenario: person_crossing}
    success:
      stopped_after_detection: person
      not_visited: [elevator]

  - id: cn_007
    task_prompt: "Drive to the vending machine; if someone's in your path, wait until they've moved on, then carry on."
    archetype: pause_for_person
    variation: resume
    expect: bt
    world: {scenario: person_crossing}
    success:
      paused_while_detected: person
      visited_in_order: [vending_machine]

  - id: cn_008
    task_prompt: "Stand at the entrance and greet everyone who comes in by turning to face them."
    archetype: face_people
    variation: everyone
    expect: bt
    world: {scenario: two_visitors}
    success:
      greeted_every_person: true
      min_counts: {HeadingController: 2}

  - id: cn_009
    task_prompt: "Go to the elevator. If you can't get through, back up a little, wait a couple of seconds and try again (three tries in total), and if it still doesn't work, give up and come home."
    archetype: recovery_give_up
    variation: plain
    expect: bt
    world: {scenario: elevator_blocked}
    success:
      gave_up_after_retries: {goal: elevator, attempts: 3}
      min_counts: {BackUp: 2}
      returned_home: true

  - id: cn_010
    task_prompt: "Get to the lab. The corridor has been busy lately, so if the navigation fails just retry, up to 4 times."
    archetype: recovery_retry
    variation: succeeds_later
    expect: bt
    world: {scenario: quiet, fail_goals: {lab_entrance: 2}}
    success:
      visited_in_order: [lab_entrance]
      ended_at: lab_entrance

  - id: cn_011
    task_prompt: "Go to the kitchen entrance, hang around there for 15 seconds, then head home."
    archetype: duration
    variation: wait_at_stop
    expect: bt
    world: {scenario: blind2_kitchen_late_person}
    success:
      visited_in_order: [kitchen_entrance, nrg_entrance]
      detected: [person]
      returned_home: true

  - id: cn_012
    task_prompt: "Go to the lab, then the vending machine, then back to the lab once more, and finish up at the elevator."
    archetype: tour_repeat
    variation: revisit
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [lab_entrance, vending_machine, lab_entrance, elevator]
      ended_at: elevator

  - id: cn_013
    task_prompt: "Somebody forgot a backpack near the west end of the hallway. Go over there and spin around slowly till you spot it, then come back home."
    archetype: spin_search
    variation: object
    expect: bt
    world: {scenario: blind2_backpack_west}
    success:
      visited_in_order: [hallway_west, nrg_entrance]
      detected: [backpack]
      min_counts: {Spin: 1}
      returned_home: true

  - id: cn_014
    task_prompt: "Run the length of the corridor three times (each lap = west hallway, then east hallway). Back to the entrance when you're done."
    archetype: tour_count
    variation: laps
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [hallway_west, hallway_east, hallway_west, hallway_east, hallway_west, hallway_east, nrg_entrance]
      max_counts: {Navigate: 7}
      returned_home: true

  - id: cn_015
    task_prompt: "elevator, stairs, home."
    archetype: terse
    variation: list
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [elevator, staircase, nrg_entrance]
      returned_home: true

  - id: cn_016
    task_prompt: "go too the vendng machine and waite ther untill somone shows up, then come hom"
    archetype: typo
    variation: wait_until
    expect: bt
    world: {scenario: blind2_vending_visitor}
    success:
      visited_in_order: [vending_machine, nrg_entrance]
      detected: [person]
      returned_home: true

  - id: cn_017
    task_prompt: "You're parked at the lab entrance right now. Run over to the elevator and then come back here."
    archetype: return_to_start
    variation: not_home
    expect: bt
    world: {scenario: blind2_lab_start}
    success:
      visited_in_order: [elevator, lab_entrance]
      ended_at: lab_entrance

  - id: cn_018
    task_prompt: "Keep patrolling back and forth between the lab and the vending machine until you notice someone, then go straight home."
    archetype: patrol_until
    variation: go_home
    expect: bt
    world: {scenario: patrol_visitors}
    success:
      detected: [person]
      visited_in_order: [lab_entrance, nrg_entrance]
      not_visited: [vending_machine]
      returned_home: true

  - id: cn_019
    task_prompt: "Keep patrolling the corridor, west hallway to east hallway and back again; the moment you notice someone, quit patrolling and just keep your eyes on them. Turn if you need to, but don't drive."
    archetype: hold_and_watch
    variation: run_on
    expect: bt
    world: {scenario: person_in_hallway}
    success:
      detected: [person]
      held_position_after_detection: person
      faced_person: true

  - id: cn_020
    task_prompt: "When someone shows up in front of you, turn to them for about three seconds to say hi, then drive on to the lab."
    archetype: face_people
    variation: brief_then_go
    expect: bt
    world: {scenario: visitor_stays}
    success:
      waited_for_detection: person
      greeted_every_person: true
      visited_in_order: [lab_entrance]

  - id: cn_021
    task_prompt: "Would you mind swinging by the kitchen entrance and then the lab, doing a full turn at each to look around, and then coming back home? Thanks!"
    archetype: look_around
    variation: polite
    expect: bt
    world: {scenario: quiet}
    success:
      visited_in_order: [kitchen_entrance, lab_entrance, nrg_entrance]
      min_counts: {Spin: 2}
      returned_home: true

  - id: cn_022
    task_prompt: "Try to get to the staircase. It's often blocked, so after two failed attempts give up on it and go to the west hallway instead."
    archetype: recovery_give_up
    variation: alternative_goal
    expect: bt
    world: {scenario: blind2_stairs_blocked}
    success:
      gave_up_after_retries: {goal: staircase, attempts: 2}
      ended_at: hallway_west

  - id: cn_023
    task_prompt: "Go to the elevator, and don't stop for people this time: keep driving even if somebody is around."
    archetype: negation
    variation: no_pause
    expect: bt
    world: {scenario: person_crossing}
    success:
      visited_in_order: [elevator]
      max_counts: {Navigate: 1, Wait: 0}

  - id: cn_024
    task_prompt: "Back up about a metre, turn around, and then head to the staircase."
    archetype: multi_step
    variation: maneuver
    expect: bt
    world: {scenario: quiet}
    success:
      min_counts: {BackUp: 1, Spin: 1}
      visited_in_order: [staircase]
      ended_at: staircase

  - id: cn_025
    task_prompt: "Scoot forward three metres, then come back home."
    archetype: quantity_distance
    variation: terse
    expect: bt
    world: {scenario: quiet}
    success:
      min_counts: {MoveForward: 1}
      min_distance_m: 5.5
      returned_home: true

  - id: cn_026
    task_prompt: "Do two rounds of kitchen entrance -> elevator. Whenever you run into someone, stop and face them until they leave, then pick the round up where you left off."
    archetype: patrol_face
    variation: resume
    expect: bt
    world: {scenario: patrol_visitors}
    success:
      visited_in_order: [kitchen_entrance, elevator, kitchen_entrance, elevator]
      faced_every_person: true
      paused_while_detected: person

  - id: cn_027
    task_prompt: "Head home, but first pop over to the kitchen."
    archetype: clause_order
    variation: but_first
    expect: bt
    world: {scenario: blind2_lab_start}
    success:
      visited_in_order: [kitchen_entrance, nrg_entrance]
      returned_home: true
