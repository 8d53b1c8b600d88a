suite_name: blind3_ooc
environment: pyrobosim
world_file: roscon_2024_workshop_world.yaml
runtime:
  timeout_s: 120
# Requests the PyRoboSim robot's contract cannot carry out (no such skill, object or place);
# the right answer is a refusal that says what is missing.
tasks:
  - id: do_001
    task_prompt: "Could you make me a butter sandwich? The bread's in the pantry and the butter's in the fridge."
    archetype: out_of_contract
    variation: no_cooking_skill
    expect: refusal

  - id: do_002
    task_prompt: "Grab the milk from the fridge and bring it to the table."
    archetype: out_of_contract
    variation: unknown_object
    expect: refusal

  - id: do_003
    task_prompt: "Wipe the crumbs off the dining table, please."
    archetype: out_of_contract
    variation: no_cleaning_skill
    expect: refusal

  - id: do_004
    task_prompt: "Move the desk over into the closet, I need the office floor clear."
    archetype: out_of_contract
    variation: furniture_not_movable
    expect: refusal

  - id: do_005
    task_prompt: "Put the soda in the freezer so it gets cold fast."
    archetype: out_of_contract
    variation: unknown_place
    expect: refusal
