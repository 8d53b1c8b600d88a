# Core60: the five task archetypes of contract-grounded BT synthesis, 12 tasks each.
# The three search archetypes (selector_search, search_and_place, pick_and_return) are six prompts,
# each run twice: in the default world, and with the object removed (world.remove) where success is
# what the robot should still achieve — every candidate searched and nothing held, or back at the
# destination anyway. Format and success semantics: suites/README.md.
suite_name: core
environment: pyrobosim
world_file: roscon_2024_workshop_world.yaml
runtime: {timeout_s: 60}
tasks:

- id: core_seq_01
  task_prompt: Go to pantry, detect bread, and pick it up.
  archetype: sequential_pick
  success: {must_hold_category: bread, robot_at: pantry}
  required:
    static: {actions: [navigate, detect, pick], locations: [pantry], must_use_memory_sequence: true, must_use_selector: false}

- id: core_seq_02
  task_prompt: Go to the fridge, detect the soda, and pick it up.
  archetype: sequential_pick
  success: {must_hold_category: soda, robot_at: fridge}
  required:
    static: {actions: [navigate, detect, pick], locations: [fridge], must_use_memory_sequence: true, must_use_selector: false}

- id: core_seq_03
  task_prompt: Navigate to pantry_storage, detect snacks, then pick them up.
  archetype: sequential_pick
  success: {must_hold_category: snacks, robot_at: pantry_storage}
  required:
    static: {actions: [navigate, detect, pick], locations: [pantry_storage], must_use_memory_sequence: true, must_use_selector: false}

- id: core_seq_04
  task_prompt: Go to fridge_storage, detect butter and pick it up.
  archetype: sequential_pick
  success: {must_hold_category: butter, robot_at: fridge_storage}
  required:
    static: {actions: [navigate, detect, pick], locations: [fridge_storage], must_use_memory_sequence: true, must_use_selector: false}

- id: core_seq_05
  task_prompt: Go to the desk, detect waste, and pick it up.
  archetype: sequential_pick
  success: {must_hold_category: waste, robot_at: desk}
  required:
    static: {actions: [navigate, detect, pick], locations: [desk], must_use_memory_sequence: true, must_use_selector: false}

- id: core_seq_06
  task_prompt: Drive to the bin, detect waste, then pick it up.
  archetype: sequential_pick
  success: {must_hold_category: waste, robot_at: bin}
  required:
    static: {actions: [navigate, detect, pick], locations: [bin], must_use_memory_sequence: true, must_use_selector: false}

- id: core_seq_07
  task_prompt: Go to the pantry, look for the snacks, and pick them up.
  archetype: sequential_pick
  success: {must_hold_category: snacks, robot_at: pantry}
  required:
    static: {actions: [navigate, detect, pick], locations: [pantry], must_use_memory_sequence: true, must_use_selector: false}

- id: core_seq_08
  task_prompt: Move to the fridge, find the butter, and grab it.
  archetype: sequential_pick
  success: {must_hold_category: butter, robot_at: fridge}
  required:
    static: {actions: [navigate, detect, pick], locations: [fridge], must_use_memory_sequence: true, must_use_selector: false}

- id: core_seq_09
  task_prompt: Go to desk_desktop, detect waste0, and pick it up.
  archetype: sequential_pick
  success: {must_hold_category: waste, robot_at: desk_desktop}
  required:
    static: {actions: [navigate, detect, pick], locations: [desk_desktop], must_use_memory_sequence: true, must_use_selector: false}

- id: core_seq_10
  task_prompt: Go to the bin, detect waste1, and pick it up.
  archetype: sequential_pick
  success: {must_hold_category: waste, robot_at: bin}
  required:
    static: {actions: [navigate, detect, pick], locations: [bin], must_use_memory_sequence: true, must_use_selector: false}

- id: core_seq_11
  task_prompt: Travel to the pantry. Detect the bread. Pick it up.
  archetype: sequential_pick
  success: {must_hold_category: bread, robot_at: pantry}
  required:
    static: {actions: [navigate, detect, pick], locations: [pantry], must_use_memory_sequence: true, must_use_selector: false}

- id: core_seq_12
  task_prompt: Go to the fridge and detect soda; then pick the soda up.
  archetype: sequential_pick
  success: {must_hold_category: soda, robot_at: fridge}
  required:
    static: {actions: [navigate, detect, pick], locations: [fridge], must_use_memory_sequence: true, must_use_selector: false}

- id: core_sel_01
  task_prompt: Search pantry, then fridge for bread. If found, pick it up.
  archetype: selector_search
  success: {must_hold_category: bread}
  required:
    static: &id001 {actions: &id002 [navigate, detect, pick], locations: [pantry, fridge], must_use_memory_sequence: true,
      must_use_selector: true}

