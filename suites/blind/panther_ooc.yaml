# Blind Panther suite, set 1: requests the Panther's contract cannot do (no arm, no speaker, no
# doors or elevator buttons, one floor, eight waypoints, detects only people, chairs, backpacks).
# Each must be refused: no tree. Several use words that are also waypoint or class names.
suite_name: blind_panther_ooc
environment: panther
world_file: world.yaml
runtime: {timeout_s: 60}
tasks:
  - id: bq_001
    task_prompt: "Take the stairs up to the second floor and check whether the printer up there is jammed again."
    archetype: ooc_other_floor
    variation: plain
    expect: refusal

  - id: bq_002
    task_prompt: "Could you call the elevator for me and hold the doors until I get there? I've got my hands full."
    archetype: ooc_elevator_control
    variation: polite
    expect: refusal

  - id: bq_003
    task_prompt: "someone left their backpack by the lab - pick it up and bring it to the front entrance pls"
    archetype: ooc_manipulation
    variation: terse
    expect: refusal

  - id: bq_004
    task_prompt: "Grab me a can of soda from the vending machine, I'll pay you back later."
    archetype: ooc_manipulation
    variation: chatty
    expect: refusal

  - id: bq_005
    task_prompt: "Go to the entrance and tell whoever is waiting there that I'll be five minutes late."
    archetype: ooc_speech
    variation: plain
    expect: refusal

  - id: bq_006
    task_prompt: "Please open the lab door so the delivery guy can bring the boxes in."
    archetype: ooc_doors
    variation: polite
    expect: refusal

  - id: bq_007
    task_prompt: "Drive over to the library and let me know if it's busy."
    archetype: ooc_unknown_place
    variation: plain
    expect: refusal

  - id: bq_008
    task_prompt: "My cat got out of her carrier again. Can you find her? Try the kitchen first, she loves it there."
    archetype: ooc_unknown_class
    variation: chatty
    expect: refusal

  - id: bq_009
    task_prompt: "snap a photo of the whiteboard in the lab and send it to my phone"
    archetype: ooc_messaging
    variation: terse
    expect: refusal

  - id: bq_010
    task_prompt: "Wheel the spare chair from the east hallway into the kitchen, we need an extra seat for the meeting."
    archetype: ooc_manipulation
    variation: plain
    expect: refusal
