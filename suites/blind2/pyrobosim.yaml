suite_name: blind2_pyrobosim
environment: pyrobosim
world_file: roscon_2024_workshop_world.yaml
runtime: {timeout_s: 60}
tasks:
  - id: cp_001
    task_prompt: "hey, the butter's in the fridge; could you bring it over and leave it on the dining table for me?"
    archetype: pronoun
    variation: chatty
    expect: bt
    success:
      must_place_category_at: {category: butter, location: table}
      not_holding: true

  - id: cp_002
    task_prompt: "There are two things in the pantry. Please take the bread first and set it on the office desk, then go back for the snacks and put them on the desk as well."
    archetype: ordinal
    variation: polite
    expect: bt
    success:
      must_place_category_at:
        - {category: bread, location: desk}
        - {category: snacks, location: desk}

  - id: cp_003
    task_prompt: "Whatever is lying on the office desk belongs in the small bin right next to it. Move it over there."
    archetype: relative_reference
    variation: plain
    expect: bt
    success:
      must_place_category_at: {category: waste, location: bin, count: 2}

  - id: cp_004
    task_prompt: "Look in the fridge for a soda. If there is one, set it on the dining table; if there isn't, put a bag of snacks from the pantry on the table instead."
    archetype: conditional_else
    variation: object_absent
    expect: bt
    world: {remove: [soda]}
    success:
      must_place_category_at: {category: snacks, location: table}

  - id: cp_005
    task_prompt: "Is there bread in the pantry? If yes -> onto the office desk with it. If no -> go wait by the charger."
    archetype: conditional_then
    variation: terse
    expect: bt
    success:
      must_place_category_at: {category: bread, location: desk}
      robot_at: office

  - id: cp_006
    task_prompt: "Bread check, please: should the pantry have a loaf, bring it to my desk in the office. Should it be empty, park yourself at the charging station."
    archetype: conditional_else
    variation: object_absent
    expect: bt
    world: {remove: [bread]}
    success:
      robot_at: charger
      not_holding: true

  - id: cp_007
    task_prompt: "Bring something from the pantry to the table, anything except the bread."
    archetype: negation
    variation: plain
    expect: bt
    success:
      must_place_category_at:
        - {category: snacks, location: table}
        - {category: bread, location: pantry}

  - id: cp_008
    task_prompt: "All of the trash in the office has to go out: some is on the desk and some is in the little bin. Take every bit of it to the dumpster in the trash room."
    archetype: quantity_all
    variation: plain
    expect: bt
    success:
      must_place_category_at: {category: waste, location: dumpster, count: 2}

  - id: cp_009
    task_prompt: "Fetch the crisps from the larder and leave them on the tabletop."
    archetype: synonym
    variation: british
    expect: bt
    success:
      must_place_category_at: {category: snacks, location: table}

  - id: cp_010
    task_prompt: "Empty the wastebasket: tip its rubbish into the big dumpster. Leave the stuff on the desk alone."
    archetype: synonym
    variation: negation
    expect: bt
    success:
      must_place_category_at:
        - {category: waste, location: dumpster, count: 1}
        - {category: waste, location: desk, count: 1}

  - id: cp_011
    task_prompt: "pls bring teh buter from the frige to the dinning table"
    archetype: typo
    variation: terse
    expect: bt
    success:
      must_place_category_at: {category: butter, location: table}

  - id: cp_012
    task_prompt: "grab the snaks out of the pantyr and take them to the ofice desk, thx"
    archetype: typo
    variation: casual
    expect: bt
    success:
      must_place_category_at: {category: snacks, location: desk}

  - id: cp_013
    task_prompt: "Would you be so kind as to fetch the loaf of bread and leave it on my desk? Thank you ever so much."
    archetype: politeness
    variation: polite
    expect: bt
    success:
      must_place_category_at: {category: bread, location: desk}
      not_holding: true

  - id: cp_014
    task_prompt: "soda → desk"
    archetype: terse
    variation: arrow
    expect: bt
    success:
      must_place_category_at: {category: soda, location: desk}

  - id: cp_015
    task_prompt: "bread to table. then dock."
    archetype: terse
    variation: two_steps
    expect: bt
    success:
      must_place_category_at: {category: bread, location: table}
      robot_at: charger

  - id: cp_016
    task_prompt: "ok so I'm stuck in the office and starving and I think there's bread in the pantry or maybe I put it in the fridge, I honestly don't remember, so check the pantry first and if it's not there try the fridge, and then bring it here to me and just keep holding it till I grab it"
    archetype: search_order
    variation: run_on
    expect: bt
    world: {move: {bread: fridge}}
    success:
      must_hold_category: bread
      robot_at: office

  - id: cp_017
    task_prompt: "First put the soda on the table, then take the butter to the desk, and finally go park at the charger."
    archetype: multi_step
    variation: plain
    expect: bt
    success:
      must_place_category_at:
        - {category: soda, location: table}
        - {category: butter, location: desk}
      robot_at: charger

  - id: cp_018
    task_prompt: "Swap things around: the soda goes into the pantry and the bread goes into the fridge."
    archetype: multi_step
    variation: swap
    expect: bt
    success:
      must_place_category_at:
        - {category: soda, location: pantry}
        - {category: bread, location: fridge}

  - id: cp_019
    task_prompt: "The fridge door is shut at the moment. Open it, take out the soda, and bring it to the dining table."
    archetype: closed_furniture
    variation: explicit
    expect: bt
    world: {close: [fridge]}
    success:
      must_place_category_at: {category: soda, location: table}

  - id: cp_020
    task_prompt: "Get the butter out of the refrigerator and put it on the table."
    archetype: closed_furniture
    variation: implicit
    expect: bt
    world: {close: [fridge]}
    success:
      must_place_category_at: {category: butter, location: table}

  - id: cp_021
    task_prompt: "I'm in the closet. Somebody shut the pantry; open it up, grab the snacks and bring them to me."
    archetype: closed_furniture
    variation: end_at_operator
    expect: bt
    world: {close: [pantry]}
    success:
      must_hold_category: snacks
      robot_at: closet

  - id: cp_022
    task_prompt: "Snacks from the pantry to the desk, please, and if there aren't any left, bring bread instead."
    archetype: object_absent
    variation: substitute
    expect: bt
    world: {remove: [snacks]}
    success:
      must_place_category_at: {category: bread, location: desk}

  - id: cp_023
    task_prompt: "Put the butter on the table. If we're out of butter, just come back to me in the office empty-handed."
    archetype: object_absent
    variation: come_back
    expect: bt
    world: {remove: [butter]}
    success:
      robot_at: office
      not_holding: true

  - id: cp_024
    task_prompt: "Check the fridge and then the pantry for a soda. Put it on the table if you find one; if it's in neither, go to the charger."
    archetype: object_absent
    variation: two_places
    expect: bt
    world: {remove: [soda]}
    success:
      robot_at: charger
      not_holding: true

  - id: cp_025
    task_prompt: "I might have left the cola in the pantry, or it's still in the fridge. Find it wherever it is and bring it to the desk."
    archetype: search_order
    variation: moved_object
    expect: bt
    world: {move: {soda: pantry}}
    success:
      must_place_category_at: {category: soda, location: desk}

  - id: cp_026
    task_prompt: "I'm in the office. Bring me the snacks."
    archetype: end_at_operator
    variation: terse
    expect: bt
    success:
      must_hold_category: snacks
      robot_at: office

  - id: cp_027
    task_prompt: "Take the waste on the desk to the bin, then go back to where you started."
    archetype: end_at_start
    variation: plain
    expect: bt
    success:
      must_place_category_at: {category: waste, location: bin, count: 2}
      robot_at: dining

  - id: cp_028
    task_prompt: "Put the bread on the dining table and then come find me; I'll be in the storage closet."
    archetype: end_at_operator
    variation: plain
    expect: bt
    success:
      must_place_category_at: {category: bread, location: table}
      robot_at: closet

  - id: cp_029
    task_prompt: "The fridge has soda and butter in it. Leave the soda on the table, then bring the other one to me in the office."
    archetype: pronoun
    variation: two_objects
    expect: bt
    success:
      must_place_category_at: {category: soda, location: table}
      must_hold_category: butter
      robot_at: office

  - id: cp_030
    task_prompt: "Put the bread on the table, and then do the same with the snacks."
    archetype: ellipsis
    variation: plain
    expect: bt
    success:
      must_place_category_at:
        - {category: bread, location: table}
        - {category: snacks, location: table}

  - id: cp_031
    task_prompt: "Bring both things from the fridge over to the dining table."
    archetype: quantity_both
    variation: plain
    expect: bt
    success:
      must_place_category_at:
        - {category: soda, location: table}
        - {category: butter, location: table}

  - id: cp_032
    task_prompt: "Get one piece of trash into the dumpster (doesn't matter which one)."
    archetype: quantity_one
    variation: parenthetical
    expect: bt
    success:
      must_place_category_at: {category: waste, location: dumpster, count: 1}

  - id: cp_033
    task_prompt: "Empty the pantry onto the dining table."
    archetype: quantity_all
    variation: closed
    expect: bt
    world: {close: [pantry]}
    success:
      must_place_category_at:
        - {category: bread, location: table}
        - {category: snacks, location: table}

  - id: cp_034
    task_prompt: "Take everything out of the fridge except the butter and put it on the desk."
    archetype: negation
    variation: except
    expect: bt
    success:
      must_place_category_at:
        - {category: soda, location: desk}
        - {category: butter, location: fridge}

  - id: cp_035
    task_prompt: "Put the soda somewhere in the office, anywhere but the trash can."
    archetype: negation
    variation: exclusion
    expect: bt
    success:
      must_place_category_at: {category: soda, location: desk}

  - id: cp_036
    task_prompt: "navigate pantry_storage; pick bread0; navigate table_tabletop; place"
    archetype: identifiers
    variation: terse
    expect: bt
    success:
      must_place_category_at: {category: bread, location: table}

  - id: cp_037
    task_prompt: "Bring the soda from the fridge to the table. The gripper has been flaky today, so if a grab fails, try again (up to three attempts)."
    archetype: retry
    variation: pick_fails
    expect: bt
    world: {fail: {pick: 2}}
    success:
      must_place_category_at: {category: soda, location: table}

  - id: cp_038
    task_prompt: "Navigation's been glitchy: if a move fails, just try it again, up to 3 tries per move. Take the butter to the desk."
    archetype: retry
    variation: navigate_fails
    expect: bt
    world: {fail: {navigate: 1}}
    success:
      must_place_category_at: {category: butter, location: desk}

  - id: cp_039
    task_prompt: "Somewhere in the kitchen there's butter. Find it and put it on the dining table."
    archetype: room_scoped
    variation: moved_object
    expect: bt
    world: {move: {butter: pantry}}
    success:
      must_place_category_at: {category: butter, location: table}

  - id: cp_040
    task_prompt: "Somebody left a soda on the dining table. Put it back in the fridge."
    archetype: put_back
    variation: moved_object
    expect: bt
    world: {move: {soda: table_tabletop}}
    success:
      must_place_category_at: {category: soda, location: fridge}

  - id: cp_041
    task_prompt: "Try to get the snacks onto the table, but don't spend more than a minute on it; if you can't, forget it and go charge."
    archetype: duration_cap
    variation: object_absent
    expect: bt
    world: {remove: [snacks]}
    success:
      robot_at: charger
      not_holding: true

  - id: cp_042
    task_prompt: "If there's trash on the desk, move it to the bin; then head over to the charger either way."
    archetype: conditional_then
    variation: either_way
    expect: bt
    success:
      must_place_category_at: {category: waste, location: bin, count: 2}
      robot_at: charger

  - id: cp_043
    task_prompt: "Could you (whenever you get a sec) carry the butter from the fridge to the office desk; oh, and after that, bring the soda along too, same spot."
    archetype: multi_step
    variation: parenthetical
    expect: bt
    success:
      must_place_category_at:
        - {category: butter, location: desk}
        - {category: soda, location: desk}

  - id: cp_044
    task_prompt: "Drop the soda into the dumpster in the garbage room, and stay in there afterwards."
    archetype: end_in_room
    variation: plain
    expect: bt
    success:
      must_place_category_at: {category: soda, location: dumpster}
      robot_at: trash

  - id: cp_045
    task_prompt: "Three jobs, in this order: (1) snacks onto the desk, (2) bread onto the table, (3) wait at the dumpster."
    archetype: ordinal
    variation: numbered_list
    expect: bt
    success:
      must_place_category_at:
        - {category: snacks, location: desk}
        - {category: bread, location: table}
      robot_at: dumpster

  - id: cp_046
    task_prompt: "Park at the charger, but first swing by the kitchen and grab a snack to take with you."
    archetype: clause_order
    variation: but_first
    expect: bt
    success:
      must_hold_category: snacks
      robot_at: charger