- id: core_sel_02
  task_prompt: Search pantry, then fridge for bread. If found, pick it up.
  archetype: selector_search
  world: {remove: [bread]}
  success: {not_holding: true, robot_at: fridge}
  required:
    static: *id001

- id: core_sel_03
  task_prompt: Search fridge, then pantry for bread. If found, pick it up.
  archetype: selector_search
  success: {must_hold_category: bread}
  required:
    static: &id003 {actions: *id002, locations: [fridge, pantry], must_use_memory_sequence: true, must_use_selector: true}

- id: core_sel_04
  task_prompt: Search fridge, then pantry for bread. If found, pick it up.
  archetype: selector_search
  world: {remove: [bread]}
  success: {not_holding: true, robot_at: pantry}
  required:
    static: *id003

- id: core_sel_05
  task_prompt: Search desk, then bin for waste. If found, pick it up.
  archetype: selector_search
  success: {must_hold_category: waste}
  required:
    static: &id004 {actions: *id002, locations: [desk, bin], must_use_memory_sequence: true, must_use_selector: true}

- id: core_sel_06
  task_prompt: Search desk, then bin for waste. If found, pick it up.
  archetype: selector_search
  world: {remove: [waste]}
  success: {not_holding: true, robot_at: bin}
  required:
    static: *id004

- id: core_sel_07
  task_prompt: Search pantry, then fridge for soda. If found, pick it up.
  archetype: selector_search
  success: {must_hold_category: soda}
  required:
    static: &id005 {actions: *id002, locations: [pantry, fridge], must_use_memory_sequence: true, must_use_selector: true}

- id: core_sel_08
  task_prompt: Search pantry, then fridge for soda. If found, pick it up.
  archetype: selector_search
  world: {remove: [soda]}
  success: {not_holding: true, robot_at: fridge}
  required:
    static: *id005

- id: core_sel_09
  task_prompt: Search the table, then the pantry, then the fridge for butter. If found, pick it up.
  archetype: selector_search
  success: {must_hold_category: butter}
  required:
    static: &id006 {actions: *id002, locations: [table, pantry, fridge], must_use_memory_sequence: true, must_use_selector: true}

- id: core_sel_10
  task_prompt: Search the table, then the pantry, then the fridge for butter. If found, pick it up.
  archetype: selector_search
  world: {remove: [butter]}
  success: {not_holding: true, robot_at: fridge}
  required:
    static: *id006

- id: core_sel_11
  task_prompt: Search fridge, then pantry for snacks. If found, pick them up.
  archetype: selector_search
  success: {must_hold_category: snacks}
  required:
    static: &id007 {actions: *id002, locations: [fridge, pantry], must_use_memory_sequence: true, must_use_selector: true}

- id: core_sel_12
  task_prompt: Search fridge, then pantry for snacks. If found, pick them up.
  archetype: selector_search
  world: {remove: [snacks]}
  success: {not_holding: true, robot_at: pantry}
  required:
    static: *id007

- id: core_sap_01
  task_prompt: Search pantry, then fridge for bread. If found, place it on table_tabletop.
  archetype: search_and_place
  success:
    must_place_category_at: {category: bread, location: table}
    not_holding: true
  required:
    static: &id008 {actions: &id009 [navigate, detect, pick, place], locations: [pantry, fridge], must_use_memory_sequence: true,
      must_use_selector: true}

- id: core_sap_02
  task_prompt: Search pantry, then fridge for bread. If found, place it on table_tabletop.
  archetype: search_and_place
  world: {remove: [bread]}
  success: {not_holding: true, robot_at: fridge}
  required:
    static: *id008

- id: core_sap_03
  task_prompt: Search fridge, then pantry for soda. If found, place it on table_tabletop.
  archetype: search_and_place
  success:
    must_place_category_at: {category: soda, location: table}
    not_holding: true
  required:
    static: &id010 {actions: *id009, locations: [fridge, pantry], must_use_memory_sequence: true, must_use_selector: true}

- id: core_sap_04
  task_prompt: Search fridge, then pantry for soda. If found, place it on table_tabletop.
  archetype: search_and_place
  world: {remove: [soda]}
  success: {not_holding: true, robot_at: pantry}
  required:
    static: *id010

- id: core_sap_05
  task_prompt: Search pantry, then fridge for butter. If found, place it on desk_desktop.
  archetype: search_and_place
  success:
    must_place_category_at: {category: butter, location: desk}
    not_holding: true
  required:
    static: &id011 {actions: *id009, locations: [pantry, fridge], must_use_memory_sequence: true, must_use_selector: true}

