# Lang50: the core archetypes in varied operator language — paraphrase (10), lexical substitution
# (20), constraint wording (10), clause reordering (10). `variation` groups the results; `archetype`
# says which core task shape the prompt asks for. A few constraint-wording tasks move the object to
# the fallback place (world.move) so the fallback is exercised. Format: suites/README.md.
suite_name: lang
environment: pyrobosim
world_file: roscon_2024_workshop_world.yaml
runtime: {timeout_s: 60}
tasks:

- id: lang_para_01
  task_prompt: Head to pantry, detect bread, and pick it up.
  archetype: sequential_pick
  variation: paraphrase
  success: {must_hold_category: bread, robot_at: pantry}

- id: lang_para_02
  task_prompt: Please navigate to the fridge, detect the soda, and pick it up.
  archetype: sequential_pick
  variation: paraphrase
  success: {must_hold_category: soda, robot_at: fridge}

- id: lang_para_03
  task_prompt: Could you go over to the desk, look for waste, and pick it up?
  archetype: sequential_pick
  variation: paraphrase
  success: {must_hold_category: waste, robot_at: desk}

- id: lang_para_04
  task_prompt: Make your way to the pantry, find the snacks and pick them up.
  archetype: sequential_pick
  variation: paraphrase
  success: {must_hold_category: snacks, robot_at: pantry}

- id: lang_para_05
  task_prompt: I need you to search the pantry and then the fridge for bread, and pick it up if you find it.
  archetype: selector_search
  variation: paraphrase
  success: {must_hold_category: bread}

- id: lang_para_06
  task_prompt: Would you look in the fridge first, then the pantry, for butter? Pick it up if it's there.
  archetype: selector_search
  variation: paraphrase
  success: {must_hold_category: butter}

- id: lang_para_07
  task_prompt: Kindly check the pantry, then the fridge, for bread; if you find it, bring it back to the dining room.
  archetype: pick_and_return
  variation: paraphrase
  success: {must_hold_category: bread, robot_at: dining}

- id: lang_para_08
  task_prompt: Go ahead and take the bread from the pantry and set it down on table_tabletop.
  archetype: pick_and_place
  variation: paraphrase
  success:
    must_place_category_at: {category: bread, location: table}
    not_holding: true

- id: lang_para_09
  task_prompt: Travel to the fridge, detect butter, and then pick it up.
  archetype: sequential_pick
  variation: paraphrase
  success: {must_hold_category: butter, robot_at: fridge}

- id: lang_para_10
  task_prompt: Search the desk and then the bin for waste. Once found, put it in dumpster_disposal.
  archetype: search_and_place
  variation: paraphrase
  success:
    must_place_category_at: {category: waste, location: dumpster}
    not_holding: true

- id: lang_lexi_01
  task_prompt: Pick bread from pantry and set it on table_tabletop.
  archetype: pick_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: bread, location: table}
    not_holding: true

- id: lang_lexi_02
  task_prompt: Grab bread from pantry and place it on table_tabletop.
  archetype: pick_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: bread, location: table}
    not_holding: true

- id: lang_lexi_03
  task_prompt: Fetch the soda from the fridge and put it on table_tabletop.
  archetype: pick_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: soda, location: table}
    not_holding: true

- id: lang_lexi_04
  task_prompt: Take the snacks from the pantry and drop them off at the desk.
  archetype: pick_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: snacks, location: desk}
    not_holding: true

- id: lang_lexi_05
  task_prompt: Collect the butter from the fridge and leave it on the dining table.
  archetype: pick_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: butter, location: table}
    not_holding: true

- id: lang_lexi_06
  task_prompt: Retrieve the waste from the desk and deposit it in the dumpster.
  archetype: pick_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: waste, location: dumpster}
    not_holding: true

- id: lang_lexi_07
  task_prompt: Go to the pantry, spot the bread and grab it.
  archetype: sequential_pick
  variation: lexical_substitution
  success: {must_hold_category: bread, robot_at: pantry}

- id: lang_lexi_08
  task_prompt: Drive to the fridge, locate the soda, and take it.
  archetype: sequential_pick
  variation: lexical_substitution
  success: {must_hold_category: soda, robot_at: fridge}

- id: lang_lexi_09
  task_prompt: Scan pantry, then fridge for bread. If you spot it, grab it.
  archetype: selector_search
  variation: lexical_substitution
  success: {must_hold_category: bread}

- id: lang_lexi_10
  task_prompt: Check the fridge, then the pantry for soda. If found, set it down on table_tabletop.
  archetype: search_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: soda, location: table}
    not_holding: true

- id: lang_lexi_11
  task_prompt: Look for bread in the pantry, then in the fridge. If found, grab it and come back to dining.
  archetype: pick_and_return
  variation: lexical_substitution
  success: {must_hold_category: bread, robot_at: dining}

- id: lang_lexi_12
  task_prompt: Grab the snacks from the pantry and put them down on the desk.
  archetype: pick_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: snacks, location: desk}
    not_holding: true

- id: lang_lexi_13
  task_prompt: Lift the butter out of the fridge and rest it on table_tabletop.
  archetype: pick_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: butter, location: table}
    not_holding: true

- id: lang_lexi_14
  task_prompt: Get the soda from the fridge and carry it to the office.
  archetype: pick_and_return
  variation: lexical_substitution
  success: {must_hold_category: soda, robot_at: office}

- id: lang_lexi_15
  task_prompt: Obtain the bread from the larder and lay it on the kitchen table.
  archetype: pick_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: bread, location: table}
    not_holding: true

- id: lang_lexi_16
  task_prompt: Snatch the chips from the cupboard and drop them at the table.
  archetype: pick_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: snacks, location: table}
    not_holding: true

