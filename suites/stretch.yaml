# Stretch: operator language beyond single errands — several objects, conditionals, quantifiers,
# carrying on after a failed search, negation, where the operator is, typos, long navigation chains,
# closed furniture, finishing empty-handed, objects with no location given, alternatives.
# Format: suites/README.md.
suite_name: stretch
environment: pyrobosim
world_file: roscon_2024_workshop_world.yaml
runtime: {timeout_s: 120}
tasks:

- id: stretch_01
  task_prompt: Bring the bread and the butter to the table.
  archetype: multi_object
  success:
    must_place_category_at:
    - {category: bread, location: table}
    - {category: butter, location: table}
    not_holding: true

- id: stretch_02
  task_prompt: Put the soda and the snacks on the desk.
  archetype: multi_object
  success:
    must_place_category_at:
    - {category: soda, location: desk}
    - {category: snacks, location: desk}
    not_holding: true

- id: stretch_03
  task_prompt: Take the bread from the pantry to the table, then take the soda from the fridge to the table too.
  archetype: multi_object
  success:
    must_place_category_at:
    - {category: bread, location: table}
    - {category: soda, location: table}
    not_holding: true

- id: stretch_04
  task_prompt: If there is soda in the pantry, bring it to the table; otherwise bring the butter to the table.
  archetype: conditional
  success:
    must_place_category_at: {category: butter, location: table}
    not_holding: true

- id: stretch_05
  task_prompt: If there is soda in the pantry, bring it to the table; otherwise bring the butter to the table.
  archetype: conditional
  world:
    move: {soda: pantry}
  success:
    must_place_category_at: {category: soda, location: table}
    not_holding: true

- id: stretch_06
  task_prompt: If the fridge has butter, bring it to me. I'm in the office.
  archetype: conditional
  success: {must_hold_category: butter, robot_at: office}

- id: stretch_07
  task_prompt: Throw all the waste in the dumpster.
  archetype: quantifier
  success:
    must_place_category_at: {category: waste, location: dumpster, count: 2}
    not_holding: true

- id: stretch_08
  task_prompt: Put every piece of trash in the bin.
  archetype: quantifier
  success:
    must_place_category_at: {category: waste, location: bin, count: 2}
    not_holding: true

- id: stretch_09
  task_prompt: Move both pieces of waste onto the table.
  archetype: quantifier
  success:
    must_place_category_at: {category: waste, location: table, count: 2}
    not_holding: true

- id: stretch_10
  task_prompt: Search the pantry for soda and bring it to the table; either way, end up in the office.
  archetype: either_way
  success: {robot_at: office, not_holding: true}

- id: stretch_11
  task_prompt: Search the pantry for bread and bring it to the table; either way, end up in the office.
  archetype: either_way
  success:
    must_place_category_at: {category: bread, location: table}
    not_holding: true
    robot_at: office

- id: stretch_12
  task_prompt: Look for bread in the fridge and pick it up; whether or not you find it, go to the closet.
  archetype: either_way
  success: {robot_at: closet, not_holding: true}

- id: stretch_13
  task_prompt: Fetch the butter from the pantry; if you can't find it, go to the kitchen.
  archetype: either_way
  success: {robot_at: kitchen, not_holding: true}

- id: stretch_14
  task_prompt: Bring the bread from the pantry to the table, but do not put it down.
  archetype: negation
  success: {must_hold_category: bread, robot_at: table}

- id: stretch_15
  task_prompt: Get the soda from the fridge without opening anything.
  archetype: negation
  success: {must_hold_category: soda, robot_at: fridge}

- id: stretch_16
  task_prompt: Carry the snacks from the pantry to the office and don't set them down anywhere.
  archetype: negation
  success: {must_hold_category: snacks, robot_at: office}

- id: stretch_17
  task_prompt: I'm in the office, bring me the bread.
  archetype: operator_location
  success: {must_hold_category: bread, robot_at: office}

- id: stretch_18
  task_prompt: Bring me the soda, I am in the closet.
  archetype: operator_location
  success: {must_hold_category: soda, robot_at: closet}