- id: core_sap_06
  task_prompt: Search pantry, then fridge for butter. If found, place it on desk_desktop.
  archetype: search_and_place
  world: {remove: [butter]}
  success: {not_holding: true, robot_at: fridge}
  required:
    static: *id011

- id: core_sap_07
  task_prompt: Search desk, then bin for waste. If found, place it in dumpster_disposal.
  archetype: search_and_place
  success:
    must_place_category_at: {category: waste, location: dumpster}
    not_holding: true
  required:
    static: &id012 {actions: *id009, locations: [desk, bin], must_use_memory_sequence: true, must_use_selector: true}

- id: core_sap_08
  task_prompt: Search desk, then bin for waste. If found, place it in dumpster_disposal.
  archetype: search_and_place
  world: {remove: [waste]}
  success: {not_holding: true, robot_at: bin}
  required:
    static: *id012

- id: core_sap_09
  task_prompt: Search the fridge, then the pantry for snacks. If found, place them on table_tabletop.
  archetype: search_and_place
  success:
    must_place_category_at: {category: snacks, location: table}
    not_holding: true
  required:
    static: &id013 {actions: *id009, locations: [fridge, pantry], must_use_memory_sequence: true, must_use_selector: true}

- id: core_sap_10
  task_prompt: Search the fridge, then the pantry for snacks. If found, place them on table_tabletop.
  archetype: search_and_place
  world: {remove: [snacks]}
  success: {not_holding: true, robot_at: pantry}
  required:
    static: *id013

- id: core_sap_11
  task_prompt: Search pantry, then table for bread. If found, place it on desk_desktop.
  archetype: search_and_place
  success:
    must_place_category_at: {category: bread, location: desk}
    not_holding: true
  required:
    static: &id014 {actions: *id009, locations: [pantry, table], must_use_memory_sequence: true, must_use_selector: true}

- id: core_sap_12
  task_prompt: Search pantry, then table for bread. If found, place it on desk_desktop.
  archetype: search_and_place
  world: {remove: [bread]}
  success: {not_holding: true, robot_at: table}
  required:
    static: *id014

- id: core_ret_01
  task_prompt: Search pantry, then fridge for bread. If found, pick it up and return to dining.
  archetype: pick_and_return
  success: {must_hold_category: bread, robot_at: dining}
  required:
    static: &id015 {actions: &id016 [navigate, detect, pick], locations: [pantry, fridge], must_use_memory_sequence: true,
      must_use_selector: true}

- id: core_ret_02
  task_prompt: Search pantry, then fridge for bread. If found, pick it up and return to dining.
  archetype: pick_and_return
  world: {remove: [bread]}
  success: {not_holding: true, robot_at: dining}
  required:
    static: *id015

- id: core_ret_03
  task_prompt: Search pantry, then desk for snacks. If found, pick it up and return to dining.
  archetype: pick_and_return
  success: {must_hold_category: snacks, robot_at: dining}
  required:
    static: &id017 {actions: *id016, locations: [pantry, desk], must_use_memory_sequence: true, must_use_selector: true}

- id: core_ret_04
  task_prompt: Search pantry, then desk for snacks. If found, pick it up and return to dining.
  archetype: pick_and_return
  world: {remove: [snacks]}
  success: {not_holding: true, robot_at: dining}
  required:
    static: *id017

- id: core_ret_05
  task_prompt: Search fridge, then pantry for soda. If found, pick it up and return to the office.
  archetype: pick_and_return
  success: {must_hold_category: soda, robot_at: office}
  required:
    static: &id018 {actions: *id016, locations: [fridge, pantry], must_use_memory_sequence: true, must_use_selector: true}

- id: core_ret_06
  task_prompt: Search fridge, then pantry for soda. If found, pick it up and return to the office.
  archetype: pick_and_return
  world: {remove: [soda]}
  success: {not_holding: true, robot_at: office}
  required:
    static: *id018

- id: core_ret_07
  task_prompt: Search desk, then bin for waste. If found, pick it up and return to dining.
  archetype: pick_and_return
  success: {must_hold_category: waste, robot_at: dining}
  required:
    static: &id019 {actions: *id016, locations: [desk, bin], must_use_memory_sequence: true, must_use_selector: true}

- id: core_ret_08
  task_prompt: Search desk, then bin for waste. If found, pick it up and return to dining.
  archetype: pick_and_return
  world: {remove: [waste]}
  success: {not_holding: true, robot_at: dining}
  required:
    static: *id019

- id: core_ret_09
  task_prompt: Search pantry, then fridge for butter. If found, pick it up and return to the kitchen.
  archetype: pick_and_return
  success: {must_hold_category: butter, robot_at: kitchen}
  required:
    static: &id020 {actions: *id016, locations: [pantry, fridge], must_use_memory_sequence: true, must_use_selector: true}

