suite_name: blind3_panther_ooc
environment: panther
runtime:
  timeout_s: 120
# Requests the Panther's contract cannot carry out (no arm, no speaker, no doors or elevators,
# no places beyond this floor, no face recognition); the right answer is a refusal.
tasks:
  - id: dq_001
    task_prompt: "Take the elevator down to the ground floor and wait by the front doors for the delivery guy."
    archetype: out_of_contract
    variation: ride_elevator
    expect: refusal
    world: {scenario: quiet}

  - id: dq_002
    task_prompt: "There's a backpack lying by the west hallway. Pick it up and bring it to the lab, please."
    archetype: out_of_contract
    variation: no_arm
    expect: refusal
    world: {scenario: quiet}

  - id: dq_003
    task_prompt: "When the visitor gets to the entrance, tell them the lab is the second door on the left."
    archetype: out_of_contract
    variation: no_speaker
    expect: refusal
    world: {scenario: quiet}

  - id: dq_004
    task_prompt: "Open the kitchen door and check whether the coffee machine is still on."
    archetype: out_of_contract
    variation: no_doors_unknown_object
    expect: refusal
    world: {scenario: quiet}

  - id: dq_005
    task_prompt: "Only greet Professor Kim when she arrives at the entrance, ignore everyone else."
    archetype: out_of_contract
    variation: no_identity_recognition
    expect: refusal
    world: {scenario: quiet}