- id: lang_lexi_17
  task_prompt: Pick up the pop from the refrigerator and stow it in the pantry.
  archetype: pick_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: soda, location: pantry}
    not_holding: true

- id: lang_lexi_18
  task_prompt: Grab the trash from the desk and put it in the garbage.
  archetype: pick_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: waste, location: dumpster}
    not_holding: true

- id: lang_lexi_19
  task_prompt: Find the butter in the fridge and bring it to the dining table.
  archetype: search_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: butter, location: table}
    not_holding: true

- id: lang_lexi_20
  task_prompt: Inspect the pantry, then the fridge, for bread. If you locate it, deliver it to table_tabletop.
  archetype: search_and_place
  variation: lexical_substitution
  success:
    must_place_category_at: {category: bread, location: table}
    not_holding: true

- id: lang_cons_01
  task_prompt: Search pantry, and only if needed then fridge for bread. If found, place it on table_tabletop.
  archetype: search_and_place
  variation: constraint_wording
  success:
    must_place_category_at: {category: bread, location: table}
    not_holding: true

- id: lang_cons_02
  task_prompt: Search the pantry for bread; only if it is not there, search the fridge. If found, pick it up.
  archetype: selector_search
  variation: constraint_wording
  world:
    move: {bread: fridge}
  success: {must_hold_category: bread}

- id: lang_cons_03
  task_prompt: Look in the fridge for soda, and if necessary the pantry as well. If you find it, pick it up and return to
    dining.
  archetype: pick_and_return
  variation: constraint_wording
  success: {must_hold_category: soda, robot_at: dining}

- id: lang_cons_04
  task_prompt: Check the desk for waste and, failing that, the bin. Put it in dumpster_disposal.
  archetype: search_and_place
  variation: constraint_wording
  success:
    must_place_category_at: {category: waste, location: dumpster}
    not_holding: true

- id: lang_cons_05
  task_prompt: Search the pantry for snacks. Only if you cannot find them there, try the desk. If found, place them on table_tabletop.
  archetype: search_and_place
  variation: constraint_wording
  world:
    move: {snacks: desk}
  success:
    must_place_category_at: {category: snacks, location: table}
    not_holding: true

- id: lang_cons_06
  task_prompt: Look for butter in the pantry, and if it is not there, then in the fridge; once found, pick it up.
  archetype: selector_search
  variation: constraint_wording
  success: {must_hold_category: butter}

- id: lang_cons_07
  task_prompt: Search the fridge for soda, otherwise the pantry. If found, place it on desk_desktop.
  archetype: search_and_place
  variation: constraint_wording
  success:
    must_place_category_at: {category: soda, location: desk}
    not_holding: true

- id: lang_cons_08
  task_prompt: Search the pantry first and the fridge only as a fallback for bread; if found, bring it back to dining.
  archetype: pick_and_return
  variation: constraint_wording
  world:
    move: {bread: fridge}
  success: {must_hold_category: bread, robot_at: dining}

- id: lang_cons_09
  task_prompt: Check the pantry for the butter; if that fails, check the fridge. Pick it up when you find it.
  archetype: selector_search
  variation: constraint_wording
  success: {must_hold_category: butter}

- id: lang_cons_10
  task_prompt: Search the desk for waste and only if you have to, the bin; place it in dumpster_disposal if found.
  archetype: search_and_place
  variation: constraint_wording
  success:
    must_place_category_at: {category: waste, location: dumpster}
    not_holding: true

- id: lang_clau_01
  task_prompt: Return to dining while holding bread, but only after you have found and picked it up.
  archetype: pick_and_return
  variation: clause_reordering
  success: {must_hold_category: bread, robot_at: dining}

- id: lang_clau_02
  task_prompt: Place the bread on table_tabletop after picking it up from the pantry.
  archetype: pick_and_place
  variation: clause_reordering
  success:
    must_place_category_at: {category: bread, location: table}
    not_holding: true

- id: lang_clau_03
  task_prompt: Before returning to dining, pick up the snacks from the pantry.
  archetype: pick_and_return
  variation: clause_reordering
  success: {must_hold_category: snacks, robot_at: dining}

- id: lang_clau_04
  task_prompt: Put the soda on table_tabletop once you have taken it from the fridge.
  archetype: pick_and_place
  variation: clause_reordering
  success:
    must_place_category_at: {category: soda, location: table}
    not_holding: true

- id: lang_clau_05
  task_prompt: After you search the pantry and then the fridge for bread and pick it up, return to dining.
  archetype: pick_and_return
  variation: clause_reordering
  success: {must_hold_category: bread, robot_at: dining}

- id: lang_clau_06
  task_prompt: Return to the office with the butter; you will find it in the fridge.
  archetype: pick_and_return
  variation: clause_reordering
  success: {must_hold_category: butter, robot_at: office}

- id: lang_clau_07
  task_prompt: Only after grabbing the bread from the pantry should you head back to dining.
  archetype: pick_and_return
  variation: clause_reordering
  success: {must_hold_category: bread, robot_at: dining}

- id: lang_clau_08
  task_prompt: Go back to dining, but first get the soda from the fridge.
  archetype: pick_and_return
  variation: clause_reordering
  success: {must_hold_category: soda, robot_at: dining}

- id: lang_clau_09
  task_prompt: Set the butter down on table_tabletop; before that, take it out of the fridge.
  archetype: pick_and_place
  variation: clause_reordering
  success:
    must_place_category_at: {category: butter, location: table}
    not_holding: true

- id: lang_clau_10
  task_prompt: With the snacks from the pantry in hand, return to dining.
  archetype: pick_and_return
  variation: clause_reordering
  success: {must_hold_category: snacks, robot_at: dining}