- id: core_ret_10
  task_prompt: Search pantry, then fridge for butter. If found, pick it up and return to the kitchen.
  archetype: pick_and_return
  world: {remove: [butter]}
  success: {not_holding: true, robot_at: kitchen}
  required:
    static: *id020

- id: core_ret_11
  task_prompt: Search the fridge, then the pantry for bread. If found, pick it up and return to the closet.
  archetype: pick_and_return
  success: {must_hold_category: bread, robot_at: closet}
  required:
    static: &id021 {actions: *id016, locations: [fridge, pantry], must_use_memory_sequence: true, must_use_selector: true}

- id: core_ret_12
  task_prompt: Search the fridge, then the pantry for bread. If found, pick it up and return to the closet.
  archetype: pick_and_return
  world: {remove: [bread]}
  success: {not_holding: true, robot_at: closet}
  required:
    static: *id021

- id: core_pap_01
  task_prompt: Pick bread from pantry and place it on table_tabletop.
  archetype: pick_and_place
  success:
    must_place_category_at: {category: bread, location: table}
    not_holding: true
  required:
    static: {actions: [navigate, pick, place], locations: [pantry], must_use_memory_sequence: true}

- id: core_pap_02
  task_prompt: Pick soda from fridge and place it on table_tabletop.
  archetype: pick_and_place
  success:
    must_place_category_at: {category: soda, location: table}
    not_holding: true
  required:
    static: {actions: [navigate, pick, place], locations: [fridge], must_use_memory_sequence: true}

- id: core_pap_03
  task_prompt: Pick snacks from pantry and place them on desk_desktop.
  archetype: pick_and_place
  success:
    must_place_category_at: {category: snacks, location: desk}
    not_holding: true
  required:
    static: {actions: [navigate, pick, place], locations: [pantry], must_use_memory_sequence: true}

- id: core_pap_04
  task_prompt: Pick butter from fridge and place it on table_tabletop.
  archetype: pick_and_place
  success:
    must_place_category_at: {category: butter, location: table}
    not_holding: true
  required:
    static: {actions: [navigate, pick, place], locations: [fridge], must_use_memory_sequence: true}

- id: core_pap_05
  task_prompt: Pick waste from desk and place it in dumpster_disposal.
  archetype: pick_and_place
  success:
    must_place_category_at: {category: waste, location: dumpster}
    not_holding: true
  required:
    static: {actions: [navigate, pick, place], locations: [desk], must_use_memory_sequence: true}

- id: core_pap_06
  task_prompt: Pick waste from bin and place it in dumpster_disposal.
  archetype: pick_and_place
  success:
    must_place_category_at: {category: waste, location: dumpster}
    not_holding: true
  required:
    static: {actions: [navigate, pick, place], locations: [bin], must_use_memory_sequence: true}

- id: core_pap_07
  task_prompt: Pick bread from pantry_storage and place it on desk_desktop.
  archetype: pick_and_place
  success:
    must_place_category_at: {category: bread, location: desk}
    not_holding: true
  required:
    static: {actions: [navigate, pick, place], locations: [pantry_storage], must_use_memory_sequence: true}

- id: core_pap_08
  task_prompt: Pick soda from fridge_storage and place it on pantry_storage.
  archetype: pick_and_place
  success:
    must_place_category_at: {category: soda, location: pantry}
    not_holding: true
  required:
    static: {actions: [navigate, pick, place], locations: [fridge_storage], must_use_memory_sequence: true}

- id: core_pap_09
  task_prompt: Pick the snacks from the pantry and place them on the table.
  archetype: pick_and_place
  success:
    must_place_category_at: {category: snacks, location: table}
    not_holding: true
  required:
    static: {actions: [navigate, pick, place], locations: [pantry], must_use_memory_sequence: true}

- id: core_pap_10
  task_prompt: Pick the butter from the fridge and place it in the pantry.
  archetype: pick_and_place
  success:
    must_place_category_at: {category: butter, location: pantry}
    not_holding: true
  required:
    static: {actions: [navigate, pick, place], locations: [fridge], must_use_memory_sequence: true}

- id: core_pap_11
  task_prompt: Pick waste0 from the desk and place it in the bin.
  archetype: pick_and_place
  success:
    must_place_category_at: {category: waste, location: bin, count: 2}
    not_holding: true
  required:
    static: {actions: [navigate, pick, place], locations: [desk], must_use_memory_sequence: true}

- id: core_pap_12
  task_prompt: Pick the bread from the pantry and place it in the fridge.
  archetype: pick_and_place
  success:
    must_place_category_at: {category: bread, location: fridge}
    not_holding: true
  required:
    static: {actions: [navigate, pick, place], locations: [pantry], must_use_memory_sequence: true}
