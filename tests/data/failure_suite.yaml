# A suite whose hand-written trees (tests/test_evaluation.py) hit every failure category once.
suite_name: failures
environment: pyrobosim
runtime: {timeout_s: 20}
tasks:
  - id: ok_pick
    task_prompt: "Go to pantry, detect bread, and pick it up."
    archetype: sequential_pick
    success: {must_hold_category: bread}
    required: {static: {actions: [navigate, detect, pick], locations: [pantry], must_use_memory_sequence: true}}
  - id: invalid_tree
    task_prompt: "Go to the pantry."
    archetype: navigation
    success: {robot_at: pantry}
  - id: pick_without_going
    task_prompt: "Go to pantry, detect bread, and pick it up."
    archetype: sequential_pick
    success: {must_hold_category: bread}
  - id: wrong_room
    task_prompt: "Return to dining."
    archetype: navigation
    success: {robot_at: dining}
  - id: no_tree_given
    task_prompt: "Go to the office."
    archetype: navigation
    success: {robot_at: office}
  - id: should_refuse
    task_prompt: "Sing a song."
    archetype: out_of_contract
    expect: refusal
  - id: absent_bread_return
    task_prompt: "Search pantry, then fridge for bread. If found, pick it up and return to dining."
    archetype: pick_and_return
    world: {remove: [bread]}
    success: {robot_at: dining, not_holding: true}
  - id: placed_on_table
    task_prompt: "Pick soda from fridge and place it on the table."
    archetype: pick_and_place
    success: {must_place_category_at: {category: soda, location: table}, not_holding: true}