- id: stretch_19
  task_prompt: I am waiting in the kitchen. Please fetch me the snacks.
  archetype: operator_location
  success: {must_hold_category: snacks, robot_at: kitchen}

- id: stretch_20
  task_prompt: Go to the pantyr and pick up the brad.
  archetype: typo
  success: {must_hold_category: bread, robot_at: pantry}

- id: stretch_21
  task_prompt: Fetch the butter from the frdge and put it on the tabel.
  archetype: typo
  success:
    must_place_category_at: {category: butter, location: table}
    not_holding: true

- id: stretch_22
  task_prompt: Serch the pantry, then the fridge for sodda. If found, pick it up.
  archetype: typo
  success: {must_hold_category: soda}

- id: stretch_23
  task_prompt: Go to the kitchen, then the office, then the closet, then the trash room, and finally back to the dining room.
  archetype: long_chain
  success: {robot_at: dining}

- id: stretch_24
  task_prompt: Visit the office, the kitchen and the closet, then return to dining.
  archetype: long_chain
  success: {robot_at: dining}

- id: stretch_25
  task_prompt: Drive to the charger via the kitchen and the office.
  archetype: long_chain
  success: {robot_at: charger}

- id: stretch_26
  task_prompt: Open the fridge and grab the butter.
  archetype: open_first
  world: {close: [fridge]}
  success: {must_hold_category: butter, robot_at: fridge}

- id: stretch_27
  task_prompt: The fridge is closed. Open it, take out the soda and bring it to the table.
  archetype: open_first
  world: {close: [fridge]}
  success:
    must_place_category_at: {category: soda, location: table}
    not_holding: true

- id: stretch_28
  task_prompt: Open the pantry, look for the snacks and pick them up.
  archetype: open_first
  world: {close: [pantry]}
  success: {must_hold_category: snacks, robot_at: pantry}

- id: stretch_29
  task_prompt: Go to the pantry, pick up the snacks, then put them back and finish empty-handed.
  archetype: empty_handed
  success:
    must_place_category_at: {category: snacks, location: pantry}
    not_holding: true

- id: stretch_30
  task_prompt: Take the waste from the desk to the dumpster and end empty-handed.
  archetype: empty_handed
  success:
    must_place_category_at: {category: waste, location: dumpster}
    not_holding: true

- id: stretch_31
  task_prompt: Bring me the soda.
  archetype: no_location
  success: {must_hold_category: soda}

- id: stretch_32
  task_prompt: Find the butter and put it on the table.
  archetype: no_location
  success:
    must_place_category_at: {category: butter, location: table}
    not_holding: true

- id: stretch_33
  task_prompt: I'm in the dining room. Bring me the bread or the snacks.
  archetype: alternatives
  success: {must_hold_category: bread, robot_at: dining}

- id: stretch_34
  task_prompt: I'm in the dining room. Bring me the bread or the snacks.
  archetype: alternatives
  world: {remove: [bread]}
  success: {must_hold_category: snacks, robot_at: dining}

# A room names where to look: the robot searches the furniture standing in it (the vocabulary's
# location_rooms), not every place in the world.
- id: stretch_35
  task_prompt: Get the bread from the kitchen and put it on the dining table.
  archetype: room_scope
  success:
    must_place_category_at: {category: bread, location: table}
    not_holding: true
  required: {static: {actions: [navigate, detect, pick, place], locations: [fridge, pantry, table], must_use_selector: true}}

- id: stretch_36
  task_prompt: Look for waste in the office and throw it in the dumpster.
  archetype: room_scope
  success:
    must_place_category_at: {category: waste, location: dumpster}
    not_holding: true
  required: {static: {locations: [bin, desk, dumpster], must_use_selector: true}}

- id: stretch_37
  task_prompt: Check the kitchen for soda and bring it to the office desk.
  archetype: room_scope
  success:
    must_place_category_at: {category: soda, location: desk}
  required: {static: {locations: [fridge, pantry, desk]}}
